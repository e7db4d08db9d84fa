/* hv_inset.c: the H-V boundary file for the inset (see hv_inset.h). */
#include "app/view/hv_inset.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim/files/json_doc.h"
#include "sim/model/units.h"

typedef struct hv_pt {
    double speed_kt, height_ft, angle;
} hv_pt;

static int hv_by_angle(const void *a, const void *b)
{
    const double x = ((const hv_pt *)a)->angle, y = ((const hv_pt *)b)->angle;
    return (x > y) - (x < y);
}

static int hv_parse(json_doc *d, render_hv_point **out, int *count)
{
    const json_t *arr;
    if (json_doc_get_array(d, d->root, "", "boundary", true, &arr) < 0) return -1;
    const size_t n = json_array_size(arr);
    if (n < 3)
        return json_doc_error(d, "boundary", "3 points or more",
                              "an H-V boundary needs 3 points or more, it has %zu", n);
    hv_pt *p = calloc(n, sizeof *p);
    if (!p) return json_doc_error(d, "boundary", NULL, "out of memory");
    static const json_doc_range speed = {0.0, 300.0, "kt", false, NULL};
    static const json_doc_range height = {0.0, 10000.0, "ft", false, NULL};
    double hmin = INFINITY, hmax = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        char path[64];
        json_doc_index_path(path, sizeof path, "boundary", i);
        const json_t *o = json_array_get(arr, i);
        if (!json_is_object(o)) {
            free(p);
            return json_doc_error(d, path, "an object {\"speed_kt\", \"height_ft\", \"branch\"}",
                                  "is %s", json_doc_type_name(o));
        }
        if (json_doc_get_number(d, o, path, "speed_kt", &speed, true, &p[i].speed_kt) < 0 ||
            json_doc_get_number(d, o, path, "height_ft", &height, true, &p[i].height_ft) < 0) {
            free(p);
            return -1;
        }
        const json_t *br = json_object_get(o, "branch");
        if (br && !json_is_string(br) && !json_is_number(br)) {
            char bp[96];
            json_doc_path(bp, sizeof bp, path, "branch");
            free(p);
            return json_doc_error(d, bp, "a string or a number", "is %s", json_doc_type_name(br));
        }
        hmin = fmin(hmin, p[i].height_ft);
        hmax = fmax(hmax, p[i].height_ft);
    }
    const double mid = 0.5 * (hmin + hmax);
    /* Angles about (0, mid) in a plane scaled so that 1 kt and 10 ft weigh alike (the
     * region is about 40 kt wide and 400 ft high). */
    for (size_t i = 0; i < n; i++) p[i].angle = atan2((p[i].height_ft - mid) / 10.0, p[i].speed_kt);
    qsort(p, n, sizeof *p, hv_by_angle);
    const bool close_low = p[0].speed_kt > 0.0, close_high = p[n - 1].speed_kt > 0.0;
    const size_t m = n + (close_low ? 1 : 0) + (close_high ? 1 : 0);
    render_hv_point *r = malloc(m * sizeof *r);
    if (!r) {
        free(p);
        return json_doc_error(d, "boundary", NULL, "out of memory");
    }
    size_t k = 0;
    if (close_low) r[k++] = (render_hv_point){0.0, p[0].height_ft * UNITS_M_PER_FT};
    for (size_t i = 0; i < n; i++)
        r[k++] =
            (render_hv_point){p[i].speed_kt * UNITS_MPS_PER_KT, p[i].height_ft * UNITS_M_PER_FT};
    if (close_high) r[k++] = (render_hv_point){0.0, p[n - 1].height_ft * UNITS_M_PER_FT};
    free(p);
    *out = r;
    *count = (int)k;
    return 0;
}

int hv_inset_load(const char *path, render_hv_point **out, int *count, file_error *err)
{
    *out = NULL;
    *count = 0;
    file_error_clear(err);
    char *text = NULL;
    size_t len = 0;
    if (json_doc_read_file(path, &text, &len, err)) return -1;
    json_doc d;
    int rc = json_doc_parse(&d, path, text, len, err);
    if (rc == 0) {
        rc = hv_parse(&d, out, count);
        json_doc_free(&d);
    }
    free(text);
    return rc;
}

bool hv_inset_contains(const render_hv_point *poly, int n, double speed_mps, double height_m)
{
    /* The polygon closes along the hover axis: a hover (speed 0, or a drift backwards) is
     * taken just off it, on the region's side, so that the axis between the hover points is
     * inside. */
    speed_mps = fmax(fabs(speed_mps), 1e-3);
    bool in = false;
    for (int i = 0, j = n - 1; i < n; j = i++) {
        const render_hv_point *a = &poly[i], *b = &poly[j];
        if ((a->height_m > height_m) != (b->height_m > height_m) &&
            speed_mps < (b->speed_mps - a->speed_mps) * (height_m - a->height_m) /
                                (b->height_m - a->height_m) +
                            a->speed_mps)
            in = !in;
    }
    return in;
}
