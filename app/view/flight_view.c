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
    render_point *path;                /* the live ghost's paths ahead, path_count per sample */
    int n_path, cap_path;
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
    free(v->path);
    free(v);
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
    if (v->n > 0 && v->samples[v->n - 1].live) return v->samples[v->n - 1].ghost_touchdown_x_m;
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
    /* The engine needle once the throttle has been used (a simulated failure's idle, its
     * spool-up): it then differs from the rotor's. A real failure's engine winds down to 0 and
     * is not drawn, so the HUD of every flight without the throttle is as it was. */
    const bool throttled =
        r->throttle < 1.0 || (r->engine_rad_s > 0.0 &&
                              fabs(r->engine_rad_s - r->rotor_rad_s) > 1e-3 * p->rotor_speed_rad_s);
    h->engine_speed_ratio = throttled ? r->engine_rad_s / p->rotor_speed_rad_s : 0.0;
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

/* The ghost's pose and controls at the sample: trajectory t (NULL: with the helicopter) placed
 * at distance x0_m (its distance 0) with wheel heights href_m - z. */
static void view_ghost(flight_view *v, flight_sample *smp, const trajectory *t, double x0_m,
                       double href_m)
{
    const heli_params *p = &v->def.sc->heli;
    const telemetry_row *r = &smp->row;
    if (!t || r->engine_failed == 0.0) {
        smp->ghost_pose = smp->pose;
        smp->ghost_collective = heli_collective_position(p, r->collective_rad);
        smp->ghost_cyclic = heli_cyclic_position(p, r->cyclic_rad);
        v->azimuth_rad = smp->pose.rotor_azimuth_rad;
        v->last_t_s = r->time_s;
        return;
    }
    const double ts = fmax(r->time_since_failure_s, 0.0);
    double x[TRAJ_NX], u[2];
    trajectory_sample(t, ts, x, u);
    v->azimuth_rad =
        fmod(v->azimuth_rad + x[TRAJ_OMEGA] * (r->time_s - v->last_t_s), 2.0 * UNITS_PI);
    v->last_t_s = r->time_s;
    render_pose *gp = &smp->ghost_pose;
    gp->x_m = x0_m + traj_distance(t, ts);
    gp->height_m = href_m - x[TRAJ_Z] + v->gear_h_m;
    gp->pitch_rad = x[TRAJ_PITCH];
    gp->rotor_azimuth_rad = v->azimuth_rad;
    gp->tail_rotor_azimuth_rad =
        fmod(p->sound.tail_rotor_gear_ratio * v->azimuth_rad, 2.0 * UNITS_PI);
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

/* The live ghost's path ahead: the plan from the sample's time to its touchdown, in
 * FLIGHT_VIEW_PATH_POINTS points of the view's pool. Returns 0 or -1 (out of memory). */
#define FLIGHT_VIEW_PATH_POINTS 48
static int view_path(flight_view *v, flight_sample *smp, const trajectory *t, double x0_m,
                     double href_m)
{
    if (v->n_path + FLIGHT_VIEW_PATH_POINTS > v->cap_path) {
        const int cap = v->cap_path ? 2 * v->cap_path : 64 * FLIGHT_VIEW_PATH_POINTS;
        render_point *q = realloc(v->path, (size_t)cap * sizeof *q);
        if (!q) return -1;
        v->path = q;
        v->cap_path = cap;
    }
    const double t0 = fmax(smp->row.time_since_failure_s, t->t_s[0]),
                 t1 = fmax(trajectory_end_time(t), t0);
    smp->path_first = v->n_path;
    smp->path_count = FLIGHT_VIEW_PATH_POINTS;
    for (int i = 0; i < FLIGHT_VIEW_PATH_POINTS; i++) {
        const double tq = t0 + (t1 - t0) * i / (FLIGHT_VIEW_PATH_POINTS - 1);
        double x[TRAJ_NX], u[2];
        trajectory_sample(t, tq, x, u);
        /* The c.g., as the trail is: the wheels' height plus the gear's (at zero pitch). */
        v->path[v->n_path++] =
            (render_point){x0_m + traj_distance(t, tq), href_m - x[TRAJ_Z] + v->gear_h_m};
    }
    return 0;
}

void flight_view_gauge_from_plan(const planner_plan *plan, bool engine_failed,
                                 render_gauge_state *state, double *e_star, bool *failed)
{
    *e_star = NAN;
    *failed = false;
    if (!engine_failed) {
        *state = RENDER_GAUGE_OFF;
        return;
    }
    if (!plan || plan->seq == 0 || !plan->has_trajectory) {
        *state = RENDER_GAUGE_UNKNOWN;
        *failed = plan && plan->seq && plan->status == REPLAN_FAILED;
        return;
    }
    switch (plan->status) {
    case REPLAN_TOO_SHORT: /* the last plan kept: its number while it is current */
        *state = RENDER_GAUGE_HELD;
        if (!plan->stale) *e_star = plan->e_star;
        return;
    case REPLAN_FAILED:
    case REPLAN_BAD_STATE:
        *state = RENDER_GAUGE_UNKNOWN;
        *failed = true;
        return;
    case REPLAN_OK:
    default:
        *state = plan->stale ? RENDER_GAUGE_UNKNOWN : RENDER_GAUGE_LIVE;
        if (!plan->stale) *e_star = plan->e_star;
        return;
    }
}

/* The sample of s's state now, without its ghost. */
static flight_sample *view_sample(flight_view *v, const session *s)
{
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
        fmod(p->sound.tail_rotor_gear_ratio * sn->rotor_azimuth_rad, 2.0 * UNITS_PI);
    pose->flap_rad = isfinite(sn->eval.beta_c) ? sn->eval.beta_c : 0.0;
    smp->on_ground = sum->touchdown.verdict != TOUCHDOWN_NONE;
    smp->verdict = view_verdict(sum->touchdown.verdict);
    snprintf(smp->verdict_reason, sizeof smp->verdict_reason, "%.*s", RENDER_REASON_MAX - 1,
             sum->touchdown.reason);
    smp->low_rotor_rpm =
        low_rotor_warning_update(&v->low_rotor, p, smp->row.rotor_rad_s, !smp->on_ground);
    smp->vortex_ring = !smp->on_ground && vortex_ring_contains(sn->eval.mu_hat, sn->eval.nu_hat);
    smp->ghost_touchdown_x_m = NAN;
    smp->gauge_e_star = NAN;
    smp->plan_age_s = NAN;
    return smp;
}

/* The sample's trails and track, and the sample counted. */
static void view_append(flight_view *v, flight_sample *smp)
{
    v->trail[v->n] = (render_point){smp->pose.x_m, smp->pose.height_m};
    v->ghost_trail[v->n] = (render_point){smp->ghost_pose.x_m, smp->ghost_pose.height_m};
    v->track[v->n] = (render_hv_point){smp->row.u_mps, smp->row.height_m};
    v->n++;
}

int flight_view_capture(flight_view *v, const session *s)
{
    if (view_grow(v)) return -1;
    flight_sample *smp = view_sample(v, s);
    view_ghost(v, smp, v->def.ghost && v->failed_seen ? v->def.ghost : NULL, v->x_fail_m,
               v->def.ghost_height_at_failure_m);
    view_append(v, smp);
    return 0;
}

int flight_view_capture_live(flight_view *v, const session *s, const planner_plan *plan,
                             double x_at_plan_state_m)
{
    if (view_grow(v)) return -1;
    flight_sample *smp = view_sample(v, s);
    smp->live = true;
    const bool failed = smp->row.engine_failed != 0.0;
    const bool fly =
        failed && plan && plan->seq && plan->has_trajectory && isfinite(x_at_plan_state_m);
    smp->ghost_hidden = failed && !fly;
    view_ghost(v, smp, fly ? &plan->traj : NULL, x_at_plan_state_m, fly ? plan->height_ref_m : 0);
    if (fly) {
        smp->ghost_touchdown_x_m =
            x_at_plan_state_m + traj_distance(&plan->traj, trajectory_end_time(&plan->traj));
        if (!smp->on_ground &&
            view_path(v, smp, &plan->traj, x_at_plan_state_m, plan->height_ref_m))
            return -1;
    }
    flight_view_gauge_from_plan(plan, failed && !smp->on_ground, &smp->gauge, &smp->gauge_e_star,
                                &smp->gauge_failed);
    if (plan && plan->seq) {
        smp->plan_seq = plan->seq;
        smp->plan_status = plan->status;
        if (plan->has_trajectory) smp->plan_age_s = plan->age_s;
    }
    view_append(v, smp);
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
    h->hv_note = o->hv_note;
    h->verdict = smp->verdict;
    if (smp->verdict != RENDER_VERDICT_NONE)
        snprintf(h->verdict_reason, sizeof h->verdict_reason, "%s", smp->verdict_reason);
    if (smp->live) {
        h->gauge = smp->gauge;
        h->gauge_e_star = smp->gauge_e_star;
        h->gauge_failed = smp->gauge_failed;
    }
    if (o->ghost && smp->live) {
        /* The live ghost: where the latest plan flies from here (hidden before the first). */
        if (!smp->ghost_hidden) {
            out->ghost = smp->ghost_pose;
            out->ghost_visible = true;
            h->ghost_controls = true;
            h->ghost_collective = smp->ghost_collective;
            h->ghost_cyclic = smp->ghost_cyclic;
            if (smp->path_count > 0) {
                out->ghost_trail = v->path + smp->path_first;
                out->ghost_trail_count = smp->path_count;
            }
            if (isfinite(smp->ghost_touchdown_x_m)) {
                out->touchdown_begin_m = smp->ghost_touchdown_x_m - 20.0;
                out->touchdown_end_m = smp->ghost_touchdown_x_m + 20.0;
            }
        }
    } else if (o->ghost && v->def.ghost) {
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
