/* psd.h: the positive definite matrix nearest to a small symmetric one, for the optimizer's
 * convexified Hessian blocks (ocp.h, convexify_mu).
 *
 * The eigenvalues of a (row-major, n x n, n <= PSD_N_MAX, in place) that lie below floor_rel
 * times its largest |eigenvalue| are raised to that floor; the eigenvectors are kept. That is
 * the nearest matrix in the Frobenius norm with every eigenvalue at least the floor (Higham
 * 1988, "Computing a nearest symmetric positive semidefinite matrix"). Eigen-decomposition by
 * LAPACK's dsyev. No state; safe to call from several threads at once.
 */
#ifndef AUTOROT_PSD_H
#define AUTOROT_PSD_H

#define PSD_N_MAX 12

/* Returns the number of eigenvalues raised, or -1 if n is out of range or LAPACK fails. A zero
 * matrix is left as it is (there is no scale to set a floor by). */
int psd_project(int n, double *a, double floor_rel);

#endif
