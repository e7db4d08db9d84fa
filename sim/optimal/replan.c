/* replan.c: the landing problem from a state in flight (see replan.h). */
#include "sim/optimal/replan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/optimal/landing.h"
#include "sim/optimal/node.h"
#include "sim/optimal/scenario_optimal.h"

struct replan {
    replan_def def;
    ocp *o;
    const model *m;    /* the ocp's (smoothed) model */
    trim_result glide; /* the cold guess's glide */
    bool have_glide;
    bool have_ref;     /* height_ref is set (the first solve since create or reset) */
    double height_ref; /* z = height_ref - h */
    bool have_plan;    /* the ocp holds a converged plan to shift */
    double plan_end_s; /* its touchdown time since the failure */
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
    ocp_set_recovery(r->o, def->recovery_s);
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

/* A cold start at t_b from the state xb (trajectory order). Returns 0 or -1. */
static int replan_cold_guess(replan *r, double t_b, const double *xb)
{
    const model_state s = {.z_m = xb[TRAJ_Z],
                           .u_mps = xb[TRAJ_U],
                           .w_mps = xb[TRAJ_W],
                           .pitch_rad = xb[TRAJ_PITCH],
                           .q_rad_s = xb[TRAJ_Q],
                           .omega_rad_s = xb[TRAJ_OMEGA]};
    trajectory guess;
    if (landing_guess_flight(r->m, r->have_glide ? &r->glide : NULL, t_b, &s, r->height_ref,
                             &guess))
        return -1;
    const int rc = ocp_set_guess(r->o, &guess);
    trajectory_free(&guess);
    return rc;
}

replan_status replan_solve(replan *r, const replan_state *st, replan_result *res)
{
    memset(res, 0, sizeof *res);
    res->e_star = -1.0;
    res->state_time_s = st->time_since_failure_s;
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
        if (!isfinite(v[i])) return replan_fail(res, REPLAN_BAD_STATE, "a state is not finite");
    if (st->delay_remaining_s < 0.0 || st->omega_rad_s <= 0.0)
        return replan_fail(res, REPLAN_BAD_STATE, "negative delay or a stopped rotor");
    if (!r->have_ref) {
        r->height_ref = st->height_m;
        r->have_ref = true;
        ocp_set_height_loss(r->o, r->height_ref);
    }
    res->height_ref_m = r->height_ref;
    /* Phase A: the controls held for the rest of the delay. */
    const model_state s0 = {.z_m = r->height_ref - st->height_m,
                            .u_mps = st->u_mps,
                            .w_mps = st->w_mps,
                            .pitch_rad = st->pitch_rad,
                            .q_rad_s = st->q_rad_s,
                            .omega_rad_s = st->omega_rad_s};
    const double c[2] = {st->collective_rad, st->cyclic_rad};
    trajectory pa;
    char msg[256];
    if (landing_hold(r->m, &s0, c, NULL, st->time_since_failure_s, st->delay_remaining_s, &pa, msg,
                     sizeof msg))
        return replan_fail(res, REPLAN_BAD_STATE, msg);
    const double *xb = pa.x + (pa.n - 1) * TRAJ_NX;
    const double t_b = pa.t_s[pa.n - 1];
    const double h_b = r->height_ref - xb[TRAJ_Z];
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
    double x0[NODE_NX_MAX];
    replan_x0(r->m, xb, x0);
    /* Phase B: from the previous plan moved to t_b, else cold; a failed warm start once more
     * cold. */
    bool warm = r->have_plan && ocp_shift(r->o, t_b) == 0;
    ocp_status os = OCP_MODEL_ERROR;
    for (int attempt = 0; attempt < 2; attempt++) {
        if (!warm && replan_cold_guess(r, t_b, xb)) {
            snprintf(res->ocp.message, sizeof res->ocp.message, "no initial guess could be flown");
            os = OCP_MODEL_ERROR;
            break;
        }
        ocp_set_start(r->o, t_b, x0, c);
        ocp_set_max_iterations(r->o, warm ? r->def.max_iterations_warm : 0);
        os = ocp_solve(r->o, warm ? OCP_REPLAN : OCP_COLD, &res->ocp);
        res->iterations += res->ocp.iterations;
        res->solve_time_s += res->ocp.solve_time_s;
        res->warm = warm;
        if (os == OCP_SUCCESS || os == OCP_ACCEPTABLE || !warm || !r->def.retry_cold) break;
        warm = false;
    }
    r->have_plan = os == OCP_SUCCESS || os == OCP_ACCEPTABLE;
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
    res->status = REPLAN_OK;
    snprintf(res->message, sizeof res->message, "E* %.3f, %s, %d iterations", res->e_star,
             res->warm ? "warm" : "cold", res->iterations);
    return REPLAN_OK;
}
