/* fuzz_sweep_plan.c: the sweep plan (app/sweep/sweep_plan.h) from any bytes, beside a copy of
 * the S-58's helicopter file (helicopters/s58.json, as the seeds name it): it loads or fails
 * with a file_error, and what loads is a plan every executor can run: between 1 and 10000
 * conditions, every axis value inside its documented range (weights also below the landing
 * gear's limit), no value twice on an axis, the H-V settings in range. */
#include "fuzz_util.h"

#include <math.h>

#include "app/sweep/sweep_plan.h"

static fuzz_env env; /* the fuzz process's one state (libFuzzer gives no context) */
static sweep_plan *plan;

/* sweep_plan.c reads the collocation methods' names from sim/optimal/ocp.c, which the fuzz
 * build leaves out (IPOPT): the same two names, in ocp_method's order. */
const char *const *ocp_method_names(void)
{
    static const char *const names[] = {"hermite-simpson", "trapezoidal", NULL};
    return names;
}

static void setup(void)
{
    char heli[400];
    snprintf(heli, sizeof heli, "%s/helicopters/s58.json", env.dir);
    fuzz_copy_source("scenarios/helicopters/s58.json", heli);
    plan = malloc(sizeof *plan);
    if (!plan) fuzz_die("out of memory", NULL);
}

FUZZ_PATH_TARGET(env, "json", setup)

static void check_axis(const sweep_axis *a, double lo, double hi, double below)
{
    FUZZ_ASSERT(a->n >= 1 && a->n <= SWEEP_AXIS_MAX, "%d values", a->n);
    for (int i = 0; i < a->n; i++) {
        FUZZ_ASSERT(isfinite(a->v[i]) && a->v[i] >= lo && a->v[i] <= hi && a->v[i] < below,
                    "value %g outside %g to %g (below %g)", a->v[i], lo, hi, below);
        for (int j = 0; j < i; j++) FUZZ_ASSERT(a->v[i] != a->v[j], "%g twice", a->v[i]);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    file_error e;
    file_error_clear(&e);
    if (sweep_plan_parse(env.input, text, size, plan, &e) == 0) {
        const sweep_plan *p = plan;
        FUZZ_ASSERT(heli_params_check(&p->heli) == NULL, "helicopter %s",
                    heli_params_check(&p->heli));
        const long n = sweep_plan_product(p);
        FUZZ_ASSERT(n >= 1 && n <= 10000, "%ld conditions", n);
        check_axis(&p->weight_kg, SWEEP_WEIGHT_MIN_FACTOR * p->heli.mass_kg,
                   SWEEP_WEIGHT_MAX_FACTOR * p->heli.mass_kg, p->gear_weight_max_kg);
        check_axis(&p->altitude_ft, SWEEP_ALTITUDE_MIN_FT, SWEEP_ALTITUDE_MAX_FT, HUGE_VAL);
        check_axis(&p->flight_path_deg, -SWEEP_GAMMA_MAX_DEG, SWEEP_GAMMA_MAX_DEG, HUGE_VAL);
        check_axis(&p->delay_s, 0.0, SWEEP_DELAY_MAX_S, HUGE_VAL);
        FUZZ_ASSERT(p->n_aero >= 1 && p->n_aero <= 2 && p->n_dyn >= 1 && p->n_dyn <= 2,
                    "%d aero, %d models", p->n_aero, p->n_dyn);
        FUZZ_ASSERT(p->hv.intervals >= 10 && p->hv.intervals <= 200 && p->hv.points >= 12 &&
                        p->hv.points <= 40,
                    "intervals %d, points %d", p->hv.intervals, p->hv.points);
        sweep_plan_free(plan);
    } else {
        FUZZ_ASSERT(e.file[0] && e.message[0], "an error without file or message");
    }
    free(text);
    return 0;
}
