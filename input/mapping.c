/* mapping.c: the input mapping's defaults, its axis curves and its file's text (see mapping.h;
 * reading the file needs SDL's key names: mapping_file.c). No SDL here. */
#include "input/mapping.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* SDL_GameControllerAxis's names, in its order (SDL_gamecontroller.h): the files name a
 * gamepad's axes as SDL_GameControllerGetStringForAxis does. */
static const char *const gamepad_axes[INPUT_GAMEPAD_AXES] = {
    "leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};

static const char *const key_action_names[INPUT_KEY_ACTIONS] = {
    "collective_up", "collective_down", "cyclic_forward", "cyclic_aft",
    "cyclic_centre", "throttle_open",   "throttle_close"};


const char *input_gamepad_axis_name(int axis)
{
    return axis >= 0 && axis < INPUT_GAMEPAD_AXES ? gamepad_axes[axis] : NULL;
}

int input_gamepad_axis_from_name(const char *name)
{
    for (int i = 0; name && i < INPUT_GAMEPAD_AXES; i++)
        if (!strcmp(name, gamepad_axes[i])) return i;
    return -1;
}

const char *input_key_action_name(input_key_action a)
{
    return a >= 0 && a < INPUT_KEY_ACTIONS ? key_action_names[a] : "";
}

static void axis_position(input_axis_map *a, int axis, bool invert, double dz, double curve,
                          bool trim)
{
    *a = (input_axis_map){.mode = INPUT_AXIS_POSITION,
                          .axis = axis,
                          .axis_down = -1,
                          .invert = invert,
                          .dead_zone = dz,
                          .curve = curve,
                          .centre_is_trim = trim,
                          .raw_min = INPUT_AXIS_MIN,
                          .raw_centre = 0.0,
                          .raw_max = INPUT_AXIS_MAX,
                          .rate_travel_per_s = 0.5};
}

void input_mapping_default(input_mapping *m)
{
    memset(m, 0, sizeof *m);
    snprintf(m->path, sizeof m->path, "built-in");
    axis_position(&m->joystick.collective, 2, true, 0.03, 1.0, false);
    axis_position(&m->joystick.cyclic, 1, false, 0.05, 1.5, true);
    m->gamepad.collective = (input_axis_map){.mode = INPUT_AXIS_RATE,
                                             .axis = 5, /* righttrigger */
                                             .axis_down = 4,
                                             .dead_zone = 0.05,
                                             .curve = 1.0,
                                             .raw_min = 0.0,
                                             .raw_centre = 0.0,
                                             .raw_max = INPUT_AXIS_MAX,
                                             .rate_travel_per_s = 0.5};
    axis_position(&m->gamepad.cyclic, 1, false, 0.10, 1.5, true); /* lefty */
    /* The throttle on keys only: most sticks and pads have no spare lever. */
    m->joystick.throttle = m->gamepad.throttle =
        (input_axis_map){.mode = INPUT_AXIS_NONE, .axis = -1, .axis_down = -1};
    input_keyboard_map *k = &m->keyboard;
    static const char *const keys[INPUT_KEY_ACTIONS][2] = {
        {"PageUp", "W"}, {"PageDown", "S"}, {"Up", ""},     {"Down", ""},
        {"Home", ""},    {"Insert", "T"},   {"Delete", "Y"}};
    for (int a = 0; a < INPUT_KEY_ACTIONS; a++)
        for (int i = 0; i < 2; i++) snprintf(k->keys[a][i], INPUT_NAME_MAX, "%s", keys[a][i]);
    k->collective_rate_travel_per_s = 0.5;
    k->cyclic_rate_travel_per_s = 0.5;
    k->throttle_rate_travel_per_s = 1.0;
}

/* ---- The curves ---------------------------------------------------------------------------- */

static double clamp(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

double input_axis_collective(const input_axis_map *a, double raw)
{
    double t = clamp((raw - a->raw_min) / (a->raw_max - a->raw_min), 0.0, 1.0);
    if (a->invert) t = 1.0 - t;
    /* The dead zone at the idle end only: the bottom of the lever's travel is full down. */
    t = t <= a->dead_zone ? 0.0 : (t - a->dead_zone) / (1.0 - a->dead_zone);
    return a->curve != 1.0 ? pow(t, a->curve) : t;
}

/* The centred part: -1..1 about raw_centre, dead zone, curve. */
static double centred(const input_axis_map *a, double raw)
{
    double s = raw >= a->raw_centre ? (raw - a->raw_centre) / (a->raw_max - a->raw_centre)
                                    : (raw - a->raw_centre) / (a->raw_centre - a->raw_min);
    s = clamp(s, -1.0, 1.0);
    if (a->invert) s = -s;
    const double m = fabs(s);
    double v = m <= a->dead_zone ? 0.0 : (m - a->dead_zone) / (1.0 - a->dead_zone);
    if (a->curve != 1.0) v = pow(v, a->curve);
    return s < 0.0 ? -v : v;
}

double input_axis_cyclic(const input_axis_map *a, double raw, double trim_position)
{
    const double s = centred(a, raw);
    if (!a->centre_is_trim) return s;
    const double t = clamp(trim_position, -1.0, 1.0);
    return s >= 0.0 ? t + s * (1.0 - t) : t + s * (1.0 + t);
}

/* How far a trigger-like axis is pressed, 0..1, past its dead zone. */
static double pressed(const input_axis_map *a, double raw)
{
    const double t = clamp((raw - a->raw_min) / (a->raw_max - a->raw_min), 0.0, 1.0);
    return t <= a->dead_zone ? 0.0 : (t - a->dead_zone) / (1.0 - a->dead_zone);
}

double input_axis_rate(const input_axis_map *a, double raw_up, double raw_down)
{
    if (a->axis_down < 0) return isnan(raw_up) ? 0.0 : centred(a, raw_up);
    const double up = isnan(raw_up) ? 0.0 : pressed(a, raw_up);
    const double down = isnan(raw_down) ? 0.0 : pressed(a, raw_down);
    return clamp(up - down, -1.0, 1.0);
}

/* ---- Writing ------------------------------------------------------------------------------- */

typedef struct out_buf {
    char *p;
    size_t size, len;
    bool overflow;
} out_buf;

static void put(out_buf *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(out_buf *o, const char *fmt, ...)
{
    if (o->overflow) return;
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(o->p + o->len, o->size - o->len, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= o->size - o->len)
        o->overflow = true;
    else
        o->len += (size_t)n;
}

static void put_axis_name(out_buf *o, int axis, bool gamepad)
{
    if (gamepad)
        put(o, "\"%s\"", input_gamepad_axis_name(axis) ? input_gamepad_axis_name(axis) : "leftx");
    else
        put(o, "%d", axis);
}

static void put_control(out_buf *o, const char *name, const input_axis_map *a, bool gamepad,
                        bool collective, bool last)
{
    put(o, "    \"%s\": {", name);
    if (a->mode == INPUT_AXIS_NONE) {
        put(o, "\"mode\": \"none\"}%s\n", last ? "" : ",");
        return;
    }
    if (a->mode == INPUT_AXIS_POSITION) {
        put(o, "\"mode\": \"position\", \"axis\": ");
        put_axis_name(o, a->axis, gamepad);
        put(o, ", \"invert\": %s, \"%s\": %.3f, \"curve_exponent\": %.2f,\n",
            a->invert ? "true" : "false",
            collective ? "idle_dead_zone_fraction" : "centre_dead_zone_fraction", a->dead_zone,
            a->curve);
        if (collective)
            put(o, "      \"raw_min\": %.0f, \"raw_max\": %.0f}", a->raw_min, a->raw_max);
        else
            put(o,
                "      \"centre_is_trim\": %s, \"raw_min\": %.0f, \"raw_centre\": %.0f, "
                "\"raw_max\": %.0f}",
                a->centre_is_trim ? "true" : "false", a->raw_min, a->raw_centre, a->raw_max);
    } else {
        put(o, "\"mode\": \"rate\", ");
        if (a->axis_down >= 0) {
            put(o, "\"axis_up\": ");
            put_axis_name(o, a->axis, gamepad);
            put(o, ", \"axis_down\": ");
            put_axis_name(o, a->axis_down, gamepad);
        } else {
            put(o, "\"axis\": ");
            put_axis_name(o, a->axis, gamepad);
            put(o, ", \"invert\": %s", a->invert ? "true" : "false");
        }
        put(o,
            ",\n      \"dead_zone_fraction\": %.3f, \"rate_travel_per_s\": %.3f, \"raw_min\": "
            "%.0f, \"raw_max\": %.0f}",
            a->dead_zone, a->rate_travel_per_s, a->raw_min, a->raw_max);
    }
    put(o, "%s\n", last ? "" : ",");
}

static void put_device(out_buf *o, const char *name, const input_device_map *d, bool gamepad)
{
    put(o, "  \"%s\": {\n    \"device_name\": \"", name);
    for (const char *c = d->device_name; *c; c++) {
        if (*c == '"' || *c == '\\')
            put(o, "\\%c", *c);
        else if ((unsigned char)*c < 0x20)
            put(o, "\\u%04x", (unsigned char)*c);
        else
            put(o, "%c", *c);
    }
    put(o, "\",\n");
    put_control(o, "collective", &d->collective, gamepad, true, false);
    put_control(o, "cyclic", &d->cyclic, gamepad, false, false);
    put_control(o, "throttle", &d->throttle, gamepad, true, true);
    put(o, "  },\n");
}

int input_mapping_format(const input_mapping *m, char *out, size_t size)
{
    out_buf o = {.p = out, .size = size};
    if (size) out[0] = '\0';
    put(&o, "{\n  \"format\": \"%s\",\n  \"format_version\": %d,\n", INPUT_MAPPING_FORMAT,
        INPUT_MAPPING_VERSION);
    put_device(&o, "joystick", &m->joystick, false);
    put_device(&o, "gamepad", &m->gamepad, true);
    put(&o, "  \"keyboard\": {\n");
    for (int a = 0; a < INPUT_KEY_ACTIONS; a++) {
        put(&o, "    \"%s\": [", key_action_names[a]);
        for (int i = 0; i < INPUT_KEYS_MAX && m->keyboard.keys[a][i][0]; i++)
            put(&o, "%s\"%s\"", i ? ", " : "", m->keyboard.keys[a][i]);
        put(&o, "],\n");
    }
    put(&o,
        "    \"collective_rate_travel_per_s\": %.3f,\n    \"cyclic_rate_travel_per_s\": %.3f,\n"
        "    \"throttle_rate_travel_per_s\": %.3f\n",
        m->keyboard.collective_rate_travel_per_s, m->keyboard.cyclic_rate_travel_per_s,
        m->keyboard.throttle_rate_travel_per_s);
    put(&o, "  }\n}\n");
    return o.overflow ? -1 : (int)o.len;
}
