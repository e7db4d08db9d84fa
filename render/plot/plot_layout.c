/* plot_layout.c: axis ranges, ticks and the panel rectangles.
 *
 * Margins come from the measured text (tick labels, axis labels, titles), so nothing overlaps
 * whatever the font size; every panel of a grid gets the same plot-area size, and the panels
 * of a column line up. Two passes: ticks depend on the plot-area size, which depends on the
 * width of the tick labels.
 */
#include "render/plot/plot_internal.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void plot_metrics_get(const plot_figure *fig, cairo_t *cr, plot_metrics *m)
{
    double f = fig->def.font_size_px;
    m->f = f;
    m->tick = (plot_font){f, false};
    m->label = (plot_font){f * 1.05, false};
    m->title = (plot_font){f * 1.08, true};
    m->fig_title = (plot_font){f * 1.3, true};
    m->legend = (plot_font){f * 0.95, false};
    m->tick_len = 0.4 * f;
    m->gap = 0.4 * f;
    m->pad = 0.8 * f;
    double a, d;
    plot_text_vmetrics(cr, m->tick, &a, &d);
    m->line_h = a + d;
    plot_text_vmetrics(cr, m->legend, &a, &d);
    m->legend_line_h = 1.35 * (a + d);
    m->legend_swatch_w = 2.4 * f;
}

static double line_height(cairo_t *cr, plot_font font)
{
    double a, d;
    plot_text_vmetrics(cr, font, &a, &d);
    return a + d;
}

/* Data extent of one axis over a panel's items. */
static void extend(double v, double *lo, double *hi)
{
    if (!isfinite(v)) return;
    if (v < *lo) *lo = v;
    if (v > *hi) *hi = v;
}

static void panel_extent(const plot_panel *p, bool x_axis, double *lo, double *hi)
{
    for (size_t i = 0; i < p->count; i++) {
        const plot_item *it = &p->items[i];
        switch (it->kind) {
        case PLOT_ITEM_SERIES:
        case PLOT_ITEM_FILL:
            for (size_t k = 0; k < it->count; k++) {
                /* A point with one NaN coordinate is a gap in both. */
                if (!isfinite(it->x[k]) || !isfinite(it->y[k])) continue;
                extend(x_axis ? it->x[k] : it->y[k], lo, hi);
            }
            break;
        case PLOT_ITEM_REFLINE:
            if (it->ref.in_range && (it->ref.orient == PLOT_VERTICAL) == x_axis)
                extend(it->ref.value, lo, hi);
            break;
        case PLOT_ITEM_TEXT:
            extend(x_axis ? it->text.x : it->text.y, lo, hi);
            break;
        case PLOT_ITEM_LEGEND:
            break;
        }
    }
}

/* The final range and ticks of an axis from its data extent. */
static void axis_resolve(const plot_axis_def *a, double dlo, double dhi, int target,
                         plot_axis_state *out)
{
    if (a->tick_target > 0) target = a->tick_target;
    if (dlo > dhi) { /* no data */
        dlo = 0.0;
        dhi = 1.0;
    }
    double lo = a->fix_min ? a->min : dlo;
    double hi = a->fix_max ? a->max : dhi;
    if (!(lo < hi)) {
        /* A single value, or data entirely beyond a fixed end. */
        double w = fabs(a->fix_min ? lo : hi) * 0.1;
        if (w == 0.0) w = 1.0;
        if (a->fix_min)
            hi = lo + w;
        else if (a->fix_max)
            lo = hi - w;
        else {
            lo -= w;
            hi += w;
        }
    }
    /* A range too narrow for its magnitude (a constant signal at 1e6) is widened. */
    double mag = fmax(fabs(lo), fabs(hi));
    if (hi - lo < 1e-9 * mag) {
        double c = 0.5 * (lo + hi), w = 1e-6 * mag;
        if (!a->fix_min) lo = c - w;
        if (!a->fix_max) hi = c + w;
        if (!(hi - lo >= 1e-9 * mag)) { /* both ends fixed that close: rejected at setup */
            lo = c - w;
            hi = c + w;
        }
    }
    double span = hi - lo;
    /* Padding never crosses zero: data that start at 0 keep their axis at 0. */
    if (!a->fix_min) lo = lo >= 0.0 && lo - a->pad * span < 0.0 ? 0.0 : lo - a->pad * span;
    if (!a->fix_max) hi = hi <= 0.0 && hi + a->pad * span > 0.0 ? 0.0 : hi + a->pad * span;
    plot_ticks t;
    plot_nice_ticks(lo, hi, target, &t);
    if (a->snap) {
        double tol = 1e-9;
        if (!a->fix_min) lo = floor(lo / t.step + tol) * t.step;
        if (!a->fix_max) hi = ceil(hi / t.step - tol) * t.step;
        if (lo == 0.0) lo = 0.0;
        if (hi == 0.0) hi = 0.0;
    }
    out->lo = lo;
    out->hi = hi;
    plot_ticks_with_step(lo, hi, t.step, &out->ticks);
}

static double max_tick_width(cairo_t *cr, const plot_metrics *m, const plot_axis_state *ax)
{
    double w = 0.0;
    char buf[64];
    for (int i = 0; i < ax->ticks.count; i++) {
        plot_tick_label(ax->ticks.value[i], ax->ticks.decimals, buf, sizeof buf);
        double tw = plot_text_width(cr, buf, m->tick);
        if (tw > w) w = tw;
    }
    return w;
}

/* Resolves an axis with fewer ticks until neighbouring labels no longer collide. */
static void axis_fit(cairo_t *cr, const plot_metrics *m, const plot_axis_def *a, double dlo,
                     double dhi, double length_px, bool horizontal, plot_axis_state *out)
{
    double per = horizontal ? 6.5 * m->f : 3.2 * m->f;
    int target = (int)floor(length_px / per);
    if (target < 2) target = 2;
    if (target > (horizontal ? 10 : 8)) target = horizontal ? 10 : 8;
    for (;;) {
        axis_resolve(a, dlo, dhi, target, out);
        if (a->tick_target > 0 || target <= 2 || out->ticks.count < 2) return;
        double spacing = out->ticks.step / (out->hi - out->lo) * length_px;
        double need = horizontal ? max_tick_width(cr, m, out) + 1.2 * m->f : 2.0 * m->line_h;
        if (spacing >= need) return;
        target--;
    }
}

size_t plot_figure_legend_items(const plot_figure *fig, const plot_item **out, size_t max)
{
    size_t n = 0;
    for (int pi = 0; pi < fig->panel_count; pi++) {
        const plot_panel *p = &fig->panels[pi];
        if (p->def.legend != PLOT_LEGEND_FIGURE_TOP || p->def.hidden) continue;
        for (size_t i = 0; i < p->count && n < max; i++) {
            const plot_item *it = &p->items[i];
            if (!plot_item_in_legend(it)) continue;
            bool seen = false; /* entries with the same label appear once */
            for (size_t k = 0; k < n && !seen; k++) seen = strcmp(out[k]->label, it->label) == 0;
            if (!seen) out[n++] = it;
        }
    }
    return n;
}

double plot_figure_legend_entry_w(cairo_t *cr, const plot_metrics *m, const plot_item *it)
{
    return m->legend_swatch_w + 0.5 * m->f + plot_text_width(cr, it->label, m->legend) + 1.5 * m->f;
}

/* Height of the figure-level legend row(s) for a given width. */
static double figure_legend_height(const plot_figure *fig, cairo_t *cr, const plot_metrics *m,
                                   double width)
{
    const plot_item *items[PLOT_FIGURE_LEGEND_MAX];
    size_t n = plot_figure_legend_items(fig, items, PLOT_FIGURE_LEGEND_MAX);
    double x = 0.0;
    int rows = 0;
    for (size_t i = 0; i < n; i++) {
        double w = plot_figure_legend_entry_w(cr, m, items[i]);
        if (rows == 0 || x + w > width) {
            rows++;
            x = 0.0;
        }
        x += w;
    }
    return rows * m->legend_line_h;
}

static plot_status layout_pass(plot_figure *fig, cairo_t *cr, const plot_metrics *m,
                               bool first_pass, plot_error *err)
{
    const int rows = fig->def.rows, cols = fig->def.cols;
    const double W = fig->def.width_px, H = fig->def.height_px;
    plot_panel *P = fig->panels;

    /* Which panels show x tick labels: with share_x, the lowest visible one of a column. */
    for (int c = 0; c < cols; c++) {
        int lowest = -1;
        for (int r = 0; r < rows; r++)
            if (!P[r * cols + c].def.hidden) lowest = r;
        for (int r = 0; r < rows; r++)
            P[r * cols + c].show_x_ticks = !fig->def.share_x || r == lowest;
    }

    /* Ranges and ticks from the current (or estimated) plot-area size. */
    for (int c = 0; c < cols; c++) {
        double sxlo = INFINITY, sxhi = -INFINITY;
        if (fig->def.share_x)
            for (int r = 0; r < rows; r++)
                if (!P[r * cols + c].def.hidden) panel_extent(&P[r * cols + c], true, &sxlo, &sxhi);
        for (int r = 0; r < rows; r++) {
            plot_panel *p = &P[r * cols + c];
            double aw = first_pass ? W / cols * 0.75 : p->area.w;
            double ah = first_pass ? H / rows * 0.6 : p->area.h;
            double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
            panel_extent(p, true, &xlo, &xhi);
            panel_extent(p, false, &ylo, &yhi);
            if (fig->def.share_x) {
                const plot_axis_def *xa = &P[c].def.x; /* the top panel governs */
                axis_fit(cr, m, xa, sxlo, sxhi, aw, true, &p->x);
            } else {
                axis_fit(cr, m, &p->def.x, xlo, xhi, aw, true, &p->x);
            }
            axis_fit(cr, m, &p->def.y, ylo, yhi, ah, false, &p->y);
        }
    }

    /* Decorations around each plot area. */
    const double label_h = line_height(cr, m->label);
    const double title_h = line_height(cr, m->title);
    double left[16] = {0}, right[16] = {0}, top[16] = {0}, bottom[16] = {0}, tickw[16] = {0};
    for (int c = 0; c < cols; c++) {
        for (int r = 0; r < rows; r++) {
            const plot_panel *p = &P[r * cols + c];
            if (p->def.hidden) continue;
            double tw = p->def.y.hide_tick_labels ? 0.0 : max_tick_width(cr, m, &p->y);
            if (tw > tickw[c]) tickw[c] = tw;
            double l = m->tick_len + m->gap + tw;
            if (p->def.y.label) l += m->gap * 1.5 + label_h;
            if (l > left[c]) left[c] = l;
            double rr = 0.5 * m->f;
            if (p->show_x_ticks && !p->def.x.hide_tick_labels && p->x.ticks.count > 0) {
                char buf[64];
                const plot_axis_state *ax = &p->x;
                double last = ax->ticks.value[ax->ticks.count - 1];
                plot_tick_label(last, ax->ticks.decimals, buf, sizeof buf);
                double awx = first_pass ? W / cols * 0.75 : p->area.w;
                double over = 0.5 * plot_text_width(cr, buf, m->tick) -
                              (ax->hi - last) / (ax->hi - ax->lo) * awx;
                if (over > rr) rr = over;
            }
            if (rr > right[c]) right[c] = rr;
        }
    }
    double ptop[256], pbot[256]; /* per panel; rows, cols <= 16 */
    for (int r = 0; r < rows; r++) {
        for (int c = 0; c < cols; c++) {
            const plot_panel *p = &P[r * cols + c];
            double t = p->def.title ? title_h + 0.6 * m->f : 0.5 * m->line_h;
            double b = 0.3 * m->f;
            if (p->show_x_ticks) {
                b = m->tick_len + m->gap;
                if (!p->def.x.hide_tick_labels) b += m->line_h;
                if (p->def.x.label) b += m->gap * 1.2 + label_h;
            }
            ptop[r * cols + c] = t;
            pbot[r * cols + c] = b;
            if (p->def.hidden) continue;
            if (t > top[r]) top[r] = t;
            if (b > bottom[r]) bottom[r] = b;
        }
    }

    /* Figure title and legend row. */
    double y0 = m->pad;
    if (fig->title) y0 += line_height(cr, m->fig_title) + 0.9 * m->f;
    fig->legend_row_h = figure_legend_height(fig, cr, m, W - 2.0 * m->pad);
    fig->legend_row_top = y0;
    if (fig->legend_row_h > 0.0) y0 += fig->legend_row_h + 0.8 * m->f;

    const double col_gap = 1.2 * m->f, row_gap = fig->def.share_x ? 0.4 * m->f : 1.0 * m->f;
    double sum_w = 0.0;
    for (int c = 0; c < cols; c++) sum_w += left[c] + right[c];
    double aw = (W - 2.0 * m->pad - sum_w - (cols - 1) * col_gap) / cols;
    /* The table takes its height from the bottom. */
    double table_h = 0.0;
    if (fig->table) {
        table_h = plot_table_layout(fig->table, cr, m, W - 2.0 * m->pad);
        fig->table->top = H - m->pad - table_h;
    }
    const double avail_h = H - y0 - m->pad - table_h;
    double ah;
    if (fig->def.share_x) {
        /* Each column stacks its own visible panels (a column may end higher); the panels
         * all get the height of the fullest column. */
        ah = INFINITY;
        for (int c = 0; c < cols; c++) {
            double decor = 0.0;
            int nvis = 0;
            for (int r = 0; r < rows; r++) {
                if (P[r * cols + c].def.hidden) continue;
                decor += ptop[r * cols + c] + pbot[r * cols + c];
                nvis++;
            }
            if (nvis == 0) continue;
            double h = (avail_h - decor - (nvis - 1) * row_gap) / nvis;
            if (h < ah) ah = h;
        }
        if (!isfinite(ah)) ah = avail_h;
    } else {
        double sum_h = 0.0;
        for (int r = 0; r < rows; r++) sum_h += top[r] + bottom[r];
        ah = (avail_h - sum_h - (rows - 1) * row_gap) / rows;
    }
    if (aw < 40.0 || ah < 30.0)
        return plot_fig_fail(fig, err, PLOT_ERR_ARGUMENT,
                             "figure %d x %d px is too small for its %d x %d panels and labels",
                             fig->def.width_px, fig->def.height_px, rows, cols);
    double d;
    plot_text_vmetrics(cr, m->label, NULL, &d);
    double x = m->pad;
    for (int c = 0; c < cols; c++) {
        x += left[c];
        double y = y0;
        for (int r = 0; r < rows; r++) {
            int i = r * cols + c;
            plot_panel *p = &P[i];
            if (fig->def.share_x) {
                if (p->def.hidden) {
                    p->area = (plot_rect){x, y, aw, ah};
                    continue;
                }
                y += ptop[i];
                p->area = (plot_rect){x, y, aw, ah};
                y += ah + pbot[i] + row_gap;
            } else {
                y += top[r];
                p->area = (plot_rect){x, y, aw, ah};
                y += ah + bottom[r] + row_gap;
            }
            p->ylabel_x = x - (m->tick_len + m->gap + tickw[c] + 1.5 * m->gap) - d;
        }
        x += aw + right[c] + col_gap;
    }
    return PLOT_OK;
}

plot_status plot_figure_layout(plot_figure *fig, plot_error *err)
{
    assert(fig);
    if (fig->err.status != PLOT_OK) return plot_figure_status(fig, err);
    if (fig->laid_out) return PLOT_OK;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t *cr = cairo_create(s);
    plot_status st = PLOT_OK;
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
        st = plot_fig_fail(fig, err, PLOT_ERR_CAIRO, "cairo: %s",
                           cairo_status_to_string(cairo_status(cr)));
    } else {
        plot_text_setup(cr);
        plot_metrics m;
        plot_metrics_get(fig, cr, &m);
        st = layout_pass(fig, cr, &m, true, err);
        if (st == PLOT_OK) st = layout_pass(fig, cr, &m, false, err);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    fig->laid_out = st == PLOT_OK;
    return st;
}

bool plot_panel_to_px(const plot_figure *fig, int panel, double x, double y, double *px, double *py)
{
    assert(fig && panel >= 0 && panel < fig->panel_count);
    if (!fig->laid_out) return false;
    const plot_panel *p = &fig->panels[panel];
    if (px) *px = p->area.x + (x - p->x.lo) / (p->x.hi - p->x.lo) * p->area.w;
    if (py) *py = p->area.y + p->area.h - (y - p->y.lo) / (p->y.hi - p->y.lo) * p->area.h;
    return true;
}

bool plot_panel_range(const plot_figure *fig, int panel, double *xmin, double *xmax, double *ymin,
                      double *ymax)
{
    assert(fig && panel >= 0 && panel < fig->panel_count);
    if (!fig->laid_out) return false;
    const plot_panel *p = &fig->panels[panel];
    if (xmin) *xmin = p->x.lo;
    if (xmax) *xmax = p->x.hi;
    if (ymin) *ymin = p->y.lo;
    if (ymax) *ymax = p->y.hi;
    return true;
}
