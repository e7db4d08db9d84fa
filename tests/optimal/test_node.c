/* test_node.c: the per-node kernel's complex-step Jacobian (with the induced velocity
 * following implicitly) against central finite differences of the full evaluation; the
 * convexification of the nodes' Hessian blocks (psd.h). */
#include "testkit.h"

#include <math.h>

#include "sim/model/units.h"
#include "sim/optimal/node.h"
#include "sim/optimal/psd.h"

static void check_jacobian(model_dyn dyn, model_aero aero, const double *x, const double *u)
{
    heli_params p;
    heli_params_s58(&p);
    model_opts o = {.aero = aero, .dyn = dyn, .smooth = true};
    model m;
    model_init(&m, &p, 1.225, &o);
    const int nx = node_nx(&m);
    node_eval e;
    model_guess g = {0};
    CHECK(node_evaluate(&m, x, u, true, &g, &e) == MODEL_OK);
    double worst = 0.0;
    for (int j = 0; j < nx + NODE_NU; j++) {
        double xp[NODE_NX_MAX], xm[NODE_NX_MAX], up[2], um[2];
        memcpy(xp, x, (size_t)nx * sizeof *x); /* the caller's x has nx states */
        memcpy(xm, x, (size_t)nx * sizeof *x);
        memcpy(up, u, sizeof up);
        memcpy(um, u, sizeof um);
        const double h = 1e-6;
        if (j < nx) {
            xp[j] += h;
            xm[j] -= h;
        } else {
            up[j - nx] += h;
            um[j - nx] -= h;
        }
        node_eval ep, em;
        model_guess gp = {0}, gm = {0};
        node_evaluate(&m, xp, up, false, &gp, &ep);
        node_evaluate(&m, xm, um, false, &gm, &em);
        const int col = j < nx ? j : NODE_NX_MAX + (j - nx);
        for (int i = 0; i < NODE_NOUT; i++) {
            if (i >= nx && i < NODE_NX_MAX) continue;
            const double fd = (ep.out[i] - em.out[i]) / (2 * h);
            const double cs = e.jac[i][col];
            /* Central differences at h = 1e-6 are good to about 1e-8 relative on these
             * O(1)-scaled outputs; the complex step is exact to rounding. */
            const double err = fabs(fd - cs) / (1.0 + fabs(cs));
            if (err > worst) worst = err;
            CHECK_MSG(err < 1e-6, "d out[%d]/d in[%d]: complex step %.10g, differences %.10g", i, j,
                      cs, fd);
        }
    }
    printf("  worst relative difference %.2g\n", worst);
}

TEST(rigid_modified_descent_with_stall)
{
    /* 30 kt, 10 m/s descent, root stall present (x_b > 0). */
    const double x[6] = {10.0, 15.0, 10.0, units_rad(3), 0.05, 24.0};
    const double u[2] = {units_rad(5), units_rad(1)};
    check_jacobian(MODEL_DYN_RIGID, MODEL_AERO_MODIFIED, x, u);
}

TEST(rigid_modified_flare)
{
    const double x[6] = {100.0, 8.0, 3.0, units_rad(12), -0.1, 26.0};
    const double u[2] = {units_rad(11), units_rad(-2)};
    check_jacobian(MODEL_DYN_RIGID, MODEL_AERO_MODIFIED, x, u);
}

TEST(rigid_simple)
{
    const double x[6] = {10.0, 25.0, 6.0, units_rad(-2), 0.02, 25.0};
    const double u[2] = {units_rad(6), units_rad(0.5)};
    check_jacobian(MODEL_DYN_RIGID, MODEL_AERO_SIMPLE, x, u);
}

TEST(point_mass_modified)
{
    const double x[4] = {10.0, 15.0, 10.0, 24.0};
    const double u[2] = {units_rad(5), units_rad(-3)};
    check_jacobian(MODEL_DYN_POINT_MASS, MODEL_AERO_MODIFIED, x, u);
}

/* A known spectrum in a rotated basis: Q diag(lam) Q^T with Q a product of two plane rotations. */
static void spectral(const double lam[3], double a[9])
{
    const double c1 = cos(0.7), s1 = sin(0.7), c2 = cos(-1.1), s2 = sin(-1.1);
    const double r1[3][3] = {{c1, -s1, 0}, {s1, c1, 0}, {0, 0, 1}};
    const double r2[3][3] = {{1, 0, 0}, {0, c2, -s2}, {0, s2, c2}};
    double q[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            q[i][j] = 0.0;
            for (int k = 0; k < 3; k++) q[i][j] += r1[i][k] * r2[k][j];
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            a[i * 3 + j] = 0.0;
            for (int k = 0; k < 3; k++) a[i * 3 + j] += q[i][k] * lam[k] * q[j][k];
        }
}

TEST(psd_projection_floors_the_negative_curvature)
{
    /* The eigenvalues -2 and 0 go to the floor 1e-4 x 4; 4 and the eigenvectors stay. */
    double a[9], want[9];
    spectral((const double[3]){4.0, -2.0, 0.0}, a);
    spectral((const double[3]){4.0, 4e-4, 4e-4}, want);
    CHECK(psd_project(3, a, 1e-4) == 2);
    double worst = 0.0;
    for (int i = 0; i < 9; i++) worst = fmax(worst, fabs(a[i] - want[i]));
    CHECK_MSG(worst < 1e-12, "worst entry error %g", worst);
    CHECK(a[1] == a[3] && a[2] == a[6] && a[5] == a[7]); /* exactly symmetric */
    /* A positive definite block is left bit for bit: the exact Hessian where it is convex. */
    double pd[9], copy[9];
    spectral((const double[3]){4.0, 1.0, 0.5}, pd);
    memcpy(copy, pd, sizeof pd);
    CHECK(psd_project(3, pd, 1e-4) == 0);
    CHECK(memcmp(pd, copy, sizeof pd) == 0);
    double z[4] = {0};
    CHECK(psd_project(2, z, 1e-4) == 0); /* nothing to scale a floor by */
    CHECK(psd_project(0, z, 1e-4) == -1);
    CHECK(psd_project(PSD_N_MAX + 1, z, 1e-4) == -1);
}

int main(void)
{
    RUN(rigid_modified_descent_with_stall);
    RUN(rigid_modified_flare);
    RUN(rigid_simple);
    RUN(point_mass_modified);
    RUN(psd_projection_floors_the_negative_curvature);
    return TESTKIT_DONE();
}
