/* debrief_figure.h: the debrief figure: the pilot's time histories against the optimal
 * landing's (render/plot/figures.h figures_time_*, the paper's Figs. 10 and 12): height, speed,
 * rate of descent, pitch, rotor speed, collective, cyclic, load factor and blade angle of
 * attack, from the failure, with both touchdowns, the pilot delay and the touchdown limits
 * marked, and with the live ghost E*(t), the moment the safe landing was lost and where the
 * gauge was unknown. The pilot's run is a flight's telemetry rows after the failure (the replay
 * keeps them, the window keeps them); the optimal run is the trajectory's samples. Without an
 * optimal landing the figure shows the pilot alone. Written as PNG or SVG by the path's
 * extension (atomically), or drawn into a caller's pixel buffer (the window's on-screen
 * debrief). Nothing prints; errors come back in msg. Units SI; nothing is kept after a call.
 */
#ifndef AUTOROT_APP_DEBRIEF_FIGURE_H
#define AUTOROT_APP_DEBRIEF_FIGURE_H

#include <stddef.h>
#include <stdint.h>

#include "sim/files/scenario.h"
#include "sim/files/telemetry.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/session.h"

typedef struct debrief_figure_def {
    const telemetry_row *rows; /* the flight's rows, in order (those before the failure are
                                  skipped) */
    int n_rows;
    const session_summary *summary; /* its touchdown */
    const scenario *sc;
    const char *pilot_label;   /* "flight-test pilot" */
    const trajectory *optimal; /* or NULL */
    double optimal_height_at_failure_m;
    /* The live ghost's E*(t) (issue 12; app/view/live_ghost.h), or NULL: a panel of E* (drawn
     * up to E* = 3) with E* = 1 marked, and the moment the safe landing was lost (NaN: never)
     * as a line on every panel, labelled with the height and speed then (from the rows). */
    const double *e_star_time_s, *e_star;
    int e_star_count;
    double safe_landing_lost_s;
    /* Where the gauge was unknown (s since the failure; NULL none): shaded on the E* panel,
     * the last span's start marked on every panel. */
    const double *unknown_from_s, *unknown_to_s;
    int unknown_count;
} debrief_figure_def;

/* Writes path (FILE.png or FILE.svg). Returns 0, or -1 with msg. */
int debrief_figure_write(const debrief_figure_def *d, const char *path, char *msg, size_t msg_size);

/* Draws the figure at width x height into bgra (B, G, R, A bytes, top row first, stride_bytes
 * apart; opaque). Returns 0, or -1 with msg. */
int debrief_figure_draw(const debrief_figure_def *d, int width, int height, uint8_t *bgra,
                        int stride_bytes, char *msg, size_t msg_size);

#endif
