/* measures.h: what an instructor measures in an autorotation, as pure functions of a flight's
 * telemetry (the lessons' standards compare them with tolerances: app/lesson/lesson_grade.h).
 * docs/lessons.md defines every measure, its unit, its phases and where its definition comes
 * from; this file is the flare debrief's family (app/debrief/flare.h), on the same resampled
 * history and with the same flare detector.
 *
 * A measure_flight is built once from a flight's telemetry rows (in time order, every 10 ms as
 * the session gives them by default: the flight is resampled every FLARE_SAMPLE_S) and its
 * session summary: the history from the power failure to the end, the flare (flare.h) up to the
 * end of the autorotation (the touchdown, or the engine driving the rotor again after the
 * throttle was opened for a power recovery), and the phases:
 *   entry       the failure to ENTRY_ESTABLISH_S after the entry delay (or ENTRY_NONE_S when
 *               the collective never went down);
 *   glide       the entry's end to the flare's start (the earlier of the cyclic and collective
 *               flares), or to the end of the autorotation (always, for a power recovery at
 *               altitude: measure_context.no_flare);
 *   flare       the flare's start to the end of the autorotation;
 *   autorotation the failure to the end of the autorotation;
 *   recovery    the throttle opened to the end of the flight;
 *   flight      the failure to the end of the flight;
 *   gate        the instant the wheels first descend through a gate's height (measure_eval_at);
 *   touchdown   the touchdown (the session's graded contact).
 * A measure is then evaluated in a phase. Series measures (rotor speed, airspeed, rate of
 * descent) take a band and report its excursions: how long the longest lasted and how long
 * they lasted together, so that a standard can tell a brief excursion from a sustained one.
 *
 * Values are SI (the rotor speed as a ratio of Omega_0); measure_info gives each measure's unit
 * and the factor from SI to it, for the files and the JSON. Pure: nothing prints, nothing
 * global, no clock, no files. The flight owns its histories (measure_flight_destroy); the rows,
 * summary and parameters are read during measure_flight_create only (the parameters are copied).
 */
#ifndef AUTOROT_APP_MEASURES_H
#define AUTOROT_APP_MEASURES_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/files/telemetry.h"
#include "sim/model/heli.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/session.h"

/* The entry (docs/lessons.md says why): the collective has moved down when it is 0.5 deg below
 * its value at the failure; the autorotation is established 3 s later; without an entry the
 * phase lasts 5 s. */
#define MEASURE_ENTRY_DROP_RAD    (0.5 * 3.14159265358979323846 / 180.0)
#define MEASURE_ENTRY_ESTABLISH_S 3.0
#define MEASURE_ENTRY_NONE_S      5.0
/* A series is "consistently" outside its band when its excursions add up to more than its
 * allowance and this fraction of the phase (docs/lessons.md). */
#define MEASURE_CONSISTENT_FRACTION 0.2
/* The throttle counts as opened (the recovery begun) at half its travel, after it was closed
 * below that. */
#define MEASURE_THROTTLE_OPEN 0.5

typedef enum measure_phase {
    MEASURE_PHASE_ENTRY = 0,
    MEASURE_PHASE_GLIDE,
    MEASURE_PHASE_FLARE,
    MEASURE_PHASE_AUTOROTATION,
    MEASURE_PHASE_RECOVERY,
    MEASURE_PHASE_FLIGHT,
    MEASURE_PHASE_GATE,
    MEASURE_PHASE_TOUCHDOWN,
    MEASURE_PHASES,
} measure_phase;

typedef enum measure_id {
    /* Series: a band, excursions (any time phase; at a gate, the value there). */
    MEASURE_ROTOR = 0,    /* rotor_percent */
    MEASURE_AIRSPEED,     /* airspeed_kt */
    MEASURE_DESCENT_RATE, /* descent_rate_fpm */
    /* Over a time phase. */
    MEASURE_ROTOR_MIN,      /* rotor_min_percent */
    MEASURE_ROTOR_MAX,      /* rotor_max_percent */
    MEASURE_AIRSPEED_MEAN,  /* airspeed_mean_kt */
    MEASURE_ROTOR_RECOVERY, /* rotor_recovery_s */
    /* Events. */
    MEASURE_ENTRY_DELAY,         /* entry_delay_s */
    MEASURE_CYCLIC_FLARE_HEIGHT, /* cyclic_flare_height_ft */
    MEASURE_COLLECTIVE_PULL_HEIGHT,
    MEASURE_LEVEL_HEIGHT,
    MEASURE_CYCLIC_FLARE_VS_OPTIMAL,
    MEASURE_COLLECTIVE_PULL_VS_OPTIMAL,
    MEASURE_TOUCHDOWN_SINK,
    MEASURE_TOUCHDOWN_SPEED,
    MEASURE_TOUCHDOWN_PITCH,
    MEASURE_TOUCHDOWN_ROTOR,
    MEASURE_TOUCHDOWN_ELLIPSE,
    MEASURE_TOUCHDOWN_ELLIPSE_VS_OPTIMAL,
    MEASURE_TOUCHDOWN_DISTANCE,
    MEASURE_RECOVERY_MIN_HEIGHT,
    MEASURE_HOVER_HEIGHT,
    MEASURE_HOVER_DRIFT,
    MEASURE_HOVER_DISTANCE,
    MEASURE_COUNT,
} measure_id;

typedef struct measure_info {
    const char *name;      /* in the lesson files: "airspeed_kt" */
    const char *unit;      /* "kt" */
    double per_si;         /* the unit per SI unit (kt per m/s) */
    double tol_lo, tol_hi; /* a tolerance must lie in this range (the unit's) */
    unsigned phases;       /* 1 << measure_phase for each phase it may be evaluated in */
    bool series;           /* takes a band and reports excursions */
    bool needs_optimum;    /* compares with the optimal landing */
    bool needs_point;      /* needs the designated point */
    const char *what;      /* one line */
} measure_info;

const measure_info *measure_info_of(measure_id m);
/* The id of a name, or -1. */
int measure_from_name(const char *name);
const char *measure_phase_name(measure_phase p);
int measure_phase_from_name(const char *name);
/* "entry, glide, ..." of a phase mask, into buf. */
const char *measure_phases_text(unsigned phases, char *buf, size_t size);

/* What the flight is measured against besides its own history. */
typedef struct measure_context {
    bool has_point;
    double point_x_m;          /* the designated point, distance from the start */
    const trajectory *optimum; /* the optimal landing from the failure, or NULL */
    double optimum_height_at_failure_m;
    bool no_flare; /* a power recovery at altitude: no flare, the glide lasts to the recovery */
} measure_context;

typedef struct measure_flight measure_flight;

/* Builds the flight. Returns NULL with msg (no telemetry after a failure, out of memory). */
measure_flight *measure_flight_create(const telemetry_row *rows, int n_rows,
                                      const session_summary *sum, const heli_params *p,
                                      const measure_context *ctx, char *msg, size_t msg_size);
void measure_flight_destroy(measure_flight *f);

/* A phase's times since the failure; false when the flight has none (no glide, no
 * touchdown, no recovery...). */
bool measure_phase_span(const measure_flight *f, measure_phase ph, double *t0_s, double *t1_s);

/* How the flight ended. */
typedef enum measure_ending {
    MEASURE_END_NONE = 0, /* neither (the time limit, out of the envelope, an error) */
    MEASURE_END_TOUCHDOWN,
    MEASURE_END_HOVER, /* a power recovery to a steady hover */
    MEASURE_END_CLIMB, /* a power recovery climbing away */
} measure_ending;
measure_ending measure_flight_ending(const measure_flight *f);
const char *measure_ending_name(measure_ending e);

/* A band for a series (SI; -HUGE_VAL / HUGE_VAL for an open side). */
typedef struct measure_band {
    double lo, hi;
} measure_band;

typedef struct measure_value {
    bool known;   /* false: the flight has no such thing (no flare, no touchdown, ...) */
    double value; /* SI; series: the longest excursion in s */
    char why[96]; /* when unknown: why ("no collective flare", "no optimal landing") */
    /* Series only. */
    double min, max, mean;     /* SI, over the phase */
    double longest_s, total_s; /* the longest excursion outside the band, and all of them */
    double phase_s;            /* the phase's duration */
    int excursions;
} measure_value;

/* Evaluates m in phase ph (which its info allows; not GATE: measure_eval_at). band: for a
 * series (else ignored). Returns 0, or -1 when m does not apply to ph (a programmer's error). */
int measure_eval(const measure_flight *f, measure_id m, measure_phase ph, const measure_band *band,
                 measure_value *out);

/* The gate: the first time since the failure the wheels descend to height_m (false: never,
 * or they started below it); a series measure's value there. */
bool measure_gate_time(const measure_flight *f, double height_m, double *t_s);
int measure_eval_at(const measure_flight *f, measure_id m, double t_s, measure_value *out);

/* The throttle opened (MEASURE_THROTTLE_OPEN) after it was closed: its time since the
 * failure, or false. */
bool measure_throttle_opened(const measure_flight *f, double *t_s);

#endif
