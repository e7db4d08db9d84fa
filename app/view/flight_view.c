/* flight_view.c: a flight's samples and its frames (see flight_view.h). */
#include "app/view/flight_view.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/model/low_rotor.h"
#include "sim/model/units.h"
#include "sim/model/vortex_ring.h"

struct flight_view {
    flight_view_def def;
    model m; /* the ghost's flapping */
    double gear_h_m;
    int n, cap;
    flight_sample *samples;
    render_point *trail, *ghost_trail; /* c.g. positions, one per sample */
    render_hv_point *track;            /* (u, h), one per sample */
    /* The ghost's state between samples. */
    bool failed_seen;
    double x_fail_m;
    double azimuth_rad;
    double last_t_s;
    low_rotor_warning low_rotor; /* the HUD's, the horn's function (sim/model/low_rotor.h) */
};

flight_view *flight_view_create(const flight_view_def *d, char *msg, size_t msg_size)
{
    flight_view *v = calloc(1, sizeof *v);
    if (!v) {
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    v->def = *d;
    low_rotor_warning_init(&v->low_rotor);
    v->gear_h_m = world_gear_height_m(&d->sc->heli);
    model_opts mo = d->opts;
    mo.dyn = MODEL_DYN_RIGID;
    model_init(&v->m, &d->sc->heli, d->sc->air_density_kg_m3, &mo);
    return v;
}

void flight_view_destroy(flight_view *v)
{
    if (!v) return;
    free(v->samples);
    free(v->trail);
    free(v->ghost_trail);
    free(v->track);
    free(v);
}

void flight_view_reset(flight_view *v)
{
    v->n = 0;
    v->failed_seen = false;
    v->x_fail_m = v->azimuth_rad = v->last_t_s = 0.0;
    low_rotor_warning_init(&v->low_rotor);
}

int flight_view_count(const flight_view *v)
{
    return v->n;
}
const flight_sample *flight_view_sample(const flight_view *v, int k)
{
    return &v->samples[k];
}
bool flight_view_has_ghost(const flight_view *v)
{
    return v->def.ghost != NULL;
}

/* The trajectory's distance at t (linear between samples, clamped to the ends). */
static double traj_distance(const trajectory *t, double tq)
{
    if (tq <= t->t_s[0]) return t->distance_m[0];
    if (tq >= t->t_s[t->n - 1]) return t->distance_m[t->n - 1];
    int lo = 0, hi = t->n - 1;
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        if (t->t_s[mid] <= tq)
            lo = mid;
        else
            hi = mid;
    }
    const double f = (tq - t->t_s[lo]) / (t->t_s[hi] - t->t_s[lo]);
    return t->distance_m[lo] + f * (t->distance_m[hi] - t->distance_m[lo]);
}

double flight_view_ghost_touchdown_x_m(const flight_view *v)
{
    if (!v->def.ghost || !v->failed_seen) return NAN;
    return v->x_fail_m + traj_distance(v->def.ghost, trajectory_end_time(v->def.ghost));
}

void flight_view_hud_from_row(const telemetry_row *r, const heli_params *p, render_hud *h)
{
    h->rotor_speed_ratio = r->rotor_rad_s / p->rotor_speed_rad_s;
    h->airspeed_mps = r->u_mps;
    h->height_m = r->height_m;
    h->descent_rate_mps = r->w_mps;
    h->pitch_rad = r->pitch_rad;
    h->collective = heli_collective_position(p, r->collective_rad);
    h->cyclic = heli_cyclic_position(p, r->cyclic_rad);
}

render_camera_kind flight_view_camera(scenario_camera_kind k)
{
    switch (k) {
    case SCENARIO_CAMERA_CHASE:
        return RENDER_CAMERA_CHASE;
    case SCENARIO_CAMERA_COCKPIT:
        return RENDER_CAMERA_COCKPIT;
    case SCENARIO_CAMERA_SIDE:
    default:
        return RENDER_CAMERA_SIDE;
    }
}

static render_verdict view_verdict(touchdown_verdict v)
{
    switch (v) {
    case TOUCHDOWN_SAFE:
        return RENDER_VERDICT_SAFE;
    case TOUCHDOWN_HARD:
        return RENDER_VERDICT_HARD;
    case TOUCHDOWN_CRASH:
        return RENDER_VERDICT_CRASH;
    default:
        return RENDER_VERDICT_NONE;
    }
}

static int view_grow(flight_view *v)
{
    if (v->n < v->cap) return 0;
    const int cap = v->cap ? 2 * v->cap : 1024;
    flight_sample *s = realloc(v->samples, (size_t)cap * sizeof *s);
    if (s) v->samples = s;
    render_point *t = realloc(v->trail, (size_t)cap * sizeof *t);
    if (t) v->trail = t;
    render_point *g = realloc(v->ghost_trail, (size_t)cap * sizeof *g);
    if (g) v->ghost_trail = g;
    render_hv_point *k = realloc(v->track, (size_t)cap * sizeof *k);
    if (k) v->track = k;
    if (!s || !t || !g || !k) return -1;
    v->cap = cap;
    return 0;
}

/* The ghost's pose and controls at the sample. */
static void view_ghost(flight_view *v, flight_sample *smp)
{
    const heli_params *p = &v->def.sc->heli;
    const telemetry_row *r = &smp->row;
    if (!v->def.ghost || !v->failed_seen || r->engine_failed == 0.0) {
        smp->ghost_pose = smp->pose;
        smp->ghost_collective = heli_collective_position(p, r->collective_rad);
        smp->ghost_cyclic = heli_cyclic_position(p, r->cyclic_rad);
        v->azimuth_rad = smp->pose.rotor_azimuth_rad;
        v->last_t_s = r->time_s;
        return;
    }
    const trajectory *t = v->def.ghost;
    const double ts = fmax(r->time_since_failure_s, 0.0);
    double x[TRAJ_NX], u[2];
    trajectory_sample(t, ts, x, u);
    v->azimuth_rad =
        fmod(v->azimuth_rad + x[TRAJ_OMEGA] * (r->time_s - v->last_t_s), 2.0 * UNITS_PI);
    v->last_t_s = r->time_s;
    render_pose *gp = &smp->ghost_pose;
    gp->x_m = v->x_fail_m + traj_distance(t, ts);
    gp->height_m = v->def.ghost_height_at_failure_m - x[TRAJ_Z] + v->gear_h_m;
    gp->pitch_rad = x[TRAJ_PITCH];
    gp->rotor_azimuth_rad = v->azimuth_rad;
    gp->tail_rotor_azimuth_rad =
        fmod(FLIGHT_VIEW_TAIL_ROTOR_RATIO * v->azimuth_rad, 2.0 * UNITS_PI);
    /* The flapping of the ghost's rotor: the model at its state and controls. */
    const double xk[MODEL_NX_KERNEL] = {x[TRAJ_U], x[TRAJ_W], x[TRAJ_PITCH], x[TRAJ_Q],
                                        x[TRAJ_OMEGA]};
    model_eval ev;
    gp->flap_rad = model_eval_full(&v->m, xk, u, 0.0, NULL, &ev) == MODEL_OK && isfinite(ev.beta_c)
                       ? ev.beta_c
                       : 0.0;
    smp->ghost_collective = heli_collective_position(p, u[0]);
    smp->ghost_cyclic = heli_cyclic_position(p, u[1]);
}

int flight_view_capture(flight_view *v, const session *s)
{
    if (view_grow(v)) return -1;
    const world_snapshot *sn = session_snapshot(s);
    const session_summary *sum = session_get_summary(s);
    const heli_params *p = &v->def.sc->heli;
    if (!v->failed_seen && sn->engine_failed) {
        v->failed_seen = true;
        v->x_fail_m = sum->failure_distance_m;
    }
    flight_sample *smp = &v->samples[v->n];
    memset(smp, 0, sizeof *smp);
    smp->step = sn->step;
    smp->row = *session_last_row(s);
    render_pose *pose = &smp->pose;
    pose->x_m = sn->s.x_m;
    pose->height_m = sn->cg_height_m;
    pose->pitch_rad = sn->s.pitch_rad;
    pose->rotor_azimuth_rad = sn->rotor_azimuth_rad;
    pose->tail_rotor_azimuth_rad =
        fmod(FLIGHT_VIEW_TAIL_ROTOR_RATIO * sn->rotor_azimuth_rad, 2.0 * UNITS_PI);
    pose->flap_rad = isfinite(sn->eval.beta_c) ? sn->eval.beta_c : 0.0;
    smp->on_ground = sum->touchdown.verdict != TOUCHDOWN_NONE;
    smp->verdict = view_verdict(sum->touchdown.verdict);
    snprintf(smp->verdict_reason, sizeof smp->verdict_reason, "%.*s", RENDER_REASON_MAX - 1,
             sum->touchdown.reason);
    smp->low_rotor_rpm =
        low_rotor_warning_update(&v->low_rotor, p, smp->row.rotor_rad_s, !smp->on_ground);
    smp->vortex_ring = !smp->on_ground && vortex_ring_contains(sn->eval.mu_hat, sn->eval.nu_hat);
    view_ghost(v, smp);
    v->trail[v->n] = (render_point){pose->x_m, pose->height_m};
    v->ghost_trail[v->n] = (render_point){smp->ghost_pose.x_m, smp->ghost_pose.height_m};
    v->track[v->n] = (render_hv_point){smp->row.u_mps, smp->row.height_m};
    v->n++;
    return 0;
}

void flight_view_frame(const flight_view *v, int k, const flight_view_opts *o, render_frame *out)
{
    memset(out, 0, sizeof *out);
    const flight_sample *smp = &v->samples[k];
    const telemetry_row *r = &smp->row;
    out->time_since_failure_s = r->time_since_failure_s;
    out->engine_failed = r->engine_failed != 0.0;
    out->heli = smp->pose;
    out->trail = v->trail;
    out->trail_count = k + 1;
    render_hud *h = &out->hud;
    flight_view_hud_from_row(r, &v->def.sc->heli, h);
    h->low_rotor_rpm = smp->low_rotor_rpm;
    h->vortex_ring = smp->vortex_ring;
    h->hv_boundary = o->hv_boundary;
    h->hv_boundary_count = o->hv_boundary ? o->hv_boundary_count : 0;
    h->hv_track = v->track;
    h->hv_track_count = k + 1;
    h->verdict = smp->verdict;
    if (smp->verdict != RENDER_VERDICT_NONE)
        snprintf(h->verdict_reason, sizeof h->verdict_reason, "%s", smp->verdict_reason);
    if (o->ghost && v->def.ghost) {
        out->ghost = smp->ghost_pose;
        out->ghost_visible = true;
        out->ghost_trail = v->ghost_trail;
        out->ghost_trail_count = k + 1;
        h->ghost_controls = true;
        h->ghost_collective = smp->ghost_collective;
        h->ghost_cyclic = smp->ghost_cyclic;
        const double xt = flight_view_ghost_touchdown_x_m(v);
        if (isfinite(xt)) {
            out->touchdown_begin_m = xt - 20.0;
            out->touchdown_end_m = xt + 20.0;
        }
    }
    out->camera = RENDER_CAMERA_DEFAULT;
}
