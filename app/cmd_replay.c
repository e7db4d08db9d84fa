/* cmd_replay.c: `autorot replay SCENARIO --frames DIR [options]` flies a scenario headless and
 * renders it to DIR/frame_00000.png onwards, with DIR/telemetry.csv and DIR/summary.json.
 *
 * Order of the work: options and files are checked first (bad input exits 2 before anything
 * is written); the optimal landing is solved when the ghost, the optimal pilot or the debrief
 * needs it; the whole flight is flown (app/replay_flight.h), so that a bad recording or a run
 * that fails is known before the first frame; then the frames are drawn (OSMesa) and encoded
 * on the frame writer's threads; last the telemetry, the debrief and the summary. Frames of an
 * earlier, longer replay in DIR (frame_NNNNN.png beyond the new last frame) are removed, so that
 * DIR holds one replay. Progress goes to stderr: a bar when stderr is a terminal, else a line
 * every few seconds.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "app/app_pilot.h"
#include "app/cli.h"
#include "app/commands.h"
#include "app/output.h"
#include "app/replay_debrief.h"
#include "app/replay_flight.h"
#include "app/replay_hv.h"
#include "app/run_io.h"
#include "app/run_summary.h"
#include "input/recording.h"
#include "render/frame_writer.h"
#include "render/render.h"
#include "sim/files/scenario.h"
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
    {"no-hud", false, "the 3D scene only"},
    {"hv", true, "H-V diagram FILE.json (autorot hv's output) for the HUD inset"},
    {"debrief", true, "also write the pilot-against-optimal time histories to FILE.png/.svg"},
    {"from", true, "first frame, s since the failure, -3600 to 3600 (default: the start)"},
    {"to", true, "last frame, s since the failure, -3600 to 3600 (default: the end)"},
    {"aero", true, "induced flow and stall: modified (default) or simple"},
    {"telemetry-hz", true, "telemetry rows per second, 1 to 1000 (default 100)"},
    {"record", true, "write the pilot's inputs to FILE.csv"},
};

static double replay_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void replay_print_file_error(const file_error *e)
{
    char buf[1600];
    fprintf(stderr, "autorot replay: %s\n", file_error_format(e, buf, sizeof buf));
}

/* "WxH" with both in [lo, hi]. */
static int replay_parse_size(cli *c, int *w, int *h)
{
    const char *v = cli_str(c, "size", NULL);
    *w = 1280;
    *h = 720;
    if (!v) return 0;
    static const char allowed[] = "WxH, each 64 to 4096 pixels, e.g. 1280x720";
    char *end;
    errno = 0;
    const long a = strtol(v, &end, 10);
    if (end == v || (*end != 'x' && *end != 'X') || errno)
        return file_error_set(&c->err, "command line", 0, "--size", v, allowed,
                              "must be WIDTHxHEIGHT");
    const char *s2 = end + 1;
    const long b = strtol(s2, &end, 10);
    if (end == s2 || *end || errno)
        return file_error_set(&c->err, "command line", 0, "--size", v, allowed,
                              "must be WIDTHxHEIGHT");
    if (a < 64 || a > 4096 || b < 64 || b > 4096)
        return file_error_set(&c->err, "command line", 0, "--size", v, allowed,
                              "each side must be 64 to 4096 pixels");
    *w = (int)a;
    *h = (int)b;
    return 0;
}

/* mkdir -p. Returns 0 or -1 (errno). */
static int replay_mkdirs(const char *dir)
{
    char p[1024];
    if (snprintf(p, sizeof p, "%s", dir) >= (int)sizeof p) {
        errno = ENAMETOOLONG;
        return -1;
    }
    for (char *s = p + 1; *s; s++) {
        if (*s != '/') continue;
        *s = '\0';
        if (mkdir(p, 0777) && errno != EEXIST) return -1;
        *s = '/';
    }
    if (mkdir(p, 0777) && errno != EEXIST) return -1;
    struct stat st;
    if (stat(p, &st) || !S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

typedef struct replay_progress {
    bool tty;
    double t0, last;
} replay_progress;

static void replay_progress_show(replay_progress *p, int done, int total, bool final)
{
    const double now = replay_now_s(), el = now - p->t0;
    const double fps = el > 0.0 ? done / el : 0.0;
    if (p->tty) {
        if (!final && now - p->last < 0.1) return;
        p->last = now;
        const int width = 30, fill = total ? (int)((double)width * done / total) : width;
        char bar[64];
        for (int i = 0; i < width; i++) bar[i] = i < fill ? '#' : '.';
        bar[width] = '\0';
        fprintf(stderr, "\rautorot replay: [%s] %d/%d frames, %.1f frames/s ", bar, done, total,
                fps);
        if (final) fputc('\n', stderr);
    } else {
        if (!final && now - p->last < 5.0) return;
        p->last = now;
        fprintf(stderr, "autorot replay: %d/%d frames (%.0f %%), %.1f frames/s\n", done, total,
                total ? 100.0 * done / total : 100.0, fps);
    }
}

/* Removes DIR/frame_NNNNN.png for NNNNN >= from (an earlier, longer replay's). */
static void replay_remove_stale(const char *dir, int from)
{
    for (int k = from; k < 100000; k++) {
        char path[1100];
        snprintf(path, sizeof path, "%s/frame_%05d.png", dir, k);
        if (unlink(path) != 0) break;
    }
}

int cmd_replay(int argc, char **argv)
{
    const double t_start = replay_now_s();
    cli c;
    if (cli_parse(&c, "replay", replay_opts, (int)(sizeof replay_opts / sizeof replay_opts[0]),
                  argc, argv, 1, 1, "scenario file")) {
        cli_print_error(&c);
        return 2;
    }
    if (c.help) {
        cli_print_help(
            &c,
            "SCENARIO.json --frames DIR [--pilot P] [--fps 30] [--size 1280x720] "
            "[--camera side|chase|cockpit] [--no-ghost] [--no-hud] [--hv FILE.json] "
            "[--debrief FILE.png]",
            "Flies a scenario headless at the physics step and renders it at the frame\n"
            "rate (OSMesa, no display needed): DIR/frame_00000.png onwards, with\n"
            "DIR/telemetry.csv and DIR/summary.json. The ghost is the optimal landing at\n"
            "the same time since the failure (solved first, a few seconds); the HUD shows\n"
            "the telemetry row of the step drawn. Make a video with, e.g.,\n"
            "  ffmpeg -framerate 30 -i DIR/frame_%05d.png -pix_fmt yuv420p replay.mp4\n"
            "example: autorot replay scenarios/default.json --pilot flight-test "
            "--frames out/frames --hv out/hv.json");
        return 0;
    }
    static const char *const aeros[] = {"modified", "simple", NULL};
    static const char *const cameras[] = {"side", "chase", "cockpit", NULL};
    int aero, width, height, camera = -1;
    double fps, hz, from_s, to_s;
    const char *dir = cli_str(&c, "frames", NULL);
    if (!dir) {
        file_error_set(&c.err, "command line", 0, "--frames", NULL, "a directory",
                       "--frames DIR is required (where the frames go)");
        cli_print_error(&c);
        return 2;
    }
    if (cli_choice(&c, "aero", aeros, 0, &aero) ||
        cli_number(&c, "fps", 1, 120, "frames/s", 30, &fps) ||
        cli_number(&c, "telemetry-hz", 1, 1000, "Hz", 100, &hz) ||
        cli_number(&c, "from", -3600, 3600, "s", -INFINITY, &from_s) ||
        cli_number(&c, "to", -3600, 3600, "s", INFINITY, &to_s) ||
        replay_parse_size(&c, &width, &height) ||
        (cli_has(&c, "camera") && cli_choice(&c, "camera", cameras, 0, &camera))) {
        cli_print_error(&c);
        return 2;
    }
    if (from_s > to_s) {
        char v[64];
        snprintf(v, sizeof v, "%g", to_s);
        file_error_set(&c.err, "command line", 0, "--to", v, "at least --from",
                       "--to must not be before --from (%g s)", from_s);
        cli_print_error(&c);
        return 2;
    }
    const bool want_ghost = !cli_has(&c, "no-ghost");
    const char *hv_path = cli_str(&c, "hv", NULL);
    const char *debrief_path = cli_str(&c, "debrief", NULL);
    const char *rpath = cli_str(&c, "record", NULL);

    scenario *sc = malloc(sizeof *sc);
    file_error ferr;
    if (!sc || scenario_load(c.pos[0], sc, &ferr)) {
        if (sc)
            replay_print_file_error(&ferr);
        else
            fprintf(stderr, "autorot replay: out of memory\n");
        free(sc);
        return 2;
    }
    if (camera < 0) camera = (int)sc->camera;
    app_pilot ap;
    if (app_pilot_choose(&c, sc, &ap)) {
        cli_print_error(&c);
        free(sc);
        return 2;
    }

    int rc = 1;
    char msg[1600];
    render_hv_point *hv = NULL;
    int hv_n = 0;
    bool hv_inset = true;
    app_optimal opt = {0};
    app_run_io io = {0};
    bool ode = false;
    replay_flight fl = {0};
    render_ctx *rctx = NULL;
    render_frame_writer *fw = NULL;
    json_t *o = NULL;

    /* The H-V file: a missing one is not an error (autorot hv may not have run yet). */
    if (hv_path) {
        struct stat st;
        if (stat(hv_path, &st) != 0 && errno == ENOENT) {
            fprintf(stderr,
                    "autorot replay: %s does not exist yet (autorot hv writes it); the H-V "
                    "inset is left out\n",
                    hv_path);
            hv_inset = false;
        } else if (replay_hv_load(hv_path, &hv, &hv_n, &ferr)) {
            replay_print_file_error(&ferr);
            rc = 2;
            goto done;
        }
    }
    model m;
    model_opts mo = {.aero = (model_aero)aero};
    model_init(&m, &sc->heli, sc->air_density_kg_m3, &mo);
    /* Bad recordings are bad input: check them before the solve. */
    if (ap.kind == SCENARIO_PILOT_RECORDED) {
        const int prc = app_pilot_create(&ap, sc, &m, NULL, &ferr, msg, sizeof msg);
        if (prc == 2) replay_print_file_error(&ferr);
        if (prc == 1) fprintf(stderr, "autorot replay: %s\n", msg);
        if (prc) {
            rc = prc;
            goto done;
        }
    }
    if (want_ghost || debrief_path || ap.kind == SCENARIO_PILOT_OPTIMAL) {
        app_optimal_solve_reported(&opt, "replay", " (the ghost)", ": the replay has no ghost", sc,
                                   (model_aero)aero, !cli_has(&c, "no-rate-limits"));
    }
    if (ap.kind != SCENARIO_PILOT_RECORDED) {
        const int prc = app_pilot_create(&ap, sc, &m, &opt, &ferr, msg, sizeof msg);
        if (prc == 2) replay_print_file_error(&ferr);
        if (prc == 1) fprintf(stderr, "autorot replay: %s\n", msg);
        if (prc) {
            rc = prc;
            goto done;
        }
    }
    if (replay_mkdirs(dir)) {
        fprintf(stderr, "autorot replay: cannot create the frames directory '%s': %s\n", dir,
                strerror(errno));
        goto done;
    }
    char tpath[1100];
    snprintf(tpath, sizeof tpath, "%s/telemetry.csv", dir);
    pilot *flier = app_run_io_open(&io, "replay", sc, &ap, tpath, rpath);
    if (!flier) goto done;

    /* The flight. */
    replay_def rd;
    replay_def_default(&rd);
    rd.sc = sc;
    rd.opts = mo;
    rd.pilot = flier;
    rd.fps = fps;
    if (want_ghost && opt.usable) {
        rd.ghost = &opt.so.landing.traj;
        rd.ghost_height_at_failure_m = opt.so.height_at_failure_m;
    }
    rd.telemetry_every = app_telemetry_every(hz, sc->physics_step_s);
    rd.on_row = telemetry_file_row;
    rd.row_ctx = &io.sink;
    rd.keep_rows = debrief_path != NULL;
    if (ap.have_rec && ap.rec.failure_step >= 0) {
        rd.failure_at_step_set = true;
        rd.failure_at_step = ap.rec.failure_step;
    }
    if (world_system_init()) {
        fprintf(stderr, "autorot replay: cannot initialise ODE\n");
        goto done;
    }
    ode = true;
    const double t_fly = replay_now_s();
    if (replay_fly(&rd, &fl, msg, sizeof msg)) {
        fprintf(stderr, "autorot replay: %s\n", msg);
        goto done;
    }
    const double fly_s = replay_now_s() - t_fly;
    const file_error *rec_err = pilot_recorded_input_error(&ap.pl);
    if (rec_err) {
        replay_print_file_error(rec_err);
        rc = 2;
        goto done;
    }
    if (fl.summary.message[0]) fprintf(stderr, "autorot replay: %s\n", fl.summary.message);
    int first = 0, count = 0;
    replay_frame_range(&fl, from_s, to_s, &first, &count);
    if (count == 0) {
        char a[32] = "the start", b[32] = "the end";
        if (isfinite(from_s)) snprintf(a, sizeof a, "%g s", from_s);
        if (isfinite(to_s)) snprintf(b, sizeof b, "%g s", to_s);
        fprintf(stderr,
                "autorot replay: command line: no frame between --from %s and --to %s (the run "
                "goes from %.2f to %.2f s after the failure)\n",
                a, b, fl.n ? fl.samples[0].row.time_since_failure_s : 0.0,
                fl.n ? fl.samples[fl.n - 1].row.time_since_failure_s : 0.0);
        rc = 2;
        goto done;
    }

    /* The frames. */
    render_def def;
    render_def_default(&def);
    def.width_px = width;
    def.height_px = height;
    def.camera = camera == 1   ? RENDER_CAMERA_CHASE
                 : camera == 2 ? RENDER_CAMERA_COCKPIT
                               : RENDER_CAMERA_SIDE;
    def.ghost = rd.ghost != NULL;
    def.hud = !cli_has(&c, "no-hud");
    def.hv_inset = hv_inset;
    rctx = render_create(&def, &sc->heli, msg, sizeof msg);
    if (!rctx) {
        fprintf(stderr, "autorot replay: %s\n", msg);
        goto done;
    }
    render_frame_writer_def wd;
    render_frame_writer_def_default(&wd);
    wd.dir = dir;
    fw = render_frame_writer_create(&wd, msg, sizeof msg);
    if (!fw) {
        fprintf(stderr, "autorot replay: %s\n", msg);
        goto done;
    }
    const replay_view view = {
        .ghost = rd.ghost != NULL, .hv_boundary = hv, .hv_boundary_count = hv_n};
    replay_progress pr = {.tty = isatty(STDERR_FILENO) == 1, .t0 = replay_now_s()};
    pr.last = pr.t0;
    int drawn = 0;
    bool frames_ok = true;
    for (int k = first; k < first + count; k++) {
        render_frame f;
        replay_frame(&fl, k, &view, &f);
        int stride = 0;
        const uint8_t *px = NULL;
        if (render_draw(rctx, &f) != 0 || !(px = render_pixels(rctx, &stride))) {
            fprintf(stderr, "\nautorot replay: frame %d: %s\n", drawn, render_error(rctx));
            frames_ok = false;
            break;
        }
        if (render_frame_writer_submit(fw, px, width, height, stride) != 0) break;
        drawn++;
        replay_progress_show(&pr, drawn, count, false);
    }
    if (render_frame_writer_finish(fw) != 0) {
        fprintf(stderr, "\nautorot replay: %s\n", render_frame_writer_error(fw));
        frames_ok = false;
    }
    const double render_s = replay_now_s() - pr.t0;
    replay_progress_show(&pr, drawn, count, true);
    if (!frames_ok) goto done;
    replay_remove_stale(dir, count);

    /* Telemetry, recording, debrief, summary. */
    if (app_run_io_commit(&io)) goto done;
    bool debrief_ok = true;
    if (debrief_path) {
        char label[64];
        snprintf(label, sizeof label, "%s pilot", ap.pl.name);
        const replay_debrief_def dd = {.flight = &fl,
                                       .sc = sc,
                                       .pilot_label = label,
                                       .optimal = opt.usable ? &opt.so.landing.traj : NULL,
                                       .optimal_height_at_failure_m = opt.so.height_at_failure_m,
                                       .path = debrief_path};
        if (replay_debrief_write(&dd, msg, sizeof msg)) {
            fprintf(stderr, "autorot replay: %s\n", msg);
            debrief_ok = false;
        }
    }
    o = json_object();
    json_object_set_new(o, "scenario", json_string(sc->path));
    json_object_set_new(o, "pilot", json_string(ap.pl.name));
    json_object_set_new(o, "aero", json_string(model_aero_name(m.opts.aero)));
    json_object_set_new(o, "camera", json_string(cameras[camera]));
    json_object_set_new(o, "frames", json_integer(drawn));
    json_object_set_new(o, "fps", output_real(fps));
    char size[32];
    snprintf(size, sizeof size, "%dx%d", width, height);
    json_object_set_new(o, "size", json_string(size));
    json_object_set_new(o, "first_frame_time_since_failure_s",
                        output_real(fl.samples[first].row.time_since_failure_s));
    json_object_set_new(o, "last_frame_time_since_failure_s",
                        output_real(fl.samples[first + count - 1].row.time_since_failure_s));
    run_summary_add(o, &fl.summary, fl.status);
    json_object_set_new(o, "fps_rendered", output_real(render_s > 0 ? drawn / render_s : 0.0));
    json_object_set_new(o, "render_wall_s", output_real(render_s));
    json_object_set_new(o, "physics_wall_s", output_real(fly_s));
    json_object_set_new(o, "ghost", json_boolean(rd.ghost != NULL));
    json_object_set_new(o, "ghost_status",
                        json_string(want_ghost || opt.attempted ? app_optimal_status_name(&opt)
                                                                : "off (--no-ghost)"));
    if (opt.attempted) {
        json_object_set_new(o, "optimal_solve_s", output_real(opt.solve_s));
        json_object_set_new(o, "optimal_touchdown_ellipse",
                            opt.usable ? output_real(opt.so.landing.ocp.objective) : json_null());
        if (!opt.usable) json_object_set_new(o, "ghost_message", json_string(opt.message));
        json_object_set_new(o, "ghost_rate_limited",
                            json_boolean(opt.usable && opt.so.rate_limited));
    }
    json_object_set_new(o, "hv", hv_path ? json_string(hv_path) : json_null());
    json_object_set_new(o, "hv_inset", json_boolean(def.hud && hv_inset));
    json_object_set_new(o, "hv_boundary_points", json_integer(hv_n));
    json_object_set_new(o, "telemetry", json_string("telemetry.csv"));
    if (rpath) json_object_set_new(o, "recording", json_string(rpath));
    json_object_set_new(o, "debrief",
                        debrief_path && debrief_ok ? json_string(debrief_path) : json_null());
    json_object_set_new(o, "wall_time_s", output_real(replay_now_s() - t_start));
    char spath[1100];
    snprintf(spath, sizeof spath, "%s/summary.json", dir);
    if (output_json_file(o, spath, msg, sizeof msg)) {
        fprintf(stderr, "autorot replay: %s\n", msg);
        goto done;
    }
    fprintf(stderr, "autorot replay: %d frames in %.1f s (%.1f frames/s), %s: %s\n", drawn,
            render_s, render_s > 0 ? drawn / render_s : 0.0,
            touchdown_verdict_name(fl.summary.touchdown.verdict), spath);
    rc = (fl.status == SESSION_ERROR || !debrief_ok) ? 1 : 0;
done:
    json_decref(o);
    render_frame_writer_destroy(fw);
    render_destroy(rctx);
    app_run_io_close(&io);
    replay_flight_free(&fl);
    if (ode) world_system_close();
    app_pilot_free(&ap);
    app_optimal_free(&opt);
    free(hv);
    free(sc);
    return rc;
}
