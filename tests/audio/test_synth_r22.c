/* test_synth_r22.c: the light trainer's sound by spectrum (scenarios/helicopters/r22.json), as
 * test_synth.c hears the S-58's: the two-bladed rotor's blade passage, the tail rotor, the
 * four-cylinder Lycoming's firing note and the horn at its 97 % threshold. All offline at 48 kHz.
 *
 * The R22's numbers, from its file (each note gives its source): 2 blades at 510 rpm, 17.0 Hz;
 * the tail rotor's 2 blades at 47/11 x 3/2 = 6.409 turns per rotor turn, 108.9 Hz; the engine at
 * 47/11 / 0.8536 = 5.006 crankshaft turns per rotor turn (2553 rpm) firing twice a turn, 85.1 Hz;
 * the horn on below 97 %, off again at 99 %. */
#include "audio_testkit.h"
#include "testkit.h"
#include "trainer_testkit.h"

#include "audio/flight.h"
#include "audio/synth.h"
#include "sim/model/units.h"

#define FS 48000.0

static double db(double ratio)
{
    return 20.0 * log10(ratio);
}

/* The blade passage within 1 % of b Omega / 2 pi at 100 % and 80 % rotor speed, the strongest
 * component within +-5 % of it over 2 s of the whole mix at 60 kt, 20 dB above the mix 3 Hz
 * beside it; the tail rotor's line within 1 % likewise (the main rotor's 6th and 7th harmonics
 * lie 7 Hz and more away, outside +-2 %). */
TEST(blade_passage_and_tail_rotor)
{
    const heli_params h = tk_r22();
    audio_synth_def d;
    audio_synth_def_default(&d, &h);
    const double ratios[2] = {1.0, 0.8};
    for (int k = 0; k < 2; k++) {
        audio_params p = tk_cruise(&h);
        p.rotor_rad_s = ratios[k] * h.rotor_speed_rad_s;
        p.engine_failed = k == 1;
        p.engine_torque_ratio = k == 1 ? 0.0 : 0.65;
        const tk_step st[1] = {{0, p}};
        const size_t n = (size_t)(2.5 * FS), skip = (size_t)(0.5 * FS);
        float *y = tk_render(&d, st, 1, n, 0);
        const double fb = h.blade_count * p.rotor_rad_s / (2.0 * UNITS_PI);
        const double got = tk_peak_hz(y + skip, n - skip, FS, 0.95 * fb, 1.05 * fb);
        printf("  rotor %.0f %%: blade passage %.3f Hz, measured %.3f Hz (%+.3f %%)\n",
               100 * ratios[k], fb, got, 100 * (got / fb - 1));
        CHECK_REL(got, fb, 0.01);
        if (k == 0) CHECK_NEAR(fb, 17.0, 1e-9);
        CHECK(db(tk_tone(y + skip, n - skip, FS, fb) / tk_tone(y + skip, n - skip, FS, fb + 3)) >
              20.0);
        const double ft = h.sound.tail_rotor_blade_count * h.sound.tail_rotor_gear_ratio *
                          p.rotor_rad_s / (2.0 * UNITS_PI);
        if (k == 0) CHECK_NEAR(ft, 108.95, 0.01);
        const double gt = tk_peak_hz(y + skip, n - skip, FS, 0.98 * ft, 1.02 * ft);
        printf("  rotor %.0f %%: tail rotor %.3f Hz, measured %.3f Hz\n", 100 * ratios[k], ft, gt);
        CHECK_REL(gt, ft, 0.01);
        free(y);
    }
}

/* The firing note: the engine alone (the mix less the mix without it: exact while both stay
 * under the limiter's knee) has its strongest line within 1 % of 85.1 Hz over 60-110 Hz, and
 * its second harmonic at 170 Hz; in the mix, the engine stands 6 dB and more above the mix
 * without it at the note, at least doubling what is there (the rotor's 5th blade-passage
 * harmonic lies 0.1 Hz from it, so the S-58's 20 dB cannot be asked: the Lycoming fires 10.01
 * times a rotor turn, the rotor's blades pass twice; measured 10.8 dB). After the failure it is
 * gone: 60 dB down from 0.2 s on. */
TEST(firing_note_of_the_four_cylinder)
{
    const heli_params h = tk_r22();
    audio_synth_def with, without;
    audio_synth_def_default(&with, &h);
    without = with;
    without.sources &= ~(unsigned)AUDIO_SOURCE_ENGINE;
    audio_params run = tk_cruise(&h), failed = run;
    failed.engine_failed = true;
    failed.engine_torque_ratio = 0.0;
    const size_t tf = (size_t)(2.5 * FS), n = (size_t)(3.5 * FS), skip = (size_t)(0.5 * FS);
    const tk_step st[2] = {{0, run}, {tf, failed}};
    float *a = tk_render(&with, st, 2, n, 0), *b = tk_render(&without, st, 2, n, 0);
    CHECK(tk_peak(a, 0, n) < 0.75 && tk_peak(b, 0, n) < 0.75);
    float *e = tk_alloc(n * sizeof *e);
    for (size_t i = 0; i < n; i++) e[i] = a[i] - b[i];
    const double ff = h.sound.engine_firings_per_rev * h.sound.engine_gear_ratio *
                      h.rotor_speed_rad_s / (2.0 * UNITS_PI);
    CHECK_NEAR(ff, 85.1, 0.05);
    CHECK_NEAR(60.0 * h.sound.engine_gear_ratio * h.rotor_speed_rad_s / (2.0 * UNITS_PI), 2553.0,
               1.0);
    const double got = tk_peak_hz(e + skip, tf - skip, FS, 60.0, 110.0);
    const double got2 = tk_peak_hz(e + skip, tf - skip, FS, 0.95 * 2 * ff, 1.05 * 2 * ff);
    const double in_mix =
        db(tk_tone(a + skip, tf - skip, FS, ff) / tk_tone(b + skip, tf - skip, FS, ff));
    printf("  firing note %.2f Hz, measured %.2f Hz; 2nd harmonic %.2f Hz; %.1f dB over the mix "
           "without the engine\n",
           ff, got, got2, in_mix);
    CHECK_REL(got, ff, 0.01);
    CHECK_REL(got2, 2.0 * ff, 0.01);
    CHECK(in_mix > 6.0);
    const double r0 = tk_rms(e, skip, tf), r1 = tk_rms(e, tf + (size_t)(0.2 * FS), n);
    printf("  engine's sound after the failure: %.1f dB\n", db(r1 / r0));
    CHECK(db(r1 / r0) < -60.0);
    free(a);
    free(b);
    free(e);
}

/* The horn through the flight's own warning: the rotor from 100 % down to 92 % over 2 s and
 * back over 2 s, rows every 10 ms, engine failed. On from the first row below 97 % (0.5 + 0.75
 * s) to the first at or above 99 % (2.5 + 1.75 s), and heard at its pitch just then: in every
 * 20 ms window inside that span (less the 3 ms ramp and a row) at half its level or more, in
 * every window 20 ms clear of it no more than the mix without the horn plus 1 % of its level. */
TEST(horn_at_97_percent)
{
    const heli_params h = tk_r22();
    CHECK_NEAR(h.low_rotor_warning_ratio, 0.97, 0.0);
    const tk_ramp rp = {.down_s = 0.5, .min_s = 2.5, .min_ratio = 0.92, .up_s = 4.5, .end_s = 5.0};
    const tk_horn r = tk_horn_case(&h, &rp);
    printf("  horn on at %.2f s, off at %.2f s: %d windows with it, %d without, %d wrong\n", r.t_on,
           r.t_off, r.present, r.absent, r.bad);
    CHECK_NEAR(r.t_on, 1.26, 0.011);
    CHECK_NEAR(r.t_off, 4.25, 0.011);
    CHECK(r.present > 500 && r.absent > 300);
    CHECK(r.bad == 0);
}

int main(void)
{
    RUN(blade_passage_and_tail_rotor);
    RUN(firing_note_of_the_four_cylinder);
    RUN(horn_at_97_percent);
    return TESTKIT_DONE();
}
