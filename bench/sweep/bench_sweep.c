/* bench/sweep: the H-V family's wall time on this machine's cores, locally and on Slurm.
 *
 *   bench_sweep [PLAN] [--out DIR] [--conditions-per-task K] [--no-slurm]
 *
 * Runs `autorot sweep PLAN` (default scenarios/sweeps/far-27.87.json, from the source tree's
 * root) three times into fresh directories and prints, each beside its floor measured in the
 * same run:
 * - serial (--jobs 1): the wall time, against the sum of the conditions' own times (each
 *   output's wall_time_s: the solver's work with no pool around it);
 * - the pool (--jobs = the cores): the wall time against that sum over the cores (how busy the
 *   workers were), and the speed-up over serial (budget >= 1.8x on 2 cores; on a machine that
 *   others load, the runs one after another see different loads, and a niced pool's two workers
 *   share what the others leave: the occupancy is then the figure that says whether the pool
 *   keeps the cores busy);
 * - Slurm (K conditions a task, default 4, on a single-node cluster of this machine's cores
 *   that the bench starts with tests/sweep/slurm-cluster): the overhead per condition, the
 *   Slurm wall time less the conditions' own times in that run over the CPUs, over the
 *   conditions, as a share of the mean condition's time (budget <= 5 % at K >= 4), beside an
 *   empty array of as many tasks and its merge job on afterok (Slurm's own latency, the floor).
 * and whether the three family.json are the same bytes. The cluster's daemons run at the
 * bench's nice, and so do the array's tasks. Needs root for the cluster (else --no-slurm).
 * Keeps the directories under --out (default a temporary one, removed at the end).
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <jansson.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/base/clock.h"

#ifndef AUTOROT_BIN
#define AUTOROT_BIN "autorot"
#endif

static int run(const char *cmd)
{
    const int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/* The sum of the conditions' own wall times in dir, and their count. */
static double own_times(const char *dir, int *n)
{
    char p[1200];
    snprintf(p, sizeof p, "%s/conditions", dir);
    DIR *d = opendir(p);
    struct dirent *e;
    double sum = 0.0;
    *n = 0;
    while (d && (e = readdir(d))) {
        const size_t l = strlen(e->d_name);
        if (l < 5 || strcmp(e->d_name + l - 5, ".json") || e->d_name[0] == '.') continue;
        char f[1500];
        snprintf(f, sizeof f, "%s/%s", p, e->d_name);
        json_t *j = json_load_file(f, 0, NULL);
        sum += json_number_value(json_object_get(j, "wall_time_s"));
        (*n)++;
        json_decref(j);
    }
    if (d) closedir(d);
    return sum;
}

static bool same_file(const char *a, const char *b)
{
    char cmd[2500];
    snprintf(cmd, sizeof cmd, "cmp -s '%s' '%s'", a, b);
    return run(cmd) == 0;
}

static double loadavg(void)
{
    double l = -1.0;
    FILE *f = fopen("/proc/loadavg", "r");
    if (f && fscanf(f, "%lf", &l) != 1) l = -1.0;
    if (f) fclose(f);
    return l;
}

static double timed_sweep(const char *plan, const char *dir, const char *extra, int *rc)
{
    char cmd[3000];
    snprintf(cmd, sizeof cmd, "'%s' sweep '%s' -o '%s' %s 2>'%s.log'", AUTOROT_BIN, plan, dir,
             extra, dir);
    const double t0 = clock_monotonic_s();
    *rc = run(cmd);
    return clock_monotonic_s() - t0;
}

int main(int argc, char **argv)
{
    const char *plan = "scenarios/sweeps/far-27.87.json", *out = NULL;
    int per_task = 4;
    bool slurm = true;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--conditions-per-task") && i + 1 < argc)
            per_task = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--no-slurm"))
            slurm = false;
        else if (argv[i][0] != '-')
            plan = argv[i];
        else {
            fprintf(stderr, "usage: bench_sweep [PLAN] [--out DIR] [--conditions-per-task K] "
                            "[--no-slurm]\n");
            return 2;
        }
    }
    char base[1024];
    if (out) {
        snprintf(base, sizeof base, "%s", out);
        mkdir(base, 0755);
    } else {
        snprintf(base, sizeof base, "/tmp/bench-sweep-XXXXXX");
        if (!mkdtemp(base)) return 1;
    }
    chmod(base, 0755);
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    printf("bench_sweep: %s on %ld cores, load average %.2f at the start\n", plan, cores,
           loadavg());
    char serial[1100], pool[1100], sl[1100], cluster[1100], jobs[32];
    snprintf(serial, sizeof serial, "%s/serial", base);
    snprintf(pool, sizeof pool, "%s/pool", base);
    snprintf(sl, sizeof sl, "%s/slurm", base);
    snprintf(cluster, sizeof cluster, "%s/cluster", base);
    snprintf(jobs, sizeof jobs, "--jobs %ld", cores);
    int rc, n;
    const double t_pool = timed_sweep(plan, pool, jobs, &rc);
    const double own_pool = own_times(pool, &n);
    const double floor_pool = own_pool / (double)cores;
    printf("pool (--jobs %ld): %.1f s for %d conditions (exit %d); floor, their own times over "
           "the cores: %.1f s; %.3fx the floor: the workers were busy %.1f %% of the time, %.2f s "
           "a condition beyond its own (%.2f %% of the mean condition's %.2f s)\n",
           cores, t_pool, n, rc, floor_pool, t_pool / floor_pool, 100.0 * floor_pool / t_pool,
           (t_pool - floor_pool) / n, 100.0 * (t_pool - floor_pool) / own_pool, own_pool / n);
    const double t_serial = timed_sweep(plan, serial, "--jobs 1", &rc);
    const double own_serial = own_times(serial, &n);
    printf("serial (--jobs 1): %.1f s (exit %d); floor, the conditions' own times: %.1f s; "
           "%.3fx the floor; mean condition %.2f s\n",
           t_serial, rc, own_serial, t_serial / own_serial, own_serial / n);
    printf("speed-up of the pool over serial: %.2fx (budget >= 1.8x on 2 cores; only meaningful "
           "when nothing else runs: with the load average at %.2f now, %.2fx is what the pool's "
           "occupancy gives on %ld free cores)\n",
           t_serial / t_pool, loadavg(), (double)cores * floor_pool / t_pool, cores);
    char a[1200], b[1200], c[1200];
    snprintf(a, sizeof a, "%s/family.json", serial);
    snprintf(b, sizeof b, "%s/family.json", pool);
    bool same = same_file(a, b);
    if (slurm) {
        mkdir(cluster, 0755);
        char cmd[3000];
        snprintf(cmd, sizeof cmd, "tests/sweep/slurm-cluster start '%s' %d >'%s.log' 2>&1", cluster,
                 (int)getpid(), cluster);
        if (run(cmd) != 0) {
            printf("slurm: not measured: the cluster did not start (%s.log)\n", cluster);
            slurm = false;
        }
    }
    if (slurm) {
        char conf[1200];
        snprintf(conf, sizeof conf, "%s/slurm.conf", cluster);
        setenv("SLURM_CONF", conf, 1);
        const int tasks = (n + per_task - 1) / per_task;
        /* The floor: an empty array of as many tasks and its merge on afterok, waited for. */
        char cmd[3000];
        snprintf(cmd, sizeof cmd,
                 "id=$(sbatch --parsable --array=0-%d --output=/dev/null --wrap=true) && "
                 "sbatch --parsable --wait --dependency=afterok:$id --kill-on-invalid-dep=yes "
                 "--output=/dev/null --wrap=true >/dev/null",
                 tasks - 1);
        const double t0 = clock_monotonic_s();
        const int erc = run(cmd);
        const double t_empty = clock_monotonic_s() - t0;
        char extra[128];
        snprintf(extra, sizeof extra, "--executor slurm --conditions-per-task %d --wait", per_task);
        const double t_slurm = timed_sweep(plan, sl, extra, &rc);
        int ns;
        const double own_slurm = own_times(sl, &ns);
        /* Against its own floor (the conditions' times in this run over the CPUs), so that a
         * load that changed between the runs does not count: what Slurm adds to a condition. */
        const double floor_slurm = own_slurm / (double)cores;
        const double over = (t_slurm - floor_slurm) / ns, mean = own_slurm / ns;
        printf("slurm (%d conditions a task, %d tasks, %ld CPUs): %.1f s (exit %d); floor, the "
               "conditions' own times over the CPUs: %.1f s; overhead %.2f s a condition, %.2f %% "
               "of the mean condition's %.2f s (budget <= 5 %%; the pool's own: %.2f %%)\n",
               per_task, tasks, cores, t_slurm, rc, floor_slurm, over, 100.0 * over / mean, mean,
               100.0 * (t_pool - floor_pool) / own_pool);
        printf("slurm floor: an empty array of %d tasks and its merge on afterok: %.2f s (exit "
               "%d), %.2f s a condition of the sweep; the overhead is %.2fx it\n",
               tasks, t_empty, erc, t_empty / ns, over / (t_empty / ns));
        snprintf(c, sizeof c, "%s/family.json", sl);
        same = same && same_file(a, c);
        snprintf(cmd, sizeof cmd, "tests/sweep/slurm-cluster stop '%s'", cluster);
        run(cmd);
    }
    printf("family.json the same bytes from every run: %s\n", same ? "yes" : "NO");
    if (!out) {
        char cmd[1200];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", base);
        run(cmd);
    } else {
        printf("the families are in %s/{pool,serial,slurm}\n", base);
    }
    return same ? 0 : 1;
}
