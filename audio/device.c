/* device.c: the SDL2 audio shell around the synthesis (device.h). */
#include "audio/device.h"

#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <SDL.h>

#define FRESH        4u /* the middle slot holds a block the callback has not taken */
#define SLOT_MASK    3u
#define TAU_VOLUME_S 0.020
#define LATE_PERIODS 1.5

struct audio_device {
    SDL_AudioDeviceID id;
    audio_synth *synth;
    float *mono; /* scratch, buffer_frames */
    int rate, channels, buffer_frames;
    double period_s;
    /* triple buffer */
    audio_params slots[3];
    unsigned back;   /* the writer's slot (main thread only) */
    unsigned front;  /* the callback's slot (audio thread only) */
    atomic_uint mid; /* the third slot, | FRESH when it holds a new block */
    /* controls */
    atomic_uint volume_bits; /* a float's bits */
    atomic_bool muted;
    /* the callback's own */
    double perf_hz;
    uint64_t last_start;
    /* counters (written by the callback, read by anyone) */
    atomic_uint_fast64_t callbacks, frames, underruns, blocks;
    atomic_uint_fast64_t callback_max_ns;
};

void audio_device_def_default(audio_device_def *d)
{
    memset(d, 0, sizeof *d);
    d->sample_rate_hz = AUDIO_SAMPLE_RATE_DEFAULT;
    d->buffer_frames = 512;
    d->channels = 2;
    d->volume = 1.0;
}

static float volume_get(const audio_device *dev)
{
    const unsigned bits = atomic_load_explicit(&dev->volume_bits, memory_order_relaxed);
    float v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

static void callback(void *userdata, Uint8 *stream, int len)
{
    audio_device *dev = userdata;
    const uint64_t start = SDL_GetPerformanceCounter();
    if (dev->last_start != 0) {
        const double gap = (double)(start - dev->last_start) / dev->perf_hz;
        if (gap > LATE_PERIODS * dev->period_s)
            atomic_fetch_add_explicit(&dev->underruns, 1, memory_order_relaxed);
    }
    dev->last_start = start;

    if (atomic_load_explicit(&dev->mid, memory_order_relaxed) & FRESH) {
        const unsigned prev = atomic_exchange_explicit(&dev->mid, dev->front, memory_order_acq_rel);
        dev->front = prev & SLOT_MASK;
        audio_synth_set_params(dev->synth, &dev->slots[dev->front]);
        atomic_fetch_add_explicit(&dev->blocks, 1, memory_order_relaxed);
    }

    audio_synth_set_volume(dev->synth, atomic_load_explicit(&dev->muted, memory_order_relaxed)
                                           ? 0.0
                                           : (double)volume_get(dev));
    float *out = (float *)(void *)stream;
    const int ch = dev->channels;
    const size_t frames = (size_t)len / (sizeof(float) * (size_t)ch);
    for (size_t done = 0; done < frames;) {
        size_t k = frames - done;
        if (k > (size_t)dev->buffer_frames) k = (size_t)dev->buffer_frames;
        audio_synth_render(dev->synth, dev->mono, k);
        for (size_t i = 0; i < k; i++)
            for (int c = 0; c < ch; c++) out[(done + i) * (size_t)ch + (size_t)c] = dev->mono[i];
        done += k;
    }
    atomic_fetch_add_explicit(&dev->frames, frames, memory_order_relaxed);
    atomic_fetch_add_explicit(&dev->callbacks, 1, memory_order_relaxed);
    const uint64_t ns =
        (uint64_t)(1e9 * (double)(SDL_GetPerformanceCounter() - start) / dev->perf_hz);
    if (ns > atomic_load_explicit(&dev->callback_max_ns, memory_order_relaxed))
        atomic_store_explicit(&dev->callback_max_ns, ns, memory_order_relaxed);
}

static void set_volume_bits(audio_device *dev, float v)
{
    unsigned bits;
    memcpy(&bits, &v, sizeof bits);
    atomic_store_explicit(&dev->volume_bits, bits, memory_order_relaxed);
}

static float clamp_volume(double v)
{
    return (float)(v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v);
}

audio_device *audio_device_open(const audio_device_def *d, const audio_synth_def *sd, char *err,
                                size_t err_size)
{
    _Static_assert(sizeof(float) == sizeof(unsigned), "the volume's bits fit an atomic_uint");
    if (d->channels < 1 || d->channels > 2 || d->buffer_frames < 64 || d->buffer_frames > 8192 ||
        (d->buffer_frames & (d->buffer_frames - 1)) != 0 || !isfinite(d->volume)) {
        snprintf(err, err_size,
                 "audio device definition: 1 or 2 channels, a buffer of 64 to 8192 frames (a "
                 "power of two) and a finite volume");
        return NULL;
    }
    if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
        snprintf(err, err_size, "cannot start SDL audio: %s", SDL_GetError());
        return NULL;
    }
    audio_device *dev = calloc(1, sizeof *dev);
    if (!dev) {
        snprintf(err, err_size, "out of memory");
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
        return NULL;
    }
    atomic_init(&dev->mid, 2u);
    dev->back = 0;
    dev->front = 1;
    atomic_init(&dev->volume_bits, 0u);
    set_volume_bits(dev, clamp_volume(d->volume));
    atomic_init(&dev->muted, d->muted);
    atomic_init(&dev->callbacks, 0);
    atomic_init(&dev->frames, 0);
    atomic_init(&dev->underruns, 0);
    atomic_init(&dev->blocks, 0);
    atomic_init(&dev->callback_max_ns, 0);
    dev->perf_hz = (double)SDL_GetPerformanceFrequency();

    SDL_AudioSpec want, have;
    SDL_zero(want);
    want.freq = d->sample_rate_hz;
    want.format = AUDIO_F32SYS;
    want.channels = (Uint8)d->channels;
    want.samples = (Uint16)d->buffer_frames;
    want.callback = callback;
    want.userdata = dev;
    dev->id =
        SDL_OpenAudioDevice(d->device_name, 0, &want, &have,
                            SDL_AUDIO_ALLOW_FREQUENCY_CHANGE | SDL_AUDIO_ALLOW_CHANNELS_CHANGE |
                                SDL_AUDIO_ALLOW_SAMPLES_CHANGE);
    if (dev->id == 0) {
        snprintf(err, err_size, "cannot open the audio device %s%s%s: %s",
                 d->device_name ? "'" : "", d->device_name ? d->device_name : "(the default)",
                 d->device_name ? "'" : "", SDL_GetError());
        free(dev);
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
        return NULL;
    }
    /* The callback is not running yet (the device starts paused). */
    dev->rate = have.freq;
    dev->channels = have.channels;
    dev->buffer_frames = have.samples;
    dev->period_s = (double)have.samples / have.freq;
    audio_synth_def s = *sd;
    s.sample_rate_hz = have.freq;
    s.volume = d->muted ? 0.0 : clamp_volume(d->volume);
    dev->synth = audio_synth_create(&s, err, err_size);
    dev->mono = malloc((size_t)have.samples * sizeof *dev->mono);
    if (!dev->synth || !dev->mono) {
        if (dev->synth) snprintf(err, err_size, "out of memory");
        SDL_CloseAudioDevice(dev->id);
        audio_synth_destroy(dev->synth);
        free(dev->mono);
        free(dev);
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
        return NULL;
    }
    SDL_PauseAudioDevice(dev->id, 0);
    return dev;
}

void audio_device_close(audio_device *dev)
{
    if (!dev) return;
    SDL_CloseAudioDevice(dev->id);
    audio_synth_destroy(dev->synth);
    free(dev->mono);
    free(dev);
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
}

int audio_device_publish(audio_device *dev, const audio_params *p)
{
    if (audio_params_check(p)) return -1;
    dev->slots[dev->back] = *p;
    const unsigned prev =
        atomic_exchange_explicit(&dev->mid, dev->back | FRESH, memory_order_acq_rel);
    dev->back = prev & SLOT_MASK;
    return 0;
}

void audio_device_set_volume(audio_device *dev, double volume)
{
    if (isfinite(volume)) set_volume_bits(dev, clamp_volume(volume));
}

void audio_device_set_muted(audio_device *dev, bool muted)
{
    atomic_store_explicit(&dev->muted, muted, memory_order_relaxed);
}

void audio_device_stats_get(const audio_device *dev, audio_device_stats *out)
{
    memset(out, 0, sizeof *out);
    audio_device *d = (audio_device *)dev; /* C11 atomic loads take non-const pointers */
    out->callbacks = atomic_load_explicit(&d->callbacks, memory_order_relaxed);
    out->frames = atomic_load_explicit(&d->frames, memory_order_relaxed);
    out->underruns = atomic_load_explicit(&d->underruns, memory_order_relaxed);
    out->blocks = atomic_load_explicit(&d->blocks, memory_order_relaxed);
    out->callback_max_s =
        1e-9 * (double)atomic_load_explicit(&d->callback_max_ns, memory_order_relaxed);
    out->sample_rate_hz = dev->rate;
    out->channels = dev->channels;
    out->buffer_frames = dev->buffer_frames;
}
