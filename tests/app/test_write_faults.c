/* test_write_faults.c: fault injection on the write paths, through the real command line.
 *
 * A full disk is a file-size limit (RLIMIT_FSIZE in the child, which any user may set; a tmpfs
 * would need root): every file write beyond it fails with EFBIG (SIGXFSZ reset to its default
 * in the child, so that autorot's own handling is what is tested). Then kill -9 in the middle
 * of a replay, two replays into one directory, and a killed sim's temporary. Asserted: exit 1
 * with the real reason, no output named that was not written, no temporaries left, a frames
 * directory that holds one replay or says that it is incomplete (INCOMPLETE, no summary.json),
 * cleared by the next replay, and a second replay into a taken directory refused (exit 2).
 * Replays here are small (64x64 at 2 frames/s, 320x240 at 10, no ghost) to keep it short. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, before any system header */
#include "testkit.h"

#include "cli_run.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <jansson.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static char tmp[256];

/* ---- running autorot --------------------------------------------------------------------- */

enum { MAX_ARGS = 32 };

typedef struct proc {
    pid_t pid;
    char out[600], err[600]; /* files with its stdout and stderr */
} proc;

/* Starts autorot with args (NULL-terminated) from the source directory; fsize_limit > 0 puts
 * a file-size limit on it (bytes). */
static proc start(const char *name, long fsize_limit, const char *const *args)
{
    proc p;
    snprintf(p.out, sizeof p.out, "%s/%s.out", tmp, name);
    snprintf(p.err, sizeof p.err, "%s/%s.err", tmp, name);
    const char *bin = getenv("AUTOROT_BIN");
    const char *argv[MAX_ARGS + 2];
    int n = 0;
    argv[n++] = bin ? bin : "autorot";
    for (int i = 0; args[i] && n < MAX_ARGS; i++) argv[n++] = args[i];
    argv[n] = NULL;
    fflush(NULL);
    p.pid = fork();
    if (p.pid == 0) {
        const int o = open(p.out, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = open(p.err, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0) _exit(120);
        signal(SIGXFSZ, SIG_DFL); /* what the executable does about it is under test */
        if (fsize_limit > 0) {
            const struct rlimit lim = {(rlim_t)fsize_limit, (rlim_t)fsize_limit};
            if (setrlimit(RLIMIT_FSIZE, &lim) != 0) _exit(121);
        }
        execv(argv[0], (char *const *)argv);
        _exit(122);
    }
    return p;
}

/* Waits for p: its exit status, or 128 + the signal that ended it. */
static int finish(const proc *p)
{
    int st = 0;
    if (waitpid(p->pid, &st, 0) != p->pid) return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

static int run(const char *name, long fsize_limit, const char *const *args)
{
    const proc p = start(name, fsize_limit, args);
    return finish(&p);
}

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* dir/name */
static const char *in(char *buf, size_t size, const char *dir, const char *name)
{
    snprintf(buf, size, "%s/%s", dir, name);
    return buf;
}

/* Whether err (a file) holds needle. */
static bool said(const proc *p, const char *needle)
{
    char *e = cli_read_file(p->err, NULL);
    const bool yes = e && strstr(e, needle);
    if (!yes) fprintf(stderr, "  stderr lacks '%s': %s\n", needle, e ? e : "(none)");
    free(e);
    return yes;
}

/* Temporaries in dir (atomic_file's .NAME.PID-X.tmp, libpng's NAME.tmp-XXXXXX), named on
 * stderr unless expected. */
static int temporaries_noted(const char *dir, bool note)
{
    DIR *d = opendir(dir);
    if (!d) return 0;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        const size_t len = strlen(e->d_name);
        if ((len > 4 && !strcmp(e->d_name + len - 4, ".tmp")) || strstr(e->d_name, ".tmp-")) {
            if (note) fprintf(stderr, "  temporary left: %s/%s\n", dir, e->d_name);
            n++;
        }
    }
    closedir(d);
    return n;
}

static int temporaries(const char *dir)
{
    return temporaries_noted(dir, true);
}

static int count_frames(const char *dir)
{
    int n = 0;
    for (;; n++) {
        char p[700];
        snprintf(p, sizeof p, "%s/frame_%05d.png", dir, n);
        if (!exists(p)) break;
    }
    return n;
}

/* Width and height from a PNG's IHDR (bytes 16 to 23, big-endian). */
static bool png_size(const char *path, int *w, int *h)
{
    FILE *f = fopen(path, "rb");
    if (!f) return false;
    unsigned char b[24];
    const bool ok = fread(b, 1, sizeof b, f) == sizeof b;
    fclose(f);
    if (!ok) return false;
    *w = (b[16] << 24) | (b[17] << 16) | (b[18] << 8) | b[19];
    *h = (b[20] << 24) | (b[21] << 16) | (b[22] << 8) | b[23];
    return true;
}

/* Whether every frame in dir is w pixels wide (none of another run's). */
static bool all_frames_wide(const char *dir, int w)
{
    for (int k = 0; k < count_frames(dir); k++) {
        char p[700];
        int fw = 0, fh = 0;
        snprintf(p, sizeof p, "%s/frame_%05d.png", dir, k);
        if (!png_size(p, &fw, &fh) || fw != w) return false;
    }
    return true;
}

static json_t *load_json(const char *path)
{
    json_error_t je;
    return json_load_file(path, 0, &je);
}

/* A finished replay of w x h into dir: summary.json, no marker, its frame count, every frame
 * of its size, no temporaries, the telemetry there. */
static void check_finished(const char *dir, int w, int h, const char *pilot)
{
    char p[700];
    json_t *s = load_json(in(p, sizeof p, dir, "summary.json"));
    CHECK_MSG(s != NULL, "%s: no summary.json", dir);
    CHECK_MSG(!exists(in(p, sizeof p, dir, "INCOMPLETE")), "%s: INCOMPLETE after a finish", dir);
    CHECK(exists(in(p, sizeof p, dir, "telemetry.csv")));
    CHECK(temporaries(dir) == 0);
    const int frames = count_frames(dir);
    if (s) {
        CHECK_MSG(json_integer_value(json_object_get(s, "frames")) == frames,
                  "%s: summary says %lld frames, %d there", dir,
                  (long long)json_integer_value(json_object_get(s, "frames")), frames);
        char size[32];
        snprintf(size, sizeof size, "%dx%d", w, h);
        CHECK_STR(json_string_value(json_object_get(s, "size")), size);
        CHECK_STR(json_string_value(json_object_get(s, "pilot")), pilot);
    }
    json_decref(s);
    /* The next number is not there (no frame of another run beyond), and every frame has the
     * size: sample the first, the middle and the last. */
    snprintf(p, sizeof p, "%s/frame_%05d.png", dir, frames);
    CHECK(!exists(p));
    const int pick[] = {0, frames / 2, frames - 1};
    for (int i = 0; i < 3 && frames > 0; i++) {
        snprintf(p, sizeof p, "%s/frame_%05d.png", dir, pick[i]);
        int fw = 0, fh = 0;
        CHECK_MSG(png_size(p, &fw, &fh) && fw == w && fh == h, "%s: %dx%d, expected %dx%d", p, fw,
                  fh, w, h);
    }
}

static void sleep_ms(int ms)
{
    const struct timespec ts = {ms / 1000, (long)(ms % 1000) * 1000000L};
    nanosleep(&ts, NULL);
}

/* Waits up to seconds for path to exist. */
static bool wait_for(const char *path, double seconds)
{
    for (int i = 0; i < (int)(seconds * 100); i++) {
        if (exists(path)) return true;
        sleep_ms(10);
    }
    return exists(path);
}

/* ---- the cases ------------------------------------------------------------------------------ */

static const char *const scenario = "scenarios/default.json";

TEST(sim_full_disk)
{
    /* The telemetry (2.5 MB at 1000 Hz) and the recording (1.3 MB) beyond a 64 kB limit: exit
     * 1 with the real reason for each, neither named in the summary, nothing left. It used to
     * die of SIGXFSZ (rc 153) with no word; with a full disk it named both and said
     * "Input/output error". */
    char dir[600], t[700], r[700];
    snprintf(dir, sizeof dir, "%s/simfull", tmp);
    CHECK(mkdir(dir, 0777) == 0);
    in(t, sizeof t, dir, "t.csv");
    in(r, sizeof r, dir, "r.csv");
    const char *args[] = {"sim",      scenario, "--telemetry", t, "--telemetry-hz", "1000",
                          "--record", r,        NULL};
    const proc p = start("simfull", 64 * 1024, args);
    const int rc = finish(&p);
    CHECK_MSG(rc == 1, "exit %d", rc);
    CHECK(said(&p, "cannot write") && said(&p, "t.csv': File too large (write)"));
    CHECK(said(&p, "r.csv': File too large (write)"));
    char *out = cli_read_file(p.out, NULL);
    json_t *j = out ? json_loads(out, 0, NULL) : NULL;
    CHECK_MSG(j != NULL, "no summary: %s", out ? out : "");
    if (j) {
        CHECK(json_is_null(json_object_get(j, "telemetry")));
        CHECK(json_is_null(json_object_get(j, "recording")));
        CHECK_STR(json_string_value(json_object_get(j, "verdict")), "safe"); /* the flight was */
    }
    json_decref(j);
    free(out);
    CHECK(!exists(t) && !exists(r));
    CHECK(temporaries(dir) == 0);
}

TEST(replay_full_disk)
{
    /* A finished replay, then one whose frames cannot be written: exit 1 with the reason, the
     * earlier summary gone first, the directory marked incomplete; the next replay clears it. */
    char dir[600], p[700];
    snprintf(dir, sizeof dir, "%s/full", tmp);
    const char *small[] = {"replay", scenario, "--frames", dir, "--no-ghost",
                           "--size", "64x64",  "--fps",    "2", NULL};
    CHECK(run("full1", 0, small) == 0);
    check_finished(dir, 64, 64, "flight-test");
    const char *big[] = {"replay",  scenario, "--frames", dir,       "--no-ghost", "--size",
                         "640x360", "--fps",  "2",        "--pilot", "hold",       NULL};
    const proc q = start("full2", 20 * 1024, big);
    const int rc = finish(&q);
    CHECK_MSG(rc == 1, "exit %d", rc);
    CHECK(said(&q, "File too large"));
    CHECK(!exists(in(p, sizeof p, dir, "summary.json")));
    char *marker = cli_read_file(in(p, sizeof p, dir, "INCOMPLETE"), NULL);
    CHECK_MSG(marker && strstr(marker, "pilot hold, 640x360"), "marker: %s", marker ? marker : "");
    free(marker);
    /* None of the earlier replay's frames is left to pass for this one. */
    CHECK(all_frames_wide(dir, 640));
    CHECK(run("full3", 0, small) == 0);
    check_finished(dir, 64, 64, "flight-test");
}

TEST(replay_killed)
{
    /* kill -9 in the middle: 77 frames of the new run used to sit among 195 of the earlier one,
     * under the earlier summary. Now: no summary, the marker naming the killed run, and the
     * next replay clears its frames and temporaries. */
    char dir[600], p[700];
    snprintf(dir, sizeof dir, "%s/killed", tmp);
    const char *small[] = {"replay", scenario, "--frames", dir, "--no-ghost",
                           "--size", "64x64",  "--fps",    "2", NULL};
    CHECK(run("kill1", 0, small) == 0);
    const char *big[] = {"replay",  scenario, "--frames", dir,       "--no-ghost", "--size",
                         "320x240", "--fps",  "10",       "--pilot", "hold",       NULL};
    const proc q = start("kill2", 0, big);
    snprintf(p, sizeof p, "%s/frame_00005.png", dir);
    char marker_path[700];
    in(marker_path, sizeof marker_path, dir, "INCOMPLETE");
    /* The new run's sixth frame (the old run's are gone by then: it had 54). */
    const bool started = wait_for(marker_path, 60.0) && wait_for(p, 60.0);
    CHECK(started);
    kill(q.pid, SIGKILL);
    const int rc = finish(&q);
    CHECK_MSG(rc == 128 + SIGKILL, "exit %d", rc);
    CHECK(!exists(in(p, sizeof p, dir, "summary.json")));
    char *marker = cli_read_file(marker_path, NULL);
    char pid[32];
    snprintf(pid, sizeof pid, "pid %ld,", (long)q.pid);
    CHECK_MSG(marker && strstr(marker, pid) && strstr(marker, "320x240"), "marker: %s",
              marker ? marker : "");
    free(marker);
    CHECK(all_frames_wide(dir, 320));
    CHECK(run("kill3", 0, small) == 0);
    check_finished(dir, 64, 64, "flight-test");
}

TEST(two_replays_one_directory)
{
    /* Both used to exit 0, leaving frames of both, a gap in the numbering and one summary. The
     * second is refused before any work, naming the first; the first finishes alone. */
    char dir[600], marker[700];
    snprintf(dir, sizeof dir, "%s/two", tmp);
    const char *first[] = {"replay", scenario,  "--frames", dir,  "--no-ghost",
                           "--size", "320x240", "--fps",    "10", NULL};
    const char *second[] = {"replay", scenario, "--frames", dir,       "--no-ghost", "--size",
                            "64x64",  "--fps",  "2",        "--pilot", "hold",       NULL};
    const proc a = start("two1", 0, first);
    CHECK(wait_for(in(marker, sizeof marker, dir, "INCOMPLETE"), 60.0));
    const proc b = start("two2", 0, second);
    const int rb = finish(&b);
    CHECK_MSG(rb == 2, "second replay: exit %d", rb);
    char pid[40];
    snprintf(pid, sizeof pid, "autorot replay pid %ld", (long)a.pid);
    CHECK(said(&b, "is in use by another replay") && said(&b, pid));
    const int ra = finish(&a);
    CHECK_MSG(ra == 0, "first replay: exit %d", ra);
    check_finished(dir, 320, 240, "flight-test");
}

TEST(killed_sim_temporary)
{
    /* A sim killed while it writes leaves .t.csv.PID-XXXXXXXX.tmp; the next sim writing t.csv
     * removes it (its process is gone). */
    char dir[600], t[700];
    snprintf(dir, sizeof dir, "%s/tmpclean", tmp);
    CHECK(mkdir(dir, 0777) == 0);
    in(t, sizeof t, dir, "t.csv");
    const char *args[] = {"sim", scenario, "--telemetry", t, "--telemetry-hz", "1000", NULL};
    const proc q = start("tmp1", 0, args);
    bool seen = false;
    for (int i = 0; i < 2000 && !seen; i++) {
        DIR *d = opendir(dir);
        struct dirent *e;
        while (d && (e = readdir(d)) != NULL) seen = seen || strstr(e->d_name, ".t.csv.");
        if (d) closedir(d);
        if (!seen) sleep_ms(5);
    }
    CHECK(seen);
    kill(q.pid, SIGKILL);
    CHECK(finish(&q) == 128 + SIGKILL);
    CHECK(!exists(t));
    CHECK(temporaries_noted(dir, false) == 1); /* the killed one's */
    CHECK(run("tmp2", 0, args) == 0);
    CHECK(exists(t));
    CHECK(temporaries(dir) == 0);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot-faults-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    if (src && chdir(src) != 0) return 1;
    RUN(sim_full_disk);
    RUN(replay_full_disk);
    RUN(replay_killed);
    RUN(two_replays_one_directory);
    RUN(killed_sim_temporary);
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", tmp);
    return TESTKIT_DONE();
}
