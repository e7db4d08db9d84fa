/* figures_flare.c: the flare against height (figures.h figures_flare_*): four panels in a row
 * sharing the height axis (collective, pitch, rotor speed, sink rate), the flare starts
 * marked, and the table of flare figures under them. */
#include "render/plot/figures_internal.h"

#include "sim/model/units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define FLARE_RUNS_MAX      8
#define FLARE_PANELS        4
#define FLARE_MIN_TOP_FT    60.0
#define FLARE_LABELLED_RUNS 4 /* heights written beside the markers up to this many runs */

figures_flare_def figures_flare_def_default(void)
{
    return (figures_flare_def){
        .height_max_m = NAN,
        .nominal_rotor_speed_rad_s = NAN,
        .collective_min_rad = NAN,
        .collective_max_rad = NAN,
        .rotor_min_ratio = NAN,
        .touchdown_w_limit_mps = 8.0 * UNITS_MPS_PER_FPS,
    };
}

static double fps(double mps)
{
    return mps / UNITS_MPS_PER_FPS;
}

double figures_flare_auto_height_m(const figures_flare_def *def)
{
    double top = 0.0, highest = 0.0;
    for (size_t i = 0; i < def->run_count; i++) {
        const figures_flare_run *r = &def->runs[i];
        const long starts[2] = {r->collective_start, r->cyclic_start};
        for (int k = 0; k < 2; k++)
            if (starts[k] >= 0 && (size_t)starts[k] < r->count)
                top = fmax(top, r->height_m[starts[k]]);
        for (size_t j = 0; j < r->count; j++)
            if (isfinite(r->height_m[j])) highest = fmax(highest, r->height_m[j]);
    }
    /* Up to a round number of feet: 10 ft steps below 100 ft, 20 below 300, else 50. */
    double ft = fmax(1.3 * units_ft(top), FLARE_MIN_TOP_FT);
    const double step = ft < 100.0 ? 10.0 : ft < 300.0 ? 20.0 : 50.0;
    ft = ceil(ft / step - 1e-9) * step;
    const double top_m = ft * UNITS_M_PER_FT;
    return highest > 0.0 ? fmin(top_m, highest) : top_m;
}

/* The first sample from which the run stays at or below top (the last part of the descent). */
static size_t window_start(const figures_flare_run *r, double top)
{
    size_t first = 0;
    for (size_t j = 0; j < r->count; j++)
        if (r->height_m[j] > top) first = j + 1;
    return first < r->count ? first : r->count - 1;
}

static double conv_apply(figures_conv c, double v)
{
    return (c.fn ? c.fn(v) : v) * c.scale;
}

static const double *panel_data(const figures_flare_run *r, int k)
{
    switch (k) {
    case 0:
        return r->collective_rad;
    case 1:
        return r->pitch_rad;
    case 2:
        return r->rotor_speed_rad_s;
    default:
        return r->w_mps;
    }
}

static plot_status add_vline(plot_figure *fig, int panel, double x, const char *label)
{
    if (!isfinite(x)) return PLOT_OK;
    plot_refline_def r = plot_refline_def_default();
    r.orient = PLOT_VERTICAL;
    r.value = x;
    r.label = label;
    r.color = plot_rgb(0.72, 0.16, 0.0); /* limits in the time figure's dark vermillion */
    r.line_width_px = 1.3;
    return plot_add_refline(fig, panel, &r);
}

/* A flare start's marker: the run's colour, a filled circle (collective) or an open triangle
 * (cyclic). */
static plot_status add_marker(plot_figure *fig, int panel, double x, double y, int run,
                              bool collective)
{
    if (!isfinite(x) || !isfinite(y)) return PLOT_OK;
    plot_series_def s = plot_series_def_default();
    s.x = &x;
    s.y = &y;
    s.count = 1;
    s.line_width_px = 0.0;
    s.color = plot_palette(run);
    s.marker = collective ? PLOT_MARKER_CIRCLE : PLOT_MARKER_TRIANGLE;
    s.marker_open = !collective;
    s.marker_size_px = collective ? 10.0 : 11.0;
    return plot_add_series(fig, panel, &s);
}

plot_status figures_flare_build(const figures_flare_def *def, plot_figure **out, plot_error *err)
{
    *out = NULL;
    if (!def->runs || def->run_count < 1 || def->run_count > FLARE_RUNS_MAX)
        return figures_fail(err, PLOT_ERR_ARGUMENT, "flare figure: 1..%d runs, got %zu",
                            FLARE_RUNS_MAX, def->runs ? def->run_count : 0);
    if (!(def->nominal_rotor_speed_rad_s > 0.0))
        return figures_fail(err, PLOT_ERR_ARGUMENT,
                            "flare figure: nominal_rotor_speed_rad_s must be > 0");
    for (size_t i = 0; i < def->run_count; i++)
        if (!def->runs[i].height_m || def->runs[i].count < 2)
            return figures_fail(err, PLOT_ERR_ARGUMENT,
                                "flare figure: run %zu needs height_m and 2 samples", i);
    if (def->table_cols < 0 || (def->table_cols > 0 && !def->table_cells))
        return figures_fail(err, PLOT_ERR_ARGUMENT, "flare figure: a table needs its cells");
    const double top = isfinite(def->height_max_m) && def->height_max_m > 0.0
                           ? def->height_max_m
                           : figures_flare_auto_height_m(def);
    const double top_ft = units_ft(top);

    const int table_lines = def->table_cols > 0 ? (int)def->run_count + 1 : 0;
    plot_figure *fig;
    plot_status st = figures_begin(&def->page, 1500, 780 + 27 * table_lines + (def->note ? 70 : 0),
                                   1, FLARE_PANELS, false, &fig, err);
    if (st != PLOT_OK) return st;

    const double omega_pct = 100.0 / def->nominal_rotor_speed_rad_s;
    const struct {
        const char *xlabel;
        figures_conv conv;
    } kinds[FLARE_PANELS] = {
        {"Collective \u03b8_{0} (deg)", {units_deg, 1.0}},
        {"Pitch \u0398 (deg)", {units_deg, 1.0}},
        {"Rotor \u03a9 (%)", {NULL, omega_pct}},
        {"Sink rate w (ft/s)", {fps, 1.0}},
    };
    for (int k = 0; k < FLARE_PANELS && st == PLOT_OK; k++) {
        plot_panel_def pd = plot_panel_def_default();
        pd.legend = PLOT_LEGEND_FIGURE_TOP;
        pd.x.label = kinds[k].xlabel;
        pd.x.pad = 0.06;
        pd.y.label = k == 0 ? "Height h (ft)" : NULL;
        pd.y.hide_tick_labels = k != 0;
        pd.y.fix_min = pd.y.fix_max = true;
        pd.y.min = 0.0;
        pd.y.max = top_ft;
        st = plot_panel_setup(fig, k, &pd);
        for (size_t i = 0; i < def->run_count && st == PLOT_OK; i++) {
            const figures_flare_run *r = &def->runs[i];
            const double *x = panel_data(r, k);
            if (!x) continue;
            const size_t first = window_start(r, top);
            plot_series_def s = figures_line_style((int)i);
            s.label = r->label;
            st = figures_series(fig, k, x + first, kinds[k].conv, r->height_m + first,
                                (figures_conv){units_ft, 1.0}, r->count - first, &s);
            const long starts[2] = {r->collective_start, r->cyclic_start};
            for (int m = 0; m < 2 && st == PLOT_OK; m++) {
                const long j = starts[m];
                if (j < 0 || (size_t)j >= r->count || r->height_m[j] > top) continue;
                const double xv = conv_apply(kinds[k].conv, x[j]), yv = units_ft(r->height_m[j]);
                st = add_marker(fig, k, xv, yv, (int)i, m == 0);
                /* The collective flare's height beside its marker, while few runs leave room. */
                if (st == PLOT_OK && k == 0 && m == 0 && def->run_count <= FLARE_LABELLED_RUNS) {
                    char lab[32];
                    snprintf(lab, sizeof lab, "%.0f ft", yv);
                    plot_text_def t = plot_text_def_default();
                    t.x = xv;
                    t.y = yv;
                    t.text = lab;
                    t.color = plot_palette((int)i);
                    t.offset_px = 8.0;
                    st = plot_add_text(fig, k, &t);
                }
            }
        }
        if (st != PLOT_OK) break;
        switch (k) {
        case 0:
            st = add_vline(fig, k, units_deg(def->collective_min_rad), "\u03b8_{0,min}");
            if (st == PLOT_OK)
                st = add_vline(fig, k, units_deg(def->collective_max_rad), "\u03b8_{0,max}");
            break;
        case 2:
            if (isfinite(def->rotor_min_ratio)) {
                char lab[48];
                snprintf(lab, sizeof lab, "touchdown min %.0f %%", 100.0 * def->rotor_min_ratio);
                st = add_vline(fig, k, 100.0 * def->rotor_min_ratio, lab);
            }
            break;
        case 3: {
            char lab[48];
            snprintf(lab, sizeof lab, "w_{s} = %.0f ft/s", fps(def->touchdown_w_limit_mps));
            st = add_vline(fig, k, fps(def->touchdown_w_limit_mps), lab);
            break;
        }
        default:
            break;
        }
    }
    /* What the markers mean, in the legend row. */
    if (st == PLOT_OK) {
        plot_series_def mk = plot_series_def_default();
        mk.line_width_px = 0.0;
        mk.color = plot_rgb(0.35, 0.35, 0.35);
        mk.marker = PLOT_MARKER_CIRCLE;
        mk.marker_size_px = 10.0;
        st = plot_add_legend_entry(fig, 0, "collective flare start", &mk, NULL);
        mk.marker = PLOT_MARKER_TRIANGLE;
        mk.marker_open = true;
        mk.marker_size_px = 11.0;
        if (st == PLOT_OK) st = plot_add_legend_entry(fig, 0, "cyclic flare start", &mk, NULL);
    }
    if (st == PLOT_OK && def->table_cols > 0) {
        plot_series_def sw[FLARE_RUNS_MAX];
        for (size_t i = 0; i < def->run_count; i++) sw[i] = figures_line_style((int)i);
        const plot_table_def td = {.cols = def->table_cols,
                                   .rows = (int)def->run_count,
                                   .header = def->table_header,
                                   .cells = def->table_cells,
                                   .swatch = sw,
                                   .note = def->note};
        st = plot_figure_set_table(fig, &td);
    }
    return figures_end_build(fig, st, out, err);
}

plot_status figures_flare_write(const figures_flare_def *def, const char *path, plot_error *err)
{
    plot_figure *fig;
    plot_status st = figures_flare_build(def, &fig, err);
    if (st != PLOT_OK) return st;
    return figures_finish(fig, st, path, err);
}
