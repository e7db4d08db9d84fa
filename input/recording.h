/* recording.h: a flight's pilot inputs, one row per physics step, in a CSV file; the recorder
 * (a pilot that wraps any other and writes down what it flew) and the recorded pilot (which
 * flies a file again).
 *
 * Replaying a recording of a scenario gives that run's telemetry bit for bit: the rows hold
 * the controls the session applied (already inside the rigging) as decimal numbers that read
 * back to the same doubles (17 significant digits), and the failure at the step where it
 * happened. The header holds everything else that decides the flight, and a replay refuses
 * what disagrees: the scenario (its and its helicopter's bytes, through scenario.hash), the
 * physics step, the aerodynamics and what failed the engine. The file (docs/formats.md,
 * "Recording"):
 *
 *   # autorot-recording format_version 3
 *   # scenario_hash 8c0e5f0d9f3a21b7
 *   # scenario scenarios/default.json ; autorot_version 0.1.0+g621f1da06a2b
 *   # physics_step_s 0.001
 *   # aero modified
 *   # failure_source scenario
 *   step,collective_rad,cyclic_rad,throttle,failure
 *   0,0.14133616421341881,-0.029921158926183713,1,0
 *   ...
 *   # end 27451 steps
 *
 * step counts the physics steps from 0, one row each, in order; collective_rad (theta_0 at
 * 0.75R) and cyclic_rad (theta_s, nose up +) are the blade angles held over that step;
 * throttle (0 closed, idle .. 1 open) the throttle flown over it (sim/world/pilot.h); failure is 1
 * on the step at whose start the engine failed and 0 elsewhere. failure_source says what failed it:
 * "scenario" (the scenario's own trigger: a replay fails the engine where the scenario does, and
 * refuses a recording whose failure row is elsewhere), "key" (the window's failure key) or "random"
 * (the window's seeded random time): for those two the row is the failure. The last line, "# end N
 * steps", says the recording is complete; a recording without it is partial (a flight cut short: a
 * killed window, a crash of the machine) and replays what it holds, every whole row up to the last
 * flush. Version 2 files (no throttle column) are read as flown with the flight's own throttle
 * (open, closed after a simulated failure: what every pilot flew before the throttle existed);
 * version 1 files (no aero, no failure source, no end line) besides as aero modified, failure
 * source scenario, complete.
 * Line 3 names the scenario for people, and the autorot that wrote the file after
 * RECORDING_VERSION_MARK (there, because every reader since the first leaves line 3 unparsed,
 * so that a recording made now replays in an older autorot too; files before it have none).
 *
 * Units: radians and seconds, as in the file. Ownership: a recording owns its rows
 * (recording_free); the writer is plain data owned by the caller; the pilots copy or point as
 * documented below. Errors: file_error records (file, line, field, value, allowed range) for
 * bad files; nothing here prints.
 */
#ifndef AUTOROT_RECORDING_H
#define AUTOROT_RECORDING_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "sim/files/atomic_file.h"
#include "sim/files/file_error.h"
#include "sim/files/scenario.h"
#include "sim/model/model.h"
#include "sim/world/pilot.h"
#include "sim/world/session.h"

#define RECORDING_FORMAT         "autorot-recording"
#define RECORDING_FORMAT_VERSION 3
#define RECORDING_COLUMNS        "step,collective_rad,cyclic_rad,throttle,failure"
/* Version 2's columns, still read. */
#define RECORDING_COLUMNS_V2   "step,collective_rad,cyclic_rad,failure"
#define RECORDING_VERSION_MARK "; autorot_version "

/* What failed the engine of a recorded flight. */
typedef enum recording_failure_source {
    RECORDING_FAILURE_SCENARIO = 0, /* the scenario's trigger */
    RECORDING_FAILURE_KEY,          /* the window's failure key */
    RECORDING_FAILURE_RANDOM,       /* the window's seeded random time */
} recording_failure_source;

/* "scenario", "key", "random"; -1 for an unknown name. */
const char *recording_failure_source_name(recording_failure_source s);
int recording_failure_source_from_name(const char *name);

/* What the header says besides the scenario and the step. */
typedef struct recording_meta {
    model_aero aero;
    recording_failure_source failure_source;
} recording_meta;

typedef struct recording_row {
    double collective_rad, cyclic_rad;
    double throttle; /* 0..1; NaN in a version 1 or 2 recording (none recorded) */
    bool failure;
} recording_row;

typedef struct recording {
    char path[SCENARIO_PATH_MAX];
    int format_version;
    uint64_t scenario_hash;
    double physics_step_s;
    recording_meta meta;
    int header_lines;         /* the line before the first row */
    long n;                   /* rows: steps 0 .. n-1 */
    recording_row *rows;      /* rows[step] */
    long failure_step;        /* the row with failure = 1, or -1 */
    int failure_line;         /* its line in the file */
    bool partial;             /* no "# end" line: the flight was cut short */
    bool has_throttle;        /* version 3 and later: the rows hold the throttle */
    char autorot_version[64]; /* the autorot that wrote it (line 3), or "" */
} recording;

/* Loads and checks path against the scenario and aerodynamics it is to be replayed with: the
 * format and version, the scenario hash, physics step and aerodynamics, the failure source,
 * the column names, and every row (the step one more than the last, from 0; finite controls
 * inside sc's rigging; failure 0 or 1, at most once, and for the failure source "scenario" of
 * a scenario failing at a time, at that time's step; at least one row) and the end line. A last
 * row cut short without its newline is dropped from a partial recording. Returns 0, or -1 with
 * err naming the file, line, field, value and allowed range. */
int recording_load(const char *path, const scenario *sc, model_aero aero, recording *out,
                   file_error *err);

/* The session settings that replay rec: which failure source, the failure step, and for a
 * partial recording the steps it holds (session_def.max_steps). */
void recording_session_setup(const recording *rec, session_def *d);
void recording_free(recording *r);

/* Writes a recording as the flight goes, in one of two ways: atomically (the file appears
 * whole at commit, as every output of a headless run) or streamed (the window's logbook: rows
 * go straight into the named file and recording_writer_flush hands them to the system, so that
 * a killed process leaves a partial recording of everything up to the last flush). The
 * atomic_file holds the stream and the first error for messages (atomic_file_message). */
typedef struct recording_writer {
    atomic_file f;
    bool stream;
    long next_step;
} recording_writer;

/* Creates the temporary file and writes the header for sc. Returns 0 or -1 (f's error). */
int recording_writer_open(recording_writer *w, const char *path, const scenario *sc,
                          const recording_meta *meta);
/* Creates path itself (it must not exist) and writes the header. Returns 0 or -1. */
int recording_writer_open_stream(recording_writer *w, const char *path, const scenario *sc,
                                 const recording_meta *meta);
/* Appends the row of step (which must be the next). Returns 0 or -1 (kept for commit). */
int recording_writer_row(recording_writer *w, long step, const recording_row *row);
/* Streamed: hands the rows written so far to the system (fflush). Returns 0 or -1. */
int recording_writer_flush(recording_writer *w);
/* Ends the recording with its end line ("# end N steps": complete) and puts it in place:
 * renamed (atomic) or synced and closed (streamed). Returns 0 or -1. */
int recording_writer_commit(recording_writer *w);
/* Gives up: the atomic temporary is removed; a streamed file is closed as it is, partial (no
 * end line), so that what was flown can still be replayed. */
void recording_writer_abort(recording_writer *w);

/* The recorder: flies inner (which stays the caller's), clamps its controls into the rigging
 * of heli and its throttle into 0..1 as the session does (inner's throttle, or the flight's when
 * inner has none), and writes one row per step to w (the caller's, open). The
 * recorded flight is the same flight as without the recorder. Write errors do not stop the
 * flight; recording_writer_commit reports them. Returns 0, or -1 with msg. */
int pilot_recorder_create(pilot *out, pilot *inner, recording_writer *w, const heli_params *heli,
                          char *msg, size_t msg_size);

/* The recorded pilot: flies rec (which must outlive the pilot), its throttle too when the
 * recording has one (else it leaves the flight's). A run longer than the
 * recording stops with the pilot's error, and pilot_recorded_input_error() then gives it as a
 * file_error (the file is too short: bad input, exit status 2). Returns 0, or -1 with msg. */
int pilot_recorded_create(pilot *out, const recording *rec, char *msg, size_t msg_size);
/* The recorded pilot's bad-input error, or NULL (also for any other pilot). */
const file_error *pilot_recorded_input_error(const pilot *p);

#endif
