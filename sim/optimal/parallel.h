/* parallel.h: a loop over independent items, split over a few threads.
 *
 * The optimizer's per-node work (a node's derivatives and its Hessian block) reads the model and
 * writes only the node's own slots, so the nodes can be evaluated in any order and the result is
 * the same bit for bit however the threads run. parallel_for splits [0, n) into one contiguous
 * chunk per thread; the calling thread takes the first. Nothing is shared but what fn touches.
 */
#ifndef AUTOROT_PARALLEL_H
#define AUTOROT_PARALLEL_H

/* fn(ctx, i) for i in [0, n), on up to `threads` threads (1 or less: in the calling thread, in
 * order). fn returns 0, or nonzero to report a failure; every item still runs. Returns 0 if
 * every call returned 0, else 1. A thread that cannot be started leaves its chunk to the
 * calling thread. */
int parallel_for(int n, int threads, int (*fn)(void *ctx, int i), void *ctx);

#endif
