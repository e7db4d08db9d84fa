/* fly_audio.h: the sound of `autorot fly` (issue 13, the live half): the window's one owner of
 * the SDL audio device (audio/device.h), fed from the flight each frame.
 *
 * Each frame, after the physics steps, fly_audio_update turns the session's newest telemetry row
 * and its live touchdown record into a parameter block (audio_flight_update, audio/flight.h,
 * the same derivation as the replay's soundtrack) and publishes it to the device's lock-free
 * triple buffer; the callback on SDL's audio thread picks it up at its next buffer and the
 * synthesis's smoothers glide to it, so nothing clicks at a frame's step. The low-rotor horn's
 * warning is sim/model/low_rotor.h's fed the same row as the HUD's (app/view/flight_view.c takes
 * the same row each frame), so horn and LOW ROTOR RPM switch at the same frame.
 *
 * The sound plays while a flight is on screen and running (flying, and the verdict's seconds
 * after the touchdown); paused, solving the ghost, calibrating and in the debrief it fades out
 * (the device's 20 ms mute ramp) and back. A lesson's warning callout adds the synthesis's
 * chime (fly_audio_chime) to the next block. The trainee's mute (--mute, M) and volume (--volume,
 * '-' and '=' or the keypad's - and +, in 10 % steps) apply on top; a key shows the new setting
 * in a HUD notice for FLY_AUDIO_NOTICE_S.
 *
 * No audio device (SDL's audio cannot start, no output device opens, or SDL's driver is the
 * "dummy" one, which plays to nothing): the window flies silently and says so once, a line on
 * stderr at the start and a HUD notice over the first flight's first FLY_AUDIO_NOTICE_NONE_S
 * (not with --mute: a trainee who asked for silence is not told twice). A new scenario whose
 * helicopter sounds differently (heli_params.sound) reopens the device with its synthesis.
 *
 * Clock times (now_s) are the window's clock (wall time, or frames / 60 with --clock steps), so
 * that notices last as long in a test as on screen. One thread (the window's main loop); the
 * fly_audio is the shell's (a value in its context, zeroed before init): the cockpit model
 * reaches it through its ports (app/fly/cockpit.h).
 */
#ifndef AUTOROT_APP_FLY_AUDIO_H
#define AUTOROT_APP_FLY_AUDIO_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "audio/device.h"
#include "audio/flight.h"
#include "sim/model/heli.h"
#include "sim/world/session.h"

#define FLY_AUDIO_NOTICE_S      2.0 /* a volume or mute key's notice */
#define FLY_AUDIO_NOTICE_NONE_S 5.0 /* "no sound" at the start of the first flight */
#define FLY_AUDIO_VOLUME_STEP   0.1

/* What the run's sound did, for the summary printed on exit. */
typedef struct fly_audio_stats {
    bool have_device;
    char driver[64];       /* SDL's audio driver ("pulseaudio", "alsa", "disk"); "" without */
    char no_device[256];   /* why there is no sound ("" with a device) */
    bool muted;            /* the trainee's mute at the end */
    double volume;         /* the trainee's volume at the end, 0 to 1 */
    uint64_t callbacks;    /* the device's callbacks (over every device the run opened) */
    uint64_t underruns;    /* late callbacks (audio/device.h) */
    uint64_t frames;       /* frames the callbacks wrote */
    double callback_max_s; /* the longest callback */
    int sample_rate_hz, buffer_frames;
    /* The frames the device had written when the last flight's first block with the engine
     * failed was published (it is heard from there, within one buffer); -1: none. */
    int64_t failure_frame;
    /* A lesson's callout chimes asked for over the run, and the frames written when the first
     * was published (-1: none). */
    uint32_t chimes;
    int64_t first_chime_frame;
} fly_audio_stats;

typedef struct fly_audio {
    audio_device *dev;
    heli_sound sound; /* the open device's helicopter sound */
    audio_flight af;
    const heli_params *heli;
    bool muted, active, said_none;
    double volume;
    double key_s;          /* clock time of the last volume or mute key (-1: none) */
    double first_flight_s; /* clock time the first flight started (-1: not yet) */
    bool failed_seen;
    uint32_t chimes;       /* asked for so far (audio_params.chime_count) */
    uint32_t chimes_sent;  /* published to the device */
    fly_audio_stats total; /* devices closed so far, and the run's figures */
} fly_audio;

/* Before the first flight: opens the device for helicopter h (or notes that there is none and
 * says so on stderr, once). volume 0 to 1. */
void fly_audio_init(fly_audio *a, bool muted, double volume, const heli_params *h);

/* A new flight of helicopter h (which must outlive the flight) starts at clock time now_s. */
void fly_audio_flight_start(fly_audio *a, const heli_params *h, double now_s);

/* Once a frame: the session's newest state to the device (nothing before its first step, nor
 * with s NULL); active: a flight is on screen and running (not paused, not in the debrief). */
void fly_audio_update(fly_audio *a, const session *s, bool active);

/* Silence without a flight (the ghost's solve, the calibration, the debrief). */
void fly_audio_set_active(fly_audio *a, bool active);

/* The sound's keys: M mute, '-' and '=' (keypad - and +) the volume. */
typedef enum fly_audio_action {
    FLY_AUDIO_MUTE = 0, /* the mute on or off */
    FLY_AUDIO_QUIETER,  /* one FLY_AUDIO_VOLUME_STEP down */
    FLY_AUDIO_LOUDER,   /* one up */
} fly_audio_action;
void fly_audio_key(fly_audio *a, fly_audio_action action, double now_s);

/* A lesson's warning callout: its chime, with the next update's block (audio/synth.h). */
void fly_audio_chime(fly_audio *a);

/* The HUD notice to show now, if any (true, and its text). */
bool fly_audio_notice(const fly_audio *a, double now_s, char *text, size_t text_size);

/* The run's figures so far. */
void fly_audio_stats_get(const fly_audio *a, fly_audio_stats *out);

/* Closes the device (the figures stay for fly_audio_stats_get). */
void fly_audio_close(fly_audio *a);

#endif
