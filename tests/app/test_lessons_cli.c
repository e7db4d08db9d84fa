/* test_lessons_cli.c: the syllabi and the grade through the executable and the lesson
 * library.
 * - Every lesson file of scenarios/lessons/ (the S-58's) and scenarios/lessons/r22/ (the R22's,
 *   named r22/NAME) loads, applies to its scenario, flies its folder's helicopter and names a
 *   source for every number (each object holding a number has its "source"; a gate's
 *   conditions share the gate's), none a path a user cannot follow; the R22's pair the S-58's
 *   lesson for lesson. `autorot lessons --json` lists them grouped by helicopter with name,
 *   title, group, helicopter and file; `--helicopter` keeps one; lesson_list_next keeps the
 *   window's N to a helicopter's syllabus.
 * - Bad lesson files exit 2 naming the file, line and field with the allowed values: an
 *   unknown scenario, measure or phase, a wrong unit, a tolerance of the wrong sign, a gate
 *   above the start, a missing source, an unknown lesson name.
 * - `autorot grade straight-in`: the flight-test pilot passes; the hold pilot and the
 *   flight-test pilot with a 2.5 s delay miss the entry standard; the JSON has grade, passed
 *   and standards with name, measured, tolerance and met per pilot. The optimal pilot meets
 *   every standard of the hovering autorotation. The R22's rows of docs/lessons.md's table:
 *   the flight-test and hold pilots on its nine lessons, the optimal pilot on its hovering
 *   autorotation, and (heavy, an entry of its own) on its straight-in, high hover and H-V
 *   lesson.
 * - A lesson flown by `autorot replay --lesson --record` (the window's recording stands in: the
 *   same recorder) graded headless by `autorot grade --pilot recorded:` gives the replay's
 *   grade byte for byte; the replay names its callouts; the recording is refused for the bare
 *   scenario (the lesson is part of its hash).
 * - A format 2 recording (no throttle column) still replays to the same flight.
 * - `autorot grade --logbook=FILE --trainee NAME`: each graded flight in the logbook with its
 *   grade rows (a headless pilot's controls recorded for it; a recording already there, not
 *   twice), `logbook progress` showing the lesson's attempts and the entry standard's band; the
 *   logbook's key measures are the grader's measures by name (app/debrief/measures.h), and a
 *   rotor standard of the entry is none of them.
 * - `autorot fly --lesson` refuses a bad lesson (exit 2: file, line, field, allowed values)
 *   before any window, as it does a lesson with a scenario or a --failure.
 * Flights of the flight-test and hold pilots, and the optimal pilot's hovering autorotations
 * (one solve and a 3 ft fall each): a few seconds; the heavy entry about 35 s.
 */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, before any system header */
#include "testkit.h"

#include "cli_run.h"

#include <dirent.h>
#include <jansson.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

#include "app/debrief/measures.h"
#include "app/lesson/lesson_grade.h"
#include "app/lesson/lesson_list.h"
#include "app/lesson/lesson_open.h"
#include "logbook/logbook.h"

static char tmp[256];

static void mutated(const char *name, const char *from, const char *to, char *out, size_t size);

static const char *str(const json_t *o, const char *key)
{
    const char *s = json_string_value(json_object_get(o, key));
    return s ? s : "";
}

/* The objects of v that hold a number without a source (a gate's conditions inherit the
 * gate's): their paths into out, counted. */
static int unsourced(const json_t *v, const char *path, bool inherited, char *out, size_t size)
{
    int n = 0;
    if (json_is_object(v)) {
        const bool has = json_object_get(v, "source") != NULL || inherited;
        bool number = false;
        const char *k;
        const json_t *x;
        json_object_foreach((json_t *)v, k, x)
        {
            number =
                number || json_is_number(x) ||
                (json_is_array(x) && json_array_size(x) && json_is_number(json_array_get(x, 0)));
            char p[256];
            snprintf(p, sizeof p, "%s.%s", path, k);
            n += unsourced(x, p, has && !strcmp(k, "conditions"), out, size);
        }
        if (number && !has && path[0]) {
            n++;
            const size_t len = strlen(out);
            snprintf(out + len, size - len, " %s", path);
        }
    } else if (json_is_array(v)) {
        for (size_t i = 0; i < json_array_size(v); i++) {
            char p[256];
            snprintf(p, sizeof p, "%s[%zu]", path, i);
            n += unsourced(json_array_get(v, i), p, inherited, out, size);
        }
    }
    return n;
}

/* The lessons of one folder of the syllabus (scenarios/lessons/ or its helicopter's folder,
 * prefix "" or "r22/"): each loads, applies to its scenario, is named for its file, names a
 * source for every number (no path a user cannot follow among them) and flies the helicopter
 * heli (its file's name). The names found go into names (n of them, up to max). */
static int check_folder(const char *dir, const char *prefix, const char *heli, char names[][64],
                        int max)
{
    DIR *d = opendir(dir);
    CHECK_MSG(d != NULL, "%s", dir);
    if (!d) return 0;
    int files = 0;
    struct dirent *de;
    lesson *L = malloc(sizeof *L);
    scenario *sc = malloc(sizeof *sc);
    while ((de = readdir(d)) != NULL) {
        const size_t len = strlen(de->d_name);
        if (len < 6 || strcmp(de->d_name + len - 5, ".json")) continue;
        char path[512], name[128];
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        snprintf(name, sizeof name, "%s%.*s", prefix, (int)(len - 5), de->d_name);
        file_error e;
        char buf[2048];
        CHECK_MSG(lesson_open(path, L, sc, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
        /* Its name is its file's, with its folder's: r22/straight-in. */
        CHECK_MSG(!strcmp(L->name, name), "%s is named %s", path, L->name);
        if (files < max) snprintf(names[files], 64, "%s", L->name + strlen(prefix));
        /* Its helicopter is its folder's. */
        const char *base = strrchr(sc->heli_path, '/');
        char want[64];
        snprintf(want, sizeof want, "/%s.json", heli);
        CHECK_MSG(base && !strcmp(base, want), "%s flies %s, not %s", path, sc->heli_path, heli);
        /* Every number, its source (the top level's format_version and order are no
         * physical numbers). */
        json_error_t je;
        json_t *j = json_load_file(path, 0, &je);
        CHECK_MSG(j != NULL, "%s: %s", path, je.text);
        char missing[1024] = "";
        const char *k;
        json_t *x;
        int n = 0;
        json_object_foreach(j, k, x) n += unsourced(x, k, false, missing, sizeof missing);
        CHECK_MSG(n == 0, "%s: numbers without a source in%s", path, missing);
        /* Every standard and gate its own source too. */
        const json_t *ss = json_object_get(j, "standards");
        for (size_t i = 0; i < json_array_size(ss); i++)
            CHECK(strlen(str(json_array_get(ss, i), "source")) > 10);
        json_decref(j);
        /* The sources name documents a user can read: none of the team's notes. */
        char *text = cli_read_file(path, NULL);
        static const char *const private[] = {"TRAINING.md", "HELICOPTERS.md", "MODEL.md",
                                              "DESIGN.md", "/shared"};
        for (size_t i = 0; text && i < sizeof private / sizeof private[0]; i++)
            CHECK_MSG(!strstr(text, private[i]), "%s cites %s", path, private[i]);
        free(text);
        files++;
    }
    closedir(d);
    free(L);
    free(sc);
    return files;
}

TEST(every_lesson_loads_and_names_its_sources)
{
    char s58[32][64], r22[32][64];
    const int n58 = check_folder("scenarios/lessons", "", "s58", s58, 32);
    const int n22 = check_folder("scenarios/lessons/r22", "r22/", "r22", r22, 32);
    CHECK_MSG(n58 >= 8 && n22 >= 8, "%d and %d lessons", n58, n22); /* the syllabus */
    /* The R22's syllabus pairs the S-58's, lesson for lesson (straight-in the first). */
    CHECK(n58 == n22);
    for (int i = 0; i < n58 && i < 32; i++) {
        bool paired = false;
        for (int k = 0; k < n22 && k < 32; k++) paired = paired || !strcmp(s58[i], r22[k]);
        CHECK_MSG(paired, "no r22/%s", s58[i]);
    }
    bool straight_in = false;
    for (int i = 0; i < n58 && i < 32; i++)
        straight_in = straight_in || !strcmp(s58[i], "straight-in");
    CHECK(straight_in);
}

TEST(lessons_lists_the_syllabus)
{
    char args[600];
    snprintf(args, sizeof args, "lessons --json --logbook '%s/none.sqlite'", tmp);
    json_t *a = cli_run_json(tmp, args, 0, NULL, 0);
    CHECK(json_is_array(a) && json_array_size(a) >= 16);
    /* Grouped by helicopter (each group once), each group in the syllabus's order. */
    int prev = -1, groups = 0;
    const char *heli = "";
    for (size_t i = 0; a && i < json_array_size(a); i++) {
        const json_t *o = json_array_get(a, i);
        CHECK(str(o, "name")[0] && str(o, "title")[0] && str(o, "group")[0] && str(o, "file")[0]);
        const int order = (int)json_integer_value(json_object_get(o, "order"));
        if (strcmp(str(o, "helicopter"), heli)) {
            CHECK_MSG(strcmp(str(o, "helicopter"), heli) > 0, "%s after %s", str(o, "helicopter"),
                      heli);
            heli = str(o, "helicopter");
            groups++;
            prev = -1;
        }
        CHECK(order >= prev); /* in the syllabus's order */
        prev = order;
        /* The R22's lessons are its folder's, r22/NAME. */
        CHECK_MSG(!strcmp(heli, "r22") == !strncmp(str(o, "name"), "r22/", 4), "%s flies %s",
                  str(o, "name"), heli);
        CHECK(json_is_null(json_object_get(o, "best_grade"))); /* no logbook yet */
    }
    CHECK(groups == 2);
    json_decref(a);
    cli_result *r = malloc(sizeof *r);
    CHECK(cli_run(r, tmp, "lessons") == 0);
    CHECK(strstr(r->out, "straight-in") && strstr(r->out, "hv-unsafe"));
    /* A heading a helicopter, its lessons under it. */
    const char *h22 = strstr(r->out, "r22: Robinson R22"), *h58 = strstr(r->out, "s58: S-58");
    CHECK_MSG(h22 && h58 && h22 < h58, "%s", r->out);
    CHECK(h22 && h58 && strstr(h22, "r22/straight-in") < h58);
    /* One helicopter's syllabus. */
    CHECK(cli_run(r, tmp, "lessons --helicopter r22") == 0);
    CHECK(strstr(r->out, "r22/straight-in") && !strstr(r->out, "s58"));
    a = cli_run_json(tmp, "lessons --json --helicopter s58", 0, NULL, 0);
    CHECK(json_array_size(a) >= 8);
    for (size_t i = 0; a && i < json_array_size(a); i++)
        CHECK_STR(str(json_array_get(a, i), "helicopter"), "s58");
    json_decref(a);
    free(r);
    cli_bad(tmp, "lessons --helicopter r44", "--helicopter", "r22, s58");
}

/* The syllabi in the library: grouped by helicopter, the next lesson kept to its helicopter's
 * (the window's N), one helicopter's kept. */
TEST(lesson_list_keeps_to_a_helicopter)
{
    lesson_entry *e = NULL;
    int n = 0;
    file_error err;
    char buf[1200];
    CHECK_MSG(lesson_list(&e, &n, &err) == 0, "%s", file_error_format(&err, buf, sizeof buf));
    const int s = lesson_list_find(e, n, "straight-in"),
              r = lesson_list_find(e, n, "r22/straight-in");
    CHECK(s >= 0 && r >= 0 && lesson_list_find(e, n, "no-such") == -1);
    if (s < 0 || r < 0) {
        lesson_list_free(e);
        return;
    }
    CHECK_STR(e[s].helicopter, "s58");
    CHECK_STR(e[r].helicopter, "r22");
    CHECK(strstr(e[r].helicopter_title, "R22") != NULL);
    /* N from every lesson: the next of its own helicopter, the first after the last. */
    for (int i = 0; i < n; i++) {
        const int next = lesson_list_next(e, n, i);
        CHECK(next >= 0 && next < n);
        if (next < 0 || next >= n) continue;
        CHECK_STR(e[next].helicopter, e[i].helicopter);
        CHECK(next == i + 1 || e[next].order <= e[i].order);
    }
    CHECK(lesson_list_next(e, n, -1) == -1 && lesson_list_next(e, n, n) == -1);
    CHECK_STR(e[lesson_list_next(e, n, r)].name, "r22/unannounced-failure");
    /* The last of a syllabus wraps to its first. */
    int last = r;
    while (last + 1 < n && !strcmp(e[last + 1].helicopter, "r22")) last++;
    CHECK_STR(e[lesson_list_next(e, n, last)].name, "r22/power-failure-at-altitude");
    const int k = lesson_list_keep_helicopter(e, n, "r22");
    CHECK(k >= 8 && k < n);
    for (int i = 0; i < k; i++) CHECK(!strncmp(e[i].name, "r22/", 4));
    CHECK(lesson_list_keep_helicopter(e, k, "r44") == 0);
    lesson_list_free(e);
}

/* The logbook's hook: a trainee's best grade per lesson in `autorot lessons`. */
TEST(lessons_show_the_logbooks_best_grade)
{
    char file[400], args[900];
    snprintf(file, sizeof file, "%s/logbook.sqlite", tmp);
    logbook_def d;
    logbook_def_default(&d);
    d.path = file;
    d.create = true;
    logbook_error err;
    logbook *lb = logbook_open(&d, &err);
    CHECK_MSG(lb != NULL, "%s", err.message);
    if (!lb) return;
    static const char *const grades[][3] = {{"g1", "2", "false"}, {"g2", "3", "true"}};
    for (int i = 0; i < 2; i++) {
        const logbook_start s = {.uid = grades[i][0],
                                 .trainee = "alice",
                                 .lesson = "straight-in",
                                 .scenario = "scenarios/level-60kt-500ft.json",
                                 .recording = "x.csv"};
        char sj[200];
        snprintf(sj, sizeof sj,
                 "{\"lesson\": {\"lesson\": \"straight-in\", \"grade\": %s, "
                 "\"passed\": %s}}",
                 grades[i][1], grades[i][2]);
        const logbook_end e = {.uid = grades[i][0], .summary_json = sj, .recording_partial = 0};
        CHECK_MSG(logbook_record_flight(lb, &s, &e, NULL, &err) == 0, "%s", err.message);
    }
    logbook_close(lb);
    snprintf(args, sizeof args, "lessons --json --logbook '%s' --trainee alice", file);
    json_t *a = cli_run_json(tmp, args, 0, NULL, 0);
    int graded = 0;
    for (size_t i = 0; a && i < json_array_size(a); i++) {
        const json_t *o = json_array_get(a, i);
        const json_t *b = json_object_get(o, "best_grade");
        if (!strcmp(str(o, "name"), "straight-in")) {
            CHECK(json_integer_value(b) == 3); /* the passed 3 */
            graded++;
        } else {
            CHECK(json_is_null(b));
        }
    }
    CHECK(graded == 1);
    json_decref(a);
    /* Not a logbook: bad input naming it. */
    snprintf(args, sizeof args, "lessons --logbook '%s/scenarios/default.json'",
             getenv("AUTOROT_SOURCE_DIR") ? getenv("AUTOROT_SOURCE_DIR") : ".");
    cli_bad(tmp, args, "--logbook", "not an autorot logbook");
}

/* Names to paths through app/cli's resolver: a lesson in a data root of its own (given by
 * path) finds its scenario beside it, before the shipped ones; a lesson in the user's data
 * root is listed, and one whose name is not its file's is refused. */
TEST(lessons_are_found_in_the_data_roots)
{
    char root[300], cmd[4000], path[600], buf[1200];
    snprintf(root, sizeof root, "%s/root", tmp);
    snprintf(cmd, sizeof cmd,
             "mkdir -p '%s/scenarios/lessons' '%s/scenarios/helicopters' && "
             "cp scenarios/helicopters/s58.json '%s/scenarios/helicopters/' && "
             "sed 's/\"name\": \"[^\"]*\"/\"name\": \"Mine\"/' scenarios/level-60kt-500ft.json "
             "> '%s/scenarios/mine-60kt.json' && "
             "sed -e 's/\"scenario\": \"level-60kt-500ft\"/\"scenario\": \"mine-60kt\"/' "
             "-e 's/\"name\": \"straight-in\"/\"name\": \"mine\"/' "
             "scenarios/lessons/straight-in.json > '%s/scenarios/lessons/mine.json'",
             root, root, root, root, root);
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    char full[4400];
    snprintf(full, sizeof full, "cd '%s' && %s", src ? src : ".", cmd);
    CHECK(system(full) == 0);
    lesson *L = malloc(sizeof *L);
    scenario *sc = malloc(sizeof *sc);
    file_error err;
    snprintf(path, sizeof path, "%s/scenarios/lessons/mine.json", root);
    CHECK_MSG(lesson_open(path, L, sc, &err) == 0, "%s", file_error_format(&err, buf, sizeof buf));
    CHECK(strstr(sc->path, "root/scenarios/mine-60kt.json") != NULL);
    /* A scenario in a folder of scenarios/ (FOLDER/NAME): the light trainer's. */
    mutated("r22.json", "\"scenario\": \"level-60kt-500ft\"",
            "\"scenario\": \"r22/level-60kt-500ft\"", path, sizeof path);
    CHECK_MSG(lesson_open(path, L, sc, &err) == 0, "%s", file_error_format(&err, buf, sizeof buf));
    CHECK(strstr(sc->path, "scenarios/r22/level-60kt-500ft.json") != NULL);
    mutated("dots.json", "\"scenario\": \"level-60kt-500ft\"", "\"scenario\": \"r22/../default\"",
            path, sizeof path);
    CHECK(lesson_open(path, L, sc, &err) != 0 && !strcmp(err.field, "scenario"));
    /* The user's data root: listed by name, with where it comes from. */
    char args[1200];
    snprintf(cmd, sizeof cmd,
             "mkdir -p '%s/autorot' && ln -sfn '%s/scenarios' '%s/autorot/scenarios'", tmp, root,
             tmp);
    CHECK(system(cmd) == 0);
    const char *old = getenv("XDG_DATA_HOME");
    char *saved = old ? strdup(old) : NULL;
    setenv("XDG_DATA_HOME", tmp, 1);
    snprintf(args, sizeof args, "lessons --json --logbook '%s/none.sqlite'", tmp);
    json_t *a = cli_run_json(tmp, args, 0, NULL, 0);
    bool mine = false;
    for (size_t i = 0; a && i < json_array_size(a); i++) {
        const json_t *o = json_array_get(a, i);
        if (!strcmp(str(o, "name"), "mine")) mine = !strcmp(str(o, "origin"), "user");
    }
    CHECK(mine);
    json_decref(a);
    CHECK_MSG(lesson_open("mine", L, sc, &err) == 0, "%s",
              file_error_format(&err, buf, sizeof buf));
    /* A file whose lesson is named otherwise: refused by the list, naming the file. */
    snprintf(cmd, sizeof cmd,
             "cp '%s/scenarios/lessons/mine.json' '%s/scenarios/lessons/other.json'", root, root);
    CHECK(system(cmd) == 0);
    snprintf(args, sizeof args, "lessons --logbook '%s/none.sqlite'", tmp);
    cli_bad(tmp, args, "other.json:4: field 'name' = mine", "\"other\"");
    if (saved) {
        setenv("XDG_DATA_HOME", saved, 1);
        free(saved);
    } else {
        unsetenv("XDG_DATA_HOME");
    }
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s/autorot'", root, tmp);
    CHECK(system(cmd) == 0);
    free(L);
    free(sc);
}

/* Writes the shipped straight-in lesson with one replacement into tmp/NAME, its path in out. */
static void mutated(const char *name, const char *from, const char *to, char *out, size_t size)
{
    size_t n = 0;
    char *t = cli_read_file("scenarios/lessons/straight-in.json", &n);
    CHECK(t != NULL);
    if (!t) return;
    char *at = strstr(t, from);
    CHECK_MSG(at != NULL, "'%s' not in straight-in.json", from);
    snprintf(out, size, "%s/%s", tmp, name);
    FILE *f = fopen(out, "wb");
    if (f && at) {
        fwrite(t, 1, (size_t)(at - t), f);
        fputs(to, f);
        fputs(at + strlen(from), f);
    }
    if (f) fclose(f);
    free(t);
}

TEST(bad_lessons_exit_2)
{
    static const struct {
        const char *name, *from, *to, *where, *what;
    } c[] = {
        {"scen.json", "\"scenario\": \"level-60kt-500ft\"", "\"scenario\": \"nowhere\"",
         "scen.json:9: field 'scenario' = nowhere", "no scenarios/nowhere.json"},
        {"meas.json", "\"measure\": \"rotor_percent\"", "\"measure\": \"rotor_pct\"",
         "field 'standards[1].measure' = \"rotor_pct\"", "did you mean 'rotor_percent'"},
        {"phase.json", "\"phase\": \"glide\"", "\"phase\": \"cruise\"",
         "field 'standards[2].phase' = \"cruise\"", "entry, glide, flare"},
        {"unit.json", "\"unit\": \"%\"", "\"unit\": \"rpm\"", "field 'standards[1].unit' = \"rpm\"",
         "\"%\""},
        {"sign.json", "\"max\": 1.5", "\"max\": -1.5", "field 'standards[0].max' = -1.5",
         "0 to 10 s"},
        {"gate.json", "\"height_ft\": 300", "\"height_ft\": 700",
         "field 'gates[0].height_ft' = 700", "less than 600 ft"},
        {"src.json", "\"source\": \"FAA-S-8081-3B VI-B: within 400 ft",
         "\"sauce\": \"FAA-S-8081-3B VI-B: within 400 ft", "'standards[10].sauce'", "source"},
    };
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
        char path[400], args[1200];
        mutated(c[i].name, c[i].from, c[i].to, path, sizeof path);
        snprintf(args, sizeof args, "grade '%s' --pilot hold", path);
        cli_bad(tmp, args, c[i].where, c[i].what);
        /* The replay too, before it draws anything. */
        snprintf(args, sizeof args, "replay --lesson '%s' --frames '%s/bad-frames'", path, tmp);
        cli_bad(tmp, args, c[i].where, NULL);
    }
    cli_bad(tmp, "grade no-such-lesson --pilot hold", "field 'lesson' = no-such-lesson",
            "the lessons found: glide");
    cli_bad(tmp, "grade straight-in", "--pilot", "at least one");
    cli_bad(tmp, "grade straight-in --pilot hold --pilot-delay -1", "--pilot-delay", "0 to 5");
    cli_bad(tmp, "replay scenarios/default.json --lesson straight-in --frames x", "--lesson",
            "not both");
}

/* A pilot's standard by name. */
static const json_t *standard(const json_t *who, const char *name)
{
    const json_t *ss = json_object_get(who, "standards");
    for (size_t i = 0; i < json_array_size(ss); i++)
        if (!strcmp(str(json_array_get(ss, i), "name"), name)) return json_array_get(ss, i);
    return NULL;
}

TEST(grade_the_reference_pilots)
{
    json_t *g = cli_run_json(tmp, "grade straight-in --pilot flight-test --pilot hold", 0, NULL, 0);
    const json_t *ps = json_object_get(g, "pilots");
    CHECK(json_array_size(ps) == 2);
    for (size_t i = 0; i < json_array_size(ps); i++) {
        const json_t *p = json_array_get(ps, i);
        CHECK(json_is_integer(json_object_get(p, "grade")));
        CHECK(json_is_boolean(json_object_get(p, "passed")));
        const json_t *ss = json_object_get(p, "standards");
        CHECK(json_array_size(ss) >= 8);
        for (size_t k = 0; k < json_array_size(ss); k++) {
            const json_t *s = json_array_get(ss, k);
            CHECK(json_object_get(s, "name") && json_object_get(s, "measured") &&
                  json_object_get(s, "tolerance") && json_object_get(s, "met"));
        }
        CHECK(json_array_size(json_object_get(p, "tips")) <= LESSON_TIPS_MAX);
    }
    const json_t *ft = json_array_get(ps, 0), *hold = json_array_get(ps, 1);
    /* The flight-test pilot (the paper's 0.5 s delay) flies the S-58's standards. */
    CHECK_MSG(json_is_true(json_object_get(ft, "passed")), "flight-test: grade %lld",
              (long long)json_integer_value(json_object_get(ft, "grade")));
    CHECK(json_is_true(json_object_get(standard(ft, "entry"), "met")));
    /* The hold pilot never enters: the entry missed, a crash (grade 1), three tips. */
    CHECK(json_is_false(json_object_get(standard(hold, "entry"), "met")));
    CHECK(json_integer_value(json_object_get(hold, "grade")) == 1);
    CHECK(json_array_size(json_object_get(hold, "tips")) == LESSON_TIPS_MAX);
    json_decref(g);
    /* The flight-test pilot 2.5 s late: the collective moves down 0.5 deg 2.6 s after the
     * failure (its lowering at 3.7 deg/s), past the 1.5 s standard. */
    g = cli_run_json(tmp, "grade straight-in --pilot flight-test --pilot-delay 2.5", 0, NULL, 0);
    const json_t *late = json_array_get(json_object_get(g, "pilots"), 0);
    const json_t *e = standard(late, "entry");
    CHECK(json_is_false(json_object_get(e, "met")));
    CHECK_NEAR(json_number_value(json_object_get(e, "measured")), 2.5 + 0.5 / 3.74, 0.02);
    json_decref(g);
    /* The optimal pilot as the reference, on the shortest lesson (one solve, a 3 ft fall): it
     * cushions the hovering autorotation inside every standard, where the hold pilot (no
     * cushion) and the flight-test pilot (it lowers the collective) land too hard. */
    g = cli_run_json(tmp, "grade hovering-autorotation --pilot optimal --pilot hold", 0, NULL, 0);
    const json_t *opt = json_array_get(json_object_get(g, "pilots"), 0);
    const json_t *ss = json_object_get(opt, "standards");
    for (size_t k = 0; k < json_array_size(ss); k++)
        CHECK_MSG(json_is_true(json_object_get(json_array_get(ss, k), "met")), "optimal: %s",
                  str(json_array_get(ss, k), "name"));
    CHECK(json_integer_value(json_object_get(opt, "grade")) == 4);
    const json_t *sink =
        standard(json_array_get(json_object_get(g, "pilots"), 1), "touchdown sink rate");
    CHECK(json_is_false(json_object_get(sink, "met")));
    json_decref(g);
}

/* A row of the references' table (docs/lessons.md, "The references"): a pilot's grade of a
 * lesson and the standards it misses (",a,b,": the others are met, or not graded). */
typedef struct grade_row {
    const char *lesson, *pilot;
    int grade;
    const char *missed;
} grade_row;

/* Grades rows[0..n) (one lesson, one flight per row, in order) and checks each; the JSON is
 * returned for the caller's figures (free it). */
static json_t *grade_rows(const grade_row *rows, int n, const char *extra)
{
    char args[800];
    int len = snprintf(args, sizeof args, "grade %s", rows[0].lesson);
    for (int i = 0; i < n; i++)
        len += snprintf(args + len, sizeof args - (size_t)len, " --pilot %s", rows[i].pilot);
    snprintf(args + len, sizeof args - (size_t)len, " %s", extra ? extra : "");
    json_t *g = cli_run_json(tmp, args, 0, NULL, 0);
    const json_t *ps = json_object_get(g, "pilots");
    CHECK_MSG(json_array_size(ps) == (size_t)n, "%s", args);
    for (int i = 0; i < n && i < (int)json_array_size(ps); i++) {
        const json_t *p = json_array_get(ps, i);
        const int grade = (int)json_integer_value(json_object_get(p, "grade"));
        CHECK_MSG(grade == rows[i].grade, "%s %s: grade %d, not %d", rows[i].lesson, rows[i].pilot,
                  grade, rows[i].grade);
        CHECK(json_is_true(json_object_get(p, "passed")) == (rows[i].grade >= 3));
        const json_t *ss = json_object_get(p, "standards");
        for (size_t k = 0; k < json_array_size(ss); k++) {
            const json_t *s = json_array_get(ss, k);
            char name[80];
            snprintf(name, sizeof name, ",%s,", str(s, "name"));
            const bool want_missed = strstr(rows[i].missed, name) != NULL;
            CHECK_MSG(json_is_false(json_object_get(s, "met")) == want_missed,
                      "%s %s: '%s' %s, expected %s (measured %g)", rows[i].lesson, rows[i].pilot,
                      str(s, "name"), want_missed ? "not missed" : "missed",
                      want_missed ? "missed" : "met or not graded",
                      json_number_value(json_object_get(s, "measured")));
        }
    }
    return g;
}

static double measured(const json_t *g, int who, const char *standard_name)
{
    const json_t *p = json_array_get(json_object_get(g, "pilots"), (size_t)who);
    return json_number_value(json_object_get(standard(p, standard_name), "measured"));
}

/* The R22's syllabus against the shipped pilots: the rows of docs/lessons.md's table for the
 * flight-test and hold pilots (all nine lessons, about 2 s) and the optimal pilot's hovering
 * autorotation (one solve and a 3 ft fall). Why each row is what it is:
 * - The flight-test pilot flies the R22's numbers of scenarios/r22/level-60kt-500ft.json: the
 *   paper's 0.5 s delay, the lever to 4 deg in 0.5 s, a 65 kt glide. It enters in time and
 *   holds the rotor (90-110 %) and the glide: it passes the lessons that end at altitude or in
 *   a hover, the low-rotor recovery and the high hover. Its flare (from 100 ft, or 3 s above
 *   the ground, down a line to 10 kt at 10 ft: the paper's test pilot's early flare) slows the
 *   light R22 to 40 kt at 60 ft, where it stops sinking, pitches down and flares again at
 *   45 ft: the glide, measured to the last flare, loses its airspeed (39 kt for 5 s), the one
 *   standard it misses in the touchdown lessons, which it lands safely (E 0.86). From a 3 ft
 *   hover it lowers the collective and falls (11 ft/s); inside the H-V region it lands 12.6
 *   above the optimum's E.
 * - The hold pilot never lowers the collective: no entry, the rotor decays below 80 %, a crash
 *   wherever it must glide to the ground (grade 1: the straight-ins, the unannounced failure,
 *   the high hover); the throttle of the recoveries at altitude saves it (grade 2), the H-V
 *   lesson does not hold its crash against it (grade 2), and from a 3 ft hover its held
 *   collective cushions a little (5.9 ft/s, grade 2).
 * - The optimal pilot cushions the hovering autorotation (3.2 ft/s) but lands drifting back
 *   1.1 kt: its objective weighs a rearward speed as a forward one, and the skids' 20 kt
 *   limit makes 1 kt cost E 0.003. */
TEST(grade_the_r22_reference_pilots)
{
    static const char *const lessons[] = {"power-failure-at-altitude",
                                          "glide",
                                          "straight-in-recovery",
                                          "straight-in",
                                          "unannounced-failure",
                                          "hovering-autorotation",
                                          "low-rotor-recovery",
                                          "high-hover",
                                          "hv-unsafe"};
    static const char *const ft_missed[] = {",",
                                            ",",
                                            ",",
                                            ",glide airspeed,",
                                            ",glide airspeed,",
                                            ",touchdown sink rate,",
                                            ",",
                                            ",",
                                            ",touchdown against the optimum,"};
    static const int ft_grade[] = {4, 4, 4, 2, 2, 2, 4, 4, 2};
    static const char *const hold_missed[] = {
        ",entry,rotor in the entry,rotor in the glide,glide airspeed,",
        ",entry,rotor in the glide,glide airspeed,steady descent,",
        ",entry,rotor in the entry,rotor in the glide,glide airspeed,hover height,hover over the "
        "point,steady hover,",
        ",entry,rotor in the entry,rotor in the glide,glide airspeed,flare,collective pull,"
        "level-off,touchdown,touchdown sink rate,level touchdown,on the point,",
        ",entry,rotor in the entry,rotor in the glide,glide airspeed,touchdown,touchdown sink "
        "rate,level touchdown,",
        ",touchdown sink rate,",
        ",entry,detect and correct,rotor minimum,",
        ",entry,rotor minimum,touchdown,touchdown sink rate,no rearward touchdown,",
        ",entry,touchdown against the optimum,"};
    static const int hold_grade[] = {2, 2, 1, 1, 1, 2, 2, 1, 2};
    for (int i = 0; i < 9; i++) {
        char name[64];
        snprintf(name, sizeof name, "r22/%s", lessons[i]);
        const grade_row rows[] = {{name, "flight-test", ft_grade[i], ft_missed[i]},
                                  {name, "hold", hold_grade[i], hold_missed[i]}};
        json_t *g = grade_rows(rows, 2, NULL);
        /* The flight-test pilot's entry: its 0.5 s delay, then the lever from the 65 kt trim's
         * 7.66 deg to 4 deg in 0.5 s moves 0.5 deg in 0.068 s (the climb's and the hover's
         * higher trims, a little less). */
        if (i < 5) CHECK_NEAR(measured(g, 0, "entry"), 0.5 + 0.5 / (3.66 / 0.5), 0.006);
        if (!strcmp(lessons[i], "straight-in")) {
            /* Its double flare: the glide's airspeed down to about 40 kt; its last flare, pull
             * and level-off inside the R22's windows; a safe touchdown near the point. */
            CHECK(measured(g, 0, "glide airspeed") > 30 && measured(g, 0, "glide airspeed") < 45);
            CHECK_NEAR(measured(g, 0, "flare"), 45, 5);
            CHECK(measured(g, 0, "touchdown") > 0.5 && measured(g, 0, "touchdown") < 1.0);
            CHECK(measured(g, 0, "on the point") < 100);
        }
        if (!strcmp(lessons[i], "hovering-autorotation")) {
            /* Under a free fall's 13.9 ft/s from 3 ft; the held collective's cushion between. */
            CHECK(measured(g, 0, "touchdown sink rate") > 8 &&
                  measured(g, 0, "touchdown sink rate") < 13.9);
            CHECK(measured(g, 1, "touchdown sink rate") > 5 &&
                  measured(g, 1, "touchdown sink rate") < 8);
        }
        if (!strcmp(lessons[i], "low-rotor-recovery")) {
            /* The horn from 0.24 s (97 %) to the rotor's 99 % with the throttle on at 3 s. */
            CHECK_NEAR(measured(g, 0, "detect and correct"), 6.0, 0.3);
            CHECK(measured(g, 1, "rotor minimum") < 80);
        }
        json_decref(g);
    }
    /* The flight-test pilot 2.5 s late misses the R22's 0.7 s entry. */
    const grade_row late[] = {
        {"r22/straight-in", "flight-test", 2, ",entry,rotor in the entry,glide airspeed,"}};
    json_t *g = grade_rows(late, 1, "--pilot-delay 2.5");
    CHECK_NEAR(measured(g, 0, "entry"), 2.5 + 0.5 / (3.66 / 0.5), 0.006);
    json_decref(g);
    const grade_row opt[] = {
        {"r22/hovering-autorotation", "optimal", 2, ",no rearward touchdown,"}};
    g = grade_rows(opt, 1, NULL);
    CHECK(measured(g, 0, "touchdown sink rate") < 4.0);
    CHECK(measured(g, 0, "no rearward touchdown") < -1.0 &&
          measured(g, 0, "no rearward touchdown") > -1.5);
    json_decref(g);
}

/* The optimal pilot on the R22's straight-in, high hover and H-V lesson (heavy: about 35 s of
 * re-planning in release; its code runs lighter in the hovering autorotation above).
 * - From 600 ft at 65 kt any glide lands the R22 softly (the first plan's E* is 0.00), so the
 *   optimal landing is no reference for the glide: it rides the optimizer's rotor floor, the
 *   80 % stall rule (limits.rotor_speed_min_ratio) below the flight manual's 90 %, slows to
 *   37-52 kt, lowers the collective 1.7 s after the failure, flares from 137 ft and is outside
 *   the gate without going around; it lands safely near the point (E 0.23).
 * - From the 600 ft hover, and inside the H-V region from the 100 ft hover, the touchdown binds:
 *   it meets every standard (E 0.29; E 14.3 against the open-loop optimum's 14.8). */
TEST(grade_the_r22_optimal_pilot)
{
    const grade_row si[] = {{"r22/straight-in", "optimal", 2,
                             ",entry,rotor in the entry,rotor in the glide,glide airspeed,flare,"}};
    json_t *g = grade_rows(si, 1, NULL);
    CHECK(measured(g, 0, "touchdown") < 0.5);
    CHECK(measured(g, 0, "rotor in the glide") > 78 && measured(g, 0, "rotor in the glide") < 85);
    const json_t *gate = json_array_get(
        json_object_get(json_array_get(json_object_get(g, "pilots"), 0), "gates"), 0);
    CHECK(json_is_false(json_object_get(gate, "inside")) &&
          json_is_false(json_object_get(gate, "met")));
    json_decref(g);
    const grade_row hh[] = {{"r22/high-hover", "optimal", 4, ","}};
    g = grade_rows(hh, 1, NULL);
    json_decref(g);
    const grade_row hv[] = {{"r22/hv-unsafe", "optimal", 4, ","}};
    g = grade_rows(hv, 1, NULL);
    CHECK(measured(g, 0, "touchdown against the optimum") < 0.5);
    json_decref(g);
}

static json_t *load(const char *path)
{
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    CHECK_MSG(j != NULL, "%s: %s", path, je.text);
    return j;
}

TEST(recording_graded_headless_gives_the_same_grade)
{
    char rec[300], dir[300], out[300], args[1200];
    snprintf(rec, sizeof rec, "%s/lesson.csv", tmp);
    snprintf(dir, sizeof dir, "%s/frames", tmp);
    snprintf(out, sizeof out, "%s/grade.json", tmp);
    cli_result *r = malloc(sizeof *r);
    snprintf(args, sizeof args,
             "replay --lesson straight-in-recovery --pilot flight-test --record '%s' --frames "
             "'%s' --no-ghost --fps 1 --size 64x64",
             rec, dir);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    /* The callouts as the flight made them: the gate, then the instructor's call. */
    CHECK_MSG(strstr(r->err, "300 FT GATE: CONTINUE") && strstr(r->err, "POWER RECOVERY"), "%s",
              r->err);
    snprintf(args, sizeof args, "grade straight-in-recovery --pilot 'recorded:%s' -o '%s'", rec,
             out);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    char summary[400];
    snprintf(summary, sizeof summary, "%s/summary.json", dir);
    json_t *s = load(summary), *g = load(out);
    json_t *window = json_object_get(s, "lesson");
    json_t *p = json_deep_copy(json_array_get(json_object_get(g, "pilots"), 0));
    CHECK(window && p);
    if (window && p) {
        json_object_del(p, "pilot");
        json_object_del(p, "run");
        char *a = lesson_grade_dumps(window), *b = lesson_grade_dumps(p);
        CHECK_MSG(a && b && strcmp(a, b) == 0, "replay's grade:\n%s\nheadless:\n%s", a, b);
        free(a);
        free(b);
        /* The power recovery to a hover, passed. */
        CHECK_STR(str(json_object_get(window, "ending"), "flown"), "hover");
        CHECK(json_is_true(json_object_get(window, "passed")));
    }
    json_decref(p);
    json_decref(s);
    json_decref(g);
    /* The lesson is part of the recording's hash: refused for the bare scenario. */
    snprintf(args, sizeof args, "sim scenarios/level-60kt-500ft.json --pilot 'recorded:%s'", rec);
    cli_bad(tmp, args, "lesson.csv:2", "another scenario");
    /* The recording holds the throttle: version 3, its column, the throttle closed at the
     * failure and open again for the recovery. */
    char *t = cli_read_file(rec, NULL);
    CHECK(t && strncmp(t, "# autorot-recording format_version 3\n", 37) == 0);
    CHECK(t && strstr(t, "\nstep,collective_rad,cyclic_rad,throttle,failure\n"));
    CHECK(t && strstr(t, "\n3000,") && strstr(strstr(t, "\n3000,"), ",0,1\n")); /* at 3 s */
    free(t);
    free(r);
}

TEST(format_2_recording_still_replays)
{
    /* A format 3 recording of the default scenario, rewritten as format 2 (no throttle
     * column, as version 2 wrote them), flies the same telemetry. */
    char r3[300], r2[300], args[800];
    snprintf(r3, sizeof r3, "%s/r3.csv", tmp);
    snprintf(r2, sizeof r2, "%s/r2.csv", tmp);
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot flight-test --record '%s'", r3);
    json_t *a = cli_run_json(tmp, args, 0, NULL, 0);
    size_t n = 0;
    char *t = cli_read_file(r3, &n);
    FILE *f = fopen(r2, "wb");
    CHECK(t && f);
    if (t && f) {
        for (char *line = strtok(t, "\n"); line; line = strtok(NULL, "\n")) {
            if (!strcmp(line, "# autorot-recording format_version 3")) {
                fputs("# autorot-recording format_version 2\n", f);
            } else if (!strcmp(line, "step,collective_rad,cyclic_rad,throttle,failure")) {
                fputs("step,collective_rad,cyclic_rad,failure\n", f);
            } else if (line[0] != '#') {
                /* Drop the fourth field, the throttle: step,collective,cyclic,throttle,failure. */
                char *c = strchr(line, ','), *c2 = c ? strchr(c + 1, ',') : NULL;
                char *c3 = c2 ? strchr(c2 + 1, ',') : NULL, *c4 = c3 ? strchr(c3 + 1, ',') : NULL;
                if (c4) {
                    fwrite(line, 1, (size_t)(c3 - line), f);
                    fprintf(f, "%s\n", c4);
                }
            } else {
                fprintf(f, "%s\n", line);
            }
        }
    }
    if (f) fclose(f);
    free(t);
    snprintf(args, sizeof args, "sim scenarios/default.json --pilot 'recorded:%s'", r2);
    json_t *b = cli_run_json(tmp, args, 0, NULL, 0);
    if (a && b) CHECK_STR(str(b, "telemetry_hash"), str(a, "telemetry_hash"));
    json_decref(a);
    json_decref(b);
}

/* The logbook's key measures are the lesson grader's by name: each names a measure of
 * app/debrief/measures.h, which logbook_measure_of takes for it, and no other measure of the
 * grader is a key one, whatever the standard's name ("rotor in the entry"). */
TEST(the_logbooks_key_measures_are_the_graders)
{
    int keys = 0;
    for (int k = 0; k < LOGBOOK_MEASURES; k++) {
        const char *g = logbook_measure_grader((logbook_measure)k);
        CHECK_MSG(measure_from_name(g) >= 0, "%s is no measure of the grader", g);
        CHECK(logbook_measure_of(g, "rotor in the entry") == k);
    }
    for (int m = 0; m < MEASURE_COUNT; m++) {
        const char *name = measure_info_of((measure_id)m)->name;
        const int k = logbook_measure_of(name, "rotor in the entry");
        if (k >= 0) {
            keys++;
            CHECK_STR(logbook_measure_grader((logbook_measure)k), name);
        }
    }
    CHECK(keys == LOGBOOK_MEASURES);
}

/* grade --logbook: the flights with their grades, once; progress reads them. */
TEST(grade_records_its_flights_in_the_logbook)
{
    char file[400], args[1200], err[8192];
    snprintf(file, sizeof file, "%s/graded/logbook.sqlite", tmp);
    snprintf(args, sizeof args,
             "grade straight-in --pilot flight-test --pilot hold --logbook='%s' --trainee ann",
             file);
    json_t *g = cli_run_json(tmp, args, 0, err, sizeof err);
    CHECK_MSG(strstr(err, "2 flight(s) of straight-in recorded for ann"), "%s", err);
    json_decref(g);
    logbook_def d;
    logbook_def_default(&d);
    d.path = file;
    d.create = false;
    logbook_error lerr;
    logbook *lb = logbook_open(&d, &lerr);
    CHECK_MSG(lb != NULL, "%s", lerr.message);
    if (!lb) return;
    logbook_flight *fl = NULL;
    long n = 0;
    const logbook_filter f = {0};
    CHECK(logbook_list(lb, &f, &fl, &n, &lerr) == 0 && n == 2);
    char rec[LOGBOOK_PATH_MAX] = "";
    for (long i = 0; i < n; i++) {
        CHECK_STR(fl[i].lesson, "straight-in");
        CHECK_STR(fl[i].state, "done");
        CHECK_STR(fl[i].trainee, "ann");
        logbook_grade *gr = NULL;
        int ng = 0;
        CHECK(logbook_grades(lb, fl[i].id, &gr, &ng, &lerr) == 0);
        CHECK(ng == 11); /* straight-in's standards */
        for (int k = 0; k < ng; k++)
            if (!strcmp(gr[k].standard, "entry")) CHECK_NEAR(gr[k].high, 1.5, 1e-9);
        free(gr);
        /* The flight-test pilot's controls, recorded for it: a recording that replays. */
        if (!strcmp(fl[i].verdict, "safe")) snprintf(rec, sizeof rec, "%s", fl[i].recording);
    }
    free(fl);
    logbook_progress p;
    CHECK(logbook_progress_get(lb, "ann", &p, &lerr) == 0);
    CHECK(p.n_lessons == 1 && p.lessons[0].attempts == 2 && p.lessons[0].passed == 1);
    CHECK_STR(p.lessons[0].best_grade, "4");
    /* The entry delay's trend: the flight-test pilot's 0.6 s (the hold pilot never entered),
     * its band the entry standard's (at most 1.5 s), not the entry's rotor band. */
    int measured = 0;
    for (long i = 0; i < p.n_points; i++)
        if (!isnan(p.points[i].value[LOGBOOK_ENTRY_DELAY])) {
            measured++;
            CHECK_NEAR(p.points[i].value[LOGBOOK_ENTRY_DELAY], 0.635, 0.01);
        }
    CHECK(measured == 1);
    CHECK_NEAR(p.band_high[LOGBOOK_ENTRY_DELAY], 1.5, 1e-9);
    CHECK_STR(p.band_standard[LOGBOOK_ENTRY_DELAY], "entry");
    logbook_progress_free(&p);
    logbook_close(lb);
    /* The same recording graded again: already there, nothing added. */
    CHECK(rec[0] != '\0');
    snprintf(args, sizeof args, "grade straight-in --pilot 'recorded:%s' --logbook '%s'", rec,
             file);
    json_t *again = cli_run_json(tmp, args, 0, err, sizeof err);
    CHECK_MSG(strstr(err, "already in the logbook") && strstr(err, "0 flight(s)"), "%s", err);
    const json_t *ag = json_array_get(json_object_get(again, "pilots"), 0);
    CHECK(json_integer_value(json_object_get(ag, "grade")) == 4);
    json_decref(again);
    /* Bad input, before any flight: --trainee alone, a file that is not a logbook. */
    cli_bad(tmp, "grade straight-in --pilot hold --trainee ann", "--trainee", "--logbook");
    snprintf(args, sizeof args,
             "grade straight-in --pilot hold --logbook=%s/scenarios/default.json",
             getenv("AUTOROT_SOURCE_DIR") ? getenv("AUTOROT_SOURCE_DIR") : ".");
    cli_bad(tmp, args, "--logbook", "not an autorot logbook");
}

/* fly --lesson: bad input is found before any window (no display is needed to see it). */
TEST(fly_refuses_a_bad_lesson_before_its_window)
{
    char path[400], args[1200];
    cli_bad(tmp, "fly --lesson no-such-lesson", "field 'lesson' = no-such-lesson",
            "the lessons found: glide");
    mutated("fly-meas.json", "\"measure\": \"rotor_percent\"", "\"measure\": \"rotor_pct\"", path,
            sizeof path);
    snprintf(args, sizeof args, "fly --lesson '%s'", path);
    cli_bad(tmp, args, "fly-meas.json:", "field 'standards[1].measure' = \"rotor_pct\"");
    cli_bad(tmp, "fly scenarios/default.json --lesson straight-in", "--lesson", "not both");
    cli_bad(tmp, "fly --lesson straight-in --failure key", "--lesson", "not both");
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    snprintf(tmp, sizeof tmp, "/tmp/autorot-lessons-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    RUN(every_lesson_loads_and_names_its_sources);
    RUN(lessons_lists_the_syllabus);
    RUN(lesson_list_keeps_to_a_helicopter);
    RUN(lessons_show_the_logbooks_best_grade);
    RUN(lessons_are_found_in_the_data_roots);
    RUN(bad_lessons_exit_2);
    RUN(grade_the_reference_pilots);
    RUN(grade_the_r22_reference_pilots);
    RUN(grade_the_r22_optimal_pilot);
    RUN(recording_graded_headless_gives_the_same_grade);
    RUN(format_2_recording_still_replays);
    RUN(the_logbooks_key_measures_are_the_graders);
    RUN(grade_records_its_flights_in_the_logbook);
    RUN(fly_refuses_a_bad_lesson_before_its_window);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0) return 1;
    return TESTKIT_DONE();
}
