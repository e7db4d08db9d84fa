/* render.c: the render context: backend, loader table, scene, HUD and the frame's pixels. */
#define _POSIX_C_SOURCE 200809L
#include "render/render_internal.h"
#include "sim/base/clock.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

void render_def_default(render_def *d)
{
    memset(d, 0, sizeof *d);
    d->width_px = 1280;
    d->height_px = 720;
    d->backend = RENDER_BACKEND_OSMESA;
    d->window_title = "autorot";
    d->camera = RENDER_CAMERA_SIDE;
    d->ghost = true;
    d->draw_scene = true;
    d->hud = true;
    d->hv_inset = true;
    d->trails = true;
    d->shadow = true;
    d->msaa_samples = 0;
    d->hud_mode = RENDER_HUD_AUTO;
    d->ghost_alpha = 0.35;
    d->rpm_arcs.yellow_low_pct = 80.0;
    d->rpm_arcs.green_low_pct = 90.0;
    d->rpm_arcs.green_high_pct = 110.0;
    d->rpm_arcs.yellow_high_pct = 115.0;
}

static void set_err(char *err, size_t n, const char *msg)
{
    if (err && n) snprintf(err, n, "%s", msg);
}

static render_hud_mode hud_mode_of(const render_ctx *ctx)
{
    if (ctx->def.hud_mode != RENDER_HUD_AUTO) return ctx->def.hud_mode;
    return ctx->backend->headless ? RENDER_HUD_CPU : RENDER_HUD_GL;
}

render_ctx *render_create(const render_def *def, const heli_params *heli, char *err,
                          size_t err_size)
{
    assert(def && heli);
    char msg[RENDER_ERROR_MAX] = "";
    const char *bad = heli_params_check(heli);
    if (bad) {
        snprintf(msg, sizeof msg, "render: helicopter parameter %s out of range", bad);
        set_err(err, err_size, msg);
        return NULL;
    }
    if (def->width_px < 16 || def->height_px < 16 || def->width_px > 8192 ||
        def->height_px > 8192) {
        snprintf(msg, sizeof msg, "render: size %dx%d outside 16..8192", def->width_px,
                 def->height_px);
        set_err(err, err_size, msg);
        return NULL;
    }
    if (!(def->ghost_alpha >= 0.0 && def->ghost_alpha <= 1.0)) {
        set_err(err, err_size, "render: ghost_alpha outside 0..1");
        return NULL;
    }
    render_ctx *ctx = calloc(1, sizeof *ctx);
    if (!ctx) {
        set_err(err, err_size, "render: out of memory");
        return NULL;
    }
    ctx->def = *def;
    snprintf(ctx->window_title, sizeof ctx->window_title, "%s",
             def->window_title ? def->window_title : "autorot");
    ctx->def.window_title = ctx->window_title;
    ctx->heli = *heli;
    const int w = def->width_px, h = def->height_px;

    if (def->backend == RENDER_BACKEND_SDL)
        ctx->backend = render_backend_sdl_create(w, h, ctx->window_title, def->vsync,
                                                 def->fullscreen, msg, sizeof msg);
    else
        ctx->backend = render_backend_osmesa_create(w, h, msg, sizeof msg);
    if (!ctx->backend) goto fail;
    if (ctx->def.hud_mode == RENDER_HUD_CPU && !ctx->backend->headless) {
        snprintf(msg, sizeof msg, "render: HUD mode CPU needs a headless backend");
        goto fail;
    }
    char missing[64] = "";
    if (render_gl_load(&ctx->gl, render_backend_get_proc, ctx->backend, missing, sizeof missing) !=
        0) {
        snprintf(msg, sizeof msg, "render: GL entry point %s missing", missing);
        goto fail;
    }
    const GLubyte *ver = ctx->gl.GetString(GL_VERSION), *ren = ctx->gl.GetString(GL_RENDERER);
    snprintf(ctx->gl_version, sizeof ctx->gl_version, "%s", ver ? (const char *)ver : "?");
    snprintf(ctx->gl_renderer, sizeof ctx->gl_renderer, "%s", ren ? (const char *)ren : "?");

    char serr[RENDER_ERROR_MAX] = "";
    if (render_scene_init(&ctx->scene, &ctx->gl, heli, w, h, def->msaa_samples,
                          ctx->backend->headless, serr, sizeof serr) != 0) {
        snprintf(msg, sizeof msg, "render: %s", serr);
        render_scene_free(&ctx->scene);
        goto fail;
    }
    ctx->scene_ready = true;

    ctx->stride = w * 4;
    ctx->pixels = calloc((size_t)ctx->stride * (size_t)h, 1);
    if (!ctx->pixels) {
        snprintf(msg, sizeof msg, "render: out of memory for %dx%d pixels", w, h);
        goto fail;
    }
    if (hud_mode_of(ctx) == RENDER_HUD_CPU)
        ctx->hud_surface =
            cairo_image_surface_create_for_data(ctx->pixels, CAIRO_FORMAT_RGB24, w, h, ctx->stride);
    else
        ctx->hud_surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    if (cairo_surface_status(ctx->hud_surface) != CAIRO_STATUS_SUCCESS) {
        snprintf(msg, sizeof msg, "render: HUD surface: %s",
                 cairo_status_to_string(cairo_surface_status(ctx->hud_surface)));
        goto fail;
    }
    return ctx;

fail:
    set_err(err, err_size, msg);
    render_destroy(ctx);
    return NULL;
}

void render_destroy(render_ctx *ctx)
{
    if (!ctx) return;
    if (ctx->hud_surface) cairo_surface_destroy(ctx->hud_surface);
    if (ctx->scene_ready && ctx->backend->make_current(ctx->backend) == 0)
        render_scene_free(&ctx->scene);
    if (ctx->backend) ctx->backend->destroy(ctx->backend);
    free(ctx->pixels);
    free(ctx);
}

static int gl_check(render_ctx *ctx, const char *where)
{
    GLenum e = ctx->gl.GetError();
    if (e == GL_NO_ERROR) return 0;
    snprintf(ctx->error, sizeof ctx->error, "render: GL error 0x%04x %s", (unsigned)e, where);
    return -1;
}

/* Draws the HUD on the context's surface; with rects, clears those first (GL overlay). */
static void hud_to_surface(render_ctx *ctx, const render_frame *f, const render_rect *rects,
                           int n_rects)
{
    cairo_t *cr = cairo_create(ctx->hud_surface);
    if (rects) {
        cairo_set_operator(cr, CAIRO_OPERATOR_CLEAR);
        for (int i = 0; i < n_rects; i++)
            cairo_rectangle(cr, rects[i].x, rects[i].y, rects[i].w, rects[i].h);
        cairo_fill(cr);
        cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
    }
    render_hud_draw(cr, ctx->def.width_px, ctx->def.height_px, &ctx->def, f);
    cairo_destroy(cr);
    cairo_surface_flush(ctx->hud_surface);
}

/* Straight into the window when it can take the frame as it is (its size, its own depth and
 * stencil, no multisampling), else into the FBO, resolved or blitted after. Chosen at each
 * frame: a full-screen window's drawable may differ from the frame's size. */
static void choose_target(render_ctx *ctx)
{
    const render_backend *b = ctx->backend;
    const bool direct = !b->headless && !ctx->def.window_readback && b->window_depth_stencil &&
                        ctx->scene.samples <= 1 && b->window_width == ctx->def.width_px &&
                        b->window_height == ctx->def.height_px;
    ctx->scene.target = direct ? 0 : ctx->scene.fbo_draw;
    ctx->presented = false;
}

/* Names the first non-finite field of a pose, or NULL. */
static const char *pose_bad_field(const render_pose *p)
{
    if (!isfinite(p->x_m)) return "x_m";
    if (!isfinite(p->height_m)) return "height_m";
    if (!isfinite(p->pitch_rad)) return "pitch_rad";
    if (!isfinite(p->rotor_azimuth_rad)) return "rotor_azimuth_rad";
    if (!isfinite(p->tail_rotor_azimuth_rad)) return "tail_rotor_azimuth_rad";
    if (!isfinite(p->flap_rad)) return "flap_rad";
    return NULL;
}

int render_set_helicopter(render_ctx *ctx, const heli_params *heli)
{
    assert(ctx && heli);
    const char *bad = heli_params_check(heli);
    if (bad) {
        snprintf(ctx->error, sizeof ctx->error, "render: helicopter parameter %s out of range",
                 bad);
        return -1;
    }
    if (ctx->backend->make_current(ctx->backend) != 0) {
        snprintf(ctx->error, sizeof ctx->error, "render: %s", ctx->backend->error);
        return -1;
    }
    if (render_scene_set_heli(&ctx->scene, heli) != 0) {
        snprintf(ctx->error, sizeof ctx->error, "render: out of memory for the helicopter");
        return -1;
    }
    ctx->heli = *heli;
    return gl_check(ctx, "making the helicopter's meshes");
}

int render_draw(render_ctx *ctx, const render_frame *f)
{
    assert(ctx && f);
    /* Poses place the camera: a non-finite one is refused (HUD values show "---" instead). */
    const char *bad = pose_bad_field(&f->heli);
    if (bad || (f->ghost_visible && pose_bad_field(&f->ghost))) {
        snprintf(ctx->error, sizeof ctx->error, "render: %s pose has a non-finite %s",
                 bad ? "helicopter" : "ghost", bad ? bad : pose_bad_field(&f->ghost));
        return -1;
    }
    if (!isfinite(f->time_since_failure_s) || f->trail_count < 0 || f->ghost_trail_count < 0 ||
        (f->trail_count > 0 && !f->trail) || (f->ghost_trail_count > 0 && !f->ghost_trail)) {
        snprintf(ctx->error, sizeof ctx->error, "render: frame time or trail arrays invalid");
        return -1;
    }
    render_backend *b = ctx->backend;
    if (b->make_current(b) != 0) {
        snprintf(ctx->error, sizeof ctx->error, "render: %s", b->error);
        return -1;
    }
    const render_gl *gl = &ctx->gl;
    render_camera_kind kind = f->camera != RENDER_CAMERA_DEFAULT ? f->camera : ctx->def.camera;
    render_view view;
    render_camera_compute(kind, &ctx->scene.geom, &f->heli, ctx->def.width_px, ctx->def.height_px,
                          ctx->scene.flip_y, &view);
    const render_hud_mode mode = hud_mode_of(ctx);
    choose_target(ctx);

    double t0 = 1e3 * clock_monotonic_s();
    render_scene_draw(&ctx->scene, &ctx->def, f, &view);
    gl->Finish();
    double t1 = 1e3 * clock_monotonic_s();
    ctx->timing.scene_ms = t1 - t0;
    ctx->timing.hud_ms = 0.0;
    ctx->timing.readback_ms = 0.0;
    if (gl_check(ctx, "drawing the scene") != 0) return -1;

    if (ctx->def.hud && mode == RENDER_HUD_GL) {
        /* Only the HUD's panels are cleared, uploaded and blended (a full-frame overlay cost
         * three times as much on llvmpipe). */
        render_rect rects[RENDER_HUD_RECTS];
        const int n = render_hud_rects(ctx->def.width_px, ctx->def.height_px, f, rects);
        hud_to_surface(ctx, f, rects, n);
        render_scene_overlay(&ctx->scene, cairo_image_surface_get_data(ctx->hud_surface),
                             cairo_image_surface_get_stride(ctx->hud_surface), rects, n);
        gl->Finish();
        double t2 = 1e3 * clock_monotonic_s();
        ctx->timing.hud_ms = t2 - t1;
        t1 = t2;
        if (gl_check(ctx, "drawing the HUD overlay") != 0) return -1;
    }
    if (b->headless) {
        render_scene_resolve(&ctx->scene, false, 0, 0);
        render_scene_read(&ctx->scene, ctx->pixels, ctx->stride);
        double t2 = 1e3 * clock_monotonic_s();
        ctx->timing.readback_ms = t2 - t1;
        if (gl_check(ctx, "reading the frame back") != 0) return -1;
        if (ctx->def.hud && mode == RENDER_HUD_CPU) {
            cairo_surface_mark_dirty(ctx->hud_surface);
            hud_to_surface(ctx, f, NULL, 0);
            ctx->timing.hud_ms = 1e3 * clock_monotonic_s() - t2;
        }
    } else {
        render_scene_resolve(&ctx->scene, true, b->window_width, b->window_height);
        if (gl_check(ctx, "showing the frame") != 0) return -1;
    }
    return 0;
}

int render_draw_picture(render_ctx *ctx, const uint8_t *bgra, int stride_bytes)
{
    assert(ctx && bgra);
    render_backend *b = ctx->backend;
    if (stride_bytes < 4 * ctx->def.width_px) {
        snprintf(ctx->error, sizeof ctx->error, "render: picture stride %d too small",
                 stride_bytes);
        return -1;
    }
    if (b->make_current(b) != 0) {
        snprintf(ctx->error, sizeof ctx->error, "render: %s", b->error);
        return -1;
    }
    choose_target(ctx);
    const double t0 = 1e3 * clock_monotonic_s();
    render_scene_clear(&ctx->scene, 0.0f, 0.0f, 0.0f);
    const render_rect all = {0, 0, ctx->def.width_px, ctx->def.height_px};
    render_scene_overlay(&ctx->scene, bgra, stride_bytes, &all, 1);
    ctx->gl.Finish();
    ctx->timing = (render_timing){.hud_ms = 1e3 * clock_monotonic_s() - t0};
    if (gl_check(ctx, "drawing a picture") != 0) return -1;
    if (b->headless) {
        render_scene_resolve(&ctx->scene, false, 0, 0);
        render_scene_read(&ctx->scene, ctx->pixels, ctx->stride);
    } else {
        render_scene_resolve(&ctx->scene, true, b->window_width, b->window_height);
    }
    return gl_check(ctx, "showing a picture");
}

const uint8_t *render_pixels(render_ctx *ctx, int *stride_bytes)
{
    if (!ctx->backend->headless) {
        /* Window: read the frame (bottom row first) and turn it over. */
        if (ctx->scene.target == 0 && ctx->presented) {
            snprintf(ctx->error, sizeof ctx->error,
                     "render: the window's frame is gone once presented (window_readback keeps "
                     "it)");
            return NULL;
        }
        if (ctx->backend->make_current(ctx->backend) != 0) {
            snprintf(ctx->error, sizeof ctx->error, "render: %s", ctx->backend->error);
            return NULL;
        }
        render_scene_resolve(&ctx->scene, false, 0, 0);
        render_scene_read(&ctx->scene, ctx->pixels, ctx->stride);
        if (gl_check(ctx, "reading the window's frame") != 0) return NULL;
        const int h = ctx->def.height_px;
        uint8_t *row = malloc((size_t)ctx->stride);
        if (!row) {
            snprintf(ctx->error, sizeof ctx->error, "render: out of memory");
            return NULL;
        }
        for (int y = 0; y < h / 2; y++) {
            uint8_t *a = ctx->pixels + (size_t)y * ctx->stride;
            uint8_t *c = ctx->pixels + (size_t)(h - 1 - y) * ctx->stride;
            memcpy(row, a, (size_t)ctx->stride);
            memcpy(a, c, (size_t)ctx->stride);
            memcpy(c, row, (size_t)ctx->stride);
        }
        free(row);
    }
    if (stride_bytes) *stride_bytes = ctx->stride;
    return ctx->pixels;
}

int render_present(render_ctx *ctx)
{
    if (ctx->backend->headless) return 0;
    /* Another context (an OSMesa one, say) may be current on this thread: libglapi keeps one
     * current context per thread for every Mesa driver in the process. */
    if (ctx->backend->make_current(ctx->backend) != 0 || ctx->backend->present(ctx->backend) != 0) {
        snprintf(ctx->error, sizeof ctx->error, "render: %s", ctx->backend->error);
        return -1;
    }
    ctx->presented = true;
    return 0;
}

bool render_project(const render_ctx *ctx, const render_frame *frame, double x_m, double y_m,
                    double z_m, double *px, double *py)
{
    render_camera_kind kind =
        frame->camera != RENDER_CAMERA_DEFAULT ? frame->camera : ctx->def.camera;
    render_view v;
    render_camera_compute(kind, &ctx->scene.geom, &frame->heli, ctx->def.width_px,
                          ctx->def.height_px, false, &v);
    double w;
    m3d_vec3 c = m3d_project(&v.view_proj, m3d_v3(x_m, y_m, z_m), &w);
    if (w <= 1e-9) return false;
    *px = (0.5 + 0.5 * c.x / w) * ctx->def.width_px;
    *py = (0.5 - 0.5 * c.y / w) * ctx->def.height_px;
    return true;
}

int render_width(const render_ctx *ctx)
{
    return ctx->def.width_px;
}
int render_height(const render_ctx *ctx)
{
    return ctx->def.height_px;
}
const char *render_error(const render_ctx *ctx)
{
    return ctx->error;
}
const char *render_gl_version(const render_ctx *ctx)
{
    return ctx->gl_version;
}
const char *render_gl_renderer(const render_ctx *ctx)
{
    return ctx->gl_renderer;
}
render_timing render_last_timing(const render_ctx *ctx)
{
    return ctx->timing;
}
