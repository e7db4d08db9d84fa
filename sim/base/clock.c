/* clock.c: see clock.h. */
#define _POSIX_C_SOURCE 200809L
#include "sim/base/clock.h"

#include <time.h>

static double clock_read(clockid_t id)
{
    struct timespec ts;
    if (clock_gettime(id, &ts) != 0) return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double clock_process_cpu_s(void)
{
    return clock_read(CLOCK_PROCESS_CPUTIME_ID);
}

double clock_thread_cpu_s(void)
{
    return clock_read(CLOCK_THREAD_CPUTIME_ID);
}

double clock_monotonic_s(void)
{
    return clock_read(CLOCK_MONOTONIC);
}
