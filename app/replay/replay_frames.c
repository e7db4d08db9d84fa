/* replay_frames.c: see replay_frames.h. */
#define _POSIX_C_SOURCE 200809L
#include "app/replay/replay_frames.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "render/frame_writer.h"
#include "sim/base/clock.h"

typedef struct replay_progress {
    bool tty;
    double t0, last;
} replay_progress;

static void replay_progress_show(replay_progress *p, int done, int total, bool final)
{
    const double now = clock_monotonic_s(), el = now - p->t0;
    const double fps = el > 0.0 ? done / el : 0.0;
    if (p->tty) {
        if (!final && now - p->last < 0.1) return;
        p->last = now;
        const int width = 30, fill = total ? (int)((double)width * done / total) : width;
        char bar[64];
        for (int i = 0; i < width; i++) bar[i] = i < fill ? '#' : '.';
        bar[width] = '\0';
        fprintf(stderr, "\rautorot replay: [%s] %d/%d frames, %.1f frames/s ", bar, done, total,
                fps);
        if (final) fputc('\n', stderr);
    } else {
        if (!final && now - p->last < 5.0) return;
        p->last = now;
        fprintf(stderr, "autorot replay: %d/%d frames (%.0f %%), %.1f frames/s\n", done, total,
                total ? 100.0 * done / total : 100.0, fps);
    }
}

/* Removes DIR/frame_NNNNN.png for NNNNN >= from (an earlier, longer replay's). */
static void replay_remove_stale(const char *dir, int from)
{
    for (int k = from; k < 100000; k++) {
        char path[1100];
        snprintf(path, sizeof path, "%s/frame_%05d.png", dir, k);
        if (unlink(path) != 0) break;
    }
}

int replay_frames_write(const replay_frames_def *d, replay_frames_result *out, char *msg,
                        size_t msg_size)
{
    memset(out, 0, sizeof *out);
    render_ctx *rctx = render_create(d->render, d->heli, msg, msg_size);
    if (!rctx) return -1;
    render_frame_writer_def wd;
    render_frame_writer_def_default(&wd);
    wd.dir = d->dir;
    render_frame_writer *fw = render_frame_writer_create(&wd, msg, msg_size);
    if (!fw) {
        render_destroy(rctx);
        return -1;
    }
    const int width = d->render->width_px, height = d->render->height_px;
    replay_progress pr = {.tty = isatty(STDERR_FILENO) == 1, .t0 = clock_monotonic_s()};
    pr.last = pr.t0;
    int rc = 0;
    for (int k = d->first; k < d->first + d->count; k++) {
        render_frame f;
        replay_frame(d->flight, k, d->view, &f);
        if (d->decorate) d->decorate(d->decorate_ctx, &f);
        int stride = 0;
        const uint8_t *px = NULL;
        if (render_draw(rctx, &f) != 0 || !(px = render_pixels(rctx, &stride))) {
            snprintf(msg, msg_size, "frame %d: %s", out->drawn, render_error(rctx));
            rc = -1;
            break;
        }
        if (render_frame_writer_submit(fw, px, width, height, stride) != 0) break;
        out->drawn++;
        replay_progress_show(&pr, out->drawn, d->count, false);
    }
    if (render_frame_writer_finish(fw) != 0 && rc == 0) {
        snprintf(msg, msg_size, "%s", render_frame_writer_error(fw));
        rc = -1;
    }
    out->render_s = clock_monotonic_s() - pr.t0;
    if (rc) fputc('\n', stderr);
    replay_progress_show(&pr, out->drawn, d->count, true);
    render_frame_writer_destroy(fw);
    render_destroy(rctx);
    if (rc == 0) replay_remove_stale(d->dir, d->count);
    return rc;
}
