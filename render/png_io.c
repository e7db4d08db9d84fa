/* png_io.c: the PNG writer (ISA-L or libdeflate, atomic) and reader (libpng). */
#define _POSIX_C_SOURCE 200809L
#include "render/png_io.h"

#include "sim/files/atomic_file.h"

#include <errno.h>
#include <isa-l/igzip_lib.h>
#include <libdeflate.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void render_png_opts_default(render_png_opts *o)
{
    o->deflate_level = 1;
    o->filter = RENDER_PNG_FILTER_NONE;
    o->codec = RENDER_PNG_CODEC_ISAL;
}

static const char *const filter_names[RENDER_PNG_FILTER_COUNT] = {"none", "sub", "up", "avg",
                                                                  "paeth"};

int render_png_filter_from_name(const char *name)
{
    for (int i = 0; i < RENDER_PNG_FILTER_COUNT; i++)
        if (strcmp(name, filter_names[i]) == 0) return i;
    return -1;
}

const char *render_png_filter_name(render_png_filter f)
{
    return (f >= 0 && f < RENDER_PNG_FILTER_COUNT) ? filter_names[f] : "?";
}

static const char *const codec_names[RENDER_PNG_CODEC_COUNT] = {"isal", "libdeflate"};

int render_png_codec_from_name(const char *name)
{
    for (int i = 0; i < RENDER_PNG_CODEC_COUNT; i++)
        if (strcmp(name, codec_names[i]) == 0) return i;
    return -1;
}

const char *render_png_codec_name(render_png_codec c)
{
    return (c >= 0 && c < RENDER_PNG_CODEC_COUNT) ? codec_names[c] : "?";
}

int render_png_codec_max_level(render_png_codec c)
{
    return c == RENDER_PNG_CODEC_ISAL         ? ISAL_DEF_MAX_LEVEL
           : c == RENDER_PNG_CODEC_LIBDEFLATE ? 12
                                              : -1;
}

/* ---- The writer: the PNG specification's chunks around one zlib stream. ---- */

/* ISA-L's working memory a level (its suggested sizes; level 0 needs none). */
static size_t isal_level_buf_size(int level)
{
    switch (level) {
    case 1:
        return ISAL_DEF_LVL1_DEFAULT;
    case 2:
        return ISAL_DEF_LVL2_DEFAULT;
    case 3:
        return ISAL_DEF_LVL3_DEFAULT;
    default:
        return 0;
    }
}

struct render_png_encoder {
    render_png_opts opts;
    struct libdeflate_compressor *deflate; /* the libdeflate codec's */
    uint8_t *isal_buf;                     /* the ISA-L codec's level buffer (level >= 1) */
    uint8_t *raw; /* the filtered scanlines: a filter byte and 3 * width bytes a row */
    size_t raw_cap;
    uint8_t *rows; /* this row and the one above in RGB (the filters but none) */
    size_t rows_cap;
    uint8_t *png; /* the file */
    size_t png_cap;
};

render_png_encoder *render_png_encoder_create(const render_png_opts *opts)
{
    render_png_opts def;
    if (!opts) {
        render_png_opts_default(&def);
        opts = &def;
    }
    const int max_level = render_png_codec_max_level(opts->codec);
    if (max_level < 0 || opts->deflate_level < 0 || opts->deflate_level > max_level ||
        opts->filter < 0 || opts->filter >= RENDER_PNG_FILTER_COUNT)
        return NULL;
    render_png_encoder *e = calloc(1, sizeof *e);
    if (!e) return NULL;
    e->opts = *opts;
    if (opts->codec == RENDER_PNG_CODEC_LIBDEFLATE) {
        e->deflate = libdeflate_alloc_compressor(opts->deflate_level);
        if (!e->deflate) {
            free(e);
            return NULL;
        }
    } else if (isal_level_buf_size(opts->deflate_level) > 0) {
        e->isal_buf = malloc(isal_level_buf_size(opts->deflate_level));
        if (!e->isal_buf) {
            free(e);
            return NULL;
        }
    }
    return e;
}

void render_png_encoder_destroy(render_png_encoder *e)
{
    if (!e) return;
    if (e->deflate) libdeflate_free_compressor(e->deflate);
    free(e->isal_buf);
    free(e->raw);
    free(e->rows);
    free(e->png);
    free(e);
}

static int grow(uint8_t **buf, size_t *cap, size_t need)
{
    if (need <= *cap) return 0;
    uint8_t *p = realloc(*buf, need);
    if (!p) return -1;
    *buf = p;
    *cap = need;
    return 0;
}

static void put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

/* A chunk's frame around len bytes of data already at p + 8: length, type, and the CRC of the
 * type and data after them. Returns the chunk's size. */
static size_t chunk(uint8_t *p, const char type[4], size_t len)
{
    put_u32(p, (uint32_t)len);
    memcpy(p + 4, type, 4);
    put_u32(p + 8 + len, (uint32_t)libdeflate_crc32(0, p + 4, 4 + len));
    return 12 + len;
}

static void bgrx_to_rgb(uint8_t *dst, const uint8_t *src, int width)
{
    for (int x = 0; x < width; x++) {
        dst[3 * x] = src[4 * x + 2];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x];
    }
}

/* One row through a filter of the PNG specification (3 bytes a pixel): cur minus its
 * prediction from a (the byte a pixel to the left), b (the byte above) and c (above-left), 0
 * beyond the row's start. A loop each, so that the compiler vectorizes them. */
static void filter_row(render_png_filter f, uint8_t *out, const uint8_t *cur, const uint8_t *up,
                       size_t n)
{
    const size_t k = n < 3 ? n : 3; /* the first pixel: a = c = 0 */
    switch (f) {
    case RENDER_PNG_FILTER_SUB:
        memcpy(out, cur, k);
        for (size_t i = 3; i < n; i++) out[i] = (uint8_t)(cur[i] - cur[i - 3]);
        break;
    case RENDER_PNG_FILTER_UP:
        for (size_t i = 0; i < n; i++) out[i] = (uint8_t)(cur[i] - up[i]);
        break;
    case RENDER_PNG_FILTER_AVG:
        for (size_t i = 0; i < k; i++) out[i] = (uint8_t)(cur[i] - up[i] / 2);
        for (size_t i = 3; i < n; i++) out[i] = (uint8_t)(cur[i] - (cur[i - 3] + up[i]) / 2);
        break;
    case RENDER_PNG_FILTER_PAETH:
        for (size_t i = 0; i < k; i++) out[i] = (uint8_t)(cur[i] - up[i]); /* Paeth(0, b, 0) = b */
        for (size_t i = 3; i < n; i++) {
            const int a = cur[i - 3], b = up[i], c = up[i - 3];
            const int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
            out[i] = (uint8_t)(cur[i] - (pa <= pb && pa <= pc ? a : pb <= pc ? b : c));
        }
        break;
    default:
        memcpy(out, cur, n);
        break;
    }
}

/* The codec's worst case; ISA-L's: stored blocks (5 bytes of header each 65535 bytes at most),
 * the zlib header and trailer, and its largest block header, with room to spare. */
static size_t zlib_bound(const render_png_encoder *e, size_t raw)
{
    if (e->opts.codec == RENDER_PNG_CODEC_LIBDEFLATE)
        return libdeflate_zlib_compress_bound(e->deflate, raw);
    return raw + 5 * (raw / 65535 + 1) + 6 + ISAL_DEF_MAX_HDR_SIZE + 64;
}

/* The zlib stream of raw into out (cap bytes); its size, or 0 if it failed. */
static size_t compress_zlib(render_png_encoder *e, const uint8_t *raw, size_t n, uint8_t *out,
                            size_t cap)
{
    if (e->opts.codec == RENDER_PNG_CODEC_LIBDEFLATE)
        return libdeflate_zlib_compress(e->deflate, raw, n, out, cap);
    if (n > UINT32_MAX || cap > UINT32_MAX) return 0;
    struct isal_zstream s;
    isal_deflate_stateless_init(&s);
    s.level = (uint32_t)e->opts.deflate_level;
    s.level_buf = e->isal_buf;
    s.level_buf_size = (uint32_t)isal_level_buf_size(e->opts.deflate_level);
    s.gzip_flag = IGZIP_ZLIB;
    s.end_of_stream = 1;
    s.flush = NO_FLUSH;
    s.next_in = (uint8_t *)raw; /* ISA-L's field is not const; it only reads */
    s.avail_in = (uint32_t)n;
    s.next_out = out;
    s.avail_out = (uint32_t)cap;
    return isal_deflate_stateless(&s) == COMP_OK ? s.total_out : 0;
}

int render_png_encode(render_png_encoder *e, const uint8_t *bgrx, int width, int height,
                      int stride_bytes, const uint8_t **png, size_t *png_bytes, char *err,
                      size_t err_size)
{
    if (width <= 0 || height <= 0 || width > 65535 || height > 65535 || stride_bytes < 4 * width) {
        if (err) snprintf(err, err_size, "bad image size %dx%d", width, height);
        return -1;
    }
    const size_t row = 1 + 3 * (size_t)width, raw = row * (size_t)height;
    const size_t bound = zlib_bound(e, raw);
    const size_t head = 8 + 12 + 13; /* the signature and IHDR */
    if (grow(&e->raw, &e->raw_cap, raw) ||
        (e->opts.filter != RENDER_PNG_FILTER_NONE && grow(&e->rows, &e->rows_cap, 2 * (row - 1))) ||
        grow(&e->png, &e->png_cap, head + 12 + bound + 12)) {
        if (err) snprintf(err, err_size, "out of memory");
        return -1;
    }
    uint8_t *cur = e->rows, *up = e->rows + (row - 1);
    if (e->opts.filter != RENDER_PNG_FILTER_NONE) memset(up, 0, row - 1);
    for (int y = 0; y < height; y++) {
        uint8_t *out = e->raw + (size_t)y * row;
        const uint8_t *src = bgrx + (size_t)y * (size_t)stride_bytes;
        out[0] = (uint8_t)e->opts.filter;
        if (e->opts.filter == RENDER_PNG_FILTER_NONE) {
            bgrx_to_rgb(out + 1, src, width);
            continue;
        }
        bgrx_to_rgb(cur, src, width);
        filter_row(e->opts.filter, out + 1, cur, up, row - 1);
        uint8_t *t = up;
        up = cur;
        cur = t;
    }
    uint8_t *p = e->png;
    memcpy(p, "\x89PNG\r\n\x1a\n", 8);
    uint8_t *ihdr = p + 8 + 8;
    put_u32(ihdr, (uint32_t)width);
    put_u32(ihdr + 4, (uint32_t)height);
    ihdr[8] = 8;  /* bits a sample */
    ihdr[9] = 2;  /* colour type: RGB */
    ihdr[10] = 0; /* deflate */
    ihdr[11] = 0; /* the adaptive filter method (each row names its filter) */
    ihdr[12] = 0; /* no interlace */
    size_t n = 8 + chunk(p + 8, "IHDR", 13);
    const size_t z = compress_zlib(e, e->raw, raw, p + n + 8, bound);
    if (z == 0 || z > 0x7fffffffu) {
        if (err) snprintf(err, err_size, "compression failed");
        return -1;
    }
    n += chunk(p + n, "IDAT", z);
    n += chunk(p + n, "IEND", 0);
    *png = p;
    *png_bytes = n;
    return 0;
}

int render_png_encode_file(render_png_encoder *e, const char *path, const uint8_t *bgrx, int width,
                           int height, int stride_bytes, char *err, size_t err_size)
{
    const uint8_t *png;
    size_t n;
    char why[256];
    if (render_png_encode(e, bgrx, width, height, stride_bytes, &png, &n, why, sizeof why)) {
        if (err) snprintf(err, err_size, "%s: %s", path, why);
        return -1;
    }
    /* The one atomic writer of the project: a temporary beside the target, renamed into
     * place once whole. */
    atomic_file f;
    if (atomic_file_write_all(path, png, n, &f)) {
        if (err) atomic_file_message(&f, err, err_size);
        return -1;
    }
    return 0;
}

int render_png_write(const char *path, const uint8_t *bgrx, int width, int height, int stride_bytes,
                     const render_png_opts *opts, char *err, size_t err_size)
{
    render_png_encoder *e = render_png_encoder_create(opts);
    if (!e) {
        if (err) snprintf(err, err_size, "%s: bad PNG options or out of memory", path);
        return -1;
    }
    const int rc =
        render_png_encode_file(e, path, bgrx, width, height, stride_bytes, err, err_size);
    render_png_encoder_destroy(e);
    return rc;
}

/* ---- The reader (libpng). ---- */

/* libpng reports errors through this callback; the message goes to the caller's buffer. */
typedef struct png_err_ctx {
    char msg[256];
} png_err_ctx;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_err_ctx *e = png_get_error_ptr(png);
    snprintf(e->msg, sizeof e->msg, "%s", msg);
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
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
