/* test_logbook: the logbook room (logbook/logbook.h) on real SQLite files, checked from outside
 * with the sqlite3 tool:
 *  - a new file: schema version, application id, the write-ahead log; a flight's summary
 *    filling its columns and grades, the standards' bands, the lessons hook's best grade;
 *  - the migration of a version-1 file (tests/logbook/v1-logbook.sql, frozen) to the current
 *    schema: data kept, the new columns filled from the old, the same tables as a new file;
 *  - refusals, each leaving the file's bytes as they were: not SQLite, another program's SQLite,
 *    a damaged one, a newer schema;
 *  - two processes writing at once (no row lost), a flight of a killed process marked
 *    interrupted with its partial recording (and one whose row never got in), a live flight
 *    left alone, a read-only folder, a full disk (RLIMIT_FSIZE): PRAGMA integrity_check says ok
 *    after each;
 *  - importing a directory logbook twice.
 */
#define _GNU_SOURCE
#include "testkit.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "logbook/logbook.h"
#include "logbook_testkit.h"

static char tmp[256];

/* One value from the sqlite3 tool (a fresh process: what another program sees). */
static void sql(const char *file, const char *query, char *out, size_t size)
{
    if (sh(out, size, "sqlite3 '%s' \"%s\" 2>&1", file, query) != 0)
        fprintf(stderr, "sqlite3 %s: %s: %s\n", file, query, out);
}

static void path_in(char *out, size_t size, const char *name)
{
    snprintf(out, size, "%s/%s", tmp, name);
}

static void fresh(char *out, size_t size, const char *name)
{
    path_in(out, size, name);
    sh(NULL, 0, "rm -rf '%s' && mkdir -p '%s'", out, out);
}

static logbook *open_at(const char *path, bool create, logbook_error *err)
{
    logbook_def d;
    logbook_def_default(&d);
    d.path = path;
    d.create = create;
    return logbook_open(&d, err);
}

static char file_hash_hex[17];
static const char *hash_of(const char *path)
{
    if (logbook_hash_file(path, file_hash_hex)) snprintf(file_hash_hex, 17, "none");
    return file_hash_hex;
}

/* A summary as the window writes it, with a lesson's grade. */
static const char summary_graded[] =
    "{\"scenario\": \"scenarios/default.json\", \"verdict\": \"safe\", \"reason\": \"within "
    "limits\", \"touchdown_u_kt\": 12.5, \"touchdown_w_fps\": 4.25, \"touchdown_pitch_deg\": 3.5,"
    " \"touchdown_rotor_rpm\": 205.0, \"touchdown_ellipse\": 0.61, \"rotor_min_percent\": 88.5,"
    " \"e_star_first\": 0.29, \"e_star_min\": 0.28, \"optimal_touchdown_ellipse\": 0.3,"
    " \"safe_landing_lost\": null, \"complete\": true, \"input_device\": \"joystick 0\","
    " \"failure\": \"scenario\", \"flare\": {\"pilot\": {\"collective_flare_start_height_ft\": "
    "55.0}, \"optimal\": {\"collective_flare_start_height_ft\": 47.0}, \"difference\": "
    "{\"collective_flare_start_height_ft\": 8.0}},"
    " \"lesson\": {\"name\": \"straight-in\", \"grade\": 3, \"passed\": true, \"standards\": ["
    "{\"name\": \"entry delay\", \"measure\": \"entry_delay\", \"measured\": 0.9, \"tolerance\": "
    "1.5, \"unit\": \"s\", \"met\": true},"
    "{\"name\": \"glide airspeed\", \"measured\": 58, \"tolerance\": {\"target_kt\": 60, "
    "\"plus_minus_kt\": 5}, \"unit\": \"kt\", \"met\": true},"
    "{\"name\": \"touchdown rate of descent\", \"measured\": 4.25, \"tolerance\": [0, 5], "
    "\"met\": true},"
    "{\"name\": \"distance from the point\", \"measured\": 40, \"tolerance\": {\"max_ft\": 30}, "
    "\"met\": false}]}}";

static logbook_start a_start(const char *uid, const char *trainee, const char *lesson,
                             const char *started)
{
    return (logbook_start){.uid = uid,
                           .started_utc = started,
                           .trainee = trainee,
                           .lesson = lesson,
                           .scenario = "/x/scenarios/default.json",
                           .scenario_name = "Level flight",
                           .scenario_hash = "3f9f613c07c86233",
                           .helicopter = "/x/scenarios/helicopters/s58.json",
                           .helicopter_hash = "6ef5a1274510d0be",
                           .autorot_version = "test",
                           .input_device = "keyboard",
                           .failure_mode = "scenario",
                           .recording = "recordings/none.csv"};
}

TEST(new_file_and_a_graded_flight)
{
    char dir[400], file[500], out[512];
    fresh(dir, sizeof dir, "new");
    snprintf(file, sizeof file, "%s/sub/logbook.sqlite", dir);
    logbook_error err;
    logbook *lb = open_at(file, true, &err);
    CHECK_MSG(lb != NULL, "%s", err.message);
    if (!lb) return;
    CHECK(logbook_opened_version(lb) == 0);
    const logbook_start s = a_start("u1", "alice", NULL, "2026-03-01T10:00:00Z");
    CHECK(logbook_flight_begin(lb, &s, &err) == 0);
    /* The row is there, flying, for anyone who looks while it flies. */
    sql(file, "SELECT state FROM flights WHERE uid = 'u1'", out, sizeof out);
    CHECK_STR(out, "flying");
    const logbook_end e = {.uid = "u1",
                           .summary_json = summary_graded,
                           .recording = "recordings/abc.csv",
                           .recording_hash = "0123456789abcdef",
                           .recording_partial = -1};
    CHECK_MSG(logbook_flight_finish(lb, &e, &err) == 0, "%s", err.message);
    logbook_close(lb);
    sql(file, "PRAGMA user_version", out, sizeof out);
    CHECK_STR(out, "2");
    sql(file, "PRAGMA application_id", out, sizeof out);
    CHECK(atoi(out) == LOGBOOK_APPLICATION_ID);
    sql(file, "PRAGMA journal_mode", out, sizeof out);
    CHECK_STR(out, "wal");
    check_integrity(file);
    lb = open_at(file, false, &err);
    CHECK(lb != NULL);
    if (!lb) return;
    logbook_flight *v;
    long n;
    const logbook_filter all = {0};
    CHECK(logbook_list(lb, &all, &v, &n, &err) == 0 && n == 1);
    if (n == 1) {
        const logbook_flight *f = &v[0];
        CHECK_STR(f->state, "done");
        CHECK_STR(f->trainee, "alice");
        CHECK_STR(f->lesson, "straight-in"); /* from the summary's lesson object */
        CHECK_STR(f->verdict, "safe");
        CHECK_STR(f->grade, "3");
        CHECK(f->passed == 1 && f->recording_partial == 0);
        CHECK(f->touchdown_w_fps == 4.25 && f->touchdown_ellipse == 0.61);
        CHECK(f->flare_start_difference_ft == 8.0 && f->optimal_flare_start_height_ft == 47.0);
        CHECK(f->rotor_min_percent == 88.5);
        CHECK(f->entry_delay_s == 0.9); /* from its standard */
        CHECK(isnan(f->safe_landing_lost_s));
        char want[600];
        snprintf(want, sizeof want, "%s/recordings/abc.csv", logbook_dir(lb));
        CHECK_STR(f->recording, want);
        logbook_grade *g;
        int ng;
        CHECK(logbook_grades(lb, f->id, &g, &ng, &err) == 0 && ng == 4);
        if (ng == 4) {
            /* The bands: a number is an upper limit, a target and plus-minus a band around it,
             * [lo, hi] as given, a max alone an upper limit. */
            CHECK(isnan(g[0].low) && g[0].high == 1.5);
            CHECK(g[1].low == 55 && g[1].high == 65);
            CHECK(g[2].low == 0 && g[2].high == 5);
            CHECK(isnan(g[3].low) && g[3].high == 30 && !g[3].met);
        }
        free(g);
    }
    free(v);
    /* The lessons hook: the best grade of each lesson (a passed 2 beats a failed 4; the newer of
     * equals). */
    const char *more[][4] = {{"u2", "2026-03-02T10:00:00Z", "4", "false"},
                             {"u3", "2026-03-03T10:00:00Z", "2", "true"},
                             {"u4", "2026-03-04T10:00:00Z", "3", "true"}};
    for (int i = 0; i < 3; i++) {
        char sj[256];
        snprintf(sj, sizeof sj,
                 "{\"verdict\": \"safe\", \"lesson\": {\"grade\": %s, \"passed\": %s}}", more[i][2],
                 more[i][3]);
        const logbook_start s2 =
            a_start(more[i][0], "alice", i == 2 ? "glide" : "straight-in", more[i][1]);
        const logbook_end e2 = {.uid = more[i][0], .summary_json = sj, .recording_partial = 0};
        bool skipped;
        CHECK(logbook_record_flight(lb, &s2, &e2, &skipped, &err) == 0 && !skipped);
    }
    logbook_lesson_best *b;
    int nb;
    CHECK(logbook_best_grades(lb, "alice", &b, &nb, &err) == 0 && nb == 2);
    if (nb == 2) {
        CHECK_STR(b[0].lesson, "glide");
        CHECK_STR(b[0].grade, "3");
        CHECK_STR(b[1].lesson, "straight-in");
        CHECK_STR(b[1].grade, "3"); /* u1's passed 3, above u3's passed 2 and u2's failed 4 */
        CHECK(b[1].attempts == 3 && b[1].passed == 1);
    }
    free(b);
    CHECK(logbook_best_grades(lb, "nobody", &b, &nb, &err) == 0 && nb == 0);
    /* The one-call form `autorot lessons` uses: the default trainee (alice, the last used). */
    char who[64];
    CHECK(logbook_best_grades_at(file, NULL, who, sizeof who, &b, &nb, &err) == 0 && nb == 2);
    CHECK_STR(who, "alice");
    free(b);
    char nofile[600];
    snprintf(nofile, sizeof nofile, "%s/none/logbook.sqlite", dir);
    CHECK(logbook_best_grades_at(nofile, "alice", NULL, 0, &b, &nb, &err) == 0 && nb == 0);
    /* Progress: the attempts in order, the bands of the newest standards. */
    logbook_progress p;
    CHECK(logbook_progress_get(lb, "alice", &p, &err) == 0);
    CHECK(p.n_points == 4 && p.n_lessons == 2);
    CHECK(p.band_high[LOGBOOK_ENTRY_DELAY] == 1.5 && p.band_high[LOGBOOK_TOUCHDOWN_DESCENT] == 5);
    CHECK(p.points[0].value[LOGBOOK_FLARE_START] == 8.0);
    logbook_progress_free(&p);
    CHECK(logbook_progress_get(lb, "nobody", &p, &err) == -1 && err.status == LOGBOOK_NOT_FOUND);
    logbook_close(lb);
    check_integrity(file);
}

/* Columns of every table, as the sqlite3 tool lists them. */
static void columns(const char *file, char *out, size_t size)
{
    sql(file,
        "SELECT m.name || '.' || p.name || ':' || p.type FROM sqlite_master m, "
        "pragma_table_info(m.name) p WHERE m.type = 'table' ORDER BY m.name, p.cid",
        out, size);
}

TEST(migration_from_version_1)
{
    char dir[400], file[500], fresh_file[500], out[4096], want[4096];
    fresh(dir, sizeof dir, "v1");
    snprintf(file, sizeof file, "%s/logbook.sqlite", dir);
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    CHECK(sh(out, sizeof out, "sqlite3 '%s' < '%s/tests/logbook/v1-logbook.sql' 2>&1", file,
             src ? src : ".") == 0);
    sql(file, "PRAGMA user_version", out, sizeof out);
    CHECK_STR(out, "1");
    logbook_error err;
    logbook *lb = open_at(file, false, &err);
    CHECK_MSG(lb != NULL, "%s", err.message);
    if (!lb) return;
    CHECK(logbook_opened_version(lb) == 1);
    logbook_flight f;
    CHECK(logbook_get(lb, 1, &f, NULL, &err) == 0);
    CHECK(f.rotor_min_percent == 79.77 && f.touchdown_w_fps == 26.9); /* from its summary */
    CHECK_STR(f.verdict, "crash");
    CHECK(logbook_get(lb, 2, &f, NULL, &err) == 0);
    CHECK(f.entry_delay_s == 0.8 && f.rotor_min_percent == 91.5);
    CHECK(logbook_get(lb, 3, &f, NULL, &err) == 0);
    CHECK_STR(f.state, "interrupted");
    CHECK(f.recording_partial == 1);
    logbook_grade *g;
    int ng;
    CHECK(logbook_grades(lb, 2, &g, &ng, &err) == 0 && ng == 4);
    if (ng == 4) {
        CHECK(isnan(g[0].low) && g[0].high == 1.5);
        CHECK(g[1].low == 55 && g[1].high == 65);
        CHECK(g[2].low == 90 && g[2].high == 110);
        CHECK(isnan(g[3].low) && g[3].high == 5);
    }
    free(g);
    logbook_progress p;
    CHECK(logbook_progress_get(lb, "alice", &p, &err) == 0);
    CHECK(p.band_high[LOGBOOK_ENTRY_DELAY] == 1.5);
    CHECK(p.band_low[LOGBOOK_ROTOR_MIN] == 90 && p.band_high[LOGBOOK_TOUCHDOWN_DESCENT] == 5);
    logbook_progress_free(&p);
    logbook_lesson_best *b;
    int nb;
    CHECK(logbook_best_grades(lb, "alice", &b, &nb, &err) == 0 && nb == 1);
    if (nb == 1) CHECK_STR(b[0].grade, "3");
    free(b);
    logbook_close(lb);
    sql(file, "PRAGMA user_version", out, sizeof out);
    CHECK_STR(out, "2");
    sql(file, "SELECT grade_value FROM flights WHERE id = 2", out, sizeof out);
    CHECK_STR(out, "3.0");
    check_integrity(file);
    /* The migrated file has the tables and columns of a new one. */
    snprintf(fresh_file, sizeof fresh_file, "%s/new.sqlite", dir);
    lb = open_at(fresh_file, true, &err);
    logbook_close(lb);
    columns(file, out, sizeof out);
    columns(fresh_file, want, sizeof want);
    CHECK_MSG(!strcmp(out, want), "migrated:\n%s\nnew:\n%s", out, want);
    CHECK(strstr(want, "flights.entry_delay_s:REAL") && strstr(want, "grades.key_measure"));
}

TEST(refused_files_are_left_as_they_were)
{
    char dir[400], file[500], out[512], before[17];
    fresh(dir, sizeof dir, "refuse");
    logbook_error err;
    /* Not SQLite. */
    snprintf(file, sizeof file, "%s/notes.txt", dir);
    sh(NULL, 0, "printf 'my flight notes\\n' > '%s'", file);
    snprintf(before, sizeof before, "%s", hash_of(file));
    CHECK(open_at(file, true, &err) == NULL && err.status == LOGBOOK_REFUSED);
    CHECK(strstr(err.message, "notes.txt") && strstr(err.message, "not an autorot logbook"));
    CHECK_STR(hash_of(file), before);
    /* Another program's SQLite. */
    snprintf(file, sizeof file, "%s/other.sqlite", dir);
    sql(file, "CREATE TABLE photos (id INTEGER); INSERT INTO photos VALUES (1)", out, sizeof out);
    snprintf(before, sizeof before, "%s", hash_of(file));
    CHECK(open_at(file, true, &err) == NULL && err.status == LOGBOOK_REFUSED);
    CHECK(strstr(err.message, "other.sqlite") && strstr(err.message, "another program"));
    CHECK_STR(hash_of(file), before);
    check_integrity(file);
    /* A newer schema. */
    snprintf(file, sizeof file, "%s/newer.sqlite", dir);
    logbook *lb = open_at(file, true, &err);
    logbook_close(lb);
    sql(file, "PRAGMA user_version = 3", out, sizeof out);
    snprintf(before, sizeof before, "%s", hash_of(file));
    CHECK(open_at(file, true, &err) == NULL && err.status == LOGBOOK_REFUSED);
    CHECK(strstr(err.message, "newer.sqlite") && strstr(err.message, "version 3"));
    CHECK_STR(hash_of(file), before);
    check_integrity(file);
    /* A damaged one: the first page's b-tree overwritten past the header. */
    snprintf(file, sizeof file, "%s/damaged.sqlite", dir);
    lb = open_at(file, true, &err);
    logbook_close(lb);
    sh(NULL, 0,
       "printf 'XXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXX' | dd of='%s' bs=1 seek=100 "
       "conv=notrunc 2>/dev/null",
       file);
    snprintf(before, sizeof before, "%s", hash_of(file));
    CHECK(open_at(file, true, &err) == NULL && err.status == LOGBOOK_REFUSED);
    CHECK_MSG(strstr(err.message, "damaged.sqlite") != NULL, "%s", err.message);
    CHECK_STR(hash_of(file), before);
    /* A directory. */
    CHECK(open_at(dir, true, &err) == NULL && err.status == LOGBOOK_REFUSED);
    CHECK(strstr(err.message, "is a directory") && strstr(err.message, "logbook import"));
}

/* Each child writes n flights, in turns of begin and finish and whole records. */
static void writer_child(const char *file, int who, int n)
{
    logbook_error err;
    logbook *lb = open_at(file, true, &err);
    if (!lb) _exit(10);
    for (int i = 0; i < n; i++) {
        char uid[64], trainee[32];
        snprintf(uid, sizeof uid, "w%d-%d", who, i);
        snprintf(trainee, sizeof trainee, "writer %d", who);
        const logbook_start s = a_start(uid, trainee, "glide", NULL);
        const logbook_end e = {.uid = uid, .summary_json = summary_graded, .recording_partial = 0};
        if (i % 2) {
            if (logbook_flight_begin(lb, &s, &err) || logbook_flight_finish(lb, &e, &err))
                _exit(11);
        } else if (logbook_record_flight(lb, &s, &e, NULL, &err)) {
            _exit(12);
        }
    }
    logbook_close(lb);
    _exit(0);
}

TEST(two_concurrent_writers_lose_no_row)
{
    char dir[400], file[500], out[256];
    fresh(dir, sizeof dir, "writers");
    snprintf(file, sizeof file, "%s/logbook.sqlite", dir);
    /* Both start on a file that does not exist yet: the creation is raced too. */
    const int n = 150;
    pid_t pids[2];
    for (int w = 0; w < 2; w++) {
        pids[w] = fork();
        if (pids[w] == 0) writer_child(file, w, n);
    }
    for (int w = 0; w < 2; w++) {
        int st;
        waitpid(pids[w], &st, 0);
        CHECK_MSG(WIFEXITED(st) && WEXITSTATUS(st) == 0, "writer %d: status %d", w,
                  WIFEXITED(st) ? WEXITSTATUS(st) : -1);
    }
    sql(file, "SELECT count(*) FROM flights WHERE state = 'done'", out, sizeof out);
    CHECK_MSG(atoi(out) == 2 * n, "%s flights, not %d", out, 2 * n);
    sql(file, "SELECT count(*) FROM grades", out, sizeof out);
    CHECK(atoi(out) == 2 * n * 4);
    sql(file, "SELECT count(*) FROM trainees", out, sizeof out);
    CHECK_STR(out, "2");
    check_integrity(file);
}

/* A partial recording's bytes. */
static void write_partial(const char *path, int rows)
{
    FILE *f = fopen(path, "w");
    if (!f) return;
    fprintf(f, "# autorot-recording format_version 2\n# scenario_hash 3f9f613c07c86233\n"
               "step,collective_rad,cyclic_rad,failure\n");
    for (int i = 0; i < rows; i++) fprintf(f, "%d,0.14,-0.03,0\n", i);
    fclose(f);
}

TEST(a_killed_flight_comes_back_interrupted)
{
    char dir[400], file[500], out[512];
    fresh(dir, sizeof dir, "killed");
    snprintf(file, sizeof file, "%s/logbook.sqlite", dir);
    logbook_error err;
    logbook *lb = open_at(file, true, &err);
    logbook_close(lb);
    /* Two children fly a flight each and are killed mid-flight: one after its row got in, one
     * before (its row comes from the lock file). */
    pid_t pids[2];
    for (int k = 0; k < 2; k++) {
        int fds[2];
        CHECK(pipe(fds) == 0);
        const pid_t pid = fork();
        if (pid == 0) {
            close(fds[0]);
            logbook_def d;
            logbook_def_default(&d);
            d.path = file;
            d.create = false;
            d.recover = false; /* the parent's opens are the ones that count them */
            logbook *c = logbook_open(&d, &err);
            char uid[32];
            snprintf(uid, sizeof uid, "kill-%d", k);
            const logbook_start s = a_start(uid, "carol", "straight-in", NULL);
            logbook_lock lock;
            if (!c || logbook_lock_flight(logbook_path(c), &s, &lock, &err)) _exit(20);
            if (k == 0 && logbook_flight_begin(c, &s, &err)) _exit(21);
            write_partial(lock.recording, 500 + k);
            if (write(fds[1], "x", 1) != 1) _exit(22);
            pause();
            _exit(0);
        }
        close(fds[1]);
        char x;
        CHECK(read(fds[0], &x, 1) == 1);
        close(fds[0]);
        pids[k] = pid;
    }
    /* While they fly, nobody marks them. */
    logbook *live = open_at(file, false, &err);
    CHECK(live && logbook_recovered(live) == 0);
    logbook_close(live);
    for (int k = 0; k < 2; k++) {
        kill(pids[k], SIGKILL);
        waitpid(pids[k], NULL, 0);
    }
    lb = open_at(file, false, &err);
    CHECK_MSG(lb != NULL, "%s", err.message);
    if (!lb) return;
    CHECK(logbook_recovered(lb) == 2);
    for (int k = 0; k < 2; k++) {
        char q[200];
        snprintf(q, sizeof q,
                 "SELECT state || ' ' || recording_partial || ' ' || recording FROM flights "
                 "WHERE uid = 'kill-%d'",
                 k);
        sql(file, q, out, sizeof out);
        char want[128], path[700];
        snprintf(path, sizeof path, "%s/%s", dir, strrchr(out, ' ') ? strrchr(out, ' ') + 1 : "");
        snprintf(want, sizeof want, "interrupted 1 recordings/%s.csv", hash_of(path));
        CHECK_MSG(!strcmp(out, want), "%s, not %s", out, want);
        /* The partial recording holds every row written. */
        char n[64];
        sh(n, sizeof n, "grep -c '^[0-9]' '%s'", path);
        CHECK(atoi(n) == 500 + k);
    }
    /* Nothing flying is left behind. */
    sh(out, sizeof out, "ls '%s/recordings' | grep -c flying", dir);
    CHECK_STR(out, "0");
    logbook_close(lb);
    check_integrity(file);
    /* The next open finds nothing more. */
    lb = open_at(file, false, &err);
    CHECK(lb && logbook_recovered(lb) == 0);
    logbook_close(lb);
}

/* Runs f in a child as a user that cannot write dir (nobody, when root). Returns its status. */
static int as_other_user(void (*f)(const char *), const char *arg)
{
    const pid_t pid = fork();
    if (pid == 0) {
        if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(30);
        f(arg);
        _exit(0);
    }
    int st;
    waitpid(pid, &st, 0);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void try_create(const char *file)
{
    logbook_error err;
    logbook *lb = open_at(file, true, &err);
    if (lb) _exit(1);
    if (err.status != LOGBOOK_IO || !strstr(err.message, file)) _exit(2);
    _exit(0);
}

static void try_write(const char *file)
{
    logbook_error err;
    logbook *lb = open_at(file, false, &err);
    if (lb && logbook_check_writable(lb, &err) == 0) _exit(1); /* it wrote */
    logbook_close(lb);
    if (err.status != LOGBOOK_IO) _exit(2);
    _exit(0);
}

TEST(a_read_only_folder)
{
    char dir[400], file[500];
    fresh(dir, sizeof dir, "readonly");
    snprintf(file, sizeof file, "%s/logbook.sqlite", dir);
    logbook_error err;
    logbook *lb = open_at(file, true, &err);
    logbook_close(lb);
    chmod(dir, 0555);
    chmod(file, 0444);
    char nofile[600];
    snprintf(nofile, sizeof nofile, "%s/other.sqlite", dir);
    CHECK(as_other_user(try_create, nofile) == 0);
    CHECK(as_other_user(try_write, file) == 0);
    struct stat st;
    CHECK(stat(nofile, &st) != 0);
    chmod(dir, 0755);
    check_integrity(file);
}

static void fill_until_full(const char *file)
{
    signal(SIGXFSZ, SIG_IGN);
    const struct rlimit rl = {512 * 1024, 512 * 1024};
    setrlimit(RLIMIT_FSIZE, &rl);
    logbook_error err;
    logbook *lb = open_at(file, false, &err);
    if (!lb) _exit(40);
    for (int i = 0; i < 100000; i++) {
        char uid[32];
        snprintf(uid, sizeof uid, "full-%d", i);
        const logbook_start s = a_start(uid, "dave", "glide", NULL);
        const logbook_end e = {.uid = uid, .summary_json = summary_graded, .recording_partial = 0};
        if (logbook_record_flight(lb, &s, &e, NULL, &err)) {
            logbook_close(lb);
            /* The message says the disk is full; the exit status says how many got in. */
            _exit(err.status == LOGBOOK_IO && strstr(err.message, "full") ? 0 : 41);
        }
    }
    _exit(42);
}

TEST(a_full_disk)
{
    char dir[400], file[500], out[256];
    fresh(dir, sizeof dir, "full");
    snprintf(file, sizeof file, "%s/logbook.sqlite", dir);
    logbook_error err;
    logbook *lb = open_at(file, true, &err);
    logbook_close(lb);
    const pid_t pid = fork();
    if (pid == 0) fill_until_full(file);
    int st;
    waitpid(pid, &st, 0);
    CHECK_MSG(WIFEXITED(st) && WEXITSTATUS(st) == 0, "status %d",
              WIFEXITED(st) ? WEXITSTATUS(st) : -1);
    check_integrity(file);
    /* What got in is whole: every flight with its four grades. */
    sql(file, "SELECT count(*) FROM flights", out, sizeof out);
    const int n = atoi(out);
    CHECK(n > 5);
    sql(file, "SELECT count(*) FROM grades", out, sizeof out);
    CHECK(atoi(out) == 4 * n);
    /* And the logbook takes flights again once there is room. */
    lb = open_at(file, false, &err);
    const logbook_start s = a_start("after", "dave", "glide", NULL);
    CHECK(lb && logbook_record_flight(lb, &s, NULL, NULL, &err) == 0);
    logbook_close(lb);
    check_integrity(file);
}

TEST(import_a_directory_logbook_twice)
{
    char dir[400], old[500], file[500], out[512];
    fresh(dir, sizeof dir, "import");
    snprintf(old, sizeof old, "%s/flights", dir);
    snprintf(file, sizeof file, "%s/lb/logbook.sqlite", dir);
    mkdir(old, 0777);
    /* Two flights with summaries and figures, and a recording without one (a killed window). */
    const char *stems[3] = {"20260301-100000-default", "20260302-100000-default",
                            "20260303-100000-default"};
    for (int i = 0; i < 3; i++) {
        char p[700];
        snprintf(p, sizeof p, "%s/%s.csv", old, stems[i]);
        write_partial(p, 100 + i);
        if (i == 2) continue;
        snprintf(p, sizeof p, "%s/%s.json", old, stems[i]);
        FILE *f = fopen(p, "w");
        if (f) {
            fputs(summary_graded, f);
            fclose(f);
        }
        snprintf(p, sizeof p, "%s/%s.png", old, stems[i]);
        f = fopen(p, "w");
        if (f) {
            fputs("not really a png", f);
            fclose(f);
        }
    }
    logbook_error err;
    logbook *lb = open_at(file, true, &err);
    CHECK(lb != NULL);
    if (!lb) return;
    logbook_import_stats s;
    CHECK(logbook_import_dir(lb, old, "erin", NULL, NULL, &s, &err) == 0);
    CHECK(s.found == 3 && s.imported == 3 && s.skipped == 0 && s.failed == 0);
    CHECK(logbook_import_dir(lb, old, "erin", NULL, NULL, &s, &err) == 0);
    CHECK(s.found == 3 && s.imported == 0 && s.skipped == 3);
    logbook_close(lb);
    sql(file,
        "SELECT group_concat(state || ':' || coalesce(debrief, '-'), ' ') FROM (SELECT * FROM "
        "flights ORDER BY started_utc)",
        out, sizeof out);
    CHECK_MSG(strstr(out, "done:figures/import-") && strstr(out, "interrupted:-"), "%s", out);
    sql(file, "SELECT count(*) FROM flights", out, sizeof out);
    CHECK_STR(out, "3");
    sql(file, "SELECT count(*) FROM grades", out, sizeof out);
    CHECK_STR(out, "8");
    check_integrity(file);
}

int main(int argc, char **argv)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot-test-logbook-%d", (int)getpid());
    sh(NULL, 0, "rm -rf '%s' && mkdir -p '%s' && chmod 755 '%s'", tmp, tmp, tmp);
    TESTKIT_ONLY(argc, argv);
    RUN(new_file_and_a_graded_flight);
    RUN(migration_from_version_1);
    RUN(refused_files_are_left_as_they_were);
    RUN(two_concurrent_writers_lose_no_row);
    RUN(a_killed_flight_comes_back_interrupted);
    RUN(a_read_only_folder);
    RUN(a_full_disk);
    RUN(import_a_directory_logbook_twice);
    const int rc = TESTKIT_DONE();
    if (rc == 0) sh(NULL, 0, "rm -rf '%s'", tmp);
    return rc;
}
