/* fuzz_lesson_file.c: the lesson file (app/lesson/lesson.h) from any bytes: lesson_parse, then
 * lesson_apply to the shipped level-60kt-500ft scenario (the straight-in's) when it parses. It
 * parses or fails with a file_error naming the lesson, and what parses keeps the promises the
 * grader relies on: 1 to 16 standards, each a known measure in a phase it allows, a tolerance
 * with a side, finite and ordered, an allowance exactly for a series, a tip and a source; the
 * gates' conditions series measures; and what applies starts above every gate, fails before
 * the time limit and gives a helicopter that passes heli_params_check. */
#include "fuzz_util.h"

#include <math.h>

#include "app/lesson/lesson.h"

static fuzz_env env; /* the fuzz process's one state (libFuzzer gives no context) */
static scenario *base, *sc;
static lesson *L;

static void setup(void)
{
    base = malloc(sizeof *base);
    sc = malloc(sizeof *sc);
    L = malloc(sizeof *L);
    if (!base || !sc || !L) fuzz_die("out of memory", NULL);
    file_error e;
    if (scenario_load(AUTOROT_SOURCE_DIR "/scenarios/level-60kt-500ft.json", base, &e))
        fuzz_die("cannot load the scenario:", e.message);
}

FUZZ_PATH_TARGET(env, "json", setup)

static void check_tolerance(const lesson_tolerance *t, const char *what)
{
    FUZZ_ASSERT(t->has_min || t->has_max, "%s: no side", what);
    FUZZ_ASSERT(!t->has_min || isfinite(t->min), "%s: min %g", what, t->min);
    FUZZ_ASSERT(!t->has_max || isfinite(t->max), "%s: max %g", what, t->max);
    FUZZ_ASSERT(!(t->has_min && t->has_max) || t->min <= t->max, "%s: %g > %g", what, t->min,
                t->max);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    file_error e;
    file_error_clear(&e);
    if (lesson_parse((const char *)data, size, env.input, L, &e) != 0) {
        FUZZ_REFUSED(&e, env.input);
        return 0;
    }
    FUZZ_ASSERT(L->n_standards >= 1 && L->n_standards <= LESSON_STANDARDS_MAX, "%d standards",
                L->n_standards);
    FUZZ_ASSERT(L->name[0] && L->title[0] && L->scenario[0], "names");
    for (int i = 0; i < L->n_standards; i++) {
        const lesson_standard *s = &L->standards[i];
        const measure_info *mi = measure_info_of(s->measure);
        FUZZ_ASSERT(mi != NULL, "standard %d: measure %d", i, (int)s->measure);
        FUZZ_ASSERT(s->phase != MEASURE_PHASE_GATE && (mi->phases & (1u << s->phase)),
                    "standard %d: %s in phase %d", i, mi->name, (int)s->phase);
        check_tolerance(&s->tol, mi->name);
        if (!mi->series)
            FUZZ_ASSERT(s->allowance_s == 0.0, "standard %d: allowance %g for %s", i,
                        s->allowance_s, mi->name);
        FUZZ_ASSERT(s->allowance_s >= 0.0 && s->allowance_s <= 60.0, "allowance %g",
                    s->allowance_s);
        FUZZ_ASSERT(s->tip[0] && strlen(s->source) >= 8, "standard %d: tip or source", i);
    }
    FUZZ_ASSERT(L->n_gates >= 0 && L->n_gates <= LESSON_GATES_MAX, "%d gates", L->n_gates);
    for (int g = 0; g < L->n_gates; g++) {
        const lesson_gate *gt = &L->gates[g];
        FUZZ_ASSERT(gt->n_conditions >= 1 && gt->n_conditions <= LESSON_CONDITIONS_MAX,
                    "gate %d: %d conditions", g, gt->n_conditions);
        for (int c = 0; c < gt->n_conditions; c++) {
            FUZZ_ASSERT(measure_info_of(gt->conditions[c].measure)->series, "gate %d", g);
            check_tolerance(&gt->conditions[c].tol, "a gate's condition");
        }
        FUZZ_ASSERT(L->failure.simulated, "a gate after a real failure");
    }
    if (L->failure.kind == LESSON_FAILURE_RANDOM) {
        const double t = lesson_failure_time_s(L, 0);
        FUZZ_ASSERT(t >= L->failure.window_lo_s - 1e-3 && t <= L->failure.window_hi_s + 1e-3,
                    "random failure %g outside [%g, %g]", t, L->failure.window_lo_s,
                    L->failure.window_hi_s);
    }
    *sc = *base;
    if (lesson_apply(L, sc, &e) != 0) {
        FUZZ_REFUSED(&e, env.input);
        return 0;
    }
    for (int g = 0; g < L->n_gates; g++)
        FUZZ_ASSERT(L->gates[g].height_m < sc->initial_height_m, "gate %d above the start", g);
    FUZZ_ASSERT(sc->failure_kind == SCENARIO_FAILURE_MANUAL ||
                    sc->failure_time_s < sc->time_limit_s,
                "failure at %g, limit %g", sc->failure_time_s, sc->time_limit_s);
    FUZZ_ASSERT(heli_params_check(&sc->heli) == NULL, "%s", heli_params_check(&sc->heli));
    FUZZ_ASSERT(sc->failure_simulated == L->failure.simulated, "simulated");
    return 0;
}
