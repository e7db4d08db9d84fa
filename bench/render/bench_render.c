/* bench_render: renders N frames of the synthetic flight (render/synthetic.h) including PNG
 * encoding on the frame writer's threads, and prints frames per second with the per-stage
 * milliseconds; then the floor of an empty scene (clear + read-back + encode only).
 *
 *   bench_render [--frames N] [--size WxH] [--camera side|chase|cockpit] [--msaa S]
 *                [--hud cpu|gl|off] [--threads T] [--level L] [--filter F] [--out DIR]
 *                [--no-floor] [--no-png] [--window]
 *
 * --window draws into an SDL2 GL window instead (no PNG; needs a display, e.g. xvfb-run) and
 * times render_present as well: the budget of `autorot fly` is 16 ms a frame.
 *
 * Frames go to DIR (default: a fresh directory under /tmp, removed afterwards). */
#define _POSIX_C_SOURCE 200809L
#include "render/frame_writer.h"
#include "sim/base/clock.h"
#include "render/render.h"
#include "render/synthetic.h"

#include <dirent.h>
#include <sys/resource.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* CPU time of the whole process (all threads, user + system), ms. */
static double cpu_ms(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return 1e3 * (double)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-3 * (double)(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

static void remove_frames(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    char path[4200];
    while ((e = readdir(d)))
        if (strncmp(e->d_name, "frame_", 6) == 0) {
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            unlink(path);
        }
    closedir(d);
}

typedef struct bench_opts {
    int frames, width, height, msaa, threads;
    render_camera_kind camera;
    int hud; /* 0 off, 1 cpu, 2 gl */
    render_png_opts png;
    const char *out;
    bool floor, png_on, window;
} bench_opts;

/* Renders opts->frames frames (empty: the floor) and prints one result line. */
static int run(const bench_opts *o, const heli_params *hp, bool empty, const char *dir)
{
    render_def d;
    render_def_default(&d);
    d.width_px = o->width;
    d.height_px = o->height;
    d.camera = o->camera;
    d.msaa_samples = o->msaa;
    d.hud = o->hud != 0 && !empty;
    d.draw_scene = !empty;
    if (o->window) d.backend = RENDER_BACKEND_SDL;
    d.hud_mode = (o->hud == 2 || o->window) ? RENDER_HUD_GL : RENDER_HUD_CPU;
    char err[512];
    render_ctx *ctx = render_create(&d, hp, err, sizeof err);
    if (!ctx) {
        fprintf(stderr, "bench_render: %s\n", err);
        return 1;
    }
    render_frame_writer_def wd;
    render_frame_writer_def_default(&wd);
    wd.dir = dir;
    wd.threads = o->threads;
    wd.queue_depth = o->threads + 2;
    wd.png = o->png;
    render_frame_writer *w = o->png_on ? render_frame_writer_create(&wd, err, sizeof err) : NULL;
    if (o->png_on && !w) {
        fprintf(stderr, "bench_render: %s\n", err);
        render_destroy(ctx);
        return 1;
    }
    render_synth_def sd;
    render_synth_def_default(&sd);
    render_synth pilot, ghost;
    render_synth_create(&pilot, &sd, hp);
    sd.flare_height_m = 28.0;
    sd.x0_m = 6.0;
    render_synth_create(&ghost, &sd, hp);

    /* The flight from 2 s before the failure to 2 s after touchdown, spread over the frames;
     * one warm-up frame first (shader compilation). */
    const double t_start = -2.0, t_end = pilot.touchdown_s + 2.0;
    render_frame f;
    render_synth_frame(&pilot, &ghost, t_start, &f);
    if (render_draw(ctx, &f) != 0) {
        fprintf(stderr, "bench_render: %s\n", render_error(ctx));
        return 1;
    }
    double scene = 0, hud = 0, readback = 0, submit = 0;
    const double t0 = 1e3 * clock_monotonic_s(), c0 = cpu_ms();
    int rc = 0;
    for (int i = 0; i < o->frames && rc == 0; i++) {
        double t = t_start + (t_end - t_start) * i / (o->frames > 1 ? o->frames - 1 : 1);
        render_synth_frame(&pilot, &ghost, t, &f);
        if (render_draw(ctx, &f) != 0) {
            fprintf(stderr, "bench_render: %s\n", render_error(ctx));
            rc = 1;
            break;
        }
        render_timing tm = render_last_timing(ctx);
        scene += tm.scene_ms;
        hud += tm.hud_ms;
        readback += tm.readback_ms;
        double s0 = 1e3 * clock_monotonic_s();
        if (o->window) {
            if (render_present(ctx) != 0) rc = 1;
        } else if (w) {
            int stride;
            const uint8_t *px = render_pixels(ctx, &stride);
            if (render_frame_writer_submit(w, px, o->width, o->height, stride) != 0) rc = 1;
        }
        submit += 1e3 * clock_monotonic_s() - s0;
    }
    if (w && render_frame_writer_finish(w) != 0) rc = 1;
    const double total = 1e3 * clock_monotonic_s() - t0, cpu = cpu_ms() - c0;
    if (rc != 0 && w) fprintf(stderr, "bench_render: %s\n", render_frame_writer_error(w));
    const int n = o->frames;
    const double enc = w ? render_frame_writer_encode_ms(w) / n : 0.0;
    printf("%s: fps: %.1f  (ms/frame: wall %.1f, render %.1f, hud %.1f, readback %.1f, "
           "encode %.1f on %d thread(s), %s %.1f; cpu %.1f, all threads)\n",
           empty ? "floor (empty scene)" : "scene", 1e3 * n / total, total / n, scene / n, hud / n,
           readback / n, enc, o->threads, o->window ? "present" : "submit/wait", submit / n,
           cpu / n);
    render_frame_writer_destroy(w);
    render_synth_free(&pilot);
    render_synth_free(&ghost);
    render_destroy(ctx);
    return rc;
}

int main(int argc, char **argv)
{
    bench_opts o = {.frames = 300,
                    .width = 1280,
                    .height = 720,
                    .msaa = 0,
                    .threads = 2,
                    .camera = RENDER_CAMERA_SIDE,
                    .hud = 1,
                    .out = NULL,
                    .floor = true,
                    .png_on = true};
    render_png_opts_default(&o.png);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--frames") && v)
            o.frames = atoi(argv[++i]);
        else if (!strcmp(a, "--size") && v) {
            if (sscanf(argv[++i], "%dx%d", &o.width, &o.height) != 2) goto usage;
        } else if (!strcmp(a, "--msaa") && v)
            o.msaa = atoi(argv[++i]);
        else if (!strcmp(a, "--threads") && v)
            o.threads = atoi(argv[++i]);
        else if (!strcmp(a, "--level") && v)
            o.png.zlib_level = atoi(argv[++i]);
        else if (!strcmp(a, "--filter") && v) {
            int f = render_png_filter_from_name(argv[++i]);
            if (f < 0) goto usage;
            o.png.filter = (render_png_filter)f;
        } else if (!strcmp(a, "--hud") && v) {
            ++i;
            o.hud = !strcmp(argv[i], "off") ? 0 : !strcmp(argv[i], "gl") ? 2 : 1;
        } else if (!strcmp(a, "--camera") && v) {
            ++i;
            o.camera = !strcmp(argv[i], "chase")     ? RENDER_CAMERA_CHASE
                       : !strcmp(argv[i], "cockpit") ? RENDER_CAMERA_COCKPIT
                                                     : RENDER_CAMERA_SIDE;
        } else if (!strcmp(a, "--out") && v)
            o.out = argv[++i];
        else if (!strcmp(a, "--no-floor"))
            o.floor = false;
        else if (!strcmp(a, "--no-png"))
            o.png_on = false;
        else if (!strcmp(a, "--window")) {
            o.window = true;
            o.png_on = false;
        } else
            goto usage;
    }
    if (o.frames < 1) goto usage;
    char tmpdir[] = "/tmp/bench_render_XXXXXX";
    const char *dir = o.out;
    if (!dir) {
        if (!mkdtemp(tmpdir)) {
            perror("bench_render: mkdtemp");
            return 1;
        }
        dir = tmpdir;
    }
    heli_params hp;
    heli_params_s58(&hp);
    printf("bench_render: %d frames %dx%d%s, msaa %d, hud %s, png level %d filter %s, %d encoder "
           "thread(s)%s\n",
           o.frames, o.width, o.height, o.window ? " in an SDL window" : "", o.msaa,
           o.hud == 0                 ? "off"
           : (o.hud == 2 || o.window) ? "gl"
                                      : "cpu",
           o.png.zlib_level, render_png_filter_name(o.png.filter), o.threads,
           o.png_on ? "" : ", no png");
    int rc = run(&o, &hp, false, dir);
    if (rc == 0 && o.floor) rc = run(&o, &hp, true, dir);
    if (!o.out) {
        remove_frames(dir);
        rmdir(dir);
    }
    return rc;
usage:
    fprintf(stderr, "usage: bench_render [--frames N] [--size WxH] [--camera side|chase|cockpit] "
                    "[--msaa S] [--hud cpu|gl|off] [--threads T] [--level L] "
                    "[--filter none|sub|up|avg|paeth|all] [--out DIR] [--no-floor] [--no-png] "
                    "[--window]\n");
    return 2;
}
