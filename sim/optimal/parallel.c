/* parallel.c: see parallel.h. */
#include "sim/optimal/parallel.h"

#include <pthread.h>
#include <stdbool.h>

#define PARALLEL_THREADS_MAX 8

typedef struct chunk {
    int begin, end;
    int (*fn)(void *ctx, int i);
    void *ctx;
    int failed;
} chunk;

static void *chunk_run(void *arg)
{
    chunk *c = arg;
    for (int i = c->begin; i < c->end; i++)
        if (c->fn(c->ctx, i)) c->failed = 1;
    return NULL;
}

int parallel_for(int n, int threads, int (*fn)(void *ctx, int i), void *ctx)
{
    if (threads > PARALLEL_THREADS_MAX) threads = PARALLEL_THREADS_MAX;
    if (threads > n) threads = n;
    if (threads < 1) threads = 1;
    chunk c[PARALLEL_THREADS_MAX];
    pthread_t tid[PARALLEL_THREADS_MAX];
    bool started[PARALLEL_THREADS_MAX] = {false};
    for (int k = 0; k < threads; k++)
        c[k] = (chunk){.begin = (int)((long)n * k / threads),
                       .end = (int)((long)n * (k + 1) / threads),
                       .fn = fn,
                       .ctx = ctx};
    for (int k = 1; k < threads; k++)
        started[k] = pthread_create(&tid[k], NULL, chunk_run, &c[k]) == 0;
    chunk_run(&c[0]);
    int failed = c[0].failed;
    for (int k = 1; k < threads; k++) {
        if (started[k])
            pthread_join(tid[k], NULL);
        else
            chunk_run(&c[k]);
        failed |= c[k].failed;
    }
    return failed;
}
