/* cmd_grade.c: `autorot grade LESSON --pilot P [--pilot P ...] [-o FILE.json]` flies each pilot
 * through the lesson (a recording is flown again as recorded: a trainee's window flight) and
 * grades every flight against the lesson's standards and gates (app/lesson/lesson_grade.h,
 * docs/lessons.md): per pilot the grade on Transport Canada's 4-point scale, passed, each
 * standard measured against its tolerance, the gates and at most three tips.
 *
 * Phases, as the debrief's: the lesson, its scenario, every option, file and recording are
 * checked before any work (bad input exits 2 naming the file or option, the value and what is
 * allowed); then the optimal landing when a pilot or a standard needs it, the flights and the
 * grades; last the JSON, written whole or not at all.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/cli/output.h"
#include "app/commands.h"
#include "app/lesson/lesson_grade.h"
#include "app/lesson/lesson_open.h"
#include "app/run/app_pilot.h"
#include "app/run/run_io.h"
#include "app/run/run_summary.h"
#include "input/recording.h"
#include "sim/world/session.h"

#define GRADE_PILOTS_MAX 8

static const cli_opt grade_opts[] = {
    {"pilot", true,
     "hold, schedule, flight-test, optimal or recorded:FILE.csv; 1 to 8 times, one flight each "
     "(required)"},
    {"output", true, "write the JSON to FILE.json (also -o; default: stdout)"},
    {"aero", true, "induced flow and stall: modified (default) or simple"},
    {"pilot-delay", true,
     "the headless pilots' reaction delay after the failure, 0 to 5 s (default: the "
     "scenario's; a recording holds its own)"},
    {"no-rate-limits", false, "the optimum without the control rate limits (the paper's problem)"},
};
#define GRADE_NOPTS ((int)(sizeof grade_opts / sizeof grade_opts[0]))

const cli_command cmd_grade_cli = {
    .name = "grade",
    .opts = grade_opts,
    .n_opts = GRADE_NOPTS,
    .min_pos = 1,
    .max_pos = 1,
    .pos_names = "lesson",
    .usage = "LESSON --pilot P [--pilot P ...] [-o FILE.json]",
    .what = "Flies each pilot through the lesson (its scenario with the lesson's start and\n"
            "failure; a recording of a window flight is flown again as recorded) and grades\n"
            "the flight against the lesson's standards and gates: each standard's measure\n"
            "against its tolerance, met or missed, a mark on Transport Canada's 4-point scale\n"
            "(4 well executed, 3 minor errors, 2 major, 1 critical), the lesson's grade set\n"
            "by the weakest, and at most three tips from the handbook's common errors.\n"
            "LESSON is a name (autorot lessons lists them) or a lesson file. A recording's\n"
            "grade is the window's, byte for byte. Definitions: docs/lessons.md.\n"
            "example: autorot grade straight-in --pilot optimal --pilot "
            "recorded:out/try1.csv -o out/grade.json",
    .summary = "grade pilots' flights of a lesson against its standards",
    .complete = "@lesson",
};

typedef struct grade_run {
    const char *choice;
    app_pilot ap;
    telemetry_rows kept;
    session_status status;
    session_summary summary;
    json_t *grade;
} grade_run;

typedef struct grade_job {
    cli c;
    cli_files files;
    const char *json_path;
    int aero;
    lesson *L;
    scenario *sc;
    model m;
    int n_runs;
    grade_run runs[GRADE_PILOTS_MAX];
    bool need_optimum;
    app_optimal opt;
    bool ode;
    char msg[1600];
} grade_job;

/* The lesson, its scenario, the options, the pilots and their recordings. Returns 0, 2
 * (printed) or -1 (--help printed). */
static int grade_check(grade_job *j, int argc, char **argv)
{
    cli *c = &j->c;
    const char *pilots[GRADE_PILOTS_MAX];
    int status;
    if (cli_start(c, &cmd_grade_cli, argc, argv, &status)) return status ? status : -1;
    const int np = app_pilot_collect(c, grade_opts, GRADE_NOPTS, argc, argv, pilots,
                                     GRADE_PILOTS_MAX, "flights");
    static const char *const json_ext[] = {".json", NULL};
    j->json_path = cli_str(c, "output", NULL);
    if (np < 0 || cli_choice(c, "aero", model_aero_names(), 0, &j->aero)) {
        cli_print_error(c);
        return 2;
    }
    if (np == 0) {
        file_error_set(&c->err, "command line", 0, "--pilot", NULL, APP_PILOT_CHOICES,
                       "at least one --pilot is required (who flies the lesson)");
        cli_print_error(c);
        return 2;
    }
    file_error ferr;
    j->L = malloc(sizeof *j->L);
    j->sc = malloc(sizeof *j->sc);
    if (!j->L || !j->sc) {
        fprintf(stderr, "autorot grade: out of memory\n");
        return 1;
    }
    if (lesson_open(c->pos[0], j->L, j->sc, &ferr)) {
        cli_report("grade", &ferr);
        return 2;
    }
    if (cli_number(c, "pilot-delay", 0.0, 5.0, "s", j->sc->pilot_delay_s, &j->sc->pilot_delay_s)) {
        cli_print_error(c);
        return 2;
    }
    cli_files *files = &j->files;
    if (cli_files_input(c, files, "LESSON", j->L->path) || cli_files_scenario(c, files, j->sc) ||
        (j->json_path && cli_files_output(c, files, "--output", j->json_path, json_ext))) {
        cli_print_error(c);
        return 2;
    }
    model_opts mo = {.aero = (model_aero)j->aero};
    model_init(&j->m, &j->sc->heli, j->sc->air_density_kg_m3, &mo);
    for (int i = 0; i < j->L->n_standards; i++)
        j->need_optimum =
            j->need_optimum || measure_info_of(j->L->standards[i].measure)->needs_optimum;

    int k = 0;
    while (k < GRADE_NOPTS && strcmp(grade_opts[k].name, "pilot")) k++;
    j->n_runs = np;
    for (int i = 0; i < np; i++) {
        grade_run *r = &j->runs[i];
        c->value[k] = pilots[i];
        c->present[k] = true;
        r->choice = pilots[i];
        if (app_pilot_choose(c, j->sc, &r->ap) ||
            (r->ap.recording_path && cli_files_input(c, files, "--pilot", r->ap.recording_path))) {
            cli_print_error(c);
            return 2;
        }
        if (app_pilot_check_failure(&r->ap, j->sc, &ferr)) {
            cli_report("grade", &ferr);
            return 2;
        }
        if (r->ap.kind == SCENARIO_PILOT_OPTIMAL) {
            j->need_optimum = true;
            continue;
        }
        const int prc = app_pilot_create(&r->ap, j->sc, &j->m, NULL, &ferr, j->msg, sizeof j->msg);
        if (prc == 2) cli_report("grade", &ferr);
        if (prc == 1) fprintf(stderr, "autorot grade: %s\n", j->msg);
        if (prc) return prc;
        if (app_pilot_check_failure(&r->ap, j->sc, &ferr)) {
            cli_report("grade", &ferr);
            return 2;
        }
    }
    return 0;
}

/* One flight, its rows every 10 ms, and its grade. Returns 0, 1 or 2 (printed). */
static int grade_fly(grade_job *j, grade_run *r)
{
    file_error ferr;
    if (!r->ap.have_pl) { /* the optimal pilot, after the solve */
        const int prc =
            app_pilot_create(&r->ap, j->sc, &j->m, &j->opt, &ferr, j->msg, sizeof j->msg);
        if (prc == 2) cli_report("grade", &ferr);
        if (prc == 1) fprintf(stderr, "autorot grade: %s: %s\n", r->choice, j->msg);
        if (prc) return prc;
    }
    pilot_recovery_def rd;
    if (lesson_recovery_def(j->L, &rd) &&
        app_pilot_wrap_recovery(&r->ap, &rd, &j->m, j->msg, sizeof j->msg)) {
        fprintf(stderr, "autorot grade: %s: %s\n", r->choice, j->msg);
        return 1;
    }
    const int frc = app_run_kept("grade", r->choice, j->sc, &j->m.opts, &r->ap, &r->kept,
                                 &r->status, &r->summary);
    if (frc) return frc;
    const lesson_optimum lo = {.traj = j->opt.usable ? &j->opt.so.landing.traj : NULL,
                               .height_at_failure_m = j->opt.so.height_at_failure_m};
    r->grade = lesson_grade(j->L, &j->sc->heli, r->kept.rows, r->kept.n, &r->summary, r->status,
                            j->opt.usable ? &lo : NULL, j->msg, sizeof j->msg);
    if (!r->grade) {
        fprintf(stderr, "autorot grade: %s: %s\n", r->choice, j->msg);
        return 1;
    }
    return 0;
}

static json_t *grade_json(const grade_job *j)
{
    json_t *o = json_object();
    json_object_set_new(o, "lesson", json_string(j->L->name));
    json_object_set_new(o, "title", json_string(j->L->title));
    json_object_set_new(o, "file", json_string(j->L->path));
    json_object_set_new(o, "scenario", json_string(j->sc->path));
    json_object_set_new(o, "aero", json_string(model_aero_name(j->m.opts.aero)));
    json_object_set_new(o, "scale", json_string(LESSON_GRADE_SCALE));
    json_t *oj = json_object();
    json_object_set_new(oj, "status", json_string(app_optimal_status_name(&j->opt)));
    json_object_set_new(oj, "usable", json_boolean(j->opt.usable));
    if (j->opt.attempted && !j->opt.usable)
        json_object_set_new(oj, "message", json_string(j->opt.message));
    json_object_set_new(o, "optimal_landing", oj);
    json_t *ps = json_array();
    for (int i = 0; i < j->n_runs; i++) {
        const grade_run *r = &j->runs[i];
        /* lesson_grade's object as it is (the window's under "lesson"), then who flew it. */
        json_t *g = json_deep_copy(r->grade);
        json_object_set_new(g, "pilot", json_string(r->choice));
        json_t *run = json_object();
        run_summary_add(run, &r->summary, r->status);
        app_pilot_summary_add(&r->ap, run);
        json_object_set_new(g, "run", run);
        json_array_append_new(ps, g);
    }
    json_object_set_new(o, "pilots", ps);
    return o;
}

/* The words on stderr: each pilot's grade and tips. */
static void grade_words(const grade_job *j)
{
    for (int i = 0; i < j->n_runs; i++) {
        const json_t *g = j->runs[i].grade;
        fprintf(stderr, "autorot grade: %s: %s: grade %d (%s), %s\n", j->L->name, j->runs[i].choice,
                (int)json_integer_value(json_object_get(g, "grade")),
                json_string_value(json_object_get(g, "grade_words")),
                json_is_true(json_object_get(g, "passed")) ? "passed" : "not passed");
        const json_t *ss = json_object_get(g, "standards");
        for (size_t k = 0; k < json_array_size(ss); k++) {
            const json_t *s = json_array_get(ss, k);
            const json_t *met = json_object_get(s, "met");
            const json_t *meas = json_object_get(s, "measured");
            char v[48] = "none";
            if (json_is_number(meas))
                snprintf(v, sizeof v, "%.4g %s", json_number_value(meas),
                         json_string_value(json_object_get(s, "unit")));
            fprintf(stderr, "  %-6s %-28s %-16s (%s)\n",
                    json_is_null(met) ? "-" : (json_is_true(met) ? "met" : "MISSED"),
                    json_string_value(json_object_get(s, "name")), v,
                    json_string_value(json_object_get(json_object_get(s, "tolerance"), "text")));
        }
        const json_t *ts = json_object_get(g, "tips");
        for (size_t k = 0; k < json_array_size(ts); k++)
            fprintf(stderr, "  tip: %s\n", json_string_value(json_array_get(ts, k)));
    }
}

static int grade_all(grade_job *j)
{
    if (j->need_optimum)
        app_optimal_solve_reported(&j->opt, "grade", "", ": its standards are not graded", j->sc,
                                   (model_aero)j->aero, !cli_has(&j->c, "no-rate-limits"));
    if (world_system_init()) {
        fprintf(stderr, "autorot grade: cannot initialise ODE\n");
        return 1;
    }
    j->ode = true;
    bool failed = false;
    for (int i = 0; i < j->n_runs; i++) {
        const int rc = grade_fly(j, &j->runs[i]);
        if (rc) return rc;
        failed = failed || j->runs[i].status == SESSION_ERROR;
    }
    json_t *o = grade_json(j);
    int rc = 0;
    if (j->json_path) {
        if (output_json_file(o, j->json_path, j->msg, sizeof j->msg)) {
            fprintf(stderr, "autorot grade: %s\n", j->msg);
            rc = 1;
        }
    } else if (output_json_stdout(o)) {
        fprintf(stderr, "autorot grade: cannot write the JSON to stdout\n");
        rc = 1;
    }
    json_decref(o);
    if (!rc) grade_words(j);
    return rc ? rc : (failed ? 1 : 0);
}

int cmd_grade(int argc, char **argv)
{
    grade_job *j = calloc(1, sizeof *j);
    if (!j) {
        fprintf(stderr, "autorot grade: out of memory\n");
        return 1;
    }
    int rc = grade_check(j, argc, argv);
    if (rc < 0)
        rc = 0; /* --help */
    else if (rc == 0)
        rc = grade_all(j);
    for (int i = 0; i < j->n_runs; i++) {
        app_pilot_free(&j->runs[i].ap);
        telemetry_rows_free(&j->runs[i].kept);
        json_decref(j->runs[i].grade);
    }
    if (j->ode) world_system_close();
    app_optimal_free(&j->opt);
    free(j->L);
    free(j->sc);
    free(j);
    return rc;
}
