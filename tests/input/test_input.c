/* test_input: the trainee's input without a device: the mapping file (defaults, bad files named
 * by file, line, field, value and range, a written file read back), the axis curves (inversion,
 * the collective's dead zone at the idle end only, the cyclic's at the centre and centred on the
 * trim, trigger rates), the controls' pick-up (unknown until moved, taken over on crossing, held
 * when unplugged, picked up again when plugged back, keys at their rates) and the human pilot's
 * blade angles through the rigging, and the throttle: in the mapping (its lever, its keys, the
 * window's own keys refused), closed by a simulated failure and picked up again after it. The
 * window's real input path is tests/fly. */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include <stdlib.h>
#include <unistd.h>

#include "input/controls.h"
#include "input/mapping.h"
#include "input/pilots.h"
#include "sim/model/units.h"

static char tmp[256];

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f) return;
    fputs(text, f);
    fclose(f);
}

/* Field by field (the structs have padding). */
static bool axis_equal(const char *what, const input_axis_map *a, const input_axis_map *b)
{
    const bool eq = a->mode == b->mode && a->axis == b->axis && a->axis_down == b->axis_down &&
                    a->invert == b->invert && a->dead_zone == b->dead_zone &&
                    a->curve == b->curve && a->centre_is_trim == b->centre_is_trim &&
                    a->raw_min == b->raw_min && a->raw_centre == b->raw_centre &&
                    a->raw_max == b->raw_max && a->rate_travel_per_s == b->rate_travel_per_s;
    if (!eq)
        fprintf(stderr,
                "%s: mode %d/%d axis %d/%d down %d/%d inv %d/%d dz %g/%g curve %g/%g trim %d/%d "
                "raw %g %g %g / %g %g %g rate %g/%g\n",
                what, a->mode, b->mode, a->axis, b->axis, a->axis_down, b->axis_down, a->invert,
                b->invert, a->dead_zone, b->dead_zone, a->curve, b->curve, a->centre_is_trim,
                b->centre_is_trim, a->raw_min, a->raw_centre, a->raw_max, b->raw_min, b->raw_centre,
                b->raw_max, a->rate_travel_per_s, b->rate_travel_per_s);
    return eq;
}

static bool mapping_equal(const input_mapping *a, const input_mapping *b)
{
    bool eq = axis_equal("joystick.collective", &a->joystick.collective, &b->joystick.collective);
    eq &= axis_equal("joystick.cyclic", &a->joystick.cyclic, &b->joystick.cyclic);
    eq &= axis_equal("gamepad.collective", &a->gamepad.collective, &b->gamepad.collective);
    eq &= axis_equal("gamepad.cyclic", &a->gamepad.cyclic, &b->gamepad.cyclic);
    eq &= axis_equal("joystick.throttle", &a->joystick.throttle, &b->joystick.throttle);
    eq &= axis_equal("gamepad.throttle", &a->gamepad.throttle, &b->gamepad.throttle);
    eq &= !strcmp(a->joystick.device_name, b->joystick.device_name) &&
          !strcmp(a->gamepad.device_name, b->gamepad.device_name);
    eq &= memcmp(a->keyboard.keys, b->keyboard.keys, sizeof a->keyboard.keys) == 0 &&
          a->keyboard.collective_rate_travel_per_s == b->keyboard.collective_rate_travel_per_s &&
          a->keyboard.cyclic_rate_travel_per_s == b->keyboard.cyclic_rate_travel_per_s &&
          a->keyboard.throttle_rate_travel_per_s == b->keyboard.throttle_rate_travel_per_s;
    return eq;
}

TEST(default_file_is_the_built_in_mapping)
{
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    char path[1024];
    snprintf(path, sizeof path, "%s/assets/input/default.json", src ? src : ".");
    input_mapping a, b;
    file_error e;
    input_mapping_default(&a);
    CHECK_MSG(input_mapping_load(path, NULL, &b, &e) == 0, "%s:%d %s: %s", e.file, e.line, e.field,
              e.message);
    CHECK(mapping_equal(&a, &b));
    /* What calibration writes reads back the same. */
    char text[8192], out[512];
    CHECK(input_mapping_format(&a, text, sizeof text) > 0);
    snprintf(out, sizeof out, "%s/written.json", tmp);
    write_text(out, text);
    input_mapping c;
    CHECK_MSG(input_mapping_load(out, NULL, &c, &e) == 0, "%s:%d %s: %s", e.file, e.line, e.field,
              e.message);
    CHECK(mapping_equal(&a, &c));
    CHECK(input_mapping_format(&a, text, 100) == -1); /* does not fit: refused, not cut */
}

/* A bad file: the error names the line, the field and (part of) the allowed range. */
static void bad(const char *body, int line, const char *field, const char *allowed)
{
    char path[512], text[4096];
    snprintf(path, sizeof path, "%s/bad.json", tmp);
    snprintf(text, sizeof text,
             "{\n  \"format\": \"autorot-input-mapping\",\n  \"format_version\": 1,\n%s\n}\n",
             body);
    write_text(path, text);
    input_mapping m;
    file_error e;
    CHECK_MSG(input_mapping_load(path, NULL, &m, &e) == -1, "accepted: %s", body);
    CHECK_MSG(e.line == line, "line %d, expected %d: %s", e.line, line, e.message);
    CHECK_STR(e.field, field);
    CHECK_MSG(strstr(e.allowed, allowed) != NULL, "allowed '%s' lacks '%s' (%s)", e.allowed,
              allowed, e.message);
    CHECK(strstr(e.file, "bad.json") != NULL);
}

TEST(bad_mapping_files)
{
    bad("  \"joystick\": {\"cyclic\": {\"mode\": \"position\", \"axis\": 16}}", 4,
        "joystick.cyclic.axis", "0 to 15");
    bad("  \"joystick\": {\"collective\": {\"mode\": \"position\", \"axis\": 2,\n"
        "    \"idle_dead_zone_fraction\": 0.7}}",
        5, "joystick.collective.idle_dead_zone_fraction", "0 to 0.5");
    bad("  \"joystick\": {\"collective\": {\"mode\": \"position\", \"axis\": 1}}", 4,
        "joystick.cyclic.axis", "the collective does not use");
    bad("  \"gamepad\": {\"cyclic\": {\"mode\": \"position\", \"axis\": \"stick\"}}", 4,
        "gamepad.cyclic.axis", "lefty");
    bad("  \"gamepad\": {\"collective\": {\"mode\": \"rate\", \"axis_up\": \"lefty\"}}", 4,
        "gamepad.cyclic.axis", "the collective does not use");
    bad("  \"joystick\": {\"cyclic\": {\"mode\": \"sideways\"}}", 4, "joystick.cyclic.mode",
        "position, rate or none");
    bad("  \"joystik\": {}", 4, "joystik", "joystick");
    bad("  \"keyboard\": {\"cyclic_aft\": [\"Up\"]}", 4, "keyboard.cyclic_aft[0]",
        "no other action");
    bad("  \"keyboard\": {\"collective_up\": [\"Page Up\"]}", 4, "keyboard.collective_up[0]",
        "SDL key name");
    bad("  \"joystick\": {\"collective\": {\"mode\": \"position\", \"axis\": 2,\n"
        "    \"raw_min\": 100, \"raw_max\": 600}}",
        5, "joystick.collective.raw_max", "raw_min + 1000");
    /* The throttle: a lever like the collective, not on another control's axis; its keys not
     * the window's own (R F M Escape P Q N C G D). */
    bad("  \"joystick\": {\"throttle\": {\"mode\": \"position\", \"axis\": 2}}", 4,
        "joystick.throttle.axis", "the collective does not use");
    bad("  \"joystick\": {\"throttle\": {\"mode\": \"position\", \"axis\": 3,\n"
        "    \"centre_dead_zone_fraction\": 0.1}}",
        5, "joystick.throttle.centre_dead_zone_fraction", "idle_dead_zone_fraction");
    bad("  \"keyboard\": {\"throttle_close\": [\"W\"]}", 4, "keyboard.throttle_close[0]",
        "no other action");
    /* A control off its device is allowed ("none"), and then frees its axis. */
    char path[512];
    snprintf(path, sizeof path, "%s/none.json", tmp);
    write_text(path, "{\"format\": \"autorot-input-mapping\", \"format_version\": 1,\n"
                     " \"joystick\": {\"collective\": {\"mode\": \"none\"},\n"
                     "   \"cyclic\": {\"mode\": \"position\", \"axis\": 2}}}\n");
    input_mapping m;
    file_error e;
    CHECK_MSG(input_mapping_load(path, NULL, &m, &e) == 0, "%s", e.message);
    CHECK(m.joystick.collective.mode == INPUT_AXIS_NONE && m.joystick.cyclic.axis == 2);
    /* A key the window keeps for itself (R: fly again) bound to a control is refused, by SDL's
     * key (the file's "r" is R), naming the reserved keys; the same file passes without them. */
    static const char *const reserved[] = {"Escape", "R", "F", "M", NULL};
    snprintf(path, sizeof path, "%s/reserved.json", tmp);
    write_text(path, "{\"format\": \"autorot-input-mapping\", \"format_version\": 1,\n"
                     " \"keyboard\": {\"collective_up\": [\"PageUp\", \"r\"]}}\n");
    CHECK(input_mapping_load(path, reserved, &m, &e) == -1);
    CHECK(e.line == 2);
    CHECK_STR(e.field, "keyboard.collective_up[1]");
    CHECK_STR(e.value, "\"r\"");
    CHECK_MSG(strstr(e.allowed, "Escape, R, F, M") != NULL, "allowed: %s", e.allowed);
    CHECK_MSG(strstr(e.message, "R") != NULL, "%s", e.message);
    CHECK_MSG(input_mapping_load(path, NULL, &m, &e) == 0, "%s", e.message);
    /* The throttle's keys too. */
    write_text(path, "{\"format\": \"autorot-input-mapping\", \"format_version\": 1,\n"
                     " \"keyboard\": {\"throttle_open\": [\"Escape\"]}}\n");
    CHECK(input_mapping_load(path, reserved, &m, &e) == -1);
    CHECK_STR(e.field, "keyboard.throttle_open[0]");
}

TEST(axis_curves)
{
    input_mapping m;
    input_mapping_default(&m);
    const input_axis_map *lever = &m.joystick.collective; /* inverted, 3 % idle dead zone */
    /* Inverted: the lever forward (-32768) is full up, back (+32767) is full down. */
    CHECK_NEAR(input_axis_collective(lever, -32768), 1.0, 1e-12);
    CHECK_NEAR(input_axis_collective(lever, 32767), 0.0, 1e-12);
    /* The dead zone is at the idle end only: within 3 % of full down it reads 0 ... */
    const double span = 65535.0;
    CHECK_NEAR(input_axis_collective(lever, 32767 - 0.02 * span), 0.0, 1e-12);
    /* ... rescaled so that full up is still 1 and there is no step at its edge ... */
    CHECK_NEAR(input_axis_collective(lever, 32767 - 0.03 * span - 1.0), 1.0 / span / 0.97, 1e-9);
    /* ... and nothing sticks at the middle: mid-travel is 0.5 of the live travel. */
    CHECK_NEAR(input_axis_collective(lever, -0.5), (0.5 - 0.03) / 0.97, 1e-6);
    input_axis_map plain = *lever;
    plain.invert = false;
    CHECK_NEAR(input_axis_collective(&plain, -32768), 0.0, 1e-12);
    CHECK_NEAR(input_axis_collective(&plain, 32767), 1.0, 1e-12);

    /* The cyclic: a centre dead zone, curve 1.5, centred on the trim. */
    const input_axis_map *stick = &m.joystick.cyclic;
    const double trim = -0.17;
    CHECK_NEAR(input_axis_cyclic(stick, 0.0, trim), trim, 1e-12);
    CHECK_NEAR(input_axis_cyclic(stick, 0.04 * 32767, trim), trim, 1e-12); /* in the dead zone */
    CHECK_NEAR(input_axis_cyclic(stick, 32767, trim), 1.0, 1e-12);         /* full aft */
    CHECK_NEAR(input_axis_cyclic(stick, -32768, trim), -1.0, 1e-12);       /* full forward */
    const double s = (0.5 - 0.05) / 0.95, v = pow(s, 1.5);
    CHECK_NEAR(input_axis_cyclic(stick, 0.5 * 32767, trim), trim + v * (1 - trim), 1e-9);
    input_axis_map raw = *stick;
    raw.centre_is_trim = false;
    raw.invert = true;
    CHECK_NEAR(input_axis_cyclic(&raw, 0.5 * 32767, trim), -v, 1e-9);

    /* The gamepad's triggers: right raises, left lowers, both at rest: nothing. */
    const input_axis_map *trig = &m.gamepad.collective;
    CHECK_NEAR(input_axis_rate(trig, 0, 0), 0.0, 1e-12);
    CHECK_NEAR(input_axis_rate(trig, 32767, 0), 1.0, 1e-12);
    CHECK_NEAR(input_axis_rate(trig, 0, 32767), -1.0, 1e-12);
    CHECK_NEAR(input_axis_rate(trig, 0.04 * 32767, 0), 0.0, 1e-12); /* a resting finger */
}

TEST(unknown_until_moved_then_picked_up)
{
    input_controls ic;
    input_controls_init(&ic, 0.55, -0.17, 0.5, 0.5);
    input_controls_attach(&ic, INPUT_COLLECTIVE, false, 0.0);
    const input_control *c = &ic.c[INPUT_COLLECTIVE];
    CHECK(c->state == INPUT_WAIT_MOTION);
    /* A value before motion (SDL's 0 of an untouched axis) changes nothing. */
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.0);
    CHECK_NEAR(c->position, 0.55, 0.0);
    CHECK(c->state == INPUT_WAIT_MOTION);
    input_controls_moved(&ic, INPUT_COLLECTIVE);
    CHECK(c->state == INPUT_WAIT_PICKUP);
    /* Moved but below the held value: still held (no jump of the blades). */
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.10);
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.30);
    CHECK_NEAR(c->position, 0.55, 0.0);
    CHECK(c->state == INPUT_WAIT_PICKUP);
    /* Crossing it takes over, from the crossing on. */
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.60);
    CHECK(c->state == INPUT_LIVE);
    CHECK_NEAR(c->position, 0.60, 0.0);
    CHECK(ic.pickups == 1);
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.20);
    CHECK_NEAR(c->position, 0.20, 0.0);
    /* Unplugged: holds its last value, whatever the keys do not do. */
    input_controls_detach(&ic, INPUT_COLLECTIVE);
    CHECK(c->state == INPUT_UNPLUGGED);
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.9);
    CHECK_NEAR(c->position, 0.20, 0.0);
    /* The keyboard stays live: 0.5 of the travel a second, for 0.2 s. */
    input_controls_keys(&ic, INPUT_COLLECTIVE, +1);
    for (int i = 0; i < 200; i++) input_controls_step(&ic, 0.001);
    input_controls_keys(&ic, INPUT_COLLECTIVE, 0);
    CHECK_NEAR(c->position, 0.30, 1e-9);
    /* Plugged back: unknown until moved, then picked up where it comes close. */
    const double held = c->position;
    input_controls_attach(&ic, INPUT_COLLECTIVE, false, 0.0);
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.9);
    CHECK(c->state == INPUT_WAIT_MOTION && c->position == held);
    input_controls_moved(&ic, INPUT_COLLECTIVE);
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.9);
    CHECK(c->state == INPUT_WAIT_PICKUP && c->position == held);
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.31); /* within the 2 % tolerance */
    CHECK(c->state == INPUT_LIVE && c->position == 0.31);
    /* A key on a live control hands it back to pick-up: the device does not snap it back. */
    input_controls_keys(&ic, INPUT_COLLECTIVE, -1);
    for (int i = 0; i < 100; i++) input_controls_step(&ic, 0.001);
    input_controls_keys(&ic, INPUT_COLLECTIVE, 0);
    CHECK(c->state == INPUT_WAIT_PICKUP);
    CHECK_NEAR(c->position, 0.26, 1e-9);
    input_controls_device(&ic, INPUT_COLLECTIVE, 0.31);
    CHECK_NEAR(c->position, 0.26, 1e-9);
}

TEST(keys_rates_and_limits)
{
    input_controls ic;
    input_controls_init(&ic, 0.55, -0.17, 0.5, 0.5);
    const input_control *y = &ic.c[INPUT_CYCLIC];
    /* Cyclic aft at 0.5 of the travel a second: 1 s moves it by 1 (of -1..1). */
    input_controls_keys(&ic, INPUT_CYCLIC, +1);
    for (int i = 0; i < 1000; i++) input_controls_step(&ic, 0.001);
    CHECK_NEAR(y->position, 0.83, 1e-9);
    for (int i = 0; i < 1000; i++) input_controls_step(&ic, 0.001);
    CHECK_NEAR(y->position, 1.0, 0.0); /* the stop */
    input_controls_keys(&ic, INPUT_CYCLIC, 0);
    input_controls_centre(&ic, INPUT_CYCLIC);
    CHECK_NEAR(y->position, -0.17, 0.0);
    /* A rate axis: the triggers at half travel move the lever at a quarter per second. */
    input_controls_attach(&ic, INPUT_COLLECTIVE, true, 0.5);
    input_controls_rate(&ic, INPUT_COLLECTIVE, 0.5);
    for (int i = 0; i < 400; i++) input_controls_step(&ic, 0.001);
    CHECK_NEAR(ic.c[INPUT_COLLECTIVE].position, 0.65, 1e-9);
    input_controls_detach(&ic, INPUT_COLLECTIVE); /* stops */
    input_controls_step(&ic, 0.1);
    CHECK_NEAR(ic.c[INPUT_COLLECTIVE].position, 0.65, 1e-9);
}

TEST(human_pilot_flies_the_rigging)
{
    heli_params p;
    heli_params_s58(&p);
    input_controls ic;
    input_controls_init(&ic, 0.25, 0.5, 0.5, 0.5);
    pilot pl;
    char msg[128];
    CHECK(pilot_human_create(&pl, &ic, msg, sizeof msg) == 0);
    world_snapshot sn = {0};
    pilot_obs obs = {.step_s = 0.001, .heli = &p, .snap = &sn};
    double th0, ths;
    CHECK(pl.controls(pl.self, &obs, &th0, &ths) == 0);
    /* S-58 rigging: collective 2..18 deg, cyclic -10..+10 deg. */
    CHECK_NEAR(units_deg(th0), 6.0, 1e-9);
    CHECK_NEAR(units_deg(ths), 5.0, 1e-9);
    CHECK_NEAR(heli_collective_position(&p, th0), 0.25, 1e-12);
    CHECK_NEAR(heli_cyclic_position(&p, ths), 0.5, 1e-12);
    /* The throttle: open, as the trainee left it, until a simulated failure closes it (the
     * instructor's hand); the keys open it again at their rate. */
    double thr = 1.0;
    CHECK(pl.throttle && pl.throttle(pl.self, &obs, &thr) == 0);
    CHECK(thr == 1.0);
    obs.engine_failed = obs.failure_simulated = true;
    CHECK(pl.throttle(pl.self, &obs, &thr) == 0);
    CHECK(thr == 0.0);
    input_controls_keys(&ic, INPUT_THROTTLE, +1);
    for (int k = 0; k < 500; k++) {
        CHECK(pl.controls(pl.self, &obs, &th0, &ths) == 0);
        CHECK(pl.throttle(pl.self, &obs, &thr) == 0);
    }
    CHECK_NEAR(thr, 0.5 * INPUT_THROTTLE_KEY_RATE, 1e-9); /* 0.5 s at a travel a second */
    pilot_destroy(&pl);
}

TEST(throttle_lever_picks_up_after_the_cut)
{
    /* A lever driving the throttle at full when the instructor closes it holds nothing until it
     * is brought back across the closed position, then drives it again. */
    input_controls ic;
    input_controls_init(&ic, 0.25, 0.0, 0.5, 0.5);
    input_controls_attach(&ic, INPUT_THROTTLE, false, 0.0);
    input_controls_moved(&ic, INPUT_THROTTLE);
    input_controls_device(&ic, INPUT_THROTTLE, 1.0);
    CHECK(ic.c[INPUT_THROTTLE].state == INPUT_LIVE);
    input_controls_set(&ic, INPUT_THROTTLE, 0.0);
    CHECK(ic.c[INPUT_THROTTLE].position == 0.0 && ic.c[INPUT_THROTTLE].state == INPUT_WAIT_PICKUP);
    input_controls_device(&ic, INPUT_THROTTLE, 0.6);
    CHECK(ic.c[INPUT_THROTTLE].position == 0.0); /* the lever is not the throttle yet */
    input_controls_device(&ic, INPUT_THROTTLE, 0.0);
    input_controls_device(&ic, INPUT_THROTTLE, 0.4);
    CHECK(ic.c[INPUT_THROTTLE].state == INPUT_LIVE);
    CHECK_NEAR(ic.c[INPUT_THROTTLE].position, 0.4, 1e-12);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot-input-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    RUN(default_file_is_the_built_in_mapping);
    RUN(bad_mapping_files);
    RUN(axis_curves);
    RUN(unknown_until_moved_then_picked_up);
    RUN(keys_rates_and_limits);
    RUN(human_pilot_flies_the_rigging);
    RUN(throttle_lever_picks_up_after_the_cut);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd)) return 1;
    return TESTKIT_DONE();
}
