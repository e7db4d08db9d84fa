/* measures.c: the lessons' measures (see measures.h and docs/lessons.md). */
#include "app/debrief/measures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/debrief/flare.h"
#include "sim/model/units.h"

#define P(ph) (1u << (ph))

/* ---- The flight ------------------------------------------------------------------------------ */

struct measure_flight {
    heli_params p;
    session_summary sum;
    measure_context ctx;
    flare_history full; /* the failure to the end */
    flare_rules rules;
    flare_figures flare; /* up to the end of the autorotation */
    bool has_optimum;
    flare_figures optimum;
    measure_ending ending;
    /* Times since the failure (NaN: none). */
    double t_end, t_auto, t_touchdown, t_throttle, t_rejoin, t_entry, t_entry_end, t_flare, t_level;
    double h_level;
    double t_hover, t_recovered; /* the steady hover's (or climb's) start; NaN */
};

/* The sample at or before t (clamped). */
static int sample_at(const flare_history *h, double t)
{
    int k = (int)floor(t / FLARE_SAMPLE_S + 1e-9);
    if (k < 0) k = 0;
    if (k > h->n - 1) k = h->n - 1;
    return k;
}

/* y at time t, linear between samples. */
static double value_at(const flare_history *h, const double *y, double t)
{
    const int k = sample_at(h, t);
    if (k >= h->n - 1) return y[h->n - 1];
    const double f = (t - h->t_s[k]) / (h->t_s[k + 1] - h->t_s[k]);
    return y[k] + fmin(fmax(f, 0.0), 1.0) * (y[k + 1] - y[k]);
}

/* The entry delay: the first time the collective is MEASURE_ENTRY_DROP_RAD below its value at
 * the failure, before t_max (NaN: never). */
static double entry_delay(const flare_history *h, double t_max)
{
    const double c0 = h->collective_rad[0];
    for (int k = 1; k < h->n && h->t_s[k] <= t_max + 1e-9; k++)
        if (h->collective_rad[k] <= c0 - MEASURE_ENTRY_DROP_RAD + 1e-12) {
            /* Between the samples where it crossed. */
            const double a = h->collective_rad[k - 1], b = h->collective_rad[k];
            const double target = c0 - MEASURE_ENTRY_DROP_RAD;
            const double f = a > b ? (a - target) / (a - b) : 1.0;
            return h->t_s[k - 1] + fmin(fmax(f, 0.0), 1.0) * (h->t_s[k] - h->t_s[k - 1]);
        }
    return NAN;
}

static double fmin_nan(double a, double b)
{
    if (isnan(a)) return b;
    if (isnan(b)) return a;
    return fmin(a, b);
}

measure_flight *measure_flight_create(const telemetry_row *rows, int n_rows,
                                      const session_summary *sum, const heli_params *p,
                                      const measure_context *ctx, char *msg, size_t msg_size)
{
    measure_flight *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    f->p = *p;
    f->sum = *sum;
    f->ctx = *ctx;
    f->ctx.optimum = NULL; /* read here only */
    flare_rules_default(&f->rules);
    const bool touched = sum->touchdown.verdict != TOUCHDOWN_NONE && !sum->out_of_envelope &&
                         sum->failure_time_s >= 0.0;
    if (flare_history_from_rows(&f->full, rows, n_rows, NAN, false, msg, msg_size)) {
        free(f);
        return NULL;
    }
    const flare_history *h = &f->full;
    f->t_end = h->t_s[h->n - 1];
    f->t_touchdown = touched ? sum->touchdown.t_s - sum->failure_time_s : NAN;
    /* The throttle opened after it was closed (a real failure leaves it open throughout). */
    f->t_throttle = NAN;
    bool closed = false;
    for (int k = 0; k < h->n; k++) {
        closed = closed || h->throttle[k] < MEASURE_THROTTLE_OPEN;
        if (closed && h->throttle[k] >= MEASURE_THROTTLE_OPEN) {
            f->t_throttle = h->t_s[k];
            break;
        }
    }
    /* The autorotation ends at the touchdown, or where the engine drives the rotor again (its
     * torque back after the throttle opened), whichever is first. */
    f->t_rejoin = NAN;
    for (int k = 0; !isnan(f->t_throttle) && k < h->n; k++)
        if (h->t_s[k] >= f->t_throttle && h->engine_torque_n_m[k] > 0.0) {
            f->t_rejoin = h->t_s[k];
            break;
        }
    f->t_auto = fmin_nan(fmin_nan(f->t_touchdown, f->t_rejoin), f->t_end);
    if (sum->power_recovered)
        f->ending = sum->recovery_hover ? MEASURE_END_HOVER : MEASURE_END_CLIMB;
    else if (touched)
        f->ending = MEASURE_END_TOUCHDOWN;
    else
        f->ending = MEASURE_END_NONE;
    f->t_hover = sum->power_recovered ? sum->recovery_start_s - sum->failure_time_s : NAN;

    /* The flare, up to the end of the autorotation (the touchdown graded as the session did). */
    flare_history autor;
    const bool auto_touched = touched && !(f->t_rejoin < f->t_touchdown);
    if (f->t_auto > 0.0 &&
        !flare_history_from_rows(&autor, rows, n_rows, f->t_auto, auto_touched, msg, msg_size)) {
        if (flare_measure(&autor, p, &f->rules, &f->flare, msg, msg_size)) {
            flare_history_free(&autor);
            measure_flight_destroy(f);
            return NULL;
        }
        flare_history_free(&autor);
    } else {
        memset(&f->flare, 0, sizeof f->flare);
    }
    /* The optimum's flare and touchdown, measured the same way. */
    if (ctx->optimum) {
        flare_history oh;
        if (!flare_history_from_trajectory(&oh, ctx->optimum, ctx->optimum_height_at_failure_m, msg,
                                           msg_size)) {
            f->has_optimum = flare_measure(&oh, p, &f->rules, &f->optimum, msg, msg_size) == 0;
            flare_history_free(&oh);
        }
    }

    /* The phases. */
    f->t_entry = entry_delay(h, f->t_auto);
    f->t_entry_end =
        fmin(isnan(f->t_entry) ? MEASURE_ENTRY_NONE_S : f->t_entry + MEASURE_ENTRY_ESTABLISH_S,
             f->t_auto);
    f->t_flare = NAN;
    if (ctx->no_flare) f->flare.cyclic_found = f->flare.collective_found = false;
    if (f->flare.cyclic_found) f->t_flare = f->flare.cyclic_start.t_s;
    if (f->flare.collective_found) f->t_flare = fmin_nan(f->t_flare, f->flare.collective_start.t_s);
    /* The level-off: after the cyclic flare's peak, where the attitude has come half-way down
     * to where it ends the autorotation. */
    f->t_level = f->h_level = NAN;
    if (f->flare.cyclic_found) {
        const double peak = f->flare.pitch_peak_rad;
        const double end = value_at(h, h->pitch_rad, f->t_auto);
        const double half = peak - 0.5 * (peak - end);
        for (int k = sample_at(h, f->flare.pitch_peak_t_s); k < h->n && h->t_s[k] <= f->t_auto; k++)
            if (h->pitch_rad[k] <= half) {
                f->t_level = h->t_s[k];
                f->h_level = h->height_m[k];
                break;
            }
    }
    return f;
}

void measure_flight_destroy(measure_flight *f)
{
    if (!f) return;
    flare_history_free(&f->full);
    free(f);
}

measure_ending measure_flight_ending(const measure_flight *f)
{
    return f->ending;
}

bool measure_throttle_opened(const measure_flight *f, double *t_s)
{
    if (isnan(f->t_throttle)) return false;
    *t_s = f->t_throttle;
    return true;
}

bool measure_phase_span(const measure_flight *f, measure_phase ph, double *t0, double *t1)
{
    double a = NAN, b = NAN;
    switch (ph) {
    case MEASURE_PHASE_ENTRY:
        a = 0.0, b = f->t_entry_end;
        break;
    case MEASURE_PHASE_GLIDE:
        a = f->t_entry_end, b = fmin_nan(f->t_flare, f->t_auto);
        break;
    case MEASURE_PHASE_FLARE:
        a = f->t_flare, b = f->t_auto;
        break;
    case MEASURE_PHASE_AUTOROTATION:
        a = 0.0, b = f->t_auto;
        break;
    case MEASURE_PHASE_RECOVERY:
        a = f->t_throttle, b = f->t_end;
        break;
    case MEASURE_PHASE_FLIGHT:
        a = 0.0, b = f->t_end;
        break;
    case MEASURE_PHASE_TOUCHDOWN:
        a = b = f->t_touchdown;
        break;
    case MEASURE_PHASE_GATE:
    default:
        return false;
    }
    if (!(b >= a)) return false;
    if (ph != MEASURE_PHASE_TOUCHDOWN && !(b > a)) return false;
    *t0 = a;
    *t1 = b;
    return true;
}

/* A series' signal at sample k, SI. */
static double series_value(const measure_flight *f, measure_id m, int k)
{
    const flare_history *h = &f->full;
    switch (m) {
    case MEASURE_ROTOR:
        return h->rotor_rad_s[k] / f->p.rotor_speed_rad_s;
    case MEASURE_AIRSPEED:
        return h->u_mps[k];
    case MEASURE_DESCENT_RATE:
    default:
        return h->w_mps[k];
    }
}

static void unknown(measure_value *out, const char *why)
{
    out->known = false;
    out->value = NAN;
    snprintf(out->why, sizeof out->why, "%s", why);
}

/* The series over [t0, t1]: extremes, mean, excursions outside band. */
static void eval_series(const measure_flight *f, measure_id m, double t0, double t1,
                        const measure_band *band, measure_value *out)
{
    const flare_history *h = &f->full;
    const measure_band open = {-HUGE_VAL, HUGE_VAL};
    if (!band) band = &open;
    double mn = HUGE_VAL, mx = -HUGE_VAL, sum = 0.0, run = 0.0;
    int n = 0;
    out->longest_s = out->total_s = 0.0;
    out->excursions = 0;
    for (int k = sample_at(h, t0); k < h->n && h->t_s[k] <= t1 + 1e-9; k++) {
        if (h->t_s[k] < t0 - 1e-9) continue;
        const double v = series_value(f, m, k);
        mn = fmin(mn, v);
        mx = fmax(mx, v);
        sum += v;
        n++;
        /* Each sample outside stands for its FLARE_SAMPLE_S. */
        if (v < band->lo || v > band->hi) {
            if (run == 0.0) out->excursions++;
            run += FLARE_SAMPLE_S;
            out->total_s += FLARE_SAMPLE_S;
            out->longest_s = fmax(out->longest_s, run);
        } else {
            run = 0.0;
        }
    }
    if (n == 0) {
        unknown(out, "no samples in the phase");
        return;
    }
    out->known = true;
    out->min = mn;
    out->max = mx;
    out->mean = sum / n;
    out->phase_s = t1 - t0;
    out->value = out->longest_s;
}

int measure_eval(const measure_flight *f, measure_id m, measure_phase ph, const measure_band *band,
                 measure_value *out)
{
    memset(out, 0, sizeof *out);
    const measure_info *mi = measure_info_of(m);
    if (!mi || ph == MEASURE_PHASE_GATE || !(mi->phases & P(ph))) return -1;
    double t0, t1;
    if (!measure_phase_span(f, ph, &t0, &t1)) {
        char why[64];
        snprintf(why, sizeof why, "the flight has no %s", measure_phase_name(ph));
        unknown(out, why);
        return 0;
    }
    const flare_history *h = &f->full;
    const flare_figures *fl = &f->flare;
    const touchdown_result *td = &f->sum.touchdown;
    switch (m) {
    case MEASURE_ROTOR:
    case MEASURE_AIRSPEED:
    case MEASURE_DESCENT_RATE:
        eval_series(f, m, t0, t1, band, out);
        break;
    case MEASURE_ROTOR_MIN:
    case MEASURE_ROTOR_MAX:
    case MEASURE_AIRSPEED_MEAN: {
        eval_series(f, m == MEASURE_AIRSPEED_MEAN ? MEASURE_AIRSPEED : MEASURE_ROTOR, t0, t1, NULL,
                    out);
        out->value = m == MEASURE_ROTOR_MIN   ? out->min
                     : m == MEASURE_ROTOR_MAX ? out->max
                                              : out->mean;
        break;
    }
    case MEASURE_ROTOR_RECOVERY: {
        const double on = f->p.low_rotor_warning_ratio;
        const double off = on + f->p.low_rotor_hysteresis_ratio;
        double below = NAN;
        out->known = true;
        out->value = 0.0;
        for (int k = sample_at(h, t0); k < h->n && h->t_s[k] <= t1 + 1e-9; k++) {
            const double r = h->rotor_rad_s[k] / f->p.rotor_speed_rad_s;
            if (isnan(below) && r < on) below = h->t_s[k];
            if (!isnan(below) && r >= off) {
                out->value = h->t_s[k] - below;
                return 0;
            }
        }
        if (!isnan(below)) {
            out->value = t1 - below;
            snprintf(out->why, sizeof out->why, "the warning never went off");
        }
        break;
    }
    case MEASURE_ENTRY_DELAY:
        if (isnan(f->t_entry))
            unknown(out, "the collective never went down");
        else
            out->known = true, out->value = f->t_entry;
        break;
    case MEASURE_CYCLIC_FLARE_HEIGHT:
    case MEASURE_CYCLIC_FLARE_VS_OPTIMAL:
        if (!fl->cyclic_found) {
            unknown(out, "no cyclic flare");
        } else if (m == MEASURE_CYCLIC_FLARE_VS_OPTIMAL &&
                   !(f->has_optimum && f->optimum.cyclic_found)) {
            unknown(out, "no optimal landing to compare with");
        } else {
            out->known = true;
            out->value =
                fl->cyclic_start.height_m -
                (m == MEASURE_CYCLIC_FLARE_VS_OPTIMAL ? f->optimum.cyclic_start.height_m : 0.0);
        }
        break;
    case MEASURE_COLLECTIVE_PULL_HEIGHT:
    case MEASURE_COLLECTIVE_PULL_VS_OPTIMAL:
        if (!fl->collective_found) {
            unknown(out, "no collective flare");
        } else if (m == MEASURE_COLLECTIVE_PULL_VS_OPTIMAL &&
                   !(f->has_optimum && f->optimum.collective_found)) {
            unknown(out, "no optimal landing to compare with");
        } else {
            out->known = true;
            out->value = fl->collective_start.height_m - (m == MEASURE_COLLECTIVE_PULL_VS_OPTIMAL
                                                              ? f->optimum.collective_start.height_m
                                                              : 0.0);
        }
        break;
    case MEASURE_LEVEL_HEIGHT:
        if (isnan(f->t_level))
            unknown(out, "no level-off after a cyclic flare");
        else
            out->known = true, out->value = f->h_level;
        break;
    case MEASURE_TOUCHDOWN_SINK:
        out->known = true, out->value = td->w_mps;
        break;
    case MEASURE_TOUCHDOWN_SPEED:
        out->known = true, out->value = td->u_mps;
        break;
    case MEASURE_TOUCHDOWN_PITCH:
        out->known = true, out->value = td->pitch_rad;
        break;
    case MEASURE_TOUCHDOWN_ROTOR:
        out->known = true, out->value = td->omega_rad_s / f->p.rotor_speed_rad_s;
        break;
    case MEASURE_TOUCHDOWN_ELLIPSE:
        out->known = true, out->value = td->ellipse;
        break;
    case MEASURE_TOUCHDOWN_ELLIPSE_VS_OPTIMAL:
        if (!f->has_optimum || f->optimum.graded.verdict == TOUCHDOWN_NONE)
            unknown(out, "no optimal landing to compare with");
        else
            out->known = true, out->value = td->ellipse - f->optimum.graded.ellipse;
        break;
    case MEASURE_TOUCHDOWN_DISTANCE:
        if (!f->ctx.has_point)
            unknown(out, "no designated point");
        else
            out->known = true, out->value = fabs(value_at(h, h->distance_m, t0) - f->ctx.point_x_m);
        break;
    case MEASURE_RECOVERY_MIN_HEIGHT: {
        double lo = HUGE_VAL;
        for (int k = sample_at(h, t0); k < h->n; k++)
            if (h->t_s[k] >= t0 - 1e-9) lo = fmin(lo, h->height_m[k]);
        out->known = true, out->value = lo;
        break;
    }
    case MEASURE_HOVER_HEIGHT:
    case MEASURE_HOVER_DRIFT:
    case MEASURE_HOVER_DISTANCE: {
        if (f->ending != MEASURE_END_HOVER) {
            unknown(out, "the flight did not end in a steady hover");
            break;
        }
        const double a = f->t_hover, b = f->t_end;
        if (m == MEASURE_HOVER_HEIGHT) {
            double s = 0.0;
            int n = 0;
            for (int k = sample_at(h, a); k < h->n; k++)
                if (h->t_s[k] >= a - 1e-9) s += h->height_m[k], n++;
            out->known = n > 0, out->value = n ? s / n : NAN;
        } else if (m == MEASURE_HOVER_DRIFT) {
            out->known = true;
            out->value = fabs(value_at(h, h->distance_m, b) - value_at(h, h->distance_m, a));
        } else if (!f->ctx.has_point) {
            unknown(out, "no designated point");
        } else {
            out->known = true;
            out->value = fabs(value_at(h, h->distance_m, a) - f->ctx.point_x_m);
        }
        break;
    }
    default:
        return -1;
    }
    return 0;
}

bool measure_gate_time(const measure_flight *f, double height_m, double *t_s)
{
    const flare_history *h = &f->full;
    if (!(h->height_m[0] > height_m)) return false;
    for (int k = 1; k < h->n; k++)
        if (h->height_m[k] <= height_m) {
            const double a = h->height_m[k - 1], b = h->height_m[k];
            const double frac = a > b ? (a - height_m) / (a - b) : 1.0;
            *t_s = h->t_s[k - 1] + fmin(fmax(frac, 0.0), 1.0) * (h->t_s[k] - h->t_s[k - 1]);
            return true;
        }
    return false;
}

int measure_eval_at(const measure_flight *f, measure_id m, double t_s, measure_value *out)
{
    memset(out, 0, sizeof *out);
    const flare_history *h = &f->full;
    const double *y = m == MEASURE_ROTOR          ? h->rotor_rad_s
                      : m == MEASURE_AIRSPEED     ? h->u_mps
                      : m == MEASURE_DESCENT_RATE ? h->w_mps
                                                  : NULL;
    if (!y) return -1;
    out->known = true;
    out->value = value_at(h, y, t_s) / (m == MEASURE_ROTOR ? f->p.rotor_speed_rad_s : 1.0);
    out->min = out->max = out->mean = out->value;
    return 0;
}
