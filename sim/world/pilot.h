/* pilot.h: who flies, behind one interface.
 *
 * Every pilot answers the same question: the controls for the next physics step, given the
 * time and the state. The session never knows who flies (a trainee's joystick, a recording,
 * the optimal tracker, the flight-test pilot or a schedule). Controls are blade angles in
 * radians: collective theta_0 at 0.75R and longitudinal cyclic theta_s, nose-up +.
 * A pilot is created by its module (input/) and owned by whoever created it.
 *
 * The throttle (0 closed, idle .. 1 open) is optional: a pilot without a throttle callback
 * leaves it where the flight puts it, open until a simulated power failure closes it and
 * closed after (sim/model/drivetrain.h). A pilot with one is asked after its controls every
 * step, *throttle holding that position on entry; the session clamps its answer to 0..1.
 */
#ifndef AUTOROT_PILOT_H
#define AUTOROT_PILOT_H

#include <math.h>
#include <stdbool.h>

#include "sim/world/world.h"

typedef struct pilot_obs {
    double t_s;                 /* time since the start */
    double step_s;              /* the physics step these controls are held over */
    double t_since_failure_s;   /* negative before the failure */
    bool engine_failed;         /* a power failure, real or simulated */
    bool failure_simulated;     /* ... simulated: the throttle closed, the engine can come back */
    double throttle;            /* the throttle flown over the last step, 0 closed .. 1 open */
    bool engine_joined;         /* the engine drives the rotor (the needles joined) */
    double pilot_delay_s;       /* the scenario's reaction delay after the failure */
    const world_snapshot *snap; /* the state the controls are for */
    const heli_params *heli;
    double trim_collective_rad, trim_cyclic_rad; /* the initial trim */
    double trim_pitch_rad;
    bool on_ground; /* touched down */
} pilot_obs;

typedef struct pilot {
    const char *name;
    void *self;
    /* Returns 0 and the controls, or -1 (the pilot cannot go on; message in its error). */
    int (*controls)(void *self, const pilot_obs *obs, double *collective_rad, double *cyclic_rad);
    const char *(*error)(void *self);
    void (*destroy)(void *self);
    /* Optional (NULL: the flight's throttle, above). Returns 0, or -1 as controls does. */
    int (*throttle)(void *self, const pilot_obs *obs, double *throttle);
} pilot;

/* The controls move within the rigging only: the session applies this to every pilot's
 * answer (and a recorder writes what it gives, so that a replay flies the same numbers). */
static inline void pilot_clamp_to_rigging(const heli_params *p, double *collective_rad,
                                          double *cyclic_rad)
{
    *collective_rad = fmin(fmax(*collective_rad, p->collective_min_rad), p->collective_max_rad);
    *cyclic_rad = fmin(fmax(*cyclic_rad, p->cyclic_min_rad), p->cyclic_max_rad);
}

static inline void pilot_destroy(pilot *p)
{
    if (p && p->destroy) p->destroy(p->self);
}

#endif
