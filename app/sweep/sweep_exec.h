/* sweep_exec.h: the executors of a sweep, behind one small interface.
 *
 * An executor is handed the conditions to compute (indices into the manifest) and reports
 * each one as it finishes; what a condition computes is the same whoever runs it
 * (sweep_run_condition, one process and one ocp thread a condition), and the merge reads
 * only the output files (sweep_merge.h), so the family does not depend on the executor.
 *
 * - local: a pool of forked worker processes on this machine, `jobs` at a time. A worker dies
 *   with the sweep (PR_SET_PDEATHSIG), so a sweep killed with kill -9 leaves only finished
 *   outputs and temporaries that atomic_file removes; a worker that dies is reported, and the
 *   others go on.
 * - slurm: writes DIR/sweep.sbatch and DIR/merge.sbatch (kept when they exist, so that a
 *   site's #SBATCH lines survive), a task list DIR/slurm/tasks-R.txt for submission round R
 *   (line k: the conditions of array task k, `per_task` of them), then submits
 *   `sbatch --parsable --array=0-(T-1)%max_running DIR/sweep.sbatch DIR/slurm/tasks-R.txt` and
 *   the merge with `--dependency=afterok:ID --kill-on-invalid-dep=yes`. Each array task runs
 *   `autorot sweep --run-task K --task-list FILE -o DIR` (sweep_slurm_run_task) and records its
 *   start and end in DIR/slurm/task-R-K.json; its log is DIR/logs/sweep-ID_K.log. Reporting
 *   polls those files (and squeue, to notice a task that died without its end record). With
 *   emit_only nothing is submitted: DIR/slurm/submit-R.sh holds the two sbatch commands.
 *
 * Executors print nothing; messages come back in their buffers. One executor per sweep run,
 * owned by the caller (destroy).
 */
#ifndef AUTOROT_SWEEP_EXEC_H
#define AUTOROT_SWEEP_EXEC_H

#include <stdbool.h>
#include <stddef.h>

#include "app/sweep/sweep_manifest.h"

typedef struct sweep_finished {
    int index;             /* the condition */
    sweep_out_state state; /* OK, FAILED (message: why), or MISSING: it ended without its
                              output (message: the worker's or the task's fate) */
    double wall_s;         /* the condition's own time, 0 when not known */
    char message[512];
} sweep_finished;

typedef struct sweep_executor sweep_executor;

typedef struct sweep_executor_ops {
    const char *name; /* "local", "slurm" */
    /* Hands over todo[0..n-1]. Returns 0 with info (what was started: may be empty), or -1
     * with info saying why not. */
    int (*submit)(sweep_executor *ex, const int *todo, int n, char *info, size_t info_size);
    /* Waits for the next finished condition: 1 with *out, 0 when every submitted condition
     * has been reported (at once with nothing submitted), -1 with out->message when the
     * executor itself failed. */
    int (*next)(sweep_executor *ex, sweep_finished *out);
    void (*destroy)(sweep_executor *ex);
} sweep_executor_ops;

struct sweep_executor {
    const sweep_executor_ops *ops;
};

/* The local pool of `jobs` (1 to 256) worker processes over the manifest's conditions in dir,
 * with the helicopter heli. NULL with msg when out of memory. The manifest and heli must
 * outlive it. */
sweep_executor *sweep_local_create(const char *dir, const sweep_manifest *m,
                                   const heli_params *heli, int jobs, char *msg, size_t msg_size);

typedef struct sweep_slurm_def {
    const char *autorot;   /* absolute path of the executable the scripts run */
    const char *partition; /* #SBATCH --partition, or NULL for the site's default */
    int per_task;          /* conditions per array task, >= 1 */
    int max_running;       /* array tasks at once (%N), 0: no limit */
    bool emit_only;        /* write the scripts, submit nothing */
} sweep_slurm_def;

sweep_executor *sweep_slurm_create(const char *dir, const sweep_manifest *m,
                                   const sweep_slurm_def *def, char *msg, size_t msg_size);

/* After the Slurm executor reported every condition: waits until the merge job has left the
 * queue (or returns at once when it was never to run). Returns 1 when DIR/family.json was
 * written, 0 when not. */
int sweep_slurm_wait_merge(sweep_executor *ex);

/* An array task: the conditions on line task+1 of task_list, those not yet done, one after
 * another; the start and end recorded in DIR/slurm/task-R-K.json. Returns the exit status: 0
 * when each is done and ok, 1 when one failed, 2 on a bad task list or directory (msg). */
int sweep_slurm_run_task(const char *dir, const char *task_list, int task, char *msg,
                         size_t msg_size);

#endif
