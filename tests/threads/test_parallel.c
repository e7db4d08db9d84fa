/* test_parallel: sim/optimal/parallel.h's loop and the optimizer's threaded node work, built
 * with ThreadSanitizer in scripts/test (the "threads" label): every item runs exactly once on
 * any thread count, failures are reported without skipping items, and a landing solved on one
 * thread or two is the same to the bit. */
#include "testkit.h"

#include <stdlib.h>

#include "sim/model/units.h"
#include "sim/optimal/landing.h"
#include "sim/optimal/parallel.h"

typedef struct counts {
    int *hits;     /* per item: how many times it ran */
    double *value; /* per item: what it wrote */
    int fail_at;   /* the item that reports a failure, or -1 */
} counts;

static int count_item(void *ctx, int i)
{
    counts *c = ctx;
    c->hits[i]++;
    c->value[i] = sqrt((double)i); /* some work, in the item's own slot */
    return i == c->fail_at;
}

TEST(every_item_once_on_any_thread_count)
{
    enum { N = 1000 };
    counts c = {.hits = calloc(N, sizeof(int)), .value = calloc(N, sizeof(double)), .fail_at = -1};
    CHECK(c.hits && c.value);
    if (!c.hits || !c.value) return;
    const int ns[] = {0, 1, 3, 7, N};
    for (int t = 0; t <= 9; t++) /* 0 and 9: clamped to 1 and 8 */
        for (size_t q = 0; q < sizeof ns / sizeof ns[0]; q++) {
            const int n = ns[q];
            memset(c.hits, 0, N * sizeof(int));
            CHECK(parallel_for(n, t, count_item, &c) == 0);
            int wrong = 0;
            for (int i = 0; i < N; i++) wrong += c.hits[i] != (i < n ? 1 : 0);
            CHECK_MSG(wrong == 0, "%d threads, %d items: %d items ran other than once", t, n,
                      wrong);
        }
    /* A failing item is reported, and every other item still runs. */
    for (int t = 1; t <= 4; t++) {
        memset(c.hits, 0, N * sizeof(int));
        c.fail_at = N / 2 + t;
        CHECK(parallel_for(N, t, count_item, &c) == 1);
        int ran = 0;
        for (int i = 0; i < N; i++) ran += c.hits[i];
        CHECK(ran == N);
    }
    free(c.hits);
    free(c.value);
}

TEST(landing_same_bits_on_one_thread_or_two)
{
    /* The nodes' derivatives and Hessian blocks in parallel_for (ocp_def.threads): each writes
     * its own node's slots, so two threads give the first thread's bits. 12 intervals: the
     * smallest mesh that still converges quickly cold (this runs under TSan). */
    heli_params p;
    heli_params_s58(&p);
    landing_result r[2];
    for (int k = 0; k < 2; k++) {
        landing_def d;
        landing_def_default(&d);
        model_init(&d.ocp.model, &p, 1.225, NULL);
        d.ocp.u_limit_mps = p.touchdown_u_max_mps;
        d.ocp.w_limit_mps = p.touchdown_w_max_mps;
        d.ocp.intervals = 12;
        d.ocp.threads = k + 1;
        char err[256];
        landing *l = landing_create(&d, err, sizeof err);
        CHECK_MSG(l != NULL, "%s", err);
        if (!l) return;
        const ocp_status st =
            landing_solve(l, 400 * UNITS_M_PER_FT, 70 * UNITS_MPS_PER_KT, OCP_COLD, &r[k]);
        CHECK_MSG(st == OCP_SUCCESS, "%s", r[k].ocp.message);
        landing_destroy(l);
    }
    CHECK(r[0].ocp.iterations == r[1].ocp.iterations);
    CHECK(memcmp(&r[0].ocp.objective, &r[1].ocp.objective, sizeof(double)) == 0);
    CHECK(r[0].traj.n == r[1].traj.n && r[0].traj.n > 0);
    if (r[0].traj.n == r[1].traj.n && r[0].traj.n > 0)
        CHECK(memcmp(r[0].traj.x, r[1].traj.x, (size_t)r[0].traj.n * TRAJ_NX * sizeof(double)) ==
              0);
    landing_result_free(&r[0]);
    landing_result_free(&r[1]);
}

int main(void)
{
    RUN(every_item_once_on_any_thread_count);
    RUN(landing_same_bits_on_one_thread_or_two);
    return TESTKIT_DONE();
}
