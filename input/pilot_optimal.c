/* pilot_optimal.c: a pilot who flies the optimal landing (the ghost, or the live plan from its
 * own state) with feedback.
 *
 * The trajectory (sim/optimal) is the optimal landing from the scenario's failure state,
 * indexed by the time since the failure t. The optimizer's model is the simulator's with its
 * kinks smoothed, another integrator and no landing gear, so flying its controls open loop
 * drifts away; this pilot feeds them forward and corrects the drift with the state error. The
 * ghost's state (subscript g) and controls are sampled at a reference time t_ref.
 *
 * 1. Powered, before the failure: trim collective; the cyclic holds the trim attitude
 *    (cyclic_trim + K_THETA (Theta_trim - Theta) - K_Q q).
 * 2. The reaction delay after the failure: both controls held where they were, as the NLP's
 *    phase A holds them (the scenario's pilot_delay_s, the paper's 0.5 s).
 * 3. Tracking, from the end of the delay to the touchdown:
 *      collective = theta_0,g + K_W (w - w_g) - K_H (h - h_g) + K_OMEGA (Omega - Omega_g)/Omega_0
 *      Theta_cmd  = Theta_g + K_U (u - u_g), limited to [Theta_min, Theta_cap]
 *      cyclic     = theta_s,g + K_THETA (Theta_cmd - Theta) - K_Q (q - q_g)
 *    (h the wheel height, w the rate of descent, down +; Theta and q nose-up +). Sinking
 *    faster or lower than the ghost raises the collective, a slower rotor lowers it, too much
 *    speed raises the nose: the speed is flown through the attitude, as pilots do.
 *    - Reference time: t_ref = t, except in the last HEIGHT_INDEX_BELOW_M above the ground
 *      (the lowest wheel's clearance), where t_ref is the last time the ghost was at that
 *      clearance if that is earlier: a helicopter that lags the ghost flies the collective
 *      flare by height, where the ground is (by time alone, a quarter second of lag is a
 *      touchdown at 8 ft/s with the rotor unused); one that leads it keeps the time and its
 *      height error is fed back.
 *    - The attitude cap: a helicopter that lags the ghost's 20 deg flare a few feet up would
 *      put the S-58's tail wheel into the ground (the paper's optimizer, without the wheel
 *      rows, has no landing gear at all). Theta_cap is the attitude that keeps
 *      the tail wheel TAIL_MARGIN_M clear at the height the helicopter will have in
 *      PITCH_LEAD_S (the ghost's height loss over that time plus the helicopter's excess
 *      rate of descent; from the gear geometry), but never below
 *      FLARE_PITCH_FLOOR, a tail-wheel-first touchdown attitude inside the tail-strike limit.
 *      The cap yields to the ghost's attitude (up to the pitch limit) while the helicopter is
 *      at or above the ghost's height: the optimizer's wheel rows keep the tail wheel clear at
 *      its own attitude.
 *      While the cap holds the nose below the ghost's, the ghost's cyclic and pitch rate are
 *      not fed forward (they would fight the cap): the cyclic is its own recent average (the
 *      cyclic flown, low-passed over CYCLIC_LP_S) plus K_THETA_CAP (Theta_cmd - Theta) - K_Q q.
 *      When the cap lets go, the cyclic blends back to the tracking law over CAP_RELEASE_S.
 *    - The stall guard: the collective never takes the blade angle of attack at 0.75R closer
 *      than STALL_MARGIN_RAD to the helicopter's limit (Eq. 22c), where the optimum rides.
 *    - The rotor-speed floor: below the helicopter's rotor_speed_min_ratio (the optimizer's
 *      Eq. 22f limit, 5 % above the touchdown minimum) the collective also comes off by
 *      K_OMEGA_FLOOR per unit of speed ratio short.
 *    - The ghost's cyclic is fed forward averaged over CYCLIC_FF_WINDOW_S: on the flare arc
 *      where its pitch rides the 20 deg limit the rate-limited ghost's cyclic weaves by a few
 *      degrees, and the unlimited one (the paper's problem, the fallback when the rate limits
 *      leave no landing) alternates between its stops node to node.
 *    - In the last HEIGHT_INDEX_BELOW_M the attitude command is the ghost's
 *      TOUCHDOWN_ATTITUDE_LEAD_S ahead, anticipating the attitude loop's lag, and never below
 *      TOUCHDOWN_PITCH_FLOOR, so the return to level attitude cannot overshoot nose-down.
 * 4. On the ground: collective down over 1 s, the attitude level.
 *
 * The live pilot (pilot_optimal_live_create, what --pilot optimal flies since issue 12): the
 * same law, but the plan it flies is re-planned from its own state. From the failure on it
 * hands its planner (sim/optimal/planner.h, deterministic: a solve at every 0.1 s of flight
 * time, shown 0.1 s after its state) the state of every step, and flies the newest good plan
 * from the step it is shown; until the first one, the ghost. A failed re-plan keeps the plan
 * flown. Re-planning cancels the drift the feedback corrected (each plan starts where the
 * helicopter is), and most of the rotor speed the open-loop pilot lost in its flare: a plan
 * keeps the rotor at or above rotor_speed_min_ratio (75 %) to the touchdown, and the pilot
 * arrives at 74.0-75.7 % instead of 71-72 % (the 70 % touchdown minimum plus 3 points is the
 * issue's criterion; the rotor-speed floor's gain K_OMEGA_FLOOR buys the long glides' last
 * points). No re-plan is taken with less than PILOT_OPTIMAL_TIME_TO_GO_MIN_S
 * (1.5 s) left of the last plan: in the last second and a half the tail-wheel cap holds the
 * nose below the plan's flare, and a re-plan from there, starting from the cap's cyclic under
 * the rate limit, lands later and faster at each step (level-40kt-100ft, E* 0.80 to 0.92 over
 * its last half second of re-plans at 1 s, touching down hard at E 1.12; at 1.5 s safe, E 0.99),
 * while from the long glides a re-plan stopped at 2 s lands with the rotor at 72 % (at 1 s,
 * 75 %). docs/model-notes.md ("The live optimal pilot") has the measurements and the table.
 *
 * Tuned, open loop on the ghost (before the live plans), on the shipped scenarios whose optimal
 * landing exists and is safe (default, level-60kt-500ft, climb-60kt, hover-600ft,
 * level-40kt-100ft) and checked on ten more level failures from 100 to 1000 ft and 20 to 100 kt and
 * seven more around the knee (80-150 ft, 40-55 kt), against the rate-limited ghost (E about 0.29
 * from most): every one whose ghost is safe lands safely, most at 18 kt and 2.0 ft/s (E 0.52-0.54),
 * the knee cases at E 0.73-0.95 (level-40kt-100ft, ghost E 0.79: 24 kt, 2.5 ft/s). Those whose
 * ghost is itself unsafe (250 ft at 20 kt, 120 ft at 35 kt, 130 ft at 30 kt) land hard or crash.
 * Against the unlimited ghost
 * (--no-rate-limits) default, level-60kt-500ft and level-40kt-100ft land safely too (E 0.75,
 * 0.89, 0.93). The rotor arrives at 71-74 %, the touchdown minimum being 70 %. Without the
 * height-indexed flare all land hard; without the cap's blend, the attitude lead and the stall
 * guard level-40kt-100ft lands tail wheel first at 12 ft/s. The pilot reads true height,
 * airspeed and the blade's angle of attack (the feel of the rotor's stall buffet).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "input/pilots.h"
#include "sim/model/units.h"
#include "sim/optimal/planner.h"
#include "sim/world/world.h"

/* Attitude loop: as the flight-test pilot's (0.5 rad of cyclic per rad of attitude error, 0.3 s
 * of rate damping), a well-damped short period on the S-58 model; twice the attitude gain
 * while the cap holds (no feed-forward then). */
#define K_THETA     0.5
#define K_Q         0.3
#define K_THETA_CAP 1.0
/* Speed through the attitude: 1 deg nose-up per 2 m/s too fast. */
#define K_U (0.5 * UNITS_RAD_PER_DEG)
/* Collective: 1.5 deg per m/s of descent error, 0.2 deg per m of height error, 0.3 rad per
 * unit of rotor-speed ratio error (3 % slow: 0.5 deg down). */
#define K_W     (1.5 * UNITS_RAD_PER_DEG)
#define K_H     (0.2 * UNITS_RAD_PER_DEG)
#define K_OMEGA 0.3
/* Below the rotor's lower limit (Eq. 22f), 12 rad of collective off per unit of speed ratio
 * (1 % short: 6.9 deg). The live pilot's long glides reach the floor only in the final flare,
 * where it trades a little sink for rotor: at 2 rad they touched down at 72.6-73.1 %, at 12 at
 * 73.7-73.9 % (E 0.43-0.45 to 0.46-0.48, sink 0.5 to 1.1-1.4 ft/s); 4 and 8 gave 73.0-73.4 and
 * 73.4-73.7 % (all before the attitude cap yielded to the plan, which took them to 74.0-74.2 %
 * and E 0.34-0.36). The landings near the knee keep their rotor above 75 % and do not feel it. */
#define K_OMEGA_FLOOR 12.0
/* The flare by height in the last 3 m (about 10 ft). */
#define HEIGHT_INDEX_BELOW_M 3.0
/* The attitude cap: 0.5 m of tail-wheel clearance 0.8 s ahead, never below 9 deg (the S-58's
 * tail-strike limit is 12 deg). */
#define TAIL_MARGIN_M     0.5
#define PITCH_LEAD_S      0.8
#define FLARE_PITCH_FLOOR (9.0 * UNITS_RAD_PER_DEG)
/* The ghost's cyclic is fed forward averaged over half a second (its collocated flare cyclic
 * chatters), and in the last HEIGHT_INDEX_BELOW_M the attitude is never commanded below
 * 3 deg nose-up (at 1 deg the nose-down rate of a short flare carried it to -2 or -3 deg at the
 * touchdown; at 5 deg the knee landings were hard, E 1.13-1.23, nose-high). */
#define CYCLIC_FF_WINDOW_S    0.5
#define TOUCHDOWN_PITCH_FLOOR (3.0 * UNITS_RAD_PER_DEG)
/* The cyclic's reference while the cap holds: the cyclic flown over the last second. */
#define CYCLIC_LP_S 1.0
/* Once the cap lets go, the cyclic returns from the capped law to the tracking law over 0.6 s:
 * switching at once jumped it 9 deg forward in one step 1.5 m up, which pitched the disc into
 * the stall (level-40kt-100ft). */
#define CAP_RELEASE_S 0.6
/* In the last HEIGHT_INDEX_BELOW_M the attitude is the ghost's 0.5 s ahead: the ghost levels
 * from its flare at up to 26 deg/s, and this attitude loop, after the cap, lags it by about
 * that much (without it the tail wheel met the ground at 5 deg nose-up). */
#define TOUCHDOWN_ATTITUDE_LEAD_S 0.5
/* The collective never takes the blade angle of attack at 0.75R past 0.5 deg below its limit
 * (Eq. 22c): the simulator's stall model has folds there (docs/model.md 6.5), and crossing one
 * halved the thrust within 50 ms while the ghost rode the limit itself. */
#define STALL_MARGIN_RAD (0.5 * UNITS_RAD_PER_DEG)

typedef struct opt_pilot {
    trajectory traj;   /* owned copy: the plan flown (the first, or the live planner's latest) */
    double h_fail_m;   /* the plan's height reference: h_g = h_fail - z_g */
    planner *live;     /* the live pilot's planner (owned), NULL: the first plan open loop */
    uint64_t live_seq; /* the planner's plan now flown (0: the first plan) */
    pilot_optimal_stats stats;
    double omega0;   /* nominal rotor speed */
    double gear_h_m; /* c.g. above the wheels' bottoms at zero pitch */
    /* The contacts behind the c.g. that a flare puts down: the tail wheel, or the skids' heels
     * and the tail-rotor guard (heli_gear_contacts from HELI_CONTACT_TAIL on). */
    heli_contact aft[HELI_CONTACTS_MAX];
    int n_aft;
    bool held; /* the controls at the failure are known */
    double held_collective, held_cyclic;
    double last_collective, last_cyclic;
    bool on_ground;
    double cyclic_lp;  /* the cyclic flown, low-passed: the reference once the cap holds */
    double cap_weight; /* 1 while the cap holds, back to 0 over CAP_RELEASE_S after */
    double ground_t, ground_collective;
    char msg[128];
} opt_pilot;

/* Clearance of the tail wheel (m) at wheel height h and attitude pitch: for skids the lower of
 * the heels and the tail-rotor guard. */
static double opt_tail_clearance(const opt_pilot *op, double h, double pitch)
{
    const double cg = h + op->gear_h_m;
    double clear = HUGE_VAL;
    for (int i = 0; i < op->n_aft; i++) {
        const heli_contact *c = &op->aft[i];
        clear = fmin(clear, cg + c->x_m * sin(pitch) - c->z_m * cos(pitch) - c->radius_m);
    }
    return clear;
}

/* The largest nose-up attitude that keeps the tail margin at height h (bisection), at least
 * the floor. */
static double opt_pitch_cap(const opt_pilot *op, const heli_params *p, double h)
{
    double lo = 0.0, hi = p->pitch_max_rad;
    if (opt_tail_clearance(op, h, hi) >= TAIL_MARGIN_M) return hi;
    if (opt_tail_clearance(op, h, lo) < TAIL_MARGIN_M) return FLARE_PITCH_FLOOR;
    for (int i = 0; i < 40; i++) {
        const double mid = 0.5 * (lo + hi);
        if (opt_tail_clearance(op, h, mid) >= TAIL_MARGIN_M)
            lo = mid;
        else
            hi = mid;
    }
    return fmax(lo, FLARE_PITCH_FLOOR);
}

/* The last time the ghost is at height h (its final descent), interpolated between samples;
 * the trajectory's end below its last height. */
static double opt_time_at_height(const opt_pilot *op, double h)
{
    const trajectory *t = &op->traj;
    for (int i = t->n - 2; i >= 0; i--) {
        const double h0 = op->h_fail_m - t->x[i * TRAJ_NX + TRAJ_Z];
        if (h0 >= h) {
            const double h1 = op->h_fail_m - t->x[(i + 1) * TRAJ_NX + TRAJ_Z];
            const double f = h0 > h1 ? (h0 - h) / (h0 - h1) : 1.0;
            return t->t_s[i] + fmin(fmax(f, 0.0), 1.0) * (t->t_s[i + 1] - t->t_s[i]);
        }
    }
    return t->t_s[0];
}

/* The live pilot: hands the planner the state now (it solves at its re-plan instants) and
 * takes the newest plan it shows, if it is a new good one, as the plan to fly. A failed or
 * too-short re-plan keeps the plan flown; so does a copy that runs out of memory. */
static void opt_live_update(opt_pilot *op, const pilot_obs *obs)
{
    replan_state st;
    if (replan_state_from_snapshot(obs->snap, obs->pilot_delay_s, &st)) return;
    if (planner_post(op->live, &st) == 1) op->stats.replans++;
    const planner_plan *pp = planner_latest(op->live, st.time_since_failure_s);
    if (pp->seq == 0 || pp->seq == op->live_seq) return;
    op->live_seq = pp->seq;
    op->stats.last_status = pp->status;
    op->stats.failed += pp->status == REPLAN_FAILED || pp->status == REPLAN_BAD_STATE;
    op->stats.too_short += pp->status == REPLAN_TOO_SHORT;
    if (pp->status != REPLAN_OK || !pp->has_trajectory) return;
    trajectory t;
    if (trajectory_copy(&t, &pp->traj)) return;
    trajectory_free(&op->traj);
    op->traj = t;
    op->h_fail_m = pp->height_ref_m;
    if (op->stats.plans++ == 0) op->stats.first_e_star = pp->e_star;
    op->stats.last_e_star = pp->e_star;
    op->stats.last_plan_time_s = pp->state_time_s;
}

static int opt_controls(void *self, const pilot_obs *obs, double *th0, double *ths)
{
    opt_pilot *op = self;
    const world_snapshot *sn = obs->snap;
    const model_state *s = &sn->s;
    const heli_params *p = obs->heli;
    if (op->live && obs->engine_failed && !obs->on_ground) opt_live_update(op, obs);

    if (!obs->engine_failed) {
        *th0 = obs->trim_collective_rad;
        *ths = obs->trim_cyclic_rad + K_THETA * (obs->trim_pitch_rad - s->pitch_rad) -
               K_Q * s->q_rad_s;
    } else if (!op->held || obs->t_since_failure_s < obs->pilot_delay_s) {
        if (!op->held) {
            op->held = true;
            op->held_collective = op->last_collective;
            op->held_cyclic = op->last_cyclic;
        }
        *th0 = op->held_collective;
        *ths = op->held_cyclic;
    } else if (obs->on_ground) {
        if (!op->on_ground) {
            op->on_ground = true;
            op->ground_t = obs->t_since_failure_s;
            op->ground_collective = op->last_collective;
        }
        const double f = fmin((obs->t_since_failure_s - op->ground_t) / 1.0, 1.0);
        *th0 = op->ground_collective + f * (p->collective_min_rad - op->ground_collective);
        *ths = obs->trim_cyclic_rad + K_THETA * (0.0 - s->pitch_rad) - K_Q * s->q_rad_s;
    } else {
        double xg[TRAJ_NX], ug[2];
        const double clear = fmin(sn->height_m, opt_tail_clearance(op, sn->height_m, s->pitch_rad));
        const bool final = clear < HEIGHT_INDEX_BELOW_M;
        /* Height-indexed only to lag: a helicopter below the ghost keeps the time index (its
         * height error is fed back), since leading it pulled the ghost's final collective half a
         * second early in a nose-low flare and spent the rotor before the ground. */
        const double t_ref = final ? fmin(opt_time_at_height(op, clear), obs->t_since_failure_s)
                                   : obs->t_since_failure_s;
        trajectory_sample(&op->traj, t_ref, xg, ug);
        /* The ghost's cyclic averaged over CYCLIC_FF_WINDOW_S: on arcs where its pitch rides
         * the 20 deg limit the collocated cyclic alternates between its stops from node to
         * node, which a pilot (and this feed-forward) should not copy. */
        {
            double sum = 0.0;
            for (int k = -2; k <= 2; k++) {
                double xs[TRAJ_NX], us[2];
                trajectory_sample(&op->traj, t_ref + k * CYCLIC_FF_WINDOW_S / 4.0, xs, us);
                sum += us[1];
            }
            ug[1] = sum / 5.0;
        }
        const double hg = op->h_fail_m - xg[TRAJ_Z];
        *th0 = ug[0] + K_W * (s->w_mps - xg[TRAJ_W]) - K_H * (sn->height_m - hg) +
               K_OMEGA * (s->omega_rad_s - xg[TRAJ_OMEGA]) / op->omega0;
        /* The rotor-speed floor: below the optimizer's lower rotor limit the collective comes
         * off hard, a harder touchdown being better than a rotor too slow to cushion it. */
        const double om_short = p->rotor_speed_min_ratio - s->omega_rad_s / op->omega0;
        if (om_short > 0.0) *th0 -= K_OMEGA_FLOOR * om_short;
        /* The stall guard: alpha_e moves with the collective one for one (its inflow part
         * is the last step's), so this bounds the next step's angle of attack. */
        const double th0_stall =
            sn->collective_rad + (p->blade_aoa_max_rad - STALL_MARGIN_RAD - sn->eval.alpha_e_rad);
        *th0 = fmin(*th0, th0_stall);
        double pitch_ref = xg[TRAJ_PITCH];
        if (final) {
            double xl[TRAJ_NX], ul[2];
            trajectory_sample(&op->traj, t_ref + TOUCHDOWN_ATTITUDE_LEAD_S, xl, ul);
            pitch_ref = xl[TRAJ_PITCH];
        }
        const double wanted = pitch_ref + K_U * (s->u_mps - xg[TRAJ_U]);
        /* The height PITCH_LEAD_S ahead: what the ghost loses over that time, plus what the
         * helicopter sinks faster than the ghost. The present rate of descent alone ignores
         * the flare that is arresting it, and capped the attitude a second early (100 ft at
         * 50 kt and 200 ft at 40 kt then landed hard). */
        double xa[TRAJ_NX], ua[2];
        trajectory_sample(&op->traj, t_ref + PITCH_LEAD_S, xa, ua);
        const double ghost_loss = fmax(xa[TRAJ_Z] - xg[TRAJ_Z], 0.0);
        const double h_ahead =
            sn->height_m - ghost_loss - PITCH_LEAD_S * fmax(s->w_mps - xg[TRAJ_W], 0.0);
        double cap = opt_pitch_cap(op, p, h_ahead);
        /* The cap yields to the plan while the helicopter is at or above the plan's height: the
         * plan's wheel rows keep every wheel, the tail wheel too, clear at its own attitude, so
         * its attitude flown from as high is clear. Capping there anyway took the nose down
         * early in the short flares (40 kt at 50 ft: 25 deg, then -2 deg at the touchdown,
         * hard at 27 kt); the cap is for a helicopter below its plan, lagging its flare. */
        if (sn->height_m >= hg) cap = fmax(cap, fmin(xg[TRAJ_PITCH], p->pitch_max_rad));
        /* Near the ground never below level: the touchdown must not be nose-down. */
        const double floor_cmd = final ? TOUCHDOWN_PITCH_FLOOR : p->pitch_min_rad;
        const double pitch_cmd = fmin(fmax(wanted, floor_cmd), cap);
        const double track =
            ug[1] + K_THETA * (pitch_cmd - s->pitch_rad) - K_Q * (s->q_rad_s - xg[TRAJ_Q]);
        const double capped =
            op->cyclic_lp + K_THETA_CAP * (pitch_cmd - s->pitch_rad) - K_Q * s->q_rad_s;
        if (pitch_cmd != wanted)
            op->cap_weight = 1.0;
        else
            op->cap_weight = fmax(op->cap_weight - obs->step_s / CAP_RELEASE_S, 0.0);
        *ths = op->cap_weight * capped + (1.0 - op->cap_weight) * track;
    }
    pilot_clamp_to_rigging(p, th0, ths); /* what the session will fly, and what is averaged */
    if (obs->engine_failed) {
        const double a = fmin(obs->step_s / CYCLIC_LP_S, 1.0);
        op->cyclic_lp += a * (*ths - op->cyclic_lp);
    } else {
        op->cyclic_lp = *ths;
    }
    op->last_collective = *th0;
    op->last_cyclic = *ths;
    return 0;
}

static const char *opt_error(void *self)
{
    return ((opt_pilot *)self)->msg;
}

static void opt_destroy(void *self)
{
    opt_pilot *op = self;
    planner_destroy(op->live);
    trajectory_free(&op->traj);
    free(op);
}

int pilot_optimal_create(pilot *out, const trajectory *traj, double height_at_failure_m,
                         const heli_params *heli, char *msg, size_t msg_size)
{
    return pilot_optimal_live_create(out, traj, height_at_failure_m, heli, NULL, msg, msg_size);
}

int pilot_optimal_live_create(pilot *out, const trajectory *traj, double height_at_failure_m,
                              const heli_params *heli, const planner_def *live, char *msg,
                              size_t msg_size)
{
    if (!traj || traj->n < 2 || traj->dyn != MODEL_DYN_RIGID) {
        snprintf(msg, msg_size,
                 "optimal pilot: needs a rigid-body trajectory of 2 samples or more");
        return -1;
    }
    opt_pilot *op = calloc(1, sizeof *op);
    if (!op || trajectory_copy(&op->traj, traj)) {
        free(op);
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    if (live && !(op->live = planner_create(live, msg, msg_size))) {
        trajectory_free(&op->traj);
        free(op);
        return -1;
    }
    op->stats.first_e_star = op->stats.last_e_star = -1.0;
    op->h_fail_m = height_at_failure_m;
    op->omega0 = heli->rotor_speed_rad_s;
    op->gear_h_m = world_gear_height_m(heli);
    heli_contact gear[HELI_CONTACTS_MAX];
    const int n_gear = heli_gear_contacts(heli, gear);
    op->n_aft = 0;
    for (int i = HELI_CONTACT_TAIL; i < n_gear; i++) op->aft[op->n_aft++] = gear[i];
    *out = (pilot){.name = "optimal",
                   .self = op,
                   .controls = opt_controls,
                   .error = opt_error,
                   .destroy = opt_destroy};
    return 0;
}

void pilot_optimal_planner_def(planner_def *d, const scenario *sc, model_aero aero)
{
    planner_def_from_scenario(d, sc);
    d->mode = PLANNER_DETERMINISTIC;
    d->replan.time_to_go_min_s = PILOT_OPTIMAL_TIME_TO_GO_MIN_S;
    model_opts mo = d->replan.ocp.model.opts;
    mo.aero = aero;
    model_init(&d->replan.ocp.model, &sc->heli, sc->air_density_kg_m3, &mo);
}

int pilot_optimal_stats_get(const pilot *pl, pilot_optimal_stats *out)
{
    if (!pl || pl->controls != opt_controls) return -1;
    *out = ((const opt_pilot *)pl->self)->stats;
    return 0;
}
