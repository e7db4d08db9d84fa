/* test_gauge: the survivability gauge's landing problem (replan_def_gauge) from states outside
 * the limits: within them it is the strict problem; a dive past the pitch limit with the rotor
 * unloaded is planned, not failed; a state with no safe landing is answered fast; and a dive
 * into the ground (tests/scenarios/dive-400ft.json, the keyboard dive of tests/fly as a
 * schedule) gets no failed plan and its loss found before the impact; a pilot's delay that
 * ends on the ground is the landing itself. */
#include "testkit.h"

#include "optimal/optimal_testkit.h"

#include <stdlib.h>

#include "input/pilots.h"
#include "sim/model/units.h"
#include "sim/optimal/planner.h"
#include "sim/optimal/replan.h"
#include "sim/world/session.h"

/* The gauge's problem for sc, as the live ghost makes it (app/view/live_ghost.c: 60 intervals,
 * replan_def_gauge); strict: the same without the elastic form. */
static void gauge_def(const scenario *sc, bool strict, replan_def *d)
{
    planner_def pd;
    planner_def_from_scenario(&pd, sc);
    *d = pd.replan;
    d->ocp.intervals = 60;
    replan_def_gauge(d);
    if (strict) { /* the gauge's problem as it was before the elastic form */
        d->ocp.elastic = false;
        d->certify_lost = false;
        d->retry_held = false;
    }
}

static replan *make(const replan_def *d)
{
    char err[256];
    replan *r = replan_create(d, err, sizeof err);
    CHECK_MSG(r != NULL, "%s", err);
    return r;
}

/* One cold plan of st. */
static replan_status plan_once(const replan_def *d, const replan_state *st, replan_result *res)
{
    replan *r = make(d);
    memset(res, 0, sizeof *res);
    if (!r) return REPLAN_FAILED;
    const replan_status s = replan_solve(r, st, res);
    replan_destroy(r);
    return s;
}

/* Two chains of plans, each of s0 (cold) then s1 (re-planned from it), one under da and one
 * under db: a[0], a[1] and b[0], b[1] (freed by the caller: results_free). False, after a
 * failed check, when a replan cannot be made. */
static bool two_chains(const replan_def *da, const replan_def *db, const replan_state *s0,
                       const replan_state *s1, replan_result a[2], replan_result b[2])
{
    replan *ra = make(da), *rb = make(db);
    const bool ok = ra && rb;
    CHECK(ok);
    if (ok) {
        replan_solve(ra, s0, &a[0]);
        replan_solve(rb, s0, &b[0]);
        replan_solve(ra, s1, &a[1]);
        replan_solve(rb, s1, &b[1]);
    }
    replan_destroy(ra);
    replan_destroy(rb);
    return ok;
}

static void results_free(replan_result a[2], replan_result b[2])
{
    for (int i = 0; i < 2; i++) {
        replan_result_free(&a[i]);
        replan_result_free(&b[i]);
    }
}

typedef struct fixture {
    scenario *def, *dive, *hover30, *r22;
} fixture;

static fixture fx;

TEST(a_long_warm_re_plan_stops_at_a_safe_landing)
{
    /* The dive of tests/scenarios/dive-400ft.json: the plan of its state 2.4 s after the
     * failure shifted to the state 0.6 s on (a late plan, as the window's solver gives when it
     * is behind), re-planned warm. With certify_safe_iterations the re-plan stops at the first
     * point past them that is feasible within the gauge's 1e-3 and reaches E at most 1: a safe
     * landing that exists (bounded), its E an upper bound on E*, within 2 % of the converged
     * re-plan's (a point of the same problem, close to the optimum from the shifted plan), in
     * fewer iterations (measured: 14 against 22, E* 0.2921 against 0.2909). A cold solve is
     * never stopped so (its first such point is far from the optimum). */
    replan_state s0, s1;
    if (!tk_state_at(fx.dive, false, 2.4, &s0) || !tk_state_at(fx.dive, false, 3.0, &s1)) return;
    replan_def dw, df;
    gauge_def(fx.dive, false, &dw);
    df = dw;
    df.certify_safe_iterations = 0;
    dw.certify_safe_iterations = 5;
    replan_result w[2], f[2];
    if (!two_chains(&dw, &df, &s0, &s1, w, f)) return;
    CHECK(w[0].status == REPLAN_OK && !w[0].bounded); /* cold: the optimum */
    CHECK(f[0].status == REPLAN_OK && !f[0].bounded);
    CHECK_NEAR(w[0].e_star, f[0].e_star, 1e-9);
    CHECK_MSG(w[1].status == REPLAN_OK, "%s", w[1].message);
    CHECK_MSG(f[1].status == REPLAN_OK, "%s", f[1].message);
    printf("the dive 3.0 s from the plan of 2.4 s: %s E* %.5f in %d iterations (violation "
           "%.1e), converged %.5f in %d\n",
           w[1].bounded ? "stopped at a safe landing" : "at the optimum", w[1].e_star,
           w[1].iterations, w[1].ocp.max_constraint_violation, f[1].e_star, f[1].iterations);
    CHECK(w[1].bounded && !f[1].bounded && w[1].warm && f[1].warm);
    CHECK(w[1].e_star <= 1.0 && fabs(w[1].e_star - f[1].e_star) <= 0.02 * f[1].e_star);
    CHECK(w[1].ocp.max_constraint_violation <= dw.acceptable_constr_viol_tol_warm);
    CHECK(w[1].iterations >= 5 && w[1].iterations < f[1].iterations);
    CHECK(strstr(w[1].message, "at most") != NULL);
    results_free(w, f);
}

TEST(a_clear_loss_stops_at_the_barrier)
{
    /* The dive 3.5 s after the failure, cold (the state of a_dive_past_its_limits_is_planned,
     * no safe landing): with certify_lost_above the solve stops where IPOPT lowers a barrier
     * whose gap (barrier sides x the barrier) leaves E above 2, so the verdict "no safe
     * landing" comes sooner, and its E* is an estimate from above: the optimum, solved on, is
     * at most the point's E and at least E less the gap (on the central path of a convex
     * problem exactly so; here measured). */
    replan_state st;
    if (!tk_state_at(fx.dive, false, 3.5, &st)) return;
    replan_def ds, df;
    gauge_def(fx.dive, false, &ds);
    df = ds;
    df.certify_lost_above = 0.0;
    CHECK(ds.certify_lost_above >= 2.0);
    replan_result s, f;
    CHECK_MSG(plan_once(&ds, &st, &s) == REPLAN_OK, "%s", s.message);
    CHECK_MSG(plan_once(&df, &st, &f) == REPLAN_OK, "%s", f.message);
    printf("the dive at %.2f s, cold: stopped at E %.3f (gap %.3f) in %d iterations, the optimum "
           "%.3f in %d\n  %s\n",
           st.time_since_failure_s, s.e_star, s.ocp.gap, s.iterations, f.e_star, f.iterations,
           s.message);
    CHECK(s.above && s.bounded && !f.above && !f.bounded);
    CHECK(s.e_star - s.ocp.gap > ds.certify_lost_above);
    CHECK(s.ocp.max_constraint_violation <= ds.acceptable_constr_viol_tol_warm);
    CHECK(f.e_star <= s.e_star + 1e-6 && f.e_star >= s.e_star - s.ocp.gap);
    CHECK(s.iterations < f.iterations);
    CHECK(strstr(s.message, "no safe landing") != NULL);
    replan_result_free(&s);
    replan_result_free(&f);
}

TEST(a_warm_re_plan_closing_in_goes_on)
{
    /* The R22's default failure with the lever held, 9.887 s after the failure (E* 0.32, the
     * landing about to be lost) and 0.2 s later (E* about 1.6-1.8, no safe landing): the warm
     * re-plan from the first to the second reaches its 60-iteration limit closing in on an
     * optimum. Without max_iterations_warm_closing it gives way to the cold solve (measured:
     * 172 iterations in all); with it, it goes on and converges warm a few iterations later
     * (62), to a landing as far beyond the limits (E* > 1 both: no safe landing; a local
     * optimum 14 % below the cold one's). */
    replan_state s0, s1;
    if (!tk_state_at(fx.r22, true, 9.887, &s0) || !tk_state_at(fx.r22, true, 10.087, &s1)) return;
    replan_def dc, dn;
    gauge_def(fx.r22, false, &dc);
    dn = dc;
    dn.max_iterations_warm_closing = 0;
    CHECK(dc.max_iterations_warm_closing > dc.max_iterations_warm);
    replan_result c[2], n[2];
    if (!two_chains(&dc, &dn, &s0, &s1, c, n)) return;
    CHECK(c[0].status == REPLAN_OK);
    CHECK(n[0].status == REPLAN_OK);
    CHECK_MSG(c[1].status == REPLAN_OK, "%s", c[1].message);
    CHECK_MSG(n[1].status == REPLAN_OK, "%s", n[1].message);
    printf("the R22 held, 10.087 s from the plan of 9.887 s (E* %.3f): closing %s E* %.3f in %d "
           "iterations; without %s E* %.3f in %d\n  %s\n  %s\n",
           c[0].e_star, c[1].warm ? "warm" : "cold", c[1].e_star, c[1].iterations,
           n[1].warm ? "warm" : "cold", n[1].e_star, n[1].iterations, c[1].message, n[1].message);
    CHECK(c[1].warm && !n[1].warm);
    CHECK(c[1].iterations > dc.max_iterations_warm &&
          c[1].iterations <= dc.max_iterations_warm_closing);
    CHECK(c[1].iterations < n[1].iterations);
    CHECK(c[1].e_star > 1.0 && n[1].e_star > 1.0);
    results_free(c, n);
}

TEST(within_the_limits_it_is_the_strict_problem)
{
    /* From states the strict problem solves (the default failure, the lever held for the
     * delay, and 8 s on down the held-lever glide), the elastic form finds the same landing:
     * every excess at the barrier's floor (under a thousandth of its tolerance) and E* within
     * 0.5 % (the re-plan's tolerance leaves E* 0.1-0.5 % above its converged value either way,
     * docs/model-notes.md; the eight excesses add about 1e-4). */
    const double ts[] = {0.001, 8.0};
    for (int i = 0; i < 2; i++) {
        replan_state st;
        if (!tk_state_at(fx.def, true, ts[i], &st)) return;
        replan_def de, ds;
        gauge_def(fx.def, false, &de);
        gauge_def(fx.def, true, &ds);
        de.certify_safe_iterations = ds.certify_safe_iterations = 0; /* the optima */
        replan_result e, s;
        CHECK_MSG(plan_once(&de, &st, &e) == REPLAN_OK, "%s", e.message);
        CHECK_MSG(plan_once(&ds, &st, &s) == REPLAN_OK, "%s", s.message);
        printf("%.1f s after the failure: elastic E* %.5f (%d iterations), strict %.5f (%d)\n",
               ts[i], e.e_star, e.iterations, s.e_star, s.iterations);
        CHECK(fabs(e.e_star - s.e_star) <= 0.005 * s.e_star);
        for (int k = 0; k < OCP_LIMITS; k++)
            CHECK_MSG(e.ocp.excess[k] < 1e-3 * ocp_limit_tolerance(&fx.def->heli, k),
                      "%s exceeded by %g", ocp_limit_name(k), e.ocp.excess[k]);
        CHECK(e.reload_s == 0.0);
        replan_result_free(&e);
        replan_result_free(&s);
    }
}

TEST(a_dive_past_its_limits_is_planned)
{
    /* The dive 3.2 s after the failure: the nose 24 deg down (the optimizer's limit is 15) and
     * falling at 18 deg/s, 20 m/s of sink, the rotor unloaded (thrust below zero, which the
     * problem's inflow does not take). The start is given its excess (ocp_set_recovery) and the
     * rotor is reloaded first (under 0.1 s of collective at its rate limit): the elastic form
     * plans it at the strict problem's E* (0.5 %, as above), nothing exceeded beyond what the
     * start was given. 0.3 s later the dive has gone on: the strict problem fails to converge
     * from the glide guess (the gauge's re-plan before the elastic form), and the elastic form
     * says there is no safe landing with E* > 1, the excesses it needs (the load factor past
     * 1.5 g to stop the sink, the rotor below its floor) priced in. */
    replan_def de, ds;
    gauge_def(fx.dive, false, &de);
    gauge_def(fx.dive, true, &ds);
    const double ts[] = {3.2, 3.5};
    for (int i = 0; i < 2; i++) {
        replan_state st;
        if (!tk_state_at(fx.dive, false, ts[i], &st)) return;
        replan_result e, s;
        const replan_status se = plan_once(&de, &st, &e), ss = plan_once(&ds, &st, &s);
        printf("the dive at %.2f s (pitch %.1f deg, q %.1f deg/s, sink %.1f m/s): elastic %s E* "
               "%.3f (E %.3f; %d iterations, reloaded %.3f s), strict %s E* %.3f (%d)\n",
               st.time_since_failure_s, units_deg(st.pitch_rad), units_deg(st.q_rad_s), st.w_mps,
               replan_status_name(se), e.e_star, e.ocp.ellipse, e.iterations, e.reload_s,
               replan_status_name(ss), s.e_star, s.iterations);
        CHECK(st.pitch_rad < fx.dive->heli.pitch_min_rad - units_rad(8.0));
        CHECK_MSG(se == REPLAN_OK, "%s", e.message);
        CHECK(e.reload_s > 0.0 && e.reload_s < 0.15);
        if (i == 0) {
            CHECK(ss == REPLAN_OK && fabs(e.e_star - s.e_star) <= 0.005 * s.e_star);
            CHECK(e.ocp.excess[OCP_LIMIT_PITCH_DOWN] <
                  1e-3 * ocp_limit_tolerance(&fx.dive->heli, OCP_LIMIT_PITCH_DOWN));
        } else {
            CHECK(ss == REPLAN_FAILED);
            CHECK(e.e_star > 1.0 && e.e_star - e.ocp.ellipse > 0.1);
        }
        replan_result_free(&e);
        replan_result_free(&s);
    }
}

TEST(no_safe_landing_is_answered_fast)
{
    /* The dive 4.5 s after the failure, 60 m up and sinking at 36 m/s: to stop that sink in the
     * height left takes a load factor 0.57 g past its limit, which the height-rate bound
     * (replan_lost_bound) prices at more than 1, so the gauge answers "no safe landing" with
     * no solve. The bound is a lower bound: solved anyway, the landing problem's E* is above
     * it (the optimum lands at 30 m/s and more). */
    replan_state st;
    if (!tk_state_at(fx.dive, false, 4.5, &st)) return;
    replan_def d;
    gauge_def(fx.dive, false, &d);
    replan_result lost;
    CHECK(plan_once(&d, &st, &lost) == REPLAN_LOST);
    printf("the dive at %.2f s: %s\n", st.time_since_failure_s, lost.message);
    CHECK(lost.iterations == 0 && lost.e_star > 1.0 && lost.traj.n > 2);
    d.certify_lost = false;
    replan_result solved;
    CHECK_MSG(plan_once(&d, &st, &solved) == REPLAN_OK, "%s", solved.message);
    printf("  solved: E* %.1f in %d iterations\n", solved.e_star, solved.iterations);
    CHECK(solved.e_star >= lost.e_star);
    replan_result_free(&lost);
    replan_result_free(&solved);
    /* A hover at 30 ft with the lever held: no safe landing from the failure on (the strict
     * problem fails after 238 iterations: the rotor decays below its floor in any landing).
     * The elastic form answers with E* far above 1 in a cold solve no dearer than twice a
     * normal state's (the default failure's cold solve takes 45-55), where the strict one took
     * 300 iterations to fail. */
    if (!tk_state_at(fx.hover30, true, 0.001, &st)) return;
    gauge_def(fx.hover30, false, &d);
    replan_result h;
    CHECK_MSG(plan_once(&d, &st, &h) == REPLAN_OK, "%s", h.message);
    printf("the 30 ft hover, the lever held, from the failure: E* %.2f in %d iterations (%s %.3f, "
           "%s %.3f rad/s)\n",
           h.e_star, h.iterations, ocp_limit_name(OCP_LIMIT_ROTOR),
           h.ocp.excess[OCP_LIMIT_ROTOR] / ocp_limit_tolerance(&fx.hover30->heli, OCP_LIMIT_ROTOR),
           "excess", h.ocp.excess[OCP_LIMIT_ROTOR]);
    CHECK(h.e_star > 2.0 && h.iterations <= 110);
    replan_result_free(&h);
}

TEST(the_dives_gauge_keeps_up)
{
    /* The dive flown through the window's deterministic planner, posted every step as the
     * live ghost does: every re-plan answers (no failed or bad state), no plan runs to the
     * cold limit (300 iterations, where 27 of 59 plans of this flight used to fail), and the
     * safe landing is found lost more than 2 s before the nose hits the ground (measured
     * 3.4 s after the failure, the impact at 5.95 s). */
    planner_def pd;
    planner_def_from_scenario(&pd, fx.dive);
    pd.replan.ocp.intervals = 60;
    replan_def_gauge(&pd.replan);
    pd.mode = PLANNER_DETERMINISTIC;
    char msg[256];
    planner *p = planner_create(&pd, msg, sizeof msg);
    CHECK_MSG(p != NULL, "%s", msg);
    pilot pl;
    const int rc = pilot_schedule_create(&pl, &fx.dive->schedule, msg, sizeof msg);
    CHECK_MSG(rc == 0, "%s", msg);
    session_def sd;
    session_def_default(&sd);
    sd.sc = fx.dive;
    sd.pilot = &pl;
    session *s = rc == 0 ? session_create(&sd, msg, sizeof msg) : NULL;
    CHECK_MSG(s != NULL, "%s", msg);
    if (!p || !s) {
        if (s) session_destroy(s);
        if (rc == 0) pilot_destroy(&pl);
        planner_destroy(p);
        return;
    }
    int counts[REPLAN_LOST + 1] = {0}, it_max = 0;
    uint64_t seen = 0;
    double lost_t = NAN, end_t = NAN;
    while (session_step(s) == SESSION_RUNNING) {
        const world_snapshot *sn = session_snapshot(s);
        replan_state st;
        if (session_get_summary(s)->touchdown.verdict != TOUCHDOWN_NONE ||
            replan_state_from_snapshot(sn, fx.dive->pilot_delay_s, &st))
            continue;
        end_t = st.time_since_failure_s;
        planner_post(p, &st);
        const planner_plan *pp = planner_latest(p, st.time_since_failure_s);
        if (pp->seq == seen) continue;
        seen = pp->seq;
        counts[pp->status]++;
        if (pp->iterations > it_max) it_max = pp->iterations;
        const bool solved = pp->status == REPLAN_OK || pp->status == REPLAN_LOST;
        if (solved && pp->e_star > 1.0 && isnan(lost_t)) lost_t = pp->state_time_s;
    }
    printf("the dive: %d plans ok, %d lost (the bound), %d too short, %d failed, %d bad; the "
           "most iterations %d; lost %.1f s after the failure, the impact at %.2f s\n",
           counts[REPLAN_OK], counts[REPLAN_LOST], counts[REPLAN_TOO_SHORT], counts[REPLAN_FAILED],
           counts[REPLAN_BAD_STATE], it_max, lost_t, end_t);
    CHECK(counts[REPLAN_FAILED] == 0 && counts[REPLAN_BAD_STATE] == 0);
    CHECK(counts[REPLAN_OK] > 30);
    CHECK(it_max < 300);
    CHECK(lost_t < end_t - 2.0);
    session_destroy(s);
    pilot_destroy(&pl);
    planner_destroy(p);
}

TEST(the_r22s_held_flight_is_never_unknown_emulated)
{
    /* The R22's default failure with the lever held, through the window's chain of re-plans
     * with the solver's time emulated at the quiet development machine's 8.5 ms an iteration
     * (PLANNER_EMULATED, the live ghost's 60 intervals, states offered every step). At the
     * loss (about 10 s after the failure) the cold solve takes some 230 iterations, 2 s, and
     * the helicopter hits the ground 1.7 s later: before the planner gave a solve up for a
     * newer state the height-rate bound found lost, the gauge was unknown 1.3 s before the
     * impact. Now the solve in hand gives way (at least one given up), the loss is shown from a
     * state within 0.1 s of the first the bound certifies (measured 10.18 s), and from the
     * first plan to the touchdown the gauge is never unknown. */
    planner_def pd;
    planner_def_from_scenario(&pd, fx.r22);
    pd.replan.ocp.intervals = 60;
    replan_def_gauge(&pd.replan);
    pd.mode = PLANNER_EMULATED;
    char msg[256];
    planner *p = planner_create(&pd, msg, sizeof msg);
    CHECK_MSG(p != NULL, "%s", msg);
    pilot pl;
    const int rc = pilot_hold_create(&pl, msg, sizeof msg);
    CHECK_MSG(rc == 0, "%s", msg);
    session_def sd;
    session_def_default(&sd);
    sd.sc = fx.r22;
    sd.pilot = &pl;
    session *s = rc == 0 ? session_create(&sd, msg, sizeof msg) : NULL;
    CHECK_MSG(s != NULL, "%s", msg);
    if (!p || !s) {
        if (s) session_destroy(s);
        if (rc == 0) pilot_destroy(&pl);
        planner_destroy(p);
        return;
    }
    int unknown_steps = 0, given_up = 0, failed = 0;
    uint64_t seen = 0;
    double lost_t = NAN, end_t = NAN;
    while (session_step(s) == SESSION_RUNNING) {
        replan_state st;
        if (session_get_summary(s)->touchdown.verdict != TOUCHDOWN_NONE ||
            replan_state_from_snapshot(session_snapshot(s), fx.r22->pilot_delay_s, &st))
            continue;
        end_t = st.time_since_failure_s;
        planner_offer(p, &st);
        const planner_plan *pp = planner_latest(p, st.time_since_failure_s);
        if (pp->seq != seen) {
            seen = pp->seq;
            given_up += pp->given_up;
            failed += pp->status == REPLAN_FAILED || pp->status == REPLAN_BAD_STATE;
            if (pp->status == REPLAN_LOST && isnan(lost_t)) lost_t = pp->solved_time_s;
        }
        unknown_steps += pp->seq && pp->status != REPLAN_TOO_SHORT && pp->stale;
    }
    const double unknown_s = unknown_steps * fx.r22->physics_step_s;
    printf("the R22 held, emulated: the bound's loss from the state of %.3f s, %d solve(s) given "
           "up, unknown %.3f s, the impact at %.2f s\n",
           lost_t, given_up, unknown_s, end_t);
    CHECK(failed == 0 && given_up >= 1);
    CHECK(lost_t >= 10.1 && lost_t <= 10.28);
    CHECK(unknown_steps == 0);
    session_destroy(s);
    pilot_destroy(&pl);
    planner_destroy(p);
}

TEST(a_hopeless_re_plan_keeps_its_verdict_within_its_budget)
{
    /* The 30 ft hover with the lever held: no safe landing from the failure on (E* above 2, the
     * lost regime). A re-plan 1.2 s on (the lever still held where the plan lowered it) shares
     * max_iterations_lost_total among its attempts (here made 3, too few to converge: the
     * gauge's is 145, 1.2 s at 8.5 ms an iteration) and, past it, answers REPLAN_KEPT: the
     * last verdict stands, with no trajectory of its own and no more iterations than the
     * budget. */
    replan_state s0, s1;
    if (!tk_state_at(fx.hover30, true, 0.001, &s0) || !tk_state_at(fx.hover30, true, 1.2, &s1))
        return;
    replan_def d;
    gauge_def(fx.hover30, false, &d);
    replan *r = make(&d);
    if (!r) return;
    replan_result res;
    CHECK(replan_solve(r, &s0, &res) == REPLAN_OK && res.e_star > 2.0);
    const double e0 = res.e_star;
    replan_result_free(&res);
    replan_destroy(r);
    /* The same chain with a budget of 3. */
    d.max_iterations_lost_total = 3;
    r = make(&d);
    if (!r) return;
    CHECK(replan_solve(r, &s0, &res) == REPLAN_OK && fabs(res.e_star - e0) < 1e-12);
    replan_result_free(&res);
    const replan_status k = replan_solve(r, &s1, &res);
    printf("1.2 s later, 3 iterations: %s: %s\n", replan_status_name(k), res.message);
    CHECK(k == REPLAN_KEPT && res.iterations <= 3 && res.traj.n == 0);
    replan_result_free(&res);
    replan_destroy(r);
}

TEST(a_delay_that_ends_on_the_ground_is_the_landing)
{
    /* The 30 ft hover with the pilot 3 s late (the flight-test pilot's delay made 3 s), the
     * lever held: the helicopter is on the ground 2.9 s after the failure, before the pilot can
     * act, so every re-plan of the delay is the held flight itself, answered without a solve
     * (REPLAN_LOST, where it used to be "too low to plan" with no plan ever shown): its E* the
     * held touchdown's E, which the world's own touchdown matches within 5 % (the planner flies
     * the smoothed rotor model with RK4 to the gear's ground level at zero pitch, the world
     * the unsmoothed one in ODE to the first wheel's contact, 0.9 deg nose up). */
    scenario *sc = tk_scenario("scenarios/hover-30ft.json");
    if (!sc) return;
    sc->pilot_delay_s = 3.0;
    replan_state st;
    replan_def d;
    gauge_def(sc, false, &d);
    replan_result res;
    if (tk_state_at(sc, true, 0.001, &st)) {
        CHECK(plan_once(&d, &st, &res) == REPLAN_LOST);
        printf("the 30 ft hover 3 s late: %s\n", res.message);
        CHECK(res.iterations == 0 && res.traj.n > 2);
        /* The world's touchdown, the lever held. */
        pilot pl;
        char msg[256];
        CHECK(pilot_hold_create(&pl, msg, sizeof msg) == 0);
        session_def sd;
        session_def_default(&sd);
        sd.sc = sc;
        sd.pilot = &pl;
        session *s = session_create(&sd, msg, sizeof msg);
        CHECK_MSG(s != NULL, "%s", msg);
        while (s && session_step(s) == SESSION_RUNNING) {
        }
        const touchdown_result *td = s ? &session_get_summary(s)->touchdown : NULL;
        if (td) {
            printf("  the world's touchdown: E %.2f (%.1f m/s of sink), %s\n", td->ellipse,
                   td->w_mps, touchdown_verdict_name(td->verdict));
            CHECK(td->verdict == TOUCHDOWN_CRASH);
            CHECK(fabs(res.e_star - td->ellipse) <= 0.05 * td->ellipse);
        }
        session_destroy(s);
        pilot_destroy(&pl);
        replan_result_free(&res);
    }
    free(sc);
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    CHECK(world_system_init() == 0);
    fx.def = tk_scenario("scenarios/default.json");
    fx.dive = tk_scenario("tests/scenarios/dive-400ft.json");
    fx.hover30 = tk_scenario("scenarios/hover-30ft.json");
    fx.r22 = tk_scenario("scenarios/r22/default.json");
    if (!fx.def || !fx.dive || !fx.hover30 || !fx.r22) return 1;
    RUN(a_long_warm_re_plan_stops_at_a_safe_landing);
    RUN(a_clear_loss_stops_at_the_barrier);
    RUN(a_warm_re_plan_closing_in_goes_on);
    RUN(within_the_limits_it_is_the_strict_problem);
    RUN(a_dive_past_its_limits_is_planned);
    RUN(no_safe_landing_is_answered_fast);
    RUN(the_dives_gauge_keeps_up);
    RUN(the_r22s_held_flight_is_never_unknown_emulated);
    RUN(a_hopeless_re_plan_keeps_its_verdict_within_its_budget);
    RUN(a_delay_that_ends_on_the_ground_is_the_landing);
    free(fx.def);
    free(fx.dive);
    free(fx.hover30);
    free(fx.r22);
    world_system_close();
    return TESTKIT_DONE();
}
