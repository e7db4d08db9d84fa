/* test_track.c: the offline soundtrack from telemetry rows: sample i sounds the flight at
 * start + i / rate, bit for bit what the synthesis gives when driven by hand at those times;
 * its length for N frames at fps; the touchdown record's event at its sample; block sizes do
 * not matter; bad rows are refused with their index. */
#include "audio_testkit.h"
#include "testkit.h"

#include "audio/flight.h"
#include "audio/track.h"
#include "sim/model/heli.h"

#define FS 48000

/* Rows every 10 ms from 0 to t_end: 60 kt cruise, engine failing at t_fail. */
static telemetry_row *rows_make(const heli_params *h, double t_end, double t_fail, size_t *n)
{
    *n = (size_t)llround(t_end * 100.0) + 1;
    telemetry_row *r = tk_alloc(*n * sizeof *r);
    for (size_t i = 0; i < *n; i++) {
        r[i].time_s = (double)i / 100.0; /* exact at whole multiples of 10 ms in seconds */
        r[i].time_since_failure_s = r[i].time_s - t_fail;
        r[i].rotor_rad_s = h->rotor_speed_rad_s;
        r[i].thrust_n = h->mass_kg * HELI_G_MPS2;
        r[i].u_mps = 30.0;
        r[i].lambda = 0.02;
        r[i].mu = 0.14;
        r[i].engine_failed = r[i].time_s >= t_fail;
        /* Constant, so that the rows around the failure interpolate to the same block. */
        r[i].engine_torque_n_m = 19000.0;
    }
    return r;
}

/* The S-58, its rows to t_end with the failure at t_fail, and a track definition from start_s
 * (the caller frees the rows). */
static telemetry_row *setup(heli_params *h, double t_end, double t_fail, double start_s,
                            audio_track_def *d)
{
    heli_params_s58(h);
    size_t nr;
    telemetry_row *rows = rows_make(h, t_end, t_fail, &nr);
    *d = (audio_track_def){rows, nr, h, NULL, start_s, {0}};
    audio_synth_def_default(&d->synth, h);
    return rows;
}

static audio_track *track_make(const audio_track_def *d)
{
    char err[256];
    audio_track *t = audio_track_create(d, err, sizeof err);
    if (!t) {
        fprintf(stderr, "test setup failed: %s\n", err);
        exit(2);
    }
    return t;
}

/* The engine fails on the row at 1.00 s; the track starts at 0.25 s, so its control point at
 * sample 0.75 x 48000 = 36000 (a multiple of 32) is the first at or after 1.00 s. Driving the
 * synthesis by hand with the running row's block before that sample and the failed row's from
 * it gives the same samples bit for bit. */
TEST(samples_at_their_flight_time)
{
    heli_params h;
    audio_track_def d;
    telemetry_row *rows = setup(&h, 3.0, 1.0, 0.25, &d);
    audio_track *t = track_make(&d);
    const size_t n = (size_t)(1.5 * FS);
    float *y = tk_alloc(n * sizeof *y);
    audio_track_render(t, y, n);
    CHECK(audio_track_position(t) == n);
    audio_track_destroy(t);

    audio_params run, failed;
    audio_flight f;
    audio_flight_init(&f);
    audio_flight_update(&f, &rows[0], &h, NULL, &run);
    audio_flight_update(&f, &rows[100], &h, NULL, &failed);
    CHECK(!run.engine_failed && failed.engine_failed);
    CHECK(36000 % AUDIO_TRACK_CONTROL_SAMPLES == 0);
    const tk_step st[2] = {{0, run}, {36000, failed}};
    float *ref = tk_render(&d.synth, st, 2, n, AUDIO_TRACK_CONTROL_SAMPLES);
    CHECK(memcmp(y, ref, n * sizeof *y) == 0);
    /* One control interval later is another sound (the test can tell). */
    const tk_step late[2] = {{0, run}, {36000 + AUDIO_TRACK_CONTROL_SAMPLES, failed}};
    float *other = tk_render(&d.synth, late, 2, n, AUDIO_TRACK_CONTROL_SAMPLES);
    CHECK(memcmp(y, other, n * sizeof *y) != 0);
    free(other);
    free(ref);
    free(y);
    free(rows);
}

/* N frames at fps get round(N / fps x rate) samples: the WAV lasts the frames' flight time to
 * within half a sample period. */
TEST(length_of_frames)
{
    const int frames[4] = {811, 100, 7, 1};
    const double fps[4] = {30.0, 24.0, 30.0, 60.0};
    for (int k = 0; k < 4; k++) {
        const double dur = frames[k] / fps[k];
        const uint64_t n = audio_track_samples(dur, FS);
        CHECK_NEAR((double)n / FS, dur, 0.5 / FS);
    }
    CHECK(audio_track_samples(811 / 30.0, FS) == 1297600);
    CHECK(audio_track_samples(0.0, FS) == 0);
}

/* The touchdown record's event sounds at the first control point at or after its row: the
 * record at t = 2.00 s (on a row), the track from 0.25 s: sample 84000. */
TEST(touchdown_record_sounds_on_its_sample)
{
    heli_params h;
    audio_track_def d;
    telemetry_row *rows = setup(&h, 3.0, 1.0, 0.25, &d);
    touchdown_result td;
    memset(&td, 0, sizeof td);
    td.verdict = TOUCHDOWN_HARD;
    td.t_s = 2.0;
    td.w_mps = 3.0;
    d.touchdown = &td;
    d.synth.sources = AUDIO_SOURCE_TOUCHDOWN | AUDIO_SOURCE_CRASH;
    audio_track *t = track_make(&d);
    const size_t n = (size_t)(2.5 * FS);
    float *y = tk_alloc(n * sizeof *y);
    audio_track_render(t, y, n);
    audio_track_destroy(t);
    size_t first = n;
    for (size_t i = 0; i < n && first == n; i++)
        if (y[i] != 0.0f) first = i;
    CHECK(first == 84000);
    const double hard = tk_peak(y, 0, n);
    CHECK(hard > 0.3);
    /* Graded a crash: the crash sounds at the same sample, louder. */
    td.verdict = TOUCHDOWN_CRASH;
    t = track_make(&d);
    audio_track_render(t, y, n);
    audio_track_destroy(t);
    first = n;
    for (size_t i = 0; i < n && first == n; i++)
        if (y[i] != 0.0f) first = i;
    CHECK(first == 84000);
    CHECK(tk_peak(y, 0, n) > hard);
    free(y);
    free(rows);
}

TEST(block_sizes_do_not_matter)
{
    heli_params h;
    audio_track_def d;
    telemetry_row *rows = setup(&h, 2.0, 0.7, 0.1, &d);
    for (size_t i = 0; i < d.row_count; i++) rows[i].rotor_rad_s *= 1.0 - 0.1 * rows[i].time_s;
    const size_t n = FS;
    float *a = tk_alloc(n * sizeof *a), *b = tk_alloc(n * sizeof *b);
    audio_track *t = track_make(&d);
    audio_track_render(t, a, n);
    audio_track_destroy(t);
    const size_t sizes[3] = {1, 100, 4801};
    for (int k = 0; k < 3; k++) {
        t = track_make(&d);
        for (size_t pos = 0; pos < n;) {
            size_t m = n - pos < sizes[k] ? n - pos : sizes[k];
            audio_track_render(t, b + pos, m);
            pos += m;
        }
        audio_track_destroy(t);
        CHECK_MSG(memcmp(a, b, n * sizeof *a) == 0, "blocks of %zu", sizes[k]);
    }
    free(a);
    free(b);
    free(rows);
}

TEST(bad_rows_are_refused)
{
    heli_params h;
    audio_track_def d;
    telemetry_row *rows = setup(&h, 1.0, 0.5, 0.0, &d);
    char err[256];
    rows[40].time_s = rows[39].time_s;
    CHECK(audio_track_create(&d, err, sizeof err) == NULL && strstr(err, "row 40"));
    rows[40].time_s = 0.4;
    rows[55].rotor_rad_s = NAN;
    CHECK(audio_track_create(&d, err, sizeof err) == NULL && strstr(err, "row 55"));
    rows[55].rotor_rad_s = h.rotor_speed_rad_s;
    const size_t nr = d.row_count;
    d.row_count = 0;
    CHECK(audio_track_create(&d, err, sizeof err) == NULL && strstr(err, "no telemetry"));
    d.row_count = nr;
    d.synth.sample_rate_hz = 1;
    CHECK(audio_track_create(&d, err, sizeof err) == NULL && strstr(err, "sample rate"));
    free(rows);
}

int main(void)
{
    RUN(samples_at_their_flight_time);
    RUN(length_of_frames);
    RUN(touchdown_record_sounds_on_its_sample);
    RUN(block_sizes_do_not_matter);
    RUN(bad_rows_are_refused);
    return TESTKIT_DONE();
}
