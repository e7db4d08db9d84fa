/* cockpit.h: the cockpit model, `autorot fly` without SDL: the flight, its screens, its
 * background work and its logbook, driven by commands and time.
 *
 * The screens (cockpit_screen) are rows of one table (cockpit_screens.c), each with its
 * command, update and draw entries:
 *
 *   BRIEFING ----GO----> SOLVING ---(ready)---> FLYING <---P/Esc---> PAUSED
 *      ^                  ^   ^                  |  touchdown
 *      |                  |   |                  v
 *      +------NEXT--------+   +---RETRY------  LANDED --(FLY_LANDED_S)--> DEBRIEF_COMPUTING
 *                                               (verdict)                 (progress) |
 *                                                                                    v
 *   CALIBRATING (--calibrate, first) --> BRIEFING or SOLVING               DEBRIEF (D: page)
 *   QUIT from anywhere (Q, Esc where it is not pause or back, the window closed)
 *
 * RETRY (R) and NEXT (N) end the flight wherever it is and go through SOLVING (NEXT through the
 * next scenario's, or the syllabus's next lesson's, BRIEFING first); SOLVING waits for the
 * background job (the ghost's solve for a new scenario, the live ghost's planner for every flight,
 * the finish of the flight before) with its progress on screen, and Escape quits from it. The job
 * runs while the briefing is read, and the flight's finish (its recording committed, the
 * deterministic re-plan of that recording for the E*(t) history and the safe landing's loss, the
 * debrief figures, the logbook entry) from its touchdown on, behind the verdict; DEBRIEF_COMPUTING
 * shows what is left of it. With --clock steps (tests) a screen that waits for the job waits within
 * its frame: the frames are the same on any machine.
 *
 * A lesson (fly_def.lesson) changes what the screens show, not their table: the BRIEFING its
 * briefing and standards, FLYING its callouts (app/lesson/lesson_callouts.h, fed each telemetry
 * row as it is flown, a warning with the sound_cue port), DEBRIEF a first page with its grade
 * (each standard measured against its tolerance, met or missed, the grade on its scale, at most
 * three tips), made on the finish job from the flight's recording (app/lesson/lesson_fly.h, as
 * `autorot grade --pilot recorded:` makes it) before the re-plan; N the syllabus's next lesson.
 *
 * The shell (app/fly/fly_shell.c, or a test) drives it each frame:
 *     cockpit_handle(c, cmd)  for each command of the frame's events (cockpit_key_command);
 *     cockpit_set_devices(c, &dv)  what the devices are now;
 *     cockpit_advance(c, wall_dt_s, clock_s)  the screen's update: the flight's physics steps;
 *     cockpit_draw(c, &view)  a picture (pixels) or a 3D frame (render_frame) to present.
 * and reaches the SDL side through the ports it gives at create (the devices' reset at a new
 * flight, a new helicopter for the scene, a new mapping after the calibration, the sound).
 * The H-V inset's diagram comes from fly_def's hooks: hv_lookup at each scenario, hv_poll at
 * each cockpit_advance (cmd_fly computes a missing one on a runner of its own).
 * Adding a screen: a value in cockpit_screen and its row in cockpit_screens.c (name, command,
 * update, draw); go to it from another row's entries with cockpit_go.
 *
 * Units SI inside, pilots' units on screen and in the summaries. One thread (the shell's),
 * besides the background job's worker, which touches only its job's own data. Nothing here
 * exits; errors are printed as "autorot fly: ..." (the app's own room) and kept in the exit
 * status (cockpit_exit_status).
 */
#ifndef AUTOROT_APP_COCKPIT_H
#define AUTOROT_APP_COCKPIT_H

#include <stdbool.h>
#include <stddef.h>

#include "app/fly/fly.h"
#include "app/fly/fly_screens.h"
#include "input/control_state.h"
#include "input/device_kinds.h"
#include "input/mapping.h"
#include "render/render.h"
#include "sim/world/session.h"

typedef enum cockpit_screen {
    COCKPIT_BRIEFING = 0,      /* the scenario (or the lesson) before its first flight */
    COCKPIT_SOLVING,           /* the ghost being solved, the next flight made ready */
    COCKPIT_CALIBRATING,       /* --calibrate */
    COCKPIT_FLYING,            /* the flight */
    COCKPIT_PAUSED,            /* the flight, stopped */
    COCKPIT_LANDED,            /* the verdict on the flight's last frame, FLY_LANDED_S */
    COCKPIT_DEBRIEF_COMPUTING, /* the flight's re-plan and figures, with their progress */
    COCKPIT_DEBRIEF,           /* the figures and the words */
    COCKPIT_QUIT,              /* the run is over */
    COCKPIT_SCREENS,
} cockpit_screen;

const char *cockpit_screen_name(cockpit_screen s);

/* What the trainee asks; the shell turns each event into one (cockpit_key_command). */
typedef enum cockpit_command {
    COCKPIT_CMD_NONE = 0,
    COCKPIT_CMD_QUIT,        /* Q, a gamepad's Back, the window closed */
    COCKPIT_CMD_ESCAPE,      /* Esc: pause in flight, back or quit elsewhere */
    COCKPIT_CMD_PAUSE,       /* P, Pause, a gamepad's Start */
    COCKPIT_CMD_GO,          /* Enter: fly (the briefing), confirm (the calibration) */
    COCKPIT_CMD_BACK,        /* Backspace: the calibration's step again */
    COCKPIT_CMD_RETRY,       /* R, a gamepad's Y */
    COCKPIT_CMD_NEXT,        /* N, a gamepad's X */
    COCKPIT_CMD_CAMERA,      /* C */
    COCKPIT_CMD_GHOST,       /* G */
    COCKPIT_CMD_PAGE,        /* D: the debrief's other page */
    COCKPIT_CMD_FAIL,        /* F: the engine failure (key mode and manual scenarios) */
    COCKPIT_CMD_MUTE,        /* M */
    COCKPIT_CMD_VOLUME_DOWN, /* '-' */
    COCKPIT_CMD_VOLUME_UP,   /* '=', '+' */
    COCKPIT_COMMANDS,
} cockpit_command;

/* The window's own keys, as SDL names them, and their commands, ending with {NULL, 0}: the shell
 * resolves the names once, and input_mapping_load refuses a mapping that binds any of them to
 * a control (cockpit_reserved_keys). */
typedef struct cockpit_key {
    const char *name;
    cockpit_command command;
} cockpit_key;
const cockpit_key *cockpit_keys(void);
/* The same names alone, NULL-terminated, for input_mapping_load. */
const char *const *cockpit_reserved_keys(void);

/* What the shell knows of the devices, each frame. */
typedef struct cockpit_devices {
    input_device_state state;
    char name[128];                   /* "joystick 0: ...", "keyboard" */
    bool gamepad;                     /* SDL knows its layout */
    int unplugs;                      /* seen over the run */
    char keys[INPUT_KEY_ACTIONS][32]; /* each action's first key, as SDL names it */
    int axes;                         /* the open joystick's raw axes (calibration) */
    int raw[INPUT_JOYSTICK_AXES];
    char fallback[96]; /* "no joystick found": --input's device missing, the keyboard flies */
} cockpit_devices;

/* The SDL side's services. ctx is the shell's; every entry may be NULL (a test: nothing). */
typedef struct cockpit_ports {
    void *ctx;
    /* A new flight: its controls are at the trim; the device's axes take them over again,
     * through pick-up (input_devices_reset_controls). */
    void (*controls_reset)(void *ctx);
    /* A new scenario: its helicopter for the scene. Returns 0, or -1 with msg. */
    int (*helicopter)(void *ctx, const heli_params *h, char *msg, size_t msg_size);
    /* The calibration wrote m: the devices again with it. Returns 0, or -1 with msg. */
    int (*mapping)(void *ctx, const input_mapping *m, char *msg, size_t msg_size);
    /* The sound (app/fly/fly_audio.h): a flight starts; the newest state each frame (s NULL:
     * none; active: a flight runs on screen); the trainee's keys; its notice to show now. */
    void (*sound_flight)(void *ctx, const heli_params *h, double clock_s);
    void (*sound_update)(void *ctx, const session *s, bool active);
    void (*sound_command)(void *ctx, cockpit_command cmd, double clock_s);
    bool (*sound_notice)(void *ctx, double clock_s, char *text, size_t text_size);
    /* A lesson's warning called out on the HUD (a gate outside, an exceedance held, a late
     * entry, the recovery call): its chime. */
    void (*sound_cue)(void *ctx, double clock_s);
} cockpit_ports;

/* What to present this frame: a picture the size of the window, or the 3D scene and HUD. */
typedef struct cockpit_view {
    bool scene;
    render_frame frame;         /* scene: valid until the next cockpit_advance */
    const fly_picture *picture; /* !scene: the model's pixels (B, G, R, A) */
} cockpit_view;

typedef struct cockpit cockpit;

/* The model for def (fly.h; its scenario, mapping and strings must outlive it) with the shell's
 * ports, results into res (zeroed here). Starts on CALIBRATING, BRIEFING or SOLVING. Returns
 * NULL after printing why (exit status 1; out of memory, no background thread, the logbook). */
cockpit *cockpit_create(const fly_def *def, const cockpit_ports *ports, fly_result *res);
/* Ends the flight (its logbook entry), waits for the background job (cancelled: at most the
 * solve in hand), and frees everything. Returns the run's exit status (cockpit_exit_status,
 * with what the last finish found). */
int cockpit_destroy(cockpit *c);

/* The input controls the devices move and the human pilot flies (the model's). */
input_controls *cockpit_controls(cockpit *c);
void cockpit_set_devices(cockpit *c, const cockpit_devices *d);
/* A device event was played at wall time wall_s (the input latency to the physics step that
 * flies it). */
void cockpit_note_input(cockpit *c, double wall_s);

/* The command for a window key (one of cockpit_keys), or NONE. */
cockpit_command cockpit_key_command(const char *key_name);
void cockpit_handle(cockpit *c, cockpit_command cmd);
/* The window closed: quit, from any screen (the calibration's too). */
void cockpit_close(cockpit *c);
/* One frame: wall_dt_s since the last (--clock steps flies 1/60 s whatever it is), clock_s
 * the window's clock (the script's and the notices'). */
void cockpit_advance(cockpit *c, double wall_dt_s, double clock_s);
/* The screen's picture or frame. Returns 0, or -1 after printing why. */
int cockpit_draw(cockpit *c, cockpit_view *out);

cockpit_screen cockpit_screen_now(const cockpit *c);
/* The background job's progress on the solving screens (0 to 1), or -1 without one. */
double cockpit_progress(const cockpit *c);
/* Physics time waiting in the accumulator, s (the lag behind the wall clock). */
double cockpit_lag_s(const cockpit *c);
/* 0, 1 or 2 so far (fly_run's). */
int cockpit_exit_status(const cockpit *c);
/* The scenario flown now, and where it is in the directory's list (0-based) of how many. */
const scenario *cockpit_scenario(const cockpit *c);
void cockpit_list_position(const cockpit *c, int *index, int *count);

#endif
