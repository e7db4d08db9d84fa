/* script.h: timed device events for `autorot fly --input script:FILE.json`, played through the
 * window's real input path: a virtual SDL device (SDL_JoystickAttachVirtualEx) whose axes the
 * script moves, plugs and unplugs, and keys pushed into SDL's event queue. The loop reads them
 * exactly as it reads a trainee's joystick and keyboard, so that every input behaviour has a
 * test that runs the real code (tests/fly).
 *
 * The file (docs/formats.md, "Input script"):
 *   {"format": "autorot-input-script", "format_version": 1,
 *    "device": {"kind": "joystick", "name": "autorot script stick", "axes": 4, "buttons": 4},
 *    "events": [
 *      {"t_s": 0.5, "axis": 2, "value": 0.1},
 *      {"t_s": 4.0, "axis": 2, "value": 0.6, "ramp_s": 1.5},
 *      {"t_s": 9.0, "key": "F"},
 *      {"t_s": 9.5, "key": "PageDown", "down": true}, {"t_s": 10.0, "key": "PageDown", "down":
 * false},
 *      {"t_s": 12.0, "unplug": true}, {"t_s": 13.0, "plug": true}]}
 * t_s is the window's clock: seconds since the window opened, the frames times 1/60 s with
 * --clock steps (so a script replays identically), the wall clock with --clock real. Events act
 * at the first frame at or after their time, in the file's order. An axis value is -1..1 of a
 * joystick's travel (SDL's -32767..32767); a gamepad's axes are named as in the mapping file,
 * its sticks -1..1 and its triggers 0 (released) to 1 (pulled). ramp_s moves the axis linearly
 * from where it is to the value over that time, one step a frame. A key without "down" is a
 * press and a release one frame apart. kind "none" attaches no device (keys only).
 *
 * Units as named. A script owns its events (input_script_free); the player owns its virtual
 * device. Errors: file_error (file, line, field, value, range); nothing prints.
 */
#ifndef AUTOROT_INPUT_SCRIPT_H
#define AUTOROT_INPUT_SCRIPT_H

#include <stdbool.h>

#include "input/mapping.h"
#include "sim/files/file_error.h"

#define INPUT_SCRIPT_FORMAT  "autorot-input-script"
#define INPUT_SCRIPT_VERSION 1

typedef enum input_script_kind {
    INPUT_SCRIPT_AXIS = 0,
    INPUT_SCRIPT_KEY,
    INPUT_SCRIPT_BUTTON,
    INPUT_SCRIPT_UNPLUG,
    INPUT_SCRIPT_PLUG,
} input_script_kind;

typedef struct input_script_event {
    double t_s;
    input_script_kind kind;
    int axis;      /* joystick index or SDL_GameControllerAxis */
    double value;  /* axis: -1..1 (gamepad triggers 0..1) */
    double ramp_s; /* axis: 0 for a jump */
    char key[INPUT_NAME_MAX];
    int button;
    int press; /* key or button: 1 down, 0 up, -1 press and release */
    int line;  /* in the file, for messages */
} input_script_event;

typedef enum input_script_device {
    INPUT_SCRIPT_NONE = 0,
    INPUT_SCRIPT_JOYSTICK,
    INPUT_SCRIPT_GAMEPAD,
} input_script_device;

typedef struct input_script {
    char path[1024];
    input_script_device device;
    char name[INPUT_NAME_MAX];
    int axes, buttons;
    int n;
    input_script_event *events; /* in time order */
} input_script;

/* Reads and checks a script (events in non-decreasing time; axes and buttons the device has;
 * SDL key names). Returns 0, or -1 with err. */
int input_script_load(const char *path, input_script *s, file_error *err);
void input_script_free(input_script *s);

/* The player (SDL). Created after SDL_Init(JOYSTICK | GAMECONTROLLER | EVENTS). */
typedef struct input_script_player input_script_player;

/* Attaches the script's virtual device (if any). Returns NULL with msg. */
input_script_player *input_script_player_create(const input_script *s, char *msg, size_t msg_size);
void input_script_player_destroy(input_script_player *p);
/* Plays the events due by clock_s (the window's clock): sets virtual axes, pushes key events,
 * plugs and unplugs. Call once a frame, before the loop polls SDL's events. Returns the
 * events started. */
int input_script_player_play(input_script_player *p, double clock_s);
/* Every event played and every ramp finished. */
bool input_script_player_done(const input_script_player *p);

#endif
