/* fuzz_scenario_file.c: the scenario file (sim/files/scenario.h) from any bytes, beside a copy
 * of the S-58's helicopter file (helicopters/s58.json, as the shipped scenarios name it): it
 * loads or fails with a file_error, and what loads is a runnable scenario (finite, in range). */
#include "fuzz_util.h"

#include <math.h>

#include "sim/files/scenario.h"

static fuzz_env env; /* the fuzz process's one state (libFuzzer gives no context) */
static scenario *sc;

static void setup(void)
{
    char heli[400];
    snprintf(heli, sizeof heli, "%s/helicopters/s58.json", env.dir);
    fuzz_copy_source("scenarios/helicopters/s58.json", heli);
    sc = malloc(sizeof *sc);
    if (!sc) fuzz_die("out of memory", NULL);
}

FUZZ_PATH_TARGET(env, "json", setup)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_write(env.input, data, size);
    file_error e;
    file_error_clear(&e);
    if (scenario_load(env.input, sc, &e) == 0) {
        FUZZ_ASSERT(heli_params_check(&sc->heli) == NULL, "accepted %s",
                    heli_params_check(&sc->heli));
        FUZZ_ASSERT(sc->initial_height_m > 0.0 && isfinite(sc->initial_height_m), "height %g",
                    sc->initial_height_m);
        FUZZ_ASSERT(sc->physics_step_s >= 1e-4 && sc->physics_step_s <= 0.01, "step %g",
                    sc->physics_step_s);
        FUZZ_ASSERT(sc->time_limit_s >= 1.0 && sc->time_limit_s <= 3600.0, "limit %g",
                    sc->time_limit_s);
        FUZZ_ASSERT(isfinite(sc->air_density_kg_m3) && sc->air_density_kg_m3 > 0.0, "rho %g",
                    sc->air_density_kg_m3);
    } else {
        FUZZ_ASSERT(e.file[0] && e.message[0], "an error without file or message");
    }
    return 0;
}
