/* landing.c: the landing problem around the ocp (see landing.h). */
#include "sim/optimal/landing.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/model/integrate.h"
#include "sim/model/units.h"
#include "sim/optimal/node.h"

struct landing {
    landing_def def;
    ocp *o;
    trim_result glide_trim; /* autorotation at the guess's glide speed */
    bool have_glide;
};

void landing_def_default(landing_def *d)
{
    memset(d, 0, sizeof *d);
    d->stamp = DEF_STAMP;
    ocp_def_default(&d->ocp);
    /* MUMPS's solve of the regularised KKT system needs no check here: the cold landing at 100
     * intervals takes 9 % fewer instructions (callgrind) in the same 53 iterations to the same
     * E*, the H-V diagram's key points stay the same to the fourth digit
     * (docs/performance.md, "The optimal landing and the H-V diagram"). The re-plans keep the
     * check (replan_def_from_scenario: the gauge's chain of warm re-plans in test_replan took
     * up to 32 iterations without it, against 24). */
    d->ocp.fast_steps = true;
    d->pilot_delay_s = 0.5;
}

const landing_def *landing_get_def(const landing *l)
{
    return &l->def;
}

landing *landing_create(const landing_def *def, char *err, size_t err_size)
{
    if (def->stamp != DEF_STAMP) {
        snprintf(err, err_size, "the landing_def was not filled by landing_def_default");
        return NULL;
    }
    landing *l = calloc(1, sizeof *l);
    if (!l) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    l->def = *def;
    if (!(def->pilot_delay_s >= 0.0 && def->pilot_delay_s <= 5.0)) {
        snprintf(err, err_size, "pilot delay %g s outside 0 to 5 s", def->pilot_delay_s);
        free(l);
        return NULL;
    }
    ocp_def od = def->ocp;
    if (!(od.height_loss_m > 0.0)) od.height_loss_m = 100.0;
    l->o = ocp_create(&od, err, err_size);
    if (!l->o) {
        free(l);
        return NULL;
    }
    /* The guess glides at 50 kt, the autorotation's attitude and cyclic as references. */
    l->have_glide = landing_glide_trim(&def->ocp.model, &l->glide_trim) == 0;
    return l;
}

void landing_destroy(landing *l)
{
    if (!l) return;
    ocp_destroy(l->o);
    free(l);
}

void landing_result_free(landing_result *res)
{
    trajectory_free(&res->traj);
}

/* The trajectory sample of a full model state. */
static void landing_store(trajectory *t, int i, double time, const model_state *s, const double *c,
                          const model_eval *e, double omega_r)
{
    t->t_s[i] = time;
    double *x = t->x + i * TRAJ_NX;
    x[TRAJ_Z] = s->z_m;
    x[TRAJ_U] = s->u_mps;
    x[TRAJ_W] = s->w_mps;
    x[TRAJ_PITCH] = s->pitch_rad;
    x[TRAJ_Q] = s->q_rad_s;
    x[TRAJ_OMEGA] = s->omega_rad_s;
    t->u[2 * i] = c[0];
    t->u[2 * i + 1] = c[1];
    if (e) {
        t->v_mps[i] = e->v * omega_r;
        t->alpha_e_rad[i] = e->alpha_e_rad;
        t->load_factor[i] = 1.0 - e->dw / HELI_G_MPS2;
        t->nu_hat[i] = e->vbar > 0.0 ? e->nu_t / e->vbar : 0.0;
        t->alpha_r_rad[i] = atan2(e->nu_t, e->mu_t);
    }
}

/* Flight from s0 with the controls c0, the collective rising at collective_rate_rad_s (0: held)
 * up to its stop, for duration_s or, with a finite thrust_min_n, until the thrust reaches it
 * (checked after every step); RK4 at 1 ms, sampled every 10 ms and at the last step. The
 * controls at the end into c_end (may be NULL). */
static int landing_fly(const model *m, const model_state *s0, const double c0[2],
                       double collective_rate_rad_s, const model_guess *g0, double t0_s,
                       double duration_s, double thrust_min_n, trajectory *traj, double c_end[2],
                       char *msg, size_t msg_size)
{
    const double dt = 1e-3;
    const int steps = (int)lround(duration_s / dt), every = 10;
    /* Every 10 ms and the last step: a delay left that is not a multiple of 10 ms (a state in
     * the middle of it) still ends on its own last step. */
    const int n = steps / every + 1 + (steps % every != 0);
    if (trajectory_alloc(traj, n < 2 ? 2 : n)) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    traj->dyn = m->opts.dyn;
    model_state s = *s0;
    model_guess g = g0 ? *g0 : (model_guess){0};
    model_state ds;
    model_eval e;
    const double omr = m->p.rotor_radius_m;
    double c[2] = {c0[0], c0[1]};
    model_deriv(m, &s, c, 0.0, &g, &ds, &e);
    landing_store(traj, 0, t0_s, &s, c, &e, s.omega_rad_s * omr);
    const bool until_thrust = isfinite(thrust_min_n);
    int k = 1;
    for (int i = 1; i <= steps; i++) {
        if (model_rk4_step(m, &s, c, 0.0, dt, &g) != MODEL_OK) {
            snprintf(msg, msg_size, "the rotor model failed %s",
                     until_thrust ? "while the rotor was reloaded" : "during the pilot's delay");
            trajectory_free(traj);
            return -1;
        }
        if (collective_rate_rad_s > 0.0)
            c[0] = fmin(c[0] + collective_rate_rad_s * dt, m->p.collective_max_rad);
        bool last = i == steps;
        if (until_thrust && !last) {
            model_guess gg = g;
            last =
                model_deriv(m, &s, c, 0.0, &gg, &ds, &e) == MODEL_OK && e.thrust_n >= thrust_min_n;
        }
        if ((i % every == 0 || last) && k < traj->n) {
            model_deriv(m, &s, c, 0.0, &g, &ds, &e);
            landing_store(traj, k++, t0_s + i * dt, &s, c, &e, s.omega_rad_s * omr);
        }
        if (last) break;
    }
    if (until_thrust) traj->n = k; /* the samples flown */
    if (k < 2) { /* no delay: two identical samples keep the trajectory well formed */
        traj->n = 2;
        traj->t_s[1] = traj->t_s[0] + 1e-9;
        memcpy(traj->x + TRAJ_NX, traj->x, TRAJ_NX * sizeof *traj->x);
        memcpy(traj->u + 2, traj->u, 2 * sizeof *traj->u);
    }
    if (c_end) memcpy(c_end, c, 2 * sizeof *c);
    return 0;
}

int landing_hold(const model *m, const model_state *s0, const double c[2], const model_guess *g0,
                 double t0_s, double duration_s, trajectory *traj, char *msg, size_t msg_size)
{
    return landing_fly(m, s0, c, 0.0, g0, t0_s, duration_s, NAN, traj, NULL, msg, msg_size);
}

int landing_reload(const model *m, const model_state *s0, const double c[2], const model_guess *g0,
                   double t0_s, double thrust_min_n, double max_s, trajectory *traj,
                   double c_end[2], char *msg, size_t msg_size)
{
    const heli_params *p = &m->p;
    /* Unlimited (the paper's form): the lever's full travel in half a second, the S-58's. */
    const double rate = p->collective_rate_max_rad_s > 0.0
                            ? p->collective_rate_max_rad_s
                            : 2.0 * (p->collective_max_rad - p->collective_min_rad);
    return landing_fly(m, s0, c, rate, g0, t0_s, max_s, thrust_min_n, traj, c_end, msg, msg_size);
}

int landing_phase_a(const model *m, double speed_mps, double flight_path_rad, double delay_s,
                    trim_result *trim, trajectory *traj, char *msg, size_t msg_size)
{
    trim_request rq = {.speed_mps = speed_mps, .flight_path_rad = flight_path_rad};
    char tmsg[200];
    const trim_status ts = trim_solve(m, &rq, trim, tmsg, sizeof tmsg);
    if (ts != TRIM_OK) {
        snprintf(msg, msg_size, "no powered trim at %.1f kt, %.1f deg: %s", units_kt(speed_mps),
                 units_deg(flight_path_rad), tmsg);
        return -1;
    }
    const model_state s = {.u_mps = trim->x[MODEL_U],
                           .w_mps = trim->x[MODEL_W],
                           .pitch_rad = trim->x[MODEL_PITCH],
                           .q_rad_s = 0.0,
                           .omega_rad_s = trim->x[MODEL_OMEGA]};
    const model_guess g = {.v = trim->eval.v};
    return landing_hold(m, &s, trim->c, &g, 0.0, delay_s, traj, msg, msg_size);
}

int landing_glide_trim(const model *m, trim_result *glide)
{
    trim_request rq = {.speed_mps = 50.0 * UNITS_MPS_PER_KT, .autorotation = 1};
    return trim_solve(m, &rq, glide, NULL, 0) == TRIM_OK ? 0 : -1;
}

/* The cold-start guess: from the end of the delay, a glide with the collective governing the
 * rotor and the cyclic holding a 50 kt attitude, a cyclic flare below 25 m and a collective
 * pull below 8 m, flown with RK4 until the ground. Dynamically consistent, rarely optimal. */
int landing_guess_flight(const model *m, const trim_result *glide, double t0, const model_state *s0,
                         double h0, trajectory *out)
{
    const heli_params *p = &m->p;
    const bool rigid = m->opts.dyn == MODEL_DYN_RIGID;
    const double dt = 0.01, every = 5;
    const int max_steps = 12000;
    trajectory tmp;
    if (trajectory_alloc(&tmp, max_steps / (int)every + 2)) return -1;
    tmp.dyn = m->opts.dyn;
    const double th_ar = glide ? glide->c[MODEL_COLLECTIVE] : units_rad(4.5);
    const double ths_ar = glide ? glide->c[MODEL_CYCLIC] : 0.0;
    const double pitch_ar = glide ? glide->x[MODEL_PITCH] : 0.0;
    const double u_glide = 50.0 * UNITS_MPS_PER_KT;
    model_state s = *s0;
    model_guess g = {0};
    int k = 0;
    double c[2] = {th_ar, rigid ? ths_ar : pitch_ar - p->shaft_tilt_rad};
    for (int i = 0; i <= max_steps; i++) {
        const double h = h0 - s.z_m;
        const double om = s.omega_rad_s / p->rotor_speed_rad_s;
        double pitch_cmd = pitch_ar + 0.0116 * (s.u_mps - u_glide);
        pitch_cmd = fmin(fmax(pitch_cmd, units_rad(-15)), units_rad(10));
        double col = th_ar + 0.3 * (om - 1.0);
        if (h < 25.0) pitch_cmd = fmin(fmax(pitch_ar + 0.05 * (s.u_mps - 5.0), 0.0), units_rad(15));
        if (h < 3.0) pitch_cmd = units_rad(2);
        if (h < 8.0) col = fmax(col, th_ar + 0.5 * (s.w_mps - 1.0));
        c[0] = fmin(fmax(col, p->collective_min_rad), p->collective_max_rad);
        if (rigid) {
            c[1] = ths_ar + 0.5 * (pitch_cmd - s.pitch_rad) - 0.3 * s.q_rad_s;
            c[1] = fmin(fmax(c[1], p->cyclic_min_rad), p->cyclic_max_rad);
        } else {
            c[1] = pitch_cmd - p->shaft_tilt_rad;
            s.pitch_rad = pitch_cmd;
        }
        if (i % (int)every == 0 || h <= 0.0) {
            model_state ds;
            model_eval e;
            model_guess gg = g;
            const bool ok = model_deriv(m, &s, c, 0.0, &gg, &ds, &e) == MODEL_OK;
            landing_store(&tmp, k++, t0 + i * dt, &s, c, ok ? &e : NULL,
                          s.omega_rad_s * p->rotor_radius_m);
        }
        if (h <= 0.0 || k >= tmp.n) break;
        if (model_rk4_step(m, &s, c, 0.0, dt, &g) != MODEL_OK) break;
    }
    if (k < 2) {
        trajectory_free(&tmp);
        return -1;
    }
    /* Keep the k samples taken. */
    tmp.n = k;
    const int rc = trajectory_copy(out, &tmp);
    trajectory_free(&tmp);
    return rc;
}

ocp_status landing_solve(landing *l, double height_m, double speed_mps, ocp_start start,
                         landing_result *res)
{
    memset(res, 0, sizeof *res);
    const model *m = &ocp_get_def(l->o)->model; /* smoothed, as the NLP sees it */
    trajectory pa;
    char msg[256];
    if (landing_phase_a(m, speed_mps, l->def.flight_path_rad, l->def.pilot_delay_s, &res->trim, &pa,
                        msg, sizeof msg)) {
        res->ocp.status = OCP_MODEL_ERROR;
        snprintf(res->ocp.message, sizeof res->ocp.message, "%s", msg);
        return res->ocp.status;
    }
    const double *xa = pa.x + (pa.n - 1) * TRAJ_NX;
    double x0[NODE_NX_MAX];
    if (m->opts.dyn == MODEL_DYN_RIGID) {
        memcpy(x0, xa, 6 * sizeof *x0);
    } else {
        x0[0] = xa[TRAJ_Z];
        x0[1] = xa[TRAJ_U];
        x0[2] = xa[TRAJ_W];
        x0[3] = xa[TRAJ_OMEGA];
    }
    memcpy(res->state_at_delay, x0, sizeof res->state_at_delay);
    const double td = pa.t_s[pa.n - 1];
    if (height_m - xa[TRAJ_Z] <= 0.05) {
        res->ocp.status = OCP_INFEASIBLE;
        snprintf(res->ocp.message, sizeof res->ocp.message,
                 "the helicopter reaches the ground during the %.1f s delay", l->def.pilot_delay_s);
        trajectory_free(&pa);
        return res->ocp.status;
    }
    ocp_set_start(l->o, td, x0, res->trim.c); /* the controls stay at trim through the delay */
    ocp_set_height_loss(l->o, height_m);
    if (start == OCP_COLD || !ocp_has_solution(l->o)) { /* nothing to warm-start from */
        model_state s0 = {.z_m = xa[TRAJ_Z],
                          .u_mps = xa[TRAJ_U],
                          .w_mps = xa[TRAJ_W],
                          .pitch_rad = xa[TRAJ_PITCH],
                          .q_rad_s = xa[TRAJ_Q],
                          .omega_rad_s = xa[TRAJ_OMEGA]};
        trajectory guess;
        if (landing_guess_flight(m, l->have_glide ? &l->glide_trim : NULL, td, &s0, height_m,
                                 &guess) ||
            ocp_set_guess(l->o, &guess)) {
            trajectory_free(&pa);
            res->ocp.status = OCP_MODEL_ERROR;
            snprintf(res->ocp.message, sizeof res->ocp.message, "no initial guess could be flown");
            return res->ocp.status;
        }
        trajectory_free(&guess);
    }
    ocp_solve(l->o, start, &res->ocp);
    trajectory pb;
    if (ocp_solution(l->o, &pb) == 0) {
        trajectory_join(&pa, &pb, &res->traj);
        trajectory_free(&pb);
    }
    trajectory_free(&pa);
    return res->ocp.status;
}
