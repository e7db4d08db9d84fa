/* output.h: the app's JSON and file output helpers (jansson for JSON, atomic writes). */
#ifndef AUTOROT_OUTPUT_H
#define AUTOROT_OUTPUT_H

#include <jansson.h>

/* Both writers add "autorot_version" (sim/base/version.h) to an object that has none, last:
 * every summary and result file names the autorot that made it. */

/* Prints obj (keys in the order given, indented) to stdout with a newline. Returns 0 or -1. */
int output_json_stdout(const json_t *obj);

/* Writes obj to path atomically. Returns 0, or -1 with a message in msg. */
int output_json_file(const json_t *obj, const char *path, char *msg, size_t msg_size);

/* Text wrapped at spaces into lines of at most width characters: skips *text's leading spaces,
 * returns the length of its next line (0 at the end) and moves *text past it. */
int output_wrap(const char **text, int width);

/* A JSON real that never holds a non-finite value (null instead). */
json_t *output_real(double x);

#endif
