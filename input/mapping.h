/* mapping.h: which device axes and keys drive the trainee's collective, cyclic and throttle, and
 * how a raw axis value becomes a lever or stick position; the mapping file (JSON) that holds it.
 *
 * Positions are normalised as everywhere in autorot (docs/formats.md, "Input mapping"): the
 * collective lever 0 full down to 1 full up, the cyclic stick -1 full forward to +1 full aft; the
 * rigging (sim/model/heli.h) turns them into blade angles. Raw axis values are SDL's, -32768 to
 * 32767.
 *
 * An axis drives its control in one of two ways:
 *  - position: the lever or stick follows the axis (a throttle lever as the collective, a
 *    flight stick as the cyclic). The calibrated travel (raw_min .. raw_max, raw_centre for the
 *    cyclic) maps onto the control's range, `invert` turns it round, the collective's dead zone
 *    is at the idle end only (a centre dead zone would break a lever: the bottom of its travel
 *    is full down, and nothing else may stick), the cyclic's at the centre; `curve_exponent`
 *    >= 1 softens the middle (position = sign(s) |s|^e). A self-centring cyclic (a flight stick,
 *    a gamepad's stick) can centre on the trim: `centre_is_trim` puts the stick's centre at the
 *    powered trim's cyclic, the ends at the rigging's.
 *  - rate: the axis moves the control at up to `rate_travel_per_s` of its travel per second,
 *    for spring-loaded inputs that cannot hold a lever where it is (a gamepad's triggers: one
 *    raises the collective, the other lowers it). Rates are fractions of the control's full
 *    travel per second (1: stop to stop in one second).
 * Keys always move the controls at their rates while held (input/controls.h). The throttle
 * (0 closed, idle .. 1 open: the power recovery) is a lever like the collective, on an axis of
 * its own or none (keys only, the default), with its own keys.
 * The window's own keys (app/fly's cockpit_reserved_keys: R, F, M, Escape, P, Q, N, ...) are
 * reserved: a mapping that gives one to a control is refused (input_mapping_load's reserved).
 *
 * The file (docs/formats.md, "Input mapping"): sections "joystick" (SDL's raw joystick API, axes
 * by index: flight sticks, HOTAS throttles), "gamepad" (SDL's game controller API, axes by
 * SDL's names: "leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger") and
 * "keyboard" (SDL key names: "PageUp", "W", "Up", ...). The defaults are
 * assets/input/default.json; the trainee's own file is $XDG_CONFIG_HOME/autorot/input.json
 * (`autorot fly --calibrate` writes it). Every field is checked: an unknown device or axis, a
 * dead zone out of range, a control mapped twice get the file, line, field, value and allowed
 * range (file_error, exit 2), and so does a key the window keeps for itself (Escape, R, F, M, ...:
 * input_mapping_load's reserved keys). Plain data, no heap; nothing prints.
 */
#ifndef AUTOROT_INPUT_MAPPING_H
#define AUTOROT_INPUT_MAPPING_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/files/file_error.h"

#define INPUT_MAPPING_FORMAT  "autorot-input-mapping"
#define INPUT_MAPPING_VERSION 1
#define INPUT_AXIS_MAX        32767.0
#define INPUT_AXIS_MIN        (-32768.0)
#define INPUT_JOYSTICK_AXES   16 /* axis indices 0..15 */
#define INPUT_KEYS_MAX        4  /* keys per action */
#define INPUT_NAME_MAX        64

typedef enum input_axis_mode {
    INPUT_AXIS_NONE = 0, /* the control is not on an axis of this device */
    INPUT_AXIS_POSITION,
    INPUT_AXIS_RATE,
} input_axis_mode;

/* One control on a device. For a gamepad, axes are SDL_GameControllerAxis values (the file
 * names them); for a joystick, indices. */
typedef struct input_axis_map {
    input_axis_mode mode;
    int axis;            /* position: the axis; rate: the one that raises the control */
    int axis_down;       /* rate: the one that lowers it (-1: none; the axis's sign then) */
    bool invert;         /* position: reverse the travel */
    double dead_zone;    /* fraction of travel: at the idle end (collective) or centre (cyclic) */
    double curve;        /* exponent >= 1 */
    bool centre_is_trim; /* cyclic position: the centre is the trim */
    double raw_min, raw_centre, raw_max; /* calibrated travel (raw_centre: cyclic only) */
    double rate_travel_per_s;            /* rate mode */
} input_axis_map;

typedef struct input_device_map {
    char device_name[INPUT_NAME_MAX]; /* "": any device of the kind; else part of SDL's name */
    input_axis_map collective, cyclic;
    input_axis_map throttle; /* a lever as the collective (idle end 0), or NONE */
} input_device_map;

/* Keyboard actions, as SDL key names (SDL_GetKeyFromName resolves them in the window). */
typedef enum input_key_action {
    INPUT_KEY_COLLECTIVE_UP = 0,
    INPUT_KEY_COLLECTIVE_DOWN,
    INPUT_KEY_CYCLIC_FORWARD,
    INPUT_KEY_CYCLIC_AFT,
    INPUT_KEY_CYCLIC_CENTRE,
    INPUT_KEY_THROTTLE_OPEN,
    INPUT_KEY_THROTTLE_CLOSE,
    INPUT_KEY_ACTIONS,
} input_key_action;

typedef struct input_keyboard_map {
    char keys[INPUT_KEY_ACTIONS][INPUT_KEYS_MAX][INPUT_NAME_MAX]; /* "" ends a list */
    double collective_rate_travel_per_s; /* fractions of the full travel per second while a key */
    double cyclic_rate_travel_per_s;     /*   is held (1: stop to stop in one second) */
    double throttle_rate_travel_per_s;
} input_keyboard_map;

typedef struct input_mapping {
    char path[1024]; /* where it was read from ("built-in" for the defaults) */
    input_device_map joystick, gamepad;
    input_keyboard_map keyboard;
} input_mapping;

/* The built-in defaults, the same as assets/input/default.json: a joystick's axis 2 (a
 * throttle) as the collective, inverted (lever forward, -32768, is full up), 3 % idle dead
 * zone; axis 1 as the cyclic, 5 % centre dead zone, curve 1.5, centred on the trim; a gamepad's
 * triggers as the collective at 0.5 of its travel per second and its left stick's y as the
 * cyclic (10 % dead zone, curve 1.5, centred on the trim); no axis for the throttle; PageUp / W
 * and PageDown / S for the collective at 0.5 of its travel a second (8 deg/s on the S-58), Up /
 * Down arrows for the cyclic (forward / aft) at 0.5 (10 deg/s), Home to centre it on the trim,
 * Insert / T to open the throttle and Delete / Y to close it, closed to open in one second. */
void input_mapping_default(input_mapping *m);

/* Reads and checks a mapping file (mapping_file.c: SDL's key names). reserved_keys: the keys
 * the window keeps for itself (SDL key names, NULL-terminated; NULL: none), which no control
 * may be bound to (the devices take a control's key first, so the window would never see it).
 * Returns 0, or -1 with err naming the file, line, field, value and allowed range (for a
 * reserved key: the reserved keys). */
int input_mapping_load(const char *path, const char *const *reserved_keys, input_mapping *m,
                       file_error *err);

/* SDL_GameControllerAxis's names ("leftx", "lefty", "rightx", "righty", "lefttrigger",
 * "righttrigger"), as the mapping file and the input script name a gamepad's axes: the name of
 * axis (NULL out of range), and the axis of a name (-1: none). */
#define INPUT_GAMEPAD_AXES 6
const char *input_gamepad_axis_name(int axis);
int input_gamepad_axis_from_name(const char *name);
/* The keyboard section's name of an action ("collective_up"). */
const char *input_key_action_name(input_key_action a);

/* The mapping as the file's JSON text, with a trailing newline (calibration writes it). Returns
 * the length, or -1 if it does not fit in size. */
int input_mapping_format(const input_mapping *m, char *out, size_t size);

/* A raw axis value as the control's position (position mode): the collective (and the
 * throttle, a lever too) 0..1, the cyclic -1..1; trim_position is the cyclic's trim (used when
 * centre_is_trim). */
double input_axis_collective(const input_axis_map *a, double raw);
double input_axis_cyclic(const input_axis_map *a, double raw, double trim_position);
/* A rate-mode axis pair as a signed fraction of the full rate, -1..1 (raw of the raising axis,
 * raw of the lowering one, or NAN for none; triggers rest at -32768 under SDL 2). */
double input_axis_rate(const input_axis_map *a, double raw_up, double raw_down);

#endif
