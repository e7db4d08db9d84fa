/* test_sweep_exec.c: real H-V families of scenarios/sweeps/quick.json (2 x 2 at 10 intervals,
 * a few seconds a condition), locally and on a real single-node Slurm that the test starts
 * (tests/sweep/slurm-cluster: munged, slurmctld and slurmd with a slurm.conf in a temporary
 * directory, stopped at the end; where it cannot start, the Slurm cases FAIL with its
 * reason):
 * - local: a sweep killed with kill -9 takes its workers with it, and run again computes only
 *   the conditions without an output, and leaves no temporary behind;
 * - one condition of the sweep is `autorot hv` for it (the same JSON but for times and the
 *   input hash);
 * - Slurm: the family is the local one byte for byte; an array task made to fail (a weight
 *   the S-58 cannot hover at) leaves the merge unrun, and --status names the condition and the
 *   task's log; resubmitted after an output is lost, only that condition runs.
 * About 12 diagrams: 40 s of processor time in release (label "heavy": under ASan the cheap
 * paths of the same code run in test_sweep_plan). */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include "app/cli_run.h"
#include "sweep/sweep_testkit.h"

#include <signal.h>
#include <stdbool.h>
#include <sys/wait.h>
#include <time.h>

static char tmp[512], local_dir[600], slurm_dir[600], cluster[600];
static bool slurm_up;

static const char *src_dir(void)
{
    const char *s = getenv("AUTOROT_SOURCE_DIR");
    return s ? s : ".";
}

static void nap(double s)
{
    struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
    nanosleep(&ts, NULL);
}

/* Processes whose command line names dir (the sweep's and its workers'). */
static int processes_naming(const char *dir)
{
    DIR *d = opendir("/proc");
    struct dirent *e;
    int n = 0;
    while (d && (e = readdir(d))) {
        if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
        char p[300], buf[4096];
        snprintf(p, sizeof p, "/proc/%s/cmdline", e->d_name);
        FILE *f = fopen(p, "r");
        if (!f) continue;
        const size_t k = fread(buf, 1, sizeof buf - 1, f);
        fclose(f);
        for (size_t i = 0; i < k; i++)
            if (!buf[i]) buf[i] = ' ';
        buf[k] = '\0';
        if (strstr(buf, dir) && strstr(buf, "sweep")) n++;
    }
    if (d) closedir(d);
    return n;
}

static int outputs(const char *dir)
{
    char c[700];
    snprintf(c, sizeof c, "%s/conditions", dir);
    return sw_count(c, ".json", NULL);
}

TEST(local_kill_resume)
{
    const char *bin = getenv("AUTOROT_BIN");
    char err[700];
    snprintf(err, sizeof err, "%s/killed.err", tmp);
    fflush(NULL);
    const pid_t pid = fork();
    if (pid == 0) {
        if (chdir(src_dir()) || !freopen(err, "w", stderr)) _exit(127);
        /* One worker: at the kill, one condition is done and the next under way. */
        execl(bin, bin, "sweep", "scenarios/sweeps/quick.json", "-o", local_dir, "--jobs", "1",
              (char *)NULL);
        _exit(127);
    }
    /* Killed as soon as the first condition is done (the others are under way). */
    for (int i = 0; i < 2400 && outputs(local_dir) == 0; i++) nap(0.05);
    CHECK(outputs(local_dir) >= 1);
    kill(pid, SIGKILL);
    int st;
    waitpid(pid, &st, 0);
    CHECK(WIFSIGNALED(st));
    for (int i = 0; i < 40 && processes_naming(local_dir) > 0; i++) nap(0.05);
    CHECK_MSG(processes_naming(local_dir) == 0, "a worker outlived the killed sweep");
    const int done = outputs(local_dir);
    CHECK_MSG(done >= 1 && done < 4, "%d outputs when killed", done);
    cli_result *r = malloc(sizeof *r);
    char args[1024], want[64];
    snprintf(args, sizeof args, "sweep scenarios/sweeps/quick.json -o '%s' --jobs 2", local_dir);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    snprintf(want, sizeof want, "%d already done, %d to compute", done, 4 - done);
    CHECK_MSG(strstr(r->err, want) != NULL, "%s not in %s", want, r->err);
    CHECK(outputs(local_dir) == 4);
    char c[700];
    snprintf(c, sizeof c, "%s/conditions", local_dir);
    CHECK(sw_count(c, ".tmp", NULL) == 0);
    char fam[700];
    snprintf(fam, sizeof fam, "%s/family.json", local_dir);
    json_t *j = json_load_file(fam, 0, NULL);
    CHECK(json_integer_value(json_object_get(json_object_get(j, "summary"), "ok")) == 4);
    json_decref(j);
    free(r);
}

/* Drops the keys that differ between two runs of one diagram (times), the helicopter file's
 * path and the sweep's own input hash. */
static void strip(json_t *j)
{
    if (json_is_object(j)) {
        json_object_del(j, "solve_time_s");
        json_object_del(j, "wall_time_s");
        json_object_del(j, "total_wall_time_s");
        json_object_del(j, "input_hash");
        json_object_del(j, "helicopter_file"); /* the file each read: the copy in the sweep */
        const char *k;
        json_t *v;
        json_object_foreach(j, k, v) strip(v);
    } else if (json_is_array(j)) {
        for (size_t i = 0; i < json_array_size(j); i++) strip(json_array_get(j, i));
    }
}

TEST(one_condition_is_hv)
{
    char args[1024], hv[700], mf[700], out[800];
    snprintf(hv, sizeof hv, "%s/hv.json", tmp);
    snprintf(args, sizeof args,
             "hv scenarios/helicopters/s58.json -o '%s' --intervals 10 --gross-weight-kg 5300 "
             "--density-altitude-ft 5000 --processes 1",
             hv);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "%s", r->err);
    free(r);
    snprintf(mf, sizeof mf, "%s/manifest.json", local_dir);
    json_t *m = json_load_file(mf, 0, NULL);
    const json_t *c3 = json_array_get(json_object_get(m, "conditions"), 3);
    CHECK(json_number_value(json_object_get(c3, "gross_weight_kg")) == 5300 &&
          json_number_value(json_object_get(c3, "density_altitude_ft")) == 5000);
    snprintf(out, sizeof out, "%s/conditions/%s.json", local_dir,
             json_string_value(json_object_get(c3, "input_hash")));
    json_t *a = json_load_file(hv, 0, NULL), *b = json_load_file(out, 0, NULL);
    CHECK(a && b && json_is_string(json_object_get(b, "input_hash")));
    strip(a);
    strip(b);
    CHECK_MSG(json_equal(a, b), "autorot hv's diagram differs from the sweep's condition %s", out);
    json_decref(a);
    json_decref(b);
    json_decref(m);
}

TEST(slurm_start)
{
    snprintf(cluster, sizeof cluster, "%s/cluster", tmp);
    mkdir(cluster, 0755);
    char cmd[2048], err[700];
    snprintf(err, sizeof err, "%s/cluster.err", tmp);
    snprintf(cmd, sizeof cmd, "'%s/tests/sweep/slurm-cluster' start '%s' %d >/dev/null 2>'%s'",
             src_dir(), cluster, (int)getpid(), err);
    const int rc = system(cmd);
    char why[4096];
    cli_slurp(err, why, sizeof why);
    CHECK_MSG(rc == 0, "Slurm could not start, so the Slurm cases cannot run: %s", why);
    slurm_up = rc == 0;
    char conf[700];
    snprintf(conf, sizeof conf, "%s/slurm.conf", cluster);
    setenv("SLURM_CONF", conf, 1);
}

/* The Slurm cases fail, not pass, without a cluster. */
#define NEED_SLURM()                                                                               \
    do {                                                                                           \
        CHECK_MSG(slurm_up, "no cluster: slurm_start says why");                                   \
        if (!slurm_up) return;                                                                     \
    } while (0)

static void stop_slurm(void)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s/tests/sweep/slurm-cluster' stop '%s'", src_dir(), cluster);
    CHECK(system(cmd) == 0);
}

/* quick.json on Slurm, two conditions a task, followed to its merge: exit status 0. */
static cli_result *slurm_quick(void)
{
    char args[1024];
    snprintf(args, sizeof args,
             "sweep scenarios/sweeps/quick.json -o '%s' --executor slurm --conditions-per-task 2 "
             "--wait",
             slurm_dir);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "exit %d: %s", r->status, r->err);
    return r;
}

TEST(slurm_same_family)
{
    NEED_SLURM();
    char a[700], b[700], p[700];
    cli_result *r = slurm_quick();
    CHECK(strstr(r->err, "in 2 tasks of up to 2") && strstr(r->err, "the merge job wrote"));
    snprintf(a, sizeof a, "%s/family.json", local_dir);
    snprintf(b, sizeof b, "%s/family.json", slurm_dir);
    CHECK_MSG(sw_same_bytes(a, b), "the Slurm family %s differs from the local one %s", b, a);
    snprintf(p, sizeof p, "%s/logs", slurm_dir);
    CHECK(sw_count(p, ".log", "sweep-") == 2 && sw_count(p, ".log", "merge-") == 1);
    free(r);
}

TEST(slurm_failed_task)
{
    NEED_SLURM();
    char dir[700], args[1024], p[800];
    snprintf(dir, sizeof dir, "%s/failing", tmp);
    snprintf(args, sizeof args,
             "sweep tests/sweep/fail.json -o '%s' --executor slurm --conditions-per-task 1 --wait",
             dir);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 1, "exit %d: %s", r->status, r->err);
    CHECK_MSG(strstr(r->err, "the merge job never ran"), "%s", r->err);
    snprintf(p, sizeof p, "%s/family.json", dir);
    CHECK(!sw_exists(p));
    snprintf(p, sizeof p, "%s/logs", dir);
    CHECK(sw_count(p, ".log", "merge-") == 0 && sw_count(p, ".log", "sweep-") == 2);
    snprintf(args, sizeof args, "sweep --status '%s'", dir);
    cli_run(r, tmp, args);
    CHECK(r->status == 1);
    CHECK_MSG(strstr(r->out, "condition #0 (7600 kg, 0 ft, +0 deg, 0.5 s, RB-MOD) FAILED"), "%s",
              r->out);
    CHECK_MSG(strstr(r->out, "array task 0 FAILED (log ") && strstr(r->out, "/logs/sweep-"), "%s",
              r->out);
    CHECK_MSG(strstr(r->out, "done 2 (1 ok, 1 failed)"), "%s", r->out);
    free(r);
}

TEST(slurm_resubmit)
{
    NEED_SLURM();
    char mf[700], lost[800], a[700], b[700], p[800];
    snprintf(mf, sizeof mf, "%s/manifest.json", slurm_dir);
    json_t *m = json_load_file(mf, 0, NULL);
    const json_t *cs = json_object_get(m, "conditions");
    struct stat before[4];
    for (int i = 0; i < 4; i++) {
        snprintf(p, sizeof p, "%s/conditions/%s.json", slurm_dir,
                 json_string_value(json_object_get(json_array_get(cs, (size_t)i), "input_hash")));
        stat(p, &before[i]);
        if (i == 2) snprintf(lost, sizeof lost, "%s", p);
    }
    CHECK(remove(lost) == 0);
    cli_result *r = slurm_quick();
    CHECK_MSG(strstr(r->err, "3 already done, 1 to compute"), "%s", r->err);
    snprintf(p, sizeof p, "%s/slurm/tasks-2.txt", slurm_dir);
    char *t = cli_read_file(p, NULL);
    CHECK_STR(t ? t : "", "2\n");
    free(t);
    for (int i = 0; i < 4; i++) {
        if (i == 2) continue;
        snprintf(p, sizeof p, "%s/conditions/%s.json", slurm_dir,
                 json_string_value(json_object_get(json_array_get(cs, (size_t)i), "input_hash")));
        struct stat now;
        CHECK(stat(p, &now) == 0 && now.st_ino == before[i].st_ino &&
              now.st_mtim.tv_nsec == before[i].st_mtim.tv_nsec);
    }
    CHECK(sw_exists(lost));
    snprintf(a, sizeof a, "%s/family.json", local_dir);
    snprintf(b, sizeof b, "%s/family.json", slurm_dir);
    CHECK(sw_same_bytes(a, b));
    json_decref(m);
    free(r);
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    sw_tmpdir(tmp, sizeof tmp, "sweep-exec");
    chmod(tmp, 0755); /* the daemons (users slurm, munge) reach the cluster's files inside */
    snprintf(local_dir, sizeof local_dir, "%s/local", tmp);
    snprintf(slurm_dir, sizeof slurm_dir, "%s/slurm", tmp);
    RUN(local_kill_resume);
    RUN(one_condition_is_hv);
    RUN(slurm_start);
    RUN(slurm_same_family);
    RUN(slurm_failed_task);
    RUN(slurm_resubmit);
    if (slurm_up) stop_slurm();
    if (testkit_g.failures == 0) sw_rm_rf(tmp);
    return TESTKIT_DONE();
}
