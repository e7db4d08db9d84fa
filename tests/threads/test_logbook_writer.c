/* test_logbook_writer: the window's logbook thread (logbook/logbook_writer.h), as the window uses
 * it: each flight's lock taken, its start queued, its recording streamed and stored by hash, its
 * end queued with the lock, while the caller polls for errors; then every row is complete, no
 * lock or streamed file is left, and the calls never waited for a commit. Run under
 * ThreadSanitizer by scripts/test (label "threads"). */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include <dirent.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "logbook/logbook.h"
#include "logbook/logbook_writer.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int count_files(const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (!strncmp(e->d_name, prefix, strlen(prefix))) n++;
    if (d) closedir(d);
    return n;
}

TEST(flights_through_the_writer_thread)
{
    char dir[] = "/tmp/autorot-test-logbook-writer-XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    char file[200];
    snprintf(file, sizeof file, "%s/logbook.sqlite", dir);
    logbook_def d;
    logbook_def_default(&d);
    d.path = file;
    logbook_error err;
    logbook *lb = logbook_open(&d, &err);
    CHECK_MSG(lb != NULL, "%s", err.message);
    if (!lb) return;
    char lbfile[LOGBOOK_PATH_MAX];
    snprintf(lbfile, sizeof lbfile, "%s", logbook_path(lb));
    logbook_writer *w = logbook_writer_start(lb, &err);
    CHECK(w != NULL);
    if (!w) return;
    const int flights = 60;
    double worst_call_s = 0.0;
    for (int i = 0; i < flights; i++) {
        char uid[LOGBOOK_UID_MAX];
        logbook_new_uid(uid, sizeof uid);
        const logbook_start s = {.uid = uid,
                                 .trainee = i % 2 ? "frank" : "grace",
                                 .scenario = "/x/scenarios/default.json",
                                 .scenario_hash = "3f9f613c07c86233",
                                 .autorot_version = "test"};
        logbook_lock lock;
        CHECK(logbook_lock_flight(lbfile, &s, &lock, &err) == 0);
        const logbook_start s2 = {.uid = uid,
                                  .trainee = s.trainee,
                                  .scenario = s.scenario,
                                  .scenario_hash = s.scenario_hash,
                                  .autorot_version = s.autorot_version,
                                  .recording = lock.recording};
        double t0 = now_s();
        CHECK(logbook_writer_begin(w, &s2) == 0);
        double dt = now_s() - t0;
        worst_call_s = dt > worst_call_s ? dt : worst_call_s;
        FILE *f = fopen(lock.recording, "w");
        if (f) {
            fprintf(f, "# autorot-recording format_version 2\nstep\n%d\n# end 1 steps\n", i);
            fclose(f);
        }
        char rel[LOGBOOK_PATH_MAX], hash[17], stored[LOGBOOK_PATH_MAX + 300];
        CHECK(logbook_store_recording(lbfile, lock.recording, rel, sizeof rel, hash, &err) == 0);
        snprintf(stored, sizeof stored, "%s/%s", dir, rel);
        const logbook_end e = {.uid = uid,
                               .summary_json = "{\"verdict\": \"safe\", \"complete\": true}",
                               .recording = stored,
                               .recording_hash = hash,
                               .recording_partial = -1};
        t0 = now_s();
        CHECK(logbook_writer_finish(w, &s2, &e, &lock) == 0);
        dt = now_s() - t0;
        worst_call_s = dt > worst_call_s ? dt : worst_call_s;
        CHECK(lock.fd == -1); /* the writer has it now */
        logbook_error taken;
        CHECK(!logbook_writer_take_error(w, &taken));
    }
    logbook_writer_wait(w);
    long written, failed;
    logbook_writer_counts(w, &written, &failed);
    CHECK_MSG(written == 2 * flights && failed == 0, "%ld written, %ld failed", written, failed);
    CHECK(logbook_writer_stop(w, &err) == 0);
    /* The calls queue and return: a durable commit (an fsync) takes milliseconds, a call far
     * less; 20 ms is the insert budget, and the bound even under a sanitizer on a loaded
     * machine. */
    CHECK_MSG(worst_call_s < 0.02, "a call took %.4f s", worst_call_s);
    char rec_dir[300];
    snprintf(rec_dir, sizeof rec_dir, "%s/recordings", dir);
    CHECK(count_files(rec_dir, "flying-") == 0);
    d.create = false;
    lb = logbook_open(&d, &err);
    CHECK(lb != NULL);
    logbook_flight *v;
    long n;
    const logbook_filter all = {0};
    CHECK(lb && logbook_list(lb, &all, &v, &n, &err) == 0 && n == flights);
    int done = 0;
    for (long i = 0; i < n; i++) done += !strcmp(v[i].state, "done") && v[i].recording_hash[0];
    CHECK(done == flights);
    free(v);
    logbook_close(lb);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0);
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    RUN(flights_through_the_writer_thread);
    return TESTKIT_DONE();
}
