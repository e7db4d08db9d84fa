/* telemetry.c: CSV and hash of telemetry rows (see telemetry.h). */
#include "sim/files/telemetry.h"

#include "sim/base/version.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <stdlib.h>

static const char *const telemetry_names[] = {
#define TELEMETRY_NAME(field, name, scale) name,
    TELEMETRY_COLUMNS(TELEMETRY_NAME) TELEMETRY_ENGINE_COLUMNS(TELEMETRY_NAME)
#undef TELEMETRY_NAME
};

int telemetry_column_count(void)
{
    return (int)(sizeof telemetry_names / sizeof telemetry_names[0]);
}

const char *telemetry_column_name(int i)
{
    return (i >= 0 && i < telemetry_column_count()) ? telemetry_names[i] : NULL;
}

/* The header line without its end; extra (or NULL) appended after a comma. */
static int telemetry_header_line(FILE *f, const char *extra)
{
    /* The version on the format's line: readers take the first line as a comment. */
    if (fprintf(f, "# autorot telemetry, format 1, autorot_version %s\n", autorot_version()) < 0)
        return -1;
    for (int i = 0; i < telemetry_column_count(); i++)
        if (fprintf(f, "%s%s", i ? "," : "", telemetry_names[i]) < 0) return -1;
    if (extra && fprintf(f, ",%s", extra) < 0) return -1;
    return fputc('\n', f) == EOF ? -1 : 0;
}

int telemetry_write_header(FILE *f)
{
    return telemetry_header_line(f, NULL);
}

int telemetry_write_header_gauge(FILE *f)
{
    return telemetry_header_line(f, TELEMETRY_GAUGE_HEADER);
}

/* The physics' columns, without the line's end. */
static int telemetry_row_columns(FILE *f, const telemetry_row *r)
{
    int first = 1;
#define TELEMETRY_OUT(field, name, scale)                                                          \
    if (fprintf(f, "%s%.9g", first ? "" : ",", r->field * (scale)) < 0) return -1;                 \
    first = 0;
    TELEMETRY_COLUMNS(TELEMETRY_OUT)
    TELEMETRY_ENGINE_COLUMNS(TELEMETRY_OUT)
#undef TELEMETRY_OUT
    return 0;
}

int telemetry_write_row(FILE *f, const telemetry_row *r)
{
    if (telemetry_row_columns(f, r)) return -1;
    return fputc('\n', f) == EOF ? -1 : 0;
}

int telemetry_write_row_gauge(FILE *f, const telemetry_row *r, const telemetry_gauge *g)
{
    if (telemetry_row_columns(f, r)) return -1;
    /* "nan" spelled out: printf's spelling of a NaN differs between C libraries. */
    char e[32], a[32];
    if (isfinite(g->e_star))
        snprintf(e, sizeof e, "%.9g", g->e_star);
    else
        snprintf(e, sizeof e, "nan");
    if (isfinite(g->plan_age_s))
        snprintf(a, sizeof a, "%.9g", g->plan_age_s);
    else
        snprintf(a, sizeof a, "nan");
    if (fprintf(f, ",%s,%s,%s,%d", e, a, g->plan_status ? g->plan_status : "none",
                g->plan_iterations) < 0)
        return -1;
    return fputc('\n', f) == EOF ? -1 : 0;
}

/* The physics' columns come first in the row (telemetry.h declares them first), doubles in
 * column order with nothing between them (the size says so), so their bytes are the columns'
 * bytes in order: one call over them hashes the same bytes as one a column. The engine's
 * columns after them stay outside the hash. */
#define TELEMETRY_COUNT(field, name, scale) +1
enum {
    TELEMETRY_HASHED_BYTES = sizeof(double) * (0 TELEMETRY_COLUMNS(TELEMETRY_COUNT)),
    TELEMETRY_ENGINE_BYTES = sizeof(double) * (0 TELEMETRY_ENGINE_COLUMNS(TELEMETRY_COUNT))
};
#undef TELEMETRY_COUNT
_Static_assert(sizeof(telemetry_row) == TELEMETRY_HASHED_BYTES + TELEMETRY_ENGINE_BYTES,
               "telemetry_row has padding");

uint64_t telemetry_hash_row(uint64_t h, const telemetry_row *r)
{
    return hash_fnv1a(h, r, TELEMETRY_HASHED_BYTES);
}

/* Keeps the first write error in the atomic_file so that its message names it. */
static void telemetry_file_note_failure(telemetry_file *t)
{
    t->failed = 1;
    if (!t->f.error) {
        t->f.error = errno ? errno : EIO;
        t->f.step = "write";
    }
}

static int telemetry_file_open_with(telemetry_file *t, const char *path, bool gauge)
{
    t->failed = 0;
    if (atomic_file_open(&t->f, path)) return -1;
    if (gauge ? telemetry_write_header_gauge(t->f.fp) : telemetry_write_header(t->f.fp))
        telemetry_file_note_failure(t);
    return t->failed ? -1 : 0;
}

int telemetry_file_open(telemetry_file *t, const char *path)
{
    return telemetry_file_open_with(t, path, false);
}

int telemetry_file_open_gauge(telemetry_file *t, const char *path)
{
    return telemetry_file_open_with(t, path, true);
}

void telemetry_file_row_gauge(void *ctx, const telemetry_row *r, const telemetry_gauge *g)
{
    telemetry_file *t = ctx;
    if (!t->failed && telemetry_write_row_gauge(t->f.fp, r, g)) telemetry_file_note_failure(t);
}

void telemetry_file_row(void *ctx, const telemetry_row *r)
{
    telemetry_file *t = ctx;
    if (!t->failed && telemetry_write_row(t->f.fp, r)) telemetry_file_note_failure(t);
}

int telemetry_file_commit(telemetry_file *t)
{
    /* The failure noted in f makes atomic_file_commit discard the temporary: the target is
     * never half-written. */
    return atomic_file_commit(&t->f);
}

void telemetry_file_abort(telemetry_file *t)
{
    atomic_file_abort(&t->f);
}

void telemetry_rows_keep(void *ctx, const telemetry_row *row)
{
    telemetry_rows *r = ctx;
    if (r->oom) return;
    if (r->n == r->cap) {
        const int cap = r->cap ? 2 * r->cap : 4096;
        telemetry_row *nr = realloc(r->rows, (size_t)cap * sizeof *nr);
        if (!nr) {
            r->oom = true;
            return;
        }
        r->rows = nr;
        r->cap = cap;
    }
    r->rows[r->n++] = *row;
}

void telemetry_rows_free(telemetry_rows *r)
{
    free(r->rows);
    memset(r, 0, sizeof *r);
}
