/* bench_render: renders N frames of the synthetic flight (render/synthetic.h) including PNG
 * encoding on the frame writer's threads, and prints frames per second with the per-stage
 * milliseconds; then the floors measured in the same run: an empty scene (clear + read-back +
 * encode only), and the PNG encode of a blank frame (one colour) on one thread.
 *
 *   bench_render [--frames N] [--size WxH] [--camera side|chase|cockpit] [--msaa S]
 *                [--hud cpu|gl|off] [--threads T] [--codec isal|libdeflate] [--level L]
 *                [--filter F] [--out DIR]
 *                [--no-floor] [--no-png] [--window] [--encode-table]
 *
 * --window draws into an SDL2 GL window instead (no PNG; needs a display, e.g. xvfb-run) and
 * times render_present as well: the budget of `autorot fly` is 16 ms a frame.
 * --encode-table renders 8 frames spread over the flight and encodes each at ISA-L's levels 0 to
 * 3 and libdeflate's 0 to 6 with every filter on one thread: processor time and size a frame (no
 * file written), beside the blank frame's.
 *
 * "cpu" is the whole process's processor time a frame (all threads): on a machine of C free
 * cores the rate can be at most 1000 C / cpu frames a second. Frames go to DIR (default: a
 * fresh directory under /tmp, removed afterwards). */
#define _POSIX_C_SOURCE 200809L
#include "render/frame_writer.h"
#include "sim/base/clock.h"
#include "render/render.h"
#include "render/synthetic.h"

#include <dirent.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* CPU time of the whole process (all threads, user + system), ms. */
static double cpu_ms(void)
{
    return 1e3 * clock_process_cpu_s();
}

/* The encoder's floor: one blank 1280x720-like frame (width x height of one colour) encoded
 * `reps` times on this thread; processor ms a frame, and its bytes. */
static double blank_encode_ms(const render_png_opts *png, int width, int height, size_t *bytes)
{
    uint8_t *px = malloc((size_t)width * height * 4);
    render_png_encoder *e = render_png_encoder_create(png);
    double ms = -1.0;
    if (px && e) {
        for (size_t i = 0; i < (size_t)width * height; i++) {
            px[4 * i] = 230; /* the sky's blue, more or less */
            px[4 * i + 1] = 190;
            px[4 * i + 2] = 150;
            px[4 * i + 3] = 255;
        }
        enum { REPS = 10 };
        const uint8_t *out;
        double c0 = 0.0;
        for (int r = 0; r <= REPS; r++) {
            if (r == 1) c0 = clock_thread_cpu_s(); /* the first one warms the buffers */
            if (render_png_encode(e, px, width, height, 4 * width, &out, bytes, NULL, 0)) break;
            if (r == REPS) ms = 1e3 * (clock_thread_cpu_s() - c0) / REPS;
        }
    }
    render_png_encoder_destroy(e);
    free(px);
    return ms;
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
    bool floor, png_on, window, encode_table;
} bench_opts;

static render_ctx *make_ctx(const bench_opts *o, const heli_params *hp, bool empty)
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
    if (!ctx) fprintf(stderr, "bench_render: %s\n", err);
    return ctx;
}

/* The synthetic flight and its ghost (flaring lower, a little ahead). */
static void make_flight(const heli_params *hp, render_synth *pilot, render_synth *ghost)
{
    render_synth_def sd;
    render_synth_def_default(&sd);
    render_synth_create(pilot, &sd, hp);
    sd.flare_height_m = 28.0;
    sd.x0_m = 6.0;
    render_synth_create(ghost, &sd, hp);
}

/* --encode-table: 8 frames of the flight, each encoded at every level and filter. */
static int encode_table(const bench_opts *o, const heli_params *hp)
{
    enum { FRAMES = 8 };
    render_ctx *ctx = make_ctx(o, hp, false);
    if (!ctx) return 1;
    render_synth pilot, ghost;
    make_flight(hp, &pilot, &ghost);
    const size_t size = (size_t)o->width * o->height * 4;
    uint8_t *px = malloc(FRAMES * size);
    int rc = px ? 0 : 1;
    for (int i = 0; i < FRAMES && rc == 0; i++) {
        render_frame f;
        render_synth_frame(&pilot, &ghost, -2.0 + (pilot.touchdown_s + 4.0) * i / (FRAMES - 1), &f);
        int stride;
        const uint8_t *p = render_draw(ctx, &f) == 0 ? render_pixels(ctx, &stride) : NULL;
        if (!p) {
            fprintf(stderr, "bench_render: %s\n", render_error(ctx));
            rc = 1;
            break;
        }
        for (int y = 0; y < o->height; y++)
            memcpy(px + i * size + (size_t)y * o->width * 4, p + (size_t)y * stride,
                   (size_t)o->width * 4);
    }
    printf("PNG encode on one thread, %d frames of the flight %dx%d: cpu ms and KB a frame "
           "(blank frame: cpu ms, bytes)\n",
           FRAMES, o->width, o->height);
    /* ISA-L's levels 0-3, then libdeflate's 0-4 and 6 (9: 10x the CPU of 1 for 25 % less) */
    static const struct {
        render_png_codec codec;
        int level;
    } runs[] = {{RENDER_PNG_CODEC_ISAL, 0},       {RENDER_PNG_CODEC_ISAL, 1},
                {RENDER_PNG_CODEC_ISAL, 2},       {RENDER_PNG_CODEC_ISAL, 3},
                {RENDER_PNG_CODEC_LIBDEFLATE, 0}, {RENDER_PNG_CODEC_LIBDEFLATE, 1},
                {RENDER_PNG_CODEC_LIBDEFLATE, 2}, {RENDER_PNG_CODEC_LIBDEFLATE, 3},
                {RENDER_PNG_CODEC_LIBDEFLATE, 4}, {RENDER_PNG_CODEC_LIBDEFLATE, 6}};
    for (int li = 0; li < (int)(sizeof runs / sizeof runs[0]) && rc == 0; li++)
        for (int f = 0; f < RENDER_PNG_FILTER_COUNT && rc == 0; f++) {
            const render_png_opts opts = {runs[li].level, (render_png_filter)f, runs[li].codec};
            render_png_encoder *e = render_png_encoder_create(&opts);
            if (!e) {
                rc = 1;
                break;
            }
            const uint8_t *out;
            size_t n = 0, bytes = 0;
            render_png_encode(e, px, o->width, o->height, 4 * o->width, &out, &n, NULL, 0);
            const double c0 = clock_thread_cpu_s();
            for (int i = 0; i < FRAMES; i++) {
                render_png_encode(e, px + i * size, o->width, o->height, 4 * o->width, &out, &n,
                                  NULL, 0);
                bytes += n;
            }
            const double ms = 1e3 * (clock_thread_cpu_s() - c0) / FRAMES;
            render_png_encoder_destroy(e);
            size_t blank_bytes = 0;
            const double blank = blank_encode_ms(&opts, o->width, o->height, &blank_bytes);
            printf("%-10s level %2d %-5s: cpu %6.2f ms %6zu KB  (blank %5.2f ms, %6zu bytes)\n",
                   render_png_codec_name(opts.codec), opts.deflate_level,
                   render_png_filter_name(opts.filter), ms, bytes / FRAMES / 1024, blank,
                   blank_bytes);
            fflush(stdout);
        }
    free(px);
    render_synth_free(&pilot);
    render_synth_free(&ghost);
    render_destroy(ctx);
    return rc;
}

typedef struct run_result {
    double fps, cpu_ms, encode_cpu_ms;
} run_result;

/* Renders opts->frames frames (empty: the floor) and prints one result line; res may be NULL. */
static int run(const bench_opts *o, const heli_params *hp, bool empty, const char *dir,
               run_result *res)
{
    render_ctx *ctx = make_ctx(o, hp, empty);
    if (!ctx) return 1;
    char err[512];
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
    render_synth pilot, ghost;
    make_flight(hp, &pilot, &ghost);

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
    const double enc_cpu = w ? render_frame_writer_encode_cpu_ms(w) / n : 0.0;
    printf("%s: fps: %.1f  (ms/frame: wall %.1f, render %.1f, hud %.1f, readback %.1f, "
           "encode %.1f (cpu %.1f) on %d thread(s), %s %.1f; cpu %.1f, all threads)\n",
           empty ? "floor (empty scene)" : "scene", 1e3 * n / total, total / n, scene / n, hud / n,
           readback / n, enc, enc_cpu, o->threads, o->window ? "present" : "submit/wait",
           submit / n, cpu / n);
    if (res) {
        res->fps = 1e3 * n / total;
        res->cpu_ms = cpu / n;
        res->encode_cpu_ms = enc_cpu;
    }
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
            o.png.deflate_level = atoi(argv[++i]);
        else if (!strcmp(a, "--codec") && v) {
            int c = render_png_codec_from_name(argv[++i]);
            if (c < 0) goto usage;
            o.png.codec = (render_png_codec)c;
        } else if (!strcmp(a, "--filter") && v) {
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
        else if (!strcmp(a, "--encode-table"))
            o.encode_table = true;
        else if (!strcmp(a, "--window")) {
            o.window = true;
            o.png_on = false;
        } else
            goto usage;
    }
    if (o.frames < 1 || o.png.deflate_level < 0 ||
        o.png.deflate_level > render_png_codec_max_level(o.png.codec))
        goto usage;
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
    printf("bench_render: %d frames %dx%d%s, msaa %d, hud %s, png %s level %d filter %s, %d "
           "encoder thread(s)%s\n",
           o.frames, o.width, o.height, o.window ? " in an SDL window" : "", o.msaa,
           o.hud == 0                 ? "off"
           : (o.hud == 2 || o.window) ? "gl"
                                      : "cpu",
           render_png_codec_name(o.png.codec), o.png.deflate_level,
           render_png_filter_name(o.png.filter), o.threads, o.png_on ? "" : ", no png");
    if (o.encode_table) {
        const int rc = encode_table(&o, &hp);
        if (!o.out) rmdir(dir);
        return rc;
    }
    run_result scene = {0}, empty = {0};
    int rc = run(&o, &hp, false, dir, &scene);
    if (rc == 0 && o.floor) rc = run(&o, &hp, true, dir, &empty);
    if (rc == 0 && o.floor) {
        size_t blank_bytes = 0;
        const double blank = blank_encode_ms(&o.png, o.width, o.height, &blank_bytes);
        printf("floor (blank-frame PNG encode): cpu %.2f ms, %zu bytes, one thread\n", blank,
               blank_bytes);
        printf("ratios: scene cpu/frame %.1fx the empty scene's", scene.cpu_ms / empty.cpu_ms);
        if (o.png_on && blank > 0.0)
            printf(", encode cpu/frame %.1fx the blank frame's", scene.encode_cpu_ms / blank);
        printf("; at most %.0f frames/s on 2 free cores (2000 / cpu)\n", 2000.0 / scene.cpu_ms);
    }
    if (!o.out) {
        remove_frames(dir);
        rmdir(dir);
    }
    return rc;
usage:
    fprintf(stderr, "usage: bench_render [--frames N] [--size WxH] [--camera side|chase|cockpit] "
                    "[--msaa S] [--hud cpu|gl|off] [--threads T] [--codec isal|libdeflate] "
                    "[--level L] "
                    "[--filter none|sub|up|avg|paeth] [--out DIR] [--no-floor] [--no-png] "
                    "[--window] [--encode-table]\n");
    return 2;
}
