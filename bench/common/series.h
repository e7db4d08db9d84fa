/* bench/common/series.h: a growing series of samples and its quantiles, for the bench programs
 * (latencies, frame times). The caller owns the series and frees s->v. */
#ifndef AUTOROT_BENCH_SERIES_H
#define AUTOROT_BENCH_SERIES_H

typedef struct series {
    long n, cap;
    double *v;
} series;

/* Appends v (a sample is dropped when memory runs out: a bench's figure, not a result). */
void series_push(series *s, double v);

/* Appends every sample of src to dst (pooling runs or flights). */
void series_append(series *dst, const series *src);

/* The q-quantile (nearest rank) of s, sorting it in place; NAN when empty. */
double series_quantile(series *s, double q);

#endif
