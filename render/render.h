/* render.h: draws one frame of a power-failure flight: the 3D scene (GL) and the HUD (cairo).
 *
 * Usage: fill a render_def with render_def_default(), change what you need, render_create() it
 * with the helicopter's parameters, then per frame fill a render_frame (plain data, zero is a
 * sensible start) and call render_draw(); render_pixels() gives the finished image (headless) and
 * render_present() shows it (window). The context owns its GL context (through a backend, see
 * backend.h), its GL loader table, buffers and the error message; nothing here is global.
 *
 * Units: SI and radians everywhere in this contract (m, m/s, s, rad). Feet, knots, ft/min and
 * degrees exist only in the drawn HUD (render_hud_format() exposes its strings).
 *
 * World frame of the scene: x forward along the ground track (m), y up (m, 0 = ground), z to the
 * helicopter's right; the flight stays in the plane z = 0. Body frame: origin at the c.g.,
 * x forward, y up, z right; pitch rotates about +z, nose up positive.
 *
 * Threads: a render_ctx is used from one thread at a time (its GL context is made current on
 * each call). Errors: functions return 0 or -1 (NULL for create); the message is in
 * render_error(). Nothing prints or exits. Determinism: the same frame gives the same pixels on
 * the same machine (llvmpipe). The HUD's font is DejaVu Sans (Debian fonts-dejavu-core).
 */
#ifndef AUTOROT_RENDER_H
#define AUTOROT_RENDER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "sim/model/heli.h"

#define RENDER_ERROR_MAX  512
#define RENDER_REASON_MAX 128

typedef struct render_ctx render_ctx;
typedef struct render_backend render_backend;

typedef enum render_camera_kind {
    RENDER_CAMERA_DEFAULT = 0, /* in a frame: the def's camera */
    RENDER_CAMERA_SIDE,    /* across the longitudinal plane; follows, keeps the ground in view */
    RENDER_CAMERA_CHASE,   /* behind, above and a little to the right */
    RENDER_CAMERA_COCKPIT, /* the pilot's eye, right seat, pitching with the body */
} render_camera_kind;

typedef enum render_backend_kind {
    RENDER_BACKEND_OSMESA = 0, /* headless, CPU (llvmpipe); render_pixels() after each draw */
    RENDER_BACKEND_SDL,        /* an SDL2 GL window; render_present() shows the frame */
} render_backend_kind;

typedef enum render_hud_mode {
    RENDER_HUD_AUTO = 0, /* CPU for OSMesa, GL for a window */
    RENDER_HUD_CPU,      /* cairo draws straight onto the read-back pixels (headless only) */
    RENDER_HUD_GL,       /* cairo draws into an overlay uploaded as a GL texture */
} render_hud_mode;

/* Rotor-speed arcs of the HUD dial, in percent of the nominal rotor speed. Green between
 * green_low and green_high, yellow from yellow_low to green_low and from green_high to
 * yellow_high, red beyond. */
typedef struct render_rpm_arcs {
    double yellow_low_pct;  /* 80 */
    double green_low_pct;   /* 90 */
    double green_high_pct;  /* 110 */
    double yellow_high_pct; /* 115 */
} render_rpm_arcs;

typedef struct render_def {
    int width_px, height_px;     /* 1280 x 720 */
    render_backend_kind backend; /* OSMESA */
    const char *window_title;    /* SDL only; "autorot" (copied at create) */
    render_camera_kind camera;   /* SIDE: used when a frame says RENDER_CAMERA_DEFAULT */
    bool ghost;                  /* true: draw the ghost and its trail when the frame has one */
    bool draw_scene;             /* true; false: clear only (the benchmark's floor) */
    bool hud;                    /* true */
    bool hv_inset;               /* true: the HUD's H-V inset (false: left out, e.g. when no
                                    H-V diagram is known yet) */
    bool trails;                 /* true */
    bool shadow;                 /* true: the helicopter's shadow on the ground */
    int msaa_samples;            /* 0: off; 4 smooths edges at about twice the frame time on
                                    llvmpipe (bench/render), more than the budget allows */
    render_hud_mode hud_mode;    /* AUTO */
    double ghost_alpha;          /* 0.35: opacity of the ghost, 0..1 */
    render_rpm_arcs rpm_arcs;    /* S-58: 80 / 90 / 110 / 115 % */
    bool vsync;                  /* false; SDL: swap on the display's retrace where it can */
    bool fullscreen;             /* false; SDL: full screen on the desktop (the frame is scaled
                                    to it, aspect kept) */
    bool window_readback;        /* false: a window's frames go straight into it and
                                    render_pixels() reads one only before render_present();
                                    true: through an FBO and a blit, readable after the swap too
                                    (on llvmpipe the blit costs about a third of a frame's CPU:
                                    bench/render --window) */
} render_def;

/* The helicopter's pose in the world (the ghost uses the same type). */
typedef struct render_pose {
    double x_m;                    /* c.g. distance along the ground track */
    double height_m;               /* c.g. height above the ground */
    double pitch_rad;              /* pitch attitude, nose up + */
    double rotor_azimuth_rad;      /* main rotor: blade 1 over the tail at 0, turning with +y
                                      (counter-clockwise seen from above, as on the S-58) */
    double tail_rotor_azimuth_rad; /* tail rotor, about the body's z axis */
    double flap_rad;               /* longitudinal tip-path-plane tilt relative to the shaft,
                                      forward + (the disc then tilts by shaft tilt + flap) */
} render_pose;

/* A point of a trail in the longitudinal plane. */
typedef struct render_point {
    double x_m;      /* along the ground track */
    double height_m; /* above the ground */
} render_point;

/* A point of the H-V inset. */
typedef struct render_hv_point {
    double speed_mps; /* airspeed */
    double height_m;  /* height above the ground */
} render_hv_point;

typedef enum render_verdict {
    RENDER_VERDICT_NONE = 0, /* not landed yet: nothing shown */
    RENDER_VERDICT_SAFE,
    RENDER_VERDICT_HARD,
    RENDER_VERDICT_CRASH,
} render_verdict;

/* What the HUD shows; values as the simulation computed them. */
/* A line of the HUD's notice panel (bottom left): what the window tells the trainee. */
typedef enum render_notice_level {
    RENDER_NOTICE_INFO = 0, /* white: keys, the device, pause */
    RENDER_NOTICE_CAUTION,  /* amber: move a control to take over, slowed down */
    RENDER_NOTICE_WARNING,  /* red: a device unplugged */
} render_notice_level;

#define RENDER_NOTICES_MAX 5
#define RENDER_NOTICE_LEN  96

/* A lesson's callout (app/lesson/lesson_grade.h's events: a gate, an exceedance, the
 * instructor's call), drawn large in the centre column under the time and warnings while it is
 * shown; the newest first. The window and the replay decide how long each stays. */
#define RENDER_CALLOUTS_MAX 3

typedef struct render_callout {
    char text[RENDER_NOTICE_LEN]; /* UTF-8, upper case by convention */
    render_notice_level level;    /* INFO white, CAUTION amber, WARNING red */
} render_callout;

typedef struct render_notice {
    char text[RENDER_NOTICE_LEN]; /* UTF-8 */
    render_notice_level level;
} render_notice;

/* The survivability gauge (issue 12): E*, the smallest touchdown ellipse value the helicopter
 * can still reach from its state now (the live ghost's plan). E* <= 1: a safe landing still
 * exists; above 1 none remains (the plan then lands as softly as it can). */
typedef enum render_gauge_state {
    RENDER_GAUGE_OFF = 0, /* no gauge (no live ghost, or before the failure) */
    RENDER_GAUGE_LIVE,    /* a current plan: gauge_e_star is its E* */
    RENDER_GAUGE_HELD,    /* too low or too late to re-plan: the last plan is kept (its E* in
                             gauge_e_star while it is current, NaN once it has aged) */
    RENDER_GAUGE_UNKNOWN, /* no plan yet, a failed re-plan, or a plan too old: no number */
} render_gauge_state;

/* Where the gauge's colours change (E*): green up to this, amber up to 1, red above. */
#define RENDER_GAUGE_AMBER_FROM 0.7

typedef struct render_hud {
    double rotor_speed_ratio;  /* Omega / Omega_0 (1 = 100 %) */
    double engine_speed_ratio; /* the engine needle, its speed at the rotor over Omega_0; drawn
                                  beside the rotor's when above 0 (0: not drawn, the HUD as
                                  before): the needles split after a simulated failure */
    double airspeed_mps;       /* shown in kt */
    double height_m;           /* height above the ground as the sim defines it; shown in ft */
    double descent_rate_mps;   /* positive down; shown in ft/min */
    double pitch_rad;          /* nose up +; shown in degrees */
    double collective;         /* lever: 0 full down .. 1 full up */
    double cyclic;             /* stick: -1 full forward .. +1 full aft */
    bool ghost_controls;       /* true: mark the ghost's (optimal) positions beside the bars */
    double ghost_collective, ghost_cyclic; /* same scales */
    bool low_rotor_rpm;                    /* warning flags computed by the simulation */
    bool vortex_ring;
    /* H-V inset (airspeed kt across, height ft up; always drawn, with the present airspeed
     * and height as a dot). The boundary, a closed polygon of the unsafe region, is drawn when
     * it has 3 points or more (count 0: none known); the track, the flight's past (speed,
     * height), when it has 2 or more. The caller owns the arrays; read during render_draw. */
    const render_hv_point *hv_boundary;
    int hv_boundary_count;
    const render_hv_point *hv_track;
    int hv_track_count;
    const char *hv_note;    /* said in the inset when there is no boundary (NULL: "no H-V
                               diagram (--hv FILE)"), e.g. "H-V diagram: not computed yet" */
    render_verdict verdict; /* NONE until touchdown */
    char verdict_reason[RENDER_REASON_MAX];    /* e.g. "sink rate 11.2 ft/s > 8 ft/s" */
    render_notice notices[RENDER_NOTICES_MAX]; /* the notice panel, drawn when count > 0 */
    int notice_count;
    render_callout callouts[RENDER_CALLOUTS_MAX]; /* drawn when count > 0 (none: the HUD as
                                                     before, pixel for pixel) */
    int callout_count;
    render_gauge_state gauge; /* OFF: not drawn (the HUD as before, pixel for pixel) */
    double gauge_e_star;      /* LIVE (and HELD while current): E*; else NaN */
    bool gauge_failed;        /* UNKNOWN because the latest re-plan failed (else: none yet or
                                 too old) */
} render_hud;

typedef struct render_frame {
    double time_since_failure_s; /* negative before the failure */
    bool engine_failed;
    render_pose heli;
    render_pose ghost;
    bool ghost_visible;
    /* Trails of c.g. positions, oldest first; caller-owned, read during render_draw only. */
    const render_point *trail;
    int trail_count;
    const render_point *ghost_trail;
    int ghost_trail_count;
    /* Touchdown zone on the ground track, x from begin to end (m); drawn when end > begin. */
    double touchdown_begin_m, touchdown_end_m;
    render_hud hud;
    render_camera_kind camera; /* DEFAULT: the def's */
} render_frame;

/* The HUD's formatted strings (UTF-8), as drawn. */
typedef struct render_hud_text {
    char rotor[24];       /* "87 %" */
    char airspeed[24];    /* "65 kt" */
    char height[24];      /* "350 ft" */
    char descent[24];     /* "1850 ft/min" (negative when climbing) */
    char pitch[24];       /* "+5.0°" */
    char time[32];        /* "T+3.2 s", "T-2.0 s" */
    char engine[24];      /* "ENGINE OUT", "ENGINE IDLE" (the needles split) or "ENGINE ON" */
    char collective[24];  /* "42 %" (of full up) */
    char cyclic[24];      /* "12 % AFT", "30 % FWD", "0 %" */
    char verdict[16];     /* "SAFE", "HARD", "CRASH" or "" */
    char gauge[24];       /* "E* 0.42", "E* ---" (unknown), "" (off) */
    char gauge_words[48]; /* "SAFE LANDING EXISTS", "NO SAFE LANDING LEFT", ... */
    char gauge_note[48];  /* the line under it: "margin", "re-plan failed", ... */
} render_hud_text;

/* Fills d with the defaults written beside each field. */
void render_def_default(render_def *d);

/* Creates a context: a GL context of the def's backend, shaders and meshes for heli (copied).
 * Returns NULL on failure with the message in err (err may be NULL). */
render_ctx *render_create(const render_def *def, const heli_params *heli, char *err,
                          size_t err_size);
void render_destroy(render_ctx *ctx);

/* Rebuilds the helicopter's meshes and geometry for heli (copied): the window's next scenario
 * may fly another helicopter file. Returns 0, or -1 with render_error() set (a parameter out of
 * range, a GL error); the old helicopter stays then. */
int render_set_helicopter(render_ctx *ctx, const heli_params *heli);

/* Draws one frame (scene, then HUD). Returns 0, or -1 with render_error() set: a GL error, or
 * a non-finite pose or time (non-finite trail points are skipped, HUD values shown "---"). */
int render_draw(render_ctx *ctx, const render_frame *frame);

/* Draws a whole picture instead of a scene (the window's debrief and calibration screens):
 * width x height opaque pixels, B, G, R, A bytes, top row first (cairo's ARGB32), stride_bytes
 * apart. Then render_present() shows it, or render_pixels() reads it. Returns 0 or -1. */
int render_draw_picture(render_ctx *ctx, const uint8_t *bgra, int stride_bytes);

/* The last drawn frame: width x height pixels, top row first, 4 bytes a pixel in memory order
 * B, G, R, X (X undefined), stride_bytes apart. Owned by ctx, valid until the next draw or
 * destroy. Headless: the pixels render_draw read back. Window: read back on this call, before
 * render_present() unless window_readback (a swapped window's back buffer is undefined).
 * Returns NULL with render_error() set on failure. */
const uint8_t *render_pixels(render_ctx *ctx, int *stride_bytes);

/* Shows the last frame in the window (swap); a no-op returning 0 headless. */
int render_present(render_ctx *ctx);

/* Projects a world point (m) through the camera the frame would use; gives pixel coordinates
 * (x right, y down from the top-left corner). Returns false when the point is behind the eye. */
bool render_project(const render_ctx *ctx, const render_frame *frame, double x_m, double y_m,
                    double z_m, double *px, double *py);

/* Formats the HUD values of frame as they are drawn. */
void render_hud_format(const render_frame *frame, render_hud_text *out);

int render_width(const render_ctx *ctx);
int render_height(const render_ctx *ctx);
const char *render_error(const render_ctx *ctx);
/* GL_VERSION and GL_RENDERER of the context, for logs. */
const char *render_gl_version(const render_ctx *ctx);
const char *render_gl_renderer(const render_ctx *ctx);

/* Time spent in the stages of the last render_draw, in milliseconds (wall clock). */
typedef struct render_timing {
    double scene_ms;    /* GL commands and rasterisation (up to glFinish) */
    double hud_ms;      /* cairo drawing, plus upload and blend in GL mode */
    double readback_ms; /* glReadPixels (headless) */
} render_timing;
render_timing render_last_timing(const render_ctx *ctx);

#endif
