/* test_replay: the replay's flight and frames in-process (app/replay/replay_flight.h): golden
 * images of a fixed frame of the default scenario with and without the ghost, the HUD's values
 * drawn from the very telemetry rows of the steps shown, identical frames from a second flight, the
 * ghost's placement, the warnings and the vortex-ring region shared with the plot module.
 *
 * The golden frame: scenarios/default.json, the flight-test pilot, side camera, 640x360, the
 * sample GOLDEN_T_S (18 s) after the failure. Its ghost is a stored optimal landing
 * (golden/ghost_default.csv), not a fresh solve, so that the goldens do not move while the
 * optimizer is being improved. Regenerate the ghost and the images after an intended change
 * with
 *   AUTOROT_REGEN_GOLDEN=1 ctest -R test_replay     (or run the binary with that variable)
 * (this solves the optimal landing once; AUTOROT_REGEN_GOLDEN=images keeps the stored ghost and
 * redraws the images only) and look at them before committing. On a mismatch
 * the actual frame is written to $AUTOROT_BINARY_DIR/tests/replay/out/.
 */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include <stdlib.h>
#include <sys/stat.h>

#include "app/replay/replay_flight.h"
#include "audio/flight.h"
#include "input/pilots.h"
#include "render/plot/figures.h"
#include "render/png_io.h"
#include "render/render.h"
#include "sim/model/units.h"
#include "sim/model/vortex_ring.h"
#include "sim/optimal/scenario_optimal.h"

/* The golden frame's time: 18 s after the failure, the flare, with the ghost above and ahead.
 * Earlier, in the glide (3 s after the failure, say), both helicopters are over 100 m up and a
 * few pixels long in the side camera, and the ghost changes 0.2 % of the pixels: the
 * tolerance below could not see it missing. At 18 s it changes more than 2 %. */
#define GOLDEN_T_S 18.0
/* Golden comparison as tests/render's: a pixel differs when a channel is off by more than
 * 8/255, and at most 1 % may differ. llvmpipe is deterministic on one machine (the second
 * flight below must give identical bytes); across machines its rounding moves channels by a
 * unit or two and glyph edges of the HUD by a pixel, well inside this. */
#define GOLDEN_CHANNEL_TOL 8
#define GOLDEN_FRACTION    0.01

static const char *env_or(const char *name, const char *fallback)
{
    const char *v = getenv(name);
    return v && v[0] ? v : fallback;
}

/* ---- The stored ghost ---------------------------------------------------------------------- */

static void ghost_path(char *out, size_t size)
{
    snprintf(out, size, "%s/tests/replay/golden/ghost_default.csv",
             env_or("AUTOROT_SOURCE_DIR", "."));
}

/* Writes the trajectory's samples exactly (17 digits). */
static int ghost_save(const trajectory *t, double hf)
{
    char path[1024];
    ghost_path(path, sizeof path);
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    fprintf(f, "# optimal landing of scenarios/default.json for test_replay's goldens\n");
    fprintf(f, "# height_at_failure_m %.17g quadratic_controls %d quad_start %d n %d\n", hf,
            t->quadratic_controls ? 1 : 0, t->quad_start, t->n);
    fprintf(f, "t_s,z_m,u_mps,w_mps,pitch_rad,q_rad_s,omega_rad_s,collective_rad,cyclic_rad,"
               "distance_m\n");
    for (int i = 0; i < t->n; i++) {
        fprintf(f, "%.17g", t->t_s[i]);
        for (int k = 0; k < TRAJ_NX; k++) fprintf(f, ",%.17g", t->x[i * TRAJ_NX + k]);
        fprintf(f, ",%.17g,%.17g,%.17g\n", t->u[2 * i], t->u[2 * i + 1], t->distance_m[i]);
    }
    return fclose(f);
}

static int ghost_load(trajectory *t, double *hf)
{
    char path[1024], line[1024];
    ghost_path(path, sizeof path);
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    int quad = 0, qs = 0, n = 0, ok = 1;
    ok = fgets(line, sizeof line, f) != NULL && fgets(line, sizeof line, f) != NULL &&
         sscanf(line, "# height_at_failure_m %lf quadratic_controls %d quad_start %d n %d", hf,
                &quad, &qs, &n) == 4 &&
         fgets(line, sizeof line, f) != NULL && n >= 2 && trajectory_alloc(t, n) == 0;
    for (int i = 0; ok && i < n; i++) {
        double *x = t->x + i * TRAJ_NX;
        ok = fscanf(f, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &t->t_s[i], &x[0], &x[1], &x[2],
                    &x[3], &x[4], &x[5], &t->u[2 * i], &t->u[2 * i + 1], &t->distance_m[i]) == 10;
    }
    fclose(f);
    if (!ok) return -1;
    t->dyn = MODEL_DYN_RIGID;
    t->quadratic_controls = quad != 0;
    t->quad_start = qs;
    return 0;
}

/* ---- The flight ---------------------------------------------------------------------------- */

typedef struct rows {
    int n, cap;
    telemetry_row *r;
} rows;

static void keep_row(void *ctx, const telemetry_row *row)
{
    rows *k = ctx;
    if (k->n == k->cap) {
        k->cap = k->cap ? 2 * k->cap : 32768;
        k->r = realloc(k->r, (size_t)k->cap * sizeof *k->r);
    }
    k->r[k->n++] = *row;
}

/* Flies sc with the flight-test pilot at 30 frames/s, every step's row into all (if given). */
static int fly(const scenario *sc, const trajectory *ghost, double hf, replay_flight *fl, rows *all)
{
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    pilot pl;
    char msg[512];
    if (pilot_flight_test_create(&pl, &sc->flight_test, &m, msg, sizeof msg)) return -1;
    replay_def d;
    replay_def_default(&d);
    d.session.sc = sc;
    d.session.pilot = &pl;
    d.fps = 30.0;
    d.ghost = ghost;
    d.ghost_height_at_failure_m = hf;
    d.session.telemetry_every = 1;
    d.session.on_row = all ? keep_row : NULL;
    d.session.row_ctx = all;
    const int rc = replay_fly(&d, fl, msg, sizeof msg);
    CHECK_MSG(rc == 0, "replay_fly: %s", msg);
    pilot_destroy(&pl);
    return rc;
}

static int sample_at(const replay_flight *fl, double t)
{
    int first = 0, count = 0;
    replay_frame_range(fl, t, t, &first, &count);
    CHECK_MSG(count == 1, "%d samples at %g s", count, t);
    return count == 1 ? first : -1;
}

/* ---- Pixels -------------------------------------------------------------------------------- */

static render_ctx *make_ctx(const heli_params *p, int w, int h, bool ghost)
{
    render_def d;
    render_def_default(&d);
    d.width_px = w;
    d.height_px = h;
    d.ghost = ghost;
    char err[512] = "";
    render_ctx *c = render_create(&d, p, err, sizeof err);
    CHECK_MSG(c != NULL, "render_create: %s", err);
    return c;
}

static const uint8_t *draw(render_ctx *c, const render_frame *f, int *stride)
{
    CHECK_MSG(render_draw(c, f) == 0, "render_draw: %s", render_error(c));
    const uint8_t *px = render_pixels(c, stride);
    CHECK(px != NULL);
    return px;
}

static double diff_fraction(const uint8_t *a, int sa, const uint8_t *b, int sb, int w, int h)
{
    long n = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const uint8_t *p = a + (size_t)y * sa + 4 * x, *q = b + (size_t)y * sb + 4 * x;
            for (int k = 0; k < 3; k++)
                if (abs(p[k] - q[k]) > GOLDEN_CHANNEL_TOL) {
                    n++;
                    break;
                }
        }
    return (double)n / ((double)w * h);
}

static void golden(const char *name, const uint8_t *px, int stride, int w, int h)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/tests/replay/golden/%s.png", env_or("AUTOROT_SOURCE_DIR", "."),
             name);
    if (getenv("AUTOROT_REGEN_GOLDEN")) {
        CHECK_MSG(render_png_write(path, px, w, h, stride, NULL, err, sizeof err) == 0, "%s", err);
        printf("     regenerated %s\n", path);
        return;
    }
    uint8_t *g = NULL;
    int gw = 0, gh = 0;
    const int rc = render_png_read(path, &g, &gw, &gh, err, sizeof err);
    CHECK_MSG(rc == 0, "%s (set AUTOROT_REGEN_GOLDEN=1 to create it)", err);
    if (rc != 0) return;
    CHECK(gw == w && gh == h);
    if (gw == w && gh == h) {
        const double frac = diff_fraction(px, stride, g, 4 * w, w, h);
        CHECK_MSG(frac <= GOLDEN_FRACTION, "%s: %.2f %% of pixels differ by more than %d/255", name,
                  100.0 * frac, GOLDEN_CHANNEL_TOL);
        if (frac > GOLDEN_FRACTION) {
            char dir[1024], out[1100];
            const char *sub[] = {"/tests", "/tests/replay", "/tests/replay/out"};
            for (int i = 0; i < 3; i++) {
                snprintf(dir, sizeof dir, "%s%s", env_or("AUTOROT_BINARY_DIR", "/tmp"), sub[i]);
                mkdir(dir, 0755);
            }
            snprintf(out, sizeof out, "%s/%s.png", dir, name);
            if (render_png_write(out, px, w, h, stride, NULL, err, sizeof err) == 0)
                fprintf(stderr, "     actual frame written to %s\n", out);
        }
    }
    free(g);
}

/* ---- Shared state -------------------------------------------------------------------------- */

static scenario sc;
static trajectory ghost;
static double ghost_hf;
static bool have_ghost;

static void setup(void)
{
    file_error fe;
    char buf[1200];
    CHECK_MSG(scenario_load("scenarios/default.json", &sc, &fe) == 0, "%s",
              file_error_format(&fe, buf, sizeof buf));
    const char *regen = getenv("AUTOROT_REGEN_GOLDEN");
    if (regen && strcmp(regen, "images") != 0) {
        scenario_optimal_def d;
        scenario_optimal_def_default(&d);
        scenario_optimal so;
        char msg[256];
        const ocp_status st = scenario_optimal_solve(&sc, &d, &so, msg, sizeof msg);
        CHECK_MSG(st == OCP_SUCCESS || st == OCP_ACCEPTABLE, "optimal landing: %s", msg);
        if (st == OCP_SUCCESS || st == OCP_ACCEPTABLE) {
            CHECK(ghost_save(&so.landing.traj, so.height_at_failure_m) == 0);
            printf("     regenerated the stored ghost\n");
        }
        scenario_optimal_free(&so);
    }
    have_ghost = ghost_load(&ghost, &ghost_hf) == 0;
    CHECK_MSG(have_ghost, "cannot read the stored ghost (set AUTOROT_REGEN_GOLDEN=1 to make it)");
}

/* ---- Tests --------------------------------------------------------------------------------- */

TEST(golden_side_with_and_without_ghost)
{
    if (!have_ghost) return;
    replay_flight fl;
    if (fly(&sc, &ghost, ghost_hf, &fl, NULL)) return;
    const int k = sample_at(&fl, GOLDEN_T_S);
    const int w = 640, h = 360;
    render_ctx *plain = make_ctx(&sc.heli, w, h, false), *with = make_ctx(&sc.heli, w, h, true);
    if (k >= 0 && plain && with) {
        render_frame f0, f1;
        const flight_view_opts v0 = {.ghost = false}, v1 = {.ghost = true};
        replay_frame(&fl, k, &v0, &f0);
        replay_frame(&fl, k, &v1, &f1);
        int s0 = 0, s1 = 0;
        const uint8_t *a = draw(plain, &f0, &s0), *b = draw(with, &f1, &s1);
        if (a && b) {
            golden("default_t18_side", a, s0, w, h);
            golden("default_t18_side_ghost", b, s1, w, h);
            /* The tolerance must tell these two apart, or the goldens could not see a ghost
             * (its body, trail, touchdown zone and the HUD's optimal marks). */
            const double frac = diff_fraction(a, s0, b, s1, w, h);
            CHECK_MSG(frac > 2.0 * GOLDEN_FRACTION, "the ghost changes only %.2f %%", 100.0 * frac);
        }
    }
    render_destroy(plain);
    render_destroy(with);
    replay_flight_free(&fl);
}

/* The sample a frame shows is the telemetry row of its step (every step's row kept), and the
 * HUD's strings are those numbers in the HUD's units. */
TEST(hud_values_are_the_telemetry)
{
    replay_flight fl;
    rows all = {0};
    if (fly(&sc, have_ghost ? &ghost : NULL, ghost_hf, &fl, &all)) return;
    CHECK(fl.n > 700 && fl.n < 900); /* 30 frames/s over the 27 s run */
    const heli_params *p = &sc.heli;
    int checked = 0;
    for (int k = 0; k < fl.n; k += 37) {
        const flight_sample *s = &fl.samples[k];
        /* Sample k shows step round(k / 30 / 0.001): the row of that step. */
        CHECK(s->step == (k == 0 ? 1 : lround(k / 30.0 / 0.001)));
        CHECK(s->step >= 1 && s->step <= all.n);
        if (s->step < 1 || s->step > all.n) continue;
        CHECK_MSG(memcmp(&s->row, &all.r[s->step - 1], sizeof s->row) == 0,
                  "sample %d: its row is not the telemetry of step %ld", k, s->step);
        render_frame f;
        const flight_view_opts v = {.ghost = true};
        replay_frame(&fl, k, &v, &f);
        render_hud_text t;
        render_hud_format(&f, &t);
        const telemetry_row *r = &all.r[s->step - 1];
        char e[64];
        snprintf(e, sizeof e, "%.0f %%", 100.0 * r->rotor_rad_s / p->rotor_speed_rad_s);
        CHECK_STR(t.rotor, e);
        snprintf(e, sizeof e, "%.0f kt", r->u_mps / (1852.0 / 3600.0));
        CHECK_STR(t.airspeed, e);
        snprintf(e, sizeof e, "%.0f ft", r->height_m / 0.3048);
        CHECK_STR(t.height, e);
        snprintf(e, sizeof e, "%.0f ft/min", 10.0 * round(r->w_mps * 60.0 / 0.3048 / 10.0) + 0.0);
        CHECK_STR(t.descent, e);
        snprintf(e, sizeof e, "%+.1f\xc2\xb0", r->pitch_rad * 180.0 / UNITS_PI);
        CHECK_STR(t.pitch, e);
        snprintf(e, sizeof e, "T%+.1f s", r->time_since_failure_s);
        CHECK_STR(t.time, e);
        CHECK_STR(t.engine, r->engine_failed != 0.0 ? "ENGINE OUT" : "ENGINE ON");
        snprintf(e, sizeof e, "%.0f %%",
                 100.0 * (r->collective_rad - p->collective_min_rad) /
                     (p->collective_max_rad - p->collective_min_rad));
        CHECK_STR(t.collective, e);
        /* The cyclic position: -1 full forward .. +1 full aft over the rigging. */
        CHECK_NEAR(f.hud.cyclic,
                   -1.0 + 2.0 * (r->cyclic_rad - p->cyclic_min_rad) /
                              (p->cyclic_max_rad - p->cyclic_min_rad),
                   1e-12);
        checked++;
    }
    CHECK(checked > 15);
    /* LOW ROTOR RPM is the low-rotor horn's warning (sim/model/low_rotor.h): audio_flight_update
     * fed the frames' rows in order, with the flight's touchdown record, sets the horn
     * (audio_params.low_rotor) at exactly the frames whose HUD shows it. The flight-test pilot's
     * flight has it on after the failure and in the final pull and off in powered flight, so the
     * comparison can fail either way; some of its frames lie above the optimizer's 75 % limit
     * (the warning is 95 %, off again at 97 %), which the HUD used to show instead. */
    audio_flight af;
    audio_flight_init(&af);
    int on = 0, off = 0, disagree = 0, above_limit = 0;
    for (int k = 0; k < fl.n; k++) {
        const telemetry_row *r = &fl.samples[k].row;
        audio_params ap;
        audio_flight_update(&af, r, p, &fl.summary.touchdown, &ap);
        render_frame f;
        const flight_view_opts v = {.ghost = true};
        replay_frame(&fl, k, &v, &f);
        disagree += f.hud.low_rotor_rpm != ap.low_rotor;
        on += ap.low_rotor;
        off += !ap.low_rotor;
        above_limit +=
            ap.low_rotor && r->rotor_rad_s / p->rotor_speed_rad_s >= p->rotor_speed_min_ratio;
    }
    printf("     LOW ROTOR RPM and the horn: %d frames on, %d off, %d disagree\n", on, off,
           disagree);
    CHECK(disagree == 0);
    CHECK(on > 30 && off > 30 && above_limit > 0);
    /* The verdict appears with the touchdown and stays. */
    const flight_sample *last = &fl.samples[fl.n - 1];
    CHECK(last->on_ground && last->verdict == RENDER_VERDICT_SAFE);
    CHECK(fl.samples[0].verdict == RENDER_VERDICT_NONE);
    free(all.r);
    replay_flight_free(&fl);
}

/* The ghost: with the helicopter before the failure, the optimal landing after it, landed at
 * its end. */
TEST(ghost_placement)
{
    if (!have_ghost) return;
    replay_flight fl;
    if (fly(&sc, &ghost, ghost_hf, &fl, NULL)) return;
    const double gear = world_gear_height_m(&sc.heli);
    int before = 0, after = 0, landed = 0;
    for (int k = 0; k < fl.n; k++) {
        const flight_sample *s = &fl.samples[k];
        const double t = s->row.time_since_failure_s;
        if (s->row.engine_failed == 0.0) {
            CHECK(memcmp(&s->ghost_pose, &s->pose, sizeof s->pose) == 0);
            before++;
        } else if (t > trajectory_end_time(&ghost) + 0.1) {
            /* Landed: on its wheels (c.g. at the gear height, within the optimizer's 1 cm
             * height tolerance), where it touched. */
            CHECK_NEAR(s->ghost_pose.height_m, gear, 0.01);
            CHECK_NEAR(s->ghost_pose.x_m, fl.ghost_touchdown_x_m, 1e-9);
            landed++;
        } else if (t > 0.1 && t < 1.0) {
            /* Within a second of the failure both have flown about the same way (the ghost
             * from the trimmed state: a few cm apart at 36 m/s). */
            CHECK_NEAR(s->ghost_pose.x_m, s->pose.x_m, 0.5);
            CHECK_NEAR(s->ghost_pose.height_m, s->pose.height_m, 0.5);
            after++;
        }
    }
    CHECK(before > 50 && after > 20 && landed > 30);
    replay_flight_free(&fl);
}

/* Rendering never changes the flight, and the same flight gives the same pixels. */
TEST(identical_frames_on_a_second_run)
{
    replay_flight a, b;
    if (fly(&sc, have_ghost ? &ghost : NULL, ghost_hf, &a, NULL)) return;
    if (fly(&sc, have_ghost ? &ghost : NULL, ghost_hf, &b, NULL)) {
        replay_flight_free(&a);
        return;
    }
    CHECK(a.n == b.n && a.summary.telemetry_hash == b.summary.telemetry_hash);
    const int w = 320, h = 180;
    render_ctx *c1 = make_ctx(&sc.heli, w, h, true), *c2 = make_ctx(&sc.heli, w, h, true);
    const int ks[] = {100, 400, 700};
    for (size_t i = 0; c1 && c2 && i < sizeof ks / sizeof ks[0]; i++) {
        if (ks[i] >= a.n || ks[i] >= b.n) continue;
        render_frame fa, fb;
        const flight_view_opts v = {.ghost = true};
        replay_frame(&a, ks[i], &v, &fa);
        replay_frame(&b, ks[i], &v, &fb);
        int sa = 0, sb = 0;
        const uint8_t *pa = draw(c1, &fa, &sa);
        uint8_t *copy = malloc((size_t)sa * h);
        if (pa && copy) memcpy(copy, pa, (size_t)sa * h);
        const uint8_t *pb = draw(c2, &fb, &sb);
        if (pa && pb && copy) {
            bool same = sa == sb;
            for (int y = 0; same && y < h; y++)
                same = memcmp(copy + (size_t)y * sa, pb + (size_t)y * sb, 4 * (size_t)w) == 0;
            CHECK_MSG(same, "frame %d differs between two flights", ks[i]);
        }
        free(copy);
    }
    render_destroy(c1);
    render_destroy(c2);
    replay_flight_free(&a);
    replay_flight_free(&b);
}

/* sim/model/vortex_ring.h is the one region: the HUD's warning and the plot's default region. */
TEST(vortex_ring_region)
{
    CHECK(vortex_ring_contains(0.0, 0.9));
    CHECK(vortex_ring_contains(0.0, 0.31) && !vortex_ring_contains(0.0, 0.29));
    CHECK(vortex_ring_contains(0.0, 1.49) && !vortex_ring_contains(0.0, 1.51));
    CHECK(vortex_ring_contains(0.7, 0.9) && !vortex_ring_contains(1.01, 0.9));
    CHECK(!vortex_ring_contains(0.0, 1.8)); /* the windmill state of a steady autorotation */
    CHECK(!vortex_ring_contains(NAN, 0.9));
    /* The plot's default polygon lies on the region's boundary. */
    double nu[FIGURES_VRS_REGION_POINTS], alpha[FIGURES_VRS_REGION_POINTS];
    const size_t n = figures_vrs_default_region(nu, alpha, FIGURES_VRS_REGION_POINTS);
    CHECK(n == FIGURES_VRS_REGION_POINTS);
    for (size_t i = 1; i + 1 < n; i++) {
        const double mu = nu[i] / tan(alpha[i]); /* alpha = atan2(nu, mu) */
        CHECK(vortex_ring_contains(0.999 * mu, nu[i]) && !vortex_ring_contains(1.001 * mu, nu[i]));
    }
    /* In the simulation: a descent from a hover passes through it (the warning shows), the
     * default scenario's glide at 50-60 kt does not. */
    scenario hv;
    file_error fe;
    CHECK(scenario_load("scenarios/hover-600ft.json", &hv, &fe) == 0);
    replay_flight fl;
    int vrs_hover = 0, vrs_default = 0;
    if (fly(&hv, NULL, 0.0, &fl, NULL) == 0) {
        for (int k = 0; k < fl.n; k++) vrs_hover += fl.samples[k].vortex_ring;
        replay_flight_free(&fl);
    }
    if (fly(&sc, NULL, 0.0, &fl, NULL) == 0) {
        for (int k = 0; k < fl.n; k++) vrs_default += fl.samples[k].vortex_ring;
        replay_flight_free(&fl);
    }
    CHECK_MSG(vrs_hover > 3, "hover-600ft: %d frames in the vortex-ring region", vrs_hover);
    CHECK_MSG(vrs_default == 0, "default: %d frames in the vortex-ring region", vrs_default);
}

int main(void)
{
    if (world_system_init()) return 1;
    setup();
    RUN(golden_side_with_and_without_ghost);
    RUN(hud_values_are_the_telemetry);
    RUN(ghost_placement);
    RUN(identical_frames_on_a_second_run);
    RUN(vortex_ring_region);
    if (have_ghost) trajectory_free(&ghost);
    world_system_close();
    return TESTKIT_DONE();
}
