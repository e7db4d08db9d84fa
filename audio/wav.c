/* wav.c: RIFF WAVE through atomic_file (wav.h). */
#include "audio/wav.h"

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#define WAVE_FORMAT_PCM        1
#define WAVE_FORMAT_IEEE_FLOAT 3
#define CHUNK_FRAMES           1024

size_t audio_wav_header_bytes(audio_wav_format format)
{
    return format == AUDIO_WAV_FLOAT32 ? 58 : 44;
}

static size_t bytes_per_sample(audio_wav_format format)
{
    return format == AUDIO_WAV_FLOAT32 ? 4 : 2;
}

static void put16(uint8_t *p, unsigned v)
{
    p[0] = (uint8_t)(v & 0xff);
    p[1] = (uint8_t)((v >> 8) & 0xff);
}

static void put32(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++) p[i] = (uint8_t)((v >> (8 * i)) & 0xff);
}

/* The header for `frames` frames into h (audio_wav_header_bytes(format) bytes). */
static size_t header(const audio_wav_writer *w, uint64_t frames, uint8_t *h)
{
    const size_t bps = bytes_per_sample(w->format), head = audio_wav_header_bytes(w->format);
    const uint32_t data = (uint32_t)(frames * (uint64_t)w->channels * bps);
    const unsigned block = (unsigned)(w->channels * bps);
    const bool pcm = w->format == AUDIO_WAV_PCM16;
    memcpy(h, "RIFF", 4);
    put32(h + 4, (uint32_t)(head - 8) + data);
    memcpy(h + 8, "WAVEfmt ", 8);
    put32(h + 16, pcm ? 16 : 18);
    put16(h + 20, pcm ? WAVE_FORMAT_PCM : WAVE_FORMAT_IEEE_FLOAT);
    put16(h + 22, (unsigned)w->channels);
    put32(h + 24, (uint32_t)w->sample_rate_hz);
    put32(h + 28, (uint32_t)w->sample_rate_hz * block);
    put16(h + 32, block);
    put16(h + 34, (unsigned)(8 * bps));
    size_t k = 36;
    if (!pcm) {
        put16(h + k, 0); /* cbSize */
        k += 2;
        memcpy(h + k, "fact", 4);
        put32(h + k + 4, 4);
        put32(h + k + 8, (uint32_t)frames);
        k += 12;
    }
    memcpy(h + k, "data", 4);
    put32(h + k + 4, data);
    return k + 8;
}

static int fail(audio_wav_writer *w, const char *why)
{
    if (!w->message[0]) {
        if (why)
            snprintf(w->message, sizeof w->message, "cannot write '%s': %s", w->path, why);
        else
            snprintf(w->message, sizeof w->message, "cannot write '%s': %s (%s)", w->path,
                     strerror(w->f.error ? w->f.error : EIO), w->f.step ? w->f.step : "write");
    }
    atomic_file_abort(&w->f);
    return -1;
}

int audio_wav_open(audio_wav_writer *w, const char *path, int sample_rate_hz, int channels,
                   audio_wav_format format)
{
    memset(w, 0, sizeof *w);
    w->sample_rate_hz = sample_rate_hz;
    w->channels = channels;
    w->format = format;
    snprintf(w->path, sizeof w->path, "%s", path);
    if (sample_rate_hz < 1000 || sample_rate_hz > 384000)
        return fail(w, "sample rate outside 1000 to 384000 Hz");
    if (channels < 1 || channels > AUDIO_WAV_CHANNELS_MAX) return fail(w, "1 to 8 channels");
    if (format != AUDIO_WAV_PCM16 && format != AUDIO_WAV_FLOAT32) return fail(w, "unknown format");
    if (atomic_file_open(&w->f, path)) return fail(w, NULL);
    uint8_t h[64];
    const size_t n = header(w, 0, h);
    if (atomic_file_write(&w->f, h, n)) return fail(w, NULL);
    return 0;
}

/* The most frames whose data fits the 32-bit sizes. */
static uint64_t frames_max(const audio_wav_writer *w)
{
    const uint64_t room = UINT32_MAX - audio_wav_header_bytes(w->format);
    return room / ((uint64_t)w->channels * bytes_per_sample(w->format));
}

static int write_frames(audio_wav_writer *w, const float *src, size_t frames, bool mono)
{
    if (!w->f.fp) return -1;
    if (frames > frames_max(w) - w->frames) return fail(w, "more than 4 GiB of samples");
    uint8_t buf[CHUNK_FRAMES * AUDIO_WAV_CHANNELS_MAX * 4];
    const size_t bps = bytes_per_sample(w->format);
    const int ch = w->channels;
    for (size_t done = 0; done < frames;) {
        const size_t k = frames - done < CHUNK_FRAMES ? frames - done : CHUNK_FRAMES;
        uint8_t *p = buf;
        for (size_t i = 0; i < k; i++)
            for (int c = 0; c < ch; c++) {
                const float x = mono ? src[done + i] : src[(done + i) * (size_t)ch + (size_t)c];
                if (w->format == AUDIO_WAV_FLOAT32) {
                    uint32_t bits;
                    memcpy(&bits, &x, sizeof bits);
                    put32(p, bits);
                } else {
                    double v = isfinite(x) ? x : 0.0;
                    v = v > 1.0 ? 1.0 : v < -1.0 ? -1.0 : v;
                    const int s = (int)floor(v * 32767.0 + 0.5);
                    put16(p, (unsigned)(uint16_t)(int16_t)s);
                }
                p += bps;
            }
        if (atomic_file_write(&w->f, buf, (size_t)(p - buf))) return fail(w, NULL);
        done += k;
    }
    w->frames += frames;
    return 0;
}

int audio_wav_write(audio_wav_writer *w, const float *interleaved, size_t frames)
{
    return write_frames(w, interleaved, frames, false);
}

int audio_wav_write_mono(audio_wav_writer *w, const float *mono, size_t frames)
{
    return write_frames(w, mono, frames, true);
}

int audio_wav_commit(audio_wav_writer *w)
{
    if (!w->f.fp) return -1;
    uint8_t h[64];
    const size_t n = header(w, w->frames, h);
    if (fseek(w->f.fp, 0L, SEEK_SET) != 0 || fwrite(h, 1, n, w->f.fp) != n) {
        if (!w->f.error) {
            w->f.error = errno ? errno : EIO;
            w->f.step = "header";
        }
        return fail(w, NULL);
    }
    if (atomic_file_commit(&w->f)) return fail(w, NULL);
    return 0;
}

void audio_wav_abort(audio_wav_writer *w)
{
    atomic_file_abort(&w->f);
}
