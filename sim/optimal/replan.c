/* replan.c: the landing problem from a state in flight (see replan.h). */
#include "sim/optimal/replan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/model/units.h"
#include "sim/optimal/landing.h"
#include "sim/optimal/node.h"
#include "sim/optimal/scenario_optimal.h"

/* certify_lost_above in the gauge's: E* above 2 by the barrier's gap estimate, the margin
 * over 1 for an estimate that is not a bound (the dive's stop at 12.46 less 4.64). */
#define REPLAN_LOST_CERTIFY 2.0

static double replan_wheel_depth_min(const heli_params *p);

struct replan {
    replan_def def;
    ocp *o;
    const model *m;    /* the ocp's (smoothed) model */
    trim_result glide; /* the cold guess's glide */
    bool have_glide;
    bool have_ref;     /* height_ref is set (the first solve since create or reset) */
    double height_ref; /* z = height_ref - h */
    bool have_plan;    /* the ocp holds a converged plan to shift */
    double last_e;     /* the last plan's E* (-1: none since create or reset) */
    double plan_end_s; /* its touchdown time since the failure */
    /* replan_undo's: the fields above as the last replan_solve found them (ocp_checkpoint has
     * the ocp's), and whether it checkpointed. */
    bool undo_have_plan, undo_checkpointed;
    double wheel_depth_m; /* replan_lost_bound's wheels' depth, made once (the bound is asked at
                             each solver iteration: planner.c) */
    double undo_last_e, undo_plan_end_s;
};

void replan_def_default(replan_def *d)
{
    memset(d, 0, sizeof *d);
    d->stamp = DEF_STAMP;
    ocp_def_default(&d->ocp);
    /* 1 m and 1 s: by then the helicopter is in the last of its flare, its touchdown decided
     * (measured over flights of the default scenario and a 600 ft hover failure: see
     * docs/model-notes.md, "Re-planning in flight"). */
    d->height_min_m = 1.0;
    d->time_to_go_min_s = 1.0;
    d->retry_cold = true;
    d->recovery_s = 1.5;
    d->max_iterations_warm = 60;
    d->acceptable_iterations_warm = 0;
    d->acceptable_tol_warm = 1e-3;
    d->acceptable_constr_viol_tol_warm = 1e-3;
    d->ocp.tolerance = 1e-4;
    d->ocp.max_iterations = 300;
}

void replan_def_gauge(replan_def *d)
{
    d->acceptable_iterations_warm = 5; /* at the default levels, 1e-3 and 1e-3 */
    d->ocp.elastic = true;
    d->blend_start = true;
    d->warm_stop_at_restoration = true;
    d->max_iterations_lost = 25;
    d->max_iterations_lost_cold = 120;
    /* The warm and the cold attempt, no third: at the quiet development machine's 8.5 ms an
     * iteration 1.2 s: the lost verdict stays current meanwhile (planner_def.max_age_lost_s),
     * and the next state's bound or verdict comes no later than that. */
    d->max_iterations_lost_total = 145;
    d->certify_lost = true;
    d->retry_held = true;
    d->certify_safe_iterations = 15;
    d->certify_safe_after_s = 0.2;
    /* At the moment a landing is lost (replan.h, the two fields; measured in bench_planner's
     * emulated chain over 66 flights: docs/performance.md). */
    d->max_iterations_warm_closing = 150;
    d->certify_lost_above = REPLAN_LOST_CERTIFY;
}

void replan_def_from_scenario(replan_def *d, const scenario *sc)
{
    replan_def_default(d);
    scenario_optimal_def sd;
    scenario_optimal_def_default(&sd);
    landing_def ld;
    scenario_optimal_landing_def(sc, &sd, true, &ld);
    const double tol = d->ocp.tolerance;
    const int iters = d->ocp.max_iterations;
    d->ocp = ld.ocp;
    d->ocp.tolerance = tol;
    d->ocp.max_iterations = iters;
    d->ocp.threads = 1; /* the planner's thread is the solver's */
    /* Not the landing's shortcut: without the residual check warm re-plans take more steps. */
    d->ocp.fast_steps = false;
}

const char *replan_status_name(replan_status s)
{
    switch (s) {
    case REPLAN_OK:
        return "ok";
    case REPLAN_TOO_SHORT:
        return "too_short";
    case REPLAN_FAILED:
        return "failed";
    case REPLAN_BAD_STATE:
        return "bad_state";
    case REPLAN_LOST:
        return "lost";
    case REPLAN_KEPT:
        return "kept";
    case REPLAN_INTERRUPTED:
        return "interrupted";
    }
    return "unknown";
}

int replan_state_from_snapshot(const world_snapshot *s, double pilot_delay_s, replan_state *out)
{
    if (!s->engine_failed) return -1;
    const double since = s->t_s - s->failure_time_s;
    *out = (replan_state){.time_since_failure_s = since,
                          .height_m = s->height_m,
                          .u_mps = s->s.u_mps,
                          .w_mps = s->s.w_mps,
                          .pitch_rad = s->s.pitch_rad,
                          .q_rad_s = s->s.q_rad_s,
                          .omega_rad_s = s->s.omega_rad_s,
                          .collective_rad = s->collective_rad,
                          .cyclic_rad = s->cyclic_rad,
                          .delay_remaining_s = fmax(0.0, pilot_delay_s - since)};
    return 0;
}

replan *replan_create(const replan_def *def, char *err, size_t err_size)
{
    if (def->stamp != DEF_STAMP) {
        snprintf(err, err_size, "the replan_def was not filled by replan_def_default");
        return NULL;
    }
    if (!(def->height_min_m >= 0.0) || !(def->time_to_go_min_s >= 0.0) ||
        !(def->recovery_s >= 0.0) || def->max_iterations_warm < 1) {
        snprintf(err, err_size,
                 "height_min_m %g, time_to_go_min_s %g and recovery_s %g must be 0 or more, "
                 "max_iterations_warm %d at least 1",
                 def->height_min_m, def->time_to_go_min_s, def->recovery_s,
                 def->max_iterations_warm);
        return NULL;
    }
    if (def->max_iterations_lost < 0 || def->max_iterations_lost_cold < 0 ||
        def->max_iterations_lost_total < 0 || def->certify_safe_iterations < 0) {
        snprintf(err, err_size,
                 "max_iterations_lost %d, max_iterations_lost_cold %d, "
                 "max_iterations_lost_total %d and certify_safe_iterations %d must be 0 or more",
                 def->max_iterations_lost, def->max_iterations_lost_cold,
                 def->max_iterations_lost_total, def->certify_safe_iterations);
        return NULL;
    }
    if (!(def->certify_safe_after_s >= 0.0)) {
        snprintf(err, err_size, "certify_safe_after_s %g must be 0 or more",
                 def->certify_safe_after_s);
        return NULL;
    }
    if (def->max_iterations_warm_closing < 0 || !(def->certify_lost_above >= 0.0) ||
        (def->certify_lost_above > 0.0 && !(def->certify_lost_above >= 1.0))) {
        snprintf(err, err_size,
                 "max_iterations_warm_closing %d must be 0 or more, certify_lost_above %g 0 "
                 "(off) or at least 1",
                 def->max_iterations_warm_closing, def->certify_lost_above);
        return NULL;
    }
    if (def->acceptable_iterations_warm < 0 || !(def->acceptable_tol_warm > 0.0) ||
        !(def->acceptable_constr_viol_tol_warm > 0.0)) {
        snprintf(err, err_size,
                 "acceptable_iterations_warm %d must be 0 or more, acceptable_tol_warm %g and "
                 "acceptable_constr_viol_tol_warm %g positive",
                 def->acceptable_iterations_warm, def->acceptable_tol_warm,
                 def->acceptable_constr_viol_tol_warm);
        return NULL;
    }
    replan *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    r->def = *def;
    ocp_def od = def->ocp;
    od.height_loss_m = 100.0; /* a placeholder: the first solve sets the reference */
    r->o = ocp_create(&od, err, err_size);
    if (!r->o) {
        free(r);
        return NULL;
    }
    r->m = &ocp_get_def(r->o)->model;
    r->wheel_depth_m =
        r->def.ocp.wheel_clearance ? replan_wheel_depth_min(&r->def.ocp.model.p) : 0.0;
    r->last_e = -1.0;
    ocp_set_recovery(r->o, def->recovery_s);
    ocp_set_blend_start(r->o, def->blend_start);
    ocp_set_stop_at_restoration(r->o, def->warm_stop_at_restoration);
    /* The ocp applies it to OCP_REPLAN solves only: the warm re-plans. */
    ocp_set_acceptable(r->o, def->acceptable_iterations_warm, def->acceptable_tol_warm,
                       def->acceptable_constr_viol_tol_warm);
    r->have_glide = landing_glide_trim(&def->ocp.model, &r->glide) == 0;
    return r;
}

void replan_destroy(replan *r)
{
    if (!r) return;
    ocp_destroy(r->o);
    free(r);
}

void replan_reset(replan *r)
{
    r->have_ref = r->have_plan = false;
    r->last_e = -1.0;
}

const replan_def *replan_get_def(const replan *r)
{
    return &r->def;
}

void replan_result_free(replan_result *res)
{
    trajectory_free(&res->traj);
}

static replan_status replan_fail(replan_result *res, replan_status st, const char *msg)
{
    res->status = st;
    snprintf(res->message, sizeof res->message, "%s", msg);
    return st;
}

/* The model's state vector (node.h's order) of a trajectory sample. */
static void replan_x0(const model *m, const double *x6, double *x0)
{
    if (m->opts.dyn == MODEL_DYN_RIGID) {
        memcpy(x0, x6, TRAJ_NX * sizeof *x0);
        return;
    }
    x0[0] = x6[TRAJ_Z];
    x0[1] = x6[TRAJ_U];
    x0[2] = x6[TRAJ_W];
    x0[3] = x6[TRAJ_OMEGA];
}

/* The model's state of xb, a trajectory's (TRAJ_* order). */
static model_state state_of(const double *xb)
{
    return (model_state){.z_m = xb[TRAJ_Z],
                         .u_mps = xb[TRAJ_U],
                         .w_mps = xb[TRAJ_W],
                         .pitch_rad = xb[TRAJ_PITCH],
                         .q_rad_s = xb[TRAJ_Q],
                         .omega_rad_s = xb[TRAJ_OMEGA]};
}

/* A cold start at t_b from the state xb (trajectory order). Returns 0 or -1. */
static int replan_cold_guess(replan *r, double t_b, const double *xb)
{
    const model_state s = state_of(xb);
    trajectory guess;
    if (landing_guess_flight(r->m, r->have_glide ? &r->glide : NULL, t_b, &s, r->height_ref,
                             &guess))
        return -1;
    const int rc = ocp_set_guess(r->o, &guess);
    trajectory_free(&guess);
    return rc;
}

/* The other cold start at t_b from xb: the controls c held to the ground (at most 4 s), a
 * flight that keeps the dynamics, where the glide guess's programme can take a low state with a
 * decaying rotor outside the elastic problem's hard bounds. Returns 0 or -1. */
static int replan_held_guess(replan *r, double t_b, const double *xb, const double c[2])
{
    const model_state s = state_of(xb);
    trajectory held;
    char msg[256];
    if (landing_hold(r->m, &s, c, NULL, t_b, 4.0, &held, msg, sizeof msg)) return -1;
    int i = 1;
    while (i < held.n && r->height_ref - held.x[i * TRAJ_NX + TRAJ_Z] > 0.0) i++;
    if (i == held.n || i < 2) {
        trajectory_free(&held);
        return -1;
    }
    held.n = i + 1; /* the first sample at or below the ground: the guessed touchdown */
    const int rc = ocp_set_guess(r->o, &held);
    trajectory_free(&held);
    return rc;
}

/* The lost regime's re-plans (replan_def.max_iterations_lost): once the last plan's E* is
 * above this, clearly no safe landing; near 1, where the loss is decided, the re-plans keep
 * their full iterations. */
#define REPLAN_LOST_CLEAR 2.0

/* Closing in (replan_def.max_iterations_warm_closing): a constraint violation and a dual
 * infeasibility from which the R22's held flight's warm re-plan at the loss converged in 18
 * more iterations (3e-3 and 0.1 at its limit, up to 1.6e-2 and 0.66 on the way). */
#define REPLAN_CLOSING_VIOLATION 5e-2
#define REPLAN_CLOSING_DUAL      5.0

/* A rotor unloaded at the end of the delay (thrust under REPLAN_RELOAD_THRUST of the weight: a
 * pushover, a bunt) is first reloaded (landing_reload: the collective raised at its rate limit,
 * the cyclic held, for at most REPLAN_RELOAD_MAX_S), since the landing problem's inflow takes
 * positive thrust only (its induced velocity is bounded below by a small positive one); pa
 * then ends where the reload does, with the controls then in c. Returns 0 (nothing to do, or
 * reloaded), or -1 with msg. */
#define REPLAN_RELOAD_THRUST 0.1
#define REPLAN_RELOAD_MAX_S  1.0

static int replan_reload(replan *r, trajectory *pa, double c[2], replan_result *res, char *msg,
                         size_t msg_size)
{
    const double *xb = pa->x + (pa->n - 1) * TRAJ_NX;
    const model_state sb = state_of(xb);
    const double thrust_min = REPLAN_RELOAD_THRUST * r->m->p.mass_kg * HELI_G_MPS2;
    model_guess g = {0};
    model_state ds;
    model_eval e;
    if (model_deriv(r->m, &sb, c, 0.0, &g, &ds, &e) != MODEL_OK || e.thrust_n >= thrust_min)
        return 0;
    trajectory rl, joined;
    if (landing_reload(r->m, &sb, c, &g, pa->t_s[pa->n - 1], thrust_min, REPLAN_RELOAD_MAX_S, &rl,
                       c, msg, msg_size))
        return -1;
    res->reload_s = rl.t_s[rl.n - 1] - rl.t_s[0];
    const int rc = trajectory_join(pa, &rl, &joined);
    trajectory_free(&rl);
    if (rc) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    trajectory_free(pa);
    *pa = joined;
    return 0;
}

/* The lowest contact's depth below the gear's ground-contact level at zero pitch (the wheels,
 * or the skids' toes, heels and tail-rotor guard: heli_gear_contacts, as the wheel rows have
 * them), over the attitudes the elastic problem allows (its hard bound, 70 deg either way):
 * the c.g.'s reference can be at most the wheels' excess minus this below the ground before
 * the touchdown. */
static double replan_wheel_depth_min(const heli_params *p)
{
    heli_contact gc[HELI_CONTACTS_MAX];
    const int ng = heli_gear_contacts(p, gc);
    const double gh = fmax(gc[0].z_m + gc[0].radius_m, gc[1].z_m + gc[1].radius_m);
    double lo = HUGE_VAL;
    for (int i = -140; i <= 140; i++) {
        const double th = units_rad(0.5 * i);
        double d = -HUGE_VAL;
        for (int k = 0; k < ng; k++)
            d = fmax(d, -gc[k].x_m * sin(th) + gc[k].z_m * cos(th) + gc[k].radius_m - gh);
        lo = fmin(lo, d);
    }
    return lo;
}

/* replan_lost_bound with the wheels' depth mw (replan_wheel_depth_min when the wheels'
 * clearance is in the problem, else 0) given: a replan keeps its own, made once. */
static double replan_lost_bound_mw(const replan_def *d, double mw, double h_m, double w_mps,
                                   double load_factor);

double replan_lost_bound(const replan_def *d, double h_m, double w_mps, double load_factor)
{
    const double mw = d->ocp.wheel_clearance ? replan_wheel_depth_min(&d->ocp.model.p) : 0.0;
    return replan_lost_bound_mw(d, mw, h_m, w_mps, load_factor);
}

static double replan_lost_bound_mw(const replan_def *d, double mw, double h_m, double w_mps,
                                   double load_factor)
{
    const heli_params *p = &d->ocp.model.p;
    if (!d->ocp.elastic || !(w_mps > 0.0) || !(h_m > 0.0) || !(load_factor <= p->load_factor_max))
        return 0.0;
    const double g = HELI_G_MPS2, w2 = w_mps * w_mps, ws = d->ocp.w_limit_mps;
    const double tn = ocp_limit_tolerance(p, OCP_LIMIT_LOAD);
    const double tw = ocp_limit_tolerance(p, OCP_LIMIT_WHEEL);
    const double a0 = (p->load_factor_max - 1.0) * g;
    const bool wheels = d->ocp.wheel_clearance; /* else the ground is a hard bound */
    /* Stopping the sink within the height it may fall, H = h + e_w - mw: the load factor's excess
     * e_n(e_w) = w^2 / (2 g H) - (n_max - 1), convex in e_w; its cost with the wheels' is least
     * at H = sqrt(w^2 tw / (2 g tn)) or at e_w = 0. */
    double stop = HUGE_VAL;
    const double ew_opt = wheels ? fmax(0.0, sqrt(w2 * tw / (2.0 * g * tn)) - h_m + mw) : 0.0;
    const double ews[2] = {0.0, ew_opt};
    for (int i = 0; i < 2; i++) {
        const double H = h_m + ews[i] - mw;
        if (!(H > 0.0)) continue;
        const double en = fmax(0.0, w2 / (2.0 * g * H) - (p->load_factor_max - 1.0));
        stop = fmin(stop, en / tn + ews[i] / tw);
    }
    /* Not stopping (no wheel excess: it buys nothing then): the touchdown sink, linear in e_n up
     * to where stopping becomes possible, so least at an end. */
    double touch = HUGE_VAL;
    const double H0 = h_m - mw;
    if (H0 > 0.0 && w2 > 2.0 * a0 * H0) {
        const double eb = w2 / (2.0 * g * H0) - (p->load_factor_max - 1.0);
        const double end[2] = {0.0, eb};
        for (int i = 0; i < 2; i++) {
            const double a = a0 + end[i] * g;
            touch = fmin(touch, end[i] / tn + fmax(0.0, w2 - 2.0 * a * h_m) / (ws * ws));
        }
    }
    const double b = fmin(stop, touch);
    return isfinite(b) ? b : 0.0;
}

/* REPLAN_LOST: the height-rate bound's verdict from the state at the end of the delay (xb at
 * t_b), with the cold guess's glide to the ground as the trajectory shown. */
static replan_status replan_lost(replan *r, trajectory *pa, double t_b, const double *xb,
                                 double bound, replan_result *res)
{
    const model_state s = state_of(xb); /* xb is pa's: read before pa is freed */
    const double sink_mps = xb[TRAJ_W], height_m = r->height_ref - xb[TRAJ_Z];
    trajectory glide;
    if (landing_guess_flight(r->m, r->have_glide ? &r->glide : NULL, t_b, &s, r->height_ref,
                             &glide)) {
        trajectory_free(pa);
        return replan_fail(res, REPLAN_FAILED, "no safe landing, and no glide could be flown");
    }
    const int rc = trajectory_join(pa, &glide, &res->traj);
    trajectory_free(&glide);
    trajectory_free(pa);
    if (rc) return replan_fail(res, REPLAN_FAILED, "out of memory");
    res->e_star = bound;
    r->last_e = bound;
    res->status = REPLAN_LOST;
    snprintf(res->message, sizeof res->message,
             "no safe landing: %.1f m/s of sink %.1f m above the ground cannot be stopped within "
             "the load factor limit (E* at least %.2f, no solve)",
             sink_mps, height_m, bound);
    return REPLAN_LOST;
}

/* A delay that ends on the ground, or under the planning floor (height_min_m, where the
 * touchdown is decided): the pilot cannot act before the touchdown, so the held flight (held on
 * to the ground, for at most REPLAN_HELD_MORE_S more) is the landing, and its touchdown's E (the
 * held samples interpolated to the ground's height) is E*'s lower bound, exact but for the
 * elastic costs of the limits it exceeds on the way. Above 1, REPLAN_LOST with the held flight
 * cut at the ground as the trajectory (pa is taken; else it stays, and REPLAN_TOO_SHORT is
 * returned for the caller to say). c: the controls held. */
#define REPLAN_HELD_MORE_S 1.0

static replan_status replan_held_to_ground(replan *r, trajectory *pa, const double c[2],
                                           replan_result *res)
{
    int i = 1;
    while (i < pa->n && r->height_ref - pa->x[i * TRAJ_NX + TRAJ_Z] > 0.0) i++;
    if (i == pa->n) { /* above the ground at the delay's end: held on to it */
        const model_state se = state_of(pa->x + (pa->n - 1) * TRAJ_NX);
        trajectory more, joined;
        char msg[256];
        if (landing_hold(r->m, &se, c, NULL, pa->t_s[pa->n - 1], REPLAN_HELD_MORE_S, &more, msg,
                         sizeof msg))
            return REPLAN_TOO_SHORT;
        const int rc = trajectory_join(pa, &more, &joined);
        trajectory_free(&more);
        if (rc) return REPLAN_TOO_SHORT;
        trajectory_free(pa);
        *pa = joined;
        while (i < pa->n && r->height_ref - pa->x[i * TRAJ_NX + TRAJ_Z] > 0.0) i++;
        if (i == pa->n) return REPLAN_TOO_SHORT;
    }
    const double *a = pa->x + (i - 1) * TRAJ_NX, *b = pa->x + i * TRAJ_NX;
    const double ha = r->height_ref - a[TRAJ_Z], hb = r->height_ref - b[TRAJ_Z];
    const double f = ha > hb ? ha / (ha - hb) : 1.0; /* the ground between a and b */
    const double u = a[TRAJ_U] + f * (b[TRAJ_U] - a[TRAJ_U]);
    const double w = a[TRAJ_W] + f * (b[TRAJ_W] - a[TRAJ_W]);
    const double us = r->def.ocp.u_limit_mps, ws = r->def.ocp.w_limit_mps;
    const double e = (u / us) * (u / us) + (w / ws) * (w / ws);
    if (!(e > 1.0)) return REPLAN_TOO_SHORT;
    const double t = pa->t_s[i - 1] + f * (pa->t_s[i] - pa->t_s[i - 1]);
    for (int k = 0; k < TRAJ_NX; k++) pa->x[i * TRAJ_NX + k] = a[k] + f * (b[k] - a[k]);
    pa->t_s[i] = t;
    pa->n = i + 1;
    res->traj = *pa; /* taken over */
    trajectory_integrate_distance(&res->traj);
    memset(pa, 0, sizeof *pa);
    res->e_star = e;
    r->last_e = e;
    res->status = REPLAN_LOST;
    snprintf(res->message, sizeof res->message,
             "no safe landing: the ground comes %.2f s after the failure, before the pilot's "
             "delay ends, at %.1f m/s of sink and %.1f m/s forward (E* at least %.2f, no solve)",
             t, w, u, e);
    return REPLAN_LOST;
}

/* Whether every number of st is finite. */
static bool replan_state_finite(const replan_state *st)
{
    const double v[] = {st->time_since_failure_s,
                        st->height_m,
                        st->u_mps,
                        st->w_mps,
                        st->pitch_rad,
                        st->q_rad_s,
                        st->omega_rad_s,
                        st->collective_rad,
                        st->cyclic_rad,
                        st->delay_remaining_s};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i])) return false;
    return true;
}

/* Phase A from st (the replan's height reference set): the controls c (st's, in) held for the
 * rest of the delay, then the rotor reloaded if it is unloaded (c then the reload's end's) into
 * pa. Returns 0, or -1 with msg (pa then empty). */
static int replan_phase_a(replan *r, const replan_state *st, double c[2], trajectory *pa,
                          replan_result *res, char *msg, size_t msg_size)
{
    const model_state s0 = {.z_m = r->height_ref - st->height_m,
                            .u_mps = st->u_mps,
                            .w_mps = st->w_mps,
                            .pitch_rad = st->pitch_rad,
                            .q_rad_s = st->q_rad_s,
                            .omega_rad_s = st->omega_rad_s};
    if (landing_hold(r->m, &s0, c, NULL, st->time_since_failure_s, st->delay_remaining_s, pa, msg,
                     msg_size))
        return -1;
    if (replan_reload(r, pa, c, res, msg, msg_size)) {
        trajectory_free(pa);
        return -1;
    }
    return 0;
}

/* The height-rate bound from xb (a trajectory's state, h_b above the ground) with controls c:
 * its load factor now from the model. */
static double replan_bound_at(const replan *r, const double *xb, const double c[2], double h_b)
{
    const model_state sb = state_of(xb);
    model_guess g = {0};
    model_state ds;
    model_eval e;
    const double n = model_deriv(r->m, &sb, c, 0.0, &g, &ds, &e) == MODEL_OK
                         ? 1.0 - e.dw / HELI_G_MPS2
                         : HUGE_VAL;
    return replan_lost_bound_mw(&r->def, r->wheel_depth_m, h_b, xb[TRAJ_W], n);
}

double replan_state_lost_bound(replan *r, const replan_state *st)
{
    if (!replan_state_finite(st) || !r->def.certify_lost || !r->have_ref ||
        st->delay_remaining_s != 0.0 || !(st->omega_rad_s > 0.0))
        return 0.0; /* the delay is held first (replan_solve flies it); a bad state is not planned
                     */
    /* replan_solve's way to its bound. */
    double c[2] = {st->collective_rad, st->cyclic_rad};
    trajectory pa;
    replan_result res = {0};
    char msg[256];
    if (replan_phase_a(r, st, c, &pa, &res, msg, sizeof msg)) return 0.0;
    const double *xb = pa.x + (pa.n - 1) * TRAJ_NX;
    const double t_b = pa.t_s[pa.n - 1], h_b = r->height_ref - xb[TRAJ_Z];
    double bound = 0.0;
    if (h_b >= r->def.height_min_m &&
        !(r->have_plan && r->plan_end_s - t_b < r->def.time_to_go_min_s))
        bound = replan_bound_at(r, xb, c, h_b);
    trajectory_free(&pa);
    return bound;
}

void replan_set_interrupt(replan *r, bool (*fn)(void *ctx), void *ctx)
{
    ocp_set_interrupt(r->o, fn, ctx);
}

void replan_undo(replan *r)
{
    if (r->undo_checkpointed) ocp_restore(r->o);
    r->have_plan = r->undo_have_plan; /* without a checkpoint its ocp was not solved */
    r->last_e = r->undo_last_e;
    r->plan_end_s = r->undo_plan_end_s;
}

replan_status replan_solve(replan *r, const replan_state *st, replan_result *res)
{
    r->undo_have_plan = r->have_plan;
    r->undo_checkpointed = false;
    r->undo_last_e = r->last_e;
    r->undo_plan_end_s = r->plan_end_s;
    memset(res, 0, sizeof *res);
    res->e_star = -1.0;
    res->state_time_s = st->time_since_failure_s;
    if (!replan_state_finite(st))
        return replan_fail(res, REPLAN_BAD_STATE, "a state is not finite");
    if (st->delay_remaining_s < 0.0 || st->omega_rad_s <= 0.0)
        return replan_fail(res, REPLAN_BAD_STATE, "negative delay or a stopped rotor");
    if (!r->have_ref) {
        r->height_ref = st->height_m;
        r->have_ref = true;
        ocp_set_height_loss(r->o, r->height_ref);
    }
    res->height_ref_m = r->height_ref;
    double c[2] = {st->collective_rad, st->cyclic_rad};
    trajectory pa;
    char msg[256];
    if (replan_phase_a(r, st, c, &pa, res, msg, sizeof msg))
        return replan_fail(res, REPLAN_BAD_STATE, msg);
    const double *xb = pa.x + (pa.n - 1) * TRAJ_NX;
    const double t_b = pa.t_s[pa.n - 1];
    const double h_b = r->height_ref - xb[TRAJ_Z];
    if (h_b < r->def.height_min_m && st->delay_remaining_s > 0.0 && r->def.certify_lost &&
        replan_held_to_ground(r, &pa, c, res) == REPLAN_LOST)
        return REPLAN_LOST;
    if (h_b < r->def.height_min_m) {
        snprintf(msg, sizeof msg, "too low to plan: %.2f m after the delay (floor %.2f m)", h_b,
                 r->def.height_min_m);
        trajectory_free(&pa);
        return replan_fail(res, REPLAN_TOO_SHORT, msg);
    }
    if (r->have_plan && r->plan_end_s - t_b < r->def.time_to_go_min_s) {
        snprintf(msg, sizeof msg, "too short to plan: %.2f s to go on the last plan (floor %.2f s)",
                 r->plan_end_s - t_b, r->def.time_to_go_min_s);
        trajectory_free(&pa);
        return replan_fail(res, REPLAN_TOO_SHORT, msg);
    }
    if (r->def.certify_lost) {
        const double bound = replan_bound_at(r, xb, c, h_b);
        if (bound > 1.0) return replan_lost(r, &pa, t_b, xb, bound, res);
    }
    double x0[NODE_NX_MAX];
    replan_x0(r->m, xb, x0);
    /* Phase B: from the previous plan moved to t_b, else cold. Once the last plan found no
     * safe landing, the warm start has max_iterations_lost: from a state that keeps diverging
     * from the plan (a dive into the ground) warm re-plans rarely converge, and the cold solve
     * they fall back on is the answer. */
    if (r->have_plan) {
        ocp_checkpoint(r->o);
        r->undo_checkpointed = true;
    }
    bool warm = r->have_plan && ocp_shift(r->o, t_b) == 0;
    ocp_status os = OCP_MODEL_ERROR;
    /* The attempts, until one converges: warm (the shifted plan at the re-plan's barrier), the
     * glide guess cold, and (retry_cold) the plan it had once more, shifted, at the
     * continuation's barrier (OCP_WARM): in a state with no safe landing (a low hover with the
     * lever held) the elastic problem's warm and cold solves both stopped now and then ("locally
     * infeasible", or at their limits), where a restart from the plan of 0.1 s before at the
     * larger barrier converged. With no plan at all (retry_held), last a cold start from the
     * controls held to the ground: the 30 ft hover with the pilot 1.5 s late, 7.6 m up at the
     * delay's end with the rotor at 79 %, was "locally infeasible" from the glide guess after
     * 137 iterations and converged from the held flight in 28 (E* 11.5). */
    enum { TRY_WARM, TRY_GLIDE, TRY_PLAN, TRY_HELD };
    const bool lost = r->last_e > REPLAN_LOST_CLEAR;
    static const char *const tries[] = {"warm", "cold", "the last plan", "held"};
    char log[160] = ""; /* the attempts that did not converge, for the message */
    int tried = TRY_WARM;
    /* In the lost regime, all the attempts' iterations together (0: no limit). */
    const int budget = lost ? r->def.max_iterations_lost_total : 0;
    for (int a = warm ? TRY_WARM : TRY_GLIDE; a <= TRY_HELD; a++) {
        if (a > TRY_WARM && !r->def.retry_cold && warm) break;
        int cap = 0;
        if (a == TRY_WARM) {
            cap = lost && r->def.max_iterations_lost > 0 ? r->def.max_iterations_lost
                                                         : r->def.max_iterations_warm;
        } else if (a == TRY_GLIDE) {
            if (replan_cold_guess(r, t_b, xb)) {
                snprintf(res->ocp.message, sizeof res->ocp.message,
                         "no initial guess could be flown");
                os = OCP_MODEL_ERROR;
                continue;
            }
            if (lost) cap = r->def.max_iterations_lost_cold;
        } else if (a == TRY_HELD) {
            if (r->have_plan || !r->def.retry_held || replan_held_guess(r, t_b, xb, c)) break;
            cap = r->def.max_iterations_lost_cold;
        } else if (!(r->have_plan && ocp_restore(r->o) == 0 && ocp_shift(r->o, t_b) == 0)) {
            continue;
        }
        if (budget > 0) {
            const int left = budget - res->iterations;
            if (left <= 0) break;
            cap = cap > 0 ? (cap < left ? cap : left) : left;
        }
        ocp_set_start(r->o, t_b, x0, c);
        ocp_set_max_iterations(r->o, cap);
        /* Outside the lost regime a long warm re-plan may stop at a witness: a feasible landing
         * with E at most 1 says that a safe landing exists, the gauge's verdict, and from the
         * shifted plan the first such point is close to the optimum (the dive's warm re-plans:
         * E within 1 % of the chain's; a cold solve's first is not: 0.456 against 0.291 down the
         * held glide, so the cold ones go to the optimum). */
        const bool witness = a == TRY_WARM && !lost && r->def.certify_safe_iterations > 0;
        ocp_set_stop_below(r->o, witness ? 1.0 : 0.0, r->def.acceptable_constr_viol_tol_warm,
                           r->def.certify_safe_iterations);
        ocp_set_stop_below_after(r->o, r->def.certify_safe_after_s);
        /* A warm re-plan that reaches its limit closing in on the optimum goes on (outside
         * the lost regime: at the loss the cold solve it would give way to is the longest);
         * a cold attempt stops once its barrier says clearly no safe landing. */
        const int closing = a == TRY_WARM && !lost ? r->def.max_iterations_warm_closing : 0;
        ocp_set_closing(r->o, closing, REPLAN_CLOSING_VIOLATION, REPLAN_CLOSING_DUAL);
        ocp_set_stop_above(r->o, a == TRY_WARM ? 0.0 : r->def.certify_lost_above,
                           r->def.acceptable_constr_viol_tol_warm);
        const ocp_start how = a == TRY_WARM ? OCP_REPLAN : a == TRY_PLAN ? OCP_WARM : OCP_COLD;
        os = ocp_solve(r->o, how, &res->ocp);
        if (os == OCP_INTERRUPTED) { /* given up for a newer state: as if never begun */
            res->iterations += res->ocp.iterations;
            res->solve_time_s += res->ocp.solve_time_s;
            trajectory_free(&pa);
            replan_undo(r);
            res->status = REPLAN_INTERRUPTED;
            snprintf(res->message, sizeof res->message, "interrupted after %d iterations",
                     res->iterations);
            return REPLAN_INTERRUPTED;
        }
        tried = a;
        res->iterations += res->ocp.iterations;
        res->solve_time_s += res->ocp.solve_time_s;
        res->warm = a == TRY_WARM || a == TRY_PLAN;
        if (os == OCP_SUCCESS || os == OCP_ACCEPTABLE || !r->def.retry_cold) break;
        const size_t used = strlen(log);
        snprintf(log + used, sizeof log - used, "%s %s %d, ", tries[a], ocp_status_name(os),
                 res->ocp.iterations);
    }
    r->have_plan = os == OCP_SUCCESS || os == OCP_ACCEPTABLE;
    if (!r->have_plan && budget > 0) {
        trajectory_free(&pa);
        res->status = REPLAN_KEPT;
        snprintf(res->message, sizeof res->message,
                 "no safe landing still (the last plan's E* %.2f kept): %s%d iterations in all",
                 r->last_e, log, res->iterations);
        return REPLAN_KEPT;
    }
    if (!r->have_plan) {
        trajectory_free(&pa);
        res->status = REPLAN_FAILED;
        snprintf(res->message, sizeof res->message, "no plan: %s (%.200s)", ocp_status_name(os),
                 res->ocp.message);
        return REPLAN_FAILED;
    }
    r->plan_end_s = res->ocp.touchdown_time_s;
    trajectory pb;
    const int rc = ocp_solution(r->o, &pb) || trajectory_join(&pa, &pb, &res->traj);
    trajectory_free(&pb);
    trajectory_free(&pa);
    if (rc) return replan_fail(res, REPLAN_FAILED, "out of memory");
    res->e_star = res->ocp.objective;
    res->above = res->ocp.above;
    res->bounded = res->ocp.bounded || res->above;
    r->last_e = res->e_star;
    res->status = REPLAN_OK;
    char about[80] = "";
    if (res->ocp.bounded) snprintf(about, sizeof about, " (a safe landing, not the best)");
    if (res->above)
        snprintf(about, sizeof about,
                 " (no safe landing, not the best: the best about %.2f or more)",
                 res->e_star - res->ocp.gap);
    snprintf(res->message, sizeof res->message, "E* %s%.3f%s, %s%s, %d iterations",
             res->ocp.bounded ? "at most " : "", res->e_star, about, log, tries[tried],
             res->iterations);
    return REPLAN_OK;
}
