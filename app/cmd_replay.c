/* cmd_replay.c: `autorot replay SCENARIO --frames DIR [options]` flies a scenario headless and
 * renders it to DIR/frame_00000.png onwards, with DIR/telemetry.csv and DIR/summary.json.
 *
 * The work goes in phases, each a function below, and each phase's failure is an exit status:
 * the options and files are checked first (bad input exits 2 before anything is written); the
 * optimal landing is solved when the ghost, the optimal pilot or the debrief needs it; the
 * whole flight is flown (app/replay/replay_flight.h), so that a bad recording or a run that
 * fails is known before the first frame; then the frames are drawn and encoded
 * (app/replay/replay_frames.h); last the telemetry, the soundtrack (--audio,
 * app/replay/replay_audio.h), the debrief and the summary. A replay_job holds what the phases
 * share and frees it in one place.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/cli/output.h"
#include "app/commands.h"
#include "app/debrief/debrief_figure.h"
#include "app/debrief/flare_debrief.h"
#include "app/lesson/lesson_callouts.h"
#include "app/lesson/lesson_grade.h"
#include "app/lesson/lesson_open.h"
#include "app/replay/replay_audio.h"
#include "app/replay/replay_flight.h"
#include "app/replay/replay_dir.h"
#include "app/replay/replay_frames.h"
#include "app/run/app_pilot.h"
#include "app/run/run_io.h"
#include "app/run/run_summary.h"
#include "app/view/hv_source.h"
#include "input/recording.h"
#include "sim/base/clock.h"
#include "sim/model/units.h"

static const cli_opt replay_opts[] = {
    {"pilot", true,
     "hold, schedule, flight-test, optimal or recorded:FILE.csv (default: the scenario's)"},
    {"frames", true, "DIR for frame_00000.png ..., telemetry.csv and summary.json (required)"},
    {"fps", true, "frames per second of flight time, 1 to 120 (default 30)"},
    {"size", true, "frame size WxH in pixels, 64x64 to 4096x4096 (default 1280x720)"},
    {"camera", true, "side, chase or cockpit (default: the scenario's)"},
    {"no-ghost", false, "no ghost (the optimal landing is then not solved, unless needed)"},
    {"no-rate-limits", false, "the ghost without the control rate limits (the paper's problem)"},
    {"live-ghost", false,
     "the ghost re-planned from the helicopter's state every 0.1 s of flight (each plan shown "
     "0.1 s later, the same on any machine), with the survivability gauge and its telemetry "
     "columns"},
    {"no-hud", false, "the 3D scene only"},
    {"hv", true,
     "H-V diagram FILE.json (autorot hv's output) for the HUD inset (default: the H-V cache's "
     "for the scenario, computed the first time)"},
    {"no-hv", false, "no H-V inset (and no diagram computed)"},
    {"debrief", true,
     "also write the pilot-against-optimal time histories to FILE.png/.svg, and the flare "
     "against height to FILE-flare.png/.svg"},
    {"audio", true,
     "also write the soundtrack to FILE.wav (16-bit, 48 kHz, stereo), as long as the frames"},
    {"from", true, "first frame, s since the failure, -3600 to 3600 (default: the start)"},
    {"to", true, "last frame, s since the failure, -3600 to 3600 (default: the end)"},
    {"aero", true, "induced flow and stall: modified (default) or simple"},
    {"telemetry-hz", true, "telemetry rows per second, 1 to 1000 (default 100)"},
    {"record", true, "write the pilot's inputs to FILE.csv"},
    {"lesson", true,
     "fly the lesson NAME instead of a scenario (its scenario with the lesson's start and "
     "failure), draw its callouts (gates, exceedances, the recovery call) and grade it in "
     "summary.json"},
};

const cli_command cmd_replay_cli = {
    .name = "replay",
    .opts = replay_opts,
    .n_opts = (int)(sizeof replay_opts / sizeof replay_opts[0]),
    .min_pos = 0,
    .max_pos = 1,
    .pos_names = "scenario file or name",
    .usage = "SCENARIO|--lesson NAME --frames DIR [--pilot P] [--fps 30] [--size 1280x720] "
             "[--camera side|chase|cockpit] [--no-ghost] [--no-hud] [--hv FILE.json | --no-hv] "
             "[--debrief FILE.png] [--audio FILE.wav] [--live-ghost]",
    .what = "Flies a scenario headless at the physics step and renders it at the frame\n"
            "rate (OSMesa, no display needed): DIR/frame_00000.png onwards, with\n"
            "DIR/telemetry.csv and DIR/summary.json. The ghost is the optimal landing at\n"
            "the same time since the failure (solved first, a few seconds); the HUD shows\n"
            "the telemetry row of the step drawn. --live-ghost re-plans the ghost from the\n"
            "helicopter's state as it flies (deterministic: at every 0.1 s, each plan\n"
            "shown 0.1 s later) and shows the survivability gauge. The HUD's H-V inset\n"
            "is the helicopter's diagram at the scenario's weight and density altitude,\n"
            "from the H-V cache (computed the first time, 10 to 30 s, progress on\n"
            "stderr); --hv FILE uses a file instead, --no-hv leaves it out. --audio\n"
            "writes the soundtrack, exactly as long as the frames. --lesson NAME flies a\n"
            "lesson (autorot lessons) instead of a scenario and draws its callouts;\n"
            "summary.json then has its grade. Make a video with, e.g.,\n"
            "  ffmpeg -framerate 30 -i DIR/frame_%05d.png -i FILE.wav -c:v libx264 \\\n"
            "    -pix_fmt yuv420p -c:a aac -shortest replay.mp4\n"
            "SCENARIO is a file or a name (autorot scenarios lists them).\n"
            "example: autorot replay default --pilot flight-test --frames out/frames",
    .summary = "fly a scenario headless and render it to PNG frames, with the ghost",
    .complete = "@scenario",
};

/* The camera option's names, in scenario_camera_kind's order. */
static const char *const replay_cameras[] = {"side", "chase", "cockpit", NULL};

/* What the options ask for. */
typedef struct replay_args {
    const char *scenario_path, *dir, *hv_path, *debrief_path, *record_path, *audio_path;
    const char *lesson_name;         /* --lesson (scenario_path NULL then) */
    int aero, width, height, camera; /* camera -1: the scenario's */
    double fps, from_s, to_s;
    int telemetry_every; /* physics steps per telemetry row (--telemetry-hz) */
    bool want_ghost, rate_limits, hud, live;
} replay_args;

/* What the phases share; replay_job_free releases it all. */
typedef struct replay_job {
    replay_args a;
    cli c;
    cli_files files;
    replay_dir rdir; /* the frames directory, taken before any work */
    lesson *L;       /* --lesson */
    lesson_callouts callouts;
    json_t *grade;
    scenario *sc;
    app_pilot ap;
    model m;
    hv_source hv; /* the inset's diagram: --hv, --no-hv or the cache */
    app_optimal opt;
    app_run_io io;
    live_ghost *lg; /* --live-ghost */
    bool ode;
    replay_def rd;
    replay_flight fl;
    double fly_s;
    int first, count;
    replay_frames_result frames;
    replay_audio_result audio;
    bool debrief_ok, audio_ok;
    flare_debrief *fd; /* --debrief: the flare against the optimum's */
    char flare_path[1100];
    char msg[1600];
} replay_job;

/* Options. Returns 0, 2 (bad input, printed) or -1 (--help printed: exit 0). */
static int replay_parse(replay_job *j, int argc, char **argv)
{
    cli *c = &j->c;
    replay_args *a = &j->a;
    int status;
    if (cli_start(c, &cmd_replay_cli, argc, argv, &status)) return status ? status : -1;
    a->scenario_path = c->n_pos ? c->pos[0] : NULL;
    a->lesson_name = cli_str(c, "lesson", NULL);
    if (!a->scenario_path == !a->lesson_name) {
        file_error_set(&c->err, "command line", 0, a->lesson_name ? "--lesson" : "scenario file",
                       a->lesson_name ? a->lesson_name : NULL,
                       "a scenario file or --lesson NAME, not both",
                       a->lesson_name ? "a lesson flies its own scenario: give the scenario file "
                                        "or --lesson, not both"
                                      : "missing scenario file (or --lesson NAME)");
        cli_print_error(c);
        return 2;
    }
    a->camera = -1;
    a->dir = cli_str(c, "frames", NULL);
    if (!a->dir) {
        file_error_set(&c->err, "command line", 0, "--frames", NULL, "a directory",
                       "--frames DIR is required (where the frames go)");
        cli_print_error(c);
        return 2;
    }
    if (cli_choice(c, "aero", model_aero_names(), 0, &a->aero) ||
        cli_number(c, "fps", 1, 120, "frames/s", 30, &a->fps) ||
        cli_number(c, "from", -3600, 3600, "s", -INFINITY, &a->from_s) ||
        cli_number(c, "to", -3600, 3600, "s", INFINITY, &a->to_s) ||
        cli_size(c, "size", 64, 4096, 1280, 720, &a->width, &a->height) ||
        (cli_has(c, "camera") && cli_choice(c, "camera", replay_cameras, 0, &a->camera))) {
        cli_print_error(c);
        return 2;
    }
    if (a->from_s > a->to_s) {
        char v[64];
        snprintf(v, sizeof v, "%g", a->to_s);
        file_error_set(&c->err, "command line", 0, "--to", v, "at least --from",
                       "--to must not be before --from (%g s)", a->from_s);
        cli_print_error(c);
        return 2;
    }
    a->want_ghost = !cli_has(c, "no-ghost");
    a->live = cli_has(c, "live-ghost");
    a->rate_limits = !cli_has(c, "no-rate-limits");
    a->hud = !cli_has(c, "no-hud");
    a->hv_path = cli_str(c, "hv", NULL);
    a->debrief_path = cli_str(c, "debrief", NULL);
    a->record_path = cli_str(c, "record", NULL);
    a->audio_path = cli_str(c, "audio", NULL);
    return 0;
}

/* The scenario, the pilot's choice, the H-V file and a recording. Returns 0, 1 or 2. */
static int replay_load(replay_job *j)
{
    replay_args *a = &j->a;
    file_error ferr;
    if (a->lesson_name) {
        j->L = malloc(sizeof *j->L);
        j->sc = malloc(sizeof *j->sc);
        if (!j->L || !j->sc) {
            fprintf(stderr, "autorot replay: out of memory\n");
            return 1;
        }
        if (lesson_open(a->lesson_name, j->L, j->sc, &ferr)) {
            cli_report("replay", &ferr);
            return 2;
        }
        if (cli_files_input(&j->c, &j->files, "--lesson", j->L->path)) {
            cli_print_error(&j->c);
            return 2;
        }
    } else if (app_load_scenario("replay", a->scenario_path, &j->sc)) {
        return 2;
    }
    if (a->camera < 0) a->camera = (int)j->sc->camera;
    if (app_pilot_choose(&j->c, j->sc, &j->ap)) {
        cli_print_error(&j->c);
        return 2;
    }
    if (app_pilot_check_failure(&j->ap, j->sc, &ferr)) {
        cli_report("replay", &ferr);
        return 2;
    }
    /* A --from/--to window outside the run (known from a timed failure and the time limit;
     * the flight's own end is checked after it is flown). */
    if (j->sc->failure_kind == SCENARIO_FAILURE_AT_TIME) {
        const double first = -j->sc->failure_time_s,
                     last = j->sc->time_limit_s - j->sc->failure_time_s;
        char allowed[96];
        snprintf(allowed, sizeof allowed, "%g to %g s (the run's span after the failure)", first,
                 last);
        const bool from_bad = a->from_s > last, to_bad = a->to_s < first;
        if (from_bad || to_bad) {
            file_error_set(&j->c.err, "command line", 0, from_bad ? "--from" : "--to",
                           cli_str(&j->c, from_bad ? "from" : "to", ""), allowed,
                           "is outside the run, which spans %s", allowed);
            cli_print_error(&j->c);
            return 2;
        }
    }
    /* Every file it reads and writes, before the solve and the flight. */
    static const char *const dir_files[] = {"telemetry.csv", "summary.json", NULL};
    static const char *const wav_exts[] = {".wav", NULL};
    cli_files *files = &j->files;
    cli *c = &j->c;
    if (app_telemetry_rate(c, j->sc->physics_step_s, &a->telemetry_every) ||
        cli_files_scenario(c, files, j->sc) ||
        (a->hv_path && cli_files_input(c, files, "--hv", a->hv_path)) ||
        (j->ap.recording_path && cli_files_input(c, files, "--pilot", j->ap.recording_path)) ||
        cli_files_frames_dir(c, files, "--frames", a->dir, dir_files, "frame_", ".png") ||
        (a->record_path && cli_files_output(c, files, "--record", a->record_path, NULL)) ||
        (a->debrief_path &&
         cli_files_output(c, files, "--debrief", a->debrief_path, cli_image_exts)) ||
        (a->audio_path && cli_files_output(c, files, "--audio", a->audio_path, wav_exts))) {
        cli_print_error(c);
        return 2;
    }
    /* Beside the debrief figure, its flare figure (FILE-flare.png). */
    if (a->debrief_path) {
        char flare[1100];
        if (flare_debrief_figure_path(a->debrief_path, flare, sizeof flare) ||
            cli_files_output(c, files, "--debrief (its -flare figure)", flare, cli_image_exts)) {
            if (!c->err.message[0])
                file_error_set(&c->err, "command line", 0, "--debrief", a->debrief_path, NULL,
                               "too long a name for its -flare figure");
            cli_print_error(c);
            return 2;
        }
    }
    if (cli_has(c, "no-hv") && a->hv_path) {
        file_error_set(&c->err, "command line", 0, "--no-hv", NULL, "--hv FILE or --no-hv",
                       "--hv and --no-hv: choose one");
        cli_print_error(c);
        return 2;
    }
    /* The frames directory: ours alone from here, cleared of an earlier replay and marked
     * incomplete until the summary is written. */
    char what[1400];
    snprintf(what, sizeof what, "%s, pilot %s, %dx%d at %g frames/s", j->sc->path,
             j->ap.kind == SCENARIO_PILOT_RECORDED ? j->ap.recording_path
                                                   : scenario_pilot_name(j->ap.kind),
             a->width, a->height, a->fps);
    const int drc = replay_dir_take(&j->rdir, a->dir, what, j->msg, sizeof j->msg);
    if (drc) {
        if (drc == 1)
            fprintf(stderr, "autorot replay: command line: field '--frames' = %s: %s\n", a->dir,
                    j->msg);
        else
            fprintf(stderr, "autorot replay: %s\n", j->msg);
        return drc == 1 ? 2 : 1;
    }
    /* The H-V inset's diagram (a --hv file that does not exist yet is left out, with a note;
     * the cache's is computed the first time, before the flight). */
    const hv_source_def hd = {.cmd = "replay",
                              .hv_path = a->hv_path,
                              .off = cli_has(c, "no-hv") || !a->hud,
                              .scenario_path = j->sc->path,
                              .aero = (model_aero)a->aero,
                              .compute = true};
    if (hv_source_open(&j->hv, &hd)) return 2;
    model_opts mo = {.aero = (model_aero)a->aero};
    model_init(&j->m, &j->sc->heli, j->sc->air_density_kg_m3, &mo);
    /* Bad recordings, and a flight-test pilot that cannot glide, are bad input: the pilot
     * before the solve (all but the optimal one, which flies the solve). */
    if (j->ap.kind != SCENARIO_PILOT_OPTIMAL) {
        const int prc = app_pilot_create(&j->ap, j->sc, &j->m, NULL, &ferr, j->msg, sizeof j->msg);
        if (prc == 2) cli_report("replay", &ferr);
        if (prc == 1) fprintf(stderr, "autorot replay: %s\n", j->msg);
        if (prc == 0 && app_pilot_check_failure(&j->ap, j->sc, &ferr)) {
            cli_report("replay", &ferr);
            return 2;
        }
        return prc;
    }
    return 0;
}

/* The optimal landing (when something needs it) and the pilot. Returns 0, 1 or 2. */
static int replay_solve_and_pilot(replay_job *j)
{
    const replay_args *a = &j->a;
    /* The live ghost re-plans from the flight: the fixed one only for the debrief or pilot. */
    if ((a->want_ghost && !a->live) || a->debrief_path || j->ap.kind == SCENARIO_PILOT_OPTIMAL)
        app_optimal_solve_reported(&j->opt, "replay", " (the ghost)", ": the replay has no ghost",
                                   j->sc, (model_aero)a->aero, a->rate_limits);
    if (!j->ap.have_pl) { /* else created before the solve */
        file_error ferr;
        const int prc =
            app_pilot_create(&j->ap, j->sc, &j->m, &j->opt, &ferr, j->msg, sizeof j->msg);
        if (prc == 2) cli_report("replay", &ferr);
        if (prc == 1) fprintf(stderr, "autorot replay: %s\n", j->msg);
        if (prc) return prc;
    }
    /* A lesson's power recovery, flown by the headless pilots around their autorotation. */
    pilot_recovery_def rd;
    if (j->L && lesson_recovery_def(j->L, &rd) &&
        app_pilot_wrap_recovery(&j->ap, &rd, &j->m, j->msg, sizeof j->msg)) {
        fprintf(stderr, "autorot replay: %s\n", j->msg);
        return 1;
    }
    return 0;
}

/* The lesson's callouts over the flown rows (the window's, live) and its grade. Returns 0, or
 * 1 after printing why. */
static int replay_lesson(replay_job *j)
{
    lesson_callouts_init(&j->callouts);
    lesson_monitor *mon = lesson_monitor_create(j->L, &j->sc->heli);
    if (!mon) {
        fprintf(stderr, "autorot replay: out of memory\n");
        return 1;
    }
    for (int i = 0; i < j->fl.rows.n; i++) {
        lesson_event ev[LESSON_EVENTS_MAX];
        const int n = lesson_monitor_row(mon, &j->fl.rows.rows[i], ev, LESSON_EVENTS_MAX);
        lesson_callouts_add(&j->callouts, ev, n);
        for (int k = 0; k < n; k++)
            fprintf(stderr, "autorot replay: %s at %.1f s: %s\n", j->L->name, ev[k].t_s,
                    ev[k].text);
    }
    lesson_monitor_destroy(mon);
    const lesson_optimum lo = {.traj = j->opt.usable ? &j->opt.so.landing.traj : NULL,
                               .height_at_failure_m = j->opt.so.height_at_failure_m};
    j->grade = lesson_grade(j->L, &j->sc->heli, j->fl.rows.rows, j->fl.rows.n, &j->fl.summary,
                            j->fl.status, j->opt.usable ? &lo : NULL, j->msg, sizeof j->msg);
    if (!j->grade) {
        fprintf(stderr, "autorot replay: the lesson's grade: %s\n", j->msg);
        return 1;
    }
    return 0;
}

/* A frame's lesson callouts, and its designated point as the touchdown zone. */
static void replay_decorate(void *ctx, render_frame *f)
{
    const replay_job *j = ctx;
    lesson_callouts_fill(&j->callouts, f->time_since_failure_s, &f->hud);
    if (j->L->has_point) { /* a pad of 20 m at the point */
        f->touchdown_begin_m = j->L->point_x_m - 10.0;
        f->touchdown_end_m = j->L->point_x_m + 10.0;
    }
}

/* The frames directory, the output files and the flight. Returns 0, 1 or 2. */
static int replay_run_flight(replay_job *j)
{
    const replay_args *a = &j->a;
    char tpath[1100];
    snprintf(tpath, sizeof tpath, "%s/telemetry.csv", a->dir);
    pilot *flier = app_run_io_open(&j->io, "replay", j->sc, (model_aero)a->aero, &j->ap, tpath,
                                   a->record_path, a->live);
    if (!flier) return 1;
    if (a->live) {
        j->lg = live_ghost_create(j->sc, PLANNER_DETERMINISTIC, j->msg, sizeof j->msg);
        if (!j->lg) {
            fprintf(stderr, "autorot replay: the live ghost: %s\n", j->msg);
            return 1;
        }
        live_ghost_set_sink(j->lg, &j->io.sink);
    }

    replay_def *rd = &j->rd;
    replay_def_default(rd);
    rd->session.sc = j->sc;
    rd->session.opts = j->m.opts;
    rd->session.pilot = flier;
    rd->session.telemetry_every = a->telemetry_every;
    rd->session.on_row = j->lg ? live_ghost_row : telemetry_file_row;
    rd->session.row_ctx = j->lg ? (void *)j->lg : (void *)&j->io.sink;
    rd->live = j->lg;
    app_pilot_session_setup(&j->ap, &rd->session);
    rd->fps = a->fps;
    if (a->want_ghost && !a->live && j->opt.usable) {
        rd->ghost = &j->opt.so.landing.traj;
        rd->ghost_height_at_failure_m = j->opt.so.height_at_failure_m;
    }
    rd->keep_rows = a->debrief_path != NULL || a->audio_path != NULL || j->L != NULL;
    if (world_system_init()) {
        fprintf(stderr, "autorot replay: cannot initialise ODE\n");
        return 1;
    }
    j->ode = true;
    const double t_fly = clock_monotonic_s();
    file_error start_err;
    file_error_clear(&start_err);
    rd->session.bad_input = &start_err;
    if (replay_fly(rd, &j->fl, j->msg, sizeof j->msg)) {
        if (start_err.message[0]) {
            cli_report("replay", &start_err);
            return 2;
        }
        fprintf(stderr, "autorot replay: %s\n", j->msg);
        return 1;
    }
    j->fly_s = clock_monotonic_s() - t_fly;
    const file_error *rec_err = pilot_recorded_input_error(&j->ap.pl);
    if (rec_err) {
        cli_report("replay", rec_err);
        return 2;
    }
    if (j->fl.summary.message[0]) fprintf(stderr, "autorot replay: %s\n", j->fl.summary.message);
    if (j->lg) {
        char words[400];
        live_ghost_lost_words(live_ghost_get_stats(j->lg), words, sizeof words);
        if (words[0]) fprintf(stderr, "autorot replay: the live ghost: %s\n", words);
    }
    if (j->L && replay_lesson(j)) return 1;
    replay_frame_range(&j->fl, a->from_s, a->to_s, &j->first, &j->count);
    if (j->count == 0) {
        char from[32] = "the start", to[32] = "the end";
        if (isfinite(a->from_s)) snprintf(from, sizeof from, "%g s", a->from_s);
        if (isfinite(a->to_s)) snprintf(to, sizeof to, "%g s", a->to_s);
        const replay_flight *fl = &j->fl;
        fprintf(stderr,
                "autorot replay: command line: no frame between --from %s and --to %s (the run "
                "goes from %.2f to %.2f s after the failure)\n",
                from, to, fl->n ? fl->samples[0].row.time_since_failure_s : 0.0,
                fl->n ? fl->samples[fl->n - 1].row.time_since_failure_s : 0.0);
        return 2;
    }
    return 0;
}

/* The frames. Returns 0 or 1. */
static int replay_draw(replay_job *j)
{
    const replay_args *a = &j->a;
    render_def def;
    render_def_default(&def);
    def.width_px = a->width;
    def.height_px = a->height;
    def.camera = flight_view_camera((scenario_camera_kind)a->camera);
    def.ghost = j->rd.ghost != NULL || (j->lg && a->want_ghost);
    def.hud = a->hud;
    def.hv_inset = j->hv.kind != HV_SOURCE_OFF;
    const flight_view_opts view = {.ghost = def.ghost,
                                   .hv_boundary = j->hv.boundary,
                                   .hv_boundary_count = j->hv.n,
                                   .hv_note = j->hv.note[0] ? j->hv.note : NULL};
    const replay_frames_def fd = {.flight = &j->fl,
                                  .heli = &j->sc->heli,
                                  .first = j->first,
                                  .count = j->count,
                                  .render = &def,
                                  .view = &view,
                                  .dir = a->dir,
                                  .decorate = j->L ? replay_decorate : NULL,
                                  .decorate_ctx = j};
    if (replay_frames_write(&fd, &j->frames, j->msg, sizeof j->msg)) {
        fprintf(stderr, "autorot replay: %s\n", j->msg);
        return 1;
    }
    return 0;
}

/* The summary's keys beyond the run's own. */
static json_t *replay_summary(const replay_job *j, double wall_s)
{
    const replay_args *a = &j->a;
    const replay_flight *fl = &j->fl;
    const app_optimal *opt = &j->opt;
    json_t *o = json_object();
    json_object_set_new(o, "scenario", json_string(j->sc->path));
    if (j->L) json_object_set_new(o, "lesson", json_deep_copy(j->grade));
    json_object_set_new(o, "pilot", json_string(j->ap.pl.name));
    json_object_set_new(o, "aero", json_string(model_aero_name(j->m.opts.aero)));
    json_object_set_new(o, "camera", json_string(replay_cameras[a->camera]));
    json_object_set_new(o, "frames", json_integer(j->frames.drawn));
    json_object_set_new(o, "fps", output_real(a->fps));
    char size[32];
    snprintf(size, sizeof size, "%dx%d", a->width, a->height);
    json_object_set_new(o, "size", json_string(size));
    json_object_set_new(o, "first_frame_time_since_failure_s",
                        output_real(fl->samples[j->first].row.time_since_failure_s));
    json_object_set_new(o, "last_frame_time_since_failure_s",
                        output_real(fl->samples[j->first + j->count - 1].row.time_since_failure_s));
    run_summary_add(o, &fl->summary, fl->status);
    app_pilot_summary_add(&j->ap, o);
    const double render_s = j->frames.render_s;
    json_object_set_new(o, "fps_rendered",
                        output_real(render_s > 0 ? j->frames.drawn / render_s : 0.0));
    json_object_set_new(o, "render_wall_s", output_real(render_s));
    json_object_set_new(o, "physics_wall_s", output_real(j->fly_s));
    json_object_set_new(o, "ghost", json_boolean(j->rd.ghost != NULL || (j->lg && a->want_ghost)));
    if (j->lg) live_ghost_summary_add(j->lg, o);
    json_object_set_new(o, "ghost_status",
                        json_string(j->lg && a->want_ghost ? "live (--live-ghost)"
                                    : (a->want_ghost && !j->lg) || opt->attempted
                                        ? app_optimal_status_name(opt)
                                        : "off (--no-ghost)"));
    if (opt->attempted) {
        json_object_set_new(o, "optimal_solve_s", output_real(opt->solve_s));
        json_object_set_new(o, "optimal_touchdown_ellipse",
                            opt->usable ? output_real(opt->so.landing.ocp.objective) : json_null());
        if (!opt->usable) json_object_set_new(o, "ghost_message", json_string(opt->message));
        json_object_set_new(o, "ghost_rate_limited",
                            json_boolean(opt->usable && opt->so.rate_limited));
    }
    json_object_set_new(o, "hv_inset", json_boolean(a->hud && j->hv.kind != HV_SOURCE_OFF));
    hv_source_summary_add(&j->hv, o);
    json_object_set_new(o, "telemetry", json_string("telemetry.csv"));
    if (a->record_path) json_object_set_new(o, "recording", json_string(a->record_path));
    json_object_set_new(o, "debrief",
                        a->debrief_path && j->debrief_ok ? json_string(a->debrief_path)
                                                         : json_null());
    json_object_set_new(o, "debrief_flare",
                        j->fd && j->debrief_ok ? json_string(j->flare_path) : json_null());
    if (j->fd) json_object_set_new(o, "flare", flare_debrief_flight_json(j->fd, 0));
    const bool audio = a->audio_path && j->audio_ok;
    json_object_set_new(o, "audio", audio ? json_string(a->audio_path) : json_null());
    if (audio) {
        json_object_set_new(o, "audio_samples", json_integer((json_int_t)j->audio.samples));
        json_object_set_new(o, "audio_sample_rate_hz", json_integer(j->audio.sample_rate_hz));
        json_object_set_new(o, "audio_duration_s", output_real(j->audio.duration_s));
        json_object_set_new(o, "audio_start_s", output_real(j->audio.start_s));
    }
    json_object_set_new(o, "wall_time_s", output_real(wall_s));
    return o;
}

/* The flare against the optimum's: measured for the summary and drawn beside the debrief
 * figure (FILE-flare.png). Returns 0, or -1 after printing why. */
static int replay_flare(replay_job *j, const char *label)
{
    const trajectory *t = j->opt.usable ? &j->opt.so.landing.traj : NULL;
    if (flare_debrief_figure_path(j->a.debrief_path, j->flare_path, sizeof j->flare_path)) {
        fprintf(stderr, "autorot replay: --debrief %s: the name is too long\n", j->a.debrief_path);
        return -1;
    }
    j->fd = flare_debrief_create(j->sc, t, j->opt.so.height_at_failure_m, j->msg, sizeof j->msg);
    if (!j->fd) {
        fprintf(stderr, "autorot replay: the flare debrief: %s\n", j->msg);
        return -1;
    }
    if (flare_debrief_add(j->fd, label, j->fl.rows.rows, j->fl.rows.n, &j->fl.summary, j->msg,
                          sizeof j->msg) ||
        flare_debrief_figure_write(j->fd, j->flare_path, j->msg, sizeof j->msg)) {
        fprintf(stderr, "autorot replay: the flare debrief: %s\n", j->msg);
        if (flare_debrief_count(j->fd) == 0) { /* nothing measured: no flare keys */
            flare_debrief_destroy(j->fd);
            j->fd = NULL;
        }
        return -1;
    }
    fprintf(stderr, "autorot replay: %s\n", flare_debrief_words(j->fd, 0));
    return 0;
}

/* Telemetry, recording, debrief, summary. Returns 0 or 1. */
static int replay_outputs(replay_job *j, double t_start)
{
    const replay_args *a = &j->a;
    if (app_run_io_commit(&j->io)) return 1;
    j->audio_ok = true;
    if (a->audio_path) {
        const replay_audio_def ad = {.flight = &j->fl,
                                     .heli = &j->sc->heli,
                                     .first = j->first,
                                     .count = j->frames.drawn,
                                     .path = a->audio_path};
        if (replay_audio_write(&ad, &j->audio, j->msg, sizeof j->msg)) {
            fprintf(stderr, "autorot replay: %s\n", j->msg);
            j->audio_ok = false;
        }
    }
    j->debrief_ok = true;
    if (a->debrief_path) {
        char label[64];
        snprintf(label, sizeof label, "%s pilot", j->ap.pl.name);
        debrief_figure_def dd = {.rows = j->fl.rows.rows,
                                 .n_rows = j->fl.rows.n,
                                 .summary = &j->fl.summary,
                                 .sc = j->sc,
                                 .pilot_label = label,
                                 .optimal = j->opt.usable ? &j->opt.so.landing.traj : NULL,
                                 .optimal_height_at_failure_m = j->opt.so.height_at_failure_m};
        if (j->lg) { /* E*(t) and the moment the safe landing was lost */
            const live_ghost_stats *ls = live_ghost_get_stats(j->lg);
            dd.e_star_count = live_ghost_e_series(j->lg, &dd.e_star_time_s, &dd.e_star);
            dd.safe_landing_lost_s = ls->lost ? ls->lost_at.t_s : NAN;
        }
        if (debrief_figure_write(&dd, a->debrief_path, j->msg, sizeof j->msg)) {
            fprintf(stderr, "autorot replay: %s\n", j->msg);
            j->debrief_ok = false;
        }
        if (j->debrief_ok && replay_flare(j, label)) j->debrief_ok = false;
    }
    json_t *o = replay_summary(j, clock_monotonic_s() - t_start);
    char spath[1100];
    snprintf(spath, sizeof spath, "%s/summary.json", a->dir);
    const int wrc = output_json_file(o, spath, j->msg, sizeof j->msg);
    json_decref(o);
    if (wrc || replay_dir_finish(&j->rdir, j->msg, sizeof j->msg)) {
        fprintf(stderr, "autorot replay: %s\n", j->msg);
        return 1;
    }
    const double render_s = j->frames.render_s;
    fprintf(stderr, "autorot replay: %d frames in %.1f s (%.1f frames/s), %s: %s\n",
            j->frames.drawn, render_s, render_s > 0 ? j->frames.drawn / render_s : 0.0,
            j->fl.status == SESSION_ERROR ? "error"
                                          : touchdown_verdict_name(j->fl.summary.touchdown.verdict),
            spath);
    return (j->fl.status == SESSION_ERROR || !j->debrief_ok || !j->audio_ok) ? 1 : 0;
}

static void replay_job_free(replay_job *j)
{
    app_run_io_close(&j->io);
    replay_dir_release(&j->rdir);
    replay_flight_free(&j->fl);
    live_ghost_destroy(j->lg);
    if (j->ode) world_system_close();
    app_pilot_free(&j->ap);
    flare_debrief_destroy(j->fd);
    app_optimal_free(&j->opt);
    json_decref(j->grade);
    hv_source_free(&j->hv);
    free(j->L);
    free(j->sc);
    free(j);
}

int cmd_replay(int argc, char **argv)
{
    const double t_start = clock_monotonic_s();
    replay_job *j = calloc(1, sizeof *j);
    if (!j) {
        fprintf(stderr, "autorot replay: out of memory\n");
        return 1;
    }
    replay_dir_init(&j->rdir);
    int rc = replay_parse(j, argc, argv);
    if (rc < 0)
        rc = 0; /* --help */
    else if (rc == 0 && !(rc = replay_load(j)) && !(rc = replay_solve_and_pilot(j)) &&
             !(rc = replay_run_flight(j)) && !(rc = replay_draw(j)))
        rc = replay_outputs(j, t_start);
    replay_job_free(j);
    return rc;
}
