/* bench_logbook: the logbook with 10,000 flights (5 trainees, 8 lessons, the window's summary
 * and 6 standards each): `list` of the newest 50, `progress` of one trainee (2,000 flights), the
 * insert of one flight (one durable transaction), against the budgets (50, 200 and 20 ms), each
 * also as a ratio to floors measured in the same run on the same file: an empty write
 * transaction (SQLite's own cost) and a 4 KB write with fsync (the disk's). And the window's own
 * calls (app/fly/logbook.h: a flight's start and its end with a 1.2 MB recording), which queue
 * the database work for the writer thread: their time is what the logbook adds to a frame.
 *
 *   bench_logbook [--flights N] [--keep]
 */
#define _GNU_SOURCE
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <jansson.h>

#include "app/fly/logbook.h"
#include "sim/base/series.h"
#include "logbook/logbook.h"
#include "sim/files/scenario.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* This process's processor time (what the machine's load does not stretch). */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *const lessons[8] = {"power-failure-at-altitude", "glide",
                                       "straight-in-recovery",      "straight-in",
                                       "unannounced-cruise",        "hover-autorotation",
                                       "low-rotor-recovery",        "high-hover"};

/* A summary of the window's size (about 4 KB) with a lesson's six standards. */
static char *summary_of(int i)
{
    json_t *o = json_object();
    json_object_set_new(o, "scenario", json_string("scenarios/default.json"));
    json_object_set_new(o, "verdict", json_string(i % 7 ? "safe" : "hard"));
    json_object_set_new(o, "reason", json_string("within the touchdown limits"));
    json_object_set_new(o, "touchdown_w_fps", json_real(3.0 + (i % 13) * 0.4));
    json_object_set_new(o, "touchdown_u_kt", json_real(10.0 + (i % 11)));
    json_object_set_new(o, "touchdown_ellipse", json_real(0.4 + (i % 17) * 0.05));
    json_object_set_new(o, "rotor_min_percent", json_real(85.0 + (i % 9)));
    json_object_set_new(o, "e_star_first", json_real(0.29));
    json_object_set_new(o, "complete", json_true());
    char pad[2400];
    memset(pad, 'x', sizeof pad - 1);
    pad[sizeof pad - 1] = '\0';
    json_object_set_new(o, "live_ghost_words", json_string(pad)); /* the rest of the keys */
    json_t *flare = json_object(), *diff = json_object();
    json_object_set_new(diff, "collective_flare_start_height_ft", json_real((i % 21) - 10.0));
    json_object_set_new(flare, "difference", diff);
    json_object_set_new(o, "flare", flare);
    json_t *l = json_object(), *st = json_array();
    json_object_set_new(l, "name", json_string(lessons[i % 8]));
    json_object_set_new(l, "grade", json_integer(1 + i % 4));
    json_object_set_new(l, "passed", json_boolean(i % 4 != 0));
    static const char *const names[6] = {"entry delay",
                                         "glide airspeed",
                                         "rotor rpm minimum",
                                         "flare height",
                                         "touchdown rate of descent",
                                         "distance from the point"};
    for (int k = 0; k < 6; k++) {
        json_t *s = json_object();
        json_object_set_new(s, "name", json_string(names[k]));
        json_object_set_new(s, "measured", json_real(1.0 + k + (i % 5) * 0.1));
        json_object_set_new(s, "tolerance", json_real(2.0 + k));
        json_object_set_new(s, "met", json_boolean((i + k) % 3 != 0));
        json_array_append_new(st, s);
    }
    json_object_set_new(l, "standards", st);
    json_object_set_new(o, "lesson", l);
    char *text = json_dumps(o, JSON_COMPACT);
    json_decref(o);
    return text;
}

static int record(logbook *lb, int i, logbook_error *err)
{
    char uid[64], trainee[32], started[32];
    snprintf(uid, sizeof uid, "bench-%d", i);
    snprintf(trainee, sizeof trainee, "trainee %d", i % 5);
    /* One flight every 20 minutes from 2026-01-01. */
    const time_t t = (time_t)1767225600 + (time_t)i * 1200;
    struct tm tm;
    gmtime_r(&t, &tm);
    strftime(started, sizeof started, "%Y-%m-%dT%H:%M:%SZ", &tm);
    char *summary = summary_of(i);
    const logbook_start s = {.uid = uid,
                             .started_utc = started,
                             .trainee = trainee,
                             .lesson = lessons[i % 8],
                             .scenario = "/x/scenarios/default.json",
                             .scenario_hash = "3f9f613c07c86233",
                             .autorot_version = "bench",
                             .recording = "recordings/none.csv"};
    char hash[17];
    snprintf(hash, sizeof hash, "%016x", (unsigned)i);
    const logbook_end e = {.uid = uid,
                           .summary_json = summary,
                           .recording = "recordings/none.csv",
                           .recording_hash = hash,
                           .recording_partial = 0};
    const int rc = logbook_record_flight(lb, &s, &e, NULL, err);
    free(summary);
    return rc;
}

static void print_line(const char *what, series *s, double cpu_ms, double floor_ms,
                       const char *floor_name, double budget_ms)
{
    const double p50 = series_quantile(s, 0.5), p99 = series_quantile(s, 0.99);
    printf("  %-36s p50 %8.3f ms  p99 %8.3f ms  cpu %7.3f ms  (%6.1fx the %s)", what, p50, p99,
           cpu_ms, p50 / floor_ms, floor_name);
    if (budget_ms > 0)
        printf("   budget %g ms: %s", budget_ms, p99 <= budget_ms ? "met" : "MISSED");
    printf("\n");
}

int main(int argc, char **argv)
{
    int flights = 10000;
    bool keep = false;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--flights") && i + 1 < argc)
            flights = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--keep"))
            keep = true;
        else {
            fprintf(stderr, "usage: bench_logbook [--flights N] [--keep]\n");
            return 2;
        }
    }
    char dir[] = "/var/tmp/autorot-bench-logbook-XXXXXX";
    if (!mkdtemp(dir)) return 1;
    char file[200];
    snprintf(file, sizeof file, "%s/logbook.sqlite", dir);
    logbook_def d;
    logbook_def_default(&d);
    d.path = file;
    logbook_error err;
    logbook *lb = logbook_open(&d, &err);
    if (!lb) {
        fprintf(stderr, "bench_logbook: %s\n", err.message);
        return 1;
    }
    /* The fill: one durable transaction per flight, as every writer makes them. */
    const double t_fill = now_s();
    for (int i = 0; i < flights; i++)
        if (record(lb, i, &err)) {
            fprintf(stderr, "bench_logbook: %s\n", err.message);
            return 1;
        }
    const double fill_s = now_s() - t_fill;
    struct stat st;
    stat(file, &st);
    printf("bench_logbook: %d flights (5 trainees, 8 lessons, 6 standards each), filled in %.1f s "
           "(%.2f ms a flight), file %.1f MB\n",
           flights, fill_s, 1e3 * fill_s / flights, (double)st.st_size / 1e6);
    /* Floors. */
    series empty = {0}, disk = {0};
    char probe[300];
    snprintf(probe, sizeof probe, "%s/fsync-probe", dir);
    char block[4096];
    memset(block, 'a', sizeof block);
    for (int i = 0; i < 100; i++) {
        double t0 = now_s();
        logbook_check_writable(lb, &err);
        series_push(&empty, 1e3 * (now_s() - t0));
        t0 = now_s();
        const int fd = open(probe, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            if (write(fd, block, sizeof block) != (ssize_t)sizeof block) perror("write");
            fsync(fd);
            close(fd);
        }
        series_push(&disk, 1e3 * (now_s() - t0));
    }
    const double empty_ms = series_quantile(&empty, 0.5), disk_ms = series_quantile(&disk, 0.5);
    printf("  floor: empty write transaction       p50 %8.3f ms  p99 %8.3f ms\n", empty_ms,
           series_quantile(&empty, 0.99));
    printf("  floor: 4 KB write and fsync          p50 %8.3f ms  p99 %8.3f ms\n", disk_ms,
           series_quantile(&disk, 0.99));
    /* list --last 50 */
    series list = {0};
    double c0 = cpu_s();
    for (int i = 0; i < 50; i++) {
        const logbook_filter f = {.last = 50};
        logbook_flight *v;
        long n;
        const double t0 = now_s();
        if (logbook_list(lb, &f, &v, &n, &err) || n != 50) {
            fprintf(stderr, "bench_logbook: list: %s\n", err.message);
            return 1;
        }
        series_push(&list, 1e3 * (now_s() - t0));
        free(v);
    }
    print_line("list, the newest 50", &list, 1e3 * (cpu_s() - c0) / 50, empty_ms,
               "empty transaction", 50);
    /* progress of one trainee */
    series prog = {0};
    long points = 0;
    c0 = cpu_s();
    for (int i = 0; i < 20; i++) {
        logbook_progress p;
        const double t0 = now_s();
        if (logbook_progress_get(lb, "trainee 3", &p, &err)) {
            fprintf(stderr, "bench_logbook: progress: %s\n", err.message);
            return 1;
        }
        series_push(&prog, 1e3 * (now_s() - t0));
        points = p.n_points;
        logbook_progress_free(&p);
    }
    char label[64];
    snprintf(label, sizeof label, "progress, one trainee (%ld)", points);
    print_line(label, &prog, 1e3 * (cpu_s() - c0) / 20, empty_ms, "empty transaction", 200);
    /* insert one flight */
    series ins = {0};
    c0 = cpu_s();
    for (int i = 0; i < 50; i++) {
        const double t0 = now_s();
        if (record(lb, flights + i, &err)) {
            fprintf(stderr, "bench_logbook: insert: %s\n", err.message);
            return 1;
        }
        series_push(&ins, 1e3 * (now_s() - t0));
    }
    print_line("insert one flight", &ins, 1e3 * (cpu_s() - c0) / 50, disk_ms, "fsync", 20);
    logbook_close(lb);
    /* The window's calls, the writer thread behind them. */
    scenario *sc = malloc(sizeof *sc);
    file_error fe;
    if (!sc || scenario_load("scenarios/default.json", sc, &fe)) {
        fprintf(stderr, "bench_logbook: run from the source tree (scenarios/default.json)\n");
        return 1;
    }
    char msg[1700];
    int status;
    fly_logbook *w = fly_logbook_open(file, "window", msg, sizeof msg, &status);
    if (!w) {
        fprintf(stderr, "bench_logbook: %s\n", msg);
        return 1;
    }
    char *rec = malloc(1200000);
    memset(rec, '7', 1200000);
    series start = {0}, finish = {0};
    for (int i = 0; i < 20; i++) {
        logbook_entry e;
        double t0 = now_s();
        if (fly_logbook_flight_start(w, sc, lessons[i % 8], "keyboard", "scenario", &e, msg,
                                     sizeof msg)) {
            fprintf(stderr, "bench_logbook: %s\n", msg);
            return 1;
        }
        series_push(&start, 1e3 * (now_s() - t0));
        FILE *f = fopen(e.recording, "w");
        if (f) {
            rec[0] = (char)('a' + i); /* each flight its own recording */
            fwrite(rec, 1, 1200000, f);
            fputs("\n# end 1 steps\n", f); /* complete, as a landed flight's */
            fclose(f);
        }
        char *text = summary_of(i);
        json_error_t je;
        json_t *o = json_loads(text, 0, &je);
        free(text);
        t0 = now_s();
        if (fly_logbook_flight_finish(w, &e, o, msg, sizeof msg))
            fprintf(stderr, "bench_logbook: %s\n", msg);
        series_push(&finish, 1e3 * (now_s() - t0));
        json_decref(o);
    }
    const double t_close = now_s();
    if (fly_logbook_close(w, msg, sizeof msg)) fprintf(stderr, "bench_logbook: %s\n", msg);
    const double close_ms = 1e3 * (now_s() - t_close);
    print_line("window: a flight's start", &start, NAN, empty_ms, "empty transaction", 0);
    print_line("window: its end (1.2 MB hashed)", &finish, NAN, empty_ms, "empty transaction", 0);
    printf("  window: quit, the queue written      %8.3f ms\n", close_ms);
    free(rec);
    free(sc);
    free(empty.v);
    free(disk.v);
    free(list.v);
    free(prog.v);
    free(ins.v);
    free(start.v);
    free(finish.v);
    char cmd[300];
    if (keep) {
        printf("  kept %s\n", dir);
    } else {
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        if (system(cmd) != 0) return 1;
    }
    return 0;
}
