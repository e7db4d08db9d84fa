/* lesson_file.c: lesson files, parsed, checked and applied to their scenario (see lesson.h and
 * docs/formats.md, "Lesson"). */
#include "app/lesson/lesson.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/files/hash.h"
#include "sim/files/heli_file.h"
#include "sim/files/json_doc.h"
#include "sim/model/atmos.h"
#include "sim/model/units.h"

static const char *const ending_names[] = {"touchdown", "hover", "climb"};
#define ENDINGS "\"touchdown\", \"hover\" or \"climb\""

const char *lesson_ending_name(lesson_ending e)
{
    return (unsigned)e <= LESSON_END_CLIMB ? ending_names[e] : "touchdown";
}

bool lesson_name_valid(const char *name)
{
    int word = 0, slashes = 0; /* the current word's length, the '/' met */
    for (const char *c = name; *c; c++) {
        if (*c == '/') {
            if (word == 0 || ++slashes > 1) return false;
            word = 0;
        } else if ((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-') {
            word++;
        } else {
            return false;
        }
    }
    return word > 0;
}

/* ---- Small readers ------------------------------------------------------------------------- */

static int get_num(const json_doc *d, const json_t *obj, const char *obj_path, const char *key,
                   double lo, double hi, const char *unit, bool required, double *out)
{
    json_doc_range r = {lo, hi, unit, false, NULL};
    return json_doc_get_number(d, obj, obj_path, key, &r, required, out);
}

/* A source: "a document and section", or "autorot's choice: the reason". */
static int get_source(const json_doc *d, const json_t *obj, const char *obj_path, char *out,
                      size_t size)
{
    char buf[LESSON_SOURCE_MAX];
    if (json_doc_get_string(d, obj, obj_path, "source", true, buf, sizeof buf) < 0) return -1;
    char path[JSON_DOC_PATH_MAX];
    json_doc_path(path, sizeof path, obj_path, "source");
    static const char choice[] = "autorot's choice";
    const char *allowed = "a document and its section, or \"autorot's choice: <the reason>\"";
    if (!strncmp(buf, choice, sizeof choice - 1)) {
        const char *rest = buf + sizeof choice - 1;
        while (*rest == ' ' || *rest == ':' || *rest == ',') rest++;
        if (strlen(rest) < 10)
            return json_doc_error(d, path, allowed, "gives no reason: autorot's choice needs one");
    } else if (strlen(buf) < 8) {
        return json_doc_error(d, path, allowed, "is too short to name a document and section");
    }
    if (out) snprintf(out, size, "%s", buf);
    return 0;
}

/* Edit distance for "did you mean" (short names). */
static size_t distance(const char *a, const char *b)
{
    enum { N = 48 };
    const size_t la = strlen(a), lb = strlen(b);
    if (la >= N || lb >= N) return 99;
    size_t prev[N], cur[N];
    for (size_t j = 0; j <= lb; j++) prev[j] = j;
    for (size_t i = 1; i <= la; i++) {
        cur[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            const size_t sub = prev[j - 1] + (a[i - 1] != b[j - 1]);
            const size_t del = prev[j] + 1, ins = cur[j - 1] + 1;
            cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
        }
        memcpy(prev, cur, (lb + 1) * sizeof prev[0]);
    }
    return prev[lb];
}

/* The measure named at path (for a gate: a series one). */
static int get_measure(const json_doc *d, const json_t *obj, const char *obj_path, bool series,
                       measure_id *out)
{
    char name[64], path[JSON_DOC_PATH_MAX];
    json_doc_path(path, sizeof path, obj_path, "measure");
    if (json_doc_get_string(d, obj, obj_path, "measure", true, name, sizeof name) < 0) return -1;
    const int m = measure_from_name(name);
    if (m < 0 || (series && !measure_info_of((measure_id)m)->series)) {
        /* The names that fit, in the allowed text (docs/lessons.md has them all), and the
         * nearest one. */
        char list[256];
        size_t n = 0;
        const char *best = NULL;
        size_t best_d = 99;
        int shown = 0, total = 0;
        list[0] = '\0';
        for (int i = 0; i < MEASURE_COUNT; i++) {
            const measure_info *mi = measure_info_of((measure_id)i);
            if (series && !mi->series) continue;
            total++;
            const int k = snprintf(list + n, sizeof list - n, "%s%s", n ? ", " : "", mi->name);
            if (k > 0 && (size_t)k < sizeof list - n - 40) {
                n += (size_t)k;
                shown++;
            } else {
                list[n] = '\0';
            }
            const size_t dd = distance(name, mi->name);
            if (dd < best_d) best_d = dd, best = mi->name;
        }
        if (shown < total) {
            const size_t k = strlen(list);
            snprintf(list + k, sizeof list - k, " ... (all %d in docs/lessons.md)", total);
        }
        if (m >= 0)
            return json_doc_error(d, path, list,
                                  "is not a series measure: a gate's conditions "
                                  "are measured where the gate is crossed");
        const size_t len = strlen(name);
        if (best && best_d <= (len > 8 ? 4 : 2))
            return json_doc_error(d, path, list, "unknown measure (did you mean '%s'?)", best);
        return json_doc_error(d, path, list, "unknown measure");
    }
    *out = (measure_id)m;
    return 0;
}

/* A tolerance in obj ("min", "max", "unit") for measure m, into SI. */
static int get_tolerance(const json_doc *d, const json_t *obj, const char *obj_path, measure_id m,
                         lesson_tolerance *t)
{
    const measure_info *mi = measure_info_of(m);
    char unit[32] = "", path[JSON_DOC_PATH_MAX], allowed[96];
    json_doc_path(path, sizeof path, obj_path, "unit");
    snprintf(allowed, sizeof allowed, "\"%s\" (%s's unit)", mi->unit, mi->name);
    const json_t *u = json_object_get(obj, "unit");
    if (!u)
        return file_error_set(d->err, d->file, json_doc_line(d, obj_path), path, NULL, allowed,
                              "missing: the tolerance's unit is required here");
    if (!json_is_string(u))
        return json_doc_error(d, path, allowed, "is %s; must be %s", json_doc_type_name(u),
                              allowed);
    snprintf(unit, sizeof unit, "%s", json_string_value(u));
    if (strcmp(unit, mi->unit) != 0)
        return json_doc_error(d, path, allowed, "is the wrong unit for %s: must be %s", mi->name,
                              allowed);
    memset(t, 0, sizeof *t);
    double lo = 0.0, hi = 0.0;
    const int a = get_num(d, obj, obj_path, "min", mi->tol_lo, mi->tol_hi, mi->unit, false, &lo);
    if (a < 0) return -1;
    const int b = get_num(d, obj, obj_path, "max", mi->tol_lo, mi->tol_hi, mi->unit, false, &hi);
    if (b < 0) return -1;
    if (!a && !b)
        return json_doc_error(d, obj_path, "\"min\", \"max\" or both",
                              "has no tolerance: give \"min\", \"max\" or both (in %s)",
                              mi->unit[0] ? mi->unit : "the measure's unit");
    if (a && b && !(lo <= hi)) {
        char mp[JSON_DOC_PATH_MAX], al[96];
        json_doc_path(mp, sizeof mp, obj_path, "max");
        snprintf(al, sizeof al, "at least %.10g (min) and at most %.10g %s", lo, mi->tol_hi,
                 mi->unit);
        return json_doc_error(d, mp, al, "must be at least min (%.10g %s)", lo, mi->unit);
    }
    t->has_min = a > 0;
    t->has_max = b > 0;
    t->min = lo / mi->per_si;
    t->max = hi / mi->per_si;
    return 0;
}

/* ---- Sections -------------------------------------------------------------------------------- */

static int load_overrides(const json_doc *d, lesson *L)
{
    const json_t *o;
    const int found = json_doc_get_object(d, d->root, "", "overrides", false, &o);
    if (found <= 0) return found;
    static const char *const keys[] = {"height_ft",           "speed_kt", "gross_weight_kg",
                                       "density_altitude_ft", "source",   NULL};
    if (json_doc_check_keys(d, o, "overrides", keys) || get_source(d, o, "overrides", NULL, 0))
        return -1;
    double v;
    int rc;
    if ((rc = get_num(d, o, "overrides", "height_ft", 0.0, 10000.0, "ft", false, &v)) < 0)
        return -1;
    if (rc) {
        if (!(v > 0.0))
            return json_doc_error(d, "overrides.height_ft", "more than 0 and at most 10000 ft",
                                  "must be more than 0 and at most 10000 ft: the flight starts "
                                  "in the air");
        L->has_height = true;
        L->height_m = v * UNITS_M_PER_FT;
        L->height_line = json_doc_line(d, "overrides.height_ft");
    }
    if ((rc = get_num(d, o, "overrides", "speed_kt", 0.0, 150.0, "kt", false, &v)) < 0) return -1;
    if (rc) L->has_speed = true, L->speed_mps = v * UNITS_MPS_PER_KT;
    if ((rc = get_num(d, o, "overrides", "gross_weight_kg", 100.0, 50000.0, "kg", false, &v)) < 0)
        return -1;
    if (rc) {
        L->has_weight = true;
        L->gross_weight_kg = v;
        L->weight_line = json_doc_line(d, "overrides.gross_weight_kg");
    }
    if ((rc = get_num(d, o, "overrides", "density_altitude_ft", -1000.0, 10000.0, "ft", false,
                      &v)) < 0)
        return -1;
    if (rc) L->has_density_altitude = true, L->density_altitude_m = v * UNITS_M_PER_FT;
    return 0;
}

static int load_failure(const json_doc *d, lesson *L)
{
    const json_t *f;
    if (json_doc_get_object(d, d->root, "", "failure", true, &f) < 0) return -1;
    static const char *const keys[] = {"simulated", "time_s", "random_window_s", "seed", "key",
                                       "source",    NULL};
    if (json_doc_check_keys(d, f, "failure", keys)) return -1;
    lesson_failure *lf = &L->failure;
    lf->line = json_doc_line(d, "failure");
    if (json_doc_get_bool(d, f, "failure", "simulated", true, &lf->simulated) < 0) return -1;
    const char *one = "exactly one of \"time_s\", \"random_window_s\" (with \"seed\") or "
                      "\"key\": true";
    const int n = (json_object_get(f, "time_s") != NULL) +
                  (json_object_get(f, "random_window_s") != NULL) +
                  (json_object_get(f, "key") != NULL);
    if (n != 1)
        return json_doc_error(d, "failure", one, "gives %d triggers; it must give %s", n, one);
    if (json_object_get(f, "time_s")) {
        lf->kind = LESSON_FAILURE_AT_TIME;
        if (get_num(d, f, "failure", "time_s", 0.0, 3600.0, "s", true, &lf->time_s) < 0) return -1;
        if (json_object_get(f, "seed"))
            return json_doc_error(d, "failure.seed", "only with random_window_s",
                                  "a seed draws a random failure time: give random_window_s "
                                  "or leave it out");
    } else if (json_object_get(f, "random_window_s")) {
        lf->kind = LESSON_FAILURE_RANDOM;
        const json_t *w;
        if (json_doc_get_array(d, f, "failure", "random_window_s", true, &w) < 0) return -1;
        const char *two = "two times [earliest, latest], 0 to 3600 s, earliest before latest";
        if (json_array_size(w) != 2)
            return json_doc_error(d, "failure.random_window_s", two, "must be %s", two);
        const json_doc_range r = {0.0, 3600.0, "s", false, "seconds after the start"};
        if (json_doc_check_number(d, json_array_get(w, 0), "failure.random_window_s[0]", &r,
                                  &lf->window_lo_s) ||
            json_doc_check_number(d, json_array_get(w, 1), "failure.random_window_s[1]", &r,
                                  &lf->window_hi_s))
            return -1;
        if (!(lf->window_hi_s > lf->window_lo_s))
            return json_doc_error(d, "failure.random_window_s[1]", two, "must be %s", two);
        double seed;
        const json_doc_range sr = {0.0, 4294967295.0, NULL, true, "any whole number"};
        if (json_doc_get_number(d, f, "failure", "seed", &sr, true, &seed) < 0) return -1;
        lf->seed = (uint64_t)seed;
    } else {
        bool key = false;
        if (json_doc_get_bool(d, f, "failure", "key", true, &key) < 0) return -1;
        if (!key)
            return json_doc_error(d, "failure.key", "true",
                                  "must be true (to fail at a time give time_s or "
                                  "random_window_s instead)");
        lf->kind = LESSON_FAILURE_KEY;
    }
    if (lf->kind != LESSON_FAILURE_KEY && get_source(d, f, "failure", NULL, 0)) return -1;
    return 0;
}

static int load_ending(const json_doc *d, lesson *L)
{
    const json_t *e;
    if (json_doc_get_object(d, d->root, "", "ending", true, &e) < 0) return -1;
    static const char *const keys[] = {"kind", "inside_hv_region", "source", NULL};
    if (json_doc_check_keys(d, e, "ending", keys) || get_source(d, e, "ending", NULL, 0) ||
        json_doc_get_bool(d, e, "ending", "inside_hv_region", false, &L->inside_hv_region) < 0)
        return -1;
    char kind[32];
    if (json_doc_get_string(d, e, "ending", "kind", true, kind, sizeof kind) < 0) return -1;
    for (int i = 0; i < 3; i++)
        if (!strcmp(kind, ending_names[i])) {
            L->ending = (lesson_ending)i;
            if (L->inside_hv_region && i != LESSON_END_TOUCHDOWN)
                return json_doc_error(d, "ending.inside_hv_region", "only with \"touchdown\"",
                                      "a power recovery is not flown inside the H-V region");
            if (i != LESSON_END_TOUCHDOWN && !L->failure.simulated)
                return json_doc_error(d, "ending.kind", "\"touchdown\" (the engine is gone)",
                                      "a power recovery needs a simulated failure "
                                      "(failure.simulated true): after a real one the engine "
                                      "cannot come back");
            return 0;
        }
    return json_doc_error(d, "ending.kind", ENDINGS, "must be one of %s", ENDINGS);
}

static int load_recovery(const json_doc *d, lesson *L)
{
    const json_t *r;
    const bool needed = L->ending != LESSON_END_TOUCHDOWN;
    const int found = json_doc_get_object(d, d->root, "", "recovery", false, &r);
    if (found < 0) return -1;
    if (!found) {
        if (!needed) return 0;
        return json_doc_error(d, "ending.kind", "a \"recovery\" object with the ending's cue",
                              "is a power recovery but the file has no \"recovery\" object "
                              "(when the throttle opens: throttle_height_ft or "
                              "throttle_after_s)");
    }
    if (!needed)
        return json_doc_error(d, "recovery", "no recovery for a touchdown",
                              "a touchdown lesson has no power recovery: leave it out or end in "
                              "\"hover\" or \"climb\"");
    static const char *const keys[] = {"throttle_height_ft", "throttle_after_s", "hover_height_ft",
                                       "source", NULL};
    if (json_doc_check_keys(d, r, "recovery", keys) || get_source(d, r, "recovery", NULL, 0))
        return -1;
    lesson_recovery *lr = &L->recovery;
    const bool h = json_object_get(r, "throttle_height_ft") != NULL;
    const bool t = json_object_get(r, "throttle_after_s") != NULL;
    const char *one = "exactly one of \"throttle_height_ft\" and \"throttle_after_s\"";
    if (h == t) return json_doc_error(d, "recovery", one, "must give %s", one);
    double v;
    if (h) {
        if (get_num(d, r, "recovery", "throttle_height_ft", 1.0, 10000.0, "ft", true, &v) < 0)
            return -1;
        lr->by_height = true;
        lr->height_m = v * UNITS_M_PER_FT;
    } else if (get_num(d, r, "recovery", "throttle_after_s", 0.0, 600.0, "s", true, &lr->after_s) <
               0) {
        return -1;
    }
    v = 5.0;
    const int hov = get_num(d, r, "recovery", "hover_height_ft", 1.0, 100.0, "ft", false, &v);
    if (hov < 0) return -1;
    if (hov && L->ending != LESSON_END_HOVER)
        return json_doc_error(d, "recovery.hover_height_ft", "only for an ending in a hover",
                              "the lesson ends climbing away, not in a hover");
    if (!hov && L->ending == LESSON_END_HOVER)
        return json_doc_error(d, "recovery", "a hover_height_ft from 1 to 100 ft",
                              "ends in a hover: give its hover_height_ft");
    lr->hover_height_m = v * UNITS_M_PER_FT;
    L->has_recovery = true;
    return 0;
}

static int load_point(const json_doc *d, lesson *L)
{
    const json_t *p;
    const int found = json_doc_get_object(d, d->root, "", "touchdown_point", false, &p);
    if (found <= 0) return found;
    static const char *const keys[] = {"distance_ft", "source", NULL};
    if (json_doc_check_keys(d, p, "touchdown_point", keys) ||
        get_source(d, p, "touchdown_point", NULL, 0))
        return -1;
    double v;
    if (get_num(d, p, "touchdown_point", "distance_ft", 0.0, 100000.0, "ft", true, &v) < 0)
        return -1;
    L->has_point = true;
    L->point_x_m = v * UNITS_M_PER_FT;
    return 0;
}

static int load_standard(const json_doc *d, const json_t *s, const char *path, lesson *L,
                         lesson_standard *st)
{
    static const char *const keys[] = {"name",        "measure",  "phase", "min",    "max", "unit",
                                       "allowance_s", "critical", "tip",   "source", NULL};
    if (!json_is_object(s))
        return json_doc_error(d, path, "an object", "is %s; must be an object",
                              json_doc_type_name(s));
    if (json_doc_check_keys(d, s, path, keys)) return -1;
    st->line = json_doc_line(d, path);
    if (json_doc_get_string(d, s, path, "name", true, st->name, sizeof st->name) < 0 ||
        get_measure(d, s, path, false, &st->measure) < 0)
        return -1;
    const measure_info *mi = measure_info_of(st->measure);
    char phase[32], pp[JSON_DOC_PATH_MAX], allowed[160];
    json_doc_path(pp, sizeof pp, path, "phase");
    const unsigned phases = mi->phases & ~(1u << MEASURE_PHASE_GATE);
    measure_phases_text(phases, allowed, sizeof allowed);
    if (json_doc_get_string(d, s, path, "phase", true, phase, sizeof phase) < 0) return -1;
    const int ph = measure_phase_from_name(phase);
    if (ph < 0 || !(phases & (1u << ph)))
        return json_doc_error(d, pp, allowed, "%s for %s: it is measured in %s",
                              ph < 0 ? "unknown phase" : "not a phase", mi->name, allowed);
    st->phase = (measure_phase)ph;
    if (get_tolerance(d, s, path, st->measure, &st->tol)) return -1;
    const int a = get_num(d, s, path, "allowance_s", 0.0, 60.0, "s", false, &st->allowance_s);
    if (a < 0) return -1;
    if (a && !mi->series) {
        char ap[JSON_DOC_PATH_MAX];
        json_doc_path(ap, sizeof ap, path, "allowance_s");
        return json_doc_error(d, ap, "only for rotor_percent, airspeed_kt, descent_rate_fpm",
                              "%s is one value, not a series: an allowance has no meaning",
                              mi->name);
    }
    if (!a && mi->series) {
        char ap[JSON_DOC_PATH_MAX];
        json_doc_path(ap, sizeof ap, path, "allowance_s");
        return file_error_set(d->err, d->file, st->line, ap, NULL, "0 to 60 s",
                              "missing: a series standard says how long an excursion may last "
                              "(0 to 60 s)");
    }
    if (json_doc_get_bool(d, s, path, "critical", false, &st->critical) < 0 ||
        json_doc_get_string(d, s, path, "tip", true, st->tip, sizeof st->tip) < 0 ||
        get_source(d, s, path, st->source, sizeof st->source))
        return -1;
    if (mi->needs_point && !L->has_point) {
        char mp[JSON_DOC_PATH_MAX];
        json_doc_path(mp, sizeof mp, path, "measure");
        return json_doc_error(d, mp, "a lesson with a touchdown_point",
                              "%s needs the lesson's touchdown_point", mi->name);
    }
    /* A measure of an ending the lesson does not have can never be met. */
    const bool td = st->phase == MEASURE_PHASE_TOUCHDOWN;
    const bool hover = st->measure == MEASURE_HOVER_HEIGHT || st->measure == MEASURE_HOVER_DRIFT ||
                       st->measure == MEASURE_HOVER_DISTANCE;
    const bool rec = st->phase == MEASURE_PHASE_RECOVERY;
    if ((td && L->ending != LESSON_END_TOUCHDOWN) || (hover && L->ending != LESSON_END_HOVER) ||
        (rec && L->ending == LESSON_END_TOUCHDOWN)) {
        char mp[JSON_DOC_PATH_MAX], al[96];
        json_doc_path(mp, sizeof mp, path, "measure");
        snprintf(al, sizeof al, "a measure of the lesson's ending (%s)",
                 lesson_ending_name(L->ending));
        return json_doc_error(d, mp, al, "the lesson ends in a %s: %s is never measured",
                              lesson_ending_name(L->ending), mi->name);
    }
    return 0;
}

static int load_gate(const json_doc *d, const json_t *g, const char *path, lesson_gate *gt)
{
    static const char *const keys[] = {"name", "height_ft", "conditions", "outside",
                                       "tip",  "source",    NULL};
    if (!json_is_object(g))
        return json_doc_error(d, path, "an object", "is %s; must be an object",
                              json_doc_type_name(g));
    if (json_doc_check_keys(d, g, path, keys)) return -1;
    gt->line = json_doc_line(d, path);
    double h;
    if (json_doc_get_string(d, g, path, "name", true, gt->name, sizeof gt->name) < 0 ||
        get_num(d, g, path, "height_ft", 1.0, 10000.0, "ft", true, &h) < 0)
        return -1;
    char hp[JSON_DOC_PATH_MAX];
    json_doc_path(hp, sizeof hp, path, "height_ft");
    gt->height_line = json_doc_line(d, hp);
    gt->height_m = h * UNITS_M_PER_FT;
    char outside[32], op[JSON_DOC_PATH_MAX];
    json_doc_path(op, sizeof op, path, "outside");
    if (json_doc_get_string(d, g, path, "outside", true, outside, sizeof outside) < 0) return -1;
    if (strcmp(outside, "go-around") != 0)
        return json_doc_error(d, op, "\"go-around\"",
                              "must be \"go-around\": a pilot outside the gate's conditions "
                              "makes a power recovery");
    const json_t *c;
    if (json_doc_get_array(d, g, path, "conditions", true, &c) < 0) return -1;
    char cp[JSON_DOC_PATH_MAX], allowed[64];
    json_doc_path(cp, sizeof cp, path, "conditions");
    snprintf(allowed, sizeof allowed, "1 to %d conditions", LESSON_CONDITIONS_MAX);
    const size_t n = json_array_size(c);
    if (n < 1 || n > LESSON_CONDITIONS_MAX)
        return json_doc_error(d, cp, allowed, "has %zu conditions; must have %s", n, allowed);
    for (size_t i = 0; i < n; i++) {
        char ip[JSON_DOC_PATH_MAX];
        json_doc_index_path(ip, sizeof ip, cp, i);
        const json_t *ci = json_array_get(c, i);
        static const char *const ck[] = {"measure", "min", "max", "unit", NULL};
        if (!json_is_object(ci))
            return json_doc_error(d, ip, "an object", "is %s; must be an object",
                                  json_doc_type_name(ci));
        lesson_condition *lc = &gt->conditions[i];
        if (json_doc_check_keys(d, ci, ip, ck) || get_measure(d, ci, ip, true, &lc->measure) ||
            get_tolerance(d, ci, ip, lc->measure, &lc->tol))
            return -1;
    }
    gt->n_conditions = (int)n;
    if (json_doc_get_string(d, g, path, "tip", true, gt->tip, sizeof gt->tip) < 0 ||
        get_source(d, g, path, gt->source, sizeof gt->source))
        return -1;
    return 0;
}

static int load_list(const json_doc *d, lesson *L, const char *key, int max, bool required)
{
    const json_t *a;
    const int found = json_doc_get_array(d, d->root, "", key, required, &a);
    if (found <= 0) return found;
    char allowed[64];
    snprintf(allowed, sizeof allowed, "%d to %d entries", required ? 1 : 0, max);
    const size_t n = json_array_size(a);
    if ((required && n < 1) || n > (size_t)max)
        return json_doc_error(d, key, allowed, "has %zu entries; must have %s", n, allowed);
    for (size_t i = 0; i < n; i++) {
        char ip[JSON_DOC_PATH_MAX];
        json_doc_index_path(ip, sizeof ip, key, i);
        const json_t *v = json_array_get(a, i);
        const int rc = !strcmp(key, "standards") ? load_standard(d, v, ip, L, &L->standards[i])
                                                 : load_gate(d, v, ip, &L->gates[i]);
        if (rc) return -1;
    }
    if (!strcmp(key, "standards"))
        L->n_standards = (int)n;
    else
        L->n_gates = (int)n;
    return 0;
}

static int parse_doc(const json_doc *d, lesson *L)
{
    static const char *const keys[] = {
        "format",          "format_version", "name",      "title",   "group",  "order",
        "briefing",        "scenario",       "overrides", "failure", "ending", "recovery",
        "touchdown_point", "live_ghost",     "standards", "gates",   NULL};
    if (json_doc_check_format(d, LESSON_FORMAT, LESSON_VERSION) ||
        json_doc_check_keys(d, d->root, "", keys))
        return -1;
    double order;
    const json_doc_range orr = {0.0, 10000.0, NULL, true, "the lessons are listed by it"};
    if (json_doc_get_string(d, d->root, "", "name", true, L->name, sizeof L->name) < 0 ||
        json_doc_get_string(d, d->root, "", "title", true, L->title, sizeof L->title) < 0 ||
        json_doc_get_string(d, d->root, "", "group", true, L->group, sizeof L->group) < 0 ||
        json_doc_get_number(d, d->root, "", "order", &orr, true, &order) < 0 ||
        json_doc_get_string(d, d->root, "", "briefing", true, L->briefing, sizeof L->briefing) <
            0 ||
        json_doc_get_string(d, d->root, "", "scenario", true, L->scenario, sizeof L->scenario) < 0)
        return -1;
    L->order = (int)order;
    /* Names are words, NAME or FOLDER/NAME (a helicopter's syllabus in a folder of
     * scenarios/lessons/, "r22/straight-in", as app/cli/cli_find.h names files of a folder):
     * the command line and the file system take them as they are. */
    if (!lesson_name_valid(L->name))
        return json_doc_error(d, "name",
                              "lower-case letters, digits and '-', or FOLDER/NAME of them "
                              "(\"r22/straight-in\")",
                              "must be lower-case letters, digits and '-', or FOLDER/NAME of them "
                              "(it names the lesson on the command line)");
    /* NAME or FOLDER/NAME (scenarios/r22/default.json: app/cli/cli_find.h's names). */
    const char *slash = strchr(L->scenario, '/');
    const size_t sl = strlen(L->scenario);
    if (!L->scenario[0] || L->scenario[0] == '.' || strchr(L->scenario, '\\') ||
        (sl >= 5 && !strcmp(L->scenario + sl - 5, ".json")) ||
        (slash && (slash == L->scenario || !slash[1] || slash[1] == '.' || strchr(slash + 1, '/'))))
        return json_doc_error(d, "scenario",
                              "a scenario's name, e.g. \"default\" or \"r22/default\"",
                              "must be a scenario's name (scenarios/NAME.json or "
                              "scenarios/FOLDER/NAME.json), not a path");
    L->scenario_line = json_doc_line(d, "scenario");
    L->name_line = json_doc_line(d, "name");
    if (load_overrides(d, L) || load_failure(d, L) || load_ending(d, L) || load_recovery(d, L) ||
        load_point(d, L) ||
        json_doc_get_bool(d, d->root, "", "live_ghost", false, &L->live_ghost) < 0 ||
        load_list(d, L, "standards", LESSON_STANDARDS_MAX, true) ||
        load_list(d, L, "gates", LESSON_GATES_MAX, false))
        return -1;
    if (L->n_gates > 0 && !L->failure.simulated)
        return json_doc_error(d, "gates", "no gates after a real failure",
                              "a gate's go-around needs a simulated failure (failure.simulated "
                              "true)");
    return 0;
}

int lesson_parse(const char *text, size_t len, const char *file, lesson *out, file_error *err)
{
    json_doc d;
    if (json_doc_parse(&d, file, text, len, err)) return -1;
    lesson *L = calloc(1, sizeof *L);
    int rc = -1;
    if (!L) {
        file_error_set(err, file, 0, NULL, NULL, NULL, "out of memory");
    } else {
        snprintf(L->path, sizeof L->path, "%s", file);
        L->hash = hash_fnv1a(HASH_FNV1A_INIT, text, len);
        rc = parse_doc(&d, L);
        if (rc == 0) *out = *L;
        free(L);
    }
    json_doc_free(&d);
    return rc;
}

int lesson_load(const char *path, lesson *out, file_error *err)
{
    char *text;
    size_t len;
    if (json_doc_read_file(path, &text, &len, err)) return -1;
    const int rc = lesson_parse(text, len, path, out, err);
    free(text);
    return rc;
}

/* ---- Against the scenario -------------------------------------------------------------------- */

static uint64_t splitmix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

double lesson_failure_time_s(const lesson *L, unsigned attempt)
{
    const lesson_failure *f = &L->failure;
    switch (f->kind) {
    case LESSON_FAILURE_AT_TIME:
        return f->time_s;
    case LESSON_FAILURE_RANDOM: {
        const double u = (double)(splitmix64(f->seed + attempt) >> 11) * 0x1.0p-53;
        return round(1000.0 * (f->window_lo_s + u * (f->window_hi_s - f->window_lo_s))) / 1000.0;
    }
    case LESSON_FAILURE_KEY:
    default:
        return -1.0;
    }
}

int lesson_apply(const lesson *L, scenario *sc, file_error *err)
{
    char value[32], allowed[192];
    if (L->has_height) sc->initial_height_m = L->height_m;
    if (L->has_speed) sc->initial_speed_mps = L->speed_mps;
    if (L->has_density_altitude) {
        sc->density_altitude_m = L->density_altitude_m;
        sc->air_density_kg_m3 = atmos_density_kg_m3(L->density_altitude_m);
    }
    if (L->has_weight) {
        /* The scenario's range for its helicopter (scenario.c), and the gear at rest. */
        /* The helicopter file's own mass sets the range, as scenario.c's does. */
        heli_params h = sc->heli, file_heli;
        file_error e2;
        double mass0 = sc->gross_weight_kg;
        if (heli_file_load(sc->heli_path, &file_heli, &e2) == 0) mass0 = file_heli.mass_kg;
        h.mass_kg = L->gross_weight_kg;
        heli_gear_limits g;
        heli_gear_limits_of(&h, &g);
        const double hi = fmin(1.3 * mass0, g.weight_max_n / HELI_G_MPS2);
        snprintf(value, sizeof value, "%.10g", L->gross_weight_kg);
        snprintf(allowed, sizeof allowed,
                 "%.10g to %.6g kg (0.5 to 1.3 times the helicopter file's, and what its gear "
                 "carries)",
                 0.5 * mass0, hi);
        if (!(L->gross_weight_kg >= 0.5 * mass0 && L->gross_weight_kg <= 1.3 * mass0 &&
              L->gross_weight_kg * HELI_G_MPS2 < g.weight_max_n))
            return file_error_set(err, L->path, L->weight_line, "overrides.gross_weight_kg", value,
                                  allowed, "outside the helicopter's range: must be %s", allowed);
        sc->gross_weight_kg = L->gross_weight_kg;
        sc->heli.mass_kg = L->gross_weight_kg;
    }
    const double h0 = sc->initial_height_m;
    /* Every gate lies below the start: the flight must descend through it. */
    for (int i = 0; i < L->n_gates; i++) {
        const lesson_gate *g = &L->gates[i];
        if (g->height_m < h0) continue;
        char field[64];
        snprintf(field, sizeof field, "gates[%d].height_ft", i);
        snprintf(value, sizeof value, "%.10g", g->height_m / UNITS_M_PER_FT);
        snprintf(allowed, sizeof allowed, "1 to less than %.10g ft (the start height)",
                 h0 / UNITS_M_PER_FT);
        return file_error_set(err, L->path, g->height_line, field, value, allowed,
                              "the gate is at or above the flight's start (%.10g ft): must be %s",
                              h0 / UNITS_M_PER_FT, allowed);
    }
    if (L->has_recovery && L->recovery.by_height && L->recovery.height_m >= h0) {
        snprintf(value, sizeof value, "%.10g", L->recovery.height_m / UNITS_M_PER_FT);
        snprintf(allowed, sizeof allowed, "1 to less than %.10g ft (the start height)",
                 h0 / UNITS_M_PER_FT);
        return file_error_set(err, L->path, 0, "recovery.throttle_height_ft", value, allowed,
                              "the recovery's cue is at or above the start: must be %s", allowed);
    }
    /* The failure, inside the run's time limit. */
    const lesson_failure *f = &L->failure;
    const double latest = f->kind == LESSON_FAILURE_RANDOM ? f->window_hi_s : f->time_s;
    if (f->kind != LESSON_FAILURE_KEY && !(latest < sc->time_limit_s)) {
        snprintf(value, sizeof value, "%.10g", latest);
        snprintf(allowed, sizeof allowed, "before %.10g s (the scenario's time_limit_s)",
                 sc->time_limit_s);
        return file_error_set(err, L->path, f->line,
                              f->kind == LESSON_FAILURE_RANDOM ? "failure.random_window_s"
                                                               : "failure.time_s",
                              value, allowed, "the failure comes too late: must be %s", allowed);
    }
    sc->failure_simulated = f->simulated;
    if (f->kind == LESSON_FAILURE_KEY) {
        sc->failure_kind = SCENARIO_FAILURE_MANUAL;
    } else {
        sc->failure_kind = SCENARIO_FAILURE_AT_TIME;
        sc->failure_time_s = lesson_failure_time_s(L, 0);
    }
    sc->failure_line = f->line;
    snprintf(sc->name, sizeof sc->name, "%s (lesson %s)", L->title, L->name);
    /* The lesson's bytes decide the flight too. */
    sc->hash = hash_fnv1a(sc->hash, &L->hash, sizeof L->hash);
    const char *bad = heli_params_check(&sc->heli);
    if (bad)
        return file_error_set(err, L->path, 0, bad, NULL, NULL,
                              "the helicopter with the lesson's overrides fails the model's "
                              "physical check of %s",
                              bad);
    return 0;
}
