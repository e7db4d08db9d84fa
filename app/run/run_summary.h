/* run_summary.h: the JSON keys of a flown run's summary, shared by `autorot sim` (stdout) and
 * `autorot replay` (DIR/summary.json), so that both speak the README's contract: status,
 * verdict, reason, touchdown_u_mps, touchdown_w_mps, touchdown_pitch_deg, touchdown_rotor_rpm,
 * time_s (failure to touchdown), then the ellipse, rotor extremes, limits, load factor,
 * the power recovery (null, or its kind, time, height and the engine's rejoining), telemetry
 * hash and steps. Touchdown figures are null when there was no touchdown.
 */
#ifndef AUTOROT_RUN_SUMMARY_H
#define AUTOROT_RUN_SUMMARY_H

#include <jansson.h>

#include "sim/world/session.h"

/* Adds the keys to o (an object the caller owns). */
void run_summary_add(json_t *o, const session_summary *sum, session_status st);

#endif
