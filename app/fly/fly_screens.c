/* fly_screens.c: the window's whole-screen pictures (see fly_screens.h). */
#include "app/fly/fly_screens.h"

#include "app/cli/output.h"

#include <cairo.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#define SCREEN_FONT           "DejaVu Sans"
#define FLY_BRIEFING_LINE_MAX 4096 /* a paragraph wrapped */

static cairo_t *screen_begin(fly_picture *p, cairo_surface_t **s)
{
    *s = cairo_image_surface_create_for_data(p->px, CAIRO_FORMAT_ARGB32, p->width, p->height,
                                             p->stride);
    cairo_t *cr = cairo_create(*s);
    cairo_set_source_rgb(cr, 0.07, 0.09, 0.12);
    cairo_paint(cr);
    return cr;
}

static void screen_end(cairo_t *cr, cairo_surface_t *s)
{
    cairo_destroy(cr);
    cairo_surface_flush(s);
    cairo_surface_destroy(s);
}

/* Text at (x, y) baseline; align -1 left, 0 centre, 1 right. */
static void text(cairo_t *cr, double x, double y, double size, bool bold, int align, const char *s)
{
    cairo_select_font_face(cr, SCREEN_FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    const double x0 = align < 0 ? x : (align == 0 ? x - 0.5 * e.x_advance : x - e.x_advance);
    cairo_move_to(cr, x0, y);
    cairo_show_text(cr, s);
}

static double scale_of(const fly_picture *p)
{
    return fmax(fmin(p->width / 1280.0, p->height / 720.0), 0.5);
}

int fly_screen_wrap(const char *text, int width, char lines[][FLY_SCREEN_LINE], int max)
{
    int n = 0;
    for (const char *p = text; *p && n < max;) { /* each paragraph ('\n') wrapped at spaces */
        const char *nl = strchr(p, '\n');
        char para[FLY_BRIEFING_LINE_MAX];
        snprintf(para, sizeof para, "%.*s", nl ? (int)(nl - p) : (int)strlen(p), p);
        const char *q = para;
        const int before = n;
        for (int len; n < max && (len = output_wrap(&q, width)) > 0;)
            snprintf(lines[n++], FLY_SCREEN_LINE, "%.*s", len, q - len);
        if (!nl) break;
        if (n == before && n < max) lines[n++][0] = '\0'; /* a blank line stays */
        p = nl + 1;
    }
    return n;
}

void fly_screen_progress(fly_picture *p, const char *title, const char *const *lines, int n,
                         double progress, const char *keys)
{
    cairo_surface_t *s;
    cairo_t *cr = screen_begin(p, &s);
    const double k = scale_of(p), cx = 0.5 * p->width;
    double y = 0.3 * p->height;
    cairo_set_source_rgb(cr, 1, 1, 1);
    text(cr, cx, y, 40 * k, true, 0, title);
    cairo_set_source_rgb(cr, 0.8, 0.84, 0.88);
    for (int i = 0; i < n && i < 8; i++) {
        y += 34 * k;
        text(cr, cx, y, 21 * k, false, 0, lines[i]);
    }
    if (progress >= 0.0) {
        const double w = 0.5 * p->width, h = 16 * k, x = cx - 0.5 * w;
        y += 40 * k;
        cairo_set_source_rgb(cr, 0.25, 0.28, 0.32);
        cairo_rectangle(cr, x, y, w, h);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.2, 0.65, 0.95);
        cairo_rectangle(cr, x, y, w * fmin(progress, 1.0), h);
        cairo_fill(cr);
    }
    if (keys) {
        cairo_set_source_rgb(cr, 0.2, 0.8, 1.0);
        text(cr, cx, p->height - 40 * k, 19 * k, false, 0, keys);
    }
    screen_end(cr, s);
}

static void mark_colour(cairo_t *cr, int mark)
{
    if (mark > 0)
        cairo_set_source_rgb(cr, 0.3, 0.85, 0.35);
    else if (mark == 0)
        cairo_set_source_rgb(cr, 1.0, 0.35, 0.3);
    else
        cairo_set_source_rgb(cr, 1, 1, 1);
}

void fly_screen_page(fly_picture *p, const fly_page *v)
{
    cairo_surface_t *s;
    cairo_t *cr = screen_begin(p, &s);
    /* The heights at 720 lines (design units), scaled down as a whole when they do not fit. */
    const double title_h = 52, line_h = 28, head_h = 30, row_h = 25, note_h = 26, keys_h = 56,
                 gap = 14;
    const double W = p->width, x0 = 0.04 * W;
    /* The notes wrapped to the width (DejaVu Sans averages about 0.55 em a character). */
    char notes[12][FLY_SCREEN_LINE];
    int n_notes = 0;
    const int chars = (int)fmax(20.0, (W - 2.0 * x0) / (0.55 * 18.0 * scale_of(p)));
    for (int i = 0; i < v->n_notes && n_notes < 12; i++)
        n_notes += fly_screen_wrap(v->notes[i], chars, notes + n_notes, 12 - n_notes);
    const double need = 30 + title_h + v->n_lines * line_h + gap +
                        (v->n_rows ? head_h + v->n_rows * row_h : 0) + gap + n_notes * note_h +
                        keys_h;
    const double k = fmin(scale_of(p), p->height / need);
    double y = 30 * k + 0.75 * title_h * k;
    mark_colour(cr, v->title_mark);
    text(cr, x0, y, 34 * k, true, -1, v->title);
    y += 0.25 * title_h * k;
    cairo_set_source_rgb(cr, 0.8, 0.84, 0.88);
    for (int i = 0; i < v->n_lines; i++) {
        y += line_h * k;
        text(cr, x0, y, 19 * k, false, -1, v->lines[i]);
    }
    y += gap * k;
    if (v->n_rows) {
        y += head_h * k;
        cairo_set_source_rgb(cr, 0.2, 0.8, 1.0);
        for (int c = 0; c < FLY_PAGE_COLUMNS; c++)
            if (v->head[c]) text(cr, v->col_x[c] * W, y, 18 * k, true, -1, v->head[c]);
        for (int r = 0; r < v->n_rows; r++) {
            y += row_h * k;
            for (int c = 0; c < FLY_PAGE_COLUMNS; c++) {
                const char *cell = v->rows[r].cell[c];
                if (!cell || !cell[0]) continue;
                /* Clipped at the next column with a cell in this row (empty ones lend it
                 * their width), or the right margin. */
                const double cx = v->col_x[c] * W;
                double next = W - x0 * 0.5;
                for (int d = c + 1; d < FLY_PAGE_COLUMNS; d++)
                    if (v->rows[r].cell[d] && v->rows[r].cell[d][0] && v->col_x[d] > v->col_x[c]) {
                        next = v->col_x[d] * W - 8 * k;
                        break;
                    }
                cairo_save(cr);
                cairo_rectangle(cr, cx, y - row_h * k, next - cx, row_h * k * 1.3);
                cairo_clip(cr);
                if (c == 0)
                    mark_colour(cr, v->rows[r].mark);
                else
                    cairo_set_source_rgb(cr, 0.9, 0.92, 0.94);
                text(cr, cx, y, 18 * k, c == 0, -1, cell);
                cairo_restore(cr);
            }
        }
    }
    y += gap * k;
    cairo_set_source_rgb(cr, 1.0, 0.82, 0.1);
    for (int i = 0; i < n_notes; i++) {
        y += note_h * k;
        text(cr, x0, y, 18 * k, false, -1, notes[i]);
    }
    if (v->keys) {
        cairo_set_source_rgb(cr, 0.2, 0.8, 1.0);
        text(cr, 0.5 * W, p->height - 22 * k, 19 * k, false, 0, v->keys);
    }
    screen_end(cr, s);
}

void fly_screen_message(fly_picture *p, const char *title, const char *const *lines, int n)
{
    fly_screen_progress(p, title, lines, n, -1.0, NULL);
}

void fly_screen_calibration(fly_picture *p, const fly_calibration_view *v)
{
    cairo_surface_t *s;
    cairo_t *cr = screen_begin(p, &s);
    const double k = scale_of(p), W = p->width;
    cairo_set_source_rgb(cr, 1, 1, 1);
    text(cr, 60 * k, 80 * k, 36 * k, true, -1, "Calibration");
    cairo_set_source_rgb(cr, 0.75, 0.78, 0.8);
    text(cr, 60 * k, 118 * k, 20 * k, false, -1, v->device);
    cairo_set_source_rgb(cr, 0.2, 0.8, 1.0);
    text(cr, 60 * k, 170 * k, 26 * k, true, -1, v->step);
    cairo_set_source_rgb(cr, 1, 1, 1);
    text(cr, 60 * k, 210 * k, 22 * k, false, -1, v->instruction);
    cairo_set_source_rgb(cr, 1.0, 0.82, 0.1);
    text(cr, 60 * k, 250 * k, 20 * k, false, -1, v->status);
    /* The axes: a bar each, the travel seen this step, the value now. */
    const double x0 = 200 * k, x1 = W - 80 * k, bh = 22 * k;
    for (int a = 0; a < v->axes && a < 16; a++) {
        const double y = 300 * k + a * 36 * k;
        char label[32];
        snprintf(label, sizeof label, "axis %d", a);
        cairo_set_source_rgb(cr, a == v->picked ? 0.2 : 0.8, a == v->picked ? 0.85 : 0.84,
                             a == v->picked ? 0.3 : 0.88);
        text(cr, 60 * k, y + 0.8 * bh, 20 * k, a == v->picked, -1, label);
        cairo_set_source_rgb(cr, 0.25, 0.28, 0.32);
        cairo_rectangle(cr, x0, y, x1 - x0, bh);
        cairo_fill(cr);
#define AXIS_X(r) (x0 + ((r) + 32768.0) / 65535.0 * (x1 - x0))
        if (v->lo && v->hi && v->hi[a] >= v->lo[a]) {
            cairo_set_source_rgb(cr, 0.2, 0.55, 0.8);
            cairo_rectangle(cr, AXIS_X(v->lo[a]), y, AXIS_X(v->hi[a]) - AXIS_X(v->lo[a]), bh);
            cairo_fill(cr);
        }
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_rectangle(cr, AXIS_X(v->raw[a]) - 2 * k, y - 3 * k, 4 * k, bh + 6 * k);
        cairo_fill(cr);
#undef AXIS_X
    }
    if (v->axes == 0) {
        cairo_set_source_rgb(cr, 0.95, 0.3, 0.25);
        text(cr, 60 * k, 320 * k, 22 * k, true, -1,
             "No joystick: plug one in (it is opened when SDL sees it).");
    }
    cairo_set_source_rgb(cr, 0.75, 0.78, 0.8);
    text(cr, 60 * k, p->height - 40 * k, 18 * k, false, -1,
         "Enter: next step     Backspace: this step again     Esc: cancel (nothing is written)");
    screen_end(cr, s);
}

int fly_screen_figure(fly_picture *p, fly_figure_draw draw, const void *ctx,
                      const char *const *lines, int n, char *msg, size_t msg_size)
{
    const double k = scale_of(p);
    if (n > 7) n = 7;
    const int band = (int)(30 * k + 28 * k * n);
    const int fig_h = p->height - band;
    cairo_surface_t *s = cairo_image_surface_create_for_data(p->px, CAIRO_FORMAT_ARGB32, p->width,
                                                             p->height, p->stride);
    cairo_t *cr = cairo_create(s);
    /* The figure needs about 1200 x 560 pixels for its ten panels: a smaller window gets it
     * drawn at that size and scaled down. */
    const double up = fmax(1.0, fmax(1200.0 / p->width, 560.0 / fmax(fig_h, 1)));
    int rc = -1;
    if (fig_h >= 100) {
        const int fw = (int)ceil(up * p->width), fh = (int)ceil(up * fig_h);
        cairo_surface_t *fig = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, fw, fh);
        if (cairo_surface_status(fig) == CAIRO_STATUS_SUCCESS) {
            cairo_surface_flush(fig);
            rc = draw(ctx, fw, fh, cairo_image_surface_get_data(fig),
                      cairo_image_surface_get_stride(fig), msg, msg_size);
            cairo_surface_mark_dirty(fig);
            if (rc == 0) {
                cairo_save(cr);
                cairo_scale(cr, 1.0 / up, 1.0 / up);
                cairo_set_source_surface(cr, fig, 0, 0);
                cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
                cairo_rectangle(cr, 0, 0, fw, fh);
                cairo_fill(cr);
                cairo_restore(cr);
            }
        }
        cairo_surface_destroy(fig);
    }
    if (rc) {
        cairo_set_source_rgb(cr, 0.07, 0.09, 0.12);
        cairo_rectangle(cr, 0, 0, p->width, fig_h);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 1, 1, 1);
        text(cr, 0.5 * p->width, 0.4 * fig_h, 24 * k, false, 0,
             rc && msg[0] ? msg : "No figure: the run has no flight after the failure");
    }
    cairo_set_source_rgb(cr, 0.07, 0.09, 0.12);
    cairo_rectangle(cr, 0, fig_h, p->width, band);
    cairo_fill(cr);
    for (int i = 0; i < n; i++) {
        if (i == 0)
            cairo_set_source_rgb(cr, 1, 1, 1);
        else if (i == n - 1)
            cairo_set_source_rgb(cr, 0.2, 0.8, 1.0);
        else
            cairo_set_source_rgb(cr, 0.85, 0.88, 0.9);
        text(cr, 30 * k, fig_h + 28 * k * (i + 1), (i == 0 ? 21 : 18) * k, i == 0, -1, lines[i]);
    }
    cairo_destroy(cr);
    cairo_surface_flush(s);
    cairo_surface_destroy(s);
    return rc;
}
