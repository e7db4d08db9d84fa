/* bench/optimal: solve times of the optimal landing and of the H-V diagram.
 *
 * The landing from the default scenario's failure (70 kt at 400 ft) at 100 intervals of the
 * default transcription (trapezoidal), with the executable's allocator setting: cold (from
 * the simulated glide); re-plans (OCP_REPLAN) from nearby states, 1 to 5 kt faster and 10 to
 * 50 ft lower, each from the last; continuation starts (OCP_WARM, as the H-V sweep uses them)
 * over the same states; cold and re-plans again for the ghost's problem (the same with the
 * control rate limits); then the S-58's H-V diagram (three key points and a 12-point boundary
 * at 30 Hermite-Simpson intervals, two worker processes). Budgets (docs/performance.md): 0.5 s
 * cold, 50 ms for a warm re-plan from a nearby state, 20 s for the diagram. Prints the figures; the
 * machine's load matters, so run it on a quiet machine.
 *
 * The floor, measured in the same run: IPOPT (the same build, options and linear solver) on a
 * trivial problem of the landing's size at 100 trapezoidal intervals: 101 nodes of 9 variables
 * bounded to [-10, 10], 800 linear chain constraints linking neighbouring nodes as the
 * collocation's defects do, and a separable convex objective with a diagonal Hessian (no model,
 * no complex step: what is left is IPOPT's own work and MUMPS's on a KKT matrix of the same
 * size and band). Its time a solve and an iteration, the median of 10; the landing's cold
 * solve and its time an iteration are printed as ratios to it.
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

#include <IpStdCInterface.h>

#include "sim/base/clock.h"
#include "sim/base/series.h"
#include "sim/model/units.h"
#include "sim/optimal/hv.h"
#include "sim/optimal/landing.h"

/* The floor's problem: y[k * FLOOR_W + j], nodes k = 0..FLOOR_K - 1, the chain constraints
 * y[k+1][j] - y[k][j] - h y[k][j+1] = 0 for j < FLOOR_W - 1, and the objective
 * sum (y - 1)^2 + y^4 / 10. */
enum {
    FLOOR_K = 101,
    FLOOR_W = 9,
    FLOOR_N = FLOOR_K * FLOOR_W,
    FLOOR_M = (FLOOR_K - 1) * (FLOOR_W - 1)
};
static const double floor_h = 0.01;

static Bool floor_f(Index n, Number *y, Bool nx, Number *f, UserDataPtr u)
{
    (void)nx, (void)u;
    double s = 0.0;
    for (Index i = 0; i < n; i++)
        s += (y[i] - 1.0) * (y[i] - 1.0) + 0.1 * y[i] * y[i] * y[i] * y[i];
    *f = s;
    return TRUE;
}

static Bool floor_grad(Index n, Number *y, Bool nx, Number *g, UserDataPtr u)
{
    (void)nx, (void)u;
    for (Index i = 0; i < n; i++) g[i] = 2.0 * (y[i] - 1.0) + 0.4 * y[i] * y[i] * y[i];
    return TRUE;
}

static Bool floor_g(Index n, Number *y, Bool nx, Index m, Number *g, UserDataPtr u)
{
    (void)n, (void)nx, (void)m, (void)u;
    for (int k = 0; k + 1 < FLOOR_K; k++)
        for (int j = 0; j + 1 < FLOOR_W; j++)
            g[k * (FLOOR_W - 1) + j] =
                y[(k + 1) * FLOOR_W + j] - y[k * FLOOR_W + j] - floor_h * y[k * FLOOR_W + j + 1];
    return TRUE;
}

static Bool floor_jac(Index n, Number *y, Bool nx, Index m, Index ne, Index *ir, Index *jc,
                      Number *v, UserDataPtr u)
{
    (void)n, (void)y, (void)nx, (void)m, (void)ne, (void)u;
    int e = 0;
    for (int k = 0; k + 1 < FLOOR_K; k++)
        for (int j = 0; j + 1 < FLOOR_W; j++) {
            const int row = k * (FLOOR_W - 1) + j;
            const int col[3] = {(k + 1) * FLOOR_W + j, k * FLOOR_W + j, k * FLOOR_W + j + 1};
            const double val[3] = {1.0, -1.0, -floor_h};
            for (int q = 0; q < 3; q++, e++) {
                if (ir)
                    ir[e] = row, jc[e] = col[q];
                else
                    v[e] = val[q];
            }
        }
    return TRUE;
}

static Bool floor_hess(Index n, Number *y, Bool nx, Number of, Index m, Number *l, Bool nl,
                       Index ne, Index *ir, Index *jc, Number *v, UserDataPtr u)
{
    (void)nx, (void)m, (void)l, (void)nl, (void)ne, (void)u;
    for (Index i = 0; i < n; i++) {
        if (ir)
            ir[i] = jc[i] = i;
        else
            v[i] = of * (2.0 + 1.2 * y[i] * y[i]);
    }
    return TRUE;
}

static Bool floor_count(Index mode, Index it, Number f, Number ip, Number id, Number mu, Number d,
                        Number rd, Number ap, Number ad, Index ls, UserDataPtr u)
{
    (void)mode, (void)f, (void)ip, (void)id, (void)mu, (void)d, (void)rd, (void)ap, (void)ad,
        (void)ls;
    *(int *)u = it;
    return TRUE;
}

/* The floor: the median wall time of 10 solves of the trivial problem, and its iterations (the
 * same every solve), or -1 if IPOPT cannot set it up; max_iter 0 (only IPOPT's setup of a solve:
 * its options, vectors, the linear solver's analysis and the first multipliers' factorization)
 * when max_iter is 0, else no limit. */
static double ipopt_floor_s(int *iterations, int max_iter)
{
    static Number yl[FLOOR_N], yu[FLOOR_N], gl[FLOOR_M], gu[FLOOR_M], y[FLOOR_N];
    for (int i = 0; i < FLOOR_N; i++) yl[i] = -10.0, yu[i] = 10.0;
    for (int i = 0; i < FLOOR_M; i++) gl[i] = gu[i] = 0.0;
    ocp_def od; /* IPOPT's tolerance as sim/optimal/ocp.c sets it */
    ocp_def_default(&od);
    series t = {0};
    for (int r = 0; r < 10; r++) {
        IpoptProblem p = CreateIpoptProblem(FLOOR_N, yl, yu, FLOOR_M, gl, gu, 3 * FLOOR_M, FLOOR_N,
                                            0, floor_f, floor_g, floor_grad, floor_jac, floor_hess);
        if (!p) {
            series_free(&t);
            return -1.0;
        }
        AddIpoptStrOption(p, "sb", "yes");
        AddIpoptIntOption(p, "print_level", 0);
        AddIpoptStrOption(p, "mu_strategy", "monotone"); /* as sim/optimal/ocp.c sets them */
        AddIpoptNumOption(p, "tol", od.tolerance);
        if (max_iter == 0) AddIpoptIntOption(p, "max_iter", 0);
        SetIntermediateCallback(p, floor_count);
        for (int i = 0; i < FLOOR_N; i++) y[i] = 0.5;
        Number obj;
        const double t0 = clock_monotonic_s();
        IpoptSolve(p, y, NULL, &obj, NULL, NULL, NULL, iterations);
        series_push(&t, clock_monotonic_s() - t0);
        FreeIpoptProblem(p);
    }
    const double median = series_quantile(&t, 0.5);
    series_free(&t);
    return median;
}

/* Cold, then re-plans (and continuation starts when asked) over the ten nearby states; keys
 * prefixed with prefix; the cold solve against the floor's solve, and its time less the floor's
 * setup of a solve (setup_s) an iteration against the floor's iteration (iter_s). Returns 0, or
 * 1 if the problem cannot be built. */
static int bench_landing(const landing_def *d, const char *prefix, bool continuation,
                         double floor_s, double setup_s, double iter_s)
{
    char err[256];
    landing *l = landing_create(d, err, sizeof err);
    if (!l) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    landing_result r;
    const double h = 400 * UNITS_M_PER_FT, u = 70 * UNITS_MPS_PER_KT;
    ocp_status st = landing_solve(l, h, u, OCP_COLD, &r);
    printf("%scold_status: %s\n%scold_iterations: %d\n%scold_solve_s: %.3f\n"
           "%scold_objective: %.4f\n",
           prefix, ocp_status_name(st), prefix, r.ocp.iterations, prefix, r.ocp.solve_time_s,
           prefix, r.ocp.objective);
    if (r.ocp.iterations > 0)
        printf("%scold_x_floor: %.1f (less the floor's setup, an iteration %.2f ms = %.1fx the "
               "floor's)\n",
               prefix, r.ocp.solve_time_s / floor_s,
               1e3 * (r.ocp.solve_time_s - setup_s) / r.ocp.iterations,
               (r.ocp.solve_time_s - setup_s) / r.ocp.iterations / iter_s);
    landing_result_free(&r);
    /* Nearby states: the speed at the failure 1 kt at a time, then the height 10 ft at a time,
     * each re-planned from the solution before it. */
    double hs[10], us[10];
    for (int k = 0; k < 5; k++) {
        hs[k] = h;
        us[k] = u + (k + 1) * UNITS_MPS_PER_KT;
        hs[5 + k] = h - (k + 1) * 10 * UNITS_M_PER_FT;
        us[5 + k] = u + 5 * UNITS_MPS_PER_KT;
    }
    for (int pass = 0; pass < (continuation ? 2 : 1); pass++) {
        const ocp_start start = pass == 0 ? OCP_REPLAN : OCP_WARM;
        const char *name = pass == 0 ? "replan" : "continuation";
        st = landing_solve(l, h, u, OCP_COLD, &r); /* the same starting solution for both */
        landing_result_free(&r);
        double sum = 0.0, worst = 0.0;
        int it = 0, ok = 0;
        for (int k = 0; k < 10; k++) {
            st = landing_solve(l, hs[k], us[k], start, &r);
            printf("%s%s %.0f kt %.0f ft: %s, %d iterations, %.3f s, E %.4f\n", prefix, name,
                   units_kt(us[k]), units_ft(hs[k]), ocp_status_name(st), r.ocp.iterations,
                   r.ocp.solve_time_s, r.ocp.objective);
            sum += r.ocp.solve_time_s;
            worst = r.ocp.solve_time_s > worst ? r.ocp.solve_time_s : worst;
            it += r.ocp.iterations;
            ok += st == OCP_SUCCESS;
            landing_result_free(&r);
        }
        printf("%s%s_success: %d/10\n%s%s_mean_iterations: %.1f\n%s%s_mean_solve_s: %.3f\n"
               "%s%s_worst_solve_s: %.3f\n",
               prefix, name, ok, prefix, name, it / 10.0, prefix, name, sum / 10.0, prefix, name,
               worst);
    }
    landing_destroy(l);
    return 0;
}

int main(void)
{
    const bool tuned = ocp_tune_process_allocator() == 0; /* as the autorot executable does */
    heli_params p;
    heli_params_s58(&p);
    landing_def d;
    landing_def_default(&d);
    model_init(&d.ocp.model, &p, 1.225, NULL);
    d.ocp.u_limit_mps = p.touchdown_u_max_mps;
    d.ocp.w_limit_mps = p.touchdown_w_max_mps;
    d.ocp.intervals = 100;
    const int nodes = d.ocp.method == OCP_HERMITE_SIMPSON ? 2 * 100 + 1 : 100 + 1;
    printf("landing: 70 kt at 400 ft, 100 %s intervals (%d variables), the paper's problem\n",
           ocp_method_name(d.ocp.method), 1 + nodes * 9);
    printf("allocator_tuned: %s\n", tuned ? "yes" : "no");
    int floor_it = 0, setup_it = 0;
    const double floor_s = ipopt_floor_s(&floor_it, -1), setup_s = ipopt_floor_s(&setup_it, 0);
    if (floor_s < 0.0 || setup_s < 0.0 || floor_it <= 0) {
        fprintf(stderr, "bench_optimal: IPOPT cannot set the floor's problem up\n");
        return 1;
    }
    const double floor_iter_s = (floor_s - setup_s) / floor_it;
    printf("floor: IPOPT on a trivial problem of the landing's size (%d variables, %d linear "
           "constraints, diagonal Hessian): %.2f ms, %d iterations; of it the setup of a solve "
           "(max_iter 0) %.2f ms, an iteration %.3f ms\n",
           FLOOR_N, FLOOR_M, 1e3 * floor_s, floor_it, 1e3 * setup_s, 1e3 * floor_iter_s);
    if (bench_landing(&d, "", true, floor_s, setup_s, floor_iter_s)) return 1;
    /* The ghost's problem: the same with the helicopter's control rate limits and the pilot's
     * effort (ocp_def_flyable). */
    printf("ghost: the same with the control rate limits (%.0f and %.0f deg/s)\n",
           units_deg(p.collective_rate_max_rad_s), units_deg(p.cyclic_rate_max_rad_s));
    landing_def g = d;
    ocp_def_flyable(&g.ocp, &p);
    if (bench_landing(&g, "ghost_", false, floor_s, setup_s, floor_iter_s)) return 1;
    hv_def hd;
    hv_def_default(&hd);
    hd.landing.ocp.model = d.ocp.model;
    hd.landing.ocp.u_limit_mps = d.ocp.u_limit_mps;
    hd.landing.ocp.w_limit_mps = d.ocp.w_limit_mps;
    static hv_result hv;
    const int rc = hv_compute(&hd, &hv);
    printf(
        "hv_ok: %d\nhv_low_hover_ft: %.1f\nhv_high_hover_ft: %.1f\nhv_knee: %.1f kt at %.1f ft\n",
        rc == 0, units_ft(hv.low_hover_m), units_ft(hv.high_hover_m), units_kt(hv.knee_speed_mps),
        units_ft(hv.knee_height_m));
    printf("hv_solves: %d\nhv_boundary_points: %d\nhv_wall_s: %.2f (%.0fx the floor's solve)\n",
           hv.n_solves, hv.n_points, hv.wall_time_s, hv.wall_time_s / floor_s);
    printf("budget_cold_s: 0.5\nbudget_replan_s: 0.05\nbudget_hv_s: 20\n");
    return 0;
}
