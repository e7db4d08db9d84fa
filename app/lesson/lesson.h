/* lesson.h: a lesson of the syllabus: its file (scenarios/lessons/NAME.json, format
 * autorot-lesson, docs/formats.md "Lesson"), loaded, checked and applied to its scenario.
 *
 * A lesson names the scenario it starts from, overrides its start (height, speed, weight,
 * density altitude) and its failure (at a time, at a random time within a window drawn from a
 * seed, or on the instructor's key; simulated, so that the engine can come back, or real), says
 * how the flight should end (a touchdown, a power recovery to a hover or climbing away) and how
 * the headless pilots and the callouts cue that recovery, and lists its standards (a measure of
 * app/debrief/measures.h in a phase, a tolerance in the measure's unit, how long an excursion
 * may last, the tip when it is missed, where the number comes from) and gates (a height with
 * conditions; outside them the pilot must go around). Every number of the file names its
 * source (a document and section, or "autorot's choice: the reason").
 *
 * A helicopter's syllabus is a folder of scenarios/lessons/ (the S-58's at the top, the R22's in
 * r22/, as its scenarios are in scenarios/r22/): a lesson of a folder is named FOLDER/NAME, in its
 * file and on the command line; the format is the same for every helicopter, and each file
 * carries its own helicopter's numbers, each with its source (docs/lessons.md says why pairs of
 * files and not one file with per-helicopter numbers).
 *
 * Two steps, so that bad input is found before anything flies: lesson_parse checks the file on
 * its own (every field, unit, sign and range, through json_doc.h); lesson_apply checks it
 * against its scenario (loaded by the caller from the path app/lesson/lesson_find.h gives) and
 * changes that scenario into the lesson's: the gates below the start height, the failure inside
 * the time limit, the weight inside the helicopter's range. Both report a file_error naming the
 * lesson file, line, field, value and the allowed values (exit status 2).
 *
 * Units: SI inside (tolerances are converted from the file's unit with measure_info's factor);
 * the file speaks pilots' units. Plain data, no heap (about 60 kB: keep it off the stack);
 * nothing prints.
 */
#ifndef AUTOROT_APP_LESSON_H
#define AUTOROT_APP_LESSON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "app/debrief/measures.h"
#include "sim/files/file_error.h"
#include "sim/files/scenario.h"

#define LESSON_FORMAT         "autorot-lesson"
#define LESSON_VERSION        1
#define LESSON_NAME_MAX       64
#define LESSON_TITLE_MAX      128
#define LESSON_TEXT_MAX       2048
#define LESSON_SOURCE_MAX     1024
#define LESSON_TIP_MAX        256
#define LESSON_STANDARDS_MAX  16
#define LESSON_GATES_MAX      4
#define LESSON_CONDITIONS_MAX 6

typedef enum lesson_failure_kind {
    LESSON_FAILURE_AT_TIME = 0, /* time_s after the start */
    LESSON_FAILURE_RANDOM,      /* unannounced: uniformly inside the window, from the seed */
    LESSON_FAILURE_KEY,         /* the instructor's key (the window; a recording headless) */
} lesson_failure_kind;

typedef struct lesson_failure {
    lesson_failure_kind kind;
    bool simulated; /* the throttle closed to idle (the engine can come back) */
    double time_s;  /* AT_TIME */
    double window_lo_s, window_hi_s;
    uint64_t seed; /* RANDOM */
    int line;
} lesson_failure;

typedef enum lesson_ending {
    LESSON_END_TOUCHDOWN = 0,
    LESSON_END_HOVER, /* a power recovery to a steady hover */
    LESSON_END_CLIMB, /* a power recovery, climbing away at a safe height */
} lesson_ending;

/* How the recovery is cued: the instructor's call (a callout) and the headless pilots' throttle
 * (input/pilots.h pilot_recovery_def), at a height after the failure or a time after it. */
typedef struct lesson_recovery {
    bool by_height;
    double height_m; /* by_height: the wheels at or below this after the failure */
    double after_s;  /* else: this long after the failure */
    double hover_height_m;
} lesson_recovery;

/* A tolerance, SI: the measured value must lie in [min, max] (an absent side is open). */
typedef struct lesson_tolerance {
    bool has_min, has_max;
    double min, max;
} lesson_tolerance;

typedef struct lesson_standard {
    char name[LESSON_NAME_MAX];
    measure_id measure;
    measure_phase phase;
    lesson_tolerance tol;
    double allowance_s; /* series: an excursion up to this long does not count */
    bool critical;      /* missed: a critical error (grade 1), else a major one (2) */
    char tip[LESSON_TIP_MAX];
    char source[LESSON_SOURCE_MAX];
    int line;
} lesson_standard;

typedef struct lesson_condition {
    measure_id measure; /* a series measure, at the gate */
    lesson_tolerance tol;
} lesson_condition;

typedef struct lesson_gate {
    char name[LESSON_NAME_MAX];
    double height_m;
    int n_conditions;
    lesson_condition conditions[LESSON_CONDITIONS_MAX];
    char tip[LESSON_TIP_MAX]; /* when outside and the pilot did not go around */
    char source[LESSON_SOURCE_MAX];
    int line, height_line;
} lesson_gate;

/* A gate's go-around: the throttle opened within this long after the gate (docs/lessons.md). */
#define LESSON_GO_AROUND_S 5.0

typedef struct lesson {
    char path[SCENARIO_PATH_MAX];
    char name[LESSON_NAME_MAX];
    int name_line;
    char title[LESSON_TITLE_MAX];
    char group[LESSON_NAME_MAX];
    int order;
    char briefing[LESSON_TEXT_MAX];
    char scenario[LESSON_NAME_MAX]; /* the scenario's name: scenarios/NAME.json */
    int scenario_line;
    /* Overrides of the scenario's start (has_*: given). */
    bool has_height, has_speed, has_weight, has_density_altitude;
    double height_m, speed_mps, gross_weight_kg, density_altitude_m;
    int height_line, weight_line;
    lesson_failure failure;
    lesson_ending ending;
    bool inside_hv_region; /* no safe touchdown exists: a crash does not miss the ending */
    bool has_recovery;
    lesson_recovery recovery;
    bool has_point;
    double point_x_m; /* the designated point: distance from the start */
    bool live_ghost;  /* the survivability gauge is part of the lesson (the window shows it) */
    int n_standards;
    lesson_standard standards[LESSON_STANDARDS_MAX];
    int n_gates;
    lesson_gate gates[LESSON_GATES_MAX];
    uint64_t hash; /* FNV-1a 64 of the file's bytes */
} lesson;

/* Checks a lesson file's text (file names it in errors). Returns 0, or -1 with err. */
int lesson_parse(const char *text, size_t len, const char *file, lesson *out, file_error *err);
/* Reads and parses path. Returns 0, or -1 with err. */
int lesson_load(const char *path, lesson *out, file_error *err);

/* Checks the lesson against sc (its scenario, loaded) and makes sc the lesson's: the
 * overrides, the failure (at its time; RANDOM at lesson_failure_time_s(L, 0); KEY manual),
 * simulated or not, and the hash of the scenario, its helicopter and the lesson's bytes (a
 * recording of a lesson's flight is refused for another lesson or the bare scenario). Returns
 * 0, or -1 with err naming the lesson file (bad input). */
int lesson_apply(const lesson *L, scenario *sc, file_error *err);

/* A RANDOM failure's time after the start for attempt 0, 1, ... (the same for the same lesson
 * and attempt everywhere: splitmix64 of the seed plus the attempt, uniform in the window,
 * rounded to the millisecond); AT_TIME's time; -1 for KEY. */
double lesson_failure_time_s(const lesson *L, unsigned attempt);

const char *lesson_ending_name(lesson_ending e);

/* A lesson's name: NAME or FOLDER/NAME (a helicopter's syllabus in a folder of
 * scenarios/lessons/: "r22/straight-in"), each part of lower-case letters, digits and '-'. */
bool lesson_name_valid(const char *name);

#endif
