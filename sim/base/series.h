/* series.h: a growing series of samples and its quantiles (latencies, frame times: the window's
 * figures and the bench programs'). Plain data: the caller owns the series (zeroed to start) and
 * frees s->v (series_free). */
#ifndef AUTOROT_BASE_SERIES_H
#define AUTOROT_BASE_SERIES_H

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

/* Frees the samples; the series is empty again. */
void series_free(series *s);

#endif
