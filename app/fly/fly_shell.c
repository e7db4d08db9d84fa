/* fly_shell.c: the window's SDL shell (see fly.h): fly_run.
 *
 * One frame: the input script plays what is due; SDL's events go to the devices (axes, plugs,
 * the control keys) and the rest become the cockpit's commands, once (the window's keys by
 * name, cockpit_keys; a gamepad's Start pauses, A flies, Y flies again, X the next scenario,
 * Back quits); the cockpit model advances (app/fly/cockpit.h) and draws, and the shell
 * presents its picture or its 3D frame, paces the frame (vsync where it exists, a sleep where it
 * does not) and measures it. The model reaches the devices, the scene's helicopter and the sound
 * through the ports below. Nothing of the flight is decided here.
 */
#define _POSIX_C_SOURCE 200809L
#include "app/fly/fly.h"

#include <SDL.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/fly/cockpit.h"
#include "app/fly/fly_audio.h"
#include "input/devices.h"
#include "render/png_io.h"
#include "sim/base/clock.h"
#include "sim/base/series.h"

typedef struct shell {
    const fly_def *d;
    fly_result *res;
    render_ctx *r;
    input_devices *dev;
    input_script_player *script;
    input_mapping mapping; /* the devices' (they keep a pointer) */
    fly_audio audio;
    cockpit *c;
    SDL_Keycode key_code[64];
    cockpit_command key_command[64];
    int n_keys;
    series frame_ms, lag_ms, solving_ms;
    char fallback[96]; /* --input's device not found: the keyboard flies ("" otherwise) */
    char msg[1600];
} shell;

/* ---- The ports ----------------------------------------------------------------------------- */

static void port_controls_reset(void *ctx)
{
    shell *s = ctx;
    if (s->dev) input_devices_reset_controls(s->dev);
}

static int port_helicopter(void *ctx, const heli_params *h, char *msg, size_t msg_size)
{
    shell *s = ctx;
    if (render_set_helicopter(s->r, h)) {
        snprintf(msg, msg_size, "%s", render_error(s->r));
        return -1;
    }
    return 0;
}

/* The devices for the mapping; SDL announces the present ones to a new listener only at a
 * replug, so the present joysticks are opened through the same ADDED event. */
static int open_devices(shell *s, bool announce, char *msg, size_t msg_size)
{
    const input_devices_def dd = {
        .mapping = &s->mapping, .choice = s->d->input, .index = s->d->input_index};
    s->dev = input_devices_create(&dd, cockpit_controls(s->c), msg, msg_size);
    if (!s->dev) return -1;
    for (int i = 0; announce && i < SDL_NumJoysticks(); i++) {
        SDL_Event add = {.type = SDL_JOYDEVICEADDED};
        add.jdevice.which = i;
        input_devices_event(s->dev, &add);
    }
    return 0;
}

static int port_mapping(void *ctx, const input_mapping *m, char *msg, size_t msg_size)
{
    shell *s = ctx;
    input_devices_destroy(s->dev);
    s->dev = NULL;
    s->mapping = *m;
    return open_devices(s, true, msg, msg_size);
}

static void port_sound_flight(void *ctx, const heli_params *h, double clock_s)
{
    fly_audio_flight_start(&((shell *)ctx)->audio, h, clock_s);
}

static void port_sound_update(void *ctx, const session *s, bool active)
{
    fly_audio_update(&((shell *)ctx)->audio, s, active);
}

static void port_sound_command(void *ctx, cockpit_command cmd, double clock_s)
{
    const fly_audio_action a = cmd == COCKPIT_CMD_MUTE          ? FLY_AUDIO_MUTE
                               : cmd == COCKPIT_CMD_VOLUME_DOWN ? FLY_AUDIO_QUIETER
                                                                : FLY_AUDIO_LOUDER;
    fly_audio_key(&((shell *)ctx)->audio, a, clock_s);
}

static void port_sound_cue(void *ctx, double clock_s)
{
    (void)clock_s;
    fly_audio_chime(&((shell *)ctx)->audio);
}

static bool port_sound_notice(void *ctx, double clock_s, char *text, size_t size)
{
    return fly_audio_notice(&((shell *)ctx)->audio, clock_s, text, size);
}

/* ---- Events to commands -------------------------------------------------------------------- */

static void resolve_keys(shell *s)
{
    for (const cockpit_key *k = cockpit_keys(); k->name && s->n_keys < 64; k++) {
        const SDL_Keycode code = SDL_GetKeyFromName(k->name);
        if (code == SDLK_UNKNOWN) continue;
        s->key_code[s->n_keys] = code;
        s->key_command[s->n_keys++] = k->command;
    }
}

static cockpit_command command_of(const shell *s, const SDL_Event *e)
{
    if (e->type == SDL_KEYDOWN && !e->key.repeat) {
        for (int i = 0; i < s->n_keys; i++)
            if (s->key_code[i] == e->key.keysym.sym) return s->key_command[i];
        return COCKPIT_CMD_NONE;
    }
    if (e->type == SDL_CONTROLLERBUTTONDOWN) {
        switch (e->cbutton.button) {
        case SDL_CONTROLLER_BUTTON_START:
            return COCKPIT_CMD_PAUSE;
        case SDL_CONTROLLER_BUTTON_A:
            return COCKPIT_CMD_GO;
        case SDL_CONTROLLER_BUTTON_Y:
            return COCKPIT_CMD_RETRY;
        case SDL_CONTROLLER_BUTTON_X:
            return COCKPIT_CMD_NEXT;
        case SDL_CONTROLLER_BUTTON_BACK:
            return COCKPIT_CMD_QUIT;
        default:
            break;
        }
    }
    return COCKPIT_CMD_NONE;
}

static void pump(shell *s)
{
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
        if (e.type == SDL_QUIT ||
            (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE)) {
            cockpit_close(s->c);
            continue;
        }
        if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_FOCUS_LOST)
            input_devices_release_keys(s->dev);
        if (input_devices_event(s->dev, &e)) continue;
        cockpit_handle(s->c, command_of(s, &e));
    }
}

static void devices_view(const shell *s, cockpit_devices *v)
{
    memset(v, 0, sizeof *v);
    v->state = input_devices_state(s->dev);
    snprintf(v->name, sizeof v->name, "%s", input_devices_name(s->dev));
    v->gamepad = input_devices_is_gamepad(s->dev);
    v->unplugs = input_devices_unplugs(s->dev);
    for (int a = 0; a < INPUT_KEY_ACTIONS; a++)
        snprintf(v->keys[a], sizeof v->keys[a], "%s",
                 input_devices_key_name(s->dev, (input_key_action)a));
    snprintf(v->fallback, sizeof v->fallback, "%s", s->fallback);
    v->axes = input_devices_axis_count(s->dev);
    if (v->axes > INPUT_JOYSTICK_AXES) v->axes = INPUT_JOYSTICK_AXES;
    for (int a = 0; a < v->axes; a++) v->raw[a] = input_devices_axis_raw(s->dev, a);
}

/* --input joystick or gamepad, and no such device at the start (SDL announced the present
 * ones at the first pump): the keyboard flies. Said on stderr and kept for the summary; the
 * device plugged in later takes over (input/devices.h). */
static void check_fallback(shell *s)
{
    const fly_def *d = s->d;
    if ((d->input != INPUT_CHOICE_JOYSTICK && d->input != INPUT_CHOICE_GAMEPAD) ||
        input_devices_state(s->dev) == INPUT_DEVICE_OPEN)
        return;
    const char *kind = d->input == INPUT_CHOICE_GAMEPAD ? "gamepad" : "joystick";
    fly_result *res = s->res;
    if (d->input_index > 0)
        snprintf(res->input_asked, sizeof res->input_asked, "%s:%d", kind, d->input_index);
    else
        snprintf(res->input_asked, sizeof res->input_asked, "%s", kind);
    const int present = SDL_NumJoysticks();
    char which[40] = "";
    if (d->input_index > 0) snprintf(which, sizeof which, " %d", d->input_index);
    if (present > 0)
        snprintf(res->input_fallback_reason, sizeof res->input_fallback_reason,
                 "no %s%s found (%d other device%s plugged in)", kind, which, present,
                 present == 1 ? "" : "s");
    else
        snprintf(res->input_fallback_reason, sizeof res->input_fallback_reason, "no %s%s found",
                 kind, which);
    snprintf(s->fallback, sizeof s->fallback, "No %s%s found", kind, which);
    fprintf(stderr,
            "autorot fly: %s: flying on the keyboard (%s and %s the collective, the arrows the "
            "cyclic; a %s plugged in takes over)\n",
            res->input_fallback_reason, input_devices_key_name(s->dev, INPUT_KEY_COLLECTIVE_UP),
            input_devices_key_name(s->dev, INPUT_KEY_COLLECTIVE_DOWN), kind);
}

/* ---- The window ---------------------------------------------------------------------------- */

static int open_window(shell *s)
{
    const fly_def *d = s->d;
    render_def rd;
    render_def_default(&rd);
    rd.backend = RENDER_BACKEND_SDL;
    rd.width_px = d->width;
    rd.height_px = d->height;
    rd.window_title = "autorot fly";
    rd.hud = d->hud && !d->empty_scene;
    rd.draw_scene = !d->empty_scene;
    rd.ghost = d->ghost;
    rd.vsync = d->clock == FLY_CLOCK_REAL;
    rd.fullscreen = d->fullscreen;
    rd.hv_inset = !d->hv_path || d->hv_inset;
    rd.window_readback = d->screenshot_path != NULL; /* taken after the last swap */
    s->r = render_create(&rd, &d->scenario->heli, s->msg, sizeof s->msg);
    if (!s->r) {
        fprintf(stderr,
                "autorot fly: cannot open the window (%s).\n"
                "autorot fly: the cockpit needs a display; `autorot replay` flies a scenario "
                "headless and renders it to PNG frames.\n",
                s->msg);
        return -1;
    }
    return 0;
}

static int present(shell *s, const cockpit_view *v)
{
    int rc = 0;
    if (v->scene) {
        rc = render_draw(s->r, &v->frame);
    } else if (v->picture) {
        rc = render_draw_picture(s->r, v->picture->px, v->picture->stride);
    } else {
        return 0; /* nothing to show yet */
    }
    if (rc || render_present(s->r)) {
        fprintf(stderr, "autorot fly: %s\n", render_error(s->r));
        return -1;
    }
    return 0;
}

static void screenshot(shell *s, int *rc)
{
    if (!s->d->screenshot_path || !s->r) return;
    int stride = 0;
    const uint8_t *px = render_pixels(s->r, &stride);
    char m[1024];
    if (!px || render_png_write(s->d->screenshot_path, px, s->d->width, s->d->height, stride, NULL,
                                m, sizeof m)) {
        fprintf(stderr, "autorot fly: screenshot: %s\n", px ? m : render_error(s->r));
        *rc = 1;
    }
}

static void pace(const shell *s, double frame_start, double period)
{
    if (s->d->clock != FLY_CLOCK_REAL) return;
    const double until = frame_start + period;
    const double now = clock_monotonic_s();
    if (now < until - 0.0005) SDL_Delay((Uint32)(1e3 * (until - now)));
}

/* The q-quantile of a series without reordering it (the frame times stay in frame order). */
static double quantile_of(const series *v, double q)
{
    series c = {0};
    series_append(&c, v);
    const double x = series_quantile(&c, q);
    series_free(&c);
    return x;
}

static bool solving_screen(cockpit_screen sc)
{
    return sc == COCKPIT_SOLVING || sc == COCKPIT_DEBRIEF_COMPUTING;
}

/* ---- The run ------------------------------------------------------------------------------- */

static int loop(shell *s)
{
    const fly_def *d = s->d;
    fly_result *res = s->res;
    /* The display's rate (vsync paces the swap where it exists; the sleep where it does not). */
    SDL_DisplayMode mode;
    const double period = SDL_GetCurrentDisplayMode(0, &mode) == 0 && mode.refresh_rate > 0
                              ? 1.0 / mode.refresh_rate
                              : 1.0 / 60.0;
    bool said_device = false;
    const double clock0 = clock_monotonic_s();
    double last = clock0;
    bool was_solving = false;
    while (d->max_frames <= 0 || res->frames < d->max_frames) {
        const double t0 = clock_monotonic_s();
        const double wall_dt = t0 - last;
        last = t0;
        const double clock_s =
            d->clock == FLY_CLOCK_STEPS ? (double)res->frames / FLY_STEPS_FPS : t0 - clock0;
        /* The gap since the last poll, while a solving screen showed: a key pressed then waited
         * this long at most. */
        if (was_solving && res->frames > 0 && 1e3 * wall_dt > res->solving_poll_gap_ms_max)
            res->solving_poll_gap_ms_max = 1e3 * wall_dt;
        if (s->script && input_script_player_play(s->script, clock_s) > 0)
            cockpit_note_input(s->c, clock_monotonic_s());
        pump(s);
        if (res->frames == 0) check_fallback(s);
        if (cockpit_screen_now(s->c) == COCKPIT_QUIT) break;
        cockpit_devices dv;
        devices_view(s, &dv);
        cockpit_set_devices(s->c, &dv);
        const cockpit_screen before = cockpit_screen_now(s->c);
        cockpit_advance(s->c, wall_dt, clock_s);
        cockpit_view v;
        if (cockpit_draw(s->c, &v) || present(s, &v)) return 1;
        if (d->slow_frame_s > 0.0) {
            const double until = t0 + d->slow_frame_s;
            for (double now = clock_monotonic_s(); now < until; now = clock_monotonic_s())
                SDL_Delay((Uint32)ceil(1e3 * (until - now)));
        }
        const double frame_ms = 1e3 * (clock_monotonic_s() - t0);
        series_push(&s->frame_ms, frame_ms);
        series_push(&s->lag_ms, 1e3 * cockpit_lag_s(s->c));
        was_solving = solving_screen(before) || solving_screen(cockpit_screen_now(s->c));
        if (solving_screen(before)) {
            series_push(&s->solving_ms, frame_ms);
            res->solving_frames++;
        }
        res->frames++;
        if (!said_device && cockpit_screen_now(s->c) == COCKPIT_FLYING) {
            said_device = true;
            if (input_devices_state(s->dev) == INPUT_DEVICE_NONE && !s->fallback[0])
                fprintf(stderr,
                        "autorot fly: no joystick or gamepad: flying on the keyboard (%s "
                        "and %s the collective, arrows the cyclic)\n",
                        input_devices_key_name(s->dev, INPUT_KEY_COLLECTIVE_UP),
                        input_devices_key_name(s->dev, INPUT_KEY_COLLECTIVE_DOWN));
        }
        if (cockpit_screen_now(s->c) == COCKPIT_QUIT) break;
        pace(s, t0, period);
    }
    return 0;
}

int fly_run(const fly_def *d, fly_result *out)
{
    const double start = clock_monotonic_s();
    shell *s = calloc(1, sizeof *s);
    if (!s) {
        memset(out, 0, sizeof *out);
        fprintf(stderr, "autorot fly: out of memory\n");
        return 1;
    }
    s->d = d;
    s->res = out;
    s->mapping = *d->mapping;
    resolve_keys(s);
    int rc = 1;
    memset(out, 0, sizeof *out);
    if (open_window(s)) goto done;
    fly_audio_init(&s->audio, d->mute, d->volume, &d->scenario->heli);
    const cockpit_ports ports = {.ctx = s,
                                 .controls_reset = port_controls_reset,
                                 .helicopter = port_helicopter,
                                 .mapping = port_mapping,
                                 .sound_flight = port_sound_flight,
                                 .sound_update = port_sound_update,
                                 .sound_command = port_sound_command,
                                 .sound_notice = port_sound_notice,
                                 .sound_cue = port_sound_cue};
    s->c = cockpit_create(d, &ports, out); /* printed why not */
    if (!s->c) goto done;
    if (open_devices(s, false, s->msg, sizeof s->msg)) {
        fprintf(stderr, "autorot fly: the input devices: %s\n", s->msg);
        goto done;
    }
    if (d->script) {
        s->script = input_script_player_create(d->script, s->msg, sizeof s->msg);
        if (!s->script) {
            fprintf(stderr, "autorot fly: %s\n", s->msg);
            goto done;
        }
    }
    SDL_PumpEvents(); /* SDL's ADDED events for the devices present: the device opens now */
    rc = loop(s);
    screenshot(s, &rc);
done:
    /* The window goes first, so that a quit is seen at once; the model then ends its flight
     * and waits for its background job (the logbook's entry is written). */
    render_destroy(s->r);
    s->r = NULL;
    input_script_player_destroy(s->script);
    snprintf(out->device, sizeof out->device, "%s", s->dev ? input_devices_name(s->dev) : "none");
    input_devices_destroy(s->dev);
    fly_audio_close(&s->audio);
    if (s->c) {
        const int mrc = cockpit_destroy(s->c);
        rc = mrc == 2 || rc == 2 ? 2 : (mrc > rc ? mrc : rc);
    }
    fly_audio_stats_get(&s->audio, &out->audio);
    out->frame_ms_p50 = quantile_of(&s->frame_ms, 0.50);
    out->frame_ms_p99 = quantile_of(&s->frame_ms, 0.99);
    out->frame_ms_max = quantile_of(&s->frame_ms, 1.0);
    out->lag_ms_p99 = quantile_of(&s->lag_ms, 0.99);
    out->lag_ms_max = quantile_of(&s->lag_ms, 1.0);
    out->solving_frame_ms_p50 = quantile_of(&s->solving_ms, 0.50);
    out->solving_frame_ms_p99 = quantile_of(&s->solving_ms, 0.99);
    out->frame_ms = s->frame_ms.v; /* the frame times go to the result */
    out->n_frame_ms = s->frame_ms.n;
    series_free(&s->lag_ms);
    series_free(&s->solving_ms);
    out->wall_s = clock_monotonic_s() - start;
    free(s);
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
