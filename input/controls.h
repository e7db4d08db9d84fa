/* controls.h: the trainee's collective lever, cyclic stick and throttle, as the window's devices
 * move them: device positions with pick-up, keys and rate axes that move a control while held.
 *
 * Positions are normalised (collective 0 full down .. 1 full up, cyclic -1 full forward .. +1
 * full aft; the rigging in sim/model/heli.h makes them blade angles; throttle 0 closed, idle ..
 * 1 open, sim/model/drivetrain.h). Each control starts at the powered trim (the throttle open)
 * and is driven by whatever the trainee uses, without ever jumping:
 *  - A device axis is not trusted until it reports motion: SDL reports a resting axis that was
 *    never moved as 0 on many drivers. Until then (INPUT_WAIT_MOTION) the control
 *    holds its value and the HUD asks the trainee to move it. Once moved (INPUT_WAIT_PICKUP)
 *    the device takes over when its position crosses the control's present value, or comes
 *    within INPUT_PICKUP_TOLERANCE of it (INPUT_LIVE): the blades do not jump to wherever the
 *    lever happened to be.
 *  - A device unplugged in flight (INPUT_UNPLUGGED) leaves the control where it was; plugged
 *    back, its axis is unknown again until moved, then picked up.
 *  - Keys (and rate axes: a gamepad's triggers) move the control at their rates, integrated on
 *    the physics step (input_controls_step), in any state; a key that moves a control a device
 *    drives hands it back to pick-up, so that neither jumps.
 *  - The instructor's hand (input_controls_set): a simulated power failure closes the throttle;
 *    a device axis driving it must cross the closed position before it drives it again.
 * The window's loop feeds device and key events between frames; the human pilot
 * (input/pilots.h) advances the controls one physics step at a time and flies their positions.
 * Private to input/ (docs/conventions.md): outside it the controls are input/control_state.h's
 * opaque handle and read-only view. Plain data; one thread (the loop's: the physics runs there
 * too). Pure: no SDL, no clock.
 */
#ifndef AUTOROT_INPUT_CONTROLS_H
#define AUTOROT_INPUT_CONTROLS_H

#include <stdbool.h>

#include "input/control_state.h"

/* How close a moved device must come to a held control to take it over, of its travel. */
#define INPUT_PICKUP_TOLERANCE 0.02

/* The throttle's key rate until the mapping sets another (input/mapping.h's default): closed to
 * open in a second. */
#define INPUT_THROTTLE_KEY_RATE 1.0

typedef struct input_control {
    double position; /* applied */
    double lo, hi;   /* range: 0..1 or -1..1 */
    double trim;     /* the powered trim's position (the centring key's target) */
    input_pickup state;
    double device_position; /* the device's latest, from WAIT_PICKUP on */
    bool have_device;       /* device_position is known (moved at least once) */
    int key_dir;            /* -1, 0 or +1: the keys held now */
    double key_rate_per_s;  /* travel per second while a key is held */
    double axis_rate;       /* a rate axis: -1..1 of axis_rate_per_s */
    double axis_rate_per_s;
    bool rate_axis; /* a rate axis drives it (no pick-up: it moves, never jumps) */
} input_control;

struct input_controls {
    input_control c[INPUT_CONTROLS];
    long pickups; /* devices that took a control over (for the summary and tests) */
};

/* A device axis now drives the control by position (rate false) or by rate (rate true, at up
 * to rate_per_s): WAIT_MOTION for a position axis. Called when the device is opened. */
void input_controls_attach(input_controls *ic, input_control_id id, bool rate, double rate_per_s);
/* The device went away: the control holds (UNPLUGGED); a rate axis stops. */
void input_controls_detach(input_controls *ic, input_control_id id);
/* The axis reported motion: from WAIT_MOTION to WAIT_PICKUP. */
void input_controls_moved(input_controls *ic, input_control_id id);
/* The device's position now (position axes, after motion): picks up, or follows when live. */
void input_controls_device(input_controls *ic, input_control_id id, double position);
/* A rate axis's deflection now, -1..1. */
void input_controls_rate(input_controls *ic, input_control_id id, double fraction);
/* The keys held now: -1 (down, forward), 0, +1 (up, aft). */
void input_controls_keys(input_controls *ic, input_control_id id, int dir);
/* The centring key: the control to its trim position (a device hands over to pick-up). */
void input_controls_centre(input_controls *ic, input_control_id id);
/* Someone else moves the control (the instructor closes the throttle): to position, clamped; a
 * device driving it hands over to pick-up. */
void input_controls_set(input_controls *ic, input_control_id id, double position);
/* A control's key rate, travel per second. */
void input_controls_set_key_rate(input_controls *ic, input_control_id id, double rate_per_s);

/* Moves the controls over one physics step of dt_s by the keys and rate axes held. */
void input_controls_step(input_controls *ic, double dt_s);

/* A device axis drives the control or waits to (not NO_DEVICE). */
bool input_controls_has_device(const input_controls *ic, input_control_id id);

#endif
