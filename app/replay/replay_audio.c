/* replay_audio.c: the replay's soundtrack (replay_audio.h). */
#define _POSIX_C_SOURCE 200809L
#include "app/replay/replay_audio.h"

#include <stdio.h>
#include <string.h>

#include "audio/track.h"
#include "audio/wav.h"

#define CHUNK 4800

int replay_audio_write(const replay_audio_def *d, replay_audio_result *out, char *msg,
                       size_t msg_size)
{
    memset(out, 0, sizeof *out);
    const replay_flight *f = d->flight;
    if (!f->rows.rows || f->rows.n < 1 || d->count < 1) {
        snprintf(msg, msg_size, "no telemetry rows or frames to sound");
        return -1;
    }
    audio_track_def td = {.rows = f->rows.rows,
                          .row_count = (size_t)f->rows.n,
                          .heli = d->heli,
                          .touchdown = &f->summary.touchdown,
                          .start_s = d->first / f->fps};
    audio_synth_def_default(&td.synth, d->heli);
    td.synth.sample_rate_hz = REPLAY_AUDIO_RATE_HZ;
    audio_track *t = audio_track_create(&td, msg, msg_size);
    if (!t) return -1;
    const uint64_t n = audio_track_samples(d->count / f->fps, REPLAY_AUDIO_RATE_HZ);
    audio_wav_writer w;
    int rc =
        audio_wav_open(&w, d->path, REPLAY_AUDIO_RATE_HZ, REPLAY_AUDIO_CHANNELS, AUDIO_WAV_PCM16);
    float buf[CHUNK];
    for (uint64_t done = 0; rc == 0 && done < n;) {
        const size_t k = n - done < CHUNK ? (size_t)(n - done) : CHUNK;
        audio_track_render(t, buf, k);
        rc = audio_wav_write_mono(&w, buf, k);
        done += k;
    }
    if (rc == 0) rc = audio_wav_commit(&w);
    audio_track_destroy(t);
    if (rc) {
        snprintf(msg, msg_size, "%s", w.message);
        audio_wav_abort(&w);
        return -1;
    }
    out->samples = n;
    out->sample_rate_hz = REPLAY_AUDIO_RATE_HZ;
    out->start_s = td.start_s;
    out->duration_s = (double)n / REPLAY_AUDIO_RATE_HZ;
    return 0;
}
