/* fly_loop.c: the window's real-time loop (see fly.h).
 *
 * One frame: the input script plays what is due; SDL's events go to the devices (axes, plugs,
 * the control keys) and to the loop's own keys; the flight advances by whole physics steps out
 * of the accumulator; the flight view samples the newest state; the frame is drawn and shown;
 * the recording is flushed when FLY_FLUSH_S of wall time has passed. Screens: the ghost being
 * solved, the calibration, the flight, the verdict (FLY_LANDED_S) and the debrief.
 *
 * Keys (the README lists them): F the engine failure (key mode and manual scenarios), P or
 * Pause pause, Esc pause (and quit while paused or in the debrief), Q quit, R fly the scenario
 * again, N the next scenario of the directory, C the camera, G the ghost on or off, D the
 * debrief's other page (the time histories, the flare against height), M the sound on or off,
 * '-' and '=' its volume (app/fly/fly_audio.h); a gamepad's
 * Start pauses, Y flies again, X the next scenario, Back quits. The controls' keys are the
 * mapping's (input/mapping.h).
 */
#define _POSIX_C_SOURCE 200809L
#include "app/fly/fly.h"

#include <SDL.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app/cli/output.h"
#include "app/debrief/debrief_figure.h"
#include "app/debrief/flare_debrief.h"
#include "app/fly/fly_audio.h"
#include "app/fly/fly_calibrate.h"
#include "app/fly/fly_screens.h"
#include "app/fly/logbook.h"
#include "app/run/app_pilot.h"
#include "app/run/run_io.h"
#include "app/run/run_summary.h"
#include "app/view/flight_view.h"
#include "app/view/hv_inset.h"
#include "app/view/live_ghost.h"
#include "input/pilots.h"
#include "input/recording.h"
#include "render/png_io.h"
#include "sim/base/clock.h"
#include "sim/files/atomic_file.h"
#include "sim/model/units.h"
#include "sim/world/session.h"

typedef enum fly_state {
    FLY_SOLVING = 0,
    FLY_CALIBRATING,
    FLY_FLYING,
    FLY_LANDED,
    FLY_DEBRIEF,
    FLY_QUIT,
} fly_state;

/* One flight: the session, the human pilot and its recorder, the view and the kept rows. */
typedef struct fly_flight {
    bool active;
    session *s;
    pilot human, recorder;
    bool have_human, have_recorder;
    recording_writer rw;
    bool rec_open;
    flight_view *view;
    telemetry_rows rows; /* for the debrief */
    logbook_entry entry;
    double flushed_wall_s;
    session_status status;
    bool done;
    double done_wall_s;
    double random_failure_s; /* FLY_FAILURE_RANDOM: world time */
    recording_failure_source failure_source;
    bool picture_ready;
    bool finished;    /* its logbook entry is written */
    flare_debrief fd; /* its flare against the optimum's (after the finish) */
    bool have_fd;
    int page; /* the debrief's: 0 the time histories, 1 the flare against height */
} fly_flight;

typedef struct fly_ctx {
    const fly_def *d;
    fly_result *res;
    int rc;
    fly_state state;
    render_def rdef;
    render_ctx *r;
    fly_picture pic;
    input_devices *dev;
    input_script_player *script;
    input_controls ic;
    input_mapping mapping;
    /* The scenarios of "next" (fly_def's), and the one flown. */
    char **scen;
    int n_scen, cur;
    scenario *sc;
    app_optimal opt;
    live_ghost *lg;            /* the scenario's live ghost (NULL: --no-live-ghost, or it failed) */
    const render_hv_point *hv; /* fly_def's, or its hv_lookup's for the scenario */
    int hv_n;
    bool hv_inset;
    const char *hv_note; /* the inset's words without a diagram (NULL: the HUD's own) */
    fly_flight fl;
    fly_calibration cal;
    fly_audio audio; /* the sound (fly_audio.h) */
    /* The clock. */
    double clock_s; /* the window's: frames / 60 (steps) or wall time since the first frame */
    double start_wall_s, last_wall_s, acc_s;
    double
        clock0_wall_s; /* the real clock's zero: the first frame (after the first plan and trim) */
    bool paused;
    double flight_s;                            /* flight time flown */
    double speed_flight_s, speed_wall_s, speed; /* this second's flight and wall time */
    /* Per-frame figures. */
    double *frame_ms, *lag_ms;
    long n_frames, cap_frames;
    double latency_ms[4096];
    int n_latency;
    double script_event_wall;
    bool show_ghost;
    int camera; /* render_camera_kind */
    uint64_t rng;
    char msg[1600];
} fly_ctx;

/* ---- Small helpers ------------------------------------------------------------------------- */

/* splitmix64: the seeded random failure time (reproducible from --seed). */
static double next_uniform(uint64_t *s)
{
    uint64_t z = (*s += UINT64_C(0x9e3779b97f4a7c15));
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    z ^= z >> 31;
    return (double)(z >> 11) * 0x1.0p-53;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The p-quantile (0..1) of n values (sorted copy), 0 for none. */
static double quantile(const double *v, long n, double p)
{
    if (n <= 0) return 0.0;
    double *c = malloc((size_t)n * sizeof *c);
    if (!c) return NAN;
    memcpy(c, v, (size_t)n * sizeof *c);
    qsort(c, (size_t)n, sizeof *c, cmp_double);
    long k = (long)ceil(p * (double)n) - 1;
    if (k < 0) k = 0;
    if (k >= n) k = n - 1;
    const double q = c[k];
    free(c);
    return q;
}

static int record_frame(fly_ctx *c, double frame_ms, double lag_ms)
{
    if (c->n_frames == c->cap_frames) {
        const long cap = c->cap_frames ? 2 * c->cap_frames : 4096;
        double *f = realloc(c->frame_ms, (size_t)cap * sizeof *f);
        if (f) c->frame_ms = f;
        double *l = realloc(c->lag_ms, (size_t)cap * sizeof *l);
        if (l) c->lag_ms = l;
        if (!f || !l) return -1;
        c->cap_frames = cap;
    }
    c->frame_ms[c->n_frames] = frame_ms;
    c->lag_ms[c->n_frames] = lag_ms;
    c->n_frames++;
    return 0;
}

/* The scenarios for "next" (fly_def's list, in its order), the first the one flown. */
static int list_scenarios(fly_ctx *c, const fly_def *d)
{
    c->scen = calloc((size_t)d->n_scenarios + 1, sizeof *c->scen);
    if (!c->scen || !(c->scen[c->n_scen++] = strdup(d->scenario_path))) return -1;
    for (int i = 0; i < d->n_scenarios; i++)
        if (strcmp(d->scenarios[i], d->scenario_path) != 0 &&
            !(c->scen[c->n_scen++] = strdup(d->scenarios[i])))
            return -1;
    return 0;
}

/* The H-V inset for the scenario just loaded (fly_def.hv_lookup). */
static void lookup_hv(fly_ctx *c)
{
    if (c->d->hv_lookup) c->d->hv_lookup(c->d->hv_lookup_ctx, c->sc, &c->hv, &c->hv_n, &c->hv_note);
}

static int present_picture(fly_ctx *c)
{
    if (render_draw_picture(c->r, c->pic.px, c->pic.stride) != 0 || render_present(c->r) != 0) {
        fprintf(stderr, "autorot fly: %s\n", render_error(c->r));
        return -1;
    }
    return 0;
}

/* ---- The flight ---------------------------------------------------------------------------- */

static const char *failure_name(const fly_ctx *c)
{
    switch (c->fl.failure_source) {
    case RECORDING_FAILURE_KEY:
        return "key";
    case RECORDING_FAILURE_RANDOM:
        return "random";
    default:
        return "scenario";
    }
}

/* The flight's summary: the `autorot sim` keys and the cockpit's. */
static json_t *flight_summary(fly_ctx *c)
{
    fly_flight *f = &c->fl;
    const session_summary *sum = session_get_summary(f->s);
    json_t *o = json_object();
    json_object_set_new(o, "scenario", json_string(c->sc->path));
    json_object_set_new(o, "pilot", json_string("human"));
    json_object_set_new(o, "aero", json_string(model_aero_name(c->d->aero)));
    run_summary_add(o, sum, f->status);
    json_object_set_new(o, "complete", json_boolean(f->done));
    json_object_set_new(o, "failure", json_string(failure_name(c)));
    if (f->failure_source == RECORDING_FAILURE_RANDOM) {
        json_object_set_new(o, "failure_random_time_s", output_real(f->random_failure_s));
        json_object_set_new(o, "seed", json_integer((json_int_t)(c->d->seed & 0x7fffffffffffffff)));
    }
    json_object_set_new(o, "failure_time_s",
                        sum->failure_time_s >= 0 ? output_real(sum->failure_time_s) : json_null());
    json_object_set_new(o, "input_device", json_string(input_devices_name(c->dev)));
    json_object_set_new(o, "device_pickups", json_integer(c->ic.pickups));
    json_object_set_new(o, "device_unplugs", json_integer(input_devices_unplugs(c->dev)));
    json_object_set_new(o, "recording", json_string(f->entry.recording));
    json_object_set_new(o, "ghost", json_boolean(c->opt.usable && c->d->ghost));
    if (c->lg) live_ghost_summary_add(c->lg, o);
    if (c->opt.attempted)
        json_object_set_new(o, "optimal_touchdown_ellipse",
                            c->opt.usable ? output_real(c->opt.so.landing.ocp.objective)
                                          : json_null());
    return o;
}

static debrief_figure_def flight_debrief_def(const fly_ctx *c)
{
    debrief_figure_def dd = {.rows = c->fl.rows.rows,
                             .n_rows = c->fl.rows.n,
                             .summary = session_get_summary(c->fl.s),
                             .sc = c->sc,
                             .pilot_label = "trainee",
                             .optimal = c->opt.usable ? &c->opt.so.landing.traj : NULL,
                             .optimal_height_at_failure_m = c->opt.so.height_at_failure_m};
    if (c->lg) { /* E*(t) and the safe landing's loss */
        const live_ghost_stats *ls = live_ghost_get_stats(c->lg);
        dd.e_star_count = live_ghost_e_series(c->lg, &dd.e_star_time_s, &dd.e_star);
        dd.safe_landing_lost_s = ls->lost ? ls->lost_at.t_s : NAN;
    }
    return dd;
}

/* Finishes the flight: the recording completed (or left partial), the summary and the debrief
 * figure into the logbook, a copy for --record. The flight stays for the debrief screen. */
static void flight_finish(fly_ctx *c)
{
    fly_flight *f = &c->fl;
    if (!f->active || f->finished) return;
    f->finished = true;
    if (f->rec_open) {
        f->rec_open = false;
        /* An unfinished flight's recording is left partial; a write that failed (a full disk)
         * is said all the same. */
        const bool cut = !f->done && f->rw.f.fp && (fflush(f->rw.f.fp) != 0 || ferror(f->rw.f.fp));
        const int cut_errno = errno;
        if (f->done ? recording_writer_commit(&f->rw) : (recording_writer_abort(&f->rw), 0)) {
            char m[1200];
            fprintf(stderr, "autorot fly: %s\n", atomic_file_message(&f->rw.f, m, sizeof m));
            c->rc = 1;
        } else if (cut) {
            fprintf(stderr, "autorot fly: the recording was cut short: a write failed (%s)\n",
                    strerror(cut_errno));
            c->rc = 1;
        }
    }
    json_t *o = flight_summary(c);
    const debrief_figure_def dd = flight_debrief_def(c);
    const bool failed = session_get_summary(f->s)->failure_time_s >= 0.0;
    if (failed && debrief_figure_write(&dd, f->entry.debrief, c->msg, sizeof c->msg) == 0)
        json_object_set_new(o, "debrief", json_string(f->entry.debrief));
    else
        json_object_set_new(o, "debrief", json_null());
    /* The flare against the optimum's: numbers and words in the summary, its figure beside. */
    char flare_png[1200];
    if (failed && flare_debrief_init(&f->fd, c->sc, c->opt.usable ? &c->opt.so.landing.traj : NULL,
                                     c->opt.so.height_at_failure_m, c->msg, sizeof c->msg) == 0) {
        f->have_fd = true;
        if (flare_debrief_add(&f->fd, "trainee", f->rows.rows, f->rows.n, session_get_summary(f->s),
                              c->msg, sizeof c->msg) == 0) {
            json_t *fj = flare_debrief_flight_json(&f->fd, 0);
            if (fj) json_object_set_new(o, "flare", fj);
            if (flare_debrief_figure_path(f->entry.debrief, flare_png, sizeof flare_png) == 0 &&
                flare_debrief_figure_write(&f->fd, flare_png, c->msg, sizeof c->msg) == 0)
                json_object_set_new(o, "debrief_flare", json_string(flare_png));
        }
    }
    if (fly_logbook_flight_finish(c->d->logbook, &f->entry, o, c->msg, sizeof c->msg)) {
        fprintf(stderr, "autorot fly: %s\n", c->msg);
        c->rc = 1;
    }
    while (fly_logbook_take_error(c->d->logbook, c->msg, sizeof c->msg)) {
        fprintf(stderr, "autorot fly: the logbook: %s\n", c->msg);
        c->rc = 1;
    }
    if (c->d->record_path) {
        if (logbook_copy(f->entry.recording, c->d->record_path, c->msg, sizeof c->msg)) {
            fprintf(stderr, "autorot fly: %s\n", c->msg);
            c->rc = 1;
        }
    }
    json_decref(c->res->last_flight);
    c->res->last_flight = o;
    c->res->flights++;
    snprintf(c->res->recording, sizeof c->res->recording, "%s",
             c->d->record_path ? c->d->record_path : f->entry.recording);
    fprintf(stderr, "autorot fly: %s flight: %s (%s)\n", f->done ? "a" : "an unfinished",
            touchdown_verdict_name(session_get_summary(f->s)->touchdown.verdict),
            f->entry.recording);
}

/* Finishes the flight if it is not yet, and frees it. */
static void flight_end(fly_ctx *c)
{
    fly_flight *f = &c->fl;
    if (!f->active) return;
    fly_audio_set_active(&c->audio, false);
    flight_finish(c);
    session_destroy(f->s);
    if (f->have_recorder) pilot_destroy(&f->recorder);
    if (f->have_human) pilot_destroy(&f->human);
    flight_view_destroy(f->view);
    telemetry_rows_free(&f->rows);
    if (f->have_fd) flare_debrief_free(&f->fd);
    memset(f, 0, sizeof *f);
}

/* Starts a flight of c->sc: trims, opens the logbook's recording, resets the controls. */
static int flight_start(fly_ctx *c)
{
    fly_flight *f = &c->fl;
    flight_end(c); /* the last one, kept for its debrief */
    const fly_def *d = c->d;
    const scenario *sc = c->sc;
    if (pilot_human_create(&f->human, &c->ic, c->msg, sizeof c->msg)) goto fail;
    f->have_human = true;
    session_def sd;
    session_def_default(&sd);
    sd.sc = sc;
    sd.opts.aero = d->aero;
    sd.telemetry_every = app_telemetry_every(100.0, sc->physics_step_s);
    sd.on_row = telemetry_rows_keep;
    sd.row_ctx = &f->rows;
    f->failure_source = RECORDING_FAILURE_SCENARIO;
    if (d->failure == FLY_FAILURE_KEY || sc->failure_kind == SCENARIO_FAILURE_MANUAL)
        f->failure_source = RECORDING_FAILURE_KEY;
    if (d->failure == FLY_FAILURE_RANDOM) {
        f->failure_source = RECORDING_FAILURE_RANDOM;
        f->random_failure_s =
            d->failure_min_s + next_uniform(&c->rng) * (d->failure_max_s - d->failure_min_s);
        sd.failure_at_step_set = true;
        sd.failure_at_step = lround(f->random_failure_s / sc->physics_step_s);
    }
    if (f->failure_source != RECORDING_FAILURE_SCENARIO)
        sd.failure_source = SESSION_FAILURE_EXTERNAL;
    /* The recorder wraps the human pilot: what the session applies goes to the file. */
    if (fly_logbook_flight_start(d->logbook, sc, NULL, input_devices_name(c->dev), failure_name(c),
                                 &f->entry, c->msg, sizeof c->msg))
        goto fail;
    const recording_meta meta = {.aero = d->aero, .failure_source = f->failure_source};
    f->rec_open = true;
    if (recording_writer_open_stream(&f->rw, f->entry.recording, sc, &meta) ||
        pilot_recorder_create(&f->recorder, &f->human, &f->rw, &sc->heli, c->msg, sizeof c->msg)) {
        if (f->rw.f.error) atomic_file_message(&f->rw.f, c->msg, sizeof c->msg);
        goto fail;
    }
    f->have_recorder = true;
    sd.pilot = &f->recorder;
    f->s = session_create(&sd, c->msg, sizeof c->msg);
    if (!f->s) goto fail;
    /* The controls start at the powered trim: the trainee takes them over from there. */
    const trim_result *tr = &session_get_summary(f->s)->trim;
    input_controls_init(&c->ic, heli_collective_position(&sc->heli, tr->c[MODEL_COLLECTIVE]),
                        heli_cyclic_position(&sc->heli, tr->c[MODEL_CYCLIC]),
                        c->mapping.keyboard.collective_rate_travel_per_s,
                        c->mapping.keyboard.cyclic_rate_travel_per_s);
    input_devices_reset_controls(c->dev);
    if (c->lg) live_ghost_reset(c->lg);
    const flight_view_def vd = {.sc = sc,
                                .opts = {.aero = d->aero},
                                .ghost = c->opt.usable ? &c->opt.so.landing.traj : NULL,
                                .ghost_height_at_failure_m = c->opt.so.height_at_failure_m};
    f->view = flight_view_create(&vd, c->msg, sizeof c->msg);
    if (!f->view) goto fail;
    f->active = true;
    fly_audio_flight_start(&c->audio, &sc->heli, c->clock_s);
    /* The solve and the screens before are not flight time. */
    f->flushed_wall_s = c->last_wall_s = clock_monotonic_s();
    c->speed_wall_s = c->speed_flight_s = 0.0;
    c->acc_s = 0.0;
    c->paused = false;
    c->state = FLY_FLYING;
    fprintf(stderr, "autorot fly: flying %s (%s); recording %s\n", sc->path,
            input_devices_name(c->dev), f->entry.recording);
    return 0;
fail:
    fprintf(stderr, "autorot fly: %s\n", c->msg);
    if (f->rec_open) recording_writer_abort(&f->rw);
    if (f->entry.started) { /* its row says so, its recording kept */
        json_t *o = json_object();
        json_object_set_new(o, "status", json_string("error"));
        json_object_set_new(o, "reason", json_string(c->msg));
        json_object_set_new(o, "complete", json_false());
        char m[1200];
        if (fly_logbook_flight_finish(d->logbook, &f->entry, o, m, sizeof m))
            fprintf(stderr, "autorot fly: %s\n", m);
        json_decref(o);
    }
    session_destroy(f->s);
    if (f->have_recorder) pilot_destroy(&f->recorder);
    if (f->have_human) pilot_destroy(&f->human);
    flight_view_destroy(f->view);
    memset(f, 0, sizeof *f);
    return -1;
}

/* ---- The scenario -------------------------------------------------------------------------- */

/* Loads scenario k of the list and solves its ghost (the window shows that it does). */
static int load_scenario(fly_ctx *c, int k)
{
    scenario *sc;
    if (app_load_scenario("fly", c->scen[k], &sc)) {
        c->rc = 2;
        return -1;
    }
    live_ghost_destroy(c->lg); /* it points to the scenario */
    c->lg = NULL;
    free(c->sc);
    c->sc = sc;
    c->cur = k;
    lookup_hv(c);
    /* The next scenario may fly another helicopter file: its meshes. */
    if (c->r && render_set_helicopter(c->r, &sc->heli)) {
        fprintf(stderr, "autorot fly: %s\n", render_error(c->r));
        return -1;
    }
    if (c->d->live_ghost) {
        c->lg = live_ghost_create(
            sc, c->d->clock == FLY_CLOCK_STEPS ? PLANNER_DETERMINISTIC : PLANNER_ASYNC, c->msg,
            sizeof c->msg);
        if (!c->lg) fprintf(stderr, "autorot fly: no live ghost: %s\n", c->msg);
    }
    app_optimal_free(&c->opt);
    if (c->camera < 0 || c->d->camera < 0)
        c->camera = (int)flight_view_camera(c->d->camera >= 0 ? (scenario_camera_kind)c->d->camera
                                                              : sc->camera);
    if (c->d->ghost) {
        const char *lines[] = {sc->name, "the optimal landing from the scenario's failure",
                               "(a second or two)"};
        fly_screen_message(&c->pic, "Solving the ghost", lines, 3);
        if (present_picture(c)) return -1;
        app_optimal_solve_reported(&c->opt, "fly", " (the ghost)", ": flying without a ghost", sc,
                                   c->d->aero, c->d->rate_limits);
    }
    return 0;
}

/* ---- Notices ------------------------------------------------------------------------------- */

static void notice(render_hud *h, render_notice_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void notice(render_hud *h, render_notice_level level, const char *fmt, ...)
{
    if (h->notice_count >= RENDER_NOTICES_MAX) return;
    render_notice *n = &h->notices[h->notice_count++];
    n->level = level;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(n->text, sizeof n->text, fmt, ap);
    va_end(ap);
}

static void flight_notices(fly_ctx *c, render_hud *h)
{
    static const char *const names[INPUT_CONTROLS] = {"collective lever", "cyclic stick",
                                                      "throttle"};
    const input_device_state ds = input_devices_state(c->dev);
    fly_result *r = c->res;
    if (ds == INPUT_DEVICE_UNPLUGGED) {
        notice(h, RENDER_NOTICE_WARNING, "DEVICE UNPLUGGED: controls held, keyboard live");
        r->notice_unplugged++;
    }
    bool move = false, pickup = false;
    for (int i = 0; i < INPUT_CONTROLS; i++) {
        const input_control *k = &c->ic.c[i];
        if (k->state == INPUT_WAIT_MOTION) {
            notice(h, RENDER_NOTICE_CAUTION, "Move the %s to take it over", names[i]);
            move = true;
        } else if (k->state == INPUT_WAIT_PICKUP && k->have_device) {
            notice(h, RENDER_NOTICE_CAUTION, "Bring the %s to %.0f %% (it is at %.0f %%)", names[i],
                   100.0 * (i ? 0.5 * (k->position + 1) : k->position),
                   100.0 * (i ? 0.5 * (k->device_position + 1) : k->device_position));
            pickup = true;
        }
    }
    r->notice_move += move;
    r->notice_pickup += pickup;
    if (c->paused) {
        notice(h, RENDER_NOTICE_INFO, "PAUSED: P to fly on, R to start again, Q to quit");
        r->notice_paused++;
    }
    if (c->d->clock == FLY_CLOCK_REAL && c->speed < 0.95 && !c->paused) {
        notice(h, RENDER_NOTICE_CAUTION, "SLOW MOTION: %.2fx (this computer is behind)", c->speed);
        r->notice_slow++;
    }
    char sound[RENDER_NOTICE_LEN];
    if (fly_audio_notice(&c->audio, c->clock_s, sound, sizeof sound)) {
        notice(h, RENDER_NOTICE_INFO, "%s", sound);
        r->notice_sound++;
    }
    const session_summary *sum = session_get_summary(c->fl.s);
    if (sum->failure_time_s < 0.0) {
        if (c->fl.failure_source == RECORDING_FAILURE_KEY)
            notice(h, RENDER_NOTICE_INFO, "F: fail the engine");
        if (c->clock_s < 10.0 || c->paused) {
            if (ds == INPUT_DEVICE_NONE)
                notice(h, RENDER_NOTICE_INFO, "Keyboard: %s/%s collective, %s/%s cyclic",
                       input_devices_key_name(c->dev, INPUT_KEY_COLLECTIVE_UP),
                       input_devices_key_name(c->dev, INPUT_KEY_COLLECTIVE_DOWN),
                       input_devices_key_name(c->dev, INPUT_KEY_CYCLIC_FORWARD),
                       input_devices_key_name(c->dev, INPUT_KEY_CYCLIC_AFT));
            else
                notice(h, RENDER_NOTICE_INFO, "%.80s", input_devices_name(c->dev));
        }
    }
}

/* ---- One frame ----------------------------------------------------------------------------- */

static void loop_keys(fly_ctx *c, const SDL_Event *e, bool *retry, bool *next)
{
    SDL_Keycode k = 0;
    if (e->type == SDL_KEYDOWN && !e->key.repeat) k = e->key.keysym.sym;
    if (e->type == SDL_CONTROLLERBUTTONDOWN) {
        switch (e->cbutton.button) {
        case SDL_CONTROLLER_BUTTON_START:
            k = SDLK_p;
            break;
        case SDL_CONTROLLER_BUTTON_Y:
            k = SDLK_r;
            break;
        case SDL_CONTROLLER_BUTTON_X:
            k = SDLK_n;
            break;
        case SDL_CONTROLLER_BUTTON_BACK:
            k = SDLK_q;
            break;
        default:
            break;
        }
    }
    if (!k) return;
    const bool flying = c->state == FLY_FLYING || c->state == FLY_LANDED;
    switch (k) {
    case SDLK_q:
        c->state = FLY_QUIT;
        break;
    case SDLK_ESCAPE:
        if (flying && !c->paused)
            c->paused = true;
        else if (c->state != FLY_CALIBRATING)
            c->state = FLY_QUIT;
        break;
    case SDLK_p:
    case SDLK_PAUSE:
        if (flying) c->paused = !c->paused;
        break;
    case SDLK_r:
        *retry = true;
        break;
    case SDLK_n:
        *next = true;
        break;
    case SDLK_c:
        c->camera = c->camera == RENDER_CAMERA_SIDE    ? RENDER_CAMERA_CHASE
                    : c->camera == RENDER_CAMERA_CHASE ? RENDER_CAMERA_COCKPIT
                                                       : RENDER_CAMERA_SIDE;
        break;
    case SDLK_g:
        c->show_ghost = !c->show_ghost;
        break;
    case SDLK_d:
        if (c->state == FLY_DEBRIEF) {
            c->fl.page = !c->fl.page;
            c->fl.picture_ready = false;
        }
        break;
    case SDLK_f:
        if (c->state == FLY_FLYING && c->fl.failure_source == RECORDING_FAILURE_KEY &&
            session_get_summary(c->fl.s)->failure_time_s < 0.0)
            session_trigger_failure(c->fl.s); /* at the start of the next step */
        break;
    default:
        (void)fly_audio_key(&c->audio, (int32_t)k, c->clock_s); /* M, -, = */
        break;
    }
}

/* Steps the flight for this frame. Returns the wall time it was given but did not fly because
 * the flight ended first (the accumulator then dropped; s), so that the flight's wall time
 * counts only what was flown. */
static double advance(fly_ctx *c, double wall_dt_s)
{
    fly_flight *f = &c->fl;
    const double dt = c->sc->physics_step_s;
    double add = c->d->clock == FLY_CLOCK_STEPS ? 1.0 / FLY_STEPS_FPS : wall_dt_s;
    if (add > FLY_MAX_FRAME_S) {
        c->res->slowed_s += add - FLY_MAX_FRAME_S; /* the flight slows down; no spiral */
        add = FLY_MAX_FRAME_S;
    }
    c->acc_s += add;
    bool first = true;
    while (c->acc_s >= dt - 1e-12 && !f->done) {
        f->status = session_step(f->s);
        if (c->lg && f->status != SESSION_ERROR && live_ghost_after_step(c->lg, f->s))
            fprintf(stderr, "autorot fly: out of memory for the live ghost's record\n");
        c->acc_s -= dt;
        c->flight_s += dt;
        c->res->flight_s += dt;
        if (first && c->script_event_wall > 0.0) {
            /* A scripted device event of this frame reached the physics step just flown. */
            if (c->n_latency < (int)(sizeof c->latency_ms / sizeof c->latency_ms[0]))
                c->latency_ms[c->n_latency++] = 1e3 * (clock_monotonic_s() - c->script_event_wall);
            c->script_event_wall = 0.0;
        }
        first = false;
        if (f->status != SESSION_RUNNING) {
            f->done = true;
            f->done_wall_s = clock_monotonic_s();
            const session_summary *sum = session_get_summary(f->s);
            if (f->status == SESSION_ERROR || sum->message[0])
                fprintf(stderr, "autorot fly: %s\n", sum->message);
        }
    }
    const double dropped = f->done ? c->acc_s : 0.0;
    if (f->done) c->acc_s = 0.0;
    return dropped;
}

/* A sample of the newest state, with the live ghost's plan now when there is one. */
static int capture(fly_ctx *c)
{
    if (!c->lg) return flight_view_capture(c->fl.view, c->fl.s);
    const telemetry_row *r = session_last_row(c->fl.s);
    if (r->engine_failed == 0.0) return flight_view_capture_live(c->fl.view, c->fl.s, NULL, NAN);
    const planner_plan *pl = live_ghost_latest(c->lg, r->time_since_failure_s);
    return flight_view_capture_live(c->fl.view, c->fl.s, pl,
                                    live_ghost_x_at(c->lg, pl->state_time_s));
}

static int draw_flight(fly_ctx *c)
{
    render_frame fr;
    const flight_view_opts vo = {.ghost = c->show_ghost && c->d->ghost,
                                 .hv_boundary = c->hv,
                                 .hv_boundary_count = c->hv_n,
                                 .hv_note = c->hv_note};
    flight_view_frame(c->fl.view, flight_view_count(c->fl.view) - 1, &vo, &fr);
    fr.camera = (render_camera_kind)c->camera;
    flight_notices(c, &fr.hud);
    if (render_draw(c->r, &fr) != 0 || render_present(c->r) != 0) {
        fprintf(stderr, "autorot fly: %s\n", render_error(c->r));
        return -1;
    }
    return 0;
}

static int draw_time_figure(const void *ctx, int w, int h, uint8_t *px, int stride, char *msg,
                            size_t msg_size)
{
    return debrief_figure_draw(ctx, w, h, px, stride, msg, msg_size);
}

static int draw_flare_figure(const void *ctx, int w, int h, uint8_t *px, int stride, char *msg,
                             size_t msg_size)
{
    return flare_debrief_figure_draw(ctx, w, h, px, stride, msg, msg_size);
}

/* Splits text at spaces into lines of at most width characters (up to max lines). */
static int wrap_words(const char *text, int width, char lines[][160], int max)
{
    int n = 0;
    const char *p = text;
    for (int len; n < max && (len = output_wrap(&p, width)) > 0;)
        snprintf(lines[n++], 160, "%.*s", len, p - len);
    return n;
}

static int draw_debrief(fly_ctx *c)
{
    fly_flight *f = &c->fl;
    if (!f->picture_ready) {
        const session_summary *sum = session_get_summary(f->s);
        const touchdown_result *td = &sum->touchdown;
        char l[7][160];
        int n = 0;
        snprintf(l[n++], sizeof l[0], "%s   %.140s", touchdown_verdict_name(td->verdict),
                 td->reason);
        char keys[160];
        const bool flare = f->have_fd && f->fd.n_flights == 1;
        snprintf(keys, sizeof keys,
                 "%sR: fly it again    N: the next scenario (%d of %d)    Q: quit",
                 flare ? (f->page ? "D: the time histories    " : "D: the flare    ") : "",
                 c->cur + 1, c->n_scen);
        char m[256] = "";
        if (f->page == 1 && flare) {
            /* The flare's first sentence (the collective flare against the optimum's) under the
             * figure, which has the whole paragraph. */
            char first[600];
            snprintf(first, sizeof first, "%.590s", f->fd.flights[0].words);
            char *stop = strstr(first, ". ");
            if (stop) stop[1] = '\0';
            n += wrap_words(first, c->pic.width >= 1200 ? 130 : 90, l + n, 2);
            snprintf(l[n++], sizeof l[0], "%s", keys);
            const char *lines[7];
            for (int i = 0; i < n; i++) lines[i] = l[i];
            (void)fly_screen_figure(&c->pic, draw_flare_figure, &f->fd, lines, n, m, sizeof m);
        } else {
            if (td->verdict != TOUCHDOWN_NONE)
                snprintf(l[n++], sizeof l[0],
                         "touchdown %.1f s after the failure: %.1f ft/s down, %.0f kt, pitch "
                         "%+.1f deg, rotor %.0f %%, ellipse E = %.2f",
                         sum->failure_time_s >= 0 ? td->t_s - sum->failure_time_s : NAN,
                         units_ft(td->w_mps), units_kt(td->u_mps), units_deg(td->pitch_rad),
                         100.0 * td->omega_rad_s / c->sc->heli.rotor_speed_rad_s, td->ellipse);
            else
                snprintf(l[n++], sizeof l[0], "no touchdown: %.140s", sum->message);
            if (c->opt.usable)
                snprintf(l[n++], sizeof l[0],
                         "the optimal landing: %.1f ft/s down, %.0f kt, E = %.2f",
                         units_ft(c->opt.so.landing.ocp.touchdown_w_mps),
                         units_kt(c->opt.so.landing.ocp.touchdown_u_mps),
                         c->opt.so.landing.ocp.objective);
            else
                snprintf(l[n++], sizeof l[0], "no optimal landing to compare with");
            if (c->lg) {
                char words[400];
                live_ghost_lost_words(live_ghost_get_stats(c->lg), words, sizeof words);
                if (words[0]) snprintf(l[n++], sizeof l[0], "live ghost: %.140s", words);
            }
            snprintf(l[n++], sizeof l[0], "%s", keys);
            const char *lines[7];
            for (int i = 0; i < n; i++) lines[i] = l[i];
            const debrief_figure_def dd = flight_debrief_def(c);
            (void)fly_screen_figure(&c->pic, draw_time_figure, &dd, lines, n, m, sizeof m);
        }
        f->picture_ready = true;
    }
    return present_picture(c);
}

/* The sim speed over each second of wall time flown (the flight time the frames added over
 * the wall time they were given). */
static void track_speed(fly_ctx *c, double wall_dt, double flight_dt)
{
    if (c->paused || c->state != FLY_FLYING) {
        c->speed_wall_s = c->speed_flight_s = 0.0;
        return;
    }
    c->speed_wall_s += wall_dt;
    c->speed_flight_s += flight_dt;
    if (c->speed_wall_s >= 1.0) {
        c->speed = c->speed_flight_s / c->speed_wall_s;
        if (c->speed < c->res->sim_speed_min) c->res->sim_speed_min = c->speed;
        c->speed_wall_s = c->speed_flight_s = 0.0;
    }
}

static int frame(fly_ctx *c)
{
    const double t0 = clock_monotonic_s();
    double wall_dt = t0 - c->last_wall_s;
    c->last_wall_s = t0;
    c->clock_s = c->d->clock == FLY_CLOCK_STEPS ? (double)c->res->frames / FLY_STEPS_FPS
                                                : t0 - c->clock0_wall_s;
    if (c->script && input_script_player_play(c->script, c->clock_s) > 0)
        c->script_event_wall = clock_monotonic_s();
    bool retry = false, next = false;
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
        if (e.type == SDL_QUIT ||
            (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE)) {
            c->state = FLY_QUIT;
            continue;
        }
        if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_FOCUS_LOST)
            input_devices_release_keys(c->dev);
        if (c->state == FLY_CALIBRATING) {
            (void)input_devices_event(c->dev, &e);
            fly_calibration_event(&c->cal, &e);
            continue;
        }
        if (input_devices_event(c->dev, &e)) continue;
        loop_keys(c, &e, &retry, &next);
    }
    if (c->state == FLY_QUIT) return 0;

    int rc = 0;
    double lag_ms = 0.0;
    const double flight_before = c->flight_s;
    if (c->state == FLY_CALIBRATING) {
        const int st = fly_calibration_frame(&c->cal, c->dev, &c->pic);
        rc = present_picture(c);
        if (st != 0) {
            /* Done (written or cancelled): fly with what there is. */
            if (st > 0) {
                c->res->calibrated = true;
                snprintf(c->res->calibration_path, sizeof c->res->calibration_path, "%s",
                         c->d->mapping_out);
                c->mapping = c->cal.result;
                input_devices_destroy(c->dev);
                const input_devices_def dd = {
                    .mapping = &c->mapping, .choice = c->d->input, .index = c->d->input_index};
                c->dev = input_devices_create(&dd, &c->ic, c->msg, sizeof c->msg);
                if (!c->dev) return -1;
                /* SDL announces the devices again to a new listener only at a replug: open the
                 * present one through the same ADDED event. */
                for (int i = 0; i < SDL_NumJoysticks(); i++) {
                    SDL_Event add = {.type = SDL_JOYDEVICEADDED};
                    add.jdevice.which = i;
                    input_devices_event(c->dev, &add);
                }
            }
            if (load_scenario(c, 0) || flight_start(c)) return -1;
        }
    } else if (c->state == FLY_FLYING || c->state == FLY_LANDED) {
        if (retry || next) {
            flight_end(c);
            if (next && load_scenario(c, (c->cur + 1) % c->n_scen)) return -1;
            if (flight_start(c)) return -1;
            wall_dt = 0.0; /* the new flight starts now */
        }
        if (!c->paused) {
            const double unflown = advance(c, wall_dt);
            if (!c->fl.done || c->state == FLY_FLYING) c->res->flight_wall_s += wall_dt - unflown;
        }
        lag_ms = 1e3 * c->acc_s;
        if (c->state == FLY_FLYING && c->fl.done) c->state = FLY_LANDED;
        /* A sample of the newest state (none before the first step: its row is empty). */
        if (session_get_summary(c->fl.s)->steps > 0 && capture(c)) {
            fprintf(stderr, "autorot fly: out of memory\n");
            return -1;
        }
        /* The recording reaches the system at least every FLY_FLUSH_S. */
        if (t0 - c->fl.flushed_wall_s >= FLY_FLUSH_S) {
            recording_writer_flush(&c->fl.rw);
            c->fl.flushed_wall_s = t0;
        }
        if (flight_view_count(c->fl.view) > 0) rc = draw_flight(c);
        if (c->state == FLY_LANDED && clock_monotonic_s() - c->fl.done_wall_s >= FLY_LANDED_S) {
            flight_finish(c); /* the logbook has it now; the debrief shows it */
            c->state = FLY_DEBRIEF;
        }
        /* --clock steps: the verdict's two seconds are frames, so that a test sees them. */
        if (c->state == FLY_LANDED && c->d->clock == FLY_CLOCK_STEPS)
            c->fl.done_wall_s -= 1.0 / FLY_STEPS_FPS;
    } else if (c->state == FLY_DEBRIEF) {
        if (retry || next) {
            flight_end(c); /* before its scenario goes */
            if (next && load_scenario(c, (c->cur + 1) % c->n_scen)) return -1;
            if (flight_start(c)) return -1;
        } else {
            rc = draw_debrief(c);
        }
    }
    /* The sound: the newest state while a flight runs on screen, else silence. */
    fly_audio_update(&c->audio, c->fl.active ? c->fl.s : NULL,
                     (c->state == FLY_FLYING || c->state == FLY_LANDED) && !c->paused);
    if (c->d->slow_frame_s > 0.0) {
        const double until = t0 + c->d->slow_frame_s;
        for (double now = clock_monotonic_s(); now < until; now = clock_monotonic_s())
            SDL_Delay((Uint32)ceil(1e3 * (until - now)));
    }
    const double t1 = clock_monotonic_s();
    if (record_frame(c, 1e3 * (t1 - t0), lag_ms)) return -1;
    track_speed(c, wall_dt, c->flight_s - flight_before);
    c->res->frames++;
    return rc;
}

/* ---- The run ------------------------------------------------------------------------------- */

static void pace(const fly_ctx *c, double frame_start, double period)
{
    if (c->d->clock != FLY_CLOCK_REAL) return;
    const double until = frame_start + period;
    double now = clock_monotonic_s();
    if (now < until - 0.0005) SDL_Delay((Uint32)(1e3 * (until - now)));
}

static int open_window(fly_ctx *c)
{
    const fly_def *d = c->d;
    render_def_default(&c->rdef);
    c->rdef.backend = RENDER_BACKEND_SDL;
    c->rdef.width_px = d->width;
    c->rdef.height_px = d->height;
    c->rdef.window_title = "autorot fly";
    c->rdef.hud = d->hud && !d->empty_scene;
    c->rdef.draw_scene = !d->empty_scene;
    c->rdef.ghost = d->ghost;
    c->rdef.vsync = d->clock == FLY_CLOCK_REAL;
    c->rdef.fullscreen = d->fullscreen;
    c->rdef.hv_inset = c->hv_inset;
    c->rdef.window_readback = d->screenshot_path != NULL; /* taken after the last swap */
    c->r = render_create(&c->rdef, &c->sc->heli, c->msg, sizeof c->msg);
    if (!c->r) {
        fprintf(stderr,
                "autorot fly: cannot open the window (%s).\n"
                "autorot fly: the cockpit needs a display; `autorot replay` flies a scenario "
                "headless and renders it to PNG frames.\n",
                c->msg);
        return -1;
    }
    c->pic.width = d->width;
    c->pic.height = d->height;
    c->pic.stride = 4 * d->width;
    c->pic.px = calloc((size_t)c->pic.stride * (size_t)d->height, 1);
    if (!c->pic.px) {
        fprintf(stderr, "autorot fly: out of memory\n");
        return -1;
    }
    return 0;
}

static void summarize(fly_ctx *c)
{
    fly_result *r = c->res;
    r->frame_ms_p50 = quantile(c->frame_ms, c->n_frames, 0.50);
    r->frame_ms_p99 = quantile(c->frame_ms, c->n_frames, 0.99);
    r->frame_ms_max = quantile(c->frame_ms, c->n_frames, 1.0);
    r->lag_ms_p99 = quantile(c->lag_ms, c->n_frames, 0.99);
    r->lag_ms_max = quantile(c->lag_ms, c->n_frames, 1.0);
    r->input_latency_ms_p99 = c->n_latency ? quantile(c->latency_ms, c->n_latency, 0.99) : NAN;
    snprintf(r->device, sizeof r->device, "%s", c->dev ? input_devices_name(c->dev) : "none");
    r->wall_s = clock_monotonic_s() - c->start_wall_s;
}

static void screenshot(fly_ctx *c)
{
    if (!c->d->screenshot_path || !c->r) return;
    int stride = 0;
    const uint8_t *px = render_pixels(c->r, &stride);
    char m[1024];
    if (!px || render_png_write(c->d->screenshot_path, px, c->d->width, c->d->height, stride, NULL,
                                m, sizeof m)) {
        fprintf(stderr, "autorot fly: screenshot: %s\n", px ? m : render_error(c->r));
        c->rc = 1;
    }
}

int fly_run(const fly_def *d, fly_result *out)
{
    memset(out, 0, sizeof *out);
    out->sim_speed_min = 1.0;
    fly_ctx *c = calloc(1, sizeof *c);
    if (!c) {
        fprintf(stderr, "autorot fly: out of memory\n");
        return 1;
    }
    c->d = d;
    c->res = out;
    c->rc = 0;
    c->camera = -1;
    c->show_ghost = true;
    c->speed = 1.0;
    c->rng = d->seed;
    c->mapping = *d->mapping;
    c->start_wall_s = c->last_wall_s = clock_monotonic_s();
    int rc = 1;
    if (list_scenarios(c, d)) goto done;
    /* The first scenario loads before the window, so that bad input exits 2 at once. */
    if (app_load_scenario("fly", c->scen[0], &c->sc)) {
        rc = 2;
        goto done;
    }
    /* cmd_fly read the H-V file before SDL started (bad input exits 2 even without a
     * display). */
    c->hv = d->hv;
    c->hv_n = d->hv_n;
    c->hv_inset = !d->hv_path || d->hv_inset;
    if (open_window(c)) goto done;
    fly_audio_init(&c->audio, d->mute, d->volume, &c->sc->heli);
    const input_devices_def dd = {
        .mapping = &c->mapping, .choice = d->input, .index = d->input_index};
    c->dev = input_devices_create(&dd, &c->ic, c->msg, sizeof c->msg);
    if (!c->dev) goto done;
    if (d->script) {
        c->script = input_script_player_create(d->script, c->msg, sizeof c->msg);
        if (!c->script) {
            fprintf(stderr, "autorot fly: %s\n", c->msg);
            goto done;
        }
    }
    /* SDL's ADDED events for the devices present: the device opens now. */
    SDL_PumpEvents();
    if (d->calibrate) {
        fly_calibration_init(&c->cal, &c->mapping, d->mapping_out);
        c->state = FLY_CALIBRATING;
    } else {
        free(c->sc);
        c->sc = NULL;
        if (load_scenario(c, 0) || flight_start(c)) goto done;
    }
    /* The display's rate (vsync paces the swap where it exists; the sleep where it does not). */
    SDL_DisplayMode mode;
    const double period = SDL_GetCurrentDisplayMode(0, &mode) == 0 && mode.refresh_rate > 0
                              ? 1.0 / mode.refresh_rate
                              : 1.0 / 60.0;
    bool said_device = false;
    c->clock0_wall_s = clock_monotonic_s();
    while (c->state != FLY_QUIT && (d->max_frames <= 0 || out->frames < d->max_frames)) {
        const double fs = clock_monotonic_s();
        if (frame(c)) {
            c->rc = 1;
            break;
        }
        if (!said_device && c->state == FLY_FLYING) {
            said_device = true;
            if (input_devices_state(c->dev) == INPUT_DEVICE_NONE)
                fprintf(stderr,
                        "autorot fly: no joystick or gamepad: flying on the keyboard (%s "
                        "and %s the collective, arrows the cyclic)\n",
                        input_devices_key_name(c->dev, INPUT_KEY_COLLECTIVE_UP),
                        input_devices_key_name(c->dev, INPUT_KEY_COLLECTIVE_DOWN));
        }
        pace(c, fs, period);
    }
    screenshot(c);
    flight_end(c);
    rc = c->rc;
done:
    fly_audio_close(&c->audio);
    fly_audio_stats_get(&c->audio, &out->audio);
    summarize(c);
    input_script_player_destroy(c->script);
    input_devices_destroy(c->dev);
    render_destroy(c->r);
    free(c->pic.px);
    app_optimal_free(&c->opt);
    live_ghost_destroy(c->lg);
    for (int i = 0; i < c->n_scen; i++) free(c->scen[i]);
    free(c->scen);
    free(c->sc);
    out->frame_ms = c->frame_ms; /* the frame times go to the result */
    out->n_frame_ms = c->n_frames;
    free(c->lag_ms);
    free(c);
    return rc;
}

void fly_result_free(fly_result *r)
{
    json_decref(r->last_flight);
    r->last_flight = NULL;
    free(r->frame_ms);
    r->frame_ms = NULL;
    r->n_frame_ms = 0;
}
