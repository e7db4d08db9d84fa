/* devices.h: the window's input devices through SDL2, feeding the trainee's controls.
 *
 * One device at a time drives the collective and the cyclic, chosen by `--input`: a game
 * controller through SDL's game-controller API where SDL has a mapping for it (its database,
 * SDL_GAMECONTROLLERCONFIG, or a gamecontrollerdb.txt the loop loaded), else a joystick through
 * the raw joystick API (flight sticks, HOTAS throttles as the collective lever), and the keyboard
 * always beside it. Axes go through the mapping (input/mapping.h) into input/controls.h, which
 * does the pick-up: an axis is not trusted until it reports motion (a value more than
 * INPUT_MOTION_FRACTION of its travel away from where it was when opened, SDL's initial state
 * where the driver knows it), so that a resting axis read as 0 moves nothing. Hot-plug: the
 * chosen device unplugged leaves the controls where they are (the HUD says so, the keyboard
 * stays live); the same kind of device plugged back is opened again and picked up.
 *
 * The loop owns SDL's event pump and hands every event to input_devices_event(); nothing here
 * polls. Create after SDL_Init(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER); SDL announces the
 * devices present then with ADDED events, so the device opens at the first pump. One thread
 * (the loop's). The devices object owns its SDL handles; the mapping and controls stay the
 * caller's and must outlive it.
 */
#ifndef AUTOROT_INPUT_DEVICES_H
#define AUTOROT_INPUT_DEVICES_H

#include <SDL.h>
#include <stdbool.h>
#include <stddef.h>

#include "input/control_state.h"
#include "input/device_kinds.h"
#include "input/mapping.h"

/* An axis has moved when it is this fraction of its travel from where it was opened. */
#define INPUT_MOTION_FRACTION 0.02

typedef struct input_devices_def {
    const input_mapping *mapping;
    input_choice choice;
    int index; /* N of joystick:N or gamepad:N (0: the first) */
} input_devices_def;

typedef struct input_devices input_devices;

/* Returns NULL with msg (out of memory). */
input_devices *input_devices_create(const input_devices_def *def, input_controls *ic, char *msg,
                                    size_t msg_size);
void input_devices_destroy(input_devices *d);

/* Hands one SDL event over. Returns true when it was the devices' (an axis, a device added or
 * removed, a control key), false for the loop's own keys and everything else. */
bool input_devices_event(input_devices *d, const SDL_Event *e);

/* A new flight: the controls were set to its trim (input_controls_init); the open device's axes
 * drive them again, through pick-up (an axis already moved is known: it waits to cross). */
void input_devices_reset_controls(input_devices *d);

/* Releases the held keys (the window lost the focus: no key up will come). */
void input_devices_release_keys(input_devices *d);

input_device_state input_devices_state(const input_devices *d);
/* "joystick 0: Thrustmaster T.16000M", "gamepad 0: Xbox Controller", "keyboard". */
const char *input_devices_name(const input_devices *d);
bool input_devices_is_gamepad(const input_devices *d);
/* Devices opened over the run (re-plugging counts), unplugs seen. */
int input_devices_opened(const input_devices *d);
int input_devices_unplugs(const input_devices *d);

/* The open joystick's raw axes (calibration): count (0 when none) and value of axis i. */
int input_devices_axis_count(const input_devices *d);
int input_devices_axis_raw(const input_devices *d, int i);

/* The key that each action uses first, as SDL names it ("PageUp"), for the HUD's help. */
const char *input_devices_key_name(const input_devices *d, input_key_action a);

#endif
