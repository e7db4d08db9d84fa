/* png_io.h: PNG files of rendered frames, written atomically, and read back for tests.
 *
 * Frames are 8-bit B,G,R,X pixels in memory, top row first (as render_pixels() gives them); the
 * files are 8-bit RGB (the X byte is dropped) with no time stamp or other varying chunk, so the
 * same pixels always give the same bytes. A file is written to a temporary file beside the
 * target and renamed into place (sim/files/atomic_file.h: never a half-written frame under the
 * target's name). Functions return 0, or -1 with a message in err; nothing prints. Thread-safe:
 * no shared state (an encoder is used by one thread at a time).
 *
 * The writer compresses the whole frame at once and frames it in the PNG's three chunks (IHDR,
 * one IDAT, IEND) itself; the reader is libpng's. Two compressors: ISA-L's igzip (the default,
 * levels 0-3) and libdeflate (levels 0-12: smaller files for more CPU). A 1280x720 frame of the
 * synthetic flight: libpng through zlib at level 2 took 18 ms of CPU, libdeflate at level 1
 * takes 7 ms (253 KB), ISA-L at level 1 about 3.5 ms (296 KB): docs/performance.md, "The
 * replay"; bench/render --encode-table measures them again.
 */
#ifndef AUTOROT_RENDER_PNG_IO_H
#define AUTOROT_RENDER_PNG_IO_H

#include <stddef.h>
#include <stdint.h>

/* The PNG row filters (the PNG specification's five, the same for every row). */
typedef enum render_png_filter {
    RENDER_PNG_FILTER_NONE = 0,
    RENDER_PNG_FILTER_SUB,
    RENDER_PNG_FILTER_UP,
    RENDER_PNG_FILTER_AVG,
    RENDER_PNG_FILTER_PAETH,
    RENDER_PNG_FILTER_COUNT
} render_png_filter;

/* The compressor of the zlib stream. */
typedef enum render_png_codec {
    RENDER_PNG_CODEC_ISAL = 0,   /* ISA-L's igzip: levels 0 .. 3 */
    RENDER_PNG_CODEC_LIBDEFLATE, /* libdeflate: levels 0 (stored) .. 12 */
    RENDER_PNG_CODEC_COUNT
} render_png_codec;

/* Defaults chosen by measurement on 1280x720 frames of the synthetic flight (bench/render
 * --encode-table): ISA-L at level 1 without a filter is the cheapest (half libdeflate's level 1
 * for a file 17 % larger); on these frames (a large smooth sky, a textured ground) the filters
 * cost CPU and save little. */
typedef struct render_png_opts {
    int deflate_level;        /* the codec's level (above); default 1 */
    render_png_filter filter; /* default NONE */
    render_png_codec codec;   /* default ISAL */
} render_png_opts;

void render_png_opts_default(render_png_opts *o);

/* An encoder keeps its compressor and buffers from frame to frame (a frame writer's worker
 * owns one). NULL when out of memory or the options are out of range. */
typedef struct render_png_encoder render_png_encoder;
render_png_encoder *render_png_encoder_create(const render_png_opts *opts);
void render_png_encoder_destroy(render_png_encoder *e);

/* Encodes width x height pixels (rows stride_bytes apart) into the encoder's buffer: *png and
 * *png_bytes are valid until the next call. */
int render_png_encode(render_png_encoder *e, const uint8_t *bgrx, int width, int height,
                      int stride_bytes, const uint8_t **png, size_t *png_bytes, char *err,
                      size_t err_size);

/* Encodes and writes them to path. */
int render_png_encode_file(render_png_encoder *e, const char *path, const uint8_t *bgrx, int width,
                           int height, int stride_bytes, char *err, size_t err_size);

/* The same with an encoder of its own for one file (opts NULL: the defaults). */
int render_png_write(const char *path, const uint8_t *bgrx, int width, int height, int stride_bytes,
                     const render_png_opts *opts, char *err, size_t err_size);

/* Reads an 8-bit RGB or RGBA PNG into a new B,G,R,A buffer (stride width * 4, alpha 255 for
 * RGB) that the caller frees with free(). */
int render_png_read(const char *path, uint8_t **bgra, int *width, int *height, char *err,
                    size_t err_size);

/* Names used on the command line: "none", "sub", "up", "avg", "paeth"; -1 if unknown. */
int render_png_filter_from_name(const char *name);
const char *render_png_filter_name(render_png_filter f);

/* The same for the codecs: "isal", "libdeflate"; and a codec's highest level. */
int render_png_codec_from_name(const char *name);
const char *render_png_codec_name(render_png_codec c);
int render_png_codec_max_level(render_png_codec c);

#endif
