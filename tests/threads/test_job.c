/* test_job: the window's background jobs (app/run/job.h), built with ThreadSanitizer in
 * scripts/test (the "threads" label): jobs run one at a time in the order started, what a job
 * writes into its argument is the caller's once it is done (plain writes: TSan would see a
 * race if done did not order them), progress is seen while it runs, a cancel stops a running
 * job within a slice of its work, a job cancelled before it started is still called (and sees
 * the cancel), and destroying the runner stops the running job and runs out every queued one. Each
 * job's work is a few milliseconds of sleeping slices, so that the whole file takes well under a
 * second. */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include <stdatomic.h>
#include <stdbool.h>
#include <time.h>

#include "app/run/job.h"
#include "sim/base/clock.h"

static void sleep_ms(double ms)
{
    struct timespec ts = {0, (long)(ms * 1e6)};
    nanosleep(&ts, NULL);
}

typedef struct work {
    int slices; /* 1 ms each */
    atomic_int *running, *order;
    int index; /* its place in the start order */
    /* Written by the job, read by the test once done (plain, not atomic). */
    int ran_as; /* the order counter when it started */
    int slices_done;
    bool saw_cancel, overlapped;
    double sum;
} work;

static int work_fn(job_ctx *ctx, void *arg)
{
    work *w = arg;
    w->overlapped = atomic_fetch_add(w->running, 1) != 0;
    w->ran_as = atomic_fetch_add(w->order, 1);
    for (int k = 0; k < w->slices; k++) {
        if (job_cancelled(ctx)) {
            w->saw_cancel = true;
            break;
        }
        sleep_ms(1.0);
        w->sum += k;
        w->slices_done++;
        job_set_progress(ctx, (double)(k + 1) / w->slices);
    }
    if (job_cancelled(ctx)) w->saw_cancel = true;
    atomic_fetch_sub(w->running, 1);
    return 100 + w->index;
}

TEST(jobs_run_one_at_a_time_in_order_and_hand_back_their_results)
{
    char err[256];
    job_runner *r = job_runner_create(err, sizeof err);
    CHECK_MSG(r != NULL, "%s", err);
    if (!r) return;
    atomic_int running = 0, order = 0;
    enum { N = 6 };
    work w[N];
    job *j[N];
    for (int i = 0; i < N; i++) {
        w[i] = (work){.slices = 3, .running = &running, .order = &order, .index = i};
        j[i] = job_start(r, "work", work_fn, &w[i]);
        CHECK(j[i] != NULL);
    }
    for (int i = 0; i < N; i++) CHECK(job_wait(j[i]) == 100 + i);
    for (int i = 0; i < N; i++) {
        CHECK(job_done(j[i]) && job_result(j[i]) == 100 + i);
        CHECK(w[i].ran_as == i); /* in the order started */
        CHECK(!w[i].overlapped); /* never two at once */
        CHECK(w[i].slices_done == 3 && w[i].sum == 3.0 && !w[i].saw_cancel);
        CHECK(job_progress(j[i]) == 1.0);
        CHECK(job_wall_s(j[i]) >= 0.002); /* three 1 ms slices */
        job_release(j[i]);
    }
    job_runner_destroy(r);
}

TEST(progress_is_seen_and_a_cancel_stops_a_running_job)
{
    char err[256];
    job_runner *r = job_runner_create(err, sizeof err);
    if (!r) return;
    atomic_int running = 0, order = 0;
    work w = {.slices = 20000, .running = &running, .order = &order}; /* 20 s if not stopped */
    job *j = job_start(r, "long", work_fn, &w);
    /* Polled as a frame would: progress rises, the job is not done. */
    double p = 0.0;
    for (int k = 0; k < 2000 && p <= 0.0; k++) {
        sleep_ms(1.0);
        p = job_progress(j);
    }
    CHECK(p > 0.0 && p < 1.0);
    CHECK(!job_done(j));
    const double t0 = clock_monotonic_s();
    job_cancel(j);
    job_wait(j);
    const double stop_s = clock_monotonic_s() - t0;
    /* One 1 ms slice to notice, with a loaded machine's scheduling on top. */
    CHECK_MSG(stop_s < 0.5, "stopped after %.3f s", stop_s);
    CHECK(w.saw_cancel && w.slices_done < 20000);
    job_release(j);
    job_runner_destroy(r);
}

TEST(a_job_cancelled_before_it_starts_is_still_called)
{
    char err[256];
    job_runner *r = job_runner_create(err, sizeof err);
    if (!r) return;
    atomic_int running = 0, order = 0;
    work a = {.slices = 50, .running = &running, .order = &order, .index = 0};
    work b = {.slices = 50, .running = &running, .order = &order, .index = 1};
    job *ja = job_start(r, "first", work_fn, &a);
    job *jb = job_start(r, "queued", work_fn, &b);
    job_cancel(jb); /* behind a: not started yet */
    CHECK(job_wait(jb) == 101);
    CHECK(b.saw_cancel && b.slices_done == 0 && b.ran_as == 1);
    CHECK(job_wait(ja) == 100 && a.slices_done == 50 && !a.saw_cancel);
    job_release(ja);
    job_release(jb);
    /* Released while running: cancelled and waited for. */
    work c = {.slices = 20000, .running = &running, .order = &order, .index = 2};
    job *jc = job_start(r, "released", work_fn, &c);
    while (job_progress(jc) <= 0.0) sleep_ms(1.0);
    job_release(jc);
    CHECK(c.saw_cancel && atomic_load(&running) == 0);
    job_runner_destroy(r);
}

TEST(destroying_the_runner_runs_out_its_queue)
{
    char err[256];
    job_runner *r = job_runner_create(err, sizeof err);
    if (!r) return;
    atomic_int running = 0, order = 0;
    enum { N = 4 };
    work w[N];
    job *j[N];
    for (int i = 0; i < N; i++) {
        w[i] = (work){.slices = 20000, .running = &running, .order = &order, .index = i};
        j[i] = job_start(r, "queued", work_fn, &w[i]);
    }
    while (job_progress(j[0]) <= 0.0) sleep_ms(1.0); /* the first one is running */
    job_runner_destroy(r); /* cancels them all, the running one too; each returns at once */
    for (int i = 0; i < N; i++) {
        CHECK(job_done(j[i]) && job_result(j[i]) == 100 + i);
        CHECK(w[i].saw_cancel && w[i].ran_as == i);
        job_release(j[i]);
    }
    CHECK(atomic_load(&order) == N);
}

int main(void)
{
    RUN(jobs_run_one_at_a_time_in_order_and_hand_back_their_results);
    RUN(progress_is_seen_and_a_cancel_stops_a_running_job);
    RUN(a_job_cancelled_before_it_starts_is_still_called);
    RUN(destroying_the_runner_runs_out_its_queue);
    return TESTKIT_DONE();
}
