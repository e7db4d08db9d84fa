/* scenario.h: a power-failure scenario, loaded from JSON and validated (docs/formats.md).
 *
 * The file speaks pilots' units (ft, kt, deg, mph, ft/s); this struct is SI with radians.
 * A scenario owns a copy of its helicopter's parameters, with the scenario's gross weight
 * already applied. Plain data, no heap: copy it freely. Loading errors come back in a
 * file_error naming the file, line, field, value and allowed range; nothing here prints.
 */
#ifndef AUTOROT_SCENARIO_H
#define AUTOROT_SCENARIO_H

#include <stdbool.h>
#include <stdint.h>

#include "sim/model/heli.h"
#include "sim/files/file_error.h"

#define SCENARIO_TEXT_MAX     512
#define SCENARIO_PATH_MAX     1024
#define SCENARIO_SCHEDULE_MAX 256

typedef enum scenario_failure_kind {
    SCENARIO_FAILURE_AT_TIME = 0,  /* the engine fails at failure_time_s after the start */
    SCENARIO_FAILURE_BELOW_HEIGHT, /* ... when the height first drops below failure_height_m */
    SCENARIO_FAILURE_MANUAL,       /* ... when the instructor or trainee triggers it (fly) */
} scenario_failure_kind;

typedef enum scenario_pilot_kind {
    SCENARIO_PILOT_HOLD = 0,    /* controls frozen at trim */
    SCENARIO_PILOT_SCHEDULE,    /* piecewise-linear histories from the scenario */
    SCENARIO_PILOT_FLIGHT_TEST, /* lowers collective after the delay, flares early */
    SCENARIO_PILOT_OPTIMAL,     /* tracks the optimal trajectory (the ghost) */
    SCENARIO_PILOT_RECORDED,    /* replays a recording */
    SCENARIO_PILOT_HUMAN,       /* a trainee with a joystick */
} scenario_pilot_kind;

typedef enum scenario_camera_kind {
    SCENARIO_CAMERA_SIDE = 0,
    SCENARIO_CAMERA_CHASE,
    SCENARIO_CAMERA_COCKPIT,
} scenario_camera_kind;

/* Piecewise-linear control histories; times are seconds since the failure. Before the first
 * point and after the last the end values hold. A history with n == 0 holds the trim value. */
typedef struct scenario_schedule {
    int n_collective;
    double collective_t_s[SCENARIO_SCHEDULE_MAX];
    double collective_rad[SCENARIO_SCHEDULE_MAX];
    int n_cyclic;
    double cyclic_t_s[SCENARIO_SCHEDULE_MAX];
    double cyclic_rad[SCENARIO_SCHEDULE_MAX];
} scenario_schedule;

/* The flight-test pilot's rules (input/pilot_flight_test.c documents them). */
typedef struct scenario_flight_test {
    double collective_down_rad;  /* collective it lowers to after the delay */
    double lower_time_s;         /* how long it takes to lower the collective */
    double flare_height_m;       /* height at which it starts the cyclic flare */
    double pull_height_m;        /* height at which it starts the collective flare (pull) */
    double flare_collective_rad; /* collective it pulls to */
    double flare_time_s;         /* how long the pull takes */
    double glide_speed_mps;      /* airspeed it holds with the cyclic in the glide */
} scenario_flight_test;

typedef struct scenario {
    char path[SCENARIO_PATH_MAX];      /* the scenario file as given */
    char heli_path[SCENARIO_PATH_MAX]; /* resolved helicopter file */
    char name[SCENARIO_TEXT_MAX];
    char description[SCENARIO_TEXT_MAX];
    uint64_t hash; /* FNV-1a 64 of the scenario and helicopter file bytes */

    heli_params heli; /* with mass_kg = gross weight */

    /* Environment. */
    double density_altitude_m;
    double air_density_kg_m3; /* ISA density at density_altitude_m */
    double gross_weight_kg;

    /* Initial condition: powered trim at this speed and flight-path angle. */
    double initial_height_m;        /* above the ground, at the start */
    double initial_speed_mps;       /* horizontal speed u */
    double initial_flight_path_rad; /* gamma, positive climbing */

    /* Power failure. */
    scenario_failure_kind failure_kind;
    double failure_time_s;   /* AT_TIME: seconds after the start */
    double failure_height_m; /* BELOW_HEIGHT */
    bool failure_simulated;  /* a practice failure: the throttle closed to idle, the engine can
                                come back (the power recovery); false: the engine is gone */
    double pilot_delay_s;    /* controls held after the failure (paper: 0.5 s) */

    /* Pilot, camera, run length. */
    scenario_pilot_kind pilot;
    scenario_camera_kind camera;
    scenario_schedule schedule;
    scenario_flight_test flight_test;
    double time_limit_s;   /* the run stops here even without touchdown */
    double physics_step_s; /* fixed step, 1 ms by default */

    /* Lines in the scenario file (0 when not from a file), for checks made after loading:
     * a start with the wheels on the ground at the trim attitude (session.h), a manual
     * failure in a headless run (the app). */
    int initial_height_line; /* initial.height_ft */
    int initial_speed_line;  /* initial.speed_kt */
    int failure_line;        /* the failure's trigger */
} scenario;

/* Loads and validates a scenario file and the helicopter file it names (resolved relative to
 * the scenario file's directory). Returns 0, or -1 with err filled. */
int scenario_load(const char *path, scenario *out, file_error *err);

/* Fills s with the defaults that a file may omit (docs/formats.md lists them), for heli. */
void scenario_defaults(scenario *s, const heli_params *heli);

/* Names used in files and on the command line; NULL or -1 for an unknown value. */
const char *scenario_pilot_name(scenario_pilot_kind k);
int scenario_pilot_from_name(const char *name);
const char *scenario_camera_name(scenario_camera_kind k);
int scenario_camera_from_name(const char *name);

#endif
