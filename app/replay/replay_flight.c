/* replay_flight.c: the replay's flight (see replay_flight.h). */
#include "app/replay/replay_flight.h"

#include "app/view/live_replan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void replay_def_default(replay_def *d)
{
    memset(d, 0, sizeof *d);
    session_def_default(&d->session);
    d->fps = 30.0;
}

/* The flight being flown: the session's row callback and the kept rows, the samples due. */
typedef struct replay_ctx {
    const replay_def *d;
    replay_flight *f;
    long j, next; /* the next sample and the step it shows */
} replay_ctx;

static void replay_on_row(void *ctx, const telemetry_row *row)
{
    replay_ctx *c = ctx;
    if (c->d->session.on_row) c->d->session.on_row(c->d->session.row_ctx, row);
    if (c->d->keep_rows) telemetry_rows_keep(&c->f->rows, row);
}

/* The step sample j shows. */
static long replay_sample_step(const replay_def *d, long j)
{
    const long n = lround((double)j / (d->fps * d->session.sc->physics_step_s));
    return n < 1 ? 1 : n;
}

/* A sample of the step, with the live ghost's plan at its time when there is one. */
static int replay_capture(const replay_def *d, flight_view *v, const session *s)
{
    if (!d->live) return flight_view_capture(v, s);
    const telemetry_row *r = session_last_row(s);
    if (r->engine_failed == 0.0) return flight_view_capture_live(v, s, NULL, NAN);
    const planner_plan *pl = live_ghost_latest(d->live, r->time_since_failure_s);
    return flight_view_capture_live(v, s, pl, live_ghost_x_at(d->live, pl->state_time_s));
}

/* After each step: the samples it shows. */
static int replay_on_step(void *ctx, const session *s, char *msg, size_t msg_size)
{
    replay_ctx *c = ctx;
    const world_snapshot *sn = session_snapshot(s);
    while (c->next == sn->step) {
        if (replay_capture(c->d, c->f->view, s)) {
            snprintf(msg, msg_size, "out of memory after %d frames", flight_view_count(c->f->view));
            return -1;
        }
        c->next = replay_sample_step(c->d, ++c->j);
    }
    return 0;
}

int replay_fly(const replay_def *d, replay_flight *out, char *msg, size_t msg_size)
{
    memset(out, 0, sizeof *out);
    out->fps = d->fps;
    out->ghost_touchdown_x_m = NAN;
    out->ghost_end_s = d->ghost ? trajectory_end_time(d->ghost) : NAN;
    const flight_view_def vd = {.sc = d->session.sc,
                                .opts = d->session.opts,
                                .ghost = d->ghost,
                                .ghost_height_at_failure_m = d->ghost_height_at_failure_m};
    out->view = flight_view_create(&vd, msg, msg_size);
    if (!out->view) return -1;
    replay_ctx c = {.d = d, .f = out};
    session_def sd = d->session;
    sd.on_row = replay_on_row;
    sd.row_ctx = &c;
    session *s = session_create(&sd, msg, msg_size);
    if (!s) {
        replay_flight_free(out);
        return -1;
    }
    c.next = replay_sample_step(d, 0);
    /* The loop sim and the window's debrief fly too (app/view/live_replan.h). */
    const live_replan_hooks hooks = {.ctx = &c, .on_step = replay_on_step};
    session_status st = SESSION_ERROR;
    int rc = live_replan_fly(s, d->live, &hooks, &st, msg, msg_size);
    if (!rc && out->rows.oom) {
        snprintf(msg, msg_size, "out of memory keeping the telemetry rows");
        rc = -1;
    }
    out->status = st;
    out->summary = *session_get_summary(s);
    out->has_ghost = d->ghost != NULL || d->live != NULL;
    out->ghost_touchdown_x_m = flight_view_ghost_touchdown_x_m(out->view);
    out->n = flight_view_count(out->view);
    out->samples = out->n ? flight_view_sample(out->view, 0) : NULL;
    session_destroy(s);
    if (rc) replay_flight_free(out);
    return rc;
}

void replay_flight_free(replay_flight *f)
{
    flight_view_destroy(f->view);
    telemetry_rows_free(&f->rows);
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

void replay_frame(const replay_flight *f, int k, const flight_view_opts *o, render_frame *out)
{
    flight_view_frame(f->view, k, o, out);
}
