/* job.h: background work for the window, off its event loop: one worker thread that runs jobs
 * one at a time, in the order they were started.
 *
 * A job is a function and its argument: job_start queues it and returns at once; the worker
 * calls fn(ctx, arg) on its thread, where fn reports its progress (job_set_progress, 0 to 1)
 * and polls job_cancelled between pieces of its work. The caller polls job_progress and
 * job_done from its own thread (a frame's update), asks job_cancel when the trainee moves on,
 * and once job_done is true reads what fn wrote into arg and the result fn returned
 * (job_result). fn is always called, even for a job cancelled before the worker reached it (it
 * then sees job_cancelled true at once), so that a job that must leave something behind (the
 * window's logbook entry) always can.
 *
 * One job at a time on one worker is the point: Debian's IPOPT solves one problem at a time per
 * process, so the window's solves (the ghost, the debrief's re-plan) queue here rather than
 * race. Work that solves in a child process of its own and takes long (the H-V diagram,
 * app/view/hv_background.h) gets a runner of its own instead, so as not to hold them up. What fn touches is its own until it returns: arg belongs to the job
 * from job_start until job_done is true (the worker's writes are visible then: the done flag
 * is released after fn returns and acquired by job_done), and the caller must not free
 * anything fn reads before then.
 *
 * Adding background work: write an int fn(job_ctx *, void *arg) that does it on its own data
 * (calling job_set_progress and job_cancelled as it goes), start it with job_start(runner,
 * "name", fn, arg), poll job_done from the frame's update, and job_release it after reading
 * the result. No mutable globals; the runner and each job are owned by their caller.
 */
#ifndef AUTOROT_APP_JOB_H
#define AUTOROT_APP_JOB_H

#include <stdbool.h>
#include <stddef.h>

typedef struct job_runner job_runner;
typedef struct job job;
typedef struct job_ctx job_ctx; /* what the job's function sees of its job */

/* The job's work, on the worker thread. Returns its result (the caller's convention). */
typedef int (*job_fn)(job_ctx *ctx, void *arg);

/* The runner and its worker thread. Returns NULL with err (no thread, out of memory). */
job_runner *job_runner_create(char *err, size_t err_size);
/* Cancels every job not yet done, waits for the worker to run them out, and frees the runner.
 * Jobs not yet released stay valid handles (job_release them). */
void job_runner_destroy(job_runner *r);

/* Queues fn(arg) behind the jobs before it. name (static text) is for messages. Returns the
 * job's handle, or NULL when out of memory (fn is not called then). */
job *job_start(job_runner *r, const char *name, job_fn fn, void *arg);

/* From fn: its progress, 0 to 1 (clamped); and whether it is asked to stop. */
void job_set_progress(job_ctx *ctx, double fraction);
bool job_cancelled(const job_ctx *ctx);

/* From the caller's thread. */
double job_progress(const job *j); /* 0 to 1: the latest job_set_progress (1 once done) */
void job_cancel(job *j);           /* asks fn to stop (job_cancelled); does not wait */
bool job_done(const job *j);       /* fn returned: arg and the result are the caller's again */
int job_result(const job *j);      /* fn's return value (once done) */
const char *job_name(const job *j);
double job_wall_s(const job *j); /* the wall time fn ran (once done), s */
/* Blocks until the job is done; returns its result. */
int job_wait(job *j);
/* Waits until done (a job not done is cancelled first) and frees the handle. NULL: nothing. */
void job_release(job *j);

#endif
