/* logbook_import.c: a directory logbook (autorot fly's before the database) into the logbook,
 * one transaction per flight (see logbook.h). A flight is known by its recording's hash, so a
 * second import of the same directory (or of a copy) adds nothing. */
#define _DEFAULT_SOURCE /* realpath */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include <jansson.h>

#include "logbook/logbook_internal.h"
#include "sim/files/scenario.h"

static int cmp_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void problem(void (*on_problem)(void *, const char *), void *ctx, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void problem(void (*on_problem)(void *, const char *), void *ctx, const char *fmt, ...)
{
    if (!on_problem) return;
    char m[1600];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m, sizeof m, fmt, ap);
    va_end(ap);
    on_problem(ctx, m);
}

/* The start time: the stem's YYYYMMDD-HHMMSS (the window's local time), else the file's
 * modification time; as UTC. */
static void start_time(const char *stem, const char *path, char *out, size_t size)
{
    struct tm tm;
    memset(&tm, 0, sizeof tm);
    time_t t = (time_t)-1;
    if (sscanf(stem, "%4d%2d%2d-%2d%2d%2d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
               &tm.tm_min, &tm.tm_sec) == 6) {
        tm.tm_year -= 1900;
        tm.tm_mon -= 1;
        tm.tm_isdst = -1;
        t = mktime(&tm);
    }
    struct stat st;
    if (t == (time_t)-1 && stat(path, &st) == 0) t = st.st_mtime;
    if (t == (time_t)-1) t = time(NULL);
    gmtime_r(&t, &tm);
    strftime(out, size, "%Y-%m-%dT%H:%M:%SZ", &tm);
}

/* The recording's header: its scenario and scenario hash. */
static void recording_header(const char *path, char *scen, size_t scen_size, char *hash,
                             size_t hash_size)
{
    scen[0] = hash[0] = '\0';
    FILE *f = fopen(path, "r");
    if (!f) return;
    char line[1200];
    for (int i = 0; i < 12 && fgets(line, sizeof line, f); i++) {
        line[strcspn(line, "\r\n")] = '\0';
        if (!strncmp(line, "# scenario_hash ", 16))
            lb_snprintf(hash, hash_size, "%s", line + 16);
        else if (!strncmp(line, "# scenario ", 11)) {
            /* "# scenario PATH ; autorot_version V" since the version went into recordings
             * (input/recording.h's RECORDING_VERSION_MARK; "# scenario PATH" before). */
            char *mark = strstr(line + 11, " ; autorot_version ");
            if (mark) *mark = '\0';
            lb_snprintf(scen, scen_size, "%s", line + 11);
        }
    }
    fclose(f);
}

/* One flight of the directory. Returns 0 (imported, skipped or a problem said), -1 on the
 * logbook's own failure. */
static int import_one(logbook *lb, const char *dir, const char *stem, bool have_csv,
                      const char *trainee, void (*on_problem)(void *, const char *), void *ctx,
                      logbook_import_stats *stt, logbook_error *err)
{
    char csv[LOGBOOK_PATH_MAX + 300], json_path[LOGBOOK_PATH_MAX + 300];
    lb_snprintf(csv, sizeof csv, "%s/%s.csv", dir, stem);
    lb_snprintf(json_path, sizeof json_path, "%s/%s.json", dir, stem);
    struct stat st;
    const bool have_json = stat(json_path, &st) == 0;
    stt->found++;
    char hash[17] = "", rel[LOGBOOK_PATH_MAX] = "";
    if (have_csv && lb_hash_file(csv, hash)) {
        problem(on_problem, ctx, "%s: cannot read: %s", csv, strerror(errno));
        stt->failed++;
        return 0;
    }
    json_t *sum = NULL;
    if (have_json) {
        json_error_t je;
        sum = json_load_file(json_path, 0, &je);
        if (!json_is_object(sum)) {
            problem(on_problem, ctx,
                    "%s:%d: not a flight summary (%s): the flight comes in as interrupted",
                    json_path, je.line, je.text);
            json_decref(sum);
            sum = NULL;
        }
    }
    if (!have_csv && !sum) {
        stt->failed++;
        return 0;
    }
    char uid[LOGBOOK_UID_MAX];
    if (have_csv) {
        lb_snprintf(uid, sizeof uid, "import-%s", hash);
    } else {
        char h[17];
        lb_hash_file(json_path, h);
        lb_snprintf(uid, sizeof uid, "import-summary-%s", h);
    }
    /* Already there? (cheap, before any copy) */
    sqlite3_stmt *q;
    if (sqlite3_prepare_v2(lb->db,
                           "SELECT 1 FROM flights WHERE uid = ?1 OR (?2 != '' AND "
                           "recording_hash = ?2)",
                           -1, &q, NULL) != SQLITE_OK) {
        json_decref(sum);
        return lb_fail_db(lb, err, "reading the flights");
    }
    lb_bind_text(q, 1, uid);
    lb_bind_text(q, 2, hash);
    const int qrc = sqlite3_step(q);
    sqlite3_finalize(q);
    if (qrc == SQLITE_ROW) {
        stt->skipped++;
        json_decref(sum);
        return 0;
    }
    if (have_csv && logbook_store_recording(lb->path, csv, rel, sizeof rel, hash, err)) {
        json_decref(sum);
        return -1;
    }
    /* The figures, as figures/UID.png and UID-flare.png. */
    char fig[2][LOGBOOK_PATH_MAX + 300];
    bool have_fig[2] = {false, false};
    if (lb_mkdirs(lb->fig_dir) == 0) {
        static const char *const suffix[2] = {"", "-flare"};
        for (int i = 0; i < 2; i++) {
            char from[LOGBOOK_PATH_MAX + 300];
            lb_snprintf(from, sizeof from, "%s/%s%s.png", dir, stem, suffix[i]);
            lb_snprintf(fig[i], sizeof fig[i], "%s/%s%s.png", lb->fig_dir, uid, suffix[i]);
            logbook_error ferr;
            if (stat(from, &st) == 0) have_fig[i] = lb_copy_file(from, fig[i], &ferr) == 0;
        }
    }
    char scen[LOGBOOK_PATH_MAX], scen_hash[32], started[32];
    recording_header(csv, scen, sizeof scen, scen_hash, sizeof scen_hash);
    const char *ss = json_string_value(json_object_get(sum, "scenario"));
    if (ss) lb_snprintf(scen, sizeof scen, "%s", ss);
    start_time(stem, have_csv ? csv : json_path, started, sizeof started);
    /* The scenario as it is now, if it is still the one flown: its name and helicopter. */
    scenario *sc = malloc(sizeof *sc);
    char heli_hash[17] = "", scen_name[LOGBOOK_TEXT_MAX] = "";
    bool known = false;
    if (sc && scen[0]) {
        file_error fe;
        char h[32];
        if (scenario_load(scen, sc, &fe) == 0) {
            lb_snprintf(h, sizeof h, "%016llx", (unsigned long long)sc->hash);
            known = !scen_hash[0] || !strcmp(h, scen_hash);
            if (!scen_hash[0]) lb_snprintf(scen_hash, sizeof scen_hash, "%s", h);
            if (known) {
                char real[4096];
                if (realpath(scen, real)) lb_snprintf(scen, sizeof scen, "%s", real);
                lb_snprintf(scen_name, sizeof scen_name, "%s", sc->name);
                if (lb_hash_file(sc->heli_path, heli_hash)) heli_hash[0] = '\0';
                if (realpath(sc->heli_path, real))
                    lb_snprintf(sc->heli_path, sizeof sc->heli_path, "%s", real);
            }
        }
    }
    /* The summary names the files where they are now. */
    char rec_abs[LOGBOOK_PATH_MAX + 8];
    logbook_abs_path(lb, rel, rec_abs, sizeof rec_abs);
    if (sum) {
        if (rel[0]) json_object_set_new(sum, "recording", json_string(rec_abs));
        json_object_set_new(sum, "debrief", have_fig[0] ? json_string(fig[0]) : json_null());
        if (json_object_get(sum, "debrief_flare") || have_fig[1])
            json_object_set_new(sum, "debrief_flare",
                                have_fig[1] ? json_string(fig[1]) : json_null());
    }
    char *text = sum ? json_dumps(sum, JSON_COMPACT) : NULL;
    const logbook_start s = {
        .uid = uid,
        .started_utc = started,
        .trainee = trainee,
        .scenario = scen[0] ? scen : "(unknown)",
        .scenario_name = scen_name[0] ? scen_name : NULL,
        .scenario_hash = scen_hash[0] ? scen_hash : NULL,
        .helicopter = known ? sc->heli_path : NULL,
        .helicopter_hash = heli_hash[0] ? heli_hash : NULL,
        .input_device = json_string_value(json_object_get(sum, "input_device")),
        .failure_mode = json_string_value(json_object_get(sum, "failure")),
        .recording = rel,
    };
    const logbook_end e = {.uid = uid,
                           .summary_json = text,
                           .state = sum ? "done" : "interrupted",
                           .ended_utc = started,
                           .recording = rel[0] ? rel : NULL,
                           .recording_hash = hash[0] ? hash : NULL,
                           .recording_partial = sum ? -1 : 1,
                           .debrief = have_fig[0] ? fig[0] : NULL,
                           .debrief_flare = have_fig[1] ? fig[1] : NULL};
    bool skipped = false;
    const int rc = logbook_record_flight(lb, &s, &e, &skipped, err);
    free(text);
    free(sc);
    json_decref(sum);
    if (rc) return -1;
    if (skipped)
        stt->skipped++;
    else
        stt->imported++;
    return 0;
}

int logbook_import_dir(logbook *lb, const char *dir, const char *trainee,
                       void (*on_problem)(void *ctx, const char *message), void *ctx,
                       logbook_import_stats *st, logbook_error *err)
{
    memset(st, 0, sizeof *st);
    if (logbook_trainee_name_check(trainee, err)) return -1;
    DIR *d = opendir(dir);
    if (!d)
        return lb_fail(err, LOGBOOK_NOT_FOUND, "cannot read the directory '%s': %s", dir,
                       strerror(errno));
    char **names = NULL;
    int n = 0, cap = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        const size_t k = strlen(e->d_name);
        if (e->d_name[0] == '.' || k < 5) continue;
        const bool csv = !strcmp(e->d_name + k - 4, ".csv");
        const bool json = k > 5 && !strcmp(e->d_name + k - 5, ".json");
        if (!csv && !json) continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            char **w = realloc(names, (size_t)cap * sizeof *names);
            if (!w) break;
            names = w;
        }
        names[n++] = strdup(e->d_name);
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof *names, cmp_names);
    int rc = 0;
    for (int i = 0; i < n && rc == 0; i++) {
        if (!names[i]) continue;
        const size_t k = strlen(names[i]);
        const bool csv = !strcmp(names[i] + k - 4, ".csv");
        char stem[LOGBOOK_PATH_MAX];
        lb_snprintf(stem, sizeof stem, "%.*s", (int)(k - (csv ? 4 : 5)), names[i]);
        if (!csv) {
            /* A summary with a recording beside it comes in with the recording. */
            char other[LOGBOOK_PATH_MAX + 300];
            lb_snprintf(other, sizeof other, "%s/%s.csv", dir, stem);
            struct stat fst;
            if (stat(other, &fst) == 0) continue;
        }
        rc = import_one(lb, dir, stem, csv, trainee, on_problem, ctx, st, err);
    }
    for (int i = 0; i < n; i++) free(names[i]);
    free(names);
    return rc;
}
