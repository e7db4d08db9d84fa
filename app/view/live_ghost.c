/* live_ghost.c: the live ghost of a flight (see live_ghost.h). */
#include "app/view/live_ghost.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/output.h"
#include "app/view/flight_view.h"
#include "sim/model/units.h"

/* The gauge's age in 1 ms bins; the last bin takes all older. */
#define AGE_BINS 2000

struct live_ghost {
    const scenario *sc;
    planner *p;
    telemetry_file *sink;
    uint64_t seen_seq; /* the newest plan counted */
    bool last_unknown;
    live_ghost_point *rec; /* one per step after the failure, before the touchdown */
    int n_rec, cap_rec;
    double *es_t, *es_e; /* E*(t): one per solved plan */
    int n_es, cap_es;
    live_ghost_stats st;
    int age_hist[AGE_BINS], age_n;
};

static void stats_clear(live_ghost_stats *s)
{
    memset(s, 0, sizeof *s);
    s->e_star_first = s->e_star_first_time_s = NAN;
    s->e_star_at_first_input = s->e_star_first_input_time_s = NAN;
    s->e_star_min = s->e_star_max = s->e_star_last = s->lost_e_star = NAN;
    s->end_s = NAN;
}

/* The gauge's age (the shown plan's: now minus its state's time) at quantile q over the steps
 * with a solved plan: the upper edge of the bin where the count reaches q of all (s; NaN:
 * none). */
static double age_quantile(const live_ghost *g, double q)
{
    if (g->age_n == 0) return NAN;
    const double want = q * g->age_n;
    long sum = 0;
    for (int k = 0; k < AGE_BINS; k++) {
        sum += g->age_hist[k];
        if ((double)sum >= want) return 1e-3 * (k + 1);
    }
    return 1e-3 * AGE_BINS;
}

live_ghost *live_ghost_create(const scenario *sc, planner_mode mode, char *err, size_t err_size)
{
    live_ghost *g = calloc(1, sizeof *g);
    if (!g) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    g->sc = sc;
    planner_def d;
    planner_def_from_scenario(&d, sc);
    d.mode = mode;
    d.replan.ocp.intervals = LIVE_GHOST_INTERVALS;
    replan_def_gauge(&d.replan);
    g->p = planner_create(&d, err, err_size);
    if (!g->p) {
        free(g);
        return NULL;
    }
    stats_clear(&g->st);
    return g;
}

void live_ghost_destroy(live_ghost *g)
{
    if (!g) return;
    planner_destroy(g->p);
    free(g->rec);
    free(g->es_t);
    free(g->es_e);
    free(g);
}

void live_ghost_reset(live_ghost *g)
{
    planner_reset(g->p);
    g->seen_seq = 0;
    g->last_unknown = false;
    g->n_rec = g->n_es = 0;
    stats_clear(&g->st);
    memset(g->age_hist, 0, sizeof g->age_hist);
    g->age_n = 0;
}

void live_ghost_set_sink(live_ghost *g, telemetry_file *sink)
{
    g->sink = sink;
}

const live_ghost_stats *live_ghost_get_stats(const live_ghost *g)
{
    return &g->st;
}

int live_ghost_e_series(const live_ghost *g, const double **t_s, const double **e_star)
{
    *t_s = g->es_t;
    *e_star = g->es_e;
    return g->n_es;
}

/* The record's last point at or before t (the first one's before it), or NULL. */
static const live_ghost_point *record_at(const live_ghost *g, double t)
{
    if (g->n_rec == 0) return NULL;
    int lo = 0, hi = g->n_rec - 1;
    if (t <= g->rec[0].t_s) return &g->rec[0];
    while (hi > lo) { /* the last point with t_s <= t + 1e-9 */
        const int mid = (lo + hi + 1) / 2;
        if (g->rec[mid].t_s <= t + 1e-9)
            lo = mid;
        else
            hi = mid - 1;
    }
    return &g->rec[lo];
}

double live_ghost_x_at(const live_ghost *g, double t)
{
    const live_ghost_point *p = record_at(g, t);
    return p ? p->x_m : NAN;
}

/* The safe landing lost at the plan of state time t (its E* e, or lower bound). */
static void mark_lost(live_ghost *g, double e, double t, bool first_plan)
{
    live_ghost_stats *s = &g->st;
    s->lost = true;
    s->lost_at_first_plan = first_plan;
    s->lost_e_star = e;
    const live_ghost_point *p = record_at(g, t);
    if (p) {
        s->lost_at = *p;
        s->lost_at.t_s = t;
    } else {
        s->lost_at = (live_ghost_point){t, NAN, NAN, NAN, NAN, NAN};
    }
}

/* A new plan: its status and, solved, its E* into the statistics and E*(t). */
static void count_plan(live_ghost *g, const planner_plan *pl)
{
    live_ghost_stats *s = &g->st;
    s->plans++;
    s->iterations_total += pl->iterations;
    if (pl->iterations > s->iterations_max) s->iterations_max = pl->iterations;
    switch (pl->status) {
    case REPLAN_OK:
        s->ok++;
        break;
    case REPLAN_TOO_SHORT:
        s->too_short++;
        return;
    case REPLAN_FAILED:
        s->failed++;
        return;
    case REPLAN_KEPT: /* the last plan (no safe landing) stands: nothing new for E*(t) */
        s->kept++;
        return;
    case REPLAN_LOST: /* a lower bound: the loss, not E*(t) */
        s->lost_certified++;
        if (!s->lost) mark_lost(g, pl->e_star, pl->state_time_s, s->ok + s->lost_certified == 1);
        return;
    case REPLAN_BAD_STATE:
    default:
        s->bad_state++;
        return;
    }
    const double e = pl->e_star, t = pl->state_time_s;
    if (g->n_es == g->cap_es) { /* the series is for the figure: without memory, the
                                   statistics go on */
        const int cap = g->cap_es ? 2 * g->cap_es : 256;
        double *a = realloc(g->es_t, (size_t)cap * sizeof *a);
        if (a) g->es_t = a;
        double *b = a ? realloc(g->es_e, (size_t)cap * sizeof *b) : NULL;
        if (b) g->es_e = b;
        if (a && b) g->cap_es = cap;
    }
    if (g->n_es < g->cap_es) {
        g->es_t[g->n_es] = t;
        g->es_e[g->n_es++] = e;
    }
    if (!isfinite(s->e_star_first)) {
        s->e_star_first = e;
        s->e_star_first_time_s = t;
    }
    if (!isfinite(s->e_star_at_first_input) && t >= g->sc->pilot_delay_s - 1e-9) {
        s->e_star_at_first_input = e;
        s->e_star_first_input_time_s = t;
    }
    s->e_star_min = isfinite(s->e_star_min) ? fmin(s->e_star_min, e) : e;
    s->e_star_max = isfinite(s->e_star_max) ? fmax(s->e_star_max, e) : e;
    s->e_star_last = e;
    if (!s->lost && e > 1.0) mark_lost(g, e, t, s->ok + s->lost_certified == 1);
}

const planner_plan *live_ghost_latest(live_ghost *g, double t)
{
    return planner_latest(g->p, t);
}

int live_ghost_after_step(live_ghost *g, const session *s)
{
    const world_snapshot *sn = session_snapshot(s);
    if (!sn->engine_failed || session_get_summary(s)->touchdown.verdict != TOUCHDOWN_NONE) return 0;
    replan_state st;
    if (replan_state_from_snapshot(sn, g->sc->pilot_delay_s, &st)) return 0;
    if (g->n_rec == g->cap_rec) {
        const int cap = g->cap_rec ? 2 * g->cap_rec : 4096;
        live_ghost_point *r = realloc(g->rec, (size_t)cap * sizeof *r);
        if (!r) return -1;
        g->rec = r;
        g->cap_rec = cap;
    }
    g->rec[g->n_rec++] =
        (live_ghost_point){st.time_since_failure_s, sn->s.x_m,     sn->height_m, sn->s.u_mps,
                           sn->collective_rad,      sn->cyclic_rad};
    /* ASYNC too re-plans at the deterministic mode's instants (every replan_every_s of
     * flight), not at every step: the solver thread then idles between solves (a re-plan takes
     * some 30 ms) instead of taking a core from the window's drawing, and a plan's age is its
     * solve's latency plus a frame. */
    planner_offer(g->p, &st);
    /* The gauge this step shows, each new plan counted as the flight reaches it: unknown time
     * counts from the first plan on (before it the ghost is only being planned: the first
     * plan's latency). */
    const double t = st.time_since_failure_s;
    g->st.end_s = t;
    const planner_plan *pl = planner_latest(g->p, t);
    if (pl->seq > g->seen_seq) {
        g->seen_seq = pl->seq;
        count_plan(g, pl);
    }
    render_gauge_state gs;
    double e;
    bool failed;
    flight_view_gauge_from_plan(pl, true, &gs, &e, &failed);
    const bool unknown = gs == RENDER_GAUGE_UNKNOWN;
    if (pl->has_trajectory && pl->status != REPLAN_TOO_SHORT) {
        /* As bench/planner counts it: a too-short state keeps the last plan, which ages. */
        const int k = (int)fmin(1e3 * fmax(pl->age_s, 0.0), AGE_BINS - 1);
        g->age_hist[k]++;
        g->age_n++;
    }
    if (pl->seq && unknown) {
        live_ghost_stats *ks = &g->st;
        ks->unknown_s += g->sc->physics_step_s;
        if (!g->last_unknown) {
            ks->unknown_spans++;
            if (ks->n_unknown < LIVE_GHOST_SPANS_MAX) ks->unknown_from_s[ks->n_unknown++] = t;
        }
        if (ks->unknown_spans == ks->n_unknown) ks->unknown_to_s[ks->n_unknown - 1] = t;
    }
    g->last_unknown = pl->seq && unknown;
    return 0;
}

void live_ghost_telemetry_gauge(const planner_plan *pl, bool engine_failed, telemetry_gauge *out)
{
    render_gauge_state gs;
    double e;
    bool failed;
    flight_view_gauge_from_plan(pl, engine_failed, &gs, &e, &failed);
    const bool any = engine_failed && pl && pl->seq;
    out->e_star = e;
    out->plan_age_s = any && pl->has_trajectory ? pl->age_s : NAN;
    out->plan_status = any ? replan_status_name(pl->status) : "none";
    out->plan_iterations = any ? pl->iterations : 0;
}

void live_ghost_row(void *ctx, const telemetry_row *r)
{
    live_ghost *g = ctx;
    if (!g->sink) return;
    const bool failed = r->engine_failed != 0.0;
    const planner_plan *pl = failed ? live_ghost_latest(g, r->time_since_failure_s) : NULL;
    telemetry_gauge tg;
    live_ghost_telemetry_gauge(pl, failed, &tg);
    telemetry_file_row_gauge(g->sink, r, &tg);
}

json_t *live_ghost_lost_json(const live_ghost_stats *st, const heli_params *heli)
{
    if (!st->lost) return json_null();
    const live_ghost_point *p = &st->lost_at;
    json_t *o = json_object();
    json_object_set_new(o, "time_since_failure_s", output_real(p->t_s));
    json_object_set_new(o, "at_first_plan", json_boolean(st->lost_at_first_plan));
    json_object_set_new(o, "e_star", output_real(st->lost_e_star));
    json_object_set_new(o, "height_m", output_real(p->height_m));
    json_object_set_new(o, "height_ft", output_real(units_ft(p->height_m)));
    json_object_set_new(o, "speed_mps", output_real(p->u_mps));
    json_object_set_new(o, "speed_kt", output_real(units_kt(p->u_mps)));
    json_object_set_new(o, "collective_deg", output_real(units_deg(p->collective_rad)));
    json_object_set_new(o, "collective_position",
                        output_real(heli_collective_position(heli, p->collective_rad)));
    json_object_set_new(o, "cyclic_deg", output_real(units_deg(p->cyclic_rad)));
    json_object_set_new(o, "cyclic_position",
                        output_real(heli_cyclic_position(heli, p->cyclic_rad)));
    return o;
}

void live_ghost_summary_add(const live_ghost *g, json_t *o)
{
    const live_ghost_stats *s = &g->st;
    const planner_def *d = planner_get_def(g->p);
    json_object_set_new(o, "live_ghost", json_true());
    json_object_set_new(o, "live_ghost_mode",
                        json_string(d->mode == PLANNER_DETERMINISTIC ? "deterministic" : "async"));
    json_object_set_new(o, "live_ghost_plans", json_integer(s->plans));
    json_object_set_new(o, "live_ghost_plans_ok", json_integer(s->ok));
    json_object_set_new(o, "live_ghost_plans_too_short", json_integer(s->too_short));
    json_object_set_new(o, "live_ghost_plans_failed", json_integer(s->failed));
    json_object_set_new(o, "live_ghost_plans_bad_state", json_integer(s->bad_state));
    json_object_set_new(o, "live_ghost_plans_lost", json_integer(s->lost_certified));
    json_object_set_new(o, "live_ghost_plans_kept", json_integer(s->kept));
    json_object_set_new(o, "live_ghost_iterations_per_plan",
                        output_real(s->plans ? (double)s->iterations_total / s->plans : NAN));
    json_object_set_new(o, "live_ghost_iterations_max", json_integer(s->iterations_max));
    json_object_set_new(o, "live_ghost_unknown_s", output_real(s->unknown_s));
    json_object_set_new(o, "live_ghost_unknown_spans", json_integer(s->unknown_spans));
    json_t *spans = json_array();
    for (int i = 0; i < s->n_unknown; i++) {
        json_t *p = json_array();
        json_array_append_new(p, output_real(s->unknown_from_s[i]));
        json_array_append_new(p, output_real(s->unknown_to_s[i]));
        json_array_append_new(spans, p);
    }
    json_object_set_new(o, "live_ghost_unknown_spans_s", spans);
    json_object_set_new(o, "live_ghost_age_p50_s", output_real(age_quantile(g, 0.5)));
    json_object_set_new(o, "live_ghost_age_p99_s", output_real(age_quantile(g, 0.99)));
    json_object_set_new(o, "e_star_first", output_real(s->e_star_first));
    json_object_set_new(o, "e_star_first_time_since_failure_s",
                        output_real(s->e_star_first_time_s));
    json_object_set_new(o, "e_star_at_first_input", output_real(s->e_star_at_first_input));
    json_object_set_new(o, "e_star_first_input_time_since_failure_s",
                        output_real(s->e_star_first_input_time_s));
    json_object_set_new(o, "e_star_min", output_real(s->e_star_min));
    json_object_set_new(o, "e_star_max", output_real(s->e_star_max));
    json_object_set_new(o, "e_star_last", output_real(s->e_star_last));
    json_object_set_new(o, "safe_landing_lost", live_ghost_lost_json(s, &g->sc->heli));
    char words[400];
    live_ghost_lost_words(s, words, sizeof words);
    json_object_set_new(o, "safe_landing_words", json_string(words));
}

/* " (27 of 59 plans failed)" or "" when none did. */
static void failed_text(const live_ghost_stats *st, char *out, size_t size)
{
    const int failed = st->failed + st->bad_state;
    if (failed)
        snprintf(out, size, " (%d of %d plans failed)", failed, st->plans);
    else
        out[0] = '\0';
}

/* "unknown for 2.57 s, from 5.4 s to the end of the flight at 7.9 s after the failure" (the
 * last span; how many there were when more than one). */
static void unknown_text(const live_ghost_stats *st, char *out, size_t size)
{
    if (st->n_unknown == 0) {
        snprintf(out, size, "unknown for %.2f s", st->unknown_s);
        return;
    }
    const int k = st->n_unknown - 1;
    const double from = st->unknown_from_s[k], to = st->unknown_to_s[k];
    const bool to_end = isfinite(st->end_s) && to >= st->end_s - 1e-9;
    char where[160];
    if (to_end)
        snprintf(where, sizeof where, "from %.1f s to the end of the flight at %.1f s", from, to);
    else
        snprintf(where, sizeof where, "from %.1f s to %.1f s", from, to);
    if (st->unknown_spans > 1)
        snprintf(out, size, "unknown for %.2f s in %d spans, the last %s after the failure",
                 st->unknown_s, st->unknown_spans, where);
    else
        snprintf(out, size, "unknown for %.2f s, %s after the failure", st->unknown_s, where);
}

void live_ghost_lost_words(const live_ghost_stats *st, char *out, size_t out_size)
{
    const live_ghost_point *p = &st->lost_at;
    const int failed = st->failed + st->bad_state;
    char fails[80], unknown[240];
    failed_text(st, fails, sizeof fails);
    unknown_text(st, unknown, sizeof unknown);
    if (st->plans == 0) {
        snprintf(out, out_size, "%s", "");
    } else if (st->ok + st->lost_certified == 0) { /* no plan solved, nor answered lost */
        snprintf(out, out_size,
                 "no re-plan was solved (%d of %d failed): whether a safe landing existed is "
                 "unknown",
                 failed, st->plans);
    } else if (st->lost && st->lost_at_first_plan) {
        snprintf(out, out_size, "no safe landing from the failure on (E* %.2f)", st->lost_e_star);
    } else if (st->lost) {
        /* An unknown span before the loss: it may have been lost there already. */
        const bool before = st->n_unknown > 0 && st->unknown_from_s[0] < p->t_s - 1e-9;
        char at[200];
        snprintf(at, sizeof at,
                 "%.1f s after the failure, at %.0f ft and %.0f kt (collective %.1f deg, cyclic "
                 "%.1f deg)",
                 p->t_s, units_ft(p->height_m), units_kt(p->u_mps), units_deg(p->collective_rad),
                 units_deg(p->cyclic_rad));
        if (before)
            snprintf(out, out_size,
                     "safe landing lost by %s; the gauge was unknown from %.1f s to %.1f s "
                     "before that%s, and it may have been lost there",
                     at, st->unknown_from_s[0], st->unknown_to_s[0], fails);
        else
            snprintf(out, out_size, "safe landing lost %s", at);
    } else if (st->unknown_s > 0.0) {
        snprintf(out, out_size,
                 "a safe landing existed wherever the gauge was known (E* at most %.2f), but it "
                 "was %s%s",
                 st->e_star_max, unknown, fails);
    } else if (failed) {
        snprintf(out, out_size,
                 "a safe landing existed at every solved re-plan (E* at most %.2f), but %d of %d "
                 "re-plans failed",
                 st->e_star_max, failed, st->plans);
    } else {
        snprintf(out, out_size, "a safe landing existed throughout (E* at most %.2f)",
                 st->e_star_max);
    }
}
