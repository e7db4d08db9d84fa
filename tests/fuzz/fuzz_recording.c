/* fuzz_recording.c: the recording (input/recording.h, the current loader) from any bytes,
 * checked against scenarios/default.json: it loads or fails with a file_error naming the file,
 * and what loads has finite controls inside the rigging, a throttle from 0 to 1 (format 3; none
 * before), one row per step and at most one failure. The seed corpus holds the head of a real
 * recording of that scenario, so the fuzzer starts past the header: the scenario is default.json
 * with the seeds' hash (FUZZ_SEED_HASH) and its failure at 10 ms, so that a change of the shipped
 * files (which changes their hash) does not strand the seeds at line 2, and their 40 rows reach a
 * failure row. setup refuses to start if a seed does not load (a seed made before s58.json's sound
 * section did not: 54 edges in 75 s, the hash check and no further). */
#include "fuzz_util.h"

#include <dirent.h>
#include <math.h>

#include "input/recording.h"

/* The seeds' "# scenario_hash" (see above). */
#define FUZZ_SEED_HASH UINT64_C(0x0123456789abcdef)

static fuzz_env env; /* the fuzz process's one state (libFuzzer gives no context) */
static scenario *sc;

static void setup(void)
{
    sc = malloc(sizeof *sc);
    if (!sc) fuzz_die("out of memory", NULL);
    file_error e;
    if (scenario_load(AUTOROT_SOURCE_DIR "/scenarios/default.json", sc, &e))
        fuzz_die("cannot load the default scenario:", e.message);
    sc->hash = FUZZ_SEED_HASH;
    sc->failure_time_s = 0.010;
    /* Every seed loads. */
    const char *dir = AUTOROT_SOURCE_DIR "/tests/fuzz/corpus/fuzz_recording";
    DIR *d = opendir(dir);
    if (!d) fuzz_die("cannot list the seeds:", dir);
    struct dirent *de;
    int seeds = 0;
    while ((de = readdir(d)) != NULL) {
        if (de->d_name[0] == '.') continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        recording r;
        if (recording_load(path, sc, MODEL_AERO_MODIFIED, &r, &e))
            fuzz_die("seed refused:", e.message);
        if (r.failure_step != 10) fuzz_die("seed without its failure row at step 10:", path);
        recording_free(&r);
        seeds++;
    }
    closedir(d);
    if (seeds == 0) fuzz_die("no seeds in", dir);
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
            FUZZ_ASSERT(r.has_throttle ? (w->throttle >= 0.0 && w->throttle <= 1.0)
                                       : isnan(w->throttle),
                        "row %ld throttle %g", i, w->throttle);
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
