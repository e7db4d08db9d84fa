/* logbook_figure.c: see logbook_figure.h. */
#include "app/logbook/logbook_figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/plot/plot.h"

#define LESSONS_DRAWN 16

static int fail(char *msg, size_t msg_size, const plot_error *e, const char *path)
{
    snprintf(msg, msg_size, "the progress figure '%s': %s", path,
             e->message[0] ? e->message : plot_status_name(e->status));
    return -1;
}

int logbook_figure_progress_write(const logbook_progress *p, const char *path, int width,
                                  int height, char *msg, size_t msg_size)
{
    plot_figure_def fd = plot_figure_def_default();
    fd.width_px = width;
    fd.height_px = height;
    fd.rows = 2;
    fd.cols = 2;
    char title[LOGBOOK_TEXT_MAX + 64];
    snprintf(title, sizeof title, "Progress of %s: %ld attempts", p->trainee, p->n_points);
    fd.title = title;
    plot_figure *fig;
    plot_error pe = {0};
    if (plot_figure_create(&fd, &fig, &pe) != PLOT_OK) return fail(msg, msg_size, &pe, path);
    /* At least five attempts' room, so that the ticks are whole attempts. */
    const double x0 = 0.5, x1 = (double)(p->n_points > 5 ? p->n_points : 5) + 0.5;
    double *xs = malloc((size_t)(p->n_points + 1) * sizeof *xs);
    double *ys = malloc((size_t)(p->n_points + 1) * sizeof *ys);
    if (!xs || !ys) {
        free(xs);
        free(ys);
        plot_figure_destroy(fig);
        snprintf(msg, msg_size, "out of memory drawing the progress");
        return -1;
    }
    for (int m = 0; m < LOGBOOK_MEASURES; m++) {
        /* The data's range, for the band's open ends. */
        double lo = INFINITY, hi = -INFINITY;
        long count = 0;
        for (long i = 0; i < p->n_points; i++) {
            const double v = p->points[i].value[m];
            if (!isfinite(v)) continue;
            lo = fmin(lo, v);
            hi = fmax(hi, v);
            count++;
        }
        const double bl = p->band_low[m], bh = p->band_high[m];
        const bool band = isfinite(bl) || isfinite(bh);
        if (isfinite(bl)) lo = fmin(lo, bl), hi = fmax(hi, bl);
        if (isfinite(bh)) lo = fmin(lo, bh), hi = fmax(hi, bh);
        plot_panel_def pd = plot_panel_def_default();
        char ptitle[LOGBOOK_TEXT_MAX + 64];
        snprintf(ptitle, sizeof ptitle, "%s%s", logbook_measure_name(m),
                 band ? "" : " (no standard yet)");
        pd.title = ptitle;
        pd.x.label = "Attempt";
        pd.x.min = x0;
        pd.x.max = x1;
        pd.x.fix_min = pd.x.fix_max = true;
        pd.y.label = logbook_measure_label(m);
        if (!isfinite(lo)) { /* nothing measured and no band */
            pd.y.min = 0;
            pd.y.max = 1;
            pd.y.fix_min = pd.y.fix_max = true;
            lo = 0;
            hi = 1;
        }
        const double span = hi > lo ? hi - lo : fmax(fabs(hi), 1.0);
        pd.legend = m == 0 ? PLOT_LEGEND_FIGURE_TOP : PLOT_LEGEND_NONE;
        plot_panel_setup(fig, m, &pd);
        if (band) {
            const double a = isfinite(bl) ? bl : lo - 0.1 * span;
            const double b = isfinite(bh) ? bh : hi + 0.1 * span;
            const double bx[4] = {x0, x1, x1, x0}, by[4] = {a, a, b, b};
            plot_fill_def f = plot_fill_def_default();
            f.x = bx;
            f.y = by;
            f.count = 4;
            f.color = plot_rgba(0.0, 0.62, 0.45, 0.18);
            f.edge_color = plot_rgba(0.0, 0.62, 0.45, 0.8);
            f.edge_width_px = 1.0;
            f.label = NULL;
            plot_add_fill(fig, m, &f);
        }
        /* One series per lesson (the first LESSONS_DRAWN; the rest share the last style). */
        for (int l = 0; l < p->n_lessons; l++) {
            size_t k = 0;
            for (long i = 0; i < p->n_points; i++) {
                const double v = p->points[i].value[m];
                const int same = !strcmp(p->points[i].lesson, p->lessons[l].lesson);
                if (!same || !isfinite(v)) continue;
                xs[k] = p->points[i].attempt;
                ys[k] = v;
                k++;
            }
            if (!k) continue;
            const int style = l < LESSONS_DRAWN ? l : LESSONS_DRAWN - 1;
            plot_series_def sd = plot_series_def_default();
            sd.x = xs;
            sd.y = ys;
            sd.count = k;
            sd.label = NULL;
            sd.color = plot_palette(style + 1);
            sd.line_width_px = 1.5;
            sd.dash = plot_series_dash(style);
            sd.marker = (plot_marker)(1 + style % (PLOT_MARKER_COUNT - 1));
            sd.marker_size_px = 7;
            plot_add_series(fig, m, &sd);
        }
        if (count == 0) {
            plot_text_def t = plot_text_def_default();
            t.x = 0.5 * (x0 + x1);
            t.y = band ? (isfinite(bl) && isfinite(bh) ? 0.5 * (bl + bh) : (isfinite(bl) ? bl : bh))
                       : 0.5;
            t.text = "not measured yet";
            t.anchor = PLOT_ANCHOR_CENTER;
            plot_add_text(fig, m, &t);
        }
    }
    /* The legend: each lesson's style, and the band. */
    for (int l = 0; l < p->n_lessons && l < LESSONS_DRAWN; l++) {
        plot_series_def sd = plot_series_def_default();
        sd.color = plot_palette(l + 1);
        sd.line_width_px = 1.5;
        sd.dash = plot_series_dash(l);
        sd.marker = (plot_marker)(1 + l % (PLOT_MARKER_COUNT - 1));
        sd.marker_size_px = 7;
        plot_add_legend_entry(
            fig, 0, p->lessons[l].lesson[0] ? p->lessons[l].lesson : "free flights", &sd, NULL);
    }
    plot_fill_def band = plot_fill_def_default();
    band.color = plot_rgba(0.0, 0.62, 0.45, 0.18);
    band.edge_color = plot_rgba(0.0, 0.62, 0.45, 0.8);
    band.edge_width_px = 1.0;
    plot_add_legend_entry(fig, 0, "the standard's band", NULL, &band);
    free(xs);
    free(ys);
    const plot_status st = plot_figure_write(fig, path, &pe);
    plot_figure_destroy(fig);
    if (st != PLOT_OK) return fail(msg, msg_size, &pe, path);
    return 0;
}
