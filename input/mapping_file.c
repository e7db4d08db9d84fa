/* mapping_file.c: the input mapping file read and checked (see mapping.h): SDL's key names
 * resolve the keyboard's keys (SDL_GetKeyFromName, which needs no SDL_Init). */
#include <SDL.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input/mapping.h"
#include "sim/files/json_doc.h"

/* ---- The file ------------------------------------------------------------------------------ */

/* An axis given by index (joystick) or by name (gamepad). Returns 1, 0 if absent, -1. */
static int get_axis(const json_doc *d, const json_t *obj, const char *path, const char *key,
                    bool gamepad, bool required, int *out)
{
    char p[JSON_DOC_PATH_MAX];
    json_doc_path(p, sizeof p, path, key);
    const json_t *v = json_object_get(obj, key);
    if (!v) {
        if (!required) return 0;
        return json_doc_error(d, p,
                              gamepad ? "leftx, lefty, rightx, righty, lefttrigger or "
                                        "righttrigger"
                                      : "an axis index, 0 to 15",
                              "missing");
    }
    if (gamepad) {
        const int i = input_gamepad_axis_from_name(json_string_value(v));
        if (i >= 0) {
            *out = i;
            return 1;
        }
        return json_doc_error(d, p,
                              "leftx, lefty, rightx, righty, lefttrigger or righttrigger (SDL's "
                              "game controller axes)",
                              "not a gamepad axis");
    }
    const json_doc_range r = {0, INPUT_JOYSTICK_AXES - 1, NULL, true, "an axis index"};
    double x;
    if (json_doc_check_number(d, v, p, &r, &x)) return -1;
    *out = (int)x;
    return 1;
}

static int load_control(const json_doc *d, const json_t *sec, const char *sec_path,
                        const char *name, bool gamepad, bool collective, input_axis_map *a)
{
    const json_t *obj;
    const int found = json_doc_get_object(d, sec, sec_path, name, false, &obj);
    if (found <= 0) return found; /* absent: the default stays */
    char path[JSON_DOC_PATH_MAX];
    json_doc_path(path, sizeof path, sec_path, name);
    const char *dz_key = collective ? "idle_dead_zone_fraction" : "centre_dead_zone_fraction";
    static const char *const keys_lever[] = {
        "mode",           "axis",    "invert",  "idle_dead_zone_fraction",
        "curve_exponent", "raw_min", "raw_max", NULL};
    static const char *const keys_stick[] = {"mode",           "axis",
                                             "invert",         "centre_dead_zone_fraction",
                                             "curve_exponent", "centre_is_trim",
                                             "raw_min",        "raw_centre",
                                             "raw_max",        NULL};
    const char *const *keys_pos = collective ? keys_lever : keys_stick;
    const char *const keys_rate[] = {"mode",       "axis_up",
                                     "axis_down",  "axis",
                                     "invert",     "dead_zone_fraction",
                                     "raw_min",    "raw_max",
                                     "raw_centre", "rate_travel_per_s",
                                     NULL};
    const char *const keys_none[] = {"mode", NULL};
    char mode[16] = "";
    if (json_doc_get_string(d, obj, path, "mode", true, mode, sizeof mode) < 0) return -1;
    char mpath[JSON_DOC_PATH_MAX];
    json_doc_path(mpath, sizeof mpath, path, "mode");
    const input_axis_map keep = *a;
    if (!strcmp(mode, "none")) {
        if (json_doc_check_keys(d, obj, path, keys_none)) return -1;
        memset(a, 0, sizeof *a);
        a->mode = INPUT_AXIS_NONE;
        a->axis = a->axis_down = -1;
        return 1;
    }
    const json_doc_range frac = {0.0, 0.5, NULL, false, "of the travel"};
    const json_doc_range rawr = {INPUT_AXIS_MIN, INPUT_AXIS_MAX, NULL, true, "SDL's axis units"};
    if (!strcmp(mode, "position")) {
        if (json_doc_check_keys(d, obj, path, keys_pos)) return -1;
        a->mode = INPUT_AXIS_POSITION;
        a->axis_down = -1;
        if (keep.mode != INPUT_AXIS_POSITION) { /* the rate defaults do not fit */
            a->raw_min = INPUT_AXIS_MIN;
            a->raw_max = INPUT_AXIS_MAX;
            a->raw_centre = 0.0;
        }
        if (get_axis(d, obj, path, "axis", gamepad, true, &a->axis) < 0) return -1;
        if (json_doc_get_bool(d, obj, path, "invert", false, &a->invert) < 0) return -1;
        if (json_doc_get_number(d, obj, path, dz_key, &frac, false, &a->dead_zone) < 0) return -1;
        const json_doc_range cr = {1.0, 5.0, NULL, false, "1 is linear"};
        if (json_doc_get_number(d, obj, path, "curve_exponent", &cr, false, &a->curve) < 0)
            return -1;
        if (!collective &&
            json_doc_get_bool(d, obj, path, "centre_is_trim", false, &a->centre_is_trim) < 0)
            return -1;
    } else if (!strcmp(mode, "rate")) {
        if (json_doc_check_keys(d, obj, path, keys_rate)) return -1;
        a->mode = INPUT_AXIS_RATE;
        const bool has_up = json_object_get(obj, "axis_up") != NULL;
        if (has_up) {
            if (get_axis(d, obj, path, "axis_up", gamepad, true, &a->axis) < 0) return -1;
            a->axis_down = -1;
            if (get_axis(d, obj, path, "axis_down", gamepad, false, &a->axis_down) < 0) return -1;
        } else {
            if (get_axis(d, obj, path, "axis", gamepad, true, &a->axis) < 0) return -1;
            a->axis_down = -1;
        }
        if (json_doc_get_bool(d, obj, path, "invert", false, &a->invert) < 0) return -1;
        if (json_doc_get_number(d, obj, path, "dead_zone_fraction", &frac, false, &a->dead_zone) <
            0)
            return -1;
        const json_doc_range rr = {0.05, 5.0, "travel/s", false, NULL};
        if (json_doc_get_number(d, obj, path, "rate_travel_per_s", &rr, false,
                                &a->rate_travel_per_s) < 0)
            return -1;
        if (a->axis_down >= 0 && a->axis_down == a->axis) {
            char p[JSON_DOC_PATH_MAX];
            json_doc_path(p, sizeof p, path, "axis_down");
            return json_doc_error(d, p, "another axis than axis_up",
                                  "the same axis cannot raise and lower the control");
        }
    } else {
        return json_doc_error(d, mpath, "position, rate or none", "unknown mode");
    }
    if (json_doc_get_number(d, obj, path, "raw_min", &rawr, false, &a->raw_min) < 0 ||
        json_doc_get_number(d, obj, path, "raw_max", &rawr, false, &a->raw_max) < 0 ||
        json_doc_get_number(d, obj, path, "raw_centre", &rawr, false, &a->raw_centre) < 0)
        return -1;
    char p[JSON_DOC_PATH_MAX];
    json_doc_path(p, sizeof p, path, "raw_max");
    if (!(a->raw_max - a->raw_min >= 1000.0))
        return json_doc_error(d, p, "at least raw_min + 1000",
                              "the calibrated travel is too short (raw_min %.0f, raw_max %.0f)",
                              a->raw_min, a->raw_max);
    if (!collective && a->mode == INPUT_AXIS_POSITION &&
        !(a->raw_centre - a->raw_min >= 500.0 && a->raw_max - a->raw_centre >= 500.0)) {
        json_doc_path(p, sizeof p, path, "raw_centre");
        return json_doc_error(d, p, "at least 500 from raw_min and raw_max",
                              "the centre must lie inside the calibrated travel");
    }
    return 1;
}

static int load_device(const json_doc *d, const char *name, bool gamepad, input_device_map *dm)
{
    const json_t *sec;
    const int found = json_doc_get_object(d, d->root, "", name, false, &sec);
    if (found <= 0) return found;
    static const char *const keys[] = {"device_name", "collective", "cyclic", "throttle", NULL};
    if (json_doc_check_keys(d, sec, name, keys)) return -1;
    /* Any device of the kind when empty, so not json_doc_get_string (which wants text). */
    const json_t *dn = json_object_get(sec, "device_name");
    if (dn) {
        char p[JSON_DOC_PATH_MAX];
        json_doc_path(p, sizeof p, name, "device_name");
        const char *v = json_string_value(dn);
        if (!v || strlen(v) >= sizeof dm->device_name)
            return json_doc_error(d, p, "a string of at most 63 bytes (\"\": any device)",
                                  "not a device name");
        snprintf(dm->device_name, sizeof dm->device_name, "%s", v);
    }
    if (load_control(d, sec, name, "collective", gamepad, true, &dm->collective) < 0 ||
        load_control(d, sec, name, "cyclic", gamepad, false, &dm->cyclic) < 0 ||
        load_control(d, sec, name, "throttle", gamepad, true, &dm->throttle) < 0)
        return -1;
    /* A control mapped twice: the same axis drives two (the later one in the file's order of
     * collective, cyclic, throttle takes the blame). */
    static const char *const ctl[3] = {"collective", "cyclic", "throttle"};
    const input_axis_map *am[3] = {&dm->collective, &dm->cyclic, &dm->throttle};
    for (int b = 1; b < 3; b++)
        for (int a = 0; a < b; a++) {
            const input_axis_map *x = am[a], *y = am[b];
            const int xa[2] = {x->mode ? x->axis : -1, x->mode ? x->axis_down : -1};
            const int ya[2] = {y->mode ? y->axis : -1, y->mode ? y->axis_down : -1};
            for (int i = 0; i < 2; i++)
                for (int k = 0; k < 2; k++)
                    if (xa[i] >= 0 && xa[i] == ya[k]) {
                        char p[JSON_DOC_PATH_MAX], allowed[96];
                        snprintf(p, sizeof p, "%s.%s.%s", name, ctl[b],
                                 y->mode == INPUT_AXIS_RATE ? (k ? "axis_down" : "axis_up")
                                                            : "axis");
                        snprintf(allowed, sizeof allowed, "an axis the %s does not use", ctl[a]);
                        return json_doc_error(d, p, allowed,
                                              "the axis also drives the %s: a control mapped "
                                              "twice",
                                              ctl[a]);
                    }
        }
    return 1;
}

/* The reserved keys as the allowed-values text: "any key but Escape, Q, P, ...". */
static void reserved_text(const char *const *reserved, char *out, size_t size)
{
    size_t n = (size_t)snprintf(out, size, "any key but the window's own (");
    for (int i = 0; reserved[i] && n < size; i++)
        n += (size_t)snprintf(out + n, size - n, "%s%s", i ? ", " : "", reserved[i]);
    if (n < size) snprintf(out + n, size - n, ")");
}

static int load_keyboard(const json_doc *d, input_keyboard_map *k, const char *const *reserved)
{
    const json_t *sec;
    const int found = json_doc_get_object(d, d->root, "", "keyboard", false, &sec);
    if (found <= 0) return found;
    static const char *const keys[] = {"collective_up",
                                       "collective_down",
                                       "cyclic_forward",
                                       "cyclic_aft",
                                       "cyclic_centre",
                                       "throttle_open",
                                       "throttle_close",
                                       "collective_rate_travel_per_s",
                                       "cyclic_rate_travel_per_s",
                                       "throttle_rate_travel_per_s",
                                       NULL};
    if (json_doc_check_keys(d, sec, "keyboard", keys)) return -1;
    for (int a = 0; a < INPUT_KEY_ACTIONS; a++) {
        const json_t *arr;
        const int f = json_doc_get_array(d, sec, "keyboard", input_key_action_name(a), false, &arr);
        if (f < 0) return -1;
        if (f == 0) continue;
        char path[JSON_DOC_PATH_MAX];
        json_doc_path(path, sizeof path, "keyboard", input_key_action_name(a));
        if (json_array_size(arr) > INPUT_KEYS_MAX)
            return json_doc_error(d, path, "at most 4 keys", "too many keys");
        memset(k->keys[a], 0, sizeof k->keys[a]);
        for (size_t i = 0; i < json_array_size(arr); i++) {
            char ip[JSON_DOC_PATH_MAX];
            json_doc_index_path(ip, sizeof ip, path, i);
            const char *s = json_string_value(json_array_get(arr, i));
            if (!s || !*s || strlen(s) >= INPUT_NAME_MAX || SDL_GetKeyFromName(s) == SDLK_UNKNOWN)
                return json_doc_error(d, ip, "an SDL key name, e.g. \"PageUp\", \"W\", \"Up\"",
                                      "not a key name");
            for (int r = 0; reserved && reserved[r]; r++)
                if (SDL_GetKeyFromName(s) == SDL_GetKeyFromName(reserved[r])) {
                    char allowed[512];
                    reserved_text(reserved, allowed, sizeof allowed);
                    return json_doc_error(d, ip, allowed,
                                          "the window keeps %s for itself: bound to a control, "
                                          "it would be lost to the window",
                                          reserved[r]);
                }
            snprintf(k->keys[a][i], INPUT_NAME_MAX, "%s", s);
        }
    }
    /* A key for two actions. */
    for (int a = 0; a < INPUT_KEY_ACTIONS; a++)
        for (int i = 0; i < INPUT_KEYS_MAX && k->keys[a][i][0]; i++)
            for (int b = a; b < INPUT_KEY_ACTIONS; b++)
                for (int j = (b == a ? i + 1 : 0); j < INPUT_KEYS_MAX && k->keys[b][j][0]; j++)
                    if (SDL_GetKeyFromName(k->keys[a][i]) == SDL_GetKeyFromName(k->keys[b][j])) {
                        char path[JSON_DOC_PATH_MAX], ip[JSON_DOC_PATH_MAX];
                        json_doc_path(path, sizeof path, "keyboard", input_key_action_name(b));
                        json_doc_index_path(ip, sizeof ip, path, (size_t)j);
                        return json_doc_error(d, ip, "a key no other action uses",
                                              "the key also drives %s: a control mapped twice",
                                              input_key_action_name(a));
                    }
    const json_doc_range cr = {0.05, 5.0, "travel/s", false, NULL};
    const json_doc_range yr = {0.05, 5.0, "travel/s", false, NULL};
    if (json_doc_get_number(d, sec, "keyboard", "collective_rate_travel_per_s", &cr, false,
                            &k->collective_rate_travel_per_s) < 0 ||
        json_doc_get_number(d, sec, "keyboard", "cyclic_rate_travel_per_s", &yr, false,
                            &k->cyclic_rate_travel_per_s) < 0 ||
        json_doc_get_number(d, sec, "keyboard", "throttle_rate_travel_per_s", &yr, false,
                            &k->throttle_rate_travel_per_s) < 0)
        return -1;
    return 1;
}

int input_mapping_load(const char *path, const char *const *reserved_keys, input_mapping *m,
                       file_error *err)
{
    input_mapping_default(m);
    snprintf(m->path, sizeof m->path, "%s", path);
    file_error_clear(err);
    char *text = NULL;
    size_t len = 0;
    if (json_doc_read_file(path, &text, &len, err)) return -1;
    json_doc d;
    int rc = json_doc_parse(&d, path, text, len, err);
    if (!rc) {
        static const char *const top[] = {"format",   "format_version", "joystick", "gamepad",
                                          "keyboard", "notes",          NULL};
        rc = json_doc_check_format(&d, INPUT_MAPPING_FORMAT, INPUT_MAPPING_VERSION) ||
                     json_doc_check_keys(&d, d.root, "", top) ||
                     load_device(&d, "joystick", false, &m->joystick) < 0 ||
                     load_device(&d, "gamepad", true, &m->gamepad) < 0 ||
                     load_keyboard(&d, &m->keyboard, reserved_keys) < 0
                 ? -1
                 : 0;
        json_doc_free(&d);
    }
    free(text);
    return rc;
}
