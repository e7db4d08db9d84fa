/* png_io.c: libpng writer (atomic) and reader. */
#define _POSIX_C_SOURCE 200809L
#include "render/png_io.h"

#include "sim/files/atomic_file.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

void render_png_opts_default(render_png_opts *o)
{
    o->zlib_level = 2;
    o->filter = RENDER_PNG_FILTER_NONE;
}

static const char *const filter_names[] = {"none", "sub", "up", "avg", "paeth", "all"};

int render_png_filter_from_name(const char *name)
{
    for (int i = 0; i < (int)(sizeof filter_names / sizeof filter_names[0]); i++)
        if (strcmp(name, filter_names[i]) == 0) return i;
    return -1;
}

const char *render_png_filter_name(render_png_filter f)
{
    return (f >= 0 && f <= RENDER_PNG_FILTER_ALL) ? filter_names[f] : "?";
}

/* libpng reports errors through this callback; the message goes to the caller's buffer. */
typedef struct png_err_ctx {
    char msg[256];
} png_err_ctx;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_err_ctx *e = png_get_error_ptr(png);
    /* libpng says "Write Error" when fwrite falls short; errno (this thread's) says why. */
    if (strcmp(msg, "Write Error") == 0 && errno) {
        char reason[128] = "";
        if (strerror_r(errno, reason, sizeof reason) != 0) snprintf(reason, sizeof reason, "?");
        snprintf(e->msg, sizeof e->msg, "%s: %s", msg, reason);
    } else {
        snprintf(e->msg, sizeof e->msg, "%s", msg);
    }
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static int png_filter_flags(render_png_filter f)
{
    switch (f) {
    case RENDER_PNG_FILTER_NONE:
        return PNG_FILTER_NONE;
    case RENDER_PNG_FILTER_SUB:
        return PNG_FILTER_SUB;
    case RENDER_PNG_FILTER_UP:
        return PNG_FILTER_UP;
    case RENDER_PNG_FILTER_AVG:
        return PNG_FILTER_AVG;
    case RENDER_PNG_FILTER_PAETH:
        return PNG_FILTER_PAETH;
    case RENDER_PNG_FILTER_ALL:
    default:
        return PNG_ALL_FILTERS;
    }
}

/* Encodes into an open stream; returns 0 or -1 with e->msg. */
static int encode(FILE *fp, const uint8_t *bgrx, int width, int height, int stride,
                  const render_png_opts *o, png_err_ctx *e)
{
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, e, on_png_error, on_png_warning);
    if (!png) {
        snprintf(e->msg, sizeof e->msg, "png_create_write_struct failed");
        return -1;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        snprintf(e->msg, sizeof e->msg, "png_create_info_struct failed");
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, fp);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, o->zlib_level);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, png_filter_flags(o->filter));
    png_write_info(png, info);
    png_set_bgr(png);                         /* memory order B,G,R */
    png_set_filler(png, 0, PNG_FILLER_AFTER); /* and a fourth byte to drop */
    for (int y = 0; y < height; y++)
        png_write_row(png, (png_const_bytep)(bgrx + (size_t)y * (size_t)stride));
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int render_png_write(const char *path, const uint8_t *bgrx, int width, int height, int stride_bytes,
                     const render_png_opts *opts, char *err, size_t err_size)
{
    render_png_opts def;
    if (!opts) {
        render_png_opts_default(&def);
        opts = &def;
    }
    if (width <= 0 || height <= 0 || stride_bytes < 4 * width || opts->zlib_level < 0 ||
        opts->zlib_level > 9) {
        if (err) snprintf(err, err_size, "%s: bad image size or zlib level", path);
        return -1;
    }
    /* The one atomic writer of the project: a temporary beside the target, renamed into
     * place once whole. */
    atomic_file f;
    if (atomic_file_open(&f, path)) {
        if (err) atomic_file_message(&f, err, err_size);
        return -1;
    }
    char buf[1 << 16];
    setvbuf(f.fp, buf, _IOFBF, sizeof buf);
    png_err_ctx e = {""};
    if (encode(f.fp, bgrx, width, height, stride_bytes, opts, &e) != 0) {
        atomic_file_abort(&f);
        if (err) snprintf(err, err_size, "%s: %s", path, e.msg);
        return -1;
    }
    if (atomic_file_commit(&f) != 0) {
        if (err) atomic_file_message(&f, err, err_size);
        return -1;
    }
    return 0;
}

int render_png_read(const char *path, uint8_t **bgra, int *width, int *height, char *err,
                    size_t err_size)
{
    *bgra = NULL;
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        if (err) snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    png_err_ctx e = {""};
    png_structp png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, &e, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        if (png) png_destroy_read_struct(&png, NULL, NULL);
        fclose(fp);
        if (err) snprintf(err, err_size, "%s: libpng init failed", path);
        return -1;
    }
    uint8_t *volatile out = NULL;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(fp);
        free(out);
        if (err) snprintf(err, err_size, "%s: %s", path, e.msg);
        return -1;
    }
    png_init_io(png, fp);
    png_read_info(png, info);
    png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    int type = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
    if (depth != 8 || (type != PNG_COLOR_TYPE_RGB && type != PNG_COLOR_TYPE_RGBA) || w > 16384 ||
        h > 16384) {
        snprintf(e.msg, sizeof e.msg, "not an 8-bit RGB(A) image of a sane size");
        png_longjmp(png, 1);
    }
    png_set_bgr(png);
    if (type == PNG_COLOR_TYPE_RGB) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    out = malloc((size_t)w * h * 4);
    if (!out) {
        snprintf(e.msg, sizeof e.msg, "out of memory");
        png_longjmp(png, 1);
    }
    for (png_uint_32 y = 0; y < h; y++) png_read_row(png, out + (size_t)y * w * 4, NULL);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(fp);
    *bgra = out;
    *width = (int)w;
    *height = (int)h;
    return 0;
}
