/* test_session.c: whole flights through the session: the flight-test pilot's power failure
 * at 70 kt and 400 ft checked for physical sense, the touchdown grades, and determinism. */
#include "testkit.h"

#include <stdlib.h>

#include "input/pilots.h"
#include "scen_util.h"
#include "sim/model/trim.h"
#include "sim/world/session.h"

typedef struct trace {
    int n, cap;
    telemetry_row *rows;
} trace;

static void on_row(void *ctx, const telemetry_row *r)
{
    trace *t = ctx;
    if (t->n == t->cap) {
        t->cap = t->cap ? 2 * t->cap : 4096;
        t->rows = realloc(t->rows, (size_t)t->cap * sizeof *t->rows);
    }
    t->rows[t->n++] = *r;
}

static session_status fly(const scenario *sc, const char *who, int every, trace *tr,
                          session_summary *sum)
{
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    pilot pl;
    char msg[256];
    int rc = !strcmp(who, "hold")
                 ? pilot_hold_create(&pl, msg, sizeof msg)
                 : pilot_flight_test_create(&pl, &sc->flight_test, &m, msg, sizeof msg);
    CHECK_MSG(rc == 0, "%s", msg);
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.pilot = &pl;
    d.telemetry_every = every;
    d.on_row = tr ? on_row : NULL;
    d.row_ctx = tr;
    session *s = session_create(&d, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    if (!s) return SESSION_ERROR;
    const session_status st = session_run(s);
    *sum = *session_get_summary(s);
    session_destroy(s);
    pilot_destroy(&pl);
    return st;
}

TEST(flight_test_pilot_default_failure)
{
    scenario sc;
    scen_make(&sc, 400, 70, 0);
    trace tr = {0};
    session_summary sum;
    CHECK(fly(&sc, "flight-test", 1, &tr, &sum) == SESSION_DONE);
    const double om0 = sc.heli.rotor_speed_rad_s;
    /* 1. Rotor speed decays after the failure: the trim torque (475 kW at 70 kt) is gone and
     *    the collective is held for 0.5 s; with I_R = 7107 kg m^2 the initial decay is
     *    Q/I_R ~ 2.7 rad/s^2 (11 %/s), so the minimum lies between 80 and 95 %. */
    double min_early = 2.0, t_min = 0;
    for (int i = 0; i < tr.n; i++) {
        const telemetry_row *r = &tr.rows[i];
        if (r->time_since_failure_s > 0 && r->time_since_failure_s < 4.0 &&
            r->rotor_rad_s / om0 < min_early) {
            min_early = r->rotor_rad_s / om0;
            t_min = r->time_since_failure_s;
        }
    }
    CHECK(min_early > 0.80 && min_early < 0.95);
    CHECK(t_min >
          0.5); /* it keeps falling through the delay, recovers once the collective is down */
    /* 2. ...and recovers in the glide: within 5 % of nominal 8 s after the failure. */
    const telemetry_row *glide = NULL, *flare_start = NULL;
    for (int i = 0; i < tr.n; i++)
        if (tr.rows[i].time_since_failure_s >= 8.0) {
            glide = &tr.rows[i];
            break;
        }
    CHECK(glide != NULL);
    if (glide) CHECK_NEAR(glide->rotor_rad_s / om0, 1.0, 0.05);
    /* 3. The steady glide's rate of descent is the model's autorotation at that speed (within
     *    5 %), which is 1500-1700 ft/min at 50-60 kt: the S-58's published autorotative
     *    descent is of this order (about 1500-1800 ft/min). Sampled 1 s before the flare. */
    for (int i = 1; i < tr.n; i++)
        if (tr.rows[i].height_m < 80 * UNITS_M_PER_FT && tr.rows[i].engine_failed > 0) {
            flare_start = &tr.rows[i];
            break;
        }
    CHECK(flare_start != NULL);
    if (!flare_start) return;
    const telemetry_row *steady = NULL;
    for (int i = 0; i < tr.n; i++)
        if (tr.rows[i].time_s >= flare_start->time_s - 1.0) {
            steady = &tr.rows[i];
            break;
        }
    model m;
    model_init(&m, &sc.heli, 1.225, NULL);
    trim_result ar;
    trim_request rq = {.speed_mps = steady->u_mps, .autorotation = 1};
    CHECK(trim_solve(&m, &rq, &ar, NULL, 0) == TRIM_OK);
    CHECK_REL(steady->w_mps, ar.descent_rate_mps, 0.05);
    CHECK(units_fpm(steady->w_mps) > 1400 && units_fpm(steady->w_mps) < 1900);
    /* 4. The flare trades speed for rotor speed and lift: speed falls by more than half, the
     *    rotor speeds up above its glide value and the load factor exceeds 1.1. */
    double rotor_max = 0, n_max = 0;
    for (int i = 0; i < tr.n; i++) {
        const telemetry_row *r = &tr.rows[i];
        if (r->time_s >= flare_start->time_s && r->time_s < sum.touchdown.t_s) {
            rotor_max = fmax(rotor_max, r->rotor_rad_s);
            n_max = fmax(n_max, r->load_factor);
        }
    }
    CHECK(sum.touchdown.u_mps < 0.5 * flare_start->u_mps);
    CHECK(rotor_max > steady->rotor_rad_s * 1.005);
    CHECK(n_max > 1.1);
    /* 5. And the good pilot survives it. */
    CHECK_STR(touchdown_verdict_name(sum.touchdown.verdict), "safe");
    printf("touchdown %.1f ft/s, %.0f mph, pitch %.1f deg, rotor %.0f %%, E = %.3f\n",
           sum.touchdown.w_mps / UNITS_MPS_PER_FPS, sum.touchdown.u_mps / UNITS_MPS_PER_MPH,
           units_deg(sum.touchdown.pitch_rad), 100 * sum.touchdown.omega_rad_s / om0,
           sum.touchdown.ellipse);
    free(tr.rows);
}

TEST(hold_pilot_hover_30ft_crashes)
{
    /* Frozen controls from a 30 ft hover: MODEL 16.5 gives z = 3.37 m at 2 s and an
     * accelerating fall; 9.1 m are gone after about 3 s at some 7 m/s, far beyond 8 ft/s. */
    scenario sc;
    scen_make(&sc, 30, 0, 0);
    sc.failure_time_s = 0.0;
    session_summary sum;
    CHECK(fly(&sc, "hold", 0, NULL, &sum) == SESSION_DONE);
    CHECK_STR(touchdown_verdict_name(sum.touchdown.verdict), "crash");
    CHECK(sum.touchdown.t_s > 2.0 && sum.touchdown.t_s < 4.0);
    CHECK(sum.touchdown.w_mps > 5.0);
}

/* A pilot that lowers the collective fully at once, failure or not. */
static int lowest_collective(void *self, const pilot_obs *obs, double *collective_rad,
                             double *cyclic_rad)
{
    (void)self;
    *collective_rad = obs->heli->collective_min_rad;
    *cyclic_rad = obs->trim_cyclic_rad;
    return 0;
}

TEST(no_touchdown_before_the_failure)
{
    /* A start with a wheel in the ground at the trim attitude: hovering trims 1.09 deg nose up,
     * which lowers the tail wheel 7.3 m aft by 0.139 m (0.46 ft), so 0.3 ft is in the ground. */
    scenario sc;
    scen_make(&sc, 0.3, 0, 0);
    sc.initial_height_line = 8;
    pilot pl;
    char msg[256];
    CHECK(pilot_hold_create(&pl, msg, sizeof msg) == 0);
    session_def d;
    session_def_default(&d);
    d.sc = &sc;
    d.pilot = &pl;
    file_error bad;
    file_error_clear(&bad);
    d.bad_input = &bad;
    session *s = session_create(&d, msg, sizeof msg);
    CHECK(s == NULL);
    session_destroy(s);
    CHECK_MSG(strstr(msg, "tail wheel") != NULL, "%s", msg);
    CHECK_STR(bad.field, "initial.height_ft");
    CHECK(bad.line == 8);
    CHECK_MSG(strstr(bad.allowed, "more than 0.45") == bad.allowed, "%s", bad.allowed);
    /* 0.6 ft clears it. */
    sc.initial_height_m = 0.6 * UNITS_M_PER_FT;
    s = session_create(&d, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    session_destroy(s);
    pilot_destroy(&pl);

    /* A pilot that descends before the failure (a recording can): the gear contact is no
     * power-failure landing, and the run stops without a verdict (it used to be graded, with
     * a negative time since the failure). */
    scen_make(&sc, 20, 0, 0);
    sc.failure_time_s = 30.0;
    pl = (pilot){.name = "down", .controls = lowest_collective};
    d.sc = &sc;
    d.pilot = &pl;
    s = session_create(&d, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    if (s) {
        CHECK(session_run(s) == SESSION_ERROR);
        const session_summary *sum = session_get_summary(s);
        CHECK(sum->touchdown.verdict == TOUCHDOWN_NONE);
        CHECK(sum->failure_time_s < 0.0);
        CHECK_MSG(strstr(sum->message, "before the power failure (due at 30.000 s)") != NULL, "%s",
                  sum->message);
        /* From 20 ft at the lowest collective the ground is 1 to 5 s away. */
        CHECK(sum->end_time_s > 1.0 && sum->end_time_s < 5.0);
    }
    session_destroy(s);
}

TEST(crash_rollouts_finish)
{
    /* Hard crashes roll on all three wheels at 37 m/s; with the two main wheels as two ODE
     * contacts (identical rows but for the roll the Plane2D joint holds) ODE's LCP solver
     * failed now and then ("LCP internal error, s <= 0"): with the tail wheel 3.5 m aft, 20.9 s
     * into the hold pilot's fall from 400 ft and 70 kt, and in 5 of 160 runs of the shipped
     * scenarios across tail positions. The run must end DONE with its crash graded. */
    static const double tails[] = {-7.3, -5.0, -4.0, -3.5};
    for (size_t i = 0; i < sizeof tails / sizeof tails[0]; i++) {
        scenario sc;
        scen_make(&sc, 400, 70, 0);
        sc.heli.tail_gear_x_m = tails[i];
        session_summary sum;
        const session_status st = fly(&sc, "hold", 0, NULL, &sum);
        CHECK_MSG(st == SESSION_DONE, "tail wheel at %g m: %s", tails[i], sum.message);
        CHECK(sum.touchdown.verdict == TOUCHDOWN_CRASH);
    }
}

TEST(determinism)
{
    /* The same scenario and pilot give bit-identical telemetry, however often the rows are
     * consumed; and the hash is pinned, so that any change to the physics is noticed (update
     * the constant only together with the change that moves it, and say why). */
    scenario sc;
    scen_make(&sc, 400, 70, 0);
    session_summary a, b, c;
    fly(&sc, "flight-test", 0, NULL, &a);
    trace tr = {0};
    fly(&sc, "flight-test", 1, &tr, &b);
    fly(&sc, "flight-test", 0, NULL, &c);
    CHECK(a.telemetry_hash == b.telemetry_hash);
    CHECK(a.telemetry_hash == c.telemetry_hash);
    CHECK(a.steps == b.steps);
    printf("telemetry hash %016llx over %ld steps\n", (unsigned long long)a.telemetry_hash,
           a.steps);
    /* Same in the RelWithDebInfo and the ASan+UBSan builds (-ffp-contract=off, no fast-math). */
    /* Moved from a7c320405b6d8c0d when the two main wheels became one contact (world.c): the
     * same physics, other rounding from the touchdown on (the verdict and figures are the
     * same to the printed digits). */
    CHECK_MSG(a.telemetry_hash == 0x86dc8b023aad1c01ULL, "hash %016llx moved",
              (unsigned long long)a.telemetry_hash);
    free(tr.rows);
}

TEST(touchdown_grades)
{
    heli_params p;
    heli_params_s58(&p);
    touchdown_result r;
    const double om = p.rotor_speed_rad_s, fps = UNITS_MPS_PER_FPS, mph = UNITS_MPS_PER_MPH;
    touchdown_grade(&p, 0, 20 * mph, 5 * fps, 0.05, om, &r);
    CHECK(r.verdict == TOUCHDOWN_SAFE);
    CHECK_NEAR(r.ellipse, (20.0 / 30) * (20.0 / 30) + (5.0 / 8) * (5.0 / 8), 1e-12);
    touchdown_grade(&p, 0, 0, 8.0 * fps, 0, om, &r); /* on the limit */
    CHECK(r.verdict == TOUCHDOWN_SAFE);
    touchdown_grade(&p, 0, 0, 8.5 * fps, 0, om, &r);
    CHECK(r.verdict == TOUCHDOWN_HARD);
    CHECK(strstr(r.reason, "8.5 ft/s") != NULL);
    touchdown_grade(&p, 0, 25 * mph, 6 * fps, 0, om, &r); /* E = 1.257 */
    CHECK(r.verdict == TOUCHDOWN_HARD);
    touchdown_grade(&p, 0, 0, 12.0 * fps, 0, om, &r); /* E = 2.25: the ultimate factor */
    CHECK(r.verdict == TOUCHDOWN_HARD);
    touchdown_grade(&p, 0, 0, 12.1 * fps, 0, om, &r);
    CHECK(r.verdict == TOUCHDOWN_CRASH);
    touchdown_grade(&p, 0, 10 * mph, 3 * fps, units_rad(14), om, &r);
    CHECK(r.verdict == TOUCHDOWN_CRASH);
    CHECK(strstr(r.reason, "tail strike") != NULL);
    touchdown_grade(&p, 0, 10 * mph, 3 * fps, units_rad(-7), om, &r);
    CHECK(r.verdict == TOUCHDOWN_CRASH);
    touchdown_grade(&p, 0, 10 * mph, 3 * fps, 0, 0.65 * om, &r);
    CHECK(r.verdict == TOUCHDOWN_CRASH);
    CHECK(strstr(r.reason, "65 %") != NULL);
    touchdown_grade(&p, 0, -3.0, 3 * fps, 0, om, &r);
    CHECK(r.verdict == TOUCHDOWN_HARD);
    CHECK(strstr(r.reason, "backwards") != NULL);
}

int main(void)
{
    CHECK(world_system_init() == 0);
    RUN(flight_test_pilot_default_failure);
    RUN(hold_pilot_hover_30ft_crashes);
    RUN(no_touchdown_before_the_failure);
    RUN(crash_rollouts_finish);
    RUN(determinism);
    RUN(touchdown_grades);
    world_system_close();
    return TESTKIT_DONE();
}
