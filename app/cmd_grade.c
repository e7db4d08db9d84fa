/* cmd_grade.c: `autorot grade LESSON --pilot P [--pilot P ...] [-o FILE.json]` flies each pilot
 * through the lesson (a recording is flown again as recorded: a trainee's window flight) and
 * grades every flight against the lesson's standards and gates (app/lesson/lesson_grade.h,
 * docs/lessons.md): per pilot the grade on Transport Canada's 4-point scale, passed, each
 * standard measured against its tolerance, the gates and at most three tips.
 *
 * Each flight is app/lesson/lesson_fly.h's, the one the window's finish flies from the
 * trainee's recording: a window flight's grade and this command's on its recording are the
 * same bytes. --logbook [FILE] records every graded flight with its grades in the logbook
 * (docs/logbook.md: one transaction a flight; a recording already there, a window flight's,
 * is not recorded twice; a headless pilot's controls are recorded for it), for --trainee NAME
 * (default: the logbook's last trainee), beside any window writing to it (its busy timeout).
 *
 * Phases, as the debrief's: the lesson, its scenario, every option, file and recording, and
 * the logbook, are checked before any work (bad input exits 2 naming the file or option, the
 * value and what is allowed); then the optimal landing when a pilot or a standard needs it, the
 * flights and the grades; last the JSON, written whole or not at all, and the logbook's rows.
 */
#define _DEFAULT_SOURCE /* realpath */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/cli/output.h"
#include "app/commands.h"
#include "app/lesson/lesson_fly.h"
#include "app/lesson/lesson_grade.h"
#include "app/lesson/lesson_open.h"
#include "app/run/app_pilot.h"
#include "app/run/run_io.h"
#include "app/run/run_summary.h"
#include "input/recording.h"
#include "logbook/logbook.h"
#include "sim/base/version.h"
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
    {"logbook", false,
     "record each graded flight with its grades in the logbook: --logbook the default "
     "($XDG_DATA_HOME/autorot/logbook.sqlite), --logbook FILE (after LESSON) or --logbook=FILE "
     "another"},
    {"trainee", true,
     "whose flights they are, with --logbook (default: the logbook's last trainee)"},
};
#define GRADE_NOPTS ((int)(sizeof grade_opts / sizeof grade_opts[0]))

const cli_command cmd_grade_cli = {
    .name = "grade",
    .opts = grade_opts,
    .n_opts = GRADE_NOPTS,
    .min_pos = 1,
    .max_pos = 1,
    .pos_names = "lesson",
    .usage = "LESSON --pilot P [--pilot P ...] [-o FILE.json] [--logbook[=FILE] [--trainee NAME]]",
    .what = "Flies each pilot through the lesson (its scenario with the lesson's start and\n"
            "failure; a recording of a window flight is flown again as recorded) and grades\n"
            "the flight against the lesson's standards and gates: each standard's measure\n"
            "against its tolerance, met or missed, a mark on Transport Canada's 4-point scale\n"
            "(4 well executed, 3 minor errors, 2 major, 1 critical), the lesson's grade set\n"
            "by the weakest, and at most three tips from the handbook's common errors.\n"
            "LESSON is a name (autorot lessons lists them) or a lesson file. A recording's\n"
            "grade is the window's, byte for byte. --logbook records the graded flights\n"
            "in the logbook (autorot logbook progress shows them). Definitions:\n"
            "docs/lessons.md.\n"
            "example: autorot grade straight-in --pilot optimal --pilot "
            "recorded:out/try1.csv -o out/grade.json",
    .summary = "grade pilots' flights of a lesson against its standards",
    .complete = "@lesson",
    .optional_values = (const char *const[]){"logbook", NULL},
};

typedef struct grade_run {
    const char *choice;
    app_pilot ap;
    lesson_flight fl;
    char uid[LOGBOOK_UID_MAX];  /* --logbook: the flight's */
    char rec[LOGBOOK_PATH_MAX]; /* --logbook, a headless pilot: its controls recorded here */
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
    logbook *lb; /* --logbook */
    char trainee[LOGBOOK_TEXT_MAX];
    char msg[1600];
} grade_job;

/* --logbook [FILE] and --trainee: the logbook opened (created, migrated, its dead windows'
 * flights marked interrupted) and proved writable, the trainee taken, before any work. Returns
 * 0, 2 (refused: bad input, printed) or 1 (cannot be written, printed). */
static int grade_open_logbook(grade_job *j)
{
    cli *c = &j->c;
    const char *trainee = cli_str(c, "trainee", NULL);
    if (!cli_has(c, "logbook")) {
        if (!trainee) return 0;
        file_error_set(&c->err, "command line", 0, "--trainee", trainee, "--trainee with --logbook",
                       "--trainee says whose flights go into the logbook: give --logbook too");
        cli_print_error(c);
        return 2;
    }
    const char *given = cli_str(c, "logbook", NULL);
    char path[LOGBOOK_PATH_MAX];
    logbook_error err;
    if (trainee && logbook_trainee_name_check(trainee, &err)) {
        file_error_set(&c->err, "command line", 0, "--trainee", trainee, "1 to 100 printable bytes",
                       "%s", err.message);
        cli_print_error(c);
        return 2;
    }
    if (given)
        snprintf(path, sizeof path, "%s", given);
    else if (logbook_default_path(path, sizeof path, &err)) {
        fprintf(stderr, "autorot grade: %s\n", err.message);
        return 1;
    }
    if (j->json_path && !strcmp(j->json_path, path)) {
        file_error_set(&c->err, "command line", 0, "--output", j->json_path,
                       "a file other than the logbook", "would overwrite the logbook");
        cli_print_error(c);
        return 2;
    }
    logbook_def d;
    logbook_def_default(&d);
    d.path = path;
    j->lb = logbook_open(&d, &err);
    if (j->lb && logbook_check_writable(j->lb, &err) == 0) {
        if (trainee)
            snprintf(j->trainee, sizeof j->trainee, "%s", trainee);
        else if (logbook_default_trainee(j->lb, j->trainee, sizeof j->trainee, &err))
            goto fail;
        if (logbook_use_trainee(j->lb, j->trainee, &err) == 0) return 0;
    }
fail:;
    const bool bad = err.status == LOGBOOK_REFUSED || err.status == LOGBOOK_BAD_VALUE;
    if (bad && given) {
        file_error_set(&c->err, "command line", 0, "--logbook", given, "an autorot logbook FILE",
                       "%s", err.message);
        cli_print_error(c);
    } else {
        fprintf(stderr, "autorot grade: the logbook: %s\n", err.message);
    }
    return bad ? 2 : 1;
}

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
    j->need_optimum = lesson_needs_optimum(j->L);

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
    return grade_open_logbook(j);
}

/* A headless pilot's controls recorded for the logbook: recordings/grade-UID.csv, put in
 * place when the flight is done, then stored by its hash. Returns 0, or 1 (printed). */
static int grade_record_open(grade_job *j, grade_run *r, recording_writer *rw)
{
    logbook_new_uid(r->uid, sizeof r->uid);
    if (r->ap.kind == SCENARIO_PILOT_RECORDED) return 0; /* the recording is the flight's */
    snprintf(r->rec, sizeof r->rec, "%.900s/recordings/grade-%s.csv", logbook_dir(j->lb), r->uid);
    const recording_meta meta = {.aero = j->m.opts.aero,
                                 .failure_source = RECORDING_FAILURE_SCENARIO};
    char dir[LOGBOOK_PATH_MAX + 16];
    snprintf(dir, sizeof dir, "%s/recordings", logbook_dir(j->lb));
    if (app_mkdirs(dir) == 0 && recording_writer_open(rw, r->rec, j->sc, &meta) == 0) return 0;
    fprintf(stderr, "autorot grade: the logbook: %s\n",
            atomic_file_message(&rw->f, j->msg, sizeof j->msg));
    r->rec[0] = '\0';
    return 1;
}

/* One flight, its rows every 10 ms, and its grade (lesson_fly). Returns 0, 1 or 2 (printed). */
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
    recording_writer rw;
    bool rec = false;
    if (j->lb) {
        if (grade_record_open(j, r, &rw)) return 1;
        rec = r->rec[0] != '\0';
    }
    int rc = lesson_fly(j->L, j->sc, &j->m, &r->ap, &j->opt, rec ? &rw : NULL, &r->fl, &ferr,
                        j->msg, sizeof j->msg);
    if (rec) {
        if (rc == 0 && recording_writer_commit(&rw)) {
            fprintf(stderr, "autorot grade: the logbook: %s\n",
                    atomic_file_message(&rw.f, j->msg, sizeof j->msg));
            r->rec[0] = '\0';
            return 1;
        }
        if (rc) {
            recording_writer_abort(&rw);
            r->rec[0] = '\0';
        }
    }
    if (rc == 2) cli_report("grade", &ferr);
    if (rc == 1) fprintf(stderr, "autorot grade: %s: %s\n", r->choice, j->msg);
    if (rc == 0 && r->fl.summary.message[0])
        fprintf(stderr, "autorot grade: %s: %s\n", r->choice, r->fl.summary.message);
    return rc;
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
        json_t *g = json_deep_copy(r->fl.grade);
        json_object_set_new(g, "pilot", json_string(r->choice));
        json_t *run = json_object();
        run_summary_add(run, &r->fl.summary, r->fl.status);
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
        const json_t *g = j->runs[i].fl.grade;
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

/* A path made absolute (as the window stores them: replay finds them from anywhere). */
static void absolute(const char *path, char *out, size_t size)
{
    char real[4096];
    snprintf(out, size, "%.1000s", realpath(path, real) ? real : path);
}

/* One graded flight into the logbook, in one transaction: its recording stored by its hash
 * (a recording already there, a window flight's, is not recorded twice), its summary with the
 * grade under "lesson". Returns 0 (recorded: *recorded, or already there), or 1 (printed). */
static int grade_log(grade_job *j, const grade_run *r, bool *recorded)
{
    *recorded = false;
    const char *file = r->ap.kind == SCENARIO_PILOT_RECORDED ? r->ap.recording_path : r->rec;
    char rel[LOGBOOK_PATH_MAX], hash[17], stored[LOGBOOK_PATH_MAX];
    logbook_error err;
    if (!file[0] ||
        logbook_store_recording(logbook_path(j->lb), file, rel, sizeof rel, hash, &err)) {
        fprintf(stderr, "autorot grade: the logbook: %s: %s\n", r->choice,
                file[0] ? err.message : "no recording");
        return 1;
    }
    snprintf(stored, sizeof stored, "%.900s/%.150s", logbook_dir(j->lb), rel);
    const recording_failure_source fs =
        r->ap.have_rec ? r->ap.rec.meta.failure_source : RECORDING_FAILURE_SCENARIO;
    static const char *const failure[] = {"scenario", "key", "random"};
    char device[LOGBOOK_TEXT_MAX], scen[LOGBOOK_PATH_MAX], heli[LOGBOOK_PATH_MAX], sh[24], hh[17];
    snprintf(device, sizeof device, "autorot grade --pilot %.200s",
             r->ap.kind == SCENARIO_PILOT_RECORDED ? "recorded" : r->choice);
    absolute(j->sc->path, scen, sizeof scen);
    absolute(j->sc->heli_path, heli, sizeof heli);
    snprintf(sh, sizeof sh, "%016llx", (unsigned long long)j->sc->hash);
    const bool have_hh = logbook_hash_file(j->sc->heli_path, hh) == 0;
    const bool partial = r->ap.have_rec && r->ap.rec.partial;
    /* The summary as the window's: the run's keys, who flew it, and the grade. */
    json_t *o = json_object();
    json_object_set_new(o, "scenario", json_string(j->sc->path));
    json_object_set_new(o, "pilot", json_string(r->choice));
    json_object_set_new(o, "aero", json_string(model_aero_name(j->m.opts.aero)));
    run_summary_add(o, &r->fl.summary, r->fl.status);
    json_object_set_new(o, "complete", json_boolean(!partial));
    json_object_set_new(o, "failure", json_string(failure[fs]));
    json_object_set_new(o, "input_device", json_string(device));
    json_object_set_new(o, "recording", json_string(stored));
    json_object_set_new(o, "trainee", json_string(j->trainee));
    json_object_set_new(o, "logbook_flight", json_string(r->uid));
    json_object_set_new(o, "lesson", json_deep_copy(r->fl.grade));
    char *text = json_dumps(o, JSON_COMPACT);
    const bool have_text = text != NULL;
    json_decref(o);
    const logbook_start st = {.uid = r->uid,
                              .trainee = j->trainee,
                              .lesson = j->L->name,
                              .scenario = scen,
                              .scenario_name = j->sc->name,
                              .scenario_hash = sh,
                              .helicopter = heli,
                              .helicopter_hash = have_hh ? hh : NULL,
                              .autorot_version = autorot_version(),
                              .input_device = device,
                              .failure_mode = failure[fs],
                              .recording = stored};
    const logbook_end end = {.uid = r->uid,
                             .summary_json = text,
                             .recording = stored,
                             .recording_hash = hash,
                             .recording_partial = partial};
    bool skipped = false;
    const int rc = have_text ? logbook_record_flight(j->lb, &st, &end, &skipped, &err) : -1;
    free(text);
    if (rc) {
        fprintf(stderr, "autorot grade: the logbook: %s: %s\n", r->choice,
                have_text ? err.message : "out of memory");
        return 1;
    }
    if (skipped)
        fprintf(stderr,
                "autorot grade: the logbook: %s: already in the logbook (a flight there has "
                "this recording: the same flight)\n",
                r->choice);
    *recorded = !skipped;
    return 0;
}

static int grade_log_all(grade_job *j)
{
    int n = 0, rc = 0;
    for (int i = 0; i < j->n_runs; i++) {
        bool recorded;
        if (grade_log(j, &j->runs[i], &recorded))
            rc = 1;
        else
            n += recorded;
    }
    fprintf(stderr, "autorot grade: the logbook %s: %d flight(s) of %s recorded for %s\n",
            logbook_path(j->lb), n, j->L->name, j->trainee);
    return rc;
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
        failed = failed || j->runs[i].fl.status == SESSION_ERROR;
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
    if (!rc && j->lb) rc = grade_log_all(j);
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
        lesson_flight_free(&j->runs[i].fl);
        if (j->runs[i].rec[0]) unlink(j->runs[i].rec); /* stored by its hash, or not wanted */
    }
    logbook_close(j->lb);
    if (j->ode) world_system_close();
    app_optimal_free(&j->opt);
    free(j->L);
    free(j->sc);
    free(j);
    return rc;
}
