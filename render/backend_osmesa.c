/* backend_osmesa.c: the headless backend, an OSMesa (gallium llvmpipe) core-profile context.
 *
 * render/ draws into its own framebuffer objects and reads them back, so OSMesa's own colour
 * buffer (framebuffer 0) is only what OSMesaMakeCurrent requires: a small buffer, never drawn
 * to. This is the only file that includes <GL/osmesa.h>, and it calls no gl* function. */
#include "render/backend.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OSMESA_FB_SIZE 16

typedef struct osmesa_backend {
    render_backend base; /* first: the interface */
    OSMesaContext ctx;
    unsigned char *buffer; /* OSMESA_FB_SIZE^2 BGRA, required by OSMesaMakeCurrent */
} osmesa_backend;

static int osmesa_make_current(render_backend *b)
{
    osmesa_backend *o = (osmesa_backend *)b;
    if (!OSMesaMakeCurrent(o->ctx, o->buffer, GL_UNSIGNED_BYTE, OSMESA_FB_SIZE, OSMESA_FB_SIZE)) {
        snprintf(b->error, sizeof b->error, "OSMesaMakeCurrent failed");
        return -1;
    }
    return 0;
}

static render_gl_proc osmesa_get_proc(render_backend *b, const char *name)
{
    (void)b;
    /* OSMESAproc is an unprototyped void function pointer; the table holds void(*)(void). */
    return (render_gl_proc)OSMesaGetProcAddress(name);
}

static int osmesa_present(render_backend *b)
{
    (void)b;
    return 0;
}

static void osmesa_destroy(render_backend *b)
{
    osmesa_backend *o = (osmesa_backend *)b;
    if (!o) return;
    if (o->ctx) OSMesaDestroyContext(o->ctx);
    free(o->buffer);
    free(o);
}

render_backend *render_backend_osmesa_create(int width, int height, char *err, size_t err_size)
{
    if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
        if (err) snprintf(err, err_size, "osmesa: size %dx%d outside 1..8192", width, height);
        return NULL;
    }
    osmesa_backend *o = calloc(1, sizeof *o);
    if (!o) {
        if (err) snprintf(err, err_size, "osmesa: out of memory");
        return NULL;
    }
    o->base.name = "osmesa";
    o->base.width = width;
    o->base.height = height;
    o->base.headless = true;
    o->base.window_width = width;
    o->base.window_height = height;
    o->base.make_current = osmesa_make_current;
    o->base.get_proc = osmesa_get_proc;
    o->base.present = osmesa_present;
    o->base.destroy = osmesa_destroy;
    o->buffer = malloc(OSMESA_FB_SIZE * OSMESA_FB_SIZE * 4);
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_BGRA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    if (o->buffer) o->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!o->buffer || !o->ctx) {
        if (err)
            snprintf(err, err_size, "osmesa: cannot create a GL 3.3 core context%s",
                     o->buffer ? "" : " (out of memory)");
        osmesa_destroy(&o->base);
        return NULL;
    }
    if (osmesa_make_current(&o->base) != 0) {
        if (err) snprintf(err, err_size, "%s", o->base.error);
        osmesa_destroy(&o->base);
        return NULL;
    }
    return &o->base;
}
