/* fly_calibrate.h: `autorot fly --calibrate`, the on-screen calibration of a joystick.
 *
 * Four steps, each confirmed with Enter (Backspace starts a step again, Esc cancels and nothing
 * is written): move the collective lever stop to stop (the axis that travels furthest is the
 * collective, its travel the calibrated range), move the cyclic fore and aft and let it centre
 * (the next furthest, its travel and its centre), hold the collective fully up (its direction:
 * inverted when up is the low end), hold the cyclic fully forward (its direction). Then the
 * mapping, the old one with the joystick's section replaced, is written whole or not at all to
 * the user's file (atomic_file). A gamepad needs none of it: SDL knows its layout. Dead zones
 * and curves stay as they were. One thread; plain data; no SDL (the window's shell hands over
 * the keys as commands and the joystick's raw axes each frame).
 */
#ifndef AUTOROT_APP_FLY_CALIBRATE_H
#define AUTOROT_APP_FLY_CALIBRATE_H

#include <stdbool.h>

#include "app/fly/fly_screens.h"
#include "input/mapping.h"

/* A step's axis must travel at least this much of SDL's full range to be taken. */
#define FLY_CALIBRATION_MIN_TRAVEL 0.5

typedef struct fly_calibration {
    input_mapping result;
    char out_path[1024];
    int step; /* 0..3 */
    int lo[INPUT_JOYSTICK_AXES], hi[INPUT_JOYSTICK_AXES];
    bool fresh; /* lo/hi to start from the next reading */
    int collective_axis, cyclic_axis;
    bool enter, back, cancel; /* keys of this frame */
    char status[256];
} fly_calibration;

void fly_calibration_init(fly_calibration *c, const input_mapping *m, const char *out_path);
/* The keys: Enter (confirm), Backspace (the step again), Esc (cancel). */
typedef enum fly_calibration_key {
    FLY_CALIBRATION_ENTER = 0,
    FLY_CALIBRATION_BACK,
    FLY_CALIBRATION_CANCEL,
} fly_calibration_key;
void fly_calibration_key_press(fly_calibration *c, fly_calibration_key k);

/* The device as the frame reads it: its name, whether SDL knows its layout (a gamepad: nothing
 * to calibrate), its raw axes (-32768..32767; axes 0 when none is open). */
typedef struct fly_calibration_device {
    const char *name;
    bool gamepad;
    int axes;
    const int *raw;
} fly_calibration_device;

/* One frame: reads the axes, advances on Enter, draws the step into p. Returns 0 while it goes
 * on, 1 once the file is written (c->result is the new mapping), -1 when cancelled (or there is
 * nothing to calibrate). */
int fly_calibration_frame(fly_calibration *c, const fly_calibration_device *dev, fly_picture *p);

#endif
