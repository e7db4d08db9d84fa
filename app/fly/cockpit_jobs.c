/* cockpit_jobs.c: the cockpit's background work (see cockpit_internal.h): the job that makes
 * the next flight ready (the ghost's solve, the live ghost's planner) and the job that finishes
 * a flight (its recording, its deterministic re-plan, its figures, its logbook entry), and
 * their collection on the window's thread. Each job works on its own record only; what it
 * says is kept in the record and printed when the model collects it. */
#define _POSIX_C_SOURCE 200809L
#include "app/fly/cockpit_internal.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app/cli/output.h"
#include "app/debrief/debrief_figure.h"
#include "app/lesson/lesson_fly.h"
#include "app/run/run_io.h"
#include "sim/base/clock.h"
#include "sim/model/units.h"
#include "sim/world/world.h"

/* ---- Making the next flight ready ---------------------------------------------------------- */

bool cockpit_ready(const cockpit *c)
{
    return c->opt_ready && (!c->d->live_ghost || c->lg_ready);
}

static void sleep_s(double s)
{
    struct timespec ts = {(time_t)s, (long)((s - floor(s)) * 1e9)};
    nanosleep(&ts, NULL);
}

static int prepare_run(job_ctx *ctx, void *arg)
{
    prepare_job *p = arg;
    live_ghost_destroy(p->retired); /* an unused one: joins its thread */
    p->retired = NULL;
    free(p->retired_sc);
    p->retired_sc = NULL;
    /* The test hook: a solve that takes long, in slices that heed the cancel. */
    const double t0 = clock_monotonic_s();
    for (double t = 0.0; t < p->slow_s && !job_cancelled(ctx); t = clock_monotonic_s() - t0) {
        job_set_progress(ctx, 0.5 * t / p->slow_s);
        sleep_s(0.01);
    }
    if (job_cancelled(ctx)) return 1;
    if (p->solve) {
        job_set_progress(ctx, 0.5);
        app_optimal_solve(&p->opt, p->sc, p->aero, p->rate_limits);
    }
    if (job_cancelled(ctx)) return 1;
    if (p->live) {
        job_set_progress(ctx, 0.95);
        p->lg = live_ghost_create(p->sc, p->mode, p->lg_msg, sizeof p->lg_msg);
    }
    return 0;
}

int cockpit_prepare(cockpit *c)
{
    if (c->job || cockpit_ready(c)) return 0;
    prepare_job *p = calloc(1, sizeof *p);
    if (!p) {
        fprintf(stderr, "autorot fly: out of memory\n");
        c->rc = 1;
        return -1;
    }
    const fly_def *d = c->d;
    p->sc = c->sc;
    p->aero = d->aero;
    p->solve = !c->opt_ready;
    p->rate_limits = d->rate_limits;
    p->live = d->live_ghost && !c->lg_ready;
    p->mode =
        d->clock == FLY_CLOCK_STEPS && !d->async_gauge ? PLANNER_DETERMINISTIC : PLANNER_ASYNC;
    p->slow_s = p->solve ? d->slow_solve_s : 0.0;
    if (p->live) { /* one made for a flight that was never flown (N from the briefing) */
        p->retired = c->lg;
        c->lg = NULL;
    }
    p->retired_sc = c->retired_sc;
    c->retired_sc = NULL;
    if (p->solve) fprintf(stderr, "autorot fly: solving the optimal landing (the ghost)...\n");
    c->job = job_start(c->runner, "prepare", prepare_run, p);
    if (!c->job) {
        fprintf(stderr, "autorot fly: out of memory\n");
        c->lg = p->retired;
        c->retired_sc = p->retired_sc;
        free(p);
        c->rc = 1;
        return -1;
    }
    c->pj = p;
    c->job_kind = COCKPIT_JOB_PREPARE;
    return 0;
}

static void prepare_collect(cockpit *c)
{
    prepare_job *p = c->pj;
    if (p->opt.attempted) {
        app_optimal_free(&c->opt);
        c->opt = p->opt; /* taken */
        c->opt_ready = true;
        app_optimal_report(&c->opt, "fly", ": flying without a ghost");
    }
    if (job_result(c->job) == 0 && p->live) {
        c->lg = p->lg;
        c->lg_ready = true;
        if (!c->lg) fprintf(stderr, "autorot fly: no live ghost: %s\n", p->lg_msg);
    } else {
        live_ghost_destroy(p->lg);
    }
    free(p);
    c->pj = NULL;
}

/* ---- Finishing a flight -------------------------------------------------------------------- */

static void say(finish_job *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void say(finish_job *f, const char *fmt, ...)
{
    if (f->n_msg >= (int)(sizeof f->msg / sizeof f->msg[0])) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(f->msg[f->n_msg++], sizeof f->msg[0], fmt, ap);
    va_end(ap);
}

typedef struct replan_hooks_ctx {
    job_ctx *ctx;
    double lo, hi; /* the part of the job's progress the re-plan takes */
} replan_hooks_ctx;

static void replan_progress(void *ctx, double fraction)
{
    replan_hooks_ctx *h = ctx;
    job_set_progress(h->ctx, h->lo + (h->hi - h->lo) * fraction);
}

static bool replan_cancelled(void *ctx)
{
    return job_cancelled(((replan_hooks_ctx *)ctx)->ctx);
}

static int draw_time_figure(const void *ctx, int w, int h, uint8_t *px, int stride, char *msg,
                            size_t msg_size)
{
    return debrief_figure_draw(ctx, w, h, px, stride, msg, msg_size);
}

static int draw_flare_figure(const void *ctx, int w, int h, uint8_t *px, int stride, char *msg,
                             size_t msg_size)
{
    return flare_debrief_figure_draw(ctx, w, h, px, stride, msg, msg_size);
}

static bool picture_alloc(fly_picture *p, int w, int h)
{
    p->width = w;
    p->height = h;
    p->stride = 4 * w;
    p->px = calloc((size_t)p->stride * (size_t)h, 1);
    return p->px != NULL;
}

/* The keys under a debrief page (D the next page's name when there are more). */
static void page_keys(const finish_job *f, const char *next_page, char *out, size_t size)
{
    char next[LESSON_NAME_MAX + 64];
    if (f->L)
        snprintf(next, sizeof next, "N: the next lesson, %s (%d of %d)", f->next_name,
                 f->scen_index + 2 > f->scen_count ? 1 : f->scen_index + 2, f->scen_count);
    else
        snprintf(next, sizeof next, "N: the next scenario (%d of %d)", f->scen_index + 1,
                 f->scen_count);
    snprintf(out, size, "%s%s%sR: fly it again    %s    Q: quit", next_page ? "D: " : "",
             next_page ? next_page : "", next_page ? "    " : "", next);
}

/* A number of the grade as text: "0.635 s", "none" (null). */
static void grade_value(const json_t *v, const char *unit, char *out, size_t size)
{
    if (!json_is_number(v)) {
        snprintf(out, size, "none");
        return;
    }
    snprintf(out, size, "%.4g%s%s", json_number_value(v), unit && unit[0] ? " " : "",
             unit ? unit : "");
}

static const char *met_word(const json_t *met)
{
    return json_is_true(met) ? "met" : json_is_false(met) ? "MISSED" : "not graded";
}

static int met_mark(const json_t *met)
{
    return json_is_true(met) ? 1 : json_is_false(met) ? 0 : -1;
}

/* The lesson's page: the grade (lesson_grade's object) standard by standard, the gates and the
 * ending, the overall grade on its scale, the tips. */
static void draw_grade_page(finish_job *f, const json_t *g, fly_picture *pic, const char *keys)
{
    enum { ROWS = LESSON_STANDARDS_MAX + LESSON_GATES_MAX + 1 };
    char cells[ROWS][4][COCKPIT_LINE]; /* 17 kB: the job's thread's stack */
    fly_page_row rows[ROWS];
    int n = 0;
    const json_t *ss = json_object_get(g, "standards");
    for (size_t i = 0; i < json_array_size(ss) && n < ROWS; i++, n++) {
        const json_t *st = json_array_get(ss, i);
        const json_t *tol = json_object_get(st, "tolerance");
        snprintf(cells[n][0], COCKPIT_LINE, "%s", met_word(json_object_get(st, "met")));
        snprintf(cells[n][1], COCKPIT_LINE, "%.80s",
                 json_string_value(json_object_get(st, "name")));
        grade_value(json_object_get(st, "measured"), json_string_value(json_object_get(st, "unit")),
                    cells[n][2], COCKPIT_LINE);
        snprintf(cells[n][3], COCKPIT_LINE, "%.100s",
                 json_string_value(json_object_get(tol, "text")));
        rows[n].mark = met_mark(json_object_get(st, "met"));
    }
    const json_t *gs = json_object_get(g, "gates");
    for (size_t i = 0; i < json_array_size(gs) && n < ROWS; i++, n++) {
        const json_t *gt = json_array_get(gs, i);
        const bool reached = json_is_true(json_object_get(gt, "reached"));
        snprintf(cells[n][0], COCKPIT_LINE, "%s", met_word(json_object_get(gt, "met")));
        snprintf(cells[n][1], COCKPIT_LINE, "%.80s",
                 json_string_value(json_object_get(gt, "name")));
        snprintf(cells[n][2], COCKPIT_LINE, "%s",
                 !reached                                           ? "not reached"
                 : json_is_true(json_object_get(gt, "inside"))      ? "inside"
                 : json_is_true(json_object_get(gt, "went_around")) ? "outside, went around"
                                                                    : "outside");
        snprintf(cells[n][3], COCKPIT_LINE, "%s",
                 reached ? (json_is_true(json_object_get(gt, "inside")) ? "continue" : "go around")
                         : "");
        rows[n].mark = met_mark(json_object_get(gt, "met"));
    }
    const json_t *end = json_object_get(g, "ending");
    if (json_is_object(end) && n < ROWS) {
        snprintf(cells[n][0], COCKPIT_LINE, "%s", met_word(json_object_get(end, "met")));
        snprintf(cells[n][1], COCKPIT_LINE, "the ending");
        snprintf(cells[n][2], COCKPIT_LINE, "%.40s (%.20s)",
                 json_string_value(json_object_get(end, "flown")),
                 json_string_value(json_object_get(end, "verdict")));
        snprintf(cells[n][3], COCKPIT_LINE, "%.60s",
                 json_string_value(json_object_get(end, "expected")));
        rows[n].mark = met_mark(json_object_get(end, "met"));
        n++;
    }
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 4; k++) rows[i].cell[k] = cells[i][k];
    char tips[LESSON_TIPS_MAX][COCKPIT_LINE];
    const char *notes[LESSON_TIPS_MAX];
    const json_t *ts = json_object_get(g, "tips");
    int nt = 0;
    for (size_t i = 0; i < json_array_size(ts) && nt < LESSON_TIPS_MAX; i++, nt++) {
        snprintf(tips[nt], sizeof tips[nt], "Tip: %.190s",
                 json_string_value(json_array_get(ts, i)));
        notes[nt] = tips[nt];
    }
    const int grade = (int)json_integer_value(json_object_get(g, "grade"));
    const bool passed = json_is_true(json_object_get(g, "passed"));
    char title[COCKPIT_LINE], sub[2 * COCKPIT_LINE];
    snprintf(title, sizeof title, "Grade %d: %.80s, %s", grade,
             json_string_value(json_object_get(g, "grade_words")),
             passed ? "passed" : "not passed");
    snprintf(sub, sizeof sub, "%.120s, on %.230s", f->L->title, LESSON_GRADE_SCALE);
    char sub_lines[3][COCKPIT_LINE];
    const int n_sub = fly_screen_wrap(sub, f->width >= 1200 ? 115 : 80, sub_lines, 3);
    const char *lines[3];
    for (int i = 0; i < n_sub; i++) lines[i] = sub_lines[i];
    const fly_page page = {.title = title,
                           .title_mark = passed ? 1 : 0,
                           .lines = lines,
                           .n_lines = n_sub,
                           .head = {"", "standard", "measured", "tolerance"},
                           .col_x = {0.04, 0.15, 0.45, 0.63},
                           .rows = rows,
                           .n_rows = n,
                           .notes = notes,
                           .n_notes = nt,
                           .keys = keys};
    fly_screen_page(pic, &page);
}

/* The debrief's pages for the screen: a lesson's grade (g), then the figures over most of the
 * window and a band of text (the verdict, the touchdown, the optimum, the safe landing, the
 * keys). */
static void draw_pages(finish_job *f, const debrief_figure_def *dd, const flare_debrief *fd,
                       const char *words, const json_t *g)
{
    const session_summary *sum = &f->sum;
    const touchdown_result *td = &sum->touchdown;
    const bool flare = fd && flare_debrief_count(fd) == 1;
    enum { GRADE, TIMES, FLARE };
    static const char *const names[] = {"the grade", "the time histories", "the flare"};
    int kinds[COCKPIT_DEBRIEF_PAGES], n_pages = 0;
    if (g) kinds[n_pages++] = GRADE;
    kinds[n_pages++] = TIMES;
    if (flare) kinds[n_pages++] = FLARE;
    char keys[COCKPIT_LINE];
    for (int page = 0; page < n_pages; page++) {
        if (!picture_alloc(&f->db.page[page], f->width, f->height)) {
            say(f, "out of memory for the debrief's page");
            return;
        }
        f->db.n_pages = page + 1;
        const int kind = kinds[page];
        page_keys(f, n_pages > 1 ? names[kinds[(page + 1) % n_pages]] : NULL, keys, sizeof keys);
        if (kind == GRADE) {
            draw_grade_page(f, g, &f->db.page[page], keys);
            continue;
        }
        char l[7][COCKPIT_LINE];
        int n = 0;
        snprintf(l[n++], sizeof l[0], "%s   %.140s", touchdown_verdict_name(td->verdict),
                 td->reason);
        char m[256] = "";
        if (kind == FLARE) {
            /* The flare's first sentence (the collective flare against the optimum's) under the
             * figure, which has the whole paragraph. */
            char first[600];
            snprintf(first, sizeof first, "%.590s", flare_debrief_words(fd, 0));
            char *stop = strstr(first, ". ");
            if (stop) stop[1] = '\0';
            n += fly_screen_wrap(first, f->width >= 1200 ? 130 : 90, l + n, 2);
        } else {
            if (td->verdict != TOUCHDOWN_NONE)
                snprintf(l[n++], sizeof l[0],
                         "touchdown %.1f s after the failure: %.1f ft/s down, %.0f kt, pitch "
                         "%+.1f deg, rotor %.0f %%, ellipse E = %.2f",
                         sum->failure_time_s >= 0 ? td->t_s - sum->failure_time_s : NAN,
                         units_ft(td->w_mps), units_kt(td->u_mps), units_deg(td->pitch_rad),
                         100.0 * td->omega_rad_s / f->sc->heli.rotor_speed_rad_s, td->ellipse);
            else
                snprintf(l[n++], sizeof l[0], "no touchdown: %.140s", sum->message);
            if (f->opt->usable)
                snprintf(l[n++], sizeof l[0],
                         "the optimal landing: %.1f ft/s down, %.0f kt, E = %.2f",
                         units_ft(f->opt->so.landing.ocp.touchdown_w_mps),
                         units_kt(f->opt->so.landing.ocp.touchdown_u_mps),
                         f->opt->so.landing.ocp.objective);
            else
                snprintf(l[n++], sizeof l[0], "no optimal landing to compare with");
            if (words && words[0]) {
                char w[2][COCKPIT_LINE];
                const int k = fly_screen_wrap(words, f->width >= 1200 ? 140 : 95, w, 2);
                for (int i = 0; i < k; i++)
                    snprintf(l[n++], sizeof l[0], "%s%.180s", i ? "" : "live ghost: ", w[i]);
            }
        }
        snprintf(l[n++], sizeof l[0], "%s", keys);
        const char *lines[7];
        for (int i = 0; i < n; i++) lines[i] = l[i];
        if (kind == TIMES)
            (void)fly_screen_figure(&f->db.page[page], draw_time_figure, dd, lines, n, m, sizeof m);
        else
            (void)fly_screen_figure(&f->db.page[page], draw_flare_figure, fd, lines, n, m,
                                    sizeof m);
    }
}

/* The lesson's grade of the flight from its recording into the summary ("lesson", the object
 * `autorot grade` gives for it; "lesson_grading" says how it went). Returns the object (the
 * summary's) or NULL. */
static const json_t *grade_flight(finish_job *f, json_t *o, bool recorded)
{
    const char *state = "done";
    char m[COCKPIT_MSG_MAX] = "";
    json_t *g = NULL;
    if (!f->complete) {
        state = "not run (the flight was not finished)";
    } else if (!recorded) {
        state = "not run (no recording)";
    } else {
        file_error ferr;
        int rc = world_thread_init() ? -1 : 0;
        if (rc)
            snprintf(m, sizeof m, "cannot set ODE up on the background thread");
        else
            rc = lesson_grade_recording(f->L, f->sc, f->d->aero, f->entry.recording,
                                        lesson_needs_optimum(f->L) ? f->opt : NULL, &g, &ferr, m,
                                        sizeof m);
        world_thread_close();
        if (rc == 2)
            snprintf(m, sizeof m, "%.900s:%d: %.100s: %.500s", ferr.file, ferr.line, ferr.field,
                     ferr.message);
        if (rc) {
            state = "failed";
            say(f, "the lesson's grade of %s: %s", f->entry.recording, m);
            f->rc = 1;
        }
    }
    json_object_set_new(o, "lesson_grading", json_string(state));
    if (m[0]) json_object_set_new(o, "lesson_grading_error", json_string(m));
    if (!g) return NULL;
    json_object_set_new(o, "lesson", g);
    return g;
}

static int finish_run(job_ctx *ctx, void *arg)
{
    finish_job *f = arg;
    json_t *o = f->summary;
    /* The flight's live ghost first: its thread joined, no other solve runs from here on. */
    live_ghost_destroy(f->retired);
    f->retired = NULL;
    job_set_progress(ctx, 0.05);
    /* The recording: complete, or left partial (replays what it holds). */
    bool recorded = false;
    if (f->rec_open) {
        f->rec_open = false;
        if (f->complete) {
            if (recording_writer_commit(&f->rw)) {
                char m[1200];
                say(f, "%s", atomic_file_message(&f->rw.f, m, sizeof m));
                json_object_set_new(o, "recording_error", json_string(m));
                f->rc = 1;
            } else {
                recorded = true;
            }
        } else {
            /* An unfinished flight's recording is left partial; a write that failed (a full
             * disk) is said all the same. */
            const bool cut = f->rw.f.fp && (fflush(f->rw.f.fp) != 0 || ferror(f->rw.f.fp));
            const int cut_errno = errno;
            recording_writer_abort(&f->rw);
            if (cut) {
                say(f, "the recording was cut short: a write failed (%s)", strerror(cut_errno));
                f->rc = 1;
            }
        }
    }
    if (f->d->record_path) {
        char m[1200];
        if (logbook_copy(f->entry.recording, f->d->record_path, m, sizeof m)) {
            say(f, "%s", m);
            f->rc = 1;
        }
    }
    /* A lesson's grade: the recording flown again and graded as `autorot grade --pilot
     * recorded:` does (quick, never cancelled: the logbook gets it whatever the trainee does). */
    const json_t *grade = f->L ? grade_flight(f, o, recorded) : NULL;
    job_set_progress(ctx, 0.1);
    /* The debrief's E*(t) and safe landing: the flight's own recording re-planned, as `autorot
     * sim --pilot recorded:REC --live-ghost` does. */
    live_replan rp = {0};
    const char *state = "done";
    char state_msg[COCKPIT_MSG_MAX] = "";
    bool have_rp = false;
    if (!f->d->live_ghost) {
        state = "off (no live ghost)";
    } else if (!f->complete) {
        state = "not run (the flight was not finished)";
    } else if (!f->failed) {
        state = "not run (no power failure)";
    } else if (!recorded) {
        state = "not run (no recording)";
    } else if (job_cancelled(ctx)) {
        state = "cancelled";
    } else {
        replan_hooks_ctx hc = {.ctx = ctx, .lo = 0.1, .hi = 0.85};
        const live_replan_hooks hooks = {
            .ctx = &hc, .progress = replan_progress, .cancelled = replan_cancelled};
        file_error ferr;
        int rc = world_thread_init() ? -1 : 0;
        if (rc)
            snprintf(state_msg, sizeof state_msg, "cannot set ODE up on the background thread");
        else
            rc = live_replan_recording(f->sc, f->d->aero, f->entry.recording, &hooks, &rp, &ferr,
                                       state_msg, sizeof state_msg);
        world_thread_close();
        if (rc == 0) {
            have_rp = true;
        } else if (rc == 1) {
            state = "cancelled";
        } else {
            if (rc == 2)
                snprintf(state_msg, sizeof state_msg, "%.900s:%d: %.100s: %.500s", ferr.file,
                         ferr.line, ferr.field, ferr.message);
            state = "failed";
            say(f, "the debrief's re-plan of %s: %s", f->entry.recording, state_msg);
            f->rc = 1;
        }
    }
    char words[600] = "";
    if (have_rp) {
        live_ghost_summary_add(rp.ghost, o);
        live_ghost_lost_words(live_ghost_get_stats(rp.ghost), words, sizeof words);
        json_object_set_new(o, "safe_landing_replan_same_flight",
                            json_boolean(rp.summary.telemetry_hash == f->sum.telemetry_hash &&
                                         rp.summary.steps == f->sum.steps));
        if (rp.summary.telemetry_hash != f->sum.telemetry_hash)
            say(f, "the re-plan of %s flew another flight (telemetry hash differs)",
                f->entry.recording);
    }
    json_object_set_new(o, "safe_landing_replan", json_string(state));
    if (state_msg[0]) json_object_set_new(o, "safe_landing_replan_error", json_string(state_msg));
    f->cancelled = job_cancelled(ctx);
    job_set_progress(ctx, 0.85);
    /* The figures: the time histories with E*(t), and the flare against the optimum's. */
    debrief_figure_def dd = {.rows = f->rows.rows,
                             .n_rows = f->rows.n,
                             .summary = &f->sum,
                             .sc = f->sc,
                             .pilot_label = "trainee",
                             .optimal = f->opt->usable ? &f->opt->so.landing.traj : NULL,
                             .optimal_height_at_failure_m = f->opt->so.height_at_failure_m,
                             .safe_landing_lost_s = NAN};
    if (have_rp) {
        const live_ghost_stats *ls = live_ghost_get_stats(rp.ghost);
        dd.e_star_count = live_ghost_e_series(rp.ghost, &dd.e_star_time_s, &dd.e_star);
        dd.safe_landing_lost_s = ls->lost ? ls->lost_at.t_s : NAN;
        dd.unknown_from_s = ls->unknown_from_s;
        dd.unknown_to_s = ls->unknown_to_s;
        dd.unknown_count = ls->n_unknown;
    }
    char errors[2 * COCKPIT_MSG_MAX] = "";
    json_t *dj = json_null(), *dfj = json_null();
    flare_debrief *fd = NULL;
    const bool figures = f->failed && f->complete && !f->cancelled;
    if (figures) {
        char m[COCKPIT_MSG_MAX];
        if (debrief_figure_write(&dd, f->entry.debrief, m, sizeof m) == 0) {
            json_decref(dj);
            dj = json_string(f->entry.debrief);
        } else {
            say(f, "the debrief figure: %s", m);
            snprintf(errors, sizeof errors, "%s", m);
            f->rc = 1;
        }
        fd = flare_debrief_create(f->sc, f->opt->usable ? &f->opt->so.landing.traj : NULL,
                                  f->opt->so.height_at_failure_m, m, sizeof m);
        if (fd &&
            flare_debrief_add(fd, "trainee", f->rows.rows, f->rows.n, &f->sum, m, sizeof m) == 0) {
            json_t *fj = flare_debrief_flight_json(fd, 0);
            if (fj) json_object_set_new(o, "flare", fj);
            if (flare_debrief_figure_write(fd, f->entry.debrief_flare, m, sizeof m) == 0) {
                json_decref(dfj);
                dfj = json_string(f->entry.debrief_flare);
            } else {
                say(f, "the flare figure: %s", m);
                const size_t k = strlen(errors);
                snprintf(errors + k, sizeof errors - k, "%s%s", k ? "; " : "", m);
                f->rc = 1;
            }
        } else {
            say(f, "the flare debrief: %s", m); /* nothing to measure: not an output lost */
        }
    }
    json_object_set_new(o, "debrief", dj);
    json_object_set_new(o, "debrief_flare", dfj);
    if (errors[0]) json_object_set_new(o, "debrief_error", json_string(errors));
    job_set_progress(ctx, 0.95);
    /* The pages the screen shows. */
    if (f->complete && !f->cancelled) {
        draw_pages(f, &dd, fd, words, grade);
        snprintf(f->db.words, sizeof f->db.words, "%s", words);
        f->db.ready = true;
    }
    flare_debrief_destroy(fd);
    live_replan_free(&rp);
    /* The logbook's entry, whatever happened above (its recording stored by its hash: read by
     * nothing here after this). */
    char m[COCKPIT_MSG_MAX];
    if (fly_logbook_flight_finish(f->lb, &f->entry, o, m, sizeof m)) {
        say(f, "%s", m);
        f->rc = 1;
    }
    return f->rc;
}

int cockpit_finish_hand_over(cockpit *c, json_t *summary)
{
    cockpit_flight *fl = &c->fl;
    /* One job at a time (the model starts no flight while one runs: this is a safeguard). */
    cockpit_collect(c, true);
    finish_job *f = calloc(1, sizeof *f);
    if (!f) {
        fprintf(stderr, "autorot fly: out of memory finishing the flight\n");
        json_decref(summary);
        return -1;
    }
    f->d = c->d;
    f->sc = c->sc;
    f->L = c->L;
    f->opt = &c->opt;
    f->lb = c->d->logbook;
    f->entry = fl->entry;
    f->rw = fl->rw; /* the recorder points to fl->rw, but the session flies no more */
    f->rec_open = fl->rec_open;
    fl->rec_open = false;
    f->complete = fl->complete;
    f->rows = fl->rows;
    memset(&fl->rows, 0, sizeof fl->rows);
    f->sum = *session_get_summary(fl->s);
    f->failed = f->sum.failure_time_s >= 0.0;
    f->retired = c->lg;
    c->lg = NULL;
    c->lg_ready = false;
    f->summary = summary;
    f->scen_index = c->cur;
    f->scen_count = c->n_scen;
    if (c->L) { /* the next lesson's name, from its file's: scenarios/lessons/NAME.json */
        const char *p = c->scen[(c->cur + 1) % c->n_scen], *at = NULL;
        for (const char *q = strstr(p, "/lessons/"); q; q = strstr(q + 1, "/lessons/")) at = q;
        const char *slash = strrchr(p, '/');
        const char *name = at ? at + 9 : (slash ? slash + 1 : p);
        const size_t len = strlen(name);
        snprintf(f->next_name, sizeof f->next_name, "%.*s",
                 (int)(len > 5 && !strcmp(name + len - 5, ".json") ? len - 5 : len), name);
    }
    f->width = c->d->width;
    f->height = c->d->height;
    job *j = job_start(c->runner, "finish", finish_run, f);
    if (!j) {
        fprintf(stderr, "autorot fly: out of memory finishing the flight\n");
        if (f->rec_open) recording_writer_abort(&f->rw);
        live_ghost_destroy(f->retired);
        telemetry_rows_free(&f->rows);
        json_decref(f->summary);
        free(f);
        return -1;
    }
    c->job = j;
    c->fj = f;
    c->job_kind = COCKPIT_JOB_FINISH;
    return 0;
}

static void finish_collect(cockpit *c)
{
    finish_job *f = c->fj;
    for (int i = 0; i < f->n_msg; i++) fprintf(stderr, "autorot fly: %s\n", f->msg[i]);
    if (f->rc && c->rc == 0) c->rc = 1;
    while (fly_logbook_take_error(c->d->logbook, c->msg, sizeof c->msg)) {
        fprintf(stderr, "autorot fly: the logbook: %s\n", c->msg);
        if (c->rc == 0) c->rc = 1;
    }
    fly_result *r = c->res;
    json_decref(r->last_flight);
    r->last_flight = f->summary; /* taken */
    r->flights++;
    snprintf(r->recording, sizeof r->recording, "%s",
             c->d->record_path ? c->d->record_path : f->entry.recording);
    fprintf(stderr, "autorot fly: %s flight: %s (%s)\n", f->complete ? "a" : "an unfinished",
            touchdown_verdict_name(f->sum.touchdown.verdict), f->entry.recording);
    if (f->db.words[0]) fprintf(stderr, "autorot fly: the live ghost: %s\n", f->db.words);
    if (c->fl.phase == FLIGHT_ENDED) {
        cockpit_debrief_free(&c->fl.db);
        c->fl.db = f->db; /* taken */
    } else {
        cockpit_debrief_free(&f->db);
    }
    telemetry_rows_free(&f->rows);
    free(f);
    c->fj = NULL;
}

bool cockpit_collect(cockpit *c, bool wait)
{
    if (!c->job) return true;
    if (!job_done(c->job)) {
        if (!wait) return false;
        job_wait(c->job);
    }
    if (c->job_kind == COCKPIT_JOB_PREPARE)
        prepare_collect(c);
    else
        finish_collect(c);
    job_release(c->job);
    c->job = NULL;
    c->job_kind = COCKPIT_JOB_NONE;
    return true;
}

void cockpit_debrief_free(cockpit_debrief *db)
{
    for (int i = 0; i < COCKPIT_DEBRIEF_PAGES; i++) free(db->page[i].px);
    memset(db, 0, sizeof *db);
}
