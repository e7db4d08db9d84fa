/* json_doc.c: reading, parsing and checked getters for the file loaders. */
#define _POSIX_C_SOURCE 200809L

#include "sim/files/json_doc.h"
#include "sim/files/json_where.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static void system_reason(int errnum, char *out, size_t size)
{
    if (strerror_r(errnum, out, size) != 0) snprintf(out, size, "error %d", errnum);
}

int json_doc_read_file(const char *path, char **text, size_t *len, file_error *err)
{
    *text = NULL;
    *len = 0;
    char reason[128];
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        system_reason(errno, reason, sizeof reason);
        return file_error_set(err, path, 0, NULL, NULL, NULL, "cannot open: %s", reason);
    }
    /* A file or a pipe: not a device (/dev/zero, a terminal would be read or waited on) nor a
     * directory. */
    struct stat st;
    if (fstat(fileno(fp), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) {
        fclose(fp);
        return file_error_set(err, path, 0, NULL, NULL, NULL, "cannot read: %s",
                              S_ISDIR(st.st_mode) ? "it is a directory"
                                                  : "it is not a regular file");
    }
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        if (n + 1 >= cap) {
            if (cap > JSON_DOC_SIZE_MAX) break;
            char *b = realloc(buf, 2 * cap);
            if (!b) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = b;
            cap *= 2;
        }
        size_t k = fread(buf + n, 1, cap - 1 - n, fp);
        n += k;
        if (k == 0) break;
    }
    int read_errno = ferror(fp) ? (errno ? errno : EIO) : 0;
    fclose(fp);
    if (!buf) return file_error_set(err, path, 0, NULL, NULL, NULL, "out of memory reading it");
    if (read_errno || n > JSON_DOC_SIZE_MAX) {
        free(buf);
        if (read_errno) {
            system_reason(read_errno, reason, sizeof reason);
            return file_error_set(err, path, 0, NULL, NULL, NULL, "cannot read: %s", reason);
        }
        return file_error_set(err, path, 0, NULL, NULL, NULL, "file too large: more than %zu bytes",
                              JSON_DOC_SIZE_MAX);
    }
    buf[n] = '\0';
    *text = buf;
    *len = n;
    return 0;
}

int json_doc_parse(json_doc *d, const char *file, const char *text, size_t len, file_error *err)
{
    *d = (json_doc){.file = file, .text = text, .len = len, .err = err};
    json_error_t je;
    d->root = json_loadb(text, len, JSON_REJECT_DUPLICATES, &je);
    if (!d->root) {
        if (json_error_code(&je) == json_error_duplicate_key) {
            json_where *w = json_where_build(text, len);
            const char *path;
            int line, first;
            if (w && json_where_duplicate(w, &path, &line, &first)) {
                file_error_set(err, file, line, path, NULL, "each key once per object",
                               "duplicate key (first given on line %d)", first);
                json_where_free(w);
                return -1;
            }
            json_where_free(w);
        }
        return file_error_set(err, file, je.line, NULL, NULL, NULL, "invalid JSON (column %d): %s",
                              je.column, je.text);
    }
    if (!json_is_object(d->root)) {
        const char *t = json_doc_type_name(d->root);
        json_decref(d->root);
        d->root = NULL;
        return file_error_set(err, file, 1, NULL, NULL, "a JSON object",
                              "the file holds %s; it must hold one JSON object { ... }", t);
    }
    d->where = json_where_build(text, len);
    if (!d->where) {
        json_doc_free(d);
        return file_error_set(err, file, 0, NULL, NULL, NULL, "out of memory indexing it");
    }
    return 0;
}

void json_doc_free(json_doc *d)
{
    if (d->root) json_decref(d->root);
    json_where_free(d->where);
    d->root = NULL;
    d->where = NULL;
}

void json_doc_path(char *out, size_t size, const char *parent, const char *key)
{
    if (parent && parent[0])
        snprintf(out, size, "%s.%s", parent, key);
    else
        snprintf(out, size, "%s", key);
}

void json_doc_index_path(char *out, size_t size, const char *parent, size_t i)
{
    snprintf(out, size, "%s[%zu]", parent ? parent : "", i);
}

int json_doc_line(const json_doc *d, const char *path)
{
    if (!d->where) return 0;
    char p[JSON_DOC_PATH_MAX];
    snprintf(p, sizeof p, "%s", path ? path : "");
    for (;;) {
        int line = json_where_line(d->where, p);
        if (line > 0 || p[0] == '\0') return line;
        /* Strip the last ".key" or "[i]". */
        char *dot = strrchr(p, '.'), *bracket = strrchr(p, '[');
        char *cut = dot > bracket ? dot : bracket;
        if (cut)
            *cut = '\0';
        else
            p[0] = '\0';
    }
}

void json_doc_value_text(const json_doc *d, const char *path, char *out, size_t size)
{
    enum { SHOWN_MAX = 60 };
    json_where_pos pos;
    if (size == 0) return;
    out[0] = '\0';
    if (!d->where || !json_where_find(d->where, path, &pos) || pos.end > d->len ||
        pos.end <= pos.begin)
        return;
    const char *s = d->text + pos.begin;
    size_t n = pos.end - pos.begin;
    bool one_line = memchr(s, '\n', n) == NULL;
    if (one_line && n <= SHOWN_MAX) {
        snprintf(out, size, "%.*s", (int)n, s);
    } else if (s[0] == '{' || s[0] == '[') {
        snprintf(out, size, "%s", s[0] == '{' ? "{...}" : "[...]");
    } else {
        const char *nl = memchr(s, '\n', n);
        size_t k = nl ? (size_t)(nl - s) : n;
        if (k > SHOWN_MAX) k = SHOWN_MAX;
        snprintf(out, size, "%.*s...", (int)k, s);
    }
}

static void format_number(double x, char *out, size_t size)
{
    snprintf(out, size, "%.10g", x);
}

void json_doc_range_text(const json_doc_range *r, char *out, size_t size)
{
    char lo[32], hi[32];
    format_number(r->min, lo, sizeof lo);
    format_number(r->max, hi, sizeof hi);
    bool unit = r->unit && r->unit[0];
    snprintf(out, size, "%s to %s%s%s", lo, hi, unit ? " " : "", unit ? r->unit : "");
}

int json_doc_error(const json_doc *d, const char *path, const char *allowed, const char *fmt, ...)
{
    char value[128], message[512];
    json_doc_value_text(d, path, value, sizeof value);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(message, sizeof message, fmt, ap);
    va_end(ap);
    return file_error_set(d->err, d->file, json_doc_line(d, path), path, value, allowed, "%s",
                          message);
}

const char *json_doc_type_name(const json_t *v)
{
    switch (json_typeof(v)) {
    case JSON_OBJECT:
        return "an object";
    case JSON_ARRAY:
        return "an array";
    case JSON_STRING:
        return "a string";
    case JSON_INTEGER:
    case JSON_REAL:
        return "a number";
    case JSON_TRUE:
        return "true";
    case JSON_FALSE:
        return "false";
    case JSON_NULL:
        return "null";
    }
    return "unknown";
}

int json_doc_check_format(const json_doc *d, const char *format, int version)
{
    char allowed[96];
    snprintf(allowed, sizeof allowed, "\"%s\"", format);
    const json_t *f = json_object_get(d->root, "format");
    if (!f)
        return file_error_set(d->err, d->file, json_doc_line(d, ""), "format", NULL, allowed,
                              "missing: an %s file starts with \"format\": %s", format, allowed);
    if (!json_is_string(f) || strcmp(json_string_value(f), format) != 0)
        return json_doc_error(d, "format", allowed, "this is not an %s file: \"format\" must be %s",
                              format, allowed);
    char vtext[32];
    snprintf(vtext, sizeof vtext, "%d", version);
    const json_t *v = json_object_get(d->root, "format_version");
    if (!v)
        return file_error_set(d->err, d->file, json_doc_line(d, ""), "format_version", NULL, vtext,
                              "missing: must be %s", vtext);
    if (!json_is_number(v) || json_number_value(v) != (double)version)
        return json_doc_error(d, "format_version", vtext,
                              "unsupported version: this autorot reads version %s", vtext);
    return 0;
}

/* Edit distance, for "did you mean". Names are short; longer ones count as far. */
static size_t edit_distance(const char *a, const char *b)
{
    enum { N = 64 };
    size_t la = strlen(a), lb = strlen(b);
    if (la >= N || lb >= N) return SIZE_MAX;
    size_t prev[N], cur[N];
    for (size_t j = 0; j <= lb; j++) prev[j] = j;
    for (size_t i = 1; i <= la; i++) {
        cur[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t sub = prev[j - 1] + (a[i - 1] != b[j - 1]);
            size_t del = prev[j] + 1, ins = cur[j - 1] + 1;
            cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
        }
        memcpy(prev, cur, (lb + 1) * sizeof prev[0]);
    }
    return prev[lb];
}

int json_doc_check_keys(const json_doc *d, const json_t *obj, const char *path,
                        const char *const *names)
{
    const char *key;
    const json_t *value;
    void *iter = json_object_iter((json_t *)obj);
    /* jansson iterates in hash order; report the unknown key that comes first in the file. */
    const char *worst = NULL;
    int worst_line = 0;
    for (; iter; iter = json_object_iter_next((json_t *)obj, iter)) {
        key = json_object_iter_key(iter);
        value = json_object_iter_value(iter);
        (void)value;
        bool known = false;
        for (const char *const *n = names; *n; n++)
            if (strcmp(*n, key) == 0) known = true;
        if (known) continue;
        char p[JSON_DOC_PATH_MAX];
        json_doc_path(p, sizeof p, path, key);
        int line = json_doc_line(d, p);
        if (!worst || line < worst_line) {
            worst = key;
            worst_line = line;
        }
    }
    if (!worst) return 0;

    char allowed[256];
    size_t n = 0;
    allowed[0] = '\0';
    const char *best = NULL;
    size_t best_d = SIZE_MAX;
    for (const char *const *nm = names; *nm; nm++) {
        int k = snprintf(allowed + n, sizeof allowed - n, "%s%s", n ? ", " : "", *nm);
        if (k < 0 || (size_t)k >= sizeof allowed - n) {
            snprintf(allowed + (sizeof allowed - 5), 5, "...");
            n = sizeof allowed - 1;
        } else {
            n += (size_t)k;
        }
        size_t dist = edit_distance(worst, *nm);
        if (dist < best_d) {
            best_d = dist;
            best = *nm;
        }
    }
    char p[JSON_DOC_PATH_MAX];
    json_doc_path(p, sizeof p, path, worst);
    size_t len = strlen(worst);
    bool close = best && best_d <= (len > 8 ? 3 : 2);
    const char *where = path && path[0] ? path : "the top level";
    if (close)
        return json_doc_error(d, p, allowed, "unknown field in %s (did you mean '%s'?)", where,
                              best);
    return json_doc_error(d, p, allowed, "unknown field in %s", where);
}

/* Looks up key; on absence fills the error if required. Returns 1, 0 (absent) or -1. */
static int lookup(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                  bool required, const char *what, const char *allowed, const json_t **v,
                  char *path, size_t path_size)
{
    json_doc_path(path, path_size, obj_path, key);
    *v = json_object_get(obj, key);
    if (*v) return 1;
    if (!required) return 0;
    return file_error_set(d->err, d->file, json_doc_line(d, obj_path), path, NULL, allowed,
                          "missing: %s is required here", what);
}

int json_doc_check_number(const json_doc *d, const json_t *v, const char *path,
                          const json_doc_range *r, double *out)
{
    char allowed[128], note[160] = "";
    json_doc_range_text(r, allowed, sizeof allowed);
    if (r->note && r->note[0]) snprintf(note, sizeof note, " (%s)", r->note);
    const char *kind = r->integer ? "a whole number" : "a number";
    if (!json_is_number(v))
        return json_doc_error(d, path, allowed, "is %s; must be %s from %s%s",
                              json_doc_type_name(v), kind, allowed, note);
    double x = json_number_value(v);
    if (!isfinite(x))
        return json_doc_error(d, path, allowed, "must be a finite number from %s%s", allowed, note);
    if (r->integer && x != floor(x))
        return json_doc_error(d, path, allowed, "must be %s from %s%s", kind, allowed, note);
    if (!(x >= r->min && x <= r->max))
        return json_doc_error(d, path, allowed, "must be %s from %s%s", kind, allowed, note);
    *out = x;
    return 0;
}

int json_doc_get_number(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                        const json_doc_range *r, bool required, double *out)
{
    char path[JSON_DOC_PATH_MAX], allowed[128], what[192];
    json_doc_range_text(r, allowed, sizeof allowed);
    snprintf(what, sizeof what, "%s from %s", r->integer ? "a whole number" : "a number", allowed);
    const json_t *v;
    int found = lookup(d, obj, obj_path, key, required, what, allowed, &v, path, sizeof path);
    if (found <= 0) return found;
    return json_doc_check_number(d, v, path, r, out) ? -1 : 1;
}

int json_doc_get_string(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                        bool required, char *out, size_t size)
{
    char path[JSON_DOC_PATH_MAX], allowed[64];
    snprintf(allowed, sizeof allowed, "a string of 1 to %zu bytes", size - 1);
    const json_t *v;
    int found = lookup(d, obj, obj_path, key, required, allowed, allowed, &v, path, sizeof path);
    if (found <= 0) return found;
    if (!json_is_string(v))
        return json_doc_error(d, path, allowed, "is %s; must be %s", json_doc_type_name(v),
                              allowed);
    size_t n = json_string_length(v);
    if (n == 0 || n >= size)
        return json_doc_error(d, path, allowed, "is %zu bytes long; must be %s", n, allowed);
    memcpy(out, json_string_value(v), n + 1);
    return 1;
}

int json_doc_get_bool(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                      bool required, bool *out)
{
    char path[JSON_DOC_PATH_MAX];
    const char *allowed = "true or false";
    const json_t *v;
    int found = lookup(d, obj, obj_path, key, required, allowed, allowed, &v, path, sizeof path);
    if (found <= 0) return found;
    if (!json_is_boolean(v))
        return json_doc_error(d, path, allowed, "is %s; must be %s", json_doc_type_name(v),
                              allowed);
    *out = json_is_true(v);
    return 1;
}

static int get_typed(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                     bool required, const json_t **out, json_type type, const char *allowed)
{
    char path[JSON_DOC_PATH_MAX];
    const json_t *v;
    int found = lookup(d, obj, obj_path, key, required, allowed, allowed, &v, path, sizeof path);
    if (found <= 0) return found;
    if (json_typeof(v) != type)
        return json_doc_error(d, path, allowed, "is %s; must be %s", json_doc_type_name(v),
                              allowed);
    *out = v;
    return 1;
}

int json_doc_get_object(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                        bool required, const json_t **out)
{
    return get_typed(d, obj, obj_path, key, required, out, JSON_OBJECT, "an object { ... }");
}

int json_doc_get_array(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                       bool required, const json_t **out)
{
    return get_typed(d, obj, obj_path, key, required, out, JSON_ARRAY, "an array [ ... ]");
}
