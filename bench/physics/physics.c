/* bench/physics: how much faster than real time the physics runs, beside ODE's own floor.
 *
 * The figure: a 30 s autorotation with the full modified aerodynamics (vortex-ring inflow, root
 * stall, flapping, rigid body in ODE) at 1 kHz: powered trim at 60 kt and 3000 ft, failure at
 * t = 0, the flight-test pilot gliding (no touchdown within the 30 s). Each run goes through the
 * session exactly as `autorot sim` does (pilot, world step, telemetry row and hash), without
 * writing a file.
 *
 * The floors, measured in the same run, rounds alternating with the figure's:
 *   (a) a bare ODE body of the S-58's mass and inertia stepped at 1 kHz (dWorldStep, ODE's
 *       default settings) with the same contacts: the gear's spheres collided against the ground
 *       plane every step (they never touch, as in the glide), the model's force added, no joint;
 *   (b) the same with the Plane2D joint that holds the world's body in the vertical plane.
 * The moonshot "the step within 3x the floor" is against floor (a): what ODE itself costs a body
 * with contacts, below which no rigid-body step can go; (b) says what the joint adds.
 *
 * Times are processor time (the process's, one thread) per step, the median of the rounds:
 * steadier than wall time on a shared machine; the wall-clock median is printed beside it.
 *
 *   bench_physics [--rounds N]      (default 7)
 *
 * Budget (docs/performance.md): >= 500x real time; moonshot >= 1000x and <= 3x floor (a).
 */
#include <ode/ode.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input/pilots.h"
#include "sim/base/clock.h"
#include "sim/files/scenario.h"
#include "sim/files/telemetry.h"
#include "sim/model/units.h"
#include "sim/world/session.h"

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof v[0], cmp);
    return v[n / 2];
}

typedef struct timing {
    double cpu_s, wall_s;
} timing;

/* One flight of the figure; its steps and telemetry hash. Returns 0 or 1. */
static int run_flight(const scenario *sc, const model *m, timing *t, long *steps,
                      unsigned long long *hash)
{
    pilot pl;
    char msg[256];
    if (pilot_flight_test_create(&pl, &sc->flight_test, m, msg, sizeof msg)) {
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
        pilot_destroy(&pl);
        return 1;
    }
    const double w0 = clock_monotonic_s(), c0 = clock_process_cpu_s();
    const session_status st = session_run(s);
    t->cpu_s = clock_process_cpu_s() - c0;
    t->wall_s = clock_monotonic_s() - w0;
    const session_summary *sum = session_get_summary(s);
    int rc = 0;
    if (st != SESSION_DONE || sum->touchdown.verdict != TOUCHDOWN_NONE) {
        fprintf(stderr, "bench flight did not glide for 30 s: %s\n", sum->message);
        rc = 1;
    }
    *steps = sum->steps;
    *hash = (unsigned long long)sum->telemetry_hash;
    session_destroy(s);
    pilot_destroy(&pl);
    return rc;
}

/* The floor: `steps` steps of a bare body with the gear's spheres, with or without the Plane2D
 * joint. The body holds its height (the weight's force up, as the model's lift would) at the
 * glide's speed, so the spheres stay clear of the ground. */
static void run_floor(const heli_params *p, double step_s, long steps, int plane2d, timing *t)
{
    dWorldID w = dWorldCreate();
    dWorldSetGravity(w, 0.0, -HELI_G_MPS2, 0.0);
    dWorldSetAutoDisableFlag(w, 0);
    dWorldSetLinearDamping(w, 0.0);
    dWorldSetAngularDamping(w, 0.0);
    dSpaceID space = dSimpleSpaceCreate(0);
    dGeomID ground = dCreatePlane(space, 0.0, 1.0, 0.0, 0.0);
    dJointGroupID contacts = dJointGroupCreate(0);
    dBodyID body = dBodyCreate(w);
    dMass mass;
    const double iy = p->pitch_inertia_kg_m2;
    dMassSetParameters(&mass, p->mass_kg, 0, 0, 0, iy, iy, iy, 0, 0, 0);
    dBodySetMass(body, &mass);
    dBodySetGyroscopicMode(body, 0);
    if (plane2d) dJointAttach(dJointCreatePlane2D(w, 0), body, 0);
    heli_contact gear[HELI_CONTACTS_MAX];
    const int n = heli_gear_contacts(p, gear);
    dGeomID sphere[HELI_CONTACTS_MAX];
    for (int i = 0; i < n; i++) {
        sphere[i] = dCreateSphere(space, gear[i].radius_m);
        dGeomSetBody(sphere[i], body);
        dGeomSetOffsetPosition(sphere[i], gear[i].x_m, -gear[i].z_m, 0.0);
    }
    dBodySetPosition(body, 0.0, 3000.0 * UNITS_M_PER_FT, 0.0);
    dBodySetLinearVel(body, 60.0 * UNITS_MPS_PER_KT, 0.0, 0.0);
    long touched = 0;
    const double w0 = clock_monotonic_s(), c0 = clock_process_cpu_s();
    for (long k = 0; k < steps; k++) {
        dBodyAddForce(body, 0.0, p->mass_kg * HELI_G_MPS2, 0.0);
        dBodyAddTorque(body, 0.0, 0.0, 0.0);
        for (int i = 0; i < n; i++) {
            dContact ct;
            memset(&ct, 0, sizeof ct);
            if (dCollide(sphere[i], ground, 1, &ct.geom, sizeof ct) > 0) touched++;
        }
        dWorldStep(w, step_s);
        dJointGroupEmpty(contacts);
    }
    t->cpu_s = clock_process_cpu_s() - c0;
    t->wall_s = clock_monotonic_s() - w0;
    if (touched) fprintf(stderr, "bench_physics: the floor's body touched the ground\n");
    dJointGroupDestroy(contacts);
    dSpaceDestroy(space);
    dWorldDestroy(w);
}

/* The telemetry hash alone over `steps` rows (each row one bit different): what its chain of
 * 216 dependent multiplies costs a step on its own, for the split of the figure. */
static void run_hash(long steps, timing *t, volatile uint64_t *sink)
{
    telemetry_row row;
    memset(&row, 0, sizeof row);
    uint64_t h = TELEMETRY_HASH_INIT;
    const double w0 = clock_monotonic_s(), c0 = clock_process_cpu_s();
    for (long k = 0; k < steps; k++) {
        row.time_s = 1e-3 * (double)k;
        h = telemetry_hash_row(h, &row);
    }
    t->cpu_s = clock_process_cpu_s() - c0;
    t->wall_s = clock_monotonic_s() - w0;
    *sink = h;
}

/* The two floors under their own names, for a profile's split (callgrind_annotate --inclusive
 * shows session_run, floor_a and floor_b: the figure's and the floors' instructions). */
__attribute__((noinline)) static void floor_a(const heli_params *p, double dt, long n, timing *t)
{
    run_floor(p, dt, n, 0, t);
}

__attribute__((noinline)) static void floor_b(const heli_params *p, double dt, long n, timing *t)
{
    run_floor(p, dt, n, 1, t);
}

int main(int argc, char **argv)
{
    int rounds = 7;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--rounds") && i + 1 < argc && atoi(argv[i + 1]) > 0)
            rounds = atoi(argv[++i]);
        else {
            fprintf(stderr, "usage: bench_physics [--rounds N]\n");
            return 2;
        }
    }
    heli_params heli;
    heli_params_s58(&heli);
    scenario *sc = malloc(sizeof *sc);
    if (!sc) return 1;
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
    enum { MAX_ROUNDS = 101 };
    if (rounds > MAX_ROUNDS) rounds = MAX_ROUNDS;
    double cpu[4][MAX_ROUNDS], wall[4][MAX_ROUNDS];
    volatile uint64_t sink = 0; /* keeps the hash loop */
    long steps = 0;
    unsigned long long hash = 0;
    int rc = 0;
    for (int r = 0; r < rounds && rc == 0; r++) {
        timing t = {0.0, 0.0};
        rc = run_flight(sc, &m, &t, &steps, &hash);
        cpu[0][r] = t.cpu_s / (double)steps;
        wall[0][r] = t.wall_s / (double)steps;
        for (int f = 0; f < 2; f++) {
            if (f == 0)
                floor_a(&sc->heli, sc->physics_step_s, steps, &t);
            else
                floor_b(&sc->heli, sc->physics_step_s, steps, &t);
            cpu[1 + f][r] = t.cpu_s / (double)steps;
            wall[1 + f][r] = t.wall_s / (double)steps;
        }
        run_hash(steps, &t, &sink);
        cpu[3][r] = t.cpu_s / (double)steps;
        wall[3][r] = t.wall_s / (double)steps;
    }
    world_system_close();
    if (rc) {
        free(sc);
        return rc;
    }
    double c[4], wl[4];
    for (int k = 0; k < 4; k++) {
        c[k] = median(cpu[k], rounds);
        wl[k] = median(wall[k], rounds);
    }
    printf("scenario: 30 s autorotation, S-58, modified aerodynamics, rigid body in ODE, 1 kHz\n");
    printf("steps: %ld (telemetry hash %016llx), %d rounds, medians; us = processor time a "
           "step (wall in brackets)\n",
           steps, hash, rounds);
    printf("floor_a_us: %.3f (%.3f)  bare ODE body, the gear's spheres collided, no joint\n",
           1e6 * c[1], 1e6 * wl[1]);
    printf("floor_b_us: %.3f (%.3f)  the same with the Plane2D joint\n", 1e6 * c[2], 1e6 * wl[2]);
    printf("us_per_step: %.3f (%.3f)\n", 1e6 * c[0], 1e6 * wl[0]);
    printf("ratio_to_floor_a: %.2f (moonshot <= 3)\n", c[0] / c[1]);
    printf("ratio_to_floor_b: %.2f\n", c[0] / c[2]);
    printf("hash_alone_us: %.3f (%.3f)  the step's telemetry hash of a row on its own (FNV-1a: 216 "
           "dependent multiplies)\n",
           1e6 * c[3], 1e6 * wl[3]);
    printf("realtime_factor: %.0f (budget >= 500, moonshot >= 1000)\n", sc->physics_step_s / c[0]);
    free(sc);
    return 0;
}
