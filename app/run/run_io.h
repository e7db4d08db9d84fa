/* run_io.h: the files and reports that `sim` and `replay` share around a headless run.
 *
 * The optimal landing's solve with its report on stderr, and the run's two output files: the
 * telemetry and, with --record, the pilot's inputs (the recorder wraps the chosen pilot). Both
 * files are written to a temporary name and renamed only by app_run_io_commit, so a run that
 * fails leaves neither behind. Messages go to stderr as "autorot CMD: ...". The command owns
 * the app_run_io (plain data; app_run_io_close releases it).
 */
#ifndef AUTOROT_RUN_IO_H
#define AUTOROT_RUN_IO_H

#include <stdbool.h>

#include "app/run/app_pilot.h"
#include "input/recording.h"
#include "sim/files/telemetry.h"

/* Loads and checks the scenario into a new *out (the caller frees it): path is a file or a
 * name (app/cli/cli_find.h), and (*out)->path the file found. Returns 0, or 2 after printing
 * "autorot CMD: FILE:LINE: ..." (bad input; a name that matches nothing lists those that do). */
int app_load_scenario(const char *cmd, const char *path, scenario **out);

/* app_optimal_solve, reported: "solving the optimal landing<what>...", the rate limits'
 * fallback if taken, and the status, time and E, or why there is none followed by
 * unusable_note (NULL: nothing, for a caller whose next step reports it). */
void app_optimal_solve_reported(app_optimal *o, const char *cmd, const char *what,
                                const char *unusable_note, const scenario *sc, model_aero aero,
                                bool rate_limits);

typedef struct app_run_io {
    const char *cmd;
    const char *telemetry_path, *record_path; /* NULL: not written */
    telemetry_file sink;
    recording_writer rw;
    pilot recorder;
    bool sink_open, rec_open, have_recorder;
    bool telemetry_written, record_written; /* committed: only these may be named */
} app_run_io;

/* Opens the recording around ap's pilot (record_path; its header names the run's aerodynamics
 * and, for a recording flown again, its failure source) and the telemetry file
 * (telemetry_path); either may be NULL. Returns the pilot to fly (the recorder or ap's own), or
 * NULL after printing why. gauge_columns: the telemetry has the live ghost's gauge columns
 * (telemetry_file_open_gauge; its rows then come from live_ghost_row). */
/* The second half of app_optimal_solve_reported, for a solve made elsewhere (the window's
 * background job): the fallback, status, time and E, or why there is none and unusable_note. */
void app_optimal_report(const app_optimal *o, const char *cmd, const char *unusable_note);

pilot *app_run_io_open(app_run_io *io, const char *cmd, const scenario *sc, model_aero aero,
                       app_pilot *ap, const char *telemetry_path, const char *record_path,
                       bool gauge_columns);

/* Renames both files into place (each that fails is removed, and its *_written stays false).
 * Returns 0, or 1 after printing why. */
int app_run_io_commit(app_run_io *io);

/* Removes what was not committed and frees the recorder. */
void app_run_io_close(app_run_io *io);

/* One flight of ap's pilot (created) in sc with aerodynamics mo, its telemetry rows kept at
 * 100 Hz in kept (the debrief's and the grade's rate) and its status and summary, for the
 * commands that fly several pilots (debrief, grade). Reports on stderr as "autorot CMD: LABEL:
 * ..." (the run's message too). Returns 0; 2 after printing bad input (the scenario cannot be
 * flown from its start, a recording too short); 1 after printing a failure. */
int app_run_kept(const char *cmd, const char *label, const scenario *sc, const model_opts *mo,
                 app_pilot *ap, telemetry_rows *kept, session_status *status,
                 session_summary *summary);
/* The same without a word (a background job's, which prints nothing), flying fly (a recorder
 * around ap's pilot; NULL: ap's pilot): 0; 2 with ferr (bad input); 1 with msg. The run's own
 * message is in summary->message. */
int app_run_kept_quiet(const scenario *sc, const model_opts *mo, app_pilot *ap, pilot *fly,
                       telemetry_rows *kept, session_status *status, session_summary *summary,
                       file_error *ferr, char *msg, size_t msg_size);

/* mkdir -p. Returns 0 or -1 (errno). */
int app_mkdirs(const char *dir);

/* Telemetry rows every so many physics steps for hz rows per second (at least 1). */
int app_telemetry_every(double hz, double physics_step_s);

/* --telemetry-hz (1 to 1000, default 100) for the scenario's physics step, as rows every
 * *every steps. A rate must be one the step gives exactly, the step rate divided by a whole
 * number (a 10 ms step gives 100, 50, 33.33 ... Hz: 1000 Hz used to give 100 Hz silently);
 * another is refused with the nearest rates that work. Without the option, 100 Hz, or the
 * nearest rate the step gives, stated on stderr as "autorot CMD: ...". Returns 0, or -1 with
 * c->err (bad input). */
int app_telemetry_rate(cli *c, double physics_step_s, int *every);

#endif
