/* psd.c: see psd.h. */
#include "sim/optimal/psd.h"

#include <math.h>
#include <stddef.h>

/* LAPACK (Fortran calling convention, gfortran's hidden string lengths last). */
extern void dsyev_(const char *jobz, const char *uplo, const int *n, double *a, const int *lda,
                   double *w, double *work, const int *lwork, int *info, size_t jobz_len,
                   size_t uplo_len);

int psd_project(int n, double *a, double floor_rel)
{
    if (n < 1 || n > PSD_N_MAX) return -1;
    double v[PSD_N_MAX * PSD_N_MAX], lam[PSD_N_MAX], work[PSD_N_MAX * 34];
    for (int i = 0; i < n * n; i++) v[i] = a[i]; /* symmetric: row- and column-major alike */
    const int lwork = PSD_N_MAX * 34;
    int info = 0;
    dsyev_("V", "U", &n, v, &n, lam, work, &lwork, &info, 1, 1);
    if (info != 0) return -1;
    /* v now holds the eigenvectors in its columns (column-major): vector k is v[k n + i]. */
    double lmax = 0.0;
    for (int k = 0; k < n; k++) lmax = fmax(lmax, fabs(lam[k]));
    if (lmax == 0.0) return 0;
    const double floor = floor_rel * lmax;
    int raised = 0;
    for (int k = 0; k < n; k++)
        if (lam[k] < floor) {
            lam[k] = floor;
            raised++;
        }
    if (!raised) return 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j <= i; j++) {
            double s = 0.0;
            for (int k = 0; k < n; k++) s += v[k * n + i] * lam[k] * v[k * n + j];
            a[i * n + j] = a[j * n + i] = s;
        }
    return raised;
}
