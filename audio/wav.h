/* wav.h: a WAV file (RIFF WAVE, little-endian), written whole or not at all.
 *
 * 16-bit PCM (samples rounded to the nearest of -32767..32767 after clamping to [-1, 1]; no
 * dither, so the same samples give the same file) or 32-bit IEEE float (with the fact chunk
 * that non-PCM WAV requires), mono or interleaved multi-channel. The writer streams: open
 * writes a placeholder header to a temporary beside the target (sim/files/atomic_file.h),
 * write appends frames, commit writes the sizes into the header and renames the file into
 * place; abort (or any failure) leaves no file and the target untouched. RIFF sizes are 32-bit:
 * data past 4 GiB is refused. The writer is plain data owned by the caller; nothing prints.
 */
#ifndef AUTOROT_AUDIO_WAV_H
#define AUTOROT_AUDIO_WAV_H

#include <stddef.h>
#include <stdint.h>

#include "sim/files/atomic_file.h"

typedef enum audio_wav_format {
    AUDIO_WAV_PCM16 = 0,
    AUDIO_WAV_FLOAT32,
} audio_wav_format;

#define AUDIO_WAV_CHANNELS_MAX 8

typedef struct audio_wav_writer {
    atomic_file f;
    int sample_rate_hz, channels;
    audio_wav_format format;
    uint64_t frames;                 /* written so far */
    char path[ATOMIC_FILE_PATH_MAX]; /* the target, for messages */
    char message[1200];              /* why it failed (empty while it has not) */
} audio_wav_writer;

/* Header bytes before the samples: 44 for PCM16, 58 for float (fmt of 18 bytes, fact chunk). */
size_t audio_wav_header_bytes(audio_wav_format format);

/* Returns 0, or -1 with w->message set (a bad rate or channel count, or the file's error). */
int audio_wav_open(audio_wav_writer *w, const char *path, int sample_rate_hz, int channels,
                   audio_wav_format format);

/* Appends frames of interleaved samples (frames * channels floats). Returns 0 or -1. */
int audio_wav_write(audio_wav_writer *w, const float *interleaved, size_t frames);

/* Appends mono samples, the same value in every channel. Returns 0 or -1. */
int audio_wav_write_mono(audio_wav_writer *w, const float *mono, size_t frames);

/* Writes the sizes into the header and renames the file into place. Returns 0, or -1 with
 * nothing left on disk. */
int audio_wav_commit(audio_wav_writer *w);

/* Removes the temporary (safe after a failure or a commit). */
void audio_wav_abort(audio_wav_writer *w);

#endif
