/* test_audio_device.c: the live path without a sound card, through SDL's disk audio driver
 * (SDL_AUDIODRIVER=disk writes what the device would play to SDL_DISKAUDIOFILE, one buffer
 * every SDL_DISKAUDIODELAY ms): the callback's output is the offline synthesis of the same
 * parameter block, sample for sample and so by spectrum too; the volume and mute apply; late
 * callbacks count as underruns; publishing while it plays is safe; no audio device gives NULL
 * and a message. */
#include "audio_testkit.h"
#include "files/files_testkit.h"
#include "testkit.h"

#include <SDL.h>

#include "audio/device.h"
#include "sim/model/units.h"

typedef struct fixture {
    char *dir;
} fixture;

static audio_params block(const heli_params *h)
{
    audio_params p = tk_cruise(h);
    p.low_rotor = true; /* the horn too, so that every tonal source is compared */
    return p;
}

/* Waits (in wall time, at most 60 s on a loaded machine) until the device has played `frames`. */
static bool wait_frames(audio_device *dev, uint64_t frames)
{
    for (int i = 0; i < 30000; i++) {
        audio_device_stats st;
        audio_device_stats_get(dev, &st);
        if (st.frames >= frames) return true;
        SDL_Delay(2);
    }
    return false;
}

static uint64_t frames_now(audio_device *dev)
{
    audio_device_stats st;
    audio_device_stats_get(dev, &st);
    return st.frames;
}

FX_TEST(no_device_gives_null_and_a_message)
{
    setenv("SDL_AUDIODRIVER", "no-such-driver", 1);
    heli_params h;
    heli_params_s58(&h);
    audio_device_def dd;
    audio_device_def_default(&dd);
    audio_synth_def sd;
    audio_synth_def_default(&sd, &h);
    char msg[256] = "";
    audio_device *dev = audio_device_open(&dd, &sd, msg, sizeof msg);
    CHECK(dev == NULL);
    printf("  message: %s\n", msg);
    CHECK(strstr(msg, "audio") != NULL && strlen(msg) > 20);
    audio_device_close(NULL); /* harmless */
    /* A bad definition is refused before SDL is touched. */
    dd.buffer_frames = 500;
    CHECK(audio_device_open(&dd, &sd, msg, sizeof msg) == NULL && strstr(msg, "power of two"));
}

static bool disk_driver_present(void)
{
    for (int i = 0; i < SDL_GetNumAudioDrivers(); i++)
        if (strcmp(SDL_GetAudioDriver(i), "disk") == 0) return true;
    return false;
}

/* Opens the default device on SDL's disk driver writing fx->dir/name, a buffer every delay_ms;
 * the synthesis is the S-58's. NULL (a failed check) if it cannot. */
static audio_device *open_disk(const fixture *fx, const char *name, const char *delay_ms,
                               heli_params *h, audio_synth_def *sd, char **raw)
{
    *raw = tk_path(fx->dir, name);
    setenv("SDL_AUDIODRIVER", "disk", 1);
    setenv("SDL_DISKAUDIOFILE", *raw, 1);
    setenv("SDL_DISKAUDIODELAY", delay_ms, 1);
    heli_params_s58(h);
    audio_device_def dd;
    audio_device_def_default(&dd);
    audio_synth_def_default(sd, h);
    char msg[256];
    audio_device *dev = audio_device_open(&dd, sd, msg, sizeof msg);
    CHECK_MSG(dev != NULL, "%s", msg);
    return dev;
}

static float *read_raw(const char *path, int channels, size_t *frames, bool *same_channels)
{
    size_t n = 0;
    char *raw = tk_read(path, &n);
    *frames = n / (sizeof(float) * (size_t)channels);
    float *mono = tk_alloc(*frames * sizeof *mono);
    *same_channels = true;
    for (size_t i = 0; i < *frames; i++) {
        float v[8];
        memcpy(v, raw + i * sizeof(float) * (size_t)channels, sizeof(float) * (size_t)channels);
        mono[i] = v[0];
        for (int c = 1; c < channels; c++)
            if (memcmp(&v[c], &v[0], sizeof v[0]) != 0) *same_channels = false;
    }
    free(raw);
    return mono;
}

/* Where a volume change took effect in the output: the first 512-frame buffer from `from` on
 * whose level against the offline synthesis ref (the same samples at volume 1, from frame ref0
 * of y) is below `below`.
 * The callback applies a change at its next buffer, but the disk driver plays on at 10x real
 * time while the test's thread may be descheduled on a loaded machine (ASan, other jobs), so
 * the onset is found in the output rather than assumed at the frame count read before the call;
 * the tests check that it never comes before that call. n if none. */
static size_t level_onset(const float *y, const float *ref, size_t ref0, size_t from, size_t n,
                          double below)
{
    for (size_t k = from; k + 512 <= n; k += 512) {
        double yy = 0.0, rr = 0.0;
        for (size_t i = k; i < k + 512; i++)
            yy += (double)y[i] * y[i], rr += (double)ref[i - ref0] * ref[i - ref0];
        if (rr > 0.0 && sqrt(yy / rr) < below) return k;
    }
    return n;
}

FX_TEST(disk_driver_plays_the_offline_synthesis)
{
    CHECK_MSG(disk_driver_present(), "SDL has no disk audio driver");
    if (!disk_driver_present()) return;
    heli_params h;
    audio_synth_def sd;
    char *raw;
    /* A 10.7 ms buffer every 1 ms: 10x real time. */
    audio_device *dev = open_disk(fx, "out.raw", "1", &h, &sd, &raw);
    if (!dev) {
        free(raw);
        return;
    }
    const audio_params p = block(&h);
    CHECK(audio_device_publish(dev, &p) == 0);
    audio_params bad = p;
    bad.rotor_rad_s = NAN;
    CHECK(audio_device_publish(dev, &bad) == -1);
    const uint64_t fs = 48000;
    CHECK(wait_frames(dev, 2 * fs));
    const uint64_t f1 = frames_now(dev);
    audio_device_set_volume(dev, 0.5);
    CHECK(wait_frames(dev, f1 + fs / 2));
    const uint64_t f2 = frames_now(dev);
    audio_device_set_muted(dev, true);
    CHECK(wait_frames(dev, f2 + fs));
    audio_device_stats st;
    audio_device_stats_get(dev, &st);
    audio_device_close(dev);
    printf("  %llu callbacks, %llu frames, %llu blocks, %llu late; longest callback %.2f ms; "
           "%d Hz, %d channels, %d frames a buffer\n",
           (unsigned long long)st.callbacks, (unsigned long long)st.frames,
           (unsigned long long)st.blocks, (unsigned long long)st.underruns, 1e3 * st.callback_max_s,
           st.sample_rate_hz, st.channels, st.buffer_frames);
    CHECK(st.sample_rate_hz == 48000 && st.channels == 2 && st.buffer_frames == 512);
    /* The counters are read while the device may be in a callback: frames may lead by one. */
    CHECK(st.blocks == 1 && st.callbacks * 512 <= st.frames &&
          st.frames <= (st.callbacks + 1) * 512);
    /* At 1 ms a buffer no callback should be late; a loaded machine may delay a few. */
    CHECK(st.underruns * 2 <= st.callbacks);

    size_t n;
    bool same;
    float *y = read_raw(raw, st.channels, &n, &same);
    CHECK(same);
    CHECK(n >= st.frames);
    /* Silence until the callback took the block, at a buffer's start. */
    size_t s0 = 0;
    while (s0 < n && y[s0] == 0.0f) s0++;
    s0 -= s0 % 512;
    CHECK(s0 < f1);
    /* The offline synthesis of the same block from that sample on. */
    const size_t len = (size_t)(f1 - s0);
    const tk_step one[1] = {{0, p}};
    float *ref = tk_render(&sd, one, 1, n - s0, 0);
    CHECK_MSG(memcmp(y + s0, ref, len * sizeof *y) == 0, "the callback's samples differ");
    /* By spectrum over 1 s from 0.2 s in: blade passage, tail rotor, firing note, horn. */
    const double fb = h.blade_count * h.rotor_speed_rad_s / (2 * UNITS_PI);
    const double lines[4] = {
        fb, fb * h.sound.tail_rotor_blade_count * h.sound.tail_rotor_gear_ratio / h.blade_count,
        h.sound.engine_firings_per_rev * h.sound.engine_gear_ratio * h.rotor_speed_rad_s /
            (2 * UNITS_PI),
        h.sound.horn_hz};
    const size_t w0 = s0 + fs / 5, wn = fs;
    CHECK(w0 + wn <= f1);
    for (int k = 0; k < 4; k++) {
        const double a = tk_tone(y + w0, wn, 48000, lines[k]);
        const double b = tk_tone(ref + (w0 - s0), wn, 48000, lines[k]);
        printf("  %7.2f Hz: live %.4f, offline %.4f\n", lines[k], a, b);
        CHECK(a > 1e-3);
        CHECK_NEAR(20 * log10(a / b), 0.0, 0.01); /* the same samples: the same spectrum */
    }
    /* Volume 0.5: the output leaves volume 1 (found in it: never before the call, f1 less the
     * buffer the counter may lead by), settled 0.2 s on (20 ms glide: e^-10): every line at
     * half the offline one, within 0.05 dB, until the mute. */
    const size_t kv = level_onset(y, ref, s0, s0, n, 0.999),
                 km = level_onset(y, ref, s0, kv + 512, n, 0.45);
    printf("  volume from frame %zu (asked at %llu), mute from %zu (asked at %llu)\n", kv,
           (unsigned long long)f1, km, (unsigned long long)f2);
    CHECK(kv + 512 >= f1 && kv < f2);
    CHECK(km + 512 >= f2 && km < n);
    const size_t v0 = kv + 512 + fs / 5, vn = fs / 4;
    CHECK(v0 + vn <= km);
    for (int k = 0; k < 4 && v0 + vn <= km; k++) {
        const double a = tk_tone(y + v0, vn, 48000, lines[k]);
        const double b = tk_tone(ref + (v0 - s0), vn, 48000, lines[k]);
        CHECK_NEAR(20 * log10(a / b), 20 * log10(0.5), 0.05);
    }
    /* Muted: silent 0.3 s after (the glide from 0.5: 0.5 e^-15 = 1.5e-7). */
    const size_t m0 = km + 512 + (size_t)(0.3 * fs);
    CHECK(m0 < n && tk_peak(y, m0, n) < 1e-5);
    CHECK(tk_peak(y, (size_t)f2 - fs / 10, (size_t)f2) > 0.05); /* not silent before */
    free(ref);
    free(y);
    free(raw);
}

/* With a buffer of 10.7 ms written every 40 ms, every callback after the first comes late. */
FX_TEST(late_callbacks_count_as_underruns)
{
    if (!disk_driver_present()) return;
    heli_params h;
    audio_synth_def sd;
    char *raw;
    audio_device *dev = open_disk(fx, "slow.raw", "40", &h, &sd, &raw);
    if (!dev) {
        free(raw);
        return;
    }
    CHECK(wait_frames(dev, 8 * 512));
    audio_device_stats st;
    audio_device_stats_get(dev, &st);
    audio_device_close(dev);
    printf("  %llu callbacks, %llu late\n", (unsigned long long)st.callbacks,
           (unsigned long long)st.underruns);
    CHECK(st.callbacks >= 8 && st.underruns + 2 >= st.callbacks);
    unlink(raw);
    free(raw);
}

/* The main thread publishing block after block while the callback plays (the triple buffer
 * under contention): the callback takes some of them, never more than were published, and
 * its output stays finite and within full scale. (Built with -fsanitize=thread, this test
 * reports no race.) */
FX_TEST(publishing_while_playing)
{
    if (!disk_driver_present()) return;
    heli_params h;
    audio_synth_def sd;
    char *raw;
    audio_device *dev = open_disk(fx, "busy.raw", "1", &h, &sd, &raw);
    if (!dev) {
        free(raw);
        return;
    }
    audio_params p = block(&h);
    uint64_t published = 0;
    int refused = 0;
    for (int k = 0; k < 200000 && frames_now(dev) < 48000; k++) {
        p.rotor_rad_s = h.rotor_speed_rad_s * (0.8 + 0.2 * (k % 100) / 100.0);
        p.low_rotor = (k / 500) % 2;
        refused += audio_device_publish(dev, &p) != 0;
        published++;
        if (k % 64 == 0) SDL_Delay(0);
    }
    CHECK(refused == 0);
    CHECK(wait_frames(dev, 48000));
    audio_device_set_volume(dev, 0.7);
    audio_device_stats st;
    audio_device_stats_get(dev, &st);
    audio_device_close(dev);
    printf("  %llu published, %llu taken in %llu callbacks\n", (unsigned long long)published,
           (unsigned long long)st.blocks, (unsigned long long)st.callbacks);
    CHECK(st.blocks >= 2 && st.blocks <= published && st.blocks <= st.callbacks);
    size_t n;
    bool same;
    float *y = read_raw(raw, st.channels, &n, &same);
    bool ok = n > 0;
    for (size_t i = 0; i < n; i++) ok = ok && isfinite(y[i]) && fabsf(y[i]) <= 1.0f;
    CHECK(ok && same);
    free(y);
    free(raw);
}

int main(void)
{
    fixture fx = {tk_tmpdir()};
    FX_RUN(no_device_gives_null_and_a_message, &fx);
    FX_RUN(disk_driver_plays_the_offline_synthesis, &fx);
    FX_RUN(late_callbacks_count_as_underruns, &fx);
    FX_RUN(publishing_while_playing, &fx);
    tk_rmtree(fx.dir);
    free(fx.dir);
    return TESTKIT_DONE();
}
