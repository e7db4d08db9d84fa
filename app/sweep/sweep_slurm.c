/* sweep_slurm.c: the Slurm executor and its array tasks (see sweep_exec.h).
 *
 * Slurm does the scheduling; this file only writes the scripts, submits them with sbatch and
 * reads back what the tasks wrote. No accounting database is needed: the state of a sweep is
 * in its files (the outputs, the tasks' records), and squeue only tells whether a job is
 * still queued or running. */
#define _POSIX_C_SOURCE 200809L /* nanosleep, fdopen, gethostname */
#include "app/sweep/sweep_exec.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "app/cli/output.h"
#include "sim/files/atomic_file.h"

typedef struct sweep_slurm {
    sweep_executor base;
    const char *dir;
    const sweep_manifest *m;
    sweep_slurm_def def;
    int round; /* this submission's round, 0 before submit */
    int n_tasks;
    int **task_conds; /* the conditions of each task */
    int *task_n;
    char array_job[32], merge_job[32];
    char *pending; /* per condition: submitted and not yet reported */
    int n_pending;
    bool all_ok;
} sweep_slurm;

/* Runs argv (execvp), its stdout into out (NUL-terminated, trailing newlines cut) and its
 * stderr into err. Returns the exit status, or -1 when it could not run (err says why). */
static int run_capture(char *const argv[], char *out, size_t out_size, char *err, size_t err_size)
{
    int po[2], pe[2];
    out[0] = err[0] = '\0';
    if (pipe(po)) {
        snprintf(err, err_size, "pipe: %s", strerror(errno));
        return -1;
    }
    if (pipe(pe)) {
        close(po[0]);
        close(po[1]);
        snprintf(err, err_size, "pipe: %s", strerror(errno));
        return -1;
    }
    fflush(NULL);
    const pid_t pid = fork();
    if (pid < 0) {
        snprintf(err, err_size, "fork: %s", strerror(errno));
        close(po[0]), close(po[1]), close(pe[0]), close(pe[1]);
        return -1;
    }
    if (pid == 0) {
        dup2(po[1], 1);
        dup2(pe[1], 2);
        close(po[0]), close(po[1]), close(pe[0]), close(pe[1]);
        execvp(argv[0], argv);
        fprintf(stderr, "cannot run %s: %s", argv[0], strerror(errno));
        _exit(127);
    }
    close(po[1]);
    close(pe[1]);
    int fds[2] = {po[0], pe[0]};
    char *bufs[2] = {out, err};
    size_t sizes[2] = {out_size, err_size};
    for (int k = 0; k < 2; k++) {
        size_t n = 0;
        for (;;) {
            char tmp[512];
            const ssize_t r = read(fds[k], tmp, sizeof tmp);
            if (r < 0 && errno == EINTR) continue;
            if (r <= 0) break;
            const size_t take = (size_t)r < sizes[k] - 1 - n ? (size_t)r : sizes[k] - 1 - n;
            memcpy(bufs[k] + n, tmp, take);
            n += take;
        }
        bufs[k][n] = '\0';
        while (n > 0 && (bufs[k][n - 1] == '\n' || bufs[k][n - 1] == '\r')) bufs[k][--n] = '\0';
        close(fds[k]);
    }
    int st;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* Is the job queued or running (squeue lists it)? Unknown counts as alive. */
static bool job_alive(const char *id)
{
    if (!id[0]) return false;
    char out[4096], err[512];
    char *argv[] = {"squeue", "-h", "-j", (char *)id, "-o", "%i", NULL};
    const int rc = run_capture(argv, out, sizeof out, err, sizeof err);
    if (rc != 0) return !(strstr(err, "Invalid job id") != NULL);
    return out[0] != '\0';
}

static void sleep_s(double s)
{
    struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
    while (nanosleep(&ts, &ts) && errno == EINTR) {
    }
}

/* Writes path with text unless it exists (a site's edits are kept). Returns 0, 1 when kept,
 * -1 on error (msg). */
static int write_if_absent(const char *path, const char *text, char *msg, size_t msg_size)
{
    struct stat st;
    if (stat(path, &st) == 0) return 1;
    atomic_file f;
    if (atomic_file_write_all(path, text, strlen(text), &f)) {
        atomic_file_message(&f, msg, msg_size);
        return -1;
    }
    chmod(path, 0755);
    return 0;
}

static int mkdir_in(const char *dir, const char *sub, char *msg, size_t msg_size)
{
    char p[SWEEP_PATH_MAX];
    sweep_path(dir, sub, p, sizeof p);
    if (mkdir(p, 0777) && errno != EEXIST) {
        snprintf(msg, msg_size, "cannot create directory '%s': %s", p, strerror(errno));
        return -1;
    }
    return 0;
}

static int write_scripts(const sweep_slurm *s, bool *kept, char *msg, size_t msg_size)
{
    char text[4096], path[SWEEP_PATH_MAX], part[256] = "";
    if (s->def.partition) snprintf(part, sizeof part, "#SBATCH --partition=%s\n", s->def.partition);
    snprintf(text, sizeof text,
             "#!/bin/sh\n"
             "# autorot sweep: one task of the sweep's Slurm array. Array task K runs the\n"
             "# conditions on line K+1 of the task list given as the first argument\n"
             "# (slurm/tasks-R.txt), one after another on one CPU, skipping those already done.\n"
             "# Edit the #SBATCH lines for your site (time, account, memory): autorot sweep\n"
             "# writes this file only when it is missing.\n"
             "#SBATCH --job-name=autorot-sweep\n"
             "#SBATCH --output=%s/logs/sweep-%%A_%%a.log\n"
             "#SBATCH --ntasks=1\n"
             "#SBATCH --cpus-per-task=1\n"
             "%s"
             "exec '%s' sweep --run-task \"$SLURM_ARRAY_TASK_ID\" --task-list \"$1\" -o '%s'\n",
             s->dir, part, s->def.autorot, s->dir);
    sweep_path(s->dir, "sweep.sbatch", path, sizeof path);
    int rc = write_if_absent(path, text, msg, msg_size);
    if (rc < 0) return -1;
    kept[0] = rc == 1;
    snprintf(text, sizeof text,
             "#!/bin/sh\n"
             "# autorot sweep: the merge of the sweep's outputs into family.json and its\n"
             "# figures, submitted to run after every array task succeeded (afterok). Edit the\n"
             "# #SBATCH lines for your site: autorot sweep writes this file only when missing.\n"
             "#SBATCH --job-name=autorot-sweep-merge\n"
             "#SBATCH --output=%s/logs/merge-%%j.log\n"
             "#SBATCH --ntasks=1\n"
             "#SBATCH --cpus-per-task=1\n"
             "%s"
             "exec '%s' sweep --merge '%s'\n",
             s->dir, part, s->def.autorot, s->dir);
    sweep_path(s->dir, "merge.sbatch", path, sizeof path);
    rc = write_if_absent(path, text, msg, msg_size);
    if (rc < 0) return -1;
    kept[1] = rc == 1;
    return 0;
}

/* The first round R with no slurm/tasks-R.txt yet. */
static int next_round(const char *dir)
{
    for (int r = 1;; r++) {
        char rel[64], p[SWEEP_PATH_MAX];
        snprintf(rel, sizeof rel, "slurm/tasks-%d.txt", r);
        sweep_path(dir, rel, p, sizeof p);
        struct stat st;
        if (stat(p, &st)) return r;
    }
}

static int slurm_submit(sweep_executor *ex, const int *todo, int n, char *info, size_t info_size)
{
    sweep_slurm *s = (sweep_slurm *)ex;
    info[0] = '\0';
    if (n == 0) return 0;
    bool kept[2];
    if (mkdir_in(s->dir, "logs", info, info_size) || mkdir_in(s->dir, "slurm", info, info_size) ||
        write_scripts(s, kept, info, info_size))
        return -1;
    s->round = next_round(s->dir);
    const int k = s->def.per_task;
    s->n_tasks = (n + k - 1) / k;
    s->task_conds = calloc((size_t)s->n_tasks, sizeof *s->task_conds);
    s->task_n = calloc((size_t)s->n_tasks, sizeof *s->task_n);
    int *copy = malloc((size_t)n * sizeof *copy);
    /* The task list: line t holds the conditions t*k .. t*k+k-1 of todo. */
    size_t cap = (size_t)n * 8 + 64, len = 0;
    char *list = malloc(cap);
    if (!s->task_conds || !s->task_n || !copy || !list) {
        free(copy);
        free(list);
        free(s->task_conds);
        s->task_conds = NULL;
        snprintf(info, info_size, "out of memory");
        return -1;
    }
    memcpy(copy, todo, (size_t)n * sizeof *copy);
    for (int t = 0; t < s->n_tasks; t++) {
        s->task_conds[t] = copy + t * k;
        s->task_n[t] = (t + 1) * k <= n ? k : n - t * k;
        for (int i = 0; i < s->task_n[t]; i++)
            len += (size_t)snprintf(list + len, cap - len, "%s%d", i ? " " : "", todo[t * k + i]);
        len += (size_t)snprintf(list + len, cap - len, "\n");
    }
    char rel[64], tasks_path[SWEEP_PATH_MAX], sbatch[SWEEP_PATH_MAX], merge[SWEEP_PATH_MAX];
    snprintf(rel, sizeof rel, "slurm/tasks-%d.txt", s->round);
    sweep_path(s->dir, rel, tasks_path, sizeof tasks_path);
    sweep_path(s->dir, "sweep.sbatch", sbatch, sizeof sbatch);
    sweep_path(s->dir, "merge.sbatch", merge, sizeof merge);
    atomic_file f;
    const int wrc = atomic_file_write_all(tasks_path, list, len, &f);
    free(list);
    if (wrc) {
        atomic_file_message(&f, info, info_size);
        return -1;
    }
    char array[64];
    if (s->def.max_running > 0)
        snprintf(array, sizeof array, "--array=0-%d%%%d", s->n_tasks - 1, s->def.max_running);
    else
        snprintf(array, sizeof array, "--array=0-%d", s->n_tasks - 1);
    const char *keep_note = kept[0] || kept[1] ? " (your sweep.sbatch and merge.sbatch kept)" : "";
    if (s->def.emit_only) {
        char text[4 * SWEEP_PATH_MAX], sh[SWEEP_PATH_MAX];
        snprintf(text, sizeof text,
                 "#!/bin/sh\n# autorot sweep, round %d: %d conditions in %d array tasks. Submit "
                 "with: sh %s/slurm/submit-%d.sh\nset -eu\n"
                 "id=$(sbatch --parsable %s '%s' '%s')\nid=${id%%%%;*}\n"
                 "merge=$(sbatch --parsable --dependency=afterok:$id --kill-on-invalid-dep=yes "
                 "'%s')\n"
                 "echo \"array job $id, merge job ${merge%%%%;*}: autorot sweep --status %s\"\n",
                 s->round, n, s->n_tasks, s->dir, s->round, array, sbatch, tasks_path, merge,
                 s->dir);
        snprintf(rel, sizeof rel, "slurm/submit-%d.sh", s->round);
        sweep_path(s->dir, rel, sh, sizeof sh);
        if (atomic_file_write_all(sh, text, strlen(text), &f)) {
            atomic_file_message(&f, info, info_size);
            return -1;
        }
        chmod(sh, 0755);
        snprintf(info, info_size,
                 "wrote %s/sweep.sbatch, %s/merge.sbatch and %s for %d condition%s in %d array "
                 "task%s%s; nothing submitted: edit the #SBATCH lines, then run sh %s",
                 s->dir, s->dir, tasks_path, n, n == 1 ? "" : "s", s->n_tasks,
                 s->n_tasks == 1 ? "" : "s", keep_note, sh);
        return 0; /* nothing submitted, nothing to wait for */
    }
    char out[512], err[1024];
    char *argv_a[] = {"sbatch", "--parsable", array, sbatch, tasks_path, NULL};
    int rc = run_capture(argv_a, out, sizeof out, err, sizeof err);
    char *semi = strchr(out, ';');
    if (semi) *semi = '\0';
    if (rc != 0 || !out[0] || strspn(out, "0123456789") != strlen(out)) {
        snprintf(info, info_size, "sbatch of the array failed (status %d): %s%s%s", rc, err,
                 err[0] && out[0] ? "; " : "", out);
        return -1;
    }
    snprintf(s->array_job, sizeof s->array_job, "%.31s", out);
    for (int i = 0; i < n; i++) s->pending[todo[i]] = 1;
    s->n_pending = n;
    char dep[64];
    snprintf(dep, sizeof dep, "--dependency=afterok:%s", s->array_job);
    char *argv_m[] = {"sbatch", "--parsable", dep, "--kill-on-invalid-dep=yes", merge, NULL};
    rc = run_capture(argv_m, out, sizeof out, err, sizeof err);
    semi = strchr(out, ';');
    if (semi) *semi = '\0';
    if (rc != 0 || !out[0]) {
        snprintf(info, info_size,
                 "the array job %s is submitted, but sbatch of the merge failed (status %d): %s; "
                 "run autorot sweep --merge %s once the array is done",
                 s->array_job, rc, err, s->dir);
        return -1;
    }
    snprintf(s->merge_job, sizeof s->merge_job, "%.31s", out);
    /* The round's record, for --status. */
    json_t *j = json_object();
    json_object_set_new(j, "round", json_integer(s->round));
    json_object_set_new(j, "array_job", json_string(s->array_job));
    json_object_set_new(j, "merge_job", json_string(s->merge_job));
    json_object_set_new(j, "tasks", json_integer(s->n_tasks));
    json_object_set_new(j, "conditions", json_integer(n));
    json_object_set_new(j, "conditions_per_task", json_integer(k));
    json_object_set_new(j, "task_list", json_string(tasks_path));
    char rp[SWEEP_PATH_MAX], m2[256];
    snprintf(rel, sizeof rel, "slurm/round-%d.json", s->round);
    sweep_path(s->dir, rel, rp, sizeof rp);
    output_json_file(j, rp, m2, sizeof m2);
    json_decref(j);
    snprintf(info, info_size,
             "submitted array job %s (%d condition%s in %d task%s of up to %d%s) and merge job %s "
             "(afterok)%s; follow with: autorot sweep --status %s (or squeue -j %s,%s); logs in "
             "%s/logs; the family will be %s/family.json",
             s->array_job, n, n == 1 ? "" : "s", s->n_tasks, s->n_tasks == 1 ? "" : "s", k,
             s->def.max_running > 0 ? ", a limited number at once" : "", s->merge_job, keep_note,
             s->dir, s->array_job, s->merge_job, s->dir, s->dir);
    return 0;
}

/* The task record DIR/slurm/task-R-K.json, or NULL. */
static json_t *task_record(const char *dir, int round, int task)
{
    char rel[64], p[SWEEP_PATH_MAX];
    snprintf(rel, sizeof rel, "slurm/task-%d-%d.json", round, task);
    sweep_path(dir, rel, p, sizeof p);
    return json_load_file(p, 0, NULL);
}

static int report(sweep_slurm *s, int index, sweep_out_state st, const char *msg,
                  sweep_finished *out)
{
    s->pending[index] = 0;
    s->n_pending--;
    out->index = index;
    out->state = st;
    snprintf(out->message, sizeof out->message, "%.500s", msg);
    if (st != SWEEP_OUT_OK) s->all_ok = false;
    return 1;
}

/* A pending condition whose output has appeared: 1 with *out, else 0. */
static int output_appeared(sweep_slurm *s, sweep_finished *out)
{
    for (int i = 0; i < s->m->n; i++) {
        if (!s->pending[i]) continue;
        char msg[512];
        json_t *j = NULL;
        const sweep_out_state st = sweep_output_state(s->dir, &s->m->c[i], &j, msg, sizeof msg);
        if (st == SWEEP_OUT_MISSING) continue;
        const json_t *w = json_object_get(j, "wall_time_s");
        out->wall_s = json_is_number(w) ? json_number_value(w) : 0.0;
        json_decref(j);
        return report(s, i, st, msg, out);
    }
    return 0;
}

/* A pending condition of a task that ended (its record says so) or died (the array left the
 * queue without the record) without writing it: 1 with *out, else 0. */
static int task_gave_up(sweep_slurm *s, sweep_finished *out)
{
    bool alive = true;
    for (int t = 0; t < s->n_tasks; t++) {
        json_t *r = task_record(s->dir, s->round, t);
        const char *state = json_string_value(json_object_get(r, "state"));
        const bool ended = state && strcmp(state, "running");
        json_decref(r);
        if (!ended && alive) alive = job_alive(s->array_job); /* squeue once a poll at most */
        if (!ended && alive) continue;
        for (int i = 0; i < s->task_n[t]; i++) {
            const int c = s->task_conds[t][i];
            /* Written after the outputs were looked at: reported by the next look. */
            if (!s->pending[c] ||
                sweep_output_state(s->dir, &s->m->c[c], NULL, NULL, 0) != SWEEP_OUT_MISSING)
                continue;
            char msg[512 + SWEEP_PATH_MAX];
            snprintf(msg, sizeof msg,
                     "array task %d of job %s %s without this output: see %s/logs/sweep-%s_%d.log",
                     t, s->array_job, ended ? "ended" : "left the queue", s->dir, s->array_job, t);
            return report(s, c, SWEEP_OUT_MISSING, msg, out);
        }
    }
    return 0;
}

/* Polls the files once a second until a submitted condition is accounted for. */
static int slurm_next(sweep_executor *ex, sweep_finished *out)
{
    sweep_slurm *s = (sweep_slurm *)ex;
    memset(out, 0, sizeof *out);
    while (s->n_pending > 0) {
        if (output_appeared(s, out) || task_gave_up(s, out)) return 1;
        sleep_s(1.0);
    }
    return 0;
}

int sweep_slurm_wait_merge(sweep_executor *ex)
{
    sweep_slurm *s = (sweep_slurm *)ex;
    char p[SWEEP_PATH_MAX];
    sweep_path(s->dir, "family.json", p, sizeof p);
    if (s->merge_job[0] && s->all_ok)
        while (job_alive(s->merge_job)) sleep_s(0.5);
    struct stat st;
    return stat(p, &st) == 0;
}

static void slurm_destroy(sweep_executor *ex)
{
    sweep_slurm *s = (sweep_slurm *)ex;
    if (!s) return;
    if (s->task_conds && s->n_tasks > 0) free(s->task_conds[0]);
    free(s->task_conds);
    free(s->task_n);
    free(s->pending);
    free(s);
}

static const sweep_executor_ops slurm_ops = {"slurm", slurm_submit, slurm_next, slurm_destroy};

sweep_executor *sweep_slurm_create(const char *dir, const sweep_manifest *m,
                                   const sweep_slurm_def *def, char *msg, size_t msg_size)
{
    sweep_slurm *s = calloc(1, sizeof *s);
    if (s) s->pending = calloc((size_t)m->n + 1, 1);
    if (!s || !s->pending) {
        free(s);
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    s->base.ops = &slurm_ops;
    s->dir = dir;
    s->m = m;
    s->def = *def;
    s->all_ok = true;
    return &s->base;
}

/* ---- the array task ------------------------------------------------------------------- */

static int write_task_record(const char *dir, int round, int task, const char *state,
                             const int *conds, int n, const int *failed, int n_failed)
{
    json_t *j = json_object();
    json_object_set_new(j, "round", json_integer(round));
    json_object_set_new(j, "task", json_integer(task));
    json_object_set_new(j, "state", json_string(state));
    const char *job = getenv("SLURM_ARRAY_JOB_ID");
    json_object_set_new(j, "array_job", json_string(job ? job : ""));
    char host[256] = "";
    gethostname(host, sizeof host - 1);
    json_object_set_new(j, "host", json_string(host));
    json_object_set_new(j, "pid", json_integer(getpid()));
    char log[128];
    snprintf(log, sizeof log, "logs/sweep-%s_%d.log", job ? job : "ID", task);
    json_object_set_new(j, "log", json_string(log));
    json_t *a = json_array(), *f = json_array();
    for (int i = 0; i < n; i++) json_array_append_new(a, json_integer(conds[i]));
    for (int i = 0; i < n_failed; i++) json_array_append_new(f, json_integer(failed[i]));
    json_object_set_new(j, "conditions", a);
    json_object_set_new(j, "failed", f);
    char rel[64], p[SWEEP_PATH_MAX], msg[256];
    snprintf(rel, sizeof rel, "slurm/task-%d-%d.json", round, task);
    sweep_path(dir, rel, p, sizeof p);
    const int rc = output_json_file(j, p, msg, sizeof msg);
    json_decref(j);
    if (rc) fprintf(stderr, "autorot sweep: %s\n", msg);
    return rc;
}

int sweep_slurm_run_task(const char *dir, const char *task_list, int task, char *msg,
                         size_t msg_size)
{
    /* The round from the list's name (slurm/tasks-R.txt). */
    const char *base = strrchr(task_list, '/');
    base = base ? base + 1 : task_list;
    int round = 0;
    if (sscanf(base, "tasks-%d.txt", &round) != 1 || round < 1) {
        snprintf(msg, msg_size, "'%s' is not a task list autorot sweep wrote (tasks-R.txt)",
                 task_list);
        return 2;
    }
    FILE *f = fopen(task_list, "r");
    if (!f) {
        snprintf(msg, msg_size, "cannot read task list '%s': %s", task_list, strerror(errno));
        return 2;
    }
    char line[16384];
    int k = 0;
    bool found = false;
    while (fgets(line, sizeof line, f))
        if (k++ == task) {
            found = true;
            break;
        }
    fclose(f);
    if (!found) {
        snprintf(msg, msg_size, "task list '%s' has no line for task %d (it has %d)", task_list,
                 task, k);
        return 2;
    }
    sweep_manifest m;
    heli_params heli;
    if (sweep_manifest_load(dir, &m, &heli, msg, msg_size)) return 2;
    int conds[4096] = {0}, n = 0, failed[4096] = {0}, n_failed = 0;
    for (char *tok = strtok(line, " \t\r\n"); tok; tok = strtok(NULL, " \t\r\n")) {
        char *end;
        const long v = strtol(tok, &end, 10);
        if (*end || v < 0 || v >= m.n || n >= (int)(sizeof conds / sizeof conds[0])) {
            snprintf(msg, msg_size, "task list '%s', line %d: '%s' is not a condition of %s",
                     task_list, task + 1, tok, dir);
            sweep_manifest_free(&m);
            return 2;
        }
        conds[n++] = (int)v;
    }
    write_task_record(dir, round, task, "running", conds, n, NULL, 0);
    for (int i = 0; i < n; i++) {
        const sweep_condition *c = &m.c[conds[i]];
        char text[128], cmsg[512];
        sweep_condition_text(c, text, sizeof text);
        sweep_out_state st = sweep_output_state(dir, c, NULL, cmsg, sizeof cmsg);
        double wall = 0.0;
        if (st == SWEEP_OUT_MISSING) {
            const int rc = sweep_run_condition(dir, &m, &heli, c, &wall, cmsg, sizeof cmsg);
            st = rc == 0 ? SWEEP_OUT_OK : rc == 1 ? SWEEP_OUT_FAILED : SWEEP_OUT_MISSING;
            printf("autorot sweep: condition %d (%s, %s): %s: %s (%.1f s)\n", c->index, text,
                   c->hash, st == SWEEP_OUT_OK ? "done" : "FAILED", cmsg, wall);
        } else {
            printf("autorot sweep: condition %d (%s): already done\n", c->index, text);
        }
        fflush(stdout);
        if (st != SWEEP_OUT_OK) failed[n_failed++] = c->index;
    }
    write_task_record(dir, round, task, n_failed ? "failed" : "done", conds, n, failed, n_failed);
    sweep_manifest_free(&m);
    if (n_failed) snprintf(msg, msg_size, "%d of the task's %d conditions failed", n_failed, n);
    return n_failed ? 1 : 0;
}
