/* pilot_human.c: the trainee at the window's controls (see pilots.h). The loop moves the
 * controls between frames from the devices; here they advance one physics step (keys and rate
 * axes held) and their positions become blade angles through the rigging, and the throttle's
 * the throttle. A simulated power failure closes the throttle (the instructor's hand on it,
 * input_controls_set): the trainee opens it again with the keys, or a lever that crosses the
 * closed position first. */
#include <stdio.h>
#include <stdlib.h>

#include "input/controls.h"
#include "input/pilots.h"

typedef struct human {
    input_controls *ic;
    bool cut_seen; /* the simulated failure's cut is done */
} human;

static int human_controls(void *self, const pilot_obs *obs, double *th0, double *ths)
{
    human *h = self;
    input_controls_step(h->ic, obs->step_s);
    *th0 = heli_collective_rad(obs->heli, h->ic->c[INPUT_COLLECTIVE].position);
    *ths = heli_cyclic_rad(obs->heli, h->ic->c[INPUT_CYCLIC].position);
    return 0;
}

static int human_throttle(void *self, const pilot_obs *obs, double *throttle)
{
    human *h = self;
    if (obs->failure_simulated && !h->cut_seen) {
        h->cut_seen = true;
        input_controls_set(h->ic, INPUT_THROTTLE, 0.0);
    }
    *throttle = h->ic->c[INPUT_THROTTLE].position;
    return 0;
}

static const char *human_error(void *self)
{
    (void)self;
    return "";
}

int pilot_human_create(pilot *out, input_controls *ic, char *msg, size_t msg_size)
{
    human *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    h->ic = ic;
    *out = (pilot){.name = "human",
                   .self = h,
                   .controls = human_controls,
                   .error = human_error,
                   .destroy = free,
                   .throttle = human_throttle};
    return 0;
}
