/* test_live_ghost: the live ghost in-process (app/view/live_ghost.h, flight_view_capture_live):
 * the gauge's rules and the HUD's words for current, amber, lost, stale, failed and held plans
 * (render_hud_format); and a flight built to lose the safe landing
 * (tests/scenarios/late-collective.json: the collective held down, no flare), flown with the
 * deterministic planner until the loss: the ghost starts from the helicopter's position, its
 * HUD markers are the plan's controls now, and the loss is named with the state then.
 */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include <jansson.h>
#include <stdlib.h>

#include "app/debrief/debrief_figure.h"
#include "app/view/flight_view.h"
#include "app/view/live_ghost.h"
#include "input/pilots.h"
#include "render/render.h"
#include "sim/model/units.h"

/* The HUD's gauge strings for a plan as a frame shows it. */
static void gauge_text(const planner_plan *pl, bool failed, render_hud_text *t)
{
    render_frame f;
    memset(&f, 0, sizeof f);
    f.engine_failed = failed;
    flight_view_gauge_from_plan(pl, failed, &f.hud.gauge, &f.hud.gauge_e_star, &f.hud.gauge_failed);
    render_hud_format(&f, t);
}

static planner_plan plan_of(replan_status st, double e, bool stale)
{
    planner_plan p;
    memset(&p, 0, sizeof p);
    p.seq = 7;
    p.status = st;
    p.has_trajectory = true;
    p.stale = stale;
    p.e_star = e;
    p.age_s = stale ? 0.8 : 0.15;
    return p;
}

TEST(gauge_rules_and_words)
{
    render_hud_text t;
    planner_plan p = plan_of(REPLAN_OK, 0.42, false);
    gauge_text(&p, false, &t); /* before the failure: no gauge */
    CHECK_STR(t.gauge, "");
    gauge_text(NULL, true, &t); /* no planner yet */
    CHECK_STR(t.gauge, "E* ---");
    CHECK_STR(t.gauge_words, "E* UNKNOWN");
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* 0.42");
    CHECK_STR(t.gauge_words, "SAFE LANDING EXISTS");
    p.e_star = 0.85; /* amber from RENDER_GAUGE_AMBER_FROM (0.7) to 1 */
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge_words, "SAFE LANDING: LITTLE MARGIN");
    p.e_star = 1.37;
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* 1.37");
    CHECK_STR(t.gauge_words, "NO SAFE LANDING LEFT");
    /* A stale plan (older than max_age_s): no number, even though it still has one. */
    p = plan_of(REPLAN_OK, 0.42, true);
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* ---");
    CHECK_STR(t.gauge_words, "E* UNKNOWN");
    CHECK_STR(t.gauge_note, "no current plan");
    /* A failed re-plan (the planner keeps the last good trajectory, marked stale). */
    p = plan_of(REPLAN_FAILED, 0.42, true);
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* ---");
    CHECK_STR(t.gauge_note, "the re-plan failed");
    p = plan_of(REPLAN_BAD_STATE, 0.42, true);
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* ---");
    /* Too short to plan: the last plan held, its number while current, none once aged. */
    p = plan_of(REPLAN_TOO_SHORT, 0.61, false);
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* 0.61");
    CHECK_STR(t.gauge_words, "LAST PLAN KEPT");
    p = plan_of(REPLAN_TOO_SHORT, 0.61, true);
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* ---");
    CHECK_STR(t.gauge_words, "LAST PLAN KEPT");
    /* No safe landing by the height-rate bound, unsolved: its lower bound, as a live plan. */
    p = plan_of(REPLAN_LOST, 3.2, false);
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* 3.20");
    CHECK_STR(t.gauge_words, "NO SAFE LANDING LEFT");
    /* A hopeless re-plan that kept the last verdict: that plan, while current (its age), then
     * unknown like any plan. */
    p = plan_of(REPLAN_KEPT, 11.43, false);
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge, "E* 11.43");
    CHECK_STR(t.gauge_words, "NO SAFE LANDING LEFT");
    p = plan_of(REPLAN_KEPT, 11.43, true);
    gauge_text(&p, true, &t);
    CHECK_STR(t.gauge_words, "E* UNKNOWN");
    /* The telemetry columns say the same. */
    telemetry_gauge tg;
    p = plan_of(REPLAN_FAILED, 0.42, true);
    live_ghost_telemetry_gauge(&p, true, &tg);
    CHECK(isnan(tg.e_star));
    CHECK_STR(tg.plan_status, "failed");
    p = plan_of(REPLAN_OK, 0.42, false);
    live_ghost_telemetry_gauge(&p, true, &tg);
    CHECK(tg.e_star == 0.42 && tg.plan_age_s == 0.15);
    live_ghost_telemetry_gauge(NULL, false, &tg);
    CHECK(isnan(tg.e_star) && isnan(tg.plan_age_s));
    CHECK_STR(tg.plan_status, "none");
}

TEST(lost_verdicts_alone_are_words_of_their_own)
{
    /* Every re-plan answered "no safe landing" without a solve (the height-rate bound, or a
     * pilot's delay that ends on the ground): no plan was solved, but the loss is known from
     * the first on, and the words say so rather than "unknown". */
    live_ghost_stats st;
    memset(&st, 0, sizeof st);
    st.plans = st.lost_certified = 28;
    st.lost = st.lost_at_first_plan = true;
    st.lost_e_star = 13.0;
    st.e_star_min = st.e_star_max = st.e_star_last = NAN;
    char words[400];
    live_ghost_lost_words(&st, words, sizeof words);
    CHECK_STR(words, "no safe landing from the failure on (E* 13.00)");
    st.lost = st.lost_at_first_plan = false;
    st.lost_certified = 0;
    st.failed = 28;
    live_ghost_lost_words(&st, words, sizeof words);
    CHECK(strstr(words, "no re-plan was solved (28 of 28 failed)") == words);
}

/* The debrief figure with and without E*(t) (its panel, the loss's line, the words): both
 * draw, and they differ in more than a few pixels. */
static void check_debrief(const live_ghost *g, const telemetry_rows *rows, const session *s,
                          const scenario *sc)
{
    const int w = 900, h = 700, stride = 4 * w;
    uint8_t *a = calloc((size_t)stride * h, 1), *b = calloc((size_t)stride * h, 1);
    char msg[512], words[400];
    debrief_figure_def dd = {.rows = rows->rows,
                             .n_rows = rows->n,
                             .summary = session_get_summary(s),
                             .sc = sc,
                             .pilot_label = "schedule pilot"};
    CHECK_MSG(a && b && debrief_figure_draw(&dd, w, h, a, stride, msg, sizeof msg) == 0, "%s", msg);
    const live_ghost_stats *st = live_ghost_get_stats(g);
    dd.e_star_count = live_ghost_e_series(g, &dd.e_star_time_s, &dd.e_star);
    dd.safe_landing_lost_s = st->lost_at.t_s;
    live_ghost_lost_words(st, words, sizeof words);
    CHECK(strstr(words, "safe landing lost") == words);
    CHECK(dd.e_star_count > 20);
    CHECK_MSG(a && b && debrief_figure_draw(&dd, w, h, b, stride, msg, sizeof msg) == 0, "%s", msg);
    long differ = 0;
    for (long i = 0; a && b && i < (long)stride * h; i += 4) differ += memcmp(a + i, b + i, 4) != 0;
    CHECK_MSG(differ > 2000, "E*(t) changes only %ld pixels of the debrief", differ);
    free(a);
    free(b);
}

/* The late flare flown with the live ghost until the safe landing is lost (or 14 s). */
TEST(late_collective_loses_the_safe_landing)
{
    scenario *sc = calloc(1, sizeof *sc);
    file_error fe;
    char msg[1200];
    CHECK_MSG(scenario_load("tests/scenarios/late-collective.json", sc, &fe) == 0, "%s",
              file_error_format(&fe, msg, sizeof msg));
    pilot pl;
    CHECK(pilot_schedule_create(&pl, &sc->schedule, msg, sizeof msg) == 0);
    live_ghost *g = live_ghost_create(sc, PLANNER_DETERMINISTIC, msg, sizeof msg);
    CHECK_MSG(g != NULL, "%s", msg);
    CHECK(world_system_init() == 0);
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.pilot = &pl;
    telemetry_rows rows = {0};
    d.telemetry_every = 10;
    d.on_row = telemetry_rows_keep;
    d.row_ctx = &rows;
    session *s = g ? session_create(&d, msg, sizeof msg) : NULL;
    CHECK_MSG(s != NULL, "%s", msg);
    const flight_view_def vd = {.sc = sc};
    flight_view *v = flight_view_create(&vd, msg, sizeof msg);
    int hidden = 0, shown = 0, near = 0;
    double worst_dx = 0.0, worst_dh = 0.0;
    while (s && v) {
        const session_status st = session_step(s);
        if (st != SESSION_RUNNING || live_ghost_after_step(g, s)) break;
        const telemetry_row *r = session_last_row(s);
        const double t = r->time_since_failure_s;
        if (r->engine_failed == 0.0 || session_snapshot(s)->step % 50) continue;
        const planner_plan *p = live_ghost_latest(g, t);
        CHECK(flight_view_capture_live(v, s, p, live_ghost_x_at(g, p->state_time_s)) == 0);
        const flight_sample *smp = flight_view_sample(v, flight_view_count(v) - 1);
        if (p->seq == 0) {
            hidden += smp->ghost_hidden; /* before the first plan (its 0.1 s latency) */
            CHECK(smp->gauge == RENDER_GAUGE_UNKNOWN);
        } else if (p->has_trajectory && !p->stale) {
            shown += !smp->ghost_hidden;
            /* The HUD's ghost markers: the plan's controls now. */
            double x[TRAJ_NX], u[2];
            trajectory_sample(&p->traj, t, x, u);
            CHECK(smp->ghost_collective == heli_collective_position(&sc->heli, u[0]));
            CHECK(smp->ghost_cyclic == heli_cyclic_position(&sc->heli, u[1]));
            /* The plan starts from the helicopter's state at its state time, 0.1-0.2 s ago:
             * the two have flown apart at most by their accelerations' difference over that
             * age (a few m/s^2: centimetres), plus the plan's mesh (100 intervals over some
             * 10 s, its states linear between them: the height's error is w's change over an
             * interval times a fraction of it, decimetres). 2 m allows for both. */
            if (p->age_s <= 0.2 + 1e-9 && p->status == REPLAN_OK) {
                near++;
                worst_dx = fmax(worst_dx, fabs(smp->ghost_pose.x_m - smp->pose.x_m));
                worst_dh = fmax(worst_dh, fabs(smp->ghost_pose.height_m - smp->pose.height_m));
            }
        }
        if (live_ghost_get_stats(g)->lost || t > 14.0) break;
    }
    CHECK(hidden >= 1);
    CHECK(shown > 10);
    CHECK(near > 10);
    CHECK_MSG(worst_dx < 2.0 && worst_dh < 2.0, "ghost %.2f m along, %.2f m up from the helicopter",
              worst_dx, worst_dh);
    const live_ghost_stats *st = g ? live_ghost_get_stats(g) : NULL;
    if (st) {
        /* From 70 kt at 200 ft a safe landing exists at the failure (E* about 0.3: the
         * default's figure at 400 ft is 0.29), and is lost on the way down without a flare. */
        CHECK(st->e_star_first < 0.8);
        CHECK(st->lost);
        CHECK(!st->lost_at_first_plan);
        CHECK(st->lost_e_star > 1.0);
        printf("     lost at %.2f s, %.0f ft, %.0f kt, collective %.1f deg, cyclic %.1f deg, "
               "E* %.2f (%d plans, %d failed)\n",
               st->lost_at.t_s, units_ft(st->lost_at.height_m), units_kt(st->lost_at.u_mps),
               units_deg(st->lost_at.collective_rad), units_deg(st->lost_at.cyclic_rad),
               st->lost_e_star, st->plans, st->failed);
        /* Lost in the descent with the collective still down: below the start's 200 ft and
         * above the ground, before the schedule raises the collective (14 s). */
        CHECK(st->lost_at.height_m > 0.0 && units_ft(st->lost_at.height_m) < 200.0);
        CHECK(st->lost_at.t_s > 1.0 && st->lost_at.t_s < 14.0);
        CHECK_NEAR(units_deg(st->lost_at.collective_rad), 3.0, 0.01); /* the schedule's */
        json_t *j = live_ghost_lost_json(st, &sc->heli);
        CHECK(json_is_object(j));
        CHECK_NEAR(json_real_value(json_object_get(j, "height_ft")), units_ft(st->lost_at.height_m),
                   1e-9);
        CHECK(json_is_real(json_object_get(j, "speed_kt")));
        CHECK(json_is_real(json_object_get(j, "cyclic_deg")));
        json_decref(j);
        check_debrief(g, &rows, s, sc);
    }
    telemetry_rows_free(&rows);
    flight_view_destroy(v);
    session_destroy(s);
    world_system_close();
    live_ghost_destroy(g);
    pilot_destroy(&pl);
    free(sc);
}

int main(void)
{
    RUN(gauge_rules_and_words);
    RUN(lost_verdicts_alone_are_words_of_their_own);
    RUN(late_collective_loses_the_safe_landing);
    return TESTKIT_DONE();
}
