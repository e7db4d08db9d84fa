/* lesson_list.c: the syllabus (see lesson_list.h). */
#define _POSIX_C_SOURCE 200809L
#include "app/lesson/lesson_list.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/cli_find.h"
#include "app/lesson/lesson_find.h"

/* Grouped by helicopter, then the syllabus's order, then the name. */
static int by_order(const void *a, const void *b)
{
    const lesson_entry *x = a, *y = b;
    const int h = strcmp(x->helicopter, y->helicopter);
    if (h) return h;
    if (x->order != y->order) return x->order < y->order ? -1 : 1;
    return strcmp(x->name, y->name);
}

/* The lesson's helicopter, from its scenario: the helicopter file's name ("r22" of
 * .../helicopters/r22.json) and its "name" field. Returns 0, or -1 with err. */
static int helicopter_of(const lesson *L, lesson_entry *x, scenario *sc, file_error *err)
{
    char spath[SCENARIO_PATH_MAX];
    if (lesson_find_scenario(L->scenario, L->path, L->scenario_line, spath, sizeof spath, err) ||
        scenario_load(spath, sc, err))
        return -1;
    const char *base = strrchr(sc->heli_path, '/');
    base = base ? base + 1 : sc->heli_path;
    size_t len = strlen(base);
    if (len > 5 && !strcmp(base + len - 5, ".json")) len -= 5;
    if (len >= sizeof x->helicopter) len = sizeof x->helicopter - 1;
    memcpy(x->helicopter, base, len);
    x->helicopter[len] = '\0';
    snprintf(x->helicopter_title, sizeof x->helicopter_title, "%s", sc->heli.name);
    return 0;
}

int lesson_list(lesson_entry **out, int *n, file_error *err)
{
    *out = NULL;
    *n = 0;
    cli_find_roots *r = malloc(sizeof *r);
    lesson *L = malloc(sizeof *L);
    scenario *sc = malloc(sizeof *sc);
    cli_find_entry *f = NULL;
    int nf = 0;
    int rc = 0;
    if (r) cli_find_roots_process(r);
    if (!r || !L || !sc || cli_find_list(r, CLI_FIND_LESSON, false, &f, &nf))
        rc = file_error_set(err, "lessons", 0, NULL, NULL, NULL, "out of memory");
    lesson_entry *e = nf > 0 ? calloc((size_t)nf, sizeof *e) : NULL;
    if (!rc && nf > 0 && !e)
        rc = file_error_set(err, "lessons", 0, NULL, NULL, NULL, "out of memory");
    for (int i = 0; i < nf && !rc; i++) {
        if (lesson_load(f[i].path, L, err)) {
            rc = -1;
            break;
        }
        /* The name is the file's: what `autorot grade NAME` finds (cli_find.h). */
        if (strcmp(L->name, f[i].name)) {
            char allowed[sizeof f[i].name + 8];
            snprintf(allowed, sizeof allowed, "\"%s\"", f[i].name);
            rc = file_error_set(err, f[i].path, L->name_line, "name", L->name, allowed,
                                "a lesson's name is its file's name (without .json)");
            break;
        }
        lesson_entry *x = &e[(*n)++];
        if (helicopter_of(L, x, sc, err)) {
            rc = -1;
            break;
        }
        snprintf(x->name, sizeof x->name, "%s", L->name);
        snprintf(x->title, sizeof x->title, "%s", L->title);
        snprintf(x->group, sizeof x->group, "%s", L->group);
        snprintf(x->file, sizeof x->file, "%s", f[i].path);
        snprintf(x->origin, sizeof x->origin, "%s", cli_find_origin_name(f[i].origin));
        snprintf(x->scenario, sizeof x->scenario, "%s", L->scenario);
        x->order = L->order;
        x->ending = L->ending;
        x->simulated = L->failure.simulated;
    }
    free(f);
    free(sc);
    free(L);
    free(r);
    if (rc) {
        free(e);
        *n = 0;
        return -1;
    }
    if (*n > 1) qsort(e, (size_t)*n, sizeof *e, by_order);
    *out = e;
    return 0;
}

void lesson_list_free(lesson_entry *e)
{
    free(e);
}

int lesson_list_next(const lesson_entry *e, int n, int i)
{
    if (i < 0 || i >= n) return -1;
    if (i + 1 < n && !strcmp(e[i + 1].helicopter, e[i].helicopter)) return i + 1;
    int first = i; /* the end of the group: back to its first lesson (the list is grouped) */
    while (first > 0 && !strcmp(e[first - 1].helicopter, e[i].helicopter)) first--;
    return first;
}

int lesson_list_find(const lesson_entry *e, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (!strcmp(e[i].name, name)) return i;
    return -1;
}

int lesson_list_keep_helicopter(lesson_entry *e, int n, const char *helicopter)
{
    int k = 0;
    for (int i = 0; i < n; i++)
        if (!strcmp(e[i].helicopter, helicopter)) {
            if (k != i) e[k] = e[i];
            k++;
        }
    return k;
}

json_t *lesson_list_json(const lesson_entry *e, int n, lesson_best_grade_fn best, void *ctx)
{
    json_t *a = json_array();
    for (int i = 0; i < n; i++) {
        json_t *o = json_object();
        json_object_set_new(o, "name", json_string(e[i].name));
        json_object_set_new(o, "title", json_string(e[i].title));
        json_object_set_new(o, "group", json_string(e[i].group));
        json_object_set_new(o, "order", json_integer(e[i].order));
        json_object_set_new(o, "helicopter", json_string(e[i].helicopter));
        json_object_set_new(o, "file", json_string(e[i].file));
        json_object_set_new(o, "origin", json_string(e[i].origin));
        json_object_set_new(o, "scenario", json_string(e[i].scenario));
        json_object_set_new(o, "ending", json_string(lesson_ending_name(e[i].ending)));
        json_object_set_new(o, "failure", json_string(e[i].simulated ? "simulated" : "real"));
        int g;
        json_object_set_new(o, "best_grade",
                            best && best(ctx, e[i].name, &g) == 0 ? json_integer(g) : json_null());
        json_array_append_new(a, o);
    }
    return a;
}
