/* flare.c: the flare measured (see flare.h and docs/debrief.md). */
#include "app/debrief/flare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/model/units.h"

void flare_rules_default(flare_rules *r)
{
    *r = (flare_rules){
        .window_s = 0.2,
        .pause_max_s = 1.5,
        .give_back = 0.5,
        .collective = {.rate_on_rad_s = units_rad(1.0),
                       .rate_start_rad_s = units_rad(0.5),
                       .run_min_rad = units_rad(0.5),
                       .flare_min_rad = units_rad(2.0),
                       .peak_tol_rad = units_rad(0.25)},
        .pitch = {.rate_on_rad_s = units_rad(2.0),
                  .rate_start_rad_s = units_rad(1.0),
                  .run_min_rad = units_rad(1.0),
                  .flare_min_rad = units_rad(5.0),
                  .peak_tol_rad = units_rad(0.5)},
    };
}

double flare_rotor_energy_j(const heli_params *p, double omega_rad_s)
{
    return 0.5 * p->rotor_inertia_kg_m2 * omega_rad_s * omega_rad_s;
}

/* ---- Histories ------------------------------------------------------------------------------ */

enum { FH_H, FH_U, FH_W, FH_PITCH, FH_OMEGA, FH_COLL, FH_X, FH_THROTTLE, FH_QE, FH_N };

static int history_alloc(flare_history *h, double end_s, char *msg, size_t msg_size)
{
    memset(h, 0, sizeof *h);
    if (!(end_s > 0.0) || !isfinite(end_s)) {
        snprintf(msg, msg_size, "the flight has no time after the power failure to measure");
        return -1;
    }
    /* Samples at k dt up to the end, and the end itself unless it falls on one. */
    const int k_last = (int)floor(end_s / FLARE_SAMPLE_S + 1e-9);
    const bool extra = end_s - k_last * FLARE_SAMPLE_S > 1e-9;
    const int n = k_last + 1 + (extra ? 1 : 0);
    double *a = malloc((size_t)n * (FH_N + 1) * sizeof *a);
    if (!a) {
        snprintf(msg, msg_size, "out of memory for a %d-sample flight", n);
        return -1;
    }
    h->n = n;
    h->t_s = a;
    double *cols[FH_N];
    for (int c = 0; c < FH_N; c++) cols[c] = a + (size_t)(c + 1) * (size_t)n;
    h->height_m = cols[FH_H];
    h->u_mps = cols[FH_U];
    h->w_mps = cols[FH_W];
    h->pitch_rad = cols[FH_PITCH];
    h->rotor_rad_s = cols[FH_OMEGA];
    h->collective_rad = cols[FH_COLL];
    h->distance_m = cols[FH_X];
    h->throttle = cols[FH_THROTTLE];
    h->engine_torque_n_m = cols[FH_QE];
    for (int k = 0; k <= k_last; k++) h->t_s[k] = k * FLARE_SAMPLE_S;
    if (extra) h->t_s[n - 1] = end_s;
    return 0;
}

void flare_history_free(flare_history *h)
{
    free(h->t_s); /* one block holds every array */
    memset(h, 0, sizeof *h);
}

static void row_values(const telemetry_row *r, double *v)
{
    v[FH_H] = r->height_m;
    v[FH_U] = r->u_mps;
    v[FH_W] = r->w_mps;
    v[FH_PITCH] = r->pitch_rad;
    v[FH_OMEGA] = r->rotor_rad_s;
    v[FH_COLL] = r->collective_rad;
    v[FH_X] = r->distance_m;
    v[FH_THROTTLE] = r->throttle;
    v[FH_QE] = r->engine_torque_n_m;
}

static void history_set(flare_history *h, int k, const double *v)
{
    h->height_m[k] = v[FH_H];
    h->u_mps[k] = v[FH_U];
    h->w_mps[k] = v[FH_W];
    h->pitch_rad[k] = v[FH_PITCH];
    h->rotor_rad_s[k] = v[FH_OMEGA];
    h->collective_rad[k] = v[FH_COLL];
    h->distance_m[k] = v[FH_X];
    h->throttle[k] = v[FH_THROTTLE];
    h->engine_torque_n_m[k] = v[FH_QE];
}

int flare_history_from_rows(flare_history *h, const telemetry_row *rows, int n_rows, double end_s,
                            bool touched_down, char *msg, size_t msg_size)
{
    memset(h, 0, sizeof *h);
    int first = -1;
    for (int i = 0; i < n_rows; i++)
        if (rows[i].engine_failed != 0.0 && rows[i].time_since_failure_s >= 0.0) {
            first = i;
            break;
        }
    if (first < 0 || n_rows - first < 2) {
        snprintf(msg, msg_size, "the flight has no telemetry after a power failure to measure");
        return -1;
    }
    const double last_s = rows[n_rows - 1].time_since_failure_s;
    if (!isfinite(end_s) || end_s > last_s) end_s = last_s;
    if (history_alloc(h, end_s, msg, msg_size)) return -1;
    h->touched_down = touched_down;
    /* Linear interpolation between the rows around each sample (the first row's values
     * before it). */
    int j = first;
    for (int k = 0; k < h->n; k++) {
        const double t = h->t_s[k];
        while (j + 1 < n_rows && rows[j + 1].time_since_failure_s <= t) j++;
        double a[FH_N], b[FH_N], v[FH_N];
        row_values(&rows[j], a);
        const double ta = rows[j].time_since_failure_s;
        if (j + 1 < n_rows && t > ta) {
            row_values(&rows[j + 1], b);
            const double tb = rows[j + 1].time_since_failure_s;
            const double f = tb > ta ? (t - ta) / (tb - ta) : 0.0;
            for (int c = 0; c < FH_N; c++) v[c] = a[c] + f * (b[c] - a[c]);
        } else {
            memcpy(v, a, sizeof v);
        }
        history_set(h, k, v);
    }
    return 0;
}

int flare_history_from_trajectory(flare_history *h, const trajectory *t, double height_at_failure_m,
                                  char *msg, size_t msg_size)
{
    memset(h, 0, sizeof *h);
    if (!t || t->n < 2) {
        snprintf(msg, msg_size, "the optimal landing has no samples to measure");
        return -1;
    }
    if (history_alloc(h, trajectory_end_time(t), msg, msg_size)) return -1;
    h->touched_down = true; /* the trajectory ends at its touchdown */
    for (int k = 0; k < h->n; k++) {
        double x[TRAJ_NX], u[2], v[FH_N];
        trajectory_sample(t, h->t_s[k], x, u);
        v[FH_H] = height_at_failure_m - x[TRAJ_Z];
        v[FH_U] = x[TRAJ_U];
        v[FH_W] = x[TRAJ_W];
        v[FH_PITCH] = x[TRAJ_PITCH];
        v[FH_OMEGA] = x[TRAJ_OMEGA];
        v[FH_COLL] = u[0];
        /* The distance by the trapezoidal rule over the samples; no engine. */
        v[FH_X] = k == 0 ? 0.0
                         : h->distance_m[k - 1] +
                               0.5 * (h->u_mps[k - 1] + x[TRAJ_U]) * (h->t_s[k] - h->t_s[k - 1]);
        v[FH_THROTTLE] = 0.0;
        v[FH_QE] = 0.0;
        history_set(h, k, v);
    }
    return 0;
}

/* ---- The last sustained rise ---------------------------------------------------------------- */

/* The centred moving average and least-squares slope of y over 2m + 1 samples (truncated at the
 * ends: one-sided there). */
static void smooth(const double *y, int n, double dt, int m, double *s, double *r)
{
    for (int i = 0; i < n; i++) {
        const int lo = i - m < 0 ? 0 : i - m, hi = i + m >= n ? n - 1 : i + m;
        double sy = 0.0, sk = 0.0, skk = 0.0, sky = 0.0;
        for (int k = lo; k <= hi; k++) {
            const double x = k - i;
            sy += y[k];
            sk += x;
            skk += x * x;
            sky += x * y[k];
        }
        const double cnt = hi - lo + 1, mean = sy / cnt, kmean = sk / cnt;
        const double sxx = skk - cnt * kmean * kmean;
        s[i] = mean;
        r[i] = sxx > 0.0 ? (sky - cnt * kmean * mean) / sxx / dt : 0.0;
    }
}

typedef struct run {
    int a, b; /* first and last rising sample */
} run;

static double range_max(const double *s, int a, int b)
{
    double v = -INFINITY;
    for (int i = a; i <= b; i++)
        if (s[i] > v) v = s[i];
    return v;
}

static double range_min(const double *s, int a, int b)
{
    double v = INFINITY;
    for (int i = a; i <= b; i++)
        if (s[i] < v) v = s[i];
    return v;
}

int flare_last_rise(const double *y, int n, double dt, const flare_rules *r,
                    const flare_rise_rules *rr, flare_rise *out)
{
    memset(out, 0, sizeof *out);
    out->start = out->peak = -1;
    out->max_rate_per_s = NAN;
    if (n < 2) return 0;
    double *s = malloc(2 * (size_t)n * sizeof *s);
    run *runs = malloc((size_t)(n / 2 + 1) * sizeof *runs);
    if (!s || !runs) {
        free(s);
        free(runs);
        return -1;
    }
    double *rate = s + n;
    int m = (int)lround(0.5 * r->window_s / dt);
    if (m < 1) m = 1;
    smooth(y, n, dt, m, s, rate);

    /* Rising runs that gain at least run_min. */
    int nr = 0;
    for (int i = 0; i < n;) {
        if (rate[i] < rr->rate_on_rad_s) {
            i++;
            continue;
        }
        int j = i, a = i;
        while (j + 1 < n && rate[j + 1] >= rr->rate_on_rad_s) j++;
        /* Where the rise began: back while the rate was at least rate_start (not into the
         * run before). */
        const int floor_a = nr ? runs[nr - 1].b + 1 : 0;
        while (a > floor_a && rate[a - 1] >= rr->rate_start_rad_s) a--;
        if (s[j] - s[a] >= rr->run_min_rad) runs[nr++] = (run){a, j};
        i = j + 1;
    }

    /* From the last run back: join runs across short pauses that keep most of the gain; the
     * first joined rise that gains flare_min is the flare. */
    for (int k = nr - 1; k >= 0;) {
        int first = k;
        while (first > 0) {
            const run p = runs[first - 1], c = runs[first];
            if ((c.a - p.b) * dt > r->pause_max_s) break;
            const double hi = range_max(s, p.a, c.a), lo = range_min(s, p.b, c.a);
            if (hi - lo >= r->give_back * (hi - s[p.a])) break;
            first--;
        }
        const int start = runs[first].a;
        if (range_max(s, start, n - 1) - s[start] >= rr->flare_min_rad) {
            int peak = start;
            for (int i = start; i < n; i++)
                if (y[i] > y[peak]) peak = i;
            out->found = true;
            out->start = start;
            out->peak = peak;
            out->max_rate_per_s = range_max(rate, start, runs[k].b);
            break;
        }
        k = first - 1;
    }
    free(s);
    free(runs);
    return 0;
}

/* ---- The figures ---------------------------------------------------------------------------- */

static flare_point point_at(const flare_history *h, int k)
{
    return (flare_point){.t_s = h->t_s[k],
                         .before_touchdown_s = h->t_s[h->n - 1] - h->t_s[k],
                         .height_m = h->height_m[k],
                         .u_mps = h->u_mps[k],
                         .w_mps = h->w_mps[k],
                         .pitch_rad = h->pitch_rad[k],
                         .rotor_rad_s = h->rotor_rad_s[k],
                         .collective_rad = h->collective_rad[k]};
}

static flare_point point_none(void)
{
    return (flare_point){NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
}

/* The first sample from start on within tol of the peak value. */
static int first_near(const double *y, int start, int peak, double tol)
{
    for (int i = start; i <= peak; i++)
        if (y[i] >= y[peak] - tol) return i;
    return peak;
}

int flare_measure(const flare_history *h, const heli_params *p, const flare_rules *r,
                  flare_figures *out, char *msg, size_t msg_size)
{
    memset(out, 0, sizeof *out);
    if (h->n < 2) {
        snprintf(msg, msg_size, "the flight has fewer than two samples after the failure");
        return -1;
    }
    const double dt = FLARE_SAMPLE_S;
    const int last = h->n - 1;
    flare_rise col, pit;
    if (flare_last_rise(h->collective_rad, h->n, dt, r, &r->collective, &col) ||
        flare_last_rise(h->pitch_rad, h->n, dt, r, &r->pitch, &pit)) {
        snprintf(msg, msg_size, "out of memory measuring the flare");
        return -1;
    }
    out->touchdown = point_at(h, last);
    out->collective_touchdown_rad = h->collective_rad[last];
    out->collective_reserve_rad = p->collective_max_rad - h->collective_rad[last];
    out->rotor_energy_touchdown_j = flare_rotor_energy_j(p, h->rotor_rad_s[last]);

    out->collective_found = col.found;
    out->collective_start_sample = col.found ? col.start : -1;
    if (col.found) {
        out->collective_start = point_at(h, col.start);
        out->collective_peak_rad = h->collective_rad[col.peak];
        out->collective_peak_height_m = h->height_m[first_near(
            h->collective_rad, col.start, col.peak, r->collective.peak_tol_rad)];
        out->collective_max_rate_rad_s = col.max_rate_per_s;
        out->rotor_energy_start_j = flare_rotor_energy_j(p, h->rotor_rad_s[col.start]);
        out->rotor_energy_spent_j = out->rotor_energy_start_j - out->rotor_energy_touchdown_j;
        out->rotor_energy_usable_j =
            out->rotor_energy_start_j -
            flare_rotor_energy_j(p, p->touchdown_rotor_min_ratio * p->rotor_speed_rad_s);
    } else {
        out->collective_start = point_none();
        out->collective_peak_rad = out->collective_peak_height_m = NAN;
        out->collective_max_rate_rad_s = NAN;
        out->rotor_energy_start_j = out->rotor_energy_spent_j = NAN;
        out->rotor_energy_usable_j = NAN;
    }
    out->cyclic_found = pit.found;
    out->cyclic_start_sample = pit.found ? pit.start : -1;
    if (pit.found) {
        out->cyclic_start = point_at(h, pit.start);
        out->pitch_peak_rad = h->pitch_rad[pit.peak];
        const int at = first_near(h->pitch_rad, pit.start, pit.peak, r->pitch.peak_tol_rad);
        out->pitch_peak_height_m = h->height_m[at];
        out->pitch_peak_t_s = h->t_s[at];
    } else {
        out->cyclic_start = point_none();
        out->pitch_peak_rad = out->pitch_peak_height_m = out->pitch_peak_t_s = NAN;
    }
    if (h->touched_down) {
        const flare_point *td = &out->touchdown;
        touchdown_grade(p, td->t_s, td->u_mps, td->w_mps, td->pitch_rad, td->rotor_rad_s,
                        &out->graded);
    } else {
        memset(&out->graded, 0, sizeof out->graded);
        out->graded.verdict = TOUCHDOWN_NONE;
        out->graded.ellipse = NAN;
    }
    return 0;
}
