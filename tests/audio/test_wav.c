/* test_wav.c: the WAV writer's header fields and length (PCM16 and float, mono and stereo), its
 * sample conversion, and that a file is written whole or not at all: a failed open, a write
 * that fails half-way (a file size limit) and an abort leave nothing, and a file being
 * replaced keeps its old contents until the commit. */
#include "files/files_testkit.h"
#include "testkit.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "audio/wav.h"

typedef struct fixture {
    char *dir;
} fixture;

static void path_in(const fixture *fx, const char *name, char *out, size_t n)
{
    snprintf(out, n, "%s/%s", fx->dir, name);
}

static int entries(const char *dir)
{
    return tk_count_entries(dir);
}

static uint8_t *slurp(const char *path, size_t *n)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return NULL;
    fclose(fp);
    return (uint8_t *)tk_read(path, n);
}

static uint32_t le32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static unsigned le16(const uint8_t *p)
{
    return (unsigned)p[0] | (unsigned)p[1] << 8;
}

static void remove_all(const fixture *fx)
{
    DIR *d = opendir(fx->dir);
    struct dirent *e;
    char p[600];
    while (d && (e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            snprintf(p, sizeof p, "%s/%s", fx->dir, e->d_name);
            unlink(p);
        }
    if (d) closedir(d);
}

FX_TEST(pcm16_stereo_header_and_samples)
{
    char path[600];
    path_in(fx, "a.wav", path, sizeof path);
    audio_wav_writer w;
    CHECK(audio_wav_open(&w, path, 48000, 2, AUDIO_WAV_PCM16) == 0);
    CHECK(entries(fx->dir) == 1); /* the temporary, not the target */
    const float mono[5] = {0.0f, 0.5f, -1.0f, 1.2f, -0.25f};
    CHECK(audio_wav_write_mono(&w, mono, 5) == 0);
    const float st[4] = {0.1f, -0.1f, 1.0f, -2.0f};
    CHECK(audio_wav_write(&w, st, 2) == 0);
    FILE *fp = fopen(path, "rb");
    CHECK(fp == NULL); /* nothing at the target before the commit */
    if (fp) fclose(fp);
    CHECK(audio_wav_commit(&w) == 0);
    CHECK(entries(fx->dir) == 1);
    size_t n = 0;
    uint8_t *b = slurp(path, &n);
    CHECK(b != NULL);
    if (!b) return;
    const uint32_t frames = 7, data = frames * 2 * 2;
    CHECK(n == 44 + data && audio_wav_header_bytes(AUDIO_WAV_PCM16) == 44);
    CHECK(memcmp(b, "RIFF", 4) == 0 && le32(b + 4) == 36 + data);
    CHECK(memcmp(b + 8, "WAVEfmt ", 8) == 0 && le32(b + 16) == 16);
    CHECK(le16(b + 20) == 1 && le16(b + 22) == 2);             /* PCM, 2 channels */
    CHECK(le32(b + 24) == 48000 && le32(b + 28) == 48000 * 4); /* rate, bytes per second */
    CHECK(le16(b + 32) == 4 && le16(b + 34) == 16);            /* block align, bits */
    CHECK(memcmp(b + 36, "data", 4) == 0 && le32(b + 40) == data);
    /* Rounded to nearest of -32767..32767, clamped; the mono samples in both channels. */
    const int16_t want[14] = {0,     0,     16384, 16384, -32767, -32767, 32767,
                              32767, -8192, -8192, 3277,  -3277,  32767,  -32767};
    for (int i = 0; i < 14; i++) {
        const int16_t got = (int16_t)le16(b + 44 + 2 * i);
        CHECK_MSG(got == want[i], "sample %d: %d, expected %d", i, got, want[i]);
    }
    free(b);
    remove_all(fx);
}

FX_TEST(float_mono_header)
{
    char path[600];
    path_in(fx, "f.wav", path, sizeof path);
    audio_wav_writer w;
    CHECK(audio_wav_open(&w, path, 44100, 1, AUDIO_WAV_FLOAT32) == 0);
    float x[1000];
    for (int i = 0; i < 1000; i++) x[i] = (float)i / 1000.0f - 0.5f;
    for (int k = 0; k < 3; k++) CHECK(audio_wav_write_mono(&w, x, 1000) == 0);
    CHECK(w.frames == 3000);
    CHECK(audio_wav_commit(&w) == 0);
    size_t n = 0;
    uint8_t *b = slurp(path, &n);
    CHECK(b != NULL);
    if (!b) return;
    const uint32_t data = 3000 * 4;
    CHECK(n == 58 + data && audio_wav_header_bytes(AUDIO_WAV_FLOAT32) == 58);
    CHECK(le32(b + 4) == 50 + data && le32(b + 16) == 18);
    CHECK(le16(b + 20) == 3 && le16(b + 22) == 1); /* IEEE float, mono */
    CHECK(le32(b + 24) == 44100 && le32(b + 28) == 44100 * 4);
    CHECK(le16(b + 32) == 4 && le16(b + 34) == 32 && le16(b + 36) == 0);
    CHECK(memcmp(b + 38, "fact", 4) == 0 && le32(b + 42) == 4 && le32(b + 46) == 3000);
    CHECK(memcmp(b + 50, "data", 4) == 0 && le32(b + 54) == data);
    float v;
    memcpy(&v, b + 58 + 4 * 1234, 4); /* little-endian host (x86-64) */
    CHECK(v == x[234]);
    free(b);
    remove_all(fx);
}

FX_TEST(whole_or_nothing)
{
    char path[600], msg_dir[700];
    audio_wav_writer w;
    /* A directory that does not exist: nothing written, the path in the message. */
    snprintf(msg_dir, sizeof msg_dir, "%s/no-such-dir/x.wav", fx->dir);
    CHECK(audio_wav_open(&w, msg_dir, 48000, 1, AUDIO_WAV_PCM16) == -1);
    CHECK(strstr(w.message, msg_dir) && strstr(w.message, "No such file"));
    CHECK(audio_wav_write_mono(&w, (const float[1]){0}, 1) == -1);
    CHECK(audio_wav_commit(&w) == -1);
    CHECK(entries(fx->dir) == 0);
    /* Bad formats. */
    path_in(fx, "b.wav", path, sizeof path);
    CHECK(audio_wav_open(&w, path, 48000, 0, AUDIO_WAV_PCM16) == -1 &&
          strstr(w.message, "channels"));
    CHECK(audio_wav_open(&w, path, 100, 1, AUDIO_WAV_PCM16) == -1 && strstr(w.message, "rate"));
    CHECK(entries(fx->dir) == 0);

    /* Abort: nothing left. */
    CHECK(audio_wav_open(&w, path, 48000, 1, AUDIO_WAV_PCM16) == 0);
    CHECK(audio_wav_write_mono(&w, (const float[3]){0, 0.1f, 0.2f}, 3) == 0);
    audio_wav_abort(&w);
    CHECK(entries(fx->dir) == 0);

    /* A write that fails half-way (the file size limit of 64 kB against 1 MB of samples,
     * SIGXFSZ ignored so that write returns EFBIG): commit fails, nothing is left, and an old
     * file at the target keeps its contents. */
    FILE *old = fopen(path, "wb");
    fputs("old", old);
    fclose(old);
    struct rlimit was;
    getrlimit(RLIMIT_FSIZE, &was);
    struct rlimit small = {64 * 1024, was.rlim_max}; /* the soft limit only: restorable */
    void (*prev)(int) = signal(SIGXFSZ, SIG_IGN);
    CHECK(setrlimit(RLIMIT_FSIZE, &small) == 0);
    CHECK(audio_wav_open(&w, path, 48000, 2, AUDIO_WAV_PCM16) == 0);
    static float big[48000];
    int rc = 0;
    for (int k = 0; k < 6 && rc == 0; k++) rc = audio_wav_write_mono(&w, big, 48000);
    if (rc == 0) rc = audio_wav_commit(&w);
    setrlimit(RLIMIT_FSIZE, &was);
    signal(SIGXFSZ, prev);
    CHECK(rc == -1);
    CHECK_MSG(strstr(w.message, path) != NULL, "message: %s", w.message);
    audio_wav_abort(&w);
    CHECK(entries(fx->dir) == 1);
    size_t n = 0;
    uint8_t *b = slurp(path, &n);
    CHECK(b && n == 3 && memcmp(b, "old", 3) == 0);
    free(b);
    remove_all(fx);
}

int main(void)
{
    fixture fx = {tk_tmpdir()};
    FX_RUN(pcm16_stereo_header_and_samples, &fx);
    FX_RUN(float_mono_header, &fx);
    FX_RUN(whole_or_nothing, &fx);
    tk_rmtree(fx.dir);
    free(fx.dir);
    return TESTKIT_DONE();
}
