/* control_state.h: the trainee's collective lever, cyclic stick and throttle as the rest of
 * autorot sees them (the window's cockpit model, its HUD and its summary): which control, its pick-up state,
 * a read-only view of it, and the handle.
 *
 * How devices and keys move the controls (pick-up, key and rate integration) is
 * input/controls.h's, private to input/: the devices (input/devices.h) move them, the human
 * pilot (input/pilots.h) flies them. Outside input/ the controls are this opaque handle.
 * Positions are normalised: collective 0 full down .. 1 full up, cyclic -1 full forward .. +1
 * full aft, throttle 0 closed .. 1 open. One thread (the window's loop, where the physics runs too); pure: no SDL.
 */
#ifndef AUTOROT_INPUT_CONTROL_STATE_H
#define AUTOROT_INPUT_CONTROL_STATE_H

#include <stdbool.h>

typedef enum input_control_id {
    INPUT_COLLECTIVE = 0,
    INPUT_CYCLIC,
    INPUT_THROTTLE,
    INPUT_CONTROLS,
} input_control_id;

typedef enum input_pickup {
    INPUT_NO_DEVICE = 0, /* no device axis drives it: keys only */
    INPUT_WAIT_MOTION,   /* an axis that has not moved: its value is unknown */
    INPUT_WAIT_PICKUP,   /* moved; the control holds until the device crosses it */
    INPUT_LIVE,          /* the device drives the control */
    INPUT_UNPLUGGED,     /* the device went away: the control holds its last value */
} input_pickup;

typedef struct input_controls input_controls;

/* What a control shows: its pick-up state, where it is, where the device is. */
typedef struct input_control_status {
    input_pickup state;
    double position;        /* applied */
    double device_position; /* the device's latest (valid when have_device) */
    bool have_device;       /* a device axis has reported since it attached */
} input_control_status;

/* The controls, zeroed (input_controls_init before a flight). Returns NULL when out of
 * memory. */
input_controls *input_controls_create(void);
void input_controls_destroy(input_controls *ic);

/* A new flight: the collective and cyclic at their trim positions, the throttle open, keys at
 * their rates (travel per second; the throttle's INPUT_THROTTLE_KEY_RATE), no device (the devices attach theirs again: input_devices_reset_controls). */
void input_controls_init(input_controls *ic, double trim_collective, double trim_cyclic,
                         double collective_key_rate_per_s, double cyclic_key_rate_per_s);

input_control_status input_controls_status(const input_controls *ic, input_control_id id);

/* Devices that took a control over so far (for the summary and tests). */
long input_controls_pickups(const input_controls *ic);

const char *input_pickup_name(input_pickup p);

#endif
