/* flare.h: the flare of a landing after a power failure, measured (docs/debrief.md defines
 * every figure and threshold, with why).
 *
 * A flare_history is a flight from the failure to its touchdown, resampled every 10 ms: built
 * from a flight's telemetry rows (the touchdown time given by its session summary), or from the
 * optimal landing's trajectory, placed in the world by its height at the failure (its last
 * sample is its touchdown). flare_measure() finds in it
 * - the collective flare: the collective's last sustained rise before the touchdown (its start
 *   with the height, the time before the touchdown, the airspeed, the sink rate and the rotor
 *   speed there; its peak and fastest rate; the collective left at the touchdown);
 * - the cyclic flare: the pitch attitude's last sustained nose-up rotation (its start, its
 *   peak attitude and the height where it is reached);
 * - the rotor's kinetic energy at the collective flare's start, what the flare spent of it and
 *   what it could have spent above the touchdown's rotor minimum;
 * - the touchdown (the last sample) graded with sim/world/touchdown.h.
 * "Sustained" is the rules below: a rise is a run of samples whose rate (the least-squares
 * slope over 0.2 s) is at least rate_on, reaching back to where the rate first came up to
 * rate_start (where the rise began); runs rising less than run_min are noise or small
 * corrections and dropped; a run joins the one before it across a pause of at most pause_max_s
 * in which the signal gives back less than give_back of what that run gained (a dip before
 * the final rise, or a hesitation inside it); the joined rise is the flare when it rises at
 * least flare_min from its start to its peak, else the rise before it is tried. None found is
 * a valid answer ("no flare"): found is false and that flare's numbers are NaN.
 *
 * Pure: nothing prints, nothing global; units SI and radians throughout (the JSON and words in
 * pilots' units are flare_debrief.h's). A history owns its arrays (flare_history_free).
 */
#ifndef AUTOROT_APP_FLARE_H
#define AUTOROT_APP_FLARE_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/files/telemetry.h"
#include "sim/model/heli.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/touchdown.h"

/* The resampling step of a history: 100 Hz, the telemetry's default rate. */
#define FLARE_SAMPLE_S 0.01

typedef struct flare_history {
    int n;       /* samples, at t = 0, dt, 2 dt, ... and the end time last */
    double *t_s; /* time since the failure */
    double *height_m, *u_mps, *w_mps, *pitch_rad, *rotor_rad_s, *collective_rad;
    /* For the lessons' measures (app/debrief/measures.h): the distance flown since the start
     * (the optimum's: since its failure, integrated), the throttle (0 closed .. 1 open; the
     * optimum's 0) and the engine torque (the optimum's 0). */
    double *distance_m, *throttle, *engine_torque_n_m;
    bool touched_down; /* the last sample is the touchdown, not just the end of the flight */
} flare_history;

/* From telemetry rows in time order (those before the failure are skipped) up to end_s
 * (seconds since the failure: the touchdown's when touched_down, else the flight's end; NaN:
 * the last row). Returns 0, or -1 with msg (no flight after the failure, out of memory). */
int flare_history_from_rows(flare_history *h, const telemetry_row *rows, int n_rows, double end_s,
                            bool touched_down, char *msg, size_t msg_size);

/* From the optimal landing (times since the failure; its end is its touchdown), height =
 * height_at_failure_m - z. Returns 0, or -1 with msg. */
int flare_history_from_trajectory(flare_history *h, const trajectory *t, double height_at_failure_m,
                                  char *msg, size_t msg_size);

void flare_history_free(flare_history *h);

/* One signal's thresholds (docs/debrief.md says why these values). */
typedef struct flare_rise_rules {
    double rate_on_rad_s;    /* a sample is rising at this rate or faster */
    double rate_start_rad_s; /* a run's start reaches back while the rate is at least this */
    double run_min_rad;      /* a run rising less is noise or a small correction */
    double flare_min_rad;    /* a flare rises at least this much */
    double peak_tol_rad;     /* the peak's height: where the signal first comes this close to it */
} flare_rise_rules;

typedef struct flare_rules {
    double window_s;    /* the rate's and the smoothing's centred window (0.2 s) */
    double pause_max_s; /* runs join across a pause up to this long (1.5 s) */
    double give_back;   /* ... in which less than this fraction of the gain is lost (0.5) */
    flare_rise_rules collective; /* 1 deg/s (from 0.5 deg/s), 0.5 deg, 2 deg, 0.25 deg */
    flare_rise_rules pitch;      /* 2 deg/s (from 1 deg/s), 1 deg, 5 deg, 0.5 deg */
} flare_rules;

void flare_rules_default(flare_rules *r);

/* The last sustained rise of y (n samples every dt seconds): its start, its peak from the start
 * to the last sample, its fastest rate. */
typedef struct flare_rise {
    bool found;
    int start, peak;       /* sample indices */
    double max_rate_per_s; /* the fastest smoothed rate inside the rise (y's unit per second) */
} flare_rise;

/* Returns 0, or -1 (out of memory). */
int flare_last_rise(const double *y, int n, double dt, const flare_rules *r,
                    const flare_rise_rules *rr, flare_rise *out);

/* The flight's state at one sample. */
typedef struct flare_point {
    double t_s;                /* since the failure */
    double before_touchdown_s; /* to the last sample */
    double height_m, u_mps, w_mps, pitch_rad, rotor_rad_s, collective_rad;
} flare_point;

typedef struct flare_figures {
    /* The collective flare. */
    bool collective_found;
    int collective_start_sample; /* its history index, -1 none */
    flare_point collective_start;
    double collective_peak_rad, collective_peak_height_m, collective_max_rate_rad_s;
    double collective_touchdown_rad; /* at the last sample */
    double collective_reserve_rad;   /* collective_max - collective_touchdown */
    /* The cyclic flare (pitch attitude). */
    bool cyclic_found;
    int cyclic_start_sample; /* -1 none */
    flare_point cyclic_start;
    double pitch_peak_rad, pitch_peak_height_m, pitch_peak_t_s;
    /* The rotor's kinetic energy 1/2 I_R Omega^2. */
    double rotor_energy_start_j;     /* at the collective flare's start */
    double rotor_energy_touchdown_j; /* at the last sample */
    double rotor_energy_spent_j;     /* start - touchdown */
    double rotor_energy_usable_j;    /* start - at the touchdown's rotor minimum */
    /* The touchdown: the last sample, graded (verdict NONE when the flight did not touch). */
    flare_point touchdown;
    touchdown_result graded;
} flare_figures;

/* Measures h for the helicopter p (rotor inertia and nominal speed, collective range,
 * touchdown limits). Returns 0, or -1 with msg (fewer than 2 samples, out of memory). */
int flare_measure(const flare_history *h, const heli_params *p, const flare_rules *r,
                  flare_figures *out, char *msg, size_t msg_size);

/* The rotor's kinetic energy at omega. */
double flare_rotor_energy_j(const heli_params *p, double omega_rad_s);

#endif
