/* heli_mesh.c: the helicopter built procedurally in its body frame, as the file's look says.
 *
 * The S-58 (look.style "s58", the default): the fuselage is a loft of superellipse sections
 * through an S-58 profile (nose engine under clamshell doors, the cockpit perched above it, the
 * cabin under the rotor, a tapering tail cone, a swept tail pylon with the tail rotor on its left
 * and a one-sided stabilizer on its right). Profile stations are in metres for the S-58 (rotor
 * radius 8.534 m) and scale with the rotor radius; gear, hub, shaft tilt, stabilizer arm and area,
 * blade count and chord come from heli_params. Ground contact: the wheels' bottoms lie
 * main_gear_z + wheel radius below the c.g.
 * The light trainer (look.style "bubble", build_bubble below): a bubble cabin, an open engine bay
 * under the mast, a round tapering tail boom to the tail rotor on its left, fins and the
 * stabilizer at its end, the tail-rotor guard, and the skids on their cross tubes, all from the
 * look's and the skids' lengths; a two-bladed rotor without hinge offset on a teetering hub. */
#include "render/scene_geom.h"
#include "sim/model/units.h"

#include <math.h>

#define S58_ROTOR_RADIUS_M 8.534

typedef struct loft_section {
    double x, ybot, ytop, hw; /* station, bottom and top of the section, half width (m) */
} loft_section;

/* Stations from the nose back, S-58 metres in the body frame (c.g. at the origin). */
static const loft_section s58_sections[] = {
    /* The blunt engine nose behind its clamshell doors. */
    {4.62, -0.70, 0.25, 0.40},  {4.52, -0.92, 0.52, 0.68},  {4.30, -1.04, 0.70, 0.80},
    {3.90, -1.10, 0.80, 0.86},  {3.60, -1.12, 0.84, 0.87},  {3.00, -1.15, 0.95, 0.88},
    {2.40, -1.15, 1.42, 0.90},  {1.80, -1.15, 1.60, 0.92},  {0.80, -1.15, 1.66, 0.95},
    {-0.30, -1.15, 1.64, 0.95}, {-1.70, -1.14, 1.58, 0.95}, {-2.60, -1.10, 1.48, 0.92},
    {-3.80, -0.60, 1.26, 0.70}, {-5.00, 0.00, 1.06, 0.46},  {-6.50, 0.30, 0.96, 0.31},
    {-8.20, 0.50, 0.95, 0.22},  {-8.75, 0.56, 0.98, 0.20},
};
#define S58_NSECT ((int)(sizeof s58_sections / sizeof s58_sections[0]))
#define LOFT_RING 28

static const mesh_rgba col_body = {0.80f, 0.80f, 0.76f, 1.0f};
static const mesh_rgba col_accent = {0.90f, 0.36f, 0.10f, 1.0f};
static const mesh_rgba col_belly = {0.32f, 0.33f, 0.34f, 1.0f};
static const mesh_rgba col_glass = {0.12f, 0.17f, 0.24f, 1.0f};
static const mesh_rgba col_metal = {0.45f, 0.46f, 0.48f, 1.0f};
static const mesh_rgba col_tyre = {0.08f, 0.08f, 0.08f, 1.0f};
static const mesh_rgba col_blade = {0.16f, 0.16f, 0.18f, 1.0f};
static const mesh_rgba col_tip = {0.95f, 0.80f, 0.10f, 1.0f};

/* Signed power for the superellipse. */
static double spow(double v, double e)
{
    return v < 0.0 ? -pow(-v, e) : pow(v, e);
}

/* Section value at station x, linearly interpolated (k: scale). */
static loft_section loft_at(double x, double k)
{
    const loft_section *s = s58_sections;
    double xs = x / k;
    if (xs >= s[0].x) return (loft_section){x, s[0].ybot * k, s[0].ytop * k, s[0].hw * k};
    for (int i = 1; i < S58_NSECT; i++) {
        if (xs >= s[i].x) {
            double t = (xs - s[i].x) / (s[i - 1].x - s[i].x);
            return (loft_section){x, k * (s[i].ybot + t * (s[i - 1].ybot - s[i].ybot)),
                                  k * (s[i].ytop + t * (s[i - 1].ytop - s[i].ytop)),
                                  k * (s[i].hw + t * (s[i - 1].hw - s[i].hw))};
        }
    }
    const loft_section *l = &s[S58_NSECT - 1];
    return (loft_section){x, l->ybot * k, l->ytop * k, l->hw * k};
}

static m3d_vec3 loft_point(const loft_section *s, int j, double k)
{
    const double e = 0.8; /* 2/n with n = 2.5: a little boxy, as the S-58's fuselage */
    double th = 2.0 * UNITS_PI * j / LOFT_RING;
    double yc = 0.5 * (s->ybot + s->ytop), ry = 0.5 * (s->ytop - s->ybot);
    return m3d_v3(s->x * k, yc * k + ry * k * spow(cos(th), e), s->hw * k * spow(sin(th), e));
}

/* Livery by the position of a quad's centre relative to its section. */
static mesh_rgba loft_color(m3d_vec3 c, double k)
{
    loft_section s = loft_at(c.x, k);
    double yc = 0.5 * (s.ybot + s.ytop), ry = 0.5 * (s.ytop - s.ybot);
    double yr = (c.y - yc) / ry, x = c.x / k;
    if (x > 1.75 && x < 3.05 && yr > 0.30) return col_glass; /* cockpit glazing */
    if (x > -1.70 && x < -0.30 && c.z > 0.0 && yr > 0.05 && yr < 0.60)
        return col_glass; /* cabin door window */
    if (yr < -0.62 && x > -4.0) return col_belly;
    if (x > 3.9 || x < -6.4) return col_accent;
    return col_body;
}

static void build_fuselage(mesh *m, double k)
{
    m3d_vec3 p[S58_NSECT][LOFT_RING], n[S58_NSECT][LOFT_RING];
    for (int i = 0; i < S58_NSECT; i++)
        for (int j = 0; j < LOFT_RING; j++) p[i][j] = loft_point(&s58_sections[i], j, k);
    for (int i = 0; i < S58_NSECT; i++) {
        int i0 = i > 0 ? i - 1 : i, i1 = i < S58_NSECT - 1 ? i + 1 : i;
        for (int j = 0; j < LOFT_RING; j++) {
            m3d_vec3 ti = m3d_sub(p[i1][j], p[i0][j]);
            m3d_vec3 tj = m3d_sub(p[i][(j + 1) % LOFT_RING], p[i][(j + LOFT_RING - 1) % LOFT_RING]);
            m3d_vec3 nn = m3d_normalize(m3d_cross(tj, ti));
            const loft_section *s = &s58_sections[i];
            m3d_vec3 radial = m3d_sub(p[i][j], m3d_v3(s->x * k, 0.5 * (s->ybot + s->ytop) * k, 0));
            if (m3d_dot(nn, radial) < 0.0) nn = m3d_scale(nn, -1.0);
            n[i][j] = nn;
        }
    }
    for (int i = 0; i + 1 < S58_NSECT; i++)
        for (int j = 0; j < LOFT_RING; j++) {
            int j1 = (j + 1) % LOFT_RING;
            m3d_vec3 c = m3d_scale(
                m3d_add(m3d_add(p[i][j], p[i][j1]), m3d_add(p[i + 1][j], p[i + 1][j1])), 0.25);
            m->color = loft_color(c, k);
            mesh_tri_n(m, p[i][j], p[i + 1][j], p[i + 1][j1], n[i][j], n[i + 1][j], n[i + 1][j1]);
            mesh_tri_n(m, p[i][j], p[i + 1][j1], p[i][j1], n[i][j], n[i + 1][j1], n[i][j1]);
        }
    /* Caps: the blunt nose and the tail cone's end. */
    for (int e = 0; e < 2; e++) {
        int i = e ? S58_NSECT - 1 : 0;
        const loft_section *s = &s58_sections[i];
        m3d_vec3 ax = m3d_v3(e ? -1.0 : 1.0, 0, 0);
        m3d_vec3 tip = m3d_v3((s->x + (e ? -0.02 : 0.06)) * k, 0.5 * (s->ybot + s->ytop) * k, 0);
        m->color = col_accent;
        for (int j = 0; j < LOFT_RING; j++) {
            int j1 = (j + 1) % LOFT_RING;
            m3d_vec3 na = m3d_normalize(m3d_add(n[i][j], ax)),
                     nb = m3d_normalize(m3d_add(n[i][j1], ax));
            mesh_tri_n(m, tip, p[i][j], p[i][j1], ax, na, nb);
        }
    }
}

/* The blades in the rotor frame (blade 1 along -x, coned up by cone), dark from r0 to tip and
 * yellow beyond, and the faint translucent tip-path disc through the tips. */
static void build_blades(mesh *rotor, mesh *disc, const heli_params *hp, double cone, double r0,
                         double tip, double thick)
{
    const double R = hp->rotor_radius_m, chord = hp->blade_chord_m;
    for (int b = 0; b < hp->blade_count; b++) {
        double a = 2.0 * UNITS_PI * b / hp->blade_count;
        m3d_vec3 d = m3d_v3(-cos(a), 0.0, sin(a));
        m3d_vec3 dir = m3d_add(m3d_scale(d, cos(cone)), m3d_v3(0, sin(cone), 0));
        m3d_vec3 side = m3d_cross(m3d_v3(0, 1, 0), d);
        rotor->color = col_blade;
        mesh_beam(rotor, m3d_scale(dir, r0), m3d_scale(dir, tip), side, chord, thick);
        rotor->color = col_tip;
        mesh_beam(rotor, m3d_scale(dir, tip), m3d_scale(dir, R), side, chord, thick);
    }
    disc->color = (mesh_rgba){0.55f, 0.56f, 0.60f, 0.16f};
    const double yd = R * sin(cone);
    const int nd = 48;
    for (int i = 0; i < nd; i++) {
        double a0 = 2.0 * UNITS_PI * i / nd, a1 = 2.0 * UNITS_PI * (i + 1) / nd;
        m3d_vec3 up = m3d_v3(0, 1, 0);
        mesh_tri_n(disc, m3d_v3(0, yd, 0), m3d_v3(R * cos(a0), yd, R * sin(a0)),
                   m3d_v3(R * cos(a1), yd, R * sin(a1)), up, up, up);
    }
}

static int build_bubble(const heli_params *hp, mesh *body, mesh *rotor, mesh *tail, mesh *disc,
                        render_heli_geom *g);

int render_heli_build(const heli_params *hp, mesh *body, mesh *rotor, mesh *tail, mesh *disc,
                      render_heli_geom *g)
{
    if (hp->look.style == HELI_LOOK_BUBBLE) return build_bubble(hp, body, rotor, tail, disc, g);
    const double R = hp->rotor_radius_m, k = R / S58_ROTOR_RADIUS_M;
    g->rotor_radius_m = R;
    g->tail_radius_m = 0.17 * R; /* S-58: 9.5 ft tail rotor diameter for 56 ft main */
    g->shaft_tilt_rad = hp->shaft_tilt_rad;
    g->hub = m3d_v3(-hp->hub_aft_of_cg_m, hp->hub_above_cg_m, 0.0);
    g->tail_hub = m3d_v3(g->hub.x - (R + g->tail_radius_m + 0.3 * k), 0.92 * g->hub.y, -0.34 * k);
    g->pilot_eye = m3d_v3(2.25 * k, 1.05 * k, 0.42 * k);

    build_fuselage(body, k);

    /* Tail pylon, swept back up to the tail rotor hub. */
    const double y0 = 0.78 * k, y1 = g->tail_hub.y + 0.55 * k;
    const double xa0 = -8.80 * k, xb0 = -7.30 * k;
    const double xa1 = g->tail_hub.x - 0.45 * k, xb1 = g->tail_hub.x + 0.40 * k;
    const double t0 = 0.17 * k, t1 = 0.11 * k;
    const m3d_vec3 pylon[8] = {
        m3d_v3(xa0, y0, -t0), m3d_v3(xb0, y0, -t0), m3d_v3(xb0, y0, t0), m3d_v3(xa0, y0, t0),
        m3d_v3(xa1, y1, -t1), m3d_v3(xb1, y1, -t1), m3d_v3(xb1, y1, t1), m3d_v3(xa1, y1, t1),
    };
    body->color = col_accent;
    mesh_hexa(body, pylon);
    /* Gearbox fairing at the top of the pylon. */
    body->color = col_body;
    mesh_cylinder(body, m3d_v3(g->tail_hub.x, g->tail_hub.y, 0.10 * k),
                  m3d_v3(g->tail_hub.x, g->tail_hub.y, g->tail_hub.z + 0.05 * k), 0.22 * k, 12);

    /* Stabilizer on the pylon's right, at its arm behind the c.g. */
    if (hp->stab_area_m2 > 0.0) {
        double span = sqrt(3.2 * hp->stab_area_m2), chord = hp->stab_area_m2 / span;
        double xs = -hp->stab_aft_of_cg_m, ys = y0 + 0.40 * (y1 - y0), th = 0.05 * k;
        const m3d_vec3 st[8] = {
            m3d_v3(xs - 0.5 * chord, ys - th, 0.05),  m3d_v3(xs + 0.5 * chord, ys - th, 0.05),
            m3d_v3(xs + 0.5 * chord, ys + th, 0.05),  m3d_v3(xs - 0.5 * chord, ys + th, 0.05),
            m3d_v3(xs - 0.4 * chord, ys - th, span),  m3d_v3(xs + 0.35 * chord, ys - th, span),
            m3d_v3(xs + 0.35 * chord, ys + th, span), m3d_v3(xs - 0.4 * chord, ys + th, span),
        };
        body->color = col_body;
        mesh_hexa(body, st);
    }

    /* Main gear: a wheel each side at the parameters' axle, oleo and drag struts. */
    const double gx = hp->main_gear_x_m, gy = -hp->main_gear_z_m,
                 half = 0.5 * hp->main_gear_track_m;
    for (int side = -1; side <= 1; side += 2) {
        m3d_vec3 axle = m3d_v3(gx, gy, side * half);
        body->color = col_tyre;
        mesh_cylinder(body, m3d_add(axle, m3d_v3(0, 0, -0.14 * k)),
                      m3d_add(axle, m3d_v3(0, 0, 0.14 * k)), hp->main_wheel_radius_m, 16);
        body->color = col_metal;
        loft_section s = loft_at(gx, k);
        m3d_vec3 top = m3d_v3(gx + 0.1 * k, s.ybot + 0.35 * k, side * 0.92 * s.hw);
        mesh_beam(body, top, axle, m3d_v3(1, 0, 0), 0.16 * k, 0.16 * k);
        m3d_vec3 drag = m3d_v3(gx - 1.3 * k, s.ybot + 0.10 * k, side * 0.85 * s.hw);
        mesh_beam(body, drag, axle, m3d_v3(0, 1, 0), 0.10 * k, 0.10 * k);
    }
    /* Tail wheel under the tail cone. */
    {
        m3d_vec3 axle = m3d_v3(hp->tail_gear_x_m, -hp->tail_gear_z_m, 0.0);
        loft_section s = loft_at(hp->tail_gear_x_m, k);
        body->color = col_tyre;
        mesh_cylinder(body, m3d_add(axle, m3d_v3(0, 0, -0.08 * k)),
                      m3d_add(axle, m3d_v3(0, 0, 0.08 * k)), hp->tail_wheel_radius_m, 12);
        body->color = col_metal;
        mesh_beam(body, m3d_v3(axle.x + 0.35 * k, s.ybot + 0.15 * k, 0.0), axle, m3d_v3(0, 0, 1),
                  0.22 * k, 0.10 * k);
    }
    /* Mast along the tilted shaft, from the fuselage roof to the hub. */
    {
        m3d_vec3 axis = m3d_v3(sin(hp->shaft_tilt_rad), cos(hp->shaft_tilt_rad), 0.0);
        loft_section s = loft_at(g->hub.x, k);
        double len = g->hub.y - (s.ytop - 0.1 * k);
        body->color = col_metal;
        mesh_cylinder(body, m3d_sub(g->hub, m3d_scale(axis, len)), g->hub, 0.17 * k, 12);
        body->color = col_body;
        mesh_cone(body, m3d_v3(g->hub.x, s.ytop - 0.15 * k, 0.0),
                  m3d_sub(g->hub, m3d_scale(axis, 0.35 * len)), 0.75 * k, 16);
    }

    /* Main rotor, rotor frame: hub and blades coned up by 3 degrees. */
    rotor->color = col_metal;
    mesh_cylinder(rotor, m3d_v3(0, -0.15 * k, 0), m3d_v3(0, 0.20 * k, 0), 0.42 * k, 16);
    const double cone = units_rad(3.0), r0 = 0.35 * k, tip = fmax(R - 0.55 * k, r0);
    build_blades(rotor, disc, hp, cone, r0, tip, fmax(0.12 * hp->blade_chord_m, 0.05));

    /* Tail rotor: four blades in the x-y plane, axis +z. */
    const double rt = g->tail_radius_m;
    tail->color = col_metal;
    mesh_cylinder(tail, m3d_v3(0, 0, -0.12 * k), m3d_v3(0, 0, 0.12 * k), 0.12 * k, 10);
    for (int b = 0; b < 4; b++) {
        double a = 0.5 * UNITS_PI * b;
        m3d_vec3 d = m3d_v3(cos(a), sin(a), 0.0), side = m3d_v3(-sin(a), cos(a), 0.0);
        tail->color = col_blade;
        mesh_beam(tail, m3d_scale(d, 0.10 * k), m3d_scale(d, 0.75 * rt), side, 0.17 * k, 0.03 * k);
        tail->color = (b % 2) ? col_tip : col_accent;
        mesh_beam(tail, m3d_scale(d, 0.75 * rt), m3d_scale(d, rt), side, 0.17 * k, 0.03 * k);
    }

    /* Bounding box, body frame. */
    double xmin = fmin(g->tail_hub.x - rt, g->hub.x - R), xmax = fmax(4.7 * k, g->hub.x + R);
    double ymin = fmin(-hp->main_gear_z_m - hp->main_wheel_radius_m,
                       -hp->tail_gear_z_m - hp->tail_wheel_radius_m);
    double ymax = fmax(g->hub.y + 0.4 * k, g->tail_hub.y + rt);
    double zmax = fmax(R, half + 0.2);
    g->extent_m[0][0] = xmin;
    g->extent_m[1][0] = xmax;
    g->extent_m[0][1] = ymin;
    g->extent_m[1][1] = ymax;
    g->extent_m[0][2] = -zmax;
    g->extent_m[1][2] = zmax;

    return (body->failed || rotor->failed || tail->failed || disc->failed) ? -1 : 0;
}

/* ---- The light trainer (look.style "bubble") ---- */

static const mesh_rgba col_r22 = {0.70f, 0.08f, 0.07f, 1.0f};
static const mesh_rgba col_white = {0.92f, 0.92f, 0.90f, 1.0f};
static const mesh_rgba col_frame = {0.22f, 0.22f, 0.24f, 1.0f};
static const mesh_rgba col_skid = {0.62f, 0.63f, 0.65f, 1.0f};

/* A closed frustum from a (radius ra) to b (radius rb), n sides. */
static void frustum(mesh *m, m3d_vec3 a, m3d_vec3 b, double ra, double rb, int n)
{
    const m3d_vec3 ax = m3d_normalize(m3d_sub(b, a));
    const m3d_vec3 ref = fabs(ax.y) < 0.9 ? m3d_v3(0, 1, 0) : m3d_v3(1, 0, 0);
    const m3d_vec3 e1 = m3d_normalize(m3d_cross(ax, ref)), e2 = m3d_cross(ax, e1);
    const m3d_vec3 ab = m3d_sub(b, a);
    const double slope = (ra - rb) / sqrt(m3d_dot(ab, ab));
    for (int i = 0; i < n; i++) {
        const double a0 = 2.0 * UNITS_PI * i / n, a1 = 2.0 * UNITS_PI * (i + 1) / n;
        const m3d_vec3 r0 = m3d_add(m3d_scale(e1, cos(a0)), m3d_scale(e2, sin(a0)));
        const m3d_vec3 r1 = m3d_add(m3d_scale(e1, cos(a1)), m3d_scale(e2, sin(a1)));
        const m3d_vec3 n0 = m3d_normalize(m3d_add(r0, m3d_scale(ax, slope)));
        const m3d_vec3 n1 = m3d_normalize(m3d_add(r1, m3d_scale(ax, slope)));
        const m3d_vec3 pa0 = m3d_add(a, m3d_scale(r0, ra)), pa1 = m3d_add(a, m3d_scale(r1, ra));
        const m3d_vec3 pb0 = m3d_add(b, m3d_scale(r0, rb)), pb1 = m3d_add(b, m3d_scale(r1, rb));
        mesh_tri_n(m, pa0, pb0, pb1, n0, n0, n1);
        mesh_tri_n(m, pa0, pb1, pa1, n0, n1, n1);
        const m3d_vec3 back = m3d_scale(ax, -1.0);
        mesh_tri_n(m, a, pa1, pa0, back, back, back);
        mesh_tri_n(m, b, pb0, pb1, ax, ax, ax);
    }
}

#define BUBBLE_SECTIONS 14

/* The bubble's section at fraction t of its length from the nose: an ellipsoidal nose over its
 * front 60 %, a slightly narrowing back; the nose sits low, the roof rises to the back. */
static loft_section bubble_at(const heli_look *l, double t)
{
    const double nose = 0.6, u = fmin(t / nose, 1.0);
    const double f =
        sqrt(fmax(1.0 - (1.0 - u) * (1.0 - u), 0.0)) * (1.0 - 0.08 * fmax(t - nose, 0.0));
    const double ybot = -l->cabin_floor_z_m, h = l->cabin_height_m;
    const double yc = ybot + h * (0.40 + 0.10 * t);
    return (loft_section){l->cabin_front_x_m - t * l->cabin_length_m, yc - 0.5 * h * f * 0.95,
                          yc + 0.5 * h * f, 0.5 * l->cabin_width_m * fmax(f, 0.02)};
}

static void build_cabin(mesh *m, const heli_look *l)
{
    m3d_vec3 p[BUBBLE_SECTIONS][LOFT_RING], n[BUBBLE_SECTIONS][LOFT_RING];
    loft_section sec[BUBBLE_SECTIONS];
    const double e = 0.9; /* nearly elliptic: a blown canopy */
    for (int i = 0; i < BUBBLE_SECTIONS; i++) {
        const double t = (double)i / (BUBBLE_SECTIONS - 1);
        /* Closer sections at the round nose. */
        sec[i] = bubble_at(l, 0.01 + 0.99 * 0.5 * (1.0 - cos(UNITS_PI * t)));
        const double yc = 0.5 * (sec[i].ybot + sec[i].ytop), ry = 0.5 * (sec[i].ytop - sec[i].ybot);
        for (int j = 0; j < LOFT_RING; j++) {
            const double th = 2.0 * UNITS_PI * j / LOFT_RING;
            p[i][j] = m3d_v3(sec[i].x, yc + ry * spow(cos(th), e), sec[i].hw * spow(sin(th), e));
        }
    }
    for (int i = 0; i < BUBBLE_SECTIONS; i++) {
        const int i0 = i > 0 ? i - 1 : i, i1 = i < BUBBLE_SECTIONS - 1 ? i + 1 : i;
        const double yc = 0.5 * (sec[i].ybot + sec[i].ytop);
        for (int j = 0; j < LOFT_RING; j++) {
            m3d_vec3 ti = m3d_sub(p[i1][j], p[i0][j]);
            m3d_vec3 tj = m3d_sub(p[i][(j + 1) % LOFT_RING], p[i][(j + LOFT_RING - 1) % LOFT_RING]);
            m3d_vec3 nn = m3d_normalize(m3d_cross(tj, ti));
            if (m3d_dot(nn, m3d_sub(p[i][j], m3d_v3(sec[i].x, yc, 0))) < 0.0)
                nn = m3d_scale(nn, -1.0);
            n[i][j] = nn;
        }
    }
    for (int i = 0; i + 1 < BUBBLE_SECTIONS; i++)
        for (int j = 0; j < LOFT_RING; j++) {
            const int j1 = (j + 1) % LOFT_RING;
            const m3d_vec3 c = m3d_scale(
                m3d_add(m3d_add(p[i][j], p[i][j1]), m3d_add(p[i + 1][j], p[i + 1][j1])), 0.25);
            const double yc = 0.5 * (sec[i].ybot + sec[i].ytop),
                         ry = 0.5 * (sec[i].ytop - sec[i].ybot);
            const double yr = (c.y - yc) / ry, t = (l->cabin_front_x_m - c.x) / l->cabin_length_m;
            /* Glass over the front and the top, the painted shell below and behind. */
            m->color = (yr > -0.25 - 0.5 * (0.6 - t) && t < 0.78) ? col_glass
                       : yr < -0.55                               ? col_white
                                                                  : col_r22;
            mesh_tri_n(m, p[i][j], p[i + 1][j], p[i + 1][j1], n[i][j], n[i + 1][j], n[i + 1][j1]);
            mesh_tri_n(m, p[i][j], p[i + 1][j1], p[i][j1], n[i][j], n[i + 1][j1], n[i][j1]);
        }
    /* The back bulkhead. */
    const int last = BUBBLE_SECTIONS - 1;
    const m3d_vec3 back = m3d_v3(-1, 0, 0);
    const m3d_vec3 mid = m3d_v3(sec[last].x, 0.5 * (sec[last].ybot + sec[last].ytop), 0);
    m->color = col_r22;
    for (int j = 0; j < LOFT_RING; j++)
        mesh_tri_n(m, mid, p[last][j], p[last][(j + 1) % LOFT_RING], back, back, back);
}

/* The skids: two tubes with upturned toes on two cross tubes from the belly. */
static void build_skids(mesh *m, const heli_params *hp, double belly_y)
{
    const heli_skids *k = &hp->skids;
    const double y = -k->z_m, r = k->tube_radius_m, half = 0.5 * k->track_m;
    const double len = k->front_x_m - k->rear_x_m;
    const double cross[2] = {k->front_x_m - 0.30 * len, k->rear_x_m + 0.07 * len};
    for (int side = -1; side <= 1; side += 2) {
        const double z = side * half;
        m->color = col_skid;
        mesh_cylinder(m, m3d_v3(k->rear_x_m - 0.10 * len, y, z), m3d_v3(k->front_x_m, y, z), r, 10);
        /* The toe curls up ahead of the straight part. */
        mesh_cylinder(m, m3d_v3(k->front_x_m, y, z),
                      m3d_v3(k->front_x_m + 0.12 * len, y + 0.12 * len, z), r, 10);
        m->color = col_frame;
        for (int c = 0; c < 2; c++) {
            const m3d_vec3 top = m3d_v3(cross[c], belly_y, side * 0.25 * half);
            const m3d_vec3 knee = m3d_v3(cross[c], y + 0.55 * (belly_y - y), side * 0.85 * half);
            mesh_cylinder(m, top, knee, 0.9 * r, 8);
            mesh_cylinder(m, knee, m3d_v3(cross[c], y, z), 0.9 * r, 8);
        }
    }
}

/* Wheels under a bubble (a helicopter file may draw it so): a wheel pair and a tail wheel. */
static void build_bubble_wheels(mesh *m, const heli_params *hp, double belly_y)
{
    const double half = 0.5 * hp->main_gear_track_m;
    for (int side = -1; side <= 1; side += 2) {
        const m3d_vec3 axle = m3d_v3(hp->main_gear_x_m, -hp->main_gear_z_m, side * half);
        m->color = col_tyre;
        mesh_cylinder(m, m3d_add(axle, m3d_v3(0, 0, -0.05)), m3d_add(axle, m3d_v3(0, 0, 0.05)),
                      hp->main_wheel_radius_m, 14);
        m->color = col_frame;
        mesh_cylinder(m, m3d_v3(hp->main_gear_x_m, belly_y, side * 0.2 * half), axle, 0.03, 8);
    }
    const m3d_vec3 axle = m3d_v3(hp->tail_gear_x_m, -hp->tail_gear_z_m, 0.0);
    m->color = col_tyre;
    mesh_cylinder(m, m3d_add(axle, m3d_v3(0, 0, -0.04)), m3d_add(axle, m3d_v3(0, 0, 0.04)),
                  hp->tail_wheel_radius_m, 12);
}

static int build_bubble(const heli_params *hp, mesh *body, mesh *rotor, mesh *tail, mesh *disc,
                        render_heli_geom *g)
{
    const heli_look *l = &hp->look;
    const double R = hp->rotor_radius_m;
    const double back = l->cabin_front_x_m - l->cabin_length_m;
    const double belly = -l->cabin_floor_z_m;
    const double rb = l->tail_boom_radius_m;
    g->rotor_radius_m = R;
    g->tail_radius_m = l->tail_rotor_radius_m;
    g->shaft_tilt_rad = hp->shaft_tilt_rad;
    g->hub = m3d_v3(-hp->hub_aft_of_cg_m, hp->hub_above_cg_m, 0.0);
    g->tail_hub = m3d_v3(l->tail_rotor_x_m, -l->tail_rotor_z_m, -(0.5 * rb + 0.12));
    /* The right seat (a light trainer's solo seat), eyes at three quarters of the height. */
    g->pilot_eye = m3d_v3(l->cabin_front_x_m - 0.40 * l->cabin_length_m,
                          belly + 0.78 * l->cabin_height_m, 0.24 * l->cabin_width_m);

    build_cabin(body, l);

    /* The engine bay behind the cabin under the mast: an open frame with the engine in it. */
    const double bay_len = 0.45 * l->cabin_length_m, bay_top = belly + 0.85 * l->cabin_height_m;
    const double bay_w = 0.40 * l->cabin_width_m;
    body->color = col_frame;
    mesh_box(body, m3d_v3(back - bay_len, belly + 0.15 * l->cabin_height_m, -bay_w),
             m3d_v3(back + 0.05, belly + 0.55 * l->cabin_height_m, bay_w));
    body->color = col_r22;
    mesh_box(body, m3d_v3(back - 0.8 * bay_len, belly + 0.55 * l->cabin_height_m, -0.8 * bay_w),
             m3d_v3(back + 0.05, bay_top, 0.8 * bay_w));
    /* The mast along the tilted shaft from the bay's top, in its fairing. */
    {
        const m3d_vec3 axis = m3d_v3(sin(hp->shaft_tilt_rad), cos(hp->shaft_tilt_rad), 0.0);
        const double len = g->hub.y - bay_top;
        body->color = col_metal;
        mesh_cylinder(body, m3d_sub(g->hub, m3d_scale(axis, len + 0.05)), g->hub, 0.06, 10);
        body->color = col_r22;
        frustum(body, m3d_v3(g->hub.x, bay_top - 0.02, 0.0),
                m3d_sub(g->hub, m3d_scale(axis, 0.45 * len)), 0.28 * l->cabin_width_m, 0.08, 14);
    }

    /* The tail boom from the bay's back to the tail rotor, tapering to half. */
    const m3d_vec3 boom0 = m3d_v3(back - 0.7 * bay_len, belly + 0.62 * l->cabin_height_m, 0.0);
    const m3d_vec3 boom1 = m3d_v3(l->tail_rotor_x_m - 0.05, g->tail_hub.y, 0.0);
    body->color = col_r22;
    frustum(body, boom0, boom1, rb, 0.5 * rb, 14);
    /* Fins above and below the boom's end, the stabilizer across it, the tail rotor's gearbox. */
    const double xe = l->tail_rotor_x_m, ye = g->tail_hub.y, fin = 2.2 * l->tail_rotor_radius_m;
    const double t = 0.02;
    const m3d_vec3 upper[8] = {
        m3d_v3(xe + 0.35 * fin, ye, -t),
        m3d_v3(xe - 0.10 * fin, ye, -t),
        m3d_v3(xe - 0.10 * fin, ye, t),
        m3d_v3(xe + 0.35 * fin, ye, t),
        m3d_v3(xe - 0.05 * fin, ye + 0.55 * fin, -t),
        m3d_v3(xe - 0.30 * fin, ye + 0.55 * fin, -t),
        m3d_v3(xe - 0.30 * fin, ye + 0.55 * fin, t),
        m3d_v3(xe - 0.05 * fin, ye + 0.55 * fin, t),
    };
    body->color = col_white;
    mesh_hexa(body, upper);
    /* The lower fin down to the guard: the stinger that strikes first. */
    const double gx = hp->gear_kind == HELI_GEAR_SKIDS ? hp->skids.guard_x_m : xe - 0.1;
    const double gy = hp->gear_kind == HELI_GEAR_SKIDS ? -hp->skids.guard_z_m : ye - 0.4 * fin;
    const m3d_vec3 lower[8] = {
        m3d_v3(xe + 0.30 * fin, ye, -t),        m3d_v3(xe - 0.05 * fin, ye, -t),
        m3d_v3(xe - 0.05 * fin, ye, t),         m3d_v3(xe + 0.30 * fin, ye, t),
        m3d_v3(gx + 0.10 * fin, gy + 0.08, -t), m3d_v3(gx - 0.02, gy + 0.08, -t),
        m3d_v3(gx - 0.02, gy + 0.08, t),        m3d_v3(gx + 0.10 * fin, gy + 0.08, t),
    };
    body->color = col_white;
    mesh_hexa(body, lower);
    body->color = col_skid;
    mesh_cylinder(body, m3d_v3(gx + 0.25 * fin, gy + 0.10, 0.0), m3d_v3(gx, gy + 0.02, 0.0), 0.02,
                  8);
    if (hp->stab_area_m2 > 0.0) {
        const double span = sqrt(4.0 * hp->stab_area_m2), chord = hp->stab_area_m2 / span;
        const double xs = -hp->stab_aft_of_cg_m, ys = ye - 0.05, th = 0.02;
        body->color = col_white;
        mesh_box(body, m3d_v3(xs - 0.5 * chord, ys - th, -0.5 * span),
                 m3d_v3(xs + 0.5 * chord, ys + th, 0.5 * span));
    }
    body->color = col_metal;
    mesh_cylinder(body, m3d_v3(g->tail_hub.x, g->tail_hub.y, 0.0), g->tail_hub, 0.05, 10);

    if (hp->gear_kind == HELI_GEAR_SKIDS)
        build_skids(body, hp, belly + 0.05);
    else
        build_bubble_wheels(body, hp, belly + 0.05);

    /* Main rotor, rotor frame. Two blades without hinge offset: a teetering hub, the yoke across
     * the mast with its teeter bolt and the blades in one line, coned 1.5 deg; otherwise a hub
     * with its blades coned 3 deg. */
    const bool teeter = hp->blade_count == 2 && hp->hinge_offset_ratio == 0.0;
    const double cone = units_rad(teeter ? 1.5 : 3.0), r0 = 0.08 * R;
    const double tip = fmax(R - 0.06 * R, r0);
    const double chord = hp->blade_chord_m;
    rotor->color = col_metal;
    if (teeter) {
        mesh_beam(rotor, m3d_v3(-r0, 0, 0), m3d_v3(r0, 0, 0), m3d_v3(0, 0, 1), 0.6 * chord,
                  0.5 * chord);
        mesh_cylinder(rotor, m3d_v3(0, 0, -0.4 * chord), m3d_v3(0, 0, 0.4 * chord), 0.25 * chord,
                      10);
        mesh_cylinder(rotor, m3d_v3(0, -0.5 * chord, 0), m3d_v3(0, 0.3 * chord, 0), 0.3 * chord,
                      10);
    } else {
        mesh_cylinder(rotor, m3d_v3(0, -0.04 * R, 0), m3d_v3(0, 0.05 * R, 0), 0.05 * R, 14);
    }
    build_blades(rotor, disc, hp, cone, r0, tip, fmax(0.12 * chord, 0.02));

    /* Tail rotor: the sound's blade count, in the x-y plane, axis +z. */
    const double rt = g->tail_radius_m;
    const int nt = hp->sound.tail_rotor_blade_count;
    tail->color = col_metal;
    mesh_cylinder(tail, m3d_v3(0, 0, -0.04), m3d_v3(0, 0, 0.04), 0.05, 10);
    for (int b = 0; b < nt; b++) {
        const double a = 2.0 * UNITS_PI * b / nt;
        const m3d_vec3 d = m3d_v3(cos(a), sin(a), 0.0), side = m3d_v3(-sin(a), cos(a), 0.0);
        tail->color = col_blade;
        mesh_beam(tail, m3d_scale(d, 0.08 * rt), m3d_scale(d, 0.80 * rt), side, 0.19 * rt, 0.02);
        tail->color = (b % 2) ? col_tip : col_white;
        mesh_beam(tail, m3d_scale(d, 0.80 * rt), m3d_scale(d, rt), side, 0.19 * rt, 0.02);
    }

    /* Bounding box, body frame. */
    heli_contact c[HELI_CONTACTS_MAX];
    heli_gear_contacts(hp, c);
    double ymin = -fmax(c[HELI_CONTACT_MAIN].z_m + c[HELI_CONTACT_MAIN].radius_m,
                        c[HELI_CONTACT_TAIL].z_m + c[HELI_CONTACT_TAIL].radius_m);
    double xmin = fmin(g->tail_hub.x - rt, g->hub.x - R);
    double xmax = fmax(l->cabin_front_x_m, g->hub.x + R);
    double ymax = fmax(g->hub.y + 0.3, g->tail_hub.y + fmax(rt, 0.55 * fin));
    double zmax = fmax(R, 0.5 * fmax(l->cabin_width_m, hp->skids.track_m) + 0.1);
    g->extent_m[0][0] = xmin;
    g->extent_m[1][0] = xmax;
    g->extent_m[0][1] = ymin;
    g->extent_m[1][1] = ymax;
    g->extent_m[0][2] = -zmax;
    g->extent_m[1][2] = zmax;
    return (body->failed || rotor->failed || tail->failed || disc->failed) ? -1 : 0;
}
