/* hv.h: the height-velocity diagram from the optimal landing (docs/model.md 15.4-15.6).
 *
 * Everything is built on E*(h, u), the least touchdown ellipse of the landing problem from
 * powered flight at height h and speed u (safe iff E* <= 1), solved with warm starts along
 * the way:
 * - the hover points: E*(h, 0) over a scan of heights; the low-hover point is the largest
 *   safe height below the unsafe stretch, the high-hover point the smallest safe height above
 *   it, each refined by bisection;
 * - the boundary: at log-spaced heights between them, the least safe speed
 *   u_b(h) = min{u : E* <= 1} by regula falsi on E* - 1, each height continued from the last;
 * - the knee: the largest u_b (the bilevel problem of Eq. 16c solved as a sweep, as docs/model.md
 *   15.6 allows), refined with a parabola and one more solve. With docs/model.md's estimates the
 *   boundary speed keeps growing below the 40 kt plateau at 50-90 ft, because a low, fast
 *   failure cannot shed its speed below the 30 mph limit in time (the paper says its S-58 has
 *   no such high-speed region), so the knee sits low, near the low-hover point; see
 *   docs/model-notes.md. Heights unsafe up to speed_max are counted, not plotted.
 * The sweep runs in two forked processes (Debian's IPOPT solves one problem at a time per
 * process): the two hover points, then the two halves of the boundary. A failed solve is
 * retried cold; one that still fails is recorded and its point skipped. The result owns no
 * heap memory. SI units; progress reaches an optional callback (in the parent).
 */
#ifndef AUTOROT_HV_H
#define AUTOROT_HV_H

#include <stddef.h>

#include "sim/optimal/landing.h"

#define HV_MAX_POINTS 64
#define HV_MAX_SOLVES 400

typedef enum hv_branch { HV_LOWER = 0, HV_UPPER, HV_KEY } hv_branch;

typedef struct hv_solve {
    double height_m, speed_mps;
    double ellipse; /* E* */
    ocp_status status;
    int iterations;
    double solve_time_s;
    int warm; /* 1 if warm-started */
} hv_solve;

typedef struct hv_point {
    double speed_mps, height_m;
    hv_branch branch;
    int solves; /* solves spent on this point */
} hv_point;

/* Fill with hv_def_default, then change fields (sim/model/def_stamp.h). */
typedef struct hv_def {
    unsigned stamp;      /* set by hv_def_default (DEF_STAMP); do not set */
    landing_def landing; /* model (dynamics, aerodynamics), limits, intervals, delay, gamma */
    double height_min_m; /* hover scan range */
    double height_max_m;
    double speed_max_mps; /* upper bracket of the boundary speeds */
    int boundary_points;  /* heights on the boundary between the hover points, >= 12 */
    double tolerance;     /* on E* - 1 for the bisections and regula falsi */
    int processes;        /* 1 or 2 (default 2) */
    void (*progress)(void *ctx, const char *stage, int done, int total);
    void *progress_ctx;
} hv_def;

/* Defaults: 30 intervals, 3 ft to 1500 ft, speeds to 60 kt, 12 boundary heights, tolerance
 * 0.01, two processes; the caller sets landing (model, limits). hv_compute refuses a
 * definition this did not fill. */
void hv_def_default(hv_def *d);

typedef struct hv_result {
    int ok; /* the three key points were found */
    char message[256];
    double low_hover_m, high_hover_m;
    double knee_speed_mps, knee_height_m;
    int n_points;
    hv_point points[HV_MAX_POINTS]; /* the boundary by increasing height, from the low-hover
                                       point to the high-hover point (both HV_KEY, speed 0) */
    int unsafe_to_speed_max;        /* boundary heights with no safe speed up to speed_max */
    int n_solves;
    hv_solve solves[HV_MAX_SOLVES]; /* every solve, in order */
    int failed_solves;
    double wall_time_s;
} hv_result;

/* Computes the diagram. Returns 0 when the key points were found, -1 otherwise (the result
 * still holds what was computed and the message says what is missing). */
int hv_compute(const hv_def *def, hv_result *out);

const char *hv_branch_name(hv_branch b);

#endif
