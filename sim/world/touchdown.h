/* touchdown.h: grading a touchdown against the helicopter's limits.
 *
 * safe:  (u/u_s)^2 + (w/w_s)^2 <= 1 (the paper's ellipse, Eq. 18), pitch inside the nose-down
 *        and tail-strike limits, rotor speed above its touchdown minimum;
 * hard:  outside the ellipse but within crash_factor times it (by default 2.25, the 1.5
 *        ultimate factor on both limit speeds), or rolling backwards;
 * crash: beyond that, a tail strike or nose-over attitude, or a rotor too slow to cushion.
 * The reason names the figure that decided it and its limit, in pilots' units.
 * Skids (heli_params.gear_kind) are judged for skids: the nose-up limit is where the tail-rotor
 * guard strikes behind the heels, the nose-down one where the toes dig in, a backward slide digs
 * the heels in; and the ground run after the touchdown counts too (touchdown_ground_crash: the
 * guard on the ground, or a nose-over in the slide). Wheels have no ground-run rule.
 */
#ifndef AUTOROT_TOUCHDOWN_H
#define AUTOROT_TOUCHDOWN_H

#include "sim/model/heli.h"

typedef enum touchdown_verdict {
    TOUCHDOWN_NONE = 0, /* no touchdown (yet) */
    TOUCHDOWN_SAFE,
    TOUCHDOWN_HARD,
    TOUCHDOWN_CRASH,
} touchdown_verdict;

typedef struct touchdown_result {
    touchdown_verdict verdict;
    char reason[192];
    double t_s;          /* world time of the first gear contact */
    double u_mps, w_mps; /* c.g. horizontal speed and rate of descent */
    double pitch_rad;
    double omega_rad_s;
    double ellipse; /* E = (u/u_s)^2 + (w/w_s)^2 */
} touchdown_result;

/* Grades a touchdown with the limits held in p (touchdown_* fields). */
void touchdown_grade(const heli_params *p, double t_s, double u_mps, double w_mps, double pitch_rad,
                     double omega_rad_s, touchdown_result *out);

const char *touchdown_verdict_name(touchdown_verdict v);

/* What can still crash a skid helicopter on the ground. */
typedef enum touchdown_ground_event {
    TOUCHDOWN_GUARD_STRIKE, /* the tail-rotor guard on the ground */
    TOUCHDOWN_NOSE_OVER,    /* the attitude below touchdown_pitch_min_rad in the slide */
} touchdown_ground_event;

/* Turns out (a graded touchdown: its figures stay) into a crash by ev, after_s seconds after
 * the first contact (0: at it, the guard touching first), with the pitch at that moment. */
void touchdown_ground_crash(const heli_params *p, touchdown_ground_event ev, double after_s,
                            double pitch_rad, touchdown_result *out);

#endif
