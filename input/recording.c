/* recording.c: the recording file, read and written (see recording.h). */
#define _POSIX_C_SOURCE 200809L
#include "input/recording.h"

#include "sim/base/version.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define RECORDING_LINE_MAX 512

void recording_free(recording *r)
{
    free(r->rows);
    r->rows = NULL;
    r->n = 0;
}

/* Reads one line without its newline into buf. Returns 1, 0 at the end, -1 if too long. */
static int rec_line(FILE *f, char *buf, size_t size)
{
    if (!fgets(buf, (int)size, f)) return 0;
    size_t n = strlen(buf);
    if (n > 0 && buf[n - 1] == '\n') {
        buf[--n] = '\0';
        if (n > 0 && buf[n - 1] == '\r') buf[--n] = '\0';
        return 1;
    }
    if (feof(f)) return 1; /* the last line without a newline */
    return -1;
}

/* A whole-field decimal number. */
static int rec_number(const char *s, double *out)
{
    if (!*s) return -1;
    errno = 0;
    char *end;
    const double x = strtod(s, &end);
    if (*end || errno == ERANGE || !isfinite(x)) return -1;
    *out = x;
    return 0;
}

static int rec_integer(const char *s, long *out)
{
    if (!*s) return -1;
    errno = 0;
    char *end;
    const long x = strtol(s, &end, 10);
    if (*end || errno == ERANGE) return -1;
    *out = x;
    return 0;
}

/* "# KEY VALUE": the value of the comment line with key, or NULL. */
static const char *rec_header_value(char *line, const char *key)
{
    const size_t k = strlen(key);
    if (strncmp(line, "# ", 2) != 0 || strncmp(line + 2, key, k) != 0 || line[2 + k] != ' ')
        return NULL;
    return line + 3 + k;
}

static int rec_check_range(file_error *err, const char *path, int line, const char *field,
                           const char *text, double x, double lo, double hi)
{
    char allowed[128];
    snprintf(allowed, sizeof allowed, "%.9g to %.9g rad (%.4g to %.4g deg, the rigging)", lo, hi,
             lo * 180.0 / 3.14159265358979323846, hi * 180.0 / 3.14159265358979323846);
    if (x >= lo && x <= hi) return 0;
    return file_error_set(err, path, line, field, text, allowed,
                          "outside the rigging; must be a number from %s", allowed);
}

const char *recording_failure_source_name(recording_failure_source s)
{
    switch (s) {
    case RECORDING_FAILURE_KEY:
        return "key";
    case RECORDING_FAILURE_RANDOM:
        return "random";
    case RECORDING_FAILURE_SCENARIO:
    default:
        return "scenario";
    }
}

int recording_failure_source_from_name(const char *name)
{
    static const char *const names[] = {"scenario", "key", "random"};
    for (int i = 0; i < 3; i++)
        if (!strcmp(name, names[i])) return i;
    return -1;
}

/* The step at whose start a scenario failing at failure_time_s fails the engine, as the
 * session decides it (world time step * dt; session.c's 1e-9 s of slack), or -1 if it is
 * not a timed failure. */
static long rec_scenario_failure_step(const scenario *sc)
{
    if (sc->failure_kind != SCENARIO_FAILURE_AT_TIME) return -1;
    long k = (long)floor((sc->failure_time_s - 1e-9) / sc->physics_step_s);
    if (k < 0) k = 0;
    while ((double)k * sc->physics_step_s < sc->failure_time_s - 1e-9) k++;
    while (k > 0 && (double)(k - 1) * sc->physics_step_s >= sc->failure_time_s - 1e-9) k--;
    return k;
}

/* The header's comment lines: "# KEY VALUE", in the order of the version's list. */
static int rec_header(FILE *f, const char *path, const scenario *sc, model_aero aero, recording *r,
                      int *ln, file_error *err)
{
    char line[RECORDING_LINE_MAX], allowed[256];
    int rc;
    /* Line 2: the scenario hash. */
    rc = rec_line(f, line, sizeof line);
    (*ln)++;
    const char *hv = rc == 1 ? rec_header_value(line, "scenario_hash") : NULL;
    snprintf(allowed, sizeof allowed, "%016" PRIx64 " (the hash of %.200s and its helicopter)",
             sc->hash, sc->path);
    if (!hv)
        return file_error_set(err, path, *ln, "scenario_hash", rc == 1 ? line : "", allowed,
                              "missing: line 2 must be '# scenario_hash HEX'");
    char *end;
    errno = 0;
    const unsigned long long h = strtoull(hv, &end, 16);
    if (*end || errno == ERANGE || !*hv || strlen(hv) != 16)
        return file_error_set(err, path, *ln, "scenario_hash", hv, allowed,
                              "not a 16-digit hexadecimal hash");
    r->scenario_hash = (uint64_t)h;
    if (r->scenario_hash != sc->hash)
        return file_error_set(err, path, *ln, "scenario_hash", hv, allowed,
                              "the recording was made with another scenario or helicopter file "
                              "(or one of them has changed since)");

    /* Line 3: the scenario's path, for people (not checked: the hash is the identity). */
    rc = rec_line(f, line, sizeof line);
    (*ln)++;
    if (rc != 1 || !rec_header_value(line, "scenario"))
        return file_error_set(err, path, *ln, "scenario", rc == 1 ? line : "", "# scenario PATH",
                              "missing: line 3 must name the scenario file");
    const char *mark = NULL;
    for (const char *m = line; (m = strstr(m, RECORDING_VERSION_MARK)); m++) mark = m;
    if (mark)
        snprintf(r->autorot_version, sizeof r->autorot_version, "%s",
                 mark + strlen(RECORDING_VERSION_MARK));

    /* Line 4: the physics step. */
    rc = rec_line(f, line, sizeof line);
    (*ln)++;
    const char *sv = rc == 1 ? rec_header_value(line, "physics_step_s") : NULL;
    snprintf(allowed, sizeof allowed, "%.17g s (the scenario's physics_step_s)",
             sc->physics_step_s);
    double step_s;
    if (!sv || rec_number(sv, &step_s))
        return file_error_set(err, path, *ln, "physics_step_s", sv ? sv : (rc == 1 ? line : ""),
                              allowed,
                              "missing or not a number: line 4 must be "
                              "'# physics_step_s SECONDS'");
    if (step_s != sc->physics_step_s)
        return file_error_set(err, path, *ln, "physics_step_s", sv, allowed,
                              "recorded with another physics step");
    r->physics_step_s = step_s;
    r->meta.aero = MODEL_AERO_MODIFIED;
    /* Version 1 held a manual failure in its row alone. */
    r->meta.failure_source = sc->failure_kind == SCENARIO_FAILURE_MANUAL
                                 ? RECORDING_FAILURE_KEY
                                 : RECORDING_FAILURE_SCENARIO;
    if (r->format_version >= 2) {
        /* Line 5: the aerodynamics it was flown with. */
        rc = rec_line(f, line, sizeof line);
        (*ln)++;
        const char *av = rc == 1 ? rec_header_value(line, "aero") : NULL;
        snprintf(allowed, sizeof allowed, "%s (this run's --aero)", model_aero_name(aero));
        const int a = av ? model_aero_from_name(av) : -1;
        if (a < 0)
            return file_error_set(err, path, *ln, "aero", av ? av : (rc == 1 ? line : ""),
                                  "modified or simple",
                                  "missing or unknown: line 5 must be '# aero modified|simple'");
        r->meta.aero = (model_aero)a;
        /* Line 6: what failed the engine. */
        rc = rec_line(f, line, sizeof line);
        (*ln)++;
        const char *fv = rc == 1 ? rec_header_value(line, "failure_source") : NULL;
        const int fs = fv ? recording_failure_source_from_name(fv) : -1;
        if (fs < 0)
            return file_error_set(err, path, *ln, "failure_source", fv ? fv : (rc == 1 ? line : ""),
                                  "scenario, key or random",
                                  "missing or unknown: line 6 must be "
                                  "'# failure_source scenario|key|random'");
        r->meta.failure_source = (recording_failure_source)fs;
        if (fs == RECORDING_FAILURE_SCENARIO && sc->failure_kind == SCENARIO_FAILURE_MANUAL)
            return file_error_set(err, path, *ln, "failure_source", fv, "key or random",
                                  "the scenario's failure is manual: something else (a key, a "
                                  "random time) failed the engine");
        /* Checked last, so that a wrong file is named as such before a wrong option. (By
         * its name: av pointed into line, which now holds line 6.) */
        if (r->meta.aero != aero)
            return file_error_set(err, path, *ln - 1, "aero", model_aero_name(r->meta.aero),
                                  allowed, "recorded with --aero %s: replay it with --aero %s",
                                  model_aero_name(r->meta.aero), model_aero_name(r->meta.aero));
    } else if (aero != MODEL_AERO_MODIFIED) {
        snprintf(allowed, sizeof allowed,
                 "modified (a version 1 recording, which has no aero line)");
        return file_error_set(err, path, 1, "aero", model_aero_name(aero), allowed,
                              "version 1 recordings were made with the modified aerodynamics: "
                              "replay it without --aero %s",
                              model_aero_name(aero));
    }
    return 0;
}

static int rec_parse(FILE *f, const char *path, const scenario *sc, model_aero aero, recording *r,
                     file_error *err)
{
    char line[RECORDING_LINE_MAX], allowed[256];
    int ln = 0, rc;

    /* Line 1: the format and its version. */
    static const char prefix[] = "# " RECORDING_FORMAT " ";
    rc = rec_line(f, line, sizeof line);
    ln++;
    if (rc != 1 || strncmp(line, prefix, sizeof prefix - 1) != 0)
        return file_error_set(err, path, ln, "format", rc == 1 ? line : "",
                              "# " RECORDING_FORMAT " format_version 3",
                              "not an autorot recording (the first line names the format)");
    const char *fmt = line + sizeof prefix - 1;
    long version;
    if (strncmp(fmt, "format_version ", 15) != 0 || rec_integer(fmt + 15, &version) ||
        version < 1 || version > RECORDING_FORMAT_VERSION)
        return file_error_set(err, path, ln, "format_version",
                              strncmp(fmt, "format_version ", 15) ? fmt : fmt + 15, "1, 2 or 3",
                              "unsupported recording format version");
    r->format_version = (int)version;
    if (rec_header(f, path, sc, aero, r, &ln, err)) return -1;

    /* The columns. */
    rc = rec_line(f, line, sizeof line);
    ln++;
    r->has_throttle = r->format_version >= 3;
    const char *columns = r->has_throttle ? RECORDING_COLUMNS : RECORDING_COLUMNS_V2;
    const int n_fields = r->has_throttle ? 5 : 4;
    if (rc != 1 || strcmp(line, columns) != 0)
        return file_error_set(err, path, ln, "columns", rc == 1 ? line : "", columns,
                              "wrong column names");
    r->header_lines = ln;

    /* The rows, and the end line. */
    long cap = 0;
    r->failure_step = -1;
    const heli_params *p = &sc->heli;
    bool ended = false;
    const long scenario_step =
        r->meta.failure_source == RECORDING_FAILURE_SCENARIO ? rec_scenario_failure_step(sc) : -1;
    while ((rc = rec_line(f, line, sizeof line)) != 0) {
        ln++;
        if (rc < 0)
            return file_error_set(err, path, ln, "row", "", "at most 511 characters a line",
                                  "line too long");
        if (ended)
            return file_error_set(err, path, ln, "end", line, "nothing after '# end N steps'",
                                  "the recording goes on after its end line");
        if (r->format_version >= 2 && line[0] == '#') {
            long steps;
            const char *ev = rec_header_value(line, "end");
            char *sp = ev ? strstr(ev, " steps") : NULL;
            if (sp && !sp[6]) *sp = '\0';
            snprintf(allowed, sizeof allowed, "# end %ld steps (the rows it has)", r->n);
            if (!ev || !sp || rec_integer(ev, &steps))
                return file_error_set(err, path, ln, "end", line, allowed,
                                      "not a row and not the end line");
            if (steps != r->n)
                return file_error_set(err, path, ln, "end", ev, allowed,
                                      "the end line counts %ld steps but the recording has %ld "
                                      "rows",
                                      steps, r->n);
            ended = true;
            continue;
        }
        const bool torn = feof(f) && r->format_version >= 2; /* no newline: cut short */
        char *fields[5], *tok = line;
        int nf = 0;
        /* Split on commas, keeping empty fields. */
        for (char *c = tok;; c++) {
            if (*c == ',' || *c == '\0') {
                const bool last = *c == '\0';
                *c = '\0';
                if (nf < 5) fields[nf] = tok;
                nf++;
                tok = c + 1;
                if (last) break;
            }
        }
        if (torn) break; /* a partial recording's last, unfinished row */
        if (nf != n_fields) {
            char v[32];
            snprintf(v, sizeof v, "%d fields", nf);
            snprintf(allowed, sizeof allowed, "%d fields: %s", n_fields, columns);
            return file_error_set(err, path, ln, "row", v, allowed, "wrong number of fields");
        }
        long step;
        snprintf(allowed, sizeof allowed, "%ld (one row per physics step, counted from 0)", r->n);
        if (rec_integer(fields[0], &step))
            return file_error_set(err, path, ln, "step", fields[0], allowed, "not a whole number");
        if (step != r->n)
            return file_error_set(err, path, ln, "step", fields[0], allowed,
                                  step <= r->n - 1 ? "steps must increase (this one does not)"
                                                   : "a step is missing before this one");
        recording_row row;
        if (rec_number(fields[1], &row.collective_rad))
            return file_error_set(err, path, ln, "collective_rad", fields[1],
                                  "a finite number in rad", "not a finite number");
        if (rec_check_range(err, path, ln, "collective_rad", fields[1], row.collective_rad,
                            p->collective_min_rad, p->collective_max_rad))
            return -1;
        if (rec_number(fields[2], &row.cyclic_rad))
            return file_error_set(err, path, ln, "cyclic_rad", fields[2], "a finite number in rad",
                                  "not a finite number");
        if (rec_check_range(err, path, ln, "cyclic_rad", fields[2], row.cyclic_rad,
                            p->cyclic_min_rad, p->cyclic_max_rad))
            return -1;
        row.throttle = NAN;
        if (r->has_throttle) {
            if (rec_number(fields[3], &row.throttle))
                return file_error_set(err, path, ln, "throttle", fields[3],
                                      "a finite number from 0 to 1", "not a finite number");
            if (!(row.throttle >= 0.0 && row.throttle <= 1.0))
                return file_error_set(err, path, ln, "throttle", fields[3],
                                      "0 (closed, idle) to 1 (open)",
                                      "outside the throttle's travel; must be a number from 0 "
                                      "(closed, idle) to 1 (open)");
        }
        const char *ff = fields[n_fields - 1];
        if (strcmp(ff, "0") != 0 && strcmp(ff, "1") != 0)
            return file_error_set(err, path, ln, "failure", ff, "0 or 1", "must be 0 or 1");
        row.failure = ff[0] == '1';
        if (row.failure) {
            if (r->failure_step >= 0) {
                snprintf(allowed, sizeof allowed, "0 (the failure is already at step %ld)",
                         r->failure_step);
                return file_error_set(err, path, ln, "failure", ff, allowed,
                                      "the engine can fail only once");
            }
            if (scenario_step >= 0 && step != scenario_step) {
                snprintf(allowed, sizeof allowed,
                         "1 only at step %ld (%.3f s, the scenario's failure time)", scenario_step,
                         sc->failure_time_s);
                return file_error_set(err, path, ln, "failure", ff, allowed,
                                      "the engine fails at step %ld (%.3f s) in the recording but "
                                      "the scenario fails it at %.3f s",
                                      step, (double)step * sc->physics_step_s, sc->failure_time_s);
            }
            r->failure_step = step;
            r->failure_line = ln;
        } else if (step == scenario_step) {
            snprintf(allowed, sizeof allowed, "1 (the scenario fails the engine at %.3f s)",
                     sc->failure_time_s);
            return file_error_set(err, path, ln, "failure", ff, allowed,
                                  "the scenario fails the engine at this step, the recording "
                                  "does not");
        }
        if (r->n == cap) {
            cap = cap ? 2 * cap : 16384;
            recording_row *nr = realloc(r->rows, (size_t)cap * sizeof *nr);
            if (!nr) return file_error_set(err, path, ln, NULL, NULL, NULL, "out of memory");
            r->rows = nr;
        }
        r->rows[r->n++] = row;
    }
    if (r->n == 0)
        return file_error_set(err, path, ln + 1, "step", "", "at least one row",
                              "too short: the recording has no rows");
    r->partial = r->format_version >= 2 && !ended;
    return 0;
}

void recording_session_setup(const recording *rec, session_def *d)
{
    if (rec->meta.failure_source == RECORDING_FAILURE_SCENARIO) {
        /* The scenario's own trigger fails the engine; the recorded pilot checks that it does
         * so at the recorded row. */
        d->failure_source = SESSION_FAILURE_SCENARIO;
    } else {
        d->failure_source = SESSION_FAILURE_EXTERNAL;
        d->failure_at_step_set = rec->failure_step >= 0;
        d->failure_at_step = rec->failure_step;
    }
    if (rec->partial) d->max_steps = rec->n;
}

int recording_load(const char *path, const scenario *sc, model_aero aero, recording *out,
                   file_error *err)
{
    memset(out, 0, sizeof *out);
    file_error_clear(err);
    snprintf(out->path, sizeof out->path, "%s", path);
    FILE *f = fopen(path, "r");
    if (!f)
        return file_error_set(err, path, 0, NULL, NULL, "a recording written by --record",
                              "cannot open: %s", strerror(errno));
    const int rc = rec_parse(f, path, sc, aero, out, err);
    if (!rc && ferror(f)) file_error_set(err, path, 0, NULL, NULL, NULL, "read error");
    fclose(f);
    if (rc || err->message[0]) {
        recording_free(out);
        return -1;
    }
    return 0;
}

static int rec_write_header(recording_writer *w, const scenario *sc, const recording_meta *m)
{
    /* The version rides on line 3, the scenario's path, which readers (this one and every one
     * before it) take for people and do not parse: a new recording replays in an older autorot. */
    if (fprintf(w->f.fp,
                "# " RECORDING_FORMAT " format_version %d\n# scenario_hash %016" PRIx64
                "\n# scenario %s " RECORDING_VERSION_MARK "%s\n# physics_step_s %.17g\n# aero "
                "%s\n# failure_source %s\n" RECORDING_COLUMNS "\n",
                RECORDING_FORMAT_VERSION, sc->hash, sc->path, autorot_version(), sc->physics_step_s,
                model_aero_name(m->aero), recording_failure_source_name(m->failure_source)) < 0)
        return -1; /* the stream's error fails the commit */
    return 0;
}

int recording_writer_open(recording_writer *w, const char *path, const scenario *sc,
                          const recording_meta *meta)
{
    memset(w, 0, sizeof *w);
    if (atomic_file_open(&w->f, path)) return -1;
    return rec_write_header(w, sc, meta);
}

static int rec_fail(recording_writer *w, const char *step, int e)
{
    if (!w->f.error) {
        w->f.error = e ? e : EIO;
        w->f.step = step;
    }
    return -1;
}

int recording_writer_open_stream(recording_writer *w, const char *path, const scenario *sc,
                                 const recording_meta *meta)
{
    memset(w, 0, sizeof *w);
    w->stream = true;
    snprintf(w->f.path, sizeof w->f.path, "%s", path);
    if (strlen(path) >= sizeof w->f.path) return rec_fail(w, "name", ENAMETOOLONG);
    w->f.fp = fopen(path, "wbx"); /* x: never over an earlier flight's file */
    if (!w->f.fp) return rec_fail(w, "create", errno);
    return rec_write_header(w, sc, meta);
}

int recording_writer_row(recording_writer *w, long step, const recording_row *row)
{
    if (!w->f.fp) return -1;
    if (step != w->next_step) {
        /* A programmer's error (the session steps in order); make the commit fail. */
        if (!w->f.error) {
            w->f.error = EINVAL;
            w->f.step = "recording order";
        }
        return -1;
    }
    w->next_step++;
    /* 17 significant digits: strtod reads back the same double. */
    if (fprintf(w->f.fp, "%ld,%.17g,%.17g,%.17g,%d\n", step, row->collective_rad, row->cyclic_rad,
                row->throttle, row->failure ? 1 : 0) < 0)
        return -1;
    return 0;
}

int recording_writer_flush(recording_writer *w)
{
    if (!w->f.fp) return -1;
    if (fflush(w->f.fp) != 0) return rec_fail(w, "write", errno);
    return 0;
}

int recording_writer_commit(recording_writer *w)
{
    if (w->f.fp && fprintf(w->f.fp, "# end %ld steps\n", w->next_step) < 0 && !w->stream)
        return atomic_file_commit(&w->f); /* fails with the stream's error */
    if (!w->stream) return atomic_file_commit(&w->f);
    if (!w->f.fp) return rec_fail(w, "commit", EBADF);
    FILE *fp = w->f.fp;
    w->f.fp = NULL;
    const int had_error = ferror(fp);
    int rc = 0;
    if (fflush(fp) != 0 || had_error) rc = rec_fail(w, "write", had_error ? EIO : errno);
    if (!rc && fsync(fileno(fp)) != 0) rc = rec_fail(w, "fsync", errno);
    if (fclose(fp) != 0 && !rc) rc = rec_fail(w, "close", errno);
    return rc || w->f.error ? -1 : 0;
}

void recording_writer_abort(recording_writer *w)
{
    if (!w->stream) {
        atomic_file_abort(&w->f);
        return;
    }
    if (w->f.fp) {
        fflush(w->f.fp); /* what was flown stays, a partial recording */
        fclose(w->f.fp);
        w->f.fp = NULL;
    }
}
