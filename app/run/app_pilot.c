/* app_pilot.c: the --pilot option and the optimal landing (see app_pilot.h). */
#define _POSIX_C_SOURCE 200809L
#include "app/run/app_pilot.h"

#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "input/pilots.h"
#include "sim/base/clock.h"
#include "sim/model/units.h"

void app_optimal_solve(app_optimal *o, const scenario *sc, model_aero aero, bool rate_limits)
{
    memset(o, 0, sizeof *o);
    scenario_optimal_def d;
    scenario_optimal_def_default(&d);
    d.aero = aero;
    d.rate_limits = rate_limits;
    const double t0 = clock_monotonic_s();
    o->status = scenario_optimal_solve(sc, &d, &o->so, o->message, sizeof o->message);
    o->solve_s = clock_monotonic_s() - t0;
    o->attempted = true;
    o->usable = (o->status == OCP_SUCCESS || o->status == OCP_ACCEPTABLE) &&
                o->so.landing.traj.n >= 2 && o->so.landing.traj.dyn == MODEL_DYN_RIGID;
    if (!o->usable && !o->message[0])
        snprintf(o->message, sizeof o->message, "the solver returned %s",
                 ocp_status_name(o->status));
}

void app_optimal_free(app_optimal *o)
{
    if (o->attempted) scenario_optimal_free(&o->so);
    memset(o, 0, sizeof *o);
}

const char *app_optimal_status_name(const app_optimal *o)
{
    return o->attempted ? ocp_status_name(o->status) : "not solved";
}

int app_pilot_collect(cli *c, const cli_opt *opts, int n_opts, int argc, char **argv,
                      const char **out, int max, const char *what)
{
    int n = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        if (!strcmp(a, "--pilot") && i + 1 < argc)
            v = argv[++i];
        else if (!strncmp(a, "--pilot=", 8))
            v = a + 8;
        else if (a[0] == '-') {
            /* Skip the value of another option that takes one. */
            const char *name = !strcmp(a, "-o") ? "output" : a + 2;
            for (int k = 0; k < n_opts; k++)
                if (a[1] && opts[k].takes_value && !strchr(a, '=') && !strcmp(name, opts[k].name))
                    i++;
            continue;
        }
        if (!v) continue;
        if (n == max) {
            char count[32], allowed[64];
            snprintf(count, sizeof count, "%d or more", n + 1);
            snprintf(allowed, sizeof allowed, "1 to %d %s", max, what);
            return file_error_set(&c->err, "command line", 0, "--pilot", count, allowed,
                                  "at most %d %s at a time", max, what);
        }
        out[n++] = v;
    }
    return n;
}

/* A shell expands ~ and $HOME only at the start of a word, so "recorded:~/f.csv" reaches us
 * as it was typed: expand ~/ and $HOME/ (and a lone ~ or $HOME) here, refuse ~user (whose
 * home this program does not look up) with a message that says so. */
static int expand_home(cli *c, const char *option_value, const char *path, app_pilot *ap)
{
    ap->recording_path = path;
    size_t skip = 0;
    if (path[0] == '~' && (path[1] == '/' || !path[1]))
        skip = 1;
    else if (!strncmp(path, "$HOME", 5) && (path[5] == '/' || !path[5]))
        skip = 5;
    else if (path[0] == '~')
        return file_error_set(&c->err, "command line", 0, "--pilot", option_value,
                              "recorded:FILE.csv, the path in full or from ~/",
                              "'%.*s' is another user's home, which autorot does not look up: "
                              "write the path in full",
                              (int)strcspn(path, "/"), path);
    if (!skip) return 0;
    const char *home = getenv("HOME");
    if (!home || !*home)
        return file_error_set(&c->err, "command line", 0, "--pilot", option_value,
                              "recorded:FILE.csv, the path in full",
                              "cannot expand '%.*s': HOME is not set", (int)skip, path);
    if (snprintf(ap->recording_expanded, sizeof ap->recording_expanded, "%s%s", home,
                 path + skip) >= (int)sizeof ap->recording_expanded)
        return file_error_set(&c->err, "command line", 0, "--pilot", option_value,
                              "a path of at most 4095 bytes", "too long once ~ is expanded");
    ap->recording_path = ap->recording_expanded;
    return 0;
}

int app_pilot_choose(cli *c, const scenario *sc, app_pilot *ap)
{
    memset(ap, 0, sizeof *ap);
    ap->kind = sc->pilot == SCENARIO_PILOT_HUMAN ? SCENARIO_PILOT_FLIGHT_TEST : sc->pilot;
    const char *v = cli_str(c, "pilot", NULL);
    if (!v) return 0;
    static const char rec[] = "recorded:";
    if (!strncmp(v, rec, sizeof rec - 1)) {
        if (!v[sizeof rec - 1])
            return file_error_set(&c->err, "command line", 0, "--pilot", v, APP_PILOT_CHOICES,
                                  "recorded: needs the recording file, as recorded:FILE.csv");
        ap->kind = SCENARIO_PILOT_RECORDED;
        return expand_home(c, v, v + sizeof rec - 1, ap);
    }
    const int k = scenario_pilot_from_name(v);
    if (k < 0 || k == SCENARIO_PILOT_HUMAN || k == SCENARIO_PILOT_RECORDED)
        return file_error_set(&c->err, "command line", 0, "--pilot", v, APP_PILOT_CHOICES,
                              "must be one of %s", APP_PILOT_CHOICES);
    ap->kind = (scenario_pilot_kind)k;
    return 0;
}

int app_pilot_create(app_pilot *ap, const scenario *sc, const model *m, const app_optimal *o,
                     file_error *ferr, char *msg, size_t msg_size)
{
    int rc = 0;
    switch (ap->kind) {
    case SCENARIO_PILOT_HOLD:
        rc = pilot_hold_create(&ap->pl, msg, msg_size);
        break;
    case SCENARIO_PILOT_SCHEDULE:
        rc = pilot_schedule_create(&ap->pl, &sc->schedule, msg, msg_size);
        break;
    case SCENARIO_PILOT_FLIGHT_TEST:
    case SCENARIO_PILOT_HUMAN:
        rc = pilot_flight_test_create(&ap->pl, &sc->flight_test, m, msg, msg_size);
        if (rc) {
            /* Its only failure: no steady autorotation at the glide speed inside the
             * helicopter's rigging (the scenario's flight_test.glide_speed_kt, or its default). */
            char value[32];
            snprintf(value, sizeof value, "%.10g", units_kt(sc->flight_test.glide_speed_mps));
            file_error_set(ferr, sc->path, 0, "flight_test.glide_speed_kt", value,
                           "a glide speed at which the helicopter autorotates inside its rigging",
                           "%s (with %s)", msg, sc->heli_path);
            return 2;
        }
        break;
    case SCENARIO_PILOT_OPTIMAL:
        if (!o || !o->usable) {
            snprintf(msg, msg_size,
                     "the optimal pilot needs the optimal landing, which is not "
                     "available: %s",
                     o ? o->message : "not solved");
            return 1;
        }
        {
            /* The live optimal pilot (input/pilot_optimal.c): the ghost until its own planner,
             * deterministic (headless), re-plans from the helicopter's state. */
            planner_def pd;
            pilot_optimal_planner_def(&pd, sc, m->opts.aero);
            rc = pilot_optimal_live_create(&ap->pl, &o->so.landing.traj, o->so.height_at_failure_m,
                                           &sc->heli, &pd, msg, msg_size);
        }
        break;
    case SCENARIO_PILOT_RECORDED:
        if (recording_load(ap->recording_path, sc, m->opts.aero, &ap->rec, ferr)) return 2;
        ap->have_rec = true;
        rc = pilot_recorded_create(&ap->pl, &ap->rec, msg, msg_size);
        break;
    }
    if (rc) return 1;
    ap->have_pl = true;
    return 0;
}

void app_pilot_free(app_pilot *ap)
{
    if (ap->have_pl) pilot_destroy(&ap->pl);
    if (ap->have_inner) pilot_destroy(&ap->inner);
    if (ap->have_rec) recording_free(&ap->rec);
    ap->have_pl = ap->have_inner = ap->have_rec = false;
}

int app_pilot_wrap_recovery(app_pilot *ap, const pilot_recovery_def *d, const model *m, char *msg,
                            size_t msg_size)
{
    if (!ap->have_pl || ap->have_inner || ap->kind == SCENARIO_PILOT_RECORDED) return 0;
    ap->inner = ap->pl;
    ap->have_inner = true;
    if (pilot_recovery_create(&ap->pl, &ap->inner, d, m, msg, msg_size)) {
        ap->pl = ap->inner; /* as it was */
        ap->have_inner = false;
        return 1;
    }
    return 0;
}

int app_pilot_check_failure(const app_pilot *ap, const scenario *sc, file_error *ferr)
{
    if (sc->failure_kind != SCENARIO_FAILURE_MANUAL) return 0;
    if (ap && ap->kind == SCENARIO_PILOT_RECORDED) {
        if (!ap->have_rec || ap->rec.failure_step >= 0 || ap->rec.partial) return 0;
        return file_error_set(ferr, ap->recording_path, ap->rec.header_lines + 1, "failure", "0",
                              "one row with failure 1 (the step the failure was triggered)",
                              "the scenario's failure is manual (%s:%d) but the recording holds "
                              "no failure step: there is nobody to trigger it in a headless run",
                              sc->path, sc->failure_line);
    }
    return file_error_set(ferr, sc->path, sc->failure_line, "failure.manual", "true",
                          "\"time_s\" or \"below_height_ft\" for a headless run (manual: autorot "
                          "fly, or --pilot recorded:FILE.csv with its failure step)",
                          "a manual failure needs someone to trigger it, and a headless run has "
                          "nobody to press the key");
}

void app_pilot_session_setup(const app_pilot *ap, session_def *d)
{
    if (ap->have_rec) recording_session_setup(&ap->rec, d);
}

void app_pilot_summary_add(const app_pilot *ap, json_t *o)
{
    if (ap->have_rec) json_object_set_new(o, "recording_partial", json_boolean(ap->rec.partial));
}
