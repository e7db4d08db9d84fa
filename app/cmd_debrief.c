/* cmd_debrief.c: `autorot debrief SCENARIO --pilot P [--pilot P ...] [-o FILE.json]
 * [--plot FILE.png|.svg]` flies each pilot through the scenario (recordings included: a
 * trainee's attempts in a row), solves the optimal landing once, and measures each flight's
 * flare against the optimum's (app/debrief/flare_debrief.h, docs/debrief.md): JSON in pilots'
 * units with the differences in numbers and words, and the figure against height.
 *
 * Phases, as the replay's: every option, file and recording is checked before any work (bad
 * input exits 2 naming the option or file, the value and the allowed range); then the solve,
 * the flights, the measurement; last the figure and the JSON, each written whole or not at all.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/cli/output.h"
#include "app/commands.h"
#include "app/debrief/flare_debrief.h"
#include "app/run/app_pilot.h"
#include "app/run/run_io.h"
#include "app/run/run_summary.h"
#include "app/view/hv_inset.h"
#include "app/view/hv_source.h"
#include "input/recording.h"
#include "sim/base/version.h"
#include "sim/files/atomic_file.h"
#include "sim/model/units.h"
#include "sim/world/session.h"

static const cli_opt debrief_opts[] = {
    {"pilot", true,
     "hold, schedule, flight-test, optimal or recorded:FILE.csv; 1 to 7 times, one flight each "
     "(default: the scenario's pilot)"},
    {"output", true, "write the JSON to FILE.json (also -o; default: stdout)"},
    {"plot", true, "write the flare figure against height to FILE.png or FILE.svg"},
    {"aero", true, "induced flow and stall: modified (default) or simple"},
    {"no-rate-limits", false, "the optimum without the control rate limits (the paper's problem)"},
    {"hv", true,
     "the H-V diagram FILE.json (autorot hv's output) the failures are placed against (default: "
     "the H-V cache's for the scenario, computed the first time)"},
    {"no-hv", false, "no H-V diagram (and none computed)"},
};
#define DEBRIEF_NOPTS ((int)(sizeof debrief_opts / sizeof debrief_opts[0]))

const cli_command cmd_debrief_cli = {
    .name = "debrief",
    .opts = debrief_opts,
    .n_opts = DEBRIEF_NOPTS,
    .min_pos = 1,
    .max_pos = 1,
    .pos_names = "scenario file or name",
    .usage = "SCENARIO --pilot P [--pilot P ...] [-o FILE.json] [--plot FILE.png|.svg]",
    .what = "Flies each pilot through the scenario (a recording is flown again as recorded),\n"
            "solves the optimal landing once (a few seconds) and measures every flight's\n"
            "flare against the optimum's: the collective flare (where the collective starts\n"
            "its last sustained rise before the touchdown: height, time before the\n"
            "touchdown, airspeed, sink rate, rotor speed; peak, fastest rate, reserve), the\n"
            "cyclic flare (the nose-up attitude's start and peak), the rotor energy it spent\n"
            "and the touchdown, with the differences in numbers and in words. The figure\n"
            "shows collective, pitch, rotor speed and sink rate against height, the flare\n"
            "starts marked, with a table of each flight's figures. Definitions:\n"
            "docs/debrief.md. Each flight's failure is also placed against the helicopter's\n"
            "H-V diagram (from the H-V cache, computed the first time; --hv FILE, --no-hv).\n"
            "SCENARIO is a file or a name (autorot scenarios lists them).\n"
            "example: autorot debrief hover-600ft --pilot flight-test "
            "--pilot recorded:out/try1.csv -o out/debrief.json --plot out/flare.png",
    .summary = "each pilot's flare against the optimal landing's, in numbers, words and a figure",
    .complete = "@scenario",
};

/* One flight: its pilot, its rows and its summary. */
typedef struct debrief_run {
    const char *choice; /* the --pilot value, or the scenario's pilot's name */
    char label[FLARE_LABEL_MAX];
    app_pilot ap;
    telemetry_rows kept;
    session_status status;
    session_summary summary;
} debrief_run;

typedef struct debrief_job {
    cli c;
    cli_files files;
    const char *scenario_path, *json_path, *plot_path;
    int aero;
    bool rate_limits;
    scenario *sc;
    model m;
    int n_runs;
    debrief_run runs[FLARE_DEBRIEF_FLIGHTS_MAX];
    app_optimal opt;
    hv_source hv; /* the diagram the failures are placed against */
    bool ode;
    flare_debrief *fd;
    char msg[1600];
} debrief_job;

/* A flight's label: the pilot's name, a recording's file name without its directory and .csv;
 * a repeated label gets its flight's number. */
static void run_label(debrief_job *j, int i)
{
    debrief_run *r = &j->runs[i];
    if (r->ap.kind == SCENARIO_PILOT_RECORDED) {
        const char *base = strrchr(r->ap.recording_path, '/');
        base = base ? base + 1 : r->ap.recording_path;
        const char *dot = strrchr(base, '.');
        const int len = dot && dot != base ? (int)(dot - base) : (int)strlen(base);
        snprintf(r->label, sizeof r->label, "%.*s", len < 48 ? len : 48, base);
    } else {
        snprintf(r->label, sizeof r->label, "%s pilot", scenario_pilot_name(r->ap.kind));
    }
    for (int k = 0; k < i; k++)
        if (!strcmp(j->runs[k].label, r->label)) {
            char l[FLARE_LABEL_MAX];
            snprintf(l, sizeof l, "%.48s (%d)", r->label, i + 1);
            snprintf(r->label, sizeof r->label, "%s", l);
            break;
        }
}

/* Options, the scenario, the pilots and their recordings. Returns 0, 2 (printed) or -1 (--help
 * printed). */
static int debrief_check(debrief_job *j, int argc, char **argv)
{
    cli *c = &j->c;
    const char *pilots[FLARE_DEBRIEF_FLIGHTS_MAX];
    int status;
    if (cli_start(c, &cmd_debrief_cli, argc, argv, &status)) return status ? status : -1;
    j->scenario_path = c->pos[0];
    const int np = app_pilot_collect(c, debrief_opts, DEBRIEF_NOPTS, argc, argv, pilots,
                                     FLARE_DEBRIEF_FLIGHTS_MAX, "flights");
    static const char *const json_ext[] = {".json", NULL};
    j->json_path = cli_str(c, "output", NULL);
    j->plot_path = cli_str(c, "plot", NULL);
    if (np < 0 || cli_choice(c, "aero", model_aero_names(), 0, &j->aero)) {
        cli_print_error(c);
        return 2;
    }
    j->rate_limits = !cli_has(c, "no-rate-limits");
    if (app_load_scenario("debrief", j->scenario_path, &j->sc)) return 2;
    /* The files it reads and writes (app/cli/cli_files.h); each recording below. */
    cli_files *files = &j->files;
    const char *hv_path = cli_str(c, "hv", NULL);
    if (hv_path && cli_has(c, "no-hv")) {
        file_error_set(&c->err, "command line", 0, "--no-hv", NULL, "--hv FILE or --no-hv",
                       "--hv and --no-hv: choose one");
        cli_print_error(c);
        return 2;
    }
    if (cli_files_scenario(c, files, j->sc) ||
        (hv_path && cli_files_input(c, files, "--hv", hv_path)) ||
        (j->json_path && cli_files_output(c, files, "--output", j->json_path, json_ext)) ||
        (j->plot_path && cli_files_output(c, files, "--plot", j->plot_path, cli_image_exts))) {
        cli_print_error(c);
        return 2;
    }
    model_opts mo = {.aero = (model_aero)j->aero};
    model_init(&j->m, &j->sc->heli, j->sc->air_density_kg_m3, &mo);

    /* Each pilot through the shared --pilot check (cli holds one value at a time). */
    int k = 0;
    while (k < DEBRIEF_NOPTS && strcmp(debrief_opts[k].name, "pilot")) k++;
    j->n_runs = np > 0 ? np : 1;
    for (int i = 0; i < j->n_runs; i++) {
        debrief_run *r = &j->runs[i];
        c->value[k] = np > 0 ? pilots[i] : NULL;
        c->present[k] = np > 0;
        if (app_pilot_choose(c, j->sc, &r->ap) ||
            (r->ap.recording_path && cli_files_input(c, files, "--pilot", r->ap.recording_path))) {
            cli_print_error(c);
            return 2;
        }
        file_error ferr;
        if (app_pilot_check_failure(&r->ap, j->sc, &ferr)) { /* nobody to trigger a manual one */
            cli_report("debrief", &ferr);
            return 2;
        }
        r->choice = np > 0 ? pilots[i] : scenario_pilot_name(r->ap.kind);
        run_label(j, i);
        /* Every pilot but the optimal one (which needs the solve) now: a bad recording or a
         * flight-test pilot that cannot glide is bad input, found before the solve. */
        if (r->ap.kind == SCENARIO_PILOT_OPTIMAL) continue;
        const int prc = app_pilot_create(&r->ap, j->sc, &j->m, NULL, &ferr, j->msg, sizeof j->msg);
        if (prc == 2) cli_report("debrief", &ferr);
        if (prc == 1) fprintf(stderr, "autorot debrief: %s\n", j->msg);
        if (prc) return prc;
        if (app_pilot_check_failure(&r->ap, j->sc, &ferr)) {
            cli_report("debrief", &ferr);
            return 2;
        }
    }
    return 0;
}

/* One flight at 100 rows a second. Returns 0, 1 or 2 (printed). */
static int debrief_fly(debrief_job *j, debrief_run *r)
{
    if (!r->ap.have_pl) { /* the optimal pilot, after the solve */
        file_error ferr;
        const int prc =
            app_pilot_create(&r->ap, j->sc, &j->m, &j->opt, &ferr, j->msg, sizeof j->msg);
        if (prc == 2) cli_report("debrief", &ferr);
        if (prc == 1) fprintf(stderr, "autorot debrief: %s: %s\n", r->label, j->msg);
        if (prc) return prc;
    }
    return app_run_kept("debrief", r->label, j->sc, &j->m.opts, &r->ap, &r->kept, &r->status,
                        &r->summary);
}

/* Where the failure of a flight was against the H-V diagram: its height and speed at the
 * failure (the first row with the engine out), inside the unsafe region or not; null without a
 * diagram or a failure. words gets a sentence ("" for null). */
static json_t *debrief_hv_json(const debrief_job *j, const debrief_run *r, char *words, size_t size)
{
    words[0] = '\0';
    if (!j->hv.boundary) return json_null();
    const telemetry_row *f = NULL;
    for (int i = 0; i < r->kept.n && !f; i++)
        if (r->kept.rows[i].engine_failed != 0.0) f = &r->kept.rows[i];
    if (!f) return json_null();
    const bool in = hv_inset_contains(j->hv.boundary, j->hv.n, f->u_mps, f->height_m);
    json_t *o = json_object();
    json_object_set_new(o, "failure_height_ft", output_real(units_ft(f->height_m)));
    json_object_set_new(o, "failure_speed_kt", output_real(units_kt(f->u_mps)));
    json_object_set_new(o, "inside_unsafe_region", json_boolean(in));
    snprintf(words, size,
             "The failure at %.0f ft and %.0f kt was %s the H-V diagram's unsafe region%s.",
             units_ft(f->height_m), units_kt(f->u_mps), in ? "inside" : "outside",
             in ? " (from there even the optimal landing exceeds the touchdown limits)"
                : " (a safe landing existed from there)");
    return o;
}

static json_t *debrief_json(const debrief_job *j)
{
    json_t *o = json_object();
    json_object_set_new(o, "scenario", json_string(j->sc->path));
    json_object_set_new(o, "aero", json_string(model_aero_name(j->m.opts.aero)));
    const app_optimal *opt = &j->opt;
    json_t *oj = json_object();
    json_object_set_new(oj, "status", json_string(app_optimal_status_name(opt)));
    json_object_set_new(oj, "usable", json_boolean(opt->usable));
    json_object_set_new(oj, "solve_s", output_real(opt->solve_s));
    json_object_set_new(oj, "rate_limited", json_boolean(opt->usable && opt->so.rate_limited));
    if (!opt->usable) json_object_set_new(oj, "message", json_string(opt->message));
    json_object_set_new(o, "optimal_landing", oj);
    json_t *flights = json_array();
    for (int i = 0; i < j->n_runs; i++) {
        const debrief_run *r = &j->runs[i];
        json_t *f = flare_debrief_flight_json(j->fd, i);
        if (!f) continue;
        json_object_set_new(f, "pilot_choice", json_string(r->choice));
        json_t *run = json_object();
        run_summary_add(run, &r->summary, r->status);
        app_pilot_summary_add(&r->ap, run);
        json_object_set_new(f, "run", run);
        char words[256];
        json_object_set_new(f, "hv", debrief_hv_json(j, r, words, sizeof words));
        json_array_append_new(flights, f);
    }
    json_object_set_new(o, "flights", flights);
    json_object_set_new(o, "plot", j->plot_path ? json_string(j->plot_path) : json_null());
    hv_source_summary_add(&j->hv, o);
    json_object_set_new(o, "autorot_version", json_string(autorot_version()));
    return o;
}

/* The figure and the JSON, both or neither: the JSON goes to its temporary file first, then the
 * figure is written (atomically), then the JSON renamed into place; if that fails, the figure
 * just written is removed. Without -o the JSON goes to stdout once the figure is in place.
 * Returns 0 or 1 (printed). */
static int debrief_outputs(debrief_job *j)
{
    json_t *o = debrief_json(j);
    int rc = 0;
    atomic_file f;
    bool json_open = false;
    char *text = j->json_path
                     ? json_dumps(o, JSON_INDENT(1) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(12))
                     : NULL;
    if (j->json_path) {
        if (!text || atomic_file_open(&f, j->json_path) ||
            atomic_file_write(&f, text, strlen(text)) || atomic_file_write(&f, "\n", 1)) {
            if (text)
                fprintf(stderr, "autorot debrief: %s\n",
                        atomic_file_message(&f, j->msg, sizeof j->msg));
            else
                fprintf(stderr, "autorot debrief: cannot encode the JSON\n");
            atomic_file_abort(&f);
            rc = 1;
        } else {
            json_open = true;
        }
    }
    if (!rc && j->plot_path &&
        flare_debrief_figure_write(j->fd, j->plot_path, j->msg, sizeof j->msg)) {
        fprintf(stderr, "autorot debrief: %s\n", j->msg);
        rc = 1;
    }
    if (json_open) {
        if (rc) {
            atomic_file_abort(&f);
        } else if (atomic_file_commit(&f)) {
            fprintf(stderr, "autorot debrief: %s\n",
                    atomic_file_message(&f, j->msg, sizeof j->msg));
            if (j->plot_path) remove(j->plot_path);
            rc = 1;
        }
    }
    if (!rc && !j->json_path && output_json_stdout(o)) {
        fprintf(stderr, "autorot debrief: cannot write the JSON to stdout\n");
        rc = 1;
    }
    free(text);
    json_decref(o);
    return rc;
}

/* The solve, the flights, the measurement and the outputs. Returns 0, 1 or 2. */
static int debrief_run_all(debrief_job *j)
{
    const hv_source_def hd = {.cmd = "debrief",
                              .hv_path = cli_str(&j->c, "hv", NULL),
                              .off = cli_has(&j->c, "no-hv"),
                              .scenario_path = j->sc->path,
                              .aero = (model_aero)j->aero,
                              .compute = true};
    if (hv_source_open(&j->hv, &hd)) return 2;
    app_optimal_solve_reported(&j->opt, "debrief", "", ": the flights are debriefed alone", j->sc,
                               (model_aero)j->aero, j->rate_limits);
    if (world_system_init()) {
        fprintf(stderr, "autorot debrief: cannot initialise ODE\n");
        return 1;
    }
    j->ode = true;
    bool failed = false;
    for (int i = 0; i < j->n_runs; i++) {
        const int rc = debrief_fly(j, &j->runs[i]);
        if (rc) return rc;
        failed = failed || j->runs[i].status == SESSION_ERROR;
    }
    const trajectory *t = j->opt.usable ? &j->opt.so.landing.traj : NULL;
    j->fd = flare_debrief_create(j->sc, t, j->opt.so.height_at_failure_m, j->msg, sizeof j->msg);
    if (!j->fd) {
        fprintf(stderr, "autorot debrief: the optimal landing: %s\n", j->msg);
        return 1;
    }
    for (int i = 0; i < j->n_runs; i++) {
        const debrief_run *r = &j->runs[i];
        if (flare_debrief_add(j->fd, r->label, r->kept.rows, r->kept.n, &r->summary, j->msg,
                              sizeof j->msg)) {
            fprintf(stderr, "autorot debrief: %s: %s\n", r->label, j->msg);
            return 1;
        }
    }
    const int rc = debrief_outputs(j);
    for (int i = 0; i < flare_debrief_count(j->fd); i++) {
        char hv_words[256];
        json_decref(debrief_hv_json(j, &j->runs[i], hv_words, sizeof hv_words));
        fprintf(stderr, "autorot debrief: %s: %s%s%s\n", flare_debrief_label(j->fd, i),
                flare_debrief_words(j->fd, i), hv_words[0] ? " " : "", hv_words);
    }
    return rc ? rc : (failed ? 1 : 0);
}

int cmd_debrief(int argc, char **argv)
{
    debrief_job *j = calloc(1, sizeof *j);
    if (!j) {
        fprintf(stderr, "autorot debrief: out of memory\n");
        return 1;
    }
    int rc = debrief_check(j, argc, argv);
    if (rc < 0)
        rc = 0; /* --help */
    else if (rc == 0)
        rc = debrief_run_all(j);
    flare_debrief_destroy(j->fd);
    for (int i = 0; i < j->n_runs; i++) {
        app_pilot_free(&j->runs[i].ap);
        telemetry_rows_free(&j->runs[i].kept);
    }
    if (j->ode) world_system_close();
    app_optimal_free(&j->opt);
    hv_source_free(&j->hv);
    free(j->sc);
    free(j);
    return rc;
}
