/* lesson_find.h: lesson and scenario names to paths, over app/cli's resolver (cli_find.h): the
 * same data roots and search order as every other name on the command line.
 *
 * A lesson (the command line's LESSON) is a path or a name, as cli_find takes it:
 * ROOT/scenarios/lessons/NAME.json under each data root in turn (NAME may be FOLDER/NAME, a
 * helicopter's syllabus: "r22/straight-in"). A lesson's scenario (its "scenario" field, a name)
 * is ROOT/scenarios/NAME.json, looked up first in the data root the lesson file sits in
 * (ROOT/scenarios/lessons/x.json or ROOT/scenarios/lessons/FOLDER/x.json: a lesson beside its
 * own scenarios, e.g. a user's), then in every data root. Nothing prints.
 */
#ifndef AUTOROT_APP_LESSON_FIND_H
#define AUTOROT_APP_LESSON_FIND_H

#include <stddef.h>

#include "sim/files/file_error.h"

/* The lesson file of name (a path or a name). Returns 0, or -1 with err filled (the lessons
 * that exist in its allowed values). */
int lesson_find_lesson(const char *name, char *out, size_t size, file_error *err);

/* The scenario file of the lesson at lesson_path whose "scenario" field (at line) is name.
 * Returns 0, or -1 with err filled (the lesson file, the line, the field, the scenarios that
 * exist). */
int lesson_find_scenario(const char *name, const char *lesson_path, int line, char *out,
                         size_t size, file_error *err);

#endif
