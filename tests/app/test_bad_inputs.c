/* test_bad_inputs.c: a sweep of bad input through the real command line (issue 15's "bad
 * inputs tried through the CLI").
 *
 * Every field of the shipped files is mutated, one at a time, to out-of-range, wrong-type and
 * missing values, and each command's options get bad values; each case runs the autorot
 * executable and is sorted by what it did:
 *   clean     exit 2, nothing on stdout, stderr naming the file (or "command line"), the field
 *             or option and the value given (a missing field: its name);
 *   vague     exit 2 but the message lacks one of those (or stdout has a half result);
 *   accepted  exit 0 (or, for `fly` without a display, the "no display" exit 1 that follows
 *             a successful load), or still running at the time-out;
 *   failed    exit 1 (a run that started and then stopped);
 *   crash     a signal or any other status.
 * Known legitimate acceptances (free text, fields a loader does not read, values inside their
 * range) are listed in `known_ok` with the reason; an accepted case not listed there, and every
 * vague, failed and crash case, is a finding.
 *
 * Files: the scenario files (scenarios/NAME.json; default.json with every mutation, the others
 * with the out-of-range and missing ones), the helicopters (scenarios/helicopters/s58.json, and
 * r22.json through scenarios/r22/default.json: its skids and look), the
 * cockpit's input mapping (assets/input/default.json) and an input script (the fuzz seed
 * tests/fuzz/corpus/fuzz_input_script/joystick.json) through `fly` without a display (both
 * are loaded before the display is opened), the H-V file through `replay --hv`, a recording's
 * header and rows through `sim --pilot recorded:`. Options: sim, replay, optimal, hv, debrief,
 * trim, curves and fly (its options are checked before the display).
 *
 *   test_bad_inputs            a sample (every 97th case, about 30 runs: the ctest test)
 *   test_bad_inputs --full     every case (scripts/badinputs: about 2900 runs, 20-30 min)
 *   test_bad_inputs --full -v  also one line per case
 *   test_bad_inputs --full --shard K/N   the cases numbered K modulo N (N sweeps side by side)
 *   test_bad_inputs --full --only KIND   one kind's cases: scenario, helicopter, mapping,
 *                                        "input script", "H-V file", recording or option
 * It prints the counts and every finding; the exit status is 1 if there is a finding.
 * Cases run in a temporary directory holding copies of scenarios/ (removed at the end), from
 * AUTOROT_BIN (default: autorot on the PATH) with AUTOROT_SOURCE_DIR (default "."), each under
 * a 30 s alarm. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, setenv; before any system header */
#include <errno.h>
#include <fcntl.h>
#include <jansson.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

enum { ARGS_MAX = 32, OUT_MAX = 1 << 16, DEPTH_MAX = 16, TIMEOUT_S = 30 };
/* The ctest sample: every 97th case (a prime, so that it does not fall into step with the
 * mutations of a field), about 30 runs. */
enum { SAMPLE_STRIDE = 97 };

typedef enum { CLEAN, VAGUE, ACCEPTED, KNOWN_OK, FAILED, CRASH, N_OUTCOMES } outcome;
static const char *const outcome_names[N_OUTCOMES] = {"clean",    "vague",  "accepted",
                                                      "known-ok", "failed", "crash"};

typedef struct sweep {
    const char *bin, *src;
    char dir[256]; /* the temporary working directory */
    bool full, verbose;
    int stride;        /* run every stride-th case */
    int shard, shards; /* --shard K/N: the cases whose number is K modulo N */
    int only;          /* --only KIND: that kind's cases (-1: all) */
    long seen;         /* cases generated */
    int count[N_OUTCOMES];
    int tried;
    int by_kind[8][N_OUTCOMES];
    char out[OUT_MAX], err[OUT_MAX];
    double slowest_clean_s; /* the longest a clean refusal took: refused before any work */
    char slowest_clean[512];
} sweep;

/* What the case belongs to, for the per-kind counts. */
typedef enum { K_SCENARIO, K_HELI, K_MAPPING, K_SCRIPT, K_HV, K_RECORDING, K_OPTION, N_KINDS } kind;
static const char *const kind_names[N_KINDS] = {"scenario", "helicopter", "mapping", "input script",
                                                "H-V file", "recording",  "option"};

/* ---- running the executable ---------------------------------------------------------------- */

static void slurp(const char *path, char *buf, size_t size)
{
    buf[0] = '\0';
    FILE *f = fopen(path, "rb");
    if (!f) return;
    const size_t n = fread(buf, 1, size - 1, f);
    buf[n] = '\0';
    fclose(f);
}

/* Runs bin with argv (argv[0] is the command) in s->dir; returns the wait status; *wall_s. */
static int run(sweep *s, char *const *argv, bool no_display, double *wall_s)
{
    char outp[300], errp[300];
    snprintf(outp, sizeof outp, "%s/.out", s->dir);
    snprintf(errp, sizeof errp, "%s/.err", s->dir);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    const pid_t pid = fork();
    if (pid == 0) {
        if (chdir(s->dir) != 0) _exit(127);
        const int o = open(outp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = open(errp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0) _exit(127);
        dup2(o, 1);
        dup2(e, 2);
        /* Nothing of the user's: configuration, logbook, display. */
        setenv("XDG_CONFIG_HOME", s->dir, 1);
        setenv("XDG_DATA_HOME", s->dir, 1);
        setenv("HOME", s->dir, 1);
        if (no_display) {
            unsetenv("DISPLAY");
            unsetenv("WAYLAND_DISPLAY");
            setenv("SDL_VIDEODRIVER", "offscreen", 1);
        }
        setenv("SDL_AUDIODRIVER", "dummy", 1);
        alarm(TIMEOUT_S); /* kept across exec: SIGALRM ends a run that goes on working */
        char *args[ARGS_MAX + 2];
        args[0] = (char *)s->bin;
        int i = 0;
        for (; argv[i] && i < ARGS_MAX; i++) args[i + 1] = argv[i];
        args[i + 1] = NULL;
        execv(s->bin, args);
        _exit(127);
    }
    int st = 0;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    *wall_s = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    slurp(outp, s->out, sizeof s->out);
    slurp(errp, s->err, sizeof s->err);
    return st;
}

/* ---- one case ---------------------------------------------------------------------------------
 */

typedef struct expect {
    kind k;
    const char *file;  /* basename the message must name, or NULL for "command line" */
    const char *field; /* the field's path or the option */
    const char *value; /* the value as written, or NULL (a missing field or value) */
    const char *alt;   /* another spelling of the value (a number's %g), or NULL */
    const char *label; /* the mutation, for the report */
    const char *known; /* why it is legitimately accepted (options), or NULL */
} expect;

/* Legitimate acceptances: kind, a field prefix (or exact option) and the mutation label (NULL:
 * any), with the reason. */
typedef struct known {
    kind k;
    const char *field;
    bool prefix;
    const char *label;
    const char *why;
} known;

static const known known_ok[] = {
    /* Free text, and the notes (any non-empty text; a note may be left out). */
    {K_SCENARIO, "name", false, "\"zzz\"", "free text"},
    {K_SCENARIO, "description", false, NULL, "free text, optional"},
    {K_HELI, "name", false, "\"zzz\"", "free text"},
    {K_HELI, "notes", true, "\"zzz\"", "free text for people"},
    {K_HELI, "notes", true, "missing", "optional"},
    {K_MAPPING, "notes", true, "\"zzz\"", "free text for people"},
    {K_MAPPING, "notes", true, "missing", "optional"},
    {K_MAPPING, "notes", true, "\"\"", "free text for people, never read (an empty one too)"},
    /* The scenario's optional fields (docs/formats.md: their defaults) and values inside the
     * documented ranges. */
    {K_SCENARIO, "environment", true, "missing", "optional: ISA sea level, the helicopter's mass"},
    {K_SCENARIO, "environment.density_altitude_ft", false, "-1", "inside -1000 to 10000 ft"},
    {K_SCENARIO, "environment.density_altitude_ft", false, "0", "inside -1000 to 10000 ft"},
    {K_SCENARIO, "environment.density_altitude_ft", false, "2.5", "inside -1000 to 10000 ft"},
    {K_SCENARIO, "initial.height_ft", false, "2.5", "more than 0 (the wheels clear at trim)"},
    {K_SCENARIO, "initial.speed_kt", false, "0", "inside 0 to 150 kt (a hover)"},
    {K_SCENARIO, "initial.speed_kt", false, "2.5", "inside 0 to 150 kt"},
    {K_SCENARIO, "initial.flight_path_deg", false, "-1", "inside -30 to 30 deg"},
    {K_SCENARIO, "initial.flight_path_deg", false, "0", "inside -30 to 30 deg"},
    {K_SCENARIO, "initial.flight_path_deg", false, "2.5", "inside -30 to 30 deg"},
    {K_SCENARIO, "initial.flight_path_deg", false, "missing", "optional: level"},
    {K_SCENARIO, "failure.time_s", false, "0", "inside 0 to time_limit_s"},
    {K_SCENARIO, "pilot_delay_s", false, "0", "inside 0 to 5 s"},
    {K_SCENARIO, "pilot_delay_s", false, "missing", "optional: 0.5 s"},
    {K_SCENARIO, "pilot", false, "missing", "optional: flight-test"},
    {K_SCENARIO, "camera", false, "missing", "optional: side"},
    {K_SCENARIO, "flight_test", true, "missing", "optional: the flight-test pilot's defaults"},
    {K_SCENARIO, "flight_test.lower_time_s", false, "0", "inside 0 to 10 s"},
    {K_SCENARIO, "flight_test.flare_height_ft", false, "0", "inside 0 to 1000 ft"},
    {K_SCENARIO, "flight_test.flare_height_ft", false, "2.5", "inside 0 to 1000 ft"},
    {K_SCENARIO, "flight_test.pull_height_ft", false, "0", "inside 0 to 1000 ft"},
    {K_SCENARIO, "flight_test.pull_height_ft", false, "2.5", "inside 0 to 1000 ft"},
    {K_SCENARIO, "flight_test.flare_collective_deg", false, "2.5",
     "inside the 2 to 18 deg rigging"},
    {K_SCENARIO, "flight_test.flare_time_s", false, "0", "inside 0 to 10 s"},
    {K_SCENARIO, "flight_test.glide_speed_kt", false, "0", "inside 0 to 150 kt"},
    {K_SCENARIO, "flight_test.glide_speed_kt", false, "2.5", "inside 0 to 150 kt"},
    {K_SCENARIO, "time_limit_s", false, "2.5",
     "inside 1 to 3600 s: verdict none, 'no touchdown within the 2 s time limit'"},
    {K_SCENARIO, "time_limit_s", false, "missing", "optional: 120 s"},
    {K_SCENARIO, "physics_step_s", false, "missing", "optional: 1 ms"},
    /* The helicopter's values inside the documented ranges (docs/formats.md: wide enough for
     * any conventional single-rotor helicopter, so an S-58 with a 2.5 kg m^2 rotor loads),
     * and its optional sections. */
    {K_HELI, "rotor.rotor_inertia_kg_m2", false, "2.5", "inside 1 to 1e6 kg m^2"},
    {K_HELI, "rotor.stall_lift_factor", false, "0", "inside 0 to 0.95"},
    {K_HELI, "rotor.hinge_offset_ratio", false, "0", "inside 0 to 0.15"},
    {K_HELI, "rotor.blade_mass_kg", false, "2.5", "inside 0.5 to 1000 kg"},
    {K_HELI, "rotor.flap_inertia_kg_m2", false, "2.5", "inside 0.1 to 1e5 kg m^2"},
    {K_HELI, "rotor.flap_spring_n_m_per_rad", false, "2.5", "inside 0 to 1e7 N m/rad"},
    {K_HELI, "geometry.hub_aft_of_cg_m", false, "0", "inside -2 to 2 m"},
    {K_HELI, "geometry.hub_above_cg_m", false, "0", "inside 0 to 5 m"},
    {K_HELI, "geometry.shaft_tilt_deg", true, NULL, "inside -10 to 15 deg (0, -1, 2.5)"},
    {K_HELI, "stabilizer.stab_area_m2", false, "0", "inside 0 to 20 m^2 (no stabilizer)"},
    {K_HELI, "stabilizer.stab_lift_slope_per_rad", false, "0", "inside 0 to 7 1/rad"},
    {K_HELI, "stabilizer.stab_incidence_deg", false, "-1", "inside -20 to 20 deg"},
    {K_HELI, "stabilizer.stab_incidence_deg", false, "2.5", "inside -20 to 20 deg"},
    {K_HELI, "stabilizer.stab_aft_of_cg_m", false, "0", "inside 0 to 30 m"},
    {K_HELI, "fuselage.fuselage_drag_area_m2", false, "0", "inside 0 to 20 m^2"},
    {K_HELI, "limits.collective_min_deg", false, "0", "inside -10 to 20 deg"},
    {K_HELI, "limits.collective_min_deg", false, "-1", "inside -10 to 20 deg"},
    {K_HELI, "limits.collective_min_deg", false, "2.5", "inside -10 to 20 deg"},
    {K_HELI, "limits.collective_max_deg", false, "2.5",
     "refused, naming the scenario's flight_test.collective_down_deg outside the new rigging"},
    {K_HELI, "limits.cyclic_max_deg", false, "2.5", "inside 0 to 30 deg"},
    {K_HELI, "limits.pitch_min_deg", false, "0", "inside -60 to 0 deg"},
    {K_HELI, "limits.pitch_max_deg", false, "0", "inside 0 to 60 deg"},
    {K_HELI, "limits.pitch_max_deg", false, "2.5", "inside 0 to 60 deg"},
    {K_HELI, "limits.collective_rate_max_deg_s", false, "0", "0: unlimited"},
    {K_HELI, "limits.collective_rate_max_deg_s", false, "2.5", "inside 0 to 200 deg/s"},
    {K_HELI, "limits.cyclic_rate_max_deg_s", false, "0", "0: unlimited"},
    {K_HELI, "limits.cyclic_rate_max_deg_s", false, "2.5", "inside 0 to 200 deg/s"},
    {K_HELI, "engine.engine_spooldown_s", false, "2.5", "inside 0 to 30 s"},
    {K_HELI, "engine.governor_kp_n_m_s", false, "0", "inside 0 to 1e8"},
    {K_HELI, "engine.governor_kp_n_m_s", false, "2.5", "inside 0 to 1e8"},
    {K_HELI, "engine.governor_ki_n_m", false, "0", "inside 0 to 1e8"},
    {K_HELI, "engine.governor_ki_n_m", false, "2.5", "inside 0 to 1e8"},
    {K_HELI, "landing_gear.main_gear_track_m", false, "0", "inside 0 to 10 m"},
    {K_HELI, "landing_gear.main_gear_damping_n_s_per_m", false, "0", "inside 0 to 1e7 N s/m"},
    {K_HELI, "landing_gear.main_gear_damping_n_s_per_m", false, "2.5", "inside 0 to 1e7 N s/m"},
    {K_HELI, "landing_gear.tail_gear_damping_n_s_per_m", false, "0", "inside 0 to 1e7 N s/m"},
    {K_HELI, "landing_gear.tail_gear_damping_n_s_per_m", false, "2.5", "inside 0 to 1e7 N s/m"},
    {K_HELI, "landing_gear.wheel_friction_coeff", false, "0", "inside 0 to 1.5"},
    {K_HELI, "touchdown.touchdown_pitch_min_deg", false, "0", "inside -45 to 0 deg"},
    {K_HELI, "touchdown.touchdown_pitch_max_deg", false, "0", "inside 0 to 45 deg"},
    {K_HELI, "touchdown.touchdown_pitch_max_deg", false, "2.5", "inside 0 to 45 deg"},
    {K_HELI, "warnings", true, "missing", "optional: the S-58's"},
    {K_HELI, "warnings.low_rotor_hysteresis_ratio", false, "0", "inside 0 to 0.1"},
    {K_HELI, "warnings.low_rotor_horn_level_dbfs", false, "0", "inside -60 to 0 dBFS"},
    {K_HELI, "sound", true, "missing", "optional: the S-58's"},
    {K_HELI, "sound.rotor_level_dbfs", false, "0", "inside -60 to 0 dBFS"},
    {K_HELI, "sound.blade_slap_level_dbfs", false, "0", "inside -60 to 0 dBFS"},
    {K_HELI, "sound.tail_rotor_level_dbfs", false, "0", "inside -60 to 0 dBFS"},
    {K_HELI, "sound.engine_level_dbfs", false, "0", "inside -60 to 0 dBFS"},
    {K_HELI, "sound.wind_level_dbfs", false, "0", "inside -60 to 0 dBFS"},
    {K_HELI, "sound.touchdown_level_dbfs", false, "0", "inside -60 to 0 dBFS"},
    {K_HELI, "sound.crash_level_dbfs", false, "0", "inside -60 to 0 dBFS"},
    /* The light trainer's (r22.json): values inside their ranges that it flies with. */
    {K_HELI, "limits.cyclic_min_deg", false, "0", "inside -30 to 0 deg: the R22 trims aft of it"},
    {K_HELI, "skids.skid_track_m", false, "0", "inside 0 to 10 m (drawing only)"},
    {K_HELI, "skids.skid_damping_n_s_per_m", false, "0", "inside 0 to 1e7 N s/m"},
    {K_HELI, "skids.skid_damping_n_s_per_m", false, "2.5", "inside 0 to 1e7 N s/m"},
    {K_HELI, "skids.skid_friction_coeff", false, "0", "inside 0 to 1.5"},
    {K_HELI, "skids.tail_guard_z_m", false, "0", "inside -5 to 5 m, above the skids' bottoms"},
    {K_HELI, "skids.tail_guard_z_m", false, "-1", "inside -5 to 5 m, above the skids' bottoms"},
    {K_HELI, "sound.engine_firings_per_rev", false, "2.5", "inside 0.5 to 12"},
    {K_HELI, "look", true, "missing", "optional: the S-58's loft"},
    {K_HELI, "look.cabin_floor_z_m", false, "0", "inside -5 to 5 m"},
    {K_HELI, "look.cabin_floor_z_m", false, "-1", "inside -5 to 5 m"},
    {K_HELI, "look.tail_rotor_z_m", false, "0", "inside -10 to 5 m"},
    /* The mapping: every section and field optional (its default), values inside the
     * ranges, key lists of 0 to 4 keys (a stick's trainee may unbind them all); a travel
     * too short for its centre is refused naming raw_centre. */
    {K_MAPPING, "", true, "missing", "optional: every field keeps its default"},
    {K_MAPPING, "joystick.device_name", false, NULL, "any part of SDL's name, \"\" any"},
    {K_MAPPING, "gamepad.device_name", false, NULL, "any part of SDL's name, \"\" any"},
    {K_MAPPING, "joystick.collective.axis", false, "0", "inside 0 to 15, not the cyclic's"},
    {K_MAPPING, "joystick.cyclic.axis", false, "0", "inside 0 to 15, not the collective's"},
    {K_MAPPING, "joystick.collective.idle_dead_zone_fraction", false, "0", "inside 0 to 0.5"},
    {K_MAPPING, "joystick.cyclic.centre_dead_zone_fraction", false, "0", "inside 0 to 0.5"},
    {K_MAPPING, "gamepad.cyclic.centre_dead_zone_fraction", false, "0", "inside 0 to 0.5"},
    {K_MAPPING, "gamepad.collective.dead_zone_fraction", false, "0", "inside 0 to 0.5"},
    {K_MAPPING, "joystick.collective.raw_min", false, "0", "inside -32768 to 32767, 1000 apart"},
    {K_MAPPING, "joystick.collective.raw_max", false, "0", "inside -32768 to 32767, 1000 apart"},
    {K_MAPPING, "joystick.collective.raw_max", false, "-1", "inside -32768 to 32767, 1000 apart"},
    {K_MAPPING, "gamepad.collective.raw_min", false, "-1", "inside -32768 to 32767, 1000 apart"},
    {K_MAPPING, "joystick.cyclic.raw_centre", false, "-1", "500 from each end"},
    {K_MAPPING, "gamepad.cyclic.raw_centre", false, "-1", "500 from each end"},
    {K_MAPPING, "joystick.cyclic.raw_min", false, "0",
     "refused, naming raw_centre (500 from each end)"},
    {K_MAPPING, "joystick.cyclic.raw_max", false, "0",
     "refused, naming raw_centre (500 from each end)"},
    {K_MAPPING, "joystick.cyclic.raw_max", false, "-1",
     "refused, naming raw_centre (500 from each end)"},
    {K_MAPPING, "gamepad.cyclic.raw_min", false, "0",
     "refused, naming raw_centre (500 from each end)"},
    {K_MAPPING, "gamepad.cyclic.raw_max", false, "0",
     "refused, naming raw_centre (500 from each end)"},
    {K_MAPPING, "gamepad.cyclic.raw_max", false, "-1",
     "refused, naming raw_centre (500 from each end)"},
    {K_MAPPING, "keyboard.", true, "[]", "0 to 4 keys each"},
    /* The input script: events may be left out or none given, values inside the ranges; a
     * device with fewer buttons than an event presses is refused naming the event. */
    {K_SCRIPT, "device.name", false, NULL, "free text"},
    {K_SCRIPT, "device.axes", false, "missing", "optional: 4"},
    {K_SCRIPT, "device.buttons", false, "missing", "optional: 4"},
    {K_SCRIPT, "device.buttons", false, "0", "refused, naming the event pressing button 1"},
    {K_SCRIPT, "events", false, "[]", "no events: a script may only plug a device"},
    {K_SCRIPT, "events[", true, "missing", "an event left out"},
    {K_SCRIPT, "events[0].t_s", false, "0", "inside 0 to 86400 s, in order"},
    {K_SCRIPT, "events[0].axis", false, "0", "one of the device's 4 axes"},
    {K_SCRIPT, "events[1].axis", false, "0", "one of the device's 4 axes"},
    {K_SCRIPT, "events[0].value", false, "0", "inside -1 to 1"},
    {K_SCRIPT, "events[0].value", false, "-1", "inside -1 to 1"},
    {K_SCRIPT, "events[1].value", false, "0", "inside -1 to 1"},
    {K_SCRIPT, "events[1].value", false, "-1", "inside -1 to 1"},
    {K_SCRIPT, "events[1].ramp_s", false, "0", "inside 0 to 600 s"},
    {K_SCRIPT, "events[1].ramp_s", false, "missing", "optional: a step"},
    {K_SCRIPT, "events[3].down", false, "missing", "optional: a press and release"},
    {K_SCRIPT, "events[4].down", false, "missing", "optional: a press and release"},
    {K_SCRIPT, "events[5].button", false, "0", "one of the device's 4 buttons"},
    /* The H-V file: any 3 boundary points or more, heights 0 to 10000 ft, any branch text. */
    {K_HV, "boundary[0]", false, "missing", "14 points left, 3 or more"},
    {K_HV, "boundary[14]", false, "missing", "14 points left, 3 or more"},
    {K_HV, "boundary[0].height_ft", false, "0", "inside 0 to 10000 ft"},
    {K_HV, "boundary[14].height_ft", false, "0", "inside 0 to 10000 ft"},
    {K_HV, "boundary[0].branch", false, NULL, "optional, a string or a number (a label)"},
    {K_HV, "boundary[14].branch", false, NULL, "optional, a string or a number (a label)"},
    {K_HV, "", false, "no such file", "the inset is left out with a note: autorot hv writes it"},
    {K_HV, "format", false, "duplicate format key",
     "the H-V file has no format key: an added one is an unread key"},
    {K_RECORDING, "failure_source", false, "line 6: # failure_source key",
     "a fly --failure key recording of a timed scenario: its own failure step is flown"},
};

static const known *find_known(const expect *e)
{
    for (size_t i = 0; i < sizeof known_ok / sizeof known_ok[0]; i++) {
        const known *k = &known_ok[i];
        if (k->k != e->k) continue;
        const size_t n = strlen(k->field);
        const bool match =
            k->prefix ? strncmp(e->field, k->field, n) == 0 : strcmp(e->field, k->field) == 0;
        if (match && (!k->label || !strcmp(k->label, e->label))) return k;
    }
    return NULL;
}

/* The field without array indices ("a.b[3]" -> "a.b"), as a message names a table. */
static void strip_index(const char *field, char *buf, size_t size)
{
    snprintf(buf, size, "%s", field);
    char *b = strchr(buf, '[');
    if (b && b != buf) *b = '\0';
}

static void one_case(sweep *s, char *const *argv, bool no_display, const expect *e)
{
    s->seen++;
    if (s->stride > 1 && (s->seen % s->stride) != 0) return;
    if (s->shards > 1 && (s->seen % s->shards) != s->shard) return;
    if (s->only >= 0 && (int)e->k != s->only) return;
    double wall = 0;
    const int st = run(s, argv, no_display, &wall);
    s->tried++;
    outcome o;
    char why[256] = "";
    const bool fly = !strcmp(argv[0], "fly");
    if (WIFSIGNALED(st) && WTERMSIG(st) == SIGALRM) {
        o = ACCEPTED;
        snprintf(why, sizeof why, "still working after %d s", TIMEOUT_S);
    } else if (WIFSIGNALED(st)) {
        o = CRASH;
        snprintf(why, sizeof why, "signal %d", WTERMSIG(st));
    } else if (WEXITSTATUS(st) == 0) {
        o = ACCEPTED;
        snprintf(why, sizeof why, "exit 0");
    } else if (WEXITSTATUS(st) == 1) {
        const bool no_disp = fly && strstr(s->err, "no display") != NULL;
        o = no_disp ? ACCEPTED : FAILED;
        snprintf(why, sizeof why, no_disp ? "loaded (then: no display)" : "exit 1");
    } else if (WEXITSTATUS(st) == 2) {
        char field[256];
        strip_index(e->field, field, sizeof field);
        const char *file = e->file ? e->file : "command line";
        const bool names_file = strstr(s->err, file) != NULL;
        /* A missing field may be named by its section ("failure" = {}: no trigger). */
        char parent[300];
        snprintf(parent, sizeof parent, "'%s", field);
        char *dot = strrchr(parent, '.');
        if (dot) *dot = '\0';
        const bool names_field =
            strstr(s->err, field) != NULL || (!e->value && dot && strstr(s->err, parent) != NULL);
        const bool names_value = !e->value || strstr(s->err, e->value) != NULL ||
                                 (e->alt && strstr(s->err, e->alt) != NULL);
        const bool quiet = s->out[0] == '\0';
        o = names_file && names_field && names_value && quiet ? CLEAN : VAGUE;
        if (o == VAGUE)
            snprintf(why, sizeof why, "exit 2 without%s%s%s%s", names_file ? "" : " the file",
                     names_field ? "" : " the field", names_value ? "" : " the value",
                     quiet ? "" : " (and output on stdout)");
        if (o == CLEAN && wall > s->slowest_clean_s) {
            s->slowest_clean_s = wall;
            snprintf(s->slowest_clean, sizeof s->slowest_clean, "%s %s = %s", argv[0], e->field,
                     e->label);
        }
    } else {
        o = CRASH;
        snprintf(why, sizeof why, "exit %d", WEXITSTATUS(st));
    }
    const known *k = o == ACCEPTED || o == VAGUE ? find_known(e) : NULL;
    const char *known_why = k ? k->why : (o == ACCEPTED ? e->known : NULL);
    /* A refusal whose message names a related field instead (a cross-check) is clean. */
    if (known_why) o = o == VAGUE ? CLEAN : KNOWN_OK;
    s->count[o]++;
    s->by_kind[e->k][o]++;
    if (o != CLEAN && (o != KNOWN_OK || s->verbose)) {
        printf("%-8s %-12s %s %s%s%s = %s: %s%s%s\n", outcome_names[o], kind_names[e->k], argv[0],
               e->file ? e->file : "", e->file ? " " : "", e->field, e->label,
               known_why ? known_why : why, o == VAGUE || o == FAILED ? "\n    " : "",
               o == VAGUE || o == FAILED ? strtok(s->err, "\n") : "");
    } else if (s->verbose) {
        printf("%-8s %-12s %s %s%s%s = %s (%.2f s)\n", outcome_names[o], kind_names[e->k], argv[0],
               e->file ? e->file : "", e->file ? " " : "", e->field, e->label, wall);
    }
    fflush(stdout);
}

/* ---- JSON files: every field, one mutation at a time ---------------------------------------- */

typedef struct step {
    const char *key; /* NULL: an array index */
    size_t index;
} step;

typedef struct node {
    step path[DEPTH_MAX];
    int depth;
    char name[512]; /* dotted, with [i] */
    json_type type;
    bool integer_valued;
    double number;
} node;

/* The nodes of root below (and not including) it, depth first; *n of cap. */
static void collect(json_t *v, node *cur, node *list, int *n, int cap)
{
    if (cur->depth >= DEPTH_MAX) return;
    if (json_is_object(v)) {
        const char *k;
        json_t *x;
        json_object_foreach(v, k, x)
        {
            node c = *cur;
            c.path[c.depth++] = (step){k, 0};
            snprintf(c.name, sizeof c.name, "%.300s%s%.200s", cur->name, cur->name[0] ? "." : "",
                     k);
            c.type = json_typeof(x);
            c.integer_valued = json_is_integer(x);
            c.number = json_number_value(x);
            if (*n < cap) list[(*n)++] = c;
            collect(x, &c, list, n, cap);
        }
    } else if (json_is_array(v)) {
        size_t i;
        json_t *x;
        json_array_foreach(v, i, x)
        {
            node c = *cur;
            c.path[c.depth++] = (step){NULL, i};
            snprintf(c.name, sizeof c.name, "%.300s[%zu]", cur->name, i);
            c.type = json_typeof(x);
            c.integer_valued = json_is_integer(x);
            c.number = json_number_value(x);
            if (*n < cap) list[(*n)++] = c;
            collect(x, &c, list, n, cap);
        }
    }
}

/* The parent of node's value in root. */
static json_t *parent_of(json_t *root, const node *nd)
{
    json_t *v = root;
    for (int i = 0; i < nd->depth - 1 && v; i++)
        v = nd->path[i].key ? json_object_get(v, nd->path[i].key)
                            : json_array_get(v, nd->path[i].index);
    return v;
}

/* Sets (or with NULL removes) node's value in root; takes the reference. */
static void put(json_t *root, const node *nd, json_t *val)
{
    json_t *p = parent_of(root, nd);
    const step *last = &nd->path[nd->depth - 1];
    if (last->key) {
        if (val)
            json_object_set_new(p, last->key, val);
        else
            json_object_del(p, last->key);
    } else {
        if (val)
            json_array_set_new(p, last->index, val);
        else
            json_array_remove(p, last->index);
    }
}

/* A mutation: label, the JSON value text (NULL: remove the field), the spellings a message
 * may show. */
typedef struct mutation {
    char label[64];
    char json[64];
    bool remove;
    bool add_unknown; /* add "bogus_field": 1 inside the object */
    char value[64], alt[64];
} mutation;

static int mutations_for(const node *nd, bool reduced, mutation *m)
{
    int n = 0;
#define MUT(lab, js, val, al)                                                                      \
    do {                                                                                           \
        mutation *x_ = &m[n++];                                                                    \
        memset(x_, 0, sizeof *x_);                                                                 \
        snprintf(x_->label, sizeof x_->label, "%s", lab);                                          \
        snprintf(x_->json, sizeof x_->json, "%s", js);                                             \
        snprintf(x_->value, sizeof x_->value, "%s", val);                                          \
        snprintf(x_->alt, sizeof x_->alt, "%s", al);                                               \
    } while (0)
    switch (nd->type) {
    case JSON_INTEGER:
    case JSON_REAL:
        MUT("-1e9", "-1000000000", "-1000000000", "-1e+09");
        MUT("1e9", "1000000000", "1000000000", "1e+09");
        if (nd->number != 0) MUT("0", "0", "0", "0");
        if (!reduced && nd->number >= 0 && nd->number != 1) MUT("-1", "-1", "-1", "-1");
        if (!reduced && nd->integer_valued) MUT("2.5", "2.5", "2.5", "2.5");
        if (!reduced) {
            MUT("\"x\"", "\"x\"", "x", "x");
            MUT("null", "null", "null", "null");
            MUT("true", "true", "true", "true");
        }
        break;
    case JSON_STRING:
        MUT("\"\"", "\"\"", "", "");
        MUT("\"zzz\"", "\"zzz\"", "zzz", "zzz");
        if (!reduced) {
            MUT("1", "1", "1", "1");
            MUT("null", "null", "null", "null");
        }
        break;
    case JSON_TRUE:
    case JSON_FALSE:
        MUT("1", "1", "1", "1");
        MUT("\"x\"", "\"x\"", "x", "x");
        if (!reduced) MUT("null", "null", "null", "null");
        break;
    case JSON_OBJECT:
        MUT("[]", "[]", "[]", "array");
        MUT("1", "1", "1", "1");
        if (!reduced) {
            MUT("+bogus_field", "", "bogus_field", "bogus_field");
            m[n - 1].add_unknown = true;
        }
        break;
    case JSON_ARRAY:
        MUT("{}", "{}", "{}", "object");
        MUT("[]", "[]", "[]", "[]");
        if (!reduced) MUT("1", "1", "1", "1");
        break;
    default:
        break;
    }
    MUT("missing", "", "", "");
    m[n - 1].remove = true;
#undef MUT
    return n;
}

/* How a mutated file is tried: write it to target (relative to s->dir), run argv. */
typedef struct file_sweep {
    kind k;
    const char *source; /* the shipped file, relative to the source directory */
    const char *target; /* where the mutated copy goes, relative to s->dir */
    const char *name;   /* its basename, which a message must name */
    char *const *argv;  /* the command */
    bool no_display;
    bool reduced; /* out-of-range and missing only */
    /* Which nodes: NULL for all, or a filter. */
    bool (*want)(const node *nd);
} file_sweep;

static json_t *load_json(sweep *s, const char *rel)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", s->src, rel);
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    if (!j) fprintf(stderr, "test_bad_inputs: %s: %s\n", path, je.text);
    return j;
}

static int dump(sweep *s, const json_t *j, const char *rel)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", s->dir, rel);
    return json_dump_file(j, path, JSON_INDENT(2) | JSON_REAL_PRECISION(17));
}

static int sweep_file(sweep *s, const file_sweep *fs)
{
    json_t *orig = load_json(s, fs->source);
    if (!orig) return -1;
    enum { NODES_MAX = 2048 };
    node *list = malloc(NODES_MAX * sizeof *list);
    int n = 0;
    node root = {.depth = 0};
    collect(orig, &root, list, &n, NODES_MAX);
    for (int i = 0; i < n; i++) {
        if (fs->want && !fs->want(&list[i])) continue;
        mutation m[12];
        const int nm = mutations_for(&list[i], fs->reduced, m);
        for (int j = 0; j < nm; j++) {
            json_t *doc = json_deep_copy(orig);
            if (m[j].add_unknown) {
                json_t *p = parent_of(doc, &list[i]);
                const step *last = &list[i].path[list[i].depth - 1];
                json_t *obj =
                    last->key ? json_object_get(p, last->key) : json_array_get(p, last->index);
                json_object_set_new(obj, "bogus_field", json_integer(1));
            } else if (m[j].remove) {
                put(doc, &list[i], NULL);
            } else {
                json_error_t je;
                json_t *v = json_loads(m[j].json, JSON_DECODE_ANY, &je);
                put(doc, &list[i], v);
            }
            dump(s, doc, fs->target);
            json_decref(doc);
            char field[600];
            if (m[j].add_unknown)
                snprintf(field, sizeof field, "%s%sbogus_field", list[i].name,
                         list[i].name[0] ? "." : "");
            else
                snprintf(field, sizeof field, "%s", list[i].name);
            const expect e = {fs->k,
                              fs->name,
                              field,
                              m[j].remove || m[j].add_unknown ? NULL : m[j].value,
                              m[j].alt[0] ? m[j].alt : NULL,
                              m[j].label,
                              NULL};
            one_case(s, fs->argv, fs->no_display, &e);
        }
    }
    /* Put the shipped file back for the next sweep. */
    dump(s, orig, fs->target);
    free(list);
    json_decref(orig);
    return 0;
}

/* The H-V file: what hv_inset_load reads, the boundary's points (the first and the last) and
 * their speed, height and branch (the rest of the file is autorot hv's report, which the inset
 * does not read). */
static bool hv_want(const node *nd)
{
    if (!strcmp(nd->name, "boundary") || !strcmp(nd->name, "boundary[0]") ||
        !strcmp(nd->name, "boundary[14]"))
        return true;
    static const char *const keys[] = {"speed_kt", "height_ft", "branch"};
    for (int i = 0; i < 3; i++) {
        char a[64], b[64];
        snprintf(a, sizeof a, "boundary[0].%s", keys[i]);
        snprintf(b, sizeof b, "boundary[14].%s", keys[i]);
        if (!strcmp(nd->name, a) || !strcmp(nd->name, b)) return true;
    }
    return false;
}

/* Whole-file damage: truncated, empty, not JSON, a duplicate key, trailing text, a directory,
 * nothing there. */
static void sweep_damage(sweep *s, kind k, const char *source, const char *target, const char *name,
                         char *const *argv, bool no_display)
{
    char src[1024], dst[1024];
    snprintf(src, sizeof src, "%s/%s", s->src, source);
    snprintf(dst, sizeof dst, "%s/%s", s->dir, target);
    FILE *f = fopen(src, "rb");
    if (!f) return;
    static char text[1 << 20];
    const size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    struct {
        const char *label, *field;
        size_t cut;
        const char *tail;
    } d[] = {
        {"truncated at half", "", n / 2, ""},      {"empty", "", 0, ""},
        {"not JSON", "", 0, "not json at all\n"},  {"trailing text", "", n, "\nxyz\n"},
        {"a second object", "", n, "\n{}\n"},      {"a NUL byte", "", n / 3, "\0"},
        {"duplicate format key", "format", 1, ""},
    };
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
        FILE *o = fopen(dst, "wb");
        if (!o) return;
        if (!strcmp(d[i].label, "duplicate format key")) {
            fputs("{\"format\": \"x\",", o);
            fwrite(text + 1, 1, n - 1, o);
        } else {
            fwrite(text, 1, d[i].cut, o);
            fwrite(d[i].tail, 1, !strcmp(d[i].label, "a NUL byte") ? 1 : strlen(d[i].tail), o);
            if (!strcmp(d[i].label, "a NUL byte")) fwrite(text + d[i].cut, 1, n - d[i].cut, o);
        }
        fclose(o);
        const expect e = {k, name, d[i].field, NULL, NULL, d[i].label, NULL};
        one_case(s, argv, no_display, &e);
    }
    /* A directory where the file should be, then nothing there. */
    unlink(dst);
    mkdir(dst, 0755);
    const expect ed = {k, name, "", NULL, NULL, "a directory", NULL};
    one_case(s, argv, no_display, &ed);
    rmdir(dst);
    const expect en = {k, name, "", NULL, NULL, "no such file", NULL};
    one_case(s, argv, no_display, &en);
    f = fopen(dst, "wb");
    if (f) {
        fwrite(text, 1, n, f);
        fclose(f);
    }
}

/* ---- recordings: header lines and rows ------------------------------------------------------ */

static void sweep_recording(sweep *s)
{
    /* A flight-test recording of the default scenario, made here. */
    char *rec_argv[] = {"sim", "scenarios/default.json", "--record", "rec.csv", NULL};
    double wall;
    if (run(s, rec_argv, false, &wall) != 0) {
        fprintf(stderr, "test_bad_inputs: cannot record: %s\n", s->err);
        return;
    }
    char path[600];
    snprintf(path, sizeof path, "%s/rec.csv", s->dir);
    FILE *f = fopen(path, "rb");
    if (!f) return;
    fseek(f, 0, SEEK_END);
    const long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)len + 1);
    const size_t n = fread(text, 1, (size_t)len, f);
    text[n] = '\0';
    fclose(f);
    /* Line starts. */
    enum { LINES = 16 };
    const char *line[LINES + 1];
    int nl = 0;
    for (const char *p = text; *p && nl <= LINES; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : "")
        line[nl++] = p;
    struct {
        int line; /* 1-based line replaced */
        const char *text, *field, *value;
    } c[] = {
        {1, "# autorot-recording format_version 4\n", "format_version", "4"},
        {1, "# autorot-recording\n", "format_version", NULL},
        {2, "# scenario_hash zz\n", "scenario_hash", "zz"},
        {2, "# scenario_hash 0000000000000000\n", "scenario_hash", "0000000000000000"},
        {4, "# physics_step_s 0.01\n", "physics_step_s", "0.01"},
        {4, "# physics_step_s x\n", "physics_step_s", "x"},
        {5, "# aero simple\n", "aero", "simple"},
        {5, "# aero zzz\n", "aero", "zzz"},
        {6, "# failure_source zzz\n", "failure_source", "zzz"},
        {6, "# failure_source key\n", "failure_source", NULL},
        {7, "step,collective_rad,cyclic_rad,failure\n", "columns", NULL},
        {8, "0,x,-0.03,1,0\n", "collective_rad", "x"},
        {8, "0,0.14,1e9,1,0\n", "cyclic_rad", "1e9"},
        {8, "0,1e9,-0.03,1,0\n", "collective_rad", "1e9"},
        {8, "0,nan,-0.03,1,0\n", "collective_rad", "nan"},
        {8, "0,0.14,-0.03,-0.5,0\n", "throttle", "-0.5"},
        {8, "0,0.14,-0.03,x,0\n", "throttle", "x"},
        {8, "0,0.14,-0.03,1,7\n", "failure", "7"},
        {8, "5,0.14,-0.03,1,0\n", "step", "5"},
        {8, "-1,0.14,-0.03,1,0\n", "step", "-1"},
        {9, "1,0.14\n", "fields", NULL},
        {10, "", "step", NULL},
    };
    char *argv[] = {"sim", "scenarios/default.json", "--pilot", "recorded:bad.csv", NULL};
    char bad[700];
    snprintf(bad, sizeof bad, "%s/bad.csv", s->dir);
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
        if (c[i].line >= nl) continue;
        FILE *o = fopen(bad, "wb");
        if (!o) break;
        fwrite(text, 1, (size_t)(line[c[i].line - 1] - text), o);
        fputs(c[i].text, o);
        const char *rest = line[c[i].line];
        fwrite(rest, 1, n - (size_t)(rest - text), o);
        fclose(o);
        char label[96];
        snprintf(label, sizeof label, "line %d: %.*s", c[i].line, (int)strcspn(c[i].text, "\n"),
                 c[i].text);
        const expect e = {K_RECORDING, "bad.csv", c[i].field, c[i].value, NULL, label, NULL};
        one_case(s, argv, false, &e);
    }
    /* The end line cut off, and the rows cut short (a partial recording of a killed run). */
    free(text);
}

/* ---- options -------------------------------------------------------------------------------- */

typedef enum { O_NUM, O_INT, O_ENUM, O_OUT, O_IN, O_FLAG, O_SIZE, O_PILOT } opt_kind;

typedef struct opt_case {
    const char *command;
    const char *option; /* "--fps" */
    opt_kind kind;
    const char *ext; /* O_OUT: the extension a good name has */
} opt_case;

/* Each command's base arguments (they succeed quickly: 64x64 frames at 1 per second, 10
 * collocation intervals); the option under test goes after them, and a later value wins. */
static int base_args(const char *command, char **argv)
{
    int n = 0;
    argv[n++] = (char *)command;
    if (!strcmp(command, "sim")) {
        argv[n++] = "scenarios/default.json";
    } else if (!strcmp(command, "replay")) {
        char *a[] = {"scenarios/default.json",
                     "--frames",
                     "fr",
                     "--no-ghost",
                     "--size",
                     "64x64",
                     "--fps",
                     "1"};
        for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) argv[n++] = a[i];
    } else if (!strcmp(command, "optimal")) {
        char *a[] = {"scenarios/default.json", "-o", "o.json", "--intervals", "10"};
        for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) argv[n++] = a[i];
    } else if (!strcmp(command, "hv")) {
        char *a[] = {"scenarios/helicopters/s58.json",
                     "-o",
                     "hv.json",
                     "--intervals",
                     "10",
                     "--processes",
                     "1"};
        for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) argv[n++] = a[i];
    } else if (!strcmp(command, "debrief")) {
        char *a[] = {"scenarios/default.json", "--pilot", "flight-test", "-o", "d.json"};
        for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) argv[n++] = a[i];
    } else if (!strcmp(command, "trim")) {
        char *a[] = {"scenarios/helicopters/s58.json", "--speed-kt", "60", "--json"};
        for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) argv[n++] = a[i];
    } else if (!strcmp(command, "curves-inflow")) {
        argv[0] = "curves";
        char *a[] = {"inflow", "--rotor-aoa-deg", "45"};
        for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) argv[n++] = a[i];
    } else if (!strcmp(command, "curves-torque")) {
        argv[0] = "curves";
        char *a[] = {"torque", "--thrust-coefficient", "0.005"};
        for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) argv[n++] = a[i];
    } else if (!strcmp(command, "fly")) {
        char *a[] = {"scenarios/default.json", "--logbook", "logbook"};
        for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) argv[n++] = a[i];
    }
    return n;
}

static const opt_case opt_cases[] = {
    {"sim", "--pilot", O_PILOT, NULL},
    {"sim", "--aero", O_ENUM, NULL},
    {"sim", "--telemetry", O_OUT, ".csv"},
    {"sim", "--telemetry-hz", O_NUM, NULL},
    {"sim", "--record", O_OUT, ".csv"},
    {"sim", "--no-rate-limits", O_FLAG, NULL},
    {"replay", "--pilot", O_PILOT, NULL},
    {"replay", "--frames", O_OUT, ""},
    {"replay", "--fps", O_NUM, NULL},
    {"replay", "--size", O_SIZE, NULL},
    {"replay", "--camera", O_ENUM, NULL},
    {"replay", "--no-ghost", O_FLAG, NULL},
    {"replay", "--no-hud", O_FLAG, NULL},
    {"replay", "--hv", O_IN, NULL},
    {"replay", "--debrief", O_OUT, ".png"},
    {"replay", "--audio", O_OUT, ".wav"},
    {"replay", "--from", O_NUM, NULL},
    {"replay", "--to", O_NUM, NULL},
    {"replay", "--aero", O_ENUM, NULL},
    {"replay", "--telemetry-hz", O_NUM, NULL},
    {"replay", "--record", O_OUT, ".csv"},
    {"optimal", "--output", O_OUT, ".json"},
    {"optimal", "--csv", O_OUT, ".csv"},
    {"optimal", "--aero", O_ENUM, NULL},
    {"optimal", "--model", O_ENUM, NULL},
    {"optimal", "--intervals", O_INT, NULL},
    {"optimal", "--method", O_ENUM, NULL},
    {"optimal", "--plot", O_OUT, ".png"},
    {"optimal", "--locus", O_OUT, ".png"},
    {"optimal", "--path", O_OUT, ".png"},
    {"optimal", "--nonoptimal", O_FLAG, NULL},
    {"hv", "--output", O_OUT, ".json"},
    {"hv", "--plot", O_OUT, ".png"},
    {"hv", "--flight-path-deg", O_NUM, NULL},
    {"hv", "--model", O_ENUM, NULL},
    {"hv", "--aero", O_ENUM, NULL},
    {"hv", "--gross-weight-kg", O_NUM, NULL},
    {"hv", "--density-altitude-ft", O_NUM, NULL},
    {"hv", "--intervals", O_INT, NULL},
    {"hv", "--method", O_ENUM, NULL},
    {"hv", "--points", O_INT, NULL},
    {"hv", "--processes", O_INT, NULL},
    {"hv", "--family", O_FLAG, NULL},
    {"debrief", "--pilot", O_PILOT, NULL},
    {"debrief", "--output", O_OUT, ".json"},
    {"debrief", "--plot", O_OUT, ".png"},
    {"debrief", "--aero", O_ENUM, NULL},
    {"trim", "--speed-kt", O_NUM, NULL},
    {"trim", "--flight-path-deg", O_NUM, NULL},
    {"trim", "--aero", O_ENUM, NULL},
    {"trim", "--model", O_ENUM, NULL},
    {"trim", "--gross-weight-kg", O_NUM, NULL},
    {"trim", "--density-altitude-ft", O_NUM, NULL},
    {"trim", "--rotor-rpm", O_NUM, NULL},
    {"curves-inflow", "--rotor-aoa-deg", O_NUM, NULL},
    {"curves-inflow", "--step", O_NUM, NULL},
    {"curves-inflow", "--aero", O_ENUM, NULL},
    {"curves-inflow", "--output", O_OUT, ".csv"},
    {"curves-torque", "--thrust-coefficient", O_NUM, NULL},
    {"curves-torque", "--helicopter", O_IN, NULL},
    {"fly", "--input", O_ENUM, NULL},
    {"fly", "--mapping", O_IN, NULL},
    {"fly", "--size", O_SIZE, NULL},
    {"fly", "--camera", O_ENUM, NULL},
    {"fly", "--hv", O_IN, NULL},
    {"fly", "--failure", O_ENUM, NULL},
    {"fly", "--seed", O_INT, NULL},
    {"fly", "--record", O_OUT, ".csv"},
    {"fly", "--logbook", O_OUT, ""},
    {"fly", "--clock", O_ENUM, NULL},
    {"fly", "--max-frames", O_INT, NULL},
    {"fly", "--screenshot", O_OUT, ".png"},
    {"fly", "--aero", O_ENUM, NULL},
};

/* Known legitimate acceptances of option values. */
typedef struct known_opt {
    const char *command, *option, *value, *why;
} known_opt;
static const known_opt known_opts[] = {
    {"replay", "--from", "-1", "1 s before the failure: inside -3600 to 3600"},
    {"replay", "--from", "0", "the failure: inside -3600 to 3600"},
    {"replay", "--to", "0", "the failure: inside -3600 to 3600"},
    {"hv", "--flight-path-deg", "0", "the default"},
    {"hv", "--flight-path-deg", "-1", "inside -10 to 10 deg"},
    {"hv", "--density-altitude-ft", "0", "the default"},
    {"hv", "--density-altitude-ft", "-1", "inside -1000 to 10000 ft"},
    {"trim", "--flight-path-deg", "0", "the default"},
    {"trim", "--flight-path-deg", "-1", "inside -30 to 30 deg"},
    {"trim", "--speed-kt", "0", "hover: inside 0 to 150 kt"},
    {"trim", "--density-altitude-ft", "0", "the default"},
    {"trim", "--density-altitude-ft", "-1", "inside -1000 to 10000 ft"},
    {"fly", "--seed", "0", "inside 0 to 2^53"},
    {"fly", "--seed", "1e9", "inside 0 to 2^53, a whole number"},
    {"fly", "--max-frames", "1e9", "inside 1 to 10^9"},
    {"replay", "--frames", "no/such/dir/x", "a frames directory is created (mkdir -p)"},
    {"replay", "--to", "-1", "1 s before the failure: inside -3600 to 3600"},
    {"fly", "--logbook", "no/such/dir/x", "the logbook directory is created (mkdir -p)"},
    {"fly", "--hv", "/nonexistent.json", "the inset is left out with a note: autorot hv writes it"},
    {"replay", "--hv", "/nonexistent.json",
     "the inset is left out with a note: autorot hv writes it"},
};

/* The reason a value is legitimately accepted, or NULL. */
static const char *known_option(const opt_case *oc, const char *value)
{
    for (size_t i = 0; i < sizeof known_opts / sizeof known_opts[0]; i++)
        if (!strcmp(known_opts[i].command, oc->command) &&
            !strcmp(known_opts[i].option, oc->option) && !strcmp(known_opts[i].value, value))
            return known_opts[i].why;
    return NULL;
}

static void option_case(sweep *s, const opt_case *oc, const char *value, const char *label)
{
    char *argv[ARGS_MAX + 1];
    int n = base_args(oc->command, argv);
    argv[n++] = (char *)oc->option;
    if (value) argv[n++] = (char *)value;
    argv[n] = NULL;
    expect e = {
        K_OPTION, NULL, oc->option, value, NULL, label, value ? known_option(oc, value) : NULL};
    /* An input file that cannot be read: naming the path (the value) is naming the option's
     * value; the loader's message is the file's own. */
    const char *path = value && (oc->kind == O_IN || oc->kind == O_PILOT) && value[0]
                           ? (strncmp(value, "recorded:", 9) ? value : value + 9)
                           : NULL;
    if (path && path[0]) {
        e.file = path;
        e.field = "";
        e.value = NULL;
    }
    /* Outputs of accepted runs are cleared so that the next case starts from nothing. */
    char rm[900];
    snprintf(rm, sizeof rm, "rm -rf '%s/fr' '%s/logbook' '%s/no'", s->dir, s->dir, s->dir);
    if (system(rm) != 0) fprintf(stderr, "test_bad_inputs: %s failed\n", rm);
    one_case(s, argv, !strcmp(oc->command, "fly"), &e);
}

static void sweep_options(sweep *s)
{
    static const char *const nums[] = {"",    "x",    "-1", "0",  "1e9", "-1e9", "nan",
                                       "inf", "0x10", " 5", "5 ", "1,5", "1e"};
    static const char *const ints[] = {"", "x", "-1", "0", "1e9", "2.5", "0x10", "nan", " 5"};
    static const char *const enums[] = {"", "zzz", "1", "MODIFIED"};
    static const char *const sizes[] = {"",       "x",        "0x0",     "64",     "64x",    "x64",
                                        "-64x64", "64x64x64", "1e9x1e9", " 64x64", "64 x 64"};
    static const char *const pilots[] = {"",
                                         "zzz",
                                         "recorded:",
                                         "recorded:/nonexistent.csv",
                                         "recorded:scenarios",
                                         "recorded:/dev/zero"};
    for (size_t i = 0; i < sizeof opt_cases / sizeof opt_cases[0]; i++) {
        const opt_case *oc = &opt_cases[i];
        const char *const *vals = NULL;
        size_t nv = 0;
        char outs[4][300];
        const char *outv[4];
        switch (oc->kind) {
        case O_NUM:
            vals = nums, nv = sizeof nums / sizeof nums[0];
            break;
        case O_INT:
            vals = ints, nv = sizeof ints / sizeof ints[0];
            break;
        case O_ENUM:
            vals = enums, nv = sizeof enums / sizeof enums[0];
            break;
        case O_SIZE:
            vals = sizes, nv = sizeof sizes / sizeof sizes[0];
            break;
        case O_PILOT:
            vals = pilots, nv = sizeof pilots / sizeof pilots[0];
            break;
        case O_OUT:
            /* Empty, in a directory that does not exist, a directory, the scenario itself. */
            snprintf(outs[0], sizeof outs[0], "%s", "");
            /* Inside the working directory: run as root, a missing directory at / would
             * be created by the --frames case and then hold the others' outputs. */
            snprintf(outs[1], sizeof outs[1], "no/such/dir/x%s", oc->ext);
            snprintf(outs[2], sizeof outs[2], "%s",
                     oc->ext[0] ? "scenarios" : "scenarios/default.json");
            /* An input of the command (curves inflow reads none: its output may go
             * anywhere, and the case is left out). */
            snprintf(outs[3], sizeof outs[3], "%s",
                     !strcmp(oc->command, "hv") || !strcmp(oc->command, "curves-torque") ||
                             !strcmp(oc->command, "trim")
                         ? "scenarios/helicopters/s58.json"
                         : "scenarios/default.json");
            for (int k = 0; k < 4; k++) outv[k] = outs[k];
            vals = outv, nv = strcmp(oc->command, "curves-inflow") ? 4 : 3;
            break;
        case O_IN:
            outv[0] = "", outv[1] = "/nonexistent.json", outv[2] = "scenarios",
            outv[3] = "/dev/zero";
            vals = outv, nv = 4;
            break;
        case O_FLAG:
            break;
        }
        for (size_t k = 0; k < nv; k++) {
            char label[320];
            snprintf(label, sizeof label, "'%s'", vals[k]);
            option_case(s, oc, vals[k], label);
        }
        if (oc->kind == O_FLAG) {
            /* A value given to a flag. */
            char flag[64];
            snprintf(flag, sizeof flag, "%s=1", oc->option);
            char *argv[ARGS_MAX + 1];
            int n = base_args(oc->command, argv);
            argv[n++] = flag;
            argv[n] = NULL;
            const expect e = {K_OPTION, NULL, oc->option, "1", NULL, "=1", NULL};
            one_case(s, argv, false, &e);
        } else {
            /* The value left off (the option last). */
            option_case(s, oc, NULL, "no value");
        }
    }
    /* Per command: an unknown option, a stray argument, nothing at all. */
    static const char *const commands[] = {"sim",     "replay", "optimal",       "hv",
                                           "debrief", "trim",   "curves-inflow", "fly"};
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++) {
        char *argv[ARGS_MAX + 1];
        const bool fly = !strcmp(commands[i], "fly");
        int n = base_args(commands[i], argv);
        argv[n] = "--bogus";
        argv[n + 1] = NULL;
        const expect e1 = {K_OPTION, NULL, "--bogus", NULL, NULL, "unknown option", NULL};
        one_case(s, argv, fly, &e1);
        argv[n] = "stray.json";
        const expect e2 = {K_OPTION, NULL, "stray.json", NULL, NULL, "a stray argument", NULL};
        one_case(s, argv, fly, &e2);
        if (!fly) { /* fly's scenario is optional */
            argv[1] = NULL;
            const expect e3 = {K_OPTION, NULL, "", NULL, NULL, "no arguments", NULL};
            one_case(s, argv, fly, &e3);
        }
    }
}

/* ---- the sweep ------------------------------------------------------------------------------ */

static char *const sim_default[] = {"sim", "mut/default.json", NULL};
static char *const sim_heli[] = {"sim", "heli/default.json", NULL};
/* The light trainer's default scenario, beside the helicopters as default.json is. */
static char *const sim_heli_r22[] = {"sim", "heli/r22-default.json", NULL};
static char *const fly_mapping[] = {"fly",       "scenarios/default.json", "--logbook", "logbook",
                                    "--mapping", "mapping.json",           NULL};
static char *const fly_script[] = {"fly",     "scenarios/default.json", "--logbook", "logbook",
                                   "--input", "script:script.json",     NULL};
static char *const replay_hv[] = {"replay",     "scenarios/default.json",
                                  "--frames",   "fr",
                                  "--no-ghost", "--size",
                                  "64x64",      "--fps",
                                  "1",          "--hv",
                                  "hv.json",    NULL};

static int copy(sweep *s, const char *from_src, const char *to_dir)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "cp -r '%s/%s' '%s/%s'", s->src, from_src, s->dir, to_dir);
    return system(cmd);
}

int main(int argc, char **argv)
{
    sweep *s = calloc(1, sizeof *s);
    s->only = -1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--full")) s->full = true;
        if (!strcmp(argv[i], "-v")) s->verbose = true;
        if (!strcmp(argv[i], "--only") && i + 1 < argc) {
            s->only = -2;
            for (int k = 0; k < N_KINDS; k++)
                if (!strcmp(argv[i + 1], kind_names[k])) s->only = k;
            if (s->only == -2) return 2;
            i++;
        }
        if (!strcmp(argv[i], "--shard") && i + 1 < argc &&
            sscanf(argv[++i], "%d/%d", &s->shard, &s->shards) != 2)
            return 2;
    }
    s->stride = s->full ? 1 : SAMPLE_STRIDE;
    s->bin = getenv("AUTOROT_BIN") ? getenv("AUTOROT_BIN") : "autorot";
    s->src = getenv("AUTOROT_SOURCE_DIR") ? getenv("AUTOROT_SOURCE_DIR") : ".";
    snprintf(s->dir, sizeof s->dir, "/tmp/autorot-bad-inputs-XXXXXX");
    if (!mkdtemp(s->dir)) {
        perror("mkdtemp");
        return 1;
    }
    char d[400];
    /* A copy of the executable: a rebuild during a long sweep does not change it under it. */
    static char bin[300];
    snprintf(bin, sizeof bin, "%s/autorot", s->dir);
    snprintf(d, sizeof d, "cp '%s' '%s'", s->bin, bin);
    if (system(d) != 0) {
        fprintf(stderr, "test_bad_inputs: cannot copy %s\n", s->bin);
        return 1;
    }
    s->bin = bin;
    snprintf(d, sizeof d, "%s/mut", s->dir);
    mkdir(d, 0755);
    snprintf(d, sizeof d, "%s/heli", s->dir);
    mkdir(d, 0755);
    if (copy(s, "scenarios", "scenarios") || copy(s, "scenarios", "mut/") ||
        copy(s, "scenarios/helicopters", "heli/helicopters") ||
        copy(s, "scenarios/default.json", "heli/default.json") ||
        copy(s, "assets/input/default.json", "mapping.json") ||
        copy(s, "tests/fuzz/corpus/fuzz_input_script/joystick.json", "script.json") ||
        copy(s, "tests/fuzz/corpus/fuzz_hv_inset/s58-hv.json", "hv.json")) {
        fprintf(stderr, "test_bad_inputs: cannot copy the shipped files\n");
        return 1;
    }
    /* mut/ holds scenarios/'s contents: mut/default.json beside mut/helicopters/. */
    snprintf(d, sizeof d, "cp -r '%s/scenarios/.' '%s/mut/'", s->src, s->dir);
    if (system(d) != 0) return 1;

    {
        json_t *r22 = load_json(s, "scenarios/r22/default.json");
        if (!r22 || json_object_set_new(r22, "helicopter", json_string("helicopters/r22.json")) ||
            dump(s, r22, "heli/r22-default.json"))
            return 1;
        json_decref(r22);
    }
    /* The shipped files as dumped here are accepted (else every case would be refused). */
    const file_sweep files[] = {
        {K_SCENARIO, "scenarios/default.json", "mut/default.json", "default.json", sim_default,
         false, false, NULL},
        {K_HELI, "scenarios/helicopters/s58.json", "heli/helicopters/s58.json", "s58.json",
         sim_heli, false, false, NULL},
        {K_HELI, "scenarios/helicopters/r22.json", "heli/helicopters/r22.json", "r22.json",
         sim_heli_r22, false, false, NULL},
        {K_MAPPING, "assets/input/default.json", "mapping.json", "mapping.json", fly_mapping, true,
         false, NULL},
        {K_SCRIPT, "tests/fuzz/corpus/fuzz_input_script/joystick.json", "script.json",
         "script.json", fly_script, true, false, NULL},
        {K_HV, "tests/fuzz/corpus/fuzz_hv_inset/s58-hv.json", "hv.json", "hv.json", replay_hv,
         false, true, hv_want},
    };
    int failures = 0;
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        json_t *j = load_json(s, files[i].source);
        if (!j || dump(s, j, files[i].target)) return 1;
        json_decref(j);
        double wall;
        const int st = run(s, files[i].argv, files[i].no_display, &wall);
        const bool fly = !strcmp(files[i].argv[0], "fly");
        const bool ok =
            WIFEXITED(st) &&
            (WEXITSTATUS(st) == 0 || (fly && WEXITSTATUS(st) == 1 && strstr(s->err, "no display")));
        if (!ok) {
            printf("FAIL the unmutated %s is not accepted: %s\n", files[i].source, s->err);
            failures++;
        }
    }
    if (failures) return 1;

    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) sweep_file(s, &files[i]);
    /* The other scenarios: out-of-range and missing values, flown by the flight-test pilot
     * (their own is mostly the optimal one, a solve per run). */
    static const char *const others[] = {"climb-60kt",      "hover-100ft", "hover-300ft",
                                         "hover-30ft",      "hover-600ft", "level-40kt-100ft",
                                         "level-60kt-500ft"};
    for (size_t i = 0; i < sizeof others / sizeof others[0]; i++) {
        char source[128], target[128], name[128];
        snprintf(source, sizeof source, "scenarios/%s.json", others[i]);
        snprintf(target, sizeof target, "mut/%s.json", others[i]);
        snprintf(name, sizeof name, "%s.json", others[i]);
        char *argv_o[] = {"sim", target, "--pilot", "flight-test", NULL};
        const file_sweep fs = {K_SCENARIO, source, target, name, argv_o, false, true, NULL};
        sweep_file(s, &fs);
    }
    sweep_damage(s, K_SCENARIO, "scenarios/default.json", "mut/default.json", "default.json",
                 sim_default, false);
    sweep_damage(s, K_HELI, "scenarios/helicopters/s58.json", "heli/helicopters/s58.json",
                 "s58.json", sim_heli, false);
    sweep_damage(s, K_MAPPING, "assets/input/default.json", "mapping.json", "mapping.json",
                 fly_mapping, true);
    sweep_damage(s, K_SCRIPT, "tests/fuzz/corpus/fuzz_input_script/joystick.json", "script.json",
                 "script.json", fly_script, true);
    sweep_damage(s, K_HV, "tests/fuzz/corpus/fuzz_hv_inset/s58-hv.json", "hv.json", "hv.json",
                 replay_hv, false);
    sweep_recording(s);
    sweep_options(s);

    printf("\nbad inputs through the command line (%s): %d tried\n",
           s->full ? "every case" : "a sample", s->tried);
    printf("%-14s", "");
    for (int o = 0; o < N_OUTCOMES; o++) printf(" %9s", outcome_names[o]);
    printf("\n");
    for (int k = 0; k < N_KINDS; k++) {
        printf("%-14s", kind_names[k]);
        for (int o = 0; o < N_OUTCOMES; o++) printf(" %9d", s->by_kind[k][o]);
        printf("\n");
    }
    printf("%-14s", "all");
    for (int o = 0; o < N_OUTCOMES; o++) printf(" %9d", s->count[o]);
    printf("\nslowest clean refusal: %.2f s (%s)\n", s->slowest_clean_s, s->slowest_clean);
    char rm[400];
    snprintf(rm, sizeof rm, "rm -rf '%s'", s->dir);
    if (system(rm) != 0) {
    }
    const int findings = s->count[VAGUE] + s->count[ACCEPTED] + s->count[FAILED] + s->count[CRASH];
    printf("%d findings\n", findings);
    free(s);
    return findings ? 1 : 0;
}
