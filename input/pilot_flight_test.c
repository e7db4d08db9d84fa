/* pilot_flight_test.c: a pilot who flies power failures like the paper's test pilot.
 *
 * The rules, in order of the flight (heights are wheel heights above the ground):
 * 1. Powered: trim collective; the cyclic holds the trim attitude (Theta and q feedback).
 * 2. Failure: both controls held where they were for the scenario's reaction delay.
 * 3. Entry and glide: the collective goes down to collective_down over lower_time, then
 *    governs the rotor speed (0.3 rad of collective per unit of speed-ratio error: more when
 *    it overspeeds); the cyclic flies the attitude that holds glide_speed (the autorotation
 *    attitude at that speed, 1 deg nose-up per 1.5 m/s too fast, diving up to 15 deg from a
 *    hover to build speed).
 * 4. Cyclic flare, from flare_height or 3 s to the ground at the present rate of descent,
 *    whichever comes first: the speed is flown down a straight line in height to 10 kt at the
 *    10 ft level-off, the cyclic raising the nose by 1 deg per 0.35 m/s of excess speed (0 to
 *    20 deg); the collective keeps governing the rotor, which the flare speeds up.
 * 5. Collective flare (the pull), from pull_height or 1.5 s to the ground, whichever comes
 *    first: the collective arrests the descent, flying the rate of descent down a line from
 *    its value at the pull to 1.5 ft/s at the ground (0.5 rad per m/s of excess descent),
 *    raised no faster than collective_down to flare_collective in flare_time and never above
 *    it. The default pull height is 35 ft; from the 600 ft hover the shipped scenario has it
 *    pull at 60 ft, higher and earlier than the optimum (about 45 ft and 2.5 s before the
 *    touchdown, docs/debrief.md), the early collective flare the paper found in its flight test
 *    (Figs. 10-11, conclusion 2), which spends the rotor's energy before the cushion.
 * 6. Level-off below 10 ft: the cyclic brings the attitude to 3 deg nose-up for a tail-wheel
 *    first touchdown; the pull goes on.
 * 7. On the ground: collective down over 1 s, attitude level.
 * The gains and heights were chosen by a search over the first scenario set (see
 * tests/world/test_session.c): safe from every forward-flight failure outside the H-V
 * region, hard from a 600 ft hover, safe from 800 ft.
 * The pilot reads true height and airspeed (a test pilot with a radar altimeter).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "input/pilots.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"

typedef enum ft_phase {
    FT_POWERED,
    FT_DELAY,
    FT_GLIDE,
    FT_FLARE,
    FT_PULL,
    FT_LEVEL,
    FT_GROUND
} ft_phase;

typedef struct ft_pilot {
    scenario_flight_test ft;
    double glide_pitch_rad, glide_cyclic_rad, glide_collective_rad; /* autorotation trim */
    ft_phase phase;
    double held_collective, held_cyclic; /* at the failure */
    double phase_start_s;                /* time since failure when the phase began */
    double phase_start_collective;       /* collective when the phase began */
    double last_collective, last_cyclic;
    double flare_entry_speed;  /* speed when the cyclic flare began */
    double pull_entry_descent; /* rate of descent when the pull began */
    double flare_entry_height; /* height when the cyclic flare began */
    double pull_entry_height;  /* height when the pull began */
    char msg[128];
} ft_pilot;

/* Attitude-hold gains: 0.5 rad of cyclic per rad of attitude error and 0.3 s of rate damping
 * give the S-58 model a well-damped short period (tested in tests/world). */
#define FT_KP                     0.5
#define FT_KD                     0.3
#define FT_LEVEL_HEIGHT_M         (10.0 * UNITS_M_PER_FT)
#define FT_TOUCHDOWN_PITCH_RAD    (3.0 * UNITS_RAD_PER_DEG)
#define FT_FLARE_PITCH_MAX_RAD    (20.0 * UNITS_RAD_PER_DEG)
#define FT_DIVE_PITCH_MIN_RAD     (-15.0 * UNITS_RAD_PER_DEG)
#define FT_FLARE_TIME_TO_GROUND_S 3.0
#define FT_PULL_TIME_TO_GROUND_S  1.5
#define FT_TOUCHDOWN_SPEED_MPS    (10.0 * UNITS_MPS_PER_KT)
#define FT_CUSHION_DESCENT_MPS    (1.5 * UNITS_MPS_PER_FPS)
/* The time from one call to the next: the physics step. */
#define FT_STEP_ESTIMATE_S(obs) ((obs)->step_s)

static double ft_ramp(double from, double to, double t, double duration)
{
    if (duration <= 0.0 || t >= duration) return to;
    if (t <= 0.0) return from;
    return from + (to - from) * t / duration;
}

static double ft_cyclic_for(const ft_pilot *p, double pitch_cmd, const world_snapshot *sn)
{
    return p->glide_cyclic_rad + FT_KP * (pitch_cmd - sn->s.pitch_rad) - FT_KD * sn->s.q_rad_s;
}

/* Collective after the delay: down to collective_down over lower_time, then governing the
 * rotor: 0.3 rad per unit of rotor-speed ratio error (3 % overspeed: 0.5 deg more). */
static double ft_governed_collective(const ft_pilot *p, double dt_phase, double om_ratio)
{
    if (dt_phase < p->ft.lower_time_s)
        return ft_ramp(p->phase_start_collective, p->ft.collective_down_rad, dt_phase,
                       p->ft.lower_time_s);
    return p->ft.collective_down_rad + 0.3 * (om_ratio - 1.0);
}

/* Attitude that holds a speed: the glide attitude, 1 deg nose-up per 1.5 m/s too fast,
 * diving at most 15 deg nose-down to build speed from a hover. */
static double ft_speed_attitude(const ft_pilot *p, double u, double u_target)
{
    const double cmd = p->glide_pitch_rad + 0.0116 * (u - u_target);
    return fmin(fmax(cmd, FT_DIVE_PITCH_MIN_RAD), 10.0 * UNITS_RAD_PER_DEG);
}

/* Flare attitude: 1 deg nose-up per 0.35 m/s above the speed schedule, 0 to 20 deg. */
static double ft_flare_attitude(const ft_pilot *p, double u, double u_target)
{
    const double cmd = p->glide_pitch_rad + 0.05 * (u - u_target);
    return fmin(fmax(cmd, 0.0), FT_FLARE_PITCH_MAX_RAD);
}

/* The flare's speed schedule: a straight line in height from the speed at the flare's start
 * to the touchdown speed at the level-off height. */
static double ft_flare_speed(const ft_pilot *p, double h)
{
    double frac = (h - FT_LEVEL_HEIGHT_M) / (p->flare_entry_height - FT_LEVEL_HEIGHT_M);
    frac = fmin(fmax(frac, 0.0), 1.0);
    return FT_TOUCHDOWN_SPEED_MPS + frac * (p->flare_entry_speed - FT_TOUCHDOWN_SPEED_MPS);
}

static void ft_enter(ft_pilot *p, ft_phase ph, double t)
{
    p->phase = ph;
    p->phase_start_s = t;
    p->phase_start_collective = p->last_collective;
}

static int ft_controls(void *self, const pilot_obs *obs, double *th0, double *ths)
{
    ft_pilot *p = self;
    const world_snapshot *sn = obs->snap;
    const double t = obs->t_since_failure_s;
    const double h = sn->height_m, u = sn->s.u_mps;
    const double om_ratio = sn->s.omega_rad_s / obs->heli->rotor_speed_rad_s;

    if (!obs->engine_failed) {
        p->phase = FT_POWERED;
        *th0 = obs->trim_collective_rad;
        /* Hold the trim attitude. */
        *ths = obs->trim_cyclic_rad + FT_KP * (obs->trim_pitch_rad - sn->s.pitch_rad) -
               FT_KD * sn->s.q_rad_s;
        p->last_collective = *th0;
        p->last_cyclic = *ths;
        return 0;
    }
    if (p->phase == FT_POWERED) {
        p->held_collective = p->last_collective;
        p->held_cyclic = p->last_cyclic;
        ft_enter(p, FT_DELAY, t);
    }
    if (obs->on_ground && p->phase != FT_GROUND) ft_enter(p, FT_GROUND, t);
    if (p->phase == FT_DELAY && t >= obs->pilot_delay_s) ft_enter(p, FT_GLIDE, t);
    const double w_down = fmax(sn->s.w_mps, 0.0);
    const double tf = FT_FLARE_TIME_TO_GROUND_S, tp = FT_PULL_TIME_TO_GROUND_S;
    if (p->phase == FT_GLIDE && h <= fmax(p->ft.flare_height_m, tf * w_down)) {
        ft_enter(p, FT_FLARE, t);
        p->flare_entry_speed = u;
        p->flare_entry_height = h;
    }
    if ((p->phase == FT_FLARE || p->phase == FT_GLIDE) &&
        h <= fmax(p->ft.pull_height_m, tp * w_down)) {
        if (p->phase == FT_GLIDE) {
            p->flare_entry_speed = u;
            p->flare_entry_height = fmax(h, FT_LEVEL_HEIGHT_M + 1.0);
        }
        ft_enter(p, FT_PULL, t);
        p->pull_entry_descent = fmax(sn->s.w_mps, FT_CUSHION_DESCENT_MPS);
        p->pull_entry_height = fmax(h, 1.0);
    }
    if (p->phase == FT_PULL && h <= FT_LEVEL_HEIGHT_M) {
        const double start = p->phase_start_s, col = p->phase_start_collective;
        ft_enter(p, FT_LEVEL, t);
        p->phase_start_s = start; /* the pull goes on through the level-off */
        p->phase_start_collective = col;
    }

    const double dt_phase = t - p->phase_start_s;
    switch (p->phase) {
    case FT_POWERED:
    case FT_DELAY:
        *th0 = p->held_collective;
        *ths = p->held_cyclic;
        break;
    case FT_GLIDE:
        *th0 = ft_governed_collective(p, dt_phase, om_ratio);
        *ths = ft_cyclic_for(p, ft_speed_attitude(p, u, p->ft.glide_speed_mps), sn);
        break;
    case FT_FLARE: {
        p->phase_start_s = fmin(p->phase_start_s, t); /* keep governing from the glide */
        *th0 = p->ft.collective_down_rad + 0.3 * (om_ratio - 1.0);
        *ths = ft_cyclic_for(p, ft_flare_attitude(p, u, ft_flare_speed(p, h)), sn);
        break;
    }
    case FT_PULL:
    case FT_LEVEL: {
        const double frac = fmax(h, 0.0) / p->pull_entry_height;
        const double w_target =
            FT_CUSHION_DESCENT_MPS + frac * (p->pull_entry_descent - FT_CUSHION_DESCENT_MPS);
        const double wanted =
            p->ft.collective_down_rad + 0.3 * (om_ratio - 1.0) + 0.5 * (sn->s.w_mps - w_target);
        const double rate =
            (p->ft.flare_collective_rad - p->ft.collective_down_rad) / p->ft.flare_time_s;
        const double up = p->last_collective + rate * FT_STEP_ESTIMATE_S(obs);
        *th0 =
            fmin(fmin(fmax(wanted, obs->heli->collective_min_rad), up), p->ft.flare_collective_rad);
        if (p->phase == FT_LEVEL) {
            *ths = ft_cyclic_for(p, FT_TOUCHDOWN_PITCH_RAD, sn);
        } else {
            *ths = ft_cyclic_for(p, ft_flare_attitude(p, u, ft_flare_speed(p, h)), sn);
        }
        break;
    }
    case FT_GROUND:
        *th0 = ft_ramp(p->phase_start_collective, obs->heli->collective_min_rad, dt_phase, 1.0);
        *ths = ft_cyclic_for(p, 0.0, sn);
        break;
    }
    p->last_collective = *th0;
    p->last_cyclic = *ths;
    return 0;
}

static const char *ft_error(void *self)
{
    return ((ft_pilot *)self)->msg;
}

int pilot_flight_test_create(pilot *out, const scenario_flight_test *ft, const model *m, char *msg,
                             size_t msg_size)
{
    ft_pilot *p = calloc(1, sizeof *p);
    if (!p) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    p->ft = *ft;
    /* The pilot knows the aircraft: the autorotation attitude and cyclic at the glide speed. */
    trim_result tr;
    trim_request rq = {.speed_mps = ft->glide_speed_mps, .autorotation = 1};
    char tmsg[192];
    model mr = *m;
    mr.opts.dyn = MODEL_DYN_RIGID;
    if (trim_solve(&mr, &rq, &tr, tmsg, sizeof tmsg) != TRIM_OK) {
        snprintf(msg, msg_size, "flight-test pilot: no autorotation at the glide speed: %s", tmsg);
        free(p);
        return -1;
    }
    p->glide_pitch_rad = tr.x[MODEL_PITCH];
    p->glide_cyclic_rad = tr.c[MODEL_CYCLIC];
    p->glide_collective_rad = tr.c[MODEL_COLLECTIVE];
    *out = (pilot){.name = "flight-test",
                   .self = p,
                   .controls = ft_controls,
                   .error = ft_error,
                   .destroy = free};
    return 0;
}
