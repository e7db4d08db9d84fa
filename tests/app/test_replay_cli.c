/* test_replay_cli.c: the command-line contract of recordings and of autorot replay: a recorded
 * run flown again gives the same telemetry hash bit for bit; bad recordings are named by file,
 * line and field with exit status 2; the replay writes frames of the asked size that are not
 * blank, identical on a second run, with DIR/telemetry.csv and DIR/summary.json; the optimal
 * pilot lands the default scenario and a 500 ft, 60 kt failure inside the limits (one
 * optimizer solve each); --audio writes the soundtrack as long as the frames; bad options exit
 * 2 with the option, value and range. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, before any system header */
#include "testkit.h"

#include "cli_run.h"

#include <jansson.h>
#include <math.h>
#include <sys/stat.h>

#include "render/png_io.h"

static char tmp[256];

static json_t *run_json(const char *args, int status, char *err, size_t err_size)
{
    return cli_run_json(tmp, args, status, err, err_size);
}

static const char *str(const json_t *j, const char *key)
{
    const char *s = json_string_value(json_object_get(j, key));
    CHECK_MSG(s != NULL, "key %s missing or not a string", key);
    return s ? s : "";
}

static double num(const json_t *j, const char *key)
{
    const json_t *v = json_object_get(j, key);
    CHECK_MSG(json_is_number(v), "key %s missing or not a number", key);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

/* Writes text to tmp/name and returns the path (static buffer per call site). */
static void write_file(const char *path, const char *text, size_t n)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f) return;
    fwrite(text, 1, n, f);
    fclose(f);
}

static json_t *load_json(const char *path)
{
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    CHECK_MSG(j != NULL, "%s: %s", path, je.text);
    return j;
}

/* ---- Recordings ---------------------------------------------------------------------------- */

static char rec_path[300];

TEST(record_and_replay_bit_for_bit)
{
    char args[1024], t1[300], t2[300];
    snprintf(rec_path, sizeof rec_path, "%s/ft.csv", tmp);
    snprintf(t1, sizeof t1, "%s/t1.csv", tmp);
    snprintf(t2, sizeof t2, "%s/t2.csv", tmp);
    json_t *plain = run_json("sim scenarios/default.json --pilot flight-test", 0, NULL, 0);
    snprintf(args, sizeof args,
             "sim scenarios/default.json --pilot flight-test --record '%s' --telemetry '%s'",
             rec_path, t1);
    json_t *rec = run_json(args, 0, NULL, 0);
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot 'recorded:%s' --telemetry '%s'",
             rec_path, t2);
    json_t *rep = run_json(args, 0, NULL, 0);
    if (plain && rec && rep) {
        /* Recording does not change the flight, and the replay is the same flight. */
        CHECK_STR(str(rec, "telemetry_hash"), str(plain, "telemetry_hash"));
        CHECK_STR(str(rep, "telemetry_hash"), str(rec, "telemetry_hash"));
        CHECK_STR(str(rep, "pilot"), "recorded");
        CHECK_STR(str(rep, "verdict"), str(rec, "verdict"));
        CHECK(num(rep, "steps") == num(rec, "steps"));
    }
    size_t n1 = 0, n2 = 0;
    char *a = cli_read_file(t1, &n1), *b = cli_read_file(t2, &n2);
    CHECK(a && b && n1 == n2 && n1 > 100000 && memcmp(a, b, n1) == 0);
    free(a);
    free(b);
    /* The file: the header, one row per step from 0, the failure marked once at 2.0 s. */
    size_t n = 0;
    char *r = cli_read_file(rec_path, &n);
    CHECK(r != NULL);
    if (r) {
        static const char head[] = "# autorot-recording format_version 3\n# scenario_hash ";
        CHECK(strncmp(r, head, sizeof head - 1) == 0);
        CHECK(strstr(r, "\n# aero modified\n# failure_source scenario\n"
                        "step,collective_rad,cyclic_rad,throttle,failure\n0,") != NULL);
        char end[64];
        snprintf(end, sizeof end, "\n# end %d steps\n", rec ? (int)num(rec, "steps") : -1);
        CHECK(strstr(r, end) != NULL && strstr(r, end)[strlen(end)] == '\0');
        int lines = 0, failures = 0;
        for (const char *p = r; *p; p++) {
            if (*p != '\n') continue;
            lines++;
            if (p > r + 2 && p[-1] == '1' && p[-2] == ',') failures++;
        }
        CHECK(rec && lines == 8 + (int)num(rec, "steps")); /* 7 header lines and the end */
        CHECK(failures == 1);
        CHECK(strstr(r, "\n2000,") != NULL && strstr(strstr(r, "\n2000,"), ",1\n") != NULL);
        free(r);
    }
    json_decref(plain);
    json_decref(rec);
    json_decref(rep);
}

/* Writes a copy of the recording with line `line` (1-based) replaced (or, with repl NULL, the
 * file cut before it). */
static void mutate(const char *out, int line, const char *repl)
{
    size_t n = 0;
    char *r = cli_read_file(rec_path, &n);
    CHECK(r != NULL);
    if (!r) return;
    FILE *f = fopen(out, "wb");
    CHECK(f != NULL);
    int ln = 1;
    const char *p = r;
    while (*p && f) {
        const char *e = strchr(p, '\n');
        const size_t len = e ? (size_t)(e - p + 1) : strlen(p);
        if (ln == line) {
            if (!repl) break;
            fputs(repl, f);
        } else {
            fwrite(p, 1, len, f);
        }
        p += len;
        ln++;
    }
    if (f) fclose(f);
    free(r);
}

TEST(bad_recordings)
{
    if (!rec_path[0]) return;
    struct {
        const char *name;
        int line;
        const char *repl;
        const char *where, *what;
    } cases[] = {
        {"fmt.csv", 1, "# some-other-format format_version 1\n", "fmt.csv:1", "'format'"},
        {"ver.csv", 1, "# autorot-recording format_version 4\n", "ver.csv:1", "format_version"},
        {"hash.csv", 2, "# scenario_hash 0123456789abcdef\n", "hash.csv:2", "scenario_hash"},
        {"step.csv", 4, "# physics_step_s 0.002\n", "step.csv:4", "physics_step_s"},
        {"aero.csv", 5, "# aero fancy\n", "aero.csv:5", "'aero'"},
        {"aero2.csv", 5, "# aero simple\n", "aero2.csv:5", "--aero simple"},
        {"src.csv", 6, "# failure_source wind\n", "src.csv:6", "failure_source"},
        {"cols.csv", 7, "step,collective,cyclic,throttle,failure\n", "cols.csv:7", "columns"},
        {"mono.csv", 109, "100,0.14,-0.03,1,0\n", "mono.csv:109", "'step' = 100"},
        {"gap.csv", 109, "103,0.14,-0.03,1,0\n", "gap.csv:109", "'step' = 103"},
        {"nan.csv", 110, "102,nan,-0.03,1,0\n", "nan.csv:110", "collective_rad"},
        {"inf.csv", 110, "102,0.14,inf,1,0\n", "inf.csv:110", "cyclic_rad"},
        {"rig.csv", 111, "103,0.5,-0.03,1,0\n", "rig.csv:111", "rigging"},
        {"cyc.csv", 111, "103,0.14,-0.5,1,0\n", "cyc.csv:111", "cyclic_rad"},
        /* The failure row moved (to step 104, or off the scenario's step 2000). */
        {"fail2.csv", 112, "104,0.14,-0.03,1,1\n", "fail2.csv:112", "scenario fails it at 2.000 s"},
        {"nofail.csv", 2008, "2000,0.14,-0.03,1,0\n", "nofail.csv:2008", "recording does not"},
        {"flag.csv", 112, "104,0.14,-0.03,1,2\n", "flag.csv:112", "'failure' = 2"},
        {"fields.csv", 112, "104,0.14,-0.03,1\n", "fields.csv:112", "fields"},
        {"thr.csv", 112, "104,0.14,-0.03,1.5,0\n", "thr.csv:112", "'throttle' = 1.5"},
        {"thrn.csv", 112, "104,0.14,-0.03,nan,0\n", "thrn.csv:112", "throttle"},
        {"empty.csv", 8, NULL, "empty.csv:8", "too short"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char path[400], args[600];
        snprintf(path, sizeof path, "%s/%s", tmp, cases[i].name);
        mutate(path, cases[i].line, cases[i].repl);
        snprintf(args, sizeof args, "sim scenarios/default.json --pilot 'recorded:%s'", path);
        cli_bad(tmp, args, cases[i].where, cases[i].what);
    }
    /* Another scenario's recording, or one asked to fly with other aerodynamics. */
    char args[1000];
    snprintf(args, sizeof args, "sim scenarios/default.json --aero simple --pilot 'recorded:%s'",
             rec_path);
    cli_bad(tmp, args, "ft.csv:5: field 'aero' = modified", "replay it with --aero modified");
    /* An end line that does not count the rows, rows after it, a complete recording too short
     * for its run (a lying end line): refused. */
    {
        char path[400];
        snprintf(path, sizeof path, "%s/cut.csv", tmp);
        mutate(path, 3008, NULL); /* 3000 rows, no end line: a partial recording */
        char *cut = cli_read_file(path, NULL);
        CHECK(cut != NULL);
        const char *tails[][3] = {
            {"endn.csv", "# end 5 steps\n", "the end line counts 5 steps"},
            {"after.csv", "# end 3000 steps\n3000,0.14,-0.03,1,0\n", "goes on after its end"},
            {"short.csv", "# end 3000 steps\n", "too short"},
        };
        for (int i = 0; i < 3 && cut; i++) {
            char p2[400], a2[600];
            snprintf(p2, sizeof p2, "%s/%s", tmp, tails[i][0]);
            FILE *f = fopen(p2, "wb");
            CHECK(f != NULL);
            if (!f) continue;
            fputs(cut, f);
            fputs(tails[i][1], f);
            fclose(f);
            snprintf(a2, sizeof a2, "sim scenarios/default.json --pilot 'recorded:%s'", p2);
            cli_bad(tmp, a2, tails[i][0], tails[i][2]);
        }
        free(cut);
        /* The partial recording flies what it holds and says so. */
        snprintf(args, sizeof args, "sim scenarios/default.json --pilot 'recorded:%s'", path);
        json_t *part = run_json(args, 0, NULL, 0);
        if (part) {
            CHECK(json_is_true(json_object_get(part, "recording_partial")));
            CHECK(num(part, "steps") == 3000);
            CHECK_STR(str(part, "verdict"), "none");
        }
        json_decref(part);
        snprintf(args, sizeof args, "sim scenarios/default.json --pilot 'recorded:%s'", rec_path);
        json_t *whole = run_json(args, 0, NULL, 0);
        if (whole) CHECK(json_is_false(json_object_get(whole, "recording_partial")));
        json_decref(whole);
    }
    snprintf(args, sizeof args, "sim scenarios/level-60kt-500ft.json --pilot 'recorded:%s'",
             rec_path);
    cli_bad(tmp, args, "ft.csv:2", "another scenario");
    cli_bad(tmp, "sim scenarios/default.json --pilot recorded:", "--pilot", "recorded:FILE");
    cli_bad(tmp, "sim scenarios/default.json --pilot recorded:/nonexistent.csv", "/nonexistent.csv",
            "cannot open");
    /* The replay refuses them before it draws anything. */
    char path[300], dir[300];
    snprintf(path, sizeof path, "%s/short.csv", tmp);
    snprintf(dir, sizeof dir, "%s/badrec", tmp);
    snprintf(args, sizeof args, "replay scenarios/default.json --pilot 'recorded:%s' --frames '%s'",
             path, dir);
    cli_bad(tmp, args, "short.csv:3008", "too short");
    char frame[500];
    snprintf(frame, sizeof frame, "%s/frame_00000.png", dir);
    struct stat st;
    CHECK(stat(frame, &st) != 0);
}

/* ---- The replay ---------------------------------------------------------------------------- */

static int count_frames(const char *dir)
{
    int n = 0;
    for (;; n++) {
        char p[600];
        snprintf(p, sizeof p, "%s/frame_%05d.png", dir, n);
        struct stat st;
        if (stat(p, &st) != 0) break;
    }
    return n;
}

/* Runs the replay args, which write into dir; its summary.json (NULL after a failed check). */
static json_t *replay_summary(const char *args, const char *dir)
{
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    const int status = r->status;
    free(r);
    if (status != 0) return NULL;
    char p[600];
    snprintf(p, sizeof p, "%s/summary.json", dir);
    return load_json(p);
}

static char dir1[300], dir2[300];

TEST(replay_contract)
{
    char args[1200], hv_missing[300], stale[400];
    snprintf(dir1, sizeof dir1, "%s/frames1", tmp);
    snprintf(hv_missing, sizeof hv_missing, "%s/no-hv-yet.json", tmp);
    /* A frame left from a longer replay is removed. */
    mkdir(dir1, 0755);
    snprintf(stale, sizeof stale, "%s/frame_00016.png", dir1);
    write_file(stale, "x", 1);
    snprintf(args, sizeof args,
             "replay scenarios/default.json --pilot flight-test --no-ghost --frames '%s' "
             "--size 320x180 --from 3 --to 3.5 --hv '%s'",
             dir1, hv_missing);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    CHECK(strstr(r->err, "no-hv-yet.json does not exist yet") != NULL);
    CHECK(strstr(r->err, "frames/s") != NULL); /* progress, a plain line off a terminal */
    CHECK(r->out[0] == '\0');
    free(r);
    /* 3.0 to 3.5 s after the failure at 30 frames/s: 16 frames. */
    CHECK(count_frames(dir1) == 16);
    for (int k = 0; k < 16; k += 15) {
        char p[600], err[512];
        snprintf(p, sizeof p, "%s/frame_%05d.png", dir1, k);
        uint8_t *px = NULL;
        int w = 0, h = 0;
        const int rc = render_png_read(p, &px, &w, &h, err, sizeof err);
        CHECK_MSG(rc == 0, "%s", err);
        CHECK(w == 320 && h == 180);
        if (rc == 0) {
            /* Not blank: sky, ground, trees, a helicopter and the HUD give a luminance
             * variance in the hundreds; a flat image has 0. */
            double s = 0, s2 = 0;
            for (int i = 0; i < w * h; i++) {
                const uint8_t *q = px + 4 * i;
                const double l = 0.114 * q[0] + 0.587 * q[1] + 0.299 * q[2];
                s += l;
                s2 += l * l;
            }
            const double mean = s / (w * h), var = s2 / (w * h) - mean * mean;
            CHECK_MSG(var > 100.0, "frame %d: luminance variance %.1f", k, var);
        }
        free(px);
    }
    char p[600];
    snprintf(p, sizeof p, "%s/summary.json", dir1);
    json_t *j = load_json(p);
    if (j) {
        CHECK(num(j, "frames") == 16);
        CHECK(num(j, "fps") == 30);
        CHECK_STR(str(j, "size"), "320x180");
        CHECK_STR(str(j, "verdict"), "safe");
        CHECK(num(j, "fps_rendered") > 0);
        CHECK(num(j, "wall_time_s") > 0);
        CHECK_NEAR(num(j, "first_frame_time_since_failure_s"), 3.0, 1e-6);
        CHECK_NEAR(num(j, "last_frame_time_since_failure_s"), 3.5, 1e-6);
        /* The sim summary's touchdown figures, as `autorot sim` gives them. */
        CHECK(num(j, "touchdown_u_mps") > 0 && num(j, "touchdown_w_mps") < 2.4384);
        CHECK(isfinite(num(j, "touchdown_pitch_deg")) && num(j, "touchdown_rotor_rpm") > 0);
        CHECK(num(j, "time_s") > 15 && num(j, "time_s") < 30);
        CHECK(json_is_false(json_object_get(j, "ghost")));
        CHECK_STR(str(j, "ghost_status"), "off (--no-ghost)");
        CHECK(json_is_false(json_object_get(j, "hv_inset")));
        CHECK_STR(str(j, "telemetry"), "telemetry.csv");
        json_t *sim = run_json("sim scenarios/default.json --pilot flight-test", 0, NULL, 0);
        if (sim) CHECK_STR(str(j, "telemetry_hash"), str(sim, "telemetry_hash"));
        json_decref(sim);
        json_decref(j);
    }
    snprintf(p, sizeof p, "%s/telemetry.csv", dir1);
    size_t n = 0;
    char *t = cli_read_file(p, &n);
    CHECK(t && t[0] == '#' && n > 100000);
    free(t);
}

TEST(replay_identical_frames_on_a_second_run)
{
    if (!dir1[0]) return;
    char args[1200];
    snprintf(dir2, sizeof dir2, "%s/frames2", tmp);
    snprintf(args, sizeof args,
             "replay scenarios/default.json --pilot flight-test --no-ghost --frames '%s' "
             "--size 320x180 --from 3 --to 3.5 --hv '%s/no-hv-yet.json'",
             dir2, tmp);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    free(r);
    CHECK(count_frames(dir2) == 16);
    for (int k = 0; k < 16; k++) {
        char a[600], b[600];
        snprintf(a, sizeof a, "%s/frame_%05d.png", dir1, k);
        snprintf(b, sizeof b, "%s/frame_%05d.png", dir2, k);
        size_t na = 0, nb = 0;
        char *x = cli_read_file(a, &na), *y = cli_read_file(b, &nb);
        CHECK_MSG(x && y && na == nb && memcmp(x, y, na) == 0, "frame %d differs", k);
        free(x);
        free(y);
    }
}

TEST(replay_hv_inset)
{
    char hv[300], dir[300], args[1200];
    snprintf(hv, sizeof hv, "%s/hv.json", tmp);
    snprintf(dir, sizeof dir, "%s/frames_hv", tmp);
    static const char text[] =
        "{\"problem\": \"hv\", \"boundary\": [\n"
        " {\"speed_kt\": 0, \"height_ft\": 480, \"branch\": \"upper\"},\n"
        " {\"speed_kt\": 25, \"height_ft\": 410, \"branch\": \"upper\"},\n"
        " {\"speed_kt\": 41, \"height_ft\": 210, \"branch\": \"upper\"},\n"
        " {\"speed_kt\": 0, \"height_ft\": 25, \"branch\": \"lower\"},\n"
        " {\"speed_kt\": 30, \"height_ft\": 70, \"branch\": \"lower\"}\n]}\n";
    write_file(hv, text, sizeof text - 1);
    snprintf(args, sizeof args,
             "replay scenarios/default.json --no-ghost --frames '%s' --size 320x180 --from 3 "
             "--to 3 --hv '%s'",
             dir, hv);
    json_t *j = replay_summary(args, dir);
    if (j) {
        CHECK(json_is_true(json_object_get(j, "hv_inset")));
        CHECK(num(j, "hv_boundary_points") == 5); /* both ends on the hover axis already */
        CHECK(num(j, "frames") == 1);
        json_decref(j);
    }
    /* A bad file: its line and field. */
    static const char badtext[] = "{\"boundary\": [\n {\"speed_kt\": 0, \"height_ft\": 480},\n"
                                  " {\"speed_kt\": -5, \"height_ft\": 410},\n"
                                  " {\"speed_kt\": 41, \"height_ft\": 210}\n]}\n";
    write_file(hv, badtext, sizeof badtext - 1);
    cli_bad(tmp, args, "hv.json:3", "boundary[1].speed_kt");
}

TEST(replay_optimal_pilot_and_debrief)
{
    char dir[300], args[1200], err[8192];
    snprintf(dir, sizeof dir, "%s/frames_opt", tmp);
    snprintf(args, sizeof args,
             "replay scenarios/level-40kt-100ft.json --pilot optimal --frames '%s' --size 320x180 "
             "--from 3 --to 3.1 --debrief '%s/debrief.png' --camera chase",
             dir, dir);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    snprintf(err, sizeof err, "%s", r->err);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    free(r);
    char p[600];
    snprintf(p, sizeof p, "%s/summary.json", dir);
    json_t *j = load_json(p);
    if (j) {
        /* The optimal pilot lands inside the S-58's limits: the ellipse of 30 mph and 8 ft/s,
         * attitude inside -5..12 deg, rotor above 70 %, from the shipped failure with the
         * narrowest margin (next to the H-V knee; its ghost's E 0.79, the pilot's 0.99: the
         * flight is deterministic; the long glides, E 0.45, are bench_optimal_pilot's, since
         * each re-plans 200 times). */
        CHECK_STR(str(j, "pilot"), "optimal");
        CHECK_STR(str(j, "verdict"), "safe");
        CHECK(num(j, "touchdown_ellipse") < 1.0);
        CHECK(num(j, "touchdown_u_mps") < 13.4112 && num(j, "touchdown_w_mps") < 2.4384);
        CHECK(num(j, "touchdown_rotor_rpm") >= 0.73 * 239.0); /* 3 points above 70 % */
        CHECK(json_is_true(json_object_get(j, "ghost")));
        CHECK_STR(str(j, "ghost_status"), "success");
        CHECK(json_is_true(json_object_get(j, "ghost_rate_limited"))); /* no fallback needed */
        CHECK_STR(str(j, "camera"), "chase");
        CHECK(num(j, "frames") == 4);
        CHECK(num(j, "optimal_solve_s") > 0);
        /* --debrief: the flare keys. The live optimal pilot flies the newest plan, not the
         * ghost the debrief compares it with (the optimum from the failure): its plans, re-made
         * from its own state, pull a little earlier (measured: 66.2 ft against the ghost's
         * 63.6, 0.08 s earlier; from the default scenario's long glide 59.7 against 48.0 ft,
         * 0.34 s), so within 6 ft and 0.3 s of the ghost's. */
        const json_t *fl = json_object_get(j, "flare");
        const json_t *fp = json_object_get(fl, "pilot"), *fo = json_object_get(fl, "optimal");
        CHECK(json_is_object(fp) && json_is_object(fo));
        CHECK(json_is_string(json_object_get(json_object_get(fl, "difference"), "words")));
        CHECK(fabs(num(fp, "collective_flare_start_height_ft") -
                   num(fo, "collective_flare_start_height_ft")) < 6.0);
        CHECK(fabs(num(fp, "collective_flare_start_time_since_failure_s") -
                   num(fo, "collective_flare_start_time_since_failure_s")) < 0.3);
        CHECK(strstr(str(j, "debrief_flare"), "debrief-flare.png") != NULL);
        json_decref(j);
    }
    CHECK(strstr(err, "solving the optimal landing") != NULL);
    {
        char fp[600], e3[512];
        snprintf(fp, sizeof fp, "%s/debrief-flare.png", dir);
        uint8_t *fpx = NULL;
        int fw = 0, fh = 0;
        CHECK_MSG(render_png_read(fp, &fpx, &fw, &fh, e3, sizeof e3) == 0, "%s", e3);
        CHECK(fw == 1500 && fh > 800);
        free(fpx);
    }
    snprintf(p, sizeof p, "%s/debrief.png", dir);
    char e2[512];
    uint8_t *px = NULL;
    int w = 0, h = 0;
    CHECK_MSG(render_png_read(p, &px, &w, &h, e2, sizeof e2) == 0, "%s", e2);
    CHECK(w > 600 && h > 400);
    free(px);
}

TEST(replay_ghost_without_rate_limits)
{
    /* --no-rate-limits: the ghost of the paper's problem, and the summary says which. */
    char dir[300], args[1200];
    snprintf(dir, sizeof dir, "%s/frames_nrl", tmp);
    snprintf(args, sizeof args,
             "replay scenarios/default.json --pilot flight-test --no-rate-limits --frames '%s' "
             "--size 160x90 --from 3 --to 3.05 --no-hud",
             dir);
    json_t *j = replay_summary(args, dir);
    if (j) {
        CHECK_STR(str(j, "ghost_status"), "success");
        CHECK(json_is_false(json_object_get(j, "ghost_rate_limited")));
        /* The unlimited optimum lands softer than the rate-limited one (E 0.29 there). */
        CHECK(num(j, "optimal_touchdown_ellipse") < 0.27);
        json_decref(j);
    }
}

/* The optimal pilot inside the S-58's limits (the ellipse of 30 mph and 8 ft/s, attitude inside
 * -5..12 deg, rotor above 70 %) from a shipped failure whose ghost lands inside them. */
static void check_optimal_pilot_lands(const char *args)
{
    json_t *j = run_json(args, 0, NULL, 0);
    CHECK_MSG(j != NULL, "%s", args);
    if (!j) return;
    CHECK_MSG(strcmp(str(j, "verdict"), "safe") == 0, "%s: %s, E %.2f", args, str(j, "verdict"),
              num(j, "touchdown_ellipse"));
    CHECK(num(j, "touchdown_ellipse") < 1.0);
    CHECK(num(j, "touchdown_u_mps") < 13.4112 && num(j, "touchdown_w_mps") < 2.4384);
    CHECK(fabs(num(j, "touchdown_pitch_deg")) < 12.0);
    /* The live pilot (issue 12): the rotor 3 points above the 70 % touchdown minimum. */
    CHECK_MSG(num(j, "touchdown_rotor_rpm") >= 0.73 * 239.0, "%s: rotor %.1f %%", args,
              100.0 * num(j, "touchdown_rotor_rpm") / 239.0);
    json_decref(j);
}

TEST(sim_optimal_pilot_lands)
{
    /* level-40kt-100ft (the ghost's own E 0.79, the narrowest margin shipped) is
     * replay_optimal_pilot_and_debrief's and test_pilot_optimal_live's; the long glides
     * (level-60kt-500ft, 230 re-plans a flight) bench_optimal_pilot's. The ghost of the paper's
     * problem, whose cyclic flicks between its stops in the flare, then the live plans: */
    check_optimal_pilot_lands("sim scenarios/level-40kt-100ft.json --no-rate-limits");
}

/* The soundtrack: --audio writes a 16-bit 48 kHz stereo WAV exactly as long as the frames'
 * flight time (N frames at fps: N / fps s, to one sample period), starting at the first
 * frame's time, into an existing directory (the frames directory the replay makes is one); the
 * engine's firing note (4.5 x 11.72 x 239 / 60 =
 * 210 Hz) sounds before the failure and is gone after it. */
static double wav_tone(const int16_t *x, size_t n, size_t stride, double fs, double f)
{
    const double w = 2 * 3.14159265358979 * f / fs, c = 2 * cos(w);
    double s1 = 0, s2 = 0, sw = 0;
    for (size_t i = 0; i < n; i++) {
        const double win = 0.5 - 0.5 * cos(2 * 3.14159265358979 * (double)i / (double)(n - 1));
        sw += win;
        const double s0 = win * x[i * stride] / 32767.0 + c * s1 - s2;
        s2 = s1;
        s1 = s0;
    }
    return 2 * hypot(s1 - s2 * cos(w), s2 * sin(w)) / sw;
}

static uint32_t le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

TEST(replay_audio_as_long_as_the_frames)
{
    char args[1200], dir[300], wav[300];
    snprintf(dir, sizeof dir, "%s/frames-audio", tmp);
    snprintf(wav, sizeof wav, "%s/frames-audio/replay.wav", tmp);
    snprintf(args, sizeof args,
             "replay scenarios/default.json --pilot flight-test --no-ghost --no-hud --frames '%s' "
             "--size 64x64 --fps 24 --from -1 --to 1.5 --audio '%s'",
             dir, wav);
    json_t *j = replay_summary(args, dir);
    size_t n = 0;
    unsigned char *b = (unsigned char *)cli_read_file(wav, &n);
    CHECK(j && b && n > 44);
    if (j && b && n > 44) {
        const double frames = num(j, "frames"), fps = num(j, "fps");
        CHECK(frames == 61 && fps == 24); /* -1 to 1.5 s at 24 frames/s */
        CHECK(memcmp(b, "RIFF", 4) == 0 && memcmp(b + 8, "WAVEfmt ", 8) == 0);
        CHECK(b[20] == 1 && b[22] == 2 && le32(b + 24) == 48000 && b[34] == 16);
        const uint32_t data = le32(b + 40);
        CHECK(n == 44 + (size_t)data && le32(b + 4) == 36 + data);
        const double samples = data / 4.0;
        CHECK_NEAR(samples / 48000.0, frames / fps, 1.0 / 48000.0);
        CHECK(num(j, "audio_samples") == samples && num(j, "audio_sample_rate_hz") == 48000);
        CHECK_STR(str(j, "audio"), wav);
        /* The first frame shows 1 s of flight (the failure at 2 s, the frames from -1 s). */
        CHECK_NEAR(num(j, "audio_start_s"), 1.0, 1e-9);
        const int16_t *x = (const int16_t *)(b + 44);
        const size_t fs = 48000, len = fs / 2;
        const double before = wav_tone(x, len, 2, 48000, 210.1);             /* 1.0-1.5 s */
        const double after = wav_tone(x + 2 * 2 * fs, len, 2, 48000, 210.1); /* 3.0-3.5 s */
        printf("  engine 210 Hz: %.4f before the failure, %.4f after\n", before, after);
        CHECK(before > 0.01 && before > 5 * after);
    }
    free(b);
    json_decref(j);
}

TEST(replay_bad_input)
{
    char a[1200];
    const char *base = "replay scenarios/default.json";
    cli_bad(tmp, "replay", "missing scenario file", NULL);
    cli_bad(tmp, "replay scenarios/default.json", "--frames", "required");
    cli_bad(tmp, "replay scenarios/none.json --frames x", "scenarios/none.json", NULL);
#define BAD(opts, n1, n2)                                                                          \
    do {                                                                                           \
        snprintf(a, sizeof a, "%s --frames '%s/never' %s", base, tmp, opts);                       \
        cli_bad(tmp, a, n1, n2);                                                                   \
    } while (0)
    BAD("--fps 0", "--fps", "1 to 120 frames/s");
    BAD("--fps 121", "--fps", "1 to 120 frames/s");
    BAD("--fps fast", "--fps", "1 to 120 frames/s");
    BAD("--size 1280", "--size", "WxH");
    BAD("--size 1280x", "--size", "WxH");
    BAD("--size 32x32", "--size", "64 to 4096");
    BAD("--size 5000x720", "--size", "64 to 4096");
    BAD("--camera top", "--camera", "side, chase, cockpit");
    BAD("--pilot ace", "--pilot", "flight-test, optimal, recorded:FILE");
    BAD("--pilot human", "--pilot", "flight-test, optimal, recorded:FILE");
    BAD("--aero fast", "--aero", "modified, simple");
    BAD("--from 5 --to 1", "--to", "--from");
    BAD("--from -4000", "--from", "-3600 to 3600 s");
    BAD("--no-ghost=yes", "--no-ghost", "takes no value");
    BAD("--no-hud 3", "argument", "3");
    BAD("--wind 10", "--wind", "--frames");
    BAD("--telemetry-hz 0", "--telemetry-hz", "1 to 1000 Hz");
    BAD("--hv scenarios/default.json", "default.json:1", "boundary");
    BAD("--no-ghost --from 500", "'--from' = 500", "the run's span after the failure");
    BAD("--no-ghost --from 117", "--from 117 s", "after the failure"); /* after the flight */
    /* --audio is checked before anything is flown or written. */
    char file[300], wavdir[300], opt[700];
    snprintf(file, sizeof file, "%s/plain-file", tmp);
    write_file(file, "x", 1);
    snprintf(wavdir, sizeof wavdir, "%s/dir.wav", tmp);
    mkdir(wavdir, 0755);
    BAD("--audio out.mp3", "--audio", "ending in .wav");
    BAD("--audio", "--audio", "value");
    snprintf(opt, sizeof opt, "--audio '%s/sound.wav'", file);
    BAD(opt, "--audio", "is not a directory");
    snprintf(opt, sizeof opt, "--audio '%s'", wavdir);
    BAD(opt, "--audio", "is a directory");
    /* An output file goes into a directory that exists, as every command's does (the
     * soundtrack's used to make its own). */
    snprintf(opt, sizeof opt, "--audio '%s/no-such-dir/a.wav'", tmp);
    BAD(opt, "--audio", "does not exist");
    /* Nor may it be another output. */
    snprintf(opt, sizeof opt, "--debrief '%s/same.png' --audio '%s/same.png'", tmp, tmp);
    BAD(opt, "--audio", "ending in .wav");
#undef BAD
    /* Nothing was written for bad options. */
    char p[400];
    snprintf(p, sizeof p, "%s/never/frame_00000.png", tmp);
    struct stat st;
    CHECK(stat(p, &st) != 0);
    /* An unwritable directory: a run failure (1), with the path named. */
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, "replay scenarios/default.json --no-ghost --frames /proc/autorot-frames");
    CHECK(r->status == 1 && strstr(r->err, "/proc/autorot-frames") != NULL);
    cli_run(r, tmp, "replay --help");
    CHECK(r->status == 0 && strstr(r->out, "--frames") && strstr(r->out, "ffmpeg") &&
          strstr(r->out, "--audio"));
    cli_run(r, tmp, "--help");
    CHECK(r->status == 0 && strstr(r->out, "replay") != NULL);
    free(r);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot-replay-cli-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    RUN(record_and_replay_bit_for_bit);
    RUN(bad_recordings);
    RUN(replay_contract);
    RUN(replay_identical_frames_on_a_second_run);
    RUN(replay_hv_inset);
    RUN(replay_optimal_pilot_and_debrief);
    RUN(replay_ghost_without_rate_limits);
    RUN(sim_optimal_pilot_lands);
    RUN(replay_audio_as_long_as_the_frames);
    RUN(replay_bad_input);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd)) return 1;
    return TESTKIT_DONE();
}
