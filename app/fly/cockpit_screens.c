/* cockpit_screens.c: the cockpit's screens (cockpit.h's diagram), one row each of the table at
 * the end: what a command does there, what a frame's update does, what it draws. The flight's
 * own work is cockpit.c's, the background work cockpit_jobs.c's. */
#include "app/fly/cockpit_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/model/units.h"

static bool steps_clock(const cockpit *c)
{
    return c->d->clock == FLY_CLOCK_STEPS;
}

/* R or N, wherever the flight is: it ends (its finish goes on in the background, its re-plan
 * cancelled when it is under way), and the next flight is made ready behind SOLVING (N: the
 * next scenario, after its briefing). */
static void retry(cockpit *c)
{
    cockpit_flight_end(c);
    cockpit_go(c, COCKPIT_SOLVING);
}

static void next(cockpit *c)
{
    cockpit_flight_end(c);
    c->pending_next = true;
    cockpit_go(c, COCKPIT_SOLVING);
}

/* What every screen with a flight on it does with Q, R and N (and Esc where it is not pause).
 * Returns whether cmd was one of them. */
static bool moved_on(cockpit *c, cockpit_command cmd, bool escape_quits)
{
    switch (cmd) {
    case COCKPIT_CMD_ESCAPE:
        if (!escape_quits) return false;
        cockpit_quit(c);
        return true;
    case COCKPIT_CMD_QUIT:
        cockpit_quit(c);
        return true;
    case COCKPIT_CMD_RETRY:
        retry(c);
        return true;
    case COCKPIT_CMD_NEXT:
        next(c);
        return true;
    default:
        return false;
    }
}

/* The model's picture, drawn again when what it shows changes (key: the screen and what
 * changes on it). */
static bool picture_stale(cockpit *c, int key)
{
    if (c->pic_key == key) return false;
    c->pic_key = key;
    return true;
}

static int show_picture(cockpit *c, cockpit_view *out)
{
    out->scene = false;
    out->picture = &c->pic;
    return 0;
}

/* ---- Briefing ------------------------------------------------------------------------------ */

/* The words of a lesson's failure and ending, for its briefing. */
static void lesson_failure_words(const lesson *L, char *out, size_t size)
{
    const lesson_failure *f = &L->failure;
    const char *how = f->simulated ? "simulated (the throttle closed to idle: the engine can come "
                                     "back)"
                                   : "real (the engine is gone)";
    if (f->kind == LESSON_FAILURE_AT_TIME)
        snprintf(out, size, "The power failure: %.1f s after the start, %s.", f->time_s, how);
    else if (f->kind == LESSON_FAILURE_RANDOM)
        snprintf(out, size,
                 "The power failure: unannounced, between %.0f and %.0f s after the "
                 "start, %s.",
                 f->window_lo_s, f->window_hi_s, how);
    else
        snprintf(out, size, "The power failure: when the instructor presses F, %s.", how);
}

static void lesson_ending_words(const lesson *L, char *out, size_t size)
{
    if (L->ending == LESSON_END_TOUCHDOWN && L->has_point)
        snprintf(out, size,
                 "The end: a touchdown on the designated point, %.0f ft ahead (the "
                 "pad on the ground).",
                 units_ft(L->point_x_m));
    else if (L->ending == LESSON_END_TOUCHDOWN)
        snprintf(out, size, "The end: a touchdown.");
    else if (L->ending == LESSON_END_HOVER)
        snprintf(out, size,
                 "The end: a power recovery to a hover at about %.0f ft (throttle up "
                 "when called).",
                 units_ft(L->recovery.hover_height_m));
    else
        snprintf(out, size,
                 "The end: a power recovery, climbing away (throttle up when "
                 "called).");
}

/* A lesson's briefing: its text, its standards and gates, its failure and ending. */
static void lesson_briefing_draw(cockpit *c, bool ready)
{
    const lesson *L = c->L;
    enum { ROWS = LESSON_STANDARDS_MAX + LESSON_GATES_MAX };
    char cells[ROWS][4][COCKPIT_LINE];
    fly_page_row rows[ROWS];
    char gate_notes[LESSON_GATES_MAX][COCKPIT_LINE];
    int n = 0, n_gate_notes = 0;
    for (int i = 0; i < L->n_standards && n < ROWS; i++, n++) {
        const lesson_standard *st = &L->standards[i];
        snprintf(cells[n][0], COCKPIT_LINE, "%s", measure_phase_name(st->phase));
        snprintf(cells[n][1], COCKPIT_LINE, "%s", st->name);
        lesson_tolerance_text(&st->tol, st->measure, cells[n][2], COCKPIT_LINE);
        if (st->allowance_s > 0.0)
            snprintf(cells[n][3], COCKPIT_LINE, "%sa brief excursion up to %.3g s allowed",
                     st->critical ? "critical; " : "", st->allowance_s);
        else
            snprintf(cells[n][3], COCKPIT_LINE, "%s", st->critical ? "critical" : "");
    }
    for (int g = 0; g < L->n_gates && n < ROWS; g++, n++) {
        const lesson_gate *gt = &L->gates[g];
        snprintf(cells[n][0], COCKPIT_LINE, "gate");
        snprintf(cells[n][1], COCKPIT_LINE, "%s", gt->name);
        snprintf(cells[n][2], COCKPIT_LINE, "at %.0f ft", units_ft(gt->height_m));
        snprintf(cells[n][3], COCKPIT_LINE, "outside its conditions: go around");
        /* Its conditions in a note under the table. */
        if (n_gate_notes < LESSON_GATES_MAX) {
            char *w = gate_notes[n_gate_notes++];
            size_t used = (size_t)snprintf(w, COCKPIT_LINE, "The %s: ", gt->name);
            for (int k = 0; k < gt->n_conditions && used < COCKPIT_LINE - 60; k++) {
                const measure_id m = gt->conditions[k].measure;
                char tol[64];
                lesson_tolerance_text(&gt->conditions[k].tol, m, tol, sizeof tol);
                used += (size_t)snprintf(w + used, COCKPIT_LINE - used, "%s%s %s", k ? ", " : "",
                                         m == MEASURE_ROTOR      ? "rotor"
                                         : m == MEASURE_AIRSPEED ? "airspeed"
                                                                 : "descent",
                                         tol);
            }
            snprintf(w + used, COCKPIT_LINE - used, "; outside them, go around.");
        }
    }
    for (int i = 0; i < n; i++) {
        for (int k = 0; k < 4; k++) rows[i].cell[k] = cells[i][k];
        rows[i].mark = -1;
    }
    char text[LESSON_TEXT_MAX + 160];
    snprintf(text, sizeof text, "Lesson %d of %d: %s (%s).\n%s", c->cur + 1, c->n_scen, L->name,
             L->group, L->briefing);
    char l[10][COCKPIT_LINE];
    const int nl = fly_screen_wrap(text, c->pic.width >= 1200 ? 120 : 80, l, 10);
    const char *lines[10];
    for (int i = 0; i < nl; i++) lines[i] = l[i];
    char fw[COCKPIT_LINE], ew[COCKPIT_LINE];
    lesson_failure_words(L, fw, sizeof fw);
    lesson_ending_words(L, ew, sizeof ew);
    const char *notes[2 + LESSON_GATES_MAX] = {fw, ew};
    for (int i = 0; i < n_gate_notes; i++) notes[2 + i] = gate_notes[i];
    const fly_page page = {.title = L->title,
                           .title_mark = -1,
                           .lines = lines,
                           .n_lines = nl,
                           .head = {"phase", "standard", "tolerance", ""},
                           .col_x = {0.04, 0.15, 0.42, 0.62},
                           .rows = rows,
                           .n_rows = n,
                           .notes = notes,
                           .n_notes = 2 + n_gate_notes,
                           .keys = ready ? "Enter: fly     N: the next lesson     Q: quit"
                                         : "Enter: fly (the ghost is being solved)     Q: quit"};
    fly_screen_page(&c->pic, &page);
}

static void briefing_command(cockpit *c, cockpit_command cmd)
{
    if (cmd == COCKPIT_CMD_RETRY) return; /* nothing flown yet */
    if (!moved_on(c, cmd, true) && (cmd == COCKPIT_CMD_GO || cmd == COCKPIT_CMD_PAUSE)) {
        c->briefed = true; /* Enter, or a gamepad's A or Start */
        cockpit_go(c, COCKPIT_SOLVING);
    }
}

/* The job goes on behind the briefing: the flight is ready when the trainee is. */
static void briefing_update(cockpit *c, double dt)
{
    (void)dt;
    if (cockpit_collect(c, false) && cockpit_prepare(c)) cockpit_quit(c);
}

static int briefing_draw(cockpit *c, cockpit_view *out)
{
    const bool ready = cockpit_ready(c);
    if (c->L && picture_stale(c, COCKPIT_BRIEFING * 10 + ready)) {
        lesson_briefing_draw(c, ready);
    } else if (!c->L && picture_stale(c, COCKPIT_BRIEFING * 10 + ready)) {
        char text[FLY_BRIEFING_MAX];
        if (c->d->briefing_text)
            snprintf(text, sizeof text, "%s", c->d->briefing_text);
        else
            snprintf(text, sizeof text,
                     "%s\n \nKeys: PageUp/PageDown or W/S the collective, the arrows the "
                     "cyclic (or your joystick)\nP pause, R fly again, N the next scenario, C "
                     "the camera, G the ghost, M the sound, Q quit",
                     c->sc->description);
        char l[8][COCKPIT_LINE];
        const int n = fly_screen_wrap(text, c->pic.width >= 1200 ? 110 : 70, l, 8);
        const char *lines[8];
        for (int i = 0; i < n; i++) lines[i] = l[i];
        fly_screen_progress(&c->pic, c->sc->name, lines, n, -1.0,
                            ready ? "Enter: fly     N: the next scenario     Q: quit"
                                  : "Enter: fly (the ghost is being solved)     Q: quit");
    }
    return show_picture(c, out);
}

/* ---- Solving: the next flight made ready --------------------------------------------------- */

static void solving_command(cockpit *c, cockpit_command cmd)
{
    if (cmd == COCKPIT_CMD_QUIT || cmd == COCKPIT_CMD_ESCAPE) cockpit_quit(c);
}

static void solving_update(cockpit *c, double dt)
{
    (void)dt;
    for (;;) { /* with --clock steps, until the flight starts: the frames do not depend on it */
        if (!cockpit_collect(c, steps_clock(c))) return;
        cockpit_flight_teardown(c); /* the last flight's finish is collected */
        if (c->pending_next) {
            c->pending_next = false;
            if (cockpit_load_next(c)) {
                cockpit_go(c, COCKPIT_QUIT);
                return;
            }
            if (!c->briefed) {
                if (cockpit_prepare(c)) cockpit_quit(c);
                cockpit_go(c, COCKPIT_BRIEFING);
                return;
            }
        }
        if (cockpit_ready(c)) break;
        if (cockpit_prepare(c)) {
            cockpit_quit(c);
            return;
        }
    }
    if (cockpit_flight_start(c)) {
        c->rc = 1;
        cockpit_go(c, COCKPIT_QUIT);
        return;
    }
    cockpit_go(c, COCKPIT_FLYING);
    cockpit_fly(c, 0.0); /* the flight starts now (--clock steps: its first 1/60 s) */
}

static int solving_draw(cockpit *c, cockpit_view *out)
{
    const double p = cockpit_progress(c);
    const bool solving = c->job_kind == COCKPIT_JOB_PREPARE && c->pj && c->pj->solve;
    const bool finishing = c->job_kind == COCKPIT_JOB_FINISH;
    if (picture_stale(c, COCKPIT_SOLVING * 1000 + (int)(100.0 * fmax(p, 0.0)) * 3 + solving +
                             2 * finishing)) {
        const char *lines[2] = {c->sc->name, solving
                                                 ? "the optimal landing from the scenario's failure"
                                             : finishing ? "the last flight's logbook entry"
                                                         : "the live ghost's planner"};
        fly_screen_progress(&c->pic,
                            solving     ? "Solving the ghost"
                            : finishing ? "Finishing the last flight"
                                        : "Getting the flight ready",
                            lines, 2, p, "Esc: quit");
    }
    return show_picture(c, out);
}

/* ---- Calibrating --------------------------------------------------------------------------- */

static void calibrating_command(cockpit *c, cockpit_command cmd)
{
    if (cmd == COCKPIT_CMD_GO) fly_calibration_key_press(&c->cal, FLY_CALIBRATION_ENTER);
    if (cmd == COCKPIT_CMD_BACK) fly_calibration_key_press(&c->cal, FLY_CALIBRATION_BACK);
    if (cmd == COCKPIT_CMD_ESCAPE) fly_calibration_key_press(&c->cal, FLY_CALIBRATION_CANCEL);
}

static void calibrating_update(cockpit *c, double dt)
{
    (void)dt;
    if (cockpit_collect(c, false) && cockpit_prepare(c)) { /* the first flight, meanwhile */
        cockpit_quit(c);
        return;
    }
    const fly_calibration_device dv = {
        .name = c->dev.name, .gamepad = c->dev.gamepad, .axes = c->dev.axes, .raw = c->dev.raw};
    const int st = fly_calibration_frame(&c->cal, &dv, &c->pic); /* draws the step */
    if (st == 0) return;
    /* Done (written or cancelled): fly with what there is. */
    if (st > 0) {
        c->res->calibrated = true;
        snprintf(c->res->calibration_path, sizeof c->res->calibration_path, "%s",
                 c->d->mapping_out);
        c->mapping = c->cal.result;
        if (c->ports.mapping &&
            c->ports.mapping(c->ports.ctx, &c->mapping, c->msg, sizeof c->msg)) {
            fprintf(stderr, "autorot fly: %s\n", c->msg);
            c->rc = 1;
            cockpit_quit(c);
            return;
        }
    }
    cockpit_go(c, c->briefed ? COCKPIT_SOLVING : COCKPIT_BRIEFING);
}

static int calibrating_draw(cockpit *c, cockpit_view *out)
{
    return show_picture(c, out);
}

/* ---- Flying, paused, landed ---------------------------------------------------------------- */

static void flying_command(cockpit *c, cockpit_command cmd)
{
    if (moved_on(c, cmd, false)) return;
    switch (cmd) {
    case COCKPIT_CMD_ESCAPE:
    case COCKPIT_CMD_PAUSE:
        cockpit_go(c, COCKPIT_PAUSED);
        break;
    case COCKPIT_CMD_FAIL:
        if (c->screen == COCKPIT_FLYING && c->fl.failure_source == RECORDING_FAILURE_KEY &&
            session_get_summary(c->fl.s)->failure_time_s < 0.0)
            session_trigger_failure(c->fl.s); /* at the start of the next step */
        break;
    default:
        break;
    }
}

static void flying_update(cockpit *c, double dt)
{
    cockpit_fly(c, dt);
}

static int flying_draw(cockpit *c, cockpit_view *out)
{
    return cockpit_flight_frame(c, out) < 0 ? -1 : 0;
}

static void paused_command(cockpit *c, cockpit_command cmd)
{
    if (!moved_on(c, cmd, true) && cmd == COCKPIT_CMD_PAUSE) cockpit_go(c, c->paused_from);
}

static void paused_update(cockpit *c, double dt)
{
    (void)dt;
    c->speed_wall_s = c->speed_flight_s = 0.0; /* the sim speed is measured flying only */
}

/* The verdict on the flight's last frame; the finish runs behind it. */
static void landed_update(cockpit *c, double dt)
{
    /* --clock steps: the verdict's seconds are frames, so that a test sees them. */
    c->fl.landed_s += steps_clock(c) ? 1.0 / FLY_STEPS_FPS : dt;
    if (c->fl.landed_s >= FLY_LANDED_S) cockpit_go(c, COCKPIT_DEBRIEF_COMPUTING);
}

/* ---- The debrief --------------------------------------------------------------------------- */

static void debrief_command(cockpit *c, cockpit_command cmd)
{
    if (!moved_on(c, cmd, true) && cmd == COCKPIT_CMD_PAGE && c->screen == COCKPIT_DEBRIEF &&
        c->fl.db.n_pages > 1)
        c->fl.page = (c->fl.page + 1) % c->fl.db.n_pages;
}

static const char *next_words(const cockpit *c)
{
    return c->L ? "R: fly it again     N: the next lesson     Q: quit"
                : "R: fly it again     N: the next scenario     Q: quit";
}

static void debrief_computing_update(cockpit *c, double dt)
{
    (void)dt;
    if (cockpit_collect(c, steps_clock(c))) cockpit_go(c, COCKPIT_DEBRIEF);
}

static int debrief_computing_draw(cockpit *c, cockpit_view *out)
{
    const double p = cockpit_progress(c);
    if (picture_stale(c, COCKPIT_DEBRIEF_COMPUTING * 1000 + (int)(100.0 * fmax(p, 0.0)))) {
        const session_summary *sum = session_get_summary(c->fl.s);
        char l0[COCKPIT_LINE];
        snprintf(l0, sizeof l0, "%s   %.140s", touchdown_verdict_name(sum->touchdown.verdict),
                 sum->touchdown.reason);
        const char *lines[2] = {l0, c->d->live_ghost
                                        ? "the flight re-planned from its recording: where a safe "
                                          "landing existed, and when it was lost"
                                    : c->L ? "the lesson's grade and the debrief figures"
                                           : "the debrief figures"};
        fly_screen_progress(&c->pic, "Debrief", lines, 2, p, next_words(c));
    }
    return show_picture(c, out);
}

static int debrief_draw(cockpit *c, cockpit_view *out)
{
    const cockpit_debrief *db = &c->fl.db;
    const int page = c->fl.page < db->n_pages ? c->fl.page : 0;
    if (db->page[page].px) {
        out->scene = false;
        out->picture = &db->page[page];
        return 0;
    }
    if (picture_stale(c, COCKPIT_DEBRIEF * 10)) { /* no pages: what the finish could not draw */
        const char *lines[] = {"the debrief's pages could not be drawn (see the messages)"};
        fly_screen_progress(&c->pic, "Debrief", lines, 1, -1.0, next_words(c));
    }
    return show_picture(c, out);
}

static int quit_draw(cockpit *c, cockpit_view *out)
{
    (void)c;
    (void)out;
    return 0;
}

/* ---- The table ------------------------------------------------------------------------------ */

static const cockpit_screen_def table[COCKPIT_SCREENS] = {
    [COCKPIT_BRIEFING] = {"briefing", briefing_command, briefing_update, briefing_draw},
    [COCKPIT_SOLVING] = {"solving", solving_command, solving_update, solving_draw},
    [COCKPIT_CALIBRATING] = {"calibrating", calibrating_command, calibrating_update,
                             calibrating_draw},
    [COCKPIT_FLYING] = {"flying", flying_command, flying_update, flying_draw},
    [COCKPIT_PAUSED] = {"paused", paused_command, paused_update, flying_draw},
    [COCKPIT_LANDED] = {"landed", flying_command, landed_update, flying_draw},
    [COCKPIT_DEBRIEF_COMPUTING] = {"debrief-computing", debrief_command, debrief_computing_update,
                                   debrief_computing_draw},
    [COCKPIT_DEBRIEF] = {"debrief", debrief_command, NULL, debrief_draw},
    [COCKPIT_QUIT] = {"quit", NULL, NULL, quit_draw},
};

const cockpit_screen_def *cockpit_screen_table(void)
{
    return table;
}
