/* test_sweep_plan.c: the sweep's plan, conditions, hashes, merge and status, and its
 * executors' cheap paths, without a single H-V solve that succeeds (seconds in all, and the
 * whole file runs under ASan): the shipped plans expand as documented, the far-27.87 rule's
 * hover weight is the model's own trim limit, bad plans exit 2 before any work with the file,
 * line, field and allowed range, the input hashes follow every input and survive the
 * manifest's round trip, the family is the same bytes whatever order its outputs were written
 * in and holds no time, --status reads a failed Slurm task from the files, the local pool
 * reports failing conditions without stopping the others and resumes, and --emit-only writes
 * the Slurm scripts without a scheduler. test_sweep_exec runs real diagrams, locally and on a
 * real Slurm. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include "testkit.h"

#include "app/cli_run.h"
#include "sweep/sweep_testkit.h"

#include "app/sweep/sweep_manifest.h"
#include "app/sweep/sweep_merge.h"
#include "sim/model/atmos.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"

static const char *src_dir(void)
{
    const char *s = getenv("AUTOROT_SOURCE_DIR");
    return s ? s : ".";
}

static int load(const char *rel, sweep_plan *p, sweep_manifest *m)
{
    memset(m, 0, sizeof *m);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", src_dir(), rel);
    file_error e;
    if (sweep_plan_load(path, p, &e) || sweep_manifest_from_plan(p, m, &e)) {
        char buf[1600];
        fprintf(stderr, "%s\n", file_error_format(&e, buf, sizeof buf));
        return -1;
    }
    return 0;
}

/* quick.json: 2 weights x 2 altitudes in the plan's order, distinct 16-digit hashes. */
TEST(quick_plan)
{
    sweep_plan *p = malloc(sizeof *p);
    sweep_manifest m;
    CHECK(load("scenarios/sweeps/quick.json", p, &m) == 0);
    CHECK(m.n == 4);
    static const double w[4] = {5900, 5300, 5900, 5300}, a[4] = {0, 0, 5000, 5000};
    for (int i = 0; i < m.n && i < 4; i++) {
        CHECK(m.c[i].gross_weight_kg == w[i]);
        CHECK(m.c[i].density_altitude_ft == a[i]);
        CHECK(m.c[i].pilot_delay_s == 0.5 && m.c[i].flight_path_deg == 0.0);
        CHECK(strlen(m.c[i].hash) == 16 && strspn(m.c[i].hash, "0123456789abcdef") == 16);
        for (int j = 0; j < i; j++) CHECK(strcmp(m.c[i].hash, m.c[j].hash) != 0);
    }
    CHECK(m.hv.intervals == 10 && m.hv.points == 12 && m.rule == SWEEP_RULE_NONE);
    sweep_manifest_free(&m);
    sweep_plan_free(p);
    free(p);
}

/* far-27.87.json: 8 altitudes from 0 to 7000 ft. The model's S-58 hovers out of ground effect
 * above its 5900 kg at every one of them (its 965 kW do not lapse with altitude, and hover at
 * 5900 kg takes 773-801 kW), so the rule keeps 5900, 5300 and 4700 kg at each: 24 conditions,
 * heaviest first. The hover weight falls with altitude (induced power grows as 1/sqrt(rho)
 * faster than profile power falls). */
TEST(far_27_87_plan)
{
    sweep_plan *p = malloc(sizeof *p);
    sweep_manifest m;
    CHECK(load("scenarios/sweeps/far-27.87.json", p, &m) == 0);
    CHECK(m.rule == SWEEP_RULE_FAR_27_87);
    CHECK(m.n == 24);
    CHECK(m.n_oge == 8);
    for (int i = 0; i < m.n_oge; i++) {
        const sweep_oge *g = &m.oge[i];
        CHECK(g->density_altitude_ft == 1000.0 * i);
        CHECK(g->top_weight_kg == 5900.0);
        CHECK_MSG(g->hover_oge_weight_kg > 5900.0 && !g->hovers_at_limit, "%.0f kg at %.0f ft",
                  g->hover_oge_weight_kg, g->density_altitude_ft);
        if (i) CHECK(g->hover_oge_weight_kg < m.oge[i - 1].hover_oge_weight_kg);
    }
    for (int i = 0; i < m.n; i++)
        CHECK(m.c[i].gross_weight_kg == 5900.0 - 600.0 * (i % 3) &&
              m.c[i].density_altitude_ft == 1000.0 * (i / 3));
    CHECK(m.hv.intervals == 30);
    sweep_manifest_free(&m);
    sweep_plan_free(p);
    free(p);
}

static bool hovers_at(const heli_params *heli, double alt_ft, double w_kg)
{
    heli_params h = *heli;
    h.mass_kg = w_kg;
    model mo;
    const model_opts opts = {0};
    model_init(&mo, &h, atmos_density_kg_m3(alt_ft * UNITS_M_PER_FT), &opts);
    const trim_request rq = {.speed_mps = 0.0};
    trim_result tr;
    return trim_solve(&mo, &rq, &tr, NULL, 0) == TRIM_OK;
}

/* The rule's hover weight is the trim's limit to the kg (hovers there, not 1 kg more), and a
 * weight axis reaching above it is cut there: at sea level the top is the hover weight, the
 * axis's 7000 kg below it stays; at 7000 ft the hover weight is below 7000 kg, which goes. */
TEST(far_27_87_rule_cuts)
{
    char dir[512], plan[600];
    sw_tmpdir(dir, sizeof dir, "sweep-rule");
    snprintf(plan, sizeof plan, "%s/rule.json", dir);
    char text[1024];
    snprintf(text, sizeof text,
             "{\"format\": \"autorot-sweep\", \"format_version\": 1, \"helicopter\": "
             "\"%s/scenarios/helicopters/s58.json\", \"axes\": {\"gross_weight_kg\": [6000, "
             "7000, 7600], \"density_altitude_ft\": [0, 7000]}, \"rule\": \"far-27.87\"}",
             src_dir());
    sw_write(plan, text);
    sweep_plan *p = malloc(sizeof *p);
    sweep_manifest m;
    file_error e;
    const int loaded =
        sweep_plan_load(plan, p, &e) == 0 && sweep_manifest_from_plan(p, &m, &e) == 0;
    CHECK(loaded);
    if (!loaded) {
        free(p);
        return;
    }
    CHECK(m.n_oge == 2);
    const double w0 = m.oge[0].hover_oge_weight_kg, w7 = m.oge[1].hover_oge_weight_kg;
    CHECK_MSG(hovers_at(&p->heli, 0, w0) && !hovers_at(&p->heli, 0, w0 + 1.0), "%.1f kg", w0);
    CHECK_MSG(hovers_at(&p->heli, 7000, w7) && !hovers_at(&p->heli, 7000, w7 + 1.0), "%.1f kg", w7);
    /* Hover power from the trims at 6900 kg: 927 kW at sea level and 972 kW at 7000 ft
     * (autorot trim), against 965 kW: the limits lie near 7100 and 6850 kg. */
    CHECK_MSG(w0 > 7000 && w0 < 7300 && w7 > 6700 && w7 < 7000, "%.0f, %.0f kg", w0, w7);
    CHECK(m.oge[0].top_weight_kg == w0 && m.oge[1].top_weight_kg == w7);
    CHECK(m.n == 5);
    if (m.n == 5) {
        CHECK(m.c[0].gross_weight_kg == w0 && m.c[1].gross_weight_kg == 7000 &&
              m.c[2].gross_weight_kg == 6000);
        CHECK(m.c[3].gross_weight_kg == w7 && m.c[4].gross_weight_kg == 6000 &&
              m.c[3].density_altitude_ft == 7000);
    }
    sweep_manifest_free(&m);
    sweep_plan_free(p);
    free(p);
    sw_rm_rf(dir);
}

/* The input hash follows every input: the same plan gives the same hashes, and the manifest
 * gives back the values bit for bit and the hashes; one more interval, or one byte more in the
 * helicopter file, changes every hash. */
TEST(hashes)
{
    sweep_plan *p = malloc(sizeof *p), *q = malloc(sizeof *q);
    sweep_manifest a, b, c, back;
    CHECK(load("scenarios/sweeps/quick.json", p, &a) == 0);
    CHECK(load("scenarios/sweeps/quick.json", q, &b) == 0);
    for (int i = 0; i < a.n; i++) CHECK_STR(a.c[i].hash, b.c[i].hash);
    char dir[512];
    sw_tmpdir(dir, sizeof dir, "sweep-hash");
    char msg[512];
    CHECK(sweep_dir_prepare(dir, msg, sizeof msg) == 0);
    CHECK(sweep_manifest_write(&a, p->heli_text, p->heli_len, dir, msg, sizeof msg) == 0);
    heli_params heli;
    CHECK_MSG(sweep_manifest_load(dir, &back, &heli, msg, sizeof msg) == 0, "%s", msg);
    CHECK(back.n == a.n && heli.mass_kg == p->heli.mass_kg);
    for (int i = 0; i < a.n && i < back.n; i++) {
        CHECK(memcmp(&a.c[i].gross_weight_kg, &back.c[i].gross_weight_kg, sizeof(double)) == 0);
        CHECK(memcmp(&a.c[i].density_altitude_ft, &back.c[i].density_altitude_ft, sizeof(double)) ==
              0);
        CHECK_STR(back.c[i].hash, a.c[i].hash);
    }
    sweep_manifest_free(&back);
    /* A changed helicopter copy is refused. */
    char hp[600];
    snprintf(hp, sizeof hp, "%s/helicopter.json", dir);
    FILE *f = fopen(hp, "a");
    if (f) {
        fputs(" ", f);
        fclose(f);
    }
    CHECK(sweep_manifest_load(dir, &back, &heli, msg, sizeof msg) != 0 &&
          strstr(msg, "changed") != NULL);
    /* One more interval. */
    q->hv.intervals++;
    sweep_manifest_free(&b);
    CHECK(sweep_manifest_from_plan(q, &b, &(file_error){0}) == 0);
    for (int i = 0; i < a.n; i++) CHECK(strcmp(a.c[i].hash, b.c[i].hash) != 0);
    /* One byte more in the helicopter file. */
    char *t = malloc(q->heli_len + 2);
    memcpy(t, q->heli_text, q->heli_len);
    t[q->heli_len] = '\n';
    free(q->heli_text);
    q->heli_text = t;
    q->heli_len++;
    q->hv.intervals--;
    CHECK(sweep_manifest_from_plan(q, &c, &(file_error){0}) == 0);
    for (int i = 0; i < a.n; i++) CHECK(strcmp(a.c[i].hash, c.c[i].hash) != 0);
    sweep_manifest_free(&a);
    sweep_manifest_free(&b);
    sweep_manifest_free(&c);
    sweep_plan_free(p);
    sweep_plan_free(q);
    free(p);
    free(q);
    sw_rm_rf(dir);
}

/* A bad plan: exit 2 before any work (the output directory is not even created), with the
 * plan's file name and line, the field, and the allowed range or set. */
static void bad_plan(const char *tmp, const char *name, const char *axes_and_more,
                     const char *field, const char *allowed)
{
    char plan[700], text[2048], args[2048], out[700];
    snprintf(plan, sizeof plan, "%s/%s.json", tmp, name);
    snprintf(text, sizeof text,
             "{\n  \"format\": \"autorot-sweep\",\n  \"format_version\": 1,\n"
             "  \"helicopter\": \"%s\",\n%s\n}\n",
             strstr(name, "gear") ? "soft-tail.json" : "../../scenarios/helicopters/s58.json",
             axes_and_more);
    /* The plan's helicopter path is relative to the plan: a copy of s58.json beside it. */
    sw_write(plan, text);
    snprintf(out, sizeof out, "%s/out-%s", tmp, name);
    snprintf(args, sizeof args, "sweep '%s' -o '%s'", plan, out);
    char needle[760]; /* every bad value is on line 5 */
    snprintf(needle, sizeof needle, "%s.json:5: field '", name);
    cli_bad(tmp, args, needle, field);
    cli_bad(tmp, args, allowed, NULL);
    CHECK_MSG(!sw_exists(out), "%s: the output directory was created", name);
}

TEST(bad_plans)
{
    char tmp[512], sub[600], cmd[2048];
    sw_tmpdir(tmp, sizeof tmp, "sweep-bad");
    /* Plans two levels down, so that ../../scenarios/helicopters/s58.json is a copy's path. */
    snprintf(sub, sizeof sub, "%s/a/b", tmp);
    snprintf(cmd, sizeof cmd,
             "mkdir -p '%s' '%s/scenarios/helicopters' && cp '%s/scenarios/helicopters/s58.json' "
             "'%s/scenarios/helicopters/'",
             sub, tmp, src_dir(), tmp);
    CHECK(system(cmd) == 0);
    /* A helicopter whose softer tail wheel carries the file's 5900 kg but sinks past its 0.2 m
     * radius at rest above 0.2 m x 48000 N/m x 8.6 m / 1.3 m = 63507 N, 6476 kg. */
    snprintf(cmd, sizeof cmd,
             "sed 's/\"tail_gear_stiffness_n_per_m\": 81000/\"tail_gear_stiffness_n_per_m\": "
             "48000/' '%s/scenarios/helicopters/s58.json' > '%s/soft-tail.json'",
             src_dir(), sub);
    CHECK(system(cmd) == 0);
    bad_plan(sub, "unknown-axis", "  \"axes\": {\"rotor_rpm\": [230, 239]}", "rotor_rpm",
             "density_altitude_ft");
    bad_plan(sub, "empty-range",
             "  \"axes\": {\"density_altitude_ft\": {\"from\": 7000, \"to\": 0, \"step\": 1000}}",
             "axes.density_altitude_ft.to", "ranges go upward");
    bad_plan(sub, "empty-list", "  \"axes\": {\"gross_weight_kg\": []}", "axes.gross_weight_kg",
             "a list of numbers");
    bad_plan(sub, "heavy", "  \"axes\": {\"gross_weight_kg\": [5900, 8000]}",
             "axes.gross_weight_kg[1]", "2950 to 7670 kg");
    bad_plan(sub, "weak-gear", "  \"axes\": {\"gross_weight_kg\": [5900, 6600]}",
             "axes.gross_weight_kg[1]", "below 6475.98 kg (the landing gear");
    bad_plan(sub, "high",
             "  \"axes\": {\"density_altitude_ft\": {\"from\": 0, \"to\": 12000, \"step\": 4000}}",
             "axes.density_altitude_ft.to", "-1000 to 10000 ft");
    bad_plan(sub, "repeat", "  \"axes\": {\"pilot_delay_s\": [0.5, 1, 0.5]}",
             "axes.pilot_delay_s[2]", "0 to 5 s");
    bad_plan(sub, "aero", "  \"axes\": {\"aero\": [\"modified\", \"clever\"]}", "axes.aero[1]",
             "\"simple\"");
    bad_plan(sub, "rule", "  \"rule\": \"far-29.87\"", "rule", "far-27.87");
    bad_plan(sub, "intervals", "  \"hv\": {\"intervals\": 5}", "hv.intervals", "10 to 200");
    bad_plan(sub, "typo", "  \"axis\": {}", "axis", "axes");
    sw_rm_rf(tmp);
}

/* A synthetic output: autorot hv's keys, with results that depend on the condition and times
 * that depend on `seed` (as two runs' would). */
static void write_output(const char *dir, const sweep_condition *c, double seed, bool ok)
{
    const double w = c->gross_weight_kg / 5900.0, a = c->density_altitude_ft / 1000.0;
    json_t *j = json_object();
    json_object_set_new(j, "label", json_string("RB-MOD, gamma = +0 deg"));
    json_object_set_new(j, "ok", json_boolean(ok));
    json_object_set_new(j, "message", json_string(ok ? "80 solves, 0 failed" : "no hover"));
    const char *keys[3] = {"high_hover", "low_hover", "knee"};
    const double h[3] = {350 * w + 10 * a, 12 / w + a, 85 + 2 * a};
    for (int k = 0; k < 3; k++) {
        json_t *p = json_object(), *s = json_object();
        json_object_set_new(p, "height_ft", ok ? json_real(h[k]) : json_null());
        if (k == 2) json_object_set_new(p, "speed_kt", ok ? json_real(36 * w + a) : json_null());
        json_object_set_new(s, "status", json_string("success"));
        json_object_set_new(s, "ellipse", json_real(1.0 + 0.001 * k));
        json_object_set_new(s, "iterations", json_integer(5 + k));
        json_object_set_new(s, "solve_time_s", json_real(0.1 * seed + k));
        json_object_set_new(p, "solver", s);
        json_object_set_new(j, keys[k], p);
    }
    json_t *b = json_array(), *solves = json_array();
    for (int i = 0; ok && i < 6; i++) {
        json_t *p = json_object();
        json_object_set_new(p, "speed_kt", json_real(i == 0 || i == 5 ? 0.0 : 30 * w + i));
        json_object_set_new(p, "height_ft", json_real(h[1] + (h[0] - h[1]) * i / 5.0));
        json_object_set_new(p, "branch", json_string(i == 0 || i == 5 ? "key" : "lower"));
        json_object_set_new(p, "solves", json_integer(i));
        json_array_append_new(b, p);
    }
    for (int i = 0; i < 3; i++) {
        json_t *s = json_object();
        json_object_set_new(s, "solve_time_s", json_real(seed * i));
        json_array_append_new(solves, s);
    }
    json_object_set_new(j, "boundary", b);
    json_object_set_new(j, "heights_unsafe_to_speed_max", json_integer(0));
    json_object_set_new(j, "solves", solves);
    json_object_set_new(j, "failed_solves", json_integer(0));
    json_object_set_new(j, "wall_time_s", json_real(seed));
    json_object_set_new(j, "total_wall_time_s", json_real(seed));
    json_object_set_new(j, "input_hash", json_string(c->hash));
    char path[1024];
    snprintf(path, sizeof path, "%s/conditions/%s.json", dir, c->hash);
    json_dump_file(j, path, JSON_INDENT(1) | JSON_PRESERVE_ORDER);
    json_decref(j);
}

static void plan_dir(const char *dir, sweep_manifest *m)
{
    sweep_plan *p = malloc(sizeof *p);
    char msg[512];
    CHECK(load("scenarios/sweeps/quick.json", p, m) == 0);
    CHECK(sweep_dir_prepare(dir, msg, sizeof msg) == 0);
    CHECK(sweep_manifest_write(m, p->heli_text, p->heli_len, dir, msg, sizeof msg) == 0);
    sweep_plan_free(p);
    free(p);
}

/* The family from the same results written in two orders with different times: the same
 * bytes, with no time in it; one output missing: nothing merged and the condition named; one
 * failed: merged with "ok": false and status 1. */
TEST(merge_is_deterministic)
{
    char a[512], b[512], fa[600], fb[600], msg[1024];
    sw_tmpdir(a, sizeof a, "sweep-merge-a");
    sw_tmpdir(b, sizeof b, "sweep-merge-b");
    sweep_manifest m;
    plan_dir(a, &m);
    sweep_manifest mb;
    plan_dir(b, &mb);
    for (int i = 0; i < m.n; i++) write_output(a, &m.c[i], 1.0 + i, true);
    for (int i = m.n - 1; i >= 0; i--) write_output(b, &m.c[i], 17.0 * (i + 2), true);
    sweep_tally t;
    CHECK_MSG(sweep_merge(a, &t, msg, sizeof msg) == 0, "%s", msg);
    CHECK(t.ok == 4 && t.figures == 5);
    CHECK_MSG(sweep_merge(b, &t, msg, sizeof msg) == 0, "%s", msg);
    snprintf(fa, sizeof fa, "%s/family.json", a);
    snprintf(fb, sizeof fb, "%s/family.json", b);
    CHECK(sw_same_bytes(fa, fb));
    char *text = cli_read_file(fa, NULL);
    CHECK(text && !strstr(text, "time_s") && !strstr(text, a));
    json_t *j = json_loads(text ? text : "", 0, NULL);
    CHECK(json_array_size(json_object_get(j, "conditions")) == 4);
    const json_t *c1 = json_array_get(json_object_get(j, "conditions"), 1);
    CHECK(json_number_value(json_object_get(c1, "gross_weight_kg")) == 5300.0);
    CHECK(json_is_true(json_object_get(c1, "ok")));
    /* As written (12 significant digits). */
    CHECK_REL(json_number_value(json_object_get(json_object_get(c1, "knee"), "speed_kt")),
              36 * 5300.0 / 5900.0, 1e-11);
    json_decref(j);
    free(text);
    char fig[700];
    snprintf(fig, sizeof fig, "%s/figures", a);
    CHECK(sw_count(fig, ".png", "boundaries-") == 4 && sw_count(fig, ".png", "key-points") == 1);
    /* One missing. */
    char out[700];
    snprintf(out, sizeof out, "%s/conditions/%s.json", b, m.c[2].hash);
    remove(out);
    CHECK(sweep_merge(b, &t, msg, sizeof msg) == 1 && t.missing == 1);
    CHECK_MSG(strstr(msg, "#2 (5900 kg, 5000 ft") != NULL, "%s", msg);
    /* One failed. */
    write_output(b, &m.c[2], 3.0, false);
    CHECK(sweep_merge(b, &t, msg, sizeof msg) == 1 && t.failed == 1 && t.ok == 3);
    j = json_load_file(fb, 0, NULL);
    CHECK(
        json_is_false(json_object_get(json_array_get(json_object_get(j, "conditions"), 2), "ok")));
    json_decref(j);
    /* An output of another condition under this one's name is not taken. */
    char other[700];
    snprintf(other, sizeof other, "%s/conditions/%s.json", b, m.c[3].hash);
    rename(other, out);
    CHECK(sweep_output_state(b, &m.c[2], NULL, NULL, 0) == SWEEP_OUT_MISSING);
    sweep_manifest_free(&m);
    sweep_manifest_free(&mb);
    sw_rm_rf(a);
    sw_rm_rf(b);
}

/* --status from the files alone: a Slurm round whose task 1 failed names its condition and
 * its log, and says what is missing. */
TEST(status_from_files)
{
    char d[512], p[700];
    sw_tmpdir(d, sizeof d, "sweep-status");
    sweep_manifest m;
    plan_dir(d, &m);
    write_output(d, &m.c[0], 1, true);
    write_output(d, &m.c[1], 1, true);
    write_output(d, &m.c[2], 1, false);
    snprintf(p, sizeof p, "%s/slurm", d);
    mkdir(p, 0777);
    snprintf(p, sizeof p, "%s/slurm/tasks-1.txt", d);
    sw_write(p, "0 1\n2 3\n");
    snprintf(p, sizeof p, "%s/slurm/round-1.json", d);
    sw_write(p, "{\"round\": 1, \"array_job\": \"41\", \"merge_job\": \"42\", \"tasks\": 2}");
    snprintf(p, sizeof p, "%s/slurm/task-1-0.json", d);
    sw_write(p, "{\"state\": \"done\", \"failed\": []}");
    snprintf(p, sizeof p, "%s/slurm/task-1-1.json", d);
    sw_write(p, "{\"state\": \"failed\", \"failed\": [2], \"log\": \"logs/sweep-41_1.log\"}");
    cli_result *r = malloc(sizeof *r);
    char args[700];
    snprintf(args, sizeof args, "sweep --status '%s'", d);
    cli_run(r, d, args);
    CHECK(r->status == 1);
    CHECK_MSG(strstr(r->out, "condition #2 (5900 kg, 5000 ft, +0 deg, 0.5 s, RB-MOD) FAILED: "
                             "no hover") != NULL,
              "%s", r->out);
    CHECK_MSG(strstr(r->out, "array task 1 FAILED (log ") && strstr(r->out, "logs/sweep-41_1.log"),
              "%s", r->out);
    CHECK_MSG(strstr(r->out, "done 3 (2 ok, 1 failed), missing 1"), "%s", r->out);
    CHECK_MSG(strstr(r->out, "array job 41, merge job 42"), "%s", r->out);
    snprintf(args, sizeof args, "sweep --status '%s/nothing'", d);
    cli_run(r, d, args);
    CHECK(r->status == 2 && strstr(r->err, "not a sweep directory"));
    free(r);
    sweep_manifest_free(&m);
    sw_rm_rf(d);
}

/* The local pool with two conditions that fail at once (the S-58 cannot hover at 7600 and
 * 7650 kg: its trim needs more than the engine's power): each is reported with its message,
 * neither stops the other, the family says "ok": false for both, the exit status is 1, and a
 * second run finds both done. */
TEST(local_pool_failures)
{
    char d[512], plan[700], out[700], text[1024], args[2048];
    sw_tmpdir(d, sizeof d, "sweep-pool");
    snprintf(plan, sizeof plan, "%s/fail.json", d);
    snprintf(text, sizeof text,
             "{\"format\": \"autorot-sweep\", \"format_version\": 1, \"helicopter\": "
             "\"%s/scenarios/helicopters/s58.json\", \"axes\": {\"gross_weight_kg\": [7600, "
             "7650]}, \"hv\": {\"intervals\": 10}}",
             src_dir());
    sw_write(plan, text);
    snprintf(out, sizeof out, "%s/sweep", d); /* not out: cli_run's capture */
    snprintf(args, sizeof args, "sweep '%s' -o '%s' --jobs 2", plan, out);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, d, args);
    CHECK_MSG(r->status == 1, "exit %d: %s", r->status, r->err);
    CHECK_MSG(strstr(r->err, "#0 7600 kg") && strstr(r->err, "#1 7650 kg"), "%s", r->err);
    CHECK(strstr(r->err, "2/2 done (2 failed)") != NULL);
    /* hv.c says why: the hover trim needs more than the engine's 965 kW. */
    CHECK_MSG(strstr(r->err, "FAILED: no landing from hover solved (no powered trim at 0.0 kt") &&
                  strstr(r->err, "the engine gives 965 kW)"),
              "%s", r->err);
    char conds[800];
    snprintf(conds, sizeof conds, "%s/conditions", out);
    CHECK(sw_count(conds, ".json", NULL) == 2 && sw_count(conds, ".tmp", NULL) == 0);
    char fam[800];
    snprintf(fam, sizeof fam, "%s/family.json", out);
    json_t *j = json_load_file(fam, 0, NULL);
    CHECK(json_integer_value(json_object_get(json_object_get(j, "summary"), "failed")) == 2);
    json_decref(j);
    cli_run(r, d, args);
    CHECK(r->status == 1 && strstr(r->err, "2 already done, 0 to compute"));
    free(r);
    sw_rm_rf(d);
}

/* --emit-only: the scripts and the task list without a scheduler, K conditions a line, the
 * array's %N and the merge on afterok in the submit script; a site's edit of sweep.sbatch
 * survives the next round. And the executor's options are checked first. */
TEST(slurm_emit_only)
{
    char d[512], args[1024], p[700];
    sw_tmpdir(d, sizeof d, "sweep-emit");
    snprintf(args, sizeof args,
             "sweep scenarios/sweeps/quick.json -o '%s/sweep' --executor slurm --emit-only "
             "--conditions-per-task 3 --max-running 2 --partition debug",
             d);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, d, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    CHECK(strstr(r->err, "nothing submitted") != NULL);
    snprintf(p, sizeof p, "%s/sweep/slurm/tasks-1.txt", d);
    char *t = cli_read_file(p, NULL);
    CHECK_STR(t ? t : "", "0 1 2\n3\n");
    free(t);
    snprintf(p, sizeof p, "%s/sweep/slurm/submit-1.sh", d);
    t = cli_read_file(p, NULL);
    CHECK(t && strstr(t, "--array=0-1%2 ") &&
          strstr(t, "--dependency=afterok:$id --kill-on-invalid-dep=yes"));
    free(t);
    snprintf(p, sizeof p, "%s/sweep/sweep.sbatch", d);
    t = cli_read_file(p, NULL);
    CHECK(t && strstr(t, "#SBATCH --partition=debug\n") &&
          strstr(t, "sweep --run-task \"$SLURM_ARRAY_TASK_ID\" --task-list \"$1\" -o '/"));
    free(t);
    FILE *f = fopen(p, "a");
    if (f) {
        fputs("#SBATCH --time=5\n", f);
        fclose(f);
    }
    cli_run(r, d, args);
    CHECK(r->status == 0 && strstr(r->err, "kept"));
    t = cli_read_file(p, NULL);
    CHECK(t && strstr(t, "#SBATCH --time=5\n"));
    free(t);
    snprintf(p, sizeof p, "%s/sweep/slurm/tasks-2.txt", d);
    CHECK(sw_exists(p));
    /* Options. */
    cli_bad(d, "sweep scenarios/sweeps/quick.json -o x --partition debug", "--partition",
            "with --executor slurm");
    cli_bad(d, "sweep scenarios/sweeps/quick.json -o x --executor slurm --jobs 2", "--jobs", NULL);
    cli_bad(d, "sweep scenarios/sweeps/quick.json -o x --executor slurm --emit-only --wait",
            "--wait", NULL);
    cli_bad(d, "sweep scenarios/sweeps/quick.json -o x --executor pbs", "--executor",
            "local, slurm");
    cli_bad(d, "sweep scenarios/sweeps/quick.json -o x --jobs 0", "--jobs", "1 to 256");
    cli_bad(d, "sweep scenarios/sweeps/quick.json", "-o DIR", NULL);
    free(r);
    sw_rm_rf(d);
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    RUN(quick_plan);
    RUN(far_27_87_plan);
    RUN(far_27_87_rule_cuts);
    RUN(hashes);
    RUN(bad_plans);
    RUN(merge_is_deterministic);
    RUN(status_from_files);
    RUN(local_pool_failures);
    RUN(slurm_emit_only);
    return TESTKIT_DONE();
}
