/* fly.h: the trainee's cockpit, `autorot fly`: a real-time window flown with a joystick, a
 * gamepad or the keyboard, beside the ghost, to a graded touchdown and an on-screen debrief.
 *
 * Two halves. The cockpit model (app/fly/cockpit.h, no SDL) is the flight and its screens:
 * the briefing, the ghost being solved, the calibration, the flight, the pause, the verdict and
 * the debrief, each a row of a table with its command, update and draw entries, driven by
 * commands and cockpit_advance(dt); what takes time (the ghost's solve, the debrief's re-plan
 * of the flight's recording) runs on its background job (app/run/job.h) behind a screen that
 * shows its progress, so that the window answers at every moment. The shell (fly_shell.c,
 * fly_run below) is SDL's: it pumps the events, hands the devices theirs and turns the rest
 * into commands once, paces the frames, presents what the model draws, plays the sound
 * (app/fly/fly_audio.h) and measures the frames.
 *
 * Physics stays on the scenario's fixed step: each frame adds the wall time since the last (at
 * most FLY_MAX_FRAME_S, so that a stalled machine slows the flight down instead of spiralling)
 * or, with --clock steps, exactly 1/FLY_STEPS_FPS s, to an accumulator that whole steps drain.
 * Pausing stops the accumulator; nothing else can change what the physics computes, so the
 * window's flight and its recording flown headless give the same telemetry hash. With --clock
 * steps a screen waiting for background work waits within its frame, so that a test sees the
 * same frames on any machine.
 *
 * Every flight is kept in the logbook (app/fly/logbook.h: its row written as it starts, its
 * recording streamed and flushed at least every FLY_FLUSH_S, its summary and debrief figures at
 * the end from the flight's finish on the background job, the database writes on the logbook's
 * own thread). The run's figures come back in fly_result for the summary printed on exit. Units SI
 * inside; the HUD and summary speak pilots' units. Nothing here exits the process.
 */
#ifndef AUTOROT_APP_FLY_H
#define AUTOROT_APP_FLY_H

#include <stdbool.h>
#include <stdint.h>

#include <jansson.h>

#include "app/fly/fly_audio.h"
#include "app/fly/logbook.h"
#include "input/device_kinds.h"
#include "input/mapping.h"
#include "input/script.h"
#include "render/render.h"
#include "sim/files/scenario.h"
#include "sim/model/model.h"

#define FLY_MAX_FRAME_S 0.25 /* wall time one frame may add to the flight (Fiedler's clamp) */
#define FLY_STEPS_FPS   60.0 /* --clock steps: frames per second of flight time */
#define FLY_FLUSH_S     0.5  /* the recording reaches the system at least this often */
#define FLY_LANDED_S    2.0  /* the verdict stays on the flying screen this long */

typedef enum fly_clock {
    FLY_CLOCK_REAL = 0, /* the wall clock; frames at the display's rate */
    FLY_CLOCK_STEPS,    /* 1/60 s of flight per frame, no wall clock (tests) */
} fly_clock;

typedef enum fly_failure {
    FLY_FAILURE_SCENARIO = 0, /* as the scenario says (a manual one: the failure key) */
    FLY_FAILURE_KEY,          /* the failure key, an instructor's surprise */
    FLY_FAILURE_RANDOM,       /* at a seeded random time in [min, max] */
} fly_failure;

#define FLY_BRIEFING_MAX 2048

/* The H-V inset's diagram for a scenario (cmd_fly's: --hv's file, or the H-V cache's entry
 * for the scenario, app/view/hv_source.h), asked each time a scenario is loaded: the first
 * and every "next". Sets *points and *n (the caller's, valid until the next call or the end of
 * the run; NULL and 0 for none) and *note (the inset's words when there is none, or NULL). */
typedef void (*fly_hv_lookup_fn)(void *ctx, const scenario *sc, const render_hv_point **points,
                                 int *n, const char **note);
/* Asked each frame (the window's thread, the same ctx): what the background computation of the
 * scenario's diagram has brought (cmd_fly's, app/view/hv_background.h). Sets *points, *n and
 * *note as the lookup does when they change ("H-V diagram: computing (boundary 0/12)", then the
 * diagram); returns true on the frame the computation finished (done or failed). */
typedef bool (*fly_hv_poll_fn)(void *ctx, const render_hv_point **points, int *n,
                               const char **note);

struct lesson; /* app/lesson/lesson.h */

/* Filled by fly_def_default, then changed field by field. */
typedef struct fly_def {
    /* The first scenario, loaded and checked by the caller (the caller's; it must outlive the
     * run), and its file. */
    const scenario *scenario;
    const char *scenario_path;
    /* The scenarios N flies in turn (paths; cmd_fly's, from app/cli/cli_find.h), the first
     * scenario_path's place among them; NULL: scenario_path alone. */
    const char *const *scenarios;
    int n_scenarios;
    model_aero aero;
    int width, height; /* default 1280x720 */
    bool fullscreen;   /* default false */
    bool ghost;        /* the ghost drawn (default true) */
    bool hud;          /* default true */
    bool rate_limits;  /* the ghost with the control rate limits (default true) */
    /* The live ghost (app/view/live_ghost.h, default true): re-planned on the planner's thread as
     * the trainee flies (--clock steps: the deterministic planner, a re-plan every 0.1 s of
     * flight in the loop, so that tests see the same frames), with the survivability gauge on
     * the HUD; and after each flight the debrief's E*(t) and safe landing from the flight's own
     * recording re-planned deterministically (app/view/live_replan.h). */
    bool live_ghost;
    int camera;                /* scenario_camera_kind, or -1 for the scenario's (default) */
    const char *hv_path;       /* --hv, for messages */
    const render_hv_point *hv; /* its boundary (the caller's, loaded before the window) */
    int hv_n;
    bool hv_inset; /* false: no inset (--no-hv, or --hv names a file not written yet; default
                      true) */
    fly_hv_lookup_fn hv_lookup; /* NULL: hv for every scenario */
    fly_hv_poll_fn hv_poll;     /* NULL: nothing computed in the background */
    void *hv_lookup_ctx;        /* both's */
    /* The briefing shown before a scenario's first flight (default true), until Enter. Its
     * text: NULL (default) for the scenario's name, description and the keys; a lesson sets
     * its own (lines separated by '\n'). */
    bool briefing;
    const char *briefing_text;
    /* A lesson (app/lesson/lesson.h: lesson_open's, the caller's; scenario is its scenario with
     * the lesson applied), or NULL (default): a free flight. The briefing shows its briefing
     * and standards (briefing_text is not used); the engine fails as it says (at its time; at a
     * time drawn in its window, the draw seed + 0, + 1, ... for the flights in turn; or on F);
     * the HUD calls out its gates and exceedances as they come, a warning with the sound's cue;
     * the finish grades the flight from its recording as `autorot grade` does (the summary's
     * "lesson"), the debrief's first page; N flies the next lesson: scenarios then lists
     * lesson files (the syllabus, lesson_list's order), scenario_path the lesson's. */
    const struct lesson *lesson;
    input_choice input;
    int input_index;
    const input_script *script;   /* --input script:FILE, or NULL */
    const input_mapping *mapping; /* required */
    bool calibrate;
    const char *mapping_out; /* where --calibrate writes */
    fly_failure failure;
    double failure_min_s, failure_max_s;
    uint64_t seed;
    const char *record_path; /* also copy each flight's recording here */
    fly_logbook *logbook;    /* open (fly_logbook_open), the caller's; required */
    fly_clock clock;
    long max_frames; /* 0: until the trainee quits (default) */
    const char *screenshot_path;
    double slow_frame_s; /* test hook: each frame takes at least this long (0: none) */
    double slow_solve_s; /* test hook: the ghost's solve takes at least this long (0: none) */
    bool async_gauge;    /* test hook: the in-flight gauge's planner on its own thread, as the
                            real clock's, beside a --clock steps flight */
    bool empty_scene;    /* bench_fly's floor: clear and present only, no scene, no HUD */
    bool quit_after_hv;  /* test hook: quit on the frame the background H-V diagram finished */
    bool mute;           /* --mute: start with the sound off (M turns it on) */
    double volume;       /* --volume: the sound's volume, 0 to 1 (default 1) */
} fly_def;

void fly_def_default(fly_def *d);

/* What a run measured, for the summary printed on exit. */
typedef struct fly_result {
    json_t *last_flight; /* the last flight's summary (the `autorot sim` keys and more) */
    int flights;
    long frames;
    double frame_ms_p50, frame_ms_p99, frame_ms_max;
    double *frame_ms; /* every frame's time, ms, in frame order (benches pool runs); owned,
                         freed by fly_result_free */
    long n_frame_ms;
    /* The frames that showed the "solving" screens (the ghost's solve, the debrief's re-plan):
     * how many, their time, and the longest gap between two event polls then (a key pressed
     * then is seen within it). */
    long solving_frames;
    double solving_frame_ms_p50, solving_frame_ms_p99, solving_poll_gap_ms_max;
    double lag_ms_p99, lag_ms_max;
    double slowed_s;                /* flight time lost to frames longer than FLY_MAX_FRAME_S */
    double sim_speed_min;           /* the slowest second, flight time over wall time */
    double input_latency_ms_p99;    /* script events to the physics step that flew them */
    double flight_s, flight_wall_s; /* flight time flown, and the wall time it took (unpaused) */
    /* Frames that showed each notice (what the HUD told the trainee). */
    long notice_move, notice_pickup, notice_unplugged, notice_paused, notice_slow, notice_sound;
    /* A lesson's callouts: the events called (every flight), the warnings cued with a sound,
     * and the frames that showed one. */
    long callouts, callout_cues, callout_frames;
    fly_audio_stats audio; /* the sound's device and figures */
    char device[192];
    /* --input joystick or gamepad found no such device at the start: the keyboard flew (a
     * device plugged in later takes over). asked is what --input chose ("joystick",
     * "gamepad:1"); empty without a fallback. */
    char input_asked[32];
    char input_fallback_reason[160];
    char recording[1100];
    bool calibrated;
    char calibration_path[1024];
    char quit_screen[32]; /* the screen the run ended from ("debrief", "solving", ...) */
    char scenario[SCENARIO_PATH_MAX]; /* the scenario on screen at the end */
    double wall_s;
} fly_result;

/* Runs the window until the trainee quits or max_frames. Returns the exit status: 0; 1 (no
 * display, a device that cannot open, a failed run, an output that could not be written, the
 * debrief's figures among them; printed); or 2 (bad input met in the run, e.g. a scenario of
 * the list that does not load; printed). */
int fly_run(const fly_def *d, fly_result *out);
void fly_result_free(fly_result *r);

#endif
