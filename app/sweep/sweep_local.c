/* sweep_local.c: the local executor, a pool of forked worker processes (see sweep_exec.h).
 *
 * Processes, not threads: Debian's IPOPT (with sequential MUMPS) solves one problem at a time
 * per process, and a worker that crashes takes only its own condition with it. Each worker
 * runs one condition and sends its wall time and message through a pipe (one write of a small
 * record, atomic below PIPE_BUF) before it exits with 0 (the diagram), 1 (it failed) or 3
 * (its output could not be written). */
#define _GNU_SOURCE /* prctl */
#include "app/sweep/sweep_exec.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

typedef struct worker_record {
    double wall_s;
    char message[480];
} worker_record;

typedef struct worker {
    pid_t pid; /* 0: free */
    int fd;    /* the read end of its pipe */
    int index; /* its condition */
} worker;

typedef struct sweep_local {
    sweep_executor base;
    const char *dir;
    const sweep_manifest *m;
    const heli_params *heli;
    int jobs;
    int *todo, n_todo, next_todo;
    worker *w;
    int running;
} sweep_local;

static void worker_main(const sweep_local *l, int index, int fd, pid_t parent)
{
    /* Die with the sweep: a sweep killed with kill -9 leaves no orphan computing on. */
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(4);
    signal(SIGINT, SIG_DFL);
    worker_record rec = {0};
    const int rc = sweep_run_condition(l->dir, l->m, l->heli, &l->m->c[index], &rec.wall_s,
                                       rec.message, sizeof rec.message);
    ssize_t w;
    do w = write(fd, &rec, sizeof rec);
    while (w < 0 && errno == EINTR);
    close(fd);
    _exit(rc == 0 ? 0 : rc == 1 ? 1 : 3);
}

static int start_one(sweep_local *l, char *msg, size_t msg_size)
{
    int slot = 0;
    while (l->w[slot].pid) slot++;
    const int index = l->todo[l->next_todo];
    int fds[2];
    if (pipe(fds)) {
        snprintf(msg, msg_size, "cannot start a worker: pipe: %s", strerror(errno));
        return -1;
    }
    const pid_t parent = getpid();
    fflush(NULL); /* nothing buffered is written twice */
    const pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        snprintf(msg, msg_size, "cannot start a worker: fork: %s", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        close(fds[0]);
        for (int i = 0; i < l->jobs; i++)
            if (l->w[i].pid) close(l->w[i].fd);
        worker_main(l, index, fds[1], parent);
    }
    close(fds[1]);
    l->w[slot] = (worker){.pid = pid, .fd = fds[0], .index = index};
    l->next_todo++;
    l->running++;
    return 0;
}

static int local_submit(sweep_executor *ex, const int *todo, int n, char *info, size_t info_size)
{
    sweep_local *l = (sweep_local *)ex;
    int *t = realloc(l->todo, (size_t)(l->n_todo + n + 1) * sizeof *t);
    if (!t) {
        snprintf(info, info_size, "out of memory");
        return -1;
    }
    l->todo = t;
    memcpy(l->todo + l->n_todo, todo, (size_t)n * sizeof *todo);
    l->n_todo += n;
    snprintf(info, info_size, "%d worker process%s", l->jobs, l->jobs == 1 ? "" : "es");
    return 0;
}

static int local_next(sweep_executor *ex, sweep_finished *out)
{
    sweep_local *l = (sweep_local *)ex;
    memset(out, 0, sizeof *out);
    while (l->running < l->jobs && l->next_todo < l->n_todo)
        if (start_one(l, out->message, sizeof out->message)) {
            if (l->running == 0) return -1;
            break; /* go on with the workers there are */
        }
    if (l->running == 0) return 0;
    int st;
    pid_t pid;
    do pid = waitpid(-1, &st, 0);
    while (pid < 0 && errno == EINTR);
    if (pid < 0) {
        snprintf(out->message, sizeof out->message, "waitpid: %s", strerror(errno));
        return -1;
    }
    int slot = -1;
    for (int i = 0; i < l->jobs; i++)
        if (l->w[i].pid == pid) slot = i;
    if (slot < 0) return local_next(ex, out); /* not ours (cannot happen: we fork only these) */
    worker *w = &l->w[slot];
    worker_record rec = {0};
    ssize_t r;
    do r = read(w->fd, &rec, sizeof rec);
    while (r < 0 && errno == EINTR);
    close(w->fd);
    rec.message[sizeof rec.message - 1] = '\0';
    out->index = w->index;
    out->wall_s = rec.wall_s;
    const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    if (code == 0 && r == (ssize_t)sizeof rec) {
        out->state = SWEEP_OUT_OK;
        snprintf(out->message, sizeof out->message, "%s", rec.message);
    } else if (code == 1 && r == (ssize_t)sizeof rec) {
        out->state = SWEEP_OUT_FAILED;
        snprintf(out->message, sizeof out->message, "%s", rec.message);
    } else if (code == 3 && r == (ssize_t)sizeof rec) {
        out->state = SWEEP_OUT_MISSING;
        snprintf(out->message, sizeof out->message, "%s", rec.message);
    } else if (WIFSIGNALED(st)) {
        out->state = SWEEP_OUT_MISSING;
        snprintf(out->message, sizeof out->message, "the worker process died of signal %d (%s)",
                 WTERMSIG(st), strsignal(WTERMSIG(st)));
    } else {
        out->state = SWEEP_OUT_MISSING;
        snprintf(out->message, sizeof out->message,
                 "the worker process ended with status %d without its report", code);
    }
    w->pid = 0;
    l->running--;
    return 1;
}

static void local_destroy(sweep_executor *ex)
{
    sweep_local *l = (sweep_local *)ex;
    if (!l) return;
    for (int i = 0; i < l->jobs; i++)
        if (l->w[i].pid) {
            kill(l->w[i].pid, SIGTERM);
            int st;
            while (waitpid(l->w[i].pid, &st, 0) < 0 && errno == EINTR) {
            }
            close(l->w[i].fd);
        }
    free(l->w);
    free(l->todo);
    free(l);
}

static const sweep_executor_ops local_ops = {"local", local_submit, local_next, local_destroy};

sweep_executor *sweep_local_create(const char *dir, const sweep_manifest *m,
                                   const heli_params *heli, int jobs, char *msg, size_t msg_size)
{
    sweep_local *l = calloc(1, sizeof *l);
    if (l) l->w = calloc((size_t)jobs, sizeof *l->w);
    if (!l || !l->w) {
        free(l);
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    l->base.ops = &local_ops;
    l->dir = dir;
    l->m = m;
    l->heli = heli;
    l->jobs = jobs;
    return &l->base;
}
