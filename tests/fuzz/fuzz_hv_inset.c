/* fuzz_hv_inset.c: the H-V file of the HUD inset (app/view/hv_inset.h, autorot hv's output)
 * from any bytes: it loads a polygon of finite points inside the documented ranges, or fails
 * with a file_error naming the file. */
#include "fuzz_util.h"

#include <math.h>

#include "app/view/hv_inset.h"

static fuzz_env env; /* the fuzz process's one state (libFuzzer gives no context) */

FUZZ_PATH_TARGET(env, "json", NULL)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_write(env.input, data, size);
    render_hv_point *pts = NULL;
    int n = 0;
    file_error e;
    file_error_clear(&e);
    if (hv_inset_load(env.input, &pts, &n, &e) == 0) {
        FUZZ_ASSERT(n >= 3 && pts, "%d points", n);
        for (int i = 0; i < n; i++)
            FUZZ_ASSERT(isfinite(pts[i].speed_mps) && isfinite(pts[i].height_m) &&
                            pts[i].speed_mps >= 0.0 && pts[i].height_m >= 0.0,
                        "point %d", i);
    } else {
        FUZZ_REFUSED(&e, env.input);
    }
    free(pts);
    return 0;
}
