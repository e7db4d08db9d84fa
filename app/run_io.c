/* run_io.c: see run_io.h. */
#include "app/run_io.h"

#include <stdio.h>
#include <string.h>

#include "sim/files/atomic_file.h"

void app_optimal_solve_reported(app_optimal *o, const char *cmd, const char *what,
                                const char *unusable_note, const scenario *sc, model_aero aero,
                                bool rate_limits)
{
    fprintf(stderr, "autorot %s: solving the optimal landing%s...\n", cmd, what);
    app_optimal_solve(o, sc, aero, rate_limits);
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

pilot *app_run_io_open(app_run_io *io, const char *cmd, const scenario *sc, app_pilot *ap,
                       const char *telemetry_path, const char *record_path)
{
    memset(io, 0, sizeof *io);
    io->cmd = cmd;
    io->telemetry_path = telemetry_path;
    io->record_path = record_path;
    char msg[1024];
    pilot *flier = &ap->pl;
    if (record_path) {
        io->rec_open = true;
        if (recording_writer_open(&io->rw, record_path, sc) ||
            pilot_recorder_create(&io->recorder, &ap->pl, &io->rw, &sc->heli, msg, sizeof msg)) {
            fprintf(stderr, "autorot %s: %s\n", cmd,
                    io->rw.f.error ? atomic_file_message(&io->rw.f, msg, sizeof msg) : msg);
            return NULL;
        }
        io->have_recorder = true;
        flier = &io->recorder;
    }
    if (telemetry_path) {
        io->sink_open = true;
        if (telemetry_file_open(&io->sink, telemetry_path)) {
            fprintf(stderr, "autorot %s: %s\n", cmd,
                    atomic_file_message(&io->sink.f, msg, sizeof msg));
            return NULL;
        }
    }
    return flier;
}

int app_run_io_commit(app_run_io *io)
{
    char msg[1024];
    int rc = 0;
    if (io->sink_open) {
        io->sink_open = false;
        if (telemetry_file_commit(&io->sink)) {
            fprintf(stderr, "autorot %s: %s\n", io->cmd,
                    atomic_file_message(&io->sink.f, msg, sizeof msg));
            rc = 1;
        }
    }
    if (io->rec_open) {
        io->rec_open = false;
        if (recording_writer_commit(&io->rw)) {
            fprintf(stderr, "autorot %s: %s\n", io->cmd,
                    atomic_file_message(&io->rw.f, msg, sizeof msg));
            rc = 1;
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
