/* test_measures.c: the lessons' measures (app/debrief/measures.h) and grade
 * (app/lesson/lesson_grade.h) on synthetic flights whose answers are known by construction:
 * ramps, a dip, excursions shorter and longer than their allowance, many brief ones, a gate
 * crossed at a known time, a flare and level-off at known heights, a touchdown and a hover.
 *
 * The flights are telemetry rows every 10 ms (the session's default rate), from the failure on;
 * a figure read off them is exact up to the 10 ms resampling (an event between two samples is
 * found at the next, so times are checked to 0.011 s and the heights there to what the
 * descent covers in that time) or to the flare detector's 0.2 s smoothing where it is used.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../testkit.h"
#include "app/debrief/measures.h"
#include "app/lesson/lesson_grade.h"
#include "sim/model/units.h"
#include "sim/world/touchdown.h"

#define DT      0.01
#define ROWS    4000
#define SINK_MS (25.0 * UNITS_M_PER_FT) /* 25 ft/s: 1500 ft/min, a glide */

typedef struct flight {
    telemetry_row rows[ROWS];
    int n;
    session_summary sum;
} flight;

typedef struct shape {
    double t_end;                   /* the touchdown (or the end), s since the failure */
    double entry_t, entry_rate_deg; /* the collective starts down at entry_t (< 0: never) */
    double dip_t0, dip_t1;          /* the rotor at 85 % over [dip_t0, dip_t1) */
    int blips;                      /* ... or this many 0.5 s dips, one every 1 s from 8 s */
    double u_from_kt, u_to_kt;      /* airspeed: a ramp over the flight */
    double pull_t;                  /* the collective rises 10 deg over 1 s from here (< 0) */
    double flare_t;                 /* pitch: 0 to 20 deg over 2 s, held 1 s, back over 1 s */
} shape;

static heli_params s58(void)
{
    heli_params p;
    heli_params_s58(&p);
    return p;
}

static double height_at(const shape *s, double t)
{
    return SINK_MS * (s->t_end - t); /* the ground at t_end */
}

static void make(flight *f, const shape *s)
{
    const heli_params p = s58();
    memset(f, 0, sizeof *f);
    const int n = (int)lround(s->t_end / DT) + 1;
    for (int i = 0; i < n && i < ROWS; i++) {
        const double t = i * DT;
        telemetry_row *r = &f->rows[f->n++];
        r->time_s = 2.0 + t;
        r->time_since_failure_s = t;
        r->engine_failed = 1.0;
        r->throttle = 1.0; /* a real failure: the throttle never closed */
        r->height_m = height_at(s, t);
        r->w_mps = SINK_MS;
        r->u_mps = (s->u_from_kt + (s->u_to_kt - s->u_from_kt) * t / s->t_end) * UNITS_MPS_PER_KT;
        r->distance_m = 100.0 + 20.0 * t;
        double c = 8.0;
        if (s->entry_t >= 0.0 && t > s->entry_t)
            c = fmax(8.0 - s->entry_rate_deg * (t - s->entry_t), 4.0);
        if (s->pull_t >= 0.0 && t > s->pull_t) c = 4.0 + 10.0 * fmin(t - s->pull_t, 1.0);
        r->collective_rad = units_rad(c);
        double pitch = 0.0;
        const double ft = t - s->flare_t;
        if (s->flare_t >= 0.0 && ft > 0.0)
            pitch = ft < 2.0 ? 10.0 * ft : ft < 3.0 ? 20.0 : ft < 4.0 ? 20.0 * (4.0 - ft) : 0.0;
        r->pitch_rad = units_rad(pitch);
        bool dip = t >= s->dip_t0 && t < s->dip_t1;
        for (int b = 0; b < s->blips; b++) dip = dip || (t >= 8.0 + b && t < 8.5 + b);
        r->rotor_rad_s = (dip ? 0.85 : 1.0) * p.rotor_speed_rad_s;
    }
    f->sum.failure_time_s = 2.0;
    f->sum.end_time_s = 2.0 + s->t_end;
    const telemetry_row *last = &f->rows[f->n - 1];
    /* A soft touchdown at 10 kt and 1.5 ft/s (safe: the ending is met). */
    touchdown_grade(&p, 2.0 + s->t_end, 10.0 * UNITS_MPS_PER_KT, 1.5 * UNITS_M_PER_FT,
                    last->pitch_rad, last->rotor_rad_s, &f->sum.touchdown);
}

static shape base(void)
{
    return (shape){.t_end = 30.0,
                   .entry_t = 0.8,
                   .entry_rate_deg = 4.0,
                   .dip_t0 = -1,
                   .dip_t1 = -1,
                   .u_from_kt = 50,
                   .u_to_kt = 50,
                   .pull_t = -1,
                   .flare_t = -1};
}

static measure_flight *measured(const flight *f, const measure_context *ctx)
{
    const heli_params p = s58();
    const measure_context none = {0};
    char msg[256];
    measure_flight *m =
        measure_flight_create(f->rows, f->n, &f->sum, &p, ctx ? ctx : &none, msg, sizeof msg);
    CHECK_MSG(m != NULL, "%s", msg);
    return m;
}

static measure_value eval(const measure_flight *m, measure_id id, measure_phase ph, double lo,
                          double hi)
{
    const measure_band b = {lo, hi};
    measure_value v;
    CHECK(measure_eval(m, id, ph, &b, &v) == 0);
    return v;
}

TEST(entry_delay_on_a_ramp)
{
    /* Held to 0.8 s, then down at 4 deg/s: 0.5 deg below 8 at 0.8 + 0.5/4 = 0.925 s (a linear
     * ramp: the crossing between samples is exact). */
    static flight f;
    shape s = base();
    make(&f, &s);
    measure_flight *m = measured(&f, NULL);
    measure_value v = eval(m, MEASURE_ENTRY_DELAY, MEASURE_PHASE_ENTRY, 0, 0);
    CHECK(v.known);
    CHECK_NEAR(v.value, 0.925, 1e-9);
    /* The entry ends 3 s after it; the glide begins there. */
    double t0, t1;
    CHECK(measure_phase_span(m, MEASURE_PHASE_GLIDE, &t0, &t1));
    CHECK_NEAR(t0, 0.925 + MEASURE_ENTRY_ESTABLISH_S, 1e-9);
    CHECK_NEAR(t1, s.t_end, 1e-9); /* no flare: the glide lasts to the touchdown */
    measure_flight_destroy(m);
    /* Never lowered: no entry, and the entry phase lasts its 5 s. */
    s.entry_t = -1;
    make(&f, &s);
    m = measured(&f, NULL);
    v = eval(m, MEASURE_ENTRY_DELAY, MEASURE_PHASE_ENTRY, 0, 0);
    CHECK(!v.known && strstr(v.why, "never"));
    CHECK(measure_phase_span(m, MEASURE_PHASE_ENTRY, &t0, &t1));
    CHECK_NEAR(t1, MEASURE_ENTRY_NONE_S, 1e-9);
    measure_flight_destroy(m);
}

TEST(airspeed_ramp_mean_and_band)
{
    /* 60 kt falling linearly to 40 kt at 30 s. Over the glide (3.925 to 30 s) the mean is the
     * mid-value of the ramp there, and the band 45-55 kt is left where the ramp passes 55 kt
     * (7.5 s) and 45 kt (22.5 s): two excursions of 3.575 and 7.5 s. */
    static flight f;
    shape s = base();
    s.u_from_kt = 60, s.u_to_kt = 40;
    make(&f, &s);
    measure_flight *m = measured(&f, NULL);
    const double kt = UNITS_MPS_PER_KT;
    measure_value v = eval(m, MEASURE_AIRSPEED, MEASURE_PHASE_GLIDE, 45 * kt, 55 * kt);
    CHECK(v.known);
    const double t0 = 3.925, u0 = 60.0 - 20.0 * t0 / 30.0;
    CHECK_NEAR(v.max / kt, u0, 20.0 / 30.0 * 0.011); /* one sample of the ramp */
    CHECK_NEAR(v.min / kt, 40.0, 1e-6);
    CHECK_NEAR(v.mean / kt, 0.5 * (u0 + 40.0), 0.01);
    CHECK(v.excursions == 2);
    CHECK_NEAR(v.longest_s, 7.5, 0.011);
    CHECK_NEAR(v.total_s, 7.5 + (7.5 - t0), 0.022);
    const measure_value mean = eval(m, MEASURE_AIRSPEED_MEAN, MEASURE_PHASE_GLIDE, 0, 0);
    CHECK_NEAR(mean.value, v.mean, 1e-12);
    measure_flight_destroy(m);
}

/* A lesson for the synthetic flights: a touchdown, the rotor in 90-110 % over the glide with a
 * 2 s allowance, the entry within 1.5 s. */
static const char lesson_text[] =
    "{\"format\": \"autorot-lesson\", \"format_version\": 1, \"name\": \"synthetic\","
    " \"title\": \"A synthetic lesson\", \"group\": \"test\", \"order\": 1,"
    " \"briefing\": \"The measures on made-up flights.\", \"scenario\": \"default\","
    " \"failure\": {\"simulated\": false, \"time_s\": 2, \"source\": \"the test's flights\"},"
    " \"ending\": {\"kind\": \"touchdown\", \"source\": \"the test's flights\"},"
    " \"standards\": ["
    "  {\"name\": \"entry\", \"measure\": \"entry_delay_s\", \"phase\": \"entry\", \"max\": 1.5,"
    "   \"unit\": \"s\", \"tip\": \"enter\", \"source\": \"autorot's choice: for the test\"},"
    "  {\"name\": \"rotor\", \"measure\": \"rotor_percent\", \"phase\": \"glide\", \"min\": 90,"
    "   \"max\": 110, \"unit\": \"%\", \"allowance_s\": 2, \"tip\": \"rotor\","
    "   \"source\": \"autorot's choice: for the test\"}],"
    " \"gates\": []}";

static json_t *grade(const flight *f)
{
    static lesson L;
    file_error e;
    CHECK_MSG(lesson_parse(lesson_text, strlen(lesson_text), "synthetic.json", &L, &e) == 0, "%s",
              e.message);
    const heli_params p = s58();
    char msg[256];
    json_t *g = lesson_grade(&L, &p, f->rows, f->n, &f->sum, SESSION_DONE, NULL, msg, sizeof msg);
    CHECK_MSG(g != NULL, "%s", msg);
    return g;
}

static const json_t *standard(const json_t *g, int i)
{
    return json_array_get(json_object_get(g, "standards"), (size_t)i);
}

TEST(excursion_shorter_and_longer_than_its_allowance)
{
    static flight f;
    const double lengths[] = {1.5, 2.5};
    for (int k = 0; k < 2; k++) {
        shape s = base();
        s.dip_t0 = 12.0, s.dip_t1 = 12.0 + lengths[k];
        make(&f, &s);
        measure_flight *m = measured(&f, NULL);
        const measure_value v = eval(m, MEASURE_ROTOR, MEASURE_PHASE_GLIDE, 0.9, 1.1);
        CHECK(v.excursions == 1);
        CHECK_NEAR(v.longest_s, lengths[k], 0.011);
        CHECK_NEAR(v.min, 0.85, 1e-12);
        const measure_value lo = eval(m, MEASURE_ROTOR_MIN, MEASURE_PHASE_GLIDE, 0, 0);
        CHECK_NEAR(lo.value, 0.85, 1e-12);
        measure_flight_destroy(m);
        /* A brief excursion (1.5 s) is met, with a minor error; a sustained one (2.5 s) fails
         * the standard (a major error), and its tip is given. */
        json_t *g = grade(&f);
        const json_t *r = standard(g, 1);
        CHECK(json_is_true(json_object_get(r, "met")) == (k == 0));
        CHECK(json_integer_value(json_object_get(r, "mark")) == (k == 0 ? 3 : 2));
        CHECK_NEAR(json_number_value(json_object_get(r, "measured")), 85.0, 1e-9);
        CHECK(json_integer_value(json_object_get(g, "grade")) == (k == 0 ? 3 : 2));
        CHECK(json_is_true(json_object_get(g, "passed")) == (k == 0));
        const json_t *tips = json_object_get(g, "tips");
        CHECK(json_array_size(tips) == (k == 0 ? 0u : 1u));
        json_decref(g);
    }
}

TEST(many_brief_excursions_are_consistent)
{
    /* Twenty dips of 0.5 s, each inside the 2 s allowance, add up to 10 s: more than the
     * allowance and a fifth of the 26 s glide (7.2 s), "consistently exceeding". Ten (5 s) are
     * not. */
    static flight f;
    const int counts[] = {10, 20};
    for (int k = 0; k < 2; k++) {
        shape s = base();
        s.blips = counts[k];
        make(&f, &s);
        json_t *g = grade(&f);
        const json_t *r = standard(g, 1);
        const json_t *x = json_object_get(r, "excursions");
        CHECK(json_integer_value(json_object_get(x, "count")) == counts[k]);
        CHECK_NEAR(json_number_value(json_object_get(x, "longest_s")), 0.5, 0.011);
        CHECK_NEAR(json_number_value(json_object_get(x, "total_s")), 0.5 * counts[k], 0.2);
        CHECK(json_is_true(json_object_get(r, "met")) == (k == 0));
        json_decref(g);
    }
}

TEST(gate_on_a_descent)
{
    /* 25 ft/s from 750 ft (t_end 30 s): through 300 ft at 18 s exactly; the airspeed ramp's
     * value there. */
    static flight f;
    shape s = base();
    s.u_from_kt = 60, s.u_to_kt = 30;
    make(&f, &s);
    measure_flight *m = measured(&f, NULL);
    double t;
    CHECK(measure_gate_time(m, 300.0 * UNITS_M_PER_FT, &t));
    CHECK_NEAR(t, 18.0, 1e-9);
    measure_value v;
    CHECK(measure_eval_at(m, MEASURE_AIRSPEED, t, &v) == 0);
    CHECK_NEAR(v.value / UNITS_MPS_PER_KT, 60.0 - 30.0 * 18.0 / 30.0, 1e-9);
    CHECK(measure_eval_at(m, MEASURE_DESCENT_RATE, t, &v) == 0);
    CHECK_NEAR(v.value, SINK_MS, 1e-12);
    /* A gate above the start is never crossed. */
    CHECK(!measure_gate_time(m, 800.0 * UNITS_M_PER_FT, &t));
    measure_flight_destroy(m);
}

TEST(low_rotor_recovery_time)
{
    /* Below the 95 % warning from the dip's start to its end, back above 97 % then: the dip's
     * length (to a sample). Without a dip: 0. */
    static flight f;
    shape s = base();
    s.dip_t0 = 1.0, s.dip_t1 = 3.7;
    make(&f, &s);
    measure_flight *m = measured(&f, NULL);
    measure_value v = eval(m, MEASURE_ROTOR_RECOVERY, MEASURE_PHASE_FLIGHT, 0, 0);
    CHECK(v.known);
    CHECK_NEAR(v.value, 2.7, 0.011);
    measure_flight_destroy(m);
    s.dip_t0 = s.dip_t1 = -1;
    make(&f, &s);
    m = measured(&f, NULL);
    v = eval(m, MEASURE_ROTOR_RECOVERY, MEASURE_PHASE_FLIGHT, 0, 0);
    CHECK(v.known && v.value == 0.0);
    measure_flight_destroy(m);
}

TEST(flare_pull_and_level_off)
{
    /* The cyclic flare from 24 s (pitch up 10 deg/s to 20 deg, held, down over 1 s from 27 s),
     * the collective pull at 25 s (10 deg in 1 s), the touchdown at 30 s. The level-off is
     * where the pitch is back half-way, 10 deg at 27.5 s; its height 25 ft/s x 2.5 s. The
     * flare detector (0.2 s window) starts the pull within 0.15 s of 25 s and the cyclic flare
     * within 0.15 s of 24 s: heights within 25 ft/s x 0.15 s of theirs. */
    static flight f;
    shape s = base();
    s.flare_t = 24.0, s.pull_t = 25.0;
    make(&f, &s);
    measure_flight *m = measured(&f, NULL);
    const double ft = UNITS_M_PER_FT, tol = 25.0 * 0.15 * ft;
    measure_value v = eval(m, MEASURE_LEVEL_HEIGHT, MEASURE_PHASE_FLARE, 0, 0);
    CHECK(v.known);
    CHECK_NEAR(v.value, height_at(&s, 27.5), 0.011 * SINK_MS);
    v = eval(m, MEASURE_COLLECTIVE_PULL_HEIGHT, MEASURE_PHASE_FLARE, 0, 0);
    CHECK(v.known);
    CHECK_NEAR(v.value, height_at(&s, 25.0), tol);
    v = eval(m, MEASURE_CYCLIC_FLARE_HEIGHT, MEASURE_PHASE_FLARE, 0, 0);
    CHECK(v.known);
    CHECK_NEAR(v.value, height_at(&s, 24.0), tol);
    /* The glide ends at the flare's start (the cyclic one, first). */
    double t0, t1;
    CHECK(measure_phase_span(m, MEASURE_PHASE_GLIDE, &t0, &t1));
    CHECK_NEAR(t1, 24.0, 0.15);
    /* Against no optimum: not known. */
    v = eval(m, MEASURE_COLLECTIVE_PULL_VS_OPTIMAL, MEASURE_PHASE_FLARE, 0, 0);
    CHECK(!v.known);
    measure_flight_destroy(m);

    /* Against an optimum that pulls 1 s later (25 ft lower): +25 ft. */
    trajectory opt;
    CHECK(trajectory_alloc(&opt, f.n) == 0);
    opt.dyn = MODEL_DYN_RIGID;
    const double h0 = height_at(&s, 0.0);
    for (int i = 0; i < f.n; i++) {
        const telemetry_row *r = &f.rows[i];
        opt.t_s[i] = r->time_since_failure_s;
        double *x = opt.x + (size_t)i * TRAJ_NX;
        x[TRAJ_Z] = h0 - r->height_m;
        x[TRAJ_U] = r->u_mps;
        x[TRAJ_W] = r->w_mps;
        x[TRAJ_PITCH] = r->pitch_rad;
        x[TRAJ_OMEGA] = r->rotor_rad_s;
        const double t = r->time_since_failure_s;
        const double c = t > 26.0 ? 4.0 + 10.0 * fmin(t - 26.0, 1.0) : 4.0 + (t < 1.8 ? 4.0 : 0.0);
        opt.u[2 * i] = units_rad(c);
    }
    const measure_context ctx = {.optimum = &opt, .optimum_height_at_failure_m = h0};
    m = measured(&f, &ctx);
    v = eval(m, MEASURE_COLLECTIVE_PULL_VS_OPTIMAL, MEASURE_PHASE_FLARE, 0, 0);
    CHECK(v.known);
    CHECK_NEAR(v.value, 25.0 * ft, 2.0 * tol);
    measure_flight_destroy(m);
    trajectory_free(&opt);
}

TEST(touchdown_and_point)
{
    /* The session's graded touchdown is what is measured; the point 40 ft past it. */
    static flight f;
    shape s = base();
    make(&f, &s);
    const double x_td = 100.0 + 20.0 * s.t_end;
    const measure_context ctx = {.has_point = true, .point_x_m = x_td + 40.0 * UNITS_M_PER_FT};
    measure_flight *m = measured(&f, &ctx);
    CHECK(measure_flight_ending(m) == MEASURE_END_TOUCHDOWN);
    measure_value v = eval(m, MEASURE_TOUCHDOWN_SINK, MEASURE_PHASE_TOUCHDOWN, 0, 0);
    CHECK_NEAR(v.value, 1.5 * UNITS_M_PER_FT, 1e-12);
    v = eval(m, MEASURE_TOUCHDOWN_SPEED, MEASURE_PHASE_TOUCHDOWN, 0, 0);
    CHECK_NEAR(v.value, 10.0 * UNITS_MPS_PER_KT, 1e-12);
    v = eval(m, MEASURE_TOUCHDOWN_ROTOR, MEASURE_PHASE_TOUCHDOWN, 0, 0);
    CHECK_NEAR(v.value, 1.0, 1e-12);
    v = eval(m, MEASURE_TOUCHDOWN_ELLIPSE, MEASURE_PHASE_TOUCHDOWN, 0, 0);
    CHECK_NEAR(v.value, f.sum.touchdown.ellipse, 0.0);
    v = eval(m, MEASURE_TOUCHDOWN_DISTANCE, MEASURE_PHASE_TOUCHDOWN, 0, 0);
    CHECK_NEAR(v.value, 40.0 * UNITS_M_PER_FT, 1e-9);
    /* No hover in a touchdown flight. */
    v = eval(m, MEASURE_HOVER_HEIGHT, MEASURE_PHASE_RECOVERY, 0, 0);
    CHECK(!v.known);
    measure_flight_destroy(m);
}

TEST(power_recovery_hover)
{
    /* A simulated failure: the throttle closed, opened at 20 s, the engine's torque back at
     * 20.5 s, then a hover at 5 ft from 24 s drifting 10 ft (3.048 m) over its 3 s. */
    static flight f;
    shape s = base();
    s.t_end = 27.0;
    make(&f, &s);
    for (int i = 0; i < f.n; i++) {
        telemetry_row *r = &f.rows[i];
        const double t = r->time_since_failure_s;
        r->throttle = t < 20.0 ? 0.0 : 1.0;
        r->engine_torque_n_m = t < 20.5 ? 0.0 : 30000.0;
        if (t >= 24.0) {
            r->height_m = 5.0 * UNITS_M_PER_FT;
            r->w_mps = 0.0;
            r->distance_m = 500.0 + 3.048 * (t - 24.0) / 3.0;
        } else if (t >= 20.0) {
            r->height_m = 5.0 * UNITS_M_PER_FT + (24.0 - t) * 2.0;
        }
    }
    memset(&f.sum.touchdown, 0, sizeof f.sum.touchdown);
    f.sum.power_recovered = f.sum.recovery_hover = true;
    f.sum.recovery_start_s = 2.0 + 24.0;
    const measure_context ctx = {.has_point = true, .point_x_m = 400.0};
    measure_flight *m = measured(&f, &ctx);
    CHECK(measure_flight_ending(m) == MEASURE_END_HOVER);
    double t;
    CHECK(measure_throttle_opened(m, &t));
    CHECK_NEAR(t, 20.0, 1e-9);
    double t0, t1;
    CHECK(measure_phase_span(m, MEASURE_PHASE_AUTOROTATION, &t0, &t1));
    CHECK_NEAR(t1, 20.5, 1e-9); /* the engine driving the rotor again */
    measure_value v = eval(m, MEASURE_HOVER_HEIGHT, MEASURE_PHASE_RECOVERY, 0, 0);
    CHECK(v.known);
    CHECK_NEAR(v.value, 5.0 * UNITS_M_PER_FT, 1e-12);
    v = eval(m, MEASURE_HOVER_DRIFT, MEASURE_PHASE_RECOVERY, 0, 0);
    CHECK_NEAR(v.value, 3.048, 1e-9);
    v = eval(m, MEASURE_HOVER_DISTANCE, MEASURE_PHASE_RECOVERY, 0, 0);
    CHECK_NEAR(v.value, 100.0, 1e-9);
    v = eval(m, MEASURE_RECOVERY_MIN_HEIGHT, MEASURE_PHASE_RECOVERY, 0, 0);
    CHECK_NEAR(v.value, 5.0 * UNITS_M_PER_FT, 1e-12);
    /* No touchdown to measure. */
    v = eval(m, MEASURE_TOUCHDOWN_SINK, MEASURE_PHASE_TOUCHDOWN, 0, 0);
    CHECK(!v.known);
    measure_flight_destroy(m);
}

TEST(grade_text_is_stable)
{
    /* The same flight gives the same text, whatever else the process did in between. */
    static flight f;
    shape s = base();
    s.dip_t0 = 12.0, s.dip_t1 = 13.0;
    make(&f, &s);
    json_t *a = grade(&f), *b = grade(&f);
    char *ta = lesson_grade_dumps(a), *tb = lesson_grade_dumps(b);
    CHECK(ta && tb && strcmp(ta, tb) == 0);
    /* Rounded: no more than LESSON_GRADE_DIGITS decimals in any number. */
    CHECK(ta && strstr(ta, "\"measured\":0.925") != NULL);
    free(ta);
    free(tb);
    json_decref(a);
    json_decref(b);
}

int main(void)
{
    RUN(entry_delay_on_a_ramp);
    RUN(airspeed_ramp_mean_and_band);
    RUN(excursion_shorter_and_longer_than_its_allowance);
    RUN(many_brief_excursions_are_consistent);
    RUN(gate_on_a_descent);
    RUN(low_rotor_recovery_time);
    RUN(flare_pull_and_level_off);
    RUN(touchdown_and_point);
    RUN(power_recovery_hover);
    RUN(grade_text_is_stable);
    return TESTKIT_DONE();
}
