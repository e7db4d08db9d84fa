/* sweep_plan.h: the sweep plan file (`autorot-sweep`, docs/formats.md), loaded and validated.
 *
 * A plan names a helicopter file (relative to the plan's directory), the axes of the family
 * (gross weight, density altitude, flight-path angle, pilot delay, aerodynamics, dynamics),
 * each a single value, a list or a range {from, to, step}, the H-V settings every condition
 * shares (autorot hv's options), and optionally the rule "far-27.87" (sweep_manifest.h applies
 * it: it needs the model's trim). Every value is checked here, before any work: an unknown
 * axis, an empty range, a weight outside 0.5 to 1.3 times the helicopter's or one its landing
 * gear cannot carry, a density altitude outside -1000 to 10000 ft and so on fill a file_error
 * with the file, the line, the field, the value and the allowed range.
 *
 * No physics beyond the gear's static limit (heli.h), so that the parser can be fuzzed on its
 * own. Axis values are in the file's units (kg, ft, deg, s), each rounded to the 12 significant
 * digits the manifest writes, so that a value read back from the manifest is the same double.
 * The plan owns the helicopter file's bytes (sweep_plan_free).
 */
#ifndef AUTOROT_SWEEP_PLAN_H
#define AUTOROT_SWEEP_PLAN_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/files/file_error.h"
#include "sim/model/heli.h"
#include "sim/model/model.h"
#include "sim/optimal/ocp.h"

#define SWEEP_PLAN_FORMAT  "autorot-sweep"
#define SWEEP_PLAN_VERSION 1
#define SWEEP_AXIS_MAX     200 /* values on one axis */
#define SWEEP_PATH_MAX     1024

typedef enum sweep_rule { SWEEP_RULE_NONE = 0, SWEEP_RULE_FAR_27_87 } sweep_rule;

const char *sweep_rule_name(sweep_rule r); /* "none", "far-27.87" */

typedef struct sweep_axis {
    int n;
    double v[SWEEP_AXIS_MAX]; /* in the file's unit, in the file's order, no repeats */
} sweep_axis;

/* The H-V settings every condition shares (autorot hv's options of the same names). */
typedef struct sweep_hv {
    int intervals;     /* 10 to 200, default 30 */
    int points;        /* 12 to 40, default 12 */
    ocp_method method; /* default Hermite-Simpson */
    bool wheel_clearance, rate_limits;
} sweep_hv;

typedef struct sweep_plan {
    char file[SWEEP_PATH_MAX]; /* the plan's path as given */
    char name[128];
    char description[1024];
    char heli_path[SWEEP_PATH_MAX]; /* resolved against the plan's directory */
    char *heli_text;                /* the helicopter file's bytes, owned */
    size_t heli_len;
    heli_params heli;
    sweep_axis weight_kg, altitude_ft, flight_path_deg, delay_s;
    int n_aero, n_dyn;
    model_aero aero[2];
    model_dyn dyn[2];
    sweep_rule rule;
    sweep_hv hv;
    /* The allowed gross weights, for messages and the rule: [weight_min_kg, weight_max_kg]
     * and below gear_weight_max_kg. */
    double weight_min_kg, weight_max_kg, gear_weight_max_kg;
} sweep_plan;

/* The axes' limits (docs/formats.md). */
#define SWEEP_ALTITUDE_MIN_FT   -1000.0
#define SWEEP_ALTITUDE_MAX_FT   10000.0
#define SWEEP_GAMMA_MAX_DEG     10.0
#define SWEEP_DELAY_MAX_S       5.0
#define SWEEP_WEIGHT_MIN_FACTOR 0.5 /* of the helicopter file's mass */
#define SWEEP_WEIGHT_MAX_FACTOR 1.3

/* Loads and validates the plan at path. Returns 0, or -1 with err filled (and p holding
 * nothing to free). */
int sweep_plan_load(const char *path, sweep_plan *p, file_error *err);

/* The same for len bytes already read (file names the plan in messages and locates the
 * helicopter file). */
int sweep_plan_parse(const char *file, const char *text, size_t len, sweep_plan *p,
                     file_error *err);

void sweep_plan_free(sweep_plan *p);

/* The plan's conditions before any rule: the product of the axes' sizes. */
long sweep_plan_product(const sweep_plan *p);

/* v rounded to the 12 significant digits the sweep's files keep. */
double sweep_round12(double v);

#endif
