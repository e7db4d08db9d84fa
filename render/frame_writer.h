/* frame_writer.h: writes a sequence of frames as DIR/frame_00000.png, DIR/frame_00001.png, ...
 * on worker threads, so that PNG encoding overlaps rendering.
 *
 * submit() copies the pixels into a free slot of a bounded queue (blocking while all slots are
 * taken) and returns at once; workers encode and write each frame atomically (png_io.h). The
 * first error (a full disk, a missing directory) is kept: later submits fail at once with it
 * and finish() returns it; nothing prints. Frames are numbered in submission order. A writer is
 * used from one thread (the renderer's); its workers are its own. Memory: queue_depth frames.
 */
#ifndef AUTOROT_RENDER_FRAME_WRITER_H
#define AUTOROT_RENDER_FRAME_WRITER_H

#include <stddef.h>
#include <stdint.h>

#include "render/png_io.h"

typedef struct render_frame_writer render_frame_writer;

typedef struct render_frame_writer_def {
    const char *dir;     /* existing directory (copied); required */
    const char *prefix;  /* "frame_" (copied) */
    int first_index;     /* 0 */
    int threads;         /* 2 workers (bench/render at 1280x720 on 2 cores: one nearly
                            keeps up, the second absorbs slow frames) */
    int queue_depth;     /* 4 frames in flight (at least threads) */
    render_png_opts png; /* render_png_opts_default() */
} render_frame_writer_def;

void render_frame_writer_def_default(render_frame_writer_def *d);

/* Starts the workers. Returns NULL with err filled on failure. */
render_frame_writer *render_frame_writer_create(const render_frame_writer_def *def, char *err,
                                                size_t err_size);

/* Queues a copy of one frame (B,G,R,X rows, top first). Returns 0, or -1 if this or an earlier
 * frame failed (message in render_frame_writer_error()). */
int render_frame_writer_submit(render_frame_writer *w, const uint8_t *bgrx, int width, int height,
                               int stride_bytes);

/* Waits until every queued frame is written; returns 0 or -1 (first error). */
int render_frame_writer_finish(render_frame_writer *w);

/* Frames written so far, and the first error ("" if none). */
int render_frame_writer_count(render_frame_writer *w);
const char *render_frame_writer_error(render_frame_writer *w);

/* Milliseconds the workers spent encoding and writing, summed over frames: wall clock, and
 * their processor time. */
double render_frame_writer_encode_ms(render_frame_writer *w);
double render_frame_writer_encode_cpu_ms(render_frame_writer *w);

/* Finishes (if not yet) and frees; the error is lost, so call finish() first to see it. */
void render_frame_writer_destroy(render_frame_writer *w);

#endif
