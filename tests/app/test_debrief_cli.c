/* test_debrief_cli.c: the command-line contract of autorot debrief: a flight recorded with
 * `autorot sim --record` and debriefed with --pilot recorded:FILE is the same flight as the
 * pilot's own (the same flare figures to the digit), several pilots in one call share one
 * optimal landing, the JSON has the keys per flight and the figure is written; bad
 * pilots, files and options exit 2 naming the option or file, the value and the allowed range,
 * before any solve, and write nothing. One optimizer solve in all (the default scenario's,
 * about 0.5 s). */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, before any system header */
#include "testkit.h"

#include "cli_run.h"

#include <cairo.h>
#include <jansson.h>
#include <math.h>
#include <stdbool.h>
#include <sys/stat.h>

static char tmp[256];

static json_t *load_json(const char *path)
{
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    CHECK_MSG(j != NULL, "%s: %s", path, je.text);
    return j;
}

static double num(const json_t *o, const char *key)
{
    const json_t *v = json_object_get(o, key);
    CHECK_MSG(json_is_number(v), "key %s missing or not a number", key);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

TEST(recording_and_pilots_in_one_call)
{
    char rec[300], out[300], png[300], args[1400];
    snprintf(rec, sizeof rec, "%s/attempt1.csv", tmp);
    snprintf(out, sizeof out, "%s/debrief.json", tmp);
    snprintf(png, sizeof png, "%s/flare.png", tmp);
    cli_result *r = malloc(sizeof *r);
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot flight-test --record '%s'",
             rec);
    CHECK(cli_run(r, tmp, args) == 0);
    snprintf(args, sizeof args,
             "debrief scenarios/default.json --pilot 'recorded:%s' --pilot flight-test "
             "--pilot hold -o '%s' --plot '%s'",
             rec, out, png);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    CHECK(r->out[0] == '\0'); /* -o: the JSON goes to the file */
    /* One solve for the three flights, and each flight's words on stderr. */
    const char *first = strstr(r->err, "solving the optimal landing");
    CHECK(first && !strstr(first + 1, "solving the optimal landing"));
    CHECK(strstr(r->err, "attempt1: Collective flare started") != NULL);
    CHECK(strstr(r->err, "hold pilot: No collective flare") != NULL);
    json_t *j = load_json(out);
    const json_t *flights = json_object_get(j, "flights");
    CHECK(json_array_size(flights) == 3);
    if (json_array_size(flights) == 3) {
        static const char *const keys[] = {
            "collective_flare_start_height_ft", "collective_flare_start_before_touchdown_s",
            "collective_peak_deg", "peak_pitch_deg", "touchdown_ellipse"};
        const json_t *rec_f = json_array_get(flights, 0), *ft_f = json_array_get(flights, 1),
                     *hold_f = json_array_get(flights, 2);
        CHECK_STR(json_string_value(json_object_get(rec_f, "label")), "attempt1");
        CHECK_STR(json_string_value(json_object_get(ft_f, "label")), "flight-test pilot");
        for (int i = 0; i < 2; i++) {
            const json_t *f = json_array_get(flights, (size_t)i);
            const json_t *p = json_object_get(f, "pilot"), *o = json_object_get(f, "optimal"),
                         *d = json_object_get(f, "difference");
            for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
                CHECK_MSG(json_is_number(json_object_get(p, keys[k])), "pilot.%s", keys[k]);
                CHECK_MSG(json_is_number(json_object_get(o, keys[k])), "optimal.%s", keys[k]);
                CHECK_MSG(json_is_number(json_object_get(d, keys[k])), "difference.%s", keys[k]);
            }
            CHECK(json_is_string(json_object_get(p, "verdict")));
            CHECK(json_is_string(json_object_get(o, "verdict")));
            CHECK(json_is_string(json_object_get(d, "words")));
        }
        /* The recording is the flight-test pilot's flight again, bit for bit: the same figures
         * and the same telemetry hash. */
        const json_t *pr = json_object_get(rec_f, "pilot"), *pf = json_object_get(ft_f, "pilot");
        for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++)
            CHECK(num(pr, keys[k]) == num(pf, keys[k]));
        CHECK_STR(
            json_string_value(json_object_get(json_object_get(rec_f, "run"), "telemetry_hash")),
            json_string_value(json_object_get(json_object_get(ft_f, "run"), "telemetry_hash")));
        /* The default scenario's figures (docs/debrief.md): the flight-test pilot pulls lower
         * than the optimum (about 29 ft against 47) and lands harder but safe (E 0.84 against
         * 0.29); the hold pilot never flares and crashes. */
        const json_t *o = json_object_get(ft_f, "optimal");
        CHECK(num(pf, "collective_flare_start_height_ft") <
              num(o, "collective_flare_start_height_ft"));
        CHECK(num(pf, "touchdown_ellipse") > num(o, "touchdown_ellipse"));
        CHECK_STR(json_string_value(json_object_get(pf, "verdict")), "safe");
        const json_t *ph = json_object_get(hold_f, "pilot");
        CHECK(json_is_false(json_object_get(ph, "collective_flare")));
        CHECK(json_is_null(json_object_get(ph, "collective_flare_start_height_ft")));
        CHECK_STR(json_string_value(json_object_get(ph, "verdict")), "crash");
    }
    json_decref(j);
    cairo_surface_t *img = cairo_image_surface_create_from_png(png);
    CHECK(cairo_surface_status(img) == CAIRO_STATUS_SUCCESS);
    CHECK(cairo_image_surface_get_width(img) == 1500);
    cairo_surface_destroy(img);
    free(r);
}

TEST(bad_input_exits_2_before_any_work)
{
    char args[1400], out[300], rec[300];
    snprintf(out, sizeof out, "%s/never.json", tmp);
    snprintf(rec, sizeof rec, "%s/attempt1.csv", tmp); /* made for the default scenario */
    cli_bad(tmp, "debrief scenarios/default.json --pilot nobody", "--pilot",
            "hold, schedule, flight-test");
    cli_bad(tmp, "debrief scenarios/default.json --pilot recorded:", "--pilot",
            "recorded:FILE.csv");
    cli_bad(tmp, "debrief scenarios/default.json --pilot recorded:/nonexistent/try.csv",
            "/nonexistent/try.csv", NULL);
    snprintf(args, sizeof args, "debrief scenarios/hover-600ft.json --pilot 'recorded:%s'", rec);
    cli_bad(tmp, args, "attempt1.csv", "scenario");
    snprintf(args, sizeof args, "debrief scenarios/default.json -o '%s/x.txt'", tmp);
    cli_bad(tmp, args, "--output", "ending in .json");
    snprintf(args, sizeof args, "debrief scenarios/default.json --plot '%s/x.jpg'", tmp);
    cli_bad(tmp, args, "--plot", "ending in .png or .svg");
    /* An output that is an input (app/cli/cli_files.h). */
    cli_bad(tmp, "debrief scenarios/default.json -o scenarios/./default.json", "--output",
            "an output would overwrite an input");
    cli_bad(tmp, "debrief scenarios/default.json --plot /nonexistent/dir/x.png", "--plot",
            "/nonexistent/dir");
    cli_bad(tmp,
            "debrief scenarios/default.json --pilot hold --pilot hold --pilot hold --pilot hold "
            "--pilot hold --pilot hold --pilot hold --pilot hold",
            "--pilot", "1 to 7 flights");
    cli_bad(tmp, "debrief scenarios/default.json --aero fancy", "--aero", "modified, simple");
    cli_bad(tmp, "debrief scenarios/default.json --frobnicate", "--frobnicate", "--pilot");
    cli_bad(tmp, "debrief scenarios/nonexistent.json", "nonexistent.json", NULL);
    cli_bad(tmp, "debrief", "scenario file", NULL);
    CHECK(!exists(out));
    cli_result *r = malloc(sizeof *r);
    CHECK(cli_run(r, tmp, "debrief --help") == 0);
    CHECK(strstr(r->out, "--pilot") && strstr(r->out, "--plot") &&
          strstr(r->out, "docs/debrief.md"));
    free(r);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot_debrief_cli_XXXXXX");
    if (!mkdtemp(tmp)) {
        perror("mkdtemp");
        return 1;
    }
    RUN(recording_and_pilots_in_one_call);
    RUN(bad_input_exits_2_before_any_work);
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", tmp);
    cairo_debug_reset_static_data();
    return TESTKIT_DONE();
}
