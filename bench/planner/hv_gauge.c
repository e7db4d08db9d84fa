/* bench/planner/hv_gauge: the survivability gauge against the H-V diagram (issue 12 item 7).
 *
 * The S-58's H-V diagram as `autorot hv` computes it (the paper's problem form: no control rate
 * limits, the c.g.'s ground; 30 Hermite-Simpson intervals, tolerance 1e-5), then, around each of
 * its boundary points, two failures: inside the unsafe region and outside it (3 kt slower and
 * faster on the boundary; 15 % lower and higher at the two hover points, where the boundary is
 * a height; both settable). For each, the gauge's E* at the instant of the pilot's first control
 * input: a replan (the planner's problem and settings on the live ghost's mesh: 60 trapezoidal
 * intervals, app/view/live_ghost.h's LIVE_GHOST_INTERVALS, or a third argument; tolerance 1e-4)
 * in the same paper's form, from the failure state with the whole delay to run, so that the plan
 * begins at the end of the delay. They agree when E* > 1 inside and E* <= 1 outside. Printed: the
 * table, the agreement count, and for each point hv's own E* there (the sweep's landing problem
 * solved cold at that point), which tells a disagreement of the two meshes from one of the two
 * problems. Deterministic figures (E*, iterations); the wall time is printed for scale only.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/base/clock.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"
#include "sim/optimal/hv.h"
#include "sim/optimal/replan.h"

/* The gauge's E* for a level failure at (h, u), or -1 with the status in *st. */
static double gauge(replan *r, const model *m, double h, double u, double delay_s,
                    replan_status *st, int *iterations)
{
    trim_request rq = {.speed_mps = u};
    trim_result tr;
    char err[256];
    if (trim_solve(m, &rq, &tr, err, sizeof err) != TRIM_OK) {
        *st = REPLAN_BAD_STATE;
        return -1.0;
    }
    const replan_state s = {.time_since_failure_s = 0.0,
                            .height_m = h,
                            .u_mps = tr.x[MODEL_U],
                            .w_mps = tr.x[MODEL_W],
                            .pitch_rad = tr.x[MODEL_PITCH],
                            .omega_rad_s = tr.x[MODEL_OMEGA],
                            .collective_rad = tr.c[MODEL_COLLECTIVE],
                            .cyclic_rad = tr.c[MODEL_CYCLIC],
                            .delay_remaining_s = delay_s};
    replan_reset(r); /* each failure on its own: cold, as the planner's first plan */
    replan_result res;
    *st = replan_solve(r, &s, &res);
    *iterations = res.iterations;
    const double e = res.e_star;
    replan_result_free(&res);
    return e;
}

/* hv's own E* at (h, u): its landing problem solved cold there. */
static double hv_e(landing *l, double h, double u)
{
    landing_result lr;
    const ocp_status st = landing_solve(l, h, u, OCP_COLD, &lr);
    const double e = st == OCP_SUCCESS || st == OCP_ACCEPTABLE ? lr.ocp.objective : -1.0;
    landing_result_free(&lr);
    return e;
}

int main(int argc, char **argv)
{
    /* bench_hv_gauge [DKT [DH [INTERVALS]]]: the failures DKT knots (default 3) either side of
     * the boundary's speeds and a fraction DH (default 0.15) either side of the hover heights;
     * the gauge's mesh (default 60, the live ghost's). */
    const double dkt = argc > 1 ? atof(argv[1]) : 3.0, dh = argc > 2 ? atof(argv[2]) : 0.15;
    const int intervals = argc > 3 ? atoi(argv[3]) : 60;
    if (!(dkt > 0.0 && dkt < 20.0) || !(dh > 0.0 && dh < 0.5) || intervals < 10 ||
        intervals > 400) {
        fprintf(stderr,
                "usage: bench_hv_gauge [knots 0-20 [height fraction 0-0.5 [intervals 10-400]]]\n");
        return 2;
    }
    ocp_tune_process_allocator();
    const double t0 = clock_monotonic_s();
    heli_params p;
    heli_params_s58(&p);
    hv_def hd;
    hv_def_default(&hd);
    model_init(&hd.landing.ocp.model, &p, 1.225, NULL);
    hd.landing.ocp.u_limit_mps = p.touchdown_u_max_mps;
    hd.landing.ocp.w_limit_mps = p.touchdown_w_max_mps;
    static hv_result hv;
    if (hv_compute(&hd, &hv) != 0) {
        fprintf(stderr, "hv: %s\n", hv.message);
        return 1;
    }
    printf("H-V (paper's form): low hover %.1f ft, knee %.1f kt at %.1f ft, high hover %.1f ft, "
           "%d boundary points, %.1f s\n",
           units_ft(hv.low_hover_m), units_kt(hv.knee_speed_mps), units_ft(hv.knee_height_m),
           units_ft(hv.high_hover_m), hv.n_points, hv.wall_time_s);
    /* The gauge's problem in the paper's form. */
    replan_def rd;
    replan_def_default(&rd);
    rd.ocp.model = hd.landing.ocp.model;
    rd.ocp.u_limit_mps = p.touchdown_u_max_mps;
    rd.ocp.w_limit_mps = p.touchdown_w_max_mps;
    ocp_def_flyable(&rd.ocp, NULL); /* the paper's form: no rate limits, its smoothing */
    rd.ocp.wheel_clearance = false;
    rd.ocp.threads = 1;
    rd.ocp.intervals = intervals;
    replan_def_gauge(&rd);
    char err[256];
    replan *r = replan_create(&rd, err, sizeof err);
    landing *l = landing_create(&hd.landing, err, sizeof err);
    if (!r || !l) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    model m;
    model_init(&m, &p, 1.225, NULL);
    const double delay = hd.landing.pilot_delay_s;
    printf("| boundary point | failure | side | gauge E* (it) | hv's E* there | agrees |\n");
    printf("| --- | --- | --- | --- | --- | --- |\n");
    int agree[2] = {0, 0}, total[2] = {0, 0};
    for (int i = 0; i < hv.n_points; i++) {
        const hv_point *bp = &hv.points[i];
        const bool hover = bp->speed_mps <= 0.0;
        for (int side = 0; side < 2; side++) { /* 0: inside (unsafe), 1: outside (safe) */
            double h = bp->height_m, u = bp->speed_mps;
            if (!hover) {
                u += (side ? dkt : -dkt) * UNITS_MPS_PER_KT;
                if (u < 0.0) continue;
            } else {
                /* The low hover point: safe below it; the high one: safe above it. */
                const bool low = fabs(h - hv.low_hover_m) < fabs(h - hv.high_hover_m);
                h *= (low ? side == 1 : side == 0) ? 1.0 - dh : 1.0 + dh;
            }
            replan_status st;
            int it = 0;
            const double e = gauge(r, &m, h, u, delay, &st, &it);
            const double eh = hv_e(l, h, u);
            const bool ok = st == REPLAN_OK && (side ? e <= 1.0 : e > 1.0);
            total[side]++;
            agree[side] += ok;
            printf("| %.1f kt at %.0f ft | %.1f kt at %.0f ft | %s | %s %.3f (%d) | %.3f | %s |\n",
                   units_kt(bp->speed_mps), units_ft(bp->height_m), units_kt(u), units_ft(h),
                   side ? "outside" : "inside", st == REPLAN_OK ? "" : replan_status_name(st), e,
                   it, eh, ok ? "yes" : "NO");
            fflush(stdout);
        }
    }
    printf("agreement: inside %d of %d, outside %d of %d (%.0f s in all)\n", agree[0], total[0],
           agree[1], total[1], clock_monotonic_s() - t0);
    replan_destroy(r);
    landing_destroy(l);
    return 0;
}
