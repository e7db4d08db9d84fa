/* cmd_lessons.c: `autorot lessons [--json] [--helicopter NAME]` lists the syllabi: every lesson
 * of scenarios/lessons/ and its folders in the data roots (app/cli/cli_find.h), grouped by
 * helicopter, each in its order, with its group, its title and the trainee's best grade so far
 * from the logbook (logbook_best_grades_at, docs/logbook.md); each file checked (a bad one is
 * bad input, exit 2; app/lesson/lesson_list.h). --helicopter keeps one helicopter's syllabus.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/cli.h"
#include "app/cli/cli_find.h"
#include "app/cli/output.h"
#include "app/commands.h"
#include "app/lesson/lesson_list.h"
#include "logbook/logbook.h"

static const cli_opt lessons_opts[] = {
    {"json", false,
     "print a JSON list of {name, title, group, order, helicopter, file, origin, scenario, "
     "ending, failure, best_grade}"},
    {"helicopter", true,
     "one helicopter's syllabus only: its file's name, as autorot helicopters lists it (s58, "
     "r22)"},
    {"names", false, "print the lessons' names only, one a line (the shell's completion)"},
    {"logbook", true,
     "the logbook FILE the best grades come from (default $XDG_DATA_HOME/autorot/"
     "logbook.sqlite; none yet: no grades)"},
    {"trainee", true, "whose best grades (default: the logbook's last trainee)"},
};

const cli_command cmd_lessons_cli = {
    .name = "lessons",
    .opts = lessons_opts,
    .n_opts = (int)(sizeof lessons_opts / sizeof lessons_opts[0]),
    .min_pos = 0,
    .max_pos = 0,
    .pos_names = "",
    .usage = "[--json | --names] [--helicopter NAME] [--logbook FILE] [--trainee NAME]",
    .what = "Lists the syllabi: the autorotation lessons of scenarios/lessons/ (in every\n"
            "data directory, see FILES), grouped by the helicopter they fly (a helicopter's\n"
            "own folder: scenarios/lessons/r22/ holds the R22's, named r22/NAME), each in\n"
            "the order it is flown, with its name (what autorot grade and replay --lesson\n"
            "take), its group, its title and the trainee's best grade so far from the\n"
            "logbook (docs/logbook.md). docs/lessons.md describes the lessons and their\n"
            "standards.\n"
            "example: autorot lessons --helicopter r22",
    .summary = "the syllabus: the autorotation lessons, in order, with the best grades",
    .complete = NULL,
};

typedef struct best_grades {
    logbook_lesson_best *b;
    int n;
} best_grades;

/* lesson_best_grade_fn over the logbook's list: a whole grade 1-4 only. */
static int best_of(void *ctx, const char *name, int *grade)
{
    const best_grades *g = ctx;
    for (int i = 0; i < g->n; i++) {
        if (strcmp(g->b[i].lesson, name)) continue;
        char *end;
        const long v = strtol(g->b[i].grade, &end, 10);
        if (end == g->b[i].grade || *end || v < 1 || v > 4) return -1;
        *grade = (int)v;
        return 0;
    }
    return -1;
}

int cmd_lessons(int argc, char **argv)
{
    cli c;
    int rc;
    if (cli_start(&c, &cmd_lessons_cli, argc, argv, &rc)) return rc;
    if (cli_has(&c, "names")) { /* the files' names, unread: a bad lesson still completes */
        cli_find_roots r;
        cli_find_entry *f;
        int nf;
        cli_find_roots_process(&r);
        if (cli_find_list(&r, CLI_FIND_LESSON, false, &f, &nf)) return 1;
        for (int i = 0; i < nf; i++) printf("%s\n", f[i].name);
        free(f);
        return 0;
    }
    lesson_entry *e;
    int n;
    file_error err;
    if (lesson_list(&e, &n, &err)) {
        cli_report("lessons", &err);
        return 2;
    }
    if (n == 0) {
        fprintf(stderr, "autorot lessons: no lessons found: no scenarios/lessons/*.json in any "
                        "data directory (autorot --help, FILES)\n");
        return 1;
    }
    const char *heli = cli_str(&c, "helicopter", NULL);
    if (heli) {
        const int kept = lesson_list_keep_helicopter(e, n, heli);
        if (kept == 0) { /* the helicopters that have lessons, in the error */
            char names[256] = "";
            size_t used = 0;
            for (int i = 0; i < n && used < sizeof names - 40; i++)
                if (i == 0 || strcmp(e[i].helicopter, e[i - 1].helicopter))
                    used += (size_t)snprintf(names + used, sizeof names - used, "%s%s",
                                             used ? ", " : "", e[i].helicopter);
            file_error_set(&c.err, "command line", 0, "--helicopter", heli, names,
                           "no lessons fly the helicopter '%s' (the helicopters with lessons: "
                           "%s; `autorot helicopters` lists the helicopter files)",
                           heli, names);
            cli_print_error(&c);
            lesson_list_free(e);
            return 2;
        }
        n = kept;
    }
    /* The logbook's best grades (none yet: none). */
    best_grades g = {NULL, 0};
    char who[LOGBOOK_TEXT_MAX] = "";
    logbook_error lerr;
    const char *given = cli_str(&c, "logbook", NULL);
    if (logbook_best_grades_at(given, cli_str(&c, "trainee", NULL), who, sizeof who, &g.b, &g.n,
                               &lerr)) {
        const bool bad = lerr.status == LOGBOOK_REFUSED || lerr.status == LOGBOOK_BAD_VALUE;
        if (given && bad) {
            file_error_set(&c.err, "command line", 0, "--logbook", given, "an autorot logbook FILE",
                           "%s", lerr.message);
            cli_print_error(&c);
        } else {
            fprintf(stderr, "autorot lessons: %s\n", lerr.message);
        }
        lesson_list_free(e);
        return bad ? 2 : 1;
    }
    if (cli_has(&c, "json")) {
        json_t *a = lesson_list_json(e, n, best_of, &g);
        rc = output_json_stdout(a) ? 1 : 0;
        json_decref(a);
    } else {
        for (int i = 0; i < n; i++) {
            if (i == 0 || strcmp(e[i].helicopter, e[i - 1].helicopter)) {
                /* A helicopter's syllabus: its heading, then its lessons. */
                int k = i;
                while (k < n && !strcmp(e[k].helicopter, e[i].helicopter)) k++;
                printf("%s%s: %s, %d lesson%s\n", i ? "\n" : "", e[i].helicopter,
                       e[i].helicopter_title, k - i, k - i == 1 ? "" : "s");
                printf("  %-5s  %-30s  %-16s  %-4s  %s\n", "order", "name", "group", "best",
                       "title");
            }
            int best;
            char bs[8] = "-";
            if (best_of(&g, e[i].name, &best) == 0) snprintf(bs, sizeof bs, "%d", best);
            printf("  %-5d  %-30s  %-16s  %-4s  %s\n", e[i].order, e[i].name, e[i].group, bs,
                   e[i].title);
        }
        if (g.n && who[0]) printf("best grades: %s's, from the logbook\n", who);
        rc = 0;
    }
    free(g.b);
    lesson_list_free(e);
    return rc;
}
