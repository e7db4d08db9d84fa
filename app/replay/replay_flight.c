/* replay_flight.c: the replay's flight and its frames (see replay_flight.h). */
#include "app/replay_flight.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/model/units.h"
#include "sim/model/vortex_ring.h"

void replay_def_default(replay_def *d)
{
    memset(d, 0, sizeof *d);
    d->fps = 30.0;
    d->telemetry_every = 10;
}

double replay_collective_position(const heli_params *p, double collective_rad)
{
    return (collective_rad - p->collective_min_rad) /
           (p->collective_max_rad - p->collective_min_rad);
}

double replay_cyclic_position(const heli_params *p, double cyclic_rad)
{
    return 2.0 * (cyclic_rad - p->cyclic_min_rad) / (p->cyclic_max_rad - p->cyclic_min_rad) - 1.0;
}

void replay_hud_from_row(const telemetry_row *r, const heli_params *p, render_hud *h)
{
    h->rotor_speed_ratio = r->rotor_rad_s / p->rotor_speed_rad_s;
    h->airspeed_mps = r->u_mps;
    h->height_m = r->height_m;
    h->descent_rate_mps = r->w_mps;
    h->pitch_rad = r->pitch_rad;
    h->collective = replay_collective_position(p, r->collective_rad);
    h->cyclic = replay_cyclic_position(p, r->cyclic_rad);
}

/* The flight being flown: the session's row callback and the growing arrays. */
typedef struct replay_ctx {
    const replay_def *d;
    replay_flight *f;
    int cap, rows_cap;
    bool oom;
} replay_ctx;

static void replay_on_row(void *ctx, const telemetry_row *row)
{
    replay_ctx *c = ctx;
    if (c->d->on_row) c->d->on_row(c->d->row_ctx, row);
    if (!c->d->keep_rows || c->oom) return;
    replay_flight *f = c->f;
    if (f->n_rows == c->rows_cap) {
        const int cap = c->rows_cap ? 2 * c->rows_cap : 4096;
        telemetry_row *nr = realloc(f->rows, (size_t)cap * sizeof *nr);
        if (!nr) {
            c->oom = true;
            return;
        }
        f->rows = nr;
        c->rows_cap = cap;
    }
    f->rows[f->n_rows++] = *row;
}

static int replay_grow(replay_ctx *c)
{
    replay_flight *f = c->f;
    if (f->n < c->cap) return 0;
    const int cap = c->cap ? 2 * c->cap : 1024;
    replay_sample *s = realloc(f->samples, (size_t)cap * sizeof *s);
    if (s) f->samples = s;
    render_point *t = realloc(f->trail, (size_t)cap * sizeof *t);
    if (t) f->trail = t;
    render_point *g = realloc(f->ghost_trail, (size_t)cap * sizeof *g);
    if (g) f->ghost_trail = g;
    render_hv_point *k = realloc(f->track, (size_t)cap * sizeof *k);
    if (k) f->track = k;
    if (!s || !t || !g || !k) return -1;
    c->cap = cap;
    return 0;
}

/* The trajectory's distance at t (linear between samples, clamped to the ends). */
static double replay_traj_distance(const trajectory *t, double tq)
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

static render_verdict replay_verdict(touchdown_verdict v)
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

/* The ghost's state at the sample. */
typedef struct replay_ghost_state {
    bool failed_seen;
    double x_fail_m;
    double azimuth_rad;
    double last_t_s;
    double gear_h_m;
    model m;
} replay_ghost_state;

static void replay_ghost(const replay_def *d, replay_ghost_state *g, replay_sample *smp)
{
    const heli_params *p = &d->sc->heli;
    const telemetry_row *r = &smp->row;
    if (!d->ghost || !g->failed_seen || r->engine_failed == 0.0) {
        smp->ghost_pose = smp->pose;
        smp->ghost_collective = replay_collective_position(p, r->collective_rad);
        smp->ghost_cyclic = replay_cyclic_position(p, r->cyclic_rad);
        g->azimuth_rad = smp->pose.rotor_azimuth_rad;
        g->last_t_s = r->time_s;
        return;
    }
    const trajectory *t = d->ghost;
    const double ts = fmax(r->time_since_failure_s, 0.0);
    double x[TRAJ_NX], u[2];
    trajectory_sample(t, ts, x, u);
    g->azimuth_rad =
        fmod(g->azimuth_rad + x[TRAJ_OMEGA] * (r->time_s - g->last_t_s), 2.0 * UNITS_PI);
    g->last_t_s = r->time_s;
    render_pose *gp = &smp->ghost_pose;
    gp->x_m = g->x_fail_m + replay_traj_distance(t, ts);
    gp->height_m = d->ghost_height_at_failure_m - x[TRAJ_Z] + g->gear_h_m;
    gp->pitch_rad = x[TRAJ_PITCH];
    gp->rotor_azimuth_rad = g->azimuth_rad;
    gp->tail_rotor_azimuth_rad = fmod(REPLAY_TAIL_ROTOR_RATIO * g->azimuth_rad, 2.0 * UNITS_PI);
    /* The flapping of the ghost's rotor: the model at its state and controls. */
    const double xk[MODEL_NX_KERNEL] = {x[TRAJ_U], x[TRAJ_W], x[TRAJ_PITCH], x[TRAJ_Q],
                                        x[TRAJ_OMEGA]};
    model_eval ev;
    gp->flap_rad = model_eval_full(&g->m, xk, u, 0.0, NULL, &ev) == MODEL_OK && isfinite(ev.beta_c)
                       ? ev.beta_c
                       : 0.0;
    smp->ghost_collective = replay_collective_position(p, u[0]);
    smp->ghost_cyclic = replay_cyclic_position(p, u[1]);
}

static void replay_capture(const replay_def *d, replay_flight *f, session *s, replay_ghost_state *g)
{
    const world_snapshot *sn = session_snapshot(s);
    const session_summary *sum = session_get_summary(s);
    const heli_params *p = &d->sc->heli;
    replay_sample *smp = &f->samples[f->n];
    memset(smp, 0, sizeof *smp);
    smp->step = sn->step;
    smp->row = *session_last_row(s);
    render_pose *pose = &smp->pose;
    pose->x_m = sn->s.x_m;
    pose->height_m = sn->cg_height_m;
    pose->pitch_rad = sn->s.pitch_rad;
    pose->rotor_azimuth_rad = sn->rotor_azimuth_rad;
    pose->tail_rotor_azimuth_rad =
        fmod(REPLAY_TAIL_ROTOR_RATIO * sn->rotor_azimuth_rad, 2.0 * UNITS_PI);
    pose->flap_rad = isfinite(sn->eval.beta_c) ? sn->eval.beta_c : 0.0;
    smp->on_ground = sum->touchdown.verdict != TOUCHDOWN_NONE;
    smp->verdict = replay_verdict(sum->touchdown.verdict);
    snprintf(smp->verdict_reason, sizeof smp->verdict_reason, "%.*s", RENDER_REASON_MAX - 1,
             sum->touchdown.reason);
    smp->low_rotor_rpm =
        !smp->on_ground && smp->row.rotor_rad_s / p->rotor_speed_rad_s < p->rotor_speed_min_ratio;
    smp->vortex_ring = !smp->on_ground && vortex_ring_contains(sn->eval.mu_hat, sn->eval.nu_hat);
    replay_ghost(d, g, smp);
    f->trail[f->n] = (render_point){pose->x_m, pose->height_m};
    f->ghost_trail[f->n] = (render_point){smp->ghost_pose.x_m, smp->ghost_pose.height_m};
    f->track[f->n] = (render_hv_point){smp->row.u_mps, smp->row.height_m};
    f->n++;
}

/* The step sample j shows. */
static long replay_sample_step(const replay_def *d, long j)
{
    const long n = lround((double)j / (d->fps * d->sc->physics_step_s));
    return n < 1 ? 1 : n;
}

int replay_fly(const replay_def *d, replay_flight *out, char *msg, size_t msg_size)
{
    memset(out, 0, sizeof *out);
    const scenario *sc = d->sc;
    out->fps = d->fps;
    out->heli = sc->heli;
    out->ghost_touchdown_x_m = NAN;
    out->ghost_end_s = d->ghost ? trajectory_end_time(d->ghost) : NAN;
    replay_ctx c = {.d = d, .f = out};
    session_def sd;
    session_def_default(&sd);
    sd.sc = sc;
    sd.opts = d->opts;
    sd.pilot = d->pilot;
    sd.telemetry_every = d->telemetry_every;
    sd.on_row = replay_on_row;
    sd.row_ctx = &c;
    sd.failure_at_step_set = d->failure_at_step_set;
    sd.failure_at_step = d->failure_at_step;
    session *s = session_create(&sd, msg, msg_size);
    if (!s) return -1;
    replay_ghost_state g = {.gear_h_m = world_gear_height_m(&sc->heli)};
    model_opts mo = d->opts;
    mo.dyn = MODEL_DYN_RIGID;
    model_init(&g.m, &sc->heli, sc->air_density_kg_m3, &mo);

    long j = 0, next = replay_sample_step(d, 0);
    session_status st;
    int rc = 0;
    for (;;) {
        const double x_before = session_snapshot(s)->s.x_m;
        st = session_step(s);
        if (st == SESSION_ERROR) break;
        const world_snapshot *sn = session_snapshot(s);
        if (!g.failed_seen && sn->engine_failed) {
            g.failed_seen = true;
            g.x_fail_m = x_before; /* the engine failed at the start of this step */
        }
        while (next == sn->step) {
            if (replay_grow(&c)) {
                snprintf(msg, msg_size, "out of memory after %d frames", out->n);
                rc = -1;
                break;
            }
            replay_capture(d, out, s, &g);
            next = replay_sample_step(d, ++j);
        }
        if (rc || st == SESSION_DONE) break;
    }
    if (!rc && c.oom) {
        snprintf(msg, msg_size, "out of memory keeping the telemetry rows");
        rc = -1;
    }
    out->status = st;
    out->summary = *session_get_summary(s);
    out->has_ghost = d->ghost != NULL;
    if (d->ghost && g.failed_seen)
        out->ghost_touchdown_x_m =
            g.x_fail_m + replay_traj_distance(d->ghost, trajectory_end_time(d->ghost));
    session_destroy(s);
    if (rc) replay_flight_free(out);
    return rc;
}

void replay_flight_free(replay_flight *f)
{
    free(f->samples);
    free(f->trail);
    free(f->ghost_trail);
    free(f->track);
    free(f->rows);
    memset(f, 0, sizeof *f);
}

void replay_frame_range(const replay_flight *f, double from_s, double to_s, int *first, int *count)
{
    const double slack = 1e-3;
    *first = 0;
    *count = 0;
    for (int k = 0; k < f->n; k++) {
        const double t = f->samples[k].row.time_since_failure_s;
        if (t < from_s - slack || t > to_s + slack) continue;
        if (*count == 0) *first = k;
        *count = k - *first + 1;
    }
}

void replay_frame(const replay_flight *f, int k, const replay_view *v, render_frame *out)
{
    memset(out, 0, sizeof *out);
    const replay_sample *smp = &f->samples[k];
    const telemetry_row *r = &smp->row;
    out->time_since_failure_s = r->time_since_failure_s;
    out->engine_failed = r->engine_failed != 0.0;
    out->heli = smp->pose;
    out->trail = f->trail;
    out->trail_count = k + 1;
    render_hud *h = &out->hud;
    replay_hud_from_row(r, &f->heli, h);
    h->low_rotor_rpm = smp->low_rotor_rpm;
    h->vortex_ring = smp->vortex_ring;
    h->hv_boundary = v->hv_boundary;
    h->hv_boundary_count = v->hv_boundary ? v->hv_boundary_count : 0;
    h->hv_track = f->track;
    h->hv_track_count = k + 1;
    h->verdict = smp->verdict;
    if (smp->verdict != RENDER_VERDICT_NONE)
        snprintf(h->verdict_reason, sizeof h->verdict_reason, "%s", smp->verdict_reason);
    if (v->ghost && f->has_ghost) {
        out->ghost = smp->ghost_pose;
        out->ghost_visible = true;
        out->ghost_trail = f->ghost_trail;
        out->ghost_trail_count = k + 1;
        h->ghost_controls = true;
        h->ghost_collective = smp->ghost_collective;
        h->ghost_cyclic = smp->ghost_cyclic;
        if (isfinite(f->ghost_touchdown_x_m)) {
            out->touchdown_begin_m = f->ghost_touchdown_x_m - 20.0;
            out->touchdown_end_m = f->ghost_touchdown_x_m + 20.0;
        }
    }
    out->camera = RENDER_CAMERA_DEFAULT;
}
