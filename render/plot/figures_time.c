/* figures_time.c: time histories of a landing after the power failure (the paper's Figs. 10
 * and 12): stacked panels sharing the time axis, one or more runs overlaid. */
#include "render/plot/figures_internal.h"

#include "sim/model/units.h"

#include <math.h>
#include <stdio.h>

#define TIME_RUNS_MAX 8
#define TIME_PANELS   10

figures_time_def figures_time_def_default(void)
{
    return (figures_time_def){
        .columns = 2,
        .nominal_rotor_speed_rad_s = NAN,
        .pilot_delay_s = 0.5,
        .touchdown_u_limit_mps = 30.0 * UNITS_MPS_PER_MPH,
        .touchdown_w_limit_mps = 8.0 * UNITS_MPS_PER_FPS,
        .load_factor_max = NAN,
        .blade_aoa_max_rad = NAN,
        .collective_min_rad = NAN,
        .collective_max_rad = NAN,
        .safe_landing_lost_s = NAN,
    };
}

static double fps(double mps)
{
    return mps / UNITS_MPS_PER_FPS;
}

/* The panels in their fixed order: label, conversion, and where each run keeps its data. */
typedef struct panel_kind {
    unsigned bit;
    const char *ylabel;
    figures_conv conv;
} panel_kind;

static const double *run_data(const figures_run *r, unsigned bit)
{
    switch (bit) {
    case FIGURES_PANEL_HEIGHT:
        return r->height_m;
    case FIGURES_PANEL_U:
        return r->u_mps;
    case FIGURES_PANEL_W:
        return r->w_mps;
    case FIGURES_PANEL_PITCH:
        return r->pitch_rad;
    case FIGURES_PANEL_ROTOR:
        return r->rotor_speed_rad_s;
    case FIGURES_PANEL_COLLECTIVE:
        return r->collective_rad;
    case FIGURES_PANEL_CYCLIC:
        return r->cyclic_rad;
    case FIGURES_PANEL_LOAD:
        return r->load_factor;
    case FIGURES_PANEL_AOA:
        return r->blade_aoa_rad;
    default:
        return NULL;
    }
}

static plot_status add_hline(plot_figure *fig, int panel, double value, const char *label)
{
    if (!isfinite(value)) return PLOT_OK;
    plot_refline_def r = plot_refline_def_default();
    r.value = value;
    r.label = label;
    r.color = plot_rgb(0.72, 0.16, 0.0); /* limits in a dark vermillion */
    return plot_add_refline(fig, panel, &r);
}

static plot_status add_vline(plot_figure *fig, int panel, double t, const char *label,
                             plot_color color, plot_dash dash)
{
    if (!isfinite(t)) return PLOT_OK;
    plot_refline_def r = plot_refline_def_default();
    r.orient = PLOT_VERTICAL;
    r.value = t;
    r.label = label;
    r.color = color;
    r.dash = dash;
    r.line_width_px = 1.3;
    return plot_add_refline(fig, panel, &r);
}

/* The unknown spans on the E* panel: grey bands from 0 to the highest E* drawn (at least 1.2,
 * above the E* = 1 line). */
static plot_status add_unknown_spans(plot_figure *fig, int panel, const figures_time_def *def,
                                     size_t nu)
{
    double top = 1.2;
    for (size_t i = 0; i < def->run_count; i++) {
        const figures_run *r = &def->runs[i];
        for (size_t k = 0; r->e_star && k < r->e_star_count; k++)
            if (isfinite(r->e_star[k]) && r->e_star[k] > top) top = r->e_star[k];
    }
    plot_status st = PLOT_OK;
    for (size_t k = 0; k < nu && st == PLOT_OK; k++) {
        const double a = def->unknown_from_s[k], b = fmax(def->unknown_to_s[k], a + 1e-3);
        if (!isfinite(a) || !isfinite(b)) continue;
        const double x[4] = {a, b, b, a}, y[4] = {0.0, 0.0, top, top};
        plot_fill_def f = plot_fill_def_default();
        f.x = x;
        f.y = y;
        f.count = 4;
        f.label = k == 0 ? "gauge unknown" : NULL;
        f.color = plot_rgba(0.45, 0.45, 0.45, 0.25);
        st = plot_add_fill(fig, panel, &f);
    }
    return st;
}

plot_status figures_time_build(const figures_time_def *def, plot_figure **out, plot_error *err)
{
    *out = NULL;
    if (!def->runs || def->run_count < 1 || def->run_count > TIME_RUNS_MAX)
        return figures_fail(err, PLOT_ERR_ARGUMENT, "time histories: 1..%d runs, got %zu",
                            TIME_RUNS_MAX, def->runs ? def->run_count : 0);
    if (def->columns != 1 && def->columns != 2)
        return figures_fail(err, PLOT_ERR_ARGUMENT, "time histories: 1 or 2 columns, got %d",
                            def->columns);
    unsigned have = 0;
    for (size_t i = 0; i < def->run_count; i++) {
        const figures_run *r = &def->runs[i];
        if (!r->time_s || r->count < 2)
            return figures_fail(err, PLOT_ERR_ARGUMENT,
                                "time histories: run %zu needs time_s and 2 samples", i);
        for (unsigned b = 1; b <= FIGURES_PANEL_AOA; b <<= 1)
            if (run_data(r, b)) have |= b;
        if (r->e_star && r->e_star_time_s && r->e_star_count >= 2) have |= FIGURES_PANEL_E_STAR;
    }
    unsigned want = def->panels ? def->panels & FIGURES_PANEL_ALL : have;
    if ((want & FIGURES_PANEL_ROTOR) && !(def->nominal_rotor_speed_rad_s > 0.0))
        return figures_fail(err, PLOT_ERR_ARGUMENT,
                            "time histories: rotor speed needs nominal_rotor_speed_rad_s > 0");

    const double omega_pct = 100.0 / def->nominal_rotor_speed_rad_s;
    const panel_kind kinds[TIME_PANELS] = {
        {FIGURES_PANEL_HEIGHT, "Height h (ft)", {units_ft, 1.0}},
        {FIGURES_PANEL_U, "Speed u (kt)", {units_kt, 1.0}},
        {FIGURES_PANEL_W, "Descent w (ft/s)", {fps, 1.0}},
        {FIGURES_PANEL_PITCH, "Pitch \u0398 (deg)", {units_deg, 1.0}},
        {FIGURES_PANEL_ROTOR, "Rotor \u03a9 (%)", {NULL, omega_pct}},
        {FIGURES_PANEL_COLLECTIVE, "Collective \u03b8_{0} (deg)", {units_deg, 1.0}},
        {FIGURES_PANEL_CYCLIC, "Cyclic \u03b8_{s} (deg)", {units_deg, 1.0}},
        {FIGURES_PANEL_LOAD, "Load factor n", {NULL, 1.0}},
        {FIGURES_PANEL_AOA, "\u03b1_{e} at 0.75R (deg)", {units_deg, 1.0}},
        {FIGURES_PANEL_E_STAR, "Survivability E* from here", {NULL, 1.0}},
    };
    int order[TIME_PANELS], n = 0;
    for (int k = 0; k < TIME_PANELS; k++)
        if (want & kinds[k].bit) order[n++] = k;
    if (n == 0) return figures_fail(err, PLOT_ERR_ARGUMENT, "time histories: no panel has data");
    int cols = n == 1 ? 1 : def->columns;
    int rows = (n + cols - 1) / cols;

    plot_figure *fig;
    int w = cols == 2 ? 1500 : 950, h = 150 + rows * (cols == 2 ? 210 : 185);
    plot_status st = figures_begin(&def->page, w, h, rows, cols, true, &fig, err);
    if (st != PLOT_OK) return st;

    char us[64], ws[64], nm[64], am[64];
    snprintf(us, sizeof us, "u_{s} = %.0f kt (%.0f mph)", units_kt(def->touchdown_u_limit_mps),
             def->touchdown_u_limit_mps / UNITS_MPS_PER_MPH);
    snprintf(ws, sizeof ws, "w_{s} = %.0f ft/s", fps(def->touchdown_w_limit_mps));
    snprintf(nm, sizeof nm, "n_{max} = %.2g", def->load_factor_max);
    snprintf(am, sizeof am, "\u03b1_{max} = %.0f\u00b0", units_deg(def->blade_aoa_max_rad));

    double t_end = -INFINITY;
    for (size_t i = 0; i < def->run_count; i++) {
        const figures_run *r = &def->runs[i];
        if (isfinite(r->time_s[r->count - 1]) && r->time_s[r->count - 1] > t_end)
            t_end = r->time_s[r->count - 1];
    }

    for (int slot = 0; slot < rows * cols && st == PLOT_OK; slot++) {
        /* Column-major: the panels run down the first column, then the second. */
        int col = slot / rows, row = slot % rows, panel = row * cols + col;
        plot_panel_def pd = plot_panel_def_default();
        pd.legend = PLOT_LEGEND_FIGURE_TOP;
        if (slot >= n) {
            pd.hidden = true;
            st = plot_panel_setup(fig, panel, &pd);
            continue;
        }
        const panel_kind *kind = &kinds[order[slot]];
        pd.y.label = kind->ylabel;
        pd.x.label = "Time since power failure (s)";
        pd.x.fix_min = true;
        pd.x.min = 0.0;
        pd.x.pad = 0.015; /* the touchdown line stays inside the frame */
        pd.x.snap = false;
        pd.y.pad = 0.08;
        if (kind->bit == FIGURES_PANEL_HEIGHT) {
            pd.y.fix_min = true;
            pd.y.min = 0.0;
        }
        st = plot_panel_setup(fig, panel, &pd);

        bool top = row == 0;
        if (st == PLOT_OK && def->pilot_delay_s > 0.0 && def->pilot_delay_s < t_end)
            st = add_vline(fig, panel, def->pilot_delay_s, top ? "pilot delay" : NULL,
                           plot_rgb(0.35, 0.35, 0.35), PLOT_DASH_DOTTED);
        for (size_t i = 0; i < def->run_count && st == PLOT_OK; i++) {
            const figures_run *r = &def->runs[i];
            double td = isfinite(r->touchdown_s) ? r->touchdown_s : r->time_s[r->count - 1];
            st = add_vline(fig, panel, td, top && i == 0 ? "touchdown" : NULL,
                           i == 0 ? plot_rgb(0.35, 0.35, 0.35) : plot_palette((int)i),
                           PLOT_DASH_DASHED);
        }
        const size_t nu = def->unknown_from_s && def->unknown_to_s ? def->unknown_count : 0;
        if (st == PLOT_OK && nu)
            st = add_vline(fig, panel, def->unknown_from_s[nu - 1], top ? "gauge unknown" : NULL,
                           plot_rgb(0.45, 0.45, 0.45), PLOT_DASH_DOTTED);
        if (st == PLOT_OK && nu && kind->bit == FIGURES_PANEL_E_STAR)
            st = add_unknown_spans(fig, panel, def, nu);
        if (st == PLOT_OK)
            st = add_vline(fig, panel, def->safe_landing_lost_s,
                           top ? (def->safe_landing_lost_label ? def->safe_landing_lost_label
                                                               : "safe landing lost")
                               : NULL,
                           plot_rgb(0.72, 0.16, 0.0), PLOT_DASH_DOTTED);
        for (size_t i = 0; i < def->run_count && st == PLOT_OK; i++) {
            const figures_run *r = &def->runs[i];
            if (kind->bit == FIGURES_PANEL_E_STAR) { /* on the re-plans' own times */
                if (!r->e_star || !r->e_star_time_s || r->e_star_count < 2) continue;
                plot_series_def s = figures_line_style((int)i);
                s.label = r->label;
                st = figures_series(fig, panel, r->e_star_time_s, FIGURES_AS_IS, r->e_star,
                                    kind->conv, r->e_star_count, &s);
                continue;
            }
            const double *y = run_data(r, kind->bit);
            if (!y) continue;
            plot_series_def s = figures_line_style((int)i);
            s.label = r->label;
            st = figures_series(fig, panel, r->time_s, FIGURES_AS_IS, y, kind->conv, r->count, &s);
        }
        if (st != PLOT_OK) break;
        switch (kind->bit) {
        case FIGURES_PANEL_U:
            st = add_hline(fig, panel, units_kt(def->touchdown_u_limit_mps), us);
            break;
        case FIGURES_PANEL_W:
            st = add_hline(fig, panel, fps(def->touchdown_w_limit_mps), ws);
            break;
        case FIGURES_PANEL_LOAD:
            st = add_hline(fig, panel, def->load_factor_max, nm);
            break;
        case FIGURES_PANEL_AOA:
            st = add_hline(fig, panel, units_deg(def->blade_aoa_max_rad), am);
            break;
        case FIGURES_PANEL_E_STAR:
            st = add_hline(fig, panel, 1.0, "E* = 1: no safe landing above");
            break;
        case FIGURES_PANEL_COLLECTIVE:
            st = add_hline(fig, panel, units_deg(def->collective_min_rad), "\u03b8_{0,min}");
            if (st == PLOT_OK)
                st = add_hline(fig, panel, units_deg(def->collective_max_rad), "\u03b8_{0,max}");
            break;
        default:
            break;
        }
    }
    return figures_end_build(fig, st, out, err);
}

plot_status figures_time_write(const figures_time_def *def, const char *path, plot_error *err)
{
    plot_figure *fig;
    plot_status st = figures_time_build(def, &fig, err);
    if (st != PLOT_OK) return st;
    return figures_finish(fig, st, path, err);
}
