/* script.c: the input script, read and played through SDL (see script.h). */
#include "input/script.h"

#include <SDL.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/files/json_doc.h"

void input_script_free(input_script *s)
{
    free(s->events);
    s->events = NULL;
    s->n = 0;
}

static int load_device(const json_doc *d, input_script *s)
{
    const json_t *dev;
    if (json_doc_get_object(d, d->root, "", "device", true, &dev) < 0) return -1;
    static const char *const keys[] = {"kind", "name", "axes", "buttons", NULL};
    if (json_doc_check_keys(d, dev, "device", keys)) return -1;
    char kind[16];
    if (json_doc_get_string(d, dev, "device", "kind", true, kind, sizeof kind) < 0) return -1;
    if (!strcmp(kind, "joystick"))
        s->device = INPUT_SCRIPT_JOYSTICK;
    else if (!strcmp(kind, "gamepad"))
        s->device = INPUT_SCRIPT_GAMEPAD;
    else if (!strcmp(kind, "none"))
        s->device = INPUT_SCRIPT_NONE;
    else
        return json_doc_error(d, "device.kind", "joystick, gamepad or none", "unknown kind");
    snprintf(s->name, sizeof s->name, "autorot script %s", kind);
    if (json_doc_get_string(d, dev, "device", "name", false, s->name, sizeof s->name) < 0)
        return -1;
    double axes = s->device == INPUT_SCRIPT_GAMEPAD ? 6 : 4, buttons = 4;
    const json_doc_range ar = {1, INPUT_JOYSTICK_AXES, NULL, true, NULL};
    const json_doc_range br = {0, 32, NULL, true, NULL};
    if (json_doc_get_number(d, dev, "device", "axes", &ar, false, &axes) < 0 ||
        json_doc_get_number(d, dev, "device", "buttons", &br, false, &buttons) < 0)
        return -1;
    if (s->device == INPUT_SCRIPT_GAMEPAD) {
        axes = 6; /* SDL's game controller: the mapping of a virtual pad has all six */
        buttons = 15;
    }
    s->axes = (int)axes;
    s->buttons = (int)buttons;
    return 0;
}

static int load_event(const json_doc *d, const input_script *s, const json_t *o, const char *path,
                      double t_prev, input_script_event *e)
{
    static const char *const keys[] = {"t_s",  "axis",   "value", "ramp_s", "key",
                                       "down", "button", "plug",  "unplug", NULL};
    if (!json_is_object(o)) return json_doc_error(d, path, "an object", "not an event");
    if (json_doc_check_keys(d, o, path, keys)) return -1;
    memset(e, 0, sizeof *e);
    e->line = json_doc_line(d, path);
    const json_doc_range tr = {0.0, 86400.0, "s", false, "the window's clock"};
    if (json_doc_get_number(d, o, path, "t_s", &tr, true, &e->t_s) < 0) return -1;
    if (e->t_s < t_prev) {
        char p[JSON_DOC_PATH_MAX], allowed[64];
        json_doc_path(p, sizeof p, path, "t_s");
        snprintf(allowed, sizeof allowed, "at least %g s (the event before)", t_prev);
        return json_doc_error(d, p, allowed, "events must be in time order");
    }
    /* plug and unplug are flags whose one value is true (a 1 or a null used to be read as
     * no flag, and the event as one that does nothing). */
    static const char *const flags[] = {"plug", "unplug"};
    for (int i = 0; i < 2; i++) {
        const json_t *v = json_object_get(o, flags[i]);
        if (v && !json_is_true(v)) {
            char p[JSON_DOC_PATH_MAX];
            json_doc_path(p, sizeof p, path, flags[i]);
            return json_doc_error(d, p, "true", "is %s: the event's only value is true",
                                  json_doc_type_name(v));
        }
    }
    const bool has_axis = json_object_get(o, "axis") != NULL,
               has_key = json_object_get(o, "key") != NULL,
               has_button = json_object_get(o, "button") != NULL,
               plug = json_is_true(json_object_get(o, "plug")),
               unplug = json_is_true(json_object_get(o, "unplug"));
    if (has_axis + has_key + has_button + plug + unplug != 1)
        return json_doc_error(d, path, "one of axis, key, button, plug or unplug",
                              "an event does one thing");
    if ((plug || unplug || has_axis || has_button) && s->device == INPUT_SCRIPT_NONE)
        return json_doc_error(d, path, "keys only (the device kind is none)",
                              "the script has no device");
    if (plug || unplug) {
        e->kind = plug ? INPUT_SCRIPT_PLUG : INPUT_SCRIPT_UNPLUG;
        return 0;
    }
    if (has_axis) {
        e->kind = INPUT_SCRIPT_AXIS;
        char ap[JSON_DOC_PATH_MAX];
        json_doc_path(ap, sizeof ap, path, "axis");
        const json_t *a = json_object_get(o, "axis");
        if (s->device == INPUT_SCRIPT_GAMEPAD) {
            e->axis = input_gamepad_axis_from_name(json_string_value(a));
            if (e->axis < 0)
                return json_doc_error(d, ap,
                                      "leftx, lefty, rightx, righty, lefttrigger or "
                                      "righttrigger",
                                      "not a gamepad axis");
        } else {
            const json_doc_range r = {0, s->axes - 1, NULL, true, "the device's axes"};
            double x;
            if (json_doc_check_number(d, a, ap, &r, &x)) return -1;
            e->axis = (int)x;
        }
        const bool trigger = s->device == INPUT_SCRIPT_GAMEPAD && e->axis >= 4;
        const json_doc_range vr = {trigger ? 0.0 : -1.0, 1.0, NULL, false,
                                   trigger ? "released to pulled" : "of the travel"};
        if (json_doc_get_number(d, o, path, "value", &vr, true, &e->value) < 0) return -1;
        const json_doc_range rr = {0.0, 600.0, "s", false, NULL};
        if (json_doc_get_number(d, o, path, "ramp_s", &rr, false, &e->ramp_s) < 0) return -1;
        return 0;
    }
    e->press = -1;
    const json_t *down = json_object_get(o, "down");
    if (down) {
        if (!json_is_boolean(down)) {
            char p[JSON_DOC_PATH_MAX];
            json_doc_path(p, sizeof p, path, "down");
            return json_doc_error(d, p, "true or false", "not a boolean");
        }
        e->press = json_is_true(down) ? 1 : 0;
    }
    if (has_key) {
        e->kind = INPUT_SCRIPT_KEY;
        char kp[JSON_DOC_PATH_MAX];
        json_doc_path(kp, sizeof kp, path, "key");
        const char *k = json_string_value(json_object_get(o, "key"));
        if (!k || strlen(k) >= sizeof e->key || SDL_GetKeyFromName(k) == SDLK_UNKNOWN)
            return json_doc_error(d, kp, "an SDL key name, e.g. \"F\", \"PageUp\", \"Return\"",
                                  "not a key name");
        snprintf(e->key, sizeof e->key, "%s", k);
        return 0;
    }
    e->kind = INPUT_SCRIPT_BUTTON;
    if (s->buttons == 0) { /* device.buttons 0: the range would read "0 to -1" */
        char bp[JSON_DOC_PATH_MAX];
        json_doc_path(bp, sizeof bp, path, "button");
        return json_doc_error(d, bp, "no button event (device.buttons is 0)",
                              "the device has no buttons");
    }
    const json_doc_range br = {0, s->buttons - 1, NULL, true, "the device's buttons"};
    double b;
    if (json_doc_get_number(d, o, path, "button", &br, true, &b) < 0) return -1;
    e->button = (int)b;
    return 0;
}

int input_script_load(const char *path, input_script *s, file_error *err)
{
    memset(s, 0, sizeof *s);
    snprintf(s->path, sizeof s->path, "%s", path);
    file_error_clear(err);
    char *text = NULL;
    size_t len = 0;
    if (json_doc_read_file(path, &text, &len, err)) return -1;
    json_doc d;
    int rc = json_doc_parse(&d, path, text, len, err);
    if (rc) {
        free(text);
        return -1;
    }
    static const char *const top[] = {"format", "format_version", "device",
                                      "events", "notes",          NULL};
    const json_t *ev = NULL;
    rc = json_doc_check_format(&d, INPUT_SCRIPT_FORMAT, INPUT_SCRIPT_VERSION) ||
                 json_doc_check_keys(&d, d.root, "", top) || load_device(&d, s) ||
                 json_doc_get_array(&d, d.root, "", "events", true, &ev) < 0
             ? -1
             : 0;
    if (!rc) {
        const size_t n = json_array_size(ev);
        if (n > 100000) {
            rc = json_doc_error(&d, "events", "at most 100000 events", "too many events");
        } else {
            s->events = calloc(n ? n : 1, sizeof *s->events);
            if (!s->events) rc = file_error_set(err, path, 0, NULL, NULL, NULL, "out of memory");
        }
        double t_prev = 0.0;
        for (size_t i = 0; !rc && i < n; i++) {
            char p[JSON_DOC_PATH_MAX];
            json_doc_index_path(p, sizeof p, "events", i);
            if (load_event(&d, s, json_array_get(ev, i), p, t_prev, &s->events[i]))
                rc = -1;
            else
                t_prev = s->events[s->n++].t_s;
        }
    }
    json_doc_free(&d);
    free(text);
    if (rc) input_script_free(s);
    return rc;
}

/* ---- The player ---------------------------------------------------------------------------- */

typedef struct ramp {
    bool on;
    double t0, t1, from, to;
} ramp;

struct input_script_player {
    const input_script *s;
    int next;
    int device_index; /* the virtual device's, -1 when unplugged */
    SDL_Joystick *joy;
    double axis[INPUT_JOYSTICK_AXES]; /* the values set, -1..1 (triggers 0..1) */
    ramp ramps[INPUT_JOYSTICK_AXES];
    char release_key[INPUT_NAME_MAX]; /* a press's release, due next frame */
    int release_button;
};

/* The virtual joystick's raw value of a script value. */
static Sint16 raw_value(const input_script_player *p, int axis, double v)
{
    /* SDL's axes run from -32768 to 32767: -1 and 1 are the two ends. */
    double r = p->s->device == INPUT_SCRIPT_GAMEPAD && axis >= 4 ? v * 65535.0 - 32768.0
               : v < 0.0                                         ? v * 32768.0
                                                                 : v * 32767.0;
    r = fmin(fmax(r, -32768.0), 32767.0);
    return (Sint16)lround(r);
}

static int attach(input_script_player *p, char *msg, size_t msg_size)
{
    SDL_VirtualJoystickDesc d;
    SDL_zero(d);
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = p->s->device == INPUT_SCRIPT_GAMEPAD ? SDL_JOYSTICK_TYPE_GAMECONTROLLER
                                                  : SDL_JOYSTICK_TYPE_FLIGHT_STICK;
    d.naxes = (Uint16)p->s->axes;
    d.nbuttons = (Uint16)p->s->buttons;
    d.name = p->s->name;
    p->device_index = SDL_JoystickAttachVirtualEx(&d);
    if (p->device_index < 0) {
        snprintf(msg, msg_size, "cannot attach a virtual %s: %s", d.name, SDL_GetError());
        return -1;
    }
    /* The player's own handle sets the axes; the window opens the device itself, as it would a
     * real one. */
    p->joy = SDL_JoystickOpen(p->device_index);
    if (!p->joy) {
        snprintf(msg, msg_size, "cannot open the virtual %s: %s", d.name, SDL_GetError());
        SDL_JoystickDetachVirtual(p->device_index);
        p->device_index = -1;
        return -1;
    }
    for (int a = 0; a < p->s->axes; a++) {
        /* A gamepad's triggers rest released; everything else where the script left it. */
        SDL_JoystickSetVirtualAxis(p->joy, a, raw_value(p, a, p->axis[a]));
    }
    return 0;
}

static void detach(input_script_player *p)
{
    if (p->joy) SDL_JoystickClose(p->joy);
    p->joy = NULL;
    if (p->device_index >= 0) {
        /* The virtual device's index may have moved since it was attached. */
        for (int i = 0; i < SDL_NumJoysticks(); i++)
            if (SDL_JoystickIsVirtual(i) && !strcmp(SDL_JoystickNameForIndex(i), p->s->name)) {
                SDL_JoystickDetachVirtual(i);
                break;
            }
    }
    p->device_index = -1;
}

input_script_player *input_script_player_create(const input_script *s, char *msg, size_t msg_size)
{
    input_script_player *p = calloc(1, sizeof *p);
    if (!p) {
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    p->s = s;
    p->device_index = -1;
    p->release_button = -1;
    if (s->device != INPUT_SCRIPT_NONE && attach(p, msg, msg_size)) {
        free(p);
        return NULL;
    }
    return p;
}

void input_script_player_destroy(input_script_player *p)
{
    if (!p) return;
    detach(p);
    free(p);
}

static void push_key(const char *name, bool down)
{
    SDL_Event e;
    SDL_zero(e);
    e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
    e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
    e.key.keysym.sym = SDL_GetKeyFromName(name);
    e.key.keysym.scancode = SDL_GetScancodeFromKey(e.key.keysym.sym);
    e.key.timestamp = SDL_GetTicks();
    SDL_PushEvent(&e);
}

static void push_button(input_script_player *p, int button, bool down)
{
    if (!p->joy) return;
    SDL_JoystickSetVirtualButton(p->joy, button, down ? SDL_PRESSED : SDL_RELEASED);
}

static void set_axis(input_script_player *p, int axis, double v)
{
    p->axis[axis] = v;
    if (p->joy) SDL_JoystickSetVirtualAxis(p->joy, axis, raw_value(p, axis, v));
}

int input_script_player_play(input_script_player *p, double clock_s)
{
    /* Last frame's presses end now. */
    if (p->release_key[0]) {
        push_key(p->release_key, false);
        p->release_key[0] = '\0';
    }
    if (p->release_button >= 0) {
        push_button(p, p->release_button, false);
        p->release_button = -1;
    }
    for (int a = 0; a < INPUT_JOYSTICK_AXES; a++) {
        ramp *r = &p->ramps[a];
        if (!r->on) continue;
        const double f = r->t1 > r->t0 ? fmin((clock_s - r->t0) / (r->t1 - r->t0), 1.0) : 1.0;
        set_axis(p, a, r->from + f * (r->to - r->from));
        if (f >= 1.0) r->on = false;
    }
    int started = 0;
    while (p->next < p->s->n && p->s->events[p->next].t_s <= clock_s + 1e-9) {
        const input_script_event *e = &p->s->events[p->next++];
        started++;
        switch (e->kind) {
        case INPUT_SCRIPT_AXIS:
            if (e->ramp_s > 0.0)
                p->ramps[e->axis] =
                    (ramp){true, e->t_s, e->t_s + e->ramp_s, p->axis[e->axis], e->value};
            else {
                p->ramps[e->axis].on = false;
                set_axis(p, e->axis, e->value);
            }
            break;
        case INPUT_SCRIPT_KEY:
            if (p->release_key[0]) push_key(p->release_key, false);
            push_key(e->key, e->press != 0);
            if (e->press < 0) snprintf(p->release_key, sizeof p->release_key, "%s", e->key);
            break;
        case INPUT_SCRIPT_BUTTON:
            push_button(p, e->button, e->press != 0);
            if (e->press < 0) p->release_button = e->button;
            break;
        case INPUT_SCRIPT_UNPLUG:
            detach(p);
            break;
        case INPUT_SCRIPT_PLUG:
            if (p->device_index < 0) {
                char msg[128];
                (void)attach(p, msg, sizeof msg);
            }
            break;
        }
    }
    return started;
}

bool input_script_player_done(const input_script_player *p)
{
    for (int a = 0; a < INPUT_JOYSTICK_AXES; a++)
        if (p->ramps[a].on) return false;
    return p->next >= p->s->n && !p->release_key[0] && p->release_button < 0;
}
