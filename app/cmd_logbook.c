/* cmd_logbook.c: `autorot logbook list|show|progress|export|import|replay|report`, the
 * trainee's and the instructor's view of the logbook (logbook/logbook.h; docs/logbook.md).
 *
 * Every subcommand takes --logbook FILE (default $XDG_DATA_HOME/autorot/logbook.sqlite) and
 * opens it the same way: a file that is not a logbook or of a newer schema is refused by name
 * (exit 2), an older one migrated, and the flights of windows that died marked interrupted.
 * `replay` hands the flight to `autorot replay` (its recording flown again, rendered headless
 * with its ghost; a lesson's flight with --lesson, its scenario being the lesson's); `show`
 * remakes missing debrief figures the same way, in a child process.
 */
#define _GNU_SOURCE /* mkdtemp, posix_spawn file actions */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <jansson.h>

#include "app/cli/cli.h"
#include "app/cli/output.h"
#include "app/commands.h"
#include "app/lesson/lesson_open.h"
#include "app/logbook/logbook_figure.h"
#include "app/logbook/logbook_report.h"
#include "logbook/logbook.h"
#include "sim/files/atomic_file.h"

extern char **environ;

#define LOGBOOK_OPT                                                                                \
    {                                                                                              \
        "logbook", true, "the logbook FILE (default $XDG_DATA_HOME/autorot/logbook.sqlite)"        \
    }

/* ---- Opening ------------------------------------------------------------------------------- */

/* Opens --logbook (or the default). Returns the handle, or NULL with the message printed and
 * *status the exit status. */
static logbook *open_logbook(cli *c, const char *sub, bool create, int *status)
{
    const char *given = cli_str(c, "logbook", NULL);
    char path[LOGBOOK_PATH_MAX];
    logbook_error err;
    *status = 1;
    if (given)
        snprintf(path, sizeof path, "%s", given);
    else if (logbook_default_path(path, sizeof path, &err)) {
        fprintf(stderr, "autorot logbook %s: %s\n", sub, err.message);
        return NULL;
    }
    logbook_def d;
    logbook_def_default(&d);
    d.path = path;
    d.create = create;
    logbook *lb = logbook_open(&d, &err);
    if (!lb) {
        const bool bad =
            err.status == LOGBOOK_REFUSED || (given && err.status == LOGBOOK_NOT_FOUND);
        if (bad && given) {
            file_error_set(&c->err, "command line", 0, "--logbook", given,
                           "an autorot logbook FILE", "%s", err.message);
            cli_print_error(c);
        } else {
            fprintf(stderr, "autorot logbook %s: %s\n", sub, err.message);
        }
        *status = bad ? 2 : 1;
        return NULL;
    }
    if (logbook_recovered(lb))
        fprintf(stderr,
                "autorot logbook %s: %d flight(s) of a window that died marked interrupted (their "
                "recordings kept)\n",
                sub, logbook_recovered(lb));
    if (logbook_opened_version(lb) && logbook_opened_version(lb) < LOGBOOK_SCHEMA_VERSION)
        fprintf(stderr, "autorot logbook %s: %s migrated from schema version %d to %d\n", sub,
                logbook_path(lb), logbook_opened_version(lb), LOGBOOK_SCHEMA_VERSION);
    *status = 0;
    return lb;
}

/* --trainee, else the logbook's default. Returns 0, or -1 with the message printed. */
static int trainee_of(cli *c, logbook *lb, const char *sub, char *out, size_t size)
{
    const char *t = cli_str(c, "trainee", NULL);
    logbook_error err;
    if (t) {
        if (logbook_trainee_name_check(t, &err)) {
            file_error_set(&c->err, "command line", 0, "--trainee", t, "1 to 100 printable bytes",
                           "%s", err.message);
            cli_print_error(c);
            return -1;
        }
        snprintf(out, size, "%s", t);
        return 0;
    }
    if (logbook_default_trainee(lb, out, size, &err)) {
        fprintf(stderr, "autorot logbook %s: %s\n", sub, err.message);
        return -1;
    }
    return 0;
}

/* ---- JSON of a flight ---------------------------------------------------------------------- */

static json_t *str_or_null(const char *s)
{
    return s && s[0] ? json_string(s) : json_null();
}

static json_t *tri(int v)
{
    return v < 0 ? json_null() : json_boolean(v);
}

static json_t *flight_json(const logbook_flight *f)
{
    json_t *o = json_object();
    json_object_set_new(o, "id", json_integer(f->id));
    json_object_set_new(o, "uid", json_string(f->uid));
    json_object_set_new(o, "state", json_string(f->state));
    json_object_set_new(o, "started_utc", json_string(f->started_utc));
    json_object_set_new(o, "ended_utc", str_or_null(f->ended_utc));
    json_object_set_new(o, "trainee", json_string(f->trainee));
    json_object_set_new(o, "lesson", str_or_null(f->lesson));
    json_object_set_new(o, "scenario", json_string(f->scenario));
    json_object_set_new(o, "scenario_name", str_or_null(f->scenario_name));
    json_object_set_new(o, "scenario_hash", str_or_null(f->scenario_hash));
    json_object_set_new(o, "helicopter", str_or_null(f->helicopter));
    json_object_set_new(o, "helicopter_hash", str_or_null(f->helicopter_hash));
    json_object_set_new(o, "autorot_version", str_or_null(f->autorot_version));
    json_object_set_new(o, "input_device", str_or_null(f->input_device));
    json_object_set_new(o, "failure_mode", str_or_null(f->failure_mode));
    json_object_set_new(o, "verdict", str_or_null(f->verdict));
    json_object_set_new(o, "reason", str_or_null(f->reason));
    const struct {
        const char *key;
        double v;
    } nums[] = {{"touchdown_u_kt", f->touchdown_u_kt},
                {"touchdown_w_fps", f->touchdown_w_fps},
                {"touchdown_pitch_deg", f->touchdown_pitch_deg},
                {"touchdown_rotor_rpm", f->touchdown_rotor_rpm},
                {"touchdown_ellipse", f->touchdown_ellipse},
                {"e_star_first", f->e_star_first},
                {"e_star_min", f->e_star_min},
                {"optimal_touchdown_ellipse", f->optimal_touchdown_ellipse},
                {"safe_landing_lost_s", f->safe_landing_lost_s},
                {"safe_landing_lost_height_ft", f->safe_landing_lost_height_ft},
                {"safe_landing_lost_speed_kt", f->safe_landing_lost_speed_kt},
                {"flare_start_height_ft", f->flare_start_height_ft},
                {"optimal_flare_start_height_ft", f->optimal_flare_start_height_ft},
                {"flare_start_difference_ft", f->flare_start_difference_ft},
                {"rotor_min_percent", f->rotor_min_percent},
                {"entry_delay_s", f->entry_delay_s}};
    for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++)
        json_object_set_new(o, nums[i].key, output_real(nums[i].v));
    json_object_set_new(o, "grade", str_or_null(f->grade));
    json_object_set_new(o, "passed", tri(f->passed));
    json_object_set_new(o, "recording", str_or_null(f->recording));
    json_object_set_new(o, "recording_hash", str_or_null(f->recording_hash));
    json_object_set_new(o, "recording_partial", tri(f->recording_partial));
    json_object_set_new(o, "debrief", str_or_null(f->debrief));
    json_object_set_new(o, "debrief_flare", str_or_null(f->debrief_flare));
    return o;
}

static json_t *grades_json(const logbook_grade *g, int n)
{
    json_t *a = json_array();
    for (int i = 0; i < n; i++) {
        json_t *o = json_object();
        json_object_set_new(o, "name", json_string(g[i].standard));
        json_object_set_new(o, "measure", str_or_null(g[i].measure));
        json_object_set_new(o, "measured", output_real(g[i].measured));
        json_error_t je;
        json_t *t = g[i].tolerance[0] ? json_loads(g[i].tolerance, JSON_DECODE_ANY, &je) : NULL;
        json_object_set_new(o, "tolerance", t ? t : json_null());
        json_object_set_new(o, "band_low", output_real(g[i].low));
        json_object_set_new(o, "band_high", output_real(g[i].high));
        json_object_set_new(o, "unit", str_or_null(g[i].unit));
        json_object_set_new(o, "met", json_boolean(g[i].met));
        json_array_append_new(a, o);
    }
    return a;
}

/* A number for a table cell, or "-". */
static const char *cell(double v, int decimals, char *buf, size_t size)
{
    if (isfinite(v))
        snprintf(buf, size, "%.*f", decimals, v);
    else
        snprintf(buf, size, "-");
    return buf;
}

/* ---- list ---------------------------------------------------------------------------------- */

static const cli_opt list_opts[] = {
    LOGBOOK_OPT,
    {"trainee", true, "only this trainee's flights"},
    {"lesson", true, "only this lesson's flights ('' the free flights)"},
    {"since", true, "only flights started since DATE (YYYY-MM-DD, UTC, or YYYY-MM-DDTHH:MM:SSZ)"},
    {"last", true, "only the newest N, 1 to 10^9 (default: all)"},
    {"json", false, "a JSON list of objects (id, state, trainee, lesson, verdict, recording, ...)"},
};

static int logbook_list_cmd(int argc, char **argv)
{
    static const cli_command cmd = {
        .name = "logbook list",
        .opts = list_opts,
        .n_opts = (int)(sizeof list_opts / sizeof list_opts[0]),
        .usage = "[--trainee NAME] [--lesson L] [--since DATE] [--last N] [--json]",
        .what = "The logbook's flights, oldest first, one line each: id, start (UTC), state\n"
                "(flying, done, interrupted), trainee, lesson, scenario, verdict, grade and\n"
                "the recording (autorot sim --pilot recorded:FILE flies it again).\n"
                "example: autorot logbook list --trainee alice --since 2026-01-01"};
    cli c;
    int status;
    if (cli_start(&c, &cmd, argc, argv, &status)) return status;
    long long last;
    if (cli_whole(&c, "last", 1, 1000000000, "flights", 0, &last)) {
        cli_print_error(&c);
        return 2;
    }
    logbook *lb = open_logbook(&c, "list", false, &status);
    if (!lb) return status;
    const logbook_filter f = {.trainee = cli_str(&c, "trainee", NULL),
                              .lesson = cli_str(&c, "lesson", NULL),
                              .since = cli_str(&c, "since", NULL),
                              .last = (long)last};
    logbook_flight *v;
    long n;
    logbook_error err;
    if (logbook_list(lb, &f, &v, &n, &err)) {
        if (err.status == LOGBOOK_BAD_VALUE) {
            file_error_set(&c.err, "command line", 0, "--since", f.since,
                           "YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ", "%s", err.message);
            cli_print_error(&c);
        } else {
            fprintf(stderr, "autorot logbook list: %s\n", err.message);
        }
        logbook_close(lb);
        return err.status == LOGBOOK_BAD_VALUE ? 2 : 1;
    }
    if (cli_has(&c, "json")) {
        json_t *a = json_array();
        for (long i = 0; i < n; i++) json_array_append_new(a, flight_json(&v[i]));
        output_json_stdout(a);
        json_decref(a);
    } else {
        printf("%6s  %-20s  %-11s  %-16s  %-18s  %-22s  %-7s  %-5s  %s\n", "ID", "STARTED (UTC)",
               "STATE", "TRAINEE", "LESSON", "SCENARIO", "VERDICT", "GRADE", "RECORDING");
        for (long i = 0; i < n; i++) {
            const logbook_flight *x = &v[i];
            printf("%6lld  %-20s  %-11s  %-16.64s  %-18.64s  %-22.22s  %-7s  %-5.16s  %s%s\n",
                   x->id, x->started_utc, x->state, x->trainee, x->lesson[0] ? x->lesson : "-",
                   x->scenario_name[0] ? x->scenario_name : x->scenario,
                   x->verdict[0] ? x->verdict : "-", x->grade[0] ? x->grade : "-",
                   x->recording[0] ? x->recording : "-",
                   x->recording_partial == 1 ? " (partial)" : "");
        }
    }
    free(v);
    logbook_close(lb);
    return 0;
}

/* ---- show ---------------------------------------------------------------------------------- */

/* The flight named by the first argument: opens the logbook and reads the flight and its
 * summary (parsed; NULL when none). Returns the open logbook (the caller closes it), or NULL
 * with the message printed and *status the exit status. */
static logbook *open_flight(cli *c, const char *sub, logbook_flight *f, json_t **summary,
                            int *status)
{
    *summary = NULL;
    char *end;
    errno = 0;
    const long long id = strtoll(c->pos[0], &end, 10);
    if (end == c->pos[0] || *end || errno || id < 1) {
        file_error_set(&c->err, "command line", 0, "argument", c->pos[0], "a flight id (1, 2, ...)",
                       "not a flight id");
        cli_print_error(c);
        *status = 2;
        return NULL;
    }
    logbook *lb = open_logbook(c, sub, false, status);
    if (!lb) return NULL;
    char *text = NULL;
    logbook_error err;
    if (logbook_get(lb, id, f, &text, &err)) {
        if (err.status == LOGBOOK_NOT_FOUND) {
            file_error_set(&c->err, "command line", 0, "argument", c->pos[0],
                           "a flight id of `autorot logbook list`", "%s", err.message);
            cli_print_error(c);
        } else {
            fprintf(stderr, "autorot logbook %s: %s\n", sub, err.message);
        }
        logbook_close(lb);
        *status = err.status == LOGBOOK_NOT_FOUND ? 2 : 1;
        return NULL;
    }
    json_error_t je;
    *summary = text ? json_loads(text, 0, &je) : NULL;
    free(text);
    return lb;
}

/* Removes a flat directory and what it holds. */
static void remove_dir(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char p[2200];
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        unlink(p);
    }
    if (d) closedir(d);
    rmdir(dir);
}

/* Runs this autorot with args (its stdout thrown away, its stderr ours). Returns its exit
 * status, or -1 when it could not start. */
static int run_self(char *const *args)
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid;
    const int rc = posix_spawn(&pid, "/proc/self/exe", &fa, NULL, args, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return -1;
    int st;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* Whether the flight was flown as its lesson (its recording's scenario hash is the lesson's
 * scenario with the lesson applied), so that replay flies it with --lesson; an imported or
 * older flight that only names a lesson flies its scenario. */
static bool flown_as_lesson(const logbook_flight *f)
{
    if (!f->lesson[0] || !f->scenario_hash[0]) return false;
    lesson *L = malloc(sizeof *L);
    scenario *sc = malloc(sizeof *sc);
    file_error err;
    char hash[24] = "";
    if (L && sc && lesson_open(f->lesson, L, sc, &err) == 0)
        snprintf(hash, sizeof hash, "%016llx", (unsigned long long)sc->hash);
    free(L);
    free(sc);
    return !strcmp(hash, f->scenario_hash);
}

/* The debrief figures made again from the recording (autorot replay --debrief at 1 frame a
 * second, 64x64, into a scratch directory), as figures/UID.png and UID-flare.png. */
static int remake_figures(logbook *lb, const logbook_flight *f, const json_t *summary,
                          logbook_flight *out, char *msg, size_t msg_size)
{
    char dir[] = "/tmp/autorot-logbook-show-XXXXXX";
    if (!mkdtemp(dir)) {
        snprintf(msg, msg_size, "cannot make a scratch directory: %s", strerror(errno));
        return -1;
    }
    char figures[LOGBOOK_PATH_MAX + 16], fig[LOGBOOK_PATH_MAX + 100], who[LOGBOOK_PATH_MAX + 16];
    snprintf(figures, sizeof figures, "%s/figures", logbook_dir(lb));
    mkdir(figures, 0777);
    snprintf(fig, sizeof fig, "%s/%s.png", figures, f->uid);
    snprintf(who, sizeof who, "recorded:%s", f->recording);
    const char *aero = json_string_value(json_object_get(summary, "aero"));
    char *args[24];
    int k = 0;
    args[k++] = "autorot";
    args[k++] = "replay";
    if (flown_as_lesson(f)) { /* its scenario with the lesson applied */
        args[k++] = "--lesson";
        args[k++] = (char *)f->lesson;
    } else {
        args[k++] = (char *)f->scenario;
    }
    args[k++] = "--pilot";
    args[k++] = who;
    args[k++] = "--frames";
    args[k++] = dir;
    args[k++] = "--fps";
    args[k++] = "1";
    args[k++] = "--size";
    args[k++] = "64x64";
    args[k++] = "--no-hud";
    args[k++] = "--debrief";
    args[k++] = fig;
    if (aero) {
        args[k++] = "--aero";
        args[k++] = (char *)aero;
    }
    if (json_is_true(json_object_get(summary, "live_ghost"))) args[k++] = "--live-ghost";
    args[k] = NULL;
    fprintf(stderr, "autorot logbook show: making the debrief figures again from %s\n",
            f->recording);
    const int rc = run_self(args);
    remove_dir(dir);
    if (rc != 0) {
        snprintf(msg, msg_size,
                 "the debrief figures could not be made from %s (autorot replay "
                 "exit %d)",
                 f->recording, rc);
        return -1;
    }
    char flare[LOGBOOK_PATH_MAX + 120];
    snprintf(flare, sizeof flare, "%s/%s-flare.png", figures, f->uid);
    struct stat st;
    const bool have_flare = stat(flare, &st) == 0;
    logbook_error err;
    if (logbook_set_figures(lb, f->id, fig, have_flare ? flare : NULL, &err) ||
        logbook_get(lb, f->id, out, NULL, &err)) {
        snprintf(msg, msg_size, "%s", err.message);
        return -1;
    }
    return 0;
}

static const cli_opt show_opts[] = {
    LOGBOOK_OPT,
    {"json", false, "the flight, its summary and grades as one JSON object"},
    {"no-remake", false, "do not make missing debrief figures again from the recording"},
};

static bool missing(const char *path)
{
    struct stat st;
    return !path[0] || stat(path, &st) != 0;
}

static int logbook_show_cmd(int argc, char **argv)
{
    static const cli_command cmd = {
        .name = "logbook show",
        .opts = show_opts,
        .n_opts = (int)(sizeof show_opts / sizeof show_opts[0]),
        .min_pos = 1,
        .max_pos = 1,
        .pos_names = "flight id",
        .usage = "ID [--json] [--no-remake]",
        .what = "One flight: its summary (verdict, touchdown, E and E*, the moment the safe\n"
                "landing was lost, the flare against the optimum's), its lesson's standards\n"
                "met and missed, and its debrief figures (made again from the recording,\n"
                "with autorot replay, if the files are gone).\n"
                "example: autorot logbook show 12"};
    cli c;
    int status;
    if (cli_start(&c, &cmd, argc, argv, &status)) return status;
    logbook_flight f;
    json_t *summary;
    logbook *lb = open_flight(&c, "show", &f, &summary, &status);
    if (!lb) return status;
    const long long id = f.id;
    logbook_error err;
    int rc = 0;
    char msg[1600];
    const bool flew_failure =
        isfinite(json_number_value(json_object_get(summary, "failure_time_s"))) || !summary;
    if (!cli_has(&c, "no-remake") && (missing(f.debrief) || missing(f.debrief_flare)) &&
        !missing(f.recording) && flew_failure) {
        logbook_flight g;
        if (remake_figures(lb, &f, summary, &g, msg, sizeof msg)) {
            fprintf(stderr, "autorot logbook show: %s\n", msg);
            rc = 1;
        } else {
            f = g;
        }
    }
    logbook_grade *g = NULL;
    int ng = 0;
    if (logbook_grades(lb, id, &g, &ng, &err)) {
        fprintf(stderr, "autorot logbook show: %s\n", err.message);
        rc = 1;
    }
    if (cli_has(&c, "json")) {
        json_t *o = json_object();
        json_object_set_new(o, "flight", flight_json(&f));
        json_object_set_new(o, "summary", summary ? json_incref(summary) : json_null());
        json_object_set_new(o, "grades", grades_json(g, ng));
        output_json_stdout(o);
        json_decref(o);
    } else {
        char a[32], b[32], d[32], e[32], h[32];
        printf("flight %lld (%s): %s, trainee %s, %s%s\n", f.id, f.uid, f.state, f.trainee,
               f.lesson[0] ? "lesson " : "a free flight", f.lesson);
        printf("  scenario   %s (%s, hash %s), helicopter %s (hash %s)\n",
               f.scenario_name[0] ? f.scenario_name : "?", f.scenario, f.scenario_hash,
               f.helicopter[0] ? f.helicopter : "?",
               f.helicopter_hash[0] ? f.helicopter_hash : "?");
        printf("  flown      %s to %s, autorot %s, %s, failure %s\n", f.started_utc,
               f.ended_utc[0] ? f.ended_utc : "?", f.autorot_version[0] ? f.autorot_version : "?",
               f.input_device[0] ? f.input_device : "?", f.failure_mode[0] ? f.failure_mode : "?");
        printf("  verdict    %s%s%s\n", f.verdict[0] ? f.verdict : "none", f.reason[0] ? ": " : "",
               f.reason);
        printf("  touchdown  %s kt, %s ft/s, pitch %s deg, rotor %s rpm, E %s\n",
               cell(f.touchdown_u_kt, 1, a, sizeof a), cell(f.touchdown_w_fps, 1, b, sizeof b),
               cell(f.touchdown_pitch_deg, 1, d, sizeof d),
               cell(f.touchdown_rotor_rpm, 0, e, sizeof e),
               cell(f.touchdown_ellipse, 3, h, sizeof h));
        printf("  E*         first %s, least %s; the ghost's E %s\n",
               cell(f.e_star_first, 3, a, sizeof a), cell(f.e_star_min, 3, b, sizeof b),
               cell(f.optimal_touchdown_ellipse, 3, d, sizeof d));
        if (isfinite(f.safe_landing_lost_s))
            printf("  safe landing lost %s s after the failure, at %s ft and %s kt\n",
                   cell(f.safe_landing_lost_s, 1, a, sizeof a),
                   cell(f.safe_landing_lost_height_ft, 0, b, sizeof b),
                   cell(f.safe_landing_lost_speed_kt, 0, d, sizeof d));
        printf("  flare      started at %s ft, the optimum's at %s ft (%s ft)\n",
               cell(f.flare_start_height_ft, 0, a, sizeof a),
               cell(f.optimal_flare_start_height_ft, 0, b, sizeof b),
               cell(f.flare_start_difference_ft, 0, d, sizeof d));
        printf("  rotor min  %s %%, entry delay %s s\n", cell(f.rotor_min_percent, 1, a, sizeof a),
               cell(f.entry_delay_s, 2, b, sizeof b));
        const char *words =
            json_string_value(json_object_get(json_object_get(summary, "flare"), "words"));
        if (words) printf("  %s\n", words);
        if (f.grade[0] || ng)
            printf("  grade      %s (%s)\n", f.grade[0] ? f.grade : "-",
                   f.passed == 1   ? "passed"
                   : f.passed == 0 ? "not passed"
                                   : "?");
        for (int i = 0; i < ng; i++) {
            /* The grader's tolerance object says itself in words ("at most 1.5 s"). */
            json_error_t je;
            json_t *t = json_loads(g[i].tolerance, JSON_DECODE_ANY, &je);
            const char *said = json_string_value(json_object_get(t, "text"));
            printf("    %-6s %-40.100s %s %s (tolerance %s)\n", g[i].met ? "met" : "MISSED",
                   g[i].standard, cell(g[i].measured, 2, a, sizeof a), g[i].unit,
                   said ? said : g[i].tolerance);
            json_decref(t);
        }
        printf("  recording  %s%s\n", f.recording[0] ? f.recording : "-",
               f.recording_partial == 1 ? " (partial: the flight was cut short)" : "");
        printf("  debrief    %s\n", f.debrief[0] ? f.debrief : "-");
        printf("             %s\n", f.debrief_flare[0] ? f.debrief_flare : "-");
    }
    free(g);
    json_decref(summary);
    logbook_close(lb);
    return rc;
}

/* ---- progress ------------------------------------------------------------------------------ */

static const cli_opt progress_opts[] = {
    LOGBOOK_OPT,
    {"trainee", true, "whose progress (default: the last trainee)"},
    {"plot", true, "write the trend figure to FILE.png or FILE.svg"},
    {"json", false, "print JSON instead of a table"},
};

static bool ends_with(const char *s, const char *tail)
{
    const size_t n = strlen(s), k = strlen(tail);
    return n > k && !strcmp(s + n - k, tail);
}

static int logbook_progress_cmd(int argc, char **argv)
{
    static const cli_command cmd = {
        .name = "logbook progress",
        .opts = progress_opts,
        .n_opts = (int)(sizeof progress_opts / sizeof progress_opts[0]),
        .usage = "[--trainee NAME] [--plot F.png|.svg] [--json]",
        .what = "A trainee's progress: per lesson the attempts, how many passed, the standards\n"
                "met on the last attempt, the best and the last grade; and the trend of the\n"
                "key measures (entry delay, rotor minimum, flare start against the optimum's,\n"
                "touchdown rate of descent) over the attempts, with each standard's band.\n"
                "example: autorot logbook progress --trainee alice --plot progress.png"};
    cli c;
    int status;
    if (cli_start(&c, &cmd, argc, argv, &status)) return status;
    const char *plot = cli_str(&c, "plot", NULL);
    if (plot && !ends_with(plot, ".png") && !ends_with(plot, ".svg")) {
        file_error_set(&c.err, "command line", 0, "--plot", plot, "a FILE.png or FILE.svg",
                       "the figure is a PNG or an SVG: its name must end in .png or .svg");
        cli_print_error(&c);
        return 2;
    }
    logbook *lb = open_logbook(&c, "progress", false, &status);
    if (!lb) return status;
    char trainee[LOGBOOK_TEXT_MAX];
    if (trainee_of(&c, lb, "progress", trainee, sizeof trainee)) {
        logbook_close(lb);
        return 2;
    }
    logbook_progress p;
    logbook_error err;
    if (logbook_progress_get(lb, trainee, &p, &err)) {
        const bool bad = err.status == LOGBOOK_NOT_FOUND;
        if (bad && cli_has(&c, "trainee")) {
            file_error_set(&c.err, "command line", 0, "--trainee", trainee,
                           "a trainee of the logbook", "%s", err.message);
            cli_print_error(&c);
        } else {
            fprintf(stderr, "autorot logbook progress: %s\n", err.message);
        }
        logbook_close(lb);
        return bad ? 2 : 1;
    }
    int rc = 0;
    char msg[1600];
    if (plot && logbook_figure_progress_write(&p, plot, 1200, 800, msg, sizeof msg)) {
        fprintf(stderr, "autorot logbook progress: %s\n", msg);
        rc = 1;
    }
    if (cli_has(&c, "json")) {
        json_t *o = json_object();
        json_object_set_new(o, "trainee", json_string(p.trainee));
        json_object_set_new(o, "attempts", json_integer(p.n_points));
        json_t *ls = json_array();
        for (int i = 0; i < p.n_lessons; i++) {
            const logbook_lesson_progress *l = &p.lessons[i];
            json_t *x = json_object();
            json_object_set_new(x, "lesson", str_or_null(l->lesson));
            json_object_set_new(x, "attempts", json_integer(l->attempts));
            json_object_set_new(x, "passed", json_integer(l->passed));
            json_object_set_new(x, "standards_met_last", json_integer(l->last_met));
            json_object_set_new(x, "standards_last", json_integer(l->last_standards));
            json_object_set_new(x, "best_grade", str_or_null(l->best_grade));
            json_object_set_new(x, "last_grade", str_or_null(l->last_grade));
            json_object_set_new(x, "last_flown_utc", json_string(l->last_utc));
            json_array_append_new(ls, x);
        }
        json_object_set_new(o, "lessons", ls);
        json_t *ms = json_object();
        for (int m = 0; m < LOGBOOK_MEASURES; m++) {
            json_t *x = json_object(), *vals = json_array();
            for (long i = 0; i < p.n_points; i++) {
                if (!isfinite(p.points[i].value[m])) continue;
                json_t *pt = json_object();
                json_object_set_new(pt, "attempt", json_integer(p.points[i].attempt));
                json_object_set_new(pt, "flight", json_integer(p.points[i].flight_id));
                json_object_set_new(pt, "value", output_real(p.points[i].value[m]));
                json_array_append_new(vals, pt);
            }
            json_object_set_new(x, "points", vals);
            json_object_set_new(x, "band_low", output_real(p.band_low[m]));
            json_object_set_new(x, "band_high", output_real(p.band_high[m]));
            json_object_set_new(x, "band_standard", str_or_null(p.band_standard[m]));
            json_object_set_new(ms, logbook_measure_key(m), x);
        }
        json_object_set_new(o, "measures", ms);
        output_json_stdout(o);
        json_decref(o);
    } else {
        printf("progress of %s: %ld attempts (%s)\n", p.trainee, p.n_points, logbook_path(lb));
        printf("  %-24s %8s %6s %12s %6s %6s  %s\n", "LESSON", "ATTEMPTS", "PASSED", "MET (LAST)",
               "BEST", "LAST", "LAST FLOWN (UTC)");
        for (int i = 0; i < p.n_lessons; i++) {
            const logbook_lesson_progress *l = &p.lessons[i];
            char met[32];
            if (l->last_standards)
                snprintf(met, sizeof met, "%d of %d", l->last_met, l->last_standards);
            else
                snprintf(met, sizeof met, "-");
            printf("  %-24.64s %8d %6d %12s %6s %6s  %s\n",
                   l->lesson[0] ? l->lesson : "(free flights)", l->attempts, l->passed, met,
                   l->best_grade[0] ? l->best_grade : "-", l->last_grade[0] ? l->last_grade : "-",
                   l->last_utc);
        }
        printf("  trend over the attempts measured (first, last; the standard's band):\n");
        for (int m = 0; m < LOGBOOK_MEASURES; m++) {
            double first = NAN, lastv = NAN;
            long k = 0;
            for (long i = 0; i < p.n_points; i++)
                if (isfinite(p.points[i].value[m])) {
                    if (!k) first = p.points[i].value[m];
                    lastv = p.points[i].value[m];
                    k++;
                }
            char a[32], b[32], lo[32], hi[32];
            printf("    %-34s %ld measured: %s -> %s", logbook_measure_label(m), k,
                   cell(first, 2, a, sizeof a), cell(lastv, 2, b, sizeof b));
            if (p.band_standard[m][0])
                printf("; band %s to %s (%s)\n", cell(p.band_low[m], 2, lo, sizeof lo),
                       cell(p.band_high[m], 2, hi, sizeof hi), p.band_standard[m]);
            else
                printf("; no standard yet\n");
        }
        if (plot && !rc) printf("  figure: %s\n", plot);
    }
    logbook_progress_free(&p);
    logbook_close(lb);
    return rc;
}

/* ---- export -------------------------------------------------------------------------------- */

static const cli_opt export_opts[] = {
    LOGBOOK_OPT,
    {"csv", false, "one CSV row a flight, every column (units in the names)"},
    {"json", false, "a JSON list of flights, each with its summary and grades"},
    {"trainee", true, "only this trainee's flights"},
    {"output", true, "write to FILE (also -o; default: stdout), atomically"},
};

/* A CSV field: quoted when it holds a comma, a quote or a line break. */
static void csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\r\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void export_csv(FILE *out, const logbook_flight *v, long n)
{
    /* The columns are flight_json's keys, in its order. */
    json_t *first = n > 0 ? flight_json(&v[0]) : NULL;
    if (!first) {
        const logbook_flight empty = {0};
        first = flight_json(&empty);
    }
    const char *key;
    json_t *val;
    int k = 0;
    json_object_foreach(first, key, val)
    {
        fprintf(out, "%s%s", k++ ? "," : "", key);
    }
    fputc('\n', out);
    json_decref(first);
    for (long i = 0; i < n; i++) {
        json_t *o = flight_json(&v[i]);
        k = 0;
        json_object_foreach(o, key, val)
        {
            if (k++) fputc(',', out);
            char buf[64];
            if (json_is_string(val))
                csv_field(out, json_string_value(val));
            else if (json_is_integer(val))
                fprintf(out, "%lld", (long long)json_integer_value(val));
            else if (json_is_real(val)) {
                snprintf(buf, sizeof buf, "%.17g", json_real_value(val));
                fputs(buf, out);
            } else if (json_is_boolean(val))
                fputs(json_is_true(val) ? "true" : "false", out);
        }
        fputc('\n', out);
        json_decref(o);
    }
}

static int logbook_export_cmd(int argc, char **argv)
{
    static const cli_command cmd = {
        .name = "logbook export",
        .opts = export_opts,
        .n_opts = (int)(sizeof export_opts / sizeof export_opts[0]),
        .usage = "--csv|--json [--trainee NAME] [-o FILE]",
        .what = "Every flight of the logbook (or one trainee's), oldest first, as CSV (one row a\n"
                "flight, the columns of `logbook list --json`) or as JSON (each flight with its\n"
                "summary and its grades).\n"
                "example: autorot logbook export --csv -o flights.csv"};
    cli c;
    int status;
    if (cli_start(&c, &cmd, argc, argv, &status)) return status;
    const bool csv = cli_has(&c, "csv"), json = cli_has(&c, "json");
    if (csv == json) {
        file_error_set(&c.err, "command line", 0, csv ? "--csv" : "--json", NULL,
                       "one of --csv and --json", "say which: --csv or --json");
        cli_print_error(&c);
        return 2;
    }
    logbook *lb = open_logbook(&c, "export", false, &status);
    if (!lb) return status;
    const logbook_filter f = {.trainee = cli_str(&c, "trainee", NULL)};
    logbook_flight *v;
    long n;
    logbook_error err;
    if (logbook_list(lb, &f, &v, &n, &err)) {
        fprintf(stderr, "autorot logbook export: %s\n", err.message);
        logbook_close(lb);
        return 1;
    }
    const char *path = cli_str(&c, "output", NULL);
    atomic_file af;
    FILE *out = stdout;
    if (path) {
        if (atomic_file_open(&af, path)) {
            char m[1200];
            fprintf(stderr, "autorot logbook export: %s\n", atomic_file_message(&af, m, sizeof m));
            free(v);
            logbook_close(lb);
            return 1;
        }
        out = af.fp;
    }
    int rc = 0;
    if (csv) {
        export_csv(out, v, n);
    } else {
        json_t *a = json_array();
        for (long i = 0; i < n && !rc; i++) {
            json_t *o = flight_json(&v[i]);
            char *s = NULL;
            logbook_flight tmp;
            logbook_grade *g = NULL;
            int ng = 0;
            if (logbook_get(lb, v[i].id, &tmp, &s, &err) ||
                logbook_grades(lb, v[i].id, &g, &ng, &err)) {
                fprintf(stderr, "autorot logbook export: %s\n", err.message);
                rc = 1;
            }
            json_error_t je;
            json_t *sj = s ? json_loads(s, 0, &je) : NULL;
            json_object_set_new(o, "summary", sj ? sj : json_null());
            json_object_set_new(o, "grades", grades_json(g, ng));
            free(s);
            free(g);
            json_array_append_new(a, o);
        }
        char *text = json_dumps(a, JSON_INDENT(1) | JSON_REAL_PRECISION(12));
        if (text) fprintf(out, "%s\n", text);
        free(text);
        json_decref(a);
    }
    if (path) {
        if (rc)
            atomic_file_abort(&af);
        else if (atomic_file_commit(&af)) {
            char m[1200];
            fprintf(stderr, "autorot logbook export: %s\n", atomic_file_message(&af, m, sizeof m));
            rc = 1;
        }
    }
    free(v);
    logbook_close(lb);
    return rc;
}

/* ---- import -------------------------------------------------------------------------------- */

static const cli_opt import_opts[] = {
    LOGBOOK_OPT,
    {"trainee", true, "whose flights they are (default: the last trainee, else the login name)"},
};

static void print_problem(void *ctx, const char *m)
{
    (void)ctx;
    fprintf(stderr, "autorot logbook import: %s\n", m);
}

static int logbook_import_cmd(int argc, char **argv)
{
    static const cli_command cmd = {
        .name = "logbook import",
        .opts = import_opts,
        .n_opts = (int)(sizeof import_opts / sizeof import_opts[0]),
        .min_pos = 1,
        .max_pos = 1,
        .pos_names = "directory logbook",
        .usage = "DIR [--trainee NAME]",
        .what = "Brings the flights of a directory logbook (what autorot fly --logbook DIR wrote\n"
                "before the logbook was a database: STEM.csv recordings, STEM.json summaries,\n"
                "STEM.png and STEM-flare.png figures) into the logbook, each flight once: a\n"
                "second import of the same directory adds nothing. A recording without a\n"
                "summary (a window that was killed) comes in interrupted.\n"
                "example: autorot logbook import ~/.local/share/autorot/flights"};
    cli c;
    int status;
    if (cli_start(&c, &cmd, argc, argv, &status)) return status;
    struct stat st;
    if (stat(c.pos[0], &st) != 0 || !S_ISDIR(st.st_mode)) {
        file_error_set(&c.err, "command line", 0, "argument", c.pos[0], "a directory logbook", "%s",
                       stat(c.pos[0], &st) ? strerror(errno) : "not a directory");
        cli_print_error(&c);
        return 2;
    }
    logbook *lb = open_logbook(&c, "import", true, &status);
    if (!lb) return status;
    char trainee[LOGBOOK_TEXT_MAX];
    if (trainee_of(&c, lb, "import", trainee, sizeof trainee)) {
        logbook_close(lb);
        return 2;
    }
    logbook_import_stats s;
    logbook_error err;
    const int rc = logbook_import_dir(lb, c.pos[0], trainee, print_problem, NULL, &s, &err);
    if (rc) fprintf(stderr, "autorot logbook import: %s\n", err.message);
    printf("imported %d of %d flights from %s into %s as %s's (%d already there, %d "
           "unreadable)\n",
           s.imported, s.found, c.pos[0], logbook_path(lb), trainee, s.skipped, s.failed);
    logbook_close(lb);
    return rc ? 1 : 0;
}

/* ---- replay -------------------------------------------------------------------------------- */

/* The options passed on to autorot replay as they are. */
static const cli_opt replay_opts[] = {
    LOGBOOK_OPT,
    {"frames", true, "DIR for frame_00000.png ..., telemetry.csv and summary.json (required)"},
    {"fps", true, "frames per second of flight time, 1 to 120 (default 30)"},
    {"size", true, "frame size WxH in pixels (default 1280x720)"},
    {"camera", true, "side, chase or cockpit (default: the scenario's)"},
    {"no-ghost", false, "no ghost"},
    {"live-ghost", false, "the ghost re-planned from the helicopter's state every 0.1 s"},
    {"no-hud", false, "the 3D scene only"},
    {"hv", true, "H-V diagram FILE.json for the HUD inset"},
    {"debrief", true, "also write the debrief figures to FILE.png/.svg"},
    {"audio", true, "also write the soundtrack to FILE.wav"},
    {"from", true, "first frame, s since the failure"},
    {"to", true, "last frame, s since the failure"},
};

static int logbook_replay_cmd(int argc, char **argv)
{
    static const cli_command cmd = {
        .name = "logbook replay",
        .opts = replay_opts,
        .n_opts = (int)(sizeof replay_opts / sizeof replay_opts[0]),
        .min_pos = 1,
        .max_pos = 1,
        .pos_names = "flight id",
        .usage = "ID --frames DIR [autorot replay's options]",
        .what = "A flight of the logbook rendered headless with its ghost: its recording flown\n"
                "again (autorot replay SCENARIO --pilot recorded:RECORDING; a lesson's flight\n"
                "autorot replay --lesson LESSON ...), also a partial one of an interrupted\n"
                "flight.\n"
                "example: autorot logbook replay 12 --frames out/frames --live-ghost"};
    cli c;
    int status;
    if (cli_start(&c, &cmd, argc, argv, &status)) return status;
    if (!cli_required(&c, "frames", "the frames directory is required (--frames DIR)")) {
        cli_print_error(&c);
        return 2;
    }
    logbook_flight f;
    json_t *summary;
    logbook *lb = open_flight(&c, "replay", &f, &summary, &status);
    if (!lb) return status;
    logbook_close(lb);
    const long long id = f.id;
    if (missing(f.recording)) {
        fprintf(stderr, "autorot logbook replay: flight %lld has no recording to fly (%s)\n", id,
                f.recording[0] ? f.recording : "none");
        json_decref(summary);
        return 1;
    }
    char who[LOGBOOK_PATH_MAX + 16];
    snprintf(who, sizeof who, "recorded:%s", f.recording);
    char *args[64];
    int k = 0;
    const bool as_lesson = flown_as_lesson(&f);
    if (as_lesson) { /* its scenario with the lesson applied */
        args[k++] = "--lesson";
        args[k++] = f.lesson;
    } else {
        args[k++] = f.scenario;
    }
    args[k++] = "--pilot";
    args[k++] = who;
    const char *aero = json_string_value(json_object_get(summary, "aero"));
    if (aero) {
        args[k++] = "--aero";
        args[k++] = (char *)aero;
    }
    char flags[sizeof replay_opts / sizeof replay_opts[0]][40];
    for (int i = 1; i < cmd.n_opts; i++) {
        if (!cli_has(&c, replay_opts[i].name)) continue;
        snprintf(flags[i], sizeof flags[i], "--%s", replay_opts[i].name);
        args[k++] = flags[i];
        if (replay_opts[i].takes_value) args[k++] = (char *)cli_str(&c, replay_opts[i].name, "");
    }
    args[k] = NULL;
    fprintf(stderr, "autorot logbook replay: flight %lld, %s%s --pilot %s\n", id,
            as_lesson ? "--lesson " : "", as_lesson ? f.lesson : f.scenario, who);
    const int rc = cmd_replay(k, args);
    json_decref(summary);
    return rc;
}

/* ---- report -------------------------------------------------------------------------------- */

static const cli_opt report_opts[] = {
    LOGBOOK_OPT,
    {"trainee", true, "whose report (default: the last trainee)"},
    {"output", true, "the report's DIR (also -o; required): DIR/index.html and its figures"},
    {"debriefs", true, "debrief sections for the newest N flights, 0 to 10^6 (default 50; 0 all)"},
};

static int logbook_report_cmd(int argc, char **argv)
{
    static const cli_command cmd = {
        .name = "logbook report",
        .opts = report_opts,
        .n_opts = (int)(sizeof report_opts / sizeof report_opts[0]),
        .usage = "[--trainee NAME] -o DIR",
        .what = "The instructor's report of a trainee: DIR/index.html, a static page that\n"
                "needs no network and no server (open it in any browser): the lessons' table,\n"
                "the progress figure (SVG), every flight, and the newest flights' debriefs\n"
                "(standards met and missed, the words, the debrief figures).\n"
                "example: autorot logbook report --trainee alice -o report"};
    cli c;
    int status;
    if (cli_start(&c, &cmd, argc, argv, &status)) return status;
    long long debriefs;
    const char *dir = cli_required(&c, "output", "the report's directory is required (-o DIR)");
    if (!dir || cli_whole(&c, "debriefs", 0, 1000000, "flights", 50, &debriefs)) {
        cli_print_error(&c);
        return 2;
    }
    logbook *lb = open_logbook(&c, "report", false, &status);
    if (!lb) return status;
    char trainee[LOGBOOK_TEXT_MAX];
    if (trainee_of(&c, lb, "report", trainee, sizeof trainee)) {
        logbook_close(lb);
        return 2;
    }
    const logbook_report_def d = {.trainee = trainee, .dir = dir, .debriefs = (long)debriefs};
    long n = 0;
    char msg[1600];
    if (logbook_report_write(lb, &d, &n, msg, sizeof msg, &status)) {
        if (status == 2 && cli_has(&c, "trainee")) {
            file_error_set(&c.err, "command line", 0, "--trainee", trainee,
                           "a trainee of the logbook", "%s", msg);
            cli_print_error(&c);
        } else {
            fprintf(stderr, "autorot logbook report: %s\n", msg);
        }
        logbook_close(lb);
        return status;
    }
    printf("%s/index.html: %s's %ld flights\n", dir, trainee, n);
    logbook_close(lb);
    return 0;
}

/* ---- The command --------------------------------------------------------------------------- */

static const struct {
    const char *name;
    int (*run)(int, char **);
    const char *what;
} subs[] = {
    {"list", logbook_list_cmd, "the flights, one line each (--json: objects)"},
    {"show", logbook_show_cmd, "one flight: summary, grades, debrief figures"},
    {"progress", logbook_progress_cmd, "a trainee's lessons and the trend of the key measures"},
    {"export", logbook_export_cmd, "every flight as CSV or JSON"},
    {"import", logbook_import_cmd, "the flights of a directory logbook, each once"},
    {"replay", logbook_replay_cmd, "a flight rendered headless with its ghost"},
    {"report", logbook_report_cmd, "the instructor's static HTML report"},
};

/* The whole command for autorot --help, the manual page and the completion (app/cli/cli_doc.h):
 * each subcommand's usage, and the options they take between them; `autorot logbook COMMAND
 * --help` prints each one's own. */
static const cli_opt logbook_doc_opts[] = {
    {"logbook", true, "the logbook FILE (default $XDG_DATA_HOME/autorot/logbook.sqlite)"},
    {"trainee", true, "whose flights, progress or report"},
    {"lesson", true, "list: only this lesson's flights"},
    {"since", true, "list: only flights started since DATE (YYYY-MM-DD)"},
    {"last", true, "list: only the newest N"},
    {"json", false, "list, show, progress, export: JSON"},
    {"csv", false, "export: CSV"},
    {"plot", true, "progress: the trend figure to FILE.png or FILE.svg"},
    {"output", true, "export: FILE; report: DIR (also -o)"},
    {"frames", true, "replay: DIR for the frames"},
    {"debriefs", true, "report: debrief sections for the newest N flights"},
    {"no-remake", false, "show: do not make missing debrief figures again"},
};

const cli_command cmd_logbook_cli = {
    .name = "logbook",
    .opts = logbook_doc_opts,
    .n_opts = (int)(sizeof logbook_doc_opts / sizeof logbook_doc_opts[0]),
    .min_pos = 1,
    .max_pos = 2,
    .pos_names = "command",
    .usage = "list|show|progress|export|import|replay|report [--logbook FILE] [options]",
    .what = "Every flight flown in the window, kept in one SQLite file (the recordings and\n"
            "figures beside it); each command has its own --help:\n"
            "  list [--trainee NAME] [--lesson L] [--since DATE] [--last N] [--json]\n"
            "  show ID [--json] [--no-remake]\n"
            "  progress [--trainee NAME] [--plot F.png|.svg] [--json]\n"
            "  export --csv|--json [--trainee NAME] [-o FILE]\n"
            "  import DIR [--trainee NAME]\n"
            "  replay ID --frames DIR [autorot replay's options]\n"
            "  report [--trainee NAME] -o DIR\n"
            "example: autorot logbook progress --trainee alice --plot out/progress.svg",
    .summary =
        "every flight kept: list, show, progress, export, import, replay, the instructor's report",
    .complete = "list show progress export import replay report",
};

static void usage(FILE *f)
{
    fprintf(f, "usage: autorot logbook COMMAND [--logbook FILE] [options]   (COMMAND --help for "
               "each)\n\nEvery flight flown in the window, kept in one file (default "
               "$XDG_DATA_HOME/autorot/logbook.sqlite,\nthe recordings and figures beside it).\n\n"
               "commands:\n");
    for (size_t i = 0; i < sizeof subs / sizeof subs[0]; i++)
        fprintf(f, "  %-9s %s\n", subs[i].name, subs[i].what);
}

int cmd_logbook(int argc, char **argv)
{
    if (argc < 1) {
        usage(stderr);
        return 2;
    }
    if (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h") || !strcmp(argv[0], "help")) {
        usage(stdout);
        return 0;
    }
    for (size_t i = 0; i < sizeof subs / sizeof subs[0]; i++)
        if (!strcmp(argv[0], subs[i].name)) return subs[i].run(argc - 1, argv + 1);
    fprintf(stderr, "autorot logbook: unknown command '%s'\n\n", argv[0]);
    usage(stderr);
    return 2;
}
