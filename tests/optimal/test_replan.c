/* test_replan: the landing problem from a state in flight (sim/optimal/replan.h): from the
 * failure it is the ghost; from a state later in the flight the warm re-plan (the previous
 * plan shifted in time) and a cold solve find the same E*; a state outside the limits recovers
 * to them; too short a horizon, a failed solve and a bad state are statuses with messages; the
 * gauge's chain of warm re-plans stops at an acceptable point on a flat optimum. */
#include "testkit.h"

#include "optimal/optimal_testkit.h"

#include <stdlib.h>

#include "input/pilots.h"
#include "sim/model/units.h"
#include "sim/optimal/planner.h"
#include "sim/optimal/replan.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/world/session.h"

/* The ghost's state and controls at time t since the failure (its height placed by the
 * failure's), with the pilot's delay left then. */
static replan_state ghost_state(const scenario_optimal *g, double t, double delay_s)
{
    double x[TRAJ_NX], u[2];
    trajectory_sample(&g->landing.traj, t, x, u);
    return (replan_state){.time_since_failure_s = t,
                          .height_m = g->height_at_failure_m - x[TRAJ_Z],
                          .u_mps = x[TRAJ_U],
                          .w_mps = x[TRAJ_W],
                          .pitch_rad = x[TRAJ_PITCH],
                          .q_rad_s = x[TRAJ_Q],
                          .omega_rad_s = x[TRAJ_OMEGA],
                          .collective_rad = u[0],
                          .cyclic_rad = u[1],
                          .delay_remaining_s = fmax(0.0, delay_s - t)};
}

static replan *make(const replan_def *d)
{
    char err[256];
    replan *r = replan_create(d, err, sizeof err);
    CHECK_MSG(r != NULL, "%s", err);
    return r;
}

typedef struct fixture {
    scenario *sc;
    scenario_optimal ghost; /* the default scenario's, solved once */
} fixture;

static fixture fx;

TEST(from_the_failure_it_is_the_ghost)
{
    /* The failure state (the powered trim, the whole delay to run) is the ghost's problem:
     * the same model, limits, mesh and guess, so at the ghost's tolerance the same E*. The two
     * differ only in phase A's inflow solve (continued from the trim's, or from rest; both
     * converge to 1e-11 of the inflow), and in the planner's one thread (the same bits:
     * test_parallel): E* within 1e-6. At the re-plan's 1e-4 E* is a little high, as an
     * interior point stops before its barrier is down: within 0.5 % (measured 0.14 %). */
    const replan_state st = ghost_state(&fx.ghost, 0.0, fx.sc->pilot_delay_s);
    for (int k = 0; k < 2; k++) {
        replan_def d;
        replan_def_from_scenario(&d, fx.sc);
        if (k == 0) d.ocp.tolerance = 1e-7;
        replan *r = make(&d);
        if (!r) return;
        replan_result res;
        CHECK_MSG(replan_solve(r, &st, &res) == REPLAN_OK, "%s", res.message);
        const double eg = fx.ghost.landing.ocp.objective;
        printf("from the failure, tolerance %g: E* %.6f in %d iterations (the ghost %.6f in %d)\n",
               d.ocp.tolerance, res.e_star, res.iterations, eg, fx.ghost.landing.ocp.iterations);
        if (k == 0)
            CHECK_NEAR(res.e_star, eg, 1e-6);
        else
            CHECK(res.e_star >= eg - 1e-6 && res.e_star < eg * 1.005);
        CHECK(!res.warm && res.traj.n > 100);
        /* The plan starts at the state and ends on the ground at its touchdown time. */
        CHECK_NEAR(res.traj.t_s[0], 0.0, 1e-12);
        const int last = res.traj.n - 1;
        CHECK_NEAR(res.height_ref_m - res.traj.x[last * TRAJ_NX + TRAJ_Z], 0.0, 1e-4);
        CHECK_NEAR(res.traj.t_s[last], res.ocp.touchdown_time_s, 1e-9);
        replan_result_free(&res);
        replan_destroy(r);
    }
}

TEST(warm_from_the_shifted_plan_and_cold_agree)
{
    /* Later in the flight, from the ghost's own state and from one 5 kt faster and 20 ft
     * lower: the re-plan warm-started from the previous plan shifted in time, and a cold solve
     * of the same state, solve one problem (the same mesh on the same horizon) and must find
     * the same E*. Cold solves of this flat objective stop at local optima that spread by about
     * 0.005 in E (docs/model-notes.md), and the re-plan's tolerance leaves E* up to 0.5 % high:
     * 0.01 covers both and is a hundredth of the safe margin. From the ghost's own state the
     * landing left is the ghost's rest (the principle of optimality), re-meshed on the shorter
     * horizon: E* within 0.01 of the ghost's. */
    replan_def d;
    replan_def_from_scenario(&d, fx.sc);
    replan *warm = make(&d);
    if (!warm) return;
    replan_result res;
    const replan_state st0 = ghost_state(&fx.ghost, 0.0, fx.sc->pilot_delay_s);
    CHECK(replan_solve(warm, &st0, &res) == REPLAN_OK);
    replan_result_free(&res);
    for (int k = 0; k < 2; k++) {
        replan_state st = ghost_state(&fx.ghost, 8.0, fx.sc->pilot_delay_s);
        if (k == 1) {
            st.u_mps += 5.0 * UNITS_MPS_PER_KT;
            st.height_m -= 20.0 * UNITS_M_PER_FT;
        }
        replan_result a, b;
        CHECK_MSG(replan_solve(warm, &st, &a) == REPLAN_OK, "%s", a.message);
        replan *cold = make(&d);
        if (!cold) return;
        CHECK_MSG(replan_solve(cold, &st, &b) == REPLAN_OK, "%s", b.message);
        printf("8 s after the failure%s: warm E* %.4f in %d iterations, cold E* %.4f in %d; the "
               "ghost's E %.4f\n",
               k ? ", 5 kt faster and 20 ft lower" : "", a.e_star, a.iterations, b.e_star,
               b.iterations, fx.ghost.landing.ocp.objective);
        CHECK(a.warm && !b.warm);
        CHECK_NEAR(a.e_star, b.e_star, 0.01);
        if (k == 0) CHECK_NEAR(a.e_star, fx.ghost.landing.ocp.objective, 0.01);
        /* A warm start is worth having: fewer iterations than cold. */
        CHECK(a.iterations < b.iterations);
        replan_result_free(&a);
        replan_result_free(&b);
        replan_destroy(cold);
    }
    replan_destroy(warm);
}

TEST(in_the_delay_the_plan_starts_at_its_end)
{
    /* A state 18 ms before the end of the pilot's delay: the controls are held to the delay's
     * end (its last millisecond step, not the last 10 ms sample), where the collocated part
     * begins, and the re-plan starts warm from the plan of the failure state (whose collocated
     * part began at the same instant; a plan that began earlier could not be shifted back). */
    replan_def d;
    replan_def_from_scenario(&d, fx.sc);
    replan *r = make(&d);
    if (!r) return;
    replan_result a, b;
    const replan_state s0 = ghost_state(&fx.ghost, 0.0, fx.sc->pilot_delay_s);
    CHECK(replan_solve(r, &s0, &a) == REPLAN_OK);
    const replan_state s1 =
        ghost_state(&fx.ghost, fx.sc->pilot_delay_s - 0.018, fx.sc->pilot_delay_s);
    CHECK_NEAR(s1.delay_remaining_s, 0.018, 1e-12);
    CHECK(replan_solve(r, &s1, &b) == REPLAN_OK);
    CHECK(b.warm);
    CHECK_NEAR(b.traj.t_s[b.traj.quad_start], fx.sc->pilot_delay_s, 1e-9);
    CHECK_NEAR(b.e_star, a.e_star, 0.005);
    printf("18 ms before the end of the delay: warm %d, %d iterations, E* %.4f\n", b.warm,
           b.iterations, b.e_star);
    replan_result_free(&a);
    replan_result_free(&b);
    replan_destroy(r);
}

/* The state of the flight-test pilot's flight of sc at time t after the failure. */
static bool flight_test_state(const scenario *sc, double t, replan_state *out)
{
    pilot pl;
    session *s = tk_flight_test_session(sc, &pl, 3.0);
    if (!s) return false;
    bool got = false;
    while (s && !got && session_step(s) == SESSION_RUNNING)
        got = replan_state_from_snapshot(session_snapshot(s), sc->pilot_delay_s, out) == 0 &&
              out->time_since_failure_s >= t;
    session_destroy(s);
    pilot_destroy(&pl);
    return got;
}

TEST(a_state_past_its_limits_recovers_to_them)
{
    /* The flight-test pilot noses the 600 ft hover failure down to -17 deg, past the -15 deg
     * pitch limit of the optimizer (Eq. 22): 2.4 s after the failure the pitch is -16.3 deg and
     * still falling. With the limits holding from the start the problem has no solution; with
     * the recovery (replan_def.recovery_s) the plan lands and is back inside its limit once the
     * recovery is over (0.5 s held, then 1.5 s back). */
    scenario *sc = tk_scenario("scenarios/hover-600ft.json");
    if (!sc) return;
    replan_state st;
    CHECK(flight_test_state(sc, 2.4, &st));
    printf("flight-test pilot at %.2f s: pitch %.1f deg, q %.1f deg/s\n", st.time_since_failure_s,
           units_deg(st.pitch_rad), units_deg(st.q_rad_s));
    CHECK(st.pitch_rad < sc->heli.pitch_min_rad);
    for (int k = 0; k < 2; k++) {
        replan_def d;
        replan_def_from_scenario(&d, sc);
        d.recovery_s = k ? 1.5 : 0.0;
        d.ocp.max_iterations = 150; /* the infeasible one needs no more to say so */
        replan *r = make(&d);
        if (!r) break;
        replan_result res;
        const replan_status s = replan_solve(r, &st, &res);
        printf("recovery %.1f s: %s, %s\n", d.recovery_s, replan_status_name(s), res.message);
        if (k == 0) {
            CHECK(s == REPLAN_FAILED);
        } else {
            CHECK(s == REPLAN_OK && res.e_star < 1.0);
            double worst = 0.0;
            for (int i = 0; i < res.traj.n; i++)
                if (res.traj.t_s[i] >= st.time_since_failure_s + 2.0)
                    worst =
                        fmin(worst, res.traj.x[i * TRAJ_NX + TRAJ_PITCH] - sc->heli.pitch_min_rad);
            CHECK_MSG(worst > -1e-6, "pitch %.3f deg below its limit after the recovery",
                      units_deg(-worst));
        }
        replan_result_free(&res);
        replan_destroy(r);
    }
    free(sc);
}

TEST(too_short_failed_and_bad_states_are_statuses)
{
    replan_def d;
    replan_def_from_scenario(&d, fx.sc);
    replan *r = make(&d);
    if (!r) return;
    replan_result res;
    /* Too low: half a metre up, below the 1 m floor. No plan, and a message that says why. */
    replan_state st = ghost_state(&fx.ghost, 8.0, fx.sc->pilot_delay_s);
    st.height_m = 0.5;
    CHECK(replan_solve(r, &st, &res) == REPLAN_TOO_SHORT);
    CHECK(strstr(res.message, "too low") != NULL && res.traj.n == 0 && res.e_star < 0.0);
    replan_result_free(&res);
    /* Too short: a plan, then a state 0.5 s before its touchdown. */
    st = ghost_state(&fx.ghost, 0.0, fx.sc->pilot_delay_s);
    CHECK(replan_solve(r, &st, &res) == REPLAN_OK);
    const double td = res.ocp.touchdown_time_s;
    replan_result_free(&res);
    st = ghost_state(&fx.ghost, td - 0.5, fx.sc->pilot_delay_s);
    st.height_m = 2.0; /* above the height floor: the time decides */
    CHECK(replan_solve(r, &st, &res) == REPLAN_TOO_SHORT);
    CHECK_MSG(strstr(res.message, "too short") != NULL, "%s", res.message);
    replan_result_free(&res);
    /* A state that is not finite. */
    st = ghost_state(&fx.ghost, 8.0, fx.sc->pilot_delay_s);
    st.w_mps = NAN;
    CHECK(replan_solve(r, &st, &res) == REPLAN_BAD_STATE);
    CHECK(strstr(res.message, "finite") != NULL);
    replan_result_free(&res);
    replan_destroy(r);
    /* A solve that fails: two iterations allowed. Reported as such, with IPOPT's status. */
    d.ocp.max_iterations = 2;
    r = make(&d);
    if (!r) return;
    st = ghost_state(&fx.ghost, 8.0, fx.sc->pilot_delay_s);
    CHECK(replan_solve(r, &st, &res) == REPLAN_FAILED);
    CHECK(res.ocp.status == OCP_MAX_ITERATIONS && res.traj.n == 0 && res.e_star < 0.0);
    CHECK_MSG(strstr(res.message, "iteration") != NULL, "%s", res.message);
    replan_result_free(&res);
    replan_destroy(r);
    /* A definition not filled by its default is refused. */
    replan_def z;
    memset(&z, 0, sizeof z);
    char err[256] = "";
    CHECK(replan_create(&z, err, sizeof err) == NULL);
    CHECK(strstr(err, "replan_def_default") != NULL);
}

TEST(the_gauges_warm_replans_stop_on_a_flat_optimum)
{
    /* The window's chain of re-plans over the flight-test pilot's flight of the default
     * scenario, on the live ghost's 60 intervals: the failure's state cold, then every 0.1 s
     * of flight from 0.2 s (the window's first, cold plan outlasts the 0.1 s state), to 5.4 s.
     * Its warm re-plan of the 5.3 s state crept along a flat optimum (the dual infeasibility a
     * few times the tolerance) to the 60-iteration limit and was solved again cold, 99
     * iterations in all; the gauge's acceptable stop ends it within a few, E* within 1 % of a
     * cold solve of the same state (the gauge's own resolution: 60 intervals against 100). */
    planner_def pd;
    planner_def_from_scenario(&pd, fx.sc);
    replan_def d = pd.replan;
    d.ocp.intervals = 60;
    replan_def_gauge(&d);
    replan *r = make(&d);
    pilot pl;
    session *s = tk_flight_test_session(fx.sc, &pl, 3.0);
    if (!r || !s) {
        CHECK(r && s);
        if (s) session_destroy(s), pilot_destroy(&pl);
        replan_destroy(r);
        return;
    }
    int plans = 0, worst = 0;
    double worst_t = 0.0, next = 0.0, e_53 = NAN;
    replan_state st_53 = {0};
    bool first = true;
    while (session_step(s) == SESSION_RUNNING) {
        replan_state st;
        if (replan_state_from_snapshot(session_snapshot(s), fx.sc->pilot_delay_s, &st)) continue;
        const double t = st.time_since_failure_s;
        if (t > 5.45) break;
        if (!first && t < next - 1e-9) continue;
        next = (floor(t / 0.1 + 1e-9) + 1.0) * 0.1;
        if (!first && t < 0.15) continue;
        replan_result res;
        replan_solve(r, &st, &res);
        CHECK_MSG(res.status == REPLAN_OK, "t %.1f s: %s", t, res.message);
        if (!first && res.iterations > worst) {
            worst = res.iterations;
            worst_t = t;
        }
        if (fabs(t - 5.3) < 1e-6) {
            e_53 = res.e_star;
            st_53 = st;
        }
        plans++;
        first = false;
        replan_result_free(&res);
    }
    session_destroy(s);
    pilot_destroy(&pl);
    replan_destroy(r);
    replan_def dc = d; /* the optimum, not a safe landing found on the way */
    dc.certify_safe_iterations = 0;
    replan *c = make(&dc);
    replan_result cold = {0};
    if (c) replan_solve(c, &st_53, &cold);
    printf("chain: %d plans, the worst warm re-plan %d iterations (at %.1f s); E* at 5.3 s %.4f "
           "warm, %.4f cold (%d iterations)\n",
           plans, worst, worst_t, e_53, cold.e_star, cold.iterations);
    CHECK(plans == 54);
    CHECK(worst <= 30);
    CHECK(cold.status == REPLAN_OK && !cold.warm);
    CHECK_NEAR(e_53, cold.e_star, 0.01 * cold.e_star);
    replan_result_free(&cold);
    replan_destroy(c);
}

int main(void)
{
    CHECK(world_system_init() == 0);
    fx.sc = tk_scenario("scenarios/default.json");
    if (!fx.sc) return 1;
    scenario_optimal_def od;
    scenario_optimal_def_default(&od);
    char msg[256];
    CHECK_MSG(scenario_optimal_solve(fx.sc, &od, &fx.ghost, msg, sizeof msg) == OCP_SUCCESS, "%s",
              msg);
    RUN(from_the_failure_it_is_the_ghost);
    RUN(warm_from_the_shifted_plan_and_cold_agree);
    RUN(in_the_delay_the_plan_starts_at_its_end);
    RUN(a_state_past_its_limits_recovers_to_them);
    RUN(too_short_failed_and_bad_states_are_statuses);
    RUN(the_gauges_warm_replans_stop_on_a_flat_optimum);
    scenario_optimal_free(&fx.ghost);
    free(fx.sc);
    world_system_close();
    return TESTKIT_DONE();
}
