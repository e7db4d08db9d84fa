/* lesson_grade.c: the grade and the live callouts (see lesson_grade.h, docs/lessons.md). */
#include "app/lesson/lesson_grade.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/model/units.h"

static const char *const mark_words[] = {"", "critical errors or aim not achieved", "major errors",
                                         "minor errors", "well executed"};

/* A number in the grade: rounded, null when not finite. */
static json_t *num(double x)
{
    if (!isfinite(x)) return json_null();
    const double k = pow(10.0, LESSON_GRADE_DIGITS);
    const double r = round(x * k) / k;
    return json_real(r == 0.0 ? 0.0 : r);
}

/* "55 to 65 kt", "at most 1.5 s", "at least 90 %". */
static void tolerance_text(const lesson_tolerance *t, const measure_info *mi, char *out,
                           size_t size);

void lesson_tolerance_text(const lesson_tolerance *t, measure_id m, char *out, size_t size)
{
    tolerance_text(t, measure_info_of(m), out, size);
}

bool lesson_needs_optimum(const lesson *L)
{
    for (int i = 0; i < L->n_standards; i++)
        if (measure_info_of(L->standards[i].measure)->needs_optimum) return true;
    return false;
}

static void tolerance_text(const lesson_tolerance *t, const measure_info *mi, char *out,
                           size_t size)
{
    const char *sp = mi->unit[0] ? " " : "";
    const double lo = t->min * mi->per_si, hi = t->max * mi->per_si;
    if (t->has_min && t->has_max)
        snprintf(out, size, "%.10g to %.10g%s%s", round(lo * 1e6) / 1e6, round(hi * 1e6) / 1e6, sp,
                 mi->unit);
    else if (t->has_max)
        snprintf(out, size, "at most %.10g%s%s", round(hi * 1e6) / 1e6, sp, mi->unit);
    else
        snprintf(out, size, "at least %.10g%s%s", round(lo * 1e6) / 1e6, sp, mi->unit);
}

static json_t *tolerance_json(const lesson_tolerance *t, const measure_info *mi)
{
    json_t *o = json_object();
    json_object_set_new(o, "min", t->has_min ? num(t->min * mi->per_si) : json_null());
    json_object_set_new(o, "max", t->has_max ? num(t->max * mi->per_si) : json_null());
    json_object_set_new(o, "unit", json_string(mi->unit));
    char text[96];
    tolerance_text(t, mi, text, sizeof text);
    json_object_set_new(o, "text", json_string(text));
    return o;
}

static bool within(const lesson_tolerance *t, double v)
{
    return (!t->has_min || v >= t->min) && (!t->has_max || v <= t->max);
}

/* A missed element's tip, kept for the list (critical ones first, then in order). */
typedef struct tip_list {
    const char *tip[LESSON_STANDARDS_MAX + LESSON_GATES_MAX + 1];
    int mark[LESSON_STANDARDS_MAX + LESSON_GATES_MAX + 1];
    int n;
} tip_list;

static void tip_add(tip_list *t, const char *tip, int mark)
{
    if (!tip || !tip[0] || t->n >= (int)(sizeof t->tip / sizeof t->tip[0])) return;
    for (int i = 0; i < t->n; i++)
        if (!strcmp(t->tip[i], tip)) {
            if (mark < t->mark[i]) t->mark[i] = mark;
            return;
        }
    t->tip[t->n] = tip;
    t->mark[t->n++] = mark;
}

static json_t *standard_json(const lesson_standard *st, const measure_flight *f, int *mark,
                             tip_list *tips)
{
    const measure_info *mi = measure_info_of(st->measure);
    json_t *o = json_object();
    json_object_set_new(o, "name", json_string(st->name));
    json_object_set_new(o, "measure", json_string(mi->name));
    json_object_set_new(o, "phase", json_string(measure_phase_name(st->phase)));
    measure_band band = {st->tol.has_min ? st->tol.min : -HUGE_VAL,
                         st->tol.has_max ? st->tol.max : HUGE_VAL};
    measure_value v;
    measure_eval(f, st->measure, st->phase, &band, &v);
    bool met = false;
    bool graded = true;
    if (!v.known && mi->needs_optimum) {
        graded = false; /* nothing to compare with: not graded */
    } else if (!v.known) {
        met = false;
    } else if (mi->series) {
        met = v.longest_s <= st->allowance_s + 1e-9 &&
              v.total_s <= st->allowance_s + MEASURE_CONSISTENT_FRACTION * v.phase_s + 1e-9;
    } else {
        met = within(&st->tol, v.value);
    }
    /* Series: the value reported is the band's worst point; the excursions beside it. */
    double shown = v.value;
    if (v.known && mi->series)
        shown = (st->tol.has_min && v.min < st->tol.min)   ? v.min
                : (st->tol.has_max && v.max > st->tol.max) ? v.max
                                                           : v.mean;
    json_object_set_new(o, "measured", v.known ? num(shown * mi->per_si) : json_null());
    json_object_set_new(o, "unit", json_string(mi->unit));
    json_object_set_new(o, "tolerance", tolerance_json(&st->tol, mi));
    if (mi->series) {
        json_t *s = json_object();
        json_object_set_new(s, "allowance_s", num(st->allowance_s));
        json_object_set_new(s, "longest_s", v.known ? num(v.longest_s) : json_null());
        json_object_set_new(s, "total_s", v.known ? num(v.total_s) : json_null());
        json_object_set_new(s, "count", json_integer(v.known ? v.excursions : 0));
        json_object_set_new(s, "phase_s", v.known ? num(v.phase_s) : json_null());
        json_object_set_new(s, "min", v.known ? num(v.min * mi->per_si) : json_null());
        json_object_set_new(s, "max", v.known ? num(v.max * mi->per_si) : json_null());
        json_object_set_new(s, "mean", v.known ? num(v.mean * mi->per_si) : json_null());
        json_object_set_new(o, "excursions", s);
    }
    if (!v.known) json_object_set_new(o, "why", json_string(v.why));
    if (!graded) {
        json_object_set_new(o, "met", json_null());
        json_object_set_new(o, "mark", json_null());
        *mark = 0;
    } else {
        *mark = met ? (mi->series && v.total_s > 0.0 ? 3 : 4) : (st->critical ? 1 : 2);
        json_object_set_new(o, "met", json_boolean(met));
        json_object_set_new(o, "mark", json_integer(*mark));
        if (!met) tip_add(tips, st->tip, *mark);
    }
    json_object_set_new(o, "critical", json_boolean(st->critical));
    json_object_set_new(o, "tip", json_string(st->tip));
    json_object_set_new(o, "source", json_string(st->source));
    return o;
}

static json_t *gate_json(const lesson_gate *g, const measure_flight *f, int *mark, tip_list *tips)
{
    json_t *o = json_object();
    json_object_set_new(o, "name", json_string(g->name));
    json_object_set_new(o, "height_ft", num(g->height_m / UNITS_M_PER_FT));
    double t;
    const bool reached = measure_gate_time(f, g->height_m, &t);
    json_object_set_new(o, "reached", json_boolean(reached));
    *mark = 0;
    if (!reached) {
        json_object_set_new(o, "time_since_failure_s", json_null());
        json_object_set_new(o, "inside", json_null());
        json_object_set_new(o, "conditions", json_array());
        json_object_set_new(o, "went_around", json_null());
        json_object_set_new(o, "met", json_null());
        json_object_set_new(o, "mark", json_null());
    } else {
        json_object_set_new(o, "time_since_failure_s", num(t));
        json_t *cs = json_array();
        bool inside = true;
        for (int i = 0; i < g->n_conditions; i++) {
            const lesson_condition *c = &g->conditions[i];
            const measure_info *mi = measure_info_of(c->measure);
            measure_value v;
            measure_eval_at(f, c->measure, t, &v);
            const bool ok = v.known && within(&c->tol, v.value);
            inside = inside && ok;
            json_t *co = json_object();
            json_object_set_new(co, "measure", json_string(mi->name));
            json_object_set_new(co, "measured", num(v.value * mi->per_si));
            json_object_set_new(co, "unit", json_string(mi->unit));
            json_object_set_new(co, "tolerance", tolerance_json(&c->tol, mi));
            json_object_set_new(co, "met", json_boolean(ok));
            json_array_append_new(cs, co);
        }
        double t_open;
        const bool around = measure_throttle_opened(f, &t_open) && t_open >= t - 1e-9 &&
                            t_open <= t + LESSON_GO_AROUND_S;
        const bool met = inside || around;
        *mark = inside ? 4 : (around ? 3 : 2);
        json_object_set_new(o, "inside", json_boolean(inside));
        json_object_set_new(o, "conditions", cs);
        json_object_set_new(o, "required", json_string(inside ? "continue" : "go-around"));
        json_object_set_new(o, "went_around", json_boolean(around));
        json_object_set_new(o, "met", json_boolean(met));
        json_object_set_new(o, "mark", json_integer(*mark));
        if (!met) tip_add(tips, g->tip, *mark);
    }
    json_object_set_new(o, "tip", json_string(g->tip));
    json_object_set_new(o, "source", json_string(g->source));
    return o;
}

/* The flight's ending against the lesson's. */
static json_t *ending_json(const lesson *L, const measure_flight *f, const session_summary *sum,
                           session_status status, int *mark, tip_list *tips)
{
    const measure_ending e = measure_flight_ending(f);
    static const measure_ending want[] = {MEASURE_END_TOUCHDOWN, MEASURE_END_HOVER,
                                          MEASURE_END_CLIMB};
    /* Inside the H-V region no safe touchdown exists: the standards against the optimum
     * grade it, and a crash does not miss the ending. */
    const bool crash = sum->touchdown.verdict == TOUCHDOWN_CRASH && !L->inside_hv_region;
    const bool met = status != SESSION_ERROR && e == want[L->ending] && !crash;
    *mark = met ? 4 : (crash || e == MEASURE_END_NONE || status == SESSION_ERROR ? 1 : 2);
    json_t *o = json_object();
    json_object_set_new(o, "expected", json_string(lesson_ending_name(L->ending)));
    json_object_set_new(o, "flown", json_string(measure_ending_name(e)));
    json_object_set_new(o, "verdict", json_string(touchdown_verdict_name(sum->touchdown.verdict)));
    json_object_set_new(o, "inside_hv_region", json_boolean(L->inside_hv_region));
    json_object_set_new(o, "met", json_boolean(met));
    json_object_set_new(o, "mark", json_integer(*mark));
    if (!met) {
        static const char *const tips_for[] = {
            "not landing level, insufficient collective cushioning: flare to slow the descent, "
            "level the attitude and cushion with the collective",
            "not going around when outside the criteria: at 3-15 ft level the attitude, roll the "
            "throttle up to join the needles and raise the collective to a hover",
            "make the power recovery when called: throttle up to join the needles, then climb "
            "away"};
        tip_add(tips, crash ? tips_for[0] : tips_for[L->ending], *mark);
    }
    return o;
}

json_t *lesson_grade(const lesson *L, const heli_params *p, const telemetry_row *rows, int n_rows,
                     const session_summary *sum, session_status status,
                     const lesson_optimum *optimum, char *msg, size_t msg_size)
{
    measure_context ctx = {.has_point = L->has_point,
                           .point_x_m = L->point_x_m,
                           .no_flare = L->ending == LESSON_END_CLIMB};
    if (optimum && optimum->traj) {
        ctx.optimum = optimum->traj;
        ctx.optimum_height_at_failure_m = optimum->height_at_failure_m;
    }
    measure_flight *f = measure_flight_create(rows, n_rows, sum, p, &ctx, msg, msg_size);
    if (!f) return NULL;
    tip_list tips = {0};
    int grade = 4;
    json_t *o = json_object();
    json_object_set_new(o, "lesson", json_string(L->name));
    json_object_set_new(o, "title", json_string(L->title));
    json_object_set_new(o, "scale", json_string(LESSON_GRADE_SCALE));
    /* The grade and passed go first for readers; filled in below. */
    json_object_set_new(o, "grade", json_null());
    json_object_set_new(o, "grade_words", json_null());
    json_object_set_new(o, "passed", json_null());
    int mark;
    json_object_set_new(o, "ending", ending_json(L, f, sum, status, &mark, &tips));
    grade = mark < grade ? mark : grade;
    json_t *ss = json_array();
    for (int i = 0; i < L->n_standards; i++) {
        json_array_append_new(ss, standard_json(&L->standards[i], f, &mark, &tips));
        if (mark > 0 && mark < grade) grade = mark;
    }
    json_object_set_new(o, "standards", ss);
    json_t *gs = json_array();
    for (int i = 0; i < L->n_gates; i++) {
        json_array_append_new(gs, gate_json(&L->gates[i], f, &mark, &tips));
        if (mark > 0 && mark < grade) grade = mark;
    }
    json_object_set_new(o, "gates", gs);
    /* At most three tips: the worst marks first, in the lesson's order within a mark. */
    json_t *ts = json_array();
    for (int m = 1; m <= 3 && json_array_size(ts) < LESSON_TIPS_MAX; m++)
        for (int i = 0; i < tips.n && json_array_size(ts) < LESSON_TIPS_MAX; i++)
            if (tips.mark[i] == m) json_array_append_new(ts, json_string(tips.tip[i]));
    json_object_set_new(o, "tips", ts);
    json_object_set_new(o, "grade", json_integer(grade));
    json_object_set_new(o, "grade_words", json_string(mark_words[grade]));
    json_object_set_new(o, "passed", json_boolean(grade >= 3));
    measure_flight_destroy(f);
    return o;
}

char *lesson_grade_dumps(const json_t *grade)
{
    return json_dumps(grade, JSON_COMPACT | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(10));
}

/* ---- The monitor ----------------------------------------------------------------------------- */

struct lesson_monitor {
    lesson L;
    heli_params p;
    bool failed;
    double c_fail;  /* the collective at the failure */
    double t_entry; /* NaN until the entry */
    bool glide_seen;
    double pitch_min, coll_min; /* since the entry's end: the glide's */
    bool flare;                 /* the glide has ended in a flare */
    bool done;                  /* touched down or the throttle opened */
    bool throttle_closed, throttle_open;
    bool enter_called, recover_called;
    double last_h;
    bool gate_done[LESSON_GATES_MAX];
    /* Per standard: out of its band since (NaN: in), and whether the long callout was made. */
    double out_since[LESSON_STANDARDS_MAX];
    bool long_called[LESSON_STANDARDS_MAX];
};

lesson_monitor *lesson_monitor_create(const lesson *L, const heli_params *p)
{
    lesson_monitor *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    m->L = *L;
    m->p = *p;
    m->t_entry = NAN;
    m->last_h = NAN;
    for (int i = 0; i < LESSON_STANDARDS_MAX; i++) m->out_since[i] = NAN;
    return m;
}

void lesson_monitor_destroy(lesson_monitor *m)
{
    free(m);
}

static void upper(char *s)
{
    for (; *s; s++) *s = (char)toupper((unsigned char)*s);
}

static void emit(lesson_event *out, int max, int *n, lesson_event_kind k, lesson_event_level lv,
                 double t, int index, const char *fmt, ...) __attribute__((format(printf, 8, 9)));

static void emit(lesson_event *out, int max, int *n, lesson_event_kind k, lesson_event_level lv,
                 double t, int index, const char *fmt, ...)
{
    if (*n >= max) return;
    lesson_event *e = &out[(*n)++];
    e->kind = k;
    e->level = lv;
    e->t_s = t;
    e->index = index;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->text, sizeof e->text, fmt, ap);
    va_end(ap);
    upper(e->text);
}

static double series_of(const lesson_monitor *m, measure_id id, const telemetry_row *r)
{
    switch (id) {
    case MEASURE_ROTOR:
        return r->rotor_rad_s / m->p.rotor_speed_rad_s;
    case MEASURE_AIRSPEED:
        return r->u_mps;
    case MEASURE_DESCENT_RATE:
    default:
        return r->w_mps;
    }
}

static const char *series_word(measure_id id)
{
    return id == MEASURE_ROTOR ? "rotor" : id == MEASURE_AIRSPEED ? "airspeed" : "descent";
}

/* Whether the monitor is in phase ph at time t. */
static bool in_phase(const lesson_monitor *m, measure_phase ph, double t)
{
    const double entry_end =
        isnan(m->t_entry) ? MEASURE_ENTRY_NONE_S : m->t_entry + MEASURE_ENTRY_ESTABLISH_S;
    switch (ph) {
    case MEASURE_PHASE_ENTRY:
        return !m->done && t <= entry_end;
    case MEASURE_PHASE_GLIDE:
        return !m->done && !m->flare && t > entry_end;
    case MEASURE_PHASE_FLARE:
        return !m->done && m->flare;
    case MEASURE_PHASE_AUTOROTATION:
        return !m->done;
    case MEASURE_PHASE_RECOVERY:
        return m->throttle_open;
    case MEASURE_PHASE_FLIGHT:
        return true;
    default:
        return false;
    }
}

int lesson_monitor_row(lesson_monitor *m, const telemetry_row *r, lesson_event *out, int max)
{
    int n = 0;
    if (r->engine_failed == 0.0) {
        m->last_h = r->height_m;
        return 0;
    }
    const double t = r->time_since_failure_s;
    if (!m->failed) {
        m->failed = true;
        m->c_fail = r->collective_rad;
    }
    const lesson *L = &m->L;
    /* The phases as they can be known now. */
    if (isnan(m->t_entry) && r->collective_rad <= m->c_fail - MEASURE_ENTRY_DROP_RAD + 1e-12)
        m->t_entry = t;
    const double entry_end =
        isnan(m->t_entry) ? MEASURE_ENTRY_NONE_S : m->t_entry + MEASURE_ENTRY_ESTABLISH_S;
    if (t > entry_end && !m->flare) {
        if (!m->glide_seen) {
            m->glide_seen = true;
            m->pitch_min = r->pitch_rad;
            m->coll_min = r->collective_rad;
        }
        m->pitch_min = fmin(m->pitch_min, r->pitch_rad);
        m->coll_min = fmin(m->coll_min, r->collective_rad);
        /* The flare detector's thresholds (app/debrief/flare.h): 5 deg of pitch or 2 deg of
         * collective above the glide's. */
        if (r->pitch_rad >= m->pitch_min + 5.0 * UNITS_RAD_PER_DEG ||
            r->collective_rad >= m->coll_min + 2.0 * UNITS_RAD_PER_DEG)
            m->flare = true;
    }
    if (r->throttle < MEASURE_THROTTLE_OPEN) m->throttle_closed = true;
    if (m->throttle_closed && r->throttle >= MEASURE_THROTTLE_OPEN) m->throttle_open = true;
    if (r->gear_force_n > 0.0 || m->throttle_open) m->done = true;

    /* The entry: late. */
    for (int i = 0; i < L->n_standards && !m->enter_called; i++) {
        const lesson_standard *st = &L->standards[i];
        if (st->measure != MEASURE_ENTRY_DELAY || !st->tol.has_max) continue;
        if (isnan(m->t_entry) && t > st->tol.max && !m->done) {
            m->enter_called = true;
            emit(out, max, &n, LESSON_EVENT_ENTER, LESSON_LEVEL_WARNING, t, i,
                 "Lower the collective: %.1f s since the power failure", t);
        }
    }
    /* The series standards' bands. */
    for (int i = 0; i < L->n_standards; i++) {
        const lesson_standard *st = &L->standards[i];
        const measure_info *mi = measure_info_of(st->measure);
        if (!mi->series) continue;
        const bool active = in_phase(m, st->phase, t);
        const double v = series_of(m, st->measure, r);
        const bool out_band = active && ((st->tol.has_min && v < st->tol.min) ||
                                         (st->tol.has_max && v > st->tol.max));
        if (out_band && isnan(m->out_since[i])) {
            m->out_since[i] = t;
            m->long_called[i] = false;
            char tol[64];
            tolerance_text(&st->tol, mi, tol, sizeof tol);
            emit(out, max, &n, LESSON_EVENT_EXCEEDANCE, LESSON_LEVEL_CAUTION, t, i,
                 "%s %.0f %s: %s %s", series_word(st->measure), v * mi->per_si, mi->unit,
                 st->tol.has_min && v < st->tol.min ? "low," : "high,", tol);
        } else if (out_band && !m->long_called[i] && t - m->out_since[i] > st->allowance_s) {
            m->long_called[i] = true;
            emit(out, max, &n, LESSON_EVENT_SUSTAINED, LESSON_LEVEL_WARNING, t, i,
                 "%s: correct it now", series_word(st->measure));
        } else if (!out_band && !isnan(m->out_since[i])) {
            m->out_since[i] = NAN;
            if (active)
                emit(out, max, &n, LESSON_EVENT_BACK, LESSON_LEVEL_INFO, t, i, "%s in range",
                     series_word(st->measure));
        }
    }
    /* The gates: crossed between the last row and this one. */
    for (int g = 0; g < L->n_gates; g++) {
        const lesson_gate *gt = &L->gates[g];
        if (m->gate_done[g] || !(r->height_m <= gt->height_m)) continue;
        m->gate_done[g] = true;
        if (!(m->last_h > gt->height_m)) continue; /* started below it: never crossed */
        char bad[64] = "";
        size_t used = 0;
        for (int c = 0; c < gt->n_conditions; c++) {
            const lesson_condition *lc = &gt->conditions[c];
            const double v = series_of(m, lc->measure, r);
            if ((lc->tol.has_min && v < lc->tol.min) || (lc->tol.has_max && v > lc->tol.max)) {
                const int k = snprintf(bad + used, sizeof bad - used, "%s%s", used ? ", " : "",
                                       series_word(lc->measure));
                if (k > 0 && (size_t)k < sizeof bad - used) used += (size_t)k;
            }
        }
        if (used)
            emit(out, max, &n, LESSON_EVENT_GATE_OUTSIDE, LESSON_LEVEL_WARNING, t, g,
                 "%s: %s out: go around", gt->name, bad);
        else
            emit(out, max, &n, LESSON_EVENT_GATE_INSIDE, LESSON_LEVEL_INFO, t, g, "%s: continue",
                 gt->name);
    }
    /* The instructor's call for the power recovery. */
    if (L->has_recovery && !m->recover_called && !m->throttle_open &&
        ((L->recovery.by_height && r->height_m <= L->recovery.height_m) ||
         (!L->recovery.by_height && t >= L->recovery.after_s))) {
        m->recover_called = true;
        emit(out, max, &n, LESSON_EVENT_RECOVER, LESSON_LEVEL_WARNING, t, -1, "%s",
             L->ending == LESSON_END_HOVER ? "Power recovery: throttle up, to a hover"
                                           : "Power recovery: throttle up, climb away");
    }
    m->last_h = r->height_m;
    return n;
}
