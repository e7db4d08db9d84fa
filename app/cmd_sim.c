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

int cmd_sim(int argc, char **argv)
{
    cli c;
    if (cli_parse(&c, "sim", sim_opts, (int)(sizeof sim_opts / sizeof sim_opts[0]), argc, argv, 1,
                  1, "scenario file")) {
        cli_print_error(&c);
        return 2;
    }
    if (c.help) {
        cli_print_help(
            &c, "SCENARIO.json [--pilot P] [--aero A] [--telemetry FILE.csv] [--record FILE.csv]",
            "Flies a scenario headless on the fixed physics step: powered trim, the\n"
            "power failure, the pilot's autorotation, and a touchdown graded safe, hard\n"
            "or crash. Prints a JSON summary (verdict, reason, touchdown speeds,\n"
            "attitude and rotor rpm, time_s from the failure to the touchdown).\n"
            "The optimal pilot solves the optimal landing first (a few seconds) and\n"
            "tracks it, re-planned from its own state every 0.1 s of flight time\n"
            "(the same flight on every run); --record writes the inputs of any\n"
            "pilot, and --pilot recorded:FILE flies them again to the same\n"
            "telemetry, bit for bit.\n"
            "example: autorot sim scenarios/default.json --pilot flight-test "
            "--telemetry out/telemetry.csv");
        return 0;
    }
    int aero;
    if (cli_choice(&c, "aero", model_aero_names(), 0, &aero)) {
        cli_print_error(&c);
        return 2;
    }
    scenario *sc;
    if (app_load_scenario("sim", c.pos[0], &sc)) return 2;
    file_error ferr;
    app_pilot ap;
    const char *rpath = cli_str(&c, "record", NULL);
    const char *tpath = cli_str(&c, "telemetry", NULL);
    int every;
    cli_files files = {0};
    if (app_pilot_choose(&c, sc, &ap) || app_telemetry_rate(&c, sc->physics_step_s, &every) ||
        cli_files_input(&c, &files, "the scenario file", sc->path) ||
        cli_files_input(&c, &files, "its helicopter file", sc->heli_path) ||
        (ap.recording_path && cli_files_input(&c, &files, "--pilot", ap.recording_path)) ||
        (tpath && cli_files_output(&c, &files, "--telemetry", tpath, NULL)) ||
        (rpath && cli_files_output(&c, &files, "--record", rpath, NULL))) {
        cli_print_error(&c);
        free(sc);
        return 2;
    }
    if (app_pilot_check_failure(&ap, sc, &ferr)) {
        cli_report("sim", &ferr);
        free(sc);
        return 2;
    }
    int rc = 1;
    char msg[1024];
    model m;
    model_opts mo = {.aero = (model_aero)aero};
    model_init(&m, &sc->heli, sc->air_density_kg_m3, &mo);
    app_optimal opt = {0};
    app_run_io io = {0};
    session *s = NULL;
    live_ghost *lg = NULL;
    const bool live = cli_has(&c, "live-ghost");
    bool ode = false;

    if (ap.kind == SCENARIO_PILOT_OPTIMAL)
        app_optimal_solve_reported(&opt, "sim", "", NULL, sc, (model_aero)aero,
                                   !cli_has(&c, "no-rate-limits")); /* app_pilot_create says why */
    const int prc = app_pilot_create(&ap, sc, &m, &opt, &ferr, msg, sizeof msg);
    if (prc == 2) {
        cli_report("sim", &ferr);
        rc = 2;
        goto done;
    }
    if (prc) {
        fprintf(stderr, "autorot sim: %s\n", msg);
        goto done;
    }
    if (app_pilot_check_failure(&ap, sc, &ferr)) { /* the recording holds no failure step */
        cli_report("sim", &ferr);
        rc = 2;
        goto done;
    }
    pilot *flier = app_run_io_open(&io, "sim", sc, (model_aero)aero, &ap, tpath, rpath, live);
    if (!flier) goto done;
    if (live) {
        lg = live_ghost_create(sc, PLANNER_DETERMINISTIC, msg, sizeof msg);
        if (!lg) {
            fprintf(stderr, "autorot sim: the live ghost: %s\n", msg);
            goto done;
        }
        live_ghost_set_sink(lg, tpath ? &io.sink : NULL);
    }
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.opts = mo;
    d.pilot = flier;
    d.telemetry_every = every;
    d.on_row = lg ? (tpath ? live_ghost_row : NULL) : tpath ? telemetry_file_row : NULL;
    d.row_ctx = lg ? (void *)lg : (void *)&io.sink;
    app_pilot_session_setup(&ap, &d);
    if (world_system_init()) {
        fprintf(stderr, "autorot sim: cannot initialise ODE\n");
        goto done;
    }
    ode = true;
    file_error start_err;
    file_error_clear(&start_err);
    d.bad_input = &start_err;
    s = session_create(&d, msg, sizeof msg);
    if (!s) {
        if (start_err.message[0]) {
            cli_report("sim", &start_err);
            rc = 2;
        } else {
            fprintf(stderr, "autorot sim: %s\n", msg);
        }
        goto done;
    }
    session_status st;
    if (!lg) {
        st = session_run(s);
    } else { /* session_run's loop, the live ghost fed after every step */
        do {
            st = session_step(s);
            if (st != SESSION_ERROR && live_ghost_after_step(lg, s)) {
                fprintf(stderr, "autorot sim: out of memory recording the live ghost's flight\n");
                goto done;
            }
        } while (st == SESSION_RUNNING);
    }
    const session_summary *sum = session_get_summary(s);
    const file_error *rec_err = pilot_recorded_input_error(&ap.pl);
    if (rec_err) { /* the recording is too short: bad input, and no output */
        cli_report("sim", rec_err);
        rc = 2;
        goto done;
    }
    if (sum->message[0]) fprintf(stderr, "autorot sim: %s\n", sum->message);

    json_t *o = json_object();
    json_object_set_new(o, "scenario", json_string(sc->path));
    json_object_set_new(o, "pilot", json_string(ap.pl.name));
    json_object_set_new(o, "aero", json_string(model_aero_name(m.opts.aero)));
    run_summary_add(o, sum, st);
    app_pilot_summary_add(&ap, o);
    if (lg) live_ghost_summary_add(lg, o);
    rc = st == SESSION_ERROR ? 1 : 0;
    /* Files first: the summary names only those in place (null for one that failed). */
    if (app_run_io_commit(&io)) rc = 1;
    if (tpath)
        json_object_set_new(o, "telemetry",
                            io.telemetry_written ? json_string(tpath) : json_null());
    if (rpath)
        json_object_set_new(o, "recording", io.record_written ? json_string(rpath) : json_null());
    if (opt.attempted) {
        json_object_set_new(o, "optimal_status", json_string(app_optimal_status_name(&opt)));
        json_object_set_new(o, "optimal_solve_s", output_real(opt.solve_s));
    }
    output_json_stdout(o);
    json_decref(o);
done:
    app_run_io_close(&io); /* nothing flown: leave no file behind */
    session_destroy(s);
    live_ghost_destroy(lg);
    if (ode) world_system_close();
    app_pilot_free(&ap);
    app_optimal_free(&opt);
    free(sc);
    return rc;
}
