/* pilots.h: the non-human pilots for headless runs (the interface is sim/world/pilot.h).
 *
 * hold:        the controls frozen at the initial trim, whatever happens (the paper's
 *              frozen-control case of MODEL.md 16.5).
 * schedule:    piecewise-linear control histories against time since the failure, from the
 *              scenario; trim before the failure and where a history is empty.
 * flight-test: flies like the paper's test pilot (input/pilot_flight_test.c documents the
 *              rules): holds the controls for the delay, lowers the collective and governs
 *              rotor speed with it, holds the glide speed with the cyclic, and starts the
 *              collective flare early, at a fixed height.
 * optimal:     tracks the optimal landing (a trajectory from sim/optimal, the ghost) with
 *              feedback (input/pilot_optimal.c documents the law and its gains).
 * recorded:    flies a recording again (input/recording.h, with the recorder).
 * human:       the trainee in the window: flies the positions of input/controls.h, advancing
 *              its keys and rate axes one physics step at a time (the loop feeds the devices
 *              between frames), through the helicopter's rigging; no reaction delay is
 *              imposed (the trainee has their own).
 * Each create function fills a pilot whose self it allocates; pilot_destroy frees it.
 * Returns 0, or -1 with msg filled.
 */
#ifndef AUTOROT_PILOTS_H
#define AUTOROT_PILOTS_H

#include <stddef.h>

#include "input/controls.h"
#include "sim/files/scenario.h"
#include "sim/model/model.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/pilot.h"

int pilot_hold_create(pilot *out, char *msg, size_t msg_size);
int pilot_schedule_create(pilot *out, const scenario_schedule *sch, char *msg, size_t msg_size);
int pilot_flight_test_create(pilot *out, const scenario_flight_test *ft, const model *m, char *msg,
                             size_t msg_size);
/* traj: the optimal landing, times since the failure (copied); height_at_failure_m: the wheel
 * height at the failure, which places it (h = height_at_failure_m - z). */
int pilot_optimal_create(pilot *out, const trajectory *traj, double height_at_failure_m,
                         const heli_params *heli, char *msg, size_t msg_size);

/* ic: the window's controls (the caller's; it must outlive the pilot). */
int pilot_human_create(pilot *out, input_controls *ic, char *msg, size_t msg_size);

#endif
