/* hv.c: the height-velocity diagram by continuation of the landing problem (see hv.h). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, fork */
#include "sim/optimal/hv.h"
#include "sim/base/clock.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "sim/model/units.h"

/* One worker's share: a chain of solves continued from one to the next. */
typedef enum hv_job_kind { HV_JOB_LOW_HOVER, HV_JOB_HIGH_HOVER, HV_JOB_BOUNDARY } hv_job_kind;

typedef struct hv_job {
    hv_job_kind kind;
    int n_heights;
    double heights_m[HV_MAX_POINTS];
    double lo_m, hi_m; /* hover jobs: the scan range */
} hv_job;

/* What a worker sends back (plain data: it crosses a pipe between forks of one program). */
typedef struct hv_job_out {
    int ok;
    double hover_m; /* hover jobs */
    int n_points;
    hv_point points[HV_MAX_POINTS]; /* boundary jobs, by the job's heights */
    int n_solves;
    hv_solve solves[HV_MAX_SOLVES];
    int failed_solves;
    char message[160];
} hv_job_out;

typedef struct hv_ctx {
    const hv_def *def;
    hv_job_out *out;
    landing *l;
    int have_warm;
    double last_h, last_u;
    int any_solved;       /* a solve of this job succeeded */
    char first_error[96]; /* the first failed solve's message */
} hv_ctx;

const char *hv_branch_name(hv_branch b)
{
    switch (b) {
    case HV_LOWER:
        return "lower";
    case HV_UPPER:
        return "upper";
    case HV_KEY:
        return "key";
    }
    return "?";
}

void hv_def_default(hv_def *d)
{
    memset(d, 0, sizeof *d);
    d->stamp = DEF_STAMP;
    landing_def_default(&d->landing);
    /* 30 Hermite-Simpson intervals: E* within 1-7 % of 100 intervals, which moves a boundary
     * speed by tenths of a knot (dE/du is about 0.1 per kt there). */
    d->landing.ocp.method = OCP_HERMITE_SIMPSON;
    d->landing.ocp.intervals = 30;
    /* IPOPT to 1e-5, not the landing's 1e-7: a point is taken where E* is within 0.01 of 1,
     * and stopping at 1e-5 leaves E* 0.1-0.4 % above its converged value (measured over ten
     * failures at 100 intervals), a few thousandths at E* = 1. The last barrier stage is then
     * never entered: it costs iterations everywhere, and the point-mass model with the simple
     * aerodynamics does not converge in it from a 1400 ft hover (1000 iterations, 17 s; with
     * 1e-5 40 iterations, 0.3 s). */
    d->landing.ocp.tolerance = 1e-5;
    d->landing.ocp.max_cpu_s = 20.0;
    d->height_min_m = 3.0 * UNITS_M_PER_FT;
    d->height_max_m = 1500.0 * UNITS_M_PER_FT;
    d->speed_max_mps = 60.0 * UNITS_MPS_PER_KT;
    d->boundary_points = 12;
    d->tolerance = 0.01;
    d->processes = 2;
}

/* E*(h, u), continued from the last solution when it is near, else cold; a failed warm solve
 * is retried cold. Returns E*, or NAN if both fail. */
static double hv_ellipse(hv_ctx *c, double h, double u)
{
    hv_job_out *r = c->out;
    const bool near = c->have_warm && fabs(h - c->last_h) < 0.6 * fmax(c->last_h, 10.0) &&
                      fabs(u - c->last_u) < 12.0;
    for (int attempt = 0; attempt < 2; attempt++) {
        const bool warm = near && attempt == 0;
        landing_result lr;
        const ocp_status st = landing_solve(c->l, h, u, warm ? OCP_WARM : OCP_COLD, &lr);
        landing_result_free(&lr);
        if (r->n_solves < HV_MAX_SOLVES) {
            hv_solve *s = &r->solves[r->n_solves++];
            *s = (hv_solve){.height_m = h,
                            .speed_mps = u,
                            .ellipse = lr.ocp.objective,
                            .status = st,
                            .iterations = lr.ocp.iterations,
                            .solve_time_s = lr.ocp.solve_time_s,
                            .warm = warm};
        }
        if (!c->first_error[0] && st != OCP_SUCCESS && st != OCP_ACCEPTABLE)
            snprintf(c->first_error, sizeof c->first_error, "%.95s", lr.ocp.message);
        if (st == OCP_SUCCESS || st == OCP_ACCEPTABLE) {
            c->any_solved = 1;
            c->have_warm = 1;
            c->last_h = h;
            c->last_u = u;
            return lr.ocp.objective;
        }
        r->failed_solves++;
        c->have_warm = 0;
        if (!near) break;
    }
    return NAN;
}

/* Bisection on h for E*(h, u) = 1 between a safe and an unsafe height. */
static double hv_bisect_height(hv_ctx *c, double h_safe, double h_unsafe, double u)
{
    for (int it = 0; it < 10 && fabs(h_unsafe - h_safe) > 0.01 * fmax(h_safe, 3.0); it++) {
        const double h = 0.5 * (h_safe + h_unsafe);
        const double e = hv_ellipse(c, h, u);
        if (isnan(e)) break;
        if (e <= 1.0)
            h_safe = h;
        else
            h_unsafe = h;
        if (fabs(e - 1.0) < c->def->tolerance) return h;
    }
    return 0.5 * (h_safe + h_unsafe);
}

/* The least safe speed at height h: bracket from a predicted speed, then regula falsi
 * (Illinois) on E* - 1. NAN if it is unsafe up to speed_max or the solver fails. */
static double hv_boundary_speed(hv_ctx *c, double h, double u_guess, int *solves)
{
    const double umax = c->def->speed_max_mps;
    const int before = c->out->n_solves;
    double ua = fmin(fmax(u_guess, 0.0), umax), fa = hv_ellipse(c, h, ua) - 1.0;
    double u = NAN;
    if (isnan(fa)) goto out;
    {
        double step = 3.0 * UNITS_MPS_PER_KT, ub = ua, fb = fa;
        for (int k = 0; k < 10 && (fa > 0.0) == (fb > 0.0); k++) {
            ua = ub;
            fa = fb;
            ub = fa > 0.0 ? ub + step : ub - step;
            step *= 1.6;
            if (ub <= 0.0) {
                ub = 0.0;
                fb = hv_ellipse(c, h, 0.0) - 1.0;
                if (fb <= 0.0) { /* safe even in hover here */
                    u = 0.0;
                    goto out;
                }
                break;
            }
            if (ub >= umax) {
                ub = umax;
                fb = hv_ellipse(c, h, umax) - 1.0;
                break;
            }
            fb = hv_ellipse(c, h, ub) - 1.0;
            if (isnan(fb)) goto out;
        }
        if ((fa > 0.0) == (fb > 0.0)) goto out;
        int side = 0;
        for (int it = 0; it < 10; it++) {
            u = ub - fb * (ub - ua) / (fb - fa);
            const double fu = hv_ellipse(c, h, u) - 1.0;
            if (isnan(fu) || fabs(fu) < c->def->tolerance || fabs(ub - ua) < 0.05) break;
            if ((fu > 0.0) == (fb > 0.0)) {
                ub = u;
                fb = fu;
                if (side == -1) fa *= 0.5;
                side = -1;
            } else {
                ua = u;
                fa = fu;
                if (side == 1) fb *= 0.5;
                side = 1;
            }
        }
    }
out:
    *solves = c->out->n_solves - before;
    return u;
}

/* Low hover: up from the bottom of the range to the first unsafe height, then bisection. High
 * hover: down from the top to the first unsafe height, then bisection. */
static void hv_run_hover(hv_ctx *c, const hv_job *job)
{
    static const double up_ft[] = {3, 6, 10, 15, 22, 32, 45, 65, 90};
    static const double down_ft[] = {1400, 1000, 700, 500, 380, 280, 200, 140, 100};
    const bool low = job->kind == HV_JOB_LOW_HOVER;
    const double *list = low ? up_ft : down_ft;
    const int n = (int)(sizeof up_ft / sizeof up_ft[0]);
    double prev = NAN;
    for (int i = 0; i < n; i++) {
        const double h = list[i] * UNITS_M_PER_FT;
        if (h < job->lo_m || h > job->hi_m) continue;
        const double e = hv_ellipse(c, h, 0.0);
        if (isnan(e)) continue;
        if (e > 1.0) {
            if (isnan(prev)) {
                snprintf(c->out->message, sizeof c->out->message,
                         low ? "hover is unsafe already at %.0f ft"
                             : "hover is unsafe at %.0f ft, the top of the range",
                         list[i]);
                return;
            }
            c->out->hover_m = hv_bisect_height(c, prev, h, 0.0);
            c->out->ok = 1;
            return;
        }
        prev = h;
    }
    /* Every landing from hover failing (a helicopter that cannot hover: its trim needs more
     * power than the engine has) is not a diagram without an unsafe region. */
    if (!c->any_solved)
        snprintf(c->out->message, sizeof c->out->message, "no landing from hover solved (%s)",
                 c->first_error[0] ? c->first_error : "no solve");
    else
        snprintf(c->out->message, sizeof c->out->message,
                 "no unsafe hover height found for the %s-hover point", low ? "low" : "high");
}

/* The boundary at the job's heights, each continued from the last and started from the
 * speed predicted by the last two points. */
static void hv_run_boundary(hv_ctx *c, const hv_job *job)
{
    double u_guess = 25.0 * UNITS_MPS_PER_KT;
    for (int i = 0; i < job->n_heights; i++) {
        const double h = job->heights_m[i];
        const hv_job_out *o = c->out;
        if (o->n_points >= 2) { /* linear in log h */
            const hv_point *a = &o->points[o->n_points - 2], *b = &o->points[o->n_points - 1];
            if (b->speed_mps > 0.0 && a->speed_mps > 0.0 && b->height_m != a->height_m) {
                const double s = (b->speed_mps - a->speed_mps) / log(b->height_m / a->height_m);
                u_guess = b->speed_mps + s * log(h / b->height_m);
            }
        } else if (o->n_points == 1 && o->points[0].speed_mps > 0.0) {
            u_guess = o->points[0].speed_mps;
        }
        int solves = 0;
        const double ub = hv_boundary_speed(c, h, u_guess, &solves);
        hv_point *p = &c->out->points[c->out->n_points++];
        *p = (hv_point){.speed_mps = ub, .height_m = h, .solves = solves};
        if (isnan(ub)) c->out->n_points--; /* unsafe up to speed_max, or no solution: skipped */
    }
    c->out->ok = c->out->n_points > 0;
}

/* threads: the ocp's threads for this job (1 while two processes share the cores). */
static void hv_run_job(const hv_def *def, const hv_job *job, int threads, hv_job_out *out)
{
    memset(out, 0, sizeof *out);
    hv_ctx c = {.def = def, .out = out};
    char err[256];
    landing_def *ld = malloc(sizeof *ld);
    if (!ld) {
        snprintf(out->message, sizeof out->message, "out of memory");
        return;
    }
    *ld = def->landing;
    ld->ocp.threads = threads;
    c.l = landing_create(ld, err, sizeof err);
    free(ld);
    if (!c.l) {
        snprintf(out->message, sizeof out->message, "%.150s", err);
        return;
    }
    if (job->kind == HV_JOB_BOUNDARY)
        hv_run_boundary(&c, job);
    else
        hv_run_hover(&c, job);
    landing_destroy(c.l);
}

/* Runs jobs, two at a time in forked processes when def->processes > 1 (Debian's IPOPT is
 * sequential: one solve per process), else in turn. A child writes its result to a pipe and
 * ends with _exit; the parent reads them in order. */
static void hv_run_jobs(const hv_def *def, const hv_job *jobs, int n, hv_job_out *outs)
{
    const int threads = def->landing.ocp.threads;
    if (def->processes < 2 || n < 2) {
        for (int i = 0; i < n; i++) hv_run_job(def, &jobs[i], threads, &outs[i]);
        return;
    }
    int fds[2] = {-1, -1};
    pid_t pid = -1;
    fflush(NULL); /* so that nothing buffered before the fork is written twice */
    if (pipe(fds) == 0) pid = fork();
    if (pid < 0) { /* no second process: run in turn */
        if (fds[0] >= 0) {
            close(fds[0]);
            close(fds[1]);
        }
        for (int i = 0; i < n; i++) hv_run_job(def, &jobs[i], threads, &outs[i]);
        return;
    }
    if (pid == 0) { /* child: the odd jobs */
        close(fds[0]);
        hv_job_out *tmp = malloc(sizeof *tmp);
        int status = 1;
        if (tmp) {
            status = 0;
            for (int i = 1; i < n && status == 0; i += 2) {
                hv_run_job(def, &jobs[i], 1, tmp);
                const char *p = (const char *)tmp;
                size_t left = sizeof *tmp;
                while (left > 0) {
                    const ssize_t w = write(fds[1], p, left);
                    if (w < 0 && errno == EINTR) continue;
                    if (w <= 0) {
                        status = 1;
                        break;
                    }
                    p += w;
                    left -= (size_t)w;
                }
            }
            free(tmp);
        }
        close(fds[1]);
        _exit(status);
    }
    close(fds[1]);
    for (int i = 0; i < n; i += 2) hv_run_job(def, &jobs[i], 1, &outs[i]);
    for (int i = 1; i < n; i += 2) {
        char *p = (char *)&outs[i];
        size_t left = sizeof outs[i];
        while (left > 0) {
            const ssize_t r = read(fds[0], p, left);
            if (r < 0 && errno == EINTR) continue;
            if (r <= 0) break;
            p += r;
            left -= (size_t)r;
        }
        if (left > 0) {
            memset(&outs[i], 0, sizeof outs[i]);
            snprintf(outs[i].message, sizeof outs[i].message, "the worker process failed");
        }
    }
    close(fds[0]);
    int st;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
}

static void hv_collect(hv_result *out, const hv_job_out *o)
{
    for (int i = 0; i < o->n_solves && out->n_solves < HV_MAX_SOLVES; i++)
        out->solves[out->n_solves++] = o->solves[i];
    out->failed_solves += o->failed_solves;
}

int hv_compute(const hv_def *def, hv_result *out)
{
    memset(out, 0, sizeof *out);
    if (def->stamp != DEF_STAMP) {
        snprintf(out->message, sizeof out->message, "the hv_def was not filled by hv_def_default");
        return -1;
    }
    const double t0 = clock_monotonic_s();
    hv_job_out *outs = calloc(2, sizeof *outs);
    hv_job *jobs = calloc(2, sizeof *jobs);
    if (!outs || !jobs) {
        free(outs);
        free(jobs);
        snprintf(out->message, sizeof out->message, "out of memory");
        return -1;
    }
    if (def->progress) def->progress(def->progress_ctx, "hover points", 0, 2);
    jobs[0] =
        (hv_job){.kind = HV_JOB_LOW_HOVER, .lo_m = def->height_min_m, .hi_m = def->height_max_m};
    jobs[1] =
        (hv_job){.kind = HV_JOB_HIGH_HOVER, .lo_m = def->height_min_m, .hi_m = def->height_max_m};
    hv_run_jobs(def, jobs, 2, outs);
    hv_collect(out, &outs[0]);
    hv_collect(out, &outs[1]);
    if (!outs[0].ok && !outs[1].ok && !strcmp(outs[0].message, outs[1].message)) {
        snprintf(out->message, sizeof out->message, "%s", outs[0].message); /* said once */
        goto done;
    }
    if (!outs[0].ok || !outs[1].ok || !(outs[1].hover_m > outs[0].hover_m)) {
        snprintf(out->message, sizeof out->message, "%.120s%s%.120s",
                 outs[0].ok ? "" : outs[0].message, (!outs[0].ok && !outs[1].ok) ? "; " : "",
                 outs[1].ok ? (outs[0].ok ? "the hover points are out of order" : "")
                            : outs[1].message);
        goto done;
    }
    out->low_hover_m = outs[0].hover_m;
    out->high_hover_m = outs[1].hover_m;

    /* The boundary: log-spaced heights between the hover points, the lower half to one worker
     * (continuing up from the low-hover point), the upper half to the other (down from the
     * high-hover point), so both chains start where the boundary speed is small. */
    if (def->progress) def->progress(def->progress_ctx, "boundary", 0, def->boundary_points);
    {
        const int n = def->boundary_points < 2
                          ? 2
                          : (def->boundary_points > HV_MAX_POINTS - 4 ? HV_MAX_POINTS - 4
                                                                      : def->boundary_points);
        const double ratio = out->high_hover_m / out->low_hover_m;
        const int n_low = n / 2;
        jobs[0] = (hv_job){.kind = HV_JOB_BOUNDARY};
        jobs[1] = (hv_job){.kind = HV_JOB_BOUNDARY};
        for (int i = 1; i <= n; i++) {
            const double h = out->low_hover_m * pow(ratio, (double)i / (n + 1));
            if (i <= n_low)
                jobs[0].heights_m[jobs[0].n_heights++] = h;
            else
                jobs[1].heights_m[n - i] = h, jobs[1].n_heights++;
        }
        hv_run_jobs(def, jobs, 2, outs);
        hv_collect(out, &outs[0]);
        hv_collect(out, &outs[1]);
        out->points[out->n_points++] = (hv_point){.height_m = out->low_hover_m, .branch = HV_KEY};
        for (int i = 0; i < outs[0].n_points; i++) out->points[out->n_points++] = outs[0].points[i];
        for (int i = outs[1].n_points - 1; i >= 0; i--)
            out->points[out->n_points++] = outs[1].points[i];
        out->points[out->n_points++] = (hv_point){.height_m = out->high_hover_m, .branch = HV_KEY};
        out->unsafe_to_speed_max = (n - outs[0].n_points - outs[1].n_points);
    }

    /* The knee (Eq. 16c): the boundary's largest speed. A parabola in log height through it and
     * its neighbours, and one more boundary solve at its vertex, refine it. */
    {
        int k = 0;
        for (int i = 1; i < out->n_points; i++)
            if (out->points[i].speed_mps > out->points[k].speed_mps) k = i;
        double kh = out->points[k].height_m, ku = out->points[k].speed_mps;
        if (k > 0 && k + 1 < out->n_points) {
            const double x0 = log(out->points[k - 1].height_m), x1 = log(kh);
            const double x2 = log(out->points[k + 1].height_m);
            const double y0 = out->points[k - 1].speed_mps, y1 = ku,
                         y2 = out->points[k + 1].speed_mps;
            const double den = (x0 - x1) * (x0 - x2) * (x1 - x2);
            const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den;
            const double b =
                (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den;
            if (a < 0.0) {
                const double xv = -b / (2.0 * a);
                if (xv > x0 && xv < x2) {
                    if (def->progress) def->progress(def->progress_ctx, "knee", 0, 1);
                    hv_job kj = {.kind = HV_JOB_BOUNDARY, .n_heights = 1, .heights_m = {exp(xv)}};
                    hv_run_job(def, &kj, def->landing.ocp.threads, &outs[0]);
                    hv_collect(out, &outs[0]);
                    if (outs[0].n_points == 1 && outs[0].points[0].speed_mps >= ku - 0.05) {
                        const hv_point np = outs[0].points[0];
                        const int at = k + (np.height_m > kh ? 1 : 0);
                        memmove(&out->points[at + 1], &out->points[at],
                                (size_t)(out->n_points - at) * sizeof out->points[0]);
                        out->points[at] = np;
                        out->n_points++;
                        kh = np.height_m;
                        ku = np.speed_mps;
                    }
                }
            }
        }
        out->knee_speed_mps = ku;
        out->knee_height_m = kh;
        for (int i = 1; i + 1 < out->n_points; i++)
            out->points[i].branch = out->points[i].height_m <= kh ? HV_LOWER : HV_UPPER;
    }
    out->ok = 1;
    snprintf(out->message, sizeof out->message, "%d solves, %d failed", out->n_solves,
             out->failed_solves);
done:
    free(outs);
    free(jobs);
    out->wall_time_s = clock_monotonic_s() - t0;
    return out->ok ? 0 : -1;
}
