/* cmd_sim.c: `autorot sim SCENARIO [--pilot P] [--aero A] [--telemetry FILE.csv]
 * [--record FILE.csv]` flies a scenario headless, from the powered trim through the failure to
 * a graded touchdown, writes the telemetry (and the pilot's inputs) and prints a JSON
 * summary. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/run/app_pilot.h"
#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/commands.h"
#include "app/cli/output.h"
#include "app/run/run_io.h"
#include "app/run/run_summary.h"
#include "app/view/live_ghost.h"
#include "app/view/live_replan.h"
#include "input/recording.h"
#include "sim/files/scenario.h"
#include "sim/files/telemetry.h"
#include "sim/model/units.h"
#include "sim/world/session.h"

static const cli_opt sim_opts[] = {
    {"pilot", true,
     "hold, schedule, flight-test, optimal or recorded:FILE.csv (default: the scenario's)"},
    {"aero", true, "induced flow and stall: modified (default) or simple"},
    {"telemetry", true, "write telemetry CSV to FILE (units in the header)"},
    {"telemetry-hz", true, "telemetry rows per second, 1 to 1000 (default 100)"},
    {"record", true, "write the pilot's inputs to FILE.csv (replay with --pilot recorded:FILE)"},
    {"no-rate-limits", false,
     "--pilot optimal: the ghost without the control rate limits (the paper's problem)"},
    {"live-ghost", false,
     "re-plan the optimal landing from the helicopter's state every 0.1 s of flight (the "
     "survivability gauge E*: telemetry columns and summary keys; the same on any machine)"},
};

/* One run of `autorot sim`: what the options asked for and what the run holds. */
typedef struct sim_job {
    cli c;
    int aero, every;
    bool live;
    const char *tpath, *rpath;
    scenario *sc;
    app_pilot ap;
    bool ap_chosen;
    model m;
    app_optimal opt;
    app_run_io io;
    live_ghost *lg;
    session *s;
    bool ode;
} sim_job;

/* The options and the scenario, every file checked before any work. Returns 0, or 2 after
 * printing why. */
static int sim_read_args(sim_job *j)
{
    cli *c = &j->c;
    if (cli_choice(c, "aero", model_aero_names(), 0, &j->aero)) {
        cli_print_error(c);
        return 2;
    }
    if (app_load_scenario("sim", c->pos[0], &j->sc)) return 2;
    j->rpath = cli_str(c, "record", NULL);
    j->tpath = cli_str(c, "telemetry", NULL);
    j->live = cli_has(c, "live-ghost");
    cli_files files = {0};
    const int bad = app_pilot_choose(c, j->sc, &j->ap);
    j->ap_chosen = bad == 0;
    if (bad || app_telemetry_rate(c, j->sc->physics_step_s, &j->every) ||
        cli_files_scenario(c, &files, j->sc) ||
        (j->ap.recording_path && cli_files_input(c, &files, "--pilot", j->ap.recording_path)) ||
        (j->tpath && cli_files_output(c, &files, "--telemetry", j->tpath, NULL)) ||
        (j->rpath && cli_files_output(c, &files, "--record", j->rpath, NULL))) {
        cli_print_error(c);
        return 2;
    }
    file_error ferr;
    if (app_pilot_check_failure(&j->ap, j->sc, &ferr)) {
        cli_report("sim", &ferr);
        return 2;
    }
    return 0;
}

/* The pilot (the optimal one solves its landing first), the output files and the live ghost.
 * Returns 0, 1 or 2 (bad input), after printing why. */
static int sim_prepare(sim_job *j, session_def *d)
{
    const model_opts mo = {.aero = (model_aero)j->aero};
    model_init(&j->m, &j->sc->heli, j->sc->air_density_kg_m3, &mo);
    if (j->ap.kind == SCENARIO_PILOT_OPTIMAL)
        app_optimal_solve_reported(
            &j->opt, "sim", "", NULL, j->sc, (model_aero)j->aero,
            !cli_has(&j->c, "no-rate-limits")); /* app_pilot_create says why */
    char msg[1024];
    file_error ferr;
    const int prc = app_pilot_create(&j->ap, j->sc, &j->m, &j->opt, &ferr, msg, sizeof msg);
    if (prc == 2 || (prc == 0 && app_pilot_check_failure(&j->ap, j->sc, &ferr))) {
        cli_report("sim", &ferr); /* bad input; or a recording that holds no failure step */
        return 2;
    }
    if (prc) {
        fprintf(stderr, "autorot sim: %s\n", msg);
        return 1;
    }
    pilot *flier = app_run_io_open(&j->io, "sim", j->sc, (model_aero)j->aero, &j->ap, j->tpath,
                                   j->rpath, j->live);
    if (!flier) return 1;
    if (j->live) {
        j->lg = live_ghost_create(j->sc, PLANNER_DETERMINISTIC, msg, sizeof msg);
        if (!j->lg) {
            fprintf(stderr, "autorot sim: the live ghost: %s\n", msg);
            return 1;
        }
        live_ghost_set_sink(j->lg, j->tpath ? &j->io.sink : NULL);
    }
    session_def_default(d);
    d->sc = j->sc;
    d->opts = mo;
    d->pilot = flier;
    d->telemetry_every = j->every;
    if (j->lg) {
        d->on_row = j->tpath ? live_ghost_row : NULL;
        d->row_ctx = j->lg;
    } else {
        d->on_row = j->tpath ? telemetry_file_row : NULL;
        d->row_ctx = &j->io.sink;
    }
    app_pilot_session_setup(&j->ap, d);
    return 0;
}

/* The flight to its end (the live ghost fed after every step). Returns 0 with *st, or 1 or 2
 * (the scenario cannot be flown from its start) after printing why. */
static int sim_fly(sim_job *j, session_def *d, session_status *st)
{
    if (world_system_init()) {
        fprintf(stderr, "autorot sim: cannot initialise ODE\n");
        return 1;
    }
    j->ode = true;
    char msg[1024];
    file_error start_err;
    file_error_clear(&start_err);
    d->bad_input = &start_err;
    j->s = session_create(d, msg, sizeof msg);
    if (!j->s) {
        if (start_err.message[0]) {
            cli_report("sim", &start_err);
            return 2;
        }
        fprintf(stderr, "autorot sim: %s\n", msg);
        return 1;
    }
    if (!j->lg) {
        *st = session_run(j->s);
    } else if (live_replan_fly(j->s, j->lg, NULL, st, msg, sizeof msg)) {
        /* the loop the window's debrief flies too (app/view/live_replan.h) */
        fprintf(stderr, "autorot sim: %s\n", msg);
        return 1;
    }
    const file_error *rec_err = pilot_recorded_input_error(&j->ap.pl);
    if (rec_err) { /* the recording is too short: bad input, and no output */
        cli_report("sim", rec_err);
        return 2;
    }
    const session_summary *sum = session_get_summary(j->s);
    if (sum->message[0]) fprintf(stderr, "autorot sim: %s\n", sum->message);
    return 0;
}

/* The files, then the summary on stdout naming only the files in place. Returns the exit
 * status. */
static int sim_outputs(sim_job *j, session_status st)
{
    json_t *o = json_object();
    json_object_set_new(o, "scenario", json_string(j->sc->path));
    json_object_set_new(o, "pilot", json_string(j->ap.pl.name));
    json_object_set_new(o, "aero", json_string(model_aero_name(j->m.opts.aero)));
    run_summary_add(o, session_get_summary(j->s), st);
    app_pilot_summary_add(&j->ap, o);
    if (j->lg) live_ghost_summary_add(j->lg, o);
    int rc = st == SESSION_ERROR ? 1 : 0;
    if (app_run_io_commit(&j->io)) rc = 1;
    if (j->tpath)
        json_object_set_new(o, "telemetry",
                            j->io.telemetry_written ? json_string(j->tpath) : json_null());
    if (j->rpath)
        json_object_set_new(o, "recording",
                            j->io.record_written ? json_string(j->rpath) : json_null());
    if (j->opt.attempted) {
        json_object_set_new(o, "optimal_status", json_string(app_optimal_status_name(&j->opt)));
        json_object_set_new(o, "optimal_solve_s", output_real(j->opt.solve_s));
    }
    output_json_stdout(o);
    json_decref(o);
    return rc;
}

static void sim_job_free(sim_job *j)
{
    app_run_io_close(&j->io); /* nothing flown: leave no file behind */
    session_destroy(j->s);
    live_ghost_destroy(j->lg);
    if (j->ode) world_system_close();
    if (j->ap_chosen) app_pilot_free(&j->ap);
    app_optimal_free(&j->opt);
    free(j->sc);
}

const cli_command cmd_sim_cli = {
    .name = "sim",
    .opts = sim_opts,
    .n_opts = (int)(sizeof sim_opts / sizeof sim_opts[0]),
    .min_pos = 1,
    .max_pos = 1,
    .pos_names = "scenario file or name",
    .usage = "SCENARIO [--pilot P] [--aero A] [--telemetry FILE.csv] [--record FILE.csv]",
    .what = "Flies a scenario headless on the fixed physics step: powered trim, the\n"
            "power failure, the pilot's autorotation, and a touchdown graded safe, hard\n"
            "or crash. Prints a JSON summary (verdict, reason, touchdown speeds,\n"
            "attitude and rotor rpm, time_s from the failure to the touchdown).\n"
            "The optimal pilot solves the optimal landing first (a few seconds) and\n"
            "tracks it, re-planned from its own state every 0.1 s of flight time\n"
            "(the same flight on every run); --record writes the inputs of any\n"
            "pilot, and --pilot recorded:FILE flies them again to the same\n"
            "telemetry, bit for bit.\n"
            "SCENARIO is a file or a name (autorot scenarios lists them).\n"
            "example: autorot sim default --pilot flight-test --telemetry out/telemetry.csv",
    .summary = "fly a scenario headless to a graded touchdown, with telemetry",
    .complete = "@scenario",
};

int cmd_sim(int argc, char **argv)
{
    sim_job *j = calloc(1, sizeof *j);
    if (!j) {
        fprintf(stderr, "autorot sim: out of memory\n");
        return 1;
    }
    int rc;
    session_def d;
    session_status st = SESSION_ERROR;
    if (cli_start(&j->c, &cmd_sim_cli, argc, argv, &rc)) {
        free(j);
        return rc;
    }
    if (!(rc = sim_read_args(j)) && !(rc = sim_prepare(j, &d)) && !(rc = sim_fly(j, &d, &st)))
        rc = sim_outputs(j, st);
    sim_job_free(j);
    free(j);
    return rc;
}
