/* optimal_testkit.h: what the optimizer's tests share (tests/optimal, tests/threads, tests/input):
 * a scenario loaded, a flight-test pilot's or the live optimal pilot's session made, and a state
 * of a flight to plan from, with a failed check (not an abort) when they cannot be. Include after
 * testkit.h; link autorot_pilots. */
#ifndef AUTOROT_OPTIMAL_TESTKIT_H
#define AUTOROT_OPTIMAL_TESTKIT_H

#include <stdlib.h>

#include "input/pilots.h"
#include "sim/files/scenario.h"
#include "sim/optimal/replan.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/world/session.h"

/* The scenario at path (allocated: it is large; free it), or NULL after a failed check. */
static inline scenario *tk_scenario(const char *path)
{
    scenario *sc = malloc(sizeof *sc);
    CHECK(sc != NULL);
    if (!sc) return NULL;
    file_error e;
    const int rc = scenario_load(path, sc, &e);
    CHECK_MSG(rc == 0, "%s: %s", path, e.message);
    if (rc == 0) return sc;
    free(sc);
    return NULL;
}

/* The state to plan from (replan_state_from_snapshot) of sc flown by its own schedule or with
 * the lever held (hold), t after the failure; false after a failed check. */
static inline bool tk_state_at(const scenario *sc, bool hold, double t, replan_state *out)
{
    pilot pl;
    char msg[256];
    const int rc = hold ? pilot_hold_create(&pl, msg, sizeof msg)
                        : pilot_schedule_create(&pl, &sc->schedule, msg, sizeof msg);
    CHECK_MSG(rc == 0, "%s", msg);
    if (rc) return false;
    session_def sd;
    session_def_default(&sd);
    sd.sc = sc;
    sd.pilot = &pl;
    session *s = session_create(&sd, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    bool got = false;
    while (s && !got && session_step(s) == SESSION_RUNNING)
        got = replan_state_from_snapshot(session_snapshot(s), sc->pilot_delay_s, out) == 0 &&
              out->time_since_failure_s >= t - 1e-9;
    session_destroy(s);
    pilot_destroy(&pl);
    CHECK(got);
    return got;
}

/* A session of sc flown by the flight-test pilot (made into *pl; pilot_destroy it after
 * session_destroy), settle_s after the touchdown; NULL after a failed check. */
static inline session *tk_flight_test_session(const scenario *sc, pilot *pl, double settle_s)
{
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    char msg[256];
    const int rc = pilot_flight_test_create(pl, &sc->flight_test, &m, msg, sizeof msg);
    CHECK_MSG(rc == 0, "%s", msg);
    if (rc) return NULL;
    session_def sd;
    session_def_default(&sd);
    sd.sc = sc;
    sd.pilot = pl;
    sd.settle_s = settle_s;
    session *s = session_create(&sd, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    if (!s) pilot_destroy(pl);
    return s;
}

/* A session of sc flown by the live optimal pilot (pilot_optimal_live_create, made into *pl;
 * pilot_destroy it after session_destroy), its first plan the ghost solved from the failure,
 * telemetry off; NULL after a failed check. */
static inline session *tk_live_session(const scenario *sc, pilot *pl)
{
    scenario_optimal_def sd;
    scenario_optimal_def_default(&sd);
    scenario_optimal so;
    char msg[512];
    const ocp_status os = scenario_optimal_solve(sc, &sd, &so, msg, sizeof msg);
    CHECK_MSG(os == OCP_SUCCESS || os == OCP_ACCEPTABLE, "ghost: %s", msg);
    planner_def pd;
    pilot_optimal_planner_def(&pd, sc, MODEL_AERO_MODIFIED);
    const int prc = pilot_optimal_live_create(pl, &so.landing.traj, so.height_at_failure_m,
                                              &sc->heli, &pd, msg, sizeof msg);
    scenario_optimal_free(&so);
    CHECK_MSG(prc == 0, "%s", msg);
    if (prc) return NULL;
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.pilot = pl;
    d.telemetry_every = 0;
    session *s = session_create(&d, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    if (!s) pilot_destroy(pl);
    return s;
}

#endif
