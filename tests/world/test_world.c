/* test_world.c: the ODE world against an RK4 integration of the pure right-hand side. */
#include "testkit.h"

#include "sim/model/trim.h"
#include "sim/model/units.h"
#include "sim/world/world.h"

static model make(void)
{
    heli_params p;
    heli_params_s58(&p);
    model m;
    model_init(&m, &p, 1.225, NULL);
    return m;
}

/* The flight both integrators fly: powered trim at 60 kt, failure at t = 0, collective held for
 * the pilot delay (0.5 s) then lowered to the 60 kt autorotation's, and the cyclic holding the
 * autorotation's pitch attitude (Theta and q feedback). Controls are computed from the state
 * at the start of each step and held over it (zero-order hold), in both integrators alike. */
typedef struct flight_plan {
    trim_result powered, autorot;
} flight_plan;

static void plan(const model *m, flight_plan *fp)
{
    trim_request rq = {.speed_mps = 60 * UNITS_MPS_PER_KT};
    CHECK(trim_solve(m, &rq, &fp->powered, NULL, 0) == TRIM_OK);
    rq.autorotation = 1;
    CHECK(trim_solve(m, &rq, &fp->autorot, NULL, 0) == TRIM_OK);
}

static void controls(const flight_plan *fp, double t, const model_state *s, double *c)
{
    const double pitch_ref = fp->autorot.x[MODEL_PITCH];
    c[0] = t < 0.5 ? fp->powered.c[0] : fp->autorot.c[0];
    c[1] = fp->autorot.c[1] - 0.5 * (s->pitch_rad - pitch_ref) - 0.3 * s->q_rad_s;
}

static void fly_ode(const model *m, const flight_plan *fp, double dt, double seconds,
                    model_state *out, double *max_accel)
{
    world_def def;
    world_def_default(&def);
    def.model = *m;
    def.step_s = dt;
    def.height_m = 1000.0;
    const trim_result *tr = &fp->powered;
    def.initial = (model_state){.u_mps = tr->x[MODEL_U],
                                .w_mps = tr->x[MODEL_W],
                                .pitch_rad = tr->x[MODEL_PITCH],
                                .omega_rad_s = tr->x[MODEL_OMEGA]};
    def.engine_torque_n_m = tr->engine_torque_n_m;
    def.v_guess = tr->eval.v;
    char err[256];
    world *w = world_create(&def, err, sizeof err);
    CHECK_MSG(w != NULL, "%s", err);
    if (!w) return;
    world_fail_engine(w);
    *max_accel = 0.0;
    const long n = lround(seconds / dt);
    for (long i = 0; i < n; i++) {
        double c[2];
        controls(fp, i * dt, &world_get(w)->s, c);
        if (world_step(w, c[0], c[1]) != WORLD_OK) {
            CHECK_MSG(0, "%s", world_message(w));
            break;
        }
        const model_eval *e = &world_get(w)->eval;
        *max_accel = fmax(*max_accel, fmax(fabs(e->du), fabs(e->dw)));
    }
    *out = world_get(w)->s;
    world_destroy(w);
}

static void fly_rk4(const model *m, const flight_plan *fp, double dt, double seconds,
                    model_state *out)
{
    const trim_result *tr = &fp->powered;
    model_state s = {.u_mps = tr->x[MODEL_U],
                     .w_mps = tr->x[MODEL_W],
                     .pitch_rad = tr->x[MODEL_PITCH],
                     .omega_rad_s = tr->x[MODEL_OMEGA]};
    model_guess vg = {.v = tr->eval.v};
    const long n = lround(seconds / dt);
    for (long i = 0; i < n; i++) {
        double c[2];
        controls(fp, i * dt, &s, c);
        CHECK(model_rk4_step(m, &s, c, 0.0, dt, &vg) == MODEL_OK);
    }
    *out = s;
}

static void print_state(const char *label, const model_state *s)
{
    printf("%-10s z %.4f u %.5f w %.5f pitch %.6f q %.6f omega %.5f x %.3f\n", label, s->z_m,
           s->u_mps, s->w_mps, s->pitch_rad, s->q_rad_s, s->omega_rad_s, s->x_m);
}

TEST(ode_against_rk4_10s)
{
    CHECK(world_system_init() == 0);
    model m = make();
    flight_plan fp;
    plan(&m, &fp);
    model_state a, b, r;
    double acc_a, acc_b;
    fly_ode(&m, &fp, 1e-3, 10.0, &a, &acc_a);
    fly_ode(&m, &fp, 0.5e-3, 10.0, &b, &acc_b);
    fly_rk4(&m, &fp, 1e-3, 10.0, &r);
    print_state("ODE 1 ms", &a);
    print_state("ODE 0.5 ms", &b);
    print_state("RK4 1 ms", &r);
    /* It is an autorotation: rotor speed recovered to within 5 % of nominal, a steady
     * descent near the 60 kt autorotation's 8 m/s, attitude held. */
    CHECK_NEAR(r.omega_rad_s / m.p.rotor_speed_rad_s, 1.0, 0.05);
    CHECK_NEAR(r.w_mps, fp.autorot.descent_rate_mps, 2.0);
    CHECK_NEAR(r.pitch_rad, fp.autorot.x[MODEL_PITCH], 0.05);
    /* ODE's semi-implicit Euler is first order: over T = 10 s at dt = 1 ms its error is at most
     * about T dt/2 max|a| in velocity and T^2 dt/2 max|a| / 2 in position. RK4's error at 1 ms
     * is negligible beside it (fourth order). */
    const double T = 10.0, dt = 1e-3;
    const double tol_v = T * dt / 2.0 * acc_a, tol_x = T * T * dt / 4.0 * acc_a;
    CHECK_NEAR(a.u_mps, r.u_mps, tol_v);
    CHECK_NEAR(a.w_mps, r.w_mps, tol_v);
    CHECK_NEAR(a.z_m, r.z_m, tol_x);
    CHECK_NEAR(a.x_m, r.x_m, tol_x);
    CHECK_NEAR(a.omega_rad_s, r.omega_rad_s, 0.01); /* 0.04 % of Omega_0 */
    CHECK_NEAR(a.pitch_rad, r.pitch_rad, 1e-3);
    /* And the error is first order: halving the step halves it (Richardson, within 25 %). */
    const double ea = a.z_m - r.z_m, eb = b.z_m - r.z_m;
    CHECK_MSG(fabs(ea / eb - 2.0) < 0.5, "z error %.3g at 1 ms, %.3g at 0.5 ms", ea, eb);
    world_system_close();
}

TEST(a_failed_step_keeps_the_last_good_state)
{
    /* world.h's contract: on failure the world keeps its last good state. In a 60 kt cruise the
     * cyclic goes full aft and stays: the nose rises until the envelope check (75 deg of pitch)
     * stops the step. The snapshot then is the last step's, inside the envelope, and a second
     * attempt fails the same way from the same state (the ODE body was put back too). Before
     * the fix the snapshot held the failing state. */
    const model m = make();
    flight_plan fp;
    plan(&m, &fp);
    world_def def;
    world_def_default(&def);
    def.model = m;
    def.height_m = 3000.0;
    const trim_result *tr = &fp.powered;
    def.initial = (model_state){.u_mps = tr->x[MODEL_U],
                                .w_mps = tr->x[MODEL_W],
                                .pitch_rad = tr->x[MODEL_PITCH],
                                .omega_rad_s = tr->x[MODEL_OMEGA]};
    def.engine_torque_n_m = tr->engine_torque_n_m;
    def.v_guess = tr->eval.v;
    char err[256];
    CHECK(world_system_init() == 0);
    world *w = world_create(&def, err, sizeof err);
    CHECK_MSG(w != NULL, "%s", err);
    if (!w) return;
    const double coll = tr->c[MODEL_COLLECTIVE], aft = m.p.cyclic_max_rad;
    world_status st = WORLD_OK;
    world_snapshot good = *world_get(w);
    for (long i = 0; i < 60000 && st == WORLD_OK; i++) {
        good = *world_get(w);
        st = world_step(w, coll, aft);
    }
    CHECK_MSG(st == WORLD_ENVELOPE, "status %d: %s", st, world_message(w));
    const world_snapshot *now = world_get(w);
    CHECK(now->step == good.step);
    CHECK(memcmp(&now->s, &good.s, sizeof good.s) == 0);
    CHECK(fabs(now->s.pitch_rad) <= units_rad(75.0));
    CHECK(strstr(world_message(w), "exceeds 75 deg") != NULL);
    /* Again from the same state: the same failure, the same snapshot. */
    CHECK(world_step(w, coll, aft) == WORLD_ENVELOPE);
    CHECK(world_get(w)->step == good.step);
    CHECK(memcmp(&world_get(w)->s, &good.s, sizeof good.s) == 0);
    world_destroy(w);
    world_system_close();
}

int main(void)
{
    RUN(ode_against_rk4_10s);
    RUN(a_failed_step_keeps_the_last_good_state);
    return TESTKIT_DONE();
}
