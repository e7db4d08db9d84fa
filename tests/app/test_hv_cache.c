/* test_hv_cache: the H-V diagram's cache (app/view/hv_cache.h) and its use by replay and
 * debrief (app/view/hv_source.h).
 *
 * The cache's own logic runs against tests/app/fake_hv.sh, a stand-in for the `autorot hv
 * --scenario` child that answers in milliseconds with the S-58's real diagram
 * (tests/app/data/hv-s58.json) and counts its runs: a second use does not compute again; a
 * changed helicopter file does, and so does a truncated, an edited or a stale entry, each said
 * why; a failed computation keeps nothing; a cancel from another thread stops the child. One
 * case computes a real, coarse diagram through the autorot executable (10 trapezoidal
 * intervals: about 2.5 s of processor time in release) and checks it against the 30-interval
 * one. The command-line cases read a seeded cache: replay's inset and debrief's failure
 * against the unsafe region. */
#define _GNU_SOURCE
#include "testkit.h"

#include "cli_run.h"

#include <pthread.h>
#include <stdatomic.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "app/view/hv_background.h"
#include "app/view/hv_cache.h"
#include "app/view/hv_inset.h"
#include "sim/model/units.h"

static char tmp[256], src[512], fake[600], diagram[600];

static void sh(const char *fmt, const char *a, const char *b)
{
    char cmd[2400];
    snprintf(cmd, sizeof cmd, fmt, a, b);
    CHECK_MSG(system(cmd) == 0, "%s", cmd);
}

/* A scenario and its helicopter copied into DIR (so that the test may change them). */
static void copy_scenario(const char *dir, const char *name, char *path, size_t size)
{
    char cmd[2400];
    snprintf(cmd, sizeof cmd,
             "mkdir -p '%s/helicopters' && cp '%s/scenarios/%s.json' '%s/' && "
             "cp '%s/scenarios/helicopters/s58.json' '%s/helicopters/'",
             dir, src, name, dir, src, dir);
    CHECK_MSG(system(cmd) == 0, "%s", cmd);
    snprintf(path, size, "%s/%s.json", dir, name);
}

static int runs(const char *count_file)
{
    FILE *f = fopen(count_file, "r");
    if (!f) return 0;
    int n = 0, c;
    while ((c = fgetc(f)) != EOF) n += c == '\n';
    fclose(f);
    return n;
}

/* A cache in a fresh directory, computed by the fake child. */
typedef struct fixture {
    char dir[400], scen[600], count[500];
    hv_cache_def d;
} fixture;

static void fixture_make(fixture *fx, const char *name)
{
    snprintf(fx->dir, sizeof fx->dir, "%s/%s", tmp, name);
    char sdir[500], cache[500];
    snprintf(sdir, sizeof sdir, "%s/scen", fx->dir);
    snprintf(cache, sizeof cache, "%s/cache", fx->dir);
    sh("mkdir -p '%s' '%s'", sdir, cache);
    copy_scenario(sdir, "default", fx->scen, sizeof fx->scen);
    snprintf(fx->count, sizeof fx->count, "%s/runs", fx->dir);
    hv_cache_def_default(&fx->d);
    fx->d.scenario_path = fx->scen;
    fx->d.exe = fake;
    fx->d.dir = strdup(cache);
    setenv("FAKE_HV_COUNT", fx->count, 1);
    setenv("FAKE_HV_DIAGRAM", diagram, 1);
    setenv("FAKE_HV_MODE", "ok", 1);
}

static void fixture_free(fixture *fx)
{
    free((char *)fx->d.dir);
}

static hv_cache_status get(const fixture *fx, hv_cache_entry *e, char *msg, size_t size)
{
    return hv_cache_get(&fx->d, NULL, NULL, NULL, e, msg, size);
}

/* How many files the cache directory holds (entries and leftovers alike). */
static int files_in(const char *dir)
{
    char cmd[600], out[64];
    snprintf(cmd, sizeof cmd, "ls -A '%s' | wc -l", dir);
    FILE *p = popen(cmd, "r");
    int n = -1;
    if (p && fgets(out, sizeof out, p)) n = atoi(out);
    if (p) pclose(p);
    return n;
}

TEST(the_key_is_what_the_diagram_depends_on)
{
    fixture fx;
    fixture_make(&fx, "key");
    char k0[17], k1[17], path[1100], msg[1024];
    CHECK(hv_cache_key(&fx.d, k0, path, sizeof path, msg, sizeof msg) == 0);
    CHECK(strlen(k0) == 16 && strstr(path, k0) && strstr(path, "/cache/hv-"));
    /* Another scenario of the same helicopter, weight and density altitude (a hover at 600 ft
     * instead of 70 kt at 400 ft): the same diagram, the same key. */
    char other[600];
    copy_scenario(fx.dir, "hover-600ft", other, sizeof other);
    hv_cache_def d = fx.d;
    d.scenario_path = other;
    CHECK(hv_cache_key(&d, k1, path, sizeof path, msg, sizeof msg) == 0 && !strcmp(k0, k1));
    /* What it depends on: the aerodynamics, the settings, the helicopter file's bytes. */
    d = fx.d;
    d.aero = MODEL_AERO_SIMPLE;
    CHECK(hv_cache_key(&d, k1, path, sizeof path, msg, sizeof msg) == 0 && strcmp(k0, k1));
    d = fx.d;
    d.intervals = 20;
    CHECK(hv_cache_key(&d, k1, path, sizeof path, msg, sizeof msg) == 0 && strcmp(k0, k1));
    sh("printf ' ' >> '%s/scen/helicopters/s58.json'%s", fx.dir, "");
    CHECK(hv_cache_key(&fx.d, k1, path, sizeof path, msg, sizeof msg) == 0 && strcmp(k0, k1));
    /* A scenario that does not load is no key. */
    d.scenario_path = "/nonexistent/scenario.json";
    CHECK(hv_cache_key(&d, k1, path, sizeof path, msg, sizeof msg) == -1 &&
          strstr(msg, "nonexistent"));
    fixture_free(&fx);
}

TEST(a_second_use_does_not_compute_again)
{
    fixture fx;
    fixture_make(&fx, "second");
    hv_cache_entry e;
    char msg[1024];
    CHECK(hv_cache_lookup(&fx.d, &e, msg, sizeof msg) == HV_CACHE_MISS && msg[0] == '\0');
    CHECK_MSG(get(&fx, &e, msg, sizeof msg) == HV_CACHE_COMPUTED, "%s", msg);
    CHECK(e.computed && runs(fx.count) == 1);
    /* The canned diagram's 15 boundary points, both ends on the hover axis, and its key
     * points in SI. */
    CHECK(e.n == 15 && e.boundary != NULL);
    CHECK(fabs(units_ft(e.low_hover_m) - 11.71875) < 1e-6 &&
          fabs(units_ft(e.high_hover_m) - 355.0) < 1e-6);
    hv_cache_entry_free(&e);
    for (int i = 0; i < 2; i++) {
        CHECK_MSG(get(&fx, &e, msg, sizeof msg) == HV_CACHE_HIT, "%s", msg);
        CHECK(!e.computed && e.n == 15);
        hv_cache_entry_free(&e);
    }
    CHECK(runs(fx.count) == 1);
    /* The entry is an H-V file as `autorot hv` writes it: --hv reads it. */
    render_hv_point *p;
    int n;
    file_error ferr;
    char path[1100], key[17];
    CHECK(hv_cache_key(&fx.d, key, path, sizeof path, msg, sizeof msg) == 0);
    CHECK(hv_inset_load(path, &p, &n, &ferr) == 0 && n == 15);
    free(p);
    CHECK(files_in(fx.d.dir) == 1); /* the entry alone: no temporary left */
    fixture_free(&fx);
}

TEST(a_changed_helicopter_file_computes_again)
{
    fixture fx;
    fixture_make(&fx, "heli");
    hv_cache_entry e;
    char msg[1024];
    CHECK(get(&fx, &e, msg, sizeof msg) == HV_CACHE_COMPUTED);
    hv_cache_entry_free(&e);
    sh("sed -i 's/\"rotor_radius_m\": 8.534/\"rotor_radius_m\": 8.54/' "
       "'%s/scen/helicopters/s58.json'%s",
       fx.dir, "");
    CHECK(hv_cache_lookup(&fx.d, &e, msg, sizeof msg) == HV_CACHE_MISS);
    CHECK_MSG(get(&fx, &e, msg, sizeof msg) == HV_CACHE_COMPUTED, "%s", msg);
    hv_cache_entry_free(&e);
    CHECK(runs(fx.count) == 2 && files_in(fx.d.dir) == 2);
    fixture_free(&fx);
}

/* Damages the entry with a shell command (%s: its path), then expects a miss whose message
 * has why, and a computation again. */
static void damaged(const char *name, const char *damage, const char *why)
{
    fixture fx;
    fixture_make(&fx, name);
    hv_cache_entry e;
    char msg[1024], path[1100], key[17];
    CHECK(get(&fx, &e, msg, sizeof msg) == HV_CACHE_COMPUTED);
    hv_cache_entry_free(&e);
    CHECK(hv_cache_key(&fx.d, key, path, sizeof path, msg, sizeof msg) == 0);
    sh(damage, path, "");
    CHECK(hv_cache_lookup(&fx.d, &e, msg, sizeof msg) == HV_CACHE_MISS);
    CHECK_MSG(strstr(msg, why) && strstr(msg, path), "%s: %s", name, msg);
    CHECK(e.boundary == NULL);
    CHECK_MSG(get(&fx, &e, msg, sizeof msg) == HV_CACHE_COMPUTED, "%s", msg);
    CHECK_MSG(strstr(msg, "computed again"), "%s", msg);
    hv_cache_entry_free(&e);
    CHECK(runs(fx.count) == 2);
    CHECK(hv_cache_lookup(&fx.d, &e, msg, sizeof msg) == HV_CACHE_HIT); /* whole again */
    hv_cache_entry_free(&e);
    fixture_free(&fx);
}

TEST(a_truncated_entry_is_computed_again)
{
    damaged("truncated", "truncate -s 1000 '%s'%s", "not whole JSON");
}

TEST(an_edited_entry_is_computed_again)
{
    /* Still JSON, still a diagram: a boundary height changed, which only the hash can tell. */
    damaged("edited", "sed -i 's/\"height_ft\": 355.0/\"height_ft\": 255.0/' '%s'%s",
            "do not match their hash");
}

TEST(a_stale_entry_is_not_used)
{
    /* The entry of other inputs under this key's name (as a hash collision or a hand copy
     * would leave it): its recorded inputs give it away. */
    damaged("stale", "sed -i 's/\"intervals\": 30,/\"intervals\": 31,/' '%s'%s", "(stale)");
}

TEST(a_failed_computation_keeps_nothing)
{
    fixture fx;
    fixture_make(&fx, "fail");
    setenv("FAKE_HV_MODE", "fail", 1);
    hv_cache_entry e;
    char msg[1024];
    CHECK(get(&fx, &e, msg, sizeof msg) == HV_CACHE_FAILED);
    CHECK_MSG(strstr(msg, "exit 1") && strstr(msg, "failed on purpose"), "%s", msg);
    CHECK(files_in(fx.d.dir) == 0 && e.boundary == NULL);
    /* An executable that is not there. */
    setenv("FAKE_HV_MODE", "ok", 1);
    fx.d.exe = "/nonexistent/autorot";
    CHECK(get(&fx, &e, msg, sizeof msg) == HV_CACHE_FAILED);
    CHECK_MSG(strstr(msg, "exit 127"), "%s", msg);
    CHECK(files_in(fx.d.dir) == 0);
    fixture_free(&fx);
}

TEST(leftovers_of_a_killed_computation_are_removed)
{
    fixture fx;
    fixture_make(&fx, "leftovers");
    /* A process that is gone (forked and reaped), and its computation's output left behind. */
    const pid_t gone = fork();
    if (gone == 0) _exit(0);
    waitpid(gone, NULL, 0);
    char left[1200], mine[1200];
    snprintf(left, sizeof left, "%s/.hv-0123456789abcdef.%ld.part", fx.d.dir, (long)gone);
    snprintf(mine, sizeof mine, "%s/.hv-0123456789abcdef.%ld.part", fx.d.dir, (long)getpid());
    sh("touch '%s' '%s'", left, mine);
    hv_cache_entry e;
    char msg[1024];
    CHECK_MSG(get(&fx, &e, msg, sizeof msg) == HV_CACHE_COMPUTED, "%s", msg);
    hv_cache_entry_free(&e);
    struct stat st;
    CHECK(stat(left, &st) != 0); /* the dead process's: removed */
    CHECK(stat(mine, &st) == 0); /* a live process's (this one's): left alone */
    fixture_free(&fx);
}

/* ---- Cancelled from a worker thread (label "threads": also under ThreadSanitizer) ---------- */

typedef struct job {
    const hv_cache_def *d;
    atomic_int cancel, started;
    hv_cache_status st;
    hv_cache_entry e;
    char msg[1024];
} job;

static void on_progress(void *ctx, const char *stage, int done, int total)
{
    job *j = ctx;
    (void)done;
    (void)total;
    if (!strcmp(stage, "hover points")) atomic_store(&j->started, 1);
}

static void *worker(void *arg)
{
    job *j = arg;
    j->st = hv_cache_compute(j->d, on_progress, j, &j->cancel, &j->e, j->msg, sizeof j->msg);
    return NULL;
}

TEST(cancelled_from_another_thread)
{
    fixture fx;
    fixture_make(&fx, "cancel");
    setenv("FAKE_HV_MODE", "slow", 1); /* a child that would take 60 s */
    job *j = calloc(1, sizeof *j);
    j->d = &fx.d;
    pthread_t t;
    CHECK(pthread_create(&t, NULL, worker, j) == 0);
    /* The progress callback, on the worker's thread, says the child runs; then cancel. */
    for (int i = 0; i < 3000 && !atomic_load(&j->started); i++) usleep(10000);
    CHECK(atomic_load(&j->started));
    atomic_store(&j->cancel, 1);
    const double t0 = testkit_now_s();
    pthread_join(t, NULL);
    /* Polled every 0.1 s; a child left running would hold the worker for its 60 s. */
    CHECK_MSG(testkit_now_s() - t0 < 10.0, "the cancel took %.1f s", testkit_now_s() - t0);
    CHECK_MSG(j->st == HV_CACHE_CANCELLED, "%d: %s", j->st, j->msg);
    CHECK(files_in(fx.d.dir) == 0 && j->e.boundary == NULL);
    free(j);
    setenv("FAKE_HV_MODE", "ok", 1);
    fixture_free(&fx);
}

/* ---- The window's background (app/view/hv_background.h; label "threads") -------------------- */

/* Polls b until it reports something finished (or 10 s). */
static void poll_until_finished(hv_background *b, hv_background_report *r)
{
    for (int i = 0; i < 1000; i++) {
        hv_background_poll(b, r);
        if (r->finished || r->state == HV_BACKGROUND_IDLE) return;
        usleep(10000);
    }
}

TEST(the_background_computes_cancels_and_moves_on)
{
    fixture fx;
    fixture_make(&fx, "background");
    char msg[1024];
    hv_background *b = hv_background_create(msg, sizeof msg);
    CHECK_MSG(b != NULL, "%s", msg);
    if (!b) return;
    hv_background_report *r = calloc(1, sizeof *r);
    hv_background_poll(b, r);
    CHECK(r->state == HV_BACKGROUND_IDLE && !r->finished);
    /* A slow child: computing, its stage passed on from the worker; the same key again is the
     * same computation; a cancel stops it (polled every 0.1 s), nothing kept. */
    setenv("FAKE_HV_MODE", "slow", 1);
    CHECK(hv_background_start(b, &fx.d, msg, sizeof msg) == 1);
    CHECK(hv_background_start(b, &fx.d, msg, sizeof msg) == 0);
    for (int i = 0; i < 1000; i++) {
        hv_background_poll(b, r);
        if (r->progress[0]) break;
        usleep(10000);
    }
    CHECK(r->state == HV_BACKGROUND_COMPUTING && !r->finished);
    CHECK_STR(r->progress, "hover points 0/2");
    CHECK(strlen(r->key) == 16);
    hv_background_cancel(b);
    const double t0 = testkit_now_s();
    poll_until_finished(b, r);
    CHECK_MSG(r->finished && r->state == HV_BACKGROUND_CANCELLED, "state %s",
              hv_background_state_name(r->state));
    CHECK_MSG(testkit_now_s() - t0 < 5.0, "the cancel took %.1f s", testkit_now_s() - t0);
    hv_background_poll(b, r); /* said once */
    CHECK(r->state == HV_BACKGROUND_IDLE && !r->finished);
    CHECK(files_in(fx.d.dir) == 0);
    /* Another key while one computes (the next scenario: another aerodynamics here): the slow
     * one is cancelled, the new one runs after it and is handed over once. */
    CHECK(hv_background_start(b, &fx.d, msg, sizeof msg) == 1);
    for (int i = 0; i < 1000 && runs(fx.count) < 2; i++) usleep(10000); /* its child runs */
    setenv("FAKE_HV_MODE", "ok", 1);
    hv_cache_def other = fx.d;
    other.aero = MODEL_AERO_SIMPLE;
    CHECK(hv_background_start(b, &other, msg, sizeof msg) == 1);
    poll_until_finished(b, r);
    CHECK_MSG(r->finished && r->state == HV_BACKGROUND_DONE, "state %s: %s",
              hv_background_state_name(r->state), r->msg);
    CHECK(r->entry.n == 15 && r->entry.boundary != NULL && r->entry.computed);
    char key[17], path[1100];
    CHECK(hv_cache_key(&other, key, path, sizeof path, msg, sizeof msg) == 0);
    CHECK_STR(r->key, key);
    CHECK_STR(r->entry.path, path);
    hv_cache_entry_free(&r->entry);
    CHECK(runs(fx.count) == 3);
    CHECK(files_in(fx.d.dir) == 1); /* the new key's entry; the cancelled one left nothing */
    /* A failed computation: said, nothing kept. */
    setenv("FAKE_HV_MODE", "fail", 1);
    CHECK(hv_background_start(b, &fx.d, msg, sizeof msg) == 1);
    poll_until_finished(b, r);
    CHECK(r->finished && r->state == HV_BACKGROUND_FAILED && strstr(r->msg, "failed on purpose"));
    /* A scenario that does not load: no computation. */
    other.scenario_path = "/nonexistent/scenario.json";
    CHECK(hv_background_start(b, &other, msg, sizeof msg) == -1 && strstr(msg, "nonexistent"));
    /* Destroyed while a child computes: stopped, nothing left. */
    setenv("FAKE_HV_MODE", "slow", 1);
    CHECK(hv_background_start(b, &fx.d, msg, sizeof msg) == 1);
    for (int i = 0; i < 1000 && runs(fx.count) < 5; i++) usleep(10000);
    const double t1 = testkit_now_s();
    hv_background_destroy(b);
    CHECK_MSG(testkit_now_s() - t1 < 5.0, "the destroy took %.1f s", testkit_now_s() - t1);
    CHECK(files_in(fx.d.dir) == 1);
    setenv("FAKE_HV_MODE", "ok", 1);
    free(r);
    fixture_free(&fx);
}

/* ---- The real diagram ----------------------------------------------------------------------- */

typedef struct stages {
    int hover, boundary;
} stages;

static void count_stages(void *ctx, const char *stage, int done, int total)
{
    stages *s = ctx;
    (void)done;
    (void)total;
    s->hover += !strcmp(stage, "hover points");
    s->boundary += !strcmp(stage, "boundary");
}

TEST(a_real_coarse_diagram_through_autorot)
{
    const char *bin = getenv("AUTOROT_BIN");
    CHECK(bin != NULL);
    if (!bin) return;
    fixture fx;
    fixture_make(&fx, "real");
    fx.d.exe = bin;
    fx.d.intervals = 10; /* coarse and quick: the cache's mechanics, not the diagram's accuracy */
    fx.d.method = OCP_TRAPEZOIDAL;
    hv_cache_entry e;
    char msg[1024];
    stages s = {0, 0};
    const hv_cache_status st = hv_cache_get(&fx.d, count_stages, &s, NULL, &e, msg, sizeof msg);
    CHECK_MSG(st == HV_CACHE_COMPUTED, "%d: %s", st, msg);
    CHECK(s.hover >= 1 && s.boundary >= 1); /* the child's progress reached this thread */
    /* Against the 30-interval Hermite-Simpson diagram (tests/app/data/hv-s58.json: low hover
     * 12 ft, high hover 355 ft, knee 36.5 kt): 10 trapezoidal intervals measured 12 ft, 386 ft
     * and 40.8 kt; the bounds allow the coarse mesh's 10-15 % and nothing like a different
     * helicopter or a failed sweep (the paper's S-58 has its high hover near 400 ft). */
    CHECK_MSG(units_ft(e.low_hover_m) > 6 && units_ft(e.low_hover_m) < 24, "low hover %g ft",
              units_ft(e.low_hover_m));
    CHECK_MSG(fabs(units_ft(e.high_hover_m) / 355.0 - 1.0) < 0.2, "high hover %g ft",
              units_ft(e.high_hover_m));
    CHECK_MSG(fabs(units_kt(e.knee_speed_mps) / 36.5 - 1.0) < 0.25, "knee %g kt",
              units_kt(e.knee_speed_mps));
    CHECK(e.n >= 12);
    hv_cache_entry_free(&e);
    CHECK(hv_cache_lookup(&fx.d, &e, msg, sizeof msg) == HV_CACHE_HIT);
    hv_cache_entry_free(&e);
    fixture_free(&fx);
}

/* ---- replay and debrief read the cache ------------------------------------------------------ */

TEST(replay_and_debrief_use_the_cache)
{
    /* The cache the commands read: XDG_CACHE_HOME/autorot, seeded by the fake child with the
     * commands' own settings (the defaults) for the S-58 at 5900 kg and sea level, which every
     * shipped scenario flies. */
    char xdg[400], cache[500];
    snprintf(xdg, sizeof xdg, "%s/xdg-cache", tmp);
    snprintf(cache, sizeof cache, "%s/autorot", xdg);
    setenv("XDG_CACHE_HOME", xdg, 1);
    setenv("FAKE_HV_MODE", "ok", 1);
    setenv("FAKE_HV_DIAGRAM", diagram, 1);
    unsetenv("FAKE_HV_COUNT");
    char scen[600];
    snprintf(scen, sizeof scen, "%s/scenarios/default.json", src);
    hv_cache_def d;
    hv_cache_def_default(&d);
    d.scenario_path = scen;
    d.exe = fake;
    hv_cache_entry e;
    char msg[1024], args[1600], path[1100];
    CHECK_MSG(hv_cache_compute(&d, NULL, NULL, NULL, &e, msg, sizeof msg) == HV_CACHE_COMPUTED,
              "%s", msg);
    snprintf(path, sizeof path, "%s", e.path);
    CHECK(strncmp(path, cache, strlen(cache)) == 0);
    hv_cache_entry_free(&e);

    /* replay: the inset's diagram from the cache (AUTOROT_HV_COMPUTE=0 from ctest: none is
     * computed). */
    char frames[400], summary[500];
    snprintf(frames, sizeof frames, "%s/frames", tmp);
    snprintf(summary, sizeof summary, "%s/summary.json", frames);
    snprintf(args, sizeof args,
             "replay default --pilot hold --no-ghost --frames '%s' --size 160x90 --from 0 --to "
             "0.1",
             frames);
    cli_result *r = malloc(sizeof *r);
    CHECK_MSG(cli_run(r, tmp, args) == 0, "%s", r->err);
    json_error_t je;
    json_t *j = json_load_file(summary, 0, &je);
    CHECK(j != NULL);
    CHECK(j && !strcmp(json_string_value(json_object_get(j, "hv_source")), "cache"));
    CHECK(j && json_integer_value(json_object_get(j, "hv_boundary_points")) == 15);
    CHECK(j && !strcmp(json_string_value(json_object_get(j, "hv")), path));
    CHECK(j && json_is_string(json_object_get(j, "autorot_version")));
    json_decref(j);
    /* --no-hv: none. */
    snprintf(args, sizeof args,
             "replay default --pilot hold --no-ghost --no-hv --frames '%s' --size 160x90 --from 0 "
             "--to 0.1",
             frames);
    CHECK_MSG(cli_run(r, tmp, args) == 0, "%s", r->err);
    j = json_load_file(summary, 0, &je);
    CHECK(j && !strcmp(json_string_value(json_object_get(j, "hv_source")), "off"));
    CHECK(j && json_is_false(json_object_get(j, "hv_inset")));
    json_decref(j);

    /* debrief: the failure placed against the unsafe region (12 to 355 ft in hover): a hover
     * at 300 ft is inside, 70 kt at 400 ft outside. */
    static const struct {
        const char *scenario;
        bool inside;
    } cases[] = {{"hover-300ft", true}, {"default", false}};
    for (int i = 0; i < 2; i++) {
        char out[500];
        snprintf(out, sizeof out, "%s/debrief-%d.json", tmp, i);
        snprintf(args, sizeof args, "debrief %s --pilot hold --no-rate-limits -o '%s'",
                 cases[i].scenario, out);
        CHECK_MSG(cli_run(r, tmp, args) == 0, "%s: %s", args, r->err);
        j = json_load_file(out, 0, &je);
        const json_t *hv = json_object_get(json_array_get(json_object_get(j, "flights"), 0), "hv");
        CHECK_MSG(json_is_object(hv), "%s: no hv", cases[i].scenario);
        CHECK(json_is_boolean(json_object_get(hv, "inside_unsafe_region")) &&
              json_is_true(json_object_get(hv, "inside_unsafe_region")) == cases[i].inside);
        CHECK(j && !strcmp(json_string_value(json_object_get(j, "hv_source")), "cache"));
        CHECK(strstr(r->err, cases[i].inside ? "inside the H-V diagram's unsafe region"
                                             : "outside the H-V diagram's unsafe region"));
        json_decref(j);
    }

    /* A truncated entry: not used, said so, and (AUTOROT_HV_COMPUTE=0) not computed. */
    sh("truncate -s 500 '%s'%s", path, "");
    snprintf(args, sizeof args,
             "replay default --pilot hold --no-ghost --frames '%s' --size 160x90 --from 0 --to "
             "0.1",
             frames);
    CHECK_MSG(cli_run(r, tmp, args) == 0, "%s", r->err);
    CHECK_MSG(strstr(r->err, "not whole JSON"), "%s", r->err);
    j = json_load_file(summary, 0, &je);
    CHECK(j && !strcmp(json_string_value(json_object_get(j, "hv_source")), "none"));
    json_decref(j);
    free(r);
    unsetenv("XDG_CACHE_HOME");
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    const char *s = getenv("AUTOROT_SOURCE_DIR");
    snprintf(src, sizeof src, "%s", s ? s : ".");
    snprintf(fake, sizeof fake, "%s/tests/app/fake_hv.sh", src);
    snprintf(diagram, sizeof diagram, "%s/tests/app/data/hv-s58.json", src);
    snprintf(tmp, sizeof tmp, "/tmp/autorot-hv-cache-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    RUN(the_key_is_what_the_diagram_depends_on);
    RUN(a_second_use_does_not_compute_again);
    RUN(a_changed_helicopter_file_computes_again);
    RUN(a_truncated_entry_is_computed_again);
    RUN(an_edited_entry_is_computed_again);
    RUN(a_stale_entry_is_not_used);
    RUN(a_failed_computation_keeps_nothing);
    RUN(leftovers_of_a_killed_computation_are_removed);
    RUN(cancelled_from_another_thread);
    RUN(the_background_computes_cancels_and_moves_on);
    RUN(a_real_coarse_diagram_through_autorot);
    RUN(replay_and_debrief_use_the_cache);
    const int rc = TESTKIT_DONE();
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (rc == 0 && system(cmd) != 0) return 1;
    return rc;
}
