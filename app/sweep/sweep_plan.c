/* sweep_plan.c: the sweep plan file (see sweep_plan.h and docs/formats.md). */
#include "app/sweep/sweep_plan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/files/heli_file.h"
#include "sim/files/json_doc.h"

/* Conditions one plan may make (a Slurm array holds at most 1001 tasks by default; with a few
 * conditions a task this is far beyond what a cluster day runs at seconds a diagram). */
#define SWEEP_CONDITIONS_MAX 10000L

const char *sweep_rule_name(sweep_rule r)
{
    return r == SWEEP_RULE_FAR_27_87 ? "far-27.87" : "none";
}

double sweep_round12(double v)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.12g", v);
    const double r = strtod(buf, NULL);
    return r == 0.0 ? 0.0 : r; /* no -0 */
}

long sweep_plan_product(const sweep_plan *p)
{
    return (long)p->weight_kg.n * p->altitude_ft.n * p->flight_path_deg.n * p->delay_s.n *
           p->n_aero * p->n_dyn;
}

void sweep_plan_free(sweep_plan *p)
{
    free(p->heli_text);
    p->heli_text = NULL;
    p->heli_len = 0;
}

/* Adds v to the axis unless it is there already (path names the value for the message). */
static int axis_add(const json_doc *d, sweep_axis *a, const char *path, const char *allowed,
                    double v)
{
    v = sweep_round12(v);
    for (int i = 0; i < a->n; i++)
        if (a->v[i] == v)
            return json_doc_error(d, path, allowed, "repeats the value %.12g: each value once", v);
    if (a->n >= SWEEP_AXIS_MAX)
        return json_doc_error(d, path, allowed, "is one value too many: at most %d on an axis",
                              SWEEP_AXIS_MAX);
    a->v[a->n++] = v;
    return 0;
}

/* An extra upper limit below the range's (the landing gear's): strictly below max_excl. */
typedef struct axis_limit {
    double max_excl; /* HUGE_VAL: none */
    const char *why;
} axis_limit;

static int axis_check(const json_doc *d, const json_t *v, const char *path, const json_doc_range *r,
                      const axis_limit *lim, double *out)
{
    if (json_doc_check_number(d, v, path, r, out)) return -1;
    if (lim && !(*out < lim->max_excl)) {
        char allowed[256], range[160];
        json_doc_range_text(r, range, sizeof range);
        snprintf(allowed, sizeof allowed, "%s, and below %.6g %s (%s)", range, lim->max_excl,
                 r->unit ? r->unit : "", lim->why);
        return json_doc_error(d, path, allowed, "must be below %.6g %s: %s", lim->max_excl,
                              r->unit ? r->unit : "", lim->why);
    }
    return 0;
}

/* A number axis: absent (the default), one number, a list, or {from, to, step}. */
static int get_axis(const json_doc *d, const json_t *axes, const char *key, const json_doc_range *r,
                    const axis_limit *lim, double def, sweep_axis *out)
{
    char path[JSON_DOC_PATH_MAX], allowed[320], range[200];
    json_doc_path(path, sizeof path, "axes", key);
    json_doc_range_text(r, range, sizeof range);
    snprintf(allowed, sizeof allowed,
             "a number, a list of numbers or {\"from\", \"to\", \"step\"}, "
             "each %s",
             range);
    out->n = 0;
    const json_t *v = axes ? json_object_get(axes, key) : NULL;
    double x;
    if (!v) return axis_add(d, out, path, allowed, def);
    if (json_is_number(v)) {
        if (axis_check(d, v, path, r, lim, &x)) return -1;
        return axis_add(d, out, path, allowed, x);
    }
    if (json_is_array(v)) {
        if (json_array_size(v) == 0)
            return json_doc_error(d, path, allowed, "is an empty list: the axis needs a value");
        for (size_t i = 0; i < json_array_size(v); i++) {
            char ip[JSON_DOC_PATH_MAX];
            json_doc_index_path(ip, sizeof ip, path, i);
            if (axis_check(d, json_array_get(v, i), ip, r, lim, &x) ||
                axis_add(d, out, ip, allowed, x))
                return -1;
        }
        return 0;
    }
    if (json_is_object(v)) {
        static const char *const keys[] = {"from", "to", "step", NULL};
        if (json_doc_check_keys(d, v, path, keys)) return -1;
        char pf[JSON_DOC_PATH_MAX], pt[JSON_DOC_PATH_MAX], ps[JSON_DOC_PATH_MAX];
        json_doc_path(pf, sizeof pf, path, "from");
        json_doc_path(pt, sizeof pt, path, "to");
        json_doc_path(ps, sizeof ps, path, "step");
        const json_t *jf = json_object_get(v, "from"), *jt = json_object_get(v, "to"),
                     *js = json_object_get(v, "step");
        if (!jf || !jt || !js)
            return json_doc_error(d,
                                  !jf   ? pf
                                  : !jt ? pt
                                        : ps,
                                  allowed, "a range needs \"from\", \"to\" and \"step\"");
        double from, to, step;
        const json_doc_range rs = {0.0, r->max - r->min, r->unit, false, "more than 0"};
        if (axis_check(d, jf, pf, r, lim, &from) || axis_check(d, jt, pt, r, lim, &to) ||
            json_doc_check_number(d, js, ps, &rs, &step))
            return -1;
        if (!(step > 0.0)) return json_doc_error(d, ps, "more than 0", "must be more than 0");
        if (to < from)
            return json_doc_error(d, pt, "\"to\" at or above \"from\" (ranges go upward)",
                                  "is below \"from\" (%.12g): the range is empty", from);
        const double count = floor((to - from) / step * (1.0 + 1e-12) + 1e-9) + 1.0;
        if (count > SWEEP_AXIS_MAX)
            return json_doc_error(d, ps, allowed,
                                  "makes %.0f values from %.12g to %.12g: at most %d on an axis",
                                  count, from, to, SWEEP_AXIS_MAX);
        for (int i = 0; i < (int)count; i++)
            if (axis_add(d, out, path, allowed, from + i * step)) return -1;
        return 0;
    }
    return json_doc_error(d, path, allowed, "must be %s, not %s", "a number, a list or a range",
                          json_doc_type_name(v));
}

/* A name axis (aero, model): absent (the first name), one name or a list of names. */
static int get_names(const json_doc *d, const json_t *axes, const char *key,
                     const char *const *names, int *n, int *out)
{
    char path[JSON_DOC_PATH_MAX], allowed[160];
    json_doc_path(path, sizeof path, "axes", key);
    size_t k = 0;
    allowed[0] = '\0';
    for (int i = 0; names[i]; i++) {
        const int w =
            snprintf(allowed + k, sizeof allowed - k, "%s\"%s\"", i ? " or " : "", names[i]);
        if (w > 0 && (size_t)w < sizeof allowed - k) k += (size_t)w;
    }
    *n = 0;
    const json_t *v = axes ? json_object_get(axes, key) : NULL;
    if (!v) {
        out[(*n)++] = 0;
        return 0;
    }
    const bool list = json_is_array(v);
    if (list && json_array_size(v) == 0)
        return json_doc_error(d, path, allowed, "is an empty list: the axis needs a value");
    const size_t count = list ? json_array_size(v) : 1;
    for (size_t i = 0; i < count; i++) {
        const json_t *e = list ? json_array_get(v, i) : v;
        char ip[JSON_DOC_PATH_MAX];
        if (list)
            json_doc_index_path(ip, sizeof ip, path, i);
        else
            snprintf(ip, sizeof ip, "%s", path);
        int found = -1;
        for (int j = 0; names[j] && json_is_string(e); j++)
            if (!strcmp(json_string_value(e), names[j])) found = j;
        if (found < 0) return json_doc_error(d, ip, allowed, "must be %s", allowed);
        for (int j = 0; j < *n; j++)
            if (out[j] == found)
                return json_doc_error(d, ip, allowed, "repeats \"%s\": each value once",
                                      names[found]);
        out[(*n)++] = found;
    }
    return 0;
}

static int load_helicopter(const json_doc *d, sweep_plan *p)
{
    char rel[SWEEP_PATH_MAX];
    const char *allowed = "a helicopter file, relative to the plan file's directory";
    if (json_doc_get_string(d, d->root, "", "helicopter", true, rel, sizeof rel) < 0) return -1;
    const char *slash = strrchr(p->file, '/');
    const int dir_len = rel[0] == '/' || !slash ? 0 : (int)(slash - p->file + 1);
    const int n = snprintf(p->heli_path, sizeof p->heli_path, "%.*s%s", dir_len, p->file, rel);
    if (n < 0 || n >= (int)sizeof p->heli_path)
        return json_doc_error(d, "helicopter", allowed, "the resolved path is longer than %d bytes",
                              (int)sizeof p->heli_path - 1);
    file_error he;
    if (json_doc_read_file(p->heli_path, &p->heli_text, &p->heli_len, &he))
        return json_doc_error(d, "helicopter", allowed, "cannot read helicopter file '%s': %s",
                              p->heli_path, he.message);
    if (heli_file_parse(p->heli_text, p->heli_len, p->heli_path, &p->heli, d->err)) return -1;
    return 0;
}

static int load_hv(const json_doc *d, sweep_plan *p)
{
    p->hv = (sweep_hv){.intervals = 30, .points = 12, .method = OCP_HERMITE_SIMPSON};
    const json_t *hv;
    const int found = json_doc_get_object(d, d->root, "", "hv", false, &hv);
    if (found <= 0) return found;
    static const char *const keys[] = {"intervals",       "points",      "method",
                                       "wheel_clearance", "rate_limits", NULL};
    if (json_doc_check_keys(d, hv, "hv", keys)) return -1;
    double intervals = 30, points = 12;
    const json_doc_range ri = {10, 200, "intervals", true, NULL};
    const json_doc_range rp = {12, 40, "heights", true, NULL};
    char method[32] = "";
    if (json_doc_get_number(d, hv, "hv", "intervals", &ri, false, &intervals) < 0 ||
        json_doc_get_number(d, hv, "hv", "points", &rp, false, &points) < 0 ||
        json_doc_get_string(d, hv, "hv", "method", false, method, sizeof method) < 0 ||
        json_doc_get_bool(d, hv, "hv", "wheel_clearance", false, &p->hv.wheel_clearance) < 0 ||
        json_doc_get_bool(d, hv, "hv", "rate_limits", false, &p->hv.rate_limits) < 0)
        return -1;
    p->hv.intervals = (int)intervals;
    p->hv.points = (int)points;
    if (method[0]) {
        const char *const *names = ocp_method_names();
        int m = -1;
        for (int i = 0; names[i]; i++)
            if (!strcmp(method, names[i])) m = i;
        if (m < 0)
            return json_doc_error(d, "hv.method", "\"hermite-simpson\" or \"trapezoidal\"",
                                  "must be \"hermite-simpson\" or \"trapezoidal\"");
        p->hv.method = (ocp_method)m;
    }
    return 0;
}

static int load_axes(const json_doc *d, sweep_plan *p)
{
    const json_t *axes = NULL;
    if (json_doc_get_object(d, d->root, "", "axes", false, &axes) < 0) return -1;
    static const char *const keys[] = {"gross_weight_kg",
                                       "density_altitude_ft",
                                       "flight_path_deg",
                                       "pilot_delay_s",
                                       "aero",
                                       "model",
                                       NULL};
    if (axes && json_doc_check_keys(d, axes, "axes", keys)) return -1;
    const double m = p->heli.mass_kg;
    p->weight_min_kg = SWEEP_WEIGHT_MIN_FACTOR * m;
    p->weight_max_kg = SWEEP_WEIGHT_MAX_FACTOR * m;
    heli_gear_limits g;
    heli_gear_limits_of(&p->heli, &g);
    p->gear_weight_max_kg = g.weight_max_n / HELI_G_MPS2;
    char note[128];
    snprintf(note, sizeof note, "0.5 to 1.3 times the helicopter's %.10g kg", m);
    const json_doc_range rw = {p->weight_min_kg, p->weight_max_kg, "kg", false, note};
    const axis_limit gear = {p->gear_weight_max_kg,
                             "the landing gear: heavier, a wheel sinks into the ground at rest by "
                             "more than its radius"};
    const json_doc_range ra = {SWEEP_ALTITUDE_MIN_FT, SWEEP_ALTITUDE_MAX_FT, "ft", false, NULL};
    const json_doc_range rg = {-SWEEP_GAMMA_MAX_DEG, SWEEP_GAMMA_MAX_DEG, "deg", false, "climb +"};
    const json_doc_range rd = {0.0, SWEEP_DELAY_MAX_S, "s", false, NULL};
    int aero[2], dyn[2];
    if (get_axis(d, axes, "gross_weight_kg", &rw, &gear, m, &p->weight_kg) ||
        get_axis(d, axes, "density_altitude_ft", &ra, NULL, 0.0, &p->altitude_ft) ||
        get_axis(d, axes, "flight_path_deg", &rg, NULL, 0.0, &p->flight_path_deg) ||
        get_axis(d, axes, "pilot_delay_s", &rd, NULL, 0.5, &p->delay_s) ||
        get_names(d, axes, "aero", model_aero_names(), &p->n_aero, aero) ||
        get_names(d, axes, "model", model_dyn_names(), &p->n_dyn, dyn))
        return -1;
    for (int i = 0; i < p->n_aero; i++) p->aero[i] = (model_aero)aero[i];
    for (int i = 0; i < p->n_dyn; i++) p->dyn[i] = (model_dyn)dyn[i];
    const long n = sweep_plan_product(p);
    if (n > SWEEP_CONDITIONS_MAX) {
        char allowed[64];
        snprintf(allowed, sizeof allowed, "at most %ld conditions", SWEEP_CONDITIONS_MAX);
        return json_doc_error(d, "axes", allowed, "make %ld conditions: %s", n, allowed);
    }
    return 0;
}

static int load_rule(const json_doc *d, sweep_plan *p)
{
    char rule[32] = "";
    p->rule = SWEEP_RULE_NONE;
    if (json_doc_get_string(d, d->root, "", "rule", false, rule, sizeof rule) < 0) return -1;
    if (!rule[0]) return 0;
    if (strcmp(rule, "far-27.87"))
        return json_doc_error(d, "rule", "\"far-27.87\" (or no rule)", "must be \"far-27.87\"");
    p->rule = SWEEP_RULE_FAR_27_87;
    return 0;
}

int sweep_plan_parse(const char *file, const char *text, size_t len, sweep_plan *p, file_error *err)
{
    memset(p, 0, sizeof *p);
    snprintf(p->file, sizeof p->file, "%s", file);
    json_doc d;
    if (json_doc_parse(&d, file, text, len, err)) return -1;
    static const char *const keys[] = {"format",     "format_version", "name", "description",
                                       "helicopter", "axes",           "rule", "hv",
                                       NULL};
    int rc = -1;
    if (json_doc_check_format(&d, SWEEP_PLAN_FORMAT, SWEEP_PLAN_VERSION) ||
        json_doc_check_keys(&d, d.root, "", keys) ||
        json_doc_get_string(&d, d.root, "", "name", false, p->name, sizeof p->name) < 0 ||
        json_doc_get_string(&d, d.root, "", "description", false, p->description,
                            sizeof p->description) < 0 ||
        load_helicopter(&d, p) || load_axes(&d, p) || load_rule(&d, p) || load_hv(&d, p))
        goto out;
    rc = 0;
out:
    json_doc_free(&d);
    if (rc) sweep_plan_free(p);
    return rc;
}

int sweep_plan_load(const char *path, sweep_plan *p, file_error *err)
{
    char *text = NULL;
    size_t len = 0;
    memset(p, 0, sizeof *p);
    if (json_doc_read_file(path, &text, &len, err)) return -1;
    const int rc = sweep_plan_parse(path, text, len, p, err);
    free(text);
    return rc;
}
