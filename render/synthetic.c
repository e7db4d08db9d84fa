/* synthetic.c: the synthetic flight, integrated with a fixed 10 ms step. */
#include "render/synthetic.h"
#include "sim/model/units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void render_synth_def_default(render_synth_def *d)
{
    d->x0_m = 0.0;
    d->height0_m = 150.0;
    d->speed0_mps = 31.0;
    d->flare_height_m = 35.0;
    d->gear_height_m = 2.0;
}

/* First-order approach of v to target with time constant tau over dt. */
static double approach(double v, double target, double tau, double dt)
{
    return v + (target - v) * (1.0 - exp(-dt / tau));
}

void render_synth_free(render_synth *s)
{
    free(s->pose);
    free(s->trail);
    free(s->hv);
    free(s->speed_mps);
    free(s->descent_mps);
    free(s->rotor_ratio);
    free(s->collective);
    free(s->cyclic);
    memset(s, 0, sizeof *s);
}

int render_synth_create(render_synth *s, const render_synth_def *d, const heli_params *heli)
{
    memset(s, 0, sizeof *s);
    const double dt = 0.01, t0 = -3.0, tmax = 60.0;
    const int cap = (int)((tmax - t0) / dt) + 1;
    s->dt_s = dt;
    s->t0_s = t0;
    s->rotor_speed_rad_s = heli->rotor_speed_rad_s;
    s->pose = calloc((size_t)cap, sizeof *s->pose);
    s->trail = calloc((size_t)cap, sizeof *s->trail);
    s->hv = calloc((size_t)cap, sizeof *s->hv);
    s->speed_mps = calloc((size_t)cap, sizeof(double));
    s->descent_mps = calloc((size_t)cap, sizeof(double));
    s->rotor_ratio = calloc((size_t)cap, sizeof(double));
    s->collective = calloc((size_t)cap, sizeof(double));
    s->cyclic = calloc((size_t)cap, sizeof(double));
    if (!s->pose || !s->trail || !s->hv || !s->speed_mps || !s->descent_mps || !s->rotor_ratio ||
        !s->collective || !s->cyclic) {
        render_synth_free(s);
        return -1;
    }
    /* State at t0: level powered flight. */
    double x = d->x0_m + t0 * d->speed0_mps, h = d->height0_m, u = d->speed0_mps, w = 0.0;
    double pitch = units_rad(-2.0), omega = 1.0, coll = 0.55, cyc = 0.0, az = 0.0;
    double t_down = -1.0;
    int n = 0;
    for (; n < cap; n++) {
        double t = t0 + n * dt;
        render_pose *p = &s->pose[n];
        p->x_m = x;
        p->height_m = h;
        p->pitch_rad = pitch;
        p->rotor_azimuth_rad = fmod(az, 2.0 * UNITS_PI);
        p->tail_rotor_azimuth_rad = fmod(heli->sound.tail_rotor_gear_ratio * az, 2.0 * UNITS_PI);
        p->flap_rad = -0.035 * cyc;
        s->trail[n].x_m = x;
        s->trail[n].height_m = h;
        s->hv[n].speed_mps = u;
        s->hv[n].height_m = h - d->gear_height_m;
        s->speed_mps[n] = u;
        s->descent_mps[n] = w;
        s->rotor_ratio[n] = omega;
        s->collective[n] = coll;
        s->cyclic[n] = cyc;
        if (t_down >= 0.0 && t > t_down + 3.0) {
            n++;
            break;
        }

        /* Targets by phase. */
        double pitch_t, w_t, omega_t, coll_t, cyc_t, du = 0.0;
        if (t < 0.0) {
            pitch_t = units_rad(-2.0), w_t = 0.0, omega_t = 1.0, coll_t = 0.55, cyc_t = 0.0;
        } else if (t < 0.5) { /* the pilot's delay: controls held, the rotor slows */
            pitch_t = pitch, w_t = 3.0, omega_t = 0.86, coll_t = 0.55, cyc_t = 0.0;
        } else if (t_down >= 0.0) { /* on the ground */
            pitch_t = 0.0, w_t = 0.0, omega_t = 0.80, coll_t = 0.2, cyc_t = 0.0, du = -3.0;
        } else if (h > d->flare_height_m) { /* steady autorotation */
            pitch_t = units_rad(2.0), w_t = 12.0, omega_t = 1.02, coll_t = 0.10, cyc_t = 0.05;
        } else if (h > d->gear_height_m + 5.0) { /* flare */
            pitch_t = units_rad(17.0), w_t = 3.0, omega_t = 1.08, coll_t = 0.15, cyc_t = 0.55;
            du = -2.4;
        } else { /* collective pull and level attitude */
            pitch_t = units_rad(5.0), w_t = 1.4, omega_t = 0.84, coll_t = 0.75, cyc_t = 0.10;
            du = -1.5;
        }
        double tau_omega = (t >= 0.0 && t < 0.5) ? 0.6 : 2.0;
        pitch = approach(pitch, pitch_t, 0.9, dt);
        w = approach(w, w_t, (t_down >= 0.0) ? 0.05 : 1.3, dt);
        omega = approach(omega, omega_t, tau_omega, dt);
        coll = approach(coll, coll_t, 0.4, dt);
        cyc = approach(cyc, cyc_t, 0.5, dt);
        u = fmax(u + du * dt, t_down >= 0.0 ? 0.0 : 3.0);
        x += u * dt;
        h -= w * dt;
        az += omega * heli->rotor_speed_rad_s * dt;
        if (t_down < 0.0 && h <= d->gear_height_m) {
            h = d->gear_height_m;
            t_down = t;
        }
        if (t_down >= 0.0) h = d->gear_height_m, w = 0.0;
    }
    s->n = n;
    s->touchdown_s = t_down;
    return 0;
}

/* S-58-like unsafe region (kt, ft), demonstration data only. */
static const double demo_hv_kt_ft[][2] = {
    {0, 25}, {0, 480}, {12, 470}, {25, 410}, {35, 320}, {41, 210}, {40, 130}, {30, 70}, {15, 40},
};
#define DEMO_HV_N ((int)(sizeof demo_hv_kt_ft / sizeof demo_hv_kt_ft[0]))

static int sample_index(const render_synth *s, double t)
{
    int i = (int)floor((t - s->t0_s) / s->dt_s + 0.5);
    if (i < 0) i = 0;
    if (i >= s->n) i = s->n - 1;
    return i;
}

void render_synth_frame(const render_synth *pilot, const render_synth *ghost, double t,
                        render_frame *f)
{
    /* The frame only points to its arrays, so the boundary lives in constant storage. */
    static const render_hv_point hv_si[DEMO_HV_N] = {
#define P(i) {demo_hv_kt_ft[i][0] * UNITS_MPS_PER_KT, demo_hv_kt_ft[i][1] * UNITS_M_PER_FT}
        P(0), P(1), P(2), P(3), P(4), P(5), P(6), P(7), P(8),
#undef P
    };
    memset(f, 0, sizeof *f);
    const int i = sample_index(pilot, t);
    f->time_since_failure_s = t;
    f->engine_failed = t >= 0.0;
    f->heli = pilot->pose[i];
    f->trail = pilot->trail;
    f->trail_count = i + 1;
    render_hud *h = &f->hud;
    h->rotor_speed_ratio = pilot->rotor_ratio[i];
    h->airspeed_mps = pilot->speed_mps[i];
    h->height_m = pilot->hv[i].height_m;
    h->descent_rate_mps = pilot->descent_mps[i];
    h->pitch_rad = pilot->pose[i].pitch_rad;
    h->collective = pilot->collective[i];
    h->cyclic = pilot->cyclic[i];
    h->low_rotor_rpm = pilot->rotor_ratio[i] < 0.90;
    h->hv_boundary = hv_si;
    h->hv_boundary_count = DEMO_HV_N;
    h->hv_track = pilot->hv;
    h->hv_track_count = i + 1;
    if (pilot->touchdown_s >= 0.0 && t >= pilot->touchdown_s) {
        h->verdict = RENDER_VERDICT_SAFE;
        snprintf(h->verdict_reason, sizeof h->verdict_reason, "%s",
                 "sink 4.6 ft/s, speed 14 mph: within limits");
    }
    if (ghost) {
        const int g = sample_index(ghost, t);
        f->ghost = ghost->pose[g];
        f->ghost_visible = true;
        f->ghost_trail = ghost->trail;
        f->ghost_trail_count = g + 1;
        h->ghost_controls = true;
        h->ghost_collective = ghost->collective[g];
        h->ghost_cyclic = ghost->cyclic[g];
        /* Touchdown zone: 40 m around the ghost's touchdown point. */
        if (ghost->touchdown_s >= 0.0) {
            double xt = ghost->pose[sample_index(ghost, ghost->touchdown_s)].x_m;
            f->touchdown_begin_m = xt - 20.0;
            f->touchdown_end_m = xt + 20.0;
        }
    }
}
