/* test_pilot_optimal: the optimal pilot's law (input/pilot_optimal.c) on a made-up ghost, a
 * steady descent (60 kt, 10 m/s down, 3 deg nose-up, the rotor at 100 %, collective 10 deg and
 * cyclic 1 deg; 20 deg nose-up from 19.5 s), against the gains its header states: before the
 * failure it holds the trim attitude (0.5 rad of cyclic a rad); it holds its controls through the
 * reaction delay; on the ghost's state it flies the ghost's controls; sinking 1 m/s faster raises
 * the collective by 1.5 deg; 2 m/s too fast raises the nose by 1 deg (0.5 deg of cyclic); a rotor
 * short of its 75 % floor takes 0.3 and 2 rad of collective per unit of speed ratio off; near the
 * ground the attitude cap keeps the nose below the ghost's; on the ground the lever goes down over
 * 1 s. The end-to-end landings (tests/app, tests/replay) remain the test of its tuning. */
#include "testkit.h"

#include "input/pilots.h"
#include "sim/model/units.h"

static heli_params p;
static trajectory ghost;
static const double H_FAIL = 300.0, U = 30.87, W = 10.0;
static const double TH0 = 10.0 * UNITS_RAD_PER_DEG, THS = 1.0 * UNITS_RAD_PER_DEG;
static const double PITCH = 3.0 * UNITS_RAD_PER_DEG, FLARE = 20.0 * UNITS_RAD_PER_DEG;

static void make_ghost(void)
{
    heli_params_s58(&p);
    CHECK(trajectory_alloc(&ghost, 301) == 0);
    ghost.dyn = MODEL_DYN_RIGID;
    for (int i = 0; i < ghost.n; i++) {
        const double t = 0.1 * i;
        ghost.t_s[i] = t;
        double *x = ghost.x + i * TRAJ_NX;
        x[TRAJ_Z] = W * t;
        x[TRAJ_U] = U;
        x[TRAJ_W] = W;
        x[TRAJ_PITCH] = t >= 19.5 ? FLARE : PITCH; /* a flare from 19.5 s */
        x[TRAJ_Q] = 0.0;
        x[TRAJ_OMEGA] = p.rotor_speed_rad_s;
        ghost.u[2 * i] = TH0;
        ghost.u[2 * i + 1] = THS;
    }
    trajectory_integrate_distance(&ghost);
}

/* The helicopter on the ghost at t since the failure, then the changes asked. */
typedef struct situation {
    double t_since;
    bool failed, on_ground;
    double dw, du, dh, dpitch, omega_ratio;
    bool at_height; /* at height, not the ghost's */
    double height;
} situation;

static void fly(pilot *pl, const situation *s, double *th0, double *ths)
{
    static world_snapshot sn;
    memset(&sn, 0, sizeof sn);
    sn.s.u_mps = U + s->du;
    sn.s.w_mps = W + s->dw;
    sn.s.pitch_rad = PITCH + s->dpitch;
    sn.s.omega_rad_s = (s->omega_ratio > 0 ? s->omega_ratio : 1.0) * p.rotor_speed_rad_s;
    sn.height_m = s->at_height ? s->height : H_FAIL - W * s->t_since + s->dh;
    sn.collective_rad = TH0;
    sn.eval.alpha_e_rad = 5.0 * UNITS_RAD_PER_DEG; /* far from the 12 deg limit */
    const pilot_obs obs = {.t_s = 2.0 + s->t_since,
                           .step_s = 0.001,
                           .t_since_failure_s = s->t_since,
                           .engine_failed = s->failed,
                           .pilot_delay_s = 0.5,
                           .snap = &sn,
                           .heli = &p,
                           .trim_collective_rad = 0.14,
                           .trim_cyclic_rad = -0.03,
                           .trim_pitch_rad = -0.03,
                           .on_ground = s->on_ground};
    CHECK(pl->controls(pl->self, &obs, th0, ths) == 0);
}

static pilot fresh(void)
{
    pilot pl;
    char msg[128];
    CHECK(pilot_optimal_create(&pl, &ghost, H_FAIL, &p, msg, sizeof msg) == 0);
    return pl;
}

TEST(powered_and_the_delay)
{
    pilot pl = fresh();
    double th0, ths;
    /* Powered: trim collective; 0.1 rad nose-up above the trim attitude: 0.05 rad forward. */
    situation s = {.t_since = -1.0, .dpitch = -0.03 - PITCH + 0.1};
    fly(&pl, &s, &th0, &ths);
    CHECK_NEAR(th0, 0.14, 1e-12);
    CHECK_NEAR(ths, -0.03 - 0.5 * 0.1, 1e-12);
    /* The delay: what it flew at the failure, whatever the state does. */
    const double held0 = th0, held1 = ths;
    situation d = {.t_since = 0.2, .failed = true, .dw = 5.0, .dpitch = 0.3};
    fly(&pl, &d, &th0, &ths);
    CHECK(th0 == held0 && ths == held1);
    pilot_destroy(&pl);
}

TEST(tracks_the_ghost_with_the_stated_gains)
{
    pilot pl = fresh();
    double th0, ths, a0, as;
    situation base = {.t_since = 5.0, .failed = true};
    fly(&pl, &(situation){.t_since = 0.0, .failed = true}, &th0, &ths); /* past the delay */
    fly(&pl, &base, &a0, &as);
    CHECK_NEAR(a0, TH0, 1e-12); /* on the ghost: its controls */
    CHECK_NEAR(as, THS, 1e-12);
    situation sink = base;
    sink.dw = 1.0;
    fly(&pl, &sink, &th0, &ths);
    CHECK_NEAR(th0 - TH0, 1.5 * UNITS_RAD_PER_DEG, 1e-12);
    situation fast = base;
    fast.du = 2.0;
    fly(&pl, &fast, &th0, &ths);
    CHECK_NEAR(ths - THS, 0.5 * 1.0 * UNITS_RAD_PER_DEG, 1e-12);
    CHECK_NEAR(th0, TH0, 1e-12);
    situation high = base;
    high.dh = 5.0; /* 5 m above the ghost: 1 deg less collective */
    fly(&pl, &high, &th0, &ths);
    CHECK_NEAR(th0 - TH0, -0.2 * 5.0 * UNITS_RAD_PER_DEG, 1e-12);
    /* The rotor 24 % slow, then 25.2 % (0.2 % short of the 75 % floor): 0.3 a unit of speed ratio,
     * and 12 more below the floor (not 1 % short: the lever would meet its stop). */
    situation slow = base;
    slow.omega_ratio = 0.76;
    fly(&pl, &slow, &th0, &ths);
    CHECK_NEAR(th0 - TH0, -0.3 * 0.24, 1e-12);
    slow.omega_ratio = 0.748;
    fly(&pl, &slow, &th0, &ths);
    CHECK_NEAR(th0 - TH0, -0.3 * 0.252 - 12.0 * 0.002, 1e-12);
    pilot_destroy(&pl);
}

TEST(cap_near_the_ground_and_the_ground)
{
    /* 1.5 m up, the ghost flaring to 20 deg: that would put the tail wheel into the ground, so
     * the cap commands at most 9 deg and the cyclic is less aft than the tracking law's. */
    pilot pl = fresh();
    double th0, ths;
    fly(&pl, &(situation){.t_since = 0.0, .failed = true}, &th0, &ths);
    situation low = {.t_since = 20.0, .failed = true, .at_height = true, .height = 1.5};
    fly(&pl, &low, &th0, &ths);
    const double track_would = THS + 0.5 * (FLARE - PITCH);
    CHECK_MSG(ths < track_would - 2.0 * UNITS_RAD_PER_DEG, "cyclic %.3f deg, tracking %.3f deg",
              units_deg(ths), units_deg(track_would));
    /* On the ground: the lever from where it was to full down over 1 s. */
    situation g = {.t_since = 22.0, .failed = true, .on_ground = true, .at_height = true};
    double first, dummy;
    fly(&pl, &g, &first, &dummy);
    g.t_since = 22.5;
    fly(&pl, &g, &th0, &ths);
    CHECK_NEAR(th0, first + 0.5 * (p.collective_min_rad - first), 1e-12);
    g.t_since = 23.5;
    fly(&pl, &g, &th0, &ths);
    CHECK_NEAR(th0, p.collective_min_rad, 1e-12);
    pilot_destroy(&pl);
}

int main(void)
{
    make_ghost();
    RUN(powered_and_the_delay);
    RUN(tracks_the_ghost_with_the_stated_gains);
    RUN(cap_near_the_ground_and_the_ground);
    trajectory_free(&ghost);
    return TESTKIT_DONE();
}
