/* flare_debrief.h: the flare debrief: each flight's flare against the optimal landing's, in
 * numbers (JSON in pilots' units, the unit in every key), in words and in one figure.
 *
 * The API the debrief command, the replay and the window's debrief and logbook call:
 *
 *     flare_debrief *d =
 *         flare_debrief_create(sc, &opt->so.landing.traj, opt->so.height_at_failure_m, msg, n);
 *                                        (optimal NULL when there is none: pilots alone)
 *     flare_debrief_add(d, "attempt 1", rows, n_rows, &summary, msg, n);   (once per flight)
 *     flare_debrief_words(d, i)          one paragraph: pilot against optimal
 *     flare_debrief_flight_json(d, i)    {"label", "pilot", "optimal", "difference"}
 *     flare_debrief_figure_write(d, "out/flare.png", msg, n)   (or .svg)
 *     flare_debrief_figure_draw(d, w, h, bgra, stride, msg, n)  (the window's pixels)
 *     flare_debrief_destroy(d);
 *
 * rows are a flight's telemetry rows in time order (any rate; those before the failure are
 * skipped; telemetry_rows_keep keeps them as a session flies); summary is its session summary (the
 * touchdown: the flare is measured up to it, and its graded touchdown is the flight's). The optimal
 * landing is measured once in init. The figure is the collective, the pitch, the rotor speed and
 * the sink rate against height over the last part of the descent, every flight against the optimum,
 * the flare starts marked, with a table of the flare figures (render/plot/figures.h
 * figures_flare_*). Definitions and thresholds: flare.h (private to app/debrief/, with the
 * debrief's own record, flare_debrief_internal.h) and docs/debrief.md.
 *
 * For the window: after a touchdown, init and add the flight (the rows the window kept and the
 * session's summary), show flare_debrief_words(d, 0) under the figure drawn with
 * flare_debrief_figure_draw at the window's size, beside (or paged with) debrief_figure_draw's
 * time histories; the logbook keeps flare_debrief_flight_json's object per attempt (with
 * several attempts of one scenario added to one debrief, the figure overlays them).
 *
 * Nothing prints; errors come back in msg. The debrief owns its flights' histories and figures;
 * the scenario is borrowed (it must outlive the debrief), the rows, summary and trajectory are
 * read during the calls only.
 */
#ifndef AUTOROT_APP_FLARE_DEBRIEF_H
#define AUTOROT_APP_FLARE_DEBRIEF_H

#include <jansson.h>
#include <stddef.h>
#include <stdint.h>

#include "sim/files/scenario.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/session.h"

/* At most this many flights in one debrief (with the optimum, the figure's eight lines). */
#define FLARE_DEBRIEF_FLIGHTS_MAX 7
#define FLARE_LABEL_MAX           64 /* a flight's label, with its NUL */

typedef struct flare_debrief flare_debrief;

/* Starts a debrief of scenario sc; optimal may be NULL. Returns NULL with msg (out of memory, or
 * an optimal landing that cannot be measured). */
flare_debrief *flare_debrief_create(const scenario *sc, const trajectory *optimal,
                                    double optimal_height_at_failure_m, char *msg, size_t msg_size);

/* Measures one flight and compares it. Returns 0, or -1 with msg (no flight after the failure,
 * too many flights, out of memory). */
int flare_debrief_add(flare_debrief *d, const char *label, const telemetry_row *rows, int n_rows,
                      const session_summary *summary, char *msg, size_t msg_size);

void flare_debrief_destroy(flare_debrief *d);

/* The flights added so far, and flight i's label and words (pilot against optimal, or alone). */
int flare_debrief_count(const flare_debrief *d);
const char *flare_debrief_label(const flare_debrief *d, int i);
const char *flare_debrief_words(const flare_debrief *d, int i);

/* {"label", "pilot", "optimal" (null without one), "difference" (pilot minus optimal for every
 * number both have, same keys, and "words"; null without an optimum)}. New reference, or NULL
 * (out of memory). */
json_t *flare_debrief_flight_json(const flare_debrief *d, int i);

/* The figure (flare_figure.c). Write: FILE.png or FILE.svg, atomically. Draw: width x height
 * B, G, R, A bytes, top row first, stride_bytes apart, opaque. Return 0, or -1 with msg. */
int flare_debrief_figure_write(const flare_debrief *d, const char *path, char *msg,
                               size_t msg_size);
int flare_debrief_figure_draw(const flare_debrief *d, int width, int height, uint8_t *bgra,
                              int stride_bytes, char *msg, size_t msg_size);

/* The flare figure's file beside the time histories' (replay --debrief FILE): FILE's name with
 * "-flare" before its extension ("out/debrief.png" -> "out/debrief-flare.png"). Returns 0, or
 * -1 when it does not fit in size. */
int flare_debrief_figure_path(const char *debrief_path, char *out, size_t size);

#endif
