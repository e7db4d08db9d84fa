/* test_math3d: render/math3d.h, the scene's linear algebra, against what GL and geometry say:
 * rotations by a right angle turn the axes into each other (counter-clockwise looking down the
 * axis, nose-up positive about +z as the scene's pitch), products compose in order, the inverse
 * undoes a rigid transform and a perspective, look_at puts the target on the eye's -z axis, and
 * the perspective maps the near and far planes to NDC -1 and +1 and the field of view's edge to
 * the image's edge. Tolerances: 1e-12, a few ulps of the doubles involved. */
#include "testkit.h"

#include "render/math3d.h"

static const double PI = 3.14159265358979323846, EPS = 1e-12;

static void near_v(m3d_vec3 a, double x, double y, double z)
{
    CHECK_NEAR(a.x, x, EPS);
    CHECK_NEAR(a.y, y, EPS);
    CHECK_NEAR(a.z, z, EPS);
}

TEST(rotations_turn_the_axes)
{
    const m3d_mat4 rz = m3d_rotate_z(0.5 * PI), rx = m3d_rotate_x(0.5 * PI),
                   ry = m3d_rotate_y(0.5 * PI);
    near_v(m3d_transform_point(&rz, m3d_v3(1, 0, 0)), 0, 1, 0); /* x up: nose-up pitch */
    near_v(m3d_transform_point(&rx, m3d_v3(0, 1, 0)), 0, 0, 1);
    near_v(m3d_transform_point(&ry, m3d_v3(0, 0, 1)), 1, 0, 0);
    /* A rotation keeps lengths and has the transpose as its inverse. */
    const m3d_mat4 r = m3d_rotate_z(0.3), ri = m3d_inverse(&r);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) CHECK_NEAR(ri.m[i * 4 + j], r.m[j * 4 + i], EPS);
}

TEST(products_compose_in_order)
{
    /* T * R moves a rotated point: (1,0,0) rotated to (0,1,0), then translated. */
    const m3d_mat4 t = m3d_translate(10, 20, 30), r = m3d_rotate_z(0.5 * PI);
    const m3d_mat4 tr = m3d_mul(&t, &r), rt = m3d_mul(&r, &t);
    near_v(m3d_transform_point(&tr, m3d_v3(1, 0, 0)), 10, 21, 30);
    near_v(m3d_transform_point(&rt, m3d_v3(1, 0, 0)), -20, 11, 30);
    const m3d_mat4 id = m3d_identity(), s = m3d_scale4(2, 3, 4);
    const m3d_mat4 si = m3d_mul(&s, &id);
    near_v(m3d_transform_point(&si, m3d_v3(1, 1, 1)), 2, 3, 4);
    near_v(m3d_cross(m3d_v3(1, 0, 0), m3d_v3(0, 1, 0)), 0, 0, 1);
    CHECK_NEAR(m3d_dot(m3d_v3(1, 2, 3), m3d_v3(4, 5, 6)), 32, 0);
    near_v(m3d_normalize(m3d_v3(3, 0, 4)), 0.6, 0, 0.8);
}

TEST(inverse_undoes)
{
    const m3d_mat4 t = m3d_translate(3, -2, 7), r = m3d_rotate_y(0.7), s = m3d_scale4(2, 2, 0.5);
    const m3d_mat4 tr = m3d_mul(&t, &r), m = m3d_mul(&tr, &s), mi = m3d_inverse(&m);
    const m3d_mat4 e = m3d_mul(&m, &mi);
    for (int i = 0; i < 16; i++) CHECK_NEAR(e.m[i], (i % 5 == 0) ? 1.0 : 0.0, EPS);
    const m3d_mat4 p = m3d_perspective(0.8, 16.0 / 9.0, 0.5, 5000.0), pi = m3d_inverse(&p);
    const m3d_mat4 ep = m3d_mul(&p, &pi);
    for (int i = 0; i < 16; i++) CHECK_NEAR(ep.m[i], (i % 5 == 0) ? 1.0 : 0.0, 1e-9);
    /* Singular: the identity, by contract. */
    const m3d_mat4 zero = {{0}}, z = m3d_inverse(&zero);
    for (int i = 0; i < 16; i++) CHECK_NEAR(z.m[i], (i % 5 == 0) ? 1.0 : 0.0, 0.0);
}

TEST(look_at_and_perspective)
{
    /* The target lands on the eye's -z axis, the up vector on +y. */
    const m3d_mat4 v = m3d_look_at(m3d_v3(10, 5, 30), m3d_v3(10, 5, 0), m3d_v3(0, 1, 0));
    near_v(m3d_transform_point(&v, m3d_v3(10, 5, 0)), 0, 0, -30);
    near_v(m3d_transform_point(&v, m3d_v3(10, 6, 30)), 0, 1, 0);
    /* Near and far planes to NDC -1 and +1; the top of the field of view to y = +1. */
    const double fovy = 0.9, n = 1.0, f = 100.0;
    const m3d_mat4 p = m3d_perspective(fovy, 2.0, n, f);
    double w;
    m3d_vec3 c = m3d_project(&p, m3d_v3(0, 0, -n), &w);
    CHECK_NEAR(c.z / w, -1.0, EPS);
    c = m3d_project(&p, m3d_v3(0, 0, -f), &w);
    CHECK_NEAR(c.z / w, 1.0, 1e-10);
    c = m3d_project(&p, m3d_v3(0, 10.0 * tan(0.5 * fovy), -10.0), &w);
    CHECK_NEAR(c.y / w, 1.0, EPS);
    c = m3d_project(&p, m3d_v3(20.0 * tan(0.5 * fovy), 0, -10.0), &w); /* aspect 2 */
    CHECK_NEAR(c.x / w, 1.0, EPS);
    float out[16];
    m3d_to_float(&p, out);
    CHECK_NEAR(out[11], -1.0, 0.0);
}

int main(void)
{
    RUN(rotations_turn_the_axes);
    RUN(products_compose_in_order);
    RUN(inverse_undoes);
    RUN(look_at_and_perspective);
    return TESTKIT_DONE();
}
