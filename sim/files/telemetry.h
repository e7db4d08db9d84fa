/* telemetry.h: one row of telemetry per recorded physics step, its CSV form and its hash.
 *
 * The row is SI with radians (what the simulation computes); the CSV converts angles to
 * degrees and rotor speed to rpm, and every column names its unit. The hash (FNV-1a 64 over
 * the rows' raw doubles, in column order) is what the determinism test compares: the same
 * scenario and inputs give the same hash, interactive or headless.
 */
#ifndef AUTOROT_TELEMETRY_H
#define AUTOROT_TELEMETRY_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "sim/files/atomic_file.h"
#include "sim/files/hash.h"

#define TELEMETRY_COLUMNS(X)                                                                       \
    X(time_s, "time_s", 1.0)                                                                       \
    X(time_since_failure_s, "time_since_failure_s", 1.0)                                           \
    X(distance_m, "distance_m", 1.0)                                                               \
    X(height_m, "height_m", 1.0)                                                                   \
    X(u_mps, "u_mps", 1.0)                                                                         \
    X(w_mps, "w_mps", 1.0)                                                                         \
    X(pitch_rad, "pitch_deg", TELEMETRY_DEG)                                                       \
    X(q_rad_s, "q_deg_s", TELEMETRY_DEG)                                                           \
    X(rotor_rad_s, "rotor_rpm", TELEMETRY_RPM)                                                     \
    X(collective_rad, "collective_deg", TELEMETRY_DEG)                                             \
    X(cyclic_rad, "cyclic_deg", TELEMETRY_DEG)                                                     \
    X(thrust_n, "thrust_n", 1.0)                                                                   \
    X(hforce_n, "hforce_n", 1.0)                                                                   \
    X(torque_n_m, "torque_n_m", 1.0)                                                               \
    X(engine_torque_n_m, "engine_torque_n_m", 1.0)                                                 \
    X(induced_velocity_mps, "induced_velocity_mps", 1.0)                                           \
    X(x_s, "x_s", 1.0)                                                                             \
    X(beta_c_rad, "beta_c_deg", TELEMETRY_DEG)                                                     \
    X(alpha_r_rad, "alpha_r_deg", TELEMETRY_DEG)                                                   \
    X(lambda, "lambda", 1.0)                                                                       \
    X(mu, "mu", 1.0)                                                                               \
    X(nu, "nu", 1.0)                                                                               \
    X(alpha_e_rad, "alpha_e_deg", TELEMETRY_DEG)                                                   \
    X(load_factor, "load_factor", 1.0)                                                             \
    X(power_w, "power_kw", 1e-3)                                                                   \
    X(gear_force_n, "gear_force_n", 1.0)                                                           \
    X(engine_failed, "engine_failed", 1.0)

#define TELEMETRY_DEG (180.0 / 3.14159265358979323846)
#define TELEMETRY_RPM (30.0 / 3.14159265358979323846)

/* The engine's columns (the throttle and the power recovery, sim/model/drivetrain.h), written
 * after the physics' and outside the hash: the flights flown before the throttle existed keep
 * their hash, and what the throttle does to the flight reaches the hash anyway through the
 * engine torque and the rotor speed. */
#define TELEMETRY_ENGINE_COLUMNS(X)                                                                \
    X(throttle, "throttle", 1.0)                                                                   \
    X(engine_rad_s, "engine_rpm", TELEMETRY_RPM)

typedef struct telemetry_row {
#define TELEMETRY_FIELD(field, name, scale) double field;
    TELEMETRY_COLUMNS(TELEMETRY_FIELD)
    TELEMETRY_ENGINE_COLUMNS(TELEMETRY_FIELD)
#undef TELEMETRY_FIELD
} telemetry_row;

/* Column names, in order (the physics', then the engine's), for readers and tests. */
int telemetry_column_count(void);
const char *telemetry_column_name(int i);

/* Writes the header line (column names; a first comment line carries the format). */
int telemetry_write_header(FILE *f);
/* Writes one row, converted to the header's units, with 9 significant digits. */
int telemetry_write_row(FILE *f, const telemetry_row *r);

/* The survivability gauge at a row (issue 12: `--live-ghost`), written after the physics'
 * columns and outside the hash: the hash is the physics', equal with and without the gauge for
 * the same pilot inputs. e_star is NaN (written "nan") when the plan is stale or there is none,
 * as the HUD then says "unknown"; plan_age_s is the shown plan's age (NaN without one);
 * plan_status names the latest solve's outcome ("ok", "too_short", "failed", "bad_state", or
 * "none" before the first plan); plan_iterations is its IPOPT iterations. The status string is
 * the caller's (a literal). */
typedef struct telemetry_gauge {
    double e_star;
    double plan_age_s;
    const char *plan_status;
    int plan_iterations;
} telemetry_gauge;

/* The gauge's column names, after the physics' (docs/formats.md). */
#define TELEMETRY_GAUGE_HEADER "e_star,plan_age_s,plan_status,plan_iterations"

/* The header with the gauge's columns, and a row with them. */
int telemetry_write_header_gauge(FILE *f);
int telemetry_write_row_gauge(FILE *f, const telemetry_row *r, const telemetry_gauge *g);

/* FNV-1a 64 (sim/files/hash.h) continued over the raw bytes of the row's doubles, in column
 * order; start with TELEMETRY_HASH_INIT. */
#define TELEMETRY_HASH_INIT HASH_FNV1A_INIT
uint64_t telemetry_hash_row(uint64_t h, const telemetry_row *r);

/* A telemetry CSV being written, atomically: open writes the header, telemetry_file_row is a
 * session's on_row callback (ctx: the telemetry_file), commit renames it into place and reports
 * any write error, abort leaves no file. Returns 0 or -1 (the message in f). */
/* A flight's rows kept in memory (the debriefs read them): telemetry_rows_keep is a session's
 * on_row callback (ctx: the telemetry_rows). A row that cannot be kept (out of memory) sets oom
 * and the rest are dropped; the caller reports it. Owns its array (telemetry_rows_free). */
typedef struct telemetry_rows {
    telemetry_row *rows;
    int n, cap;
    bool oom;
} telemetry_rows;

void telemetry_rows_keep(void *ctx, const telemetry_row *row);
void telemetry_rows_free(telemetry_rows *r);

typedef struct telemetry_file {
    atomic_file f;
    int failed; /* a row could not be written */
} telemetry_file;

int telemetry_file_open(telemetry_file *t, const char *path);
void telemetry_file_row(void *ctx, const telemetry_row *r);
/* The same with the gauge's columns: open writes their header, and rows are written by
 * telemetry_file_row_gauge (a live ghost's row sink, ctx: the telemetry_file). */
int telemetry_file_open_gauge(telemetry_file *t, const char *path);
void telemetry_file_row_gauge(void *ctx, const telemetry_row *r, const telemetry_gauge *g);
int telemetry_file_commit(telemetry_file *t);
void telemetry_file_abort(telemetry_file *t);

#endif
