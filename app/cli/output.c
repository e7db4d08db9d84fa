/* output.c: JSON output (see output.h). */
#include "app/cli/output.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/base/version.h"
#include "sim/files/atomic_file.h"

/* obj's text, an object with "autorot_version" last unless it has one: every summary and
 * result file says which autorot made it. */
static char *dump(const json_t *obj, size_t flags)
{
    if (!json_is_object(obj) || json_object_get(obj, "autorot_version"))
        return json_dumps(obj, flags);
    json_t *c = json_copy((json_t *)obj); /* shallow: the caller's object is not changed */
    if (!c) return NULL;
    json_object_set_new(c, "autorot_version", json_string(autorot_version()));
    char *s = json_dumps(c, flags);
    json_decref(c);
    return s;
}

int output_json_stdout(const json_t *obj)
{
    char *s = dump(obj, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(10));
    if (!s) return -1;
    const int rc = (fputs(s, stdout) < 0 || fputc('\n', stdout) == EOF) ? -1 : 0;
    free(s);
    fflush(stdout);
    return rc;
}

int output_json_file(const json_t *obj, const char *path, char *msg, size_t msg_size)
{
    char *s = dump(obj, JSON_INDENT(1) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(12));
    if (!s) {
        snprintf(msg, msg_size, "cannot encode JSON for '%s'", path);
        return -1;
    }
    atomic_file f;
    int rc = atomic_file_open(&f, path);
    if (rc == 0) {
        atomic_file_write(&f, s, strlen(s));
        atomic_file_write(&f, "\n", 1);
        rc = atomic_file_commit(&f);
    }
    if (rc) atomic_file_message(&f, msg, msg_size);
    free(s);
    return rc;
}

int output_wrap(const char **text, int width)
{
    const char *p = *text;
    while (*p == ' ') p++;
    int len = (int)strlen(p);
    if (len > width) {
        len = width;
        while (len > 0 && p[len] != ' ') len--;
        if (len == 0) len = width; /* a word longer than the line */
    }
    *text = p + len;
    return len;
}

json_t *output_real(double x)
{
    return isfinite(x) ? json_real(x == 0.0 ? 0.0 : x) : json_null();
}
