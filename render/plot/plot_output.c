/* plot_output.c: writing a figure to PNG or SVG, atomically.
 *
 * The file is written through sim/files/atomic_file.h: a temporary file beside the target, flushed
 * to disk and renamed into place; on any error the temporary file is removed and the target is
 * left as it was. The SVG is rendered into memory first and given a <title>
 * and an invisible text layer before it is written.
 */
#define _POSIX_C_SOURCE 200809L

#include "render/plot/plot_internal.h"
#include "sim/files/atomic_file.h"

#include <cairo-svg.h>

#include <assert.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

typedef enum { FORMAT_NONE, FORMAT_PNG, FORMAT_SVG } out_format;

static int lower(int c)
{
    return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

static bool ends_with_ci(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    if (n < k) return false;
    for (size_t i = 0; i < k; i++)
        if (lower((unsigned char)s[n - k + i]) != suffix[i]) return false;
    return true;
}

static out_format format_of(const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    if (strlen(base) <= 4) return FORMAT_NONE; /* ".png" alone is not a file name */
    if (ends_with_ci(base, ".png")) return FORMAT_PNG;
    if (ends_with_ci(base, ".svg")) return FORMAT_SVG;
    return FORMAT_NONE;
}

/* ---- A growing byte buffer ------------------------------------------------------------------ */

typedef struct membuf {
    char *data;
    size_t len, cap;
    bool failed;
} membuf;

static void mb_put(membuf *b, const void *data, size_t n)
{
    if (b->failed) return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1) cap *= 2;
        char *d = realloc(b->data, cap);
        if (!d) {
            b->failed = true;
            return;
        }
        b->data = d;
        b->cap = cap;
    }
    memcpy(b->data + b->len, data, n);
    b->len += n;
    b->data[b->len] = '\0';
}

static void mb_str(membuf *b, const char *s)
{
    mb_put(b, s, strlen(s));
}

/* A number with two decimals whatever the locale. */
static void mb_num(membuf *b, double v)
{
    char buf[64];
    long long c = llround(v * 100.0);
    const char *sign = c < 0 ? "-" : "";
    if (c < 0) c = -c;
    snprintf(buf, sizeof buf, "%s%lld.%02lld", sign, c / 100, c % 100);
    mb_str(b, buf);
}

static void mb_xml(membuf *b, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '<':
            mb_str(b, "&lt;");
            break;
        case '>':
            mb_str(b, "&gt;");
            break;
        case '&':
            mb_str(b, "&amp;");
            break;
        case '"':
            mb_str(b, "&quot;");
            break;
        default:
            /* Control characters are not allowed in XML 1.0. */
            if ((unsigned char)*s >= 0x20 || *s == '\t' || *s == '\n') mb_put(b, s, 1);
        }
    }
}

static cairo_status_t mb_write(void *closure, const unsigned char *data, unsigned int length)
{
    membuf *b = closure;
    mb_put(b, data, length);
    return b->failed ? CAIRO_STATUS_NO_MEMORY : CAIRO_STATUS_SUCCESS;
}

/* ---- Rendering to bytes --------------------------------------------------------------------- */

static plot_status render_png(plot_figure *fig, membuf *out, plot_error *err)
{
    cairo_surface_t *s =
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, fig->def.width_px, fig->def.height_px);
    cairo_t *cr = cairo_create(s);
    plot_status st = PLOT_OK;
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        st = plot_fail(err, PLOT_ERR_CAIRO, "cairo: %s", cairo_status_to_string(cairo_status(cr)));
    if (st == PLOT_OK) st = plot_render(fig, cr, NULL, err);
    cairo_destroy(cr);
    if (st == PLOT_OK) {
        cairo_surface_flush(s);
        cairo_status_t cs = cairo_surface_write_to_png_stream(s, mb_write, out);
        if (out->failed)
            st = plot_fail(err, PLOT_ERR_MEMORY, "out of memory encoding the PNG");
        else if (cs != CAIRO_STATUS_SUCCESS)
            st = plot_fail(err, PLOT_ERR_CAIRO, "cairo: encoding the PNG: %s",
                           cairo_status_to_string(cs));
    }
    cairo_surface_destroy(s);
    return st;
}

plot_status plot_figure_draw_pixels(plot_figure *fig, uint8_t *bgra, int width, int height,
                                    int stride_bytes, plot_error *err)
{
    assert(fig && bgra);
    if (fig->err.status != PLOT_OK) return plot_figure_status(fig, err);
    if (width != fig->def.width_px || height != fig->def.height_px ||
        stride_bytes < cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, width))
        return plot_fail(err, PLOT_ERR_ARGUMENT,
                         "pixel buffer %dx%d (stride %d) does not fit the %dx%d figure", width,
                         height, stride_bytes, fig->def.width_px, fig->def.height_px);
    plot_status st = plot_figure_layout(fig, err);
    if (st != PLOT_OK) return st;
    cairo_surface_t *s =
        cairo_image_surface_create_for_data(bgra, CAIRO_FORMAT_ARGB32, width, height, stride_bytes);
    cairo_t *cr = cairo_create(s);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        st = plot_fail(err, PLOT_ERR_CAIRO, "cairo: %s", cairo_status_to_string(cairo_status(cr)));
    if (st == PLOT_OK) st = plot_render(fig, cr, NULL, err);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    cairo_surface_destroy(s);
    return st;
}

static void svg_text_layer(membuf *b, const plot_text_layer *tl)
{
    mb_str(b, "<g id=\"plot-text\" fill=\"#000000\" fill-opacity=\"0\" stroke=\"none\" "
              "font-family=\"" PLOT_FONT_FAMILY "\">\n");
    for (size_t i = 0; i < tl->count; i++) {
        const plot_text_record *t = &tl->items[i];
        mb_str(b, "<text x=\"");
        mb_num(b, t->x);
        mb_str(b, "\" y=\"");
        mb_num(b, t->y);
        mb_str(b, "\" font-size=\"");
        mb_num(b, t->size);
        mb_str(b, "\"");
        if (t->bold) mb_str(b, " font-weight=\"bold\"");
        if (t->rotate_deg != 0.0) {
            mb_str(b, " transform=\"rotate(");
            mb_num(b, t->rotate_deg);
            mb_str(b, " ");
            mb_num(b, t->x);
            mb_str(b, " ");
            mb_num(b, t->y);
            mb_str(b, ")\"");
        }
        mb_str(b, ">");
        mb_xml(b, t->plain);
        mb_str(b, "</text>\n");
    }
    mb_str(b, "</g>\n");
}

/* cairo names some SVG elements after process-wide counters (surface%d, image%d, source%d:
 * the surface's unique id), so a second render in the same process would differ. Renumbers
 * them in order of first appearance, in ids (id="x12") and references (#x12). */
static void svg_renumber(const char *in, membuf *out)
{
    static const char *prefixes[] = {"surface", "image", "source"};
    unsigned long old_ids[3][256];
    int count[3] = {0, 0, 0};
    const char *s = in;
    while (*s) {
        int which = -1;
        size_t plen = 0;
        if (s > in && (s[-1] == '"' || s[-1] == '#'))
            for (int k = 0; k < 3 && which < 0; k++) {
                plen = strlen(prefixes[k]);
                if (strncmp(s, prefixes[k], plen) == 0 && s[plen] >= '0' && s[plen] <= '9')
                    which = k;
            }
        if (which < 0) {
            mb_put(out, s, 1);
            s++;
            continue;
        }
        char *end;
        unsigned long id = strtoul(s + plen, &end, 10);
        int k = 0;
        while (k < count[which] && old_ids[which][k] != id) k++;
        if (k == count[which] && k < 256) old_ids[which][count[which]++] = id;
        char buf[48];
        if (k < 256) /* more than 256 distinct ids of a kind: left as cairo wrote them */
            snprintf(buf, sizeof buf, "%s%d", prefixes[which], k + 1);
        else
            snprintf(buf, sizeof buf, "%s%lu", prefixes[which], id);
        mb_str(out, buf);
        s = end;
    }
}

static plot_status render_svg(plot_figure *fig, membuf *out, plot_error *err)
{
    membuf raw = {0};
    plot_text_layer tl = {0};
    cairo_surface_t *s =
        cairo_svg_surface_create_for_stream(mb_write, &raw, fig->def.width_px, fig->def.height_px);
    cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
    cairo_t *cr = cairo_create(s);
    plot_status st = PLOT_OK;
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        st = plot_fail(err, PLOT_ERR_CAIRO, "cairo: %s", cairo_status_to_string(cairo_status(cr)));
    if (st == PLOT_OK) st = plot_render(fig, cr, &tl, err);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    if (st == PLOT_OK) {
        cairo_status_t cs = cairo_surface_status(s);
        if (raw.failed)
            st = plot_fail(err, PLOT_ERR_MEMORY, "out of memory writing the SVG");
        else if (cs != CAIRO_STATUS_SUCCESS)
            st = plot_fail(err, PLOT_ERR_CAIRO, "cairo: writing the SVG: %s",
                           cairo_status_to_string(cs));
    }
    cairo_surface_destroy(s);

    membuf svg = {0};
    if (st == PLOT_OK && !raw.data) st = plot_fail(err, PLOT_ERR_CAIRO, "cairo wrote an empty SVG");
    if (st == PLOT_OK) {
        svg_renumber(raw.data, &svg);
        if (svg.failed) st = plot_fail(err, PLOT_ERR_MEMORY, "out of memory writing the SVG");
    }
    free(raw.data);
    raw = svg;

    /* <title> right after the opening <svg ...> tag; the text layer before </svg>. */
    const char *open = st == PLOT_OK ? strstr(raw.data, "<svg") : NULL;
    const char *open_end = open ? strchr(open, '>') : NULL;
    const char *close = NULL;
    for (const char *p = raw.data; st == PLOT_OK && (p = strstr(p, "</svg>")); p++) close = p;
    if (st == PLOT_OK && (!open_end || !close || close < open_end))
        st = plot_fail(err, PLOT_ERR_CAIRO, "cairo wrote an SVG without an <svg> element");
    if (st == PLOT_OK) {
        mb_put(out, raw.data, (size_t)(open_end + 1 - raw.data));
        if (fig->title) {
            char *plain = malloc(strlen(fig->title) + 1);
            if (plain) {
                plot_text_plain(fig->title, plain, strlen(fig->title) + 1);
                mb_str(out, "\n<title>");
                mb_xml(out, plain);
                mb_str(out, "</title>");
                free(plain);
            } else {
                out->failed = true;
            }
        }
        mb_put(out, open_end + 1, (size_t)(close - (open_end + 1)));
        svg_text_layer(out, &tl);
        mb_str(out, close);
        if (out->failed) st = plot_fail(err, PLOT_ERR_MEMORY, "out of memory writing the SVG");
    }
    plot_text_layer_free(&tl);
    free(raw.data);
    return st;
}

/* ---- The atomic write ----------------------------------------------------------------------- */

/* Through the project's one atomic writer (sim/files/atomic_file.h). */
static plot_status write_atomic(const char *path, const membuf *bytes, plot_error *err)
{
    atomic_file f;
    if (atomic_file_write_all(path, bytes->data, bytes->len, &f) == 0) return PLOT_OK;
    char msg[1200];
    return plot_fail(err, PLOT_ERR_IO, "%s", atomic_file_message(&f, msg, sizeof msg));
}

plot_status plot_figure_write(plot_figure *fig, const char *path, plot_error *err)
{
    assert(fig && path);
    if (fig->err.status != PLOT_OK) return plot_figure_status(fig, err);
    out_format fmt = format_of(path);
    if (fmt == FORMAT_NONE)
        return plot_fail(err, PLOT_ERR_FORMAT, "'%s': the file name must end in .png or .svg",
                         path);
    plot_status st = plot_figure_layout(fig, err);
    if (st != PLOT_OK) return st;
    membuf bytes = {0};
    st = fmt == FORMAT_PNG ? render_png(fig, &bytes, err) : render_svg(fig, &bytes, err);
    if (st == PLOT_OK) st = write_atomic(path, &bytes, err);
    free(bytes.data);
    return st;
}
