/* test_synth.c: the synthesis heard by spectrum (blade passage, tail rotor, engine, horn), the
 * click detector over parameter steps and events, block-size invariance, the event counters
 * and the checks of bad input. All offline, at 48 kHz, with the S-58's sound. */
#include "audio_testkit.h"
#include "testkit.h"

#include "audio/flight.h"
#include "audio/synth.h"
#include "sim/model/heli.h"
#include "sim/model/units.h"

#define FS 48000.0

static heli_params s58(void)
{
    heli_params h;
    heli_params_s58(&h);
    return h;
}

static audio_synth_def def_all(const heli_params *h)
{
    audio_synth_def d;
    audio_synth_def_default(&d, h);
    return d;
}

static audio_params cruise(const heli_params *h)
{
    return tk_cruise(h);
}

static double db(double ratio)
{
    return 20.0 * log10(ratio);
}

/* The blade passage frequency within 1 % of b Omega / 2 pi at 100 % and 80 % rotor speed (the
 * S-58: 4 x 239 rpm / 60 = 15.93 Hz), measured as the strongest component within +-5 % of it
 * over 2 s of the whole mix at 60 kt; the tail rotor's line at b_t G_t Omega / 2 pi likewise. */
TEST(blade_passage_frequency)
{
    const heli_params h = s58();
    const audio_synth_def d = def_all(&h);
    const double ratios[2] = {1.0, 0.8};
    for (int k = 0; k < 2; k++) {
        audio_params p = cruise(&h);
        p.rotor_rad_s = ratios[k] * h.rotor_speed_rad_s;
        p.engine_failed = k == 1; /* 80 %: an autorotation */
        p.engine_torque_ratio = k == 1 ? 0.0 : 0.65;
        const tk_step st[1] = {{0, p}};
        const size_t n = (size_t)(2.5 * FS), skip = (size_t)(0.5 * FS);
        float *y = tk_render(&d, st, 1, n, 0);
        const double fb = h.blade_count * p.rotor_rad_s / (2.0 * UNITS_PI);
        const double got = tk_peak_hz(y + skip, n - skip, FS, 0.95 * fb, 1.05 * fb);
        printf("  rotor %.0f %%: blade passage %.3f Hz, measured %.3f Hz (%+.3f %%)\n",
               100 * ratios[k], fb, got, 100 * (got / fb - 1));
        CHECK_REL(got, fb, 0.01);
        if (k == 0) CHECK_NEAR(fb, 15.933, 0.001);
        /* The tail rotor, 4 blades at 4.6 turns per main rotor turn: 73.3 Hz at 100 %. Main
         * rotor harmonics lie 4.6 and 5 times fb, 6 Hz and more away (outside +-2 %). */
        const double ft = h.sound.tail_rotor_blade_count * h.sound.tail_rotor_gear_ratio *
                          p.rotor_rad_s / (2.0 * UNITS_PI);
        const double gt = tk_peak_hz(y + skip, n - skip, FS, 0.98 * ft, 1.02 * ft);
        printf("  rotor %.0f %%: tail rotor %.3f Hz, measured %.3f Hz\n", 100 * ratios[k], ft, gt);
        CHECK_REL(gt, ft, 0.01);
        /* The line stands out: 20 dB over the mix 3 Hz beside it. */
        CHECK(db(tk_tone(y + skip, n - skip, FS, fb) / tk_tone(y + skip, n - skip, FS, fb + 3)) >
              20.0);
        free(y);
    }
}

/* Sample a in [0, n) of a render that differs from b only by one source: a - b is that source.
 * The limiter is the identity below 0.75, so the subtraction is exact when both stay below. */
static float *difference(const float *a, const float *b, size_t n)
{
    float *d = tk_alloc(n * sizeof *d);
    for (size_t i = 0; i < n; i++) d[i] = a[i] - b[i];
    return d;
}

/* The engine: the firing note at 4.5 x 11.72 x 239 / 60 = 210 Hz and its first harmonics stand
 * 20 dB and more above the same mix without the engine before the failure; from 0.2 s after the
 * failure they read as in the mix without the engine (within 0.1 dB), and the whole of the
 * engine's sound (the mix minus the mix without it) is 60 dB below its level before. */
TEST(engine_gone_within_0_2_s_of_the_failure)
{
    const heli_params h = s58();
    audio_synth_def with = def_all(&h), without = with;
    without.sources &= ~(unsigned)AUDIO_SOURCE_ENGINE;
    audio_params run = cruise(&h), failed = run;
    failed.engine_failed = true;
    failed.engine_torque_ratio = 0.0;
    const size_t tf = (size_t)(1.0 * FS), n = (size_t)(2.0 * FS);
    const tk_step st[2] = {{0, run}, {tf, failed}};
    float *a = tk_render(&with, st, 2, n, 0), *b = tk_render(&without, st, 2, n, 0);
    CHECK(tk_peak(a, 0, n) < 0.75 && tk_peak(b, 0, n) < 0.75); /* the subtraction is exact */
    const double ff = h.sound.engine_firings_per_rev * h.sound.engine_gear_ratio *
                      h.rotor_speed_rad_s / (2.0 * UNITS_PI);
    CHECK_NEAR(ff, 210.1, 0.1);
    const size_t w = (size_t)(0.25 * FS), before = tf - w, after = tf + (size_t)(0.2 * FS);
    /* The firing note and its next two harmonics, the engine's strongest lines (the 4th
     * already lies near the 53rd blade-passage harmonic and in the rotor's swish band). */
    for (int k = 1; k <= 3; k++) {
        const double f = k * ff;
        const double a0 = tk_tone(a + before, w, FS, f), b0 = tk_tone(b + before, w, FS, f);
        const double a1 = tk_tone(a + after, w, FS, f), b1 = tk_tone(b + after, w, FS, f);
        printf("  %d x firing %.0f Hz: before %.1f dB over the mix without it, 0.2 s after "
               "%.2f dB\n",
               k, f, db(a0 / b0), db(a1 / b1));
        CHECK(db(a0 / b0) > 20.0);
        CHECK(fabs(db(a1 / b1)) < 0.1);
    }
    float *e = difference(a, b, n);
    const double r0 = tk_rms(e, before, tf), r1 = tk_rms(e, after, n);
    printf("  engine's sound: %.2e rms before, %.2e from 0.2 s after (%.1f dB)\n", r0, r1,
           db(r1 / r0));
    CHECK(db(r1 / r0) < -60.0);
    /* And it winds down, not cut: 10 ms after the failure it is still there (e^(-0.4) of the
     * 25 ms decay, -3.5 dB, and its load share falling: about -5 dB) but falling. */
    const double r10 = tk_rms(e, tf + (size_t)(0.008 * FS), tf + (size_t)(0.012 * FS));
    printf("  10 ms after the failure: %.1f dB\n", db(r10 / r0));
    CHECK(db(r10 / r0) < -1.0 && db(r10 / r0) > -12.0);
    free(a);
    free(b);
    free(e);
}

/* The horn through the flight's own warning (sim/model/low_rotor.h via audio_flight_update):
 * rotor speed falls from 100 % to 85 % over 3 s and rises back over 3 s, rows every 10 ms,
 * engine failed. The warning is on from the first row below 95 % to the first at or above 97 %
 * (two points of hysteresis); the horn's 1150 Hz reads at least half its level in every 20 ms
 * window inside that span (less its 3 ms ramp's 15 ms and one control interval) and no more
 * than the mix without the horn plus 1 % of its level in every window outside it (20 ms
 * after the ramp down, e^(-20/3) = 0.1 %). */
TEST(horn_exactly_while_the_rotor_is_low)
{
    const heli_params h = s58();
    const tk_ramp rp = {.down_s = 0.5, .min_s = 3.5, .min_ratio = 0.85, .up_s = 6.5, .end_s = 7.0};
    const tk_horn r = tk_horn_case(&h, &rp);
    /* The crossings: 95 % at 0.5 + 1 s, 97 % at 3.5 + 2.4 s (rows every 10 ms). */
    CHECK_NEAR(r.t_on, 1.51, 0.011);
    CHECK_NEAR(r.t_off, 5.90, 0.011);
    printf("  horn on %.2f-%.2f s: %d windows present, %d absent, %d wrong\n", r.t_on, r.t_off,
           r.present, r.absent, r.bad);
    CHECK(r.present > 700 && r.absent > 150);
    CHECK(r.bad == 0);
}

/* The click detector. A discontinuity of size D in the output shows as a sample-to-sample step
 * of about D on top of the sound's own steps. Two bounds:
 *  1. Every case: across a parameter change (from the change to 250 ms after it), no step
 *     exceeds 1.5 times the largest step of the sound on either side (the 200 ms before, and
 *     200 ms once the change has settled). The sound's own steps, from its noise and highest
 *     harmonics, are its texture; 50 % above the larger of them leaves room for the two sides
 *     overlapping in the transition. For an event, which has no settled "after", its onset
 *     (the first 5 ms) against the steady sound before and the event's own body (5-200 ms).
 *  2. Changes of level only (horn on/off, engine failure's fade, volume, mute), where the
 *     sound through the change lies between the sound held at either side sample by sample
 *     (the same phases and noise): each step within the larger of those two sounds' steps at
 *     the same sample plus 0.005 (-46 dBFS), the most a gain ramp adds (the horn's 3 ms ramp
 *     moves its gain by 1/144 a sample on a 0.125 peak: 0.0009). This one catches a horn
 *     switched on without its ramp, whose step would be its waveform's value, up to 0.125.
 * Each bound is shown to catch an injected step of twice bound 1 (resp. 0.02 for bound 2). */
typedef struct click_case {
    const char *name;
    audio_params before, after;
    double volume_before, volume_after;
    bool event, level_only;
} click_case;

/* mode 0: before, then after at `at`; 1: before throughout; 2: after throughout. */
static float *click_render(const click_case *c, const audio_synth_def *d, int mode, size_t at,
                           size_t n)
{
    char err[256];
    audio_synth *s = audio_synth_create(d, err, sizeof err);
    float *y = tk_alloc(n * sizeof *y);
    audio_synth_set_params(s, mode == 2 ? &c->after : &c->before);
    audio_synth_set_volume(s, mode == 2 ? c->volume_after : c->volume_before);
    audio_synth_render(s, y, at);
    if (mode == 0) {
        audio_synth_set_params(s, &c->after);
        audio_synth_set_volume(s, c->volume_after);
    } else {
        audio_synth_set_params(s, mode == 2 ? &c->after : &c->before);
    }
    audio_synth_render(s, y + at, n - at);
    audio_synth_destroy(s);
    return y;
}

/* Bound 1: the largest step through the change over the bound (the bound in *bound). */
static double click_ratio_windows(const click_case *c, const float *y, size_t at, double *bound,
                                  bool inject, float *work, size_t n)
{
    const size_t ms = (size_t)(FS / 1000);
    memcpy(work, y, n * sizeof *work);
    const double pre = tk_max_step(work, at - 200 * ms, at);
    const double post = c->event ? tk_max_step(work, at + 5 * ms, at + 200 * ms)
                                 : tk_max_step(work, at + 250 * ms, at + 450 * ms);
    *bound = 1.5 * fmax(pre, post);
    const size_t end = c->event ? at + 5 * ms : at + 250 * ms;
    if (inject) work[at + 2 * ms] += (float)(2.0 * *bound);
    return tk_max_step(work, at, end) / *bound;
}

/* Bound 2: the largest excess of a step over the held sounds' steps, over 0.005. */
static double click_ratio_samples(const float *t, const float *r1, const float *r2, size_t at,
                                  size_t n, bool inject, float *work)
{
    const size_t end = at + (size_t)(0.25 * FS);
    memcpy(work, t, n * sizeof *work);
    if (inject) {
        size_t best = at + 1;
        double quiet = INFINITY;
        for (size_t i = at + 1; i < end; i++) {
            const double m = fmax(fabs(r1[i] - r1[i - 1]), fabs(r2[i] - r2[i - 1]));
            if (m < quiet) quiet = m, best = i;
        }
        work[best] += 0.02f;
    }
    double worst = 0.0;
    for (size_t i = at > 0 ? at : 1; i < end; i++) {
        const double held = fmax(fabs((double)r1[i] - r1[i - 1]), fabs((double)r2[i] - r2[i - 1]));
        const double excess = fabs((double)work[i] - work[i - 1]) - held;
        if (excess > worst) worst = excess;
    }
    return worst / 0.005;
}

TEST(no_clicks_at_parameter_changes_and_events)
{
    const heli_params h = s58();
    const audio_synth_def d = def_all(&h);
    const audio_params base = cruise(&h);
    click_case cases[12];
    int n = 0;
    audio_params p;
#define CASE(nm, b, a, vb, va, ev, lvl) cases[n++] = (click_case){nm, b, a, vb, va, ev, lvl}
    p = base;
    p.rotor_rad_s *= 0.8;
    CASE("rotor 100 -> 80 %", base, p, 1.0, 1.0, false, false);
    CASE("rotor 80 -> 100 %", p, base, 1.0, 1.0, false, false);
    p = base;
    p.engine_failed = true;
    p.engine_torque_ratio = 0.0;
    CASE("engine failure", base, p, 1.0, 1.0, false, false);
    const audio_params failed = p;
    p.low_rotor = true;
    CASE("horn on", failed, p, 1.0, 1.0, false, true);
    CASE("horn off", p, failed, 1.0, 1.0, false, true);
    p = base;
    p.thrust_ratio = 1.5;
    p.inflow_ratio = 0.0;
    CASE("flare: thrust 1 -> 1.5 in the wake (slap)", base, p, 1.0, 1.0, false, false);
    p = base;
    p.airspeed_mps = 0.0;
    CASE("airspeed 60 kt -> 0", base, p, 1.0, 1.0, false, false);
    CASE("volume 1 -> 0.2", base, base, 1.0, 0.2, false, true);
    CASE("mute", base, base, 1.0, 0.0, false, true);
    CASE("unmute", base, base, 0.0, 1.0, false, true);
    p = failed;
    p.touchdown_count = 1;
    p.touchdown_sink_mps = 3.0;
    CASE("touchdown at 3 m/s", failed, p, 1.0, 1.0, true, false);
    p.crash_count = 1;
    CASE("crash", failed, p, 1.0, 1.0, true, false);
#undef CASE
    const size_t at = (size_t)(1.0 * FS), len = (size_t)(1.6 * FS);
    float *work = tk_alloc(len * sizeof *work);
    for (int k = 0; k < n; k++) {
        const click_case *c = &cases[k];
        float *t = click_render(c, &d, 0, at, len);
        double bound;
        const double r = click_ratio_windows(c, t, at, &bound, false, work, len);
        const double ri = click_ratio_windows(c, t, at, &bound, true, work, len);
        printf("  %-42s bound 1 %.4f (%.0f dBFS): largest step %.2f of it, injected %.2f", c->name,
               bound, db(bound), r, ri);
        CHECK_MSG(r <= 1.0, "%s: a click, step %.4f against the bound %.4f", c->name, r * bound,
                  bound);
        CHECK_MSG(ri > 1.0, "%s: bound 1 misses an injected click", c->name);
        if (c->level_only) {
            float *r1 = click_render(c, &d, 1, at, len), *r2 = click_render(c, &d, 2, at, len);
            const double s2 = click_ratio_samples(t, r1, r2, at, len, false, work);
            const double si = click_ratio_samples(t, r1, r2, at, len, true, work);
            printf("; bound 2: %.2f, injected %.2f", s2, si);
            CHECK_MSG(s2 <= 1.0, "%s: a step %.4f above the held sounds'", c->name, s2 * 0.005);
            CHECK_MSG(si > 1.0, "%s: bound 2 misses an injected click", c->name);
            /* A horn switched on without its ramp breaks bound 2 (cut 10 samples after the
             * change, a quarter of the horn's period, away from the zero crossing at 1 s). */
            if (strcmp(c->name, "horn on") == 0) {
                float *cut = tk_alloc(len * sizeof *cut);
                memcpy(cut, r1, (at + 10) * sizeof *cut);
                memcpy(cut + at + 10, r2 + at + 10, (len - at - 10) * sizeof *cut);
                const double sc = click_ratio_samples(cut, r1, r2, at, len, false, work);
                printf("; switched without a ramp: %.1f", sc);
                CHECK(sc > 1.0);
                free(cut);
            }
            free(r1);
            free(r2);
        }
        printf("\n");
        free(t);
    }
    free(work);
}

/* The same parameter sequence gives the same samples, bit for bit, whatever the block sizes
 * of the renders between the changes: a scripted flight (failure, horn, slap, touchdown,
 * crash) every 10 ms, rendered whole and in blocks of 1, 7, 64 and 373 samples. */
TEST(block_size_invariance)
{
    const heli_params h = s58();
    const audio_synth_def d = def_all(&h);
    enum { STEPS = 150 };
    tk_step st[STEPS];
    for (int k = 0; k < STEPS; k++) {
        audio_params p = cruise(&h);
        const double t = k * 0.01;
        p.rotor_rad_s *= 1.0 - 0.2 * sin(t * 3.0) * (t > 0.2);
        p.thrust_ratio = 1.0 + 0.4 * sin(t * 5.0);
        p.inflow_ratio = 0.02 * cos(t * 4.0);
        p.airspeed_mps = 30.0 + 10.0 * t;
        p.engine_failed = t > 0.3;
        p.engine_torque_ratio = t > 0.3 ? 0.0 : 0.6;
        p.low_rotor = t > 0.5 && t < 1.1;
        p.touchdown_count = t > 0.9;
        p.touchdown_sink_mps = 2.5;
        p.crash_count = t > 1.2;
        st[k] = (tk_step){(size_t)(k * 480), p};
    }
    const size_t n = STEPS * 480;
    float *ref = tk_render(&d, st, STEPS, n, 0);
    const size_t blocks[4] = {1, 7, 64, 373};
    for (int b = 0; b < 4; b++) {
        float *y = tk_render(&d, st, STEPS, n, blocks[b]);
        CHECK_MSG(memcmp(y, ref, n * sizeof *y) == 0, "blocks of %zu differ", blocks[b]);
        free(y);
    }
    /* Not trivially silent: the script sounds. */
    CHECK(tk_rms(ref, 0, n) > 0.01);
    free(ref);
}

/* Events: each increase of a count starts one sound, its peak in proportion to the sink rate;
 * the first block adopts the counts it finds (a render that starts after a touchdown makes no
 * thump); the thump alone, isolated from the rest of the mix. */
TEST(touchdown_thump_scales_with_sink_rate)
{
    const heli_params h = s58();
    audio_synth_def d = def_all(&h);
    d.sources = AUDIO_SOURCE_TOUCHDOWN;
    audio_params p;
    audio_params_hover(&p, &h);
    const size_t at = 4800, n = 48000;
    double peaks[3];
    const double sinks[3] = {1.0, 2.0, 4.0};
    for (int k = 0; k < 3; k++) {
        audio_params q = p;
        q.touchdown_count = 1;
        q.touchdown_sink_mps = sinks[k];
        const tk_step st[2] = {{0, p}, {at, q}};
        float *y = tk_render(&d, st, 2, n, 0);
        CHECK(tk_peak(y, 0, at) == 0.0);
        peaks[k] = tk_peak(y, at, n);
        free(y);
    }
    /* Linear in the sink rate: the reference 8 ft/s = 2.44 m/s gives -6 dBFS. The peak of the
     * 42 Hz thump with its noise lies within 20 % of the envelope's (a sine's peak need not
     * coincide with the envelope's). */
    CHECK_REL(peaks[1] / peaks[0], 2.0, 0.15);
    CHECK_REL(peaks[2] / peaks[1], 2.0, 0.15);
    CHECK_REL(peaks[1], 0.5012 * 2.0 / h.touchdown_w_max_mps, 0.2);
    /* A render starting after the touchdown: no thump. */
    audio_params q = p;
    q.touchdown_count = 1;
    q.touchdown_sink_mps = 3.0;
    const tk_step late[1] = {{0, q}};
    float *y = tk_render(&d, late, 1, n, 0);
    CHECK(tk_peak(y, 0, n) == 0.0);
    free(y);
}

/* A lesson's warning chime: nothing until its count rises, then G6 (1568 Hz) at its -14 dBFS
 * peak and C7 (2093 Hz) 120 ms later, both 60 dB down 1.35 s after the first (the second's
 * 1.23 s: 8.2 decay constants of 150 ms, -71 dB, and the first's tail with it); no click at
 * its start (3 ms rise); a render that starts after it: silence. */
TEST(callout_chime_two_notes_at_their_level)
{
    const heli_params h = s58();
    audio_synth_def d = def_all(&h);
    d.sources = AUDIO_SOURCE_CHIME;
    const double fs = d.sample_rate_hz;
    audio_params p;
    audio_params_hover(&p, &h);
    audio_params q = p;
    q.chime_count = 1;
    const size_t at = 4800, n = 4800 + 96000;
    const tk_step st[2] = {{0, p}, {at, q}};
    float *y = tk_render(&d, st, 2, n, 0);
    CHECK(tk_peak(y, 0, at) == 0.0);
    /* The first note alone over 0-110 ms; both after 130 ms, the second louder by then. */
    const size_t w1 = (size_t)(0.11 * fs), w2 = (size_t)(0.13 * fs);
    const double a1 = tk_tone(y + at, w1, fs, 1568.0), b1 = tk_tone(y + at, w1, fs, 2093.0);
    const double b2 = tk_tone(y + at + w2, w1, fs, 2093.0);
    CHECK_MSG(a1 > 0.05 && b1 < 0.01 * a1, "first note %.4f, second %.4f", a1, b1);
    CHECK_MSG(b2 > 0.05, "second note %.4f", b2);
    /* The peak: each note's 0.1995 (-14 dBFS), the second on the first's tail (120 ms of its
     * 150 ms decay: 0.45 of it) at most. */
    const double peak = tk_peak(y, at, n);
    CHECK_MSG(peak > 0.19 && peak < 0.1995 * 1.46, "peak %.4f", peak);
    CHECK(tk_max_step(y, at, at + 480) < 0.05); /* the 3 ms rise: no click */
    CHECK(tk_peak(y, at + (size_t)(1.35 * fs), n) < 0.1995 * 1e-3);
    free(y);
    /* A render that starts after the chime: silence, as for the thump. */
    const tk_step late[1] = {{0, q}};
    y = tk_render(&d, late, 1, 48000, 0);
    CHECK(tk_peak(y, 0, 48000) == 0.0);
    free(y);
}

TEST(bad_input_is_refused)
{
    const heli_params h = s58();
    audio_synth_def d = def_all(&h);
    char err[256];
    d.sample_rate_hz = 4000;
    CHECK(audio_synth_create(&d, err, sizeof err) == NULL && strstr(err, "sample rate"));
    d = def_all(&h);
    d.sound.horn_hz = NAN;
    CHECK(audio_synth_create(&d, err, sizeof err) == NULL && strstr(err, "horn_hz"));
    d = def_all(&h);
    audio_synth *s = audio_synth_create(&d, err, sizeof err);
    CHECK(s != NULL);
    audio_params p = cruise(&h), bad = p;
    CHECK(audio_synth_set_params(s, &p) == 0);
    bad.rotor_rad_s = NAN;
    CHECK(audio_synth_set_params(s, &bad) == -1 && audio_params_check(&bad));
    bad = p;
    bad.blade_count = 0;
    CHECK(audio_synth_set_params(s, &bad) == -1);
    bad = p;
    bad.rotor_nominal_rad_s = 0.0;
    CHECK(audio_synth_set_params(s, &bad) == -1);
    /* A refused block changes nothing: the output is that of the good one. */
    float y[4800];
    audio_synth_render(s, y, 4800);
    for (int i = 0; i < 4800; i++) CHECK(isfinite(y[i]) && fabs(y[i]) <= 1.0f);
    CHECK(audio_synth_samples(s) == 4800 && audio_synth_sample_rate(s) == 48000);
    audio_synth_destroy(s);
}

/* The sound stays inside full scale through the loudest moment (flare with slap, horn, crash)
 * and is never silent while the rotor turns. */
TEST(levels_within_full_scale)
{
    const heli_params h = s58();
    const audio_synth_def d = def_all(&h);
    audio_params p = cruise(&h), q;
    p.thrust_ratio = 1.5;
    p.inflow_ratio = 0.0;
    p.low_rotor = true;
    q = p;
    q.touchdown_count = 1;
    q.touchdown_sink_mps = 10.0;
    q.crash_count = 1;
    const tk_step st[2] = {{0, p}, {24000, q}};
    float *y = tk_render(&d, st, 2, 96000, 0);
    const double before = tk_peak(y, 4800, 24000), after = tk_peak(y, 24000, 96000);
    printf("  peaks: flare with slap and horn %.3f, crash %.3f\n", before, after);
    CHECK(before < 1.0 && after <= 1.0);
    CHECK(tk_rms(y, 4800, 24000) > 0.05);
    free(y);
}

int main(void)
{
    RUN(blade_passage_frequency);
    RUN(engine_gone_within_0_2_s_of_the_failure);
    RUN(horn_exactly_while_the_rotor_is_low);
    RUN(no_clicks_at_parameter_changes_and_events);
    RUN(block_size_invariance);
    RUN(touchdown_thump_scales_with_sink_rate);
    RUN(callout_chime_two_notes_at_their_level);
    RUN(bad_input_is_refused);
    RUN(levels_within_full_scale);
    return TESTKIT_DONE();
}
