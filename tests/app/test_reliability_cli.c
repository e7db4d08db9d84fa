/* test_reliability_cli.c: issue 15's bad inputs through the real command line, each refused
 * with exit status 2 and a message naming the file or option, the value and the range that
 * works, before any work is done; and summaries that name only what is there. The reproducers
 * of ../shared/reliability/ are generated here (a scenario with a 4000-byte key over 10^6
 * numbers, a start at 0 ft, a tail wheel under the c.g., a manual failure headless) in a
 * temporary directory holding helicopters/s58.json. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, before any system header */
#include "testkit.h"

#include "cli_run.h"

#include <jansson.h>
#include <math.h>
#include <stdbool.h>
#include <sys/stat.h>

#include "sim/files/hash.h"

static char tmp[256];

/* ---- files ------------------------------------------------------------------------------- */

static void spit(const char *path, const char *text, size_t n)
{
    FILE *f = fopen(path, "wb");
    CHECK_MSG(f != NULL, "cannot write %s", path);
    if (!f) return;
    CHECK(fwrite(text, 1, n, f) == n);
    fclose(f);
}

/* tmp/name */
static const char *at(char *buf, size_t size, const char *name)
{
    snprintf(buf, size, "%s/%s", tmp, name);
    return buf;
}

/* A hard link (POSIX link(2)). */
static int link_file(const char *from, const char *to)
{
    return link(from, to);
}

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* text with the first occurrence of old replaced by rep (a new string). */
static char *replace(const char *text, const char *old, const char *rep)
{
    const char *p = strstr(text, old);
    if (!p) {
        fprintf(stderr, "no '%s' to replace\n", old);
        exit(1);
    }
    const size_t n = strlen(text), o = strlen(old), r = strlen(rep);
    char *out = malloc(n - o + r + 1);
    memcpy(out, text, (size_t)(p - text));
    memcpy(out + (p - text), rep, r);
    memcpy(out + (p - text) + r, p + o, n - (size_t)(p - text) - o + 1);
    return out;
}

/* The default scenario with the given edits (pairs of old, new; NULL-terminated), written to
 * tmp/name (its helicopter is tmp/helicopters/s58.json). */
static void scenario_file(const char *name, const char *const *edits)
{
    char path[600];
    char *src = cli_read_file("scenarios/default.json", NULL);
    CHECK(src != NULL);
    if (!src) return;
    for (int i = 0; edits && edits[i]; i += 2) {
        char *t = replace(src, edits[i], edits[i + 1]);
        free(src);
        src = t;
    }
    spit(at(path, sizeof path, name), src, strlen(src));
    free(src);
}

static json_t *run_json(const char *args, int status, char *err, size_t err_size)
{
    return cli_run_json(tmp, args, status, err, err_size);
}

static const char *str(const json_t *j, const char *key)
{
    const char *s = json_string_value(json_object_get(j, key));
    return s ? s : "";
}

/* ---- item 1: the position index ------------------------------------------------------------ */

TEST(json_index_bounded)
{
    /* The reproducer: one 4000-byte key over 10^6 numbers, 2 MB. It took 2.8 GB and 25 s in
     * the position index; now it is indexed in about a second and refused (it has no
     * format_version). The memory bound itself is tests/files/test_json_where.c's. */
    enum { KEY = 4000, N = 1000000 };
    const size_t cap = 64 + KEY + 2 * (size_t)N;
    char *t = malloc(cap);
    size_t n = (size_t)snprintf(t, cap, "{\"format\":\"autorot-scenario\",\"");
    memset(t + n, 'k', KEY);
    n += KEY;
    n += (size_t)snprintf(t + n, cap - n, "\":[");
    for (int i = 0; i < N; i++) {
        if (i) t[n++] = ',';
        t[n++] = '0';
    }
    n += (size_t)snprintf(t + n, cap - n, "]}");
    char path[600], args[4096];
    spit(at(path, sizeof path, "wide.json"), t, n);
    free(t);
    snprintf(args, sizeof args, "sim '%s'", path);
    cli_bad(tmp, args, "wide.json:1: field 'format_version'", "must be 1");
    /* Devices are not read (a fuzzed helicopter path could name /dev/zero or a terminal). */
    cli_bad(tmp, "sim /dev/zero", "/dev/zero: cannot read", "not a regular file");
    cli_bad(tmp, "sim scenarios", "scenarios: cannot read", "a directory");
}

/* ---- item 2: what cannot be flown ---------------------------------------------------------- */

TEST(start_on_the_ground)
{
    /* The touchdown came 2 s before the failure: time_s -1.999 and a verdict ("safe" at 0 kt
     * although the engine never failed). */
    static const char *const h0_70[] = {"\"height_ft\": 400", "\"height_ft\": 0", NULL};
    static const char *const h0_0[] = {"\"height_ft\": 400, \"speed_kt\": 70",
                                       "\"height_ft\": 0, \"speed_kt\": 0", NULL};
    scenario_file("h0.json", h0_70);
    scenario_file("h0s0.json", h0_0);
    char path[600], args[4096];
    snprintf(args, sizeof args, "sim '%s'", at(path, sizeof path, "h0.json"));
    cli_bad(tmp, args, "h0.json:8: field 'initial.height_ft' = 0",
            "more than 0 and at most 10000 ft");
    snprintf(args, sizeof args, "sim '%s' --pilot hold", at(path, sizeof path, "h0s0.json"));
    cli_bad(tmp, args, "h0s0.json:8: field 'initial.height_ft' = 0", "wheels are on the ground");
    /* A wheel in the ground at the trim attitude: the hover trims 1.1 deg nose up. */
    static const char *const low[] = {"\"height_ft\": 400, \"speed_kt\": 70",
                                      "\"height_ft\": 0.3, \"speed_kt\": 0", NULL};
    scenario_file("low.json", low);
    snprintf(args, sizeof args, "sim '%s' --pilot hold", at(path, sizeof path, "low.json"));
    cli_bad(tmp, args, "low.json:8: field 'initial.height_ft' = 0.3", "tail wheel");
    snprintf(args, sizeof args, "replay '%s' --pilot hold --no-ghost --frames '%s/lowf'",
             at(path, sizeof path, "low.json"), tmp);
    cli_bad(tmp, args, "low.json:8: field 'initial.height_ft' = 0.3", "tail wheel");
}

TEST(tail_wheel_under_the_cg)
{
    /* tail_gear_x_m 0 passed, and ODE's contact solver failed 25.9 s into the run, after the
     * touchdown had been graded "safe" (status error beside verdict safe). */
    char path[600], args[4096];
    char *heli = cli_read_file("scenarios/helicopters/s58.json", NULL);
    CHECK(heli != NULL);
    if (!heli) return;
    char *bad = replace(heli, "\"tail_gear_x_m\": -7.3", "\"tail_gear_x_m\": 0");
    spit(at(path, sizeof path, "helicopters/s58-tail_gear_x_m-0.json"), bad, strlen(bad));
    free(bad);
    free(heli);
    static const char *const ed[] = {"helicopters/s58.json", "helicopters/s58-tail_gear_x_m-0.json",
                                     NULL};
    scenario_file("tail0.json", ed);
    snprintf(args, sizeof args, "sim '%s'", at(path, sizeof path, "tail0.json"));
    cli_bad(tmp, args, "s58-tail_gear_x_m-0.json:72: field 'landing_gear.tail_gear_x_m' = 0",
            "at least -30 and less than -3.34303 m");
}

/* Rewrites a recording's scenario hash to that of scenario (and its helicopter file), and says
 * the window's failure key failed the engine (what a recording of a manual failure holds). */
static void retarget_recording(const char *rec, const char *scenario, const char *heli)
{
    size_t ns = 0, nh = 0, nr = 0;
    char *s = cli_read_file(scenario, &ns), *h = cli_read_file(heli, &nh),
         *r = cli_read_file(rec, &nr);
    CHECK(s && h && r);
    if (s && h && r) {
        const uint64_t hash = hash_fnv1a(hash_fnv1a(HASH_FNV1A_INIT, s, ns), h, nh);
        char *line = strstr(r, "# scenario_hash ");
        CHECK(line != NULL);
        if (line) {
            char hex[17];
            snprintf(hex, sizeof hex, "%016llx", (unsigned long long)hash);
            memcpy(line + strlen("# scenario_hash "), hex, 16);
            char *src = strstr(r, "# failure_source scenario\n");
            CHECK(src != NULL);
            if (src) { /* "scenario" -> "key" */
                char *t = replace(r, "# failure_source scenario\n", "# failure_source key\n");
                spit(rec, t, strlen(t));
                free(t);
            } else {
                spit(rec, r, nr);
            }
        }
    }
    free(s);
    free(h);
    free(r);
}

TEST(manual_failure_headless)
{
    /* It never fired: a 120 s run, verdict "none", exit 0. */
    static const char *const manual[] = {"\"time_s\": 2.0", "\"manual\": true", NULL};
    scenario_file("manual.json", manual);
    char path[600], args[4096], rec[600], out[600];
    at(path, sizeof path, "manual.json");
    const char *where = "manual.json:9: field 'failure.manual' = true";
    snprintf(args, sizeof args, "sim '%s'", path);
    cli_bad(tmp, args, where, "nobody to press the key");
    snprintf(args, sizeof args, "sim '%s' --pilot optimal", path);
    cli_bad(tmp, args, where, "\"time_s\" or \"below_height_ft\"");
    snprintf(args, sizeof args, "replay '%s' --frames '%s'", path, at(out, sizeof out, "mf"));
    cli_bad(tmp, args, where, "nobody to press the key");
    CHECK(!exists(out));
    snprintf(args, sizeof args, "optimal '%s' -o '%s'", path, at(out, sizeof out, "mo.json"));
    cli_bad(tmp, args, where, "nobody to press the key");
    CHECK(!exists(out));

    /* A recording of the same flight with its failure step supplies it (as one of `autorot
     * fly` would): the failure happens at the recorded step, 2.0 s. */
    scenario_file("timed.json", NULL);
    snprintf(args, sizeof args, "sim '%s' --pilot flight-test --record '%s'",
             at(out, sizeof out, "timed.json"), at(rec, sizeof rec, "manual-rec.csv"));
    json_t *j = run_json(args, 0, NULL, 0);
    json_decref(j);
    char heli[600];
    retarget_recording(rec, path, at(heli, sizeof heli, "helicopters/s58.json"));
    snprintf(args, sizeof args, "sim '%s' --pilot 'recorded:%s'", path, rec);
    j = run_json(args, 0, NULL, 0);
    if (j) {
        CHECK_STR(str(j, "verdict"), "safe");
        CHECK_NEAR(json_number_value(json_object_get(j, "failure_time_s")), 2.0, 1e-9);
    }
    json_decref(j);
    /* Without its failure row it is refused, naming the recording. */
    size_t n = 0;
    char *r = cli_read_file(rec, &n);
    if (r) {
        char *row = strstr(r, ",1\n");
        CHECK(row != NULL);
        if (row) row[1] = '0';
        spit(rec, r, n);
        free(r);
    }
    snprintf(args, sizeof args, "sim '%s' --pilot 'recorded:%s'", path, rec);
    cli_bad(tmp, args, "manual-rec.csv:8: field 'failure' = 0", "no failure step");
}

TEST(error_has_no_verdict)
{
    /* A pilot that descends before the failure: the recording of a hold at 30 ft whose
     * collective is lowered to 2.05 deg from the first step, while the failure is due at 10 s.
     * The contact used to be graded; now the run fails with no verdict. */
    static const char *const hover[] = {"\"height_ft\": 400, \"speed_kt\": 70",
                                        "\"height_ft\": 30, \"speed_kt\": 0", "\"time_s\": 2.0",
                                        "\"time_s\": 10.0", NULL};
    scenario_file("hover.json", hover);
    char path[600], rec[600], args[4096];
    at(path, sizeof path, "hover.json");
    snprintf(args, sizeof args, "sim '%s' --pilot hold --record '%s'", path,
             at(rec, sizeof rec, "down.csv"));
    json_t *j = run_json(args, 0, NULL, 0);
    json_decref(j);
    size_t n = 0;
    char *r = cli_read_file(rec, &n);
    CHECK(r != NULL);
    if (!r) return;
    /* Every row: step,0.0357792,cyclic,failure (2.05 deg, inside the 2 to 18 deg rigging). */
    char *out = malloc(n + 64);
    size_t k = 0;
    for (const char *p = r; *p;) {
        const char *e = strchr(p, '\n');
        const size_t len = e ? (size_t)(e - p + 1) : strlen(p);
        const char *c1 = memchr(p, ',', len);
        if (p[0] >= '0' && p[0] <= '9' && c1) { /* a row, not the header */
            const char *c2 = memchr(c1 + 1, ',', len - (size_t)(c1 + 1 - p));
            memcpy(out + k, p, (size_t)(c1 - p + 1));
            k += (size_t)(c1 - p + 1);
            memcpy(out + k, "0.0357792", 9);
            k += 9;
            memcpy(out + k, c2, len - (size_t)(c2 - p));
            k += len - (size_t)(c2 - p);
        } else {
            memcpy(out + k, p, len);
            k += len;
        }
        p += len;
    }
    spit(rec, out, k);
    free(out);
    free(r);
    char err[8192];
    snprintf(args, sizeof args, "sim '%s' --pilot 'recorded:%s'", path, rec);
    j = run_json(args, 1, err, sizeof err);
    if (j) {
        CHECK_STR(str(j, "status"), "error");
        CHECK_STR(str(j, "verdict"), "none");
        CHECK(json_is_null(json_object_get(j, "time_s")));
        CHECK(json_is_null(json_object_get(j, "touchdown_w_mps")));
        CHECK_MSG(strstr(str(j, "reason"), "before the power failure") != NULL, "%s",
                  str(j, "reason"));
    }
    json_decref(j);
}

/* ---- item 4: every option checked before any work ---------------------------------------- */

/* Bad input: exit 2, the needles in stderr, nothing solved, flown or written (out, if given,
 * does not appear). */
static int bad_count;
static void bad_before_work(const char *args, const char *needle1, const char *needle2,
                            const char *out)
{
    cli_bad(tmp, args, needle1, needle2);
    bad_count++;
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(strstr(r->err, "solving") == NULL && strstr(r->err, " frames (") == NULL &&
                  strstr(r->err, " frames in ") == NULL,
              "autorot %s worked before refusing: %s", args, r->err);
    free(r);
    if (out) CHECK_MSG(!exists(out), "autorot %s wrote %s", args, out);
}

TEST(options_checked_before_work)
{
    char a[4096], f[600], g[600], d[600], sc10[600];
    const char *S = "scenarios/default.json";
    at(d, sizeof d, "frames");
    /* The frames directory: empty, a file, inside a file. They used to fail after the ghost's
     * solve (exit 1). */
    snprintf(a, sizeof a, "replay %s --frames ''", S);
    bad_before_work(a, "'--frames'", "is empty", NULL);
    spit(at(f, sizeof f, "plain-file"), "x", 1);
    snprintf(a, sizeof a, "replay %s --frames '%s'", S, f);
    bad_before_work(a, "'--frames'", "is a file, not a directory", NULL);
    snprintf(a, sizeof a, "replay %s --frames '%s/sub'", S, f);
    bad_before_work(a, "'--frames'", "cannot be created", NULL);
    /* Output files by extension, after every frame or the solve before. */
    snprintf(a, sizeof a, "replay %s --frames '%s' --debrief '%s'", S, d, at(f, sizeof f, "x.txt"));
    bad_before_work(a, "'--debrief'", ".png or .svg", f);
    CHECK(!exists(d));
    static const char *const plots[] = {"plot", "locus", "path"};
    for (int i = 0; i < 3; i++) {
        snprintf(a, sizeof a, "optimal %s -o '%s' --%s '%s'", S, at(g, sizeof g, "o.json"),
                 plots[i], at(f, sizeof f, "x.txt"));
        char opt[32];
        snprintf(opt, sizeof opt, "'--%s'", plots[i]);
        bad_before_work(a, opt, ".png or .svg", g);
    }
    snprintf(a, sizeof a, "hv scenarios/helicopters/s58.json -o '%s' --plot '%s'",
             at(g, sizeof g, "hv.json"), at(f, sizeof f, "hv.jpeg"));
    bad_before_work(a, "'--plot'", ".png or .svg", g);
    /* Outputs in a directory that does not exist, or that are directories. */
    snprintf(a, sizeof a, "optimal %s -o '%s/no/such/dir/o.json'", S, tmp);
    bad_before_work(a, "'--output'", "does not exist", NULL);
    snprintf(a, sizeof a, "optimal %s -o '%s' --csv '%s/no/t.csv'", S, at(g, sizeof g, "o.json"),
             tmp);
    bad_before_work(a, "'--csv'", "does not exist", g);
    snprintf(a, sizeof a, "sim %s --telemetry '%s'", S, tmp);
    bad_before_work(a, "'--telemetry'", "is a directory", NULL);
    snprintf(a, sizeof a, "sim %s --record ''", S);
    bad_before_work(a, "'--record'", "is empty", NULL);
    snprintf(a, sizeof a, "curves inflow --rotor-aoa-deg 45 -o '%s/no/c.csv'", tmp);
    bad_before_work(a, "'--output'", "does not exist", NULL);
    /* Numbers are plain decimals: 0x1e was 30 frames/s. */
    static const char *const numbers[] = {"0x1e", "inf", "nan", " 30", "30 ",
                                          "1e",   "+",   ".",   "3,0", "0x1p4"};
    for (size_t i = 0; i < sizeof numbers / sizeof numbers[0]; i++) {
        snprintf(a, sizeof a, "replay %s --frames '%s' --fps '%s'", S, d, numbers[i]);
        bad_before_work(a, "'--fps'", "decimal number from 1 to 120", d);
    }
    snprintf(a, sizeof a, "replay %s --frames '%s' --size ' 64x64'", S, d);
    bad_before_work(a, "'--size'", "WIDTHxHEIGHT", d);
    snprintf(a, sizeof a, "replay %s --frames '%s' --size 0x40x0x40", S, d);
    bad_before_work(a, "'--size'", "WIDTHxHEIGHT", d);
    /* Telemetry rates the step cannot give: 1000 Hz from a 10 ms step was 100 Hz. */
    static const char *const step10[] = {"\"physics_step_s\": 0.001", "\"physics_step_s\": 0.01",
                                         NULL};
    scenario_file("step10.json", step10);
    at(sc10, sizeof sc10, "step10.json");
    snprintf(a, sizeof a, "sim '%s' --telemetry-hz 1000 --telemetry '%s'", sc10,
             at(f, sizeof f, "t.csv"));
    bad_before_work(a, "'--telemetry-hz' = 1000", "at most 100 rows per second", f);
    snprintf(a, sizeof a, "sim %s --telemetry-hz 30", S);
    bad_before_work(a, "'--telemetry-hz' = 30", "30.303 Hz (a row every 33 steps)", NULL);
    snprintf(a, sizeof a, "replay '%s' --frames '%s' --telemetry-hz 60", sc10, d);
    bad_before_work(a, "'--telemetry-hz' = 60", "100 Hz divided by a whole number", d);
    /* A rate the step gives is taken: 50 Hz from 10 ms. */
    snprintf(a, sizeof a, "sim '%s' --telemetry-hz 50 --telemetry '%s'", sc10, f);
    json_t *j = run_json(a, 0, NULL, 0);
    json_decref(j);
    size_t n = 0;
    char *t = cli_read_file(f, &n);
    if (t) {
        /* The first step's row, then every second step's. */
        CHECK_MSG(strstr(t, "\n0.02,") != NULL && strstr(t, "\n0.03,") == NULL &&
                      strstr(t, "\n0.04,") != NULL,
                  "not 50 Hz: %.300s", t);
    }
    free(t);
    /* A rate as the refusal prints it is taken (333.333 Hz from 1 ms: a row every 3 steps), and
     * so is the same rate to fewer digits (333.3: within a thousandth of a step a row); 333 is
     * a thousandth of the rate off, a hundredth of a step a row: refused. */
    static const char *const rates[] = {"333.333", "333.3", "30.303"};
    for (int i = 0; i < 3; i++) {
        snprintf(a, sizeof a, "sim %s --pilot hold --telemetry-hz %s --telemetry '%s'", S, rates[i],
                 f);
        char err[2048];
        json_decref(run_json(a, 0, err, sizeof err));
        CHECK_MSG(strstr(err, "a row every") != NULL, "%s: %s", rates[i], err);
        t = cli_read_file(f, &n);
        if (t) {
            const char *every3 = "\n0.003,", *every33 = "\n0.033,";
            CHECK_MSG(strstr(t, i < 2 ? every3 : every33) != NULL && strstr(t, "\n0.002,") == NULL,
                      "%s Hz: not every %d steps: %.200s", rates[i], i < 2 ? 3 : 33, t);
        }
        free(t);
    }
    snprintf(a, sizeof a, "sim %s --telemetry-hz 333", S);
    bad_before_work(a, "'--telemetry-hz' = 333", "333.333 Hz (a row every 3 steps)", NULL);
    /* An output naming an input or another output, through other spellings and links. */
    char heli[600];
    at(heli, sizeof heli, "helicopters/s58.json");
    at(g, sizeof g, "timed.json");
    scenario_file("timed.json", NULL);
    snprintf(a, sizeof a, "sim '%s' --telemetry '%s'", g, g);
    bad_before_work(a, "'--telemetry'", "the scenario file", NULL);
    snprintf(a, sizeof a, "sim '%s' --telemetry '%s/helicopters/../helicopters/s58.json'", g, tmp);
    bad_before_work(a, "'--telemetry'", "its helicopter file", NULL);
    char link[600];
    at(link, sizeof link, "link-to-scenario.json");
    CHECK(symlink(g, link) == 0);
    snprintf(a, sizeof a, "sim '%s' --record '%s'", g, link);
    bad_before_work(a, "'--record'", "the scenario file", NULL);
    at(link, sizeof link, "hard-link-to-heli.json");
    CHECK(link_file(heli, link) == 0);
    snprintf(a, sizeof a, "sim '%s' --record '%s'", g, link);
    bad_before_work(a, "'--record'", "its helicopter file", NULL);
    snprintf(a, sizeof a, "sim '%s' --telemetry '%s/same.csv' --record '%s/./same.csv'", g, tmp,
             tmp);
    bad_before_work(a, "'--record'", "two outputs cannot share a file", NULL);
    CHECK(!exists(at(f, sizeof f, "same.csv")));
    snprintf(a, sizeof a, "optimal '%s' -o '%s/o2.json' --plot '%s/../%s/o2.json'", g, tmp, tmp,
             strrchr(tmp, '/') + 1);
    bad_before_work(a, "'--plot'", ".png or .svg", NULL);
    snprintf(a, sizeof a, "optimal '%s' -o '%s/o3.png' --plot '%s/o3.png'", g, tmp, tmp);
    bad_before_work(a, "'--plot'", "two outputs cannot share a file", NULL);
    snprintf(a, sizeof a, "replay '%s' --frames '%s' --record '%s/telemetry.csv'", g, d, d);
    bad_before_work(a, "'--record'", "two outputs cannot share a file", d);
    snprintf(a, sizeof a, "replay '%s' --frames '%s' --debrief '%s/frame_00003.png'", g, d, d);
    bad_before_work(a, "'--debrief'", "one of the frames", d);
    snprintf(a, sizeof a, "replay '%s' --frames '%s' --pilot 'recorded:%s/summary.json'", g, d, d);
    bad_before_work(a, "'--frames'", "an output would overwrite an input", d);
    snprintf(a, sizeof a, "replay '%s' --frames '%s' --from 200", g, d);
    bad_before_work(a, "'--from' = 200", "-2 to 118 s", d);
    snprintf(a, sizeof a, "curves torque --thrust-coefficient 0.005 --helicopter '%s' -o '%s'",
             heli, heli);
    bad_before_work(a, "'--output'", "an output would overwrite an input", NULL);
    /* And the inputs are intact. */
    size_t hn = 0;
    char *h = cli_read_file(heli, &hn),
         *orig = cli_read_file("scenarios/helicopters/s58.json", NULL);
    CHECK(h && orig && strcmp(h, orig) == 0);
    free(h);
    free(orig);
}

/* A helicopter, the shipped one with one edit, as tmp/helicopters/NAME, and a scenario
 * tmp/SCEN flying it (the default one). */
static void heli_scenario(const char *name, const char *old, const char *rep, const char *scen)
{
    char path[600], ref[300];
    char *h = cli_read_file("scenarios/helicopters/s58.json", NULL);
    CHECK(h != NULL);
    if (!h) return;
    char *t = replace(h, old, rep);
    snprintf(ref, sizeof ref, "helicopters/%s", name);
    spit(at(path, sizeof path, ref), t, strlen(t));
    free(t);
    free(h);
    char quoted[320];
    snprintf(quoted, sizeof quoted, "\"%s\"", ref);
    const char *const edits[] = {"\"helicopters/s58.json\"", quoted, NULL};
    scenario_file(scen, edits);
}

TEST(what_cannot_be_trimmed_is_bad_input)
{
    /* A forward cyclic stop at 0: 70 kt needs -1.71 deg. It was exit 1, "cannot trim". */
    char a[2048], p[600];
    heli_scenario("cyc0.json", "\"cyclic_min_deg\": -10", "\"cyclic_min_deg\": 0", "cyc0.json");
    snprintf(a, sizeof a, "sim '%s'", at(p, sizeof p, "cyc0.json"));
    bad_before_work(a, "cyc0.json:8: field 'initial.speed_kt' = 70", "outside the rigging", NULL);
    snprintf(a, sizeof a, "replay '%s' --frames '%s/cf' --no-ghost", p, tmp);
    bad_before_work(a, "field 'initial.speed_kt' = 70", "trims inside its rigging", NULL);
    /* The hub 1 m ahead of the c.g.: the flight-test pilot's 50 kt glide needs -11.97 deg of
     * cyclic, beyond the -10 deg stop. It was exit 1 from sim, replay and debrief. */
    heli_scenario("hub.json", "\"hub_aft_of_cg_m\": 0.0254", "\"hub_aft_of_cg_m\": -1", "hub.json");
    at(p, sizeof p, "hub.json");
    snprintf(a, sizeof a, "sim '%s'", p);
    bad_before_work(a, "hub.json: field 'flight_test.glide_speed_kt' = 50",
                    "no autorotation at the glide speed", NULL);
    snprintf(a, sizeof a, "debrief '%s' --pilot flight-test", p);
    bad_before_work(a, "field 'flight_test.glide_speed_kt' = 50", "autorotates inside its rigging",
                    NULL);
}

/* An input script tmp/name of a joystick with `buttons` buttons and one event, refused by
 * fly (before the window) with the needles. */
static void bad_script(const char *name, int buttons, const char *event, const char *needle1,
                       const char *needle2)
{
    char text[512], f[600], a[1024];
    snprintf(text, sizeof text,
             "{\"format\": \"autorot-input-script\", \"format_version\": 1,\n"
             " \"device\": {\"kind\": \"joystick\", \"axes\": 4, \"buttons\": %d},\n"
             " \"events\": [%s]}\n",
             buttons, event);
    spit(at(f, sizeof f, name), text, strlen(text));
    snprintf(a, sizeof a, "fly scenarios/default.json --input 'script:%s'", f);
    bad_before_work(a, needle1, needle2, NULL);
}

/* autorot fly's files, before the window: they used to be checked after SDL started (without
 * a display: exit 1 "no display"; with one: --hv at the window, --record and --screenshot
 * after the flight). The ctest environment's dummy video driver is "no display": exit 1 is
 * what a load that passed gives. */
TEST(fly_files_before_the_window)
{
    char a[4096], f[600];
    const char *S = "scenarios/default.json";
    snprintf(a, sizeof a, "fly %s --record '%s/no/such/dir/r.csv'", S, tmp);
    bad_before_work(a, "'--record'", "does not exist", NULL);
    snprintf(a, sizeof a, "fly %s --record '%s'", S, tmp);
    bad_before_work(a, "'--record'", "is a directory", NULL);
    snprintf(a, sizeof a, "fly %s --record scenarios/helicopters/s58.json", S);
    bad_before_work(a, "'--record'", "its helicopter file", NULL);
    snprintf(a, sizeof a, "fly %s --screenshot '%s/no/such/dir/s.png'", S, tmp);
    bad_before_work(a, "'--screenshot'", "does not exist", NULL);
    snprintf(a, sizeof a, "fly %s --record '%s/same.png' --screenshot '%s/./same.png'", S, tmp,
             tmp);
    bad_before_work(a, "'--screenshot'", "two outputs cannot share a file", NULL);
    snprintf(a, sizeof a, "fly %s --mapping ''", S);
    bad_before_work(a, "'--mapping'", "is empty", NULL);
    snprintf(a, sizeof a, "fly %s --hv ''", S);
    bad_before_work(a, "'--hv'", "is empty", NULL);
    snprintf(a, sizeof a, "replay %s --frames '%s/fr' --hv ''", S, tmp);
    bad_before_work(a, "'--hv'", "is empty", NULL);
    snprintf(a, sizeof a, "fly %s --hv '%s'", S, tmp);
    bad_before_work(a, tmp, "it is a directory", NULL);
    spit(at(f, sizeof f, "empty-hv.json"), "{}", 2);
    snprintf(a, sizeof a, "fly %s --hv '%s'", S, f);
    bad_before_work(a, "empty-hv.json:1: field 'boundary'", "missing", NULL);
    /* A plug or unplug event's flag other than true: it was "an event does one thing". A
     * button event on a device of no buttons: the range read "0 to -1". */
    bad_script("unplug1.json", 4, "{\"t_s\": 1.0, \"unplug\": 1}",
               "unplug1.json:3: field 'events[0].unplug' = 1", "only value is true");
    bad_script("buttons0.json", 0, "{\"t_s\": 1.0, \"button\": 0}",
               "buttons0.json:3: field 'events[0].button' = 0", "the device has no buttons");
    snprintf(a, sizeof a, "fly %s --logbook %s", S, S);
    bad_before_work(a, "'--logbook' = scenarios/default.json", "is not an autorot logbook", NULL);
    /* What loads still reaches the display (here: none, exit 1), an H-V file yet to be
     * written with a note. */
    cli_result *r = malloc(sizeof *r);
    snprintf(a, sizeof a, "fly %s --logbook '%s/lb' --hv '%s/not-yet.json' --record '%s/r.csv'", S,
             tmp, tmp, tmp);
    cli_run(r, tmp, a);
    CHECK_MSG(r->status == 1 && strstr(r->err, "no display") &&
                  strstr(r->err, "not-yet.json does not exist yet"),
              "autorot %s: exit %d: %s", a, r->status, r->err);
    free(r);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/autorot-reliability-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    if (src && chdir(src) != 0) return 1;
    char dir[600], path[600];
    if (mkdir(at(dir, sizeof dir, "helicopters"), 0777) != 0) return 1;
    size_t n = 0;
    char *heli = cli_read_file("scenarios/helicopters/s58.json", &n);
    if (!heli) return 1;
    spit(at(path, sizeof path, "helicopters/s58.json"), heli, n);
    free(heli);

    RUN(json_index_bounded);
    RUN(start_on_the_ground);
    RUN(tail_wheel_under_the_cg);
    RUN(manual_failure_headless);
    RUN(error_has_no_verdict);
    RUN(options_checked_before_work);
    RUN(fly_files_before_the_window);
    RUN(what_cannot_be_trimmed_is_bad_input);
    printf("%d bad command lines refused before any work\n", bad_count);

    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", tmp);
    return TESTKIT_DONE();
}
