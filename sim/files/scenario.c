/* scenario.c: scenario files (docs/formats.md): loading, defaults, checks, names. */
#include "sim/files/scenario.h"
#include "sim/files/hash.h"
#include "sim/files/heli_file.h"
#include "sim/files/json_doc.h"
#include "sim/model/atmos.h"
#include "sim/model/units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SCENARIO_FORMAT  "autorot-scenario"
#define SCENARIO_VERSION 1

/* Defaults (docs/formats.md lists them). The initial condition and failure are those of
 * scenarios/default.json, so that scenario_defaults alone is a runnable scenario. */
#define DEFAULT_HEIGHT_FT          400.0
#define DEFAULT_SPEED_KT           70.0
#define DEFAULT_FAILURE_TIME_S     2.0
#define DEFAULT_PILOT_DELAY_S      0.5 /* the paper's reaction delay */
#define DEFAULT_TIME_LIMIT_S       120.0
#define DEFAULT_PHYSICS_STEP_S     0.001
#define DEFAULT_FT_COLLECTIVE_DEG  4.0 /* near steady autorotation's (docs/model.md 16.7) */
#define DEFAULT_FT_LOWER_TIME_S    1.0
#define DEFAULT_FT_FLARE_HEIGHT_FT 80.0
#define DEFAULT_FT_PULL_HEIGHT_FT  35.0
#define DEFAULT_FT_FLARE_COLL_DEG  12.0
#define DEFAULT_FT_FLARE_TIME_S    1.5
#define DEFAULT_FT_GLIDE_SPEED_KT  50.0

static const char *const pilot_names[] = {"hold",    "schedule", "flight-test",
                                          "optimal", "recorded", "human"};
static const char *const camera_names[] = {"side", "chase", "cockpit"};

/* Pilots a scenario file may name; "recorded" and "human" come from the command line. */
#define FILE_PILOTS  "\"hold\", \"schedule\", \"flight-test\" or \"optimal\""
#define FILE_CAMERAS "\"side\", \"chase\" or \"cockpit\""

const char *scenario_pilot_name(scenario_pilot_kind k)
{
    size_t i = (size_t)k;
    return i < sizeof pilot_names / sizeof pilot_names[0] ? pilot_names[i] : NULL;
}

int scenario_pilot_from_name(const char *name)
{
    for (size_t i = 0; name && i < sizeof pilot_names / sizeof pilot_names[0]; i++)
        if (strcmp(name, pilot_names[i]) == 0) return (int)i;
    return -1;
}

const char *scenario_camera_name(scenario_camera_kind k)
{
    size_t i = (size_t)k;
    return i < sizeof camera_names / sizeof camera_names[0] ? camera_names[i] : NULL;
}

int scenario_camera_from_name(const char *name)
{
    for (size_t i = 0; name && i < sizeof camera_names / sizeof camera_names[0]; i++)
        if (strcmp(name, camera_names[i]) == 0) return (int)i;
    return -1;
}

static double clamp(double x, double lo, double hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

void scenario_defaults(scenario *s, const heli_params *heli)
{
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", "defaults");
    s->heli = *heli;
    s->density_altitude_m = 0.0;
    s->air_density_kg_m3 = atmos_density_kg_m3(0.0);
    s->gross_weight_kg = heli->mass_kg;
    s->initial_height_m = DEFAULT_HEIGHT_FT * UNITS_M_PER_FT;
    s->initial_speed_mps = DEFAULT_SPEED_KT * UNITS_MPS_PER_KT;
    s->initial_flight_path_rad = 0.0;
    s->failure_kind = SCENARIO_FAILURE_AT_TIME;
    s->failure_time_s = DEFAULT_FAILURE_TIME_S;
    s->failure_height_m = 0.0;
    s->pilot_delay_s = DEFAULT_PILOT_DELAY_S;
    s->pilot = SCENARIO_PILOT_FLIGHT_TEST;
    s->camera = SCENARIO_CAMERA_SIDE;
    /* The flight-test collectives are kept inside this helicopter's rigging. */
    const double lo = heli->collective_min_rad, hi = heli->collective_max_rad;
    scenario_flight_test *ft = &s->flight_test;
    ft->collective_down_rad = clamp(units_rad(DEFAULT_FT_COLLECTIVE_DEG), lo, hi);
    ft->lower_time_s = DEFAULT_FT_LOWER_TIME_S;
    ft->flare_height_m = DEFAULT_FT_FLARE_HEIGHT_FT * UNITS_M_PER_FT;
    ft->pull_height_m = DEFAULT_FT_PULL_HEIGHT_FT * UNITS_M_PER_FT;
    ft->flare_collective_rad = clamp(units_rad(DEFAULT_FT_FLARE_COLL_DEG), lo, hi);
    ft->flare_time_s = DEFAULT_FT_FLARE_TIME_S;
    ft->glide_speed_mps = DEFAULT_FT_GLIDE_SPEED_KT * UNITS_MPS_PER_KT;
    s->time_limit_s = DEFAULT_TIME_LIMIT_S;
    s->physics_step_s = DEFAULT_PHYSICS_STEP_S;
}

/* ---- the loader ---------------------------------------------------------------------------- */

static int get_num(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                   double lo, double hi, const char *unit, bool required, double *out)
{
    json_doc_range r = {lo, hi, unit, false, NULL};
    return json_doc_get_number(d, obj, obj_path, key, &r, required, out);
}

/* A blade angle in degrees at path that must lie in [lo_rad, hi_rad] (compared in radians, so
 * that the rigging's own end values are accepted exactly). */
static int check_angle(const json_doc *d, const json_t *v, const char *path, double lo_rad,
                       double hi_rad, const char *what, double *out_rad)
{
    json_doc_range r = {units_deg(lo_rad), units_deg(hi_rad), "deg", false, what};
    double deg;
    if (!json_is_number(v)) return json_doc_check_number(d, v, path, &r, &deg); /* type error */
    double rad = units_rad(json_number_value(v));
    if (!(rad >= lo_rad && rad <= hi_rad)) {
        char allowed[128];
        json_doc_range_text(&r, allowed, sizeof allowed);
        return json_doc_error(d, path, allowed, "must be a number from %s (%s)", allowed, what);
    }
    *out_rad = rad;
    return 0;
}

static int get_angle(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                     double lo_rad, double hi_rad, const char *what, double *out_rad)
{
    const json_t *v = json_object_get(obj, key);
    if (!v) return 0;
    char path[JSON_DOC_PATH_MAX];
    json_doc_path(path, sizeof path, obj_path, key);
    return check_angle(d, v, path, lo_rad, hi_rad, what, out_rad) ? -1 : 1;
}

/* Resolves the helicopter path against the scenario's directory into heli_path, then reads
 * and parses the file. On success the caller owns *heli_text. */
static int load_helicopter(const json_doc *d, const char *scenario_path, char *heli_path,
                           heli_params *heli, char **heli_text, size_t *heli_len)
{
    char rel[SCENARIO_PATH_MAX];
    const char *allowed = "a helicopter file, relative to the scenario file's directory";
    if (json_doc_get_string(d, d->root, "", "helicopter", true, rel, sizeof rel) < 0) return -1;
    const char *slash = strrchr(scenario_path, '/');
    int dir_len = rel[0] == '/' || !slash ? 0 : (int)(slash - scenario_path + 1);
    int n = snprintf(heli_path, SCENARIO_PATH_MAX, "%.*s%s", dir_len, scenario_path, rel);
    if (n < 0 || n >= SCENARIO_PATH_MAX)
        return json_doc_error(d, "helicopter", allowed, "the resolved path is longer than %d bytes",
                              SCENARIO_PATH_MAX - 1);
    file_error heli_err;
    if (json_doc_read_file(heli_path, heli_text, heli_len, &heli_err))
        return json_doc_error(d, "helicopter", allowed, "cannot read helicopter file '%s': %s",
                              heli_path, heli_err.message);
    if (heli_file_parse(*heli_text, *heli_len, heli_path, heli, d->err)) {
        free(*heli_text);
        *heli_text = NULL;
        return -1;
    }
    return 0;
}

static int load_environment(const json_doc *d, scenario *s, double heli_mass_kg)
{
    const json_t *env;
    int found = json_doc_get_object(d, d->root, "", "environment", false, &env);
    if (found <= 0) return found;
    static const char *const keys[] = {"density_altitude_ft", "gross_weight_kg", NULL};
    if (json_doc_check_keys(d, env, "environment", keys)) return -1;
    double alt_ft = 0.0;
    if (get_num(d, env, "environment", "density_altitude_ft", -1000.0, 10000.0, "ft", false,
                &alt_ft) < 0)
        return -1;
    s->density_altitude_m = alt_ft * UNITS_M_PER_FT;
    char note[96];
    snprintf(note, sizeof note, "0.5 to 1.3 times the helicopter's %.10g kg", heli_mass_kg);
    json_doc_range r = {0.5 * heli_mass_kg, 1.3 * heli_mass_kg, "kg", false, note};
    return json_doc_get_number(d, env, "environment", "gross_weight_kg", &r, false,
                               &s->gross_weight_kg) < 0
               ? -1
               : 0;
}

static int load_initial(const json_doc *d, scenario *s, double *height_ft)
{
    const json_t *in;
    if (json_doc_get_object(d, d->root, "", "initial", true, &in) < 0) return -1;
    static const char *const keys[] = {"height_ft", "speed_kt", "flight_path_deg", NULL};
    if (json_doc_check_keys(d, in, "initial", keys)) return -1;
    double speed_kt, gamma_deg = 0.0;
    if (get_num(d, in, "initial", "height_ft", 0.0, 10000.0, "ft", true, height_ft) < 0 ||
        get_num(d, in, "initial", "speed_kt", 0.0, 150.0, "kt", true, &speed_kt) < 0 ||
        get_num(d, in, "initial", "flight_path_deg", -30.0, 30.0, "deg", false, &gamma_deg) < 0)
        return -1;
    /* The run starts in powered flight: at 0 the wheels are on the ground, and the first gear
     * contact (the touchdown) would come before the failure. */
    if (!(*height_ft > 0.0))
        return json_doc_error(d, "initial.height_ft", "more than 0 and at most 10000 ft",
                              "must be more than 0 and at most 10000 ft: the run starts in "
                              "powered flight, and at 0 ft the wheels are on the ground");
    s->initial_height_m = *height_ft * UNITS_M_PER_FT;
    s->initial_speed_mps = speed_kt * UNITS_MPS_PER_KT;
    s->initial_flight_path_rad = units_rad(gamma_deg);
    s->initial_height_line = json_doc_line(d, "initial.height_ft");
    s->initial_speed_line = json_doc_line(d, "initial.speed_kt");
    return 0;
}

/* Rate of climb of the powered trim (negative: descending), m/s. */
static double trim_climb_mps(const scenario *s)
{
    return s->initial_speed_mps * tan(s->initial_flight_path_rad);
}

static int load_failure(const json_doc *d, scenario *s, double height_ft)
{
    const json_t *f;
    if (json_doc_get_object(d, d->root, "", "failure", true, &f) < 0) return -1;
    static const char *const keys[] = {"time_s", "below_height_ft", "manual", "simulated", NULL};
    if (json_doc_check_keys(d, f, "failure", keys)) return -1;
    if (json_doc_get_bool(d, f, "failure", "simulated", false, &s->failure_simulated) < 0)
        return -1;
    const char *one = "exactly one of \"time_s\", \"below_height_ft\" or \"manual\": true";
    const size_t triggers = json_object_size(f) - (json_object_get(f, "simulated") ? 1 : 0);
    if (triggers != 1)
        return json_doc_error(d, "failure", one, "gives %zu triggers; it must give %s", triggers,
                              one);
    const double climb = trim_climb_mps(s);
    char allowed[160];
    if (json_object_get(f, "time_s")) {
        s->failure_kind = SCENARIO_FAILURE_AT_TIME;
        s->failure_line = json_doc_line(d, "failure.time_s");
        json_doc_range r = {0.0, s->time_limit_s, "s", false, "within the run's time_limit_s"};
        if (json_doc_get_number(d, f, "failure", "time_s", &r, true, &s->failure_time_s) < 0)
            return -1;
        /* The powered trim flies a straight path: descending, it reaches the ground at t_g, and
         * a failure after that would come after the touchdown. */
        if (climb < 0.0) {
            const double t_ground = s->initial_height_m / -climb;
            const double t_max = floor(t_ground * 1000.0) / 1000.0 - 0.001; /* strictly before */
            if (!(s->failure_time_s <= t_max)) {
                snprintf(allowed, sizeof allowed, "0 to %.3f s", t_max > 0.0 ? t_max : 0.0);
                return json_doc_error(d, "failure.time_s", allowed,
                                      "must be %s: the powered trim descends at %.4g ft/s from "
                                      "%.10g ft and reaches the ground at %.3f s, before the "
                                      "failure",
                                      allowed, -climb / UNITS_M_PER_FT, height_ft, t_ground);
            }
        }
        return 0;
    }
    if (json_object_get(f, "below_height_ft")) {
        s->failure_kind = SCENARIO_FAILURE_BELOW_HEIGHT;
        s->failure_line = json_doc_line(d, "failure.below_height_ft");
        json_doc_range r = {0.0, height_ft, "ft", false, "at most the initial height"};
        double h_ft;
        if (json_doc_get_number(d, f, "failure", "below_height_ft", &r, true, &h_ft) < 0) return -1;
        s->failure_height_m = h_ft * UNITS_M_PER_FT;
        snprintf(allowed, sizeof allowed, "more than 0 and at most %.10g ft (the initial height)",
                 height_ft);
        if (!(h_ft > 0.0))
            return json_doc_error(d, "failure.below_height_ft", allowed,
                                  "must be %s: at 0 ft the wheels touch the ground, so the "
                                  "touchdown would come first",
                                  allowed);
        /* Only a descending trim reaches a lower height, within the time limit. */
        if (!(climb < 0.0))
            return json_doc_error(d, "failure.below_height_ft",
                                  "a descending initial.flight_path_deg",
                                  "needs a descending initial.flight_path_deg: the powered trim "
                                  "at %.10g deg never descends, so the engine would never fail "
                                  "(or give failure.time_s)",
                                  units_deg(s->initial_flight_path_rad));
        const double t_fail = (s->initial_height_m - s->failure_height_m) / -climb;
        if (t_fail > s->time_limit_s) {
            snprintf(allowed, sizeof allowed, "%.4g to %.10g ft (reached within time_limit_s)",
                     (s->initial_height_m + climb * s->time_limit_s) / UNITS_M_PER_FT, height_ft);
            return json_doc_error(d, "failure.below_height_ft", allowed,
                                  "must be %s: the powered trim reaches it after %.4g s, beyond "
                                  "the %.10g s time limit",
                                  allowed, t_fail, s->time_limit_s);
        }
        return 0;
    }
    bool manual = false;
    s->failure_line = json_doc_line(d, "failure.manual");
    if (json_doc_get_bool(d, f, "failure", "manual", true, &manual) < 0) return -1;
    if (!manual)
        return json_doc_error(d, "failure.manual", "true",
                              "must be true (to fail at a time or height give time_s or "
                              "below_height_ft instead)");
    s->failure_kind = SCENARIO_FAILURE_MANUAL;
    return 0;
}

static int load_touchdown(const json_doc *d, scenario *s)
{
    const json_t *t;
    int found = json_doc_get_object(d, d->root, "", "touchdown_limits", false, &t);
    if (found <= 0) return found;
    static const char *const keys[] = {"horizontal_speed_mph",    "vertical_speed_fps",
                                       "pitch_min_deg",           "pitch_max_deg",
                                       "rotor_speed_min_percent", NULL};
    const char *p = "touchdown_limits";
    if (json_doc_check_keys(d, t, p, keys)) return -1;
    heli_params *h = &s->heli;
    double v;
    int rc;
    if ((rc = get_num(d, t, p, "horizontal_speed_mph", 1.0, 100.0, "mph", false, &v)) < 0)
        return -1;
    if (rc) h->touchdown_u_max_mps = v * UNITS_MPS_PER_MPH;
    if ((rc = get_num(d, t, p, "vertical_speed_fps", 1.0, 50.0, "ft/s", false, &v)) < 0) return -1;
    if (rc) h->touchdown_w_max_mps = v * UNITS_MPS_PER_FPS;
    if ((rc = get_num(d, t, p, "pitch_min_deg", -45.0, 0.0, "deg", false, &v)) < 0) return -1;
    if (rc) h->touchdown_pitch_min_rad = units_rad(v);
    if ((rc = get_num(d, t, p, "pitch_max_deg", 0.0, 45.0, "deg", false, &v)) < 0) return -1;
    if (rc) h->touchdown_pitch_max_rad = units_rad(v);
    if ((rc = get_num(d, t, p, "rotor_speed_min_percent", 30.0, 99.0, "%", false, &v)) < 0)
        return -1;
    if (rc) h->touchdown_rotor_min_ratio = v / 100.0;
    if (!(h->touchdown_pitch_min_rad < h->touchdown_pitch_max_rad)) {
        bool max_given = json_object_get(t, "pitch_max_deg") != NULL;
        char path[JSON_DOC_PATH_MAX], allowed[96];
        json_doc_path(path, sizeof path, p, max_given ? "pitch_max_deg" : "pitch_min_deg");
        double other =
            units_deg(max_given ? h->touchdown_pitch_min_rad : h->touchdown_pitch_max_rad);
        if (max_given)
            snprintf(allowed, sizeof allowed, "more than %.10g and at most 45 deg", other);
        else
            snprintf(allowed, sizeof allowed, "at least -45 and less than %.10g deg", other);
        return json_doc_error(d, path, allowed, "must be %s (the %s pitch limit is %.10g deg)",
                              allowed, max_given ? "nose-down" : "nose-up", other);
    }
    return 0;
}

static int load_names(const json_doc *d, scenario *s)
{
    char name[32];
    int rc = json_doc_get_string(d, d->root, "", "pilot", false, name, sizeof name);
    if (rc < 0) return -1;
    if (rc) {
        int k = scenario_pilot_from_name(name);
        if (k < 0 || k > SCENARIO_PILOT_OPTIMAL)
            return json_doc_error(d, "pilot", FILE_PILOTS, "must be one of %s%s", FILE_PILOTS,
                                  k < 0 ? ""
                                        : " in a scenario file (the command line picks the "
                                          "recorded and human pilots)");
        s->pilot = (scenario_pilot_kind)k;
    }
    rc = json_doc_get_string(d, d->root, "", "camera", false, name, sizeof name);
    if (rc < 0) return -1;
    if (rc) {
        int k = scenario_camera_from_name(name);
        if (k < 0)
            return json_doc_error(d, "camera", FILE_CAMERAS, "must be one of %s", FILE_CAMERAS);
        s->camera = (scenario_camera_kind)k;
    }
    return 0;
}

/* One control history of the schedule: values at the times of t_s. */
static int load_history(const json_doc *d, const json_t *sch, const char *key, size_t n,
                        double lo_rad, double hi_rad, const char *what, double *out, int *n_out)
{
    const json_t *a;
    int found = json_doc_get_array(d, sch, "schedule", key, false, &a);
    if (found <= 0) return found;
    char path[JSON_DOC_PATH_MAX], allowed[48];
    json_doc_path(path, sizeof path, "schedule", key);
    snprintf(allowed, sizeof allowed, "%zu values, one per time in t_s", n);
    if (json_array_size(a) != n)
        return json_doc_error(d, path, allowed, "has %zu values; must have %s", json_array_size(a),
                              allowed);
    for (size_t i = 0; i < n; i++) {
        char ip[JSON_DOC_PATH_MAX];
        json_doc_index_path(ip, sizeof ip, path, i);
        if (check_angle(d, json_array_get(a, i), ip, lo_rad, hi_rad, what, &out[i])) return -1;
    }
    *n_out = (int)n;
    return 1;
}

static int load_schedule(const json_doc *d, scenario *s)
{
    const json_t *sch;
    int found = json_doc_get_object(d, d->root, "", "schedule", false, &sch);
    if (found < 0) return -1;
    if (found == 0) {
        if (s->pilot != SCENARIO_PILOT_SCHEDULE) return 0;
        return json_doc_error(d, "pilot", "a \"schedule\" object when the pilot is \"schedule\"",
                              "is \"schedule\" but the file has no \"schedule\" object");
    }
    static const char *const keys[] = {"t_s", "collective_deg", "cyclic_deg", NULL};
    if (json_doc_check_keys(d, sch, "schedule", keys)) return -1;
    const json_t *t;
    if (json_doc_get_array(d, sch, "schedule", "t_s", true, &t) < 0) return -1;
    size_t n = json_array_size(t);
    char allowed[96];
    snprintf(allowed, sizeof allowed, "1 to %d times", SCENARIO_SCHEDULE_MAX);
    if (n < 1 || n > SCENARIO_SCHEDULE_MAX)
        return json_doc_error(d, "schedule.t_s", allowed, "has %zu times; must have %s", n,
                              allowed);
    scenario_schedule *out = &s->schedule;
    double times[SCENARIO_SCHEDULE_MAX];
    for (size_t i = 0; i < n; i++) {
        char ip[JSON_DOC_PATH_MAX];
        json_doc_index_path(ip, sizeof ip, "schedule.t_s", i);
        json_doc_range r = {0.0, 3600.0, "s", false, "seconds since the failure"};
        if (json_doc_check_number(d, json_array_get(t, i), ip, &r, &times[i])) return -1;
        if (i > 0 && !(times[i] > times[i - 1])) {
            snprintf(allowed, sizeof allowed, "more than %.10g and at most 3600 s", times[i - 1]);
            return json_doc_error(d, ip, allowed,
                                  "must be %s: times increase strictly (t_s[%zu] = %.10g)", allowed,
                                  i - 1, times[i - 1]);
        }
    }
    const heli_params *h = &s->heli;
    int rc_c = load_history(d, sch, "collective_deg", n, h->collective_min_rad,
                            h->collective_max_rad, "the helicopter's collective rigging",
                            out->collective_rad, &out->n_collective);
    if (rc_c < 0) return -1;
    int rc_s = load_history(d, sch, "cyclic_deg", n, h->cyclic_min_rad, h->cyclic_max_rad,
                            "the helicopter's cyclic rigging", out->cyclic_rad, &out->n_cyclic);
    if (rc_s < 0) return -1;
    if (!rc_c && !rc_s)
        return json_doc_error(d, "schedule", "\"collective_deg\", \"cyclic_deg\" or both",
                              "has times but no controls: give \"collective_deg\", "
                              "\"cyclic_deg\" or both");
    if (rc_c) memcpy(out->collective_t_s, times, n * sizeof times[0]);
    if (rc_s) memcpy(out->cyclic_t_s, times, n * sizeof times[0]);
    return 0;
}

static int load_flight_test(const json_doc *d, scenario *s)
{
    const json_t *f;
    int found = json_doc_get_object(d, d->root, "", "flight_test", false, &f);
    if (found <= 0) return found;
    static const char *const keys[] = {
        "collective_down_deg",  "lower_time_s", "flare_height_ft", "pull_height_ft",
        "flare_collective_deg", "flare_time_s", "glide_speed_kt",  NULL};
    const char *p = "flight_test";
    if (json_doc_check_keys(d, f, p, keys)) return -1;
    scenario_flight_test *ft = &s->flight_test;
    const heli_params *h = &s->heli;
    const char *rig = "the helicopter's collective rigging";
    double v;
    int rc;
    if (get_angle(d, f, p, "collective_down_deg", h->collective_min_rad, h->collective_max_rad, rig,
                  &ft->collective_down_rad) < 0 ||
        get_angle(d, f, p, "flare_collective_deg", h->collective_min_rad, h->collective_max_rad,
                  rig, &ft->flare_collective_rad) < 0 ||
        get_num(d, f, p, "lower_time_s", 0.0, 10.0, "s", false, &ft->lower_time_s) < 0 ||
        get_num(d, f, p, "flare_time_s", 0.0, 10.0, "s", false, &ft->flare_time_s) < 0)
        return -1;
    if ((rc = get_num(d, f, p, "flare_height_ft", 0.0, 1000.0, "ft", false, &v)) < 0) return -1;
    if (rc) ft->flare_height_m = v * UNITS_M_PER_FT;
    if ((rc = get_num(d, f, p, "pull_height_ft", 0.0, 1000.0, "ft", false, &v)) < 0) return -1;
    if (rc) ft->pull_height_m = v * UNITS_M_PER_FT;
    if ((rc = get_num(d, f, p, "glide_speed_kt", 0.0, 150.0, "kt", false, &v)) < 0) return -1;
    if (rc) ft->glide_speed_mps = v * UNITS_MPS_PER_KT;
    return 0;
}

static int load_doc(const json_doc *d, const char *path, scenario *out, uint64_t *hash)
{
    static const char *const keys[] = {"format",
                                       "format_version",
                                       "name",
                                       "description",
                                       "helicopter",
                                       "environment",
                                       "initial",
                                       "failure",
                                       "pilot_delay_s",
                                       "touchdown_limits",
                                       "pilot",
                                       "camera",
                                       "schedule",
                                       "flight_test",
                                       "time_limit_s",
                                       "physics_step_s",
                                       NULL};
    if (json_doc_check_format(d, SCENARIO_FORMAT, SCENARIO_VERSION) ||
        json_doc_check_keys(d, d->root, "", keys))
        return -1;

    scenario *s = out;
    heli_params heli;
    char *heli_text = NULL;
    size_t heli_len = 0;
    char heli_path[SCENARIO_PATH_MAX];
    if (load_helicopter(d, path, heli_path, &heli, &heli_text, &heli_len)) return -1;
    *hash = hash_fnv1a(*hash, heli_text, heli_len);
    free(heli_text);

    scenario_defaults(s, &heli);
    snprintf(s->path, sizeof s->path, "%s", path);
    memcpy(s->heli_path, heli_path, sizeof s->heli_path);
    s->name[0] = '\0';
    double height_ft = 0.0;
    if (json_doc_get_string(d, d->root, "", "name", true, s->name, sizeof s->name) < 0 ||
        json_doc_get_string(d, d->root, "", "description", false, s->description,
                            sizeof s->description) < 0 ||
        load_environment(d, s, heli.mass_kg) ||
        get_num(d, d->root, "", "time_limit_s", 1.0, 3600.0, "s", false, &s->time_limit_s) < 0 ||
        get_num(d, d->root, "", "physics_step_s", 0.0001, 0.01, "s", false, &s->physics_step_s) <
            0 ||
        load_initial(d, s, &height_ft) || load_failure(d, s, height_ft) ||
        get_num(d, d->root, "", "pilot_delay_s", 0.0, 5.0, "s", false, &s->pilot_delay_s) < 0 ||
        load_touchdown(d, s) || load_names(d, s) || load_schedule(d, s) || load_flight_test(d, s))
        return -1;

    s->air_density_kg_m3 = atmos_density_kg_m3(s->density_altitude_m);
    s->heli.mass_kg = s->gross_weight_kg;
    /* The gear carries the file's mass (heli_file.c checks it); a heavier gross weight may sink
     * a wheel past its radius (heli_gear_limits_of). */
    heli_gear_limits g;
    heli_gear_limits_of(&s->heli, &g);
    if (!(s->gross_weight_kg * HELI_G_MPS2 < g.weight_max_n)) {
        char allowed[128];
        const double kg_max = g.weight_max_n / HELI_G_MPS2;
        snprintf(allowed, sizeof allowed, "%.10g to less than %.6g kg (the landing gear)",
                 0.5 * heli.mass_kg, kg_max);
        return json_doc_error(
            d, "environment.gross_weight_kg", allowed,
            "must be %s: at this weight %s of %s sinks into the ground "
            "by more than its radius at rest",
            allowed, s->heli.gear_kind == HELI_GEAR_SKIDS ? "a skid end" : "a wheel", heli_path);
    }
    const char *bad = heli_params_check(&s->heli);
    if (bad)
        return file_error_set(d->err, d->file, 0, bad, NULL, NULL,
                              "the helicopter with this scenario's overrides fails the model's "
                              "physical check of %s",
                              bad);
    return 0;
}

int scenario_load(const char *path, scenario *out, file_error *err)
{
    if (strlen(path) >= SCENARIO_PATH_MAX)
        return file_error_set(err, path, 0, NULL, NULL, NULL, "path longer than %d bytes",
                              SCENARIO_PATH_MAX - 1);
    char *text;
    size_t len;
    if (json_doc_read_file(path, &text, &len, err)) return -1;
    json_doc d;
    if (json_doc_parse(&d, path, text, len, err)) {
        free(text);
        return -1;
    }
    scenario *s = malloc(sizeof *s); /* about 13 kB: kept off the stack */
    int rc = -1;
    if (!s) {
        file_error_set(err, path, 0, NULL, NULL, NULL, "out of memory");
    } else {
        uint64_t hash = hash_fnv1a(HASH_FNV1A_INIT, text, len);
        rc = load_doc(&d, path, s, &hash);
        if (rc == 0) {
            s->hash = hash;
            *out = *s;
        }
    }
    free(s);
    json_doc_free(&d);
    free(text);
    return rc;
}
