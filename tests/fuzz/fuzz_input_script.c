/* fuzz_input_script.c: autorot fly's input script (input/script.h, --input script:FILE) from
 * any bytes: it loads or fails with a file_error naming the file; what loads has its events in
 * non-decreasing time, finite, on axes and buttons its device has. Only the loader: the player
 * needs an SDL joystick subsystem. */
#include "fuzz_util.h"

#include <math.h>

#include "input/script.h"

static fuzz_env env; /* the fuzz process's one state (libFuzzer gives no context) */

FUZZ_PATH_TARGET(env, "json", NULL)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_write(env.input, data, size);
    input_script s;
    file_error e;
    file_error_clear(&e);
    if (input_script_load(env.input, &s, &e) != 0) {
        FUZZ_REFUSED(&e, env.input);
        return 0;
    }
    for (int i = 0; i < s.n; i++) {
        const input_script_event *ev = &s.events[i];
        FUZZ_ASSERT(isfinite(ev->t_s) && ev->t_s >= 0.0, "event %d at %g s", i, ev->t_s);
        if (i) FUZZ_ASSERT(ev->t_s >= s.events[i - 1].t_s, "event %d out of order", i);
        if (ev->kind == INPUT_SCRIPT_AXIS) {
            FUZZ_ASSERT(isfinite(ev->value) && ev->value >= -1.0 && ev->value <= 1.0,
                        "event %d value %g", i, ev->value);
            FUZZ_ASSERT(isfinite(ev->ramp_s) && ev->ramp_s >= 0.0, "event %d ramp %g", i,
                        ev->ramp_s);
            if (s.device == INPUT_SCRIPT_JOYSTICK)
                FUZZ_ASSERT(ev->axis >= 0 && ev->axis < s.axes, "event %d axis %d of %d", i,
                            ev->axis, s.axes);
        }
        if (ev->kind == INPUT_SCRIPT_BUTTON)
            FUZZ_ASSERT(ev->button >= 0 && ev->button < s.buttons, "event %d button %d of %d", i,
                        ev->button, s.buttons);
    }
    input_script_free(&s);
    return 0;
}
