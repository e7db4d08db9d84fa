/* replay_audio.h: a replay's soundtrack in a WAV file, as long as its frames' flight time.
 *
 * The flight's sample j (a frame) shows world time j / fps, to the physics step; frames first
 * .. first + count - 1 last count / fps seconds of video from first / fps. The soundtrack
 * sounds world time first / fps + i / rate at its sample i, for round(count / fps x rate)
 * samples (audio/track.h), so it is exactly as long as the frames to within half a sample
 * period and a video muxed from both stays in step. It is the same synthesis the window plays
 * (audio/synth.h), fed from the flight's telemetry rows (replay_def.keep_rows) and its
 * touchdown record. 16-bit PCM at 48 kHz, stereo (the same sound in both channels), written
 * whole or not at all (audio/wav.h): a failure leaves no file.
 *
 * The --audio option is checked before any work as every output file is (app/cli/cli_files.h:
 * a .wav name in an existing directory). Nothing prints; errors come back as -1 with a
 * message.
 */
#ifndef AUTOROT_APP_REPLAY_AUDIO_H
#define AUTOROT_APP_REPLAY_AUDIO_H

#include <stddef.h>
#include <stdint.h>

#include "app/replay/replay_flight.h"

#define REPLAY_AUDIO_RATE_HZ  48000
#define REPLAY_AUDIO_CHANNELS 2

typedef struct replay_audio_def {
    const replay_flight *flight; /* flown with keep_rows */
    const heli_params *heli;     /* the scenario's */
    int first, count;            /* the frames (replay_frame_range) */
    const char *path;            /* FILE.wav */
} replay_audio_def;

typedef struct replay_audio_result {
    uint64_t samples;   /* per channel */
    int sample_rate_hz; /* REPLAY_AUDIO_RATE_HZ */
    double start_s;     /* world time of the first sample: the first frame's */
    double duration_s;  /* samples / rate */
} replay_audio_result;

/* Renders and writes the soundtrack. Returns 0, or -1 with msg (and no file). */
int replay_audio_write(const replay_audio_def *d, replay_audio_result *out, char *msg,
                       size_t msg_size);

#endif
