/* fuzz_recording.c: the recording (input/recording.h, the current loader) from any bytes,
 * checked against scenarios/default.json: it loads or fails with a file_error naming the file,
 * and what loads has finite controls inside the rigging, one row per step and at most one
 * failure. The seed corpus holds the head of a real recording of that scenario (its hash), so
 * the fuzzer starts past the header. */
#include "fuzz_util.h"

#include <math.h>

#include "input/recording.h"

static fuzz_env env; /* the fuzz process's one state (libFuzzer gives no context) */
static scenario *sc;

static void setup(void)
{
    sc = malloc(sizeof *sc);
    if (!sc) fuzz_die("out of memory", NULL);
    file_error e;
    if (scenario_load(AUTOROT_SOURCE_DIR "/scenarios/default.json", sc, &e))
        fuzz_die("cannot load the default scenario:", e.message);
}

FUZZ_PATH_TARGET(env, "csv", setup)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_write(env.input, data, size);
    recording r;
    file_error e;
    file_error_clear(&e);
    if (recording_load(env.input, sc, MODEL_AERO_MODIFIED, &r, &e) == 0) {
        const heli_params *h = &sc->heli;
        int failures = 0;
        FUZZ_ASSERT(r.n >= 1, "%ld rows", r.n);
        for (long i = 0; i < r.n; i++) {
            const recording_row *w = &r.rows[i];
            FUZZ_ASSERT(isfinite(w->collective_rad) && w->collective_rad >= h->collective_min_rad &&
                            w->collective_rad <= h->collective_max_rad,
                        "row %ld collective %g", i, w->collective_rad);
            FUZZ_ASSERT(isfinite(w->cyclic_rad) && w->cyclic_rad >= h->cyclic_min_rad &&
                            w->cyclic_rad <= h->cyclic_max_rad,
                        "row %ld cyclic %g", i, w->cyclic_rad);
            failures += w->failure;
        }
        FUZZ_ASSERT(failures <= 1, "%d failures", failures);
        FUZZ_ASSERT((failures == 1) == (r.failure_step >= 0), "failure step %ld", r.failure_step);
        recording_free(&r);
    } else {
        FUZZ_REFUSED(&e, env.input);
    }
    return 0;
}
