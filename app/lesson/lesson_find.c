/* lesson_find.c: names to paths (see lesson_find.h). */
#define _DEFAULT_SOURCE /* realpath */
#include "app/lesson/lesson_find.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "app/cli/cli_find.h"

int lesson_find_lesson(const char *name, char *out, size_t size, file_error *err)
{
    return cli_find_file(CLI_FIND_LESSON, name, out, size, err);
}

/* ROOT of ROOT/scenarios/lessons/x.json or ROOT/scenarios/lessons/FOLDER/x.json (a
 * helicopter's syllabus), resolved, or false. */
static bool lesson_root(const char *lesson_path, char *out, size_t size)
{
    char real[PATH_MAX];
    if (!realpath(lesson_path, real)) return false;
    const char *tail = "/scenarios/lessons/";
    const char *cut = NULL;
    for (const char *c = strstr(real, tail); c; c = strstr(c + 1, tail)) cut = c;
    if (!cut) return false;
    const char *folder = strchr(cut + strlen(tail), '/');
    if (folder && strchr(folder + 1, '/')) return false;
    return snprintf(out, size, "%.*s", (int)(cut - real), real) < (int)size && cut > real;
}

int lesson_find_scenario(const char *name, const char *lesson_path, int line, char *out,
                         size_t size, file_error *err)
{
    cli_find_roots *r = malloc(sizeof *r);
    if (!r) return file_error_set(err, lesson_path, line, "scenario", name, NULL, "out of memory");
    cli_find_roots_process(r);
    /* The lesson's own root first (cli_find_roots: a directory once, the earlier wins). */
    char own[CLI_FIND_PATH_MAX];
    if (lesson_root(lesson_path, own, sizeof own)) {
        int k = 0;
        while (k < r->n && strcmp(r->root[k].dir, own)) k++;
        if (k == r->n && r->n == CLI_FIND_ROOTS_MAX) k = r->n - 1; /* the last one gives way */
        if (k == r->n) r->n++;
        memmove(&r->root[1], &r->root[0], (size_t)k * sizeof r->root[0]);
        snprintf(r->root[0].dir, sizeof r->root[0].dir, "%s", own);
        r->root[0].origin = CLI_FIND_PATH;
    }
    int rc = -1;
    for (int i = 0; i < r->n && rc; i++) {
        char p[CLI_FIND_PATH_MAX + 300];
        struct stat st;
        snprintf(p, sizeof p, "%s/%s/%s.json", r->root[i].dir, cli_find_kind_dir(CLI_FIND_SCENARIO),
                 name);
        if (strlen(p) < size && stat(p, &st) == 0 && S_ISREG(st.st_mode)) {
            snprintf(out, size, "%s", p);
            rc = 0;
        }
    }
    if (rc) {
        char names[256];
        cli_find_names(r, CLI_FIND_SCENARIO, names, sizeof names);
        file_error_set(err, lesson_path, line, "scenario", name, names,
                       "unknown scenario: no scenarios/%s.json in the lesson's data root or any "
                       "other (`autorot scenarios` lists them)",
                       name);
    }
    free(r);
    return rc;
}
