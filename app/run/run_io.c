/* run_io.c: see run_io.h. */
#define _POSIX_C_SOURCE 200809L
#include "app/run/run_io.h"

#include <errno.h>
#include <math.h>
#include <sys/stat.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/cli.h"
#include "app/cli/cli_find.h"
#include "sim/files/atomic_file.h"

/* A file's failure (its path and failing step) as "autorot CMD: ...". */
static void report_file(const char *cmd, const atomic_file *f)
{
    char msg[1024];
    fprintf(stderr, "autorot %s: %s\n", cmd, atomic_file_message(f, msg, sizeof msg));
}

int app_load_scenario(const char *cmd, const char *path, scenario **out)
{
    *out = NULL;
    scenario *sc = malloc(sizeof *sc);
    if (!sc) {
        fprintf(stderr, "autorot %s: out of memory\n", cmd);
        return 2;
    }
    file_error ferr;
    char found[CLI_FIND_PATH_MAX];
    if (cli_find_file(CLI_FIND_SCENARIO, path, found, sizeof found, &ferr) ||
        scenario_load(found, sc, &ferr)) {
        cli_report(cmd, &ferr);
        free(sc);
        return 2;
    }
    *out = sc;
    return 0;
}

void app_optimal_solve_reported(app_optimal *o, const char *cmd, const char *what,
                                const char *unusable_note, const scenario *sc, model_aero aero,
                                bool rate_limits)
{
    fprintf(stderr, "autorot %s: solving the optimal landing%s...\n", cmd, what);
    app_optimal_solve(o, sc, aero, rate_limits);
    app_optimal_report(o, cmd, unusable_note);
}

void app_optimal_report(const app_optimal *o, const char *cmd, const char *unusable_note)
{
    if (!o->usable) {
        if (unusable_note)
            fprintf(stderr, "autorot %s: no optimal landing (%s)%s\n", cmd, o->message,
                    unusable_note);
        return;
    }
    if (o->so.fallback[0]) fprintf(stderr, "autorot %s: %s\n", cmd, o->so.fallback);
    fprintf(stderr, "autorot %s: optimal landing: %s in %.1f s, E = %.2f\n", cmd,
            app_optimal_status_name(o), o->solve_s, o->so.landing.ocp.objective);
}

pilot *app_run_io_open(app_run_io *io, const char *cmd, const scenario *sc, model_aero aero,
                       app_pilot *ap, const char *telemetry_path, const char *record_path,
                       bool gauge_columns)
{
    memset(io, 0, sizeof *io);
    io->cmd = cmd;
    io->telemetry_path = telemetry_path;
    io->record_path = record_path;
    char msg[1024];
    pilot *flier = &ap->pl;
    if (record_path) {
        io->rec_open = true;
        const recording_meta meta = {.aero = aero,
                                     .failure_source = ap->have_rec ? ap->rec.meta.failure_source
                                                                    : RECORDING_FAILURE_SCENARIO};
        if (recording_writer_open(&io->rw, record_path, sc, &meta) ||
            pilot_recorder_create(&io->recorder, &ap->pl, &io->rw, &sc->heli, msg, sizeof msg)) {
            if (io->rw.f.error)
                report_file(cmd, &io->rw.f);
            else
                fprintf(stderr, "autorot %s: %s\n", cmd, msg);
            return NULL;
        }
        io->have_recorder = true;
        flier = &io->recorder;
    }
    if (telemetry_path) {
        io->sink_open = true;
        if ((gauge_columns ? telemetry_file_open_gauge : telemetry_file_open)(&io->sink,
                                                                              telemetry_path)) {
            report_file(cmd, &io->sink.f);
            return NULL;
        }
    }
    return flier;
}

int app_run_io_commit(app_run_io *io)
{
    int rc = 0;
    if (io->sink_open) {
        io->sink_open = false;
        if (telemetry_file_commit(&io->sink)) {
            report_file(io->cmd, &io->sink.f);
            rc = 1;
        } else {
            io->telemetry_written = true;
        }
    }
    if (io->rec_open) {
        io->rec_open = false;
        if (recording_writer_commit(&io->rw)) {
            report_file(io->cmd, &io->rw.f);
            rc = 1;
        } else {
            io->record_written = true;
        }
    }
    return rc;
}

void app_run_io_close(app_run_io *io)
{
    if (io->sink_open) telemetry_file_abort(&io->sink); /* nothing flown: leave no file */
    if (io->rec_open) recording_writer_abort(&io->rw);
    io->sink_open = io->rec_open = false;
    if (io->have_recorder) pilot_destroy(&io->recorder);
    io->have_recorder = false;
}

int app_telemetry_every(double hz, double physics_step_s)
{
    const int every = (int)(1.0 / (hz * physics_step_s) + 0.5);
    return every < 1 ? 1 : every;
}

int app_telemetry_rate(cli *c, double physics_step_s, int *every)
{
    double hz;
    if (cli_number(c, "telemetry-hz", 1, 1000, "Hz", 100, &hz)) return -1;
    const double step_hz = 1.0 / physics_step_s, steps = step_hz / hz;
    const double n = floor(steps + 0.5);
    /* A rate as the messages print it (333.333, or 333.3, for a row every 3 steps of 1 ms) is
     * that rate: its row interval is a whole number of steps to a thousandth of a step, so
     * that a thousand rows drift from the rate asked for by less than one step. */
    if (n >= 1.0 && fabs(steps - n) <= 1e-3) {
        *every = (int)n;
        if (fabs(n / steps - 1.0) > 1e-9)
            fprintf(stderr, "autorot %s: telemetry at %.9g Hz, a row every %.0f physics steps\n",
                    c->command, step_hz / n, n);
        return 0;
    }
    /* The two nearest rates the step gives (a row every lo or hi steps). */
    const double lo = fmax(1.0, floor(steps)), hi = lo + 1.0;
    if (!cli_has(c, "telemetry-hz")) {
        *every = app_telemetry_every(hz, physics_step_s);
        fprintf(stderr,
                "autorot %s: telemetry at %.6g Hz, a row every %d physics steps of %g s (the "
                "step does not give 100 Hz)\n",
                c->command, step_hz / *every, *every, physics_step_s);
        return 0;
    }
    char allowed[192];
    snprintf(allowed, sizeof allowed,
             "%.6g Hz divided by a whole number (the scenario's %g s physics step): %.6g, "
             "%.6g, %.6g, ...",
             step_hz, physics_step_s, step_hz, step_hz / 2.0, step_hz / 3.0);
    if (steps < 1.0)
        return file_error_set(&c->err, "command line", 0, "--telemetry-hz",
                              cli_str(c, "telemetry-hz", ""), allowed,
                              "the scenario's %g s physics step gives at most %.6g rows per "
                              "second, one per step (allowed: %s)",
                              physics_step_s, step_hz, allowed);
    return file_error_set(&c->err, "command line", 0, "--telemetry-hz",
                          cli_str(c, "telemetry-hz", ""), allowed,
                          "is not a whole number of the scenario's %g s physics steps: the "
                          "nearest rates are %.6g Hz (a row every %.0f steps) and %.6g Hz (every "
                          "%.0f)",
                          physics_step_s, step_hz / lo, lo, step_hz / hi, hi);
}

int app_mkdirs(const char *dir)
{
    char p[1024];
    if (snprintf(p, sizeof p, "%s", dir) >= (int)sizeof p) {
        errno = ENAMETOOLONG;
        return -1;
    }
    for (char *s = p + 1; *s; s++) {
        if (*s != '/') continue;
        *s = '\0';
        if (mkdir(p, 0777) && errno != EEXIST) return -1;
        *s = '/';
    }
    if (mkdir(p, 0777) && errno != EEXIST) return -1;
    struct stat st;
    if (stat(p, &st) || !S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

int app_run_kept_quiet(const scenario *sc, const model_opts *mo, app_pilot *ap, pilot *fly,
                       telemetry_rows *kept, session_status *status, session_summary *summary,
                       file_error *ferr, char *msg, size_t msg_size)
{
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.opts = *mo;
    d.pilot = fly ? fly : &ap->pl;
    d.telemetry_every = app_telemetry_every(100.0, sc->physics_step_s);
    d.on_row = telemetry_rows_keep;
    d.row_ctx = kept;
    app_pilot_session_setup(ap, &d);
    file_error_clear(ferr);
    d.bad_input = ferr;
    msg[0] = '\0';
    session *s = session_create(&d, msg, msg_size);
    if (!s) return ferr->message[0] ? 2 : 1;
    *status = session_run(s);
    *summary = *session_get_summary(s);
    session_destroy(s);
    const file_error *rec_err = pilot_recorded_input_error(&ap->pl);
    if (rec_err) { /* a recording too short for the run: bad input */
        *ferr = *rec_err;
        return 2;
    }
    if (kept->oom) {
        snprintf(msg, msg_size, "out of memory keeping the telemetry");
        return 1;
    }
    return 0;
}

int app_run_kept(const char *cmd, const char *label, const scenario *sc, const model_opts *mo,
                 app_pilot *ap, telemetry_rows *kept, session_status *status,
                 session_summary *summary)
{
    file_error ferr;
    char msg[512];
    const int rc =
        app_run_kept_quiet(sc, mo, ap, NULL, kept, status, summary, &ferr, msg, sizeof msg);
    if (rc == 2) cli_report(cmd, &ferr);
    if (rc == 1) fprintf(stderr, "autorot %s: %s: %s\n", cmd, label, msg);
    if (rc == 0 && summary->message[0])
        fprintf(stderr, "autorot %s: %s: %s\n", cmd, label, summary->message);
    return rc;
}
