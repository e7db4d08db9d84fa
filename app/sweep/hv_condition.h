/* hv_condition.h: one H-V condition, computed and written exactly as `autorot hv` does it.
 *
 * A condition is the helicopter at one gross weight and density altitude, one flight-path
 * angle and pilot delay, one model (dynamics, aerodynamics), and the diagram's settings
 * (collocation intervals and method, boundary heights, wheel clearance, rate limits).
 * `autorot hv` computes each of its curves through hv_condition_solve and writes its file with
 * hv_condition_file_json; `autorot sweep` does the same for every condition of a plan, so that
 * a condition of a sweep is the diagram `autorot hv` gives for the same options (its JSON
 * differs only in the times, the helicopter file's path and the sweep's "input_hash"). The worker
 * processes and the ocp's threads change how fast, never what: hv.c splits the work the same way
 * for one process or two, and the ocp's threads each evaluate whole nodes.
 *
 * SI and radians inside; the JSON speaks ft, kt and deg (units.h). Plain data; the functions
 * allocate only what they return (jansson objects the caller releases) and their scratch.
 */
#ifndef AUTOROT_HV_CONDITION_H
#define AUTOROT_HV_CONDITION_H

#include <stdbool.h>
#include <stddef.h>

#include <jansson.h>

#include "sim/model/heli.h"
#include "sim/model/model.h"
#include "sim/optimal/hv.h"

/* Fill with hv_condition_def_default, then change fields. */
typedef struct hv_condition_def {
    heli_params heli; /* the helicopter file's; mass_kg is the condition's gross weight */
    double density_altitude_m;
    double flight_path_rad; /* at the failure, climb + */
    double pilot_delay_s;   /* the controls held after the failure (landing_def) */
    model_dyn dyn;
    model_aero aero;
    ocp_method method;
    int intervals, points; /* collocation intervals per landing; boundary heights (hv_def) */
    int processes;         /* hv_def.processes: 1 or 2 */
    int threads;           /* the ocp's threads, 1 to 8 (a sweep's worker: 1) */
    bool wheel_clearance, rate_limits;
} hv_condition_def;

/* `autorot hv`'s defaults for heli at its own mass: sea level, level flight, the landing's
 * 0.5 s delay, RB-MOD, Hermite-Simpson on 30 intervals, 12 boundary heights, two processes,
 * the ocp's default threads, no wheel clearance, no rate limits. */
void hv_condition_def_default(hv_condition_def *c, const heli_params *heli);

/* "RB-MOD, gamma = +0 deg" (with_gamma) or "RB-MOD". */
void hv_condition_label(const hv_condition_def *c, bool with_gamma, char *buf, size_t size);

/* Computes the diagram (hv_compute with the hv_def this condition gives; progress as in
 * hv_def, NULL for none). Returns hv_compute's 0 or -1; -1 with res->message also when memory
 * runs out. */
int hv_condition_solve(const hv_condition_def *c, hv_result *res,
                       void (*progress)(void *ctx, const char *stage, int done, int total),
                       void *progress_ctx);

/* One curve's object: label, model, aero, flight path, ok, message, the key points (each with
 * its solver record), the boundary, every solve and the wall time. */
json_t *hv_condition_curve_json(const hv_condition_def *c, const char *label, const hv_result *r);

/* The diagram file `autorot hv` writes: curves[0]'s object, the settings of conditions[0]
 * (helicopter, then source_key: source_path when source_key is not NULL, which file it came
 * from, then gross weight, density altitude, pilot delay, intervals, method, wheel clearance,
 * rate limits), the other curves under "curves" when n > 1, and total_wall_time_s. */
json_t *hv_condition_file_json(const hv_condition_def *conditions, const char *const *labels,
                               const hv_result *const *results, int n, const char *source_key,
                               const char *source_path);

#endif
