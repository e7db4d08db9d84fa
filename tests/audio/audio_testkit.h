/* audio_testkit.h: what the audio tests measure sound with, written for them.
 *
 * - tk_tone(): the amplitude of the sinusoid at frequency f in x[0..n) by the Goertzel
 *   recurrence over the Hann-windowed samples (2 |X(f)| / sum(w), so a sine of amplitude A
 *   reads A when it lies at f and nothing else is near); tk_peak_hz() scans for the largest
 *   such amplitude in a band, coarsely and then finely.
 * - tk_max_step(): the largest sample-to-sample step |x[i] - x[i-1]| in a range (the click
 *   detector's measure).
 * - tk_render(): a synth driven by a list of parameter blocks at sample positions;
 *   tk_cruise(): the block of level flight at 60 kt.
 * - tk_horn_case(): the low-rotor horn heard through the flight's own warning over a rotor-speed
 *   ramp down and back up (audio_flight_update from telemetry rows), window by window.
 * Helpers abort the test process on a broken setup (out of memory). Everything is the
 * caller's to free.
 */
#ifndef AUTOROT_AUDIO_TESTKIT_H
#define AUTOROT_AUDIO_TESTKIT_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio/flight.h"
#include "audio/synth.h"

#define TK_PI 3.14159265358979323846

static inline void *tk_alloc(size_t n)
{
    void *p = calloc(1, n ? n : 1);
    if (!p) {
        fprintf(stderr, "test setup failed: out of memory\n");
        exit(2);
    }
    return p;
}

/* Amplitude of the component at f_hz over x[0..n), Hann window. */
static inline double tk_tone(const float *x, size_t n, double fs, double f_hz)
{
    const double w = 2.0 * TK_PI * f_hz / fs, c = 2.0 * cos(w);
    double s1 = 0.0, s2 = 0.0, sw = 0.0;
    /* The window by its own recurrence: cos(2 pi i/(n-1)) rotated step by step. */
    const double dw = 2.0 * TK_PI / (double)(n - 1);
    const double cr = cos(dw), sr = sin(dw);
    double wc = 1.0, ws = 0.0;
    for (size_t i = 0; i < n; i++) {
        const double win = 0.5 - 0.5 * wc;
        const double nc = wc * cr - ws * sr;
        ws = wc * sr + ws * cr;
        wc = nc;
        sw += win;
        const double s0 = win * x[i] + c * s1 - s2;
        s2 = s1;
        s1 = s0;
    }
    const double re = s1 - s2 * cos(w), im = s2 * sin(w);
    return 2.0 * sqrt(re * re + im * im) / sw;
}

/* The frequency of the largest component between lo and hi: a scan in steps of (hi-lo)/60,
 * then one of a thousandth of that around the best (the scan's resolution: 1/60000 of the
 * band, far below the 1 % the tests allow). */
static inline double tk_peak_hz(const float *x, size_t n, double fs, double lo, double hi)
{
    double best = lo, amp = -1.0;
    const double step = (hi - lo) / 60.0;
    for (int i = 0; i <= 60; i++) {
        const double f = lo + i * step, a = tk_tone(x, n, fs, f);
        if (a > amp) amp = a, best = f;
    }
    const double c = best;
    for (int i = -50; i <= 50; i++) {
        const double f = c + i * step / 50.0, a = tk_tone(x, n, fs, f);
        if (a > amp) amp = a, best = f;
    }
    return best;
}

static inline double tk_max_step(const float *x, size_t from, size_t to)
{
    double m = 0.0;
    for (size_t i = from > 0 ? from : 1; i < to; i++) {
        const double d = fabs((double)x[i] - (double)x[i - 1]);
        if (d > m) m = d;
    }
    return m;
}

static inline double tk_rms(const float *x, size_t from, size_t to)
{
    double s = 0.0;
    for (size_t i = from; i < to; i++) s += (double)x[i] * x[i];
    return to > from ? sqrt(s / (double)(to - from)) : 0.0;
}

static inline double tk_peak(const float *x, size_t from, size_t to)
{
    double m = 0.0;
    for (size_t i = from; i < to; i++)
        if (fabs(x[i]) > m) m = fabs(x[i]);
    return m;
}

/* Level flight at 60 kt (30.9 m/s), engine running at 65 % torque: the tests' usual block. */
static inline audio_params tk_cruise(const heli_params *h)
{
    audio_params p;
    audio_params_hover(&p, h);
    p.airspeed_mps = 30.87;
    p.inflow_ratio = 0.022;
    p.advance_ratio = 0.14;
    p.engine_torque_ratio = 0.65;
    return p;
}

/* One step of a scripted render: from sample `at` on, the block p. */
typedef struct tk_step {
    size_t at;
    audio_params p;
} tk_step;

/* Renders n samples of a synth made from d, setting steps[k].p at steps[k].at (ascending,
 * the first at 0), in blocks of `block` samples (0: each step's whole span at once). */
static inline float *tk_render(const audio_synth_def *d, const tk_step *steps, size_t nsteps,
                               size_t n, size_t block)
{
    char err[256];
    audio_synth *s = audio_synth_create(d, err, sizeof err);
    if (!s) {
        fprintf(stderr, "test setup failed: %s\n", err);
        exit(2);
    }
    float *out = tk_alloc(n * sizeof *out);
    size_t pos = 0;
    for (size_t k = 0; k < nsteps && pos < n; k++) {
        if (audio_synth_set_params(s, &steps[k].p) != 0) {
            fprintf(stderr, "test setup failed: step %zu refused\n", k);
            exit(2);
        }
        const size_t end = k + 1 < nsteps && steps[k + 1].at < n ? steps[k + 1].at : n;
        while (pos < end) {
            size_t m = end - pos;
            if (block && m > block) m = block;
            audio_synth_render(s, out + pos, m);
            pos += m;
        }
    }
    audio_synth_destroy(s);
    return out;
}

/* A rotor-speed ramp in telemetry rows every 10 ms, engine failed, at 20 m/s with T = W: 100 %
 * until down_s, down to min_ratio at min_s, back up to 100 % at up_s, held to end_s. */
typedef struct tk_ramp {
    double down_s, min_s, min_ratio, up_s, end_s;
} tk_ramp;

/* What tk_horn_case found: the warning's first on and off times (the rows'), and the 20 ms
 * windows (5 ms apart) with the horn (from on + 16 ms, its 3 ms ramp and a row, to off) that
 * held at least half its level, and those 20 ms clear of it that held no more than the mix
 * without the horn plus 1 % of its level: `bad` counts the windows that did not. */
typedef struct tk_horn {
    double t_on, t_off;
    int present, absent, bad;
} tk_horn;

static inline tk_horn tk_horn_case(const heli_params *h, const tk_ramp *rp)
{
    audio_synth_def with, without;
    audio_synth_def_default(&with, h);
    without = with;
    without.sources &= ~(unsigned)AUDIO_SOURCE_HORN;
    const double fs = (double)with.sample_rate_hz, dt_row = 0.01;
    const size_t nrows = (size_t)(rp->end_s / dt_row) + 1;
    tk_step *st = tk_alloc(nrows * sizeof *st);
    audio_flight f;
    audio_flight_init(&f);
    tk_horn out = {-1.0, -1.0, 0, 0, 0};
    for (size_t i = 0; i < nrows; i++) {
        const double t = i * dt_row, drop = 1.0 - rp->min_ratio;
        const double r = t < rp->down_s  ? 1.0
                         : t < rp->min_s ? 1.0 - drop * (t - rp->down_s) / (rp->min_s - rp->down_s)
                         : t < rp->up_s
                             ? rp->min_ratio + drop * (t - rp->min_s) / (rp->up_s - rp->min_s)
                             : 1.0;
        telemetry_row row;
        memset(&row, 0, sizeof row);
        row.time_s = t;
        row.rotor_rad_s = r * h->rotor_speed_rad_s;
        row.thrust_n = h->mass_kg * HELI_G_MPS2;
        row.u_mps = 20.0;
        row.mu = 0.1;
        row.lambda = -0.015;
        row.engine_failed = 1.0;
        st[i].at = (size_t)llround(t * fs);
        audio_flight_update(&f, &row, h, NULL, &st[i].p);
        if (st[i].p.low_rotor && out.t_on < 0) out.t_on = t;
        if (!st[i].p.low_rotor && out.t_on >= 0 && out.t_off < 0) out.t_off = t;
    }
    const size_t n = (size_t)(rp->end_s * fs);
    float *a = tk_render(&with, st, nrows, n, 0), *b = tk_render(&without, st, nrows, n, 0);
    const double level = pow(10.0, h->sound.horn_level_dbfs / 20.0), fh = h->sound.horn_hz;
    const size_t w = (size_t)(0.02 * fs), hop = (size_t)(0.005 * fs);
    for (size_t i0 = 0; i0 + w <= n; i0 += hop) {
        const double t0 = i0 / fs, t1 = (i0 + w) / fs;
        const double ha = tk_tone(a + i0, w, fs, fh), hb = tk_tone(b + i0, w, fs, fh);
        bool wrong = false;
        if (t0 >= out.t_on + 0.016 && t1 <= out.t_off) {
            out.present++;
            wrong = !(ha >= 0.5 * level);
        } else if (t1 <= out.t_on || t0 >= out.t_off + 0.02) {
            out.absent++;
            wrong = !(ha <= hb + 0.01 * level);
        }
        if (wrong && ++out.bad < 5)
            printf("  horn %s at %.3f s: %.4f (without it %.4f)\n",
                   t1 <= out.t_off && t0 >= out.t_on ? "missing" : "heard", t0, ha, hb);
    }
    free(a);
    free(b);
    free(st);
    return out;
}

#endif
