#define _POSIX_C_SOURCE 200809L /* clock_gettime */
/* bench/physics: how much faster than real time the physics runs.
 *
 * A 30 s autorotation with the full modified aerodynamics (vortex-ring inflow, root stall,
 * flapping, rigid body in ODE) at 1 kHz: powered trim at 60 kt and 3000 ft, failure at t = 0,
 * the flight-test pilot gliding (no touchdown within the 30 s). Each run goes through the
 * session exactly as `autorot sim` does (pilot, world step, telemetry row and hash), without
 * writing a file. Prints the best and median of 7 runs. Budget (docs/performance.md): >= 500x.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "input/pilots.h"
#include "sim/base/clock.h"
#include "sim/files/scenario.h"
#include "sim/model/units.h"
#include "sim/world/session.h"

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(void)
{
    heli_params heli;
    heli_params_s58(&heli);
    scenario *sc = malloc(sizeof *sc);
    scenario_defaults(sc, &heli);
    snprintf(sc->path, sizeof sc->path, "%s", "(bench)");
    sc->initial_height_m = 3000.0 * UNITS_M_PER_FT;
    sc->initial_speed_mps = 60.0 * UNITS_MPS_PER_KT;
    sc->failure_time_s = 0.0;
    sc->time_limit_s = 30.0;
    sc->physics_step_s = 0.001;
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    if (world_system_init()) return 1;
    enum { RUNS = 7 };
    double wall[RUNS];
    long steps = 0;
    unsigned long long hash = 0;
    for (int r = 0; r < RUNS; r++) {
        pilot pl;
        char msg[256];
        if (pilot_flight_test_create(&pl, &sc->flight_test, &m, msg, sizeof msg)) {
            fprintf(stderr, "%s\n", msg);
            return 1;
        }
        session_def d;
        session_def_default(&d);
        d.sc = sc;
        d.pilot = &pl;
        d.telemetry_every = 0;
        session *s = session_create(&d, msg, sizeof msg);
        if (!s) {
            fprintf(stderr, "%s\n", msg);
            return 1;
        }
        const double t0 = clock_monotonic_s();
        const session_status st = session_run(s);
        wall[r] = clock_monotonic_s() - t0;
        const session_summary *sum = session_get_summary(s);
        if (st != SESSION_DONE || sum->touchdown.verdict != TOUCHDOWN_NONE) {
            fprintf(stderr, "bench flight did not glide for 30 s: %s\n", sum->message);
            return 1;
        }
        steps = sum->steps;
        hash = (unsigned long long)sum->telemetry_hash;
        session_destroy(s);
        pilot_destroy(&pl);
    }
    world_system_close();
    qsort(wall, RUNS, sizeof wall[0], cmp);
    const double sim_s = steps * sc->physics_step_s;
    printf("scenario: 30 s autorotation, S-58, modified aerodynamics, rigid body in ODE, 1 kHz\n");
    printf("steps: %ld (telemetry hash %016llx)\n", steps, hash);
    printf("wall_s_best: %.4f\nwall_s_median: %.4f\n", wall[0], wall[RUNS / 2]);
    printf("steps_per_second: %.0f\n", steps / wall[RUNS / 2]);
    printf("us_per_step: %.3f\n", 1e6 * wall[RUNS / 2] / steps);
    printf("realtime_factor: %.0f\n", sim_s / wall[RUNS / 2]);
    printf("budget_realtime_factor: 500\n");
    free(sc);
    return 0;
}
