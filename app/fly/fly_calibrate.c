/* fly_calibrate.c: see fly_calibrate.h. */
#include "app/fly/fly_calibrate.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/run/run_io.h"
#include "sim/files/atomic_file.h"

static const char *const steps[4] = {"1 of 4: the collective lever", "2 of 4: the cyclic stick",
                                     "3 of 4: which way is up", "4 of 4: which way is forward"};
static const char *const instructions[4] = {
    "Move the collective lever through its whole travel, stop to stop, then press Enter.",
    "Move the cyclic stick fully forward and fully aft, let it centre, then press Enter.",
    "Hold the collective lever fully UP and press Enter.",
    "Hold the cyclic stick fully FORWARD and press Enter."};

void fly_calibration_init(fly_calibration *c, const input_mapping *m, const char *out_path)
{
    memset(c, 0, sizeof *c);
    c->result = *m;
    snprintf(c->out_path, sizeof c->out_path, "%s", out_path ? out_path : "");
    c->fresh = true;
    c->collective_axis = c->cyclic_axis = -1;
}

void fly_calibration_key_press(fly_calibration *c, fly_calibration_key k)
{
    switch (k) {
    case FLY_CALIBRATION_ENTER:
        c->enter = true;
        break;
    case FLY_CALIBRATION_BACK:
        c->back = true;
        break;
    case FLY_CALIBRATION_CANCEL:
        c->cancel = true;
        break;
    }
}

/* The axis with the furthest travel this step, but skip; -1 if none. */
static int furthest(const fly_calibration *c, int n, int skip, int *travel)
{
    int best = -1;
    *travel = 0;
    for (int a = 0; a < n; a++)
        if (a != skip && c->hi[a] - c->lo[a] > *travel) {
            *travel = c->hi[a] - c->lo[a];
            best = a;
        }
    return best;
}

static int write_result(fly_calibration *c)
{
    char text[8192];
    const int n = input_mapping_format(&c->result, text, sizeof text);
    atomic_file f;
    /* The user's directory ($XDG_CONFIG_HOME/autorot) may not exist yet. */
    char dir[1024];
    snprintf(dir, sizeof dir, "%s", c->out_path);
    char *slash = strrchr(dir, '/');
    if (slash && slash != dir) {
        *slash = '\0';
        (void)app_mkdirs(dir); /* a failure shows in the write's message */
    }
    if (n < 0 || atomic_file_write_all(c->out_path, text, (size_t)n, &f)) {
        char m[1200];
        snprintf(c->status, sizeof c->status, "%.250s",
                 n < 0 ? "the mapping does not fit its buffer"
                       : atomic_file_message(&f, m, sizeof m));
        return -1;
    }
    return 0;
}

int fly_calibration_frame(fly_calibration *c, const fly_calibration_device *dev, fly_picture *p)
{
    const int n =
        dev->axes < INPUT_JOYSTICK_AXES ? (dev->axes > 0 ? dev->axes : 0) : INPUT_JOYSTICK_AXES;
    int raw[INPUT_JOYSTICK_AXES] = {0};
    for (int a = 0; a < n; a++) raw[a] = dev->raw[a];
    const bool enter = c->enter, back = c->back, cancel = c->cancel;
    c->enter = c->back = c->cancel = false;
    if (cancel) return -1;
    if (n > 0 && dev->gamepad) {
        const char *lines[] = {dev->name,
                               "SDL knows this gamepad's layout: there is nothing to calibrate.",
                               "Enter: fly"};
        fly_screen_message(p, "Calibration", lines, 3);
        return enter ? -1 : 0;
    }
    if (back || c->fresh) {
        for (int a = 0; a < INPUT_JOYSTICK_AXES; a++) c->lo[a] = c->hi[a] = raw[a];
        c->fresh = false;
        if (back) c->status[0] = '\0';
    }
    for (int a = 0; a < n; a++) {
        if (raw[a] < c->lo[a]) c->lo[a] = raw[a];
        if (raw[a] > c->hi[a]) c->hi[a] = raw[a];
    }
    input_axis_map *lever = &c->result.joystick.collective, *stick = &c->result.joystick.cyclic;
    int picked = c->step == 0 ? -1 : (c->step == 1 ? -1 : -1), travel = 0;
    if (c->step <= 1) picked = furthest(c, n, c->step == 1 ? c->collective_axis : -1, &travel);
    if (c->step == 2) picked = c->collective_axis;
    if (c->step == 3) picked = c->cyclic_axis;
    if (enter && n > 0) {
        const int need = (int)(FLY_CALIBRATION_MIN_TRAVEL * 65535.0);
        if (c->step <= 1 && travel < need) {
            snprintf(c->status, sizeof c->status,
                     "Move it further: the largest travel so far is %.0f %% of the range, at "
                     "least %.0f %% is needed.",
                     100.0 * travel / 65535.0, 100.0 * FLY_CALIBRATION_MIN_TRAVEL);
        } else if (c->step == 0) {
            c->collective_axis = picked;
            lever->mode = INPUT_AXIS_POSITION;
            lever->axis = picked;
            lever->axis_down = -1;
            lever->raw_min = c->lo[picked];
            lever->raw_max = c->hi[picked];
            snprintf(c->status, sizeof c->status, "The collective is axis %d (%d to %d).", picked,
                     c->lo[picked], c->hi[picked]);
            c->step = 1;
            c->fresh = true;
        } else if (c->step == 1) {
            const int centre = raw[picked];
            if (centre - c->lo[picked] < 500 || c->hi[picked] - centre < 500) {
                snprintf(c->status, sizeof c->status,
                         "Let the stick centre before Enter (it is at %d of %d to %d).", centre,
                         c->lo[picked], c->hi[picked]);
            } else {
                c->cyclic_axis = picked;
                stick->mode = INPUT_AXIS_POSITION;
                stick->axis = picked;
                stick->axis_down = -1;
                stick->raw_min = c->lo[picked];
                stick->raw_max = c->hi[picked];
                stick->raw_centre = centre;
                snprintf(c->status, sizeof c->status,
                         "The cyclic is axis %d (%d to %d, centre %d).", picked, c->lo[picked],
                         c->hi[picked], centre);
                c->step = 2;
                c->fresh = true;
            }
        } else if (c->step == 2) {
            const int v = raw[c->collective_axis];
            lever->invert = v - lever->raw_min < lever->raw_max - v; /* up at the low end */
            snprintf(c->status, sizeof c->status, "Collective up is the %s end%s.",
                     lever->invert ? "low" : "high", lever->invert ? " (inverted)" : "");
            c->step = 3;
        } else {
            const int v = raw[c->cyclic_axis];
            stick->invert = stick->raw_max - v < v - stick->raw_min; /* forward at the high end */
            if (write_result(c)) return 0; /* the status says why; Enter tries again */
            return 1;
        }
    }
    const fly_calibration_view v = {.device = dev->name,
                                    .step = steps[c->step],
                                    .instruction = instructions[c->step],
                                    .status = c->status,
                                    .axes = n,
                                    .raw = raw,
                                    .lo = c->lo,
                                    .hi = c->hi,
                                    .picked = picked};
    fly_screen_calibration(p, &v);
    return 0;
}
