/* test_cockpit: the cockpit model (app/fly/cockpit.h) driven headless, with no SDL linked (a
 * second ctest entry checks that the executable needs no SDL library), through every screen:
 * the calibration walked through with a made-up joystick's raw axes (its file written and the
 * new mapping handed to the shell's port), the briefing, the next scenario from it, solving,
 * flying, paused and back, the verdict, the debrief being computed and shown (its pages), R
 * (solving again, a second flight) and N in flight (that flight abandoned) onto a scenario of
 * the list that does not load: exit status 2. A second run quits from the solving screen at
 * once. The logbook's entries are read back: the finished flight's carries the deterministic
 * re-plan of its own recording ("done", the same flight, words that never claim "throughout"
 * when a re-plan failed), the abandoned one says why it has none.
 *
 * A lesson (straight-in, from the syllabus): its briefing, the flight with the controls held
 * (the entry never made: the late-entry callout on the HUD, its chime through the sound port,
 * then a crash 29.6 s after the failure), the graded debrief page first (D through the others),
 * the summary's grade byte for byte what app/lesson's grade of the recording gives (what
 * `autorot grade --pilot recorded:` prints), the logbook's grade rows; R flies it again, N from
 * the flight goes to the syllabus's next lesson's briefing, whose unannounced failure comes at
 * the lesson's draw of the seed.
 *
 * --clock steps, so that screens waiting for the background job wait within their frame: the
 * screens come in the same order on any machine. The flight is scenarios/level-40kt-100ft.json
 * with the controls left at the trim (a held collective: a crash 7 s after the failure, the
 * safe landing lost within the first second), no ghost drawn (its solve is not this test's)
 * but the live ghost re-planned every 0.1 s: about 70 re-plans of some 11 iterations in flight
 * and as many again in the debrief's re-plan (8-10 s on the loaded development machine). */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include <dirent.h>
#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "app/fly/cockpit.h"
#include "app/fly/logbook.h"
#include "app/lesson/lesson_fly.h"
#include "app/lesson/lesson_grade.h"
#include "app/lesson/lesson_list.h"
#include "app/lesson/lesson_open.h"
#include "input/mapping.h"
#include "logbook/logbook.h"
#include "sim/files/scenario.h"
#include "sim/world/world.h"

static char tmp[256];

typedef struct fake_shell {
    int controls_reset, helicopter, mapping, sound_flight, sound_update, sound_command, sound_cue;
    input_mapping got_mapping;
    cockpit_devices dev;
} fake_shell;

static void f_controls_reset(void *ctx)
{
    ((fake_shell *)ctx)->controls_reset++;
}

static int f_helicopter(void *ctx, const heli_params *h, char *msg, size_t n)
{
    (void)h, (void)msg, (void)n;
    ((fake_shell *)ctx)->helicopter++;
    return 0;
}

static int f_mapping(void *ctx, const input_mapping *m, char *msg, size_t n)
{
    (void)msg, (void)n;
    fake_shell *s = ctx;
    s->mapping++;
    s->got_mapping = *m;
    return 0;
}

static void f_sound_flight(void *ctx, const heli_params *h, double t)
{
    (void)h, (void)t;
    ((fake_shell *)ctx)->sound_flight++;
}

static void f_sound_update(void *ctx, const session *s, bool active)
{
    (void)s, (void)active;
    ((fake_shell *)ctx)->sound_update++;
}

static void f_sound_command(void *ctx, cockpit_command cmd, double t)
{
    (void)cmd, (void)t;
    ((fake_shell *)ctx)->sound_command++;
}

static void f_sound_cue(void *ctx, double t)
{
    (void)t;
    ((fake_shell *)ctx)->sound_cue++;
}

static cockpit_ports ports_for(fake_shell *s)
{
    return (cockpit_ports){.ctx = s,
                           .controls_reset = f_controls_reset,
                           .helicopter = f_helicopter,
                           .mapping = f_mapping,
                           .sound_flight = f_sound_flight,
                           .sound_update = f_sound_update,
                           .sound_command = f_sound_command,
                           .sound_cue = f_sound_cue};
}

/* One frame as the shell makes it: the devices, the update, the draw. */
typedef struct driver {
    cockpit *c;
    fake_shell *sh;
    long frames;
    bool seen[COCKPIT_SCREENS];
    bool scene_drawn, picture_drawn;
    const fly_picture *picture; /* the last frame's, if a picture */
    char callouts[2048];        /* every callout the HUD showed, once each, "|"-separated */
    long callout_frames;
} driver;

static void frame(driver *d)
{
    cockpit_set_devices(d->c, &d->sh->dev);
    cockpit_advance(d->c, 1.0 / 60.0, (double)d->frames / 60.0);
    d->seen[cockpit_screen_now(d->c)] = true;
    cockpit_view v;
    CHECK(cockpit_draw(d->c, &v) == 0);
    d->picture = NULL;
    if (v.scene) {
        d->scene_drawn = true;
        if (v.frame.hud.callout_count > 0) d->callout_frames++;
        for (int i = 0; i < v.frame.hud.callout_count; i++) {
            const char *t = v.frame.hud.callouts[i].text;
            const size_t n = strlen(d->callouts);
            if (!strstr(d->callouts, t) && n + strlen(t) + 2 < sizeof d->callouts)
                snprintf(d->callouts + n, sizeof d->callouts - n, "%s|", t);
        }
    }
    if (!v.scene && v.picture) {
        d->picture_drawn = true;
        d->picture = v.picture;
        CHECK(v.picture->px && v.picture->width == 320 && v.picture->height == 180);
    }
    d->frames++;
}

static void command(driver *d, cockpit_command cmd)
{
    cockpit_handle(d->c, cmd);
    d->seen[cockpit_screen_now(d->c)] = true;
}

/* Frames until the screen is s (at most n). */
static bool frames_until(driver *d, cockpit_screen s, int n)
{
    for (int i = 0; i < n && cockpit_screen_now(d->c) != s; i++) frame(d);
    return cockpit_screen_now(d->c) == s;
}

static void copy_file(const char *from, const char *to)
{
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "cp '%s' '%s'", from, to);
    CHECK(system(cmd) == 0);
}

/* The logbook's flights' summaries, oldest first (the logbook room's API). */
static int summaries(const char *file, json_t **out, int max)
{
    logbook_def d;
    logbook_def_default(&d);
    d.path = file;
    d.create = false;
    logbook_error err;
    logbook *lb = logbook_open(&d, &err);
    CHECK_MSG(lb != NULL, "%s", err.message);
    if (!lb) return 0;
    logbook_flight *fl = NULL;
    long n = 0;
    const logbook_filter f = {0};
    CHECK(logbook_list(lb, &f, &fl, &n, &err) == 0);
    int m = 0;
    for (long i = 0; i < n && m < max; i++) {
        logbook_flight one;
        char *text = NULL;
        if (logbook_get(lb, fl[i].id, &one, &text, &err) == 0 && text) {
            json_error_t je;
            out[m] = json_loads(text, 0, &je);
            if (out[m]) m++;
        }
        free(text);
    }
    free(fl);
    logbook_close(lb);
    return m;
}

TEST(every_screen_headless)
{
    /* The scenario list: a (the first, only briefed), b (flown), c (does not load). */
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    char dir[400], path[700], heli[700], logdir[400], logfile[500], map_out[400];
    snprintf(dir, sizeof dir, "%s/list", tmp);
    snprintf(heli, sizeof heli, "%s/helicopters", dir);
    CHECK(mkdir(dir, 0755) == 0 && mkdir(heli, 0755) == 0);
    snprintf(path, sizeof path, "%s/scenarios/helicopters/s58.json", src ? src : ".");
    snprintf(heli, sizeof heli, "%s/helicopters/s58.json", dir);
    copy_file(path, heli);
    snprintf(path, sizeof path, "%s/scenarios/default.json", src ? src : ".");
    char a[700], b[700], cpath[700];
    snprintf(a, sizeof a, "%s/a.json", dir);
    snprintf(b, sizeof b, "%s/b.json", dir);
    snprintf(cpath, sizeof cpath, "%s/c.json", dir);
    copy_file(path, a);
    snprintf(path, sizeof path, "%s/scenarios/level-40kt-100ft.json", src ? src : ".");
    copy_file(path, b);
    FILE *f = fopen(cpath, "w");
    CHECK(f != NULL);
    if (f) {
        fputs("{\"format\": \"autorot-scenario\", \"format_version\": 1,\n \"name\": 7}\n", f);
        fclose(f);
    }
    snprintf(logdir, sizeof logdir, "%s/log", tmp);
    snprintf(logfile, sizeof logfile, "%s/logbook.sqlite", logdir);
    snprintf(map_out, sizeof map_out, "%s/cal/input.json", tmp);
    char lmsg[1700];
    int lstatus;
    fly_logbook *flb = fly_logbook_open(logfile, "test", lmsg, sizeof lmsg, &lstatus);
    CHECK_MSG(flb != NULL, "%s", lmsg);
    if (!flb) return;
    scenario sc;
    file_error fe;
    CHECK_MSG(scenario_load(a, &sc, &fe) == 0, "%s", fe.message);
    input_mapping mapping;
    input_mapping_default(&mapping);

    fly_def def;
    fly_def_default(&def);
    def.scenario = &sc;
    def.scenario_path = a;
    const char *const list[] = {a, b, cpath}; /* N's turn: as cmd_fly lists a directory */
    def.scenarios = list;
    def.n_scenarios = 3;
    def.width = 320;
    def.height = 180;
    def.mapping = &mapping;
    def.logbook = flb;
    def.clock = FLY_CLOCK_STEPS;
    def.calibrate = true;
    def.mapping_out = map_out;
    def.ghost = false; /* the ghost's solve (1-9 s) is not this test's */
    fake_shell sh = {0};
    snprintf(sh.dev.name, sizeof sh.dev.name, "joystick 0: made up");
    sh.dev.state = INPUT_DEVICE_OPEN;
    sh.dev.axes = 4;
    const cockpit_ports ports = ports_for(&sh);
    fly_result res;
    driver d = {.sh = &sh};
    d.c = cockpit_create(&def, &ports, &res);
    CHECK(d.c != NULL);
    if (!d.c) return;
    CHECK(cockpit_screen_now(d.c) == COCKPIT_CALIBRATING);

    /* The calibration: axis 3 stop to stop (the collective), axis 0 fore and aft then centred
     * (the cyclic), axis 3 up at its low end (inverted), axis 0 forward at its low end. */
    frame(&d);
    for (int k = -32768; k <= 32767; k += 8192) {
        sh.dev.raw[3] = k;
        frame(&d);
    }
    sh.dev.raw[3] = 32767;
    frame(&d);
    command(&d, COCKPIT_CMD_GO);
    frame(&d);
    for (int k = -32768; k <= 32767; k += 8192) {
        sh.dev.raw[0] = k;
        frame(&d);
    }
    sh.dev.raw[0] = 32767;
    frame(&d);
    sh.dev.raw[0] = 0;
    frame(&d);
    command(&d, COCKPIT_CMD_GO);
    frame(&d);
    sh.dev.raw[3] = -32768;
    frame(&d);
    command(&d, COCKPIT_CMD_GO);
    frame(&d);
    sh.dev.raw[0] = -32768;
    frame(&d);
    command(&d, COCKPIT_CMD_GO);
    frame(&d); /* written: the mapping to the shell, then the briefing */
    CHECK(sh.mapping == 1);
    CHECK(sh.got_mapping.joystick.collective.axis == 3 &&
          sh.got_mapping.joystick.collective.invert);
    CHECK(sh.got_mapping.joystick.cyclic.axis == 0 && !sh.got_mapping.joystick.cyclic.invert);
    struct stat st;
    CHECK(stat(map_out, &st) == 0);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_BRIEFING);

    /* The briefing; N: the next scenario's briefing (its helicopter to the shell). */
    frame(&d);
    command(&d, COCKPIT_CMD_MUTE); /* the sound's keys go to the shell's port */
    CHECK(sh.sound_command == 1);
    command(&d, COCKPIT_CMD_NEXT);
    CHECK(frames_until(&d, COCKPIT_BRIEFING, 10));
    CHECK(sh.helicopter == 1);
    CHECK(strstr(cockpit_scenario(d.c)->path, "b.json") != NULL);
    int at = -1, of = 0;
    cockpit_list_position(d.c, &at, &of);
    CHECK(at == 1 && of == 3);
    /* Enter: solving (waited for within the frame under --clock steps), then flying. */
    command(&d, COCKPIT_CMD_GO);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_SOLVING);
    frame(&d);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_FLYING);
    CHECK(sh.controls_reset == 1 && sh.sound_flight == 1);
    for (int i = 0; i < 30; i++) frame(&d);
    /* Paused: the flight stops; P flies on. */
    command(&d, COCKPIT_CMD_PAUSE);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_PAUSED);
    frame(&d);
    frame(&d);
    CHECK(res.notice_paused == 2);
    const double flown = res.flight_s;
    command(&d, COCKPIT_CMD_PAUSE);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_FLYING);
    frame(&d);
    CHECK(res.flight_s > flown);
    /* To the crash (7 s after the failure at 1 s), the verdict's 2 s, the debrief. */
    CHECK(frames_until(&d, COCKPIT_LANDED, 700));
    CHECK(frames_until(&d, COCKPIT_DEBRIEF_COMPUTING, 200));
    CHECK(frames_until(&d, COCKPIT_DEBRIEF, 5));
    CHECK(res.flights == 1);
    command(&d, COCKPIT_CMD_PAGE); /* the flare's page, then back */
    frame(&d);
    command(&d, COCKPIT_CMD_PAGE);
    frame(&d);
    /* R: solving again, a second flight; N in flight: that one abandoned, onto c, which does
     * not load: the run ends with the exit status of bad input. */
    command(&d, COCKPIT_CMD_RETRY);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_SOLVING);
    frame(&d);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_FLYING);
    CHECK(sh.controls_reset == 2);
    for (int i = 0; i < 20; i++) frame(&d);
    command(&d, COCKPIT_CMD_NEXT);
    CHECK(frames_until(&d, COCKPIT_QUIT, 10));
    CHECK(cockpit_exit_status(d.c) == 2);
    CHECK(d.scene_drawn && d.picture_drawn);
    CHECK(sh.sound_update > 100);
    const int rc = cockpit_destroy(d.c);
    CHECK(rc == 2);
    CHECK(res.flights == 2);
    for (int s = 0; s < COCKPIT_SCREENS; s++)
        CHECK_MSG(d.seen[s], "the %s screen was never seen",
                  cockpit_screen_name((cockpit_screen)s));

    /* The logbook: the crash re-planned from its recording, the abandoned flight not. */
    CHECK_MSG(fly_logbook_close(flb, lmsg, sizeof lmsg) == 0, "%s", lmsg);
    json_t *lb[4] = {0};
    const int n = summaries(logfile, lb, 4);
    CHECK(n == 2);
    if (n == 2) {
        const bool first_complete = json_is_true(json_object_get(lb[0], "complete"));
        const json_t *j = first_complete ? lb[0] : lb[1], *k = first_complete ? lb[1] : lb[0];
        CHECK_STR(json_string_value(json_object_get(j, "verdict")), "crash");
        CHECK_STR(json_string_value(json_object_get(j, "safe_landing_replan")), "done");
        CHECK(json_is_true(json_object_get(j, "safe_landing_replan_same_flight")));
        CHECK_STR(json_string_value(json_object_get(j, "live_ghost_mode")), "deterministic");
        const char *w = json_string_value(json_object_get(j, "safe_landing_words"));
        CHECK(w != NULL);
        const json_int_t failed = json_integer_value(json_object_get(j, "live_ghost_plans_failed"));
        if (w && failed > 0) CHECK_MSG(!strstr(w, "throughout"), "%s", w);
        /* A held collective at 40 kt and 100 ft: lost within the first second (sim says 0.9 s;
         * the same flight re-planned gives the same instant to the step). */
        if (w) CHECK_MSG(strstr(w, "safe landing lost 0.9 s after the failure"), "%s", w);
        CHECK(json_is_string(json_object_get(j, "debrief")));
        CHECK(json_is_object(json_object_get(j, "gauge"))); /* what the trainee saw */
        CHECK(json_is_false(json_object_get(k, "complete")));
        CHECK_STR(json_string_value(json_object_get(k, "safe_landing_replan")),
                  "not run (the flight was not finished)");
        CHECK(json_is_null(json_object_get(k, "debrief")));
        CHECK(json_object_get(k, "safe_landing_words") == NULL);
    }
    for (int i = 0; i < n; i++) json_decref(lb[i]);
    json_decref(res.last_flight);
}

/* The share of a picture's pixels that differ from its top-left one (the background). */
static double drawn_fraction(const fly_picture *p)
{
    if (!p || !p->px) return 0.0;
    long n = 0;
    for (int y = 0; y < p->height; y++)
        for (int x = 0; x < p->width; x++)
            n += memcmp(p->px + (size_t)y * (size_t)p->stride + 4 * (size_t)x, p->px, 4) != 0;
    return (double)n / ((double)p->width * p->height);
}

TEST(a_lesson_from_its_briefing_to_its_grade_and_the_next)
{
    char logfile[400], lmsg[1700];
    snprintf(logfile, sizeof logfile, "%s/log-lesson/logbook.sqlite", tmp);
    int lstatus;
    fly_logbook *flb = fly_logbook_open(logfile, "trainee", lmsg, sizeof lmsg, &lstatus);
    CHECK_MSG(flb != NULL, "%s", lmsg);
    if (!flb) return;
    lesson *L = malloc(sizeof *L);
    scenario *sc = malloc(sizeof *sc);
    file_error fe;
    CHECK_MSG(lesson_open("straight-in", L, sc, &fe) == 0, "%s", fe.message);
    /* The S-58's syllabus in its order (as cmd_fly gives it: the lesson's helicopter's). */
    lesson_entry *e = NULL;
    int ne = 0;
    CHECK_MSG(lesson_list(&e, &ne, &fe) == 0, "%s", fe.message);
    ne = lesson_list_keep_helicopter(e, ne, "s58");
    const char *list[32];
    int at_syllabus = -1;
    for (int i = 0; i < ne && i < 32; i++) {
        list[i] = e[i].file;
        if (!strcmp(e[i].name, "straight-in")) at_syllabus = i;
    }
    CHECK(at_syllabus >= 0 && lesson_list_next(e, ne, at_syllabus) == at_syllabus + 1);
    input_mapping mapping;
    input_mapping_default(&mapping);
    fly_def def;
    fly_def_default(&def);
    def.scenario = sc;
    def.scenario_path = sc->path;
    def.lesson = L;
    def.scenarios = list;
    def.n_scenarios = ne < 32 ? ne : 32;
    def.width = 320;
    def.height = 180;
    def.mapping = &mapping;
    def.logbook = flb;
    def.clock = FLY_CLOCK_STEPS;
    def.ghost = false;      /* no standard of straight-in compares with the optimum */
    def.live_ghost = false; /* the re-plan is not this test's */
    def.seed = 7;
    fake_shell sh = {0};
    snprintf(sh.dev.name, sizeof sh.dev.name, "keyboard");
    const cockpit_ports ports = ports_for(&sh);
    fly_result res;
    driver d = {.sh = &sh};
    d.c = cockpit_create(&def, &ports, &res);
    CHECK(d.c != NULL);
    if (!d.c) goto out;
    /* The briefing: the lesson's page (its text and standards), at its place in the syllabus. */
    CHECK(cockpit_screen_now(d.c) == COCKPIT_BRIEFING);
    frame(&d);
    CHECK_MSG(drawn_fraction(d.picture) > 0.03, "%.3f", drawn_fraction(d.picture));
    int at = -1, of = 0;
    cockpit_list_position(d.c, &at, &of);
    CHECK(at == at_syllabus && of == def.n_scenarios);
    /* Enter: flying, the controls held at the trim: the failure at 3 s, no entry, the late
     * entry called 1.5 s after it (the standard's tolerance) with its chime, a crash. */
    command(&d, COCKPIT_CMD_GO);
    frame(&d);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_FLYING);
    CHECK(frames_until(&d, COCKPIT_LANDED, 60 * 40));
    CHECK_MSG(strstr(d.callouts, "LOWER THE COLLECTIVE: 1.5 S SINCE THE POWER FAILURE"), "%s",
              d.callouts);
    printf("     callouts: %s\n", d.callouts);
    CHECK(d.callout_frames >= 60); /* each callout held LESSON_CALLOUT_HOLD_S */
    CHECK(res.callouts >= 1 && res.callout_cues >= 1);
    CHECK(sh.sound_cue == res.callout_cues);
    CHECK(frames_until(&d, COCKPIT_DEBRIEF_COMPUTING, 200));
    CHECK(frames_until(&d, COCKPIT_DEBRIEF, 5));
    /* The graded page first, then the figures, and back with D. */
    frame(&d);
    const fly_picture *grade_page = d.picture;
    CHECK_MSG(drawn_fraction(grade_page) > 0.03, "%.3f", drawn_fraction(grade_page));
    int pages = 0;
    do {
        command(&d, COCKPIT_CMD_PAGE);
        frame(&d);
        pages++;
    } while (d.picture != grade_page && pages < 5);
    CHECK_MSG(pages >= 2 && pages <= 3, "%d pages", pages);
    /* The summary's grade: the recording graded again (lesson_grade_recording, `autorot
     * grade`'s) gives the same bytes. */
    const json_t *o = res.last_flight;
    const json_t *g = json_object_get(o, "lesson");
    CHECK(json_is_object(g));
    CHECK_STR(json_string_value(json_object_get(o, "lesson_grading")), "done");
    const char *rec = json_string_value(json_object_get(o, "recording"));
    json_t *again = NULL;
    char msg[400];
    CHECK(rec &&
          lesson_grade_recording(L, sc, def.aero, rec, NULL, &again, &fe, msg, sizeof msg) == 0);
    char *a = g ? lesson_grade_dumps(g) : NULL, *b = again ? lesson_grade_dumps(again) : NULL;
    CHECK_MSG(a && b && !strcmp(a, b), "window:\n%s\nagain:\n%s", a, b);
    free(a);
    free(b);
    json_decref(again);
    /* Never entered: the entry missed, a crash, grade 1 on the 4-point scale. */
    CHECK(json_integer_value(json_object_get(g, "grade")) == 1);
    CHECK(json_is_false(json_object_get(g, "passed")));
    const json_t *entry = json_array_get(json_object_get(g, "standards"), 0);
    CHECK_STR(json_string_value(json_object_get(entry, "name")), "entry");
    CHECK(json_is_false(json_object_get(entry, "met")));
    CHECK(json_array_size(json_object_get(g, "tips")) == LESSON_TIPS_MAX);
    /* R: the lesson again; N in flight: abandoned, the next lesson's briefing. */
    command(&d, COCKPIT_CMD_RETRY);
    frame(&d);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_FLYING);
    for (int i = 0; i < 30; i++) frame(&d);
    command(&d, COCKPIT_CMD_NEXT);
    CHECK(frames_until(&d, COCKPIT_BRIEFING, 10));
    cockpit_list_position(d.c, &at, &of);
    CHECK(at == at_syllabus + 1);
    CHECK(strstr(cockpit_scenario(d.c)->name, e[at_syllabus + 1].name) != NULL);
    /* The unannounced failure: at the lesson's draw 7 (the seed), after some seconds. */
    lesson *next = malloc(sizeof *next);
    scenario *nsc = malloc(sizeof *nsc);
    CHECK(lesson_open(e[at_syllabus + 1].name, next, nsc, &fe) == 0);
    const double t_fail = lesson_failure_time_s(next, 7);
    CHECK(next->failure.kind == LESSON_FAILURE_RANDOM && t_fail >= next->failure.window_lo_s &&
          t_fail <= next->failure.window_hi_s);
    command(&d, COCKPIT_CMD_GO);
    frame(&d);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_FLYING);
    for (int i = 0; i < (int)(60 * (t_fail + 0.5)); i++) frame(&d);
    command(&d, COCKPIT_CMD_QUIT);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_QUIT);
    CHECK(cockpit_destroy(d.c) == 0);
    o = res.last_flight;
    CHECK_NEAR(json_number_value(json_object_get(o, "failure_time_s")), t_fail, 0.0011);
    CHECK(json_integer_value(json_object_get(o, "failure_draw")) == 0);
    CHECK_STR(json_string_value(json_object_get(o, "lesson_grading")),
              "not run (the flight was not finished)");
    CHECK(json_object_get(o, "lesson") == NULL);
    CHECK(res.flights == 3);
    free(next);
    free(nsc);
    /* The logbook: the graded flight's rows, the abandoned ones' lessons. */
    CHECK_MSG(fly_logbook_close(flb, lmsg, sizeof lmsg) == 0, "%s", lmsg);
    flb = NULL;
    logbook_def ld;
    logbook_def_default(&ld);
    ld.path = logfile;
    ld.create = false;
    logbook_error lerr;
    logbook *lb = logbook_open(&ld, &lerr);
    CHECK_MSG(lb != NULL, "%s", lerr.message);
    if (lb) {
        logbook_progress p;
        CHECK(logbook_progress_get(lb, "trainee", &p, &lerr) == 0);
        int found = 0;
        for (int i = 0; i < p.n_lessons; i++)
            if (!strcmp(p.lessons[i].lesson, "straight-in")) {
                found++;
                CHECK(p.lessons[i].attempts == 2);
                CHECK_STR(p.lessons[i].best_grade, "1");
                CHECK(p.lessons[i].last_standards == L->n_standards);
            }
        CHECK(found == 1);
        /* The entry delay's band is the entry standard's (at most 1.5 s), not a rotor's. */
        CHECK(isnan(p.band_low[LOGBOOK_ENTRY_DELAY]));
        CHECK_NEAR(p.band_high[LOGBOOK_ENTRY_DELAY], 1.5, 1e-9);
        logbook_progress_free(&p);
        logbook_close(lb);
    }
    lesson_list_free(e);
out:
    if (flb) fly_logbook_close(flb, lmsg, sizeof lmsg);
    json_decref(res.last_flight);
    free(L);
    free(sc);
}

TEST(escape_quits_while_solving)
{
    char logfile[400], lmsg[1700];
    snprintf(logfile, sizeof logfile, "%s/log-quit/logbook.sqlite", tmp);
    int lstatus;
    fly_logbook *flb = fly_logbook_open(logfile, "test", lmsg, sizeof lmsg, &lstatus);
    CHECK_MSG(flb != NULL, "%s", lmsg);
    if (!flb) return;
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    char path[600];
    snprintf(path, sizeof path, "%s/scenarios/default.json", src ? src : ".");
    scenario sc;
    file_error fe;
    CHECK_MSG(scenario_load(path, &sc, &fe) == 0, "%s", fe.message);
    input_mapping mapping;
    input_mapping_default(&mapping);
    fly_def def;
    fly_def_default(&def);
    def.scenario = &sc;
    def.scenario_path = path;
    def.width = 320;
    def.height = 180;
    def.mapping = &mapping;
    def.logbook = flb;
    def.briefing = false;
    def.slow_solve_s = 60.0; /* a solve that would take a minute: cancelled */
    fly_result res;
    fake_shell sh = {0};
    const cockpit_ports ports = ports_for(&sh);
    driver d = {.sh = &sh};
    d.c = cockpit_create(&def, &ports, &res);
    CHECK(d.c != NULL);
    if (!d.c) return;
    CHECK(cockpit_screen_now(d.c) == COCKPIT_SOLVING);
    frame(&d); /* the real clock: the frame does not wait */
    CHECK(cockpit_screen_now(d.c) == COCKPIT_SOLVING);
    CHECK(cockpit_progress(d.c) >= 0.0 && cockpit_progress(d.c) < 0.5);
    command(&d, COCKPIT_CMD_ESCAPE);
    CHECK(cockpit_screen_now(d.c) == COCKPIT_QUIT);
    const double t0 = testkit_now_s();
    CHECK(cockpit_destroy(d.c) == 0); /* the job heeds the cancel within a 10 ms slice */
    CHECK_MSG(testkit_now_s() - t0 < 2.0, "%.2f s to quit", testkit_now_s() - t0);
    CHECK(res.flights == 0);
    CHECK(fly_logbook_close(flb, lmsg, sizeof lmsg) == 0);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot-cockpit-XXXXXX");
    if (!mkdtemp(tmp) || world_system_init()) return 1;
    RUN(every_screen_headless);
    RUN(a_lesson_from_its_briefing_to_its_grade_and_the_next);
    RUN(escape_quits_while_solving);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd)) return 1;
    world_system_close();
    return TESTKIT_DONE();
}
