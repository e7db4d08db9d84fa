/* live_replan.c: a flight flown with the live ghost beside it (see live_replan.h). */
#include "app/view/live_replan.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/run/app_pilot.h"
#include "app/run/run_io.h"

int live_replan_fly(session *s, live_ghost *g, const live_replan_hooks *h, session_status *status,
                    char *msg, size_t msg_size)
{
    static const live_replan_hooks none = {0};
    if (!h) h = &none;
    long steps = 0;
    for (;;) {
        if (h->cancelled && h->cancelled(h->ctx)) return 1;
        *status = session_step(s);
        if (*status == SESSION_ERROR) return 0;
        if (g && live_ghost_after_step(g, s)) {
            snprintf(msg, msg_size, "out of memory recording the live ghost's flight");
            return -1;
        }
        if (h->on_step && h->on_step(h->ctx, s, msg, msg_size)) return -1;
        if (h->progress && h->expected_steps > 0 && ++steps % 100 == 0)
            h->progress(h->ctx, (double)steps / (double)h->expected_steps);
        if (*status != SESSION_RUNNING) return 0;
    }
}

int live_replan_recording(const scenario *sc, model_aero aero, const char *path,
                          const live_replan_hooks *h, live_replan *out, file_error *ferr, char *msg,
                          size_t msg_size)
{
    memset(out, 0, sizeof *out);
    file_error_clear(ferr);
    /* `autorot sim SCENARIO --pilot recorded:PATH --live-ghost --aero A`, step for step:
     * sim_read_args, sim_prepare and sim_fly. */
    const model_opts mo = {.aero = aero};
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, &mo);
    app_pilot ap = {.kind = SCENARIO_PILOT_RECORDED, .recording_path = path};
    int rc = app_pilot_create(&ap, sc, &m, NULL, ferr, msg, msg_size);
    if (rc == 0 && app_pilot_check_failure(&ap, sc, ferr)) rc = 2;
    if (rc) {
        app_pilot_free(&ap);
        return rc == 2 ? 2 : -1;
    }
    out->partial = ap.rec.partial;
    out->ghost = live_ghost_create(sc, PLANNER_DETERMINISTIC, msg, msg_size);
    if (!out->ghost) {
        app_pilot_free(&ap);
        return -1;
    }
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.opts = mo;
    d.pilot = &ap.pl;
    d.telemetry_every = app_telemetry_every(100.0, sc->physics_step_s);
    app_pilot_session_setup(&ap, &d);
    file_error start_err;
    file_error_clear(&start_err);
    d.bad_input = &start_err;
    session *s = session_create(&d, msg, msg_size);
    if (!s) {
        rc = -1;
        if (start_err.message[0]) {
            *ferr = start_err;
            rc = 2;
        }
    } else {
        live_replan_hooks hk = h ? *h : (live_replan_hooks){0};
        if (hk.expected_steps <= 0) hk.expected_steps = ap.rec.n;
        rc = live_replan_fly(s, out->ghost, &hk, &out->status, msg, msg_size);
        const file_error *rec_err = pilot_recorded_input_error(&ap.pl);
        if (rc == 0 && rec_err) { /* the recording is too short for the flight it starts */
            *ferr = *rec_err;
            rc = 2;
        }
        out->summary = *session_get_summary(s);
        session_destroy(s);
    }
    app_pilot_free(&ap);
    if (rc) live_replan_free(out);
    return rc;
}

void live_replan_free(live_replan *r)
{
    live_ghost_destroy(r->ghost);
    memset(r, 0, sizeof *r);
}
