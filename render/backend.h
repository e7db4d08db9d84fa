/* backend.h: the one small interface between render/ and a GL context provider.
 *
 * A backend owns a GL context (and for a window, the window) of a fixed size and hands out the
 * context's entry points; render/ draws into its own framebuffer objects and asks the backend
 * only to make the context current, to look up entry points and to present. One file per
 * backend: backend_osmesa.c (headless, llvmpipe) and backend_sdl.c (an SDL2 GL window).
 * Contexts are GL 3.3 core (OSMesa gives 4.5 core on llvmpipe). Errors: create returns NULL with
 * a message in err; the other calls return 0 or -1 with a message in the backend's error.
 * Ownership: whoever created a backend destroys it (render_ctx does, for the one it creates).
 */
#ifndef AUTOROT_RENDER_BACKEND_H
#define AUTOROT_RENDER_BACKEND_H

#include <stdbool.h>
#include <stddef.h>

#include "render/gl_loader.h"

typedef struct render_backend render_backend;

struct render_backend {
    const char *name;  /* "osmesa", "sdl" */
    int width, height; /* pixels of a frame (a window's size; headless: the FBOs' size) */
    bool headless;     /* true: nothing to present; frames are read back */
    int window_width, window_height; /* the window's drawable (a full-screen window's may
                                        differ from the frame's size); headless: the frame's */
    bool window_depth_stencil;       /* framebuffer 0 has 24-bit depth and 8-bit stencil, so that
                                        render/ can draw a frame of the window's size straight into
                                        it (headless: false) */
    char error[256];
    /* Makes the GL context current on the calling thread. */
    int (*make_current)(render_backend *b);
    /* The context's entry point called name, or NULL. */
    render_gl_proc (*get_proc)(render_backend *b, const char *name);
    /* Shows framebuffer 0 (swap); headless backends return 0. */
    int (*present)(render_backend *b);
    void (*destroy)(render_backend *b);
};

/* Headless OSMesa context of width x height (core profile, 24-bit depth, 8-bit stencil). */
render_backend *render_backend_osmesa_create(int width, int height, char *err, size_t err_size);

/* An SDL2 window of width x height with a GL 3.3 core context (double-buffered), swapping on
 * the display's vertical retrace when vsync (where the driver has it: adaptive if it can, else
 * plain, else none), full screen on the desktop when fullscreen. Initialises SDL's video
 * subsystem. */
render_backend *render_backend_sdl_create(int width, int height, const char *title, bool vsync,
                                          bool fullscreen, char *err, size_t err_size);

/* The get-proc callback for render_gl_load() over a backend (user is the backend). */
render_gl_proc render_backend_get_proc(void *user, const char *name);

#endif
