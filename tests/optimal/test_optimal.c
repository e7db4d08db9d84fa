/* test_optimal.c: the optimal landing and the H-V diagram: derivatives through IPOPT's own
 * checker, a landing inside the limits that flies again open loop to the same touchdown,
 * the smoothing's effect on the model, solver failures as statuses, warm starts, the same
 * bits on one thread or two, the key points in order, and the paper's two findings (its
 * conclusions 2 and 3). */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include "testkit.h"

#include "optimal/optimal_testkit.h"

#include <stdlib.h>
#include <unistd.h>

#include "input/pilots.h"
#include "sim/files/scenario.h"
#include "sim/model/units.h"
#include "sim/optimal/hv.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/optimal/verify.h"
#include "sim/world/session.h"

/* The S-58 at sea level with the given model options (NULL: the defaults) and its touchdown
 * limits into o, the rest of o as it is. */
static void s58_model(ocp_def *o, const model_opts *mo)
{
    heli_params p;
    heli_params_s58(&p);
    model_init(&o->model, &p, 1.225, mo);
    o->u_limit_mps = p.touchdown_u_max_mps;
    o->w_limit_mps = p.touchdown_w_max_mps;
}

static void s58_landing(landing_def *d, int intervals)
{
    landing_def_default(d);
    s58_model(&d->ocp, NULL);
    d->ocp.intervals = intervals;
}

/* Runs IPOPT's first- and second-order checker on d at its start; returns whether it found no
 * errors (exactly one "No errors" line and no "detected" line). */
static bool derivatives_check(landing_def *d)
{
    char dir[] = "/tmp/autorot-deriv-XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    d->ocp.derivative_test = true;
    d->ocp.max_iterations = 0;
    d->ocp.convexify_mu = 0.0; /* the exact Hessian; the convexified one departs from it on
                                  purpose (psd.h) */
    snprintf(d->ocp.output_file, sizeof d->ocp.output_file, "%s/ipopt.txt", dir);
    char err[256];
    landing *l = landing_create(d, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (!l) return false;
    landing_result r;
    landing_solve(l, 400 * UNITS_M_PER_FT, 70 * UNITS_MPS_PER_KT, OCP_COLD, &r);
    landing_result_free(&r);
    landing_destroy(l);
    FILE *f = fopen(d->ocp.output_file, "r");
    CHECK(f != NULL);
    char line[512];
    int no_errors = 0, errors = 0;
    while (f && fgets(line, sizeof line, f)) {
        if (strstr(line, "No errors detected by derivative checker")) no_errors++;
        if (strstr(line, "Derivative checker detected")) errors++;
    }
    if (f) fclose(f);
    unlink(d->ocp.output_file);
    rmdir(dir);
    return no_errors == 1 && errors == 0;
}

TEST(ipopt_derivative_checker)
{
    /* Every Jacobian and Hessian entry of the landing NLP (6 intervals) against its finite
     * differences: the optimal landing, then the non-optimal one (Fig. 11) with a prescribed
     * collective that bends everywhere (sampled every 0.5 s), so that the prescribed rows'
     * curvature in the free duration is checked too, with a cyclic rate limit. */
    landing_def d;
    s58_landing(&d, 6);
    CHECK(derivatives_check(&d));
    s58_landing(&d, 6);
    d.ocp.n_prescribed = 80;
    for (int i = 0; i < d.ocp.n_prescribed; i++) {
        d.ocp.prescribed_t_s[i] = 0.5 * i;
        d.ocp.prescribed_collective_rad[i] = units_rad(6.0 + 3.0 * sin(0.3 * 0.5 * i));
    }
    d.ocp.control_rate_max_rad_s[MODEL_CYCLIC] = units_rad(20.0); /* and the rate rows */
    CHECK(derivatives_check(&d));
}

/* Total variation of control k over the collocated part, and its largest rate as the simulator
 * flies it: trapezoidal, each interval's straight segment; Hermite-Simpson, the slopes of the
 * quadratic through each triple at the interval's ends (the largest inside it, since the slope
 * is linear in time). */
static double control_variation(const trajectory *tr, int k, double *rate_max)
{
    double tv = 0.0;
    *rate_max = 0.0;
    for (int i = tr->quad_start; i + 1 < tr->n; i++) {
        const double du = fabs(tr->u[2 * (i + 1) + k] - tr->u[2 * i + k]);
        const double h = tr->t_s[i + 1] - tr->t_s[i];
        tv += du;
        if (!tr->quadratic_controls && h > 0.0) *rate_max = fmax(*rate_max, du / h);
    }
    for (int i = tr->quad_start; tr->quadratic_controls && i + 2 < tr->n; i += 2) {
        const double a = tr->u[2 * i + k], m = tr->u[2 * (i + 1) + k], b = tr->u[2 * (i + 2) + k];
        const double h = tr->t_s[i + 2] - tr->t_s[i];
        if (h > 0.0)
            *rate_max = fmax(*rate_max,
                             fmax(fabs(-3.0 * a + 4.0 * m - b), fabs(a - 4.0 * m + 3.0 * b)) / h);
    }
    return tv;
}

/* How a pilot would have to move control k of tr between t0 and t1 (times since the failure):
 * the number of times it turns back by more than delta from its last extreme (a reversal a
 * pilot feels, not the solver's rounding), its travel (total variation) and, in *net, its
 * change from t0 to t1. Samples as the simulator flies them (trapezoidal: straight segments). */
static int control_reversals(const trajectory *tr, int k, double t0, double t1, double delta,
                             double *travel, double *net)
{
    int rev = 0, dir = 0, first = -1, last = -1;
    double ext = 0.0;
    *travel = 0.0;
    for (int i = tr->quad_start; i < tr->n; i++) {
        if (tr->t_s[i] < t0 || tr->t_s[i] > t1) continue;
        const double v = tr->u[2 * i + k];
        if (first < 0) {
            first = last = i;
            ext = v;
            continue;
        }
        *travel += fabs(v - tr->u[2 * last + k]);
        last = i;
        if (dir == 0) {
            if (fabs(v - ext) > delta) dir = v > ext ? 1 : -1, ext = v;
        } else if (dir * (v - ext) > 0.0) {
            ext = v; /* further the same way */
        } else if (fabs(v - ext) > delta) {
            rev++;
            dir = -dir;
            ext = v;
        }
    }
    *net = first < 0 ? 0.0 : tr->u[2 * last + k] - tr->u[2 * first + k];
    return rev;
}

/* The span of the collocated part where the pitch is within tol of its upper limit (the
 * flare's pitch-limited arc), from its first such sample to its last; false if none. */
static bool pitch_limited_arc(const trajectory *tr, double pitch_max, double tol, double *t0,
                              double *t1)
{
    bool any = false;
    for (int i = tr->quad_start; i < tr->n; i++)
        if (tr->x[i * TRAJ_NX + TRAJ_PITCH] >= pitch_max - tol) {
            if (!any) *t0 = tr->t_s[i];
            *t1 = tr->t_s[i];
            any = true;
        }
    return any;
}

/* The ghost's optimum lim (sc's, with the default definition) respects the helicopter's control
 * rates, starts from the trim controls at the end of the pilot delay, and pays for it in E; the
 * paper's unlimited form instead flicks the cyclic between its stops where the pitch rides its
 * limit. sc's rates are changed for the last check. */
static void rate_limited_ghost(scenario *sc, const scenario_optimal *lim)
{
    scenario_optimal_def d;
    scenario_optimal_def_default(&d);
    scenario_optimal free_, slow;
    char msg[256];
    d.rate_limits = false;
    CHECK_MSG(scenario_optimal_solve(sc, &d, &free_, msg, sizeof msg) == OCP_SUCCESS, "%s", msg);
    const trajectory *a = &lim->landing.traj, *b = &free_.landing.traj;
    double ra[2], rb[2];
    const double tva = control_variation(a, MODEL_CYCLIC, &ra[1]);
    const double tvb = control_variation(b, MODEL_CYCLIC, &rb[1]);
    control_variation(a, MODEL_COLLECTIVE, &ra[0]);
    control_variation(b, MODEL_COLLECTIVE, &rb[0]);
    printf("rate-limited: E %.3f, cyclic travel %.0f deg, fastest %.1f deg/s (collective %.1f); "
           "unlimited: E %.3f, cyclic travel %.0f deg, fastest %.0f deg/s (collective %.0f)\n",
           lim->landing.ocp.objective, units_deg(tva), units_deg(ra[1]), units_deg(ra[0]),
           free_.landing.ocp.objective, units_deg(tvb), units_deg(rb[1]), units_deg(rb[0]));
    /* The rows bound the scaled controls to IPOPT's tolerance (1e-8 of 0.2 rad): a relative
     * 1e-4 leaves room for the sampled times' rounding only. */
    CHECK(ra[0] <= sc->heli.collective_rate_max_rad_s * (1.0 + 1e-4));
    CHECK(ra[1] <= sc->heli.cyclic_rate_max_rad_s * (1.0 + 1e-4));
    /* No weaving on the flare's pitch-limited arc (the cyclic is singular there, and without
     * the pilot's effort of ocp_def_flyable it wove +-4 deg between its rate limits: 31 deg of
     * travel beyond its net change over 18.2-21.0 s). Its net change is the start of the
     * final pitch-down; what it travels beyond that is weaving: 8 deg measured, 12 allowed
     * (a slow +-1.5 deg swell, which a pilot follows; 31 fails). */
    double a0 = 0.0, a1 = 0.0;
    CHECK(pitch_limited_arc(a, sc->heli.pitch_max_rad, units_rad(0.5), &a0, &a1));
    double arc_travel, arc_net;
    control_reversals(a, MODEL_CYCLIC, a0, a1, units_rad(0.5), &arc_travel, &arc_net);
    printf("flare's pitch-limited arc %.2f-%.2f s: cyclic travel %.1f deg, net %+.1f deg\n", a0, a1,
           units_deg(arc_travel), units_deg(arc_net));
    CHECK(arc_travel - fabs(arc_net) < units_rad(12.0));
    /* Continuous with the delay: the first collocated controls are the trim's. */
    for (int k = 0; k < 2; k++)
        CHECK_NEAR(a->u[2 * a->quad_start + k], lim->landing.trim.c[k], 1e-6);
    /* A constrained optimum cannot beat the free one, beyond the spread of local optima that
     * cold solves show (about 0.005 in E). */
    CHECK(lim->landing.ocp.objective >= free_.landing.ocp.objective - 0.01);
    CHECK(lim->landing.ocp.objective < 1.0);
    /* The unlimited cyclic jumps stop to stop within a sample somewhere; the limited one
     * travels less than half as far. */
    CHECK(rb[1] > 4.0 * sc->heli.cyclic_rate_max_rad_s);
    CHECK(tva < 0.5 * tvb);
    CHECK(lim->rate_limited && !lim->fallback[0] && !free_.rate_limited);
    scenario_optimal_free(&free_);
    /* Controls that barely move (0.01 deg/s) leave no rate-limited landing: the ghost falls
     * back to the unlimited problem and says so. */
    sc->heli.collective_rate_max_rad_s = sc->heli.cyclic_rate_max_rad_s = units_rad(0.01);
    d.rate_limits = true;
    d.intervals = 30;
    const ocp_status st = scenario_optimal_solve(sc, &d, &slow, msg, sizeof msg);
    printf("0.01 deg/s controls: %s, %s\n", ocp_status_name(st), slow.fallback);
    CHECK_MSG(st == OCP_SUCCESS, "%s", msg);
    CHECK(!slow.rate_limited && strstr(slow.fallback, "without them") != NULL);
    scenario_optimal_free(&slow);
}

TEST(default_landing_inside_limits_and_reflown)
{
    scenario *sc = tk_scenario("scenarios/default.json");
    if (!sc) return;
    scenario_optimal_def d;
    scenario_optimal_def_default(&d);
    scenario_optimal so;
    char msg[256];
    const ocp_status st = scenario_optimal_solve(sc, &d, &so, msg, sizeof msg);
    CHECK_MSG(st == OCP_SUCCESS, "%s", msg);
    const ocp_result *o = &so.landing.ocp;
    /* Inside the limits: E <= 1, and well inside from 400 ft at 70 kt. */
    CHECK(o->objective < 0.5);
    CHECK(o->touchdown_u_mps < sc->heli.touchdown_u_max_mps);
    CHECK(o->touchdown_w_mps < sc->heli.touchdown_w_max_mps);
    CHECK(o->max_constraint_violation < 1e-6);
    /* Flown again, open loop, from the same failure state. */
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    verify_result vr;
    CHECK(verify_landing(&m, &so.landing.trim, so.height_at_failure_m, &so.landing.traj,
                         sc->heli.touchdown_u_max_mps, sc->heli.touchdown_w_max_mps, &vr) == 0);
    printf("NLP E %.3f at %.2f s; RK4 at t_f: h %.3f m du %.3f dw %.3f; ODE at t_f: h %.3f du %.3f "
           "dw %.3f, its touchdown E %.3f at %+.2f s\n",
           o->objective, o->touchdown_time_s, vr.rk4.height_m, vr.rk4.du_mps, vr.rk4.dw_mps,
           vr.ode.height_m, vr.ode.du_mps, vr.ode.dw_mps, vr.ode.ellipse, vr.ode.dt_s);
    CHECK(vr.rk4.flown && vr.ode.flown);
    /* The re-flight's endpoint at the NLP's touchdown time. Its differences come from the
     * smoothing of the stall kinks for the optimizer (up to about 1 % of thrust where the stall
     * band is born), the collocation error (about 1e-3 of a state per interval in the flare)
     * and ODE's first-order step, all grown by the open-loop flight of an airframe that is
     * unstable in pitch over 20 s. The tolerance is what decides a verdict: the re-flown
     * touchdown must stay within an eighth of the horizontal and a quarter of the vertical
     * touchdown limit of the NLP's, and half a metre of height. */
    CHECK(fabs(vr.ode.height_m) < 0.5);
    CHECK(fabs(vr.ode.du_mps) < sc->heli.touchdown_u_max_mps / 8.0);
    CHECK(fabs(vr.ode.dw_mps) < sc->heli.touchdown_w_max_mps / 4.0);
    CHECK(fabs(vr.rk4.height_m) < 0.5);
    CHECK(fabs(vr.rk4.du_mps) < sc->heli.touchdown_u_max_mps / 8.0);
    CHECK(fabs(vr.rk4.dw_mps) < sc->heli.touchdown_w_max_mps / 4.0);
    /* The two integrators of the same exact model agree with each other to ODE's first-order
     * error (tests/world: about T dt/2 max|a| = 0.03 m/s over 20 s, T^2 dt/4 max|a| in height). */
    CHECK_NEAR(vr.ode.height_m, vr.rk4.height_m, 0.1);
    CHECK_NEAR(vr.ode.du_mps, vr.rk4.du_mps, 0.05);
    CHECK_NEAR(vr.ode.dw_mps, vr.rk4.dw_mps, 0.05);
    /* And the ODE world's own touchdown (first gear contact) is inside the limits too. */
    CHECK(vr.ode.touched && vr.ode.ellipse < 1.0);
    /* The same solution is the rate-limited ghost: its rates, against the unlimited problem. */
    rate_limited_ghost(sc, &so);
    scenario_optimal_free(&so);
    free(sc);
}

TEST(smooth_and_exact_models)
{
    /* The optimizer's smoothed model against the simulator's exact one over a grid of flight
     * states and controls: identical away from the kinks, and within a few percent of g (or of
     * the rotor's deceleration) near them (the stall band born at Delta = 0 smoothed over
     * 1e-4, the edges' clamps over 1e-2, the stabilizer's stall over 0.01 rad). */
    heli_params p;
    heli_params_s58(&p);
    model ex, sm;
    model_opts oe = {0}, os = {.smooth = true};
    model_init(&ex, &p, 1.225, &oe);
    model_init(&sm, &p, 1.225, &os);
    double worst_acc = 0.0, worst_om = 0.0;
    int same = 0, total = 0;
    for (double u = 0.0; u <= 40.0; u += 10.0)
        for (double w = -2.0; w <= 20.0; w += 5.5)
            for (double th = 2.0; th <= 14.0; th += 3.0)
                for (double om = 0.8; om <= 1.1; om += 0.15) {
                    const double x[5] = {u, w, units_rad(5), 0.0, om * p.rotor_speed_rad_s};
                    const double c[2] = {units_rad(th), 0.0};
                    model_eval a, b;
                    if (model_eval_full(&ex, x, c, 0.0, NULL, &a) != MODEL_OK ||
                        model_eval_full(&sm, x, c, 0.0, NULL, &b) != MODEL_OK)
                        continue;
                    total++;
                    const double da = fmax(fabs(a.du - b.du), fabs(a.dw - b.dw)) / HELI_G_MPS2;
                    const double dom = fabs(a.domega - b.domega);
                    worst_acc = fmax(worst_acc, da);
                    worst_om = fmax(worst_om, dom);
                    if (da < 1e-3) same++;
                }
    printf("smooth vs exact over %d states: worst %.4f g, worst %.3f rad/s^2 of rotor "
           "acceleration; %d within 0.001 g\n",
           total, worst_acc, worst_om, same);
    CHECK(total > 100);
    CHECK(worst_acc < 0.05);
    CHECK(worst_om < 0.5); /* the rotor decelerates at up to 4 rad/s^2 here */
    CHECK(same > total / 2);
}

TEST(failures_are_statuses)
{
    landing_def d;
    s58_landing(&d, 20);
    char err[256];
    landing *l = landing_create(&d, err, sizeof err);
    landing_result r;
    /* Too low: the helicopter reaches the ground within the pilot's delay. */
    CHECK(landing_solve(l, 0.05, 0.0, OCP_COLD, &r) == OCP_INFEASIBLE);
    CHECK(strstr(r.ocp.message, "delay") != NULL);
    landing_result_free(&r);
    landing_destroy(l);
    /* An iteration limit: a status and a message, and the last iterate to look at. */
    d.ocp.max_iterations = 3;
    l = landing_create(&d, err, sizeof err);
    CHECK(landing_solve(l, 300 * UNITS_M_PER_FT, 40 * UNITS_MPS_PER_KT, OCP_COLD, &r) ==
          OCP_MAX_ITERATIONS);
    CHECK(strstr(r.ocp.message, "iteration") != NULL);
    CHECK(r.traj.n > 10);
    landing_result_free(&r);
    landing_destroy(l);
    /* A definition out of range is refused at creation. */
    d.ocp.intervals = 1;
    CHECK(landing_create(&d, err, sizeof err) == NULL);
    CHECK(strstr(err, "intervals") != NULL);
}

TEST(definitions_need_their_defaults)
{
    /* sim/model/def_stamp.h: a definition is filled by its default function, never zeroed. A
     * zeroed ocp_def with every required field set used to build a problem, and a different
     * one: Hermite-Simpson (method 0), no control smoothing, an exact Hessian throughout,
     * where ocp_def_default (and the README) give trapezoidal. Now it is refused, by name. */
    ocp_def z;
    memset(&z, 0, sizeof z);
    ocp_def filled;
    ocp_def_default(&filled);
    CHECK(filled.method == OCP_TRAPEZOIDAL);
    s58_model(&z, NULL);
    s58_model(&filled, NULL);
    z.height_loss_m = filled.height_loss_m = 100.0;
    z.intervals = 10;
    z.duration_min_s = 0.5;
    z.duration_max_s = 120.0;
    z.threads = 1;
    filled.intervals = 10;
    char err[256] = "";
    ocp *o = ocp_create(&z, err, sizeof err);
    CHECK_MSG(o == NULL, "a zeroed ocp_def built a %s problem",
              o ? ocp_method_name(ocp_get_def(o)->method) : "");
    CHECK(strstr(err, "ocp_def_default") != NULL);
    ocp_destroy(o);
    const ocp_def copy = filled; /* a copy of a filled definition is a filled definition */
    o = ocp_create(&copy, err, sizeof err);
    CHECK_MSG(o != NULL, "%s", err);
    if (o) CHECK(ocp_get_def(o)->method == OCP_TRAPEZOIDAL);
    ocp_destroy(o);
    /* The same for the definitions built on it. */
    landing_def ld;
    memset(&ld, 0, sizeof ld);
    ld.ocp = filled;
    CHECK(landing_create(&ld, err, sizeof err) == NULL);
    CHECK(strstr(err, "landing_def_default") != NULL);
    static hv_def hd; /* static: large, and zeroed */
    static hv_result hr;
    hd.landing.ocp = filled;
    CHECK(hv_compute(&hd, &hr) == -1);
    CHECK(strstr(hr.message, "hv_def_default") != NULL);
    scenario *sc = tk_scenario("scenarios/default.json");
    if (!sc) return;
    scenario_optimal_def sd;
    memset(&sd, 0, sizeof sd);
    scenario_optimal so;
    CHECK(scenario_optimal_solve(sc, &sd, &so, err, sizeof err) == OCP_BAD_DEFINITION);
    CHECK(strstr(err, "scenario_optimal_def_default") != NULL);
    scenario_optimal_free(&so);
    free(sc);
}

TEST(warm_start_from_a_nearby_state)
{
    landing_def d;
    s58_landing(&d, 100);
    char err[256];
    landing *l = landing_create(&d, err, sizeof err);
    landing_result a, b, c, e;
    const double h = 400 * UNITS_M_PER_FT, u = 70 * UNITS_MPS_PER_KT;
    CHECK(landing_solve(l, h, u, OCP_COLD, &a) == OCP_SUCCESS);
    CHECK(landing_solve(l, h, u + UNITS_MPS_PER_KT, OCP_REPLAN, &b) == OCP_SUCCESS);
    CHECK(landing_solve(l, h, u, OCP_COLD, &e) == OCP_SUCCESS);
    CHECK(landing_solve(l, h, u + UNITS_MPS_PER_KT, OCP_WARM, &c) == OCP_SUCCESS);
    printf("cold %d iterations %.3f s; 1 kt faster: re-plan %d iterations %.3f s, continuation %d "
           "iterations %.3f s\n",
           a.ocp.iterations, a.ocp.solve_time_s, b.ocp.iterations, b.ocp.solve_time_s,
           c.ocp.iterations, c.ocp.solve_time_s);
    /* From a nearby state, the re-plan's barrier starts where the last solve ended: a few Newton
     * steps (the pure Newton method converges in about 3 from this close). The continuation
     * start restarts the barrier at 1e-4 and needs fewer iterations than the cold solve from
     * 0.1 (measured at 100 trapezoidal intervals 39 against 66; at 50 Hermite-Simpson
     * intervals 29 against 49, and against 112 before the cold barrier's Hessian blocks were
     * convexified).
     * Both land on nearly the same optimum: 1 kt more speed at 400 ft barely moves E*
     * (cold solves from 66 to 75 kt spread by 0.005, local optima of a flat objective). */
    CHECK_MSG(b.ocp.iterations <= 10, "re-plan: %d iterations", b.ocp.iterations);
    CHECK_MSG(c.ocp.iterations <= 45 && c.ocp.iterations < a.ocp.iterations,
              "continuation %d iterations, cold %d", c.ocp.iterations, a.ocp.iterations);
    CHECK_NEAR(b.ocp.objective, a.ocp.objective, 0.01);
    CHECK_NEAR(c.ocp.objective, a.ocp.objective, 0.01);
    landing_result_free(&a);
    landing_result_free(&b);
    landing_result_free(&c);
    landing_result_free(&e);
    landing_destroy(l);
}

/* The largest height lost along a landing's trajectory and the last one. */
static double traj_max_z(const trajectory *tr, double *last)
{
    double zmax = -1e300;
    for (int i = 0; i < tr->n; i++) zmax = fmax(zmax, tr->x[i * TRAJ_NX + TRAJ_Z]);
    *last = tr->x[(tr->n - 1) * TRAJ_NX + TRAJ_Z];
    return zmax;
}

TEST(touchdown_on_the_ground_at_every_height)
{
    /* The height variable is measured from the touchdown (ocp.c), so the ground is a bound and
     * a new height moves it without rebuilding the problem. The touchdown must be on the
     * ground to IPOPT's bound relaxation (1e-8 of the 100 m scale) and nothing below it, after
     * a cold solve and after warm starts to other heights, both ways. */
    landing_def d;
    s58_landing(&d, 50);
    char err[256];
    landing *l = landing_create(&d, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (!l) return;
    const double heights_ft[] = {400, 350, 450};
    const ocp_start starts[] = {OCP_COLD, OCP_WARM, OCP_WARM};
    for (int i = 0; i < 3; i++) {
        const double h = heights_ft[i] * UNITS_M_PER_FT;
        landing_result r;
        CHECK(landing_solve(l, h, 70 * UNITS_MPS_PER_KT, starts[i], &r) == OCP_SUCCESS);
        double last;
        const double zmax = traj_max_z(&r.traj, &last);
        CHECK_MSG(fabs(last - h) < 1e-6 && zmax < h + 1e-6,
                  "%.0f ft: touchdown %.9f m lost of %.9f, deepest %.9f", heights_ft[i], last, h,
                  zmax);
        landing_result_free(&r);
    }
    landing_destroy(l);
}

/* A cold solve of d from the default failure (70 kt at 400 ft) into r, which is to be freed;
 * false (after a failed check) if the problem cannot be built. */
static bool solve_default_cold(const landing_def *d, landing_result *r)
{
    char err[256];
    landing *l = landing_create(d, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (!l) return false;
    CHECK(landing_solve(l, 400 * UNITS_M_PER_FT, 70 * UNITS_MPS_PER_KT, OCP_COLD, r) ==
          OCP_SUCCESS);
    landing_destroy(l);
    return true;
}

TEST(convexified_and_exact_hessian_land_alike)
{
    /* Convexifying the nodes' Hessian blocks while the barrier is large changes IPOPT's path,
     * not the problem. With the rate limits (the ghost's problem, whose optimum is smooth) both
     * reach the same E within 0.005, a hundredth of the touchdown ellipse's safe margin. The
     * paper's problem chatters on its singular arc and has many local optima of nearly the
     * same E: at 40 intervals the two paths stop at 0.165 and 0.185, so there only both
     * inside the limits and within 0.03 (model-notes: cold solves spread 0.165-0.185). */
    for (int rate = 0; rate < 2; rate++) {
        landing_result r[2];
        for (int k = 0; k < 2; k++) {
            landing_def d;
            s58_landing(&d, 40);
            if (rate) {
                heli_params p;
                heli_params_s58(&p);
                ocp_def_rate_limits(&d.ocp, &p);
            }
            if (k == 0) d.ocp.convexify_mu = 0.0;
            if (!solve_default_cold(&d, &r[k])) return;
        }
        printf("%s: exact Hessian E %.4f in %d iterations, convexified E %.4f in %d\n",
               rate ? "rate-limited" : "paper's problem", r[0].ocp.objective, r[0].ocp.iterations,
               r[1].ocp.objective, r[1].ocp.iterations);
        CHECK_NEAR(r[1].ocp.objective, r[0].ocp.objective, rate ? 0.005 : 0.03);
        CHECK(r[1].ocp.objective < 1.0);
        landing_result_free(&r[0]);
        landing_result_free(&r[1]);
    }
    landing_def d;
    s58_landing(&d, 30);
    char err[256] = "";
    d.ocp.convexify_mu = -1e-3;
    CHECK(landing_create(&d, err, sizeof err) == NULL);
    CHECK(strstr(err, "convexify_mu") != NULL);
}

TEST(threads_give_the_same_bits)
{
    /* Each node's derivatives and Hessian block depend on that node alone, so splitting the
     * nodes over two threads must not change a bit of the solution, nor IPOPT's path to it. */
    landing_result r[2];
    for (int k = 0; k < 2; k++) {
        landing_def d;
        s58_landing(&d, 30);
        d.ocp.threads = k + 1;
        if (!solve_default_cold(&d, &r[k])) return;
    }
    CHECK(r[0].ocp.iterations == r[1].ocp.iterations);
    CHECK(memcmp(&r[0].ocp.objective, &r[1].ocp.objective, sizeof(double)) == 0);
    CHECK(r[0].traj.n == r[1].traj.n && r[0].traj.n > 0);
    if (r[0].traj.n == r[1].traj.n) {
        const size_t n = (size_t)r[0].traj.n;
        CHECK(memcmp(r[0].traj.x, r[1].traj.x, n * TRAJ_NX * sizeof(double)) == 0);
        CHECK(memcmp(r[0].traj.u, r[1].traj.u, n * 2 * sizeof(double)) == 0);
        CHECK(memcmp(r[0].traj.t_s, r[1].traj.t_s, n * sizeof(double)) == 0);
    }
    landing_result_free(&r[0]);
    landing_result_free(&r[1]);
    /* Out of range: a message, no problem. */
    landing_def d;
    s58_landing(&d, 30);
    char err[256] = "";
    d.ocp.threads = 0;
    CHECK(landing_create(&d, err, sizeof err) == NULL);
    CHECK(strstr(err, "threads 0") != NULL);
    d.ocp.threads = 9;
    CHECK(landing_create(&d, err, sizeof err) == NULL);
    CHECK(strstr(err, "1 to 8") != NULL);
}

/* The S-58's diagram as `autorot hv` computes it: hv's own solver settings, the model and the
 * touchdown limits from the helicopter, the given flight-path angle and model combination. */
static int hv_run_model(double gamma_deg, model_dyn dyn, model_aero aero, hv_result *r)
{
    hv_def d;
    hv_def_default(&d);
    const model_opts mo = {.dyn = dyn, .aero = aero};
    s58_model(&d.landing.ocp, &mo);
    d.landing.flight_path_rad = units_rad(gamma_deg);
    return hv_compute(&d, r);
}

static int hv_run(double gamma_deg, hv_result *r)
{
    return hv_run_model(gamma_deg, MODEL_DYN_RIGID, MODEL_AERO_MODIFIED, r);
}

TEST(hv_point_mass_simple_converges)
{
    /* Fig. 7's point mass with the simple aerodynamics: its 1400 ft hover, where the high-hover
     * scan starts cold, hit the iteration limit (17 s) when the sweep's solves went on to the
     * landing's tolerance; every solve converges at the sweep's, and the key points are in
     * order. */
    static hv_result r;
    CHECK(hv_run_model(0.0, MODEL_DYN_POINT_MASS, MODEL_AERO_SIMPLE, &r) == 0);
    printf("PM-SIM: low hover %.1f ft, knee %.1f kt at %.1f ft, high hover %.1f ft (%d solves, %d "
           "failed, %.1f s)\n",
           units_ft(r.low_hover_m), units_kt(r.knee_speed_mps), units_ft(r.knee_height_m),
           units_ft(r.high_hover_m), r.n_solves, r.failed_solves, r.wall_time_s);
    CHECK_MSG(r.failed_solves == 0, "%d solves failed", r.failed_solves);
    CHECK(r.low_hover_m < r.knee_height_m && r.knee_height_m < r.high_hover_m);
}

TEST(hv_key_points_and_climb)
{
    static hv_result level, climb;
    CHECK(hv_run(0.0, &level) == 0);
    CHECK(hv_run(5.0, &climb) == 0);
    printf("level: low hover %.1f ft, knee %.1f kt at %.1f ft, high hover %.1f ft (%d solves, "
           "%.1f s)\nclimb 5 deg: knee %.1f kt at %.1f ft\n",
           units_ft(level.low_hover_m), units_kt(level.knee_speed_mps),
           units_ft(level.knee_height_m), units_ft(level.high_hover_m), level.n_solves,
           level.wall_time_s, units_kt(climb.knee_speed_mps), units_ft(climb.knee_height_m));
    /* The key points in order, and a boundary of at least 12 points between them. */
    CHECK(level.low_hover_m < level.knee_height_m);
    CHECK(level.knee_height_m < level.high_hover_m);
    CHECK(level.n_points >= 12);
    CHECK(level.knee_speed_mps > 0.0);
    /* The paper's conclusion 3: the knee has a higher speed and a lower height when the
     * helicopter is climbing at the failure (the climb's power leaves the rotor less energy,
     * the climb rate offsets the height loss). Margins: 0.5 kt and 3 ft, above the sweep's
     * own resolution (the regula falsi's 0.01 on E*, about 0.1 kt). */
    CHECK(units_kt(climb.knee_speed_mps) > units_kt(level.knee_speed_mps) + 0.5);
    CHECK(units_ft(climb.knee_height_m) < units_ft(level.knee_height_m) - 3.0);
    /* Hover points do not depend on the flight-path angle (there is none in hover). */
    CHECK_NEAR(climb.high_hover_m, level.high_hover_m, 0.5);
    /* Both inside docs/model.md 15.7's (low-confidence) plausibility ranges where they overlap:
     * low hover 13-17 ft and the knee at 32-42 kt, with some room for the estimate. */
    CHECK(units_ft(level.low_hover_m) > 8.0 && units_ft(level.low_hover_m) < 20.0);
    CHECK(units_kt(level.knee_speed_mps) > 30.0 && units_kt(level.knee_speed_mps) < 45.0);
}

/* The flight-test pilot's collective after the failure, and the touchdown it flies. */
static void flight_test_run(const scenario *sc, scenario_optimal_def *d, double *ellipse)
{
    pilot pl;
    session *s = tk_flight_test_session(sc, &pl, 0.0);
    if (!s) return;
    int k = 0;
    double next = 0.0;
    while (session_step(s) == SESSION_RUNNING) {
        const telemetry_row *r = session_last_row(s);
        if (r->engine_failed > 0.0 && r->time_since_failure_s >= next && k < OCP_PRESCRIBED_MAX) {
            d->prescribed_t_s[k] = r->time_since_failure_s;
            d->prescribed_collective_rad[k] = r->collective_rad;
            k++;
            next = r->time_since_failure_s + 0.1;
        }
    }
    d->n_prescribed = k;
    *ellipse = session_get_summary(s)->touchdown.ellipse;
    session_destroy(s);
    pilot_destroy(&pl);
}

TEST(early_collective_flare_lands_harder)
{
    /* The paper's conclusion 2 (its Figs. 10-11): from the high-hover region, the test pilot's
     * early collective flare lands harder than the optimal solution from the same point. Here
     * the flight-test pilot's own flight, and the NLP with its collective history prescribed
     * (the cyclic optimised: the paper's non-optimal path), both against the optimum. */
    scenario *sc = tk_scenario("scenarios/hover-600ft.json");
    if (!sc) return;
    scenario_optimal_def opt, non;
    scenario_optimal_def_default(&opt);
    opt.intervals = 60;
    opt.rate_limits = false; /* the paper's problem */
    non = opt;
    double e_pilot;
    flight_test_run(sc, &non, &e_pilot);
    scenario_optimal a, b;
    char msg[256];
    CHECK(scenario_optimal_solve(sc, &opt, &a, msg, sizeof msg) == OCP_SUCCESS);
    const ocp_status sb = scenario_optimal_solve(sc, &non, &b, msg, sizeof msg);
    CHECK_MSG(sb == OCP_SUCCESS || sb == OCP_ACCEPTABLE, "%s", msg);
    const double e_opt = a.landing.ocp.objective, e_non = b.landing.ocp.objective;
    printf("600 ft hover: optimal E %.3f, flight-test collective prescribed E %.3f, the "
           "flight-test pilot's flight E %.3f\n",
           e_opt, e_non, e_pilot);
    CHECK(e_opt < 1.0);
    CHECK(e_non > e_opt * 1.2); /* harder by a margin far above the solver's tolerance */
    CHECK(e_pilot > e_opt * 1.2);
    scenario_optimal_free(&a);
    scenario_optimal_free(&b);
    free(sc);
}

TEST(fig11_cyclic_is_flyable)
{
    /* `autorot optimal scenarios/hover-600ft.json --nonoptimal flight-test` (the paper's
     * Fig. 11) as shipped: the flight-test pilot's collective prescribed, the cyclic optimised
     * within its rate limit. While the pitch rides its -15 deg limit (2 to 10 s after the
     * failure) the cyclic is singular, and without the pilot's effort (ocp_def_flyable) it
     * zigzagged between its +-20 deg/s limits: 24 reversals of more than 0.5 deg and 107 deg
     * of travel (the optimal path: 2 and 6 deg). Now 2 and 8 deg; allowed 4 reversals and
     * 20 deg, which a pilot can fly and the zigzag fails by a factor of five. */
    scenario *sc = tk_scenario("scenarios/hover-600ft.json");
    if (!sc) return;
    scenario_optimal_def opt, non;
    scenario_optimal_def_default(&opt);
    non = opt;
    double e_pilot;
    flight_test_run(sc, &non, &e_pilot);
    scenario_optimal a, b;
    char msg[256];
    CHECK_MSG(scenario_optimal_solve(sc, &opt, &a, msg, sizeof msg) == OCP_SUCCESS, "%s", msg);
    const ocp_status sb = scenario_optimal_solve(sc, &non, &b, msg, sizeof msg);
    CHECK_MSG(sb == OCP_SUCCESS || sb == OCP_ACCEPTABLE, "%s", msg);
    double tr[2], net[2];
    const int rev_opt = control_reversals(&a.landing.traj, MODEL_CYCLIC, 2.0, 10.0, units_rad(0.5),
                                          &tr[0], &net[0]);
    const int rev_non = control_reversals(&b.landing.traj, MODEL_CYCLIC, 2.0, 10.0, units_rad(0.5),
                                          &tr[1], &net[1]);
    printf("Fig. 11, 2-10 s: optimal E %.4f, cyclic %d reversals, %.1f deg travel; non-optimal E "
           "%.4f, %d reversals, %.1f deg\n",
           a.landing.ocp.objective, rev_opt, units_deg(tr[0]), b.landing.ocp.objective, rev_non,
           units_deg(tr[1]));
    CHECK(rev_non <= 4 && tr[1] < units_rad(20.0));
    CHECK(rev_opt <= 4 && tr[0] < units_rad(20.0));
    /* And the figure still makes the paper's point: the early collective flare lands harder. */
    CHECK(b.landing.ocp.objective > 1.2 * a.landing.ocp.objective);
    scenario_optimal_free(&a);
    scenario_optimal_free(&b);
    free(sc);
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    CHECK(world_system_init() == 0);
    RUN(ipopt_derivative_checker);
    RUN(default_landing_inside_limits_and_reflown);
    RUN(smooth_and_exact_models);
    RUN(failures_are_statuses);
    RUN(definitions_need_their_defaults);
    RUN(warm_start_from_a_nearby_state);
    RUN(touchdown_on_the_ground_at_every_height);
    RUN(convexified_and_exact_hessian_land_alike);
    RUN(threads_give_the_same_bits);
    RUN(hv_key_points_and_climb);
    RUN(hv_point_mass_simple_converges);
    RUN(early_collective_flare_lands_harder);
    RUN(fig11_cyclic_is_flyable);
    world_system_close();
    return TESTKIT_DONE();
}
