/* test_scenario_file.c: the shipped scenarios, a scenario with every field, defaults, and every
 * kind of bad scenario (ranges, types, missing and unknown fields, duplicates, syntax, format,
 * failure triggers, schedule times and rigging, the helicopter file it names). */
#include "files_testkit.h"
#include "testkit.h"

#include "sim/files/hash.h"
#include "sim/files/heli_file.h"
#include "sim/files/scenario.h"
#include "sim/model/atmos.h"
#include "sim/model/units.h"

typedef struct fixture {
    char *dir;       /* temp dir with helicopters/s58.json copied in */
    char *bad_path;  /* dir/bad.json, rewritten by each case */
    char *heli_path; /* dir/helicopters/s58.json */
    char *heli_text;
} fixture;

/* A scenario with every field; one member per line so that edits and lines are easy. */
static const char base[] = "{\n"
                           "  \"format\": \"autorot-scenario\",\n"
                           "  \"format_version\": 1,\n"
                           "  \"name\": \"test base\",\n"
                           "  \"description\": \"every field given\",\n"
                           "  \"helicopter\": \"helicopters/s58.json\",\n"
                           "  \"environment\": {\n"
                           "    \"density_altitude_ft\": 0,\n"
                           "    \"gross_weight_kg\": 5900\n"
                           "  },\n"
                           "  \"initial\": {\n"
                           "    \"height_ft\": 400,\n"
                           "    \"speed_kt\": 70,\n"
                           "    \"flight_path_deg\": 0\n"
                           "  },\n"
                           "  \"failure\": {\n"
                           "    \"time_s\": 2.0\n"
                           "  },\n"
                           "  \"pilot_delay_s\": 0.5,\n"
                           "  \"touchdown_limits\": {\n"
                           "    \"horizontal_speed_mph\": 25,\n"
                           "    \"vertical_speed_fps\": 6,\n"
                           "    \"pitch_min_deg\": -4,\n"
                           "    \"pitch_max_deg\": 10,\n"
                           "    \"rotor_speed_min_percent\": 75\n"
                           "  },\n"
                           "  \"pilot\": \"schedule\",\n"
                           "  \"camera\": \"chase\",\n"
                           "  \"schedule\": {\n"
                           "    \"t_s\": [\n"
                           "      0.0,\n"
                           "      1.0,\n"
                           "      2.5,\n"
                           "      4.0\n"
                           "    ],\n"
                           "    \"collective_deg\": [\n"
                           "      9,\n"
                           "      4,\n"
                           "      4,\n"
                           "      14\n"
                           "    ],\n"
                           "    \"cyclic_deg\": [0, 2, 2, -3]\n"
                           "  },\n"
                           "  \"flight_test\": {\n"
                           "    \"collective_down_deg\": 4,\n"
                           "    \"lower_time_s\": 0.8,\n"
                           "    \"flare_height_ft\": 70,\n"
                           "    \"pull_height_ft\": 25,\n"
                           "    \"flare_collective_deg\": 13,\n"
                           "    \"flare_time_s\": 2,\n"
                           "    \"glide_speed_kt\": 65\n"
                           "  },\n"
                           "  \"time_limit_s\": 60,\n"
                           "  \"physics_step_s\": 0.002\n"
                           "}\n";

/* Only what a scenario must give. */
static const char minimal[] = "{\n"
                              "  \"format\": \"autorot-scenario\",\n"
                              "  \"format_version\": 1,\n"
                              "  \"name\": \"minimal\",\n"
                              "  \"helicopter\": \"helicopters/s58.json\",\n"
                              "  \"initial\": {\"height_ft\": 100, \"speed_kt\": 0},\n"
                              "  \"failure\": {\"time_s\": 1}\n"
                              "}\n";

static int load_text(const fixture *fx, const char *text, scenario *s, file_error *e)
{
    tk_write(fx->bad_path, text);
    file_error_clear(e);
    return scenario_load(fx->bad_path, s, e);
}

static uint64_t hash_of(const char *scenario_text, const char *heli_text)
{
    uint64_t h = hash_fnv1a(HASH_FNV1A_INIT, scenario_text, strlen(scenario_text));
    return hash_fnv1a(h, heli_text, strlen(heli_text));
}

/* Loads text and checks the error's file (NULL: the scenario), field, line, message and range. */
static void expect_error(const fixture *fx, const char *what, const char *text, const char *file,
                         const char *field, int line, const char *in_message, const char *allowed)
{
    scenario *s = malloc(sizeof *s);
    file_error e;
    int rc = load_text(fx, text, s, &e);
    char buf[2048];
    file_error_format(&e, buf, sizeof buf);
    const char *want_file = file ? file : fx->bad_path;
    CHECK_MSG(rc == -1, "%s: loaded without error", what);
    CHECK_MSG(strcmp(e.file, want_file) == 0, "%s: file '%s', expected '%s'", what, e.file,
              want_file);
    CHECK_MSG(strcmp(e.field, field ? field : "") == 0, "%s: field '%s', expected '%s' [%s]", what,
              e.field, field ? field : "", buf);
    CHECK_MSG(e.line == line, "%s: line %d, expected %d [%s]", what, e.line, line, buf);
    if (in_message)
        CHECK_MSG(strstr(e.message, in_message) != NULL, "%s: message lacks '%s' [%s]", what,
                  in_message, buf);
    if (allowed) {
        CHECK_MSG(strcmp(e.allowed, allowed) == 0, "%s: allowed '%s', expected '%s'", what,
                  e.allowed, allowed);
        CHECK_MSG(strstr(e.message, allowed) != NULL, "%s: message lacks the range '%s' [%s]", what,
                  allowed, buf);
    }
    free(s);
}

/* Member-by-member equality through the file table (padding bytes are not compared). */
static bool same_heli(const heli_params *a, const heli_params *b)
{
    if (strcmp(a->name, b->name) != 0) return false;
    for (size_t i = 0; i < heli_file_field_count(); i++) {
        const heli_file_field *f = heli_file_field_at(i);
        size_t n = f->integer ? sizeof(int) : sizeof(double);
        if (memcmp((const char *)a + f->offset, (const char *)b + f->offset, n) != 0) return false;
    }
    return true;
}

static int key_line(const char *text, const char *key)
{
    char k[160];
    tk_key(k, sizeof k, key);
    return tk_line_of(text, k);
}

FX_TEST(every_field)
{
    scenario *s = malloc(sizeof *s);
    file_error e;
    char buf[2048];
    int rc = load_text(fx, base, s, &e);
    CHECK_MSG(rc == 0, "%s", file_error_format(&e, buf, sizeof buf));
    heli_params ref;
    heli_params_s58(&ref);
    CHECK_STR(s->path, fx->bad_path);
    CHECK_STR(s->heli_path, fx->heli_path);
    CHECK_STR(s->name, "test base");
    CHECK_STR(s->description, "every field given");
    CHECK(s->hash == hash_of(base, fx->heli_text));
    CHECK_STR(s->heli.name, ref.name);
    /* The same expressions as the loader's conversions: equal to the last bit. */
    CHECK(s->density_altitude_m == 0.0);
    CHECK(s->air_density_kg_m3 == ATMOS_RHO0_KG_M3);
    CHECK(s->gross_weight_kg == 5900.0 && s->heli.mass_kg == 5900.0);
    CHECK(s->initial_height_m == 400.0 * UNITS_M_PER_FT);
    CHECK(s->initial_speed_mps == 70.0 * UNITS_MPS_PER_KT);
    CHECK(s->initial_flight_path_rad == 0.0);
    CHECK(s->failure_kind == SCENARIO_FAILURE_AT_TIME && s->failure_time_s == 2.0);
    CHECK(s->pilot_delay_s == 0.5);
    CHECK(s->heli.touchdown_u_max_mps == 25.0 * UNITS_MPS_PER_MPH);
    CHECK(s->heli.touchdown_w_max_mps == 6.0 * UNITS_MPS_PER_FPS);
    CHECK(s->heli.touchdown_pitch_min_rad == units_rad(-4.0));
    CHECK(s->heli.touchdown_pitch_max_rad == units_rad(10.0));
    CHECK(s->heli.touchdown_rotor_min_ratio == 0.75);
    CHECK(s->heli.touchdown_crash_factor == ref.touchdown_crash_factor);
    CHECK(s->pilot == SCENARIO_PILOT_SCHEDULE && s->camera == SCENARIO_CAMERA_CHASE);
    const double t[] = {0.0, 1.0, 2.5, 4.0}, c[] = {9, 4, 4, 14}, y[] = {0, 2, 2, -3};
    CHECK(s->schedule.n_collective == 4 && s->schedule.n_cyclic == 4);
    for (int i = 0; i < 4; i++) {
        CHECK(s->schedule.collective_t_s[i] == t[i] && s->schedule.cyclic_t_s[i] == t[i]);
        CHECK(s->schedule.collective_rad[i] == units_rad(c[i]));
        CHECK(s->schedule.cyclic_rad[i] == units_rad(y[i]));
    }
    const scenario_flight_test *ft = &s->flight_test;
    CHECK(ft->collective_down_rad == units_rad(4.0) && ft->lower_time_s == 0.8);
    CHECK(ft->flare_height_m == 70.0 * UNITS_M_PER_FT);
    CHECK(ft->pull_height_m == 25.0 * UNITS_M_PER_FT);
    CHECK(ft->flare_collective_rad == units_rad(13.0) && ft->flare_time_s == 2.0);
    CHECK(ft->glide_speed_mps == 65.0 * UNITS_MPS_PER_KT);
    CHECK(s->time_limit_s == 60.0 && s->physics_step_s == 0.002);
    free(s);
}

FX_TEST(defaults_for_omitted_fields)
{
    scenario *s = malloc(sizeof *s), *d = malloc(sizeof *d);
    file_error e;
    char buf[2048];
    CHECK_MSG(load_text(fx, minimal, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    heli_params ref;
    heli_params_s58(&ref);
    scenario_defaults(d, &ref);
    CHECK(same_heli(&s->heli, &ref));
    CHECK(s->description[0] == '\0');
    CHECK(s->density_altitude_m == d->density_altitude_m);
    CHECK(s->air_density_kg_m3 == d->air_density_kg_m3);
    CHECK(s->gross_weight_kg == ref.mass_kg);
    CHECK(s->initial_flight_path_rad == 0.0);
    CHECK(s->pilot_delay_s == 0.5 && d->pilot_delay_s == 0.5);
    CHECK(s->pilot == SCENARIO_PILOT_FLIGHT_TEST && s->camera == SCENARIO_CAMERA_SIDE);
    CHECK(s->schedule.n_collective == 0 && s->schedule.n_cyclic == 0);
    CHECK(memcmp(&s->flight_test, &d->flight_test, sizeof d->flight_test) == 0);
    CHECK(s->time_limit_s == 120.0 && s->physics_step_s == 0.001);
    free(s);
    free(d);
}

FX_TEST(defaults_function)
{
    heli_params h;
    heli_params_s58(&h);
    scenario *d = malloc(sizeof *d);
    scenario_defaults(d, &h);
    CHECK(same_heli(&d->heli, &h));
    CHECK(d->gross_weight_kg == h.mass_kg);
    CHECK(d->air_density_kg_m3 == ATMOS_RHO0_KG_M3);
    CHECK(d->initial_height_m == 400.0 * UNITS_M_PER_FT);
    CHECK(d->initial_speed_mps == 70.0 * UNITS_MPS_PER_KT);
    CHECK(d->failure_kind == SCENARIO_FAILURE_AT_TIME && d->failure_time_s == 2.0);
    CHECK(d->pilot == SCENARIO_PILOT_FLIGHT_TEST && d->camera == SCENARIO_CAMERA_SIDE);
    CHECK(d->flight_test.collective_down_rad == units_rad(4.0));
    CHECK(d->flight_test.lower_time_s == 1.0);
    CHECK(d->flight_test.flare_height_m == 80.0 * UNITS_M_PER_FT);
    CHECK(d->flight_test.pull_height_m == 35.0 * UNITS_M_PER_FT);
    CHECK(d->flight_test.flare_collective_rad == units_rad(12.0));
    CHECK(d->flight_test.flare_time_s == 1.5);
    CHECK(d->flight_test.glide_speed_mps == 50.0 * UNITS_MPS_PER_KT);
    CHECK(d->time_limit_s == 120.0 && d->physics_step_s == 0.001 && d->hash == 0);
    /* A helicopter rigged 5-11 deg: the flight-test collectives stay inside it. */
    h.collective_min_rad = units_rad(5.0);
    h.collective_max_rad = units_rad(11.0);
    scenario_defaults(d, &h);
    CHECK(d->flight_test.collective_down_rad == h.collective_min_rad);
    CHECK(d->flight_test.flare_collective_rad == h.collective_max_rad);
    free(d);
}

FX_TEST(environment_and_failure_kinds)
{
    scenario *s = malloc(sizeof *s);
    file_error e;
    char buf[2048];
    char *text = tk_set(base, "gross_weight_kg", "5000");
    char *t2 = tk_set(text, "density_altitude_ft", "5000");
    CHECK_MSG(load_text(fx, t2, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK(s->gross_weight_kg == 5000.0 && s->heli.mass_kg == 5000.0);
    CHECK(s->density_altitude_m == 5000.0 * UNITS_M_PER_FT);
    CHECK(s->air_density_kg_m3 == atmos_density_kg_m3(5000.0 * UNITS_M_PER_FT));
    /* ISA at 1524 m: 1.0555 kg/m^3 (ICAO table to 4 figures). */
    CHECK_NEAR(s->air_density_kg_m3, 1.0555, 5e-4);
    free(t2);
    free(text);

    /* A failure height needs a descending trim to reach it. */
    t2 = tk_replace(base, "\"time_s\": 2.0", "\"below_height_ft\": 300");
    text = tk_set(t2, "flight_path_deg", "-5");
    CHECK_MSG(load_text(fx, text, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK(s->failure_kind == SCENARIO_FAILURE_BELOW_HEIGHT);
    CHECK(s->failure_height_m == 300.0 * UNITS_M_PER_FT);
    CHECK(s->failure_line == key_line(text, "below_height_ft"));
    CHECK(s->initial_height_line == key_line(text, "height_ft"));
    free(text);
    free(t2);
    text = tk_replace(base, "\"time_s\": 2.0", "\"manual\": true");
    CHECK_MSG(load_text(fx, text, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK(s->failure_kind == SCENARIO_FAILURE_MANUAL);
    CHECK(!s->failure_simulated); /* a real failure unless it says otherwise */
    free(text);
    /* A simulated failure (the throttle to idle) beside its trigger, which it does not count. */
    text = tk_replace(base, "\"time_s\": 2.0", "\"time_s\": 2.0, \"simulated\": true");
    CHECK_MSG(load_text(fx, text, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK(s->failure_kind == SCENARIO_FAILURE_AT_TIME && s->failure_simulated);
    free(text);

    /* Only one control scheduled: the other holds its trim (n == 0). */
    text = tk_drop(base, "cyclic_deg");
    CHECK_MSG(load_text(fx, text, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK(s->schedule.n_collective == 4 && s->schedule.n_cyclic == 0);
    free(text);

    /* An absolute helicopter path is taken as it is. */
    char rel[1200];
    snprintf(rel, sizeof rel, "\"%s\"", fx->heli_path);
    text = tk_set(base, "helicopter", rel);
    CHECK_MSG(load_text(fx, text, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK_STR(s->heli_path, fx->heli_path);
    free(text);
    free(s);
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && strcmp(s + n - k, suffix) == 0;
}

FX_TEST(shipped_scenarios_load)
{
    const char *expected[] = {"default.json",          "hover-30ft.json",  "hover-100ft.json",
                              "hover-300ft.json",      "hover-600ft.json", "level-40kt-100ft.json",
                              "level-60kt-500ft.json", "climb-60kt.json"};
    char *dir = tk_path(tk_source_dir(), "scenarios");
    char *heli_path = tk_path(dir, "helicopters/s58.json");
    char *heli_text = tk_read(heli_path, NULL);
    int found[sizeof expected / sizeof expected[0]] = {0};
    DIR *d = opendir(dir);
    CHECK(d != NULL);
    struct dirent *ent;
    int n = 0;
    scenario *s = malloc(sizeof *s);
    while (d && (ent = readdir(d))) {
        if (!ends_with(ent->d_name, ".json")) continue;
        char *path = tk_path(dir, ent->d_name);
        file_error e;
        char buf[2048];
        int rc = scenario_load(path, s, &e);
        CHECK_MSG(rc == 0, "%s", file_error_format(&e, buf, sizeof buf));
        if (rc == 0) {
            n++;
            char *text = tk_read(path, NULL);
            CHECK_MSG(strlen(s->description) > 40, "%s: description too short", ent->d_name);
            CHECK(s->hash == hash_of(text, heli_text));
            CHECK(ends_with(s->heli_path, "helicopters/s58.json"));
            CHECK(s->gross_weight_kg == 5900.0);
            free(text);
        }
        for (size_t i = 0; i < sizeof expected / sizeof expected[0]; i++)
            if (strcmp(ent->d_name, expected[i]) == 0) found[i] = 1;
        free(path);
    }
    if (d) closedir(d);
    for (size_t i = 0; i < sizeof expected / sizeof expected[0]; i++)
        CHECK_MSG(found[i], "scenarios/%s is missing", expected[i]);
    CHECK(n >= 8);

    /* default.json: level flight at 70 kt and 400 ft, failure at 2.0 s, flight-test, side. */
    char *path = tk_path(dir, "default.json");
    file_error e;
    CHECK(scenario_load(path, s, &e) == 0);
    CHECK(s->initial_height_m == 400.0 * UNITS_M_PER_FT);
    CHECK(s->initial_speed_mps == 70.0 * UNITS_MPS_PER_KT);
    CHECK(s->initial_flight_path_rad == 0.0);
    CHECK(s->failure_kind == SCENARIO_FAILURE_AT_TIME && s->failure_time_s == 2.0);
    CHECK(s->pilot == SCENARIO_PILOT_FLIGHT_TEST && s->camera == SCENARIO_CAMERA_SIDE);
    CHECK(s->pilot_delay_s == 0.5);
    free(path);
    /* climb-60kt.json: about 5 deg of climb at 500 ft. */
    path = tk_path(dir, "climb-60kt.json");
    CHECK(scenario_load(path, s, &e) == 0);
    CHECK(s->initial_flight_path_rad == units_rad(5.0));
    CHECK(s->initial_height_m == 500.0 * UNITS_M_PER_FT);
    free(path);
    free(s);
    free(heli_text);
    free(heli_path);
    free(dir);
}

FX_TEST(names)
{
    for (int k = SCENARIO_PILOT_HOLD; k <= SCENARIO_PILOT_HUMAN; k++) {
        const char *n = scenario_pilot_name((scenario_pilot_kind)k);
        CHECK(n != NULL && scenario_pilot_from_name(n) == k);
    }
    for (int k = SCENARIO_CAMERA_SIDE; k <= SCENARIO_CAMERA_COCKPIT; k++) {
        const char *n = scenario_camera_name((scenario_camera_kind)k);
        CHECK(n != NULL && scenario_camera_from_name(n) == k);
    }
    CHECK_STR(scenario_pilot_name(SCENARIO_PILOT_FLIGHT_TEST), "flight-test");
    CHECK(scenario_pilot_name((scenario_pilot_kind)99) == NULL);
    CHECK(scenario_camera_name((scenario_camera_kind)99) == NULL);
    CHECK(scenario_pilot_from_name("robot") == -1 && scenario_pilot_from_name(NULL) == -1);
    CHECK(scenario_camera_from_name("top") == -1 && scenario_camera_from_name(NULL) == -1);
}

typedef struct range_case {
    const char *key;   /* member name, unique in base */
    const char *value; /* out-of-range value */
    const char *field; /* expected dotted path */
    const char *allowed;
} range_case;

FX_TEST(ranges)
{
    static const range_case cases[] = {
        {"height_ft", "-1", "initial.height_ft", "0 to 10000 ft"},
        {"height_ft", "10001", "initial.height_ft", "0 to 10000 ft"},
        {"speed_kt", "-0.5", "initial.speed_kt", "0 to 150 kt"},
        {"speed_kt", "151", "initial.speed_kt", "0 to 150 kt"},
        {"flight_path_deg", "-31", "initial.flight_path_deg", "-30 to 30 deg"},
        {"flight_path_deg", "30.5", "initial.flight_path_deg", "-30 to 30 deg"},
        {"density_altitude_ft", "-1001", "environment.density_altitude_ft", "-1000 to 10000 ft"},
        {"density_altitude_ft", "10001", "environment.density_altitude_ft", "-1000 to 10000 ft"},
        {"gross_weight_kg", "2949", "environment.gross_weight_kg", "2950 to 7670 kg"},
        {"gross_weight_kg", "7671", "environment.gross_weight_kg", "2950 to 7670 kg"},
        {"pilot_delay_s", "-0.1", "pilot_delay_s", "0 to 5 s"},
        {"pilot_delay_s", "5.1", "pilot_delay_s", "0 to 5 s"},
        {"time_limit_s", "0.5", "time_limit_s", "1 to 3600 s"},
        {"time_limit_s", "3601", "time_limit_s", "1 to 3600 s"},
        {"physics_step_s", "0.00005", "physics_step_s", "0.0001 to 0.01 s"},
        {"physics_step_s", "0.02", "physics_step_s", "0.0001 to 0.01 s"},
        {"time_s", "-1", "failure.time_s", "0 to 60 s"},
        {"time_s", "61", "failure.time_s", "0 to 60 s"},
        {"horizontal_speed_mph", "0.5", "touchdown_limits.horizontal_speed_mph", "1 to 100 mph"},
        {"horizontal_speed_mph", "101", "touchdown_limits.horizontal_speed_mph", "1 to 100 mph"},
        {"vertical_speed_fps", "0", "touchdown_limits.vertical_speed_fps", "1 to 50 ft/s"},
        {"vertical_speed_fps", "51", "touchdown_limits.vertical_speed_fps", "1 to 50 ft/s"},
        {"pitch_min_deg", "-46", "touchdown_limits.pitch_min_deg", "-45 to 0 deg"},
        {"pitch_min_deg", "1", "touchdown_limits.pitch_min_deg", "-45 to 0 deg"},
        {"pitch_max_deg", "-1", "touchdown_limits.pitch_max_deg", "0 to 45 deg"},
        {"pitch_max_deg", "46", "touchdown_limits.pitch_max_deg", "0 to 45 deg"},
        {"rotor_speed_min_percent", "29", "touchdown_limits.rotor_speed_min_percent", "30 to 99 %"},
        {"rotor_speed_min_percent", "100", "touchdown_limits.rotor_speed_min_percent",
         "30 to 99 %"},
        {"collective_down_deg", "1.5", "flight_test.collective_down_deg", "2 to 18 deg"},
        {"collective_down_deg", "19", "flight_test.collective_down_deg", "2 to 18 deg"},
        {"flare_collective_deg", "18.5", "flight_test.flare_collective_deg", "2 to 18 deg"},
        {"lower_time_s", "-1", "flight_test.lower_time_s", "0 to 10 s"},
        {"lower_time_s", "11", "flight_test.lower_time_s", "0 to 10 s"},
        {"flare_time_s", "10.5", "flight_test.flare_time_s", "0 to 10 s"},
        {"flare_height_ft", "-1", "flight_test.flare_height_ft", "0 to 1000 ft"},
        {"flare_height_ft", "1001", "flight_test.flare_height_ft", "0 to 1000 ft"},
        {"pull_height_ft", "-1", "flight_test.pull_height_ft", "0 to 1000 ft"},
        {"pull_height_ft", "1001", "flight_test.pull_height_ft", "0 to 1000 ft"},
        {"glide_speed_kt", "151", "flight_test.glide_speed_kt", "0 to 150 kt"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const range_case *c = &cases[i];
        char what[160];
        snprintf(what, sizeof what, "%s = %s", c->field, c->value);
        char *text = tk_set(base, c->key, c->value);
        expect_error(fx, what, text, NULL, c->field, key_line(text, c->key), "must be", c->allowed);
        free(text);
    }
    /* The failure height may not exceed the initial height. */
    char *text = tk_replace(base, "\"time_s\": 2.0", "\"below_height_ft\": 401");
    expect_error(fx, "below_height_ft", text, NULL, "failure.below_height_ft",
                 key_line(text, "below_height_ft"), "initial height", "0 to 400 ft");
    free(text);
    /* Wrong types carry the range too. */
    text = tk_set(base, "height_ft", "\"400\"");
    expect_error(fx, "height as a string", text, NULL, "initial.height_ft",
                 key_line(text, "height_ft"), "is a string", "0 to 10000 ft");
    free(text);
    text = tk_set(base, "physics_step_s", "null");
    expect_error(fx, "step null", text, NULL, "physics_step_s", key_line(text, "physics_step_s"),
                 "is null", "0.0001 to 0.01 s");
    free(text);
    /* Touchdown pitch limits in the wrong order. */
    text = tk_set(base, "pitch_min_deg", "0");
    char *t2 = tk_set(text, "pitch_max_deg", "0");
    expect_error(fx, "touchdown pitch order", t2, NULL, "touchdown_limits.pitch_max_deg",
                 key_line(t2, "pitch_max_deg"), "nose-down", "more than 0 and at most 45 deg");
    free(t2);
    free(text);
}

FX_TEST(touchdown_before_the_failure)
{
    /* Whatever would put the wheels on the ground before the engine fails is refused: a start
     * on the ground (the touchdown came 2 s before the failure, time_s -1.999 and a verdict), a
     * failure after the descending trim has reached the ground, a failure height of 0 or one
     * the trim never descends to (it never failed: 120 s, verdict none). */
    char *text = tk_set(base, "height_ft", "0");
    expect_error(fx, "start on the ground", text, NULL, "initial.height_ft",
                 key_line(text, "height_ft"), "wheels are on the ground",
                 "more than 0 and at most 10000 ft");
    free(text);
    /* 70 kt at -10 deg descends 20.83 ft/s: from 400 ft the ground is 19.201 s away. */
    char *t2 = tk_set(base, "flight_path_deg", "-10");
    text = tk_set(t2, "time_s", "20");
    expect_error(fx, "failure after the ground", text, NULL, "failure.time_s",
                 key_line(text, "time_s"), "reaches the ground at 19.201 s", "0 to 19.199 s");
    free(text);
    text = tk_set(t2, "time_s", "19");
    scenario *s = malloc(sizeof *s);
    file_error e;
    char buf[2048];
    CHECK_MSG(load_text(fx, text, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    free(text);
    text = tk_replace(t2, "\"time_s\": 2.0", "\"below_height_ft\": 0");
    expect_error(fx, "failure height 0", text, NULL, "failure.below_height_ft",
                 key_line(text, "below_height_ft"), "touchdown would come first",
                 "more than 0 and at most 400 ft (the initial height)");
    free(text);
    free(t2);
    text = tk_replace(base, "\"time_s\": 2.0", "\"below_height_ft\": 300");
    expect_error(fx, "failure height never reached", text, NULL, "failure.below_height_ft",
                 key_line(text, "below_height_ft"), "never descends",
                 "a descending initial.flight_path_deg");
    free(text);
    /* -1 deg at 70 kt: 2.062 ft/s, 150 ft in 72.7 s, 123.7 ft in the base's 60 s limit. */
    t2 = tk_set(base, "flight_path_deg", "-1");
    text = tk_replace(t2, "\"time_s\": 2.0", "\"below_height_ft\": 250");
    expect_error(fx, "failure height after the time limit", text, NULL, "failure.below_height_ft",
                 key_line(text, "below_height_ft"), "beyond the 60 s time limit",
                 "276.3 to 400 ft (reached within time_limit_s)");
    free(text);
    free(t2);
    free(s);
}

FX_TEST(gross_weight_for_the_gear)
{
    /* A stiff-enough gear for the file's mass may sink past its radius at a heavier gross
     * weight: the tail wheel carries x_main / (x_main - x_tail) = 1.3 / 8.6 of it, and the
     * S-58's 0.2 m at 81000 N/m would take 10931 kg; at 50000 N/m it takes 6745.81 kg. */
    char *heli = tk_set(fx->heli_text, "tail_gear_stiffness_n_per_m", "50000");
    char *soft = tk_path(fx->dir, "helicopters/soft.json");
    tk_write(soft, heli);
    char *t2 = tk_set(base, "helicopter", "\"helicopters/soft.json\"");
    char *text = tk_set(t2, "gross_weight_kg", "7000");
    /* 0.2 x 50000 / (1.3 / 8.6) = 66154 N: 6745.81 kg. */
    expect_error(fx, "gross weight for a soft tail wheel", text, NULL,
                 "environment.gross_weight_kg", key_line(text, "gross_weight_kg"),
                 "sinks into the ground", "2950 to less than 6745.81 kg (the landing gear)");
    free(text);
    text = tk_set(t2, "gross_weight_kg", "6700");
    scenario *s = malloc(sizeof *s);
    file_error e;
    char buf[2048];
    CHECK_MSG(load_text(fx, text, s, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    free(s);
    free(text);
    free(t2);
    free(soft);
    free(heli);
}

FX_TEST(schedule_errors)
{
    /* Times must increase strictly; each error names the element and its line. */
    char *text = tk_replace(base, "      2.5,\n", "      0.5,\n");
    expect_error(fx, "decreasing time", text, NULL, "schedule.t_s[2]",
                 tk_line_of(text, "      0.5,"), "increase strictly",
                 "more than 1 and at most 3600 s");
    free(text);
    text = tk_replace(base, "      1.0,\n", "      0,\n");
    expect_error(fx, "repeated time", text, NULL, "schedule.t_s[1]", tk_line_of(text, "      0,"),
                 "increase strictly", "more than 0 and at most 3600 s");
    free(text);
    text = tk_replace(base, "      0.0,\n", "      -1,\n");
    expect_error(fx, "negative time", text, NULL, "schedule.t_s[0]", tk_line_of(text, "      -1,"),
                 "must be", "0 to 3600 s");
    free(text);
    text = tk_replace(base, "      1.0,\n", "      \"one\",\n");
    expect_error(fx, "time as a string", text, NULL, "schedule.t_s[1]", tk_line_of(text, "\"one\""),
                 "is a string", "0 to 3600 s");
    free(text);

    /* Values within the helicopter's rigging (2-18 deg collective, -10..10 deg cyclic). */
    text = tk_replace(base, "      14\n", "      25\n");
    expect_error(fx, "collective above rigging", text, NULL, "schedule.collective_deg[3]",
                 tk_line_of(text, "      25\n"), "collective rigging", "2 to 18 deg");
    free(text);
    text = tk_replace(base, "      9,\n      4,\n", "      9,\n      1.9,\n");
    expect_error(fx, "collective below rigging", text, NULL, "schedule.collective_deg[1]",
                 tk_line_of(text, "      1.9,"), "collective rigging", "2 to 18 deg");
    free(text);
    text = tk_replace(base, "[0, 2, 2, -3]", "[0, 2, 11, -3]");
    expect_error(fx, "cyclic above rigging", text, NULL, "schedule.cyclic_deg[2]",
                 key_line(text, "cyclic_deg"), "cyclic rigging", "-10 to 10 deg");
    free(text);
    text = tk_replace(base, "[0, 2, 2, -3]", "[0, 2, true, -3]");
    expect_error(fx, "cyclic as a boolean", text, NULL, "schedule.cyclic_deg[2]",
                 key_line(text, "cyclic_deg"), "is true", "-10 to 10 deg");
    free(text);

    /* Shapes. */
    text = tk_replace(base, "[0, 2, 2, -3]", "[0, 2, 2]");
    expect_error(fx, "short cyclic", text, NULL, "schedule.cyclic_deg",
                 key_line(text, "cyclic_deg"), "has 3 values", "4 values, one per time in t_s");
    free(text);
    text = tk_replace(base, "\"t_s\": [\n      0.0,\n      1.0,\n      2.5,\n      4.0\n    ]",
                      "\"t_s\": []");
    expect_error(fx, "no times", text, NULL, "schedule.t_s", key_line(text, "t_s"), "0 times",
                 "1 to 256 times");
    free(text);
    text = tk_replace(base, "[0, 2, 2, -3]", "5");
    expect_error(fx, "cyclic not an array", text, NULL, "schedule.cyclic_deg",
                 key_line(text, "cyclic_deg"), "is a number", NULL);
    free(text);
    const char *b = strstr(base, "    \"collective_deg\""),
               *e = strstr(base, "  },\n  \"flight_test\"");
    char *t2 = tk_splice(base, (size_t)(b - base), (size_t)(e - base), "");
    text = tk_replace(t2, "      4.0\n    ],\n", "      4.0\n    ]\n");
    expect_error(fx, "times without controls", text, NULL, "schedule", key_line(text, "schedule"),
                 "no controls", NULL);
    free(t2);
    free(text);
    /* pilot "schedule" needs a schedule. */
    b = strstr(base, "  \"schedule\": {");
    e = strstr(base, "  \"flight_test\"");
    text = tk_splice(base, (size_t)(b - base), (size_t)(e - base), "");
    expect_error(fx, "pilot schedule without one", text, NULL, "pilot", key_line(text, "pilot"),
                 "no \"schedule\"", NULL);
    free(text);
    /* A schedule more than 256 points long. */
    char big[4096] = "\"t_s\": [";
    for (int i = 0; i < 257; i++)
        snprintf(big + strlen(big), sizeof big - strlen(big), "%s%d", i ? "," : "", i);
    strcat(big, "]");
    text =
        tk_replace(base, "\"t_s\": [\n      0.0,\n      1.0,\n      2.5,\n      4.0\n    ]", big);
    expect_error(fx, "too many times", text, NULL, "schedule.t_s", key_line(text, "t_s"),
                 "257 times", "1 to 256 times");
    free(text);
}

FX_TEST(helicopter_reference)
{
    /* A missing helicopter file: the error names the scenario's line and the resolved path. */
    char *text = tk_set(base, "helicopter", "\"helicopters/nope.json\"");
    char *missing = tk_path(fx->dir, "helicopters/nope.json");
    expect_error(fx, "missing helicopter", text, NULL, "helicopter", key_line(text, "helicopter"),
                 missing, NULL);
    expect_error(fx, "missing helicopter", text, NULL, "helicopter", key_line(text, "helicopter"),
                 "No such file", NULL);
    free(missing);
    free(text);

    /* A bad helicopter file: the error is the helicopter file's own, with its line. */
    char *bad_heli = tk_path(fx->dir, "helicopters/bad-heli.json");
    char *heli = tk_set(fx->heli_text, "rotor_radius_m", "-8.5");
    tk_write(bad_heli, heli);
    text = tk_set(base, "helicopter", "\"helicopters/bad-heli.json\"");
    expect_error(fx, "bad helicopter", text, bad_heli, "rotor.rotor_radius_m",
                 tk_line_of(heli, "\"rotor_radius_m\":"), "must be", "1 to 30 m");
    free(text);
    free(heli);

    /* A scenario named as the helicopter. */
    text = tk_set(base, "helicopter", "\"bad.json\"");
    expect_error(fx, "scenario as helicopter", text, fx->bad_path, "format", 2,
                 "not an autorot-helicopter file", NULL);
    free(text);
    text = tk_set(base, "helicopter", "7");
    expect_error(fx, "helicopter as a number", text, NULL, "helicopter",
                 key_line(text, "helicopter"), "is a number", NULL);
    free(text);
    text = tk_drop(base, "helicopter");
    expect_error(fx, "no helicopter", text, NULL, "helicopter", 1, "missing", NULL);
    free(text);
    free(bad_heli);
}

FX_TEST(structure_errors)
{
    char *text = tk_drop(base, "speed_kt");
    expect_error(fx, "missing speed", text, NULL, "initial.speed_kt", key_line(text, "initial"),
                 "missing", "0 to 150 kt");
    free(text);
    const char *b = strstr(base, "  \"initial\": {"), *e = strstr(base, "  \"failure\": {");
    text = tk_splice(base, (size_t)(b - base), (size_t)(e - base), "");
    expect_error(fx, "missing initial", text, NULL, "initial", 1, "missing", NULL);
    free(text);
    b = strstr(base, "  \"failure\": {");
    e = strstr(base, "  \"pilot_delay_s\"");
    text = tk_splice(base, (size_t)(b - base), (size_t)(e - base), "");
    expect_error(fx, "missing failure", text, NULL, "failure", 1, "missing", NULL);
    free(text);
    text = tk_drop(base, "name");
    expect_error(fx, "missing name", text, NULL, "name", 1, "missing", NULL);
    free(text);
    text = tk_set(base, "description", "\"\"");
    expect_error(fx, "empty description", text, NULL, "description", key_line(text, "description"),
                 "0 bytes", NULL);
    free(text);

    text = tk_replace(base, "\"pilot_delay_s\":", "\"pilot_dealy_s\":");
    expect_error(fx, "typo at the top", text, NULL, "pilot_dealy_s",
                 key_line(text, "pilot_dealy_s"), "did you mean 'pilot_delay_s'", NULL);
    free(text);
    text = tk_replace(base, "\"height_ft\":", "\"heigth_ft\":");
    expect_error(fx, "typo in initial", text, NULL, "initial.heigth_ft",
                 key_line(text, "heigth_ft"), "did you mean 'height_ft'", NULL);
    free(text);
    text = tk_replace(base, "\"glide_speed_kt\":", "\"glide_speed_mph\":");
    expect_error(fx, "wrong unit", text, NULL, "flight_test.glide_speed_mph",
                 key_line(text, "glide_speed_mph"), "did you mean 'glide_speed_kt'", NULL);
    free(text);

    text = tk_replace(base, "    \"speed_kt\": 70,\n",
                      "    \"speed_kt\": 70,\n    \"speed_kt\": 80,\n");
    expect_error(fx, "duplicate", text, NULL, "initial.speed_kt",
                 tk_line_of(text, "\"speed_kt\": 80"), "duplicate key", NULL);
    free(text);
    text = tk_replace(base, "\"pilot_delay_s\": 0.5,", "\"pilot_delay_s\": 0.5");
    expect_error(fx, "missing comma", text, NULL, NULL, key_line(text, "touchdown_limits"),
                 "invalid JSON", NULL);
    free(text);
    text = tk_set(base, "format", "\"autorot-helicopter\"");
    expect_error(fx, "format", text, NULL, "format", 2, "not an autorot-scenario file",
                 "\"autorot-scenario\"");
    free(text);
    text = tk_set(base, "format_version", "2");
    expect_error(fx, "version", text, NULL, "format_version", 3, "version 1", "1");
    free(text);
    text = tk_replace(base,
                      "\"environment\": {\n    \"density_altitude_ft\": 0,\n"
                      "    \"gross_weight_kg\": 5900\n  },",
                      "\"environment\": 5,");
    expect_error(fx, "environment not an object", text, NULL, "environment",
                 key_line(text, "environment"), "is a number", NULL);
    free(text);
}

FX_TEST(failure_and_name_errors)
{
    const char *one = "exactly one of \"time_s\", \"below_height_ft\" or \"manual\": true";
    char *text = tk_replace(base, "\"time_s\": 2.0", "\"time_s\": 2.0, \"manual\": true");
    expect_error(fx, "two triggers", text, NULL, "failure", key_line(text, "failure"), "2 triggers",
                 one);
    free(text);
    text = tk_replace(base, "\"time_s\": 2.0", "");
    expect_error(fx, "no trigger", text, NULL, "failure", key_line(text, "failure"), "0 triggers",
                 one);
    free(text);
    text = tk_replace(base, "\"time_s\": 2.0", "\"manual\": false");
    expect_error(fx, "manual false", text, NULL, "failure.manual", key_line(text, "manual"),
                 "must be true", "true");
    free(text);
    text = tk_replace(base, "\"time_s\": 2.0", "\"manual\": 1");
    expect_error(fx, "manual 1", text, NULL, "failure.manual", key_line(text, "manual"),
                 "is a number", "true or false");
    free(text);
    text = tk_replace(base, "\"time_s\": 2.0", "\"simulated\": true");
    expect_error(fx, "simulated, no trigger", text, NULL, "failure", key_line(text, "failure"),
                 "0 triggers", one);
    free(text);
    text = tk_replace(base, "\"time_s\": 2.0", "\"time_s\": 2.0, \"simulated\": 1");
    expect_error(fx, "simulated 1", text, NULL, "failure.simulated", key_line(text, "simulated"),
                 "is a number", "true or false");
    free(text);
    text = tk_replace(base, "\"time_s\": 2.0", "\"at_s\": 2.0");
    expect_error(fx, "unknown trigger", text, NULL, "failure.at_s", key_line(text, "at_s"),
                 "unknown field", NULL);
    free(text);

    const char *pilots = "\"hold\", \"schedule\", \"flight-test\" or \"optimal\"";
    text = tk_set(base, "pilot", "\"robot\"");
    expect_error(fx, "pilot robot", text, NULL, "pilot", key_line(text, "pilot"), "must be one of",
                 pilots);
    free(text);
    text = tk_set(base, "pilot", "\"human\"");
    expect_error(fx, "pilot human", text, NULL, "pilot", key_line(text, "pilot"), "command line",
                 pilots);
    free(text);
    text = tk_set(base, "camera", "\"top\"");
    expect_error(fx, "camera top", text, NULL, "camera", key_line(text, "camera"), "must be one of",
                 "\"side\", \"chase\" or \"cockpit\"");
    free(text);
    text = tk_set(base, "camera", "3");
    expect_error(fx, "camera number", text, NULL, "camera", key_line(text, "camera"), "is a number",
                 NULL);
    free(text);
}

FX_TEST(unreadable_scenario)
{
    scenario *s = malloc(sizeof *s);
    file_error e;
    char *path = tk_path(fx->dir, "no-such-scenario.json");
    CHECK(scenario_load(path, s, &e) == -1);
    CHECK_STR(e.file, path);
    CHECK(strstr(e.message, "cannot open") != NULL);
    free(path);
    char longpath[SCENARIO_PATH_MAX + 10];
    memset(longpath, 'a', sizeof longpath - 1);
    longpath[sizeof longpath - 1] = '\0';
    CHECK(scenario_load(longpath, s, &e) == -1);
    CHECK(strstr(e.message, "longer than") != NULL);
    free(s);
}

FX_TEST(docs_list_every_field)
{
    (void)fx;
    static const char *const fields[] = {"format",
                                         "format_version",
                                         "name",
                                         "description",
                                         "helicopter",
                                         "environment.density_altitude_ft",
                                         "environment.gross_weight_kg",
                                         "initial.height_ft",
                                         "initial.speed_kt",
                                         "initial.flight_path_deg",
                                         "failure.time_s",
                                         "failure.below_height_ft",
                                         "failure.manual",
                                         "pilot_delay_s",
                                         "touchdown_limits.horizontal_speed_mph",
                                         "touchdown_limits.vertical_speed_fps",
                                         "touchdown_limits.pitch_min_deg",
                                         "touchdown_limits.pitch_max_deg",
                                         "touchdown_limits.rotor_speed_min_percent",
                                         "pilot",
                                         "camera",
                                         "schedule.t_s",
                                         "schedule.collective_deg",
                                         "schedule.cyclic_deg",
                                         "flight_test.collective_down_deg",
                                         "flight_test.lower_time_s",
                                         "flight_test.flare_height_ft",
                                         "flight_test.pull_height_ft",
                                         "flight_test.flare_collective_deg",
                                         "flight_test.flare_time_s",
                                         "flight_test.glide_speed_kt",
                                         "time_limit_s",
                                         "physics_step_s"};
    char *path = tk_path(tk_source_dir(), "docs/formats.md");
    char *doc = tk_read(path, NULL);
    for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++) {
        char row[160];
        snprintf(row, sizeof row, "| `%s` |", fields[i]);
        CHECK_MSG(strstr(doc, row) != NULL, "docs/formats.md lacks a row for %s", fields[i]);
    }
    free(doc);
    free(path);
}

int main(void)
{
    fixture fx;
    fx.dir = tk_tmpdir();
    fx.bad_path = tk_path(fx.dir, "bad.json");
    char *heli_dir = tk_path(fx.dir, "helicopters");
    if (mkdir(heli_dir, 0777) != 0) tk_die("mkdir", heli_dir);
    fx.heli_path = tk_path(heli_dir, "s58.json");
    char *src = tk_path(tk_source_dir(), "scenarios/helicopters/s58.json");
    fx.heli_text = tk_read(src, NULL);
    tk_write(fx.heli_path, fx.heli_text);

    FX_RUN(every_field, &fx);
    FX_RUN(defaults_for_omitted_fields, &fx);
    FX_RUN(defaults_function, &fx);
    FX_RUN(environment_and_failure_kinds, &fx);
    FX_RUN(shipped_scenarios_load, &fx);
    FX_RUN(names, &fx);
    FX_RUN(ranges, &fx);
    FX_RUN(touchdown_before_the_failure, &fx);
    FX_RUN(gross_weight_for_the_gear, &fx);
    FX_RUN(schedule_errors, &fx);
    FX_RUN(helicopter_reference, &fx);
    FX_RUN(structure_errors, &fx);
    FX_RUN(failure_and_name_errors, &fx);
    FX_RUN(unreadable_scenario, &fx);
    FX_RUN(docs_list_every_field, &fx);

    tk_rmtree(fx.dir);
    free(src);
    free(heli_dir);
    free(fx.dir);
    free(fx.bad_path);
    free(fx.heli_path);
    free(fx.heli_text);
    return TESTKIT_DONE();
}
