/* pilot_recovery.c: the power recovery of a practice autorotation, flown around another pilot
 * (see pilots.h).
 *
 * The inner pilot flies the autorotation (it sees the simulated failure as a power failure).
 * The recovery begins at its cue: the first step after the failure with the wheels at or below
 * throttle_height_m, or throttle_after_s after the failure. From there:
 * 1. The throttle opens over THROTTLE_OPEN_S (a twist of the wrist); the engine's power follows
 *    with its spool-up lag and the needles join once the rotor has come down to the engine's
 *    governed speed (sim/model/drivetrain.h).
 * 2. Hover: the inner pilot's flare goes on until the needles have joined; then the controls go
 *    over RECOVERY_BLEND_S from the inner pilot's to a hover hold: the
 *    collective flies the rate of descent toward K_H_RATE (h - hover_height) (at most
 *    W_DOWN_MAX down, W_UP_MAX up) from the hover trim's collective, with K_W per m/s of error
 *    and K_WI on its integral; the cyclic flies the attitude that stops the helicopter (the
 *    hover trim's, K_U_HOVER nose-up per m/s of speed, PITCH_MIN to PITCH_MAX).
 *    Climb: from the cue, over RECOVERY_BLEND_S, the collective flies a climb of
 *    CLIMB_RATE_MPS from the powered trim's of that climb at CLIMB_SPEED_MPS, the cyclic the
 *    attitude that holds that speed.
 *    Either way the rotor comes first: below the low-rotor warning (95 % on the S-58: the
 *    engine not yet joined, or the governor out of power) the collective comes off by
 *    K_OMEGA_FLOOR per unit of speed ratio short (1 % short: 2.3 deg), and the integral holds.
 *    The session ends the
 *    flight once the hover or the climb is steady (sim/world/session.h).
 * The gains are the optimal pilot's attitude loop (0.5 rad per rad, 0.3 s) and the tracking
 * law's descent gain (1.5 deg per m/s); the rest was tried on the shipped straight-in and
 * hover lessons (docs/lessons.md). The pilot reads true height and speed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "input/pilots.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"

#define THROTTLE_OPEN_S  0.5
#define RECOVERY_BLEND_S 0.5
#define K_THETA          0.5
#define K_Q              0.3
#define K_W              (1.5 * UNITS_RAD_PER_DEG)
#define K_WI             (0.5 * UNITS_RAD_PER_DEG)
#define K_H_RATE         0.5
#define W_DOWN_MAX       1.5
#define W_UP_MAX         1.0
#define K_OMEGA_FLOOR    4.0
#define K_U_HOVER        (1.0 * UNITS_RAD_PER_DEG)
#define K_U_CLIMB        (0.5 * UNITS_RAD_PER_DEG)
#define PITCH_MIN        (-5.0 * UNITS_RAD_PER_DEG)
#define PITCH_MAX        (10.0 * UNITS_RAD_PER_DEG)
#define CLIMB_RATE_MPS   2.5 /* about 500 ft/min */
#define CLIMB_SPEED_MPS  (60.0 * UNITS_MPS_PER_KT)

typedef struct recovery {
    pilot *inner;
    pilot_recovery_def def;
    double hover_collective, hover_cyclic, hover_pitch; /* trims of the hold */
    bool cued;
    double cue_t_s;      /* time since the failure of the cue */
    double cue_throttle; /* the throttle then */
    bool took_over;      /* a hover: the engine joined, the hold has the controls */
    double take_t_s;
    double w_integral;
    double w_cmd; /* the rate of descent flown to (down +) */
    char msg[256];
} recovery;

static int rec_controls(void *self, const pilot_obs *obs, double *th0, double *ths)
{
    recovery *r = self;
    if (r->inner->controls(r->inner->self, obs, th0, ths) != 0) {
        snprintf(r->msg, sizeof r->msg, "%s",
                 r->inner->error ? r->inner->error(r->inner->self) : "failed");
        return -1;
    }
    const world_snapshot *sn = obs->snap;
    const bool cue =
        sn->height_m <= r->def.throttle_height_m ||
        (r->def.throttle_after_s >= 0.0 && obs->t_since_failure_s >= r->def.throttle_after_s);
    if (!r->cued && obs->engine_failed && obs->failure_simulated && !obs->on_ground && cue) {
        r->cued = true;
        r->cue_t_s = obs->t_since_failure_s;
        r->cue_throttle = obs->throttle;
    }
    if (!r->cued || obs->on_ground) return 0;
    /* A hover: the inner pilot's flare goes on until the engine drives the rotor again. */
    if (r->def.kind == PILOT_RECOVERY_HOVER && !r->took_over) {
        if (!obs->engine_joined) return 0;
        r->took_over = true;
        r->take_t_s = obs->t_since_failure_s;
    }
    const heli_params *p = obs->heli;
    const double h = sn->height_m, u = sn->s.u_mps, w = sn->s.w_mps;
    double pitch_cmd;
    if (r->def.kind == PILOT_RECOVERY_HOVER) {
        r->w_cmd = fmin(fmax(K_H_RATE * (h - r->def.hover_height_m), -W_UP_MAX), W_DOWN_MAX);
        pitch_cmd = r->hover_pitch + K_U_HOVER * u;
    } else {
        r->w_cmd = -CLIMB_RATE_MPS;
        pitch_cmd = r->hover_pitch + K_U_CLIMB * (u - CLIMB_SPEED_MPS);
    }
    /* The rotor first: below the low-rotor warning (the engine not yet joined, or the
     * governor out of power) the collective comes off, and the integral holds. */
    const double om_short = p->low_rotor_warning_ratio - sn->s.omega_rad_s / p->rotor_speed_rad_s;
    if (!(om_short > 0.0)) r->w_integral += (w - r->w_cmd) * obs->step_s;
    double col = r->hover_collective + K_W * (w - r->w_cmd) + K_WI * r->w_integral;
    if (om_short > 0.0) col -= K_OMEGA_FLOOR * om_short;
    pitch_cmd = fmin(fmax(pitch_cmd, PITCH_MIN), PITCH_MAX);
    const double cyc =
        r->hover_cyclic + K_THETA * (pitch_cmd - sn->s.pitch_rad) - K_Q * sn->s.q_rad_s;
    const double t_take = r->def.kind == PILOT_RECOVERY_HOVER ? r->take_t_s : r->cue_t_s;
    const double f = fmin((obs->t_since_failure_s - t_take) / RECOVERY_BLEND_S, 1.0);
    *th0 += f * (col - *th0);
    *ths += f * (cyc - *ths);
    pilot_clamp_to_rigging(p, th0, ths);
    return 0;
}

static int rec_throttle(void *self, const pilot_obs *obs, double *throttle)
{
    recovery *r = self;
    if (r->inner->throttle && r->inner->throttle(r->inner->self, obs, throttle) != 0) {
        snprintf(r->msg, sizeof r->msg, "%s",
                 r->inner->error ? r->inner->error(r->inner->self) : "failed");
        return -1;
    }
    if (!r->cued) return 0;
    const double f = fmin((obs->t_since_failure_s - r->cue_t_s) / THROTTLE_OPEN_S, 1.0);
    *throttle = r->cue_throttle + f * (1.0 - r->cue_throttle);
    return 0;
}

static const char *rec_error(void *self)
{
    return ((recovery *)self)->msg;
}

int pilot_recovery_create(pilot *out, pilot *inner, const pilot_recovery_def *def, const model *m,
                          char *msg, size_t msg_size)
{
    recovery *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    r->inner = inner;
    r->def = *def;
    /* The hold's trims: the hover, or the climb at its speed and rate. */
    trim_result tr;
    const bool hover = def->kind == PILOT_RECOVERY_HOVER;
    trim_request rq = {.speed_mps = hover ? 0.0 : CLIMB_SPEED_MPS,
                       .flight_path_rad = hover ? 0.0 : atan2(CLIMB_RATE_MPS, CLIMB_SPEED_MPS)};
    char tmsg[192];
    model mr = *m;
    mr.opts.dyn = MODEL_DYN_RIGID;
    if (trim_solve(&mr, &rq, &tr, tmsg, sizeof tmsg) != TRIM_OK) {
        snprintf(msg, msg_size, "power recovery: no powered trim to recover to: %s", tmsg);
        free(r);
        return -1;
    }
    r->hover_collective = tr.c[MODEL_COLLECTIVE];
    r->hover_cyclic = tr.c[MODEL_CYCLIC];
    r->hover_pitch = tr.x[MODEL_PITCH];
    *out = (pilot){.name = inner->name,
                   .self = r,
                   .controls = rec_controls,
                   .error = rec_error,
                   .destroy = free,
                   .throttle = rec_throttle};
    return 0;
}
