/* track.c: telemetry rows -> samples (track.h). */
#include "audio/track.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio/flight.h"

struct audio_track {
    audio_synth *synth;
    audio_params *blocks; /* one per row */
    double *times;        /* the rows' time_s */
    size_t n;
    size_t row; /* the interval searched last: times[row] <= t (or 0) */
    double start_s, fs;
    uint64_t pos;
};

uint64_t audio_track_samples(double duration_s, int sample_rate_hz)
{
    if (!(duration_s > 0.0)) return 0;
    return (uint64_t)llround(duration_s * sample_rate_hz);
}

audio_track *audio_track_create(const audio_track_def *d, char *err, size_t err_size)
{
    if (!d->rows || d->row_count == 0 || !d->heli) {
        snprintf(err, err_size, "no telemetry rows to sound");
        return NULL;
    }
    if (!isfinite(d->start_s)) {
        snprintf(err, err_size, "start time %g s is not finite", d->start_s);
        return NULL;
    }
    for (size_t i = 0; i < d->row_count; i++) {
        const double t = d->rows[i].time_s;
        if (!isfinite(t) || (i > 0 && !(t > d->rows[i - 1].time_s))) {
            snprintf(err, err_size, "telemetry row %zu: time %g s is not after the row before", i,
                     t);
            return NULL;
        }
    }
    audio_track *t = calloc(1, sizeof *t);
    if (!t) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    t->n = d->row_count;
    t->blocks = malloc(t->n * sizeof *t->blocks);
    t->times = malloc(t->n * sizeof *t->times);
    if (!t->blocks || !t->times) {
        snprintf(err, err_size, "out of memory for %zu telemetry rows", t->n);
        audio_track_destroy(t);
        return NULL;
    }
    audio_flight f;
    audio_flight_init(&f);
    for (size_t i = 0; i < t->n; i++) {
        audio_flight_update(&f, &d->rows[i], d->heli, d->touchdown, &t->blocks[i]);
        t->times[i] = d->rows[i].time_s;
        const char *bad = audio_params_check(&t->blocks[i]);
        if (bad) {
            snprintf(err, err_size, "telemetry row %zu (time %g s): the sound's parameters have %s",
                     i, t->times[i], bad);
            audio_track_destroy(t);
            return NULL;
        }
    }
    t->synth = audio_synth_create(&d->synth, err, err_size);
    if (!t->synth) {
        audio_track_destroy(t);
        return NULL;
    }
    t->start_s = d->start_s;
    t->fs = d->synth.sample_rate_hz;
    return t;
}

void audio_track_destroy(audio_track *t)
{
    if (!t) return;
    audio_synth_destroy(t->synth);
    free(t->blocks);
    free(t->times);
    free(t);
}

static double lerp(double a, double b, double x)
{
    return a + (b - a) * x;
}

/* The block at world time tm (the rows are searched forward from the last interval). */
static void block_at(audio_track *t, double tm, audio_params *out)
{
    while (t->row + 1 < t->n && t->times[t->row + 1] <= tm) t->row++;
    while (t->row > 0 && t->times[t->row] > tm) t->row--;
    const audio_params *a = &t->blocks[t->row];
    *out = *a;
    if (tm <= t->times[t->row] || t->row + 1 >= t->n) return;
    const audio_params *b = &t->blocks[t->row + 1];
    const double x = (tm - t->times[t->row]) / (t->times[t->row + 1] - t->times[t->row]);
    out->rotor_rad_s = lerp(a->rotor_rad_s, b->rotor_rad_s, x);
    out->thrust_ratio = lerp(a->thrust_ratio, b->thrust_ratio, x);
    out->airspeed_mps = lerp(a->airspeed_mps, b->airspeed_mps, x);
    out->descent_rate_mps = lerp(a->descent_rate_mps, b->descent_rate_mps, x);
    out->inflow_ratio = lerp(a->inflow_ratio, b->inflow_ratio, x);
    out->advance_ratio = lerp(a->advance_ratio, b->advance_ratio, x);
    out->engine_torque_ratio = lerp(a->engine_torque_ratio, b->engine_torque_ratio, x);
}

void audio_track_render(audio_track *t, float *out, size_t n)
{
    for (size_t done = 0; done < n;) {
        /* Up to the next control point (a multiple of the interval from sample 0). */
        const uint64_t phase = t->pos % AUDIO_TRACK_CONTROL_SAMPLES;
        if (phase == 0) {
            audio_params p;
            block_at(t, t->start_s + (double)t->pos / t->fs, &p);
            audio_synth_set_params(t->synth, &p); /* every block was checked at create */
        }
        size_t k = AUDIO_TRACK_CONTROL_SAMPLES - (size_t)phase;
        if (k > n - done) k = n - done;
        audio_synth_render(t->synth, out + done, k);
        done += k;
        t->pos += k;
    }
}

uint64_t audio_track_position(const audio_track *t)
{
    return t->pos;
}
