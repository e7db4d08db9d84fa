/* debrief_figure.c: the pilot-against-optimal figure (see debrief_figure.h). */
#include "app/debrief/debrief_figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/plot/figures.h"
#include "sim/model/units.h"

#define DB_E_STAR_SHOWN 3.0

enum { DB_T, DB_H, DB_U, DB_W, DB_PITCH, DB_OMEGA, DB_COLL, DB_CYC, DB_N, DB_AOA, DB_COLS };

/* Builds the figure (and writes it to path, or draws it into bgra). */
static int debrief_figure_make(const debrief_figure_def *d, const char *path, int width, int height,
                               uint8_t *bgra, int stride, char *msg, size_t msg_size)
{
    const session_summary *sum = d->summary;
    /* The pilot's rows after the failure. */
    int first = -1;
    for (int i = 0; i < d->n_rows; i++)
        if (d->rows[i].engine_failed != 0.0 && d->rows[i].time_since_failure_s >= 0.0) {
            first = i;
            break;
        }
    const size_t np = first < 0 ? 0 : (size_t)(d->n_rows - first);
    if (np < 2) {
        snprintf(msg, msg_size, "debrief: the run has no flight after a power failure to show");
        return -1;
    }
    const trajectory *t = d->optimal;
    const size_t no = t ? (size_t)t->n : 0;
    const size_t ne =
        d->e_star && d->e_star_time_s && d->e_star_count >= 2 ? (size_t)d->e_star_count : 0;
    double *a = malloc(((np + no) * DB_COLS + ne) * sizeof *a);
    if (!a) {
        snprintf(msg, msg_size, "debrief: out of memory");
        return -1;
    }
    double *p[DB_COLS], *o[DB_COLS];
    for (int c = 0; c < DB_COLS; c++) {
        p[c] = a + (size_t)c * np;
        o[c] = a + (size_t)DB_COLS * np + (size_t)c * no;
    }
    for (size_t i = 0; i < np; i++) {
        const telemetry_row *r = &d->rows[(size_t)first + i];
        p[DB_T][i] = r->time_since_failure_s;
        p[DB_H][i] = r->height_m;
        p[DB_U][i] = r->u_mps;
        p[DB_W][i] = r->w_mps;
        p[DB_PITCH][i] = r->pitch_rad;
        p[DB_OMEGA][i] = r->rotor_rad_s;
        p[DB_COLL][i] = r->collective_rad;
        p[DB_CYC][i] = r->cyclic_rad;
        p[DB_N][i] = r->load_factor;
        p[DB_AOA][i] = r->alpha_e_rad;
    }
    for (size_t i = 0; i < no; i++) {
        const double *x = t->x + i * TRAJ_NX;
        o[DB_T][i] = t->t_s[i];
        o[DB_H][i] = d->optimal_height_at_failure_m - x[TRAJ_Z];
        o[DB_U][i] = x[TRAJ_U];
        o[DB_W][i] = x[TRAJ_W];
        o[DB_PITCH][i] = x[TRAJ_PITCH];
        o[DB_OMEGA][i] = x[TRAJ_OMEGA];
        o[DB_COLL][i] = t->u[2 * i];
        o[DB_CYC][i] = t->u[2 * i + 1];
        o[DB_N][i] = t->load_factor[i];
        o[DB_AOA][i] = t->alpha_e_rad[i];
    }
    /* E* drawn up to DB_E_STAR_SHOWN: above 1 the number says how soft the softest touchdown
     * is, not worth the panel's whole height (a late flare's reaches 8 and more). */
    double *e_shown = a + (np + no) * DB_COLS;
    for (size_t i = 0; i < ne; i++) e_shown[i] = fmin(d->e_star[i], DB_E_STAR_SHOWN);
    figures_run runs[2];
    size_t nr = 0;
    if (t && no >= 2)
        runs[nr++] = (figures_run){.label = "optimal",
                                   .count = no,
                                   .time_s = o[DB_T],
                                   .height_m = o[DB_H],
                                   .u_mps = o[DB_U],
                                   .w_mps = o[DB_W],
                                   .pitch_rad = o[DB_PITCH],
                                   .rotor_speed_rad_s = o[DB_OMEGA],
                                   .collective_rad = o[DB_COLL],
                                   .cyclic_rad = o[DB_CYC],
                                   .load_factor = o[DB_N],
                                   .blade_aoa_rad = o[DB_AOA],
                                   .touchdown_s = NAN};
    const bool touched = sum->touchdown.verdict != TOUCHDOWN_NONE && sum->failure_time_s >= 0.0;
    runs[nr++] =
        (figures_run){.label = d->pilot_label,
                      .count = np,
                      .time_s = p[DB_T],
                      .height_m = p[DB_H],
                      .u_mps = p[DB_U],
                      .w_mps = p[DB_W],
                      .pitch_rad = p[DB_PITCH],
                      .rotor_speed_rad_s = p[DB_OMEGA],
                      .collective_rad = p[DB_COLL],
                      .cyclic_rad = p[DB_CYC],
                      .load_factor = p[DB_N],
                      .blade_aoa_rad = p[DB_AOA],
                      .touchdown_s = touched ? sum->touchdown.t_s - sum->failure_time_s : NAN,
                      .e_star_time_s = ne ? d->e_star_time_s : NULL,
                      .e_star = ne ? e_shown : NULL,
                      .e_star_count = ne};
    char title[SCENARIO_TEXT_MAX + 64];
    snprintf(title, sizeof title, "%s against the optimal landing: %s", d->pilot_label,
             d->sc->name);
    /* The loss's line: the height and speed of the pilot's row then. */
    char lost[96] = "safe landing lost";
    if (ne && isfinite(d->safe_landing_lost_s))
        for (size_t i = 0; i < np; i++)
            if (p[DB_T][i] >= d->safe_landing_lost_s - 1e-9) {
                snprintf(lost, sizeof lost, "safe landing lost (%.0f ft, %.0f kt)",
                         units_ft(p[DB_H][i]), units_kt(p[DB_U][i]));
                break;
            }
    figures_time_def def = figures_time_def_default();
    def.page.title = title;
    def.runs = runs;
    def.run_count = nr;
    def.nominal_rotor_speed_rad_s = d->sc->heli.rotor_speed_rad_s;
    def.pilot_delay_s = d->sc->pilot_delay_s;
    def.touchdown_u_limit_mps = d->sc->heli.touchdown_u_max_mps;
    def.touchdown_w_limit_mps = d->sc->heli.touchdown_w_max_mps;
    def.load_factor_max = d->sc->heli.load_factor_max;
    def.blade_aoa_max_rad = d->sc->heli.blade_aoa_max_rad;
    def.collective_min_rad = d->sc->heli.collective_min_rad;
    def.collective_max_rad = d->sc->heli.collective_max_rad;
    if (ne) {
        def.safe_landing_lost_s = d->safe_landing_lost_s;
        def.safe_landing_lost_label = lost;
    }
    if (d->unknown_count > 0 && d->unknown_from_s && d->unknown_to_s) {
        def.unknown_from_s = d->unknown_from_s;
        def.unknown_to_s = d->unknown_to_s;
        def.unknown_count = (size_t)d->unknown_count;
    }
    plot_error err;
    plot_status st;
    if (path) {
        st = figures_time_write(&def, path, &err);
    } else {
        def.page.width_px = width;
        def.page.height_px = height;
        plot_figure *fig = NULL;
        st = figures_time_build(&def, &fig, &err);
        if (st == PLOT_OK) st = plot_figure_draw_pixels(fig, bgra, width, height, stride, &err);
        plot_figure_destroy(fig);
    }
    free(a);
    if (st != PLOT_OK) {
        snprintf(msg, msg_size, "debrief: %s", err.message);
        return -1;
    }
    return 0;
}

int debrief_figure_write(const debrief_figure_def *d, const char *path, char *msg, size_t msg_size)
{
    return debrief_figure_make(d, path, 0, 0, NULL, 0, msg, msg_size);
}

int debrief_figure_draw(const debrief_figure_def *d, int width, int height, uint8_t *bgra,
                        int stride_bytes, char *msg, size_t msg_size)
{
    return debrief_figure_make(d, NULL, width, height, bgra, stride_bytes, msg, msg_size);
}
