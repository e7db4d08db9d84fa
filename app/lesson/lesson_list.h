/* lesson_list.h: the syllabi: every lesson file of scenarios/lessons/ and its folders in the
 * data roots (app/cli/cli_find.h: a name in an earlier root hides the same name in later ones),
 * loaded and checked, grouped by helicopter, each group in the lessons' order (then by name),
 * and its JSON for `autorot lessons --json`.
 *
 * A lesson's helicopter is its scenario's (the helicopter file's name, as `autorot helicopters`
 * names it: "s58", "r22"), whatever folder the lesson is in; the groups come in their
 * helicopters' names' order. A helicopter's syllabus is its group: lesson_list_next keeps to it
 * (the window's "next lesson").
 *
 * The logbook's hook: lesson_list_json takes a function that gives a lesson's best grade so
 * far (the logbook's, once it has one; NULL: none, "best_grade" is null). The list owns its
 * array (lesson_list_free); nothing prints.
 */
#ifndef AUTOROT_APP_LESSON_LIST_H
#define AUTOROT_APP_LESSON_LIST_H

#include <jansson.h>

#include "app/lesson/lesson.h"

typedef struct lesson_entry {
    char name[LESSON_NAME_MAX];
    char title[LESSON_TITLE_MAX];
    char group[LESSON_NAME_MAX];
    char file[SCENARIO_PATH_MAX];
    char origin[16]; /* where the file was found: user, system, install, source (cli_find.h) */
    char scenario[LESSON_NAME_MAX];
    char helicopter[LESSON_NAME_MAX];        /* the helicopter file's name: "s58", "r22" */
    char helicopter_title[LESSON_TITLE_MAX]; /* its "name" field */
    int order;
    lesson_ending ending;
    bool simulated;
} lesson_entry;

/* Loads the syllabi. Returns 0 (n may be 0: no lessons found), or -1 with err (a bad lesson
 * file, a lesson whose name is not its file's, one whose scenario or helicopter cannot be
 * loaded, out of memory). */
int lesson_list(lesson_entry **out, int *n, file_error *err);
void lesson_list_free(lesson_entry *e);

/* The index of the lesson after e[i] in its helicopter's syllabus, the first one after its
 * last (i itself when it is alone); -1 for an i outside 0..n-1. */
int lesson_list_next(const lesson_entry *e, int n, int i);
/* The index of the lesson named name, or -1. */
int lesson_list_find(const lesson_entry *e, int n, const char *name);
/* Keeps the lessons of one helicopter (its file's name), in order: the new count. */
int lesson_list_keep_helicopter(lesson_entry *e, int n, const char *helicopter);

/* A lesson's best grade (1-4) from the logbook: returns 0 and *grade, or -1 for none. */
typedef int (*lesson_best_grade_fn)(void *ctx, const char *lesson_name, int *grade);

/* [{name, title, group, order, helicopter, file, origin, scenario, ending, failure,
 * best_grade}], a new reference. */
json_t *lesson_list_json(const lesson_entry *e, int n, lesson_best_grade_fn best, void *ctx);

#endif
