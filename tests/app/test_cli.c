/* test_cli.c: the command-line contract of autorot sim, trim and curves: machine-readable
 * output with the documented keys, and bad input of every option answered with exit status 2
 * and a message naming the option, the value and the allowed range. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, before any system header */
#include "testkit.h"

#include "cli_run.h"

#include <jansson.h>
#include <math.h>
#include <sys/stat.h>

static char tmp[256];

static json_t *good_json(const char *args, int status)
{
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == status, "autorot %s: exit %d, stderr: %s", args, r->status, r->err);
    json_error_t je;
    json_t *j = json_loads(r->out, 0, &je);
    CHECK_MSG(j != NULL, "autorot %s: stdout is not JSON (%s): %.200s", args, je.text, r->out);
    free(r);
    return j;
}

static double num(const json_t *j, const char *key)
{
    const json_t *v = json_object_get(j, key);
    CHECK_MSG(json_is_number(v), "key %s missing or not a number", key);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

TEST(top_level)
{
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, "");
    CHECK(r->status == 2);
    cli_run(r, tmp, "fly-me-to-the-moon");
    CHECK(r->status == 2);
    CHECK(strstr(r->err, "unknown command") != NULL);
    cli_run(r, tmp, "--help");
    CHECK(r->status == 0);
    CHECK(strstr(r->out, "sim") && strstr(r->out, "trim") && strstr(r->out, "curves"));
    cli_run(r, tmp, "sim --help");
    CHECK(r->status == 0 && strstr(r->out, "--telemetry") != NULL);
    cli_run(r, tmp, "trim --help");
    CHECK(r->status == 0 && strstr(r->out, "--speed-kt") != NULL);
    cli_run(r, tmp, "curves --help");
    CHECK(r->status == 0 && strstr(r->out, "--rotor-aoa-deg") != NULL);
    free(r);
}

TEST(sim_contract)
{
    char args[512], path[300];
    snprintf(path, sizeof path, "%s/t.csv", tmp);
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot flight-test --telemetry '%s'",
             path);
    json_t *j = good_json(args, 0);
    if (!j) return;
    CHECK_STR(json_string_value(json_object_get(j, "verdict")), "safe");
    CHECK(json_is_string(json_object_get(j, "reason")));
    /* The touchdown inside the S-58's limits: u < 30 mph, w < 8 ft/s, E <= 1. */
    CHECK(num(j, "touchdown_u_mps") >= 0 && num(j, "touchdown_u_mps") < 13.4112);
    CHECK(num(j, "touchdown_w_mps") >= 0 && num(j, "touchdown_w_mps") < 2.4384);
    CHECK(fabs(num(j, "touchdown_pitch_deg")) < 12.0);
    CHECK(num(j, "touchdown_rotor_rpm") > 0.7 * 239 && num(j, "touchdown_rotor_rpm") < 1.1 * 239);
    /* From 400 ft at about 1600 ft/min with the flare: 15 to 30 s. */
    CHECK(num(j, "time_s") > 15 && num(j, "time_s") < 30);
    json_decref(j);
    /* The telemetry: a header with units, then finite rows at 100 Hz. */
    FILE *f = fopen(path, "r");
    CHECK(f != NULL);
    if (!f) return;
    char line[4096];
    CHECK(fgets(line, sizeof line, f) && line[0] == '#');
    CHECK(fgets(line, sizeof line, f) && strstr(line, "time_s,") == line);
    static const char *const cols[] = {
        "height_m",  "u_mps",      "w_mps",          "pitch_deg",
        "q_deg_s",   "rotor_rpm",  "collective_deg", "cyclic_deg",
        "thrust_n",  "hforce_n",   "torque_n_m",     "induced_velocity_mps",
        "x_s",       "beta_c_deg", "alpha_r_deg",    "lambda",
        "mu",        "nu",         "load_factor",    "power_kw",
        "distance_m"};
    for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++)
        CHECK_MSG(strstr(line, cols[i]) != NULL, "telemetry lacks %s", cols[i]);
    int rows = 0, finite = 1;
    while (fgets(line, sizeof line, f)) {
        rows++;
        if (strstr(line, "nan") || strstr(line, "inf")) finite = 0;
    }
    fclose(f);
    CHECK(finite);
    CHECK(rows > 2000 && rows < 3500); /* 100 Hz over the 20-30 s flight */
}

TEST(recorded_home)
{
    /* A shell leaves "recorded:~/r.csv" as typed: autorot expands ~/ and $HOME/ itself, and
     * refuses ~user with a message that says so. */
    char rec[400], args[900], home_env[300];
    snprintf(rec, sizeof rec, "%s/r.csv", tmp);
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot hold --record '%s'", rec);
    json_t *a = good_json(args, 0);
    const char *old_home = getenv("HOME");
    snprintf(home_env, sizeof home_env, "%s", old_home ? old_home : "");
    setenv("HOME", tmp, 1);
    json_t *b = good_json("sim scenarios/default.json --pilot 'recorded:~/r.csv'", 0);
    json_t *c = good_json("sim scenarios/default.json --pilot 'recorded:$HOME/r.csv'", 0);
    CHECK_STR(json_string_value(json_object_get(a, "telemetry_hash")),
              json_string_value(json_object_get(b, "telemetry_hash")));
    CHECK_STR(json_string_value(json_object_get(a, "telemetry_hash")),
              json_string_value(json_object_get(c, "telemetry_hash")));
    cli_bad(tmp, "sim scenarios/default.json --pilot 'recorded:~nobody/r.csv'", "--pilot",
            "another user's home");
    unsetenv("HOME");
    cli_bad(tmp, "sim scenarios/default.json --pilot 'recorded:~/r.csv'", "--pilot",
            "HOME is not set");
    if (old_home) setenv("HOME", home_env, 1);
    json_decref(a);
    json_decref(b);
    json_decref(c);
}

TEST(sim_bad_input)
{
    cli_bad(tmp, "sim", "missing scenario file", NULL);
    cli_bad(tmp, "sim scenarios/none.json", "scenarios/none.json", NULL);
    cli_bad(tmp, "sim scenarios/default.json --pilot ace", "--pilot",
            "hold, schedule, flight-test");
    cli_bad(tmp, "sim scenarios/default.json --aero fast", "--aero", "modified, simple");
    cli_bad(tmp, "sim scenarios/default.json --telemetry-hz 0", "--telemetry-hz", "1 to 1000 Hz");
    cli_bad(tmp, "sim scenarios/default.json --telemetry-hz abc", "--telemetry-hz", "1 to 1000 Hz");
    cli_bad(tmp, "sim scenarios/default.json --telemetry", "--telemetry", "needs a value");
    cli_bad(tmp, "sim scenarios/default.json --wind 10", "--wind", "--pilot");
    cli_bad(tmp, "sim scenarios/default.json extra.json", "extra.json", NULL);
    /* A bad scenario file: named with its line, the field, the value and the range. */
    char path[300], args[600];
    snprintf(path, sizeof path, "%s/bad.json", tmp);
    FILE *f = fopen(path, "w");
    fprintf(f,
            "{\n  \"format\": \"autorot-scenario\",\n  \"format_version\": 1,\n"
            "  \"name\": \"bad\",\n  \"helicopter\": \"%s/scenarios/helicopters/s58.json\",\n"
            "  \"initial\": {\"height_ft\": -5, \"speed_kt\": 60},\n"
            "  \"failure\": {\"time_s\": 1}\n}\n",
            getenv("AUTOROT_SOURCE_DIR"));
    fclose(f);
    snprintf(args, sizeof args, "sim '%s'", path);
    cli_bad(tmp, args, "bad.json:6", "initial.height_ft");
    /* An unwritable telemetry path is bad input, found before the flight: nothing written. */
    cli_bad(tmp, "sim scenarios/default.json --telemetry /nonexistent-dir/t.csv",
            "/nonexistent-dir/t.csv", "does not exist");
}

TEST(trim_contract)
{
    json_t *j = good_json("trim scenarios/helicopters/s58.json --speed-kt 0 --json", 0);
    if (!j) return;
    /* docs/model.md 16.5: hover 9.40 deg collective, 1.86 deg cyclic, 1.09 deg pitch, 773 kW. */
    CHECK_NEAR(num(j, "collective_deg"), 9.40, 0.01);
    CHECK_NEAR(num(j, "cyclic_deg"), 1.86, 0.01);
    CHECK_NEAR(num(j, "pitch_deg"), 1.09, 0.01);
    CHECK_NEAR(num(j, "power_kw"), 773, 1);
    CHECK_NEAR(num(j, "descent_rate_fpm"), 0, 1e-9);
    CHECK_NEAR(num(j, "rotor_rpm"), 239, 1e-9);
    json_decref(j);
    j = good_json("trim scenarios/helicopters/s58.json --speed-kt 60 --autorotation --json", 0);
    /* docs/model.md 16.7: 8.02 m/s = 1579 ft/min at 60 kt, collective 4.36 deg. */
    CHECK_NEAR(num(j, "descent_rate_fpm"), 8.02 / 0.00508, 2);
    CHECK_NEAR(num(j, "collective_deg"), 4.36, 0.01);
    json_decref(j);
    /* More power than the engine has: exit 1, a clear message, and the JSON says so. */
    j = good_json("trim scenarios/helicopters/s58.json --speed-kt 60 --flight-path-deg 20 --json",
                  1);
    CHECK_STR(json_string_value(json_object_get(j, "status")), "power_exceeded");
    CHECK(num(j, "power_kw") > num(j, "power_available_kw"));
    json_decref(j);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, "trim scenarios/helicopters/s58.json --speed-kt 60 --flight-path-deg 20");
    CHECK(r->status == 1 && strstr(r->err, "engine gives 965 kW") != NULL);
    /* The table of a state it cannot hold opens by saying so, and names every condition. */
    CHECK_MSG(strncmp(r->out, "NOT TRIMMED (power_exceeded)", 28) == 0, "%.200s", r->out);
    CHECK_MSG(strstr(r->out, "flight path +20.0 deg") && strstr(r->out, "density altitude 0 ft"),
              "%.300s", r->out);
    cli_run(r, tmp,
            "trim scenarios/helicopters/s58.json --speed-kt 40 --model point-mass --aero simple");
    CHECK(r->status == 0 && strstr(r->out, "TPP attitude") != NULL);
    CHECK_MSG(strstr(r->out, "NOT TRIMMED") == NULL && strstr(r->out, "point mass, 40 kt"),
              "%.300s", r->out);
    free(r);
}

TEST(trim_bad_input)
{
    const char *h = "trim scenarios/helicopters/s58.json";
    char a[256];
    cli_bad(tmp, "trim --speed-kt 60", "missing helicopter file", NULL);
    snprintf(a, sizeof a, "%s", h);
    cli_bad(tmp, a, "--speed-kt", "0 to 150 kt");
    snprintf(a, sizeof a, "%s --speed-kt 151", h);
    cli_bad(tmp, a, "--speed-kt", "0 to 150 kt");
    snprintf(a, sizeof a, "%s --speed-kt -1", h);
    cli_bad(tmp, a, "--speed-kt", "0 to 150 kt");
    snprintf(a, sizeof a, "%s --speed-kt fast", h);
    cli_bad(tmp, a, "'--speed-kt' = fast", "0 to 150 kt");
    snprintf(a, sizeof a, "%s --speed-kt 60 --flight-path-deg 31", h);
    cli_bad(tmp, a, "--flight-path-deg", "-30 to 30 deg");
    snprintf(a, sizeof a, "%s --speed-kt 60 --aero fast", h);
    cli_bad(tmp, a, "--aero", "modified, simple");
    snprintf(a, sizeof a, "%s --speed-kt 60 --model blob", h);
    cli_bad(tmp, a, "--model", "rigid, point-mass");
    snprintf(a, sizeof a, "%s --speed-kt 60 --gross-weight-kg 9000", h);
    cli_bad(tmp, a, "--gross-weight-kg", "2950 to 7670 kg");
    snprintf(a, sizeof a, "%s --speed-kt 60 --density-altitude-ft 20000", h);
    cli_bad(tmp, a, "--density-altitude-ft", "-1000 to 10000 ft");
    snprintf(a, sizeof a, "%s --speed-kt 60 --rotor-rpm 100", h);
    cli_bad(tmp, a, "--rotor-rpm", "rpm");
    snprintf(a, sizeof a, "%s --speed-kt 60 --autorotation --flight-path-deg 3", h);
    cli_bad(tmp, a, "--flight-path-deg", "--autorotation");
    snprintf(a, sizeof a, "%s --speed-kt 60 --json=yes", h);
    cli_bad(tmp, a, "--json", "takes no value");
    cli_bad(tmp, "trim scenarios/helicopters/none.json --speed-kt 60", "none.json", NULL);
    cli_bad(tmp, "trim scenarios/default.json --speed-kt 60", "default.json", "format");
}

TEST(curves_contract)
{
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, "curves inflow --rotor-aoa-deg 90");
    CHECK(r->status == 0);
    CHECK(strncmp(r->out, "descent_ratio,induced_ratio\n", 28) == 0);
    int lines = 0;
    for (const char *p = r->out; *p; p++) lines += *p == '\n';
    CHECK(lines == 302); /* header and 0, 0.01, ..., 3 */
    /* Vertical: hover chi = 0.99047 and the ideal autorotation chi = nu near 1.80 (MODEL 16.2). */
    CHECK(strstr(r->out, "\n0.0000,0.990") != NULL);
    CHECK(strstr(r->out, "\n1.8000,1.8") != NULL);
    cli_run(r, tmp, "curves inflow --rotor-aoa-deg 90 --aero simple");
    CHECK(strstr(r->out, "\n1.0000,1.618") != NULL); /* the golden ratio (MODEL 16.2) */
    cli_run(r, tmp, "curves torque --thrust-coefficient 0.004525 --step 0.1");
    CHECK(r->status == 0);
    CHECK(strncmp(r->out, "descent_ratio,torque_coefficient\n", 33) == 0);
    /* C_Q/sigma = 50.00e-4 in hover (MODEL 16.9): C_Q = 2.842e-4. */
    CHECK(strstr(r->out, "\n0.0000,0.0002842") != NULL);
    char path[300], args[512];
    snprintf(path, sizeof path, "%s/c.csv", tmp);
    snprintf(args, sizeof args, "curves inflow --rotor-aoa-deg 30 -o '%s'", path);
    cli_run(r, tmp, args);
    CHECK(r->status == 0 && r->out[0] == '\0');
    struct stat st;
    CHECK(stat(path, &st) == 0 && st.st_size > 1000);
    free(r);
}

TEST(curves_bad_input)
{
    cli_bad(tmp, "curves", "missing curve", NULL);
    cli_bad(tmp, "curves spectrum", "spectrum", "inflow, torque");
    cli_bad(tmp, "curves inflow", "--rotor-aoa-deg", "above 0 to 90 deg");
    cli_bad(tmp, "curves inflow --rotor-aoa-deg 0", "--rotor-aoa-deg", "above 0 to 90 deg");
    cli_bad(tmp, "curves inflow --rotor-aoa-deg 91", "--rotor-aoa-deg", "0 to 90 deg");
    cli_bad(tmp, "curves torque", "--thrust-coefficient", "0.001 to 0.02");
    cli_bad(tmp, "curves torque --thrust-coefficient 0.5", "--thrust-coefficient", "0.001 to 0.02");
    cli_bad(tmp, "curves inflow --rotor-aoa-deg 45 --step 0", "--step", "0.001 to 0.5");
    cli_bad(tmp, "curves inflow --rotor-aoa-deg 45 --aero fast", "--aero", "modified, simple");
    cli_bad(tmp, "curves torque --thrust-coefficient 0.004 --helicopter none.json", "none.json",
            NULL);
}

TEST(optimal_and_hv_bad_input)
{
    cli_bad(tmp, "optimal", "missing scenario file", NULL);
    cli_bad(tmp, "optimal scenarios/default.json", "--output", "required");
    cli_bad(tmp, "optimal scenarios/default.json -o /tmp/x.json --intervals 5", "--intervals",
            "10 to 400");
    cli_bad(tmp, "optimal scenarios/default.json -o /tmp/x.json --intervals 50.5", "--intervals",
            "whole number");
    cli_bad(tmp, "optimal scenarios/default.json -o /tmp/x.json --aero fast", "--aero",
            "modified, simple");
    cli_bad(tmp, "optimal scenarios/default.json -o /tmp/x.json --model ball", "--model",
            "rigid, point-mass");
    cli_bad(tmp, "optimal scenarios/default.json -o /tmp/x.json --nonoptimal ace", "--nonoptimal",
            "flight-test");
    cli_bad(tmp, "optimal scenarios/default.json -o /tmp/x.json --method simpson", "--method",
            "hermite-simpson, trapezoidal");
    cli_bad(tmp, "optimal scenarios/none.json -o /tmp/x.json", "none.json", NULL);
    cli_bad(tmp, "hv", "missing helicopter file", NULL);
    cli_bad(tmp, "hv scenarios/helicopters/s58.json", "--output", "required");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --flight-path-deg 12",
            "--flight-path-deg", "-10 to 10 deg");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --points 5", "--points",
            "12 to 40");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --processes 3", "--processes",
            "1 to 2");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --gross-weight-kg 100",
            "--gross-weight-kg", "kg");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --density-altitude-ft 20000",
            "--density-altitude-ft", "ft");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --intervals 300", "--intervals",
            "10 to 200");
    /* A fraction used to be truncated silently (30.5 intervals flew as 30). */
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --intervals 30.5", "--intervals",
            "whole number from 10 to 200");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --points 12.7", "--points",
            "whole number");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --processes 1.5", "--processes",
            "whole number");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --method euler", "--method",
            "hermite-simpson, trapezoidal");
    cli_bad(tmp, "hv scenarios/helicopters/s58.json -o /tmp/x.json --family --compare-models",
            "--family", "choose one");
    cli_bad(tmp, "hv scenarios/default.json -o /tmp/x.json", "default.json", "format");
}

TEST(optimal_contract)
{
    char out[300], args[600];
    snprintf(out, sizeof out, "%s/opt.json", tmp);
    snprintf(args, sizeof args, "optimal scenarios/default.json --intervals 40 -o '%s'", out);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    free(r);
    json_error_t je;
    json_t *j = json_load_file(out, 0, &je);
    CHECK(j != NULL);
    if (!j) return;
    CHECK_STR(json_string_value(json_object_get(j, "status")), "success");
    CHECK(json_is_integer(json_object_get(j, "iterations")));
    CHECK(num(j, "solve_time_s") > 0.0);
    CHECK(num(j, "objective") >= 0.0 && num(j, "objective") < 1.0); /* inside the limits */
    CHECK(json_is_true(json_object_get(j, "rate_limits"))); /* the ghost's problem by default */
    CHECK_STR(json_string_value(json_object_get(j, "method")), "trapezoidal");
    CHECK(json_object_get(j, "rate_limits_fallback") == NULL);
    const json_t *td = json_object_get(j, "touchdown");
    CHECK(num(td, "u_mps") >= 0.0 && num(td, "w_mps") > -0.1 && num(td, "time_s") > 10.0);
    const json_t *rf = json_object_get(j, "reflight");
    CHECK(json_is_object(json_object_get(rf, "rk4")) && json_is_object(json_object_get(rf, "ode")));
    static const char *const arrays[] = {
        "t_s",       "x_m",     "height_m",    "u_mps",          "w_mps",
        "pitch_rad", "q_radps", "rotor_radps", "collective_rad", "cyclic_rad"};
    const size_t n = json_array_size(json_object_get(j, "t_s"));
    CHECK(n > 80);
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++)
        CHECK_MSG(json_array_size(json_object_get(j, arrays[i])) == n, "array %s", arrays[i]);
    /* The height runs from the failure height (400 ft) to the ground. */
    const json_t *h = json_object_get(j, "height_m");
    CHECK_NEAR(json_number_value(json_array_get(h, 0)), 400 * 0.3048, 0.5);
    CHECK_NEAR(json_number_value(json_array_get(h, n - 1)), 0.0, 0.01);
    json_decref(j);
    /* With --nonoptimal, a result line for each landing it computed, each with its own E (the
     * line used to give the optimum's E alone). */
    snprintf(args, sizeof args,
             "optimal scenarios/default.json --intervals 40 --nonoptimal flight-test -o '%s'", out);
    r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    j = json_load_file(out, 0, &je);
    const char *e1 = strstr(r->err, "optimal: optimal: ");
    const char *e2 = strstr(r->err, "optimal: flight-test collective, cyclic optimised: ");
    CHECK_MSG(e1 && e2, "%s", r->err);
    if (j && e1 && e2) {
        const double eo = num(j, "objective");
        const double en = num(json_object_get(j, "nonoptimal"), "objective");
        CHECK(en > eo); /* the flight-test collective cannot beat the optimum */
        const char *p1 = strstr(e1, "E = "), *p2 = strstr(e2, "E = ");
        CHECK(p1 && p2 && fabs(atof(p1 + 4) - eo) < 6e-4 && fabs(atof(p2 + 4) - en) < 6e-4);
    }
    json_decref(j);
    free(r);
}

TEST(hv_contract)
{
    char out[300], png[300], args[800];
    snprintf(out, sizeof out, "%s/hv.json", tmp);
    snprintf(png, sizeof png, "%s/hv.png", tmp);
    snprintf(args, sizeof args,
             "hv scenarios/helicopters/s58.json --intervals 16 -o '%s' --plot '%s'", out, png);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    CHECK(strstr(r->err, "boundary") != NULL); /* progress on stderr */
    free(r);
    json_error_t je;
    json_t *j = json_load_file(out, 0, &je);
    CHECK(j != NULL);
    if (!j) return;
    const double lh = num(json_object_get(j, "low_hover"), "height_ft");
    const double hh = num(json_object_get(j, "high_hover"), "height_ft");
    const json_t *knee = json_object_get(j, "knee");
    CHECK(lh > 0.0 && lh < num(knee, "height_ft") && num(knee, "height_ft") < hh);
    CHECK(num(knee, "speed_kt") > 20.0);
    CHECK(num(j, "wall_time_s") > 0.0);
    const json_t *b = json_object_get(j, "boundary");
    CHECK(json_array_size(b) >= 12);
    int lower = 0, upper = 0;
    for (size_t i = 0; i < json_array_size(b); i++) {
        const json_t *p = json_array_get(b, i);
        const char *br = json_string_value(json_object_get(p, "branch"));
        CHECK(br != NULL && json_is_number(json_object_get(p, "speed_kt")) &&
              json_is_object(json_object_get(p, "solver")));
        if (br && !strcmp(br, "lower")) lower++;
        if (br && !strcmp(br, "upper")) upper++;
    }
    CHECK(lower >= 2 && upper >= 2);
    CHECK(json_array_size(json_object_get(j, "solves")) > 20);
    json_decref(j);
    struct stat st;
    CHECK(stat(png, &st) == 0 && st.st_size > 10000);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot-cli-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    RUN(top_level);
    RUN(sim_contract);
    RUN(recorded_home);
    RUN(sim_bad_input);
    RUN(trim_contract);
    RUN(trim_bad_input);
    RUN(curves_contract);
    RUN(curves_bad_input);
    RUN(optimal_and_hv_bad_input);
    RUN(optimal_contract);
    RUN(hv_contract);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd)) return 1;
    return TESTKIT_DONE();
}
