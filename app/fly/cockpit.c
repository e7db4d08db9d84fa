/* cockpit.c: the cockpit model (see cockpit.h): its life, the commands and the frame's advance,
 * the scenarios of the directory, and the flight (its start, physics, frame and end). The
 * screens' own entries are cockpit_screens.c's, the background work cockpit_jobs.c's. */
#define _POSIX_C_SOURCE 200809L
#include "app/fly/cockpit_internal.h"

#include <dirent.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "app/cli/cli.h"
#include "app/cli/output.h"
#include "app/lesson/lesson_open.h"
#include "app/run/run_io.h"
#include "app/run/run_summary.h"
#include "input/pilots.h"
#include "sim/base/clock.h"
#include "sim/model/units.h"

/* ---- The definition ----------------------------------------------------------------------- */

void fly_def_default(fly_def *d)
{
    memset(d, 0, sizeof *d);
    d->scenario_path = "scenarios/default.json";
    d->aero = MODEL_AERO_MODIFIED;
    d->width = 1280;
    d->height = 720;
    d->ghost = d->hud = d->rate_limits = d->live_ghost = true;
    d->camera = -1;
    d->hv_inset = true;
    d->briefing = true;
    d->input = INPUT_CHOICE_AUTO;
    d->failure = FLY_FAILURE_SCENARIO;
    d->clock = FLY_CLOCK_REAL;
    d->volume = 1.0;
}

/* ---- The window's keys ---------------------------------------------------------------------- */

static const cockpit_key keys[] = {
    {"Q", COCKPIT_CMD_QUIT},
    {"Escape", COCKPIT_CMD_ESCAPE},
    {"P", COCKPIT_CMD_PAUSE},
    {"Pause", COCKPIT_CMD_PAUSE},
    {"Return", COCKPIT_CMD_GO},
    {"Keypad Enter", COCKPIT_CMD_GO},
    {"Backspace", COCKPIT_CMD_BACK},
    {"R", COCKPIT_CMD_RETRY},
    {"N", COCKPIT_CMD_NEXT},
    {"C", COCKPIT_CMD_CAMERA},
    {"G", COCKPIT_CMD_GHOST},
    {"D", COCKPIT_CMD_PAGE},
    {"F", COCKPIT_CMD_FAIL},
    {"M", COCKPIT_CMD_MUTE},
    {"-", COCKPIT_CMD_VOLUME_DOWN},
    {"Keypad -", COCKPIT_CMD_VOLUME_DOWN},
    {"=", COCKPIT_CMD_VOLUME_UP},
    {"+", COCKPIT_CMD_VOLUME_UP},
    {"Keypad +", COCKPIT_CMD_VOLUME_UP},
    {NULL, COCKPIT_CMD_NONE},
};

static const char *const reserved[] = {
    "Q", "Escape", "P", "Pause", "Return", "Keypad Enter", "Backspace", "R", "N",        "C",
    "G", "D",      "F", "M",     "-",      "Keypad -",     "=",         "+", "Keypad +", NULL};

const cockpit_key *cockpit_keys(void)
{
    return keys;
}

const char *const *cockpit_reserved_keys(void)
{
    return reserved;
}

cockpit_command cockpit_key_command(const char *name)
{
    for (const cockpit_key *k = keys; name && k->name; k++)
        if (!strcasecmp(k->name, name)) return k->command;
    return COCKPIT_CMD_NONE;
}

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

/* Whether path is the file of the lesson named name (scenarios/lessons/NAME.json, NAME
 * "straight-in" or, in a helicopter's folder, "r22/straight-in"). */
static bool lesson_file_of(const char *path, const char *name)
{
    const size_t n = strlen(name), len = strlen(path);
    if (len < n + 5 || strcmp(path + len - 5, ".json") != 0) return false;
    const char *stem = path + len - 5 - n;
    return !strncmp(stem, name, n) && (stem == path || stem[-1] == '/');
}

/* The scenarios for "next" (fly_def's list, in its order), the first the one flown; a lesson's:
 * the syllabus as it is, flown from the lesson's place in it (or from before its first, a
 * lesson of its own). */
static int list_scenarios(cockpit *c, const fly_def *d)
{
    c->scen = calloc((size_t)d->n_scenarios + 1, sizeof *c->scen);
    if (!c->scen) return -1;
    if (d->lesson) {
        c->cur = -1;
        for (int i = 0; i < d->n_scenarios; i++) {
            if (!(c->scen[c->n_scen] = strdup(d->scenarios[i]))) return -1;
            if (c->cur < 0 && lesson_file_of(d->scenarios[i], d->lesson->name)) c->cur = c->n_scen;
            c->n_scen++;
        }
        if (c->cur >= 0) return 0;
        memmove(c->scen + 1, c->scen, (size_t)c->n_scen * sizeof *c->scen);
        c->cur = 0;
        c->n_scen++;
        return (c->scen[0] = strdup(d->lesson->path)) ? 0 : -1;
    }
    if (!(c->scen[c->n_scen++] = strdup(d->scenario_path))) return -1;
    for (int i = 0; i < d->n_scenarios; i++)
        if (strcmp(d->scenarios[i], d->scenario_path) != 0 &&
            !(c->scen[c->n_scen++] = strdup(d->scenarios[i])))
            return -1;
    return 0;
}

/* The optimal landing is solved for the ghost drawn, or for a lesson's standards against it
 * (the grade must have what `autorot grade` has). */
static bool optimum_wanted(const cockpit *c)
{
    return c->d->ghost || (c->L && lesson_needs_optimum(c->L));
}

/* The next of the list: a scenario, or with a lesson the lesson file and its scenario. Returns
 * 0, or -1 (printed: file, line, field; exit status 2). */
static int load_entry(cockpit *c, const char *path, scenario **sc, lesson **L)
{
    *sc = NULL;
    *L = NULL;
    if (!c->d->lesson) return app_load_scenario("fly", path, sc) ? -1 : 0;
    *L = malloc(sizeof **L);
    *sc = malloc(sizeof **sc);
    file_error ferr;
    if (*L && *sc && lesson_open(path, *L, *sc, &ferr) == 0) return 0;
    if (*L && *sc)
        cli_report("fly", &ferr);
    else
        fprintf(stderr, "autorot fly: out of memory\n");
    free(*L);
    free(*sc);
    *L = NULL;
    *sc = NULL;
    return -1;
}

/* The H-V inset for the scenario just loaded (fly_def.hv_lookup). */
static void lookup_hv(cockpit *c)
{
    if (c->d->hv_lookup) c->d->hv_lookup(c->d->hv_lookup_ctx, c->sc, &c->hv, &c->hv_n, &c->hv_note);
}

static void scenario_camera(cockpit *c)
{
    if (c->camera < 0 || c->d->camera < 0)
        c->camera = (int)flight_view_camera(c->d->camera >= 0 ? (scenario_camera_kind)c->d->camera
                                                              : c->sc->camera);
}

int cockpit_load_next(cockpit *c)
{
    const int k = (c->cur + 1) % c->n_scen;
    scenario *sc;
    lesson *L;
    if (load_entry(c, c->scen[k], &sc, &L)) { /* printed: file, line, field */
        c->rc = 2;
        return -1;
    }
    /* No job runs: nothing borrows the old scenario, lesson or ghost now, but a live ghost
     * made for a flight never flown (N from the briefing) points to the scenario until the
     * next job destroys it. */
    if (L) {
        free(c->own_L);
        c->own_L = L;
        c->L = L;
        c->draws = 0;
    }
    app_optimal_free(&c->opt);
    c->opt_ready = !optimum_wanted(c);
    if (c->lg) {
        free(c->retired_sc);
        c->retired_sc = c->own_sc;
    } else {
        free(c->own_sc);
    }
    c->lg_ready = false;
    c->own_sc = sc;
    c->sc = sc;
    c->cur = k;
    c->briefed = !c->d->briefing;
    scenario_camera(c);
    lookup_hv(c);
    /* The next scenario may fly another helicopter file: its meshes. */
    if (c->ports.helicopter &&
        c->ports.helicopter(c->ports.ctx, &sc->heli, c->msg, sizeof c->msg)) {
        fprintf(stderr, "autorot fly: %s\n", c->msg);
        c->rc = 1;
        return -1;
    }
    return 0;
}

void cockpit_go(cockpit *c, cockpit_screen s)
{
    if (s == COCKPIT_QUIT && c->screen != COCKPIT_QUIT) /* where the run ended */
        snprintf(c->res->quit_screen, sizeof c->res->quit_screen, "%s",
                 cockpit_screen_name(c->screen));
    if (s == COCKPIT_PAUSED && c->screen != COCKPIT_PAUSED) c->paused_from = c->screen;
    c->screen = s;
    c->pic_key = -1; /* the picture is drawn again */
}

void cockpit_close(cockpit *c)
{
    if (c->screen != COCKPIT_QUIT) cockpit_quit(c);
}

void cockpit_quit(cockpit *c)
{
    cockpit_flight_end(c);
    job_cancel(c->job); /* the finish still writes its logbook entry */
    cockpit_go(c, COCKPIT_QUIT);
}

/* ---- Life ---------------------------------------------------------------------------------- */

cockpit *cockpit_create(const fly_def *d, const cockpit_ports *ports, fly_result *res)
{
    memset(res, 0, sizeof *res);
    res->sim_speed_min = 1.0;
    cockpit *c = calloc(1, sizeof *c);
    if (!c) {
        fprintf(stderr, "autorot fly: out of memory\n");
        return NULL;
    }
    c->d = d;
    if (ports) c->ports = *ports;
    c->res = res;
    c->camera = -1;
    c->show_ghost = true;
    c->speed = 1.0;
    c->rng = d->seed;
    c->mapping = *d->mapping;
    c->sc = d->scenario;
    c->L = d->lesson;
    c->opt_ready = !optimum_wanted(c); /* no ghost drawn: none solved */
    c->briefed = !d->briefing;
    c->pic.width = d->width;
    c->pic.height = d->height;
    c->pic.stride = 4 * d->width;
    c->pic.px = calloc((size_t)c->pic.stride * (size_t)d->height, 1);
    c->pic_key = -1;
    c->ic = input_controls_create();
    c->hv = d->hv;
    c->hv_n = d->hv_n;
    if (!c->pic.px || !c->ic || list_scenarios(c, d)) {
        fprintf(stderr, "autorot fly: out of memory\n");
        cockpit_destroy(c);
        return NULL;
    }
    if (!(c->runner = job_runner_create(c->msg, sizeof c->msg))) {
        fprintf(stderr, "autorot fly: %s\n", c->msg);
        cockpit_destroy(c);
        return NULL;
    }
    scenario_camera(c);
    lookup_hv(c);
    /* The first flight is made ready at once, behind the calibration or the briefing. */
    if (cockpit_prepare(c)) {
        cockpit_destroy(c);
        return NULL;
    }
    if (d->calibrate) {
        fly_calibration_init(&c->cal, &c->mapping, d->mapping_out);
        c->screen = COCKPIT_CALIBRATING;
    } else {
        c->screen = c->briefed ? COCKPIT_SOLVING : COCKPIT_BRIEFING;
    }
    return c;
}

int cockpit_destroy(cockpit *c)
{
    if (!c) return 0;
    if (c->sc) snprintf(c->res->scenario, sizeof c->res->scenario, "%s", c->sc->path);
    if (c->screen != COCKPIT_QUIT) /* max-frames, or the create failed */
        snprintf(c->res->quit_screen, sizeof c->res->quit_screen, "%s",
                 cockpit_screen_name(c->screen));
    cockpit_flight_end(c);
    job_cancel(c->job);
    cockpit_collect(c, true);
    cockpit_flight_teardown(c);
    live_ghost_destroy(c->lg);
    free(c->retired_sc);
    job_runner_destroy(c->runner);
    app_optimal_free(&c->opt);
    free(c->own_sc);
    free(c->own_L);
    for (int i = 0; i < c->n_scen; i++) free(c->scen[i]);
    free(c->scen);
    input_controls_destroy(c->ic);
    free(c->pic.px);
    fly_result *r = c->res;
    r->input_latency_ms_p99 = c->latency_ms.n ? series_quantile(&c->latency_ms, 0.99) : NAN;
    series_free(&c->latency_ms);
    const int rc = c->rc;
    free(c);
    return rc;
}

input_controls *cockpit_controls(cockpit *c)
{
    return c->ic;
}

void cockpit_set_devices(cockpit *c, const cockpit_devices *d)
{
    c->dev = *d;
}

void cockpit_note_input(cockpit *c, double wall_s)
{
    c->input_wall_s = wall_s;
}

cockpit_screen cockpit_screen_now(const cockpit *c)
{
    return c->screen;
}

double cockpit_lag_s(const cockpit *c)
{
    return c->acc_s;
}

int cockpit_exit_status(const cockpit *c)
{
    return c->rc;
}

const scenario *cockpit_scenario(const cockpit *c)
{
    return c->sc;
}

void cockpit_list_position(const cockpit *c, int *index, int *count)
{
    *index = c->cur;
    *count = c->n_scen;
}

double cockpit_progress(const cockpit *c)
{
    return c->job ? job_progress(c->job) : -1.0;
}

const char *cockpit_screen_name(cockpit_screen s)
{
    return s >= 0 && s < COCKPIT_SCREENS ? cockpit_screen_table()[s].name : "?";
}

/* ---- The frame ----------------------------------------------------------------------------- */

void cockpit_handle(cockpit *c, cockpit_command cmd)
{
    if (cmd == COCKPIT_CMD_NONE || c->screen == COCKPIT_QUIT) return;
    if (c->screen != COCKPIT_CALIBRATING) { /* the calibration takes every key */
        switch (cmd) {
        case COCKPIT_CMD_CAMERA:
            c->camera = c->camera == RENDER_CAMERA_SIDE    ? RENDER_CAMERA_CHASE
                        : c->camera == RENDER_CAMERA_CHASE ? RENDER_CAMERA_COCKPIT
                                                           : RENDER_CAMERA_SIDE;
            return;
        case COCKPIT_CMD_GHOST:
            c->show_ghost = !c->show_ghost;
            return;
        case COCKPIT_CMD_MUTE:
        case COCKPIT_CMD_VOLUME_DOWN:
        case COCKPIT_CMD_VOLUME_UP:
            if (c->ports.sound_command) c->ports.sound_command(c->ports.ctx, cmd, c->clock_s);
            return;
        default:
            break;
        }
    }
    const cockpit_screen_def *sd = &cockpit_screen_table()[c->screen];
    if (sd->command) sd->command(c, cmd);
}

void cockpit_advance(cockpit *c, double wall_dt_s, double clock_s)
{
    c->clock_s = clock_s;
    /* The H-V inset's diagram, computed in the background (fly_def.hv_poll). */
    const fly_def *d = c->d;
    if (d->hv_poll && d->hv_poll(d->hv_lookup_ctx, &c->hv, &c->hv_n, &c->hv_note) &&
        d->quit_after_hv)
        cockpit_quit(c);
    const cockpit_screen_def *sd = &cockpit_screen_table()[c->screen];
    if (sd->update) sd->update(c, wall_dt_s);
    /* The sound: the newest state while a flight is on screen, running only while it flies. */
    if (c->ports.sound_update)
        c->ports.sound_update(c->ports.ctx, c->fl.phase != FLIGHT_NONE ? c->fl.s : NULL,
                              c->screen == COCKPIT_FLYING || c->screen == COCKPIT_LANDED);
}

int cockpit_draw(cockpit *c, cockpit_view *out)
{
    memset(out, 0, sizeof *out);
    const cockpit_screen_def *sd = &cockpit_screen_table()[c->screen];
    return sd->draw ? sd->draw(c, out) : 0;
}

/* ---- The flight ---------------------------------------------------------------------------- */

static const char *failure_name(recording_failure_source f)
{
    switch (f) {
    case RECORDING_FAILURE_KEY:
        return "key";
    case RECORDING_FAILURE_RANDOM:
        return "random";
    default:
        return "scenario";
    }
}

/* Each telemetry row as the session flies it (every 10 ms): kept for the debrief, and for a
 * lesson through its monitor into the callouts. */
static void flight_row(void *ctx, const telemetry_row *row)
{
    cockpit *c = ctx;
    cockpit_flight *f = &c->fl;
    telemetry_rows_keep(&f->rows, row);
    if (!f->mon) return;
    lesson_event ev[LESSON_EVENTS_MAX];
    const int n = lesson_monitor_row(f->mon, row, ev, LESSON_EVENTS_MAX);
    lesson_callouts_add(&f->callouts, ev, n);
    c->res->callouts += n;
}

int cockpit_flight_start(cockpit *c)
{
    cockpit_flight *f = &c->fl;
    cockpit_flight_teardown(c); /* the last one, kept for its debrief */
    const fly_def *d = c->d;
    const scenario *sc = c->sc;
    f->phase = FLIGHT_FLYING;
    f->complete = false;
    if (pilot_human_create(&f->human, c->ic, c->msg, sizeof c->msg)) goto fail;
    session_def sd;
    session_def_default(&sd);
    sd.sc = sc;
    sd.opts.aero = d->aero;
    sd.telemetry_every = app_telemetry_every(100.0, sc->physics_step_s);
    sd.on_row = flight_row;
    sd.row_ctx = c;
    f->failure_source = RECORDING_FAILURE_SCENARIO;
    if (d->failure == FLY_FAILURE_KEY || sc->failure_kind == SCENARIO_FAILURE_MANUAL)
        f->failure_source = RECORDING_FAILURE_KEY;
    const bool lesson_random = c->L && c->L->failure.kind == LESSON_FAILURE_RANDOM;
    if (d->failure == FLY_FAILURE_RANDOM || lesson_random) {
        f->failure_source = RECORDING_FAILURE_RANDOM;
        /* A lesson's unannounced failure: its own draw (the same for the same lesson and draw
         * everywhere), the run's seed the first. */
        f->random_failure_s =
            lesson_random
                ? lesson_failure_time_s(c->L, (unsigned)(d->seed + c->draws++))
                : d->failure_min_s + next_uniform(&c->rng) * (d->failure_max_s - d->failure_min_s);
        sd.failure_at_step_set = true;
        sd.failure_at_step = lround(f->random_failure_s / sc->physics_step_s);
    }
    if (f->failure_source != RECORDING_FAILURE_SCENARIO)
        sd.failure_source = SESSION_FAILURE_EXTERNAL;
    lesson_callouts_init(&f->callouts);
    if (c->L && !(f->mon = lesson_monitor_create(c->L, &sc->heli))) {
        snprintf(c->msg, sizeof c->msg, "out of memory");
        goto fail;
    }
    /* The recorder wraps the human pilot: what the session applies goes to the file. */
    if (fly_logbook_flight_start(d->logbook, sc, c->L ? c->L->name : NULL, c->dev.name,
                                 failure_name(f->failure_source), &f->entry, c->msg, sizeof c->msg))
        goto fail;
    const recording_meta meta = {.aero = d->aero, .failure_source = f->failure_source};
    f->rec_open = true;
    if (recording_writer_open_stream(&f->rw, f->entry.recording, sc, &meta) ||
        pilot_recorder_create(&f->recorder, &f->human, &f->rw, &sc->heli, c->msg, sizeof c->msg)) {
        if (f->rw.f.error) atomic_file_message(&f->rw.f, c->msg, sizeof c->msg);
        goto fail;
    }
    sd.pilot = &f->recorder;
    f->s = session_create(&sd, c->msg, sizeof c->msg);
    if (!f->s) goto fail;
    /* The controls start at the powered trim, the device's axes pick them up from there. */
    const trim_result *tr = &session_get_summary(f->s)->trim;
    input_controls_init(c->ic, heli_collective_position(&sc->heli, tr->c[MODEL_COLLECTIVE]),
                        heli_cyclic_position(&sc->heli, tr->c[MODEL_CYCLIC]),
                        c->mapping.keyboard.collective_rate_travel_per_s,
                        c->mapping.keyboard.cyclic_rate_travel_per_s);
    if (c->ports.controls_reset) c->ports.controls_reset(c->ports.ctx);
    const flight_view_def vd = {.sc = sc,
                                .opts = {.aero = d->aero},
                                .ghost = c->opt.usable ? &c->opt.so.landing.traj : NULL,
                                .ghost_height_at_failure_m = c->opt.so.height_at_failure_m};
    f->view = flight_view_create(&vd, c->msg, sizeof c->msg);
    if (!f->view) goto fail;
    c->lg_ready = false; /* this flight's: the next one gets its own */
    if (c->ports.sound_flight) c->ports.sound_flight(c->ports.ctx, &sc->heli, c->clock_s);
    f->flushed_clock_s = c->clock_s;
    if (!c->flown) c->first_flight_clock_s = c->clock_s;
    c->flown = true;
    c->speed_wall_s = c->speed_flight_s = 0.0;
    c->acc_s = 0.0;
    fprintf(stderr, "autorot fly: flying %s (%s); recording %s\n", sc->path, c->dev.name,
            f->entry.recording);
    return 0;
fail:
    fprintf(stderr, "autorot fly: %s\n", c->msg);
    if (f->rec_open) recording_writer_abort(&f->rw);
    f->rec_open = false;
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
    f->phase = FLIGHT_ENDED;
    cockpit_flight_teardown(c);
    return -1;
}

/* The flight's summary as far as the window knows it: the `autorot sim` keys and the cockpit's;
 * the finish adds the re-plan's, the flare's and the debrief's. */
static json_t *flight_summary(cockpit *c)
{
    cockpit_flight *f = &c->fl;
    const session_summary *sum = session_get_summary(f->s);
    json_t *o = json_object();
    json_object_set_new(o, "scenario", json_string(c->sc->path));
    json_object_set_new(o, "pilot", json_string("human"));
    json_object_set_new(o, "aero", json_string(model_aero_name(c->d->aero)));
    run_summary_add(o, sum, f->status);
    json_object_set_new(o, "complete", json_boolean(f->complete));
    json_object_set_new(o, "failure", json_string(failure_name(f->failure_source)));
    if (f->failure_source == RECORDING_FAILURE_RANDOM) {
        json_object_set_new(o, "failure_random_time_s", output_real(f->random_failure_s));
        json_object_set_new(o, "seed", json_integer((json_int_t)(c->d->seed & 0x7fffffffffffffff)));
        if (c->L) json_object_set_new(o, "failure_draw", json_integer((json_int_t)c->draws - 1));
    }
    if (c->L) json_object_set_new(o, "callouts", json_integer((json_int_t)f->callouts.total));
    json_object_set_new(o, "failure_time_s",
                        sum->failure_time_s >= 0 ? output_real(sum->failure_time_s) : json_null());
    json_object_set_new(o, "input_device", json_string(c->dev.name));
    json_object_set_new(o, "device_pickups", json_integer(input_controls_pickups(c->ic)));
    json_object_set_new(o, "device_unplugs", json_integer(c->dev.unplugs));
    json_object_set_new(o, "recording", json_string(f->entry.recording));
    json_object_set_new(o, "ghost", json_boolean(c->opt.usable && c->d->ghost));
    if (c->lg) { /* what the gauge showed in flight (the finish adds the re-plan's) */
        json_t *g = json_object();
        live_ghost_summary_add(c->lg, g);
        json_object_set_new(o, "gauge", g);
    }
    if (c->opt.attempted)
        json_object_set_new(o, "optimal_touchdown_ellipse",
                            c->opt.usable ? output_real(c->opt.so.landing.ocp.objective)
                                          : json_null());
    return o;
}

void cockpit_flight_end(cockpit *c)
{
    cockpit_flight *f = &c->fl;
    if (f->phase == FLIGHT_FLYING) {
        f->phase = FLIGHT_ENDED; /* abandoned (R, N, Q, the last frame): no re-plan */
        f->complete = false;
        json_t *o = flight_summary(c);
        if (cockpit_finish_hand_over(c, o)) c->rc = 1;
    } else if (c->job && c->job_kind == COCKPIT_JOB_FINISH) {
        job_cancel(c->job); /* the trainee moves on: the re-plan stops, the entry is written */
    }
}

void cockpit_flight_teardown(cockpit *c)
{
    cockpit_flight *f = &c->fl;
    if (f->phase == FLIGHT_NONE) return;
    if (f->rec_open) recording_writer_abort(&f->rw); /* only if it was never handed over */
    session_destroy(f->s);
    pilot_destroy(&f->recorder);
    pilot_destroy(&f->human);
    flight_view_destroy(f->view);
    telemetry_rows_free(&f->rows);
    cockpit_debrief_free(&f->db);
    lesson_monitor_destroy(f->mon);
    memset(f, 0, sizeof *f);
}

/* The sim speed over each second of wall time flown (the flight time the frames added over
 * the wall time they were given). */
static void track_speed(cockpit *c, double wall_dt, double flight_dt)
{
    c->speed_wall_s += wall_dt;
    c->speed_flight_s += flight_dt;
    if (c->speed_wall_s >= 1.0) {
        c->speed = c->speed_flight_s / c->speed_wall_s;
        if (c->speed < c->res->sim_speed_min) c->res->sim_speed_min = c->speed;
        c->speed_wall_s = c->speed_flight_s = 0.0;
    }
}

/* A sample of the newest state, with the live ghost's plan now when there is one. */
static int capture(cockpit *c)
{
    cockpit_flight *f = &c->fl;
    if (!c->lg) return flight_view_capture(f->view, f->s);
    const telemetry_row *r = session_last_row(f->s);
    if (r->engine_failed == 0.0) return flight_view_capture_live(f->view, f->s, NULL, NAN);
    const planner_plan *pl = live_ghost_latest(c->lg, r->time_since_failure_s);
    return flight_view_capture_live(f->view, f->s, pl, live_ghost_x_at(c->lg, pl->state_time_s));
}

void cockpit_fly(cockpit *c, double wall_dt_s)
{
    cockpit_flight *f = &c->fl;
    const double dt = c->sc->physics_step_s;
    double add = c->d->clock == FLY_CLOCK_STEPS ? 1.0 / FLY_STEPS_FPS : wall_dt_s;
    if (add > FLY_MAX_FRAME_S) {
        c->res->slowed_s += add - FLY_MAX_FRAME_S; /* the flight slows down; no spiral */
        add = FLY_MAX_FRAME_S;
    }
    c->acc_s += add;
    const double flight_before = c->flight_s;
    bool first = true, ended = false;
    long steps = 0;
    while (c->acc_s >= dt - 1e-12 && !ended) {
        f->status = session_step(f->s);
        steps++;
        if (c->lg && f->status != SESSION_ERROR && live_ghost_after_step(c->lg, f->s))
            fprintf(stderr, "autorot fly: out of memory for the live ghost's record\n");
        c->acc_s -= dt;
        c->flight_s += dt;
        c->res->flight_s += dt;
        if (first && c->input_wall_s > 0.0) {
            /* A device event of this frame reached the physics step just flown. */
            series_push(&c->latency_ms, 1e3 * (clock_monotonic_s() - c->input_wall_s));
            c->input_wall_s = 0.0;
        }
        first = false;
        if (f->status != SESSION_RUNNING) {
            ended = true;
            const session_summary *sum = session_get_summary(f->s);
            if (f->status == SESSION_ERROR || sum->message[0])
                fprintf(stderr, "autorot fly: %s\n", sum->message);
        }
    }
    /* The wall time it was given but did not fly because the flight ended first (the
     * accumulator then drops) is not the flight's. */
    const double unflown = ended ? c->acc_s : 0.0;
    if (ended) c->acc_s = 0.0;
    c->res->flight_wall_s += wall_dt_s - unflown;
    track_speed(c, wall_dt_s, c->flight_s - flight_before);
    /* A sample of the newest state (none before the first step: its row is empty). */
    if (steps > 0 && capture(c)) {
        fprintf(stderr, "autorot fly: out of memory\n");
        c->rc = 1;
        cockpit_quit(c);
        return;
    }
    /* A lesson's warnings called out in these steps: the chime, once each. */
    while (lesson_callouts_new_warning(&f->callouts)) {
        c->res->callout_cues++;
        if (c->ports.sound_cue) c->ports.sound_cue(c->ports.ctx, c->clock_s);
    }
    /* The recording reaches the system at least every FLY_FLUSH_S. */
    if (c->clock_s - f->flushed_clock_s >= FLY_FLUSH_S) {
        recording_writer_flush(&f->rw);
        f->flushed_clock_s = c->clock_s;
    }
    if (ended) {
        f->phase = FLIGHT_ENDED;
        f->complete = true;
        f->landed_s = 0.0;
        c->speed_wall_s = c->speed_flight_s = 0.0;
        json_t *o = flight_summary(c);
        if (cockpit_finish_hand_over(c, o)) c->rc = 1;
        cockpit_go(c, COCKPIT_LANDED);
    }
}

/* ---- Notices and the flight's frame -------------------------------------------------------- */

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

static void flight_notices(cockpit *c, render_hud *h)
{
    static const char *const names[INPUT_CONTROLS] = {"collective lever", "cyclic stick",
                                                      "throttle"};
    const input_device_state ds = c->dev.state;
    fly_result *r = c->res;
    const bool paused = c->screen == COCKPIT_PAUSED;
    if (ds == INPUT_DEVICE_UNPLUGGED) {
        notice(h, RENDER_NOTICE_WARNING, "DEVICE UNPLUGGED: controls held, keyboard live");
        r->notice_unplugged++;
    }
    bool move = false, pickup = false;
    for (int i = 0; i < INPUT_CONTROLS; i++) {
        const input_control_status k = input_controls_status(c->ic, (input_control_id)i);
        if (k.state == INPUT_WAIT_MOTION) {
            notice(h, RENDER_NOTICE_CAUTION, "Move the %s to take it over", names[i]);
            move = true;
        } else if (k.state == INPUT_WAIT_PICKUP && k.have_device) {
            notice(h, RENDER_NOTICE_CAUTION, "Bring the %s to %.0f %% (it is at %.0f %%)", names[i],
                   100.0 * (i ? 0.5 * (k.position + 1) : k.position),
                   100.0 * (i ? 0.5 * (k.device_position + 1) : k.device_position));
            pickup = true;
        }
    }
    r->notice_move += move;
    r->notice_pickup += pickup;
    if (paused) {
        notice(h, RENDER_NOTICE_INFO, "PAUSED: P to fly on, R to start again, Q to quit");
        r->notice_paused++;
    }
    if (c->d->clock == FLY_CLOCK_REAL && c->speed < 0.95 && !paused) {
        notice(h, RENDER_NOTICE_CAUTION, "SLOW MOTION: %.2fx (this computer is behind)", c->speed);
        r->notice_slow++;
    }
    char sound[RENDER_NOTICE_LEN];
    if (c->ports.sound_notice &&
        c->ports.sound_notice(c->ports.ctx, c->clock_s, sound, sizeof sound)) {
        notice(h, RENDER_NOTICE_INFO, "%s", sound);
        r->notice_sound++;
    }
    const session_summary *sum = session_get_summary(c->fl.s);
    if (sum->failure_time_s < 0.0) {
        if (c->fl.failure_source == RECORDING_FAILURE_KEY)
            notice(h, RENDER_NOTICE_INFO, "F: fail the engine");
        if (c->clock_s - c->first_flight_clock_s < 10.0 || paused) { /* the first 10 s */
            if (ds == INPUT_DEVICE_NONE && c->dev.fallback[0])
                notice(h, RENDER_NOTICE_CAUTION, "%.80s: flying on the keyboard", c->dev.fallback);
            if (ds == INPUT_DEVICE_NONE)
                notice(h, RENDER_NOTICE_INFO, "Keyboard: %s/%s collective, %s/%s cyclic",
                       c->dev.keys[INPUT_KEY_COLLECTIVE_UP], c->dev.keys[INPUT_KEY_COLLECTIVE_DOWN],
                       c->dev.keys[INPUT_KEY_CYCLIC_FORWARD], c->dev.keys[INPUT_KEY_CYCLIC_AFT]);
            else
                notice(h, RENDER_NOTICE_INFO, "%.80s", c->dev.name);
        }
    }
}

int cockpit_flight_frame(cockpit *c, cockpit_view *out)
{
    cockpit_flight *f = &c->fl;
    if (f->phase == FLIGHT_NONE || !f->view || flight_view_count(f->view) == 0) return 1;
    const flight_view_opts vo = {.ghost = c->show_ghost && c->d->ghost,
                                 .hv_boundary = c->hv,
                                 .hv_boundary_count = c->hv_n,
                                 .hv_note = c->hv_note};
    flight_view_frame(f->view, flight_view_count(f->view) - 1, &vo, &c->frame);
    c->frame.camera = (render_camera_kind)c->camera;
    flight_notices(c, &c->frame.hud);
    if (c->L) { /* the lesson's callouts shown now, and its designated point (as the replay) */
        lesson_callouts_fill(&f->callouts, c->frame.time_since_failure_s, &c->frame.hud);
        if (c->frame.hud.callout_count > 0) c->res->callout_frames++;
        if (c->L->has_point) {
            c->frame.touchdown_begin_m = c->L->point_x_m - 10.0;
            c->frame.touchdown_end_m = c->L->point_x_m + 10.0;
        }
    }
    out->scene = true;
    out->frame = c->frame;
    return 0;
}
