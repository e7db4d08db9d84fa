/* flare_debrief.c: flights against the optimum, JSON and words (see flare_debrief.h). */
#include "app/debrief/flare_debrief_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/output.h"
#include "sim/model/units.h"

flare_debrief *flare_debrief_create(const scenario *sc, const trajectory *optimal,
                                    double optimal_height_at_failure_m, char *msg, size_t msg_size)
{
    flare_debrief *d = calloc(1, sizeof *d);
    if (!d) {
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    d->sc = sc;
    flare_rules_default(&d->rules);
    if (!optimal) return d;
    if (flare_history_from_trajectory(&d->optimal_history, optimal, optimal_height_at_failure_m,
                                      msg, msg_size) ||
        flare_measure(&d->optimal_history, &sc->heli, &d->rules, &d->optimal, msg, msg_size)) {
        flare_debrief_destroy(d);
        return NULL;
    }
    d->have_optimal = true;
    return d;
}

void flare_debrief_destroy(flare_debrief *d)
{
    if (!d) return;
    for (int i = 0; i < d->n_flights; i++) flare_history_free(&d->flights[i].history);
    flare_history_free(&d->optimal_history);
    free(d);
}

int flare_debrief_count(const flare_debrief *d)
{
    return d->n_flights;
}

const char *flare_debrief_label(const flare_debrief *d, int i)
{
    return i >= 0 && i < d->n_flights ? d->flights[i].label : "";
}

const char *flare_debrief_words(const flare_debrief *d, int i)
{
    return i >= 0 && i < d->n_flights ? d->flights[i].words : "";
}

int flare_debrief_add(flare_debrief *d, const char *label, const telemetry_row *rows, int n_rows,
                      const session_summary *summary, char *msg, size_t msg_size)
{
    if (d->n_flights >= FLARE_DEBRIEF_FLIGHTS_MAX) {
        snprintf(msg, msg_size, "a debrief compares at most %d flights", FLARE_DEBRIEF_FLIGHTS_MAX);
        return -1;
    }
    flare_flight *f = &d->flights[d->n_flights];
    memset(f, 0, sizeof *f);
    snprintf(f->label, sizeof f->label, "%s", label ? label : "pilot");
    /* The first gear contact (a stop out of the envelope in flight is a crash without one). */
    const touchdown_result *td = &summary->touchdown;
    const bool touched = td->verdict != TOUCHDOWN_NONE && summary->failure_time_s >= 0 &&
                         td->t_s > summary->failure_time_s;
    const double end_s = touched ? td->t_s - summary->failure_time_s : NAN;
    if (flare_history_from_rows(&f->history, rows, n_rows, end_s, touched, msg, msg_size))
        return -1;
    if (flare_measure(&f->history, &d->sc->heli, &d->rules, &f->figures, msg, msg_size)) {
        flare_history_free(&f->history);
        return -1;
    }
    /* The session graded the touchdown at the contact step itself: its figures are the
     * flight's (the history's last sample interpolates the rows). */
    f->figures.graded = *td;
    if (touched) {
        f->figures.touchdown.u_mps = td->u_mps;
        f->figures.touchdown.w_mps = td->w_mps;
        f->figures.touchdown.pitch_rad = td->pitch_rad;
        f->figures.touchdown.rotor_rad_s = td->omega_rad_s;
    } else {
        f->figures.graded.ellipse = NAN; /* no touchdown figures, the verdict and reason stay */
    }
    flare_words(&f->figures, d->have_optimal ? &d->optimal : NULL, &d->sc->heli, f->words,
                sizeof f->words);
    d->n_flights++;
    return 0;
}

/* ---- JSON ---------------------------------------------------------------------------------- */

/* A number rounded to decimals places (reports are read, not re-computed), or null. */
static json_t *num(double x, int decimals)
{
    if (!isfinite(x)) return json_null();
    const double k = pow(10.0, decimals);
    return output_real(round(x * k) / k);
}

static double fps(double mps)
{
    return mps / UNITS_MPS_PER_FPS;
}

static void set(json_t *o, const char *key, json_t *v)
{
    json_object_set_new(o, key, v);
}

json_t *flare_figures_json(const flare_figures *f, const heli_params *p)
{
    json_t *o = json_object();
    if (!o) return NULL;
    const double om0 = p->rotor_speed_rad_s;
    const touchdown_result *g = &f->graded;
    const bool touched = g->verdict != TOUCHDOWN_NONE && isfinite(g->ellipse);
    const flare_point *td = &f->touchdown, *cs = &f->collective_start, *ps = &f->cyclic_start;
    set(o, "verdict", json_string(touchdown_verdict_name(g->verdict)));
    set(o, "reason", json_string(g->reason));
    set(o, "touchdown_ellipse", num(touched ? g->ellipse : NAN, 3));
    set(o, "touchdown_sink_rate_fps", num(touched ? fps(td->w_mps) : NAN, 2));
    set(o, "touchdown_airspeed_kt", num(touched ? units_kt(td->u_mps) : NAN, 1));
    set(o, "touchdown_pitch_deg", num(touched ? units_deg(td->pitch_rad) : NAN, 1));
    set(o, "touchdown_rotor_percent", num(touched ? 100.0 * td->rotor_rad_s / om0 : NAN, 1));
    set(o, "touchdown_time_since_failure_s", num(touched ? td->t_s : NAN, 2));
    set(o, "end_time_since_failure_s", num(td->t_s, 2));

    set(o, "collective_flare", json_boolean(f->collective_found));
    set(o, "collective_flare_start_height_ft", num(units_ft(cs->height_m), 1));
    set(o, "collective_flare_start_before_touchdown_s", num(cs->before_touchdown_s, 2));
    set(o, "collective_flare_start_time_since_failure_s", num(cs->t_s, 2));
    set(o, "collective_flare_start_airspeed_kt", num(units_kt(cs->u_mps), 1));
    set(o, "collective_flare_start_sink_rate_fps", num(fps(cs->w_mps), 1));
    set(o, "collective_flare_start_rotor_percent", num(100.0 * cs->rotor_rad_s / om0, 1));
    set(o, "collective_flare_start_rotor_rpm", num(units_rpm(cs->rotor_rad_s), 1));
    set(o, "collective_flare_start_deg", num(units_deg(cs->collective_rad), 2));
    set(o, "collective_peak_deg", num(units_deg(f->collective_peak_rad), 2));
    set(o, "collective_peak_height_ft", num(units_ft(f->collective_peak_height_m), 1));
    set(o, "collective_max_rate_deg_s", num(units_deg(f->collective_max_rate_rad_s), 1));
    set(o, "collective_at_touchdown_deg", num(units_deg(f->collective_touchdown_rad), 2));
    set(o, "collective_reserve_deg", num(units_deg(f->collective_reserve_rad), 2));

    set(o, "cyclic_flare", json_boolean(f->cyclic_found));
    set(o, "cyclic_flare_start_height_ft", num(units_ft(ps->height_m), 1));
    set(o, "cyclic_flare_start_before_touchdown_s", num(ps->before_touchdown_s, 2));
    set(o, "cyclic_flare_start_pitch_deg", num(units_deg(ps->pitch_rad), 1));
    set(o, "peak_pitch_deg", num(units_deg(f->pitch_peak_rad), 1));
    set(o, "peak_pitch_height_ft", num(units_ft(f->pitch_peak_height_m), 1));

    const double e0 = f->rotor_energy_start_j;
    set(o, "rotor_energy_at_flare_start_kj", num(e0 / 1e3, 1));
    set(o, "rotor_energy_at_touchdown_kj", num(f->rotor_energy_touchdown_j / 1e3, 1));
    set(o, "rotor_energy_spent_kj", num(f->rotor_energy_spent_j / 1e3, 1));
    set(o, "rotor_energy_spent_percent", num(100.0 * f->rotor_energy_spent_j / e0, 1));
    set(o, "rotor_energy_usable_kj", num(f->rotor_energy_usable_j / 1e3, 1));
    set(o, "rotor_energy_spent_of_usable_percent",
        num(100.0 * f->rotor_energy_spent_j / f->rotor_energy_usable_j, 1));
    return o;
}

/* pilot minus optimal for every number both have. */
static json_t *difference_json(const json_t *pj, const json_t *oj)
{
    json_t *o = json_object();
    if (!o) return NULL;
    const char *key;
    json_t *pv;
    json_object_foreach((json_t *)pj, key, pv)
    {
        const json_t *ov = json_object_get(oj, key);
        if (!json_is_number(pv) || !json_is_number(ov)) continue;
        const double dv = json_number_value(pv) - json_number_value(ov);
        set(o, key, output_real(round(dv * 1e3) / 1e3));
    }
    return o;
}

json_t *flare_debrief_flight_json(const flare_debrief *d, int i)
{
    const flare_flight *f = &d->flights[i];
    json_t *o = json_object();
    if (!o) return NULL;
    set(o, "label", json_string(f->label));
    json_t *pj = flare_figures_json(&f->figures, &d->sc->heli);
    json_t *oj = d->have_optimal ? flare_figures_json(&d->optimal, &d->sc->heli) : json_null();
    json_t *dj = d->have_optimal && pj && oj ? difference_json(pj, oj) : json_null();
    if (dj && json_is_object(dj)) set(dj, "words", json_string(f->words));
    set(o, "pilot", pj ? pj : json_null());
    set(o, "optimal", oj ? oj : json_null());
    set(o, "difference", dj ? dj : json_null());
    set(o, "words", json_string(f->words));
    return o;
}

/* ---- Words ---------------------------------------------------------------------------------- */

/* Differences smaller than these read "the same": below what an instructor reads off a time
 * history or a pilot off a radar altimeter in a flare (docs/debrief.md). */
#define WORDS_SAME_HEIGHT_FT 2.0
#define WORDS_SAME_TIME_S    0.1

typedef struct wbuf {
    char *p;
    size_t size, n;
} wbuf;

static void put(wbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(wbuf *b, const char *fmt, ...)
{
    if (b->n >= b->size) return;
    va_list ap;
    va_start(ap, fmt);
    const int k = vsnprintf(b->p + b->n, b->size - b->n, fmt, ap);
    va_end(ap);
    if (k > 0) b->n += (size_t)k;
    if (b->n >= b->size) b->n = b->size - 1;
}

/* "6 ft higher and 0.3 s earlier", "at the same height and 0.3 s later", ... */
static void put_timing(wbuf *b, double dh_ft, double dt_s)
{
    const bool same_h = fabs(dh_ft) < WORDS_SAME_HEIGHT_FT, same_t = fabs(dt_s) < WORDS_SAME_TIME_S;
    if (same_h && same_t) {
        put(b, "at the same height and time as");
        return;
    }
    if (same_h)
        put(b, "at the same height but");
    else
        put(b, "%.0f ft %s and", fabs(dh_ft), dh_ft > 0 ? "higher" : "lower");
    if (same_t)
        put(b, " at the same time before the touchdown as");
    else
        put(b, " %.1f s %s than", fabs(dt_s), dt_s > 0 ? "earlier" : "later");
}

static void put_touchdown(wbuf *b, const flare_figures *f)
{
    const touchdown_result *g = &f->graded;
    if (g->verdict == TOUCHDOWN_NONE || !isfinite(g->ellipse)) {
        put(b, "no touchdown (%s)", g->verdict == TOUCHDOWN_NONE ? "none" : g->reason);
        return;
    }
    put(b, "%.1f ft/s and %.0f kt (E %.2f, %s)", fps(f->touchdown.w_mps),
        units_kt(f->touchdown.u_mps), g->ellipse, touchdown_verdict_name(g->verdict));
}

void flare_words(const flare_figures *p, const flare_figures *o, const heli_params *hp, char *buf,
                 size_t size)
{
    wbuf b = {buf, size, 0};
    if (size) buf[0] = '\0';
    const double om0 = hp->rotor_speed_rad_s;
    const flare_point *pc = &p->collective_start;
    const bool oc = o && o->collective_found;
    /* The collective flare's start. */
    if (p->collective_found) {
        if (oc) {
            put(&b, "Collective flare started ");
            put_timing(&b, units_ft(pc->height_m - o->collective_start.height_m),
                       pc->before_touchdown_s - o->collective_start.before_touchdown_s);
            put(&b,
                " the optimum's: %.0f ft and %.1f s before the touchdown, at %.0f kt sinking "
                "%.0f ft/s, against %.0f ft and %.1f s, at %.0f kt sinking %.0f ft/s. ",
                units_ft(pc->height_m), pc->before_touchdown_s, units_kt(pc->u_mps), fps(pc->w_mps),
                units_ft(o->collective_start.height_m), o->collective_start.before_touchdown_s,
                units_kt(o->collective_start.u_mps), fps(o->collective_start.w_mps));
        } else {
            put(&b,
                "Collective flare started at %.0f ft, %.1f s before the touchdown, at %.0f kt "
                "sinking %.0f ft/s%s. ",
                units_ft(pc->height_m), pc->before_touchdown_s, units_kt(pc->u_mps), fps(pc->w_mps),
                o ? "; the optimum makes none" : "");
        }
        put(&b, "It rose to %.1f\u00b0 at up to %.0f\u00b0/s", units_deg(p->collective_peak_rad),
            units_deg(p->collective_max_rate_rad_s));
        if (oc)
            put(&b, " against %.1f\u00b0 at up to %.0f\u00b0/s", units_deg(o->collective_peak_rad),
                units_deg(o->collective_max_rate_rad_s));
        put(&b, " and left %.1f\u00b0 of collective at the touchdown",
            units_deg(p->collective_reserve_rad));
        if (o) put(&b, " against %.1f\u00b0", units_deg(o->collective_reserve_rad));
        put(&b, ". The rotor entered it at %.0f %%", 100.0 * pc->rotor_rad_s / om0);
        if (oc) put(&b, " against %.0f %%", 100.0 * o->collective_start.rotor_rad_s / om0);
        put(&b, "; it spent %.0f kJ, %.0f %% of what it could above the %.0f %% touchdown minimum",
            p->rotor_energy_spent_j / 1e3,
            100.0 * p->rotor_energy_spent_j / p->rotor_energy_usable_j,
            100.0 * hp->touchdown_rotor_min_ratio);
        if (oc)
            put(&b, ", against %.0f kJ and %.0f %%", o->rotor_energy_spent_j / 1e3,
                100.0 * o->rotor_energy_spent_j / o->rotor_energy_usable_j);
        put(&b, ". ");
    } else if (oc) {
        put(&b,
            "No collective flare: the optimum's starts at %.0f ft, %.1f s before the touchdown, "
            "and rises to %.1f\u00b0. ",
            units_ft(o->collective_start.height_m), o->collective_start.before_touchdown_s,
            units_deg(o->collective_peak_rad));
    } else {
        put(&b, "No collective flare%s. ", o ? ", nor in the optimum" : "");
    }
    /* The cyclic flare. */
    const flare_point *pp = &p->cyclic_start;
    const bool ocyc = o && o->cyclic_found;
    if (p->cyclic_found) {
        put(&b, "Cyclic flare started at %.0f ft, %.1f s before the touchdown",
            units_ft(pp->height_m), pp->before_touchdown_s);
        if (ocyc)
            put(&b, ", against %.0f ft and %.1f s", units_ft(o->cyclic_start.height_m),
                o->cyclic_start.before_touchdown_s);
        put(&b, "; peak pitch %.0f\u00b0 at %.0f ft", units_deg(p->pitch_peak_rad),
            units_ft(p->pitch_peak_height_m));
        if (ocyc)
            put(&b, " against %.0f\u00b0 at %.0f ft", units_deg(o->pitch_peak_rad),
                units_ft(o->pitch_peak_height_m));
        put(&b, ". ");
    } else if (ocyc) {
        put(&b, "No cyclic flare: the optimum's starts at %.0f ft and pitches to %.0f\u00b0. ",
            units_ft(o->cyclic_start.height_m), units_deg(o->pitch_peak_rad));
    } else {
        put(&b, "No cyclic flare%s. ", o ? ", nor in the optimum" : "");
    }
    /* The touchdown, or why there was none. */
    const touchdown_result *g = &p->graded;
    if (g->verdict != TOUCHDOWN_NONE && isfinite(g->ellipse)) {
        put(&b, "Touchdown ");
        put_touchdown(&b, p);
        if (o) {
            put(&b, " against ");
            put_touchdown(&b, o);
        }
    } else {
        if (g->verdict == TOUCHDOWN_NONE)
            put(&b, "The flight ended before it reached the ground");
        else
            put(&b, "No touchdown to grade: %s", g->reason);
        if (o) {
            put(&b, "; the optimum's touchdown: ");
            put_touchdown(&b, o);
        }
    }
    put(&b, ".");
}
