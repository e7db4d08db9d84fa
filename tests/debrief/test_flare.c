/* test_flare: the flare detector and the debrief on synthetic flights with known flares
 * (app/debrief/flare.h, flare_debrief.h): a collective ramp at a known height, a collective
 * that rises, dips back to its stop and then pulls, a hesitation inside the pull, no flare at
 * all (frozen, a slow governing drift, small corrections), noise, the cyclic flare, sparse
 * telemetry, a trajectory placed by its failure height, the JSON keys and words of a
 * comparison, and the figure in PNG, SVG and pixels.
 *
 * The synthetic flight descends at a constant 20 ft/s from 300 ft to a touchdown 15 s after
 * the failure, so a height is a time (h = 300 - 20 t ft): a flare start 0.1 s early is 2 ft
 * high. The S-58's limits (collective 2-18 deg, I_R 7107 kg m^2, rotor 239 rpm, touchdown
 * rotor minimum 70 %) come from heli_params_s58.
 */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include <cairo.h>
#include <jansson.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include "app/debrief/flare_debrief_internal.h" /* white-box: the figures */
#include "sim/model/units.h"

#define H0_FT    300.0
#define SINK_FPS 20.0
#define T_END_S  15.0 /* H0_FT / SINK_FPS */
#define U_KT     30.0

/* The flight's height at t, and t at a height. */
static double height_ft(double t)
{
    return H0_FT - SINK_FPS * t;
}

static double time_at_ft(double h)
{
    return (H0_FT - h) / SINK_FPS;
}

/* A piecewise-linear signal through (t, v) knots; constant beyond them. */
typedef struct knots {
    int n;
    double t[16], v[16];
} knots;

static double knot_value(const knots *k, double t)
{
    if (t <= k->t[0]) return k->v[0];
    for (int i = 1; i < k->n; i++)
        if (t <= k->t[i])
            return k->v[i - 1] +
                   (k->v[i] - k->v[i - 1]) * (t - k->t[i - 1]) / (k->t[i] - k->t[i - 1]);
    return k->v[k->n - 1];
}

/* A deterministic Gaussian (Box-Muller on a 64-bit LCG), for the noise cases. */
static double gauss(uint64_t *state)
{
    double u[2];
    for (int i = 0; i < 2; i++) {
        *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
        u[i] = ((*state >> 11) + 0.5) / 9007199254740992.0;
    }
    return sqrt(-2.0 * log(u[0])) * cos(2.0 * UNITS_PI * u[1]);
}

typedef struct flight {
    telemetry_row rows[2000];
    int n;
    session_summary sum;
} flight;

/* The flight with the collective and pitch knots (deg) at hz rows a second, noise_deg of
 * Gaussian noise on the collective (seeded), the rotor at 105 % until rotor_drop_t, then down
 * to 80 % at the touchdown. Rows run 1 s past the touchdown (the roll-out). */
static void make_flight(flight *f, const heli_params *p, const knots *coll, const knots *pitch,
                        double hz, double noise_deg, double rotor_drop_t)
{
    memset(f, 0, sizeof *f);
    uint64_t seed = 12345;
    const int n = (int)((T_END_S + 1.0) * hz) + 1;
    for (int i = 0; i < n && i < 2000; i++) {
        const double t = i / hz;
        telemetry_row *r = &f->rows[f->n++];
        r->time_s = 1.0 + t;
        r->time_since_failure_s = t;
        r->engine_failed = 1.0;
        r->height_m = fmax(height_ft(t), 0.0) * UNITS_M_PER_FT;
        r->u_mps = U_KT * UNITS_MPS_PER_KT;
        r->w_mps = t < T_END_S ? SINK_FPS * UNITS_MPS_PER_FPS : 0.0;
        r->collective_rad = units_rad(knot_value(coll, t) + noise_deg * gauss(&seed));
        r->pitch_rad = units_rad(knot_value(pitch, t));
        const double drop =
            t <= rotor_drop_t ? 0.0 : fmin((t - rotor_drop_t) / (T_END_S - rotor_drop_t), 1.0);
        r->rotor_rad_s = p->rotor_speed_rad_s * (1.05 - 0.25 * drop);
    }
    f->sum.failure_time_s = 1.0;
    f->sum.end_time_s = 1.0 + T_END_S + 1.0;
    touchdown_grade(p, 1.0 + T_END_S, U_KT * UNITS_MPS_PER_KT, SINK_FPS * UNITS_MPS_PER_FPS,
                    units_rad(knot_value(pitch, T_END_S)), 0.80 * p->rotor_speed_rad_s,
                    &f->sum.touchdown);
}

static scenario *test_scenario(void)
{
    scenario *sc = calloc(1, sizeof *sc);
    heli_params_s58(&sc->heli);
    snprintf(sc->name, sizeof sc->name, "synthetic descent");
    return sc;
}

/* The debrief of one synthetic flight without an optimum. */
static flare_debrief *debrief_one(const scenario *sc, flight *f)
{
    char msg[256];
    flare_debrief *d = flare_debrief_create(sc, NULL, 0.0, msg, sizeof msg);
    CHECK_MSG(d != NULL, "%s", msg);
    if (!d) abort();
    const int rc = flare_debrief_add(d, "synthetic", f->rows, f->n, &f->sum, msg, sizeof msg);
    CHECK_MSG(rc == 0, "%s", msg);
    return d;
}

/* A test's scenario, flight buffer and latest debrief. */
typedef struct fixture {
    scenario *sc;
    flight *f;
    flare_debrief *d;
} fixture;

static void fx_open(fixture *x)
{
    x->sc = test_scenario();
    x->f = malloc(sizeof *x->f);
    x->d = NULL;
}

/* Flies a synthetic case (make_flight's arguments) into a new debrief; its figures. */
static const flare_figures *fx_fly(fixture *x, const knots *coll, const knots *pitch, double hz,
                                   double noise_deg, double rotor_drop_t)
{
    flare_debrief_destroy(x->d);
    make_flight(x->f, &x->sc->heli, coll, pitch, hz, noise_deg, rotor_drop_t);
    x->d = debrief_one(x->sc, x->f);
    return &x->d->flights[0].figures;
}

static void fx_close(fixture *x)
{
    flare_debrief_destroy(x->d);
    free(x->f);
    free(x->sc);
}

static const knots level_pitch = {2, {0, 20}, {5, 5}};

/* ---- The collective flare ------------------------------------------------------------------ */

TEST(ramp_at_known_height)
{
    /* 3 deg until 50 ft (12.5 s), then 8 deg/s to 15 deg, held to the touchdown. */
    fixture x;
    fx_open(&x);
    const scenario *sc = x.sc;
    const double tf = time_at_ft(50.0);
    const knots coll = {3, {0, tf, tf + 1.5}, {3, 3, 15}};
    const flare_figures *g = fx_fly(&x, &coll, &level_pitch, 100.0, 0.0, tf);
    CHECK(g->collective_found);
    /* The 0.2 s window sees the ramp coming up to a tenth of a second early: 2 ft at 20 ft/s. */
    CHECK_NEAR(units_ft(g->collective_start.height_m), 50.0, 2.0);
    CHECK_NEAR(g->collective_start.before_touchdown_s, T_END_S - tf, 0.1);
    CHECK_NEAR(units_kt(g->collective_start.u_mps), U_KT, 1e-6);
    CHECK_NEAR(g->collective_start.w_mps / UNITS_MPS_PER_FPS, SINK_FPS, 1e-6);
    CHECK_NEAR(units_deg(g->collective_start.collective_rad), 3.0, 0.05);
    CHECK_NEAR(units_deg(g->collective_peak_rad), 15.0, 1e-9);
    /* The peak's height: where it first comes within 0.25 deg of 15, 1/32 s before the end of
     * the ramp (h at 14.0 s is 20 ft; 0.6 ft higher). */
    CHECK_NEAR(units_ft(g->collective_peak_height_m), 20.6, 0.3);
    /* Inside the ramp the least-squares slope is the ramp's rate exactly. */
    CHECK_NEAR(units_deg(g->collective_max_rate_rad_s), 8.0, 1e-6);
    CHECK_NEAR(units_deg(g->collective_reserve_rad), 18.0 - 15.0, 1e-9);
    /* The rotor: 105 % at the start, 80 % at the touchdown (the summary's), energy 1/2 I W^2. */
    const double e0 = 0.5 * 7107.0 * pow(1.05 * sc->heli.rotor_speed_rad_s, 2);
    const double e1 = 0.5 * 7107.0 * pow(0.80 * sc->heli.rotor_speed_rad_s, 2);
    const double emin = 0.5 * 7107.0 * pow(0.70 * sc->heli.rotor_speed_rad_s, 2);
    CHECK_REL(g->rotor_energy_start_j, e0, 1e-9);
    CHECK_REL(g->rotor_energy_spent_j, e0 - e1, 1e-6);
    CHECK_REL(g->rotor_energy_usable_j, e0 - emin, 1e-9);
    CHECK(g->graded.verdict != TOUCHDOWN_NONE);
    fx_close(&x);
}

TEST(dip_before_rising)
{
    /* As the 600 ft hover's optimum does: a first rise with the cyclic flare at 100 ft (3 to 6
     * deg), back down to the 2 deg stop, then the pull from 58 ft. The pause between the two
     * rises (1.35 s) is short enough to join them, but the dip gives back all that the first
     * rise gained: the flare is the last rise alone. */
    fixture x;
    fx_open(&x);
    const double t1 = time_at_ft(100.0), tp = 12.1;
    const knots coll = {
        7, {0, t1, t1 + 0.75, t1 + 1.0, t1 + 2.0, tp, tp + 1.75}, {3, 3, 6, 6, 2, 2, 16}};
    const flare_figures *g = fx_fly(&x, &coll, &level_pitch, 100.0, 0.0, tp);
    CHECK(g->collective_found);
    CHECK_NEAR(units_ft(g->collective_start.height_m), height_ft(tp), 2.0);
    CHECK_NEAR(units_deg(g->collective_start.collective_rad), 2.0, 0.05);
    CHECK_NEAR(units_deg(g->collective_peak_rad), 16.0, 1e-9);

    /* The same first rise held at 6 deg instead (no dip): one flare from 100 ft. */
    const knots held = {5, {0, t1, t1 + 0.75, tp, tp + 1.25}, {3, 3, 6, 6, 16}};
    g = fx_fly(&x, &held, &level_pitch, 100.0, 0.0, tp);
    /* The pause (1.35 s) joins them; the 100 ft start within the window's 2 ft. */
    CHECK(g->collective_found);
    CHECK_NEAR(units_ft(g->collective_start.height_m), 100.0, 2.0);
    fx_close(&x);
}

TEST(hesitation_inside_the_pull)
{
    /* A pull from 45 ft to 9 deg, a 0.7 deg dip and a 0.3 s pause, then on to 14 deg (the
     * flight-test pilot's pull does this near the ground): one flare from 45 ft. */
    fixture x;
    fx_open(&x);
    const double tf = time_at_ft(45.0);
    const knots coll = {
        6, {0, tf, tf + 0.75, tf + 0.925, tf + 1.225, tf + 2.175}, {3, 3, 9, 8.3, 8.3, 14}};
    const flare_figures *g = fx_fly(&x, &coll, &level_pitch, 100.0, 0.0, tf);
    CHECK(g->collective_found);
    CHECK_NEAR(units_ft(g->collective_start.height_m), 45.0, 2.0);
    CHECK_NEAR(units_deg(g->collective_peak_rad), 14.0, 1e-9);
    fx_close(&x);
}

TEST(no_flare)
{
    fixture x;
    fx_open(&x);
    /* Frozen, a governing drift of 0.3 deg/s for 10 s (3 deg, slower than any pull), and
     * +-0.4 deg corrections at 0.5 Hz (up to 1.3 deg/s, but each gives back what it gained). */
    const knots frozen = {2, {0, 20}, {4.4, 4.4}};
    const knots drift = {3, {0, 2, 12}, {2, 2, 5}};
    knots wiggle = {16, {0}, {0}};
    for (int i = 0; i < 16; i++) {
        wiggle.t[i] = i;
        wiggle.v[i] = 4.0 + (i % 2 ? 0.4 : -0.4);
    }
    const knots *cases[3] = {&frozen, &drift, &wiggle};
    for (int c = 0; c < 3; c++) {
        const flare_figures *g =
            fx_fly(&x, cases[c], &(knots){2, {0, 20}, {-5, -5}}, 100.0, 0.0, 5.0);
        CHECK_MSG(!g->collective_found, "case %d found a collective flare at %.1f ft", c,
                  units_ft(g->collective_start.height_m));
        CHECK_MSG(!g->cyclic_found, "case %d found a cyclic flare", c);
        CHECK(isnan(g->collective_start.height_m) && isnan(g->rotor_energy_spent_j));
        CHECK(strstr(x.d->flights[0].words, "No collective flare") != NULL);
        CHECK(strstr(x.d->flights[0].words, "No cyclic flare") != NULL);
        json_t *j = flare_figures_json(g, &x.sc->heli);
        CHECK(json_is_false(json_object_get(j, "collective_flare")));
        CHECK(json_is_null(json_object_get(j, "collective_flare_start_height_ft")));
        CHECK(json_is_number(json_object_get(j, "collective_reserve_deg")));
        json_decref(j);
    }
    fx_close(&x);
}

TEST(noise)
{
    /* The ramp at 50 ft with 0.05 deg of noise on every row (a shaky hand, or a lever
     * sensor's), and 0.2 deg of noise on a frozen lever. */
    fixture x;
    fx_open(&x);
    const double tf = time_at_ft(50.0);
    const knots coll = {3, {0, tf, tf + 1.5}, {3, 3, 15}};
    const flare_figures *g = fx_fly(&x, &coll, &level_pitch, 100.0, 0.05, tf);
    CHECK(g->collective_found);
    /* The smoothed rate's noise (0.2 deg/s) moves the start by a sample or two more. */
    CHECK_NEAR(units_ft(g->collective_start.height_m), 50.0, 3.0);
    /* The raw peak carries the noise: within three standard deviations. */
    CHECK_NEAR(units_deg(g->collective_peak_rad), 15.0, 0.15);
    const knots frozen = {2, {0, 20}, {4.4, 4.4}};
    CHECK(!fx_fly(&x, &frozen, &level_pitch, 100.0, 0.2, tf)->collective_found);
    fx_close(&x);
}

TEST(cyclic_flare)
{
    /* Pitch -5 deg until 120 ft (9 s), nose up at 10 deg/s to 20 deg (at 70 ft), held, then
     * levelled to 3 deg in the last second. */
    fixture x;
    fx_open(&x);
    const double tc = time_at_ft(120.0);
    const knots pitch = {5, {0, tc, tc + 2.5, T_END_S - 1.0, T_END_S}, {-5, -5, 20, 20, 3}};
    const knots coll = {2, {0, 20}, {3, 3}};
    const flare_figures *g = fx_fly(&x, &coll, &pitch, 100.0, 0.0, tc);
    CHECK(g->cyclic_found);
    CHECK_NEAR(units_ft(g->cyclic_start.height_m), 120.0, 2.0);
    CHECK_NEAR(units_deg(g->cyclic_start.pitch_rad), -5.0, 0.1);
    CHECK_NEAR(units_deg(g->pitch_peak_rad), 20.0, 1e-9);
    /* Within 0.5 deg of the peak 0.05 s before the end of the rotation: 1 ft above 70 ft. */
    CHECK_NEAR(units_ft(g->pitch_peak_height_m), 71.0, 0.3);
    CHECK(!g->collective_found);
    fx_close(&x);
}

TEST(sparse_telemetry)
{
    /* The same ramp logged at 10 rows a second: the resampled history finds the same start
     * within the window's 2 ft plus a row's 2 ft. */
    fixture x;
    fx_open(&x);
    const double tf = time_at_ft(50.0);
    const knots coll = {3, {0, tf, tf + 1.5}, {3, 3, 15}};
    const flare_figures *g = fx_fly(&x, &coll, &level_pitch, 10.0, 0.0, tf);
    CHECK(g->collective_found);
    CHECK_NEAR(units_ft(g->collective_start.height_m), 50.0, 4.0);
    /* The history ends at the touchdown, not at the last row of the roll-out. */
    const flare_history *h = &x.d->flights[0].history;
    CHECK_NEAR(h->t_s[h->n - 1], T_END_S, 1e-9);
    fx_close(&x);
}

TEST(stopped_before_touchdown)
{
    /* A run stopped out of the envelope in flight: a crash verdict with its reason, no
     * touchdown figures, the flare measured to the last row. */
    fixture x;
    fx_open(&x);
    const double tf = time_at_ft(50.0);
    const knots coll = {3, {0, tf, tf + 1.5}, {3, 3, 15}};
    make_flight(x.f, &x.sc->heli, &coll, &level_pitch, 100.0, 0.0, tf);
    memset(&x.f->sum.touchdown, 0, sizeof x.f->sum.touchdown);
    x.f->sum.touchdown.verdict = TOUCHDOWN_CRASH;
    snprintf(x.f->sum.touchdown.reason, sizeof x.f->sum.touchdown.reason,
             "out of envelope in flight: rotor below 25 %%");
    x.f->sum.out_of_envelope = true;
    x.f->n = (int)(12.9 * 100.0); /* the run stopped at 12.9 s, 42 ft up */
    flare_debrief_destroy(x.d);
    x.d = debrief_one(x.sc, x.f);
    const flare_figures *g = &x.d->flights[0].figures;
    CHECK(!x.d->flights[0].history.touched_down);
    CHECK(g->graded.verdict == TOUCHDOWN_CRASH && isnan(g->graded.ellipse));
    json_t *j = flare_figures_json(g, &x.sc->heli);
    CHECK_STR(json_string_value(json_object_get(j, "verdict")), "crash");
    CHECK(strstr(json_string_value(json_object_get(j, "reason")), "out of envelope") != NULL);
    CHECK(json_is_null(json_object_get(j, "touchdown_ellipse")));
    CHECK(json_is_null(json_object_get(j, "touchdown_sink_rate_fps")));
    /* The pull began at 50 ft and had risen for 0.4 s when the run stopped. */
    CHECK(json_is_true(json_object_get(j, "collective_flare")));
    CHECK_NEAR(json_number_value(json_object_get(j, "collective_flare_start_height_ft")), 50.0,
               2.0);
    json_decref(j);
    CHECK(strstr(x.d->flights[0].words, "No touchdown to grade: out of envelope") != NULL);
    CHECK(strstr(x.d->flights[0].words, "Touchdown no touchdown") == NULL);
    fx_close(&x);
}

TEST(ended_in_the_air)
{
    /* A run that ended in the air (a time limit, an unfinished window flight): no verdict, and
     * words that say so rather than "Touchdown no touchdown". */
    fixture x;
    fx_open(&x);
    const double tf = time_at_ft(50.0);
    const knots coll = {3, {0, tf, tf + 1.5}, {3, 3, 15}};
    make_flight(x.f, &x.sc->heli, &coll, &level_pitch, 100.0, 0.0, tf);
    memset(&x.f->sum.touchdown, 0, sizeof x.f->sum.touchdown);
    x.f->sum.touchdown.verdict = TOUCHDOWN_NONE;
    x.f->n = (int)(12.9 * 100.0);
    flare_debrief_destroy(x.d);
    x.d = debrief_one(x.sc, x.f);
    const char *w = x.d->flights[0].words;
    CHECK_MSG(strstr(w, "The flight ended before it reached the ground.") != NULL, "%s", w);
    CHECK(strstr(w, "Touchdown") == NULL && strstr(w, "(none)") == NULL);
    fx_close(&x);
}

/* A synthetic optimal landing: the same descent, its pull at ramp_ft. */
static void make_trajectory(trajectory *t, double ramp_ft, double hf_m)
{
    const int n = 301;
    CHECK(trajectory_alloc(t, n) == 0);
    t->dyn = MODEL_DYN_RIGID;
    const double tf = time_at_ft(ramp_ft);
    const knots coll = {3, {0, tf, tf + 1.5}, {2, 2, 17}};
    for (int i = 0; i < n; i++) {
        const double s = T_END_S * i / (n - 1);
        t->t_s[i] = s;
        double *x = t->x + (size_t)i * TRAJ_NX;
        x[TRAJ_Z] = hf_m - height_ft(s) * UNITS_M_PER_FT;
        x[TRAJ_U] = 25.0 * UNITS_MPS_PER_KT;
        x[TRAJ_W] = SINK_FPS * UNITS_MPS_PER_FPS * (1.0 - s / T_END_S);
        x[TRAJ_PITCH] = units_rad(s < 8.0 ? -5.0 : s < 10.5 ? -5.0 + 10.0 * (s - 8.0) : 20.0);
        x[TRAJ_OMEGA] = 26.0 - 0.3 * s;
        t->u[2 * i] = units_rad(knot_value(&coll, s));
        t->u[2 * i + 1] = 0.0;
    }
}

TEST(trajectory_history_and_comparison)
{
    scenario *sc = test_scenario();
    /* The optimum placed by its failure height (h = hf - z): 300 ft at the failure. */
    trajectory t;
    const double hf = H0_FT * UNITS_M_PER_FT;
    make_trajectory(&t, 50.0, hf);
    flare_history h;
    char msg[256];
    CHECK(flare_history_from_trajectory(&h, &t, hf, msg, sizeof msg) == 0);
    CHECK(h.touched_down);
    CHECK_NEAR(units_ft(h.height_m[0]), H0_FT, 1e-9);
    CHECK_NEAR(h.t_s[h.n - 1], T_END_S, 1e-12);
    CHECK_NEAR(units_ft(h.height_m[h.n - 1]), 0.0, 1e-9);
    flare_history_free(&h);

    /* A pilot who pulls at 80 ft (1.5 s earlier, 30 ft higher) against it. */
    const double tp = time_at_ft(80.0);
    const knots coll = {3, {0, tp, tp + 1.5}, {3, 3, 12}};
    const double tc = time_at_ft(140.0);
    const knots pitch = {3, {0, tc, tc + 2.5}, {-5, -5, 20}};
    flight *f = malloc(sizeof *f);
    make_flight(f, &sc->heli, &coll, &pitch, 100.0, 0.0, tp);
    flare_debrief *d = flare_debrief_create(sc, &t, hf, msg, sizeof msg);
    CHECK_MSG(d != NULL, "%s", msg);
    if (!d) abort();
    CHECK(d->have_optimal && d->optimal.collective_found);
    CHECK_NEAR(units_ft(d->optimal.collective_start.height_m), 50.0, 2.0);
    CHECK(flare_debrief_add(d, "early", f->rows, f->n, &f->sum, msg, sizeof msg) == 0);
    const char *w = d->flights[0].words;
    CHECK_MSG(strstr(w, "30 ft higher and 1.5 s earlier than the optimum's") != NULL, "%s", w);
    CHECK_MSG(strstr(w, "rose to 12.0") != NULL && strstr(w, "against 17.0") != NULL, "%s", w);
    json_t *j = flare_debrief_flight_json(d, 0);
    const json_t *pj = json_object_get(j, "pilot"), *oj = json_object_get(j, "optimal"),
                 *dj = json_object_get(j, "difference");
    CHECK(json_is_object(pj) && json_is_object(oj) && json_is_object(dj));
    static const char *const keys[] = {"collective_flare_start_height_ft",
                                       "collective_flare_start_before_touchdown_s",
                                       "collective_peak_deg",
                                       "peak_pitch_deg",
                                       "touchdown_ellipse",
                                       "collective_flare_start_airspeed_kt",
                                       "collective_flare_start_sink_rate_fps",
                                       "collective_flare_start_rotor_percent",
                                       "collective_max_rate_deg_s",
                                       "collective_reserve_deg",
                                       "cyclic_flare_start_height_ft",
                                       "rotor_energy_spent_kj"};
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        CHECK_MSG(json_is_number(json_object_get(pj, keys[k])), "pilot.%s", keys[k]);
        CHECK_MSG(json_is_number(json_object_get(oj, keys[k])), "optimal.%s", keys[k]);
        CHECK_MSG(json_is_number(json_object_get(dj, keys[k])), "difference.%s", keys[k]);
    }
    CHECK(json_is_string(json_object_get(pj, "verdict")));
    CHECK(json_is_string(json_object_get(oj, "verdict")));
    CHECK(json_is_string(json_object_get(dj, "words")));
    /* The difference is pilot minus optimal: 30 ft within the two starts' 2 ft each. */
    CHECK_NEAR(json_number_value(json_object_get(dj, "collective_flare_start_height_ft")), 30.0,
               2.0);
    CHECK_NEAR(json_number_value(json_object_get(dj, "collective_flare_start_before_touchdown_s")),
               1.5, 0.1);
    CHECK_NEAR(json_number_value(json_object_get(dj, "collective_peak_deg")), 12.0 - 17.0, 0.01);
    json_decref(j);

    /* The figure: PNG of the size asked, SVG with the table's words in its text layer, and the
     * window's pixels drawn (not blank: lines and text cover more than 1 %). */
    char dir[] = "/tmp/autorot_test_flare_XXXXXX", png[512], svg[512];
    CHECK(mkdtemp(dir) != NULL);
    snprintf(png, sizeof png, "%s/flare.png", dir);
    snprintf(svg, sizeof svg, "%s/flare.svg", dir);
    CHECK_MSG(flare_debrief_add(d, "again", f->rows, f->n, &f->sum, msg, sizeof msg) == 0, "%s",
              msg);
    CHECK_MSG(flare_debrief_figure_write(d, png, msg, sizeof msg) == 0, "%s", msg);
    CHECK_MSG(flare_debrief_figure_write(d, svg, msg, sizeof msg) == 0, "%s", msg);
    cairo_surface_t *img = cairo_image_surface_create_from_png(png);
    CHECK(cairo_surface_status(img) == CAIRO_STATUS_SUCCESS);
    CHECK(cairo_image_surface_get_width(img) == 1500 && cairo_image_surface_get_height(img) > 800);
    cairo_surface_destroy(img);
    FILE *fs = fopen(svg, "rb");
    CHECK(fs != NULL);
    if (fs) {
        static char buf[1 << 20];
        const size_t nb = fread(buf, 1, sizeof buf - 1, fs);
        buf[nb] = '\0';
        fclose(fs);
        CHECK(strstr(buf, "Collective flare") != NULL && strstr(buf, "Rotor energy spent") != NULL);
        CHECK(strstr(buf, "80 ft, 4.0 s") != NULL || strstr(buf, "81 ft, 4.1 s") != NULL);
    }
    const int W = 960, H = 600;
    uint8_t *bgra = malloc((size_t)W * H * 4);
    CHECK(flare_debrief_figure_draw(d, W, H, bgra, W * 4, msg, sizeof msg) == 0);
    long ink = 0;
    for (long i = 0; i < (long)W * H; i++)
        if (bgra[4 * i] < 200 || bgra[4 * i + 1] < 200 || bgra[4 * i + 2] < 200) ink++;
    CHECK_MSG(ink > W * H / 100, "%ld inked pixels of %d", ink, W * H);
    free(bgra);
    remove(png);
    remove(svg);
    rmdir(dir);
    flare_debrief_destroy(d);
    trajectory_free(&t);
    free(f);
    free(sc);
}

TEST(figure_path)
{
    char out[64];
    CHECK(flare_debrief_figure_path("out/debrief.png", out, sizeof out) == 0);
    CHECK_STR(out, "out/debrief-flare.png");
    CHECK(flare_debrief_figure_path("out.d/debrief", out, sizeof out) == 0);
    CHECK_STR(out, "out.d/debrief-flare");
    CHECK(flare_debrief_figure_path("a/very/long/name.svg", out, 8) == -1);
}

int main(void)
{
    RUN(ramp_at_known_height);
    RUN(dip_before_rising);
    RUN(hesitation_inside_the_pull);
    RUN(no_flare);
    RUN(noise);
    RUN(cyclic_flare);
    RUN(sparse_telemetry);
    RUN(stopped_before_touchdown);
    RUN(ended_in_the_air);
    RUN(trajectory_history_and_comparison);
    RUN(figure_path);
    cairo_debug_reset_static_data(); /* so that valgrind sees cairo's caches freed */
    return TESTKIT_DONE();
}
