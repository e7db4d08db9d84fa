/* pilot_recorded.c: the recorder (writes what another pilot flies) and the recorded pilot
 * (flies a recording again); see recording.h.
 *
 * The recorder asks the inner pilot, clamps its answer into the rigging exactly as the
 * session does (pilot_clamp_to_rigging, idempotent, so the session's own clamp then changes
 * nothing), then its throttle (the session asks after the controls: the inner pilot's, or the
 * flight's own when it has none, clamped to 0..1), and writes the row of the step then. The
 * failure column is 1 on the first step whose
 * observation has the engine failed: the session fails the engine at the start of a step,
 * before it asks the pilot. The recorded pilot answers step n with row n; the session replays
 * the failure through session_def.failure_at_step (recording.failure_step).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input/recording.h"

typedef struct recorder {
    pilot *inner;
    recording_writer *w;
    heli_params rig;
    bool failure_seen;
    recording_row row; /* the step's, written once its throttle is known */
    char msg[256];
} recorder;

static int recorder_controls(void *self, const pilot_obs *obs, double *th0, double *ths)
{
    recorder *r = self;
    if (r->inner->controls(r->inner->self, obs, th0, ths) != 0) {
        snprintf(r->msg, sizeof r->msg, "%s",
                 r->inner->error ? r->inner->error(r->inner->self) : "failed");
        return -1;
    }
    pilot_clamp_to_rigging(&r->rig, th0, ths);
    const bool failure = obs->engine_failed && !r->failure_seen;
    if (obs->engine_failed) r->failure_seen = true;
    r->row = (recording_row){.collective_rad = *th0, .cyclic_rad = *ths, .failure = failure};
    return 0;
}

static int recorder_throttle(void *self, const pilot_obs *obs, double *throttle)
{
    recorder *r = self;
    if (r->inner->throttle && r->inner->throttle(r->inner->self, obs, throttle) != 0) {
        snprintf(r->msg, sizeof r->msg, "%s",
                 r->inner->error ? r->inner->error(r->inner->self) : "failed");
        return -1;
    }
    /* The session's clamp (a NaN is its error: written as it is, the run stops there). */
    if (*throttle < 0.0) *throttle = 0.0;
    if (*throttle > 1.0) *throttle = 1.0;
    r->row.throttle = *throttle;
    (void)recording_writer_row(r->w, obs->snap->step, &r->row); /* errors: at the commit */
    return 0;
}

static const char *recorder_error(void *self)
{
    return ((recorder *)self)->msg;
}

int pilot_recorder_create(pilot *out, pilot *inner, recording_writer *w, const heli_params *heli,
                          char *msg, size_t msg_size)
{
    recorder *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    r->inner = inner;
    r->w = w;
    r->rig = *heli;
    /* The inner pilot's name: the session's messages and summaries name who really flies. */
    *out = (pilot){.name = inner->name,
                   .self = r,
                   .controls = recorder_controls,
                   .error = recorder_error,
                   .destroy = free,
                   .throttle = recorder_throttle};
    return 0;
}

typedef struct recorded {
    const recording *rec;
    bool failure_seen;
    file_error input_error;
    char msg[600];
} recorded;

static int recorded_controls(void *self, const pilot_obs *obs, double *th0, double *ths)
{
    recorded *p = self;
    const long step = obs->snap->step;
    if (step < 0 || step >= p->rec->n) {
        char value[32], allowed[96];
        snprintf(value, sizeof value, "%ld", step);
        snprintf(allowed, sizeof allowed, "0 to %ld (the rows it has)", p->rec->n - 1);
        file_error_set(&p->input_error, p->rec->path, p->rec->header_lines + 1 + (int)p->rec->n,
                       "step", value, allowed,
                       "too short: the recording ends at step %ld (%.3f s) but the run needs "
                       "step %ld",
                       p->rec->n - 1, (double)p->rec->n * p->rec->physics_step_s, step);
        char buf[sizeof p->msg];
        snprintf(p->msg, sizeof p->msg, "%s", file_error_format(&p->input_error, buf, sizeof buf));
        return -1;
    }
    /* The engine must fail where the recording says it did (a scenario's height trigger, say,
     * is only known in flight). */
    const recording_row *row = &p->rec->rows[step];
    const bool failed_now = obs->engine_failed && !p->failure_seen;
    if (obs->engine_failed) p->failure_seen = true;
    if (failed_now != row->failure) {
        char value[8], allowed[160];
        snprintf(value, sizeof value, "%d", row->failure ? 1 : 0);
        snprintf(allowed, sizeof allowed, "%d (the engine %s at this step in this run)",
                 failed_now ? 1 : 0, failed_now ? "fails" : "does not fail");
        if (failed_now)
            file_error_set(&p->input_error, p->rec->path, p->rec->header_lines + 1 + (int)step,
                           "failure", value, allowed,
                           "the scenario fails the engine at step %ld (%.3f s) but the "
                           "recording does not%s",
                           step, obs->t_s,
                           p->rec->failure_step >= 0 ? " (it has the failure elsewhere)" : "");
        else
            file_error_set(&p->input_error, p->rec->path, p->rec->header_lines + 1 + (int)step,
                           "failure", value, allowed,
                           "the recording fails the engine at step %ld (%.3f s) but the "
                           "scenario does not fail it there",
                           step, obs->t_s);
        char buf[sizeof p->msg];
        snprintf(p->msg, sizeof p->msg, "%s", file_error_format(&p->input_error, buf, sizeof buf));
        return -1;
    }
    *th0 = row->collective_rad;
    *ths = row->cyclic_rad;
    return 0;
}

static int recorded_throttle(void *self, const pilot_obs *obs, double *throttle)
{
    const recorded *p = self;
    *throttle = p->rec->rows[obs->snap->step].throttle; /* the step was checked by controls */
    return 0;
}

static const char *recorded_error(void *self)
{
    return ((recorded *)self)->msg;
}

int pilot_recorded_create(pilot *out, const recording *rec, char *msg, size_t msg_size)
{
    recorded *p = calloc(1, sizeof *p);
    if (!p) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    p->rec = rec;
    *out = (pilot){.name = "recorded",
                   .self = p,
                   .controls = recorded_controls,
                   .error = recorded_error,
                   .destroy = free,
                   .throttle = rec->has_throttle ? recorded_throttle : NULL};
    return 0;
}

const file_error *pilot_recorded_input_error(const pilot *p)
{
    if (!p || p->controls != recorded_controls) return NULL;
    const recorded *r = p->self;
    return r->input_error.message[0] ? &r->input_error : NULL;
}
