/* backend_sdl.c: an SDL2 window with a GL 3.3 core context.
 *
 * Entry points come from SDL_GL_GetProcAddress, so that they are the window's driver's even
 * when libOSMesa (which exports every gl* symbol) is linked into the same program. Frames are
 * drawn straight into framebuffer 0 (24-bit depth, 8-bit stencil) when it has the frame's size,
 * else into render/'s FBO and blitted; present swaps. SDL's video subsystem
 * is initialised here and quit on destroy (SDL counts nested initialisations). */
#include "render/backend.h"

#include <SDL.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct sdl_backend {
    render_backend base; /* first: the interface */
    SDL_Window *window;
    SDL_GLContext gl;
    bool video_init;
} sdl_backend;

static int sdl_make_current(render_backend *b)
{
    sdl_backend *s = (sdl_backend *)b;
    /* SDL skips the bind when it believes this context is still current, but an OSMesa
     * context made current since then has replaced it in libglapi (shared by every Mesa
     * driver of the process): release first so that the bind really happens. */
    SDL_GL_MakeCurrent(s->window, NULL);
    if (SDL_GL_MakeCurrent(s->window, s->gl) != 0) {
        snprintf(b->error, sizeof b->error, "SDL_GL_MakeCurrent: %s", SDL_GetError());
        return -1;
    }
    return 0;
}

static render_gl_proc sdl_get_proc(render_backend *b, const char *name)
{
    (void)b;
    void *p = SDL_GL_GetProcAddress(name);
    render_gl_proc f;
    /* An object pointer to a function pointer: ISO C has no cast for it; POSIX guarantees the
     * representation, memcpy moves it. */
    _Static_assert(sizeof p == sizeof f, "function pointer size");
    memcpy(&f, &p, sizeof f);
    return f;
}

static int sdl_present(render_backend *b)
{
    sdl_backend *s = (sdl_backend *)b;
    SDL_GL_SwapWindow(s->window);
    return 0;
}

static void sdl_destroy(render_backend *b)
{
    sdl_backend *s = (sdl_backend *)b;
    if (!s) return;
    if (s->gl) SDL_GL_DeleteContext(s->gl);
    if (s->window) SDL_DestroyWindow(s->window);
    if (s->video_init) SDL_QuitSubSystem(SDL_INIT_VIDEO);
    free(s);
}

render_backend *render_backend_sdl_create(int width, int height, const char *title, bool vsync,
                                          bool fullscreen, char *err, size_t err_size)
{
    sdl_backend *s = calloc(1, sizeof *s);
    if (!s) {
        if (err) snprintf(err, err_size, "sdl: out of memory");
        return NULL;
    }
    s->base.name = "sdl";
    s->base.width = width;
    s->base.height = height;
    s->base.headless = false;
    s->base.make_current = sdl_make_current;
    s->base.get_proc = sdl_get_proc;
    s->base.present = sdl_present;
    s->base.destroy = sdl_destroy;
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
        if (err) snprintf(err, err_size, "sdl: SDL_Init(VIDEO): %s", SDL_GetError());
        free(s);
        return NULL;
    }
    s->video_init = true;
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    /* Depth and stencil in the window itself: on llvmpipe, blitting a frame from an FBO to
     * the window cost as much CPU as drawing the whole scene again (bench/render --window). A
     * driver without such a visual gets the window without them, and the FBO. */
    for (int attempt = 0; attempt < 2 && !s->gl; attempt++) {
        SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, attempt == 0 ? 24 : 0);
        SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, attempt == 0 ? 8 : 0);
        if (s->window) SDL_DestroyWindow(s->window);
        s->window = SDL_CreateWindow(
            title ? title : "autorot", SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width,
            height, SDL_WINDOW_OPENGL | (fullscreen ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0));
        /* X11 picks the window's visual from the attributes: without a match, the window
         * itself fails. */
        if (s->window) s->gl = SDL_GL_CreateContext(s->window);
    }
    if (!s->gl) {
        if (err)
            snprintf(err, err_size, "sdl: %s: %s",
                     s->window ? "SDL_GL_CreateContext" : "SDL_CreateWindow", SDL_GetError());
        sdl_destroy(&s->base);
        return NULL;
    }
    int depth = 0, stencil = 0;
    if (SDL_GL_GetAttribute(SDL_GL_DEPTH_SIZE, &depth) == 0 &&
        SDL_GL_GetAttribute(SDL_GL_STENCIL_SIZE, &stencil) == 0)
        s->base.window_depth_stencil = depth >= 24 && stencil >= 8;
    if (!vsync || (SDL_GL_SetSwapInterval(-1) != 0 && SDL_GL_SetSwapInterval(1) != 0))
        SDL_GL_SetSwapInterval(0);
    SDL_GL_GetDrawableSize(s->window, &s->base.window_width, &s->base.window_height);
    return &s->base;
}
