/* cockpit_internal.h: the cockpit model's record (cockpit.h's opaque type), shared by its
 * three files: cockpit.c (the model: create, commands, advance, the flight), cockpit_screens.c
 * (the screen table) and cockpit_jobs.c (the background work: a flight made ready, a flight
 * finished). Private to app/fly/ (and its white-box tests).
 *
 * Ownership: the model owns the scenario it loaded for "next" (the first is the def's), the
 * ghost's solve (opt), the live ghost of the next or current flight (lg), the flight and its
 * debrief. A background job owns what it was handed (prepare_job, finish_job) from its start
 * until the model collects it (job_done): the model starts at most one job at a time and
 * replaces the scenario and the ghost only while none runs, because a job borrows them.
 */
#ifndef AUTOROT_APP_COCKPIT_INTERNAL_H
#define AUTOROT_APP_COCKPIT_INTERNAL_H

#include "app/fly/cockpit.h"

#include "app/debrief/flare_debrief.h"
#include "app/fly/fly_calibrate.h"
#include "app/fly/logbook.h"
#include "app/lesson/lesson_callouts.h"
#include "app/lesson/lesson_grade.h"
#include "app/run/app_pilot.h"
#include "app/run/job.h"
#include "app/view/flight_view.h"
#include "app/view/live_ghost.h"
#include "app/view/live_replan.h"
#include "input/recording.h"
#include "sim/base/series.h"

#define COCKPIT_MSG_MAX 1600
#define COCKPIT_LINE    FLY_SCREEN_LINE /* a line of text on a picture */

/* A flight's phase: the booleans a flight used to carry, named. */
typedef enum flight_phase {
    FLIGHT_NONE = 0, /* no flight */
    FLIGHT_FLYING,   /* the session runs (or is paused) */
    FLIGHT_ENDED,    /* the session stopped (touchdown, the time limit, an error) or was
                        abandoned: its finish is handed to the background job, the flight stays
                        on screen (and for the debrief) until torn down */
} flight_phase;

/* The debrief of a finished flight, drawn by the finish job: its pages in turn (D), a lesson's
 * grade first, then the time histories and the flare against height. */
#define COCKPIT_DEBRIEF_PAGES 3
typedef struct cockpit_debrief {
    bool ready;                              /* the job ran to its end (not cancelled) */
    fly_picture page[COCKPIT_DEBRIEF_PAGES]; /* owned pixels, the window's size (px NULL: not
                                                drawn) */
    int n_pages;
    char words[600]; /* the safe landing's, for the summary printed */
} cockpit_debrief;

typedef struct cockpit_flight {
    flight_phase phase;
    bool complete; /* ended by the session, not abandoned */
    session *s;
    pilot human, recorder;
    recording_writer rw;
    bool rec_open; /* rw is the flight's (handed to the finish job at the end) */
    flight_view *view;
    telemetry_rows rows; /* for the debrief (handed to the finish job) */
    logbook_entry entry;
    session_status status;
    double flushed_clock_s;
    double landed_s;         /* on the verdict */
    double random_failure_s; /* FLY_FAILURE_RANDOM: world time */
    recording_failure_source failure_source;
    int page; /* the debrief's shown, of db.n_pages */
    cockpit_debrief db;
    /* A lesson's: its monitor fed every telemetry row as it is flown, and the callouts. */
    lesson_monitor *mon;
    lesson_callouts callouts;
} cockpit_flight;

/* The job that makes the next flight ready: the ghost's solve for a new scenario and the live
 * ghost's planner for the flight (one each flight: the last one's is destroyed by its finish). */
typedef struct prepare_job {
    /* in */
    const scenario *sc;
    model_aero aero;
    bool solve, rate_limits; /* the ghost's solve, with the control rate limits */
    bool live;               /* a live ghost for the flight */
    planner_mode mode;
    double slow_s;        /* the test hook: at least this long, cancellable */
    live_ghost *retired;  /* an unused one to destroy first (joins its thread) */
    scenario *retired_sc; /* its scenario, freed after it */
    /* out */
    app_optimal opt;
    live_ghost *lg;
    char lg_msg[256]; /* why there is no live ghost */
} prepare_job;

/* The job that finishes a flight: its recording committed (or left partial), the --record
 * copy, the deterministic re-plan of the recording (the debrief's E*(t) and safe landing), the
 * flare measured, the debrief figures written and drawn for the screen, the logbook entry. */
typedef struct finish_job {
    /* in (the flight's, handed over) */
    const fly_def *d;
    const scenario *sc;
    const lesson *L;        /* the lesson flown (borrowed as sc), or NULL */
    const app_optimal *opt; /* borrowed: the model keeps it until the job is collected */
    fly_logbook *lb;
    logbook_entry entry;
    recording_writer rw;
    bool rec_open, complete, failed; /* failed: the engine failed in the flight */
    telemetry_rows rows;
    session_summary sum;
    live_ghost *retired; /* the flight's live ghost: destroyed first */
    json_t *summary;     /* the flight's keys so far; the job adds the rest */
    int scen_index, scen_count;
    char next_name[LESSON_NAME_MAX]; /* a lesson's: the next lesson's name, for the keys */
    int width, height;               /* the window's, for the debrief's pages */
    /* out */
    int rc; /* 0, or 1: an output could not be written */
    char msg[4][COCKPIT_MSG_MAX];
    int n_msg;
    bool cancelled;
    cockpit_debrief db;
} finish_job;

typedef enum cockpit_job_kind {
    COCKPIT_JOB_NONE = 0,
    COCKPIT_JOB_PREPARE,
    COCKPIT_JOB_FINISH,
} cockpit_job_kind;

struct cockpit {
    const fly_def *d;
    cockpit_ports ports;
    fly_result *res;
    int rc;
    cockpit_screen screen, paused_from;
    /* Background work: at most one job at a time. */
    job_runner *runner;
    job *job;
    cockpit_job_kind job_kind;
    prepare_job *pj;
    finish_job *fj;
    input_controls *ic;
    input_mapping mapping;
    cockpit_devices dev;
    /* The scenarios of the directory ("next"), and the one flown. */
    char **scen;
    int n_scen, cur;
    scenario *own_sc;     /* loaded for "next" (NULL: the def's) */
    scenario *retired_sc; /* the last one, while an unused live ghost still points to it */
    /* The lesson flown (the def's, or own_L loaded for "next"; NULL: free flights) and how many
     * of its random failure times were drawn. */
    const lesson *L;
    lesson *own_L;
    unsigned draws;
    /* The H-V inset for the scenario flown (fly_def.hv, or its hv_lookup's). */
    const render_hv_point *hv;
    int hv_n;
    const char *hv_note; /* the inset's words without a diagram (NULL: the HUD's own) */
    const scenario *sc;
    app_optimal opt;
    bool opt_ready;    /* solved for sc (or no ghost wanted) */
    live_ghost *lg;    /* the next or the current flight's (NULL: off, or it failed) */
    bool lg_ready;     /* made for the next flight */
    bool pending_next; /* N: the next scenario once the background job is idle */
    bool briefed;      /* this scenario's briefing was shown (or none is wanted) */
    cockpit_flight fl;
    fly_calibration cal;
    fly_picture pic; /* the model's pictures (briefing, solving, calibration, messages) */
    int pic_key;     /* what pic shows (redrawn when it changes) */
    /* The clock. */
    double clock_s;              /* the window's (the shell's) */
    double first_flight_clock_s; /* when the first flight started (the keys' help for 10 s) */
    bool flown;                  /* a flight has started */
    double acc_s;
    double flight_s;                            /* flight time flown */
    double speed_flight_s, speed_wall_s, speed; /* this second's flight and wall time */
    series latency_ms;
    double input_wall_s; /* a device event's wall time, until the step that flies it */
    bool show_ghost;
    int camera; /* render_camera_kind */
    uint64_t rng;
    render_frame frame; /* the scene's, for cockpit_draw */
    char msg[COCKPIT_MSG_MAX];
};

/* cockpit.c: the flight. */
int cockpit_flight_start(cockpit *c);
/* Ends the flight if it runs (abandoned) and hands its finish to the background job; cancels
 * the job's re-plan when one runs (the trainee moves on). */
void cockpit_flight_end(cockpit *c);
/* Frees the ended flight (after its finish is collected). */
void cockpit_flight_teardown(cockpit *c);
/* Steps the flight by this frame's time; to LANDED at its end. */
void cockpit_fly(cockpit *c, double wall_dt_s);
/* The flight's newest sample as the scene, with its notices. Returns 0, 1 (nothing to draw yet)
 * or -1. */
int cockpit_flight_frame(cockpit *c, cockpit_view *out);
/* The next scenario of the list (the background job idle). Returns 0, or -1 (printed; the exit
 * status 2 for a scenario that does not load). */
int cockpit_load_next(cockpit *c);
void cockpit_go(cockpit *c, cockpit_screen s);
void cockpit_quit(cockpit *c);

/* cockpit_jobs.c: the background work. */
/* Starts the job that makes the next flight ready (a no-op when one runs or it is ready).
 * Returns 0, or -1 (printed). */
int cockpit_prepare(cockpit *c);
bool cockpit_ready(const cockpit *c);
/* Hands the ended flight's finish to the background job, with its summary so far (taken).
 * Returns 0, or -1 (printed: out of memory; the recording is left partial). */
int cockpit_finish_hand_over(cockpit *c, json_t *summary);
/* When the job is done (wait: block until it is), takes its results. Returns true when no job
 * remains. */
bool cockpit_collect(cockpit *c, bool wait);
void cockpit_debrief_free(cockpit_debrief *db);

/* cockpit_screens.c: the table. */
typedef struct cockpit_screen_def {
    const char *name;
    void (*command)(cockpit *c, cockpit_command cmd);
    void (*update)(cockpit *c, double wall_dt_s);
    int (*draw)(cockpit *c, cockpit_view *out);
} cockpit_screen_def;
const cockpit_screen_def *cockpit_screen_table(void);

#endif
