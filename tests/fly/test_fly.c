/* test_fly: the cockpit for real, through the autorot executable in an X server (ctest runs the
 * whole test under xvfb-run; llvmpipe draws the window) with SDL's virtual joystick driven by
 * input scripts (input/script.h), so that every input behaviour runs the window's own input
 * path. Each check reads the flight's recording (one row per physics step: exactly what the
 * blades were given), its summary and the summary printed on exit:
 *  - the default scenario flown end to end by a scripted joystick (the flight-test pilot's
 *    controls, sampled once a frame), its recording flown headless to the same telemetry hash,
 *    and a window screenshot against a golden (with the live ghost's survivability gauge); the
 *    live ghost's keys in the logbook's summary;
 *  - unknown until moved and pick-up, the collective's dead zone at the idle end only,
 *    inversion, unplug and replug in flight, the keyboard fallback, calibration writing its file;
 *  - --clock real keeping physics time with wall time, and slow frames slowing the flight down
 *    (and the HUD saying so) instead of spiralling;
 *  - the sound under SDL's disk audio driver: the blade passage, and no engine note after the
 *    failure; --mute silent; the volume keys; no audio device flying silently, said once;
 *  - a window killed with SIGKILL: the next command marks its flight interrupted in the
 *    logbook, keeping the partial recording, which replays what it holds; a full disk mid-flight
 *    (the flight flies on, the message says where its recording went);
 *  - no display and bad input (a mapping binding one of the window's keys among it);
 *  - the honest debrief: a dive and a held collective flown to a crash, their debrief words,
 *    summary and logbook entry exactly what `autorot sim --live-ghost` says of the recording;
 *  - a broken scenario in the list (exit 2), a debrief figure that cannot be written (said,
 *    exit 1), the window answering events while the ghost is solved;
 *  - a lesson (straight-in) from its briefing (Enter) to its graded debrief: the callouts on
 *    the HUD, a warning's chime under the disk driver, the summary's grade byte for byte what
 *    `autorot grade --pilot recorded:` gives its recording, the logbook's grade rows and
 *    progress.
 * AUTOROT_REGEN_GOLDEN=1 rewrites the golden screenshot (look at it before committing). */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include "../app/cli_run.h"

#include <dirent.h>
#include <jansson.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "../audio/audio_testkit.h"
#include "input/mapping.h"
#include "render/png_io.h"

static char tmp[256];
static const double DEG = 3.14159265358979323846 / 180.0;

/* S-58 rigging (scenarios/helicopters/s58.json): collective 2..18 deg, cyclic -10..+10 deg. */
#define COLL_MIN (2.0 * DEG)
#define COLL_MAX (18.0 * DEG)
#define CYC_MIN  (-10.0 * DEG)
#define CYC_MAX  (10.0 * DEG)

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f) return;
    fputs(text, f);
    fclose(f);
}

/* Runs "autorot ARGS" (cli_run) and parses its stdout as JSON (NULL if it is not). */
static json_t *fly_json(const char *args, int status, cli_result *r)
{
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == status, "autorot %s: exit %d, stderr: %s", args, r->status, r->err);
    json_error_t je;
    json_t *j = r->out[0] ? json_loads(r->out, 0, &je) : NULL;
    if (status == 0) CHECK_MSG(j != NULL, "autorot %s: stdout is not JSON: %.300s", args, r->out);
    return j;
}

static double num(const json_t *j, const char *key)
{
    const json_t *v = json_object_get(j, key);
    CHECK_MSG(json_is_number(v), "key %s missing or not a number", key);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

static const char *str(const json_t *j, const char *key)
{
    const char *s = json_string_value(json_object_get(j, key));
    CHECK_MSG(s != NULL, "key %s missing or not a string", key);
    return s ? s : "";
}

/* A recording's rows. */
typedef struct rows {
    long n;
    double *coll, *cyc;
    int *fail;
    bool ended;
} rows;

static int read_rows(const char *path, rows *r)
{
    memset(r, 0, sizeof *r);
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    char line[256];
    long cap = 0;
    while (fgets(line, sizeof line, f)) {
        if (!strncmp(line, "# end ", 6)) r->ended = true;
        long step;
        double a, b, thr;
        int k;
        /* A format 3 row (step, collective, cyclic, throttle, failure), whole: a last row cut
         * short without its newline is not a row (recording_load drops it too). */
        const size_t len = strlen(line);
        if (line[0] < '0' || line[0] > '9' || line[len - 1] != '\n' ||
            sscanf(line, "%ld,%lf,%lf,%lf,%d", &step, &a, &b, &thr, &k) != 5)
            continue;
        if (r->n == cap) {
            cap = cap ? 2 * cap : 32768;
            r->coll = realloc(r->coll, (size_t)cap * sizeof *r->coll);
            r->cyc = realloc(r->cyc, (size_t)cap * sizeof *r->cyc);
            r->fail = realloc(r->fail, (size_t)cap * sizeof *r->fail);
        }
        r->coll[r->n] = a;
        r->cyc[r->n] = b;
        r->fail[r->n] = k;
        r->n++;
    }
    fclose(f);
    return 0;
}

static void free_rows(rows *r)
{
    free(r->coll);
    free(r->cyc);
    free(r->fail);
    memset(r, 0, sizeof *r);
}

/* The row of flight time t (1 ms steps). */
static long at(double t_s)
{
    return (long)(t_s * 1000.0 + 0.5);
}

static void fresh_dir(char *out, size_t size, const char *name)
{
    snprintf(out, size, "%s/%s", tmp, name);
    char cmd[900];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", out, out);
    CHECK(system(cmd) == 0);
}

/* Writes a mapping for the tests: the joystick's axis 2 the collective, axis 1 the cyclic, with
 * the dead zone, inversion and curve given; no trim-centring (positions are the axis's). */
static void write_mapping(const char *path, double idle_dz, bool invert)
{
    char text[1024];
    snprintf(text, sizeof text,
             "{\"format\": \"autorot-input-mapping\", \"format_version\": 1,\n"
             " \"joystick\": {\n"
             "  \"collective\": {\"mode\": \"position\", \"axis\": 2, \"invert\": %s,\n"
             "    \"idle_dead_zone_fraction\": %g, \"curve_exponent\": 1},\n"
             "  \"cyclic\": {\"mode\": \"position\", \"axis\": 1, \"invert\": false,\n"
             "    \"centre_dead_zone_fraction\": 0, \"curve_exponent\": 1, \"centre_is_trim\": "
             "false}}}\n",
             invert ? "true" : "false", idle_dz);
    write_text(path, text);
}

/* The only recording of the logbook DIR/logbook.sqlite (in DIR/recordings: streamed while
 * flying, named by its hash once done). */
static int logbook_recording(const char *logdir, char *out, size_t size)
{
    char dir[420];
    snprintf(dir, sizeof dir, "%.400s/recordings", logdir);
    DIR *d = opendir(dir);
    int n = 0;
    while (d) {
        struct dirent *e = readdir(d);
        if (!e) break;
        const size_t k = strlen(e->d_name);
        if (k > 4 && !strcmp(e->d_name + k - 4, ".csv")) {
            snprintf(out, size, "%s/%.100s", dir, e->d_name);
            n++;
        }
    }
    if (d) closedir(d);
    return n;
}

/* Channel 0 of the raw 32-bit float frames SDL's disk driver wrote (NULL if unreadable); *same:
 * every frame's channels were equal (the window plays one mono sound in every channel). */
static float *read_disk_audio(const char *path, int channels, size_t *frames, bool *same)
{
    size_t n = 0;
    char *raw = cli_read_file(path, &n);
    *frames = 0;
    *same = true;
    if (!raw || channels < 1 || channels > 8) {
        free(raw);
        return NULL;
    }
    *frames = n / (sizeof(float) * (size_t)channels);
    float *mono = tk_alloc(*frames * sizeof *mono + 1);
    for (size_t i = 0; i < *frames; i++) {
        float v[8];
        memcpy(v, raw + i * sizeof(float) * (size_t)channels, sizeof(float) * (size_t)channels);
        mono[i] = v[0];
        for (int c = 1; c < channels; c++) *same &= memcmp(&v[c], &v[0], sizeof v[0]) == 0;
    }
    free(raw);
    return mono;
}

static int occurrences(const char *hay, const char *needle)
{
    int n = 0;
    for (const char *p = strstr(hay, needle); p; p = strstr(p + 1, needle)) n++;
    return n;
}

static const json_t *audio_of(const json_t *j)
{
    const json_t *a = json_object_get(j, "audio");
    CHECK_MSG(json_is_object(a), "the summary has no audio object");
    return a;
}

/* ---- End to end ---------------------------------------------------------------------------- */

static char script_ft[400], mapping_linear[400];

/* The flight-test pilot's controls, a frame at a time (the first step of each 1/60 s frame), as
 * a joystick script for the linear mapping: axis value = 2 * lever - 1 and the stick position.
 * The first two frames move the axes off and onto the trim so that both are picked up. */
static void make_flight_test_script(void)
{
    char rec[400], args[900];
    snprintf(rec, sizeof rec, "%s/ft.csv", tmp);
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot flight-test --record '%s'",
             rec);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "%s", r->err);
    free(r);
    rows ft;
    CHECK(read_rows(rec, &ft) == 0 && ft.n > 20000);
    snprintf(script_ft, sizeof script_ft, "%s/ft-script.json", tmp);
    FILE *f = fopen(script_ft, "w");
    CHECK(f != NULL);
    if (!f || ft.n == 0) return;
    fprintf(f, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
               " \"device\": {\"kind\": \"joystick\", \"axes\": 4, \"buttons\": 4},\n"
               " \"events\": [\n");
#define AXC(k) (2.0 * (ft.coll[k] - COLL_MIN) / (COLL_MAX - COLL_MIN) - 1.0)
#define AXY(k) (2.0 * (ft.cyc[k] - CYC_MIN) / (CYC_MAX - CYC_MIN) - 1.0)
    fprintf(f, "  {\"t_s\": 0, \"axis\": 2, \"value\": %.6f},\n", AXC(0) - 0.2);
    fprintf(f, "  {\"t_s\": 0, \"axis\": 1, \"value\": %.6f}", AXY(0) - 0.2);
    for (long k = 1;; k++) {
        const long step = (long)((double)k * 1000.0 / 60.0 + 1e-9);
        if (step >= ft.n) break;
        const double t = (double)k / 60.0;
        fprintf(f, ",\n  {\"t_s\": %.9f, \"axis\": 2, \"value\": %.6f}", t, AXC(step));
        fprintf(f, ",\n  {\"t_s\": %.9f, \"axis\": 1, \"value\": %.6f}", t, AXY(step));
    }
#undef AXC
#undef AXY
    fprintf(f, "]}\n");
    fclose(f);
    free_rows(&ft);
}

TEST(joystick_flies_the_default_scenario_end_to_end)
{
    char log[400], args[2000];
    fresh_dir(log, sizeof log, "log-e2e");
    snprintf(
        args, sizeof args,
        "fly scenarios/default.json --no-briefing --input 'script:%s' --mapping '%s' --clock steps "
        "--logbook '%s/logbook.sqlite' --max-frames 1900 --size 320x180",
        script_ft, mapping_linear, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    if (j) {
        /* The flight reached a graded touchdown in the window, flown by the virtual stick. */
        CHECK_STR(str(j, "pilot"), "human");
        CHECK(strstr(str(j, "input_device"), "joystick 0: autorot script joystick") != NULL);
        CHECK(json_is_true(json_object_get(j, "complete")));
        CHECK_STR(str(j, "verdict"), "safe"); /* the flight-test pilot lands the default safely */
        CHECK(num(j, "flights") == 1 && num(j, "frames") == 1900);
        CHECK(num(j, "device_pickups") == 2);
        CHECK(json_is_true(json_object_get(j, "ghost")));
        /* SDL's dummy audio driver (CMakeLists.txt) plays to nothing: no sound device. */
        const json_t *a = audio_of(j);
        CHECK(json_is_null(json_object_get(a, "device")));
        CHECK(strstr(str(a, "no_device"), "dummy") != NULL);
    }
    char rec[600];
    CHECK(logbook_recording(log, rec, sizeof rec) == 1);
    /* The logbook holds the flight (done), its summary and its figures; the summary has the
     * flare against the optimum's (the default's optimum pulls near 47 ft). */
    char other[900];
    struct stat st;
    snprintf(other, sizeof other, "logbook show 1 --json --no-remake --logbook '%s/logbook.sqlite'",
             log);
    cli_result *sr = malloc(sizeof *sr);
    json_t *shown = fly_json(other, 0, sr);
    free(sr);
    const json_t *flight = json_object_get(shown, "flight");
    CHECK_STR(json_string_value(json_object_get(flight, "state")), "done");
    CHECK_STR(json_string_value(json_object_get(flight, "recording")), rec);
    json_t *lb = json_incref(json_object_get(shown, "summary"));
    CHECK(json_is_object(lb));
    const json_t *flare = json_object_get(lb, "flare");
    const json_t *opt = json_object_get(flare, "optimal");
    CHECK(json_is_object(json_object_get(flare, "pilot")) && json_is_object(opt));
    CHECK_NEAR(json_number_value(json_object_get(opt, "collective_flare_start_height_ft")), 47.0,
               5.0);
    /* The live ghost under --clock steps: the deterministic planner, a re-plan every 0.1 s
     * from the failure to the last second (the flight-test pilot's 22 s: some 210), none
     * failed; the flight-test pilot never loses the safe landing (E* at most about 0.65). */
    CHECK_STR(json_string_value(json_object_get(lb, "live_ghost_mode")), "deterministic");
    CHECK(json_number_value(json_object_get(lb, "live_ghost_plans")) > 150);
    CHECK(json_integer_value(json_object_get(lb, "live_ghost_plans_failed")) == 0);
    CHECK(json_number_value(json_object_get(lb, "e_star_max")) < 1.0);
    CHECK(json_is_null(json_object_get(lb, "safe_landing_lost")));
    CHECK(json_string_value(json_object_get(json_object_get(flare, "difference"), "words")));
    json_decref(lb);
    const char *fig = json_string_value(json_object_get(flight, "debrief"));
    CHECK(fig && stat(fig, &st) == 0 && st.st_size > 10000);
    fig = json_string_value(json_object_get(flight, "debrief_flare"));
    CHECK(fig && stat(fig, &st) == 0 && st.st_size > 10000);
    json_decref(shown);
    rows rw;
    CHECK(read_rows(rec, &rw) == 0);
    CHECK(rw.ended);
    if (j) CHECK(rw.n == (long)num(j, "steps"));
    /* Flown headless, the recording gives the window's telemetry hash bit for bit. */
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot 'recorded:%s'", rec);
    cli_result *h = malloc(sizeof *h);
    json_t *hj = fly_json(args, 0, h);
    if (j && hj) {
        CHECK_STR(str(hj, "telemetry_hash"), str(j, "telemetry_hash"));
        CHECK_STR(str(hj, "verdict"), str(j, "verdict"));
        CHECK(json_is_false(json_object_get(hj, "recording_partial")));
    }
    json_decref(hj);
    json_decref(j);
    free_rows(&rw);
    free(h);
    free(r);
}

/* Golden comparison as tests/render's: a pixel differs when a channel is off by more than
 * 8/255, and at most 1 % may (llvmpipe's rounding and FreeType's glyph edges across machines;
 * a misplaced helicopter or HUD panel changes far more). */
TEST(window_screenshot_matches_its_golden)
{
    char log[400], shot[400], args[2000];
    fresh_dir(log, sizeof log, "log-shot");
    snprintf(shot, sizeof shot, "%s/shot.png", tmp);
    /* 270 frames: 4.5 s of flight, the collective lowered after the failure; no ghost drawn (a
     * solver's last digits are not the window's to test), the gauge's E* to two digits. */
    snprintf(
        args, sizeof args,
        "fly scenarios/default.json --no-briefing --input 'script:%s' --mapping '%s' --clock steps "
        "--logbook '%s/logbook.sqlite' --max-frames 270 --size 640x360 --no-ghost --mute "
        "--screenshot '%s'",
        script_ft, mapping_linear, log, shot);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    json_decref(j);
    free(r);
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    char golden[600];
    snprintf(golden, sizeof golden, "%s/tests/fly/golden/after_failure_frame270.png",
             src ? src : ".");
    int w = 0, h = 0, gw = 0, gh = 0;
    uint8_t *a = NULL, *b = NULL;
    char err[512];
    CHECK_MSG(render_png_read(shot, &a, &w, &h, err, sizeof err) == 0, "%s", err);
    if (getenv("AUTOROT_REGEN_GOLDEN") && a) {
        char cmd[2200];
        snprintf(cmd, sizeof cmd, "mkdir -p \"$(dirname '%s')\" && cp '%s' '%s'", golden, shot,
                 golden);
        CHECK(system(cmd) == 0);
        printf("     regenerated %s\n", golden);
    }
    CHECK_MSG(render_png_read(golden, &b, &gw, &gh, err, sizeof err) == 0, "%s", err);
    if (a && b) {
        CHECK(w == 640 && h == 360 && gw == w && gh == h);
        long diff = 0;
        for (long i = 0; w == gw && h == gh && i < (long)w * h; i++)
            for (int k = 0; k < 3; k++)
                if (abs(a[4 * i + k] - b[4 * i + k]) > 8) {
                    diff++;
                    break;
                }
        CHECK_MSG(diff <= 0.01 * w * h, "the screenshot differs from the golden in %ld pixels",
                  diff);
    }
    free(a);
    free(b);
}

/* ---- Input behaviours ---------------------------------------------------------------------- */

/* Flies a short scripted flight (no ghost, a small window) and reads its recording. */
static json_t *short_flight(const char *name, const char *mapping, const char *events, int frames,
                            rows *rw, cli_result *r, const char *extra)
{
    char log[400], script[400], args[2000];
    fresh_dir(log, sizeof log, name);
    snprintf(script, sizeof script, "%s/%s.json", tmp, name);
    char text[8192];
    snprintf(text, sizeof text,
             "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
             " \"device\": {\"kind\": \"joystick\", \"axes\": 4, \"buttons\": 4},\n"
             " \"events\": [%s]}\n",
             events);
    write_text(script, text);
    snprintf(
        args, sizeof args,
        "fly scenarios/default.json --no-briefing --input 'script:%s' --mapping '%s' --clock steps "
        "--logbook '%s/logbook.sqlite' --max-frames %d --size 320x180 --no-ghost %s",
        script, mapping, log, frames, extra ? extra : "");
    json_t *j = fly_json(args, 0, r);
    char rec[600];
    CHECK(logbook_recording(log, rec, sizeof rec) == 1);
    CHECK(read_rows(rec, rw) == 0);
    return j;
}

TEST(unknown_until_moved_then_picked_up_and_the_idle_dead_zone)
{
    char map[400];
    snprintf(map, sizeof map, "%s/dz.json", tmp);
    write_mapping(map, 0.1, false); /* a 10 % dead zone at the idle end */
    /* The axis rests (SDL's 0 of an untouched axis) for 1 s, goes to the bottom (moved, below
     * the trim: held), rises through the trim (picked up), drops into the idle dead zone, then
     * to mid-travel. */
    const char *ev = "{\"t_s\": 1.0, \"axis\": 2, \"value\": -1},"
                     "{\"t_s\": 1.5, \"axis\": 2, \"value\": 0.0, \"ramp_s\": 0.5},"
                     "{\"t_s\": 2.5, \"axis\": 2, \"value\": -0.9},"
                     "{\"t_s\": 3.0, \"axis\": 2, \"value\": 0.0}";
    rows rw;
    cli_result *r = malloc(sizeof *r);
    json_t *j = short_flight("pickup", map, ev, 220, &rw, r, NULL);
    if (rw.n > at(3.5)) {
        const double trim = rw.coll[0];
        /* Untouched and then moved below the trim: the blades stayed at the trim exactly. */
        bool held = true;
        for (long k = 0; k < at(1.5); k++) held &= rw.coll[k] == trim;
        CHECK(held);
        /* Picked up where the rising lever crossed the trim, without a jump: the first step
         * that changed moved by less than one frame's travel of the ramp (1/30 of the lever
         * a frame: 0.53 deg). */
        long first = at(1.5);
        while (first < at(2.5) && rw.coll[first] == trim) first++;
        CHECK(first < at(2.2));
        CHECK_MSG(fabs(rw.coll[first] - trim) < 0.6 * DEG, "jumped %.3f deg",
                  (rw.coll[first] - trim) / DEG);
        /* 5 % of the travel is inside the idle end's 10 % dead zone: full down exactly. */
        CHECK_NEAR(rw.coll[at(2.8)], COLL_MIN, 0.0);
        /* The event of 2.5 s is read at the start of frame 150, whose first physics step is
         * step 2500 (frames of 1000/60 steps): that step flies it, the one before does not. */
        CHECK_NEAR(rw.coll[2500], COLL_MIN, 0.0);
        CHECK(rw.coll[2499] > COLL_MIN + 0.3 * (COLL_MAX - COLL_MIN));
        /* Mid-travel is not stuck: (0.5 - 0.1) / 0.9 of the live travel (raw steps of
         * 1/65535 of the travel: 2.4e-4 deg). */
        CHECK_NEAR(rw.coll[at(3.4)], COLL_MIN + (0.4 / 0.9) * (COLL_MAX - COLL_MIN), 1e-5);
        /* The cyclic's axis never moved: it held its trim the whole time. */
        bool cyc = true;
        for (long k = 0; k < rw.n; k++) cyc &= rw.cyc[k] == rw.cyc[0];
        CHECK(cyc);
    } else {
        CHECK_MSG(false, "the recording has %ld rows", rw.n);
    }
    if (j) {
        CHECK(num(j, "device_pickups") == 1);
        const json_t *n = json_object_get(j, "notice_frames");
        CHECK(json_integer_value(json_object_get(n, "move_to_take_over")) >= 60);
        CHECK(json_integer_value(json_object_get(n, "bring_to_pick_up")) >= 20);
    }
    json_decref(j);
    free_rows(&rw);
    free(r);
}

TEST(inverted_lever)
{
    char map[400];
    snprintf(map, sizeof map, "%s/inv.json", tmp);
    write_mapping(map, 0.0, true);
    /* Inverted: the axis's low end (-1, a throttle pushed forward) is full up. From +1 (full
     * down) the lever goes forward through the trim (picked up) to -1. */
    const char *ev = "{\"t_s\": 0.2, \"axis\": 2, \"value\": 1},"
                     "{\"t_s\": 0.5, \"axis\": 2, \"value\": -1, \"ramp_s\": 1.0}";
    rows rw;
    cli_result *r = malloc(sizeof *r);
    json_t *j = short_flight("invert", map, ev, 130, &rw, r, NULL);
    if (rw.n > at(2.0)) {
        CHECK_NEAR(rw.coll[at(0.4)], rw.coll[0], 0.0); /* held: not crossed yet */
        CHECK_NEAR(rw.coll[at(2.0)], COLL_MAX, 0.0);   /* full up */
        CHECK(rw.coll[at(1.2)] > rw.coll[at(1.0)]);    /* rising as the axis falls */
    }
    json_decref(j);
    free_rows(&rw);
    free(r);
}

TEST(unplugged_in_flight_and_plugged_back)
{
    /* Live on the lever, unplugged at 2 s: the blades hold; the keyboard still moves them
     * (PageUp for 0.4 s: 0.2 of the travel at 0.5 a second); plugged back at 3 s the axis is
     * unknown again: a jump of the lever moves nothing until it is brought across. */
    const char *ev = "{\"t_s\": 0.2, \"axis\": 2, \"value\": -1},"
                     "{\"t_s\": 0.4, \"axis\": 2, \"value\": 0.0, \"ramp_s\": 0.6},"
                     "{\"t_s\": 2.0, \"unplug\": true},"
                     "{\"t_s\": 2.2, \"key\": \"PageUp\", \"down\": true},"
                     "{\"t_s\": 2.6, \"key\": \"PageUp\", \"down\": false},"
                     "{\"t_s\": 3.0, \"plug\": true},"
                     "{\"t_s\": 3.5, \"axis\": 2, \"value\": -1},"
                     "{\"t_s\": 4.0, \"axis\": 2, \"value\": 1, \"ramp_s\": 1.0}";
    rows rw;
    cli_result *r = malloc(sizeof *r);
    json_t *j = short_flight("unplug", mapping_linear, ev, 330, &rw, r, NULL);
    if (rw.n > at(5.3)) {
        const double live = rw.coll[at(1.9)]; /* the lever at mid-travel: 10 deg */
        CHECK_NEAR(live, 0.5 * (COLL_MIN + COLL_MAX), 1e-5);
        bool held = true;
        for (long k = at(2.05); k < at(2.2); k++) held &= rw.coll[k] == live;
        CHECK(held);
        const double keyed = rw.coll[at(2.9)];
        CHECK_NEAR(keyed - live, 0.2 * (COLL_MAX - COLL_MIN), 0.02 * (COLL_MAX - COLL_MIN));
        held = true;
        for (long k = at(2.9); k < at(4.0); k++) held &= rw.coll[k] == keyed;
        CHECK(held); /* plugged back, jumped to the bottom: still held */
        CHECK_NEAR(rw.coll[at(5.2)], COLL_MAX, 0.0); /* brought up across it: live again */
    } else {
        CHECK_MSG(false, "the recording has %ld rows", rw.n);
    }
    if (j) {
        CHECK(num(j, "device_unplugs") == 1);
        CHECK(num(j, "device_pickups") == 2);
        const json_t *n = json_object_get(j, "notice_frames");
        CHECK(json_integer_value(json_object_get(n, "unplugged")) >= 50); /* 2 s to 3 s */
    }
    json_decref(j);
    free_rows(&rw);
    free(r);
}

TEST(gamepad_through_the_game_controller_api)
{
    /* A virtual game controller (SDL maps it itself): auto picks it as a gamepad; the default
     * mapping's right trigger raises the lever at half its travel a second, the left lowers it,
     * the left stick's y is the cyclic centred on the trim (pulled back, +1, is full aft). */
    char log[400], script[400], args[2000];
    fresh_dir(log, sizeof log, "log-pad");
    snprintf(script, sizeof script, "%s/pad.json", tmp);
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"gamepad\"},\n"
                       " \"events\": [{\"t_s\": 0.5, \"axis\": \"righttrigger\", \"value\": 1},\n"
                       "  {\"t_s\": 1.5, \"axis\": \"righttrigger\", \"value\": 0},\n"
                       "  {\"t_s\": 2.0, \"axis\": \"lefttrigger\", \"value\": 1},\n"
                       "  {\"t_s\": 2.5, \"axis\": \"lefttrigger\", \"value\": 0},\n"
                       "  {\"t_s\": 2.6, \"axis\": \"lefty\", \"value\": 1, \"ramp_s\": 0.3}]}\n");
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input 'script:%s' --clock steps --logbook "
             "'%s/logbook.sqlite' "
             "--max-frames 200 --size 320x180 --no-ghost",
             script, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    if (j) CHECK(strstr(str(j, "input_device"), "gamepad 0:") != NULL);
    char rec[600];
    rows rw = {0};
    CHECK(logbook_recording(log, rec, sizeof rec) == 1 && read_rows(rec, &rw) == 0);
    if (rw.n > at(3.2)) {
        /* Up for 60 frames (within a frame's 17 steps), then down for 30. */
        const double travel = COLL_MAX - COLL_MIN;
        CHECK_NEAR(rw.coll[at(1.9)] - rw.coll[0], 0.5 * travel, 0.5 * 0.017 * travel);
        CHECK_NEAR(rw.coll[at(2.55)] - rw.coll[at(1.9)], -0.25 * travel, 0.5 * 0.017 * travel);
        /* The stick: held at the trim until it moved (its centre, in the dead zone, is the
         * trim: picked up at once), then pulled full aft. */
        CHECK(rw.cyc[at(2.55)] == rw.cyc[0]);
        CHECK_NEAR(rw.cyc[at(3.1)], CYC_MAX, 0.0);
    }
    json_decref(j);
    free_rows(&rw);
    free(r);
}

TEST(keyboard_fallback)
{
    char log[400], script[400], args[2000];
    fresh_dir(log, sizeof log, "log-keys");
    snprintf(script, sizeof script, "%s/keys.json", tmp);
    /* No device: PageUp for 1 s raises the lever by half its travel (0.5 a second), the Up
     * arrow for 0.5 s pushes the stick forward by a quarter of its travel. */
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"none\"},\n"
                       " \"events\": [{\"t_s\": 0.5, \"key\": \"PageUp\", \"down\": true},\n"
                       "  {\"t_s\": 1.5, \"key\": \"PageUp\", \"down\": false},\n"
                       "  {\"t_s\": 2.0, \"key\": \"Up\", \"down\": true},\n"
                       "  {\"t_s\": 2.5, \"key\": \"Up\", \"down\": false}]}\n");
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input 'script:%s' --clock steps --logbook "
             "'%s/logbook.sqlite' "
             "--max-frames 200 --size 320x180 --no-ghost",
             script, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    CHECK(strstr(r->err, "flying on the keyboard") != NULL);
    if (j) CHECK_STR(str(j, "input_device"), "keyboard");
    char rec[600];
    rows rw = {0};
    CHECK(logbook_recording(log, rec, sizeof rec) == 1 && read_rows(rec, &rw) == 0);
    if (rw.n > at(3.0)) {
        /* Held for 60 frames: within one frame's worth (17 steps) of 1 s. */
        CHECK_NEAR(rw.coll[at(1.9)] - rw.coll[0], 0.5 * (COLL_MAX - COLL_MIN),
                   0.5 * 0.017 * (COLL_MAX - COLL_MIN));
        CHECK_NEAR(rw.cyc[at(3.0)] - rw.cyc[0], -0.25 * (CYC_MAX - CYC_MIN),
                   0.5 * 0.017 * (CYC_MAX - CYC_MIN));
    }
    json_decref(j);
    free_rows(&rw);
    free(r);
}

/* --input joystick or gamepad with no such device: the keyboard flies, said on stderr and in
 * the summary's input_fallback; with the device there (SDL's virtual joystick, attached by an
 * input script beside --input's choice: AUTOROT_FLY_TEST_INPUT_SCRIPT), no fallback. */
TEST(input_device_fallback_is_said)
{
    char log[400], none[400], stick[400], args[2000];
    fresh_dir(log, sizeof log, "log-fallback");
    snprintf(none, sizeof none, "%s/no-device.json", tmp);
    snprintf(stick, sizeof stick, "%s/stick.json", tmp);
    write_text(none, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                     " \"device\": {\"kind\": \"none\"}, \"events\": []}\n");
    write_text(stick, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                      " \"device\": {\"kind\": \"joystick\"}, \"events\": []}\n");
    static const struct {
        const char *input, *script, *reason; /* reason NULL: no fallback */
    } cases[] = {
        {"joystick", "none", "no joystick found"},
        {"gamepad:1", "none", "no gamepad 1 found"},
        {"joystick", "stick", NULL},
        /* A joystick SDL knows no game-controller layout for is not a gamepad. */
        {"gamepad", "stick", "no gamepad found (1 other device plugged in)"},
    };
    cli_result *r = malloc(sizeof *r);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        setenv("AUTOROT_FLY_TEST_INPUT_SCRIPT", strcmp(cases[i].script, "none") ? stick : none, 1);
        snprintf(args, sizeof args,
                 "fly scenarios/default.json --no-briefing --input %s --clock steps --logbook "
                 "'%s/logbook.sqlite' --max-frames 20 --size 320x180 --no-ghost --no-live-ghost "
                 "--no-hv --mute",
                 cases[i].input, log);
        json_t *j = fly_json(args, 0, r);
        const json_t *fb = json_object_get(j, "input_fallback");
        if (cases[i].reason) {
            CHECK_MSG(strstr(r->err, cases[i].reason) && strstr(r->err, "flying on the keyboard"),
                      "--input %s: %s", cases[i].input, r->err);
            CHECK_MSG(json_is_object(fb), "--input %s: no input_fallback", cases[i].input);
            CHECK_STR(json_string_value(json_object_get(fb, "asked")), cases[i].input);
            CHECK_STR(json_string_value(json_object_get(fb, "used")), "keyboard");
            CHECK_STR(json_string_value(json_object_get(fb, "reason")), cases[i].reason);
            if (j) CHECK_STR(str(j, "input_device"), "keyboard");
        } else {
            CHECK_MSG(json_is_null(fb), "--input %s: a fallback with the device there",
                      cases[i].input);
            CHECK(!strstr(r->err, "flying on the keyboard"));
            if (j) CHECK(strstr(str(j, "input_device"), "joystick 0: autorot script") != NULL);
        }
        json_decref(j);
    }
    unsetenv("AUTOROT_FLY_TEST_INPUT_SCRIPT");
    free(r);
}

/* The H-V inset's diagram computed in the background the first time (an empty cache; a coarse
 * diagram, 10 trapezoidal intervals, its own cache entry: AUTOROT_FLY_TEST_HV_COARSE), the
 * window flying on meanwhile, the run ended once it is kept (AUTOROT_FLY_TEST_QUIT_AFTER_HV);
 * the second window reads it and computes nothing; a truncated entry is not trusted: computed
 * again in the background, and cancelled at the quit with nothing left behind. */
TEST(the_hv_diagram_is_computed_in_the_background)
{
    char log[400], cache[400], script[400], args[2000];
    fresh_dir(log, sizeof log, "log-hv");
    fresh_dir(cache, sizeof cache, "cache-hv");
    snprintf(script, sizeof script, "%s/hv-keys.json", tmp);
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"none\"}, \"events\": []}\n");
    /* ctest's own (an empty cache, AUTOROT_HV_COMPUTE=0) given back at the end. */
    char was_cache[600] = "", was_compute[16] = "";
    if (getenv("XDG_CACHE_HOME"))
        snprintf(was_cache, sizeof was_cache, "%s", getenv("XDG_CACHE_HOME"));
    if (getenv("AUTOROT_HV_COMPUTE"))
        snprintf(was_compute, sizeof was_compute, "%s", getenv("AUTOROT_HV_COMPUTE"));
    /* Mesa keeps its compiled shaders in the XDG cache too: they stay in ctest's (a cold one
     * makes the window's first frame a second long, which is not the diagram's doing). */
    char mesa[700];
    snprintf(mesa, sizeof mesa, "%s", was_cache[0] ? was_cache : tmp);
    setenv("MESA_SHADER_CACHE_DIR", mesa, 1);
    setenv("XDG_CACHE_HOME", cache, 1);
    setenv("AUTOROT_HV_COMPUTE", "1", 1); /* ctest's 0 computes nothing */
    setenv("AUTOROT_FLY_TEST_HV_COARSE", "1", 1);
    setenv("AUTOROT_FLY_TEST_QUIT_AFTER_HV", "1", 1);
    /* The sanitizer build: the diagram's child is tests/app/fake_hv.sh taking 3 s (the real,
     * instrumented one takes 45 s there; test_hv_cache runs it), the window's side as it is. */
    const char *fake = getenv("AUTOROT_TEST_FAKE_HV");
    if (fake && fake[0]) {
        char diagram[600];
        snprintf(diagram, sizeof diagram, "%s/tests/app/data/hv-s58.json",
                 getenv("AUTOROT_SOURCE_DIR") ? getenv("AUTOROT_SOURCE_DIR") : ".");
        setenv("AUTOROT_FLY_TEST_HV_EXE", fake, 1);
        setenv("FAKE_HV_MODE", "wait", 1);
        setenv("FAKE_HV_WAIT_S", "3", 1);
        setenv("FAKE_HV_DIAGRAM", diagram, 1);
    }
    /* The real clock: the frames the display paces, whatever the diagram takes (2 to 20 s
     * here); at most 20000 of them (a bound the test's timeout would meet first). */
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input 'script:%s' --clock real "
             "--logbook '%s/logbook.sqlite' --max-frames 20000 --size 320x180 --no-ghost "
             "--no-live-ghost --mute",
             script, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    unsetenv("AUTOROT_FLY_TEST_QUIT_AFTER_HV");
    char entry[1000] = "";
    if (j) {
        const json_t *bg = json_object_get(j, "hv_background");
        const double wall = num(bg, "wall_s"), frames = num(bg, "frames");
        const double gap_ms = num(bg, "frame_gap_max_ms");
        printf("     computed in %.1f s, %.0f frames meanwhile (%.0f a second), longest gap "
               "%.0f ms, the inset's last words: computing (%s)\n",
               wall, frames, frames / wall, gap_ms, str(bg, "progress"));
        CHECK_STR(str(j, "hv_source"), "computed");
        CHECK_STR(str(bg, "state"), "done");
        CHECK(num(bg, "computations") == 1);
        snprintf(entry, sizeof entry, "%s", str(j, "hv"));
        CHECK_MSG(strncmp(entry, cache, strlen(cache)) == 0, "the entry %s", entry);
        CHECK(num(j, "hv_boundary_points") >= 12); /* the two hover points and 12 heights */
        CHECK(num(j, "hv_compute_s") == wall);
        /* The window answered throughout: a diagram computed on the window's thread, or queued
         * behind it, would give a frame or two and a gap as long as the computation. 10 frames
         * a second is a sixth of the display's 60 on a loaded machine; the longest gap (the
         * flight's first frame, loaded) well under half the computation. */
        CHECK_MSG(frames >= 10.0 * wall, "%.0f frames in %.1f s", frames, wall);
        CHECK_MSG(gap_ms < 0.5e3 * wall, "a %.0f ms gap in %.1f s", gap_ms, wall);
        /* The inset followed the child's stages ("hover points 0/2", "boundary 0/12"...). */
        CHECK(strstr(str(bg, "progress"), "/") != NULL);
        CHECK(strstr(r->err, "computing the H-V diagram of the inset in the background"));
        CHECK(strstr(r->err, "kept as"));
    }
    json_decref(j);
    /* The second window: from the cache, nothing computed. */
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input 'script:%s' --clock steps "
             "--logbook '%s/logbook.sqlite' --max-frames 30 --size 320x180 --no-ghost "
             "--no-live-ghost --mute",
             script, log);
    j = fly_json(args, 0, r);
    if (j) {
        CHECK_STR(str(j, "hv_source"), "cache");
        CHECK_STR(str(j, "hv"), entry);
        CHECK(json_is_null(json_object_get(j, "hv_background")));
        CHECK(!strstr(r->err, "computing the H-V diagram"));
    }
    json_decref(j);
    /* A truncated entry: not used, said so, computed again, and the computation cancelled at
     * the quit (30 frames, well before the diagram): no temporary left, the entry as it was. */
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "truncate -s 1000 '%s'", entry);
    CHECK(system(cmd) == 0);
    j = fly_json(args, 0, r);
    if (j) {
        CHECK_MSG(strstr(r->err, "not whole JSON"), "%s", r->err);
        CHECK(strstr(r->err, "computing the H-V diagram of the inset in the background"));
        CHECK(strstr(r->err, "cancelled at quit"));
        CHECK_STR(str(j, "hv_source"), "none");
        const json_t *bg = json_object_get(j, "hv_background");
        CHECK_STR(str(bg, "state"), "cancelled");
    }
    json_decref(j);
    snprintf(cmd, sizeof cmd, "test \"$(ls -A '%s/autorot')\" = \"$(basename '%s')\"", cache,
             entry);
    CHECK_MSG(system(cmd) == 0, "the cache holds more than its entry");
    unsetenv("AUTOROT_FLY_TEST_HV_COARSE");
    unsetenv("AUTOROT_FLY_TEST_HV_EXE");
    unsetenv("MESA_SHADER_CACHE_DIR");
    if (was_compute[0])
        setenv("AUTOROT_HV_COMPUTE", was_compute, 1);
    else
        unsetenv("AUTOROT_HV_COMPUTE");
    if (was_cache[0])
        setenv("XDG_CACHE_HOME", was_cache, 1);
    else
        unsetenv("XDG_CACHE_HOME");
    free(r);
}

/* ---- The sound ----------------------------------------------------------------------------- */

/* The window's sound through SDL's disk driver (SDL_DISKAUDIOFILE gets what a sound card would
 * play, a buffer per buffer period of wall time): the flight-test pilot's controls on the
 * virtual stick, 3.5 s of flight with the failure at 2 s. The clock is --clock steps with every
 * frame made to last at least 1/60 s (the slow-frame hook), so that the flight is the golden's,
 * its controls on time whatever the machine's load, and never faster than the wall clock the
 * device plays by (on the real clock a loaded machine ran the script ahead of a slowed flight,
 * and the flight was another one). The summary's failure_frame says where in the file the
 * failure's first block was handed over (it sounds from there within one 512-frame buffer), so
 * the windows below are the flight's before and after the failure. */
TEST(live_sound_under_the_disk_driver)
{
    char log[400], raw[400], args[2000];
    fresh_dir(log, sizeof log, "log-sound");
    snprintf(raw, sizeof raw, "%s/live.raw", tmp);
    setenv("SDL_AUDIODRIVER", "disk", 1);
    setenv("SDL_DISKAUDIOFILE", raw, 1);
    setenv("AUTOROT_FLY_TEST_SLOW_FRAME_MS", "16.667", 1);
    snprintf(
        args, sizeof args,
        "fly scenarios/default.json --no-briefing --input 'script:%s' --mapping '%s' --clock steps "
        "--logbook '%s/logbook.sqlite' --max-frames 210 --size 320x180 --no-ghost",
        script_ft, mapping_linear, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    setenv("SDL_AUDIODRIVER", "dummy", 1); /* the other tests' (CMakeLists.txt) */
    unsetenv("SDL_DISKAUDIOFILE");
    unsetenv("AUTOROT_FLY_TEST_SLOW_FRAME_MS");
    CHECK(occurrences(r->err, "no sound") == 0);
    const json_t *a = j ? audio_of(j) : NULL;
    if (!a) {
        json_decref(j);
        free(r);
        return;
    }
    CHECK_STR(str(a, "device"), "disk");
    CHECK(json_is_false(json_object_get(a, "muted")) && num(a, "volume") == 1.0);
    const double fs = num(a, "sample_rate_hz"), buf = num(a, "buffer_frames");
    const double callbacks = num(a, "callbacks"), frames = num(a, "frames");
    CHECK(fs == 48000 && buf == 512);
    /* Every callback fills one buffer; a late one (an underrun) is one of them. */
    CHECK(callbacks > 0 && frames == callbacks * buf && num(a, "underruns") <= callbacks);
    printf("     %.0f callbacks, %.0f late; longest %.3f ms (a buffer is %.1f ms)\n", callbacks,
           num(a, "underruns"), num(a, "callback_max_ms"), 1e3 * buf / fs);
    size_t n = 0;
    bool same = false;
    float *x = read_disk_audio(raw, 2, &n, &same);
    CHECK(x != NULL && same);
    /* The file holds what the callbacks wrote, give or take a buffer at either end (SDL's
     * thread writes silence while the device is paused between its opening and its start, and
     * the close may cut off the last write). */
    CHECK_MSG(fabs((double)n - frames) <= 2 * buf, "file %zu frames, callbacks %.0f", n, frames);
    const double ff = num(a, "failure_frame");
    const double before0 = ff - 0.8 * fs, before1 = ff - 0.1 * fs;
    const double after0 = ff + 0.2 * fs + buf, after1 = ff + 1.2 * fs;
    CHECK_MSG(before0 > 0.2 * fs && after1 <= (double)n,
              "failure at frame %.0f of %zu: the windows do not fit", ff, n);
    if (x && before0 > 0.2 * fs && after1 <= (double)n) {
        const float *b = x + (size_t)before0, *f = x + (size_t)after0;
        const size_t nb = (size_t)(before1 - before0), na = (size_t)(after1 - after0);
        /* The S-58's blade passage: 4 blades at 239 rpm, 15.93 Hz, within 1 % (issue 13) before
         * the failure, where the governor holds the rotor at 100 %. */
        const double fb = 4.0 * 239.0 / 60.0;
        const double pb = tk_peak_hz(b, nb, fs, 0.7 * fb, 1.3 * fb);
        const double ab = tk_tone(b, nb, fs, pb);
        /* After it the rotor turns slower (the flight-test pilot keeps it at 88-100 %; a
         * loaded machine flies fewer frames a second of sound, so the window may hold only the
         * first tenths of a second of the fall): the passage is the strongest line of the
         * band, not above its powered frequency, and as loud within 10 dB. */
        const double pa = tk_peak_hz(f, na, fs, 0.7 * fb, 1.3 * fb);
        const double aa = tk_tone(f, na, fs, pa);
        /* The R-1820's firing note, 4.5 firings a turn of a crankshaft geared 11.72 to the
         * rotor: 210 Hz at 100 %, 13.2 blade passages. After the failure nothing of it where a
         * running engine would be at the rotor's speed then (between the rotor's 13th and 14th
         * harmonics): 20 dB below the note before (what is left there is noise and the
         * harmonics' skirts, 5e-4 to 1.2e-3 in these runs, 1/30 to 1/70 of the note). 210 Hz
         * itself is not a clean measure after the failure: the rotor's 14th harmonic passes
         * through it as the rotor slows to 94 %. */
        const double fe = 4.5 * 11.72 * 239.0 / 60.0;
        const double eb = tk_tone(b, nb, fs, fe), ea = tk_tone(f, na, fs, fe);
        const double en = tk_tone(f, na, fs, fe * pa / fb);
        printf("     blade passage %.2f Hz (%.4f) before, %.2f Hz (%.4f) after; engine %.2e "
               "before, %.2e at the rotor's speed after (%.2e at 210 Hz)\n",
               pb, ab, pa, aa, eb, en, ea);
        CHECK_NEAR(pb, fb, 0.01 * fb);
        CHECK(pa > 0.8 * fb && pa < 1.005 * fb && aa > 0.3 * ab);
        CHECK(en < eb / 10.0);
    }
    free(x);
    json_decref(j);
    free(r);
}

/* --mute: the device plays silence, every sample zero (the synthesis's volume starts at 0 and
 * stays there); '-' and '=' step the volume by 10 % and say so on the HUD for 2 s, also while
 * muted. */
TEST(mute_is_silence_and_the_volume_keys)
{
    char log[400], raw[400], script[400], args[2000];
    fresh_dir(log, sizeof log, "log-mute");
    snprintf(raw, sizeof raw, "%s/mute.raw", tmp);
    snprintf(script, sizeof script, "%s/volume.json", tmp);
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"none\"},\n"
                       " \"events\": [{\"t_s\": 0.5, \"key\": \"-\"}, {\"t_s\": 0.6, \"key\": "
                       "\"-\"},\n  {\"t_s\": 0.7, \"key\": \"-\"}, {\"t_s\": 0.8, \"key\": "
                       "\"=\"}]}\n");
    setenv("SDL_AUDIODRIVER", "disk", 1);
    setenv("SDL_DISKAUDIOFILE", raw, 1);
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input 'script:%s' --clock steps --logbook "
             "'%s/logbook.sqlite' "
             "--max-frames 150 --size 320x180 --no-ghost --mute",
             script, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    unsetenv("SDL_DISKAUDIOFILE");
    const json_t *a = j ? audio_of(j) : NULL;
    if (a) {
        CHECK_STR(str(a, "device"), "disk");
        CHECK(json_is_true(json_object_get(a, "muted")));
        CHECK_NEAR(num(a, "volume"), 0.8, 1e-12); /* three steps down, one up */
        /* The key notice from frame 30 (0.5 s) to 2 s after the last key (frame 48): 120
         * frames of the 150. */
        const json_t *nf = json_object_get(j, "notice_frames");
        CHECK(json_integer_value(json_object_get(nf, "sound")) == 120);
        CHECK(num(a, "callbacks") > 0);
    }
    size_t n = 0;
    bool same = false;
    float *x = read_disk_audio(raw, 2, &n, &same);
    CHECK(x != NULL && n > 0);
    if (x) CHECK(tk_peak(x, 0, n) == 0.0);
    free(x);
    json_decref(j);
    free(r);
}

/* No audio device (a driver SDL does not have; the other tests run on SDL's dummy driver, which
 * plays to nothing and counts as none): the window flies, says so once on stderr over two
 * flights (R flies again), and the HUD says so (over the first flight's first 5 s) while the
 * sound is wanted: M (the sound off) ends it and shows its own notice for 2 s. */
TEST(no_audio_device_flies_silently_and_says_so_once)
{
    char log[400], script[400], args[2000];
    fresh_dir(log, sizeof log, "log-nosound");
    snprintf(script, sizeof script, "%s/nosound.json", tmp);
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"none\"},\n"
                       " \"events\": [{\"t_s\": 1.0, \"key\": \"R\"}, {\"t_s\": 2.5, \"key\": "
                       "\"M\"}]}\n");
    setenv("SDL_AUDIODRIVER", "no-such-driver", 1);
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input 'script:%s' --clock steps --logbook "
             "'%s/logbook.sqlite' "
             "--max-frames 200 --size 320x180 --no-ghost",
             script, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    CHECK_MSG(occurrences(r->err, "no sound") == 1, "stderr: %s", r->err);
    if (j) {
        CHECK(num(j, "flights") == 2);
        const json_t *a = audio_of(j);
        CHECK(json_is_null(json_object_get(a, "device")));
        CHECK(strstr(str(a, "no_device"), "audio") != NULL);
        CHECK(json_is_true(json_object_get(a, "muted")));
        CHECK(num(a, "callbacks") == 0);
        /* "NO SOUND" from frame 0 (R at frame 60 starts the second flight; the notice keeps
         * the first flight's 5 s) until M at frame 150 ends it, then the key's notice to the
         * last frame, 199. Frame 0 draws nothing (no step yet) and the frame of R shows the old
         * flight's screen, so 198 to 200. */
        const json_t *nf = json_object_get(j, "notice_frames");
        const json_int_t ns = json_integer_value(json_object_get(nf, "sound"));
        CHECK_MSG(ns >= 198 && ns <= 200, "%lld frames", (long long)ns);
    }
    json_decref(j);
    free(r);
}

TEST(calibration_writes_its_file)
{
    char log[400], script[400], out[400], args[2000];
    fresh_dir(log, sizeof log, "log-cal");
    snprintf(script, sizeof script, "%s/cal.json", tmp);
    snprintf(out, sizeof out, "%s/cal-out/input.json", tmp);
    /* A throttle on axis 3 (forward, -1, is up) and a stick on axis 0 (forward, -1). */
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"joystick\", \"axes\": 4, \"buttons\": 4},\n"
                       " \"events\": [\n"
                       "  {\"t_s\": 0.2, \"axis\": 3, \"value\": -1},\n"
                       "  {\"t_s\": 0.3, \"axis\": 3, \"value\": 1, \"ramp_s\": 0.4},\n"
                       "  {\"t_s\": 0.8, \"key\": \"Return\"},\n"
                       "  {\"t_s\": 1.0, \"axis\": 0, \"value\": -1, \"ramp_s\": 0.2},\n"
                       "  {\"t_s\": 1.3, \"axis\": 0, \"value\": 1, \"ramp_s\": 0.3},\n"
                       "  {\"t_s\": 1.7, \"axis\": 0, \"value\": 0.01},\n"
                       "  {\"t_s\": 1.9, \"key\": \"Return\"},\n"
                       "  {\"t_s\": 2.1, \"axis\": 3, \"value\": -1},\n"
                       "  {\"t_s\": 2.3, \"key\": \"Return\"},\n"
                       "  {\"t_s\": 2.5, \"axis\": 0, \"value\": -1},\n"
                       "  {\"t_s\": 2.7, \"key\": \"Return\"}]}\n");
    snprintf(
        args, sizeof args,
        "fly scenarios/default.json --no-briefing --calibrate --mapping '%s' --input 'script:%s' "
        "--clock steps --logbook '%s/logbook.sqlite' --max-frames 200 --size 640x360 --no-ghost",
        out, script, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    if (j) CHECK_STR(str(j, "calibration"), out);
    input_mapping m;
    file_error e;
    CHECK_MSG(input_mapping_load(out, NULL, &m, &e) == 0, "%s:%d %s: %s", e.file, e.line, e.field,
              e.message);
    CHECK(m.joystick.collective.mode == INPUT_AXIS_POSITION && m.joystick.collective.axis == 3);
    CHECK(m.joystick.collective.invert); /* up at the low end */
    CHECK(m.joystick.collective.raw_min <= -32000 && m.joystick.collective.raw_max >= 32000);
    CHECK(m.joystick.cyclic.axis == 0 && !m.joystick.cyclic.invert); /* forward at the low end */
    CHECK_NEAR(m.joystick.cyclic.raw_centre, 0.01 * 32767, 2.0);
    /* Cancelled: nothing is written. */
    char out2[400];
    snprintf(out2, sizeof out2, "%s/cal-out/cancelled.json", tmp);
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"joystick\"},\n"
                       " \"events\": [{\"t_s\": 0.2, \"axis\": 3, \"value\": -1},\n"
                       "  {\"t_s\": 0.5, \"key\": \"Escape\"}]}\n");
    snprintf(
        args, sizeof args,
        "fly scenarios/default.json --no-briefing --calibrate --mapping '%s' --input 'script:%s' "
        "--clock steps --logbook '%s/logbook.sqlite' --max-frames 60 --size 640x360 --no-ghost",
        out2, script, log);
    json_t *j2 = fly_json(args, 0, r);
    struct stat st;
    CHECK(stat(out2, &st) != 0);
    json_decref(j2);
    json_decref(j);
    free(r);
}

/* ---- The clock ----------------------------------------------------------------------------- */

TEST(real_clock_keeps_wall_time)
{
    /* 20 s of the wall clock at the display's rate (60 Hz under Xvfb). The flight's time is the
     * wall time the flight took, less what slow frames (longer than 0.25 s) dropped, to the
     * accumulator's remainder (under a step): checked to 2 ms. At most 10 % may be dropped even
     * on a loaded machine; physics lags the wall clock by less than a step at p99. */
    char log[400], args[1000];
    fresh_dir(log, sizeof log, "log-real");
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input keyboard --clock real --logbook "
             "'%s/logbook.sqlite' "
             "--max-frames 1200 --size 320x180 --no-ghost",
             log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    if (j) {
        const double fs = num(j, "flight_time_s"), fw = num(j, "flight_wall_s"),
                     slowed = num(j, "slowed_s");
        printf("     flight %.3f s in %.3f s of wall time, %.3f s dropped, lag p99 %.2f ms, "
               "frame p50 %.1f ms\n",
               fs, fw, slowed, num(j, "physics_lag_p99_ms"), num(j, "frame_time_p50_ms"));
        CHECK(fw > 15.0);
        CHECK_NEAR(fs + slowed, fw, 0.002);
        CHECK(fs >= 0.9 * fw);
        CHECK(num(j, "physics_lag_p99_ms") <= 1.0);
    }
    json_decref(j);
    free(r);
}

TEST(slow_frames_slow_the_flight_down)
{
    /* Every frame made to take 400 ms: each adds only 250 ms of flight (the clamp), so the flight
     * runs at 0.62x, the HUD says so, and the frames stay 400 ms (no spiral: the work of a frame
     * is bounded). */
    char log[400], args[1000];
    fresh_dir(log, sizeof log, "log-slow");
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input keyboard --clock real --logbook "
             "'%s/logbook.sqlite' "
             "--max-frames 14 --size 320x180 --no-ghost",
             log);
    setenv("AUTOROT_FLY_TEST_SLOW_FRAME_MS", "400", 1);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    unsetenv("AUTOROT_FLY_TEST_SLOW_FRAME_MS");
    if (j) {
        printf("     speed %.3f, dropped %.2f s, frames p50 %.0f ms, max %.0f ms\n",
               num(j, "sim_speed_min"), num(j, "slowed_s"), num(j, "frame_time_p50_ms"),
               num(j, "frame_time_max_ms"));
        /* At 400 ms a frame the flight runs at most 0.25/0.4 = 0.625x over any second (a
         * loaded machine makes some frames longer still, and the speed lower: only the upper
         * bound is the clamp's); every dropped second is counted, as in the test above. */
        const double fs = num(j, "flight_time_s"), fw = num(j, "flight_wall_s"),
                     slowed = num(j, "slowed_s");
        CHECK(num(j, "sim_speed_min") <= 0.625 + 0.08 && num(j, "sim_speed_min") > 0.05);
        CHECK(slowed >= 13 * 0.15 - 0.4);
        CHECK_NEAR(fs + slowed, fw, 0.002);
        CHECK(fs <= 14 * 0.25 + 0.002);
        /* No spiral: the frames stay near 400 ms (the first one also compiles the shaders). */
        CHECK(num(j, "frame_time_p50_ms") < 600 && num(j, "frame_time_max_ms") < 2000);
        const json_t *n = json_object_get(j, "notice_frames");
        CHECK(json_integer_value(json_object_get(n, "slow_motion")) >= 5);
    }
    json_decref(j);
    free(r);
}

/* ---- Faults and bad input ------------------------------------------------------------------ */

TEST(killed_window_leaves_a_partial_recording)
{
    char log[400];
    fresh_dir(log, sizeof log, "log-kill");
    const char *bin = getenv("AUTOROT_BIN"), *src = getenv("AUTOROT_SOURCE_DIR");
    const pid_t pid = fork();
    if (pid == 0) {
        if (src && chdir(src) != 0) _exit(127);
        char err_path[400];
        snprintf(err_path, sizeof err_path, "%s/kill.err", tmp);
        freopen("/dev/null", "w", stdout);
        freopen(err_path, "w", stderr);
        char file[500];
        snprintf(file, sizeof file, "%s/logbook.sqlite", log);
        execl(bin ? bin : "autorot", "autorot", "fly", "scenarios/default.json", "--no-briefing",
              "--input", "keyboard", "--clock", "real", "--logbook", file, "--size", "320x180",
              "--no-ghost", (char *)NULL);
        _exit(127);
    }
    /* Wait until at least 2 s of flight has reached the file, then kill it. */
    char rec[600] = "";
    rows rw = {0};
    for (int i = 0; i < 300; i++) {
        struct timespec ts = {0, 100000000};
        nanosleep(&ts, NULL);
        if (logbook_recording(log, rec, sizeof rec) != 1) continue;
        free_rows(&rw);
        if (read_rows(rec, &rw) == 0 && rw.n > 2000) break;
    }
    kill(pid, SIGKILL);
    int st = 0;
    waitpid(pid, &st, 0);
    char err_path[400];
    snprintf(err_path, sizeof err_path, "%s/kill.err", tmp);
    char *err = cli_read_file(err_path, NULL);
    CHECK_MSG(WIFSIGNALED(st), "exit %d before the kill: %s", WEXITSTATUS(st), err ? err : "");
    free(err);
    free_rows(&rw);
    CHECK(read_rows(rec, &rw) == 0);
    CHECK(rw.n > 2000 && !rw.ended);
    /* The next command that opens the logbook finds the flight's lock free: the flight is
     * interrupted, its partial recording kept (stored by its hash), and it replays. */
    char args[1000];
    snprintf(args, sizeof args, "logbook list --json --logbook '%s/logbook.sqlite'", log);
    cli_result *r = malloc(sizeof *r);
    json_t *list = fly_json(args, 0, r);
    CHECK(strstr(r->err, "1 flight(s) of a window that died marked interrupted") != NULL);
    CHECK(json_array_size(list) == 1);
    const json_t *fl = json_array_get(list, 0);
    CHECK_STR(json_string_value(json_object_get(fl, "state")), "interrupted");
    CHECK(json_is_true(json_object_get(fl, "recording_partial")));
    const char *kept = json_string_value(json_object_get(fl, "recording"));
    snprintf(rec, sizeof rec, "%s", kept ? kept : "");
    json_decref(list);
    free_rows(&rw);
    CHECK(read_rows(rec, &rw) == 0 && rw.n > 2000 && !rw.ended);
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot 'recorded:%s'", rec);
    json_t *j = fly_json(args, 0, r);
    if (j) {
        CHECK(json_is_true(json_object_get(j, "recording_partial")));
        CHECK(num(j, "steps") == rw.n);
    }
    json_decref(j);
    free_rows(&rw);
    free(r);
}

/* A full disk mid-flight (a file-size limit: the recording outgrows it, the logbook does not):
 * the flight flies on to its verdict, the message says where its recording went, and the
 * logbook has the flight with its recording marked partial. */
TEST(full_disk_in_flight)
{
    char log[400];
    fresh_dir(log, sizeof log, "log-full");
    const char *bin = getenv("AUTOROT_BIN"), *src = getenv("AUTOROT_SOURCE_DIR");
    char err_path[500];
    snprintf(err_path, sizeof err_path, "%s/full.err", tmp);
    const pid_t pid = fork();
    if (pid == 0) {
        if (src && chdir(src) != 0) _exit(127);
        signal(SIGXFSZ, SIG_IGN);
        const struct rlimit rl = {300 * 1024, 300 * 1024}; /* a 24 s flight records 1 MB */
        setrlimit(RLIMIT_FSIZE, &rl);
        freopen("/dev/null", "w", stdout);
        freopen(err_path, "w", stderr);
        char file[500];
        snprintf(file, sizeof file, "%s/logbook.sqlite", log);
        execl(bin ? bin : "autorot", "autorot", "fly", "scenarios/default.json", "--no-briefing",
              "--input", "keyboard", "--clock", "steps", "--logbook", file, "--max-frames", "1500",
              "--size", "320x180", "--no-ghost", "--no-live-ghost", "--mute", (char *)NULL);
        _exit(127);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    char err[8192];
    cli_slurp(err_path, err, sizeof err);
    CHECK_MSG(WIFEXITED(st) && WEXITSTATUS(st) == 1, "exit %d: %s",
              WIFEXITED(st) ? WEXITSTATUS(st) : -1, err);
    CHECK_MSG(strstr(err, "File too large") && strstr(err, "what it holds is kept at") &&
                  strstr(err, "a flight: crash"),
              "%s", err);
    char args[1000];
    snprintf(args, sizeof args, "logbook list --json --logbook '%s/logbook.sqlite'", log);
    cli_result *r = malloc(sizeof *r);
    json_t *list = fly_json(args, 0, r);
    const json_t *fl = json_array_get(list, 0);
    CHECK(json_array_size(list) == 1);
    CHECK_STR(json_string_value(json_object_get(fl, "state")), "done");
    CHECK_STR(json_string_value(json_object_get(fl, "verdict")), "crash");
    CHECK(json_is_true(json_object_get(fl, "recording_partial")));
    const char *kept = json_string_value(json_object_get(fl, "recording"));
    CHECK(kept && strstr(err, kept));
    json_decref(list);
    snprintf(args, sizeof args, "sqlite3 '%s/logbook.sqlite' 'PRAGMA integrity_check'", log);
    FILE *p = popen(args, "r");
    char ok[64] = "";
    if (p) {
        if (!fgets(ok, sizeof ok, p)) ok[0] = '\0';
        pclose(p);
    }
    CHECK_STR(ok, "ok\n");
    free(r);
}

TEST(no_display_and_bad_input)
{
    cli_result *r = malloc(sizeof *r);
    char args[1000], log[400];
    fresh_dir(log, sizeof log, "log-bad");
    /* No display: says so, points to the headless replay, exit 1. */
    const char *display = getenv("DISPLAY");
    char saved[256] = "";
    if (display) snprintf(saved, sizeof saved, "%s", display);
    unsetenv("DISPLAY");
    setenv("SDL_VIDEODRIVER", "x11", 1);
    snprintf(args, sizeof args, "fly --logbook '%s/logbook.sqlite' --max-frames 5 --no-ghost", log);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 1, "exit %d: %s", r->status, r->err);
    CHECK(strstr(r->err, "display") != NULL && strstr(r->err, "autorot replay") != NULL);
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 1, "exit %d: %s", r->status, r->err);
    CHECK(strstr(r->err, "autorot replay") != NULL);
    if (saved[0]) setenv("DISPLAY", saved, 1);
    setenv("SDL_VIDEODRIVER", "x11", 1);
    /* A bad mapping file: file, line, field, value and range; exit 2. */
    char map[400];
    snprintf(map, sizeof map, "%s/badmap.json", tmp);
    write_text(map, "{\"format\": \"autorot-input-mapping\", \"format_version\": 1,\n"
                    " \"joystick\": {\"collective\": {\"mode\": \"position\", \"axis\": 2,\n"
                    "   \"idle_dead_zone_fraction\": 0.9}}}\n");
    snprintf(args, sizeof args, "fly --mapping '%s' --logbook '%s/logbook.sqlite'", map, log);
    cli_bad(tmp, args, "badmap.json:3", "idle_dead_zone_fraction");
    write_text(map, "{\"format\": \"autorot-input-mapping\", \"format_version\": 1,\n"
                    " \"joystick\": {\"cyclic\": {\"mode\": \"position\", \"axis\": 2}}}\n");
    cli_bad(tmp, args, "badmap.json:2", "mapped twice");
    /* Bad options, before any window. */
    cli_bad(tmp, "fly --input joystick:x", "--input", "0 to 15");
    cli_bad(tmp, "fly --input wheel", "--input", "gamepad");
    cli_bad(tmp, "fly --failure random:9-3", "--failure", "MIN <= MAX");
    cli_bad(tmp, "fly --failure random:100-200", "--failure", "time limit");
    cli_bad(tmp, "fly --clock fast", "--clock", "steps");
    cli_bad(tmp, "fly --size 100x100", "--size", "160 to 7680");
    cli_bad(tmp, "fly --max-frames 0", "--max-frames", "1 to");
    cli_bad(tmp, "fly --max-frames 1.5", "--max-frames",
            "whole number from 1 to 1000000000 frames");
    cli_bad(tmp, "fly --seed 2.5", "--seed", "whole number from 0 to 9007199254740992");
    cli_bad(tmp, "fly --volume 150", "--volume", "0 to 100");
    cli_bad(tmp, "fly --screenshot shot.jpg", "--screenshot", ".png");
    cli_bad(tmp, "fly --input script:/nonexistent.json", "/nonexistent.json", "cannot open");
    cli_bad(tmp, "fly scenarios/nonexistent.json", "nonexistent.json", "cannot open");
    /* A mapping that binds one of the window's own keys (R: fly again) to a control: the
     * devices would take it first and R would be lost. Refused before any window, naming the
     * file, the line, the field, the value and the reserved keys. */
    write_text(map, "{\"format\": \"autorot-input-mapping\", \"format_version\": 1,\n"
                    " \"keyboard\": {\"collective_down\": [\"PageDown\", \"R\"]}}\n");
    snprintf(args, sizeof args, "fly --mapping '%s' --logbook '%s/logbook.sqlite'", map, log);
    cli_bad(tmp, args, "badmap.json:2", "keyboard.collective_down[1]");
    cli_bad(tmp, args, "\"R\"", "Escape, P, Pause");
    free(r);
}

/* ---- The honest debrief -------------------------------------------------------------------- */

/* Starts "autorot ARGS" in the background from the source directory, its stdout and stderr into
 * tmp/TAG.out and tmp/TAG.err. */
static pid_t spawn(const char *tag, const char *args)
{
    const char *bin = getenv("AUTOROT_BIN"), *src = getenv("AUTOROT_SOURCE_DIR");
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "cd '%s' && exec '%s' %s >'%s/%s.out' 2>'%s/%s.err'", src ? src : ".",
             bin ? bin : "autorot", args, tmp, tag, tmp, tag);
    fflush(NULL);
    const pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(127);
    }
    return pid;
}

/* Waits for pid; its exit status (-1: no exit), stdout as JSON (NULL if it is not) and stderr. */
static int reap(pid_t pid, const char *tag, json_t **out, char **err)
{
    int st = 0;
    waitpid(pid, &st, 0);
    char path[400];
    snprintf(path, sizeof path, "%s/%s.out", tmp, tag);
    json_error_t je;
    *out = json_load_file(path, 0, &je);
    snprintf(path, sizeof path, "%s/%s.err", tmp, tag);
    *err = cli_read_file(path, NULL);
    if (!*err) *err = calloc(1, 1);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* The logbook's recording once complete (its end line written, first of the touchdown's
 * finish), copied to out while the window runs on into its debrief (the logbook stores it by its
 * hash when the debrief is done). Returns false if the window ended first. */
static bool complete_recording(const char *dir, pid_t window, const char *out)
{
    char rec[600];
    for (int i = 0; i < 6000; i++) { /* 10 minutes at most */
        rows rw = {0};
        if (logbook_recording(dir, rec, sizeof rec) == 1 && read_rows(rec, &rw) == 0 && rw.ended) {
            free_rows(&rw);
            char cmd[1400];
            snprintf(cmd, sizeof cmd, "cp '%s' '%s'", rec, out);
            if (system(cmd) == 0) return true;
            continue; /* stored by its hash meanwhile: found again under that name */
        }
        free_rows(&rw);
        if (waitpid(window, NULL, WNOHANG) == window) return false;
        struct timespec ts = {0, 100000000};
        nanosleep(&ts, NULL);
    }
    return false;
}

/* Equal JSON values, reals to the 10 significant digits the summary printed on stdout keeps (the
 * logbook's file keeps 12). */
static bool json_close(const json_t *a, const json_t *b)
{
    if (!a || !b) return a == b;
    if (json_is_number(a) && json_is_number(b)) {
        const double x = json_number_value(a), y = json_number_value(b);
        return fabs(x - y) <= 1e-9 * fmax(fabs(x), fabs(y));
    }
    if (json_is_object(a) && json_is_object(b)) {
        if (json_object_size(a) != json_object_size(b)) return false;
        const char *k;
        const json_t *v;
        json_object_foreach((json_t *)a, k,
                            v) if (!json_close(v, json_object_get(b, k))) return false;
        return true;
    }
    if (json_is_array(a) && json_is_array(b)) {
        if (json_array_size(a) != json_array_size(b)) return false;
        for (size_t i = 0; i < json_array_size(a); i++)
            if (!json_close(json_array_get(a, i), json_array_get(b, i))) return false;
        return true;
    }
    return json_equal(a, b);
}

/* The keys the debrief's survivability comes from, as `autorot sim --live-ghost` says them. */
static const char *const replan_keys[] = {"telemetry_hash",
                                          "live_ghost_mode",
                                          "live_ghost_plans",
                                          "live_ghost_plans_ok",
                                          "live_ghost_plans_failed",
                                          "live_ghost_plans_too_short",
                                          "live_ghost_plans_bad_state",
                                          "live_ghost_iterations_max",
                                          "live_ghost_unknown_s",
                                          "live_ghost_unknown_spans",
                                          "live_ghost_unknown_spans_s",
                                          "e_star_first",
                                          "e_star_max",
                                          "e_star_last",
                                          "safe_landing_lost",
                                          "safe_landing_words",
                                          NULL};

/* Flies SCENARIO in the window (--clock steps: the flight is the same on any machine; the
 * in-flight gauge on its own thread as the real clock's, AUTOROT_FLY_TEST_ASYNC_GAUGE) into
 * its debrief, flies its recording with `autorot sim --live-ghost` meanwhile, and checks that
 * the debrief's words (the line the debrief screen shows, on stderr), the summary printed and
 * the logbook's entry say exactly what sim says, and never "throughout" when a re-plan failed.
 * Returns the window's summary (the caller frees it) for the case's own checks. */
static json_t *debrief_against_sim(const char *tag, const char *scenario, const char *input,
                                   int frames, json_t **sim_out)
{
    char log[400], args[2000], rec[600];
    fresh_dir(log, sizeof log, tag);
    snprintf(rec, sizeof rec, "%s/%s.csv", tmp, tag);
    snprintf(args, sizeof args,
             "fly %s --no-briefing --input %s --clock steps --logbook '%s/logbook.sqlite' "
             "--max-frames %d --size 320x180 --mute",
             scenario, input, log, frames);
    setenv("AUTOROT_FLY_TEST_ASYNC_GAUGE", "1", 1);
    const pid_t window = spawn(tag, args);
    unsetenv("AUTOROT_FLY_TEST_ASYNC_GAUGE");
    const bool have = complete_recording(log, window, rec);
    CHECK_MSG(have, "%s: no complete recording in %s", tag, log);
    /* The reference, while the window re-plans the same recording in its debrief. */
    char stag[64];
    snprintf(stag, sizeof stag, "%s-sim", tag);
    snprintf(args, sizeof args, "sim %s --pilot 'recorded:%s' --live-ghost", scenario, rec);
    const pid_t sim = have ? spawn(stag, args) : -1;
    json_t *w = NULL, *sj = NULL;
    char *werr = NULL, *serr = NULL;
    const int wrc = reap(window, tag, &w, &werr);
    const int src = have ? reap(sim, stag, &sj, &serr) : -1;
    CHECK_MSG(wrc == 0, "%s: the window exited %d: %s", tag, wrc, werr);
    CHECK_MSG(src == 0 && sj, "%s: sim exited %d: %s", tag, src, serr ? serr : "");
    *sim_out = sj;
    /* The logbook's entry: the flight's summary as the logbook keeps it. */
    snprintf(args, sizeof args, "logbook show 1 --json --no-remake --logbook '%s/logbook.sqlite'",
             log);
    cli_result *lr = malloc(sizeof *lr);
    json_t *shown = have ? fly_json(args, 0, lr) : NULL;
    free(lr);
    json_t *lb = json_incref(json_object_get(shown, "summary"));
    json_decref(shown);
    CHECK_MSG(lb != NULL, "%s: the logbook's entry", tag);
    if (w && sj && lb) {
        CHECK_STR(str(w, "last_screen"), "debrief");
        CHECK_STR(str(lb, "safe_landing_replan"), "done");
        CHECK(json_is_true(json_object_get(lb, "safe_landing_replan_same_flight")));
        for (int i = 0; replan_keys[i]; i++) {
            const json_t *a = json_object_get(sj, replan_keys[i]);
            CHECK_MSG(a && json_equal(a, json_object_get(w, replan_keys[i])),
                      "%s: the summary's %s is not sim's", tag, replan_keys[i]);
            CHECK_MSG(a && json_close(a, json_object_get(lb, replan_keys[i])),
                      "%s: the logbook's %s is not sim's", tag, replan_keys[i]);
        }
        const char *words = str(sj, "safe_landing_words");
        char line[900];
        snprintf(line, sizeof line, "autorot fly: the live ghost: %s\n", words);
        CHECK_MSG(strstr(werr, line) != NULL, "%s: the debrief's words are not sim's: %s", tag,
                  werr);
        if (num(sj, "live_ghost_plans_failed") > 0 || num(sj, "live_ghost_plans_bad_state") > 0)
            CHECK_MSG(!strstr(words, "throughout"), "%s: %s", tag, words);
        /* The in-flight gauge's figures beside them, under their own key. */
        CHECK_STR(
            json_string_value(json_object_get(json_object_get(w, "gauge"), "live_ghost_mode")),
            "async");
        printf("     %s: %s\n", tag, words);
    }
    json_decref(lb);
    free(werr);
    free(serr);
    return w;
}

/* The dive of the report (tests/fly/dive-400ft.json): collective full down at the failure, the
 * cyclic forward, a crash nose-over at 7.96 s (the session stops there: frame 598 with the
 * verdict's 2 s). Its pitch (past -60 deg), its sink and the rotor it unloads are outside the
 * landing problem's limits; the gauge's elastic form plans them, so every re-plan answers (none
 * failed, the gauge never unknown) and the debrief names the moment the safe landing was lost
 * (sim: 3.4 s after the failure, at 302 ft), more than 2 s before the impact (5.96 s). */
TEST(dive_debrief_names_the_loss_before_the_impact)
{
    json_t *sj = NULL;
    json_t *w = debrief_against_sim("dive", "scenarios/default.json",
                                    "'script:tests/fly/dive-400ft.json'", 700, &sj);
    if (w && sj) {
        CHECK_STR(str(w, "verdict"), "crash");
        CHECK(num(sj, "live_ghost_plans_failed") == 0 &&
              num(sj, "live_ghost_plans_bad_state") == 0);
        CHECK(num(sj, "live_ghost_unknown_s") == 0);
        const json_t *lost = json_object_get(w, "safe_landing_lost");
        CHECK(json_is_object(lost));
        const double t_lost = json_number_value(json_object_get(lost, "time_since_failure_s"));
        const double impact = num(sj, "end_time_s") - num(sj, "failure_time_s");
        CHECK_MSG(t_lost > 0.0 && t_lost < impact - 2.0, "lost at %.2f s, the impact at %.2f s",
                  t_lost, impact);
        CHECK(strstr(str(w, "safe_landing_words"), "safe landing lost") ==
              str(w, "safe_landing_words"));
    }
    json_decref(w);
    json_decref(sj);
}

/* A held collective from the 600 ft hover (no key pressed: the lever stays at the hover's
 * trim): the rotor decays, a crash 11.6 s after the failure at 1 s (the session's end 4 s later,
 * the verdict's 2 s: frame 1054). sim says the safe landing was lost 7.0 s after the failure at
 * 336 ft; the debrief says so to the step, before the impact. */
TEST(held_collective_from_600ft_debrief_names_the_loss)
{
    json_t *sj = NULL;
    json_t *w =
        debrief_against_sim("hover600", "scenarios/hover-600ft.json", "keyboard", 1080, &sj);
    if (w && sj) {
        CHECK_STR(str(w, "verdict"), "crash");
        const json_t *lost = json_object_get(w, "safe_landing_lost");
        CHECK(json_is_object(lost));
        const double t_lost = json_number_value(json_object_get(lost, "time_since_failure_s"));
        CHECK(t_lost > 0.0 && t_lost < num(w, "time_s")); /* before the impact */
        CHECK(strstr(str(w, "safe_landing_words"), "safe landing lost") != NULL);
    }
    json_decref(w);
    json_decref(sj);
}

/* A scenario of the directory that does not load, reached with N: bad input, exit 2, with its
 * file and line; the flight before it is in the logbook. */
TEST(a_broken_scenario_in_the_list_exits_2)
{
    char dir[400], log[400], path[700], args[2000], script[400];
    fresh_dir(dir, sizeof dir, "list");
    fresh_dir(log, sizeof log, "log-list");
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    snprintf(args, sizeof args,
             "mkdir -p '%s/helicopters' && cp '%s/scenarios/helicopters/s58.json' "
             "'%s/helicopters/' && cp '%s/scenarios/default.json' '%s/a.json'",
             dir, src ? src : ".", dir, src ? src : ".", dir);
    CHECK(system(args) == 0);
    snprintf(path, sizeof path, "%s/b.json", dir);
    write_text(path, "{\"format\": \"autorot-scenario\", \"format_version\": 1,\n"
                     " \"helicopter\": \"helicopters/s58.json\",\n \"initial\": 7}\n");
    snprintf(script, sizeof script, "%s/next.json", tmp);
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"none\"},\n"
                       " \"events\": [{\"t_s\": 0.5, \"key\": \"N\"}]}\n");
    snprintf(args, sizeof args,
             "fly '%s/a.json' --no-briefing --input 'script:%s' --clock steps --logbook "
             "'%s/logbook.sqlite' --max-frames 120 --size 320x180 --no-ghost --no-live-ghost",
             dir, script, log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 2, r);
    CHECK_MSG(strstr(r->err, "b.json:1: field 'name'") != NULL, "%s", r->err);
    if (j) CHECK(num(j, "flights") == 1); /* the flight of a.json, abandoned by N */
    json_decref(j);
    free(r);
}

/* The debrief figures cannot be written (a file stands where the logbook's figures folder goes,
 * figures/ beside logbook.sqlite): the window says so, the summary names no figure and says why,
 * and the exit status is 1. */
TEST(a_debrief_figure_that_cannot_be_written_is_said)
{
    char log[400], args[2000], path[600];
    fresh_dir(log, sizeof log, "log-nofig");
    snprintf(path, sizeof path, "%s/figures", log);
    write_text(path, "not a folder\n");
    /* A held collective from 30 ft: a crash 2.9 s after the failure at 1 s, the session's 4 s
     * after it, the verdict's 2 s (no re-plan: the figure is the point). */
    snprintf(args, sizeof args,
             "fly scenarios/hover-30ft.json --no-briefing --input keyboard --clock steps "
             "--logbook '%s/logbook.sqlite' --max-frames 560 --size 320x180 --no-ghost "
             "--no-live-ghost --mute",
             log);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 1, r);
    CHECK_MSG(strstr(r->err, "the debrief figure") && strstr(r->err, "Not a directory"), "%s",
              r->err);
    CHECK_MSG(strstr(r->err, "the flare figure") != NULL, "%s", r->err);
    if (j) {
        CHECK_STR(str(j, "verdict"), "crash");
        CHECK(json_is_null(json_object_get(j, "debrief")));
        CHECK(json_is_null(json_object_get(j, "debrief_flare")));
        CHECK(strstr(str(j, "debrief_error"), "cannot write") != NULL);
        CHECK_STR(str(j, "last_screen"), "debrief");
    }
    json_decref(j);
    free(r);
}

/* The window answers while the ghost is solved: a solve made to take a minute (the test hook
 * AUTOROT_FLY_TEST_SLOW_SOLVE_S), Escape pressed 1 s in (the real clock) quits at once. Every
 * event poll of the solving screen came within 100 ms of the last (a key pressed then is seen
 * within it), and the run ends seconds after the Escape, not a minute. */
TEST(the_window_answers_while_the_ghost_solves)
{
    char log[400], args[2000], script[400];
    fresh_dir(log, sizeof log, "log-solving");
    snprintf(script, sizeof script, "%s/escape.json", tmp);
    write_text(script, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
                       " \"device\": {\"kind\": \"none\"},\n"
                       " \"events\": [{\"t_s\": 1.0, \"key\": \"Escape\"}]}\n");
    snprintf(args, sizeof args,
             "fly scenarios/default.json --no-briefing --input 'script:%s' --clock real "
             "--logbook '%s/logbook.sqlite' --size 320x180 --mute",
             script, log);
    setenv("AUTOROT_FLY_TEST_SLOW_SOLVE_S", "60", 1);
    cli_result *r = malloc(sizeof *r);
    json_t *j = fly_json(args, 0, r);
    unsetenv("AUTOROT_FLY_TEST_SLOW_SOLVE_S");
    if (j) {
        printf("     %.0f solving frames, p50 %.2f ms, p99 %.2f ms, longest poll gap %.1f ms, "
               "quit after %.2f s\n",
               num(j, "solving_frames"), num(j, "solving_frame_time_p50_ms"),
               num(j, "solving_frame_time_p99_ms"), num(j, "solving_poll_gap_max_ms"),
               num(j, "wall_time_s"));
        CHECK_STR(str(j, "last_screen"), "solving");
        CHECK(num(j, "flights") == 0);
        CHECK(num(j, "solving_frames") >= 10); /* 1 s at the display's 60 Hz, loaded: fewer */
        CHECK(num(j, "solving_poll_gap_max_ms") < 100.0);
        /* The window's start, 1 s of solving screen, the quit: far from the minute's solve. */
        CHECK(num(j, "wall_time_s") < 15.0);
    }
    json_decref(j);
    free(r);
}

/* ---- A lesson ------------------------------------------------------------------------------ */

/* The JSON text of a grade as lesson_grade_dumps writes it (compact, in order, 10 digits). */
static char *grade_text(const json_t *g)
{
    return json_dumps(g, JSON_COMPACT | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(10));
}

/* straight-in flown in the window through its briefing (Enter at 0.5 s: the flight's first
 * 1/60 s is frame 30's), by the flight-test pilot's controls on the virtual stick, one second
 * late: the pilot's own 0.5 s and its lowering put the entry 1.0 s after the flight-test
 * pilot's 0.64 s, past the standard's 1.5 s, so that the HUD calls the late entry (a warning:
 * the chime). The controls come from `autorot grade --pilot flight-test --logbook`, which
 * records them; flown open loop a second late they meet another flight than theirs (it ends in
 * a crash): the test is the window's lesson, not the flying. Under SDL's disk driver the chime's first note (1568 Hz) is heard from the
 * block the window handed it in. Then the verdict's 2 s and the graded debrief; the summary's
 * "lesson" is byte for byte what `autorot grade --pilot recorded:` gives the window's
 * recording, and the logbook has the flight's grade rows and its progress. */
TEST(a_lesson_from_the_briefing_to_the_graded_debrief)
{
    char ref[400], log[400], rec[600], script[400], raw[400], args[2400];
    fresh_dir(ref, sizeof ref, "lesson-ref");
    fresh_dir(log, sizeof log, "lesson-log");
    snprintf(args, sizeof args,
             "grade straight-in --pilot flight-test --logbook='%s/logbook.sqlite' --trainee "
             "reference -o '%s/grade.json'",
             ref, ref);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "%s", r->err);
    CHECK(logbook_recording(ref, rec, sizeof rec) == 1);
    rows ft;
    CHECK(read_rows(rec, &ft) == 0 && ft.n > 25000);
    snprintf(script, sizeof script, "%s/lesson-script.json", tmp);
    FILE *f = fopen(script, "w");
    CHECK(f != NULL);
    if (!f || ft.n == 0) {
        free(r);
        return;
    }
    /* Flight time t at frame k >= 30: (k - 29)/60 at its end, (k - 30)/60 at its start. */
    const double late_s = 1.0, fail_s = 3.0;
    fprintf(f, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
               " \"device\": {\"kind\": \"joystick\", \"axes\": 4, \"buttons\": 4},\n"
               " \"events\": [{\"t_s\": 0.5, \"key\": \"Return\"}");
#define AXC(k) (2.0 * (ft.coll[k] - COLL_MIN) / (COLL_MAX - COLL_MIN) - 1.0)
#define AXY(k) (2.0 * (ft.cyc[k] - CYC_MIN) / (CYC_MAX - CYC_MIN) - 1.0)
    /* Off the trim at the flight's second frame (the device takes the controls over once it
     * moves onto them), then the controls. */
    fprintf(f, ",\n  {\"t_s\": %.9f, \"axis\": 2, \"value\": %.6f}", 31.0 / 60.0, AXC(0) - 0.2);
    fprintf(f, ",\n  {\"t_s\": %.9f, \"axis\": 1, \"value\": %.6f}", 31.0 / 60.0, AXY(0) - 0.2);
    long frames = 0;
    for (long k = 32;; k++) {
        const double t = (double)(k - 30) / 60.0;
        const double t_ft = t < fail_s ? t : (t < fail_s + late_s ? fail_s : t - late_s);
        const long step = (long)(t_ft * 1000.0 + 1e-9);
        if (step >= ft.n) break;
        fprintf(f, ",\n  {\"t_s\": %.9f, \"axis\": 2, \"value\": %.6f}", k / 60.0, AXC(step));
        fprintf(f, ",\n  {\"t_s\": %.9f, \"axis\": 1, \"value\": %.6f}", k / 60.0, AXY(step));
        frames = k;
    }
#undef AXC
#undef AXY
    fprintf(f, "]}\n");
    fclose(f);
    free_rows(&ft);
    /* The briefing, the flight (the session ends at the touchdown or the flight-test pilot's
     * last step, whichever first), the verdict's 120 frames, the debrief's first frames. */
    snprintf(raw, sizeof raw, "%s/lesson.raw", tmp);
    setenv("SDL_AUDIODRIVER", "disk", 1);
    setenv("SDL_DISKAUDIOFILE", raw, 1);
    snprintf(args, sizeof args,
             "fly --lesson straight-in --input 'script:%s' --mapping '%s' --clock steps "
             "--logbook '%s/logbook.sqlite' --trainee ann --max-frames %ld --size 320x180 "
             "--no-ghost --no-live-ghost",
             script, mapping_linear, log, frames + 60 + 120 + 20);
    json_t *j = fly_json(args, 0, r);
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    unsetenv("SDL_DISKAUDIOFILE");
    const json_t *g = json_object_get(j, "lesson");
    CHECK_MSG(json_is_object(g), "no lesson in the summary: %s", r->err);
    if (!j || !json_is_object(g)) {
        json_decref(j);
        free(r);
        return;
    }
    CHECK_STR(str(j, "last_screen"), "debrief");
    CHECK_STR(str(j, "lesson_grading"), "done");
    CHECK(json_is_true(json_object_get(j, "complete")));
    CHECK_STR(str(g, "lesson"), "straight-in");
    /* The late entry: measured 1.0 s after the flight-test pilot's, missed; called on the HUD
     * with its chime. */
    const json_t *entry = json_array_get(json_object_get(g, "standards"), 0);
    CHECK_STR(str(entry, "name"), "entry");
    CHECK_NEAR(num(entry, "measured"), 0.635 + late_s, 0.03); /* two frames */
    CHECK(json_is_false(json_object_get(entry, "met")));
    CHECK(num(j, "callouts_called") >= 1 && num(j, "callout_chimes") >= 1);
    CHECK(num(json_object_get(j, "notice_frames"), "callouts") >= 60);
    printf("     grade %.0f (%s), verdict %s; %.0f callouts, %.0f chimes\n", num(g, "grade"),
           str(g, "grade_words"), str(j, "verdict"), num(j, "callouts_called"),
           num(j, "callout_chimes"));
    /* The chime under the disk driver: its first note in the 100 ms after the block that
     * started it (within one 512-frame buffer), 20 dB over that band before it. */
    const json_t *a = audio_of(j);
    CHECK_STR(str(a, "device"), "disk");
    CHECK(num(a, "chimes") == num(j, "callout_chimes"));
    const double cf = num(a, "first_chime_frame"), fs = num(a, "sample_rate_hz");
    size_t n = 0;
    bool same = false;
    float *x = read_disk_audio(raw, 2, &n, &same);
    CHECK(x != NULL);
    if (x && cf > 0.5 * fs && cf + 512 + 0.1 * fs < (double)n) {
        const size_t w = (size_t)(0.1 * fs);
        const double on = tk_tone(x + (size_t)cf + 512, w, fs, 1568.0);
        const double off = tk_tone(x + (size_t)(cf - 0.35 * fs), w, fs, 1568.0);
        printf("     chime at 1568 Hz: %.4f, the 100 ms before it a quarter second: %.5f\n", on,
               off);
        CHECK(on > 0.05 && on > 10.0 * off);
    } else {
        CHECK_MSG(false, "the chime at frame %.0f of %zu: its window does not fit", cf, n);
    }
    free(x);
    /* The grade of the window's recording headless: the same bytes. */
    char rec2[600];
    CHECK(logbook_recording(log, rec2, sizeof rec2) == 1);
    snprintf(args, sizeof args, "grade straight-in --pilot 'recorded:%s'", rec2);
    cli_result *h = malloc(sizeof *h);
    json_t *hj = fly_json(args, 0, h);
    json_t *p = json_deep_copy(json_array_get(json_object_get(hj, "pilots"), 0));
    if (p) {
        json_object_del(p, "pilot");
        json_object_del(p, "run");
    }
    char *ta = grade_text(g), *tb = p ? grade_text(p) : NULL;
    CHECK_MSG(ta && tb && !strcmp(ta, tb), "window:\n%s\nautorot grade:\n%s", ta, tb);
    free(ta);
    free(tb);
    json_decref(p);
    json_decref(hj);
    /* The logbook: the flight with its lesson, grade and one row a standard; progress. */
    snprintf(args, sizeof args, "logbook show 1 --json --no-remake --logbook '%s/logbook.sqlite'",
             log);
    json_t *shown = fly_json(args, 0, h);
    const json_t *flight = json_object_get(shown, "flight");
    CHECK_STR(str(flight, "lesson"), "straight-in");
    CHECK_STR(str(flight, "trainee"), "ann");
    const json_t *grades = json_object_get(shown, "grades");
    CHECK_MSG(json_array_size(grades) == json_array_size(json_object_get(g, "standards")),
              "%zu grade rows", json_array_size(grades));
    json_decref(shown);
    snprintf(args, sizeof args, "logbook progress --json --logbook '%s/logbook.sqlite'", log);
    json_t *pr = fly_json(args, 0, h);
    const json_t *l0 = json_array_get(json_object_get(pr, "lessons"), 0);
    CHECK_STR(str(l0, "lesson"), "straight-in");
    CHECK(num(l0, "attempts") == 1);
    json_decref(pr);
    json_decref(j);
    free(h);
    free(r);
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv); /* ctest runs the file as two entries side by side */
    snprintf(tmp, sizeof tmp, "/tmp/autorot-fly-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    /* What several cases fly: the flight-test pilot's controls as a joystick script, and the
     * linear mapping it is written for. */
    make_flight_test_script();
    snprintf(mapping_linear, sizeof mapping_linear, "%s/linear.json", tmp);
    write_mapping(mapping_linear, 0.0, false);
    RUN(joystick_flies_the_default_scenario_end_to_end);
    RUN(window_screenshot_matches_its_golden);
    RUN(unknown_until_moved_then_picked_up_and_the_idle_dead_zone);
    RUN(inverted_lever);
    RUN(unplugged_in_flight_and_plugged_back);
    RUN(gamepad_through_the_game_controller_api);
    RUN(keyboard_fallback);
    RUN(input_device_fallback_is_said);
    RUN(the_hv_diagram_is_computed_in_the_background);
    RUN(live_sound_under_the_disk_driver);
    RUN(mute_is_silence_and_the_volume_keys);
    RUN(no_audio_device_flies_silently_and_says_so_once);
    RUN(calibration_writes_its_file);
    RUN(real_clock_keeps_wall_time);
    RUN(slow_frames_slow_the_flight_down);
    RUN(killed_window_leaves_a_partial_recording);
    RUN(full_disk_in_flight);
    RUN(no_display_and_bad_input);
    RUN(dive_debrief_names_the_loss_before_the_impact);
    RUN(held_collective_from_600ft_debrief_names_the_loss);
    RUN(a_broken_scenario_in_the_list_exits_2);
    RUN(a_debrief_figure_that_cannot_be_written_is_said);
    RUN(the_window_answers_while_the_ghost_solves);
    RUN(a_lesson_from_the_briefing_to_the_graded_debrief);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd)) return 1;
    return TESTKIT_DONE();
}
