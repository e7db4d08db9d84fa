/* fuzz_input_mapping.c: the cockpit's input mapping file (input/mapping.h, autorot fly
 * --mapping, calibration's output) from any bytes: it loads or fails with a file_error naming
 * the file; what loads has finite travels, dead zones and rates, and survives its own
 * round trip (input_mapping_format, what calibration writes, reads back to the same text). */
#include "fuzz_util.h"

#include <math.h>

#include "input/mapping.h"

static fuzz_env env; /* the fuzz process's one state (libFuzzer gives no context) */
static char text1[1 << 16], text2[1 << 16];

static void check_axis(const input_axis_map *a, const char *what)
{
    if (a->mode == INPUT_AXIS_NONE) return;
    FUZZ_ASSERT(isfinite(a->dead_zone) && a->dead_zone >= 0.0 && a->dead_zone < 1.0,
                "%s dead zone %g", what, a->dead_zone);
    FUZZ_ASSERT(isfinite(a->curve) && a->curve >= 1.0, "%s curve %g", what, a->curve);
    if (a->mode == INPUT_AXIS_POSITION)
        FUZZ_ASSERT(isfinite(a->raw_min) && isfinite(a->raw_max) && a->raw_min < a->raw_max,
                    "%s travel %g..%g", what, a->raw_min, a->raw_max);
    else
        FUZZ_ASSERT(isfinite(a->rate_travel_per_s) && a->rate_travel_per_s > 0.0, "%s rate %g",
                    what, a->rate_travel_per_s);
}

FUZZ_PATH_TARGET(env, "json", NULL)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_write(env.input, data, size);
    input_mapping m;
    file_error e;
    file_error_clear(&e);
    if (input_mapping_load(env.input, NULL, &m, &e) != 0) {
        FUZZ_REFUSED(&e, env.input);
        return 0;
    }
    check_axis(&m.joystick.collective, "joystick collective");
    check_axis(&m.joystick.cyclic, "joystick cyclic");
    check_axis(&m.gamepad.collective, "gamepad collective");
    check_axis(&m.gamepad.cyclic, "gamepad cyclic");
    const int n1 = input_mapping_format(&m, text1, sizeof text1);
    FUZZ_ASSERT(n1 > 0, "an accepted mapping does not format (%d)", n1);
    fuzz_write(env.input, text1, (size_t)n1);
    input_mapping m2;
    FUZZ_ASSERT(input_mapping_load(env.input, NULL, &m2, &e) == 0, "its own text is refused: %s",
                e.message);
    const int n2 = input_mapping_format(&m2, text2, sizeof text2);
    FUZZ_ASSERT(n2 == n1 && memcmp(text1, text2, (size_t)n1) == 0,
                "the round trip changed the mapping:\n%s\n---\n%s", text1, text2);
    return 0;
}
