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
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

#include "sim/model/units.h"
#include "sim/optimal/hv.h"
#include "sim/optimal/landing.h"

/* Cold, then re-plans (and continuation starts when asked) over the ten nearby states; keys
 * prefixed with prefix. Returns 0, or 1 if the problem cannot be built. */
static int bench_landing(const landing_def *d, const char *prefix, bool continuation)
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
    if (bench_landing(&d, "", true)) return 1;
    /* The ghost's problem: the same with the helicopter's control rate limits and the pilot's
     * effort (ocp_def_flyable). */
    printf("ghost: the same with the control rate limits (%.0f and %.0f deg/s)\n",
           units_deg(p.collective_rate_max_rad_s), units_deg(p.cyclic_rate_max_rad_s));
    landing_def g = d;
    ocp_def_flyable(&g.ocp, &p);
    if (bench_landing(&g, "ghost_", false)) return 1;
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
    printf("hv_solves: %d\nhv_boundary_points: %d\nhv_wall_s: %.2f\n", hv.n_solves, hv.n_points,
           hv.wall_time_s);
    printf("budget_cold_s: 0.5\nbudget_replan_s: 0.05\nbudget_hv_s: 20\n");
    return 0;
}
