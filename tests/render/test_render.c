/* test_render: the render room headless (OSMesa/llvmpipe): frame size and content, golden
 * images, the ghost's locality, HUD strings and dial, determinism, PNG and the frame writer,
 * cameras, the GL loader and error paths.
 *
 * Golden images live in tests/render/golden/. Regenerate them after an intended change with
 *   AUTOROT_REGEN_GOLDEN=1 ctest -R test_render      (or run the binary with that variable)
 * and look at them before committing. On a mismatch the actual frame is written to
 * $AUTOROT_BINARY_DIR/tests/render/out/ for inspection.
 */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"
#include "trainer_testkit.h"

#include "render/backend.h"
#include "render/frame_writer.h"
#include "render/gl_loader.h"
#include "render/png_io.h"
#include "render/render.h"
#include "render/render_internal.h"
#include "render/synthetic.h"
#include "sim/model/units.h"

#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

/* Golden comparison: a pixel differs when any channel is off by more than 8/255; at most 1 %
 * of the pixels (2300 at 640x360) may differ. llvmpipe is deterministic on one machine (the
 * determinism test below demands bit-identical bytes); across machines its SIMD width and LLVM
 * version change the rounding of interpolants and texture filtering by a unit or two (far below
 * 8/255), and a different FreeType moves glyph edges of the HUD by a pixel (the HUD's text edges
 * are well under 1 % of the frame). A missing or misplaced object is not: the ghost alone, at
 * 35 % opacity and partly behind HUD panels, changes 3 % of the pixels, twice the tolerance
 * (checked below, so the goldens can see it). */
#define GOLDEN_CHANNEL_TOL 8
#define GOLDEN_FRACTION    0.01

static heli_params s58;

static const char *env_or(const char *name, const char *fallback)
{
    const char *v = getenv(name);
    return v && v[0] ? v : fallback;
}

static render_ctx *make_ctx_for(const heli_params *p, int w, int h, bool hud, bool ghost)
{
    render_def d;
    render_def_default(&d);
    d.width_px = w;
    d.height_px = h;
    d.hud = hud;
    d.ghost = ghost;
    char err[512] = "";
    render_ctx *c = render_create(&d, p, err, sizeof err);
    CHECK_MSG(c != NULL, "render_create: %s", err);
    return c;
}

static render_ctx *make_ctx(int w, int h, bool hud, bool ghost)
{
    return make_ctx_for(&s58, w, h, hud, ghost);
}

/* The fixed synthetic state of the golden frames: the flare, 17.5 s after the failure. */
typedef struct flight {
    render_synth pilot, ghost;
} flight;

static void flight_make(flight *fl)
{
    render_synth_def sd;
    render_synth_def_default(&sd);
    CHECK(render_synth_create(&fl->pilot, &sd, &s58) == 0);
    sd.flare_height_m = 28.0;
    sd.x0_m = 6.0;
    CHECK(render_synth_create(&fl->ghost, &sd, &s58) == 0);
}

static void flight_free(flight *fl)
{
    render_synth_free(&fl->pilot);
    render_synth_free(&fl->ghost);
}

static const uint8_t *draw(render_ctx *c, const render_frame *f, int *stride)
{
    int rc = render_draw(c, f);
    CHECK_MSG(rc == 0, "render_draw: %s", render_error(c));
    const uint8_t *px = render_pixels(c, stride);
    CHECK(px != NULL);
    return px;
}

/* Fraction of pixels whose channels differ by more than tol. */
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

/* Mean B, G, R over a rectangle. */
static void mean_bgr(const uint8_t *px, int stride, int x0, int y0, int x1, int y1, double m[3])
{
    double s[3] = {0, 0, 0};
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            for (int k = 0; k < 3; k++) s[k] += px[(size_t)y * stride + 4 * x + k];
    double n = (double)(x1 - x0) * (y1 - y0);
    for (int k = 0; k < 3; k++) m[k] = s[k] / n;
}

TEST(frame_size_and_content)
{
    flight fl;
    flight_make(&fl);
    const int sizes[][2] = {{400, 240}, {300, 300}};
    for (int i = 0; i < 2; i++) {
        const int w = sizes[i][0], h = sizes[i][1];
        render_ctx *c = make_ctx(w, h, false, true);
        if (!c) continue;
        CHECK(render_width(c) == w && render_height(c) == h);
        render_frame f;
        render_synth_frame(&fl.pilot, &fl.ghost, 17.5, &f);
        int stride = 0;
        const uint8_t *px = draw(c, &f, &stride);
        CHECK(stride >= 4 * w);
        if (!px) {
            render_destroy(c);
            continue;
        }
        /* Not blank: the luminance varies (a flat image has variance 0; this scene has sky,
         * ground, trees and a helicopter, variance in the hundreds). */
        double sum = 0, sum2 = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                const uint8_t *p = px + (size_t)y * stride + 4 * x;
                double l = 0.114 * p[0] + 0.587 * p[1] + 0.299 * p[2];
                sum += l;
                sum2 += l * l;
            }
        double mean = sum / (w * h), var = sum2 / (w * h) - mean * mean;
        CHECK_MSG(var > 100.0, "luminance variance %.1f", var);
        /* Sky at the top: blue above red. Ground at the bottom: green above red and blue. */
        double top[3], bottom[3];
        mean_bgr(px, stride, 0, 0, w, h / 12, top);
        mean_bgr(px, stride, 0, h - h / 12, w, h, bottom);
        CHECK_MSG(top[0] > top[2] + 20 && top[0] > 150, "top BGR %.0f %.0f %.0f", top[0], top[1],
                  top[2]);
        CHECK_MSG(bottom[1] > bottom[2] && bottom[1] > bottom[0] + 20, "bottom BGR %.0f %.0f %.0f",
                  bottom[0], bottom[1], bottom[2]);
        render_destroy(c);
    }
    flight_free(&fl);
}

/* Compares px with the golden file name, or rewrites it when AUTOROT_REGEN_GOLDEN is set. */
static void golden(const char *name, const uint8_t *px, int stride, int w, int h)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/tests/render/golden/%s.png", env_or("AUTOROT_SOURCE_DIR", "."),
             name);
    if (getenv("AUTOROT_REGEN_GOLDEN")) {
        CHECK_MSG(render_png_write(path, px, w, h, stride, NULL, err, sizeof err) == 0, "%s", err);
        printf("     regenerated %s\n", path);
        return;
    }
    uint8_t *g = NULL;
    int gw = 0, gh = 0;
    int rc = render_png_read(path, &g, &gw, &gh, err, sizeof err);
    CHECK_MSG(rc == 0, "%s (set AUTOROT_REGEN_GOLDEN=1 to create it)", err);
    if (rc != 0) return;
    CHECK(gw == w && gh == h);
    if (gw == w && gh == h) {
        double frac = diff_fraction(px, stride, g, 4 * w, w, h, GOLDEN_CHANNEL_TOL);
        CHECK_MSG(frac <= GOLDEN_FRACTION, "%s: %.2f %% of pixels differ by more than %d/255", name,
                  100.0 * frac, GOLDEN_CHANNEL_TOL);
        if (frac > GOLDEN_FRACTION) {
            char dir[1024], out[1100];
            snprintf(dir, sizeof dir, "%s/tests/render/out", env_or("AUTOROT_BINARY_DIR", "/tmp"));
            mkdir(dir, 0755);
            snprintf(out, sizeof out, "%s/%s.png", dir, name);
            if (render_png_write(out, px, w, h, stride, NULL, err, sizeof err) == 0)
                fprintf(stderr, "     actual frame written to %s\n", out);
        }
    }
    free(g);
}

TEST(golden_side_with_and_without_ghost)
{
    const int w = 640, h = 360;
    flight fl;
    flight_make(&fl);
    render_frame f;
    render_synth_frame(&fl.pilot, &fl.ghost, 17.5, &f);
    render_ctx *plain = make_ctx(w, h, true, false), *ghost = make_ctx(w, h, true, true);
    if (plain && ghost) {
        int sp = 0, sg = 0;
        const uint8_t *a = draw(plain, &f, &sp), *b = draw(ghost, &f, &sg);
        if (a && b) {
            golden("side", a, sp, w, h);
            golden("side_ghost", b, sg, w, h);
            /* The tolerance must tell these two apart, or the goldens could not see a ghost. */
            double frac = diff_fraction(a, sp, b, sg, w, h, GOLDEN_CHANNEL_TOL);
            CHECK_MSG(frac > 2.0 * GOLDEN_FRACTION, "ghost changes only %.2f %%", 100 * frac);
        }
    }
    render_destroy(plain);
    render_destroy(ghost);
    flight_free(&fl);
}

TEST(ghost_changes_only_where_it_is)
{
    const int w = 480, h = 270;
    flight fl;
    flight_make(&fl);
    render_frame f;
    render_synth_frame(&fl.pilot, &fl.ghost, 15.0, &f);
    f.ghost_trail_count = 0; /* the ghost's body only */
    f.touchdown_end_m = f.touchdown_begin_m = 0.0;
    f.ghost.x_m = f.heli.x_m + 25.0; /* clear of the helicopter, still in view */
    render_ctx *c = make_ctx(w, h, false, true);
    if (!c) return;
    int s0 = 0, s1 = 0;
    f.ghost_visible = false;
    const uint8_t *p = draw(c, &f, &s0);
    uint8_t *without = malloc((size_t)s0 * h);
    if (p && without) memcpy(without, p, (size_t)s0 * h);
    f.ghost_visible = true;
    const uint8_t *with = draw(c, &f, &s1);
    if (p && with && without) {
        /* Screen box of a cube of half-size 1.5 R around the ghost's c.g.: everything of the
         * helicopter (tail rotor 1.37 R behind the hub, gear 2 m down) is inside it. */
        const double r = 1.5 * s58.rotor_radius_m;
        double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
        for (int k = 0; k < 8; k++) {
            double px, py;
            bool ok =
                render_project(c, &f, f.ghost.x_m + ((k & 1) ? r : -r),
                               f.ghost.height_m + ((k & 2) ? r : -r), (k & 4) ? r : -r, &px, &py);
            CHECK(ok);
            x0 = fmin(x0, px), y0 = fmin(y0, py), x1 = fmax(x1, px), y1 = fmax(y1, py);
        }
        long inside = 0, outside = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                const uint8_t *a = without + (size_t)y * s0 + 4 * x,
                              *b = with + (size_t)y * s1 + 4 * x;
                bool d = a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
                if (!d) continue;
                if (x >= x0 - 1 && x <= x1 + 1 && y >= y0 - 1 && y <= y1 + 1)
                    inside++;
                else
                    outside++;
            }
        /* Visible: at 35 % opacity over a few thousand pixels of helicopter. */
        CHECK_MSG(inside > 1500, "ghost changed %ld pixels inside its box", inside);
        CHECK_MSG(outside == 0, "ghost changed %ld pixels outside its box", outside);
    }
    free(without);
    render_destroy(c);
    flight_free(&fl);
}

TEST(hud_strings)
{
    render_frame f;
    memset(&f, 0, sizeof f);
    f.time_since_failure_s = 3.24;
    f.engine_failed = true;
    f.hud.rotor_speed_ratio = 0.87;
    f.hud.airspeed_mps = 65.0 * UNITS_MPS_PER_KT;
    f.hud.height_m = 350.0 * UNITS_M_PER_FT;
    f.hud.descent_rate_mps = 1853.0 * UNITS_MPS_PER_FPM; /* shown to the nearest 10 ft/min */
    f.hud.pitch_rad = units_rad(5.0);
    f.hud.collective = 0.42;
    f.hud.cyclic = 0.12;
    f.hud.verdict = RENDER_VERDICT_HARD;
    render_hud_text t;
    render_hud_format(&f, &t);
    CHECK_STR(t.rotor, "87 %");
    CHECK_STR(t.airspeed, "65 kt");
    CHECK_STR(t.height, "350 ft");
    CHECK_STR(t.descent, "1850 ft/min");
    CHECK_STR(t.pitch, "+5.0\xc2\xb0");
    CHECK_STR(t.time, "T+3.2 s");
    CHECK_STR(t.engine, "ENGINE OUT");
    CHECK_STR(t.collective, "42 %");
    CHECK_STR(t.cyclic, "12 % AFT");
    CHECK_STR(t.verdict, "HARD");
    f.time_since_failure_s = -2.0;
    f.engine_failed = false;
    f.hud.cyclic = -0.30;
    f.hud.pitch_rad = units_rad(-3.26);
    f.hud.rotor_speed_ratio = NAN; /* a broken input shows dashes, never garbage */
    f.hud.verdict = RENDER_VERDICT_NONE;
    render_hud_format(&f, &t);
    CHECK_STR(t.time, "T-2.0 s");
    CHECK_STR(t.engine, "ENGINE ON");
    CHECK_STR(t.cyclic, "30 % FWD");
    CHECK_STR(t.pitch, "-3.3\xc2\xb0");
    CHECK_STR(t.rotor, "---");
    CHECK_STR(t.verdict, "");
    /* After a simulated failure: the engine needle split from the rotor's is "IDLE", joined
     * again "ON". */
    f.engine_failed = true;
    f.hud.rotor_speed_ratio = 1.01;
    f.hud.engine_speed_ratio = 0.4;
    render_hud_format(&f, &t);
    CHECK_STR(t.engine, "ENGINE IDLE");
    f.hud.engine_speed_ratio = 1.005;
    render_hud_format(&f, &t);
    CHECK_STR(t.engine, "ENGINE ON");
}

/* Fraction of differing pixels inside a rectangle. */
static double region_diff(const uint8_t *a, const uint8_t *b, int stride, int x0, int y0, int x1,
                          int y1)
{
    long n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            if (memcmp(a + (size_t)y * stride + 4 * x, b + (size_t)y * stride + 4 * x, 3) != 0) n++;
    return (double)n / ((double)(x1 - x0) * (y1 - y0));
}

TEST(hud_shows_its_values)
{
    const int w = 1280, h = 720; /* the HUD's design size: regions in its own pixels */
    flight fl;
    flight_make(&fl);
    render_ctx *c = make_ctx(w, h, true, true);
    if (!c) return;
    render_frame f;
    render_synth_frame(&fl.pilot, &fl.ghost, 5.0, &f);
    f.hud.rotor_speed_ratio = 0.87;
    int stride = 0;
    const uint8_t *p = draw(c, &f, &stride);
    uint8_t *a = malloc((size_t)stride * h);
    if (p && a) memcpy(a, p, (size_t)stride * h);
    f.hud.rotor_speed_ratio = 1.05;
    f.hud.low_rotor_rpm = true;
    const uint8_t *b = draw(c, &f, &stride);
    if (a && b) {
        /* The dial panel (20..220 x 20..235) changes: needle and readout. */
        double dial = region_diff(a, b, stride, 20, 20, 220, 235);
        CHECK_MSG(dial > 0.02, "dial region changed %.3f", dial);
        /* The warning box appears below the time panel (centre, 114..154). */
        double warn = region_diff(a, b, stride, w / 2 - 150, 114, w / 2 + 150, 154);
        CHECK_MSG(warn > 0.5, "warning region changed %.3f", warn);
        /* The flight-data panel (same airspeed, height, ...) does not change. */
        double data = region_diff(a, b, stride, 20, 245, 260, 425);
        CHECK_MSG(data == 0.0, "flight data region changed %.3f", data);
    }
    free(a);
    render_destroy(c);
    flight_free(&fl);
}

static bool file_bytes(const char *path, uint8_t **buf, long *n)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return false;
    fseek(fp, 0, SEEK_END);
    *n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    *buf = malloc((size_t)*n);
    bool ok = *buf && fread(*buf, 1, (size_t)*n, fp) == (size_t)*n;
    fclose(fp);
    return ok;
}

static void tmpdir_make(char *dir, size_t n)
{
    snprintf(dir, n, "%s/test_render_XXXXXX", env_or("TMPDIR", "/tmp"));
    CHECK(mkdtemp(dir) != NULL);
}

static void tmpdir_remove(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    char path[2048];
    while ((e = readdir(d)))
        if (e->d_name[0] != '.') {
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            unlink(path);
        }
    closedir(d);
    rmdir(dir);
}

TEST(identical_png_bytes_on_a_second_run)
{
    const int w = 640, h = 360;
    flight fl;
    flight_make(&fl);
    char dir[1024], pa[1100], pb[1100], pc[1100], err[512];
    tmpdir_make(dir, sizeof dir);
    snprintf(pa, sizeof pa, "%s/a.png", dir);
    snprintf(pb, sizeof pb, "%s/b.png", dir);
    for (int run = 0; run < 2; run++) {
        render_ctx *c = make_ctx(w, h, true, true);
        if (!c) break;
        render_frame f;
        render_synth_frame(&fl.pilot, &fl.ghost, 16.0, &f);
        int stride = 0;
        const uint8_t *px = draw(c, &f, &stride);
        if (px)
            CHECK_MSG(render_png_write(run ? pb : pa, px, w, h, stride, NULL, err, sizeof err) == 0,
                      "%s", err);
        if (run == 1 && px) {
            /* The same frame through the threaded writer gives the same bytes too. */
            render_frame_writer_def wd;
            render_frame_writer_def_default(&wd);
            wd.dir = dir;
            render_frame_writer *fw = render_frame_writer_create(&wd, err, sizeof err);
            CHECK_MSG(fw != NULL, "%s", err);
            if (fw) {
                CHECK(render_frame_writer_submit(fw, px, w, h, stride) == 0);
                CHECK(render_frame_writer_finish(fw) == 0);
                render_frame_writer_destroy(fw);
            }
        }
        render_destroy(c);
    }
    snprintf(pc, sizeof pc, "%s/frame_00000.png", dir);
    uint8_t *a = NULL, *b = NULL, *cc = NULL;
    long na = 0, nb = 0, nc = 0;
    CHECK(file_bytes(pa, &a, &na) && file_bytes(pb, &b, &nb) && file_bytes(pc, &cc, &nc));
    CHECK(na > 0 && na == nb && nb == nc);
    if (a && b && cc && na == nb && nb == nc) {
        CHECK_MSG(memcmp(a, b, (size_t)na) == 0, "second run's PNG differs");
        CHECK_MSG(memcmp(a, cc, (size_t)na) == 0, "frame writer's PNG differs");
    }
    free(a);
    free(b);
    free(cc);
    tmpdir_remove(dir);
    flight_free(&fl);
}

TEST(png_round_trip_and_atomic_names)
{
    const int w = 37, h = 23; /* odd sizes: row handling */
    uint8_t *px = malloc((size_t)w * h * 4);
    if (!px) return;
    for (int i = 0; i < w * h * 4; i++) px[i] = (uint8_t)(i * 7 + i / 13);
    char dir[1024], path[1100], err[512];
    tmpdir_make(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/x.png", dir);
    /* Every filter at a few levels of each codec, libdeflate's stored (0) and ISA-L's four among
     * them: libpng reads back the same pixels, so the chunks, their CRCs, the zlib stream and the
     * filters are right. */
    for (int f = RENDER_PNG_FILTER_NONE; f < 4 * RENDER_PNG_FILTER_COUNT; f++) {
        const render_png_codec codec =
            f < 2 * RENDER_PNG_FILTER_COUNT ? RENDER_PNG_CODEC_LIBDEFLATE : RENDER_PNG_CODEC_ISAL;
        const int level = (f * 5) % (render_png_codec_max_level(codec) + 1);
        render_png_opts o = {level, (render_png_filter)(f % RENDER_PNG_FILTER_COUNT), codec};
        CHECK_MSG(render_png_write(path, px, w, h, 4 * w, &o, err, sizeof err) == 0, "%s", err);
        uint8_t *back = NULL;
        int bw = 0, bh = 0;
        CHECK_MSG(render_png_read(path, &back, &bw, &bh, err, sizeof err) == 0, "%s", err);
        CHECK(bw == w && bh == h);
        bool same = back != NULL;
        for (int i = 0; same && i < w * h; i++)
            same = memcmp(back + 4 * i, px + 4 * i, 3) == 0 && back[4 * i + 3] == 255;
        CHECK_MSG(same, "%s, filter %s, level %d: pixels differ after a round trip",
                  render_png_codec_name(o.codec), render_png_filter_name(o.filter),
                  o.deflate_level);
        free(back);
    }
    /* Noise (an LCG's high bytes) compresses to nothing: each codec's stored fallback must fit
     * the encoder's bound, at each of ISA-L's levels and libdeflate's 1. */
    {
        const int nw = 257, nh = 131;
        uint8_t *noise = malloc((size_t)nw * nh * 4);
        uint32_t x = 12345u;
        for (int i = 0; noise && i < nw * nh * 4; i++) {
            x = x * 1664525u + 1013904223u;
            noise[i] = (uint8_t)(x >> 24);
        }
        for (int k = 0; noise && k < 5; k++) {
            const render_png_opts o = {k < 4 ? k : 1, RENDER_PNG_FILTER_NONE,
                                       k < 4 ? RENDER_PNG_CODEC_ISAL : RENDER_PNG_CODEC_LIBDEFLATE};
            CHECK_MSG(render_png_write(path, noise, nw, nh, 4 * nw, &o, err, sizeof err) == 0, "%s",
                      err);
            uint8_t *back = NULL;
            int bw = 0, bh = 0;
            CHECK_MSG(render_png_read(path, &back, &bw, &bh, err, sizeof err) == 0, "%s", err);
            bool same = back != NULL && bw == nw && bh == nh;
            for (int i = 0; same && i < nw * nh; i++)
                same = memcmp(back + 4 * i, noise + 4 * i, 3) == 0;
            CHECK_MSG(same, "noise, %s level %d: pixels differ after a round trip",
                      render_png_codec_name(o.codec), o.deflate_level);
            free(back);
        }
        free(noise);
    }
    /* Only the target remains: no temporary file beside it. */
    int entries = 0;
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (e->d_name[0] != '.') entries++;
    if (d) closedir(d);
    CHECK(entries == 1);
    /* A directory that does not exist: an error naming the path, nothing printed. */
    snprintf(path, sizeof path, "%s/missing/x.png", dir);
    err[0] = 0;
    CHECK(render_png_write(path, px, w, h, 4 * w, NULL, err, sizeof err) == -1);
    CHECK(strstr(err, "missing/x.png") != NULL);
    tmpdir_remove(dir);
    free(px);
}

TEST(frame_writer_sequence_and_errors)
{
    const int w = 64, h = 48, n = 9;
    uint8_t *px = calloc((size_t)w * h * 4, 1);
    if (!px) return;
    char dir[1024], err[512], path[1200];
    tmpdir_make(dir, sizeof dir);
    render_frame_writer_def wd;
    render_frame_writer_def_default(&wd);
    wd.dir = dir;
    wd.threads = 3;
    wd.queue_depth = 3;
    render_frame_writer *fw = render_frame_writer_create(&wd, err, sizeof err);
    CHECK_MSG(fw != NULL, "%s", err);
    if (fw) {
        for (int i = 0; i < n; i++) {
            px[0] = (uint8_t)i; /* every frame a little different */
            CHECK(render_frame_writer_submit(fw, px, w, h, 4 * w) == 0);
        }
        CHECK(render_frame_writer_finish(fw) == 0);
        CHECK(render_frame_writer_count(fw) == n);
        CHECK_STR(render_frame_writer_error(fw), "");
        render_frame_writer_destroy(fw);
        for (int i = 0; i < n; i++) {
            snprintf(path, sizeof path, "%s/frame_%05d.png", dir, i);
            uint8_t *back = NULL;
            int bw, bh;
            CHECK_MSG(render_png_read(path, &back, &bw, &bh, err, sizeof err) == 0, "%s", err);
            CHECK(back && back[0] == i);
            free(back);
        }
    }
    /* Errors propagate: frames into a directory that does not exist. */
    snprintf(path, sizeof path, "%s/nope", dir);
    wd.dir = path;
    wd.threads = 2;
    fw = render_frame_writer_create(&wd, err, sizeof err);
    CHECK(fw != NULL);
    if (fw) {
        int failed = 0;
        for (int i = 0; i < 20; i++)
            if (render_frame_writer_submit(fw, px, w, h, 4 * w) != 0) failed++;
        CHECK(render_frame_writer_finish(fw) == -1);
        CHECK(strstr(render_frame_writer_error(fw), "nope/frame_") != NULL);
        CHECK(render_frame_writer_count(fw) == 0);
        CHECK(failed >= 0); /* later submits may fail fast; finish reports it regardless */
        render_frame_writer_destroy(fw);
    }
    tmpdir_remove(dir);
    free(px);
}

TEST(cameras_differ_and_show_something)
{
    const int w = 320, h = 180;
    flight fl;
    flight_make(&fl);
    render_ctx *c = make_ctx(w, h, false, true);
    if (!c) return;
    uint8_t *img[3] = {NULL, NULL, NULL};
    const render_camera_kind kinds[3] = {RENDER_CAMERA_SIDE, RENDER_CAMERA_CHASE,
                                         RENDER_CAMERA_COCKPIT};
    for (int i = 0; i < 3; i++) {
        render_frame f;
        render_synth_frame(&fl.pilot, &fl.ghost, 12.0, &f);
        f.camera = kinds[i];
        int stride = 0;
        const uint8_t *px = draw(c, &f, &stride);
        img[i] = malloc((size_t)w * h * 4);
        if (px && img[i]) memcpy(img[i], px, (size_t)w * h * 4);
    }
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++)
            if (img[i] && img[j])
                CHECK_MSG(diff_fraction(img[i], 4 * w, img[j], 4 * w, w, h, 8) > 0.2,
                          "cameras %d and %d look alike", i, j);
    /* Chase: the helicopter is ahead of the eye, near the image centre. */
    render_frame f;
    render_synth_frame(&fl.pilot, &fl.ghost, 12.0, &f);
    f.camera = RENDER_CAMERA_CHASE;
    double px, py;
    CHECK(render_project(c, &f, f.heli.x_m, f.heli.height_m, 0.0, &px, &py));
    CHECK(px > 0.3 * w && px < 0.7 * w && py > 0.2 * h && py < 0.8 * h);
    for (int i = 0; i < 3; i++) free(img[i]);
    render_destroy(c);
    flight_free(&fl);
}

TEST(another_helicopter_rebuilds_its_meshes)
{
    /* A context told of a helicopter with a 30 % larger rotor draws what a context made with it
     * draws, and not what it drew before; a bad one is refused and changes nothing. */
    const int w = 320, h = 180;
    flight fl;
    flight_make(&fl);
    heli_params big = s58;
    big.rotor_radius_m *= 1.3;
    render_ctx *a = make_ctx(w, h, false, true), *b = make_ctx_for(&big, w, h, false, true);
    uint8_t *img[3] = {malloc((size_t)w * h * 4), malloc((size_t)w * h * 4),
                       malloc((size_t)w * h * 4)};
    render_frame f;
    render_synth_frame(&fl.pilot, &fl.ghost, 12.0, &f);
    int stride = 0;
    const uint8_t *px;
    if (a && b && img[0] && img[1] && img[2]) {
        if ((px = draw(a, &f, &stride))) memcpy(img[0], px, (size_t)w * h * 4);
        CHECK(render_set_helicopter(a, &big) == 0);
        if ((px = draw(a, &f, &stride))) memcpy(img[1], px, (size_t)w * h * 4);
        if ((px = draw(b, &f, &stride))) memcpy(img[2], px, (size_t)w * h * 4);
        CHECK_MSG(diff_fraction(img[1], 4 * w, img[2], 4 * w, w, h, 8) == 0.0,
                  "the rebuilt helicopter differs from a new context's");
        CHECK_MSG(diff_fraction(img[0], 4 * w, img[1], 4 * w, w, h, 8) > 0.001,
                  "the larger rotor changed nothing");
        heli_params bad = big;
        bad.rotor_radius_m = -1.0;
        CHECK(render_set_helicopter(a, &bad) == -1);
        CHECK(strstr(render_error(a), "rotor_radius_m") != NULL);
        if ((px = draw(a, &f, &stride)))
            CHECK(diff_fraction(px, stride, img[2], 4 * w, w, h, 8) == 0.0);
    }
    for (int i = 0; i < 3; i++) free(img[i]);
    render_destroy(a);
    render_destroy(b);
    flight_free(&fl);
}

TEST(hud_overlay_gl_matches_cpu)
{
    /* The window's way (cairo overlay uploaded and blended in GL) and the headless way (cairo
     * onto the read-back pixels) draw the same HUD; they may differ by the rounding of the
     * blend (8-bit cairo against GL's), far below the golden tolerance. The full HUD and the
     * compact one (below 640 x 360: its own rectangles), with the verdict and a notice up. */
    const int sizes[][2] = {{640, 360}, {320, 180}};
    flight fl;
    flight_make(&fl);
    for (int i = 0; i < 2; i++) {
        const int w = sizes[i][0], h = sizes[i][1];
        render_def d;
        render_def_default(&d);
        d.width_px = w;
        d.height_px = h;
        char err[512];
        d.hud_mode = RENDER_HUD_GL;
        render_ctx *g = render_create(&d, &s58, err, sizeof err);
        d.hud_mode = RENDER_HUD_CPU;
        render_ctx *c = render_create(&d, &s58, err, sizeof err);
        CHECK(g && c);
        if (g && c) {
            render_frame f;
            render_synth_frame(&fl.pilot, &fl.ghost, 19.5, &f); /* the verdict is up */
            if (i == 1) {
                f.hud.notice_count = 1;
                snprintf(f.hud.notices[0].text, RENDER_NOTICE_LEN,
                         "No joystick found: flying on "
                         "the keyboard");
                f.hud.gauge = RENDER_GAUGE_LIVE;
                f.hud.gauge_e_star = 1.3;
            }
            int sg = 0, sc = 0;
            const uint8_t *a = draw(g, &f, &sg), *b = draw(c, &f, &sc);
            if (a && b) {
                double frac = diff_fraction(a, sg, b, sc, w, h, GOLDEN_CHANNEL_TOL);
                CHECK_MSG(frac <= 0.001, "%dx%d: GL and CPU HUD differ in %.3f %% of pixels", w, h,
                          100 * frac);
            }
        }
        render_destroy(g);
        render_destroy(c);
    }
    flight_free(&fl);
}

/* Every text of the HUD inside one of its panels, and every panel inside the rectangles the GL
 * overlay uploads (render_hud_rects), within half a pixel (the ink's antialiased edge). */
static void hud_layout_holds(int w, int h, const render_def *d, const render_frame *f,
                             const char *what)
{
    render_hud_layout *l = malloc(sizeof *l);
    CHECK(l && render_hud_layout_of(w, h, d, f, l) == 0);
    if (!l) return;
    CHECK_MSG(l->compact == (w < 640 || h < 360), "%s: compact %d", what, l->compact);
    render_rect rects[RENDER_HUD_RECTS];
    const int nr = render_hud_rects(w, h, f, rects);
    const double tol = 0.5;
    for (int i = 0; i < l->n_texts; i++) {
        const render_hud_box *t = &l->texts[i];
        bool in = false;
        for (int k = 0; k < l->n_panels && !in; k++) {
            const render_hud_box *p = &l->panels[k];
            in = t->x >= p->x - tol && t->y >= p->y - tol && t->x + t->w <= p->x + p->w + tol &&
                 t->y + t->h <= p->y + p->h + tol;
        }
        CHECK_MSG(in, "%s at %dx%d: \"%s\" (%.1f %.1f %.1f x %.1f) is outside its panel", what, w,
                  h, l->text[i], t->x, t->y, t->w, t->h);
    }
    for (int k = 0; k < l->n_panels; k++) {
        const render_hud_box *p = &l->panels[k];
        bool in = false;
        for (int i = 0; i < nr && !in; i++)
            in = p->x >= rects[i].x - tol && p->y >= rects[i].y - tol &&
                 p->x + p->w <= rects[i].x + rects[i].w + tol &&
                 p->y + p->h <= rects[i].y + rects[i].h + tol;
        CHECK_MSG(in,
                  "%s at %dx%d: panel %d (%.1f %.1f %.1f x %.1f) is outside the overlay's "
                  "rectangles",
                  what, w, h, k, p->x, p->y, p->w, p->h);
    }
    free(l);
}

/* The fraction of the frame the HUD changes: drawn with it against without. */
static double hud_cover(int w, int h, const render_frame *f, const char *shot)
{
    render_ctx *on = make_ctx(w, h, true, true), *off = make_ctx(w, h, false, true);
    double frac = NAN;
    if (on && off) {
        int sa = 0, sb = 0;
        const uint8_t *a = draw(on, f, &sa), *b = draw(off, f, &sb);
        if (a && b) frac = diff_fraction(a, sa, b, sb, w, h, GOLDEN_CHANNEL_TOL);
        char path[1024], err[512];
        if (a && getenv("AUTOROT_HUD_SHOTS")) { /* to look at */
            snprintf(path, sizeof path, "%s/%s-%dx%d.png", getenv("AUTOROT_HUD_SHOTS"), shot, w, h);
            CHECK_MSG(render_png_write(path, a, w, h, sa, NULL, err, sizeof err) == 0, "%s", err);
        }
    }
    render_destroy(on);
    render_destroy(off);
    return frac;
}

TEST(hud_scales_with_the_frame)
{
    /* The flare's frame with the gauge on and a note-free inset (what a trainee sees most), and
     * a busy one (both warnings, the verdict, three callouts, five notices, the inset's note
     * instead of its diagram): below 640 x 360 the compact HUD, above it the full one. */
    flight fl;
    flight_make(&fl);
    render_frame f, busy;
    render_synth_frame(&fl.pilot, &fl.ghost, 17.5, &f);
    f.hud.gauge = RENDER_GAUGE_LIVE;
    f.hud.gauge_e_star = 0.85;
    busy = f;
    busy.hud.low_rotor_rpm = busy.hud.vortex_ring = true;
    busy.hud.verdict = RENDER_VERDICT_CRASH;
    snprintf(busy.hud.verdict_reason, sizeof busy.hud.verdict_reason,
             "sink rate 24.3 ft/s > 8 ft/s, forward speed 31 kt > 20 kt, pitch -12.4 deg");
    busy.hud.callout_count = 3;
    for (int i = 0; i < 3; i++)
        snprintf(busy.hud.callouts[i].text, RENDER_NOTICE_LEN, "%s",
                 i ? "ROTOR 86 %: LOW, 90 TO 110 %" : "300 FT GATE: ROTOR OUT: GO AROUND");
    busy.hud.notice_count = RENDER_NOTICES_MAX;
    for (int i = 0; i < RENDER_NOTICES_MAX; i++) {
        snprintf(busy.hud.notices[i].text, RENDER_NOTICE_LEN, "%s",
                 i % 2 ? "No joystick found: flying on the keyboard"
                       : "Keyboard: PageUp/PageDown collective, Up/Down cyclic");
        busy.hud.notices[i].level = (render_notice_level)(i % 3);
    }
    busy.hud.hv_boundary = NULL;
    busy.hud.hv_boundary_count = 0;
    busy.hud.hv_note = "H-V diagram: computing (boundary 0/12)";
    busy.hud.gauge = RENDER_GAUGE_UNKNOWN;
    busy.hud.gauge_e_star = NAN;
    render_def d;
    render_def_default(&d);
    const int sizes[][2] = {{320, 180}, {1280, 720}, {480, 270}, {640, 360}, {1920, 1080}};
    for (int i = 0; i < 5; i++) {
        hud_layout_holds(sizes[i][0], sizes[i][1], &d, &f, "the flare");
        hud_layout_holds(sizes[i][0], sizes[i][1], &d, &busy, "the busy frame");
    }
    /* The share of the frame: the full HUD at 1280 x 720 (its design size) covers 29 %; the
     * compact one at 320 x 180 must not cover more of the scene than that, nor more than a
     * quarter (the full layout's 0.6 scale there covered most of it). */
    const double small = hud_cover(320, 180, &f, "hud"), big = hud_cover(1280, 720, &f, "hud");
    printf("     the HUD covers %.1f %% of a 320x180 frame, %.1f %% of a 1280x720 one\n",
           100 * small, 100 * big);
    CHECK_MSG(small < 0.25 && small <= big, "320x180: %.1f %%", 100 * small);
    CHECK_MSG(big < 0.32, "1280x720: %.1f %%", 100 * big);
    if (getenv("AUTOROT_HUD_SHOTS")) { /* the busy frames, to look at */
        hud_cover(320, 180, &busy, "busy");
        hud_cover(1280, 720, &busy, "busy");
        hud_cover(480, 270, &busy, "busy");
    }
    flight_free(&fl);
}

TEST(notices_and_pictures)
{
    /* The notice panel (bottom left) appears only with notices, the same in the GL overlay
     * (the window's way, only its rectangles uploaded) and drawn on the CPU; a picture replaces
     * the scene pixel for pixel (an opaque overlay blends to itself). */
    const int w = 640, h = 360;
    flight fl;
    flight_make(&fl);
    render_def d;
    render_def_default(&d);
    d.width_px = w;
    d.height_px = h;
    char err[512];
    d.hud_mode = RENDER_HUD_GL;
    render_ctx *g = render_create(&d, &s58, err, sizeof err);
    d.hud_mode = RENDER_HUD_CPU;
    render_ctx *c = render_create(&d, &s58, err, sizeof err);
    CHECK(g && c);
    uint8_t *plain = malloc((size_t)w * h * 4);
    if (g && c && plain) {
        render_frame f;
        render_synth_frame(&fl.pilot, &fl.ghost, 5.0, &f);
        int sg = 0, sc = 0;
        const uint8_t *a = draw(g, &f, &sg), *b = NULL;
        CHECK(a != NULL);
        if (a) memcpy(plain, a, (size_t)w * h * 4);
        f.hud.notice_count = 2;
        snprintf(f.hud.notices[0].text, RENDER_NOTICE_LEN, "Move the collective to take over");
        f.hud.notices[0].level = RENDER_NOTICE_CAUTION;
        snprintf(f.hud.notices[1].text, RENDER_NOTICE_LEN, "JOYSTICK UNPLUGGED");
        f.hud.notices[1].level = RENDER_NOTICE_WARNING;
        a = draw(g, &f, &sg);
        b = draw(c, &f, &sc);
        if (a && b) {
            CHECK(diff_fraction(a, sg, b, sc, w, h, GOLDEN_CHANNEL_TOL) <= 0.001);
            /* The panel's corner (design 20..620 x 280..340 at scale 0.6) changed; the top
             * right (the controls' panel) did not. */
            long changed_panel = 0, changed_top = 0;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    const uint8_t *p = a + (size_t)y * sg + 4 * x,
                                  *q = plain + (size_t)y * 4 * w + 4 * x;
                    const bool diff = abs(p[0] - q[0]) + abs(p[1] - q[1]) + abs(p[2] - q[2]) > 24;
                    if (x < 0.6 * 620 && y > h - 0.6 * 90) changed_panel += diff;
                    if (y < h / 2) changed_top += diff;
                }
            CHECK_MSG(changed_panel > 2000, "%ld pixels of the notice panel changed",
                      changed_panel);
            CHECK_MSG(changed_top == 0, "%ld pixels above changed", changed_top);
        }
        /* The lesson's callouts: the centre column under the time (design 390..890 x 114..),
         * the same in both ways; nothing changes at the bottom left's notice panel's rows or
         * the top right. */
        memcpy(plain, a ? a : plain, a ? (size_t)w * h * 4 : 0);
        f.hud.callout_count = 2;
        snprintf(f.hud.callouts[0].text, RENDER_NOTICE_LEN, "300 FT GATE: ROTOR OUT: GO AROUND");
        f.hud.callouts[0].level = RENDER_NOTICE_WARNING;
        snprintf(f.hud.callouts[1].text, RENDER_NOTICE_LEN, "ROTOR 86 %%: LOW, 90 TO 110 %%");
        f.hud.callouts[1].level = RENDER_NOTICE_CAUTION;
        a = draw(g, &f, &sg);
        b = draw(c, &f, &sc);
        if (a && b) {
            CHECK(diff_fraction(a, sg, b, sc, w, h, GOLDEN_CHANNEL_TOL) <= 0.001);
            long inside = 0, right = 0;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    const uint8_t *p = a + (size_t)y * sg + 4 * x,
                                  *q = plain + (size_t)y * 4 * w + 4 * x;
                    const bool diff = abs(p[0] - q[0]) + abs(p[1] - q[1]) + abs(p[2] - q[2]) > 24;
                    if (x > 0.6 * 390 && x < 0.6 * 890 && y > 0.6 * 114 && y < 0.6 * 200)
                        inside += diff;
                    if (x > 0.6 * 1050) right += diff;
                }
            CHECK_MSG(inside > 1000, "%ld pixels of the callouts changed", inside);
            CHECK_MSG(right == 0, "%ld pixels of the right changed", right);
        }
        f.hud.callout_count = 0;
        /* A picture: a gradient, exactly. */
        uint8_t *pic = malloc((size_t)w * h * 4);
        if (pic) {
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    uint8_t *p = pic + (size_t)y * 4 * w + 4 * x;
                    p[0] = (uint8_t)x, p[1] = (uint8_t)y, p[2] = (uint8_t)(x ^ y), p[3] = 255;
                }
            CHECK_MSG(render_draw_picture(g, pic, 4 * w) == 0, "%s", render_error(g));
            int st = 0;
            const uint8_t *r = render_pixels(g, &st);
            long off = 0;
            for (int y = 0; r && y < h; y++)
                for (int x = 0; x < w; x++)
                    for (int k = 0; k < 3; k++)
                        off += r[(size_t)y * st + 4 * x + k] != pic[(size_t)y * 4 * w + 4 * x + k];
            CHECK(r != NULL);
            CHECK_MSG(off == 0, "%ld bytes of the picture differ", off);
            CHECK(render_draw_picture(g, pic, 8) == -1); /* a stride too small */
            free(pic);
        }
    }
    free(plain);
    render_destroy(g);
    render_destroy(c);
    flight_free(&fl);
}

TEST(side_camera_keeps_the_ground_below_in_view)
{
    /* Up to 80 m of height the ground under the helicopter is in the frame and the helicopter
     * clear of the top HUD panels (top 15 %), at most a little below the centre (on the
     * ground the eye stays 3 m up, above the c.g.). */
    const int w = 1280, h = 720;
    render_ctx *c = make_ctx(w, h, false, false);
    if (!c) return;
    const double heights[] = {2.0, 10.0, 40.0, 80.0};
    for (int i = 0; i < 4; i++) {
        render_frame f;
        memset(&f, 0, sizeof f);
        f.heli.x_m = 300.0;
        f.heli.height_m = heights[i];
        double hx, hy, gx, gy;
        CHECK(render_project(c, &f, f.heli.x_m, f.heli.height_m, 0.0, &hx, &hy));
        CHECK(render_project(c, &f, f.heli.x_m, 0.0, 0.0, &gx, &gy));
        CHECK_MSG(gy < h && gy > 0.5 * h, "h %.0f m: ground at y %.0f", heights[i], gy);
        CHECK_MSG(hy > 0.15 * h && hy <= 0.6 * h, "h %.0f m: helicopter at y %.0f", heights[i], hy);
        CHECK_NEAR(hx, 0.5 * w, 1.0);
    }
    render_destroy(c);
}

/* A get-proc callback that knows no entry point called glBlitFramebuffer. */
static render_gl_proc fake_get(void *user, const char *name)
{
    int *calls = user;
    (*calls)++;
    if (strcmp(name, "glBlitFramebuffer") == 0) return NULL;
    return (render_gl_proc)abort; /* any non-NULL function pointer; never called */
}

TEST(gl_loader_and_errors)
{
    render_gl gl;
    char missing[64] = "";
    int calls = 0;
    CHECK(render_gl_load(&gl, fake_get, &calls, missing, sizeof missing) == -1);
    CHECK_STR(missing, "glBlitFramebuffer");
    CHECK(calls > 10);

    render_def d;
    render_def_default(&d);
    char err[512] = "";
    d.width_px = 4;
    CHECK(render_create(&d, &s58, err, sizeof err) == NULL);
    CHECK(strstr(err, "size") != NULL);
    render_def_default(&d);
    heli_params bad = s58;
    bad.rotor_radius_m = -1.0;
    CHECK(render_create(&d, &bad, err, sizeof err) == NULL);
    CHECK(strstr(err, "rotor_radius_m") != NULL);
    d.ghost_alpha = 2.0;
    CHECK(render_create(&d, &s58, err, sizeof err) == NULL);

    /* A non-finite pose is refused with its field named; the context stays usable. */
    render_ctx *c = make_ctx(64, 36, true, true);
    if (c) {
        render_frame f;
        memset(&f, 0, sizeof f);
        f.heli.height_m = 10.0;
        f.ghost_visible = true;
        f.ghost.pitch_rad = NAN;
        CHECK(render_draw(c, &f) == -1);
        CHECK(strstr(render_error(c), "ghost pose has a non-finite pitch_rad") != NULL);
        f.ghost_visible = false;
        const render_point trail[3] = {{0, 10}, {NAN, 5}, {20, 12}};
        f.trail = trail;
        f.trail_count = 3;
        f.hud.airspeed_mps = INFINITY;
        CHECK_MSG(render_draw(c, &f) == 0, "%s", render_error(c));
        render_destroy(c);
    }

    /* The default contract values written in render.h. */
    render_def_default(&d);
    CHECK(d.width_px == 1280 && d.height_px == 720);
    CHECK(d.camera == RENDER_CAMERA_SIDE && d.ghost && d.hud && d.backend == RENDER_BACKEND_OSMESA);
    CHECK_NEAR(d.ghost_alpha, 0.35, 0.0);
    CHECK_NEAR(d.rpm_arcs.green_low_pct, 90.0, 0.0);
    CHECK_NEAR(d.rpm_arcs.yellow_high_pct, 115.0, 0.0);
}

TEST(golden_light_trainer)
{
    /* The light trainer drawn as itself (scenarios/helicopters/r22.json, look.style "bubble"):
     * its bubble cabin, tail boom, skids and two-bladed teetering rotor, in the side view near
     * the touchdown of the same synthetic flight on its own gear height. Same tolerance rules as
     * the S-58's goldens; and the tolerance must see the difference from the S-58 drawn in the
     * same place, or the golden could not tell the look from the S-58's. */
    const int w = 640, h = 360;
    const heli_params r22 = tk_r22();
    render_synth_def sd;
    render_synth_def_default(&sd);
    sd.height0_m = 120.0;
    sd.flare_height_m = 14.0;
    sd.gear_height_m = 1.008; /* the R22's c.g. above its skids' bottoms */
    render_synth pilot;
    CHECK(render_synth_create(&pilot, &sd, &r22) == 0);
    render_frame f;
    render_synth_frame(&pilot, NULL, pilot.touchdown_s - 1.0, &f);
    render_ctx *c = make_ctx_for(&r22, w, h, true, false), *c58 = make_ctx(w, h, true, false);
    if (c && c58) {
        int sr = 0, s5 = 0;
        const uint8_t *a = draw(c, &f, &sr);
        if (a) golden("side_r22", a, sr, w, h);
        const uint8_t *b = draw(c58, &f, &s5);
        if (a && b) {
            const uint8_t *again = draw(c, &f, &sr);
            CHECK(again != NULL);
            const double frac =
                again ? diff_fraction(again, sr, b, s5, w, h, GOLDEN_CHANNEL_TOL) : 0.0;
            CHECK_MSG(frac > 2.0 * GOLDEN_FRACTION, "the R22 differs from the S-58 in %.2f %%",
                      100.0 * frac);
        }
    }
    render_destroy(c);
    render_destroy(c58);
    render_synth_free(&pilot);
}

int main(void)
{
    heli_params_s58(&s58);
    RUN(gl_loader_and_errors);
    RUN(hud_strings);
    RUN(png_round_trip_and_atomic_names);
    RUN(frame_writer_sequence_and_errors);
    RUN(frame_size_and_content);
    RUN(golden_side_with_and_without_ghost);
    RUN(golden_light_trainer);
    RUN(ghost_changes_only_where_it_is);
    RUN(hud_shows_its_values);
    RUN(identical_png_bytes_on_a_second_run);
    RUN(cameras_differ_and_show_something);
    RUN(another_helicopter_rebuilds_its_meshes);
    RUN(hud_overlay_gl_matches_cpu);
    RUN(hud_scales_with_the_frame);
    RUN(side_camera_keeps_the_ground_below_in_view);
    RUN(notices_and_pictures);
    return TESTKIT_DONE();
}
