/* devices.c: SDL joysticks, game controllers and keys into the controls (see devices.h). */
#include "input/devices.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input/controls.h"

struct input_devices {
    input_devices_def def;
    input_mapping map;
    input_controls *ic;
    input_device_state state;
    bool is_gamepad;
    SDL_GameController *gc;
    SDL_Joystick *joy;
    SDL_JoystickID instance;
    SDL_JoystickGUID guid; /* of the device opened first: plugged back, it is opened again */
    bool have_guid;
    char name[192];
    int opened, unplugs;
    const input_device_map *dm;
    int n_axes;
    double initial[INPUT_JOYSTICK_AXES], raw[INPUT_JOYSTICK_AXES];
    bool moved[INPUT_JOYSTICK_AXES];
    SDL_Keycode keys[INPUT_KEY_ACTIONS][INPUT_KEYS_MAX];
    bool held[INPUT_KEY_ACTIONS][INPUT_KEYS_MAX];
};

input_devices *input_devices_create(const input_devices_def *def, input_controls *ic, char *msg,
                                    size_t msg_size)
{
    input_devices *d = calloc(1, sizeof *d);
    if (!d) {
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    d->def = *def;
    d->map = *def->mapping;
    d->ic = ic;
    snprintf(d->name, sizeof d->name, "keyboard");
    for (int a = 0; a < INPUT_KEY_ACTIONS; a++)
        for (int i = 0; i < INPUT_KEYS_MAX; i++)
            d->keys[a][i] =
                d->map.keyboard.keys[a][i][0] ? SDL_GetKeyFromName(d->map.keyboard.keys[a][i]) : 0;
    return d;
}

static void close_device(input_devices *d)
{
    if (d->gc)
        SDL_GameControllerClose(d->gc);
    else if (d->joy)
        SDL_JoystickClose(d->joy);
    d->gc = NULL;
    d->joy = NULL;
}

void input_devices_destroy(input_devices *d)
{
    if (!d) return;
    close_device(d);
    free(d);
}

/* Case-insensitive substring: the mapping's device_name picks a device. */
static bool name_matches(const char *name, const char *want)
{
    if (!want[0]) return true;
    if (!name) return false;
    const size_t n = strlen(name), k = strlen(want);
    for (size_t i = 0; i + k <= n; i++) {
        size_t j = 0;
        while (j < k && tolower((unsigned char)name[i + j]) == tolower((unsigned char)want[j])) j++;
        if (j == k) return true;
    }
    return false;
}

/* The how-manieth device of its kind index is (gamepads counted among gamepads). */
static int kind_ordinal(int index, bool gamepad)
{
    int k = 0;
    for (int i = 0; i < index; i++)
        if (!gamepad || SDL_IsGameController(i)) k++;
    return k;
}

static void attach_controls(input_devices *d)
{
    const input_axis_map *m[INPUT_CONTROLS] = {&d->dm->collective, &d->dm->cyclic,
                                               &d->dm->throttle};
    for (int c = 0; c < INPUT_CONTROLS; c++) {
        if (m[c]->mode == INPUT_AXIS_NONE) continue;
        input_controls_attach(d->ic, (input_control_id)c, m[c]->mode == INPUT_AXIS_RATE,
                              m[c]->rate_travel_per_s);
    }
}

static void open_device(input_devices *d, int index)
{
    const bool pad = d->def.choice == INPUT_CHOICE_GAMEPAD ||
                     (d->def.choice == INPUT_CHOICE_AUTO && SDL_IsGameController(index));
    if (d->def.choice == INPUT_CHOICE_GAMEPAD && !SDL_IsGameController(index)) return;
    const input_device_map *dm = pad ? &d->map.gamepad : &d->map.joystick;
    if (!name_matches(SDL_JoystickNameForIndex(index), dm->device_name)) return;
    const SDL_JoystickGUID guid = SDL_JoystickGetDeviceGUID(index);
    if (d->have_guid) {
        /* Plugged back: the same device only. */
        if (memcmp(&guid, &d->guid, sizeof guid) != 0) return;
    } else if (d->def.choice != INPUT_CHOICE_AUTO && kind_ordinal(index, pad) != d->def.index) {
        return;
    }
    if (pad) {
        d->gc = SDL_GameControllerOpen(index);
        d->joy = d->gc ? SDL_GameControllerGetJoystick(d->gc) : NULL;
    } else {
        d->joy = SDL_JoystickOpen(index);
    }
    if (!d->joy) {
        close_device(d);
        return;
    }
    d->is_gamepad = pad;
    d->dm = dm;
    d->instance = SDL_JoystickInstanceID(d->joy);
    d->guid = guid;
    d->have_guid = true;
    d->state = INPUT_DEVICE_OPEN;
    d->opened++;
    snprintf(d->name, sizeof d->name, "%s %d: %s", pad ? "gamepad" : "joystick",
             kind_ordinal(index, pad), SDL_JoystickNameForIndex(index));
    /* Where each axis is now: motion is measured from here (SDL's initial state where the driver
     * knows it; a never-moved axis may read 0 either way). */
    d->n_axes = pad ? SDL_CONTROLLER_AXIS_MAX : SDL_JoystickNumAxes(d->joy);
    if (d->n_axes > INPUT_JOYSTICK_AXES) d->n_axes = INPUT_JOYSTICK_AXES;
    for (int a = 0; a < d->n_axes; a++) {
        Sint16 v = 0;
        if (pad)
            v = SDL_GameControllerGetAxis(d->gc, (SDL_GameControllerAxis)a);
        else if (!SDL_JoystickGetAxisInitialState(d->joy, a, &v))
            v = SDL_JoystickGetAxis(d->joy, a);
        d->initial[a] = d->raw[a] = v;
        d->moved[a] = false;
    }
    attach_controls(d);
}

static void axis_moved(input_devices *d, int axis, double raw)
{
    if (axis < 0 || axis >= d->n_axes) return;
    d->raw[axis] = raw;
    if (!d->moved[axis]) {
        if (fabs(raw - d->initial[axis]) <= INPUT_MOTION_FRACTION * 65535.0) return;
        d->moved[axis] = true;
    }
    const input_axis_map *m[INPUT_CONTROLS] = {&d->dm->collective, &d->dm->cyclic,
                                               &d->dm->throttle};
    for (int c = 0; c < INPUT_CONTROLS; c++) {
        const input_axis_map *a = m[c];
        const input_control_id id = (input_control_id)c;
        if (a->mode == INPUT_AXIS_POSITION && a->axis == axis) {
            input_controls_moved(d->ic, id);
            const double pos = c != INPUT_CYCLIC
                                   ? input_axis_collective(a, raw) /* the levers */
                                   : input_axis_cyclic(a, raw, d->ic->c[INPUT_CYCLIC].trim);
            input_controls_device(d->ic, id, pos);
        } else if (a->mode == INPUT_AXIS_RATE && (a->axis == axis || a->axis_down == axis)) {
            const double up = d->moved[a->axis] ? d->raw[a->axis] : NAN;
            const double down =
                a->axis_down >= 0 && d->moved[a->axis_down] ? d->raw[a->axis_down] : NAN;
            input_controls_rate(d->ic, id, input_axis_rate(a, up, down));
        }
    }
}

static void update_keys(input_devices *d)
{
    const int up[INPUT_CONTROLS] = {INPUT_KEY_COLLECTIVE_UP, INPUT_KEY_CYCLIC_AFT,
                                    INPUT_KEY_THROTTLE_OPEN};
    const int down[INPUT_CONTROLS] = {INPUT_KEY_COLLECTIVE_DOWN, INPUT_KEY_CYCLIC_FORWARD,
                                      INPUT_KEY_THROTTLE_CLOSE};
    /* The throttle's key rate is the mapping's (input_controls_init gives it its default). */
    input_controls_set_key_rate(d->ic, INPUT_THROTTLE, d->map.keyboard.throttle_rate_travel_per_s);
    for (int c = 0; c < INPUT_CONTROLS; c++) {
        bool u = false, w = false;
        for (int i = 0; i < INPUT_KEYS_MAX; i++) {
            u |= d->held[up[c]][i];
            w |= d->held[down[c]][i];
        }
        input_controls_keys(d->ic, (input_control_id)c, (u ? 1 : 0) - (w ? 1 : 0));
    }
}

static bool key_event(input_devices *d, const SDL_KeyboardEvent *k)
{
    const bool down = k->type == SDL_KEYDOWN;
    bool mine = false;
    for (int a = 0; a < INPUT_KEY_ACTIONS; a++)
        for (int i = 0; i < INPUT_KEYS_MAX; i++) {
            if (!d->keys[a][i] || d->keys[a][i] != k->keysym.sym) continue;
            mine = true;
            if (k->repeat) continue;
            if (a == INPUT_KEY_CYCLIC_CENTRE) {
                if (down) input_controls_centre(d->ic, INPUT_CYCLIC);
                continue;
            }
            d->held[a][i] = down;
        }
    if (mine) update_keys(d);
    return mine;
}

bool input_devices_event(input_devices *d, const SDL_Event *e)
{
    switch (e->type) {
    case SDL_JOYDEVICEADDED:
        if (d->state != INPUT_DEVICE_OPEN && d->def.choice != INPUT_CHOICE_KEYBOARD)
            open_device(d, e->jdevice.which);
        return true;
    case SDL_CONTROLLERDEVICEADDED:
    case SDL_CONTROLLERDEVICEREMOVED:
    case SDL_CONTROLLERDEVICEREMAPPED:
        return true; /* the joystick events decide */
    case SDL_JOYDEVICEREMOVED:
        if (d->state == INPUT_DEVICE_OPEN && e->jdevice.which == d->instance) {
            close_device(d);
            d->state = INPUT_DEVICE_UNPLUGGED;
            d->unplugs++;
            for (int c = 0; c < INPUT_CONTROLS; c++)
                input_controls_detach(d->ic, (input_control_id)c);
        }
        return true;
    case SDL_JOYAXISMOTION:
        if (d->state == INPUT_DEVICE_OPEN && !d->is_gamepad && e->jaxis.which == d->instance)
            axis_moved(d, e->jaxis.axis, e->jaxis.value);
        return true;
    case SDL_CONTROLLERAXISMOTION:
        if (d->state == INPUT_DEVICE_OPEN && d->is_gamepad && e->caxis.which == d->instance)
            axis_moved(d, e->caxis.axis, e->caxis.value);
        return true;
    case SDL_KEYDOWN:
    case SDL_KEYUP:
        return key_event(d, &e->key);
    default:
        return false;
    }
}

void input_devices_reset_controls(input_devices *d)
{
    if (d->state != INPUT_DEVICE_OPEN) {
        update_keys(d);
        return;
    }
    attach_controls(d);
    /* Axes that moved before are known: offer their positions for pick-up. */
    for (int a = 0; a < d->n_axes; a++)
        if (d->moved[a]) axis_moved(d, a, d->raw[a]);
    update_keys(d);
}

void input_devices_release_keys(input_devices *d)
{
    memset(d->held, 0, sizeof d->held);
    update_keys(d);
}

input_device_state input_devices_state(const input_devices *d)
{
    return d->state;
}
const char *input_devices_name(const input_devices *d)
{
    return d->name;
}
bool input_devices_is_gamepad(const input_devices *d)
{
    return d->is_gamepad;
}
int input_devices_opened(const input_devices *d)
{
    return d->opened;
}
int input_devices_unplugs(const input_devices *d)
{
    return d->unplugs;
}
int input_devices_axis_count(const input_devices *d)
{
    return d->state == INPUT_DEVICE_OPEN ? d->n_axes : 0;
}
int input_devices_axis_raw(const input_devices *d, int i)
{
    return i >= 0 && i < d->n_axes ? (int)d->raw[i] : 0;
}
const char *input_devices_key_name(const input_devices *d, input_key_action a)
{
    return d->map.keyboard.keys[a][0];
}
