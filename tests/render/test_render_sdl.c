/* test_render_sdl: both GL paths in one process. An OSMesa context and an SDL2 window context
 * live side by side and draw the same frame; each resolves its entry points through its own
 * loader table (OSMesaGetProcAddress, SDL_GL_GetProcAddress), so neither binds the other's
 * gl* symbols although libOSMesa, which exports them all, is linked in. The two images must
 * agree within the golden tolerance (test_render.c explains it), and drawing alternately on the
 * two must keep working.
 *
 * Needs an X display: ctest runs it under xvfb-run when that was found at configure time
 * (Debian package xvfb). Without a usable video driver (SDL_VIDEODRIVER=dummy, no display) it
 * reports itself skipped and passes. */
#define _GNU_SOURCE /* RTLD_NODELETE */
#include "testkit.h"

#include "render/png_io.h"
#include "render/render.h"
#include "render/synthetic.h"

#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

static heli_params s58;

static double diff_fraction(const uint8_t *a, int sa, const uint8_t *b, int sb, int w, int h,
                            int tol)
{
    long n = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const uint8_t *p = a + (size_t)y * sa + 4 * x, *q = b + (size_t)y * sb + 4 * x;
            for (int k = 0; k < 3; k++)
                if (abs(p[k] - q[k]) > tol) {
                    n++;
                    break;
                }
        }
    return (double)n / ((double)w * h);
}

static bool skipped;

/* The window draws straight into its framebuffer (readable until the swap), or with readback
 * through its FBO and a blit (readable after it). */
static void side_by_side(bool readback)
{
    const int w = 640, h = 360;
    render_def d;
    render_def_default(&d);
    d.width_px = w;
    d.height_px = h;
    char err[512] = "";
    d.backend = RENDER_BACKEND_SDL;
    d.window_readback = readback;
    d.window_title = "autorot test_render_sdl";
    render_ctx *win = render_create(&d, &s58, err, sizeof err);
    if (!win) {
        printf("     skipped: no SDL GL window (%s)\n", err);
        skipped = true;
        return;
    }
    d.backend = RENDER_BACKEND_OSMESA;
    render_ctx *off = render_create(&d, &s58, err, sizeof err);
    CHECK_MSG(off != NULL, "%s", err);
    printf("     window: %s | %s\n     osmesa: %s | %s\n", render_gl_version(win),
           render_gl_renderer(win), off ? render_gl_version(off) : "-",
           off ? render_gl_renderer(off) : "-");
    render_synth_def sd;
    render_synth_def_default(&sd);
    render_synth pilot, ghost;
    CHECK(render_synth_create(&pilot, &sd, &s58) == 0);
    sd.flare_height_m = 28.0;
    sd.x0_m = 6.0;
    CHECK(render_synth_create(&ghost, &sd, &s58) == 0);
    render_frame f;
    uint8_t *img_win = malloc((size_t)w * h * 4), *img_off = malloc((size_t)w * h * 4);
    /* Alternate between the two contexts over a few frames. */
    for (int i = 0; i < 3 && off && img_win && img_off; i++) {
        render_synth_frame(&pilot, &ghost, 15.0 + i, &f);
        CHECK_MSG(render_draw(win, &f) == 0, "window: %s", render_error(win));
        int sw = 0, so = 0;
        const uint8_t *pw = readback ? NULL : render_pixels(win, &sw);
        CHECK_MSG(render_present(win) == 0, "present: %s", render_error(win));
        if (readback) {
            pw = render_pixels(win, &sw);
        } else {
            /* Gone with the swap, and said so. */
            CHECK(render_pixels(win, NULL) == NULL);
            CHECK(strstr(render_error(win), "gone once presented") != NULL);
        }
        CHECK_MSG(pw, "window pixels: %s", render_error(win));
        CHECK_MSG(render_draw(off, &f) == 0, "osmesa: %s", render_error(off));
        const uint8_t *po = render_pixels(off, &so);
        CHECK(pw && po);
        if (!pw || !po) break;
        for (int y = 0; y < h; y++) {
            memcpy(img_win + (size_t)y * w * 4, pw + (size_t)y * sw, (size_t)w * 4);
            memcpy(img_off + (size_t)y * w * 4, po + (size_t)y * so, (size_t)w * 4);
        }
        double frac = diff_fraction(img_win, 4 * w, img_off, 4 * w, w, h, 8);
        CHECK_MSG(frac <= 0.01, "frame %d (%s): window and OSMesa differ in %.2f %% of pixels", i,
                  readback ? "through the FBO" : "straight into the window", 100.0 * frac);
        if (frac > 0.01 && getenv("AUTOROT_BINARY_DIR")) {
            char path[1024];
            snprintf(path, sizeof path, "%s/tests/render/sdl_window_%d.png",
                     getenv("AUTOROT_BINARY_DIR"), i);
            render_png_write(path, img_win, w, h, 4 * w, NULL, err, sizeof err);
            snprintf(path, sizeof path, "%s/tests/render/sdl_osmesa_%d.png",
                     getenv("AUTOROT_BINARY_DIR"), i);
            render_png_write(path, img_off, w, h, 4 * w, NULL, err, sizeof err);
        }
    }
    free(img_win);
    free(img_off);
    render_synth_free(&pilot);
    render_synth_free(&ghost);
    render_destroy(off);
    render_destroy(win);
}

TEST(osmesa_and_sdl_side_by_side)
{
    side_by_side(false);
}

TEST(window_readback_keeps_the_frame_after_the_swap)
{
    if (!skipped) side_by_side(true);
}

int main(void)
{
    /* SDL unloads the GL driver at SDL_Quit; keep Mesa's GLX driver mapped so that the leak
     * checker can name (and tests/lsan.supp suppress) the driver's own unreleased allocations. */
    const char *const drivers[] = {"libGLX_mesa.so.0",
                                   "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so"};
    for (int i = 0; i < 2; i++) (void)dlopen(drivers[i], RTLD_NOW | RTLD_NODELETE);
    heli_params_s58(&s58);
    RUN(osmesa_and_sdl_side_by_side);
    RUN(window_readback_keeps_the_frame_after_the_swap);
    if (skipped) printf("1 skipped\n");
    return TESTKIT_DONE();
}
