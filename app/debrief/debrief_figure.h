/* replay_debrief.h: the debrief figure of a replay: the pilot's time histories against the
 * optimal landing's (render/plot/figures.h figures_time_*, the paper's Figs. 10 and 12):
 * height, speed, rate of descent, pitch, rotor speed, collective, cyclic, load factor and
 * blade angle of attack, from the failure, with both touchdowns, the pilot delay and the
 * touchdown limits marked. The pilot's run is the flight's kept telemetry rows (replay_def
 * keep_rows) after the failure; the optimal run is the trajectory's samples. Without an
 * optimal landing the figure shows the pilot alone. PNG or SVG by the path's extension,
 * written atomically. Nothing prints; errors come back in msg.
 */
#ifndef AUTOROT_REPLAY_DEBRIEF_H
#define AUTOROT_REPLAY_DEBRIEF_H

#include <stddef.h>

#include "app/replay_flight.h"

typedef struct replay_debrief_def {
    const replay_flight *flight; /* with rows */
    const scenario *sc;
    const char *pilot_label;   /* "flight-test pilot" */
    const trajectory *optimal; /* or NULL */
    double optimal_height_at_failure_m;
    const char *path; /* FILE.png or FILE.svg */
} replay_debrief_def;

/* Returns 0, or -1 with msg. */
int replay_debrief_write(const replay_debrief_def *d, char *msg, size_t msg_size);

#endif
