/* bench_fly: the cockpit's real-time loop (app/fly) in a 1280x720 window, flown by a scripted
 * virtual joystick (the flight-test pilot's controls), on the wall clock. Prints the frame time
 * (a frame's work: events, physics, drawing and presenting; not the wait for the next frame)
 * p50 and p99, the physics lag behind the wall clock at p99, the time from a device event to
 * the physics step that flies it, and beside each the ratio to the floor measured in the same
 * run: the same loop drawing an empty frame (clear and present only); the sound's callbacks, late
 * callbacks (underruns) and longest callback (SDL_AUDIODRIVER=disk SDL_DISKAUDIOFILE=/dev/null
 * plays it without a sound card). Budgets on the
 * development machine (docs/performance.md): frame p99 <= 33 ms with llvmpipe, lag p99 <= 5 ms, an
 * event flown by the next physics step after the frame that read it. The scene runs twice: with the
 * live ghost (its planner on its own thread, the window's default) and without it
 * (--no-live-ghost), in --rounds (default 3) of each, alternating, and the frame times pooled
 * over the rounds: the frame time p99 with it is printed against the one without (issue 12's
 * budget: within 10 %), with the live ghost's plans and the gauge's unknown time. Each run starts
 * on the solving screen while the ghost is solved in the background: its frame times are printed
 * too (the window answers meanwhile: a frame there is an event poll).
 *
 * --gauge flies instead every shipped scenario (the JSON files of scenarios/, the flight-test
 * pilot's controls on the virtual joystick, to the end of its flight) and the dive of
 * tests/fly/dive-400ft.json (the default scenario on the keyboard) once each on the wall clock, and
 * prints what the in-flight gauge (the live ghost on its own thread) showed: its plans, failed
 * ones, unknown time and age p99, against the budget (unknown at most 0.3 s, age p99 at most 0.3
 * s), and where it was unknown and the landing lost.
 *
 *   bench_fly [--frames N] [--rounds N] [--size WxH] [--no-ghost] [--gauge]
 *
 * Without a display it runs itself again under xvfb-run (Debian package xvfb). */
#define _POSIX_C_SOURCE 200809L
#include <SDL.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/fly/fly.h"
#include "sim/base/series.h"
#include "input/pilots.h"
#include "sim/files/scenario.h"
#include "sim/world/session.h"

typedef struct script_out {
    FILE *f;
    long step;
    const heli_params *p;
} script_out;

/* Every 1/60 s of flight, the flight-test pilot's controls as the linear mapping's axes. */
static void on_row(void *ctx, const telemetry_row *r)
{
    script_out *o = ctx;
    const long k = o->step++;
    const long frame = (long)((double)k * 60.0 / 1000.0);
    if ((long)((double)frame * 1000.0 / 60.0 + 1e-9) != k) return;
    const double c = 2.0 * heli_collective_position(o->p, r->collective_rad) - 1.0;
    const double y = heli_cyclic_position(o->p, r->cyclic_rad);
    fprintf(o->f, "\n  {\"t_s\": %.9f, \"axis\": 2, \"value\": %.6f},",
            (double)frame / 60.0 + 0.001, c);
    fprintf(o->f, "\n  {\"t_s\": %.9f, \"axis\": 1, \"value\": %.6f},",
            (double)frame / 60.0 + 0.001, y);
}

/* The flight-test pilot's controls for sc as a joystick script; *end_s: its flight's end. */
static int write_script(const scenario *sc, const char *path, double *end_s)
{
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    pilot pl;
    char msg[512];
    if (pilot_flight_test_create(&pl, &sc->flight_test, &m, msg, sizeof msg)) return -1;
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    fprintf(f, "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
               " \"device\": {\"kind\": \"joystick\", \"axes\": 4, \"buttons\": 4},\n"
               " \"events\": [\n  {\"t_s\": 0, \"axis\": 2, \"value\": -1},"
               "\n  {\"t_s\": 0, \"axis\": 1, \"value\": -1},");
    script_out o = {.f = f, .p = &sc->heli};
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.pilot = &pl;
    d.telemetry_every = 1;
    d.on_row = on_row;
    d.row_ctx = &o;
    session *s = session_create(&d, msg, sizeof msg);
    if (s) session_run(s);
    if (s && end_s) *end_s = session_get_summary(s)->end_time_s;
    session_destroy(s);
    pilot_destroy(&pl);
    fprintf(f, "\n  {\"t_s\": 3600, \"axis\": 1, \"value\": 0}]}\n");
    fclose(f);
    return s ? 0 : -1;
}

static int run(const fly_def *base, bool empty, long frames, fly_result *r)
{
    fly_def d = *base;
    d.empty_scene = empty;
    d.max_frames = frames;
    d.ghost = base->ghost && !empty;
    return fly_run(&d, r);
}

/* What the in-flight gauge showed (the flight summary's "gauge"). */
static void print_gauge(const char *what, const fly_result *r)
{
    const json_t *g = json_object_get(r->last_flight, "gauge");
    const double unknown = json_number_value(json_object_get(g, "live_ghost_unknown_s"));
    const double age99 = json_number_value(json_object_get(g, "live_ghost_age_p99_s"));

    printf("  %-34s %4lld plans (%3lld failed), gauge unknown %5.2f s in %lld spans, age p99 "
           "%.3f s   budget 0.3 s: %s\n",
           what, (long long)json_integer_value(json_object_get(g, "live_ghost_plans")),
           (long long)json_integer_value(json_object_get(g, "live_ghost_plans_failed")), unknown,
           (long long)json_integer_value(json_object_get(g, "live_ghost_unknown_spans")), age99,
           unknown <= 0.3 && age99 <= 0.3 ? "met" : "MISSED");
    /* Where it was unknown (s after the failure), and where the landing was lost. */
    const json_t *spans = json_object_get(g, "live_ghost_unknown_spans_s");
    if (json_array_size(spans)) {
        printf("    unknown from");
        for (size_t i = 0; i < json_array_size(spans); i++) {
            const json_t *sp = json_array_get(spans, i);
            printf("%s %.2f to %.2f s", i ? "," : "", json_number_value(json_array_get(sp, 0)),
                   json_number_value(json_array_get(sp, 1)));
        }
        const json_t *lost = json_object_get(g, "safe_landing_lost");
        if (json_is_object(lost))
            printf("; the landing lost at %.2f s",
                   json_number_value(json_object_get(lost, "time_since_failure_s")));
        printf("\n");
    }
}

static int cmp_path(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* --gauge: every shipped scenario with the flight-test pilot's controls, and the dive. */
static int gauge_sweep(fly_def *d, const char *dir, const input_mapping *map)
{
    char *paths[64];
    int n = 0;
    DIR *dd = opendir("scenarios");
    for (struct dirent *e; dd && n < 64 && (e = readdir(dd));) {
        const size_t k = strlen(e->d_name);
        if (k > 5 && !strcmp(e->d_name + k - 5, ".json")) {
            char p[600];
            snprintf(p, sizeof p, "scenarios/%s", e->d_name);
            paths[n++] = strdup(p);
        }
    }
    if (dd) closedir(dd);
    qsort(paths, (size_t)n, sizeof *paths, cmp_path);
    printf("bench_fly --gauge: the in-flight gauge on the wall clock, %dx%d\n", d->width,
           d->height);
    int rc = 0;
    for (int i = 0; i <= n && !rc; i++) {
        const bool dive = i == n;
        const char *path = dive ? "scenarios/default.json" : paths[i];
        scenario sc;
        file_error fe;
        if (scenario_load(path, &sc, &fe)) {
            fprintf(stderr, "bench_fly: %s: %s\n", path, fe.message);
            rc = 1;
            break;
        }
        char script_path[300];
        double end_s = 0.0;
        input_script script = {0};
        snprintf(script_path, sizeof script_path, "%s/gauge-script.json", dir);
        if (dive) {
            snprintf(script_path, sizeof script_path, "tests/fly/dive-400ft.json");
            end_s = 8.0;
        } else if (write_script(&sc, script_path, &end_s)) {
            rc = 1;
            break;
        }
        if (input_script_load(script_path, &script, &fe)) {
            fprintf(stderr, "bench_fly: %s: %s\n", script_path, fe.message);
            rc = 1;
            break;
        }
        fly_def g = *d;
        g.scenario = &sc;
        g.scenario_path = path;
        g.script = &script;
        g.mapping = map;
        g.input = dive ? INPUT_CHOICE_KEYBOARD : INPUT_CHOICE_JOYSTICK;
        g.live_ghost = true;
        g.max_frames = (long)(60.0 * (end_s + 1.0)); /* the flight's end; its debrief cancelled */
        fly_result r;
        rc = fly_run(&g, &r);
        if (!rc) print_gauge(dive ? "the dive (tests/fly/dive-400ft.json)" : path, &r);
        fly_result_free(&r);
        input_script_free(&script);
    }
    for (int i = 0; i < n; i++) free(paths[i]);
    return rc;
}

int main(int argc, char **argv)
{
    long frames = 1200;
    int w = 1280, h = 720, rounds = 3;
    bool ghost = true, gauge = false;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = atol(argv[++i]);
        else if (!strcmp(argv[i], "--rounds") && i + 1 < argc)
            rounds = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--size") && i + 1 < argc &&
                 sscanf(argv[++i], "%dx%d", &w, &h) == 2)
            ;
        else if (!strcmp(argv[i], "--no-ghost"))
            ghost = false;
        else if (!strcmp(argv[i], "--gauge"))
            gauge = true;
        else
            rounds = 0; /* the usage below */
        if (rounds < 1 || rounds > 20 || frames < 60) {
            fprintf(stderr, "usage: bench_fly [--frames N] [--rounds N] [--size WxH] [--no-ghost] "
                            "[--gauge]\n");
            return 2;
        }
    }
    if (!getenv("DISPLAY") && !getenv("WAYLAND_DISPLAY") && !getenv("BENCH_FLY_XVFB")) {
        /* No display: again under Xvfb. */
        setenv("BENCH_FLY_XVFB", "1", 1);
        char size[64];
        snprintf(size, sizeof size, "-screen 0 %dx%dx24", w, h);
        char **args = calloc((size_t)argc + 5, sizeof *args);
        args[0] = "xvfb-run";
        args[1] = "-a";
        args[2] = "-s";
        args[3] = size;
        for (int i = 0; i < argc; i++) args[4 + i] = argv[i];
        execvp("xvfb-run", args);
        fprintf(stderr, "bench_fly: no display, and xvfb-run cannot be run (Debian: xvfb)\n");
        return 1;
    }
    scenario sc;
    file_error fe;
    if (scenario_load("scenarios/default.json", &sc, &fe)) {
        fprintf(stderr, "bench_fly: run it from the repository root: %s\n", fe.message);
        return 1;
    }
    char dir[] = "/tmp/autorot-bench-fly-XXXXXX";
    if (!mkdtemp(dir)) return 1;
    char script_path[128], mapping_path[128];
    snprintf(script_path, sizeof script_path, "%s/script.json", dir);
    snprintf(mapping_path, sizeof mapping_path, "%s/linear.json", dir);
    FILE *mf = fopen(mapping_path, "w");
    if (!mf) return 1;
    fprintf(mf,
            "{\"format\": \"autorot-input-mapping\", \"format_version\": 1, \"joystick\": {\n"
            " \"collective\": {\"mode\": \"position\", \"axis\": 2, \"invert\": false,\n"
            "   \"idle_dead_zone_fraction\": 0, \"curve_exponent\": 1},\n"
            " \"cyclic\": {\"mode\": \"position\", \"axis\": 1, \"centre_dead_zone_fraction\": 0,\n"
            "   \"curve_exponent\": 1, \"centre_is_trim\": false}}}\n");
    fclose(mf);
    input_mapping map;
    input_script script;
    if (world_system_init() || write_script(&sc, script_path, NULL) ||
        input_mapping_load(mapping_path, NULL, &map, &fe) ||
        input_script_load(script_path, &script, &fe)) {
        fprintf(stderr, "bench_fly: cannot set the flight up: %s\n", fe.message);
        return 1;
    }
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER | SDL_INIT_EVENTS)) {
        fprintf(stderr, "bench_fly: SDL: %s\n", SDL_GetError());
        return 1;
    }
    char lb_path[600], lb_msg[1700];
    snprintf(lb_path, sizeof lb_path, "%s/logbook.sqlite", dir);
    int lb_status;
    fly_logbook *flb = fly_logbook_open(lb_path, "bench", lb_msg, sizeof lb_msg, &lb_status);
    if (!flb) {
        fprintf(stderr, "bench_fly: %s\n", lb_msg);
        return 1;
    }
    fly_def d;
    fly_def_default(&d);
    d.scenario = &sc;
    d.scenario_path = "scenarios/default.json";
    d.width = w;
    d.height = h;
    d.ghost = ghost;
    d.briefing = false;
    d.input = INPUT_CHOICE_JOYSTICK;
    d.script = &script;
    d.mapping = &map;
    d.logbook = flb;
    if (gauge) {
        const int grc = gauge_sweep(&d, dir, &map);
        if (fly_logbook_close(flb, lb_msg, sizeof lb_msg))
            fprintf(stderr, "bench_fly: the logbook: %s\n", lb_msg);
        input_script_free(&script);
        SDL_Quit();
        world_system_close();
        char cmd[200];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        return grc || system(cmd) ? 1 : 0;
    }
    fly_result floor_r, scene_r = {0}, plain_r = {0};
    double solving50 = 0.0, solving99 = 0.0;
    long solving_frames = 0;
    /* The floor first (a third of the frames: its spread is small). */
    int rc = run(&d, true, frames / 3 > 60 ? frames / 3 : 60, &floor_r);
    /* Then rounds of the scene with and without the live ghost, in alternating order so that
     * a drift of the machine's speed falls on both; each condition's frames are pooled over the
     * rounds (one run's p99 is its 12th-slowest frame: runs of the same condition differ by
     * 10-25 % here). The figures other than the frame times are the first round's. */
    series with = {0}, without = {0};
    for (int k = 0; k < rounds && !rc; k++) {
        for (int j = 0; j < 2 && !rc; j++) {
            const bool live = (j == 0) == (k % 2 == 0);
            fly_result r;
            input_script_free(&script);
            if (input_script_load(script_path, &script, &fe)) {
                rc = 1;
                break;
            }
            d.live_ghost = live;
            rc = run(&d, false, frames, &r);
            if (rc) break;
            series *ser = live ? &with : &without;
            for (long i = 0; i < r.n_frame_ms; i++) series_push(ser, r.frame_ms[i]);
            printf("  round %d %s the live ghost: frame p50 %.2f ms, p99 %.2f ms; solving screen "
                   "%ld frames, p50 %.2f ms, p99 %.2f ms, poll gap max %.1f ms\n",
                   k + 1, live ? "with" : "without", r.frame_ms_p50, r.frame_ms_p99,
                   r.solving_frames, r.solving_frame_ms_p50, r.solving_frame_ms_p99,
                   r.solving_poll_gap_ms_max);
            solving_frames += r.solving_frames;
            solving50 = fmax(solving50, r.solving_frame_ms_p50);
            solving99 = fmax(solving99, r.solving_frame_ms_p99);
            fly_result *keep = live ? &scene_r : &plain_r;
            if (!keep->frames)
                *keep = r;
            else
                fly_result_free(&r);
        }
    }
    if (fly_logbook_close(flb, lb_msg, sizeof lb_msg))
        fprintf(stderr, "bench_fly: the logbook: %s\n", lb_msg);
    if (rc) {
        fprintf(stderr, "bench_fly: the window loop failed\n");
        return 1;
    }
    const double with50 = series_quantile(&with, 0.5), with99 = series_quantile(&with, 0.99),
                 without50 = series_quantile(&without, 0.5),
                 without99 = series_quantile(&without, 0.99);
    SDL_DisplayMode mode;
    SDL_GetCurrentDisplayMode(0, &mode);
    printf("bench_fly: %dx%d, %d rounds of %ld frames, %s, display %d Hz (%s)\n", w, h, rounds,
           scene_r.frames, ghost ? "ghost" : "no ghost", mode.refresh_rate,
           SDL_GetCurrentVideoDriver());
    printf("  floor (empty frame): frame p50 %.2f ms, p99 %.2f ms\n", floor_r.frame_ms_p50,
           floor_r.frame_ms_p99);
    printf("  frame time p50      %7.2f ms  (%.1fx the floor)\n", with50,
           with50 / floor_r.frame_ms_p50);
    printf("  frame time p99      %7.2f ms  (%.1fx the floor)   budget 33 ms: %s\n", with99,
           with99 / floor_r.frame_ms_p99, with99 <= 33.0 ? "met" : "MISSED");
    printf("  physics lag p99     %7.2f ms  (%.1fx the floor's %.2f ms)   budget 5 ms: %s\n",
           scene_r.lag_ms_p99, scene_r.lag_ms_p99 / fmax(floor_r.lag_ms_p99, 1e-6),
           floor_r.lag_ms_p99, scene_r.lag_ms_p99 <= 5.0 ? "met" : "MISSED");
    printf("  input to physics p99 %6.3f ms  (%.1fx the floor's %.3f ms): the event is flown by "
           "the first step after the frame that read it\n",
           scene_r.input_latency_ms_p99,
           scene_r.input_latency_ms_p99 / fmax(floor_r.input_latency_ms_p99, 1e-6),
           floor_r.input_latency_ms_p99);
    printf("  slowed %.3f s, slowest second %.2fx real time, %s\n", scene_r.slowed_s,
           scene_r.sim_speed_min, scene_r.device);
    const fly_audio_stats *a = &scene_r.audio;
    if (a->have_device)
        printf("  sound (%s): %llu callbacks, %llu late (%.2f %%), longest callback %.3f ms "
               "(a buffer is %.1f ms)\n",
               a->driver, (unsigned long long)a->callbacks, (unsigned long long)a->underruns,
               a->callbacks ? 100.0 * (double)a->underruns / (double)a->callbacks : 0.0,
               1e3 * a->callback_max_s, 1e3 * a->buffer_frames / fmax(a->sample_rate_hz, 1));
    else
        printf("  sound: none (%s)\n", a->no_device);
    printf("  solving screen (the ghost solved behind it): %ld frames over the rounds, the worst "
           "round's p50 %.2f ms, p99 %.2f ms\n",
           solving_frames, solving50, solving99);
    const json_t *lf = json_object_get(scene_r.last_flight, "gauge");
    printf("  live ghost (the first round's flight): %lld plans (%lld failed), %.1f iterations a "
           "plan, gauge unknown %.2f s, gauge age p50 %.3f s, p99 %.3f s   budget 0.3 s: %s\n",
           (long long)json_integer_value(json_object_get(lf, "live_ghost_plans")),
           (long long)json_integer_value(json_object_get(lf, "live_ghost_plans_failed")),
           json_number_value(json_object_get(lf, "live_ghost_iterations_per_plan")),
           json_number_value(json_object_get(lf, "live_ghost_unknown_s")),
           json_number_value(json_object_get(lf, "live_ghost_age_p50_s")),
           json_number_value(json_object_get(lf, "live_ghost_age_p99_s")),
           json_number_value(json_object_get(lf, "live_ghost_age_p99_s")) <= 0.3 ? "met"
                                                                                 : "MISSED");
    printf("  without the live ghost: frame p50 %.2f ms, p99 %.2f ms\n", without50, without99);
    printf("  frame time p99 with the planner %.2f ms = %.2fx without   budget 1.10x: %s\n", with99,
           with99 / without99, with99 <= 1.10 * without99 ? "met" : "MISSED");
    free(with.v);
    free(without.v);
    fly_result_free(&floor_r);
    fly_result_free(&scene_r);
    fly_result_free(&plain_r);
    input_script_free(&script);
    SDL_Quit();
    world_system_close();
    if (getenv("BENCH_FLY_KEEP")) {
        printf("  kept %s\n", dir);
        return 0;
    }
    char cmd[200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) ? 1 : 0;
}
