/* test_logbook_cli: `autorot logbook` through the executable, on a logbook filled the way a
 * user's is: a directory logbook of before (three real recordings flown by `autorot sim`, their
 * summaries with lesson grades, and a killed window's recording) imported twice; then list,
 * show (the debrief figures made again from the recording), progress with its figure, export,
 * replay (the recording flown again to the same telemetry hash, with its ghost) and the HTML
 * report, opened in headless Chromium (Debian's chromium): its DOM has a row per flight, and a
 * screenshot shows the tables and the figures. Bad places through the executable too: a file
 * that is not a logbook, a newer schema, a read-only folder (as another user) for fly and
 * import, a full disk (RLIMIT_FSIZE) in an import that then completes; PRAGMA integrity_check
 * says ok after each.
 */
#define _GNU_SOURCE
#include "testkit.h"

#include "cli_run.h"

#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "../logbook/logbook_testkit.h"
#include "render/png_io.h"

static char tmp[256];

static json_t *run_json(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static json_t *run_json(const char *fmt, ...)
{
    char args[3000];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(args, sizeof args, fmt, ap);
    va_end(ap);
    return cli_run_json(tmp, args, 0, NULL, 0);
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f) return;
    fputs(text, f);
    fclose(f);
}

/* A summary as the window wrote it, with its lesson's grade (a lesson object as `autorot
 * grade` gives it). */
static void write_summary(const char *path, const char *scenario, const char *lesson, int grade,
                          bool passed, double entry_s, double rotor_pct, double sink_fps)
{
    char text[3000];
    snprintf(
        text, sizeof text,
        "{\"scenario\": \"%s\", \"pilot\": \"human\", \"aero\": "
        "\"modified\", \"verdict\": \"%s\", \"reason\": \"within limits\", "
        "\"touchdown_w_fps\": %g, \"touchdown_ellipse\": 0.7, \"rotor_min_percent\": %g, "
        "\"failure_time_s\": 2.0, \"complete\": true, \"input_device\": \"joystick 0\", "
        "\"failure\": \"scenario\", \"flare\": {\"difference\": "
        "{\"collective_flare_start_height_ft\": %g}, \"words\": \"The flare started %g ft "
        "above the optimum's.\"},"
        " \"lesson\": {\"name\": \"%s\", \"grade\": %d, \"passed\": %s, \"standards\": ["
        "{\"name\": \"entry delay\", \"measure\": \"entry_delay\", \"measured\": %g, "
        "\"tolerance\": 1.0, \"unit\": \"s\", \"met\": %s},"
        "{\"name\": \"rotor rpm minimum\", \"measured\": %g, \"tolerance\": {\"min_percent\": "
        "90, \"max_percent\": 110}, \"unit\": \"%%\", \"met\": %s},"
        "{\"name\": \"touchdown rate of descent\", \"measured\": %g, \"tolerance\": {\"max_fps\": "
        "6}, \"unit\": \"ft/s\", \"met\": %s}]}}",
        scenario, sink_fps < 6 ? "safe" : "hard", sink_fps, rotor_pct, 10.0 * entry_s,
        10.0 * entry_s, lesson, grade, passed ? "true" : "false", entry_s,
        entry_s <= 1 ? "true" : "false", rotor_pct, rotor_pct >= 90 ? "true" : "false", sink_fps,
        sink_fps <= 6 ? "true" : "false");
    write_file(path, text);
}

static char logbook_file[600], old_dir[600], ft_hash[64];

/* The directory logbook of before, imported twice. */
TEST(import_a_directory_logbook_twice)
{
    snprintf(old_dir, sizeof old_dir, "%s/flights", tmp);
    snprintf(logbook_file, sizeof logbook_file, "%s/lb/logbook.sqlite", tmp);
    sh(NULL, 0, "mkdir -p '%s'", old_dir);
    /* Three different flights (the scenario's pilot and hold fly the default alike). */
    static const char *const pilots[3] = {"flight-test", "hold", "hold"};
    static const char *const scens[3] = {"scenarios/default.json", "scenarios/default.json",
                                         "scenarios/hover-30ft.json"};
    static const char *const stems[3] = {"20260301-100000-default", "20260302-100000-default",
                                         "20260303-100000-default"};
    for (int i = 0; i < 3; i++) {
        cli_result *r = malloc(sizeof *r);
        char args[1200];
        snprintf(args, sizeof args, "sim %s --pilot %s --record '%s/%s.csv'", scens[i], pilots[i],
                 old_dir, stems[i]);
        cli_run(r, tmp, args);
        CHECK_MSG(r->status == 0, "%s: %s", args, r->err);
        if (i == 0) {
            json_error_t je;
            json_t *j = json_loads(r->out, 0, &je);
            snprintf(ft_hash, sizeof ft_hash, "%s",
                     json_string_value(json_object_get(j, "telemetry_hash")));
            json_decref(j);
        }
        free(r);
        char p[900];
        snprintf(p, sizeof p, "%s/%s.json", old_dir, stems[i]);
        write_summary(p, scens[i], i == 1 ? "glide" : "straight-in", 2 + i, i != 1, 1.4 - 0.4 * i,
                      86.0 + 3.0 * i, 7.5 - 2.0 * i);
    }
    /* A killed window's recording: no summary, no end line. */
    sh(NULL, 0, "head -n 3000 '%s/%s.csv' > '%s/20260304-100000-default.csv'", old_dir, stems[0],
       old_dir);
    cli_result *r = malloc(sizeof *r);
    char args[1500];
    snprintf(args, sizeof args, "logbook import '%s' --logbook '%s' --trainee alice", old_dir,
             logbook_file);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0 && strstr(r->out, "imported 4 of 4 flights"), "%s: %s %s", args,
              r->out, r->err);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0 && strstr(r->out, "imported 0 of 4 flights") &&
                  strstr(r->out, "4 already there"),
              "%s: %s %s", args, r->out, r->err);
    free(r);
    check_integrity(logbook_file);
}

TEST(list_and_its_filters)
{
    json_t *a = run_json("logbook list --json --logbook '%s'", logbook_file);
    CHECK(json_array_size(a) == 4);
    int done = 0, interrupted = 0;
    size_t i;
    json_t *o;
    json_array_foreach(a, i, o)
    {
        /* The keys the issue names, and a recording that exists. */
        static const char *const keys[] = {"id",     "state",   "trainee",
                                           "lesson", "verdict", "recording"};
        for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++)
            CHECK_MSG(json_object_get(o, keys[k]) != NULL, "no %s", keys[k]);
        const char *st = json_string_value(json_object_get(o, "state"));
        done += st && !strcmp(st, "done");
        interrupted += st && !strcmp(st, "interrupted");
        struct stat fst;
        const char *rec = json_string_value(json_object_get(o, "recording"));
        CHECK(rec && stat(rec, &fst) == 0 && strstr(rec, "/lb/recordings/"));
        CHECK_STR(json_string_value(json_object_get(o, "trainee")), "alice");
    }
    CHECK(done == 3 && interrupted == 1);
    json_decref(a);
    a = run_json("logbook list --json --lesson straight-in --logbook '%s'", logbook_file);
    CHECK(json_array_size(a) == 2);
    json_decref(a);
    a = run_json("logbook list --json --since 2026-03-03 --logbook '%s'", logbook_file);
    CHECK(json_array_size(a) == 2);
    json_decref(a);
    a = run_json("logbook list --json --last 1 --logbook '%s'", logbook_file);
    CHECK(json_array_size(a) == 1);
    CHECK_STR(json_string_value(json_object_get(json_array_get(a, 0), "state")), "interrupted");
    json_decref(a);
    cli_result *r = malloc(sizeof *r);
    char args[900];
    snprintf(args, sizeof args, "logbook list --logbook '%s'", logbook_file);
    cli_run(r, tmp, args);
    CHECK(r->status == 0 && strstr(r->out, "straight-in") && strstr(r->out, "(partial)"));
    free(r);
    snprintf(args, sizeof args, "logbook list --since 2026-13-01 --logbook '%s'", logbook_file);
    cli_bad(tmp, args, "--since", "YYYY-MM-DD");
}

TEST(show_remakes_the_figures)
{
    json_t *o = run_json("logbook show 1 --json --logbook '%s'", logbook_file);
    const json_t *f = json_object_get(o, "flight");
    CHECK_STR(json_string_value(json_object_get(f, "lesson")), "straight-in");
    CHECK(json_array_size(json_object_get(o, "grades")) == 3);
    CHECK(json_is_object(json_object_get(o, "summary")));
    struct stat st;
    const char *fig = json_string_value(json_object_get(f, "debrief"));
    CHECK_MSG(fig && stat(fig, &st) == 0 && st.st_size > 10000, "debrief %s", fig ? fig : "null");
    fig = json_string_value(json_object_get(f, "debrief_flare"));
    CHECK_MSG(fig && stat(fig, &st) == 0 && st.st_size > 10000, "flare %s", fig ? fig : "null");
    json_decref(o);
    char args[900];
    snprintf(args, sizeof args, "logbook show 99 --logbook '%s'", logbook_file);
    cli_bad(tmp, args, "no flight 99", NULL);
}

TEST(progress_and_its_figure)
{
    char svg[700];
    snprintf(svg, sizeof svg, "%s/progress.svg", tmp);
    json_t *o = run_json("logbook progress --json --trainee alice --plot '%s' --logbook '%s'", svg,
                         logbook_file);
    CHECK(json_integer_value(json_object_get(o, "attempts")) == 4);
    const json_t *ls = json_object_get(o, "lessons");
    CHECK(json_array_size(ls) == 3);
    const json_t *si = json_array_get(ls, 0);
    CHECK_STR(json_string_value(json_object_get(si, "lesson")), "straight-in");
    CHECK(json_integer_value(json_object_get(si, "attempts")) == 2);
    CHECK_STR(json_string_value(json_object_get(si, "best_grade")), "4");
    /* The entry delay: three attempts measured, the band up to 1 s. */
    const json_t *ed = json_object_get(json_object_get(o, "measures"), "entry_delay_s");
    CHECK(json_array_size(json_object_get(ed, "points")) == 3);
    CHECK(json_number_value(json_object_get(ed, "band_high")) == 1.0);
    json_decref(o);
    char *text = cli_read_file(svg, NULL);
    CHECK(text && strstr(text, "<svg") && strstr(text, "entry delay"));
    free(text);
    char args[900];
    snprintf(args, sizeof args, "logbook progress --trainee zed --logbook '%s'", logbook_file);
    cli_bad(tmp, args, "--trainee", "no trainee 'zed'");
}

TEST(export_as_csv_and_json)
{
    char csv[700], args[1500];
    snprintf(csv, sizeof csv, "%s/flights.csv", tmp);
    snprintf(args, sizeof args, "logbook export --csv -o '%s' --logbook '%s'", csv, logbook_file);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "%s", r->err);
    free(r);
    char out[64];
    sh(out, sizeof out, "wc -l < '%s'", csv);
    CHECK(atoi(out) == 5);
    sh(out, sizeof out, "head -c 20 '%s'", csv);
    CHECK(!strncmp(out, "id,uid,state", 12));
    json_t *a = run_json("logbook export --json --logbook '%s'", logbook_file);
    CHECK(json_array_size(a) == 4);
    CHECK(json_array_size(json_object_get(json_array_get(a, 0), "grades")) == 3);
    json_decref(a);
    snprintf(args, sizeof args, "logbook export --logbook '%s'", logbook_file);
    cli_bad(tmp, args, "--csv or --json", NULL);
}

TEST(replay_flies_the_recording_again)
{
    char frames[700];
    snprintf(frames, sizeof frames, "%s/frames", tmp);
    /* Flight 1 is the flight-test pilot's: flown again, the same telemetry. */
    char args[1500], summary[800];
    snprintf(summary, sizeof summary, "%s/summary.json", frames);
    cli_result *r = malloc(sizeof *r);
    snprintf(args, sizeof args,
             "logbook replay 1 --frames '%s' --fps 2 --size 160x90 --logbook '%s'", frames,
             logbook_file);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "%s: %s", args, r->err);
    json_error_t je;
    json_t *o = json_load_file(summary, 0, &je);
    CHECK_STR(json_string_value(json_object_get(o, "telemetry_hash")), ft_hash);
    CHECK(json_is_true(json_object_get(o, "ghost")));
    json_decref(o);
    char p[800];
    struct stat st;
    snprintf(p, sizeof p, "%s/frame_00000.png", frames);
    CHECK(stat(p, &st) == 0);
    /* The interrupted flight's partial recording replays what it holds. */
    snprintf(args, sizeof args,
             "logbook replay 4 --frames '%s' --fps 1 --size 64x64 --no-ghost --logbook '%s'",
             frames, logbook_file);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "%s: %s", args, r->err);
    free(r);
    o = json_load_file(summary, 0, &je);
    CHECK(json_is_true(json_object_get(o, "recording_partial")));
    CHECK(json_integer_value(json_object_get(o, "steps")) == 3000 - 7); /* the header's lines */
    json_decref(o);
}

/* Pixels of a colour within 24 of (r, g, b) in each channel. */
static long count_colour(const uint8_t *bgra, int w, int h, int r, int g, int b)
{
    long n = 0;
    for (long i = 0; i < (long)w * h; i++) {
        const uint8_t *p = bgra + 4 * i;
        if (abs(p[2] - r) < 24 && abs(p[1] - g) < 24 && abs(p[0] - b) < 24) n++;
    }
    return n;
}

TEST(report_in_headless_chromium)
{
    char dir[700], args[1500];
    snprintf(dir, sizeof dir, "%s/report", tmp);
    snprintf(args, sizeof args, "logbook report -o '%s' --logbook '%s'", dir, logbook_file);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0 && strstr(r->out, "alice's 4 flights"), "%s: %s", args, r->err);
    free(r);
    char out[256];
    if (sh(out, sizeof out, "command -v chromium") != 0) {
        CHECK_MSG(0, "no chromium (scripts/setup-debian installs it)");
        return;
    }
    /* The DOM: a row per flight, the lessons, the progress figure and flight 1's figures. */
    static const char flags[] = "--headless --no-sandbox --disable-gpu --no-first-run "
                                "--disable-background-networking --disable-component-update "
                                "--disable-sync --hide-scrollbars";
    char dom[700], shot[700];
    snprintf(dom, sizeof dom, "%s/dom.html", tmp);
    snprintf(shot, sizeof shot, "%s/shot.png", tmp);
    CHECK(sh(NULL, 0,
             "chromium %s --user-data-dir='%s/chrome-a' --dump-dom 'file://%s/index.html' "
             "> '%s' 2>/dev/null",
             flags, tmp, dir, dom) == 0);
    char *d = cli_read_file(dom, NULL);
    int rows = 0;
    for (const char *p = d ? strstr(d, "<tr class=\"flight\"") : NULL; p;
         p = strstr(p + 1, "<tr class=\"flight\""))
        rows++;
    CHECK_MSG(rows == 4, "%d flight rows in the DOM", rows);
    CHECK(d && strstr(d, "id=\"progress\"") && strstr(d, "src=\"figures/1.png\"") &&
          strstr(d, "src=\"figures/1-flare.png\"") && strstr(d, "<tr class=\"lesson\""));
    CHECK(d && !strstr(d, "http://") && !strstr(d, "https://")); /* nothing from the network */
    free(d);
    /* The screenshot: the tables (the standards' met and missed rows, the header cells) and the
     * figures (the progress figure's band and series, the debrief figures' lines) drawn. */
    CHECK(sh(NULL, 0,
             "chromium %s --user-data-dir='%s/chrome-b' --window-size=1280,2600 "
             "--screenshot='%s' 'file://%s/index.html' >/dev/null 2>&1",
             flags, tmp, shot, dir) == 0);
    uint8_t *px = NULL;
    int w = 0, h = 0;
    char err[256];
    CHECK_MSG(render_png_read(shot, &px, &w, &h, err, sizeof err) == 0, "%s", err);
    if (!px) return;
    CHECK(w == 1280 && h == 2600);
    const long header = count_colour(px, w, h, 0xe8, 0xee, 0xf4);
    const long met = count_colour(px, w, h, 0xe7, 0xf5, 0xec);
    const long missed = count_colour(px, w, h, 0xfd, 0xe8, 0xe4);
    /* The band's green over white at 18 % (0, 158, 115): about (209, 240, 231). */
    const long band = count_colour(px, w, h, 209, 240, 231);
    const long blue = count_colour(px, w, h, 0x00, 0x72, 0xb2); /* the palette's blue */
    CHECK_MSG(header > 2000 && met > 1000 && missed > 300,
              "tables: header %ld, met %ld, "
              "missed %ld pixels",
              header, met, missed);
    CHECK_MSG(band > 20000, "the progress figure's bands: %ld pixels", band);
    CHECK_MSG(blue > 200, "the figures' series: %ld pixels", blue);
    free(px);
}

/* Runs "autorot ARGS" as a user that cannot write where root's tests write (nobody, when
 * root; ourselves otherwise, on a folder without write permission). Returns its exit status;
 * its stderr into err. */
static int run_as_other(const char *args, char *err, size_t size)
{
    char errfile[600];
    snprintf(errfile, sizeof errfile, "%s/other/err", tmp);
    sh(NULL, 0, "mkdir -p '%s/other' && chmod 1777 '%s/other'", tmp, tmp);
    const pid_t pid = fork();
    if (pid == 0) {
        if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(100);
        char cmd[3000];
        const char *bin = getenv("AUTOROT_BIN"), *src = getenv("AUTOROT_SOURCE_DIR");
        snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s >/dev/null 2>'%s'", src ? src : ".",
                 bin ? bin : "autorot", args, errfile);
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(101);
    }
    int st;
    waitpid(pid, &st, 0);
    cli_slurp(errfile, err, size);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(bad_places)
{
    char dir[700], file[800], args[2000], out[256], before[64], after[64];
    snprintf(dir, sizeof dir, "%s/bad", tmp);
    sh(NULL, 0, "mkdir -p '%s'", dir);
    /* Not a logbook: refused by name, left as it is, before any window. */
    snprintf(file, sizeof file, "%s/notes.txt", dir);
    write_file(file, "my notes\n");
    sh(before, sizeof before, "md5sum < '%s'", file);
    snprintf(args, sizeof args, "logbook list --logbook '%s'", file);
    cli_bad(tmp, args, "notes.txt", "is not an autorot logbook");
    snprintf(args, sizeof args, "fly --logbook '%s' --max-frames 1", file);
    cli_bad(tmp, args, "notes.txt", "is not an autorot logbook");
    sh(after, sizeof after, "md5sum < '%s'", file);
    CHECK_STR(after, before);
    /* A newer schema: refused, not migrated down. */
    snprintf(file, sizeof file, "%s/newer.sqlite", dir);
    sh(NULL, 0, "cp '%s' '%s' && sqlite3 '%s' 'PRAGMA user_version = 9'", logbook_file, file, file);
    snprintf(args, sizeof args, "logbook list --logbook '%s'", file);
    cli_bad(tmp, args, "newer.sqlite", "schema version 9, newer");
    sh(out, sizeof out, "sqlite3 '%s' 'PRAGMA user_version'", file);
    CHECK_STR(out, "9");
    check_integrity(file);
    /* A read-only folder: fly refuses before its window, import says where. */
    char ro[700];
    snprintf(ro, sizeof ro, "%s/ro", tmp);
    sh(NULL, 0,
       "mkdir -p '%s' && cp '%s' '%s/logbook.sqlite' && chmod 755 '%s' && chmod 644 "
       "'%s/logbook.sqlite'",
       ro, logbook_file, ro, ro, ro);
    char err[4096];
    snprintf(args, sizeof args, "fly --logbook '%s/logbook.sqlite' --max-frames 1", ro);
    int st = run_as_other(args, err, sizeof err);
    CHECK_MSG(st == 1 && strstr(err, "logbook.sqlite") && !strstr(err, "display"),
              "fly: exit %d: %s", st, err);
    snprintf(args, sizeof args, "fly --logbook '%s/new/logbook.sqlite' --max-frames 1", ro);
    st = run_as_other(args, err, sizeof err);
    CHECK_MSG(st == 1 && strstr(err, "/ro/new") && !strstr(err, "display"), "fly: exit %d: %s", st,
              err);
    snprintf(args, sizeof args, "logbook import '%s' --logbook '%s/logbook.sqlite'", old_dir, ro);
    st = run_as_other(args, err, sizeof err);
    CHECK_MSG(st == 1 && strstr(err, "logbook.sqlite"), "import: exit %d: %s", st, err);
    check_integrity(logbook_file);
    /* A full disk: the import stops with a clear message, what got in is whole, and the same
     * import later brings the rest. */
    snprintf(file, sizeof file, "%s/full/logbook.sqlite", tmp);
    const pid_t pid = fork();
    if (pid == 0) {
        signal(SIGXFSZ, SIG_IGN);
        const struct rlimit rl = {60 * 1024, 60 * 1024};
        setrlimit(RLIMIT_FSIZE, &rl);
        char cmd[2000];
        const char *bin = getenv("AUTOROT_BIN"), *src = getenv("AUTOROT_SOURCE_DIR");
        snprintf(cmd, sizeof cmd,
                 "cd '%s' && '%s' logbook import '%s' --logbook '%s' --trainee bob >/dev/null "
                 "2>'%s/full.err'",
                 src ? src : ".", bin ? bin : "autorot", old_dir, file, tmp);
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(101);
    }
    waitpid(pid, &st, 0);
    snprintf(args, sizeof args, "%s/full.err", tmp);
    cli_slurp(args, err, sizeof err);
    CHECK_MSG(WIFEXITED(st) && WEXITSTATUS(st) == 1 && strstr(err, "full"), "exit %d: %s",
              WIFEXITED(st) ? WEXITSTATUS(st) : -1, err);
    check_integrity(file);
    snprintf(args, sizeof args, "logbook import '%s' --logbook '%s' --trainee bob", old_dir, file);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "%s", r->err);
    free(r);
    sh(out, sizeof out, "sqlite3 '%s' 'SELECT count(*) FROM flights'", file);
    CHECK_STR(out, "4");
    check_integrity(file);
}

int main(int argc, char **argv)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot-test-logbook-cli-%d", (int)getpid());
    sh(NULL, 0, "rm -rf '%s' && mkdir -p '%s' && chmod 755 '%s'", tmp, tmp, tmp);
    TESTKIT_ONLY(argc, argv);
    RUN(import_a_directory_logbook_twice);
    RUN(list_and_its_filters);
    RUN(show_remakes_the_figures);
    RUN(progress_and_its_figure);
    RUN(export_as_csv_and_json);
    RUN(replay_flies_the_recording_again);
    RUN(report_in_headless_chromium);
    RUN(bad_places);
    const int rc = TESTKIT_DONE();
    if (rc == 0 && !getenv("AUTOROT_KEEP_TEST_DIR")) sh(NULL, 0, "rm -rf '%s'", tmp);
    return rc;
}
