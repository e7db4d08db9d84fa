/* logbook.h: the logbook, every flight a trainee flies kept in one SQLite file: the trainees,
 * the flights (from the moment they start), their lesson grades, and the recordings beside it.
 *
 * This room alone includes sqlite3.h (as render/ alone includes GL). The file is
 * $XDG_DATA_HOME/autorot/logbook.sqlite by default (logbook_default_path); the recordings are
 * files in recordings/ beside it, named by the FNV-1a 64 hash of their bytes (HASH.csv: the same
 * flight imported twice is one file), and the debrief figures are figures/UID.png and
 * UID-flare.png beside it (UID the flight's). Paths in the file are relative to its directory,
 * so a logbook and its folders can move together. The schema (docs/logbook.md) is versioned in
 * PRAGMA user_version (LOGBOOK_SCHEMA_VERSION) and marked as autorot's by PRAGMA
 * application_id; an older file is migrated up at open (one transaction per version), a newer
 * one, a file that is not SQLite, or a SQLite file of another program is refused by name and
 * never written to.
 *
 * Durability: write-ahead log, synchronous FULL (a committed change survives a power loss), one
 * transaction per change, a busy timeout so that several writers (two windows, a window and
 * `autorot grade --logbook`) wait for each other instead of failing. A flight is written when
 * it starts (state "flying"), with a lock file beside its streamed recording held for as long
 * as the process flies it (recordings/flying-UID.lock, an flock the kernel drops however the
 * process ends); the first open of the logbook after the process died (kill -9, a crash, a
 * power loss) finds the lock free and marks the flight "interrupted", its partial recording
 * named by hash and kept (it replays what it holds).
 *
 * Threads: a logbook handle is used by one thread at a time; logbook_writer.h runs one on its
 * own thread for the window. Errors: functions return 0 or -1 with a logbook_error (a status
 * and one sentence naming the file); nothing prints or exits. Units: the columns carry them in
 * their names (ft, kt, fps, deg, rpm, s, percent), as the flight summary's keys do.
 */
#ifndef AUTOROT_LOGBOOK_H
#define AUTOROT_LOGBOOK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define LOGBOOK_SCHEMA_VERSION 2
#define LOGBOOK_APPLICATION_ID 0x4172544c /* "ArTL": PRAGMA application_id of autorot's */
#define LOGBOOK_TEXT_MAX       256
#define LOGBOOK_PATH_MAX       1100
#define LOGBOOK_UID_MAX        64

typedef enum logbook_status {
    LOGBOOK_OK = 0,
    LOGBOOK_REFUSED,   /* not a logbook, a newer schema, corrupt: bad input (exit 2) */
    LOGBOOK_IO,        /* cannot create, read or write it (read-only, full disk, busy): exit 1 */
    LOGBOOK_NOT_FOUND, /* no such flight, trainee or file */
    LOGBOOK_BAD_VALUE, /* a bad argument value (a trainee name, a date) */
} logbook_status;

typedef struct logbook_error {
    logbook_status status;
    char message[1600];
} logbook_error;

typedef struct logbook logbook;

typedef struct logbook_def {
    const char *path;    /* the logbook file */
    bool create;         /* create it (and its folders) when missing; false: refuse a missing one */
    bool recover;        /* mark the flights of dead processes interrupted (default true) */
    int busy_timeout_ms; /* how long a change waits for another writer (default 10000) */
} logbook_def;

void logbook_def_default(logbook_def *d);

/* $XDG_DATA_HOME/autorot/logbook.sqlite, else ~/.local/share/autorot/logbook.sqlite (the XDG
 * base directory specification's default). Returns 0, or -1 with err (neither set). */
int logbook_default_path(char *out, size_t size, logbook_error *err);

/* Opens (creating, migrating and recovering as d says). Returns the handle, or NULL with err. */
logbook *logbook_open(const logbook_def *d, logbook_error *err);
void logbook_close(logbook *lb);

const char *logbook_path(const logbook *lb);
/* The folder of the logbook file, and its recordings/ and figures/ folders. */
const char *logbook_dir(const logbook *lb);
/* The schema version the file had before this open migrated it (0: created now). */
int logbook_opened_version(const logbook *lb);
/* How many flights this open marked interrupted. */
int logbook_recovered(const logbook *lb);
/* An absolute path for a path stored relative to the logbook's folder (out untouched for ""). */
void logbook_abs_path(const logbook *lb, const char *rel, char *out, size_t size);

/* An empty write transaction (BEGIN IMMEDIATE; COMMIT): proves the file writable now, and the
 * bench's floor. Returns 0, or -1 with err. */
int logbook_check_writable(logbook *lb, logbook_error *err);

/* ---- Trainees ------------------------------------------------------------------------------ */

/* A trainee's name is 1 to 100 bytes of printable UTF-8 without control characters, not all
 * blanks. Returns 0, or -1 with err (LOGBOOK_BAD_VALUE) saying what is wrong. */
int logbook_trainee_name_check(const char *name, logbook_error *err);
/* The trainee who flew or was named last, into out ("" when the logbook has none). */
int logbook_last_trainee(logbook *lb, char *out, size_t size, logbook_error *err);
/* The default trainee: the last one, else the login name (the password database's, else
 * $LOGNAME or $USER, else "trainee"). Returns 0, or -1 with err. */
int logbook_default_trainee(logbook *lb, char *out, size_t size, logbook_error *err);
/* Records that name is the trainee now (created if new): the default of the next command. */
int logbook_use_trainee(logbook *lb, const char *name, logbook_error *err);

/* ---- Flights ------------------------------------------------------------------------------- */

/* What is known when a flight starts. Strings may be NULL (stored as null) except uid,
 * trainee, scenario and recording. */
typedef struct logbook_start {
    const char *uid;         /* unique: logbook_new_uid */
    const char *started_utc; /* ISO 8601 UTC, "2026-12-25T06:02:03Z" (NULL: now) */
    const char *trainee;
    const char *lesson;          /* NULL: a free flight */
    const char *scenario;        /* the path as given */
    const char *scenario_name;   /* the scenario's name field */
    const char *scenario_hash;   /* 16 hex digits: FNV-1a of the scenario and helicopter bytes */
    const char *helicopter;      /* the helicopter file's path */
    const char *helicopter_hash; /* 16 hex digits: FNV-1a of its bytes */
    const char *autorot_version;
    const char *input_device;
    const char *failure_mode; /* scenario, key, random */
    const char *recording;    /* the recording's path (absolute, or relative to the logbook) */
} logbook_start;

/* A new flight uid: UTC time, process id and a counter ("20261225T060203Z-2774-1"). */
void logbook_new_uid(char *out, size_t size);
/* The current time as ISO 8601 UTC. */
void logbook_now_utc(char *out, size_t size);

/* What is known when it ends: its summary (the window's JSON object, whose keys fill the
 * columns: docs/logbook.md), and its files. */
typedef struct logbook_end {
    const char *uid;
    const char *summary_json; /* a JSON object (NULL: none, e.g. an interrupted flight) */
    const char *state;        /* "done" (NULL) or "interrupted" */
    const char *ended_utc;    /* NULL: now */
    const char *recording;    /* the final recording (recordings/HASH.csv), or NULL to keep */
    const char *recording_hash;
    int recording_partial; /* 1 cut short, 0 complete, -1 from the summary's "complete" */
    const char *debrief, *debrief_flare; /* figure files, or NULL */
} logbook_end;

/* The row "flying", in one transaction. Returns 0, or -1 with err. */
int logbook_flight_begin(logbook *lb, const logbook_start *s, logbook_error *err);
/* Completes the row of e->uid (and its grades, from the summary's "lesson" object), in one
 * transaction. Returns 0, or -1 with err (LOGBOOK_NOT_FOUND: no such flight). */
int logbook_flight_finish(logbook *lb, const logbook_end *e, logbook_error *err);
/* A whole flight at once (import, a headless grade, the bench): begin and finish in one
 * transaction. *skipped (if not NULL) is set when a flight with the same uid, or with the same
 * recording hash, is already there (nothing is written then). Returns 0, or -1 with err. */
int logbook_record_flight(logbook *lb, const logbook_start *s, const logbook_end *e, bool *skipped,
                          logbook_error *err);

/* Hashes the file at path (FNV-1a 64) and puts it into recordings/ beside the logbook file
 * logbook_file (logbook_path's: absolute) as HASH.csv (hard link, else copy; an identical file
 * already there is kept). rel (recordings/HASH.csv) and hash (16 hex digits) out. Touches no
 * database (the window calls it while the writer thread has the logbook). Returns 0, or -1. */
int logbook_store_recording(const char *logbook_file, const char *path, char *rel, size_t rel_size,
                            char hash[17], logbook_error *err);

/* A flying flight's lock: recordings/flying-UID.lock, which holds the flight's start (so that
 * a flight whose row never reached the file still comes back) and an flock for as long as the
 * process flies it; and the path its recording streams to, recordings/flying-UID.csv. */
typedef struct logbook_lock {
    int fd; /* -1: none */
    char lock_path[LOGBOOK_PATH_MAX];
    char recording[LOGBOOK_PATH_MAX];
} logbook_lock;

/* Takes the lock of flight s (s->recording is ignored: the lock names it) beside the logbook
 * file logbook_file (logbook_path's). Touches no database. Returns 0, or -1 with err (the
 * folder cannot be written). */
int logbook_lock_flight(const char *logbook_file, const logbook_start *s, logbook_lock *out,
                        logbook_error *err);
/* After the flight's end is in the file: removes the lock file and (when remove_recording) the
 * streamed recording, stored by hash by then, and releases the lock. Safe on fd -1. */
void logbook_unlock_flight(logbook_lock *l, bool remove_recording);

/* Sets a flight's debrief figures (paths, absolute or relative to the logbook; NULL: none), in
 * one transaction. Returns 0, or -1 with err. */
int logbook_set_figures(logbook *lb, long long id, const char *debrief, const char *debrief_flare,
                        logbook_error *err);

/* Whether a recording ends with its "# end N steps" line: 0 complete, 1 partial (cut short),
 * -1 unreadable. */
int logbook_recording_partial(const char *path);

/* Copies a file, atomically (the target appears whole or not at all: sim/files/atomic_file.h).
 * Returns 0, or -1 with err naming the file. */
int logbook_copy_file(const char *from, const char *to, logbook_error *err);

/* FNV-1a 64 of a file's bytes as 16 hex digits (the recordings' names; a helicopter file's
 * hash). Returns 0, or -1 with errno. */
int logbook_hash_file(const char *path, char hex[17]);

/* ---- Reading ------------------------------------------------------------------------------- */

/* One flight's row, as list and show give it (numbers NaN when null). */
typedef struct logbook_flight {
    long long id;
    char uid[LOGBOOK_UID_MAX];
    char state[16];
    char started_utc[32], ended_utc[32];
    char trainee[LOGBOOK_TEXT_MAX], lesson[LOGBOOK_TEXT_MAX];
    char scenario[LOGBOOK_PATH_MAX], scenario_name[LOGBOOK_TEXT_MAX], scenario_hash[24];
    char helicopter[LOGBOOK_PATH_MAX], helicopter_hash[24];
    char autorot_version[32], input_device[LOGBOOK_TEXT_MAX], failure_mode[16];
    char verdict[16], reason[LOGBOOK_TEXT_MAX];
    double touchdown_u_kt, touchdown_w_fps, touchdown_pitch_deg, touchdown_rotor_rpm;
    double touchdown_ellipse;         /* E */
    double e_star_first, e_star_min;  /* E*: the best landing's E from the failure, its minimum */
    double optimal_touchdown_ellipse; /* the ghost's E from the failure */
    double safe_landing_lost_s;       /* since the failure; NaN: never lost (or no live ghost) */
    double safe_landing_lost_height_ft, safe_landing_lost_speed_kt;
    double flare_start_height_ft, optimal_flare_start_height_ft, flare_start_difference_ft;
    double rotor_min_percent, entry_delay_s;
    char grade[32];
    int passed;                       /* 1, 0, or -1 unknown */
    char recording[LOGBOOK_PATH_MAX]; /* absolute */
    char recording_hash[24];
    int recording_partial;                                           /* 1, 0, -1 unknown */
    char debrief[LOGBOOK_PATH_MAX], debrief_flare[LOGBOOK_PATH_MAX]; /* absolute, or "" */
} logbook_flight;

typedef struct logbook_filter {
    const char *trainee; /* NULL: all */
    const char *lesson;  /* NULL: all; "" free flights */
    const char *since;   /* YYYY-MM-DD (UTC) or an ISO 8601 time; NULL: all */
    long last;           /* the newest N only (0: all) */
} logbook_filter;

/* The flights the filter lets through, oldest first, into a new array (free it). Returns 0, or
 * -1 with err. */
int logbook_list(logbook *lb, const logbook_filter *f, logbook_flight **out, long *n,
                 logbook_error *err);
/* One flight by id, and its summary JSON (a new string, free it; NULL when none) if summary is
 * not NULL. Returns 0, or -1 with err (LOGBOOK_NOT_FOUND). */
int logbook_get(logbook *lb, long long id, logbook_flight *out, char **summary, logbook_error *err);

/* One standard of a flight's grade. */
typedef struct logbook_grade {
    int ordinal;
    char standard[LOGBOOK_TEXT_MAX];
    char measure[LOGBOOK_TEXT_MAX];   /* the grader's measure name, or "" */
    double measured;                  /* NaN: none */
    char tolerance[LOGBOOK_TEXT_MAX]; /* the grader's JSON, as text */
    double low, high;                 /* the band the tolerance allows (NaN: open) */
    char unit[32];
    int met;
} logbook_grade;

/* A flight's grades in order, into a new array (free it). Returns 0, or -1 with err. */
int logbook_grades(logbook *lb, long long flight_id, logbook_grade **out, int *n,
                   logbook_error *err);

/* ---- Progress ------------------------------------------------------------------------------ */

/* The key measures of progress, each a column of the flights and a kind of standard. */
typedef enum logbook_measure {
    LOGBOOK_ENTRY_DELAY = 0,   /* s, failure to the collective moving down */
    LOGBOOK_ROTOR_MIN,         /* percent of the rotor's rated speed */
    LOGBOOK_FLARE_START,       /* ft, the collective flare's start height minus the optimum's */
    LOGBOOK_TOUCHDOWN_DESCENT, /* ft/s at the touchdown */
    LOGBOOK_MEASURES
} logbook_measure;

const char *logbook_measure_name(logbook_measure m);  /* "entry delay" */
const char *logbook_measure_key(logbook_measure m);   /* "entry_delay_s" (the column) */
const char *logbook_measure_label(logbook_measure m); /* "Entry delay (s)" */
/* The lesson grader's measure of that kind (app/debrief/measures.h's name): "entry_delay_s",
 * "rotor_min_percent", "collective_pull_vs_optimal_ft", "touchdown_sink_fps". */
const char *logbook_measure_grader(logbook_measure m);
/* The key measure a grade standard is of, or -1: the grader's measure by its name, another
 * measure by its words, a standard without a measure by its name's words (docs/logbook.md). */
int logbook_measure_of(const char *measure, const char *standard);

/* Per lesson ("" the free flights): attempts, how many passed, standards met over the last
 * attempt, the best and the last grade. */
typedef struct logbook_lesson_progress {
    char lesson[LOGBOOK_TEXT_MAX];
    int attempts, passed;
    int last_met, last_standards; /* of the last graded attempt */
    char best_grade[32], last_grade[32];
    long long best_flight_id, last_flight_id;
    char last_utc[32];
} logbook_lesson_progress;

/* The trend: one point per attempt (the trainee's flights in order). */
typedef struct logbook_progress_point {
    long long flight_id;
    int attempt; /* 1, 2, ... over all the trainee's flights */
    char lesson[LOGBOOK_TEXT_MAX];
    char started_utc[32];
    char verdict[16];
    double value[LOGBOOK_MEASURES]; /* NaN: not measured */
} logbook_progress_point;

typedef struct logbook_progress {
    char trainee[LOGBOOK_TEXT_MAX];
    int n_lessons;
    logbook_lesson_progress *lessons;
    long n_points;
    logbook_progress_point *points;
    /* Each measure's band from the newest standard of its kind (NaN: open or none). */
    double band_low[LOGBOOK_MEASURES], band_high[LOGBOOK_MEASURES];
    char band_standard[LOGBOOK_MEASURES][LOGBOOK_TEXT_MAX]; /* "" no standard yet */
} logbook_progress;

/* The trainee's progress. Returns 0, or -1 with err (LOGBOOK_NOT_FOUND: no such trainee). */
int logbook_progress_get(logbook *lb, const char *trainee, logbook_progress *out,
                         logbook_error *err);
void logbook_progress_free(logbook_progress *p);

/* The lessons hook (`autorot lessons`): each lesson's best grade for the trainee, ordered by
 * lesson name: the best passed attempt, the highest numeric grade among them, the newest of
 * equals (docs/logbook.md). *out is a new array (free it), *n may be 0. Returns 0, or -1. */
typedef struct logbook_lesson_best {
    char lesson[LOGBOOK_TEXT_MAX];
    char grade[32];
    int passed;
    int attempts;
    long long flight_id;
    char started_utc[32];
} logbook_lesson_best;

int logbook_best_grades(logbook *lb, const char *trainee, logbook_lesson_best **out, int *n,
                        logbook_error *err);

/* The same in one call for `autorot lessons`: opens the logbook at path (NULL: the default)
 * without creating it (no logbook yet: no grades, *n 0), marks the flights of dead windows
 * interrupted as every open does, takes trainee (NULL: the default trainee, written into
 * trainee_out if not NULL), and closes it. Returns 0, or -1 with err (LOGBOOK_REFUSED: not a
 * logbook or a newer one; print it, exit 2). */
int logbook_best_grades_at(const char *path, const char *trainee, char *trainee_out,
                           size_t trainee_size, logbook_lesson_best **out, int *n,
                           logbook_error *err);

/* ---- Import -------------------------------------------------------------------------------- */

typedef struct logbook_import_stats {
    int found;    /* flights in the directory */
    int imported; /* new in the logbook */
    int skipped;  /* already there (by recording hash) */
    int failed;   /* unreadable (each said in the messages) */
} logbook_import_stats;

/* Imports a directory logbook (autorot fly's before the database: STEM.csv the recording,
 * STEM.json its summary, STEM.png and STEM-flare.png its figures) as trainee's flights, each in
 * its own transaction; a recording without a summary (a killed window's) comes in
 * interrupted. Idempotent: a flight whose recording is already in the logbook is skipped.
 * on_problem (may be NULL) is told of each file it could not read. Returns 0 (even with
 * failed files), or -1 with err when the logbook itself fails. */
int logbook_import_dir(logbook *lb, const char *dir, const char *trainee,
                       void (*on_problem)(void *ctx, const char *message), void *ctx,
                       logbook_import_stats *st, logbook_error *err);

#endif
