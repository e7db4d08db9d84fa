/* flare_figure.c: the flare debrief's figure (see flare_debrief.h): the optimum and every
 * flight against height, with the table of their flare figures (render/plot figures_flare). */
#include "app/debrief/flare_debrief_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/plot/figures.h"
#include "sim/model/units.h"

#define FIG_RUNS  (FLARE_DEBRIEF_FLIGHTS_MAX + 1)
#define FIG_COLS  9
#define CELL_SIZE 48

static const char *const fig_header[FIG_COLS] = {
    "",        "Collective flare", "Speed, sink there",  "Rotor there", "Peak, fastest",
    "Reserve", "Cyclic flare",     "Rotor energy spent", "Touchdown"};

/* One row of the table for a flight's (or the optimum's) figures. */
static void fig_row(const char *label, const flare_figures *f, const heli_params *p,
                    char cells[FIG_COLS][CELL_SIZE])
{
    const double om0 = p->rotor_speed_rad_s;
    const flare_point *c = &f->collective_start;
    snprintf(cells[0], CELL_SIZE, "%s", label);
    if (f->collective_found) {
        snprintf(cells[1], CELL_SIZE, "%.0f ft, %.1f s", units_ft(c->height_m),
                 c->before_touchdown_s);
        snprintf(cells[2], CELL_SIZE, "%.0f kt, %.0f ft/s", units_kt(c->u_mps),
                 c->w_mps / UNITS_MPS_PER_FPS);
        snprintf(cells[3], CELL_SIZE, "%.0f %%", 100.0 * c->rotor_rad_s / om0);
        snprintf(cells[4], CELL_SIZE, "%.1f\u00b0, %.0f\u00b0/s", units_deg(f->collective_peak_rad),
                 units_deg(f->collective_max_rate_rad_s));
        snprintf(cells[7], CELL_SIZE, "%.0f kJ, %.0f %%", f->rotor_energy_spent_j / 1e3,
                 100.0 * f->rotor_energy_spent_j / f->rotor_energy_usable_j);
    } else {
        snprintf(cells[1], CELL_SIZE, "none");
        for (int k = 2; k <= 4; k++) snprintf(cells[k], CELL_SIZE, "\u2013");
        snprintf(cells[7], CELL_SIZE, "\u2013");
    }
    snprintf(cells[5], CELL_SIZE, "%.1f\u00b0", units_deg(f->collective_reserve_rad));
    if (f->cyclic_found)
        snprintf(cells[6], CELL_SIZE, "%.0f ft, peak %.0f\u00b0",
                 units_ft(f->cyclic_start.height_m), units_deg(f->pitch_peak_rad));
    else
        snprintf(cells[6], CELL_SIZE, "none");
    const touchdown_result *g = &f->graded;
    if (g->verdict != TOUCHDOWN_NONE && isfinite(g->ellipse))
        snprintf(cells[8], CELL_SIZE, "%.1f ft/s, %.0f kt, E %.2f %s",
                 f->touchdown.w_mps / UNITS_MPS_PER_FPS, units_kt(f->touchdown.u_mps), g->ellipse,
                 touchdown_verdict_name(g->verdict));
    else
        snprintf(cells[8], CELL_SIZE, "%s", touchdown_verdict_name(g->verdict));
}

static figures_flare_run fig_run(const char *label, const flare_history *h, const flare_figures *f)
{
    return (figures_flare_run){.label = label,
                               .count = (size_t)h->n,
                               .height_m = h->height_m,
                               .collective_rad = h->collective_rad,
                               .pitch_rad = h->pitch_rad,
                               .rotor_speed_rad_s = h->rotor_rad_s,
                               .w_mps = h->w_mps,
                               .collective_start = f->collective_start_sample,
                               .cyclic_start = f->cyclic_start_sample};
}

static int flare_figure_make(const flare_debrief *d, const char *path, int width, int height,
                             uint8_t *bgra, int stride, char *msg, size_t msg_size)
{
    if (d->n_flights < 1) {
        snprintf(msg, msg_size, "flare figure: no flight to show");
        return -1;
    }
    const heli_params *p = &d->sc->heli;
    figures_flare_run runs[FIG_RUNS];
    static const char *const opt_label = "optimal";
    char cells[FIG_RUNS][FIG_COLS][CELL_SIZE];
    const char *cellp[FIG_RUNS * FIG_COLS];
    size_t nr = 0;
    if (d->have_optimal) {
        runs[nr] = fig_run(opt_label, &d->optimal_history, &d->optimal);
        fig_row(opt_label, &d->optimal, p, cells[nr]);
        nr++;
    }
    for (int i = 0; i < d->n_flights; i++) {
        const flare_flight *f = &d->flights[i];
        runs[nr] = fig_run(f->label, &f->history, &f->figures);
        fig_row(f->label, &f->figures, p, cells[nr]);
        nr++;
    }
    for (size_t i = 0; i < nr; i++)
        for (int c = 0; c < FIG_COLS; c++) cellp[i * FIG_COLS + (size_t)c] = cells[i][c];

    char title[SCENARIO_TEXT_MAX + FLARE_LABEL_MAX + 96];
    if (d->n_flights == 1)
        snprintf(title, sizeof title, "The flare: %s against the optimal landing \u2013 %s",
                 d->flights[0].label, d->sc->name);
    else
        snprintf(title, sizeof title, "The flare: %d flights against the optimal landing \u2013 %s",
                 d->n_flights, d->sc->name);
    /* One flight: its words under the table; several: what the table's columns are. */
    char note[FLARE_WORDS_MAX + 512];
    snprintf(note, sizeof note,
             "%s%sCollective flare: where the collective starts its last sustained rise, its "
             "height and time before the touchdown (TD); cyclic flare: the pitch attitude's; "
             "rotor energy spent: kJ and %% of what was there above the %.0f %% touchdown "
             "minimum; reserve: collective left at TD (docs/debrief.md).",
             d->n_flights == 1 ? d->flights[0].words : "", d->n_flights == 1 ? "  " : "",
             100.0 * p->touchdown_rotor_min_ratio);

    figures_flare_def def = figures_flare_def_default();
    def.page.title = title;
    def.runs = runs;
    def.run_count = nr;
    def.nominal_rotor_speed_rad_s = p->rotor_speed_rad_s;
    def.collective_min_rad = p->collective_min_rad;
    def.collective_max_rad = p->collective_max_rad;
    def.rotor_min_ratio = p->touchdown_rotor_min_ratio;
    def.touchdown_w_limit_mps = p->touchdown_w_max_mps;
    def.table_cols = FIG_COLS;
    def.table_header = fig_header;
    def.table_cells = cellp;
    def.note = note;
    plot_error err;
    plot_status st;
    if (path) {
        st = figures_flare_write(&def, path, &err);
    } else {
        def.page.width_px = width;
        def.page.height_px = height;
        plot_figure *fig = NULL;
        st = figures_flare_build(&def, &fig, &err);
        if (st == PLOT_OK) st = plot_figure_draw_pixels(fig, bgra, width, height, stride, &err);
        plot_figure_destroy(fig);
    }
    if (st != PLOT_OK) {
        snprintf(msg, msg_size, "flare figure: %s", err.message);
        return -1;
    }
    return 0;
}

int flare_debrief_figure_write(const flare_debrief *d, const char *path, char *msg, size_t msg_size)
{
    return flare_figure_make(d, path, 0, 0, NULL, 0, msg, msg_size);
}

int flare_debrief_figure_draw(const flare_debrief *d, int width, int height, uint8_t *bgra,
                              int stride_bytes, char *msg, size_t msg_size)
{
    return flare_figure_make(d, NULL, width, height, bgra, stride_bytes, msg, msg_size);
}

int flare_debrief_figure_path(const char *debrief_path, char *out, size_t size)
{
    const char *dot = strrchr(debrief_path, '.'), *slash = strrchr(debrief_path, '/');
    if (!dot || (slash && dot < slash)) dot = debrief_path + strlen(debrief_path);
    const int n = snprintf(out, size, "%.*s-flare%s", (int)(dot - debrief_path), debrief_path, dot);
    return n >= 0 && (size_t)n < size ? 0 : -1;
}
