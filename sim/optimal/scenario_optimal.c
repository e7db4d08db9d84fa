/* scenario_optimal.c: the optimal landing from a scenario's failure (see scenario_optimal.h). */
#include "sim/optimal/scenario_optimal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void scenario_optimal_def_default(scenario_optimal_def *d)
{
    memset(d, 0, sizeof *d);
    d->stamp = DEF_STAMP;
    d->aero = MODEL_AERO_MODIFIED;
    d->dyn = MODEL_DYN_RIGID;
    d->intervals = 100;
    d->method = OCP_TRAPEZOIDAL;
    d->wheel_clearance = true;
    d->rate_limits = true;
}

void scenario_optimal_free(scenario_optimal *so)
{
    landing_result_free(&so->landing);
}

void scenario_optimal_landing_def(const scenario *sc, const scenario_optimal_def *def, bool rated,
                                  landing_def *ld)
{
    landing_def_default(ld);
    model_opts mo = {.aero = def->aero, .dyn = def->dyn};
    model_init(&ld->ocp.model, &sc->heli, sc->air_density_kg_m3, &mo);
    ld->ocp.intervals = def->intervals;
    ld->ocp.method = def->method;
    ld->ocp.u_limit_mps = sc->heli.touchdown_u_max_mps;
    ld->ocp.w_limit_mps = sc->heli.touchdown_w_max_mps;
    ld->ocp.print_level = def->print_level;
    /* The ghost must be flyable in the simulator, whose touchdown is the first gear contact. */
    ld->ocp.wheel_clearance = def->wheel_clearance;
    ld->ocp.n_prescribed = def->n_prescribed;
    memcpy(ld->ocp.prescribed_t_s, def->prescribed_t_s, sizeof ld->ocp.prescribed_t_s);
    memcpy(ld->ocp.prescribed_collective_rad, def->prescribed_collective_rad,
           sizeof ld->ocp.prescribed_collective_rad);
    ocp_def_flyable(&ld->ocp, rated ? &sc->heli : NULL);
    ld->flight_path_rad = sc->initial_flight_path_rad;
    ld->pilot_delay_s = sc->pilot_delay_s;
}

ocp_status scenario_optimal_solve(const scenario *sc, const scenario_optimal_def *def,
                                  scenario_optimal *out, char *msg, size_t msg_size)
{
    memset(out, 0, sizeof *out);
    if (def->stamp != DEF_STAMP) {
        snprintf(msg, msg_size,
                 "the scenario_optimal_def was not filled by "
                 "scenario_optimal_def_default");
        return OCP_BAD_DEFINITION;
    }
    const double u0 = sc->initial_speed_mps, gamma = sc->initial_flight_path_rad;
    const double climb = u0 * tan(gamma); /* rate of climb in the powered trim */
    double tf = 0.0, hf = sc->initial_height_m;
    switch (sc->failure_kind) {
    case SCENARIO_FAILURE_AT_TIME:
        tf = sc->failure_time_s;
        hf = sc->initial_height_m + climb * tf;
        break;
    case SCENARIO_FAILURE_BELOW_HEIGHT:
        hf = sc->failure_height_m;
        tf = climb < 0.0 ? (hf - sc->initial_height_m) / climb : 0.0;
        break;
    case SCENARIO_FAILURE_MANUAL: /* the ghost assumes the failure at the start */
        break;
    }
    out->height_at_failure_m = hf;
    out->distance_at_failure_m = u0 * tf;
    out->failure_time_s = tf;
    landing_def ld;
    const bool limits = def->rate_limits && (sc->heli.collective_rate_max_rad_s > 0.0 ||
                                             sc->heli.cyclic_rate_max_rad_s > 0.0);
    ocp_status st = OCP_BAD_DEFINITION;
    for (int pass = limits ? 0 : 1; pass < 2; pass++) {
        const bool rated = pass == 0;
        scenario_optimal_landing_def(sc, def, rated, &ld);
        landing *l = landing_create(&ld, msg, msg_size);
        if (!l) return OCP_BAD_DEFINITION;
        if (pass == 1) landing_result_free(&out->landing);
        st = landing_solve(l, hf, u0, OCP_COLD, &out->landing);
        landing_destroy(l);
        out->rate_limited = rated;
        if (st == OCP_SUCCESS || st == OCP_ACCEPTABLE) break;
        if (rated)
            snprintf(out->fallback, sizeof out->fallback,
                     "no landing within the control rate limits (%s); solved without them",
                     out->landing.ocp.message);
    }
    if (st != OCP_SUCCESS && st != OCP_ACCEPTABLE)
        snprintf(msg, msg_size, "%s", out->landing.ocp.message);
    return st;
}
