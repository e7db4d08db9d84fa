/* cmd_fly.c: `autorot fly [SCENARIO.json] [options]`, the trainee's cockpit (app/fly/fly.h).
 *
 * Every option and file is checked before the window opens (bad input exits 2 with the option,
 * value and allowed range); then SDL starts (video, joysticks, game controllers), the window
 * opens (without a display: exit 1 and a pointer to `autorot replay`), and the loop runs until
 * the trainee quits or --max-frames. On exit the last flight's summary (the `autorot sim` keys)
 * and the window's figures are printed as JSON on stdout.
 *
 * Files by name (app/cli/cli_find.h): the scenario (default "default"), the scenarios N flies
 * in turn (all found by name when it was given by name, else its directory's), the shipped
 * input mapping. The H-V inset: --hv FILE for every scenario, --no-hv none, else each
 * scenario's diagram from the H-V cache (app/view/hv_source.h), looked up, and computed in the
 * background when it is not there (app/view/hv_background.h): the window never waits for it.
 */
#define _GNU_SOURCE /* RTLD_NODELETE, for the sanitizer build below */
#include <SDL.h>
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/cli/output.h"
#include "app/commands.h"
#include "app/fly/cockpit.h"
#include "app/fly/fly.h"
#include "app/fly/logbook.h"
#include "app/lesson/lesson_list.h"
#include "app/lesson/lesson_open.h"
#include "app/run/run_io.h"
#include "app/cli/cli_find.h"
#include "app/view/hv_background.h"
#include "app/view/hv_source.h"
#include "sim/base/clock.h"
#include "sim/world/world.h"

static const cli_opt fly_opts[] = {
    {"input", true, "auto, keyboard, joystick[:N], gamepad[:N] or script:FILE.json (default auto)"},
    {"lesson", true,
     "fly the lesson NAME (autorot lessons) instead of a scenario: its briefing, callouts and "
     "graded debrief; N flies the next lesson"},
    {"mapping", true,
     "input mapping FILE.json or name (default: $XDG_CONFIG_HOME/autorot/input.json, "
     "else the shipped assets/input/default.json)"},
    {"calibrate", false, "calibrate the joystick on screen first, and write the mapping file"},
    {"size", true, "window size WxH in pixels, each side 160 to 7680 (default 1280x720)"},
    {"fullscreen", false, "full screen on the desktop"},
    {"camera", true, "side, chase or cockpit (default: the scenario's; C changes it in flight)"},
    {"no-ghost", false,
     "no ghost drawn (the optimal landing is then not solved; the live ghost's gauge stays)"},
    {"no-live-ghost", false,
     "the ghost from the failure alone, not re-planned from the helicopter in flight, and no "
     "survivability gauge"},
    {"no-rate-limits", false, "the ghost without the control rate limits (the paper's problem)"},
    {"no-hud", false, "the 3D scene only"},
    {"no-briefing", false, "fly at once: no briefing screen before a scenario's first flight"},
    {"hv", true,
     "H-V diagram FILE.json (autorot hv's output) for the HUD inset (default: the H-V cache's "
     "for each scenario, computed in the background the first time)"},
    {"no-hv", false, "no H-V inset"},
    {"failure", true, "scenario, key (F fails the engine) or random:MIN-MAX (s after the start)"},
    {"seed", true,
     "seed of the random failure time (a lesson's unannounced failure: its draw), 0 to 2^53 "
     "(default: from the clock, printed)"},
    {"record", true, "also copy each flight's recording to FILE.csv (the last flight stays)"},
    {"logbook", true,
     "the logbook FILE every flight goes into (default $XDG_DATA_HOME/autorot/logbook.sqlite; "
     "its recordings and figures beside it)"},
    {"trainee", true,
     "who flies, for the logbook (default: the last trainee, else the login "
     "name)"},
    {"clock", true, "real (the wall clock, default) or steps (1/60 s of flight a frame: tests)"},
    {"max-frames", true, "exit after N frames, 1 to 10^9 (default: when the trainee quits)"},
    {"screenshot", true, "write the last frame to FILE.png on exit"},
    {"aero", true, "induced flow and stall: modified (default) or simple"},
    {"mute", false, "start with the sound off (M turns it on)"},
    {"volume", true,
     "the sound's volume in percent, 0 to 100 (default 100; '-' and '=' change it)"},
};

/* --input: the choice and its index, or the script's path. */
static int parse_input(cli *c, input_choice *choice, int *index, const char **script)
{
    const char *v = cli_str(c, "input", "auto");
    static const char allowed[] = "auto, keyboard, joystick[:N], gamepad[:N] or script:FILE.json";
    *choice = INPUT_CHOICE_AUTO;
    *index = 0;
    *script = NULL;
    if (!strcmp(v, "auto")) return 0;
    if (!strcmp(v, "keyboard")) {
        *choice = INPUT_CHOICE_KEYBOARD;
        return 0;
    }
    if (!strncmp(v, "script:", 7)) {
        if (!v[7])
            return file_error_set(&c->err, "command line", 0, "--input", v, allowed,
                                  "script: needs the script file, as script:FILE.json");
        *script = v + 7;
        return 0;
    }
    const char *rest = NULL;
    if (!strncmp(v, "joystick", 8)) {
        *choice = INPUT_CHOICE_JOYSTICK;
        rest = v + 8;
    } else if (!strncmp(v, "gamepad", 7)) {
        *choice = INPUT_CHOICE_GAMEPAD;
        rest = v + 7;
    } else {
        return file_error_set(&c->err, "command line", 0, "--input", v, allowed,
                              "must be one of %s", allowed);
    }
    if (!*rest) return 0;
    char *end;
    errno = 0;
    const long n = *rest == ':' ? strtol(rest + 1, &end, 10) : -1;
    if (*rest != ':' || end == rest + 1 || *end || errno || n < 0 || n > 15)
        return file_error_set(&c->err, "command line", 0, "--input", v,
                              "joystick:N or gamepad:N with N from 0 to 15",
                              "the device number must be a whole number from 0 to 15");
    *index = (int)n;
    return 0;
}

/* --failure: the mode and the random window. */
static int parse_failure(cli *c, fly_failure *f, double *lo, double *hi)
{
    const char *v = cli_str(c, "failure", "scenario");
    static const char allowed[] = "scenario, key or random:MIN-MAX (seconds after the start, "
                                  "0 <= MIN <= MAX <= 3600)";
    *f = FLY_FAILURE_SCENARIO;
    if (!strcmp(v, "scenario")) return 0;
    if (!strcmp(v, "key")) {
        *f = FLY_FAILURE_KEY;
        return 0;
    }
    if (strncmp(v, "random:", 7) != 0)
        return file_error_set(&c->err, "command line", 0, "--failure", v, allowed,
                              "must be one of %s", allowed);
    char *end;
    errno = 0;
    const char *s = v + 7;
    *lo = strtod(s, &end);
    if (end == s || *end != '-' || errno)
        return file_error_set(&c->err, "command line", 0, "--failure", v, allowed,
                              "random needs its window as random:MIN-MAX");
    s = end + 1;
    *hi = strtod(s, &end);
    if (end == s || *end || errno || !isfinite(*lo) || !isfinite(*hi) || *lo < 0 || *hi < *lo ||
        *hi > 3600)
        return file_error_set(&c->err, "command line", 0, "--failure", v, allowed,
                              "the window must be MIN-MAX with 0 <= MIN <= MAX <= 3600 s");
    *f = FLY_FAILURE_RANDOM;
    return 0;
}

/* The user's config file: $XDG_CONFIG_HOME/autorot/NAME, else ~/.config/autorot/NAME. */
static int config_path(const char *name, char *out, size_t size)
{
    const char *xdg = getenv("XDG_CONFIG_HOME"), *home = getenv("HOME");
    if (xdg && xdg[0] == '/')
        snprintf(out, size, "%s/autorot/%s", xdg, name);
    else if (home && home[0])
        snprintf(out, size, "%s/.config/autorot/%s", home, name);
    else
        return -1;
    return 0;
}

/* The mapping: --mapping, else the user's, else the shipped default, else the built-in. */
static int load_mapping(cli *c, input_mapping *m, char *out_path, size_t out_size)
{
    file_error ferr;
    const char *given = cli_str(c, "mapping", NULL);
    char user[1024] = "", found[CLI_FIND_PATH_MAX];
    const bool have_user = config_path("input.json", user, sizeof user) == 0;
    snprintf(out_path, out_size, "%s", given ? given : (have_user ? user : "input.json"));
    struct stat st;
    const char *path = NULL;
    if (given) {
        if (cli_has(c, "calibrate") && stat(given, &st) != 0 && errno == ENOENT)
            path = NULL; /* --calibrate writes it: it need not exist yet */
        else if (cli_find_file(CLI_FIND_MAPPING, given, found, sizeof found, &ferr) == 0)
            path = found; /* a file, or a shipped mapping's name */
        else {
            cli_report("fly", &ferr);
            return 2;
        }
    } else if (have_user && stat(user, &st) == 0) {
        path = user;
    } else if (cli_find_file(CLI_FIND_MAPPING, "default", found, sizeof found, &ferr) == 0) {
        path = found; /* the shipped default, wherever autorot is installed */
    }
    if (!path) {
        input_mapping_default(m);
        return 0;
    }
    if (input_mapping_load(path, cockpit_reserved_keys(), m, &ferr)) {
        cli_report("fly", &ferr);
        return 2;
    }
    return 0;
}

/* The sound's figures (app/fly/fly_audio.h): device null when the window flew silently. */
static json_t *audio_summary(const fly_audio_stats *a)
{
    json_t *o = json_object();
    json_object_set_new(o, "device", a->have_device ? json_string(a->driver) : json_null());
    if (!a->have_device)
        json_object_set_new(o, "no_device", json_string(a->no_device[0] ? a->no_device : "none"));
    json_object_set_new(o, "muted", json_boolean(a->muted));
    json_object_set_new(o, "volume", output_real(a->volume));
    json_object_set_new(o, "callbacks", json_integer((json_int_t)a->callbacks));
    json_object_set_new(o, "underruns", json_integer((json_int_t)a->underruns));
    json_object_set_new(o, "callback_max_ms", output_real(1e3 * a->callback_max_s));
    json_object_set_new(o, "frames", json_integer((json_int_t)a->frames));
    json_object_set_new(o, "sample_rate_hz", json_integer(a->sample_rate_hz));
    json_object_set_new(o, "buffer_frames", json_integer(a->buffer_frames));
    json_object_set_new(o, "failure_frame",
                        a->failure_frame >= 0 ? json_integer(a->failure_frame) : json_null());
    json_object_set_new(o, "chimes", json_integer((json_int_t)a->chimes));
    json_object_set_new(o, "first_chime_frame",
                        a->first_chime_frame >= 0 ? json_integer(a->first_chime_frame)
                                                  : json_null());
    return o;
}

/* ---- The H-V inset ---------------------------------------------------------------------- */

/* What the window's inset shows for the scenario flown (fly_def.hv_lookup and hv_poll). */
typedef struct fly_hv {
    const char *hv_path; /* --hv: the same file for every scenario */
    bool off;            /* --no-hv */
    model_aero aero;
    bool coarse;     /* test hook: 10 trapezoidal intervals (the cache's key says so) */
    const char *exe; /* test hook: what computes it (NULL: this autorot's `hv`) */
    hv_source src;   /* the scenario's: read, or computed in the background */
    /* The background (app/view/hv_background.h), made at its first computation. */
    hv_background *bg;
    bool computing;                /* src's diagram is the one computing: the note follows it */
    hv_background_state last;      /* the last computation's end (IDLE: none ended) */
    int started;                   /* computations started over the run */
    long frames;                   /* frames drawn while one computed */
    double gap_max_s, last_poll_s; /* the longest gap between two of those frames (0: none
                                      yet) */
    double wall_s;                 /* the last that ended: its wall time */
    double started_s;              /* when the one in hand started (clock_monotonic_s) */
    char progress[96];
} fly_hv;

/* The cache's definition of the window's diagram of sc. */
static void fly_hv_def(const fly_hv *h, const scenario *sc, hv_cache_def *cd)
{
    hv_cache_def_default(cd);
    cd->scenario_path = sc->path;
    cd->aero = h->aero;
    cd->nice = 10; /* the window's threads first */
    cd->exe = h->exe;
    if (h->coarse) {
        cd->intervals = 10;
        cd->method = OCP_TRAPEZOIDAL;
    }
}

/* The cache has no diagram for sc: compute it in the background (a runner of its own, the
 * diagram in a child process at nice 10: the cockpit's runner, which solves the ghost and
 * finishes each flight, never waits behind it), the inset saying how far it is until
 * fly_hv_poll hands it over. Returns true when it computes. */
static bool fly_hv_compute_in_background(fly_hv *h, const scenario *sc)
{
    char msg[1600];
    if (!h->bg && !(h->bg = hv_background_create(msg, sizeof msg))) {
        fprintf(stderr, "autorot fly: no H-V diagram for the inset: %s\n", msg);
        return false;
    }
    hv_cache_def cd;
    fly_hv_def(h, sc, &cd);
    const int rc = hv_background_start(h->bg, &cd, msg, sizeof msg);
    if (rc < 0) {
        fprintf(stderr, "autorot fly: no H-V diagram for the inset: %s\n", msg);
        snprintf(h->src.note, sizeof h->src.note, "no H-V diagram (it could not be computed)");
        return false;
    }
    if (rc > 0) {
        char dir[HV_CACHE_PATH_MAX] = "";
        hv_cache_dir(&cd, dir, sizeof dir);
        fprintf(stderr,
                "autorot fly: computing the H-V diagram of the inset in the background, once for "
                "this helicopter, weight and density altitude (kept in %s; --no-hv goes "
                "without)\n",
                dir);
        h->started++;
        h->started_s = clock_monotonic_s();
        h->progress[0] = '\0';
        h->last_poll_s = 0.0; /* the gaps are measured from the next frame on */
    }
    snprintf(h->src.note, sizeof h->src.note, "H-V diagram: computing%s%s%s",
             h->progress[0] ? " (" : "", h->progress, h->progress[0] ? ")" : "");
    return true;
}

static void fly_hv_lookup(void *ctx, const scenario *sc, const render_hv_point **points, int *n,
                          const char **note)
{
    fly_hv *h = ctx;
    if (h->hv_path || h->off) return; /* fly_def.hv holds it, for every scenario */
    hv_source_free(&h->src);
    hv_cache_def cd;
    fly_hv_def(h, sc, &cd);
    const hv_source_def d = {
        .cmd = "fly", .scenario_path = sc->path, .aero = h->aero, .cache = &cd};
    hv_source_open(&h->src, &d); /* only a --hv file is bad input, and there is none */
    h->computing = h->src.kind == HV_SOURCE_NONE && hv_source_may_compute() &&
                   fly_hv_compute_in_background(h, sc);
    if (!h->computing && h->bg) hv_background_cancel(h->bg); /* the last scenario's */
    *points = h->src.boundary;
    *n = h->src.n;
    *note = h->src.note[0] ? h->src.note : NULL;
}

static bool fly_hv_poll(void *ctx, const render_hv_point **points, int *n, const char **note)
{
    fly_hv *h = ctx;
    if (!h->bg) return false;
    hv_background_report *r = malloc(sizeof *r);
    if (!r) return false;
    hv_background_poll(h->bg, r);
    bool finished = false;
    if (r->state == HV_BACKGROUND_COMPUTING) {
        const double now = clock_monotonic_s();
        if (h->last_poll_s > 0.0) h->gap_max_s = fmax(h->gap_max_s, now - h->last_poll_s);
        h->last_poll_s = now;
        h->frames++;
        if (h->computing && strcmp(r->progress, h->progress) != 0) {
            snprintf(h->progress, sizeof h->progress, "%s", r->progress);
            snprintf(h->src.note, sizeof h->src.note, "H-V diagram: computing (%s)", h->progress);
        }
    } else if (r->finished) {
        h->last = r->state;
        h->wall_s = r->wall_s;
        if (r->state == HV_BACKGROUND_DONE && h->computing) {
            hv_source_free(&h->src);
            h->src.kind = HV_SOURCE_COMPUTED;
            h->src.boundary = r->entry.boundary; /* ours now */
            h->src.n = r->entry.n;
            h->src.compute_s = r->entry.compute_s;
            snprintf(h->src.path, sizeof h->src.path, "%s", r->entry.path);
            h->src.note[0] = '\0';
            memset(&r->entry, 0, sizeof r->entry);
            fprintf(stderr,
                    "autorot fly: the H-V diagram took %.1f s in the background (%ld frames "
                    "meanwhile); kept as %s\n",
                    h->src.compute_s, h->frames, h->src.path);
            finished = true;
        } else if (r->state == HV_BACKGROUND_FAILED && h->computing) {
            fprintf(stderr, "autorot fly: no H-V diagram for the inset: %s\n", r->msg);
            snprintf(h->src.note, sizeof h->src.note, "no H-V diagram (it could not be computed)");
            finished = true;
        }
        if (r->state != HV_BACKGROUND_CANCELLED) h->computing = false;
        hv_cache_entry_free(&r->entry); /* another scenario's, when not taken above */
    }
    free(r);
    *points = h->src.boundary;
    *n = h->src.n;
    *note = h->src.note[0] ? h->src.note : NULL;
    return finished;
}

/* The run is over: a computation still going is stopped (its child and temporary gone). */
static void fly_hv_end(fly_hv *h)
{
    if (!h->bg) return;
    hv_background_report r;
    hv_background_poll(h->bg, &r);
    if (r.state == HV_BACKGROUND_COMPUTING) {
        h->last = HV_BACKGROUND_CANCELLED;
        h->wall_s = clock_monotonic_s() - h->started_s;
        fprintf(stderr, "autorot fly: the H-V diagram's computation was cancelled at quit%s%s%s\n",
                r.progress[0] ? " (at " : "", r.progress, r.progress[0] ? ")" : "");
    } else if (r.finished) {
        h->last = r.state;
        hv_cache_entry_free(&r.entry);
    }
    hv_background_destroy(h->bg);
    h->bg = NULL;
}

/* The summary's "hv_background": null when the window computed nothing. */
static json_t *fly_hv_summary(const fly_hv *h)
{
    if (!h->started) return json_null();
    json_t *o = json_object();
    json_object_set_new(o, "computations", json_integer(h->started));
    json_object_set_new(o, "state", json_string(hv_background_state_name(h->last)));
    json_object_set_new(o, "frames", json_integer(h->frames));
    json_object_set_new(o, "frame_gap_max_ms", output_real(1e3 * h->gap_max_s));
    json_object_set_new(o, "wall_s", output_real(h->wall_s));
    json_object_set_new(o, "progress", json_string(h->progress)); /* the inset's last */
    return o;
}

static json_t *fly_summary(const fly_result *r, const char *logbook_file, const char *trainee,
                           const fly_hv *hv)
{
    json_t *o = r->last_flight ? json_deep_copy(r->last_flight) : json_object();
    if (!json_object_get(o, "scenario") && r->scenario[0]) /* none flown yet: the one shown */
        json_object_set_new(o, "scenario", json_string(r->scenario));
    json_object_set_new(o, "flights", json_integer(r->flights));
    json_object_set_new(o, "frames", json_integer(r->frames));
    json_object_set_new(o, "frame_time_p50_ms", output_real(r->frame_ms_p50));
    json_object_set_new(o, "frame_time_p99_ms", output_real(r->frame_ms_p99));
    json_object_set_new(o, "frame_time_max_ms", output_real(r->frame_ms_max));
    json_object_set_new(o, "solving_frames", json_integer(r->solving_frames));
    json_object_set_new(o, "solving_frame_time_p50_ms", output_real(r->solving_frame_ms_p50));
    json_object_set_new(o, "solving_frame_time_p99_ms", output_real(r->solving_frame_ms_p99));
    json_object_set_new(o, "solving_poll_gap_max_ms", output_real(r->solving_poll_gap_ms_max));
    json_object_set_new(o, "physics_lag_p99_ms", output_real(r->lag_ms_p99));
    json_object_set_new(o, "physics_lag_max_ms", output_real(r->lag_ms_max));
    json_object_set_new(o, "slowed_s", output_real(r->slowed_s));
    json_object_set_new(o, "sim_speed_min", output_real(r->sim_speed_min));
    json_object_set_new(o, "input_latency_p99_ms", output_real(r->input_latency_ms_p99));
    json_object_set_new(o, "flight_time_s", output_real(r->flight_s));
    json_object_set_new(o, "flight_wall_s", output_real(r->flight_wall_s));
    json_t *n = json_object();
    json_object_set_new(n, "move_to_take_over", json_integer(r->notice_move));
    json_object_set_new(n, "bring_to_pick_up", json_integer(r->notice_pickup));
    json_object_set_new(n, "unplugged", json_integer(r->notice_unplugged));
    json_object_set_new(n, "paused", json_integer(r->notice_paused));
    json_object_set_new(n, "slow_motion", json_integer(r->notice_slow));
    json_object_set_new(n, "sound", json_integer(r->notice_sound));
    json_object_set_new(n, "callouts", json_integer(r->callout_frames));
    json_object_set_new(o, "notice_frames", n);
    json_object_set_new(o, "callouts_called", json_integer(r->callouts));
    json_object_set_new(o, "callout_chimes", json_integer(r->callout_cues));
    json_object_set_new(o, "input_device", json_string(r->device));
    json_t *fb = json_null();
    if (r->input_asked[0]) { /* --input's device missing at the start: the keyboard flew */
        fb = json_object();
        json_object_set_new(fb, "asked", json_string(r->input_asked));
        json_object_set_new(fb, "used", json_string("keyboard"));
        json_object_set_new(fb, "reason", json_string(r->input_fallback_reason));
    }
    json_object_set_new(o, "input_fallback", fb);
    json_object_set_new(o, "audio", audio_summary(&r->audio));
    json_object_set_new(o, "recording", r->recording[0] ? json_string(r->recording) : json_null());
    json_object_set_new(o, "logbook", json_string(logbook_file));
    json_object_set_new(o, "trainee", json_string(trainee));
    if (r->calibrated) json_object_set_new(o, "calibration", json_string(r->calibration_path));
    json_object_set_new(o, "last_screen", json_string(r->quit_screen));
    hv_source_summary_add(&hv->src, o); /* the last scenario's inset */
    json_object_set_new(o, "hv_background", fly_hv_summary(hv));
    json_object_set_new(o, "wall_time_s", output_real(r->wall_s));
    return o;
}

/* The scenarios N flies in turn: every scenario found by name when the first was given by name
 * (or not at all), else the *.json files beside it. A new array of paths (free each and it). */
static int fly_scenario_list(const char *first, cli_find_origin origin, char ***out, int *n)
{
    *out = NULL;
    *n = 0;
    if (origin == CLI_FIND_PATH) {
        char dir[CLI_FIND_PATH_MAX];
        const char *slash = strrchr(first, '/');
        snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - first) : 1, slash ? first : ".");
        return cli_find_dir_files(dir, out, n);
    }
    cli_find_roots *r = malloc(sizeof *r);
    cli_find_entry *e = NULL;
    int ne = 0;
    if (!r) return -1;
    cli_find_roots_process(r);
    const int rc = cli_find_list(r, CLI_FIND_SCENARIO, false, &e, &ne);
    free(r);
    if (rc) return -1;
    /* N keeps to the first's own folder (scenarios/ or scenarios/r22/, in every root): one
     * helicopter's set. */
    const char *first_name = NULL;
    for (int i = 0; i < ne && !first_name; i++)
        if (!strcmp(e[i].path, first)) first_name = e[i].name;
    const char *fs = first_name ? strrchr(first_name, '/') : NULL;
    const size_t prefix = fs ? (size_t)(fs - first_name) + 1 : 0; /* "r22/", or "" */
    *out = calloc((size_t)ne + 1, sizeof **out);
    for (int i = 0; *out && i < ne; i++) {
        const char *es = strrchr(e[i].name, '/');
        const size_t ep = es ? (size_t)(es - e[i].name) + 1 : 0;
        const bool same = !first_name || (ep == prefix && !strncmp(e[i].name, first_name, prefix));
        if (same && ((*out)[*n] = strdup(e[i].path))) (*n)++;
    }
    free(e);
    return *out ? 0 : -1;
}

/* The syllabus N flies in turn: the lessons of L's helicopter in lesson_list's order (the
 * files, L's among them; N after the last flies the first, as lesson_list_next). A syllabus
 * with a bad lesson file elsewhere is said, and N flies L again (the bad one is bad input when
 * `autorot lessons` or its own --lesson reads it). A new array of paths (free each and it). */
static int fly_lesson_list(const lesson *L, char ***out, int *n)
{
    lesson_entry *e = NULL;
    int ne = 0;
    file_error err;
    *n = 0;
    if (lesson_list(&e, &ne, &err)) {
        char buf[1600];
        fprintf(stderr, "autorot fly: the syllabus: %s; N flies %s again\n",
                file_error_format(&err, buf, sizeof buf), L->name);
        ne = 0;
    }
    const int at = lesson_list_find(e, ne, L->name);
    if (at >= 0) {
        char heli[LESSON_NAME_MAX];
        snprintf(heli, sizeof heli, "%s", e[at].helicopter);
        ne = lesson_list_keep_helicopter(e, ne, heli);
    }
    *out = calloc((size_t)ne + 1, sizeof **out);
    for (int i = 0; *out && i < ne; i++)
        if (((*out)[*n] = strdup(e[i].file))) (*n)++;
    lesson_list_free(e);
    return *out ? 0 : -1;
}

const cli_command cmd_fly_cli = {
    .name = "fly",
    .opts = fly_opts,
    .n_opts = (int)(sizeof fly_opts / sizeof fly_opts[0]),
    .min_pos = 0,
    .max_pos = 1,
    .pos_names = "scenario file or name",
    .usage = "[SCENARIO | --lesson NAME] [--input auto|keyboard|joystick[:N]|gamepad[:N]] "
             "[options]",
    .what = "The trainee's cockpit: flies a power failure in real time in a window, with a\n"
            "joystick, a gamepad or the keyboard, beside the ghost (the optimal landing,\n"
            "re-planned from the helicopter as it flies) and the survivability gauge,\n"
            "to a graded touchdown and an on-screen debrief, whose E*(t) and safe landing\n"
            "come from the flight's own recording re-planned (as `autorot sim --pilot\n"
            "recorded:REC --live-ghost`). Every flight goes into the logbook (autorot\n"
            "logbook: recording, summary, debrief figures). SCENARIO is a file or a name\n"
            "(autorot scenarios lists them; default: default, from any directory). Keys:\n"
            "Enter fly (the briefing), F fail the engine (--failure key), P pause, R fly\n"
            "again, N next scenario, C camera, G ghost, D the debrief's page, M sound, - and\n"
            "= volume, Esc pause or quit, Q quit; the controls' keys (PageUp/PageDown or W/S\n"
            "collective, arrows cyclic, Home centre) are the mapping's, and may not be the\n"
            "window's own. The H-V inset shows the scenario's diagram from the H-V cache,\n"
            "computed in the background the first time. --input joystick or gamepad with no\n"
            "such device flies on the keyboard and says so. --lesson NAME flies a lesson of\n"
            "the syllabus (autorot lessons): its briefing and standards, its callouts on the\n"
            "HUD with a chime, its graded debrief (the grade autorot grade gives the\n"
            "recording), N the next lesson. Without a display it says so:\n"
            "`autorot replay` renders headless. The sound plays through SDL audio (none:\n"
            "silence).\n"
            "example: autorot fly hover-600ft --input joystick",
    .summary = "the trainee's cockpit: fly a power failure in a window, beside the ghost",
    .complete = "@scenario",
};

int cmd_fly(int argc, char **argv)
{
    cli c;
    int status;
    if (cli_start(&c, &cmd_fly_cli, argc, argv, &status)) return status;
    fly_def d;
    fly_def_default(&d);
    /* The scenario, by path or name (from any directory: "default"), or the lesson's. */
    const char *lesson_name = cli_str(&c, "lesson", NULL);
    if (lesson_name && (c.n_pos || cli_has(&c, "failure"))) {
        file_error_set(&c.err, "command line", 0, "--lesson", lesson_name,
                       "--lesson NAME alone: no SCENARIO, no --failure",
                       "a lesson flies its own scenario and failure: give --lesson or a scenario "
                       "(with --failure), not both");
        cli_print_error(&c);
        return 2;
    }
    char scen_path[CLI_FIND_PATH_MAX] = "";
    cli_find_origin scen_origin = CLI_FIND_PATH;
    if (!lesson_name) {
        cli_find_roots *roots = malloc(sizeof *roots);
        file_error ferr;
        if (!roots) {
            fprintf(stderr, "autorot fly: out of memory\n");
            return 1;
        }
        cli_find_roots_process(roots);
        const int frc = cli_find(roots, CLI_FIND_SCENARIO, c.n_pos ? c.pos[0] : "default",
                                 scen_path, sizeof scen_path, &scen_origin, &ferr);
        free(roots);
        if (frc) {
            cli_report("fly", &ferr);
            return 2;
        }
    }
    d.scenario_path = scen_path;
    int aero, camera = -1, clock_kind;
    long long max_frames, seed = -1;
    double volume;
    const char *script_path = NULL;
    static const char *const cameras[] = {"side", "chase", "cockpit", NULL};
    static const char *const clocks[] = {"real", "steps", NULL};
    if (cli_choice(&c, "aero", model_aero_names(), 0, &aero) ||
        cli_size(&c, "size", 160, 7680, 1280, 720, &d.width, &d.height) ||
        (cli_has(&c, "camera") && cli_choice(&c, "camera", cameras, 0, &camera)) ||
        cli_choice(&c, "clock", clocks, 0, &clock_kind) ||
        cli_whole(&c, "max-frames", 1, 1000000000, "frames", 0, &max_frames) ||
        cli_number(&c, "volume", 0, 100, "%", 100, &volume) ||
        cli_whole(&c, "seed", 0, 9007199254740992LL, "", -1, &seed) ||
        parse_input(&c, &d.input, &d.input_index, &script_path) ||
        parse_failure(&c, &d.failure, &d.failure_min_s, &d.failure_max_s)) {
        cli_print_error(&c);
        return 2;
    }
    d.aero = (model_aero)aero;
    d.camera = camera;
    d.clock = (fly_clock)clock_kind;
    d.max_frames = (long)max_frames;
    d.ghost = !cli_has(&c, "no-ghost");
    d.live_ghost = !cli_has(&c, "no-live-ghost");
    d.hud = !cli_has(&c, "no-hud");
    d.briefing = !cli_has(&c, "no-briefing");
    d.rate_limits = !cli_has(&c, "no-rate-limits");
    d.fullscreen = cli_has(&c, "fullscreen");
    d.mute = cli_has(&c, "mute");
    d.volume = volume / 100.0;
    d.calibrate = cli_has(&c, "calibrate");
    d.hv_path = cli_str(&c, "hv", NULL);
    d.record_path = cli_str(&c, "record", NULL);
    d.screenshot_path = cli_str(&c, "screenshot", NULL);
    if (d.hv_path && cli_has(&c, "no-hv")) {
        file_error_set(&c.err, "command line", 0, "--no-hv", NULL, "--hv FILE or --no-hv",
                       "--hv and --no-hv: choose one");
        cli_print_error(&c);
        return 2;
    }
    if (d.screenshot_path) {
        const size_t n = strlen(d.screenshot_path);
        if (n < 5 || strcmp(d.screenshot_path + n - 4, ".png") != 0) {
            file_error_set(&c.err, "command line", 0, "--screenshot", d.screenshot_path,
                           "a FILE.png", "the screenshot is a PNG: its name must end in .png");
            cli_print_error(&c);
            return 2;
        }
    }
    if (d.record_path && !strcmp(d.record_path, d.scenario_path)) {
        file_error_set(&c.err, "command line", 0, "--record", d.record_path,
                       "a file other than the scenario", "would overwrite the scenario file");
        cli_print_error(&c);
        return 2;
    }
    d.seed = seed >= 0 ? (uint64_t)seed : (uint64_t)time(NULL);
    /* The tests' hooks: frames that take long (the slow-down), a solve that takes long (the
     * window answering meanwhile), the in-flight gauge asynchronous under --clock steps (the
     * real window's gauge beside a flight that is the same on any machine). */
    const char *slow = getenv("AUTOROT_FLY_TEST_SLOW_FRAME_MS");
    d.slow_frame_s = slow ? fmax(atof(slow), 0.0) / 1e3 : 0.0;
    const char *slow_solve = getenv("AUTOROT_FLY_TEST_SLOW_SOLVE_S");
    d.slow_solve_s = slow_solve ? fmax(atof(slow_solve), 0.0) : 0.0;
    d.async_gauge = getenv("AUTOROT_FLY_TEST_ASYNC_GAUGE") != NULL;
    /* An input script's virtual device beside a device --input chose (`--input joystick` with
     * the script's joystick plugged in, or none: the fallback to the keyboard). */
    const char *test_script = getenv("AUTOROT_FLY_TEST_INPUT_SCRIPT");
    if (!script_path && test_script && test_script[0]) script_path = test_script;
    /* And the background H-V diagram's: a coarse one (quick, and its own cache entry), computed
     * by a stand-in (AUTOROT_FLY_TEST_HV_EXE: the sanitizer build's tests, whose instrumented
     * child takes 45 s), and the run ended once it is done (the first fly computes, the second
     * reads). */
    d.quit_after_hv = getenv("AUTOROT_FLY_TEST_QUIT_AFTER_HV") != NULL;

    /* Files: the scenario (parsed here once: the window flies it) or the lesson and its
     * scenario, the mapping, the script, the logbook. */
    scenario *sc = NULL;
    lesson *L = NULL;
    if (lesson_name) {
        file_error ferr;
        L = malloc(sizeof *L);
        sc = malloc(sizeof *sc);
        if (!L || !sc) {
            fprintf(stderr, "autorot fly: out of memory\n");
            free(L);
            free(sc);
            return 1;
        }
        if (lesson_open(lesson_name, L, sc, &ferr)) { /* file, line, field, allowed values */
            cli_report("fly", &ferr);
            free(L);
            free(sc);
            return 2;
        }
        d.lesson = L;
        d.scenario_path = sc->path;
    } else if (app_load_scenario("fly", d.scenario_path, &sc)) {
        return 2;
    }
    d.scenario = sc;
    if (d.failure == FLY_FAILURE_RANDOM && d.failure_max_s >= sc->time_limit_s) {
        char v[64], allowed[96];
        snprintf(v, sizeof v, "%g", d.failure_max_s);
        snprintf(allowed, sizeof allowed, "below the scenario's time limit, %g s",
                 sc->time_limit_s);
        file_error_set(&c.err, "command line", 0, "--failure", cli_str(&c, "failure", v), allowed,
                       "the random window must end before the run's time limit");
        cli_print_error(&c);
        free(sc);
        return 2;
    }
    if (d.record_path && L && !strcmp(d.record_path, L->path)) {
        file_error_set(&c.err, "command line", 0, "--record", d.record_path,
                       "a file other than the lesson", "would overwrite the lesson file");
        cli_print_error(&c);
        free(sc);
        free(L);
        return 2;
    }
    /* The files it reads and writes (cli_files.h), the outputs before the flight that writes
     * them: --record is copied after each flight, --screenshot on exit. */
    static const char *const png[] = {".png", NULL};
    const char *mapping_given = cli_str(&c, "mapping", NULL);
    cli_files *files = calloc(1, sizeof *files);
    const int bad_file =
        !files || (L && cli_files_input(&c, files, "--lesson", L->path)) ||
        cli_files_scenario(&c, files, sc) ||
        (d.hv_path && cli_files_input(&c, files, "--hv", d.hv_path)) ||
        (script_path && cli_files_input(&c, files, "--input", script_path)) ||
        (mapping_given && !d.calibrate && cli_files_input(&c, files, "--mapping", mapping_given)) ||
        (d.record_path && cli_files_output(&c, files, "--record", d.record_path, NULL)) ||
        (d.screenshot_path && cli_files_output(&c, files, "--screenshot", d.screenshot_path, png));
    free(files);
    if (bad_file) {
        cli_print_error(&c);
        free(sc);
        free(L);
        return 2;
    }
    /* The H-V inset: --hv's file read now rather than at the window (one yet to be written is
     * left out, with a note), --no-hv none, else each scenario's from the cache (fly_hv_lookup,
     * when the window loads it). */
    fly_hv hv = {.hv_path = d.hv_path,
                 .off = cli_has(&c, "no-hv"),
                 .aero = d.aero,
                 .coarse = getenv("AUTOROT_FLY_TEST_HV_COARSE") != NULL,
                 .exe = getenv("AUTOROT_FLY_TEST_HV_EXE")};
    fly_logbook *flb = NULL; /* open from below: closed on every way out */
    d.hv_inset = true;
    if (d.hv_path || hv.off) {
        const hv_source_def hd = {
            .cmd = "fly", .hv_path = d.hv_path, .off = hv.off, .scenario_path = d.scenario_path};
        if (hv_source_open(&hv.src, &hd)) {
            free(sc);
            free(L);
            return 2;
        }
        d.hv_inset = hv.src.kind != HV_SOURCE_OFF;
        d.hv = hv.src.boundary;
        d.hv_n = hv.src.n;
    }
    d.hv_lookup = fly_hv_lookup;
    d.hv_poll = fly_hv_poll;
    d.hv_lookup_ctx = &hv;
    int rc = 1;
    input_mapping mapping;
    char mapping_out[1024];
    char **next = NULL;
    int n_next = 0;
    input_script script = {0};
    if (load_mapping(&c, &mapping, mapping_out, sizeof mapping_out)) {
        rc = 2;
        goto done;
    }
    d.mapping = &mapping;
    d.mapping_out = mapping_out;
    if (L ? fly_lesson_list(L, &next, &n_next)
          : fly_scenario_list(d.scenario_path, scen_origin, &next, &n_next)) {
        fprintf(stderr, "autorot fly: out of memory\n");
        goto done;
    }
    d.scenarios = (const char *const *)next;
    d.n_scenarios = n_next;
    if (script_path) {
        file_error ferr;
        if (input_script_load(script_path, &script, &ferr)) {
            cli_report("fly", &ferr);
            rc = 2;
            goto done;
        }
        d.script = &script;
        if (d.input == INPUT_CHOICE_AUTO && script.device == INPUT_SCRIPT_NONE)
            d.input = INPUT_CHOICE_KEYBOARD;
    }
    /* The logbook: opened (checked, migrated, its interrupted flights marked) before the
     * window, so that a bad or unwritable one refuses the flight rather than losing it. A
     * --logbook or --trainee it refuses is bad input; the default's place failing is the
     * machine's. */
    char msg[1700];
    const char *logbook_given = cli_str(&c, "logbook", NULL);
    const char *trainee = cli_str(&c, "trainee", NULL);
    int lb_status;
    flb = fly_logbook_open(logbook_given, trainee, msg, sizeof msg, &lb_status);
    if (!flb) {
        if (lb_status == 2 && (logbook_given || trainee)) {
            const bool name = trainee && strstr(msg, "trainee's name");
            file_error_set(&c.err, "command line", 0, name ? "--trainee" : "--logbook",
                           name ? trainee : logbook_given,
                           name ? "1 to 100 printable bytes" : "an autorot logbook FILE", "%s",
                           msg);
            cli_print_error(&c);
        } else {
            fprintf(stderr, "autorot fly: %s\n", msg);
        }
        rc = lb_status == 2 ? 2 : 1;
        goto done;
    }
    if (fly_logbook_recovered(flb))
        fprintf(stderr,
                "autorot fly: %d interrupted flight(s) found in the logbook (autorot "
                "logbook list)\n",
                fly_logbook_recovered(flb));
    fprintf(stderr, "autorot fly: logbook %s, trainee %s\n", fly_logbook_path(flb),
            fly_logbook_trainee(flb));
    d.logbook = flb;
    if ((d.failure == FLY_FAILURE_RANDOM || (L && L->failure.kind == LESSON_FAILURE_RANDOM)) &&
        !cli_has(&c, "seed"))
        fprintf(stderr, "autorot fly: random failure seed %llu (--seed to fly it again)\n",
                (unsigned long long)d.seed);

#if defined(__SANITIZE_ADDRESS__)
    /* The sanitizer build only: SDL unloads the GL driver at exit, and LeakSanitizer then
     * cannot name (nor tests/lsan.supp suppress) the driver's own unreleased allocations; keep
     * Mesa's GLX driver mapped, as test_render_sdl does. */
    static const char *const gl_drivers[] = {"libGLX_mesa.so.0",
                                             "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so"};
    for (int i = 0; i < 2; i++) (void)dlopen(gl_drivers[i], RTLD_NOW | RTLD_NODELETE);
#endif
    /* SDL: joystick events also while the window is not in front (a trainee's stick must work
     * whatever has the focus; under Xvfb nothing has it). */
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER | SDL_INIT_EVENTS) !=
        0) {
        fprintf(stderr,
                "autorot fly: no display (SDL: %s).\nautorot fly: the cockpit needs a display; "
                "`autorot replay` flies a scenario headless and renders it to PNG frames.\n",
                SDL_GetError());
        goto done;
    }
    const char *vd = SDL_GetCurrentVideoDriver();
    if (vd && (!strcmp(vd, "dummy") || !strcmp(vd, "offscreen"))) {
        fprintf(stderr,
                "autorot fly: no display (SDL's video driver is '%s').\nautorot fly: the cockpit "
                "needs a display; `autorot replay` flies a scenario headless and renders it to "
                "PNG frames.\n",
                vd);
        SDL_Quit();
        goto done;
    }
    char db[1024];
    if (config_path("gamecontrollerdb.txt", db, sizeof db) == 0 && access(db, R_OK) == 0 &&
        SDL_GameControllerAddMappingsFromFile(db) < 0)
        fprintf(stderr, "autorot fly: %s: %s\n", db, SDL_GetError());
    if (world_system_init()) {
        fprintf(stderr, "autorot fly: cannot initialise ODE\n");
        SDL_Quit();
        goto done;
    }
    fly_result res;
    rc = fly_run(&d, &res);
    fly_hv_end(&hv); /* a diagram still computing is stopped at quit */
    /* What the window queued for the logbook written before the summary says where. */
    char lb_path[LOGBOOK_PATH_MAX], lb_trainee[LOGBOOK_TEXT_MAX];
    snprintf(lb_path, sizeof lb_path, "%s", fly_logbook_path(flb));
    snprintf(lb_trainee, sizeof lb_trainee, "%s", fly_logbook_trainee(flb));
    const int lb_closed = fly_logbook_close(flb, msg, sizeof msg);
    flb = NULL;
    if (lb_closed) {
        fprintf(stderr, "autorot fly: the logbook: %s\n", msg);
        rc = rc ? rc : 1;
    }
    if (res.frames > 0 || res.last_flight) {
        json_t *o = fly_summary(&res, lb_path, lb_trainee, &hv);
        output_json_stdout(o);
        json_decref(o);
    }
    fly_result_free(&res);
    world_system_close();
    SDL_Quit();
done:
    if (flb) fly_logbook_close(flb, msg, sizeof msg);
    input_script_free(&script);
    for (int i = 0; i < n_next; i++) free(next[i]);
    free(next);
    fly_hv_end(&hv);
    hv_source_free(&hv.src);
    free(sc);
    free(L);
    return rc;
}
