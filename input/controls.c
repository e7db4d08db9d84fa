/* controls.c: the trainee's controls with pick-up (see controls.h). */
#include "input/controls.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double clamp(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

void input_controls_init(input_controls *ic, double trim_collective, double trim_cyclic,
                         double collective_key_rate_per_s, double cyclic_key_rate_per_s)
{
    memset(ic, 0, sizeof *ic);
    input_control *c = &ic->c[INPUT_COLLECTIVE], *y = &ic->c[INPUT_CYCLIC];
    c->lo = 0.0;
    c->hi = 1.0;
    y->lo = -1.0;
    y->hi = 1.0;
    c->trim = c->position = clamp(trim_collective, 0.0, 1.0);
    y->trim = y->position = clamp(trim_cyclic, -1.0, 1.0);
    c->key_rate_per_s = collective_key_rate_per_s;
    y->key_rate_per_s = cyclic_key_rate_per_s;
    input_control *t = &ic->c[INPUT_THROTTLE];
    t->lo = 0.0;
    t->hi = 1.0;
    t->trim = t->position = 1.0;
    t->key_rate_per_s = INPUT_THROTTLE_KEY_RATE;
}

void input_controls_attach(input_controls *ic, input_control_id id, bool rate, double rate_per_s)
{
    input_control *c = &ic->c[id];
    c->rate_axis = rate;
    c->axis_rate = 0.0;
    c->axis_rate_per_s = rate_per_s;
    c->have_device = false;
    c->state = rate ? INPUT_LIVE : INPUT_WAIT_MOTION;
}

void input_controls_detach(input_controls *ic, input_control_id id)
{
    input_control *c = &ic->c[id];
    if (c->state == INPUT_NO_DEVICE) return;
    c->state = INPUT_UNPLUGGED;
    c->axis_rate = 0.0;
    c->have_device = false;
}

void input_controls_moved(input_controls *ic, input_control_id id)
{
    input_control *c = &ic->c[id];
    if (c->state == INPUT_WAIT_MOTION) c->state = INPUT_WAIT_PICKUP;
}

void input_controls_device(input_controls *ic, input_control_id id, double position)
{
    input_control *c = &ic->c[id];
    if (c->rate_axis || !isfinite(position)) return;
    position = clamp(position, c->lo, c->hi);
    if (c->state == INPUT_WAIT_PICKUP) {
        /* Crossed the held value since the last report, or close enough to it. */
        const bool crossed =
            c->have_device && (c->device_position - c->position) * (position - c->position) <= 0.0;
        const double tol = INPUT_PICKUP_TOLERANCE * (c->hi - c->lo);
        if (crossed || fabs(position - c->position) <= tol) {
            c->state = INPUT_LIVE;
            ic->pickups++;
        }
    }
    c->device_position = position;
    c->have_device = true;
    if (c->state == INPUT_LIVE) c->position = position;
}

void input_controls_rate(input_controls *ic, input_control_id id, double fraction)
{
    input_control *c = &ic->c[id];
    if (c->rate_axis && c->state == INPUT_LIVE) c->axis_rate = clamp(fraction, -1.0, 1.0);
}

/* A key moved a control the device was driving: the device picks it up again. */
static void keys_took_over(input_control *c)
{
    if (c->state == INPUT_LIVE && !c->rate_axis) c->state = INPUT_WAIT_PICKUP;
}

void input_controls_keys(input_controls *ic, input_control_id id, int dir)
{
    input_control *c = &ic->c[id];
    c->key_dir = dir > 0 ? 1 : (dir < 0 ? -1 : 0);
    if (c->key_dir) keys_took_over(c);
}

void input_controls_centre(input_controls *ic, input_control_id id)
{
    input_control *c = &ic->c[id];
    keys_took_over(c);
    c->position = c->trim;
}

void input_controls_set(input_controls *ic, input_control_id id, double position)
{
    input_control *c = &ic->c[id];
    keys_took_over(c);
    if (isfinite(position)) c->position = clamp(position, c->lo, c->hi);
}

void input_controls_set_key_rate(input_controls *ic, input_control_id id, double rate_per_s)
{
    ic->c[id].key_rate_per_s = rate_per_s;
}

void input_controls_step(input_controls *ic, double dt_s)
{
    for (int i = 0; i < INPUT_CONTROLS; i++) {
        input_control *c = &ic->c[i];
        double rate = c->key_dir * c->key_rate_per_s;
        if (c->rate_axis && c->state == INPUT_LIVE) rate += c->axis_rate * c->axis_rate_per_s;
        if (rate == 0.0) continue;
        /* Keys move the lever over its travel: a rate of travel per second. */
        c->position = clamp(c->position + rate * dt_s * (c->hi - c->lo), c->lo, c->hi);
    }
}

bool input_controls_has_device(const input_controls *ic, input_control_id id)
{
    return ic->c[id].state != INPUT_NO_DEVICE;
}

const char *input_pickup_name(input_pickup p)
{
    switch (p) {
    case INPUT_WAIT_MOTION:
        return "wait-motion";
    case INPUT_WAIT_PICKUP:
        return "wait-pickup";
    case INPUT_LIVE:
        return "live";
    case INPUT_UNPLUGGED:
        return "unplugged";
    case INPUT_NO_DEVICE:
    default:
        return "keys";
    }
}

input_controls *input_controls_create(void)
{
    return calloc(1, sizeof(input_controls));
}

void input_controls_destroy(input_controls *ic)
{
    free(ic);
}

input_control_status input_controls_status(const input_controls *ic, input_control_id id)
{
    const input_control *c = &ic->c[id];
    return (input_control_status){.state = c->state,
                                  .position = c->position,
                                  .device_position = c->device_position,
                                  .have_device = c->have_device};
}

long input_controls_pickups(const input_controls *ic)
{
    return ic->pickups;
}
