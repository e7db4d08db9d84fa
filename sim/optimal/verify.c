/* verify.c: re-flight of an optimal solution (see verify.h). */
#include "sim/optimal/verify.h"

#include <math.h>
#include <string.h>

#include "sim/model/integrate.h"
#include "sim/world/world.h"

static void verify_at_tf(verify_flight *f, double height, const model_state *s,
                         const trajectory *sol)
{
    const int n = sol->n - 1;
    f->flown = true;
    f->height_m = height;
    f->u_mps = s->u_mps;
    f->w_mps = s->w_mps;
    f->pitch_rad = s->pitch_rad;
    f->omega_rad_s = s->omega_rad_s;
    f->du_mps = s->u_mps - sol->x[n * TRAJ_NX + TRAJ_U];
    f->dw_mps = s->w_mps - sol->x[n * TRAJ_NX + TRAJ_W];
    f->dpitch_rad = s->pitch_rad - sol->x[n * TRAJ_NX + TRAJ_PITCH];
}

static void verify_finish(verify_flight *f, double t, const model_state *s, double us, double ws,
                          const trajectory *sol)
{
    f->touched = true;
    f->time_s = t;
    f->td_u_mps = s->u_mps;
    f->td_w_mps = s->w_mps;
    f->td_pitch_rad = s->pitch_rad;
    f->td_omega_rad_s = s->omega_rad_s;
    f->ellipse = (s->u_mps / us) * (s->u_mps / us) + (s->w_mps / ws) * (s->w_mps / ws);
    f->dt_s = t - trajectory_end_time(sol);
}

/* The point mass flies its own controls (phi) as attitude; the rigid body flies them as is. */
static void verify_controls(const model *m, const trajectory *sol, double t, double *c,
                            double *pitch_pm)
{
    double x[TRAJ_NX];
    trajectory_sample(sol, t, x, c);
    *pitch_pm = m->opts.dyn == MODEL_DYN_POINT_MASS ? c[MODEL_CYCLIC] + m->p.shaft_tilt_rad : 0.0;
}

static void verify_rk4(const model *m, const trim_result *trim, double h0, const trajectory *sol,
                       double us, double ws, verify_flight *out)
{
    const double dt = 1e-3, tf = trajectory_end_time(sol), t_end = tf + 3.0;
    model_state s = {.u_mps = trim->x[MODEL_U],
                     .w_mps = trim->x[MODEL_W],
                     .pitch_rad = trim->x[MODEL_PITCH],
                     .omega_rad_s = trim->x[MODEL_OMEGA]};
    model_guess g = {.v = trim->eval.v};
    for (double t = 0.0; t < t_end; t += dt) {
        double c[2], pitch;
        verify_controls(m, sol, t, c, &pitch);
        if (m->opts.dyn == MODEL_DYN_POINT_MASS) s.pitch_rad = pitch;
        const model_state prev = s;
        if (model_rk4_step(m, &s, c, 0.0, dt, &g) != MODEL_OK) return;
        if (!out->flown && t + dt >= tf) verify_at_tf(out, h0 - s.z_m, &s, sol);
        if (s.z_m >= h0 && !out->touched) { /* interpolate to the ground within the step */
            const double f = (h0 - prev.z_m) / (s.z_m - prev.z_m);
            model_state at = prev;
            at.u_mps += f * (s.u_mps - prev.u_mps);
            at.w_mps += f * (s.w_mps - prev.w_mps);
            at.pitch_rad += f * (s.pitch_rad - prev.pitch_rad);
            at.omega_rad_s += f * (s.omega_rad_s - prev.omega_rad_s);
            verify_finish(out, t + f * dt, &at, us, ws, sol);
        }
        if (out->touched && out->flown) return;
    }
}

static void verify_ode(const model *m, const trim_result *trim, double h0, const trajectory *sol,
                       double us, double ws, verify_flight *out)
{
    if (m->opts.dyn != MODEL_DYN_RIGID) return; /* the ODE world flies the rigid body only */
    world_def def;
    world_def_default(&def);
    def.model = *m;
    def.height_m = h0;
    def.initial = (model_state){.u_mps = trim->x[MODEL_U],
                                .w_mps = trim->x[MODEL_W],
                                .pitch_rad = trim->x[MODEL_PITCH],
                                .omega_rad_s = trim->x[MODEL_OMEGA]};
    def.engine_torque_n_m = trim->engine_torque_n_m;
    def.v_guess = trim->eval.v;
    char err[256];
    world *w = world_create(&def, err, sizeof err);
    if (!w) return;
    world_fail_engine(w);
    const double tf = trajectory_end_time(sol), t_end = tf + 3.0;
    while (world_get(w)->t_s < t_end) {
        const double t = world_get(w)->t_s;
        double c[2], pitch;
        verify_controls(m, sol, t, c, &pitch);
        if (world_step(w, c[0], c[1]) != WORLD_OK) break;
        const world_snapshot *sn = world_get(w);
        if (!out->flown && sn->t_s >= tf) verify_at_tf(out, sn->height_m, &sn->s, sol);
        if (!out->touched && (sn->main_contact || sn->tail_contact || sn->guard_contact))
            verify_finish(out, sn->t_s, &sn->s, us, ws, sol);
        if (out->touched && out->flown) break;
    }
    world_destroy(w);
}

int verify_landing(const model *m, const trim_result *trim, double h0, const trajectory *sol,
                   double us, double ws, verify_result *out)
{
    memset(out, 0, sizeof *out);
    if (!sol || sol->n < 2) return -1;
    model exact = *m;
    exact.opts.smooth = false;
    verify_rk4(&exact, trim, h0, sol, us, ws, &out->rk4);
    verify_ode(&exact, trim, h0, sol, us, ws, &out->ode);
    return 0;
}
