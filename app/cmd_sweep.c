/* cmd_sweep.c: `autorot sweep PLAN -o DIR`: a family of H-V diagrams over weight, density
 * altitude, flight-path angle, pilot delay and model, each condition exactly `autorot hv` for
 * it, on a local pool of worker processes or as a Slurm job array; `--status DIR` and
 * `--merge DIR` read the directory back (app/sweep: the plan, the manifest, the executors, the
 * merge). Exit status 0 when every condition succeeded, 1 when one failed or is missing, 2 on
 * bad input (before any work). */
#define _XOPEN_SOURCE 700 /* realpath */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/cli/cli_find.h"
#include "app/commands.h"
#include "app/sweep/sweep_exec.h"
#include "app/sweep/sweep_merge.h"
#include "app/sweep/sweep_progress.h"

static const cli_opt sweep_opts[] = {
    {"output", true, "the sweep's directory DIR (also -o; required with a plan)"},
    {"jobs", true, "local worker processes, 1 to 256 (default: the number of cores)"},
    {"executor", true, "local (default) or slurm"},
    {"partition", true, "slurm: the partition (#SBATCH --partition; default the site's)"},
    {"conditions-per-task", true, "slurm: conditions an array task runs, 1 to 10000 (default 8)"},
    {"max-running", true, "slurm: array tasks at once, 1 to 10000 (default: no limit)"},
    {"emit-only", false, "slurm: write the scripts and submit nothing"},
    {"wait", false, "slurm: follow the sweep until its merge, then exit as the local run does"},
    {"status", true, "the state of the sweep in DIR, from its files alone"},
    {"merge", true, "merge DIR's outputs into DIR/family.json and DIR/figures"},
    {"run-task", true, "(sweep.sbatch's) run array task K of --task-list"},
    {"task-list", true, "(sweep.sbatch's) the task list of --run-task"},
};

const cli_command cmd_sweep_cli = {
    .name = "sweep",
    .opts = sweep_opts,
    .n_opts = (int)(sizeof sweep_opts / sizeof sweep_opts[0]),
    .min_pos = 0,
    .max_pos = 1,
    .pos_names = "sweep plan file or name",
    .usage = "PLAN.json -o DIR [--jobs N] [--executor slurm [--partition P]\n"
             "         [--conditions-per-task K] [--max-running N] [--emit-only] [--wait]]\n"
             "       autorot sweep --status DIR | --merge DIR",
    .what = "A family of H-V diagrams (each condition exactly `autorot hv` for it) over the\n"
            "plan's gross weights, density altitudes, flight-path angles, pilot delays and\n"
            "models, optionally by the rule far-27.87 (14 CFR 27.87: at each altitude the\n"
            "weights up to the lower of the maximum and the highest weight that hovers out of\n"
            "ground effect). One output per condition in DIR/conditions, named by the hash of\n"
            "its inputs (a sweep run again computes only what is missing), then\n"
            "DIR/family.json and the figures in DIR/figures. Locally on a pool of worker\n"
            "processes, or on Slurm as a job array with a merge job on afterok.\n"
            "PLAN is a file or a name (far-27.87, quick: scenarios/sweeps).\n"
            "examples: autorot sweep far-27.87 -o out/family\n"
            "          autorot sweep far-27.87 -o out/family --executor slurm\n"
            "          autorot sweep --status out/family",
    .summary = "a family of H-V diagrams over weight, altitude, path and delay, local or on Slurm",
    .complete = NULL,
};

/* A path the Slurm scripts can carry unquoted in #SBATCH lines and single-quoted in sh. */
static bool slurm_safe(const char *s)
{
    for (; *s; s++)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
              strchr("/._-+@=,:", *s)))
            return false;
    return true;
}

static int bad_option(cli *c, const char *option, const char *value, const char *allowed,
                      const char *why)
{
    file_error_set(&c->err, "command line", 0, option, value, allowed, "%s", why);
    cli_print_error(c);
    return 2;
}

typedef struct sweep_args {
    char plan[CLI_FIND_PATH_MAX]; /* the plan file found */
    const char *dir;
    bool slurm;
    long long jobs, per_task, max_running;
    sweep_slurm_def sd;
    bool wait;
    char autorot[PATH_MAX];
    char dir_abs[PATH_MAX];
} sweep_args;

/* Every option checked before any work. Returns 0 or 2 (printed). */
static int sweep_read_args(cli *c, sweep_args *a)
{
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    int ex = 0;
    static const char *const executors[] = {"local", "slurm", NULL};
    if (cli_choice(c, "executor", executors, 0, &ex) ||
        cli_whole(c, "jobs", 1, 256, "processes", cores > 0 ? (cores > 256 ? 256 : cores) : 1,
                  &a->jobs) ||
        cli_whole(c, "conditions-per-task", 1, 10000, "conditions", 8, &a->per_task) ||
        cli_whole(c, "max-running", 1, 10000, "tasks", 0, &a->max_running)) {
        cli_print_error(c);
        return 2;
    }
    a->slurm = ex == 1;
    if (!c->pos[0])
        return bad_option(c, "argument", NULL, "a sweep plan file, or --status DIR, --merge DIR",
                          "missing the sweep plan file");
    file_error fe;
    if (cli_find_file(CLI_FIND_SWEEP, c->pos[0], a->plan, sizeof a->plan, &fe)) {
        cli_report(c->command, &fe);
        return 2;
    }
    static const char *const slurm_only[] = {
        "partition", "conditions-per-task", "max-running", "emit-only", "wait", NULL};
    for (int i = 0; slurm_only[i]; i++)
        if (!a->slurm && cli_has(c, slurm_only[i])) {
            char opt[64];
            snprintf(opt, sizeof opt, "--%s", slurm_only[i]);
            return bad_option(c, opt, cli_str(c, slurm_only[i], NULL), "with --executor slurm",
                              "is an option of the Slurm executor: add --executor slurm");
        }
    if (a->slurm && cli_has(c, "jobs"))
        return bad_option(c, "--jobs", cli_str(c, "jobs", NULL), "with the local executor",
                          "sets the local pool; on Slurm use --conditions-per-task and "
                          "--max-running");
    if (a->slurm && cli_has(c, "emit-only") && cli_has(c, "wait"))
        return bad_option(c, "--wait", NULL, "one of --emit-only, --wait",
                          "--emit-only submits nothing to wait for");
    a->dir = cli_required(c, "output", "the sweep's directory is required (-o DIR)");
    if (!a->dir) {
        cli_print_error(c);
        return 2;
    }
    cli_files files = {0};
    /* Its own files, which no input may be (its condition outputs live in conditions/). */
    static const char *const names[] = {"manifest.json", "helicopter.json", "family.json", NULL};
    if (cli_files_input(c, &files, "the sweep plan file", a->plan) ||
        cli_files_frames_dir(c, &files, "--output", a->dir, names, "conditions", ".json")) {
        cli_print_error(c);
        return 2;
    }
    a->wait = cli_has(c, "wait");
    if (a->slurm) {
        const char *part = cli_str(c, "partition", NULL);
        if (part && (!part[0] || !slurm_safe(part)))
            return bad_option(c, "--partition", part, "letters, digits and ._-+@=,:",
                              "is not a partition name Slurm takes");
        if (!realpath("/proc/self/exe", a->autorot))
            return bad_option(c, "--executor", "slurm", "an executable path",
                              "cannot find this program's own path (/proc/self/exe)");
        a->sd = (sweep_slurm_def){.autorot = a->autorot,
                                  .partition = part,
                                  .per_task = (int)a->per_task,
                                  .max_running = (int)a->max_running,
                                  .emit_only = cli_has(c, "emit-only")};
    }
    return 0;
}

static int sweep_status_cmd(const char *dir)
{
    sweep_tally t;
    char msg[1024];
    const int rc = sweep_status(dir, &t, msg, sizeof msg);
    if (rc < 0) {
        fprintf(stderr, "autorot sweep: %s\n", msg);
        return 2;
    }
    return rc;
}

static int sweep_merge_cmd(const char *dir)
{
    sweep_tally t;
    char msg[1024];
    const int rc = sweep_merge(dir, &t, msg, sizeof msg);
    if (rc < 0) {
        fprintf(stderr, "autorot sweep: %s\n", msg);
        return strstr(msg, "not a sweep") ? 2 : 1;
    }
    if (rc == 0 || t.missing == 0)
        fprintf(stderr,
                "autorot sweep: %s/family.json: %d conditions (%d ok, %d failed), %d "
                "figures in %s/figures\n",
                dir, t.conditions, t.ok, t.failed, t.figures, dir);
    if (rc) fprintf(stderr, "autorot sweep: %s\n", msg);
    return rc;
}

static int sweep_run_task_cmd(cli *c)
{
    long long task;
    const char *list = cli_str(c, "task-list", NULL), *dir = cli_str(c, "output", NULL);
    if (cli_whole(c, "run-task", 0, 100000, "task", 0, &task)) {
        cli_print_error(c);
        return 2;
    }
    if (!list || !dir)
        return bad_option(c, !list ? "--task-list" : "--output", NULL, "a file, a directory",
                          "--run-task needs --task-list FILE and -o DIR (sweep.sbatch gives them)");
    char msg[1024];
    const int rc = sweep_slurm_run_task(dir, list, (int)task, msg, sizeof msg);
    if (rc) fprintf(stderr, "autorot sweep: %s\n", msg);
    return rc;
}

/* Plans the sweep into DIR: the manifest and the helicopter's copy, read back (so that every
 * executor runs from the same file), and the conditions still to compute. Returns 0, 1 (a
 * file could not be written) or 2 (a bad plan, printed). */
static int sweep_prepare(cli *c, const sweep_args *a, sweep_manifest *m, heli_params *heli,
                         int **todo, int *n_todo)
{
    sweep_plan *p = malloc(sizeof *p);
    if (!p) {
        fprintf(stderr, "autorot sweep: out of memory\n");
        return 1;
    }
    file_error fe;
    sweep_manifest planned;
    if (sweep_plan_load(a->plan, p, &fe) || sweep_manifest_from_plan(p, &planned, &fe)) {
        cli_report(c->command, &fe);
        sweep_plan_free(p);
        free(p);
        return 2;
    }
    char msg[1024], fam[SWEEP_PATH_MAX];
    int rc = 0;
    if (sweep_dir_prepare(a->dir, msg, sizeof msg) ||
        sweep_manifest_write(&planned, p->heli_text, p->heli_len, a->dir, msg, sizeof msg) ||
        sweep_manifest_load(a->dir, m, heli, msg, sizeof msg)) {
        fprintf(stderr, "autorot sweep: %s\n", msg);
        rc = 1;
    }
    sweep_manifest_free(&planned);
    sweep_plan_free(p);
    free(p);
    if (rc) return rc;
    /* The family is merged again at the end: an older one would not be this plan's. */
    sweep_path(a->dir, "family.json", fam, sizeof fam);
    unlink(fam);
    *todo = malloc((size_t)m->n * sizeof **todo);
    if (!*todo) {
        sweep_manifest_free(m);
        fprintf(stderr, "autorot sweep: out of memory\n");
        return 1;
    }
    *n_todo = 0;
    for (int i = 0; i < m->n; i++)
        if (sweep_output_state(a->dir, &m->c[i], NULL, NULL, 0) == SWEEP_OUT_MISSING)
            (*todo)[(*n_todo)++] = i;
    return 0;
}

int cmd_sweep(int argc, char **argv)
{
    cli c;
    int status;
    if (cli_start(&c, &cmd_sweep_cli, argc, argv, &status)) return status;
    const char *modes[] = {"status", "merge", "run-task"};
    int n_modes = 0;
    for (int i = 0; i < 3; i++) n_modes += cli_has(&c, modes[i]);
    if (n_modes > 1 || (n_modes == 1 && c.pos[0]))
        return bad_option(&c, "--status", NULL, "a plan, --status DIR, --merge DIR",
                          "give a plan to run, or one of --status DIR and --merge DIR");
    if (cli_has(&c, "status")) return sweep_status_cmd(cli_str(&c, "status", ""));
    if (cli_has(&c, "merge")) return sweep_merge_cmd(cli_str(&c, "merge", ""));
    if (cli_has(&c, "run-task")) return sweep_run_task_cmd(&c);

    sweep_args *a = calloc(1, sizeof *a);
    sweep_manifest *m = calloc(1, sizeof *m);
    heli_params *heli = calloc(1, sizeof *heli);
    int *todo = NULL, n_todo = 0, rc = 1;
    sweep_executor *ex = NULL;
    if (!a || !m || !heli) {
        fprintf(stderr, "autorot sweep: out of memory\n");
        goto done;
    }
    if ((rc = sweep_read_args(&c, a)) != 0) goto done;
    if ((rc = sweep_prepare(&c, a, m, heli, &todo, &n_todo)) != 0) goto done;
    const char *dir = a->dir;
    if (a->slurm) {
        if (!realpath(a->dir, a->dir_abs) || !slurm_safe(a->dir_abs)) {
            rc = bad_option(&c, "--output", a->dir, "letters, digits and ._-+@=,: in its path",
                            "the Slurm scripts need a directory path without spaces or quotes");
            goto done;
        }
        dir = a->dir_abs;
    }
    fprintf(stderr, "autorot sweep: %s: %d conditions of the %s, %d already done, %d to compute\n",
            a->plan, m->n, m->helicopter, m->n - n_todo, n_todo);
    char info[2048];
    ex = a->slurm ? sweep_slurm_create(dir, m, &a->sd, info, sizeof info)
                  : sweep_local_create(dir, m, heli, (int)a->jobs, info, sizeof info);
    if (!ex) {
        fprintf(stderr, "autorot sweep: %s\n", info);
        rc = 1;
        goto done;
    }
    if (ex->ops->submit(ex, todo, n_todo, info, sizeof info)) {
        fprintf(stderr, "autorot sweep: %s\n", info);
        rc = 1;
        goto done;
    }
    if (info[0]) fprintf(stderr, "autorot sweep: %s\n", info);
    if (a->slurm && n_todo > 0 && !a->wait) {
        rc = 0; /* submitted (or written): the merge job writes the family */
        goto done;
    }
    sweep_progress pr;
    sweep_progress_start(&pr, isatty(2) && !a->slurm, dir, m, n_todo);
    sweep_finished f;
    int got;
    while ((got = ex->ops->next(ex, &f)) == 1) sweep_progress_finished(&pr, &f);
    sweep_progress_end(&pr);
    if (got < 0) {
        fprintf(stderr, "autorot sweep: %s\n", f.message);
        rc = 1;
        goto done;
    }
    if (a->slurm && n_todo > 0) {
        if (sweep_slurm_wait_merge(ex)) {
            fprintf(stderr, "autorot sweep: the merge job wrote %s/family.json\n", dir);
            rc = pr.failed ? 1 : 0;
        } else {
            fprintf(stderr, "autorot sweep: no family.json: %s; autorot sweep --status %s\n",
                    pr.failed ? "a task failed, so the merge job never ran"
                              : "the merge job did not write it (see its log)",
                    dir);
            rc = 1;
        }
        goto done;
    }
    rc = sweep_merge_cmd(dir);
done:
    if (ex) ex->ops->destroy(ex);
    if (m) sweep_manifest_free(m);
    free(todo);
    free(heli);
    free(m);
    free(a);
    return rc;
}
