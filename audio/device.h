/* device.h: the live sound of `autorot fly`, the synthesis (synth.h) played through SDL2 audio.
 *
 * The only SDL code in audio/ (target autorot_audio_sdl). audio_device_open starts SDL's audio
 * subsystem, opens the default output device (32-bit float, 48 kHz and stereo asked; SDL
 * converts if the device differs, and the synthesis runs at the rate it gives) and starts it
 * playing; the device's callback, on SDL's audio thread, takes the latest published parameter
 * block, runs the same synthesis as an offline render, applies the volume and mute (smoothed
 * over 20 ms so that neither clicks) and writes every channel.
 *
 * Threads. The callback takes no lock and allocates nothing: the parameter blocks pass through
 * a triple buffer (three slots, C11 atomic exchanges of one index: the writer fills its own
 * slot and swaps it in, the callback swaps the newest out when there is one; no slot is ever
 * read and written at once), the volume and mute are atomics, and the counters are atomics the
 * callback alone writes. audio_device_open, _close, _publish, _set_volume and _set_muted are
 * called from one thread (the window's main loop: publish is single-producer);
 * audio_device_stats_get from any. A block takes effect at the start of the next callback (every
 * buffer_frames samples, 10.7 ms by default) and the synthesis's smoothers glide to it.
 *
 * The window's use:
 *     audio_device_def dd;  audio_device_def_default(&dd);   dd.muted = opts.mute;
 *     audio_synth_def sd;   audio_synth_def_default(&sd, &scenario->heli);
 *     char msg[256];
 *     audio_device *dev = audio_device_open(&dd, &sd, msg, sizeof msg);
 *     if (!dev) fprintf(stderr, "autorot fly: no sound: %s\n", msg);   (once; fly silently)
 *     audio_flight af;  audio_flight_init(&af);
 *     each frame (or physics step), after session_step:
 *         audio_params p;
 *         audio_flight_update(&af, session_last_row(s), &scenario->heli,
 *                             &session_get_summary(s)->touchdown, &p);
 *         if (dev) audio_device_publish(dev, &p);
 *         hud.low_rotor_rpm = p.low_rotor;     (the HUD and the horn agree)
 *     volume key: audio_device_set_volume(dev, v);  mute key: audio_device_set_muted(dev, m);
 *     at the end: audio_device_stats_get(dev, &st) for the summary's underruns, then
 *     audio_device_close(dev).
 *
 * Underruns. SDL2's callback API does not report the device running dry, so the shell counts
 * late callbacks: one whose start comes more than 1.5 buffer periods after the previous one's
 * (SDL_GetPerformanceCounter), which means the device played a period without fresh samples
 * from us. The first callback is not judged. callback_max_s is the longest callback (one
 * longer than a period makes the next one late by itself).
 *
 * A new flight (a reset in the window): audio_flight_init again and go on publishing; event
 * counts that fall back to zero start no sound, the next touchdown sounds again.
 */
#ifndef AUTOROT_AUDIO_DEVICE_H
#define AUTOROT_AUDIO_DEVICE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "audio/synth.h"

typedef struct audio_device_def {
    int sample_rate_hz;      /* asked of the device (default 48000) */
    int buffer_frames;       /* the device's buffer in frames, a power of two (default 512) */
    int channels;            /* asked: 1 or 2 (default 2) */
    double volume;           /* initial volume, 0 to 1 (default 1) */
    bool muted;              /* start muted (autorot fly --mute) */
    const char *device_name; /* an output device by SDL's name; NULL: the default */
} audio_device_def;

void audio_device_def_default(audio_device_def *d);

typedef struct audio_device_stats {
    uint64_t callbacks;                          /* callbacks so far */
    uint64_t frames;                             /* frames written to the device */
    uint64_t underruns;                          /* late callbacks (see above) */
    uint64_t blocks;                             /* parameter blocks the callback took up */
    double callback_max_s;                       /* the longest callback */
    int sample_rate_hz, channels, buffer_frames; /* what the device gave */
} audio_device_stats;

typedef struct audio_device audio_device;

/* Opens and starts the device; the synthesis (sd, its sample rate replaced by the device's)
 * renders silence until the first publish. Returns NULL with a message (SDL's reason) when SDL
 * audio cannot start or no device opens: the caller says so once and goes on silently. */
audio_device *audio_device_open(const audio_device_def *d, const audio_synth_def *sd, char *err,
                                size_t err_size);

/* Stops the device (waits for a callback under way), frees everything; NULL is ignored. */
void audio_device_close(audio_device *dev);

/* Hands the callback a new parameter block (copied). Returns 0, or -1 (nothing published) when
 * audio_params_check refuses it. */
int audio_device_publish(audio_device *dev, const audio_params *p);

/* Volume 0 to 1 (clamped; not finite: ignored) and mute; both glide over 20 ms. */
void audio_device_set_volume(audio_device *dev, double volume);
void audio_device_set_muted(audio_device *dev, bool muted);

void audio_device_stats_get(const audio_device *dev, audio_device_stats *out);

#endif
