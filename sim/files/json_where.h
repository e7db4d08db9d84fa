/* json_where.h: where each value of a JSON text is (line and byte span), by key path.
 *
 * jansson gives values but not their lines; validation errors must name the line. This index
 * makes one pass over the raw text (strings with escapes, nested objects and arrays) and records
 * for every value its key path, the 1-based line where the value starts, and its byte span.
 * Paths join object keys with '.' and array indices with [i]: "" is the root, "initial",
 * "initial.height_ft", "schedule.t_s[3]". Keys are decoded (escapes, \uXXXX) as jansson does.
 * Use jansson for the values and this index only for positions.
 *
 * The scan never reads outside the text and accepts any bytes: on malformed input it records
 * what it can (jansson reports the syntax error). A repeated key keeps its first position and is
 * remembered as the first duplicate; the values inside a repeated container are indexed under
 * the first one's path (a path not seen before gets its position). A second value at the top
 * level is not indexed. Paths are not escaped: a key may hold '.' or '[' (the helicopter file's
 * "notes" are keyed "rotor.rotor_radius_m"), and a lookup tries every split of the path; when
 * two values share a path as text ({"a.b": 1, "a": {"b": 2}}), the first in the text answers.
 * An empty key at the top level cannot be looked up (the root is ""). The index owns its copies
 * of the keys; it does not keep the text.
 *
 * Cost: one pass, linear in the text whatever its shape (each value costs one 24-byte node and
 * a slot or two of the hash table, each key is stored once), so at most about 100 bytes of
 * index per byte of text in the worst case, a container per byte ("[[[[..."); see
 * json_where_peak_bytes and tests/files/test_json_where.c for the measured figures. Texts of
 * 4 GiB or more are not indexed (positions are 32-bit). Not thread-safe per object; separate
 * objects are independent.
 */
#ifndef AUTOROT_JSON_WHERE_H
#define AUTOROT_JSON_WHERE_H

#include <stdbool.h>
#include <stddef.h>

typedef struct json_where json_where;

/* Position of one value: line of its first byte, and its bytes text[begin, end). */
typedef struct json_where_pos {
    int line;
    size_t begin, end;
} json_where_pos;

/* Indexes len bytes of text. Returns NULL when out of memory, or for 4 GiB of text or more. */
json_where *json_where_build(const char *text, size_t len);

void json_where_free(json_where *w);

/* Longest path looked up (longer ones are not found). */
#define JSON_WHERE_PATH_MAX 4096

/* Looks up a path; returns false (and leaves *pos alone) if the text has no such value. */
bool json_where_find(const json_where *w, const char *path, json_where_pos *pos);

/* Line of the value at path, or 0 if there is none. */
int json_where_line(const json_where *w, const char *path);

/* The first repeated key, if any: its path, the line of the repeat and of the first occurrence.
 * The path stays owned by w. */
bool json_where_duplicate(const json_where *w, const char **path, int *line, int *first_line);

/* Number of distinct paths indexed. */
size_t json_where_count(const json_where *w);

/* The most bytes the index held at once while it was built (its tables, its copies of the keys,
 * the scanner's stack; the struct itself included), by its own accounting of every allocation:
 * deterministic, the same in every build. */
size_t json_where_peak_bytes(const json_where *w);

#endif
