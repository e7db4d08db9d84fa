/* world.h: the helicopter flying in ODE, on a fixed step.
 *
 * The fuselage is one ODE body in the vertical plane (ODE: x forward, y up, pitch about +z,
 * nose up), held there on the ground by a Plane2D joint (in the air nothing takes it out of
 * the plane, and the joint is off: world.c says why). Each step the rotor, stabilizer and fuselage
 * forces of the model (sim/model) are computed from the state at the start of the step and applied
 * as custom forces at the c.g.; ODE integrates the body, and the rotor speed is integrated
 * alongside with the same step. The ground is a plane; the wheels are sphere geoms whose
 * contact stiffness and damping come from the gear parameters through ERP and CFM (the two
 * main wheels, which the plane keeps level, as one sphere on the centre line). Skids are the
 * same at their ends (toes and heels, both skids as one), sliding with Coulomb friction, and a
 * third sphere at the tail-rotor guard (heli_gear_contacts). This file
 * and world.c are the only place that converts between ODE's frame and the paper's state.
 *
 * Heights: height_m is the height of the wheels above the ground at zero pitch (the c.g.
 * height less the gear's unloaded height), so that it is the paper's h: zero at touchdown.
 *
 * A world owns its ODE objects; create and destroy it on one thread. ODE's library state is
 * process-wide, so the program calls world_system_init() once before the first world and
 * world_system_close() after the last; another thread that flies worlds (the window's
 * background jobs) brackets its work with world_thread_init() and world_thread_close() (ODE's
 * per-thread data).
 */
#ifndef AUTOROT_WORLD_H
#define AUTOROT_WORLD_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/model/drivetrain.h"
#include "sim/model/integrate.h"
#include "sim/model/model.h"

typedef struct world world;

typedef struct world_def {
    model model;              /* copied; rigid-body dynamics */
    double step_s;            /* fixed physics step, default 0.001 */
    double height_m;          /* initial wheel height above the ground */
    model_state initial;      /* u, w, Theta, q, Omega, x; z is measured from here */
    double engine_torque_n_m; /* trim engine torque: the governor's feed-forward */
    double v_guess;           /* induced velocity of the trim (continuation start) */
} world_def;

/* Defaults: 1 ms step, the rest zero (the caller sets model and initial state from trim). */
void world_def_default(world_def *def);

typedef enum world_status {
    WORLD_OK = 0,
    WORLD_NONFINITE,   /* a state or force is not finite */
    WORLD_ENVELOPE,    /* the state left the envelope the model is valid in */
    WORLD_MODEL_ERROR, /* the rotor model failed */
    WORLD_ODE_ERROR,   /* ODE reported a problem */
} world_status;

/* What the world is after a step. Angles in rad, SI. */
typedef struct world_snapshot {
    double t_s;                        /* time since the start of the run */
    long step;                         /* steps taken */
    model_state s;                     /* paper state; z = height lost since the start */
    double height_m;                   /* wheel height above the ground (h) */
    double cg_height_m;                /* c.g. height above the ground */
    double rotor_azimuth_rad;          /* blade 1, for rendering */
    double collective_rad, cyclic_rad; /* controls applied over the last step */
    double engine_torque_n_m;          /* torque delivered over the last step */
    bool engine_failed;                /* a power failure, real or simulated */
    double failure_time_s;
    /* The throttle (sim/model/drivetrain.h): outside the telemetry hash, for the HUD's engine
     * needle and the power recovery. */
    bool failure_simulated;    /* the failure is a throttle closed to idle: it can come back */
    double throttle;           /* the position flown over the last step, 0 closed .. 1 open */
    double engine_speed_rad_s; /* the engine's speed at the rotor (the needle) */
    bool engine_joined;        /* the needles are joined: the engine drives the rotor */
    model_eval eval;           /* rotor and airframe at the start of the last step */
    double load_factor;        /* n = 1 - (dw/dt)/g from the last step's velocity change */
    bool main_contact, tail_contact; /* gear touching the ground in the last step (skids: the
                                        toes, the heels) */
    bool guard_contact;              /* skids: the tail-rotor guard touched (a crash) */
    double gear_force_n;             /* vertical ground reaction in the last step */
    double gear_compression_m;       /* deepest wheel penetration */
} world_snapshot;

int world_system_init(void);
/* ODE's data for the calling thread, another than world_system_init's: before its first world
 * (0, or -1), and after its last. */
int world_thread_init(void);
void world_thread_close(void);
void world_system_close(void);

/* Returns NULL with a message in err if the definition cannot be flown. */
world *world_create(const world_def *def, char *err, size_t err_size);
void world_destroy(world *w);

/* One fixed step with the controls held over it. On failure the world keeps its last good
 * state and world_message() says what happened. */
world_status world_step(world *w, double collective_rad, double cyclic_rad);

/* Power failure now (idempotent). */
void world_fail_engine(world *w);

/* A simulated power failure now: the throttle closed to idle, the engine running on (once;
 * after a real failure or another power failure, nothing). */
void world_fail_engine_simulated(world *w);

/* The throttle's position for the next steps, 0 (closed, idle) .. 1 (open); clamped. Open
 * before any simulated failure changes nothing: the engine is governed as it always was. */
void world_set_throttle(world *w, double throttle);

const world_snapshot *world_get(const world *w);
const char *world_message(const world *w);

/* The wheels' unloaded height below the c.g. at zero pitch. */
double world_gear_height_m(const heli_params *p);

/* The lowest contact's clearance above the ground, m (negative: below it), with the wheels at
 * height_m (world_snapshot.height_m) and the fuselage at pitch_rad; *which (may be NULL) tells
 * which contact that is (HELI_CONTACT_*, heli_contact_name names it): for skids the tail-rotor
 * guard too. */
double world_wheel_clearance_m(const heli_params *p, double height_m, double pitch_rad, int *which);

#endif
