/* trajectory.c: storage and interpolation of flights (see trajectory.h). */
#include "sim/optimal/trajectory.h"

#include <stdlib.h>
#include <string.h>

int trajectory_alloc(trajectory *t, int n)
{
    memset(t, 0, sizeof *t);
    if (n < 1) return -1;
    t->t_s = calloc((size_t)n, sizeof *t->t_s);
    t->x = calloc((size_t)n * TRAJ_NX, sizeof *t->x);
    t->u = calloc((size_t)n * 2, sizeof *t->u);
    t->distance_m = calloc((size_t)n, sizeof *t->distance_m);
    t->v_mps = calloc((size_t)n, sizeof *t->v_mps);
    t->alpha_e_rad = calloc((size_t)n, sizeof *t->alpha_e_rad);
    t->load_factor = calloc((size_t)n, sizeof *t->load_factor);
    t->nu_hat = calloc((size_t)n, sizeof *t->nu_hat);
    t->alpha_r_rad = calloc((size_t)n, sizeof *t->alpha_r_rad);
    if (!t->t_s || !t->x || !t->u || !t->distance_m || !t->v_mps || !t->alpha_e_rad ||
        !t->load_factor || !t->nu_hat || !t->alpha_r_rad) {
        trajectory_free(t);
        return -1;
    }
    t->n = n;
    return 0;
}

void trajectory_free(trajectory *t)
{
    free(t->t_s);
    free(t->x);
    free(t->u);
    free(t->distance_m);
    free(t->v_mps);
    free(t->alpha_e_rad);
    free(t->load_factor);
    free(t->nu_hat);
    free(t->alpha_r_rad);
    memset(t, 0, sizeof *t);
}

int trajectory_copy(trajectory *dst, const trajectory *src)
{
    if (trajectory_alloc(dst, src->n)) return -1;
    const size_t n = (size_t)src->n;
    dst->dyn = src->dyn;
    dst->quadratic_controls = src->quadratic_controls;
    dst->quad_start = src->quad_start;
    memcpy(dst->t_s, src->t_s, n * sizeof *dst->t_s);
    memcpy(dst->x, src->x, n * TRAJ_NX * sizeof *dst->x);
    memcpy(dst->u, src->u, n * 2 * sizeof *dst->u);
    memcpy(dst->distance_m, src->distance_m, n * sizeof *dst->distance_m);
    memcpy(dst->v_mps, src->v_mps, n * sizeof *dst->v_mps);
    memcpy(dst->alpha_e_rad, src->alpha_e_rad, n * sizeof *dst->alpha_e_rad);
    memcpy(dst->load_factor, src->load_factor, n * sizeof *dst->load_factor);
    memcpy(dst->nu_hat, src->nu_hat, n * sizeof *dst->nu_hat);
    memcpy(dst->alpha_r_rad, src->alpha_r_rad, n * sizeof *dst->alpha_r_rad);
    return 0;
}

double trajectory_end_time(const trajectory *t)
{
    return t->n ? t->t_s[t->n - 1] : 0.0;
}

/* Index i with t_s[i] <= tq < t_s[i+1] (clamped). */
static int trajectory_find(const trajectory *t, double tq)
{
    int lo = 0, hi = t->n - 1;
    if (tq <= t->t_s[0]) return 0;
    if (tq >= t->t_s[hi]) return hi > 0 ? hi - 1 : 0;
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        if (t->t_s[mid] <= tq)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

void trajectory_sample(const trajectory *t, double tq, double *x, double *u)
{
    if (t->n == 1) {
        memcpy(x, t->x, TRAJ_NX * sizeof *x);
        memcpy(u, t->u, 2 * sizeof *u);
        return;
    }
    if (tq < t->t_s[0]) tq = t->t_s[0];
    if (tq > t->t_s[t->n - 1]) tq = t->t_s[t->n - 1];
    const int i = trajectory_find(t, tq);
    const double t0 = t->t_s[i], t1 = t->t_s[i + 1];
    const double f = t1 > t0 ? (tq - t0) / (t1 - t0) : 0.0;
    for (int k = 0; k < TRAJ_NX; k++)
        x[k] = t->x[i * TRAJ_NX + k] + f * (t->x[(i + 1) * TRAJ_NX + k] - t->x[i * TRAJ_NX + k]);
    if (t->quadratic_controls && i >= t->quad_start) {
        /* The Hermite-Simpson triple holding tq: mesh a = quad_start + 2j, midpoint, mesh. */
        int a = t->quad_start + 2 * ((i - t->quad_start) / 2);
        if (a + 2 > t->n - 1) a = t->n - 3;
        if (a >= t->quad_start) {
            const double ta = t->t_s[a], tm = t->t_s[a + 1], tb = t->t_s[a + 2];
            const double la = (tq - tm) * (tq - tb) / ((ta - tm) * (ta - tb));
            const double lm = (tq - ta) * (tq - tb) / ((tm - ta) * (tm - tb));
            const double lb = (tq - ta) * (tq - tm) / ((tb - ta) * (tb - tm));
            for (int k = 0; k < 2; k++)
                u[k] =
                    la * t->u[a * 2 + k] + lm * t->u[(a + 1) * 2 + k] + lb * t->u[(a + 2) * 2 + k];
            return;
        }
    }
    for (int k = 0; k < 2; k++)
        u[k] = t->u[i * 2 + k] + f * (t->u[(i + 1) * 2 + k] - t->u[i * 2 + k]);
}

void trajectory_integrate_distance(trajectory *t)
{
    if (!t->n) return;
    t->distance_m[0] = 0.0;
    for (int i = 1; i < t->n; i++)
        t->distance_m[i] = t->distance_m[i - 1] +
                           0.5 * (t->t_s[i] - t->t_s[i - 1]) *
                               (t->x[i * TRAJ_NX + TRAJ_U] + t->x[(i - 1) * TRAJ_NX + TRAJ_U]);
}

int trajectory_join(const trajectory *a, const trajectory *b, trajectory *out)
{
    const int na = a->n - 1, n = na + b->n;
    if (trajectory_alloc(out, n)) return -1;
    out->dyn = b->dyn;
    out->quadratic_controls = b->quadratic_controls;
    out->quad_start = na;
    for (int i = 0; i < n; i++) {
        const trajectory *src = i < na ? a : b;
        const int j = i < na ? i : i - na;
        out->t_s[i] = src->t_s[j];
        memcpy(out->x + i * TRAJ_NX, src->x + j * TRAJ_NX, TRAJ_NX * sizeof *out->x);
        memcpy(out->u + 2 * i, src->u + 2 * j, 2 * sizeof *out->u);
        out->v_mps[i] = src->v_mps[j];
        out->alpha_e_rad[i] = src->alpha_e_rad[j];
        out->load_factor[i] = src->load_factor[j];
        out->nu_hat[i] = src->nu_hat[j];
        out->alpha_r_rad[i] = src->alpha_r_rad[j];
    }
    trajectory_integrate_distance(out);
    return 0;
}
