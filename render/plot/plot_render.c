/* plot_render.c: draws a laid-out figure on a cairo context.
 *
 * Per panel: grid, fills, reference lines, series, frame and ticks, labels; then the placed
 * texts (reference-line labels, the legend, annotations), each placed where it covers the
 * fewest data samples and no other placed text. Every text drawn is also recorded for the SVG
 * text layer.
 */
#include "render/plot/plot_internal.h"

#include "sim/model/units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OCCUPIED_MAX 256

typedef struct render_ctx {
    plot_figure *fig;
    cairo_t *cr;
    plot_text_layer *tl;
    plot_metrics m;
    /* Per panel: data samples in pixels (for placement scores) and placed text boxes. */
    double *samples; /* x, y pairs */
    size_t sample_count, sample_cap;
    plot_rect occupied[OCCUPIED_MAX];
    int occupied_count;
} render_ctx;

/* ---- Small helpers -------------------------------------------------------------------------- */

static void set_color(cairo_t *cr, plot_color c)
{
    cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

static void set_dash(cairo_t *cr, plot_dash dash, double lw)
{
    double s = lw > 1.5 ? lw / 1.5 : 1.0;
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    switch (dash) {
    case PLOT_DASH_SOLID:
        cairo_set_dash(cr, NULL, 0, 0.0);
        break;
    case PLOT_DASH_DASHED: {
        double d[] = {7.0 * s, 4.0 * s};
        cairo_set_dash(cr, d, 2, 0.0);
        break;
    }
    case PLOT_DASH_DOTTED: {
        double d[] = {0.01, 2.6 * lw};
        cairo_set_dash(cr, d, 2, 0.0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        break;
    }
    case PLOT_DASH_DASHDOT: {
        double d[] = {8.0 * s, 3.0 * s, 1.6 * s, 3.0 * s};
        cairo_set_dash(cr, d, 4, 0.0);
        break;
    }
    case PLOT_DASH_LONGDASH: {
        double d[] = {14.0 * s, 5.0 * s};
        cairo_set_dash(cr, d, 2, 0.0);
        break;
    }
    case PLOT_DASH_COUNT:
        break;
    }
}

static void to_px(const plot_panel *p, double x, double y, double *px, double *py)
{
    *px = p->area.x + (x - p->x.lo) / (p->x.hi - p->x.lo) * p->area.w;
    *py = p->area.y + p->area.h - (y - p->y.lo) / (p->y.hi - p->y.lo) * p->area.h;
}

static bool rect_overlap(plot_rect a, plot_rect b)
{
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

static bool rect_inside(plot_rect in, plot_rect out)
{
    return in.x >= out.x && in.y >= out.y && in.x + in.w <= out.x + out.w &&
           in.y + in.h <= out.y + out.h;
}

static void occupy(render_ctx *rc, plot_rect r)
{
    if (rc->occupied_count < OCCUPIED_MAX) rc->occupied[rc->occupied_count++] = r;
}

static void add_sample(render_ctx *rc, double x, double y)
{
    if (rc->sample_count == rc->sample_cap) {
        size_t cap = rc->sample_cap ? 2 * rc->sample_cap : 1024;
        if (cap > 400000) return; /* enough for a score */
        double *s = realloc(rc->samples, 2 * cap * sizeof *s);
        if (!s) return; /* a worse placement, not an error */
        rc->samples = s;
        rc->sample_cap = cap;
    }
    rc->samples[2 * rc->sample_count] = x;
    rc->samples[2 * rc->sample_count + 1] = y;
    rc->sample_count++;
}

/* Samples along a segment every few pixels. */
static void sample_segment(render_ctx *rc, double x0, double y0, double x1, double y1)
{
    double len = hypot(x1 - x0, y1 - y0);
    int n = (int)(len / 4.0);
    if (n > 2000) n = 2000;
    for (int i = 0; i <= n; i++) {
        double t = n ? (double)i / n : 0.0;
        add_sample(rc, x0 + t * (x1 - x0), y0 + t * (y1 - y0));
    }
}

static double score_rect(const render_ctx *rc, plot_rect r, plot_rect area)
{
    double score = 0.0;
    if (!rect_inside(r, area)) score += 1e6;
    for (int i = 0; i < rc->occupied_count; i++)
        if (rect_overlap(r, rc->occupied[i])) score += 1e4;
    for (size_t i = 0; i < rc->sample_count; i++) {
        double x = rc->samples[2 * i], y = rc->samples[2 * i + 1];
        if (x >= r.x && x <= r.x + r.w && y >= r.y && y <= r.y + r.h) score += 1.0;
    }
    return score;
}

static void record_text(render_ctx *rc, const char *markup, double x, double y, plot_font font,
                        double rotate_deg)
{
    plot_text_layer *tl = rc->tl;
    if (!tl || tl->failed) return;
    if (tl->count == tl->cap) {
        size_t cap = tl->cap ? 2 * tl->cap : 64;
        plot_text_record *items = realloc(tl->items, cap * sizeof *items);
        if (!items) {
            tl->failed = true;
            return;
        }
        tl->items = items;
        tl->cap = cap;
    }
    size_t n = strlen(markup) + 1;
    char *plain = malloc(n);
    if (!plain) {
        tl->failed = true;
        return;
    }
    plot_text_plain(markup, plain, n);
    tl->items[tl->count++] = (plot_text_record){x, y, font.size, rotate_deg, font.bold, plain};
}

/* Draws text with its baseline start at (x, y) and records it. */
static void text_at(render_ctx *rc, const char *markup, double x, double y, plot_font font,
                    plot_color color)
{
    set_color(rc->cr, color);
    plot_text_draw(rc->cr, markup, x, y, font);
    record_text(rc, markup, x, y, font, 0.0);
}

static void box_at(cairo_t *cr, plot_rect r, double alpha)
{
    cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, alpha);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_fill(cr);
}

static void marker_path(cairo_t *cr, plot_marker mk, double x, double y, double size)
{
    double r = 0.5 * size;
    switch (mk) {
    case PLOT_MARKER_CIRCLE:
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, r, 0.0, 2.0 * UNITS_PI);
        cairo_close_path(cr);
        break;
    case PLOT_MARKER_SQUARE:
        cairo_rectangle(cr, x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r);
        break;
    case PLOT_MARKER_TRIANGLE:
        cairo_move_to(cr, x, y - 1.1 * r);
        cairo_line_to(cr, x + 0.98 * r, y + 0.6 * r);
        cairo_line_to(cr, x - 0.98 * r, y + 0.6 * r);
        cairo_close_path(cr);
        break;
    case PLOT_MARKER_DIAMOND:
        cairo_move_to(cr, x, y - 1.15 * r);
        cairo_line_to(cr, x + 0.85 * r, y);
        cairo_line_to(cr, x, y + 1.15 * r);
        cairo_line_to(cr, x - 0.85 * r, y);
        cairo_close_path(cr);
        break;
    case PLOT_MARKER_CROSS:
        cairo_move_to(cr, x - 0.8 * r, y - 0.8 * r);
        cairo_line_to(cr, x + 0.8 * r, y + 0.8 * r);
        cairo_move_to(cr, x + 0.8 * r, y - 0.8 * r);
        cairo_line_to(cr, x - 0.8 * r, y + 0.8 * r);
        break;
    case PLOT_MARKER_PLUS:
        cairo_move_to(cr, x - r, y);
        cairo_line_to(cr, x + r, y);
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x, y + r);
        break;
    case PLOT_MARKER_NONE:
    case PLOT_MARKER_COUNT:
        break;
    }
}

static void draw_marker(cairo_t *cr, const plot_series_def *s, double x, double y)
{
    if (s->marker == PLOT_MARKER_NONE || s->marker_size_px <= 0.0) return;
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0.0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    marker_path(cr, s->marker, x, y, s->marker_size_px);
    double lw = s->marker_size_px * 0.16 < 1.2 ? 1.2 : s->marker_size_px * 0.16;
    if (s->marker == PLOT_MARKER_CROSS || s->marker == PLOT_MARKER_PLUS) {
        cairo_set_line_width(cr, lw * 1.3);
        set_color(cr, s->color);
        cairo_stroke(cr);
    } else if (s->marker_open) {
        cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
        cairo_fill_preserve(cr);
        cairo_set_line_width(cr, lw);
        set_color(cr, s->color);
        cairo_stroke(cr);
    } else {
        set_color(cr, s->color);
        cairo_fill(cr);
    }
    cairo_restore(cr);
}

static void hatch_rect(cairo_t *cr, plot_rect r, plot_color c)
{
    cairo_save(cr);
    set_color(cr, c);
    cairo_set_line_width(cr, 1.0);
    cairo_set_dash(cr, NULL, 0, 0.0);
    double span = r.w + r.h;
    for (double d = 0.0; d <= span; d += 9.0) {
        cairo_move_to(cr, r.x + d, r.y);
        cairo_line_to(cr, r.x + d - r.h, r.y + r.h);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* ---- Panel items ---------------------------------------------------------------------------- */

static void clip_area(cairo_t *cr, const plot_panel *p, double grow)
{
    cairo_rectangle(cr, p->area.x - grow, p->area.y - grow, p->area.w + 2.0 * grow,
                    p->area.h + 2.0 * grow);
    cairo_clip(cr);
}

static void draw_grid(render_ctx *rc, const plot_panel *p)
{
    cairo_t *cr = rc->cr;
    if (!p->def.grid) return;
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.86, 0.86, 0.86);
    cairo_set_line_width(cr, 0.9);
    cairo_set_dash(cr, NULL, 0, 0.0);
    for (int i = 0; i < p->x.ticks.count; i++) {
        double px, py;
        to_px(p, p->x.ticks.value[i], p->y.lo, &px, &py);
        cairo_move_to(cr, px, p->area.y);
        cairo_line_to(cr, px, p->area.y + p->area.h);
    }
    for (int i = 0; i < p->y.ticks.count; i++) {
        double px, py;
        to_px(p, p->x.lo, p->y.ticks.value[i], &px, &py);
        cairo_move_to(cr, p->area.x, py);
        cairo_line_to(cr, p->area.x + p->area.w, py);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

static void draw_fill(render_ctx *rc, const plot_panel *p, const plot_item *it)
{
    cairo_t *cr = rc->cr;
    cairo_save(cr);
    clip_area(cr, p, 0.0);
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (size_t k = 0; k < it->count; k++) {
        double px, py;
        to_px(p, it->x[k], it->y[k], &px, &py);
        if (k == 0)
            cairo_move_to(cr, px, py);
        else
            cairo_line_to(cr, px, py);
        x0 = fmin(x0, px);
        y0 = fmin(y0, py);
        x1 = fmax(x1, px);
        y1 = fmax(y1, py);
    }
    cairo_close_path(cr);
    set_color(cr, it->fill.color);
    cairo_fill_preserve(cr);
    if (it->fill.hatch) {
        cairo_save(cr);
        cairo_clip_preserve(cr);
        hatch_rect(cr, (plot_rect){x0, y0, x1 - x0, y1 - y0}, it->fill.edge_color);
        cairo_restore(cr);
    }
    if (it->fill.edge_width_px > 0.0) {
        set_color(cr, it->fill.edge_color);
        cairo_set_line_width(cr, it->fill.edge_width_px);
        set_dash(cr, it->fill.edge_dash, it->fill.edge_width_px);
        cairo_stroke(cr);
    } else {
        cairo_new_path(cr);
    }
    cairo_restore(cr);
    /* The edge is data that a legend should not cover. */
    for (size_t k = 0; k < it->count; k++) {
        double ax, ay, bx, by;
        to_px(p, it->x[k], it->y[k], &ax, &ay);
        to_px(p, it->x[(k + 1) % it->count], it->y[(k + 1) % it->count], &bx, &by);
        sample_segment(rc, ax, ay, bx, by);
    }
}

static void draw_refline(render_ctx *rc, const plot_panel *p, const plot_item *it)
{
    cairo_t *cr = rc->cr;
    cairo_save(cr);
    clip_area(cr, p, 0.0);
    double px, py;
    if (it->ref.orient == PLOT_HORIZONTAL) {
        to_px(p, p->x.lo, it->ref.value, &px, &py);
        cairo_move_to(cr, p->area.x, py);
        cairo_line_to(cr, p->area.x + p->area.w, py);
    } else {
        to_px(p, it->ref.value, p->y.lo, &px, &py);
        cairo_move_to(cr, px, p->area.y);
        cairo_line_to(cr, px, p->area.y + p->area.h);
    }
    set_color(cr, it->ref.color);
    cairo_set_line_width(cr, it->ref.line_width_px);
    set_dash(cr, it->ref.dash, it->ref.line_width_px);
    cairo_stroke(cr);
    cairo_restore(cr);
}

static void draw_series(render_ctx *rc, const plot_panel *p, const plot_item *it)
{
    cairo_t *cr = rc->cr;
    const plot_series_def *s = &it->series;
    if (s->line_width_px > 0.0) {
        cairo_save(cr);
        clip_area(cr, p, 1.0);
        bool pen = false;
        double lx = 0.0, ly = 0.0;
        for (size_t k = 0; k < it->count; k++) {
            if (!isfinite(it->x[k]) || !isfinite(it->y[k])) {
                pen = false;
                continue;
            }
            double px, py;
            to_px(p, it->x[k], it->y[k], &px, &py);
            if (pen) {
                cairo_line_to(cr, px, py);
                sample_segment(rc, lx, ly, px, py);
            } else {
                cairo_move_to(cr, px, py);
                add_sample(rc, px, py);
            }
            pen = true;
            lx = px;
            ly = py;
        }
        set_color(cr, s->color);
        cairo_set_line_width(cr, s->line_width_px);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        set_dash(cr, s->dash, s->line_width_px);
        cairo_stroke(cr);
        cairo_restore(cr);
    }
    if (s->marker != PLOT_MARKER_NONE) {
        cairo_save(cr);
        clip_area(cr, p, 0.6 * s->marker_size_px + 2.0);
        size_t every = s->marker_every > 1 ? s->marker_every : 1;
        for (size_t k = 0; k < it->count; k += every) {
            if (!isfinite(it->x[k]) || !isfinite(it->y[k])) continue;
            double px, py;
            to_px(p, it->x[k], it->y[k], &px, &py);
            draw_marker(cr, s, px, py);
            double r = 0.5 * s->marker_size_px;
            add_sample(rc, px, py);
            add_sample(rc, px - r, py - r);
            add_sample(rc, px + r, py - r);
            add_sample(rc, px - r, py + r);
            add_sample(rc, px + r, py + r);
        }
        cairo_restore(cr);
    }
}

/* ---- Axes ----------------------------------------------------------------------------------- */

/* A tick label with a typographic minus sign (U+2212) instead of the hyphen. */
const char *plot_tick_label(double v, int decimals, char *buf, size_t size)
{
    char tmp[40]; /* a tick label is at most about 20 characters */
    plot_format_tick(v, decimals, tmp, sizeof tmp);
    if (tmp[0] == '-')
        snprintf(buf, size, "\u2212%s", tmp + 1);
    else
        snprintf(buf, size, "%s", tmp);
    return buf;
}

static void draw_axes(render_ctx *rc, const plot_panel *p)
{
    cairo_t *cr = rc->cr;
    const plot_metrics *m = &rc->m;
    const plot_color ink = {0.1, 0.1, 0.1, 1.0};
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0.0);
    set_color(cr, ink);
    cairo_set_line_width(cr, 1.2);
    cairo_rectangle(cr, p->area.x, p->area.y, p->area.w, p->area.h);
    cairo_stroke(cr);

    double a, d;
    plot_text_vmetrics(cr, m->tick, &a, &d);
    char buf[64];
    cairo_set_line_width(cr, 1.1);
    for (int i = 0; i < p->x.ticks.count; i++) {
        double px, py;
        to_px(p, p->x.ticks.value[i], p->y.lo, &px, &py);
        double yb = p->area.y + p->area.h;
        cairo_move_to(cr, px, yb);
        cairo_line_to(cr, px, yb + (p->show_x_ticks ? m->tick_len : 0.6 * m->tick_len));
        cairo_stroke(cr);
        if (!p->show_x_ticks || p->def.x.hide_tick_labels) continue;
        plot_tick_label(p->x.ticks.value[i], p->x.ticks.decimals, buf, sizeof buf);
        double w = plot_text_width(cr, buf, m->tick);
        text_at(rc, buf, px - 0.5 * w, yb + m->tick_len + m->gap + a, m->tick, ink);
    }
    for (int i = 0; i < p->y.ticks.count; i++) {
        double px, py;
        to_px(p, p->x.lo, p->y.ticks.value[i], &px, &py);
        set_color(cr, ink);
        cairo_move_to(cr, p->area.x, py);
        cairo_line_to(cr, p->area.x - m->tick_len, py);
        cairo_stroke(cr);
        if (p->def.y.hide_tick_labels) continue;
        plot_tick_label(p->y.ticks.value[i], p->y.ticks.decimals, buf, sizeof buf);
        double w = plot_text_width(cr, buf, m->tick);
        text_at(rc, buf, p->area.x - m->tick_len - m->gap - w, py + 0.5 * (a - d), m->tick, ink);
    }

    double la, ld;
    plot_text_vmetrics(cr, m->label, &la, &ld);
    /* An axis label longer than its side shrinks to fit (down to 70 %). */
    plot_font xf = m->label, yf = m->label;
    if (p->def.x.label) {
        double w = plot_text_width(cr, p->def.x.label, xf);
        if (w > p->area.w) xf.size *= fmax(0.7, p->area.w / w);
    }
    if (p->def.y.label) {
        double w = plot_text_width(cr, p->def.y.label, yf);
        if (w > p->area.h) yf.size *= fmax(0.7, p->area.h / w);
    }
    if (p->def.x.label && p->show_x_ticks) {
        double w = plot_text_width(cr, p->def.x.label, xf);
        double y = p->area.y + p->area.h + m->tick_len + m->gap;
        if (!p->def.x.hide_tick_labels) y += m->line_h;
        y += 1.2 * m->gap + la;
        text_at(rc, p->def.x.label, p->area.x + 0.5 * (p->area.w - w), y, xf, ink);
    }
    if (p->def.y.label) {
        double w = plot_text_width(cr, p->def.y.label, yf);
        double x = p->ylabel_x, y = p->area.y + 0.5 * (p->area.h + w);
        cairo_save(cr);
        cairo_translate(cr, x, y);
        cairo_rotate(cr, -0.5 * UNITS_PI);
        set_color(cr, ink);
        plot_text_draw(cr, p->def.y.label, 0.0, 0.0, yf);
        cairo_restore(cr);
        record_text(rc, p->def.y.label, x, y, yf, -90.0);
    }
    if (p->def.title) {
        double ta, td;
        plot_text_vmetrics(cr, m->title, &ta, &td);
        double w = plot_text_width(cr, p->def.title, m->title);
        text_at(rc, p->def.title, p->area.x + 0.5 * (p->area.w - w), p->area.y - 0.5 * m->f - td,
                m->title, ink);
    }
    cairo_restore(cr);
}

/* ---- Placed texts --------------------------------------------------------------------------- */

static void draw_refline_label(render_ctx *rc, const plot_panel *p, const plot_item *it)
{
    if (!it->label) return;
    cairo_t *cr = rc->cr;
    const plot_metrics *m = &rc->m;
    plot_font font = {0.85 * m->f, false};
    double a, d, w = plot_text_width(cr, it->label, font);
    plot_text_vmetrics(cr, font, &a, &d);
    const double inset = 0.35 * m->f, pad = 0.15 * m->f, gap = 0.3 * m->f;
    const plot_rect A = p->area;
    double px, py;
    /* Candidate baseline starts, first that is free and inside wins. */
    double cx[12], cy[12];
    int nc = 0;
    if (it->ref.orient == PLOT_HORIZONTAL) {
        to_px(p, p->x.lo, it->ref.value, &px, &py);
        if (py < A.y - 0.5 || py > A.y + A.h + 0.5) return;
        double above = py - gap - d, below = py + gap + a;
        double xs[3] = {A.x + A.w - inset - w, A.x + inset, A.x + 0.5 * (A.w - w)};
        for (int k = 0; k < 3; k++) {
            cx[nc] = xs[k];
            cy[nc++] = above;
            cx[nc] = xs[k];
            cy[nc++] = below;
        }
    } else {
        to_px(p, it->ref.value, p->y.lo, &px, &py);
        if (px < A.x - 0.5 || px > A.x + A.w + 0.5) return;
        double right = px + gap, left = px - gap - w;
        for (int k = 0; k < 5; k++) {
            double y = A.y + inset + a + k * 1.25 * (a + d);
            cx[nc] = right;
            cy[nc++] = y;
            cx[nc] = left;
            cy[nc++] = y;
        }
    }
    /* The candidate that covers the fewest data and no other label; ties to the first. */
    int pick = 0;
    double best = INFINITY;
    for (int k = 0; k < nc; k++) {
        plot_rect r = {cx[k] - pad, cy[k] - a - pad, w + 2 * pad, a + d + 2 * pad};
        double sc = score_rect(rc, r, A) + 0.5 * k;
        if (sc < best) {
            best = sc;
            pick = k;
        }
    }
    plot_rect r = {cx[pick] - pad, cy[pick] - a - pad, w + 2 * pad, a + d + 2 * pad};
    box_at(cr, r, 0.8);
    text_at(rc, it->label, cx[pick], cy[pick], font, it->ref.color);
    occupy(rc, r);
}

typedef struct legend_box {
    plot_rect r;
    double label_w;
    size_t n;
} legend_box;

/* A series' look over w pixels from (x, ymid): its line and a marker in the middle. */
static void line_swatch(cairo_t *cr, const plot_series_def *s, double x, double ymid, double w)
{
    if (s->line_width_px > 0.0) {
        cairo_save(cr);
        cairo_move_to(cr, x, ymid);
        cairo_line_to(cr, x + w, ymid);
        set_color(cr, s->color);
        cairo_set_line_width(cr, s->line_width_px);
        set_dash(cr, s->dash, s->line_width_px);
        cairo_stroke(cr);
        cairo_restore(cr);
    }
    draw_marker(cr, s, x + 0.5 * w, ymid);
}

static void legend_swatch(render_ctx *rc, const plot_item *it, double x, double ymid)
{
    cairo_t *cr = rc->cr;
    const plot_metrics *m = &rc->m;
    double w = m->legend_swatch_w;
    bool fill = it->kind == PLOT_ITEM_FILL || (it->kind == PLOT_ITEM_LEGEND && it->legend_fill);
    cairo_save(cr);
    if (fill) {
        plot_rect r = {x, ymid - 0.32 * m->legend_line_h, w, 0.64 * m->legend_line_h};
        cairo_rectangle(cr, r.x, r.y, r.w, r.h);
        set_color(cr, it->fill.color);
        cairo_fill_preserve(cr);
        if (it->fill.hatch) {
            cairo_save(cr);
            cairo_clip_preserve(cr);
            hatch_rect(cr, r, it->fill.edge_color);
            cairo_restore(cr);
        }
        if (it->fill.edge_width_px > 0.0) {
            set_color(cr, it->fill.edge_color);
            cairo_set_line_width(cr, it->fill.edge_width_px);
            set_dash(cr, it->fill.edge_dash, it->fill.edge_width_px);
            cairo_stroke(cr);
        } else {
            cairo_new_path(cr);
        }
    } else {
        line_swatch(cr, &it->series, x, ymid, w);
    }
    cairo_restore(cr);
}

static void legend_entry(render_ctx *rc, const plot_item *it, double x, double top)
{
    const plot_metrics *m = &rc->m;
    double a, d;
    plot_text_vmetrics(rc->cr, m->legend, &a, &d);
    double ymid = top + 0.5 * m->legend_line_h;
    legend_swatch(rc, it, x, ymid);
    const plot_color ink = {0.1, 0.1, 0.1, 1.0};
    text_at(rc, it->label, x + m->legend_swatch_w + 0.5 * m->f, ymid + 0.5 * (a - d), m->legend,
            ink);
}

static bool panel_legend_size(render_ctx *rc, const plot_panel *p, legend_box *lb)
{
    const plot_metrics *m = &rc->m;
    lb->n = 0;
    lb->label_w = 0.0;
    for (size_t i = 0; i < p->count; i++) {
        if (!plot_item_in_legend(&p->items[i])) continue;
        double w = plot_text_width(rc->cr, p->items[i].label, m->legend);
        if (w > lb->label_w) lb->label_w = w;
        lb->n++;
    }
    if (lb->n == 0) return false;
    double pad = 0.5 * m->f;
    lb->r.w = 2 * pad + m->legend_swatch_w + 0.5 * m->f + lb->label_w;
    lb->r.h = 2 * pad + lb->n * m->legend_line_h;
    return true;
}

static void place_legend(render_ctx *rc, const plot_panel *p, legend_box *lb)
{
    const double inset = 0.5 * rc->m.f;
    const plot_rect A = p->area;
    plot_rect c[4] = {
        {A.x + A.w - inset - lb->r.w, A.y + inset, lb->r.w, lb->r.h}, /* upper right */
        {A.x + inset, A.y + inset, lb->r.w, lb->r.h},                 /* upper left */
        {A.x + A.w - inset - lb->r.w, A.y + A.h - inset - lb->r.h, lb->r.w, lb->r.h},
        {A.x + inset, A.y + A.h - inset - lb->r.h, lb->r.w, lb->r.h},
    };
    int pick = 0;
    switch (p->def.legend) {
    case PLOT_LEGEND_UPPER_RIGHT:
        pick = 0;
        break;
    case PLOT_LEGEND_UPPER_LEFT:
        pick = 1;
        break;
    case PLOT_LEGEND_LOWER_RIGHT:
        pick = 2;
        break;
    case PLOT_LEGEND_LOWER_LEFT:
        pick = 3;
        break;
    default: {
        double best = INFINITY;
        for (int i = 0; i < 4; i++) {
            double s = score_rect(rc, c[i], A);
            if (s < best) {
                best = s;
                pick = i;
            }
        }
    }
    }
    lb->r = c[pick];
}

static void draw_legend(render_ctx *rc, const plot_panel *p, const legend_box *lb)
{
    cairo_t *cr = rc->cr;
    const plot_metrics *m = &rc->m;
    cairo_save(cr);
    cairo_rectangle(cr, lb->r.x, lb->r.y, lb->r.w, lb->r.h);
    cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.92);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1.0);
    cairo_set_dash(cr, NULL, 0, 0.0);
    cairo_stroke(cr);
    cairo_restore(cr);
    double pad = 0.5 * m->f, top = lb->r.y + pad;
    for (size_t i = 0; i < p->count; i++) {
        const plot_item *it = &p->items[i];
        if (!plot_item_in_legend(it)) continue;
        legend_entry(rc, it, lb->r.x + pad, top);
        top += m->legend_line_h;
    }
}

static void anchor_positions(double px, double py, double w, double a, double d, double o,
                             double *bx, double *by)
{
    double od = 0.7071 * o;
    const double x[9] = {px + od,    px - od - w,  px + od,      px - od - w, px + o,
                         px - o - w, px - 0.5 * w, px - 0.5 * w, px - 0.5 * w};
    const double y[9] = {py - od - d, py - od - d,        py + od + a,
                         py + od + a, py + 0.5 * (a - d), py + 0.5 * (a - d),
                         py - o - d,  py + o + a,         py + 0.5 * (a - d)};
    for (int i = 0; i < 9; i++) {
        bx[i] = x[i];
        by[i] = y[i];
    }
}

static void draw_annotation(render_ctx *rc, const plot_panel *p, const plot_item *it)
{
    cairo_t *cr = rc->cr;
    const plot_text_def *t = &it->text;
    plot_font font = {t->size_scale * rc->m.f, false};
    double a, d, w = plot_text_width(cr, it->label, font);
    plot_text_vmetrics(cr, font, &a, &d);
    double px, py;
    to_px(p, t->x, t->y, &px, &py);
    if (px < p->area.x - 0.5 || px > p->area.x + p->area.w + 0.5 || py < p->area.y - 0.5 ||
        py > p->area.y + p->area.h + 0.5)
        return; /* the point is outside a fixed range */
    double pad = 0.15 * rc->m.f;
    /* Baseline starts for NE, NW, SE, SW, E, W, N, S, CENTER at offset o. */
    double bx[9], by[9];
    int pick = 0;
    double o = t->offset_px;
    bool far = false;
    if (t->anchor == PLOT_ANCHOR_AUTO) {
        /* The eight sides near the point, then farther out (with a leader line). */
        double best = INFINITY;
        for (int ring = 0; ring < 2; ring++) {
            double oo = ring == 0 ? o : 2.8 * o + 0.6 * rc->m.f;
            anchor_positions(px, py, w, a, d, oo, bx, by);
            for (int i = 0; i < 8; i++) {
                plot_rect r = {bx[i] - pad, by[i] - a - pad, w + 2 * pad, a + d + 2 * pad};
                double s = score_rect(rc, r, p->area) + (ring ? 2.0 : 0.0);
                if (s < best) {
                    best = s;
                    pick = i;
                    far = ring == 1;
                }
            }
        }
        if (far) o = 2.8 * o + 0.6 * rc->m.f;
    } else {
        pick = (int)t->anchor - 1;
    }
    anchor_positions(px, py, w, a, d, o, bx, by);
    plot_rect r = {bx[pick] - pad, by[pick] - a - pad, w + 2 * pad, a + d + 2 * pad};
    if (far) {
        /* Leader from the point to the nearest point of the box. */
        double qx = fmin(fmax(px, r.x), r.x + r.w), qy = fmin(fmax(py, r.y), r.y + r.h);
        double dx = qx - px, dy = qy - py, len = hypot(dx, dy);
        double start = 0.35 * rc->m.f;
        if (len > start) {
            cairo_save(cr);
            cairo_set_dash(cr, NULL, 0, 0.0);
            cairo_set_line_width(cr, 0.9);
            cairo_set_source_rgba(cr, 0.35, 0.35, 0.35, 1.0);
            cairo_move_to(cr, px + dx / len * start, py + dy / len * start);
            cairo_line_to(cr, qx, qy);
            cairo_stroke(cr);
            cairo_restore(cr);
        }
    }
    if (t->dot) {
        cairo_save(cr);
        cairo_new_sub_path(cr);
        cairo_arc(cr, px, py, 0.22 * rc->m.f, 0.0, 2.0 * UNITS_PI);
        set_color(cr, t->color);
        cairo_fill(cr);
        cairo_restore(cr);
    }
    if (t->box) box_at(cr, r, 0.8);
    text_at(rc, it->label, bx[pick], by[pick], font, t->color);
    occupy(rc, r);
}

static void draw_panel(render_ctx *rc, plot_panel *p)
{
    rc->sample_count = 0;
    rc->occupied_count = 0;
    draw_grid(rc, p);
    for (size_t i = 0; i < p->count; i++)
        if (p->items[i].kind == PLOT_ITEM_FILL) draw_fill(rc, p, &p->items[i]);
    for (size_t i = 0; i < p->count; i++)
        if (p->items[i].kind == PLOT_ITEM_REFLINE) draw_refline(rc, p, &p->items[i]);
    for (size_t i = 0; i < p->count; i++)
        if (p->items[i].kind == PLOT_ITEM_SERIES) draw_series(rc, p, &p->items[i]);
    draw_axes(rc, p);
    for (size_t i = 0; i < p->count; i++)
        if (p->items[i].kind == PLOT_ITEM_REFLINE) draw_refline_label(rc, p, &p->items[i]);
    /* Annotation points are data the legend should not hide. */
    for (size_t i = 0; i < p->count; i++)
        if (p->items[i].kind == PLOT_ITEM_TEXT) {
            double px, py;
            to_px(p, p->items[i].text.x, p->items[i].text.y, &px, &py);
            for (int k = 0; k < 6; k++) add_sample(rc, px, py);
        }
    legend_box lb;
    bool legend = p->def.legend != PLOT_LEGEND_NONE && p->def.legend != PLOT_LEGEND_FIGURE_TOP &&
                  panel_legend_size(rc, p, &lb);
    if (legend) {
        place_legend(rc, p, &lb);
        occupy(rc, lb.r);
    }
    for (size_t i = 0; i < p->count; i++)
        if (p->items[i].kind == PLOT_ITEM_TEXT) draw_annotation(rc, p, &p->items[i]);
    if (legend) draw_legend(rc, p, &lb);
}

static void draw_figure_legend(render_ctx *rc)
{
    const plot_figure *fig = rc->fig;
    const plot_metrics *m = &rc->m;
    if (fig->legend_row_h <= 0.0) return;
    const plot_item *items[PLOT_FIGURE_LEGEND_MAX];
    size_t n = plot_figure_legend_items(fig, items, PLOT_FIGURE_LEGEND_MAX);
    double width = fig->def.width_px - 2.0 * m->pad;
    size_t i = 0;
    double top = fig->legend_row_top;
    while (i < n) {
        /* One row: as many entries as fit, centred. */
        size_t j = i;
        double row_w = 0.0;
        while (j < n) {
            double w = plot_figure_legend_entry_w(rc->cr, m, items[j]);
            if (j > i && row_w + w > width) break;
            row_w += w;
            j++;
        }
        double x = 0.5 * (fig->def.width_px - row_w + 1.5 * m->f);
        for (size_t k = i; k < j; k++) {
            legend_entry(rc, items[k], x, top);
            x += plot_figure_legend_entry_w(rc->cr, m, items[k]);
        }
        top += m->legend_line_h;
        i = j;
    }
}

/* The table under the panels (plot_table.c laid it out): centred, its header ruled off. */
static void draw_table(render_ctx *rc)
{
    const plot_table *t = rc->fig->table;
    if (!t) return;
    cairo_t *cr = rc->cr;
    const plot_metrics *m = &rc->m;
    const plot_color ink = {0.1, 0.1, 0.1, 1.0}, grey = {0.3, 0.3, 0.3, 1.0};
    const double W = rc->fig->def.width_px;
    double total = t->swatch_w;
    for (int c = 0; c < t->cols; c++) total += t->col_w[c] + (c ? t->col_gap : 0.0);
    const double x0 = fmax(m->pad, 0.5 * (W - total));
    double a, d;
    plot_text_vmetrics(cr, t->font, &a, &d);
    cairo_save(cr);
    cairo_rectangle(cr, 0.0, t->top, W, t->height);
    cairo_clip(cr);
    double y = t->top + 0.6 * m->f;
    for (int r = t->header ? -1 : 0; r < t->rows; r++) {
        const double base = y + 0.5 * t->row_h + 0.5 * (a - d);
        if (r >= 0 && t->swatch)
            line_swatch(cr, &t->swatch[r], x0, y + 0.5 * t->row_h, t->swatch_line_w);
        double x = x0 + t->swatch_w;
        for (int c = 0; c < t->cols; c++) {
            const char *text = r < 0 ? t->header[c] : t->cells[r * t->cols + c];
            const plot_font f = r < 0 ? t->head_font : t->font;
            const double tw = plot_text_width(cr, text, f);
            text_at(rc, text, c == 0 ? x : x + t->col_w[c] - tw, base, f, ink);
            x += t->col_w[c] + t->col_gap;
        }
        y += t->row_h;
        if (r < 0) { /* the rule under the header */
            cairo_save(cr);
            cairo_set_dash(cr, NULL, 0, 0.0);
            cairo_set_line_width(cr, 1.0);
            set_color(cr, grey);
            cairo_move_to(cr, x0, y - 0.12 * t->row_h);
            cairo_line_to(cr, x0 + total, y - 0.12 * t->row_h);
            cairo_stroke(cr);
            cairo_restore(cr);
        }
    }
    if (t->note_count) {
        y += 0.4 * m->f;
        plot_text_vmetrics(cr, t->note_font, &a, &d);
        for (int i = 0; i < t->note_count; i++) {
            text_at(rc, t->note_lines[i], m->pad, y + a, t->note_font, grey);
            y += t->note_h;
        }
    }
    cairo_restore(cr);
}

plot_status plot_render(plot_figure *fig, cairo_t *cr, plot_text_layer *tl, plot_error *err)
{
    render_ctx rc = {.fig = fig, .cr = cr, .tl = tl};
    plot_text_setup(cr);
    plot_metrics_get(fig, cr, &rc.m);
    set_color(cr, fig->def.background);
    cairo_paint(cr);
    if (fig->title) {
        double a, d;
        plot_text_vmetrics(cr, rc.m.fig_title, &a, &d);
        double w = plot_text_width(cr, fig->title, rc.m.fig_title);
        text_at(&rc, fig->title, 0.5 * (fig->def.width_px - w), rc.m.pad + a, rc.m.fig_title,
                (plot_color){0.0, 0.0, 0.0, 1.0});
    }
    draw_figure_legend(&rc);
    for (int i = 0; i < fig->panel_count; i++)
        if (!fig->panels[i].def.hidden) draw_panel(&rc, &fig->panels[i]);
    draw_table(&rc);
    free(rc.samples);
    /* Not sticky: a later write may succeed. */
    if (tl && tl->failed)
        return plot_fail(err, PLOT_ERR_MEMORY, "out of memory recording the text layer");
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        return plot_fail(err, PLOT_ERR_CAIRO, "cairo: %s",
                         cairo_status_to_string(cairo_status(cr)));
    return PLOT_OK;
}

void plot_text_layer_free(plot_text_layer *tl)
{
    for (size_t i = 0; i < tl->count; i++) free(tl->items[i].plain);
    free(tl->items);
    tl->items = NULL;
    tl->count = tl->cap = 0;
}
