/* test_skids.c: the light trainer's skids (scenarios/helicopters/r22.json) on the ground: a
 * level drop, a run-on landing sliding with friction, a nose-low touchdown and a tail-rotor
 * guard strike, first as ODE contacts in the world (the physics), then as whole touchdowns
 * through the session (the verdicts, judged for skids), and the S-58's wheels untouched by it.
 *
 * The R22's skids (heli_gear_contacts): toes 1.415 m ahead of the c.g., heels 0.585 m behind,
 * both 1.008 m down (tube centre 0.983 m, radius 0.025 m), 110000 N/m and 4000 N s/m per skid
 * end (two ends per contact: 220000 N/m), friction 0.4; the tail-rotor guard 4.555 m behind and
 * 0.25 m below the c.g., 0.758 m above the skids' bottoms: with the heels on the ground it
 * touches at atan(0.758 / 3.97) = 10.8 deg nose-up. */
#include "testkit.h"

#include <stdlib.h>

#include "trainer_testkit.h"

#include "sim/model/trim.h"
#include "sim/model/units.h"
#include "sim/world/session.h"

static heli_params r22(void)
{
    const heli_params p = tk_r22();
    CHECK(p.gear_kind == HELI_GEAR_SKIDS);
    return p;
}

/* ---- The world: contacts, springs and friction ---- */

typedef struct drop {
    world *w;
    double collective_rad;
} drop;

/* A world at wheel height h (skid bottoms at zero pitch), the engine failed at the start, the
 * rotor at its nominal speed. */
static world *make_world(const heli_params *p, double h, double u, double w, double pitch)
{
    world_def def;
    world_def_default(&def);
    model_init(&def.model, p, 1.225, NULL);
    def.height_m = h;
    def.initial = (model_state){
        .u_mps = u, .w_mps = w, .pitch_rad = pitch, .omega_rad_s = p->rotor_speed_rad_s};
    char err[256];
    world *wd = world_create(&def, err, sizeof err);
    CHECK_MSG(wd != NULL, "%s", err);
    if (wd) world_fail_engine(wd);
    return wd;
}

/* The contact force on the body in the last step, horizontal and vertical (N): the body's
 * acceleration less the model's forces (world.c applies m du, m (g - dw) and ODE adds gravity
 * and the contacts). */
static void contact_force(const heli_params *p, const world_snapshot *before,
                          const world_snapshot *after, double dt, double *fx, double *fy)
{
    const double m = p->mass_kg;
    *fx = m * ((after->s.u_mps - before->s.u_mps) / dt - after->eval.du);
    *fy = after->gear_force_n;
}

TEST(level_drop_onto_both_skid_ends)
{
    /* A level drop at the 8 ft/s limit sink rate from just above the ground, collective at the
     * lower stop. The toes and heels (their bottoms level) touch in the same step, the guard
     * never; the skids absorb it in about w sqrt(m/k) = 2.44 sqrt(621.4/440000) = 9.2 cm (k the
     * four ends together; the rotor's thrust and the dampers take some of it: within 0.5 to
     * 1.15 of that), the attitude stays within 3 deg, and at rest (3 s) it sits on the skids
     * with the heels' spheres deeper (the c.g. 0.585 m from the heels, 1.415 m from the toes). */
    const heli_params p = r22();
    world *w = make_world(&p, 0.005, 0.0, 8.0 * UNITS_MPS_PER_FPS, 0.0);
    if (!w) return;
    double t_main = -1.0, t_tail = -1.0, deepest = 0.0, pitch_max = 0.0;
    bool guard = false;
    for (int i = 0; i < 3000; i++) {
        CHECK_MSG(world_step(w, p.collective_min_rad, 0.0) == WORLD_OK, "%s", world_message(w));
        const world_snapshot *sn = world_get(w);
        if (sn->main_contact && t_main < 0.0) t_main = sn->t_s;
        if (sn->tail_contact && t_tail < 0.0) t_tail = sn->t_s;
        guard |= sn->guard_contact;
        deepest = fmax(deepest, sn->gear_compression_m);
        pitch_max = fmax(pitch_max, fabs(sn->s.pitch_rad));
    }
    const world_snapshot *sn = world_get(w);
    printf("drop: toes at %.3f s, heels at %.3f s, deepest %.4f m, |pitch| <= %.2f deg, at rest "
           "w %.4f m/s, h %.4f m\n",
           t_main, t_tail, deepest, units_deg(pitch_max), sn->s.w_mps, sn->height_m);
    CHECK(t_main > 0.0 && fabs(t_main - t_tail) < 1e-9);
    CHECK(!guard);
    const double spring =
        8.0 * UNITS_MPS_PER_FPS * sqrt(p.mass_kg / (8.0 * p.skids.stiffness_n_per_m / 2.0));
    CHECK_MSG(deepest > 0.5 * spring && deepest < 1.15 * spring, "deepest %.4f against %.4f m",
              deepest, spring);
    CHECK(pitch_max < units_rad(3.0));
    CHECK(fabs(sn->s.w_mps) < 0.02 && fabs(sn->s.u_mps) < 0.02);
    CHECK(sn->main_contact && sn->tail_contact);
    world_destroy(w);
}

TEST(run_on_slides_with_coulomb_friction)
{
    /* Level on the ground at 15 kt, collective at the lower stop: the skids slide with the
     * friction of steel on a hard surface, the horizontal contact force mu times the vertical
     * one (ODE's friction pyramid, dContactApprox1: exact for this planar slide) wherever it
     * slides (u above 0.3 m/s and both contacts loaded): within 2 %. It stops within the
     * distance of a slide at mu g less the rotor's lift (at least u^2 / (2 mu g) = 7.6 m) and
     * within 25 m, level (no nose-over: mu times the c.g.'s 1.0 m height is under the toes'
     * 1.4 m lever), the guard clear. */
    const heli_params p = r22();
    const double u0 = 15.0 * UNITS_MPS_PER_KT;
    world *w = make_world(&p, 0.0, u0, 0.0, 0.0);
    if (!w) return;
    const double dt = 0.001, mu = p.skids.friction_coeff;
    double worst = 0.0, x_stop = -1.0, pitch_min = 0.0;
    int sliding = 0;
    bool guard = false;
    for (int i = 0; i < 8000; i++) {
        const world_snapshot before = *world_get(w);
        CHECK_MSG(world_step(w, p.collective_min_rad, 0.0) == WORLD_OK, "%s", world_message(w));
        const world_snapshot *sn = world_get(w);
        guard |= sn->guard_contact;
        pitch_min = fmin(pitch_min, sn->s.pitch_rad);
        double fx, fy;
        contact_force(&p, &before, sn, dt, &fx, &fy);
        if (i > 200 && sn->s.u_mps > 0.3 && sn->main_contact && sn->tail_contact && fy > 500.0) {
            worst = fmax(worst, fabs(-fx / fy - mu) / mu);
            sliding++;
        }
        if (x_stop < 0.0 && sn->s.u_mps < 0.01) x_stop = sn->s.x_m;
    }
    printf("run-on: %d sliding steps, friction off mu by %.2f %% at most, stopped after %.2f m, "
           "pitch >= %.2f deg\n",
           sliding, 100.0 * worst, x_stop, units_deg(pitch_min));
    CHECK(sliding > 500);
    CHECK_MSG(worst < 0.02, "friction ratio off by %.3f", worst);
    CHECK(x_stop > u0 * u0 / (2.0 * mu * HELI_G_MPS2) && x_stop < 25.0);
    CHECK(pitch_min > units_rad(-3.0));
    CHECK(!guard);
    world_destroy(w);
}

/* Flies from a touchdown attitude with the collective at the lower stop and the cyclic
 * holding the attitude it had, and reports the lowest and highest pitch and whether the guard
 * touched. */
static void touch_at_pitch(const heli_params *p, double pitch, double sink, double *lo, double *hi,
                           bool *guard, bool *toes_first)
{
    /* The lowest contact's bottom just above the ground at this attitude. */
    const double h = -world_wheel_clearance_m(p, 0.0, pitch, NULL) + 0.002;
    world *w = make_world(p, h, 5.0, sink, pitch);
    *lo = *hi = pitch;
    *guard = false;
    *toes_first = false;
    if (!w) return;
    bool touched = false;
    for (int i = 0; i < 2500; i++) {
        CHECK_MSG(world_step(w, p->collective_min_rad, 0.0) == WORLD_OK, "%s", world_message(w));
        const world_snapshot *sn = world_get(w);
        if (!touched && (sn->main_contact || sn->tail_contact || sn->guard_contact)) {
            touched = true;
            *toes_first = sn->main_contact && !sn->tail_contact;
        }
        *guard |= sn->guard_contact;
        *lo = fmin(*lo, sn->s.pitch_rad);
        *hi = fmax(*hi, sn->s.pitch_rad);
    }
    world_destroy(w);
}

TEST(nose_low_touchdown_rocks_back_onto_the_heels)
{
    /* Toes first at 4 deg nose-down and 1 m/s: the toes' reaction, 1.4 m ahead of the c.g.,
     * pitches the nose up against the friction's nose-down moment (0.4 x 1.0 m): the skids
     * come level, the heels down, and the attitude never goes further nose-down than 1 deg
     * past where it touched. */
    const heli_params p = r22();
    double lo, hi;
    bool guard, toes;
    touch_at_pitch(&p, units_rad(-4.0), 1.0, &lo, &hi, &guard, &toes);
    printf("nose-low: pitch %.2f to %.2f deg, toes first %d\n", units_deg(lo), units_deg(hi), toes);
    CHECK(toes);
    CHECK(lo > units_rad(-5.0));
    CHECK(hi > units_rad(-1.0)); /* level again, the heels down */
    CHECK(!guard);
}

TEST(tail_guard_strikes_beyond_its_angle)
{
    /* The guard touches the ground with the heels down beyond 10.8 deg nose-up: at 13 deg it
     * is the first contact; at 9 deg the heels touch first and the guard stays clear. */
    const heli_params p = r22();
    const double dz = p.skids.z_m + p.skids.tube_radius_m - p.skids.guard_z_m;
    const double angle = atan(dz / (p.skids.rear_x_m - p.skids.guard_x_m));
    CHECK_NEAR(units_deg(angle), 10.81, 0.01);
    double lo, hi;
    bool guard, toes;
    touch_at_pitch(&p, units_rad(13.0), 1.0, &lo, &hi, &guard, &toes);
    CHECK(guard);
    touch_at_pitch(&p, units_rad(9.0), 1.0, &lo, &hi, &guard, &toes);
    printf("heels first at 9 deg: pitch %.2f to %.2f deg, guard %d\n", units_deg(lo), units_deg(hi),
           guard);
    CHECK(!guard);
}

/* ---- The session: touchdowns judged for skids ---- */

/* A pilot for the touchdown cases: powered, the trim; after the failure the collective
 * collective_rad (or held at trim if negative) and the cyclic flying the attitude pitch_rad
 * (the flight-test pilot's attitude loop: 0.5 rad per rad, 0.3 s of rate), and on the ground
 * ground_pitch_rad with the collective at ground_collective_rad (NAN: as in the air). */
typedef struct att_pilot {
    double collective_rad, pitch_rad, ground_pitch_rad, ground_collective_rad;
} att_pilot;

static int att_controls(void *self, const pilot_obs *o, double *th0, double *ths)
{
    const att_pilot *a = self;
    const world_snapshot *sn = o->snap;
    double target = o->engine_failed ? a->pitch_rad : o->trim_pitch_rad;
    if (o->on_ground && !isnan(a->ground_pitch_rad)) target = a->ground_pitch_rad;
    *th0 =
        o->engine_failed && a->collective_rad >= 0.0 ? a->collective_rad : o->trim_collective_rad;
    if (o->on_ground && !isnan(a->ground_collective_rad)) *th0 = a->ground_collective_rad;
    *ths = o->trim_cyclic_rad + 0.5 * (target - sn->s.pitch_rad) - 0.3 * sn->s.q_rad_s;
    return 0;
}

static session_summary touchdown(double height_ft, double speed_kt, att_pilot a)
{
    scenario sc;
    const heli_params heli = r22();
    scenario_defaults(&sc, &heli);
    strcpy(sc.path, "(test)");
    sc.initial_height_m = height_ft * UNITS_M_PER_FT;
    sc.initial_speed_mps = speed_kt * UNITS_MPS_PER_KT;
    sc.failure_kind = SCENARIO_FAILURE_AT_TIME;
    sc.failure_time_s = 0.2;
    sc.time_limit_s = 20.0;
    pilot pl = {.name = "attitude", .self = &a, .controls = att_controls};
    session_def d;
    session_def_default(&d);
    d.sc = &sc;
    d.pilot = &pl;
    d.telemetry_every = 0;
    char msg[256];
    session_summary sum;
    memset(&sum, 0, sizeof sum);
    session *s = session_create(&d, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    if (!s) return sum;
    CHECK(session_run(s) == SESSION_DONE);
    sum = *session_get_summary(s);
    session_destroy(s);
    printf("  %3.0f ft %3.0f kt -> %s: %s; ground run %.2f m\n", height_ft, speed_kt,
           touchdown_verdict_name(sum.touchdown.verdict), sum.touchdown.reason, sum.ground_run_m);
    return sum;
}

TEST(session_judges_skid_touchdowns)
{
    /* A level drop from a 1 ft hover (the collective held): a safe vertical touchdown with no
     * ground run to speak of. */
    session_summary s = touchdown(1.0, 0.0, (att_pilot){-1.0, 0.0, NAN, NAN});
    CHECK(s.touchdown.verdict == TOUCHDOWN_SAFE);
    CHECK(fabs(s.ground_run_m) < 0.5);
    /* A run-on landing at 15 kt from 2 ft, level: safe (inside 20 kt and 8 ft/s), a slide of
     * several metres. */
    s = touchdown(2.0, 15.0, (att_pilot){-1.0, 0.0, NAN, NAN});
    CHECK(s.touchdown.verdict == TOUCHDOWN_SAFE);
    CHECK(s.touchdown.u_mps > 5.0);
    CHECK(s.ground_run_m > 5.0);
    /* Nose low: toes first at 8 deg nose-down, beyond the 5 deg limit. */
    s = touchdown(4.0, 15.0, (att_pilot){-1.0, units_rad(-8.0), NAN, NAN});
    CHECK(s.touchdown.verdict == TOUCHDOWN_CRASH);
    CHECK_MSG(strstr(s.touchdown.reason, "toes first") != NULL, "%s", s.touchdown.reason);
    /* Nose high: the guard first at 14 deg. */
    s = touchdown(4.0, 0.0, (att_pilot){-1.0, units_rad(14.0), NAN, NAN});
    CHECK(s.touchdown.verdict == TOUCHDOWN_CRASH);
    CHECK_MSG(strstr(s.touchdown.reason, "guard") != NULL, "%s", s.touchdown.reason);
    /* Level at 15 kt, then full aft cyclic and the collective up in the slide ("never stop
     * the ground run with aft cyclic"): the guard strikes in the ground run, a crash after a
     * safe touchdown. */
    const heli_params p = r22();
    s = touchdown(2.0, 15.0, (att_pilot){-1.0, 0.0, units_rad(30.0), p.collective_max_rad});
    CHECK(s.touchdown.verdict == TOUCHDOWN_CRASH);
    CHECK_MSG(strstr(s.touchdown.reason, "in the ground run") != NULL, "%s", s.touchdown.reason);
}

int main(void)
{
    CHECK(world_system_init() == 0);
    RUN(level_drop_onto_both_skid_ends);
    RUN(run_on_slides_with_coulomb_friction);
    RUN(nose_low_touchdown_rocks_back_onto_the_heels);
    RUN(tail_guard_strikes_beyond_its_angle);
    RUN(session_judges_skid_touchdowns);
    world_system_close();
    return TESTKIT_DONE();
}
