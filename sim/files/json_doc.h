/* json_doc.h: one JSON file in memory for the loaders, and getters that check what they get.
 *
 * Public: the file layer's loaders (heli_file.c, scenario.c) and every other room's parser of
 * an outside JSON file (input/'s mapping and input script, app/view's H-V file) read through it,
 * so that each bad value is reported the same way. A json_doc holds jansson's tree (parsed with
 * JSON_REJECT_DUPLICATES) and the position index of the same bytes (json_where.h, private to
 * sim/files). Every getter checks presence, type and range, and on failure fills the doc's
 * file_error with the file, the line, the dotted field path, the value as written and the
 * allowed range, then returns -1. Numbers are in the file's units; the loaders convert with
 * units.h. The doc owns root and where; it borrows file, text and err, which must outlive it.
 */
#ifndef AUTOROT_JSON_DOC_H
#define AUTOROT_JSON_DOC_H

#include <stdbool.h>
#include <stddef.h>

#include <jansson.h>

#include "sim/files/file_error.h"

typedef struct json_where json_where; /* sim/files/json_where.h, private */

/* Files larger than this are refused (ours are a few kB). */
#define JSON_DOC_SIZE_MAX ((size_t)16 << 20)

/* Longest dotted field path handled; longer ones are truncated in messages. */
#define JSON_DOC_PATH_MAX 256

typedef struct json_doc {
    const char *file; /* name used in messages */
    const char *text; /* the bytes that were parsed */
    size_t len;
    json_t *root;      /* the top-level object */
    json_where *where; /* positions of its values */
    file_error *err;
} json_doc;

/* A closed range of numbers in the file's unit, as stated in messages: "1 to 30 m". */
typedef struct json_doc_range {
    double min, max;
    const char *unit; /* "m", "deg", "kg m^2"; NULL or "" when dimensionless */
    bool integer;     /* whole numbers only */
    const char *note; /* optional reason printed after the range, e.g. "the collective rigging" */
} json_doc_range;

/* Reads a whole file into a new NUL-terminated buffer (*len excludes the NUL); the caller
 * frees *text. Errors name the path and the system's reason. */
int json_doc_read_file(const char *path, char **text, size_t *len, file_error *err);

/* Parses text as a JSON object and indexes it. jansson's syntax errors come back with their
 * line and column; a repeated key names its field and both lines. */
int json_doc_parse(json_doc *d, const char *file, const char *text, size_t len, file_error *err);

void json_doc_free(json_doc *d);

/* Writes "parent.key" (or "key" at the root) into out. */
void json_doc_path(char *out, size_t size, const char *parent, const char *key);

/* Writes "parent[i]" into out. */
void json_doc_index_path(char *out, size_t size, const char *parent, size_t i);

/* Line of the value at path, or of its nearest enclosing value. */
int json_doc_line(const json_doc *d, const char *path);

/* The value at path as written in the file (long objects and arrays abbreviated). */
void json_doc_value_text(const json_doc *d, const char *path, char *out, size_t size);

/* "1 to 30 m" */
void json_doc_range_text(const json_doc_range *r, char *out, size_t size);

/* Fills the error for the value at path (its line and text) and returns -1. */
int json_doc_error(const json_doc *d, const char *path, const char *allowed, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Checks "format" == format and "format_version" == version. */
int json_doc_check_format(const json_doc *d, const char *format, int version);

/* Every key of obj (at path) must be in the NULL-terminated list names. */
int json_doc_check_keys(const json_doc *d, const json_t *obj, const char *path,
                        const char *const *names);

/* The getters look up key in obj (at path obj_path). They return 1 when the value is there and
 * valid, 0 when it is absent and not required (the output is left alone), -1 on error. */
int json_doc_get_number(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                        const json_doc_range *r, bool required, double *out);
int json_doc_get_string(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                        bool required, char *out, size_t size);
int json_doc_get_bool(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                      bool required, bool *out);
int json_doc_get_object(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                        bool required, const json_t **out);
int json_doc_get_array(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                       bool required, const json_t **out);

/* Checks one number value v found at path. Returns 0 or -1. */
int json_doc_check_number(const json_doc *d, const json_t *v, const char *path,
                          const json_doc_range *r, double *out);

/* "a string", "an object", ... for messages. */
const char *json_doc_type_name(const json_t *v);

#endif
