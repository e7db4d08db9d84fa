/* sweep_manifest.h: a sweep's conditions, their input hashes and the files of its directory.
 *
 * sweep_manifest_from_plan expands a plan into its conditions, in a fixed order (aerodynamics,
 * dynamics, flight-path angle, pilot delay, density altitude, then the weights), applying the
 * far-27.87 rule: at each altitude (and model) the top weight is the lower of the weight axis's
 * largest and the highest weight that hovers out of ground effect (the model's own powered
 * trim at 0 kt with the engine's power: sweep_hover_oge_weight); the axis's weights above it
 * are dropped, since a diagram that starts from hover needs the hover, and the top weight
 * itself is added, heaviest first. Each condition's input hash (FNV-1a 64 over the helicopter
 * file's bytes, the condition's values and the H-V settings) names its output file.
 *
 * A sweep directory DIR holds (docs/formats.md):
 *   manifest.json         the conditions, in order: what every executor and the merge read
 *   helicopter.json       a copy of the helicopter file, which every condition loads
 *   conditions/HASH.json  one condition's diagram: autorot hv's file plus "input_hash"
 *   family.json, figures/ the merge (sweep_merge.h)
 *   sweep.sbatch, merge.sbatch, slurm/, logs/   the Slurm executor's (sweep_exec.h)
 * Every file is written atomically; a condition's output counts as done only when it parses
 * and carries its condition's input hash, so a half-written or foreign file is never taken.
 *
 * The manifest owns its arrays (sweep_manifest_free). Values in the files' units (kg, ft,
 * deg, s), rounded to 12 significant digits, so that they read back bit for bit.
 */
#ifndef AUTOROT_SWEEP_MANIFEST_H
#define AUTOROT_SWEEP_MANIFEST_H

#include <stdbool.h>
#include <stddef.h>

#include <jansson.h>

#include "app/sweep/hv_condition.h"
#include "app/sweep/sweep_plan.h"

#define SWEEP_MANIFEST_FORMAT  "autorot-sweep-manifest"
#define SWEEP_MANIFEST_VERSION 1
#define SWEEP_HASH_LEN         16

typedef struct sweep_condition {
    int index; /* in the manifest's order */
    double gross_weight_kg, density_altitude_ft, flight_path_deg, pilot_delay_s;
    model_aero aero;
    model_dyn dyn;
    char hash[SWEEP_HASH_LEN + 1]; /* the input hash, 16 hex digits */
} sweep_condition;

/* The far-27.87 rule at one density altitude and model. */
typedef struct sweep_oge {
    model_aero aero;
    model_dyn dyn;
    double density_altitude_ft;
    double hover_oge_weight_kg; /* the highest weight that hovers OGE, to the kg below */
    bool hovers_at_limit;       /* it hovers at the plan's weight limit: that limit, a bound */
    double top_weight_kg;       /* min(the weight axis's largest, hover_oge_weight_kg) */
} sweep_oge;

typedef struct sweep_manifest {
    char name[128];
    char description[1024];
    char helicopter[HELI_NAME_MAX];
    char heli_hash[SWEEP_HASH_LEN + 1]; /* FNV-1a 64 of the helicopter file's bytes */
    sweep_rule rule;
    sweep_hv hv;
    sweep_axis weight_kg, altitude_ft, flight_path_deg, delay_s; /* the plan's axes */
    int n_aero, n_dyn;
    model_aero aero[2];
    model_dyn dyn[2];
    int n_oge;
    sweep_oge *oge; /* the rule's table (n_oge 0 without the rule) */
    int n;
    sweep_condition *c;
} sweep_manifest;

/* Expands the plan (the rule needs trims: milliseconds each). Returns 0, or -1 with err
 * filled (a rule that leaves a weight outside the plan's limits names the plan's "rule"). */
int sweep_manifest_from_plan(const sweep_plan *p, sweep_manifest *m, file_error *err);

void sweep_manifest_free(sweep_manifest *m);

/* The highest weight (to the kg below) in [lo_kg, hi_kg] at which heli trims in hover at
 * density_altitude_ft within the engine's power: 0 with *w_kg (hi_kg and *at_hi when it hovers
 * there), -1 when it does not hover even at lo_kg (msg says why). */
int sweep_hover_oge_weight(const heli_params *heli, double density_altitude_ft, model_aero aero,
                           model_dyn dyn, double lo_kg, double hi_kg, double *w_kg, bool *at_hi,
                           char *msg, size_t msg_size);

/* "DIR/rel" into buf; -1 if it does not fit. */
int sweep_path(const char *dir, const char *rel, char *buf, size_t size);

/* Creates DIR (and its parents), DIR/conditions and DIR/figures. Returns 0 or -1 with msg. */
int sweep_dir_prepare(const char *dir, char *msg, size_t msg_size);

/* Writes DIR/manifest.json and DIR/helicopter.json (heli_text: the helicopter file's bytes).
 * Returns 0 or -1 with msg. */
int sweep_manifest_write(const sweep_manifest *m, const char *heli_text, size_t heli_len,
                         const char *dir, char *msg, size_t msg_size);

/* Reads DIR/manifest.json and the helicopter copy it names (heli, optional, receives it; its
 * bytes must hash to the manifest's). Returns 0, or -1 with msg ("not a sweep directory"...). */
int sweep_manifest_load(const char *dir, sweep_manifest *m, heli_params *heli, char *msg,
                        size_t msg_size);

/* Adds the manifest's description of the sweep (everything but the conditions: name,
 * helicopter, rule, H-V settings, axes, the rule's hover weights) to o, in that order. */
void sweep_manifest_header_set(json_t *o, const sweep_manifest *m);
/* One condition's values: input_hash, the four numbers, aero, model. */
json_t *sweep_condition_json(const sweep_condition *c);
void sweep_condition_set(json_t *o, const sweep_condition *c); /* the same keys, into o */
/* "5900 kg, 3000 ft, +0 deg, 0.5 s, RB-MOD" */
void sweep_condition_text(const sweep_condition *c, char *buf, size_t size);

/* The condition's hv_condition_def: the manifest's helicopter at the condition's weight, one
 * process and one ocp thread (a sweep's workers share the cores among conditions). */
void sweep_condition_def(const sweep_manifest *m, const sweep_condition *c, const heli_params *heli,
                         hv_condition_def *out);

typedef enum sweep_out_state {
    SWEEP_OUT_MISSING = 0, /* no file, or not this condition's (it will be computed) */
    SWEEP_OUT_OK,          /* the diagram */
    SWEEP_OUT_FAILED       /* the diagram could not be computed; its message says why */
} sweep_out_state;

/* The state of c's output in DIR; with out (may be NULL) the parsed file when not missing
 * (the caller releases it), with msg the failure's message. */
sweep_out_state sweep_output_state(const char *dir, const sweep_condition *c, json_t **out,
                                   char *msg, size_t msg_size);

/* Computes c and writes DIR/conditions/HASH.json. Returns 0 (the diagram), 1 (it failed:
 * written with ok false, message in msg), or -1 (it could not be written: msg). */
int sweep_run_condition(const char *dir, const sweep_manifest *m, const heli_params *heli,
                        const sweep_condition *c, double *wall_s, char *msg, size_t msg_size);

#endif
