/* frame_writer.c: a bounded queue of frame slots served by a few encoder threads. */
#define _POSIX_C_SOURCE 200809L
#include "render/frame_writer.h"
#include "sim/base/clock.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define FW_MAX_THREADS 16
#define FW_PATH_MAX    4096

typedef enum slot_state { SLOT_FREE = 0, SLOT_READY, SLOT_BUSY } slot_state;

typedef struct fw_slot {
    slot_state state;
    int index;
    int width, height;
    size_t capacity;
    uint8_t *pixels; /* width * 4 bytes a row */
} fw_slot;

struct render_frame_writer {
    char dir[FW_PATH_MAX];
    char prefix[64];
    render_png_opts png;
    int next_index;
    int written;
    double encode_ms, encode_cpu_ms;
    bool closing;
    char error[512];
    pthread_mutex_t lock;
    pthread_cond_t ready; /* a slot became READY, or closing */
    pthread_cond_t freed; /* a slot became FREE */
    int nthreads;
    pthread_t threads[FW_MAX_THREADS];
    int nslots;
    fw_slot *slots;
};

void render_frame_writer_def_default(render_frame_writer_def *d)
{
    memset(d, 0, sizeof *d);
    d->prefix = "frame_";
    d->threads = 2;
    d->queue_depth = 4;
    render_png_opts_default(&d->png);
}

static void *fw_worker(void *arg)
{
    render_frame_writer *w = arg;
    render_png_encoder *enc = render_png_encoder_create(&w->png); /* this worker's own */
    pthread_mutex_lock(&w->lock);
    if (!enc && !w->error[0])
        snprintf(w->error, sizeof w->error, "frame writer: no PNG encoder (out of memory)");
    for (;;) {
        /* The ready slot with the lowest index, so that frames come out roughly in order. */
        fw_slot *s = NULL;
        for (int i = 0; i < w->nslots; i++)
            if (w->slots[i].state == SLOT_READY && (!s || w->slots[i].index < s->index))
                s = &w->slots[i];
        if (!s) {
            if (w->closing) break;
            pthread_cond_wait(&w->ready, &w->lock);
            continue;
        }
        s->state = SLOT_BUSY;
        bool skip = w->error[0] != 0 || !enc; /* after an error, drain without writing */
        pthread_mutex_unlock(&w->lock);

        char path[FW_PATH_MAX + 96], err[512] = "";
        int rc = 0;
        const double t0 = clock_monotonic_s(), c0 = clock_thread_cpu_s();
        if (!skip) {
            snprintf(path, sizeof path, "%s/%s%05d.png", w->dir, w->prefix, s->index);
            rc = render_png_encode_file(enc, path, s->pixels, s->width, s->height, s->width * 4,
                                        err, sizeof err);
        }
        const double dt = 1e3 * (clock_monotonic_s() - t0), dc = 1e3 * (clock_thread_cpu_s() - c0);

        pthread_mutex_lock(&w->lock);
        if (!skip) {
            w->encode_ms += dt;
            w->encode_cpu_ms += dc;
            if (rc == 0)
                w->written++;
            else if (!w->error[0])
                snprintf(w->error, sizeof w->error, "frame writer: %s", err);
        }
        s->state = SLOT_FREE;
        pthread_cond_broadcast(&w->freed);
    }
    pthread_mutex_unlock(&w->lock);
    render_png_encoder_destroy(enc);
    return NULL;
}

render_frame_writer *render_frame_writer_create(const render_frame_writer_def *def, char *err,
                                                size_t err_size)
{
    if (!def->dir || !def->dir[0] || strlen(def->dir) >= FW_PATH_MAX) {
        if (err) snprintf(err, err_size, "frame writer: no directory");
        return NULL;
    }
    if (def->threads < 1 || def->threads > FW_MAX_THREADS) {
        if (err)
            snprintf(err, err_size, "frame writer: threads %d outside 1..%d", def->threads,
                     FW_MAX_THREADS);
        return NULL;
    }
    render_frame_writer *w = calloc(1, sizeof *w);
    if (!w) {
        if (err) snprintf(err, err_size, "frame writer: out of memory");
        return NULL;
    }
    snprintf(w->dir, sizeof w->dir, "%s", def->dir);
    snprintf(w->prefix, sizeof w->prefix, "%s", def->prefix ? def->prefix : "frame_");
    w->png = def->png;
    w->next_index = def->first_index;
    w->nslots = def->queue_depth > def->threads ? def->queue_depth : def->threads;
    w->slots = calloc((size_t)w->nslots, sizeof *w->slots);
    if (!w->slots) {
        free(w);
        if (err) snprintf(err, err_size, "frame writer: out of memory");
        return NULL;
    }
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->ready, NULL);
    pthread_cond_init(&w->freed, NULL);
    for (int i = 0; i < def->threads; i++) {
        if (pthread_create(&w->threads[i], NULL, fw_worker, w) != 0) {
            if (err) snprintf(err, err_size, "frame writer: cannot start thread %d", i);
            render_frame_writer_destroy(w);
            return NULL;
        }
        w->nthreads++;
    }
    return w;
}

int render_frame_writer_submit(render_frame_writer *w, const uint8_t *bgrx, int width, int height,
                               int stride_bytes)
{
    if (width <= 0 || height <= 0 || stride_bytes < 4 * width) {
        pthread_mutex_lock(&w->lock);
        if (!w->error[0]) snprintf(w->error, sizeof w->error, "frame writer: bad frame size");
        pthread_mutex_unlock(&w->lock);
        return -1;
    }
    pthread_mutex_lock(&w->lock);
    fw_slot *s = NULL;
    while (!w->error[0]) {
        for (int i = 0; i < w->nslots && !s; i++)
            if (w->slots[i].state == SLOT_FREE) s = &w->slots[i];
        if (s) break;
        pthread_cond_wait(&w->freed, &w->lock);
    }
    if (w->error[0]) {
        pthread_mutex_unlock(&w->lock);
        return -1;
    }
    s->state = SLOT_BUSY; /* ours while we copy */
    pthread_mutex_unlock(&w->lock);

    size_t need = (size_t)width * (size_t)height * 4;
    if (need > s->capacity) {
        uint8_t *p = realloc(s->pixels, need);
        if (!p) {
            pthread_mutex_lock(&w->lock);
            s->state = SLOT_FREE;
            if (!w->error[0]) snprintf(w->error, sizeof w->error, "frame writer: out of memory");
            pthread_mutex_unlock(&w->lock);
            return -1;
        }
        s->pixels = p;
        s->capacity = need;
    }
    for (int y = 0; y < height; y++)
        memcpy(s->pixels + (size_t)y * width * 4, bgrx + (size_t)y * stride_bytes,
               (size_t)width * 4);
    s->width = width;
    s->height = height;

    pthread_mutex_lock(&w->lock);
    s->index = w->next_index++;
    s->state = SLOT_READY;
    pthread_cond_signal(&w->ready);
    pthread_mutex_unlock(&w->lock);
    return 0;
}

int render_frame_writer_finish(render_frame_writer *w)
{
    pthread_mutex_lock(&w->lock);
    for (;;) {
        bool idle = true;
        for (int i = 0; i < w->nslots; i++)
            if (w->slots[i].state != SLOT_FREE) idle = false;
        if (idle) break;
        pthread_cond_wait(&w->freed, &w->lock);
    }
    int rc = w->error[0] ? -1 : 0;
    pthread_mutex_unlock(&w->lock);
    return rc;
}

int render_frame_writer_count(render_frame_writer *w)
{
    pthread_mutex_lock(&w->lock);
    int n = w->written;
    pthread_mutex_unlock(&w->lock);
    return n;
}

const char *render_frame_writer_error(render_frame_writer *w)
{
    /* Set once and never changed afterwards, so the pointer stays valid. */
    return w->error;
}

double render_frame_writer_encode_ms(render_frame_writer *w)
{
    pthread_mutex_lock(&w->lock);
    double ms = w->encode_ms;
    pthread_mutex_unlock(&w->lock);
    return ms;
}

double render_frame_writer_encode_cpu_ms(render_frame_writer *w)
{
    pthread_mutex_lock(&w->lock);
    double ms = w->encode_cpu_ms;
    pthread_mutex_unlock(&w->lock);
    return ms;
}

void render_frame_writer_destroy(render_frame_writer *w)
{
    if (!w) return;
    pthread_mutex_lock(&w->lock);
    w->closing = true;
    pthread_cond_broadcast(&w->ready);
    pthread_mutex_unlock(&w->lock);
    for (int i = 0; i < w->nthreads; i++) pthread_join(w->threads[i], NULL);
    for (int i = 0; i < w->nslots; i++) free(w->slots[i].pixels);
    free(w->slots);
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->ready);
    pthread_cond_destroy(&w->freed);
    free(w);
}
