/* test_frame_writer: render/frame_writer.h's worker threads, built with ThreadSanitizer in
 * scripts/test (the "threads" label): many small frames through a queue shallower than the
 * workers, each written once, whole and in submission order; an error on a worker reaches
 * the submitting thread; destroy without finish joins cleanly. */
#include "testkit.h"

#include "files/files_testkit.h"
#include "render/frame_writer.h"
#include "render/png_io.h"

enum { W = 24, H = 16, FRAMES = 40 };

/* Frame i's pixels: its number in the first pixel's blue, a pattern elsewhere. */
static void fill(uint8_t *px, int i)
{
    for (int k = 0; k < W * H * 4; k++) px[k] = (uint8_t)(k * 3 + i);
    px[0] = (uint8_t)i;
}

TEST(frames_in_order_under_contention)
{
    char *dir = tk_tmpdir();
    uint8_t px[W * H * 4];
    char err[512], path[1200];
    for (int threads = 1; threads <= 4; threads++) {
        render_frame_writer_def wd;
        render_frame_writer_def_default(&wd);
        wd.dir = dir;
        wd.threads = threads;
        wd.queue_depth = threads; /* the shallowest: submit blocks on the workers */
        wd.first_index = 100 * threads;
        render_frame_writer *fw = render_frame_writer_create(&wd, err, sizeof err);
        CHECK_MSG(fw != NULL, "%s", err);
        if (!fw) continue;
        for (int i = 0; i < FRAMES; i++) {
            fill(px, i); /* the writer copied the last frame: reusing the buffer is allowed */
            CHECK(render_frame_writer_submit(fw, px, W, H, 4 * W) == 0);
        }
        CHECK(render_frame_writer_finish(fw) == 0);
        CHECK(render_frame_writer_count(fw) == FRAMES);
        render_frame_writer_destroy(fw);
        int bad = 0;
        for (int i = 0; i < FRAMES; i++) {
            snprintf(path, sizeof path, "%s/frame_%05d.png", dir, 100 * threads + i);
            uint8_t *back = NULL;
            int bw = 0, bh = 0;
            if (render_png_read(path, &back, &bw, &bh, err, sizeof err) != 0 || bw != W ||
                bh != H || back[0] != i)
                bad++;
            free(back);
        }
        CHECK_MSG(bad == 0, "%d threads: %d of %d frames missing or out of order", threads, bad,
                  FRAMES);
    }
    CHECK(tk_count_entries(dir) == 4 * FRAMES); /* no temporary file left */
    tk_rmtree(dir);
    free(dir);
}

TEST(worker_error_reaches_the_submitter)
{
    char *dir = tk_tmpdir();
    char missing[1100], err[512];
    snprintf(missing, sizeof missing, "%s/missing", dir);
    uint8_t px[W * H * 4];
    fill(px, 0);
    render_frame_writer_def wd;
    render_frame_writer_def_default(&wd);
    wd.dir = missing;
    wd.threads = 3;
    render_frame_writer *fw = render_frame_writer_create(&wd, err, sizeof err);
    if (fw) { /* the directory is checked by the workers' first write */
        int failed = 0;
        for (int i = 0; i < FRAMES; i++) failed += render_frame_writer_submit(fw, px, W, H, 4 * W);
        CHECK(render_frame_writer_finish(fw) == -1);
        CHECK(strstr(render_frame_writer_error(fw), "missing") != NULL);
        printf("%d of %d submits refused after the first error\n", -failed, FRAMES);
        render_frame_writer_destroy(fw);
    } else {
        CHECK(strstr(err, "missing") != NULL);
    }
    /* Destroy with frames still queued: joins the workers, writes what was queued. */
    wd.dir = dir;
    fw = render_frame_writer_create(&wd, err, sizeof err);
    CHECK_MSG(fw != NULL, "%s", err);
    if (fw) {
        for (int i = 0; i < 8; i++) CHECK(render_frame_writer_submit(fw, px, W, H, 4 * W) == 0);
        render_frame_writer_destroy(fw);
    }
    CHECK(tk_count_entries(dir) == 8);
    tk_rmtree(dir);
    free(dir);
}

int main(void)
{
    RUN(frames_in_order_under_contention);
    RUN(worker_error_reaches_the_submitter);
    return TESTKIT_DONE();
}
