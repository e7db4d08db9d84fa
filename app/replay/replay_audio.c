/* replay_audio.c: the replay's soundtrack (replay_audio.h). */
#define _POSIX_C_SOURCE 200809L
#include "app/replay/replay_audio.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/run/run_io.h"
#include "audio/track.h"
#include "audio/wav.h"

#define CHUNK 4800

/* The directory part of path ("." when there is none) into out. */
static void parent_of(const char *path, char *out, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(out, size, ".");
    else if (slash == path)
        snprintf(out, size, "/");
    else
        snprintf(out, size, "%.*s", (int)(slash - path), path);
}

int replay_audio_path_check(const char *path, char *msg, size_t msg_size)
{
    const size_t n = strlen(path);
    if (n < 5 || strcasecmp(path + n - 4, ".wav") != 0) {
        snprintf(msg, msg_size, "'%s': the soundtrack is a WAV file: FILE.wav", path);
        return -1;
    }
    if (n >= 1000) {
        snprintf(msg, msg_size, "'%.60s...': path longer than 999 bytes", path);
        return -1;
    }
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        snprintf(msg, msg_size, "'%s' is a directory, not a FILE.wav", path);
        return -1;
    }
    /* The nearest existing ancestor of its directory must be a directory we can write in. */
    char dir[1024];
    parent_of(path, dir, sizeof dir);
    for (;;) {
        if (stat(dir, &st) == 0) break;
        if (errno != ENOENT) {
            snprintf(msg, msg_size, "'%s': cannot use its directory '%s': %s", path, dir,
                     strerror(errno));
            return -1;
        }
        char up[1024];
        parent_of(dir, up, sizeof up);
        if (strcmp(up, dir) == 0) break;
        memcpy(dir, up, sizeof dir);
    }
    if (!S_ISDIR(st.st_mode)) {
        snprintf(msg, msg_size, "'%s': '%s' is not a directory", path, dir);
        return -1;
    }
    if (access(dir, W_OK | X_OK) != 0) {
        snprintf(msg, msg_size, "'%s': cannot write in '%s': %s", path, dir, strerror(errno));
        return -1;
    }
    return 0;
}

int replay_audio_write(const replay_audio_def *d, replay_audio_result *out, char *msg,
                       size_t msg_size)
{
    memset(out, 0, sizeof *out);
    const replay_flight *f = d->flight;
    if (!f->rows.rows || f->rows.n < 1 || d->count < 1) {
        snprintf(msg, msg_size, "no telemetry rows or frames to sound");
        return -1;
    }
    char dir[1024];
    parent_of(d->path, dir, sizeof dir);
    if (app_mkdirs(dir)) {
        snprintf(msg, msg_size, "cannot create the directory '%s' for '%s': %s", dir, d->path,
                 strerror(errno));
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
