/* synth.h: the helicopter's sound, synthesised sample by sample from a parameter block.
 *
 * Pure C, no SDL and no I/O: the live window (audio/device.h), the replay's soundtrack
 * (audio/track.h) and the tests all run this one synthesis, so that what a test hears offline
 * is what the trainee hears. docs/audio.md gives every sound's formula and the basis of its
 * numbers; in short:
 *   - main rotor: one loading pulse per blade passage at f_b = b Omega / 2 pi (the S-58: 4 x
 *     239 rpm = 15.9 Hz) with its harmonics, and a band of noise swept by the blades; level
 *     (Omega/Omega_0)^2 (0.4 + 0.6 T/W);
 *   - blade slap: a 1.5 ms N-shaped pulse per blade passage, level (T/W)^2 (Omega/Omega_0)^2
 *     (0.15 + 0.85 wake), wake = exp(-(lambda/0.01)^2) in forward flight (mu above 0.03-0.10):
 *     loudest where the rotor descends through its own tip vortices (lambda near 0);
 *   - tail rotor: its blade passage at b_t G_t Omega / 2 pi, level (Omega/Omega_0)^2
 *     (0.5 + 0.5 Q_e/Q_max);
 *   - engine: the exhaust pulses of a piston engine at f_e = firings/rev x the crankshaft's
 *     revolutions per second (R-1820: 4.5 x rpm/60), one cylinder's pulse differing from the
 *     next, with the exhaust's crackle; while the engine runs its crankshaft turns at
 *     G_e Omega; after the failure its level decays with a 25 ms time constant (-60 dB in
 *     0.17 s) and its speed with 80 ms;
 *   - low-rotor horn: a square-wave tone (odd harmonics up to the 7th, those below 0.45 of the
 *     sample rate) at sound.horn_hz, on exactly while audio_params.low_rotor is set, with 3 ms
 *     ramps (the hysteresis is the warning's own: sim/model/low_rotor.h);
 *   - wind: white noise through a 2-pole low-pass whose corner rises from 150 Hz by 12 Hz per
 *     m/s of airspeed, level (V/100 kt)^2 with V = hypot(airspeed, rate of descent);
 *   - touchdown: a 42 Hz thump with a noise burst, 3 ms rise and 90 ms decay, its peak
 *     proportional to the sink rate (the level at touchdown_w_ref_mps, at most twice it);
 *   - crash: a noise burst (0.7 s decay) with three inharmonic metal partials and a full thump;
 *   - callout chime (a lesson's warning on the HUD): two sine notes, 1568 Hz then 2093 Hz
 *     (G6, C7) 120 ms apart, each rising in 3 ms and decaying with 150 ms, at -14 dBFS.
 * The sum passes a soft limiter (linear up to 0.75 of full scale, then tanh to 1.0, continuous
 * in value and slope), so the output never exceeds [-1, 1].
 *
 * No clicks: every continuous parameter is a target that the sound approaches sample by sample
 * through a one-pole smoother (20 ms for the rotor's speed and the levels, 60 ms for the wind,
 * 3 ms for the horn's on/off, 20 ms for the volume), frequencies are integrated into phases (never
 * reset), and every event's envelope starts from zero. All state (phases, smoothers, filters,
 * envelopes, the engine's wind-down, the noise generator) lives in the audio_synth, and everything
 * is computed per sample, so a sequence of audio_synth_set_params calls made at the same sample
 * positions gives the same samples, bit for bit, whatever the sizes of the audio_synth_render
 * blocks between them.
 *
 * Units SI with radians; sample values are floats, full scale 1.0. One audio_synth is used by
 * one thread at a time (the SDL callback, or an offline render); create and destroy allocate,
 * set_params and render never do.
 */
#ifndef AUTOROT_AUDIO_SYNTH_H
#define AUTOROT_AUDIO_SYNTH_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "sim/model/heli.h"

#define AUDIO_SAMPLE_RATE_DEFAULT 48000
#define AUDIO_SAMPLE_RATE_MIN     8000
#define AUDIO_SAMPLE_RATE_MAX     192000

/* The flight's state as the sound needs it: derive it with audio_flight_update() (flight.h)
 * from a telemetry row, so that every caller derives it the same way. */
typedef struct audio_params {
    double rotor_rad_s;         /* Omega, main rotor speed (>= 0) */
    double rotor_nominal_rad_s; /* Omega_0 (> 0) */
    int blade_count;            /* b, main rotor blades (1 to 16) */
    double thrust_ratio;        /* rotor thrust over the weight, T/W (clamped to 0..3) */
    double airspeed_mps;        /* horizontal speed through the air */
    double descent_rate_mps;    /* rate of descent, down + */
    double inflow_ratio;        /* lambda = v - nu over Omega R, positive down through the disc */
    double advance_ratio;       /* mu, edgewise speed over Omega R (>= 0) */
    bool engine_failed;         /* the engine has failed: its note winds down and stops */
    double engine_torque_ratio; /* engine torque over its torque at full power and Omega_0 */
    bool low_rotor;             /* the low-rotor warning is on: the horn sounds */
    /* Events as counters, so that none is lost when a live snapshot is overwritten: each
     * increase of a count since the last set_params starts its sound. The first set_params
     * after create adopts the counts without a sound (a render that starts after them). */
    uint32_t touchdown_count;  /* gear touchdowns so far */
    double touchdown_sink_mps; /* rate of descent at the latest touchdown (>= 0) */
    uint32_t crash_count;      /* crashes so far (a touchdown graded crash) */
    uint32_t chime_count;      /* callout chimes so far (a lesson's warnings, the window's) */
} audio_params;

/* The state of a helicopter at rest in powered hover: Omega_0, T = W, engine running at 80 %
 * torque, everything else zero. */
void audio_params_hover(audio_params *p, const heli_params *h);

/* Sources, for audio_synth_def.sources (all by default; tests isolate one). */
enum {
    AUDIO_SOURCE_ROTOR = 1u << 0,
    AUDIO_SOURCE_SLAP = 1u << 1,
    AUDIO_SOURCE_TAIL = 1u << 2,
    AUDIO_SOURCE_ENGINE = 1u << 3,
    AUDIO_SOURCE_HORN = 1u << 4,
    AUDIO_SOURCE_WIND = 1u << 5,
    AUDIO_SOURCE_TOUCHDOWN = 1u << 6,
    AUDIO_SOURCE_CRASH = 1u << 7,
    AUDIO_SOURCE_CHIME = 1u << 8,
    AUDIO_SOURCE_ALL = 0x1ffu,
};

typedef struct audio_synth_def {
    int sample_rate_hz;         /* AUDIO_SAMPLE_RATE_MIN to _MAX; default 48000 */
    heli_sound sound;           /* the helicopter's gearing, horn and levels (heli_params.sound) */
    double touchdown_w_ref_mps; /* sink rate at which the thump has sound.touchdown_level_dbfs
                                   (default: the helicopter's touchdown_w_max_mps) */
    double gain;                /* before the limiter, linear (default 1) */
    double volume;              /* after the limiter, 0 to 1: the initial volume (default 1) */
    unsigned sources;           /* AUDIO_SOURCE_* mask (default AUDIO_SOURCE_ALL) */
    uint64_t seed;              /* the noise generator's seed (fixed default: renders repeat) */
} audio_synth_def;

/* Fills d with the defaults and the helicopter's sound (h may be NULL: the S-58's). */
void audio_synth_def_default(audio_synth_def *d, const heli_params *h);

typedef struct audio_synth audio_synth;

/* Returns NULL with a message if the definition is out of range or memory runs out. The synth
 * renders silence until the first set_params, which puts every smoother at its target at once
 * (a render that starts mid-flight starts with the flight's sound, not a glide into it) and
 * fades the whole sound in from zero with a 5 ms time constant. */
audio_synth *audio_synth_create(const audio_synth_def *d, char *err, size_t err_size);
void audio_synth_destroy(audio_synth *s);

/* NULL if p is acceptable to audio_synth_set_params, else what is wrong with it. */
const char *audio_params_check(const audio_params *p);

/* New targets from the next sample on. Returns 0, or -1 (the previous targets kept) when a
 * value is not finite or out of its range above, so that a bad state never reaches the sound. */
int audio_synth_set_params(audio_synth *s, const audio_params *p);

/* Renders n mono samples into out (each in [-1, 1]). */
void audio_synth_render(audio_synth *s, float *out, size_t n);

/* The listener's volume, 0 to 1 (clamped; not finite: ignored), from the next sample on,
 * gliding there over 20 ms (mute is volume 0). It scales the limited output. */
void audio_synth_set_volume(audio_synth *s, double volume);

/* Samples rendered since create. */
uint64_t audio_synth_samples(const audio_synth *s);
int audio_synth_sample_rate(const audio_synth *s);

#endif
