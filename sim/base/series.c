/* series.c: see series.h. */
#include "sim/base/series.h"

#include <math.h>
#include <stdlib.h>

void series_push(series *s, double v)
{
    if (s->n == s->cap) {
        const long cap = s->cap ? 2 * s->cap : 256;
        double *nv = realloc(s->v, (size_t)cap * sizeof *nv);
        if (!nv) return;
        s->v = nv;
        s->cap = cap;
    }
    s->v[s->n++] = v;
}

void series_append(series *dst, const series *src)
{
    for (long k = 0; k < src->n; k++) series_push(dst, src->v[k]);
}

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double series_quantile(series *s, double q)
{
    if (s->n == 0) return NAN;
    qsort(s->v, (size_t)s->n, sizeof *s->v, cmp);
    long k = (long)ceil(q * (double)s->n) - 1;
    if (k < 0) k = 0;
    return s->v[k];
}

void series_free(series *s)
{
    free(s->v);
    s->v = NULL;
    s->n = s->cap = 0;
}
