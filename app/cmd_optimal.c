/* cmd_optimal.c: `autorot optimal SCENARIO -o FILE.json [--csv FILE]`: the optimal landing from
 * the scenario's power failure (Eqs. 19-21), verified by flying it again open loop through an
 * RK4 integration of the exact model and through the ODE world; optionally the non-optimal
 * path for the flight-test pilot's collective history (Fig. 11) and the figures of a landing
 * (Figs. 9, 10, 12, 13). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/commands.h"
#include "app/run/app_pilot.h"
#include "app/run/run_io.h"
#include "app/cli/output.h"
#include "input/pilots.h"
#include "render/plot/figures.h"
#include "sim/files/atomic_file.h"
#include "sim/files/scenario.h"
#include "sim/model/units.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/optimal/verify.h"
#include "sim/world/session.h"

static const cli_opt optimal_opts[] = {
    {"output", true, "write the solution JSON to FILE (also -o; required)"},
    {"csv", true, "also write the trajectory as CSV to FILE"},
    {"aero", true, "modified (default) or simple"},
    {"model", true, "dynamics: rigid (default) or point-mass"},
    {"intervals", true, "collocation intervals, 10 to 400 (default 100)"},
    {"method", true, "collocation: trapezoidal (default) or hermite-simpson"},
    {"no-wheel-clearance", false, "the paper's z <= h0 instead of the wheels' clearance"},
    {"no-rate-limits", false, "the paper's unlimited control rates (the cyclic may chatter)"},
    {"nonoptimal", true, "flight-test: also solve with its collective prescribed (Fig. 11)"},
    {"plot", true, "time histories to FILE.png or .svg (Figs. 10-12)"},
    {"locus", true, "rotor angle of attack against descent ratio to FILE (Fig. 13)"},
    {"path", true, "the path in (h, u, w) to FILE (Fig. 9)"},
};

typedef struct opt_run {
    const char *label;
    scenario_optimal so;
    ocp_status status;
    char message[256];
    verify_result vr;
    bool verified;
} opt_run;

/* The flight-test pilot's collective after the failure, flown by the session. */
static int optimal_flight_test_collective(const scenario *sc, scenario_optimal_def *d, char *msg,
                                          size_t n)
{
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    pilot pl;
    if (pilot_flight_test_create(&pl, &sc->flight_test, &m, msg, n)) return -1;
    session_def sd;
    session_def_default(&sd);
    sd.sc = sc;
    sd.pilot = &pl;
    sd.telemetry_every = 0;
    sd.settle_s = 0.0;
    session *s = session_create(&sd, msg, n);
    if (!s) {
        pilot_destroy(&pl);
        return -1;
    }
    int k = 0;
    double next = 0.0;
    while (session_step(s) == SESSION_RUNNING) {
        const telemetry_row *r = session_last_row(s);
        if (!(r->engine_failed > 0.0) || r->time_since_failure_s < next) continue;
        if (k < OCP_PRESCRIBED_MAX) {
            d->prescribed_t_s[k] = r->time_since_failure_s;
            d->prescribed_collective_rad[k] = r->collective_rad;
            k++;
        }
        next = r->time_since_failure_s + 0.1; /* 10 Hz is finer than the mesh */
    }
    session_destroy(s);
    pilot_destroy(&pl);
    d->n_prescribed = k;
    if (k < 2) {
        snprintf(msg, n, "the flight-test pilot's flight gave no collective history");
        return -1;
    }
    return 0;
}

static json_t *optimal_array(const trajectory *t, int what)
{
    json_t *a = json_array();
    for (int i = 0; i < t->n; i++) {
        double v;
        switch (what) {
        case -1:
            v = t->t_s[i];
            break;
        case -2:
            v = t->distance_m[i];
            break;
        case -3:
            v = t->u[2 * i];
            break;
        case -4:
            v = t->u[2 * i + 1];
            break;
        default:
            v = t->x[i * TRAJ_NX + what];
            break;
        }
        json_array_append_new(a, output_real(v));
    }
    return a;
}

static json_t *optimal_flight_json(const verify_flight *f)
{
    json_t *o = json_object();
    json_object_set_new(o, "flown_to_touchdown_time", json_boolean(f->flown));
    json_object_set_new(o, "height_at_touchdown_time_m", output_real(f->height_m));
    json_object_set_new(o, "du_mps", output_real(f->du_mps));
    json_object_set_new(o, "dw_mps", output_real(f->dw_mps));
    json_object_set_new(o, "dpitch_deg", output_real(units_deg(f->dpitch_rad)));
    json_object_set_new(o, "touched", json_boolean(f->touched));
    json_object_set_new(o, "touchdown_time_s", f->touched ? output_real(f->time_s) : json_null());
    json_object_set_new(o, "touchdown_u_mps", f->touched ? output_real(f->td_u_mps) : json_null());
    json_object_set_new(o, "touchdown_w_mps", f->touched ? output_real(f->td_w_mps) : json_null());
    json_object_set_new(o, "touchdown_pitch_deg",
                        f->touched ? output_real(units_deg(f->td_pitch_rad)) : json_null());
    json_object_set_new(o, "touchdown_ellipse", f->touched ? output_real(f->ellipse) : json_null());
    json_object_set_new(o, "dt_s", f->touched ? output_real(f->dt_s) : json_null());
    return o;
}

static json_t *optimal_run_json(const opt_run *r, const scenario *sc)
{
    const landing_result *lr = &r->so.landing;
    const ocp_result *o = &lr->ocp;
    json_t *j = json_object();
    json_object_set_new(j, "status", json_string(ocp_status_name(r->status)));
    json_object_set_new(j, "message", json_string(o->message));
    json_object_set_new(j, "iterations", json_integer(o->iterations));
    json_object_set_new(j, "solve_time_s", output_real(o->solve_time_s));
    json_object_set_new(j, "objective", output_real(o->objective));
    json_object_set_new(j, "max_constraint_violation", output_real(o->max_constraint_violation));
    json_t *td = json_object();
    json_object_set_new(td, "u_mps", output_real(o->touchdown_u_mps));
    json_object_set_new(td, "w_mps", output_real(o->touchdown_w_mps));
    json_object_set_new(td, "time_s", output_real(o->touchdown_time_s));
    json_object_set_new(td, "inside_limits", json_boolean(o->objective <= 1.0));
    json_object_set_new(j, "touchdown", td);
    json_object_set_new(j, "height_at_failure_m", output_real(r->so.height_at_failure_m));
    json_object_set_new(j, "failure_time_s", output_real(r->so.failure_time_s));
    if (r->verified) {
        json_t *rf = json_object();
        json_object_set_new(rf, "rk4", optimal_flight_json(&r->vr.rk4));
        json_object_set_new(rf, "ode", optimal_flight_json(&r->vr.ode));
        json_object_set_new(j, "reflight", rf);
    }
    const trajectory *t = &lr->traj;
    if (t->n > 0) {
        json_object_set_new(j, "t_s", optimal_array(t, -1));
        json_object_set_new(j, "x_m", optimal_array(t, -2));
        json_t *h = json_array();
        for (int i = 0; i < t->n; i++)
            json_array_append_new(h, output_real(r->so.height_at_failure_m - t->x[i * TRAJ_NX]));
        json_object_set_new(j, "height_m", h);
        json_object_set_new(j, "u_mps", optimal_array(t, TRAJ_U));
        json_object_set_new(j, "w_mps", optimal_array(t, TRAJ_W));
        json_object_set_new(j, "pitch_rad", optimal_array(t, TRAJ_PITCH));
        json_object_set_new(j, "q_radps", optimal_array(t, TRAJ_Q));
        json_object_set_new(j, "rotor_radps", optimal_array(t, TRAJ_OMEGA));
        json_object_set_new(j, "collective_rad", optimal_array(t, -3));
        json_object_set_new(j, "cyclic_rad", optimal_array(t, -4));
    }
    (void)sc;
    return j;
}

static int optimal_csv(const opt_run *r, const char *path, char *msg, size_t n)
{
    atomic_file f;
    if (atomic_file_open(&f, path)) {
        atomic_file_message(&f, msg, n);
        return -1;
    }
    const trajectory *t = &r->so.landing.traj;
    fprintf(f.fp, "# autorot optimal landing, %s\n", ocp_status_name(r->status));
    fprintf(f.fp, "t_s,x_m,height_m,u_mps,w_mps,pitch_deg,q_deg_s,rotor_rpm,collective_deg,"
                  "cyclic_deg,induced_velocity_mps,alpha_e_deg,load_factor\n");
    for (int i = 0; i < t->n; i++) {
        const double *x = t->x + i * TRAJ_NX;
        fprintf(f.fp, "%.6f,%.4f,%.4f,%.5f,%.5f,%.4f,%.4f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f\n",
                t->t_s[i], t->distance_m[i], r->so.height_at_failure_m - x[TRAJ_Z], x[TRAJ_U],
                x[TRAJ_W], units_deg(x[TRAJ_PITCH]), units_deg(x[TRAJ_Q]), units_rpm(x[TRAJ_OMEGA]),
                units_deg(t->u[2 * i]), units_deg(t->u[2 * i + 1]), t->v_mps[i],
                units_deg(t->alpha_e_rad[i]), t->load_factor[i]);
    }
    if (atomic_file_commit(&f)) {
        atomic_file_message(&f, msg, n);
        return -1;
    }
    return 0;
}

/* A figures_run view of a trajectory (heights from the failure height). */
typedef struct run_arrays {
    double *h, *u, *w, *pitch, *om, *col, *cyc, *n, *aoa, *t;
} run_arrays;

static int run_arrays_fill(run_arrays *a, const opt_run *r, figures_run *fr, const char *label)
{
    const trajectory *t = &r->so.landing.traj;
    const size_t n = (size_t)t->n;
    double **all[] = {&a->h,   &a->u,   &a->w, &a->pitch, &a->om,
                      &a->col, &a->cyc, &a->n, &a->aoa,   &a->t};
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++) {
        *all[k] = malloc(n * sizeof(double));
        if (!*all[k]) return -1;
    }
    for (size_t i = 0; i < n; i++) {
        const double *x = t->x + i * TRAJ_NX;
        a->t[i] = t->t_s[i];
        a->h[i] = r->so.height_at_failure_m - x[TRAJ_Z];
        a->u[i] = x[TRAJ_U];
        a->w[i] = x[TRAJ_W];
        a->pitch[i] = x[TRAJ_PITCH];
        a->om[i] = x[TRAJ_OMEGA];
        a->col[i] = t->u[2 * i];
        a->cyc[i] = t->u[2 * i + 1];
        a->n[i] = t->load_factor[i];
        a->aoa[i] = t->alpha_e_rad[i];
    }
    *fr = (figures_run){.label = label,
                        .count = n,
                        .time_s = a->t,
                        .height_m = a->h,
                        .u_mps = a->u,
                        .w_mps = a->w,
                        .pitch_rad = a->pitch,
                        .rotor_speed_rad_s = a->om,
                        .collective_rad = a->col,
                        .cyclic_rad = a->cyc,
                        .load_factor = a->n,
                        .blade_aoa_rad = a->aoa,
                        .touchdown_s = NAN};
    return 0;
}

static void run_arrays_free(run_arrays *a)
{
    free(a->h), free(a->u), free(a->w), free(a->pitch), free(a->om), free(a->col), free(a->cyc);
    free(a->n), free(a->aoa), free(a->t);
    memset(a, 0, sizeof *a);
}

static int optimal_figures(const cli *c, const scenario *sc, const opt_run *runs, int n_runs,
                           char *msg, size_t n)
{
    run_arrays arr[2] = {{0}};
    figures_run fr[2];
    int rc = 0;
    for (int i = 0; i < n_runs && rc == 0; i++)
        if (run_arrays_fill(&arr[i], &runs[i], &fr[i], runs[i].label)) rc = -1;
    plot_error pe = {0};
    const heli_params *p = &sc->heli;
    const char *path;
    if (rc == 0 && (path = cli_str(c, "plot", NULL))) {
        figures_time_def d = figures_time_def_default();
        d.page.title = n_runs > 1 ? "Optimal and non-optimal landing (the paper's Fig. 11)"
                                  : "Optimal landing after the power failure";
        d.runs = fr;
        d.run_count = (size_t)n_runs;
        d.nominal_rotor_speed_rad_s = p->rotor_speed_rad_s;
        d.pilot_delay_s = sc->pilot_delay_s;
        d.touchdown_u_limit_mps = p->touchdown_u_max_mps;
        d.touchdown_w_limit_mps = p->touchdown_w_max_mps;
        d.load_factor_max = p->load_factor_max;
        d.blade_aoa_max_rad = p->blade_aoa_max_rad;
        d.collective_min_rad = p->collective_min_rad;
        d.collective_max_rad = p->collective_max_rad;
        if (figures_time_write(&d, path, &pe) != PLOT_OK) rc = -1;
    }
    if (rc == 0 && (path = cli_str(c, "locus", NULL))) {
        figures_vrs_locus loci[2];
        for (int i = 0; i < n_runs; i++) {
            const trajectory *t = &runs[i].so.landing.traj;
            loci[i] = (figures_vrs_locus){.label = runs[i].label,
                                          .count = (size_t)t->n,
                                          .time_s = t->t_s,
                                          .descent_ratio = t->nu_hat,
                                          .alpha_rad = t->alpha_r_rad};
        }
        figures_vrs_def d = figures_vrs_def_default();
        d.page.title = "Rotor angle of attack against descent ratio (the paper's Fig. 13)";
        d.loci = loci;
        d.locus_count = (size_t)n_runs;
        if (figures_vrs_write(&d, path, &pe) != PLOT_OK) rc = -1;
    }
    if (rc == 0 && (path = cli_str(c, "path", NULL))) {
        figures_path paths[2];
        for (int i = 0; i < n_runs; i++)
            paths[i] = (figures_path){.label = runs[i].label,
                                      .count = fr[i].count,
                                      .height_m = arr[i].h,
                                      .u_mps = arr[i].u,
                                      .w_mps = arr[i].w};
        figures_path_def d = figures_path_def_default();
        d.page.title = "The landing path in (h, u, w) (the paper's Fig. 9)";
        d.paths = paths;
        d.path_count = (size_t)n_runs;
        d.touchdown_u_limit_mps = p->touchdown_u_max_mps;
        d.touchdown_w_limit_mps = p->touchdown_w_max_mps;
        if (figures_path_write(&d, path, &pe) != PLOT_OK) rc = -1;
    }
    if (rc) snprintf(msg, n, "%s", pe.message[0] ? pe.message : "out of memory");
    for (int i = 0; i < n_runs; i++) run_arrays_free(&arr[i]);
    return rc;
}

/* What the options ask for. */
typedef struct optimal_args {
    scenario *sc; /* owned */
    scenario_optimal_def def;
    int nonoptimal; /* -1: none; 0: the flight-test pilot's collective */
    const char *out, *csv;
} optimal_args;

/* The options and the scenario, every file checked before the solve. Returns 0, or 2 after
 * printing why (a->sc NULL then). */
static int optimal_read_args(cli *c, optimal_args *a)
{
    static const char *const nonopt[] = {"flight-test", NULL};
    int aero, dyn, method;
    long long intervals;
    a->sc = NULL;
    a->nonoptimal = -1;
    if (cli_choice(c, "aero", model_aero_names(), 0, &aero) ||
        cli_choice(c, "model", model_dyn_names(), 0, &dyn) ||
        cli_choice(c, "method", ocp_method_names(), OCP_TRAPEZOIDAL, &method) ||
        cli_whole(c, "intervals", 10, 400, "intervals", 100, &intervals) ||
        (cli_has(c, "nonoptimal") && cli_choice(c, "nonoptimal", nonopt, 0, &a->nonoptimal)) ||
        !(a->out = cli_required(c, "output", "the solution file is required (-o FILE.json)"))) {
        cli_print_error(c);
        return 2;
    }
    if (app_load_scenario("optimal", c->pos[0], &a->sc)) return 2;
    file_error ferr;
    if (app_pilot_check_failure(NULL, a->sc, &ferr)) { /* the landing starts from the failure */
        cli_report("optimal", &ferr);
        goto bad;
    }
    a->csv = cli_str(c, "csv", NULL);
    const char *plot = cli_str(c, "plot", NULL), *locus = cli_str(c, "locus", NULL),
               *path = cli_str(c, "path", NULL);
    cli_files files = {0};
    if (cli_files_scenario(c, &files, a->sc) ||
        cli_files_output(c, &files, "--output", a->out, NULL) ||
        (a->csv && cli_files_output(c, &files, "--csv", a->csv, NULL)) ||
        (plot && cli_files_output(c, &files, "--plot", plot, cli_image_exts)) ||
        (locus && cli_files_output(c, &files, "--locus", locus, cli_image_exts)) ||
        (path && cli_files_output(c, &files, "--path", path, cli_image_exts))) {
        cli_print_error(c);
        goto bad;
    }
    scenario_optimal_def *d = &a->def;
    scenario_optimal_def_default(d);
    d->aero = (model_aero)aero;
    d->dyn = (model_dyn)dyn;
    d->intervals = (int)intervals;
    d->method = (ocp_method)method;
    d->wheel_clearance = !cli_has(c, "no-wheel-clearance");
    d->rate_limits = !cli_has(c, "no-rate-limits");
    return 0;
bad:
    free(a->sc);
    a->sc = NULL;
    return 2;
}

/* The optimal landing and, with --nonoptimal, the flight-test collective's, each flown again
 * (verify_landing). Returns how many runs were made (1 or 2), or -1 after printing why none
 * can be used. */
static int optimal_solve_runs(const optimal_args *a, opt_run runs[2])
{
    const scenario *sc = a->sc;
    const scenario_optimal_def *d = &a->def;
    if (world_system_init()) {
        fprintf(stderr, "autorot optimal: cannot initialise ODE\n");
        return -1;
    }
    fprintf(stderr, "autorot optimal: solving the optimal landing (%d intervals)...\n",
            d->intervals);
    runs[0].label = "optimal";
    runs[0].status =
        scenario_optimal_solve(sc, d, &runs[0].so, runs[0].message, sizeof runs[0].message);
    if (runs[0].so.fallback[0]) fprintf(stderr, "autorot optimal: %s\n", runs[0].so.fallback);
    int n_runs = 1;
    if (a->nonoptimal == 0) {
        n_runs = 2;
        runs[1].label = "flight-test collective, cyclic optimised";
        char msg[512];
        scenario_optimal_def *dn = malloc(sizeof *dn);
        if (!dn || (*dn = *d, optimal_flight_test_collective(sc, dn, msg, sizeof msg))) {
            fprintf(stderr, "autorot optimal: %s\n", dn ? msg : "out of memory");
            free(dn);
            world_system_close();
            return -1;
        }
        fprintf(stderr, "autorot optimal: solving with the flight-test pilot's collective...\n");
        runs[1].status =
            scenario_optimal_solve(sc, dn, &runs[1].so, runs[1].message, sizeof runs[1].message);
        free(dn);
    }
    for (int i = 0; i < n_runs; i++) {
        opt_run *r = &runs[i];
        const bool ok = r->status == OCP_SUCCESS || r->status == OCP_ACCEPTABLE;
        if (!ok) fprintf(stderr, "autorot optimal: %s: %s\n", r->label, r->message);
        if (ok && r->so.landing.traj.n > 1) {
            model m;
            const model_opts mo = {.aero = d->aero, .dyn = d->dyn};
            model_init(&m, &sc->heli, sc->air_density_kg_m3, &mo);
            r->verified = verify_landing(&m, &r->so.landing.trim, r->so.height_at_failure_m,
                                         &r->so.landing.traj, sc->heli.touchdown_u_max_mps,
                                         sc->heli.touchdown_w_max_mps, &r->vr) == 0;
        }
    }
    world_system_close();
    return n_runs;
}

/* The solution file, the CSV and the figures, then the one-line result. Returns the exit
 * status: 0 for a usable solution written, 1 otherwise. */
static int optimal_write(const cli *c, const optimal_args *a, const opt_run *runs, int n_runs)
{
    const scenario_optimal_def *d = &a->def;
    json_t *j = optimal_run_json(&runs[0], a->sc);
    json_object_set_new(j, "scenario", json_string(a->sc->path));
    json_object_set_new(j, "problem", json_string("least touchdown ellipse (Eqs. 19-21)"));
    json_object_set_new(j, "model", json_string(model_dyn_name(d->dyn)));
    json_object_set_new(j, "aero", json_string(model_aero_name(d->aero)));
    json_object_set_new(j, "intervals", json_integer(d->intervals));
    json_object_set_new(j, "method", json_string(ocp_method_name(d->method)));
    json_object_set_new(j, "wheel_clearance", json_boolean(d->wheel_clearance));
    json_object_set_new(j, "rate_limits", json_boolean(runs[0].so.rate_limited));
    if (runs[0].so.fallback[0])
        json_object_set_new(j, "rate_limits_fallback", json_string(runs[0].so.fallback));
    if (n_runs > 1) json_object_set_new(j, "nonoptimal", optimal_run_json(&runs[1], a->sc));
    char msg[512];
    const int wrc = output_json_file(j, a->out, msg, sizeof msg);
    json_decref(j);
    if (wrc || (a->csv && optimal_csv(&runs[0], a->csv, msg, sizeof msg)) ||
        optimal_figures(c, a->sc, runs, n_runs, msg, sizeof msg)) {
        fprintf(stderr, "autorot optimal: %s\n", msg);
        return 1;
    }
    /* One result line for each landing computed, named by what it is. */
    for (int i = 0; i < n_runs; i++) {
        const ocp_result *o = &runs[i].so.landing.ocp;
        fprintf(stderr,
                "autorot optimal: %s: %s, E = %.3f (touchdown %.1f kt, %.1f ft/s, %.1f s after "
                "the failure), %d iterations, %.2f s\n",
                runs[i].label, ocp_status_name(runs[i].status), o->objective,
                units_kt(o->touchdown_u_mps), o->touchdown_w_mps / UNITS_MPS_PER_FPS,
                o->touchdown_time_s, o->iterations, o->solve_time_s);
    }
    return (runs[0].status == OCP_SUCCESS || runs[0].status == OCP_ACCEPTABLE) ? 0 : 1;
}

const cli_command cmd_optimal_cli = {
    .name = "optimal",
    .opts = optimal_opts,
    .n_opts = (int)(sizeof optimal_opts / sizeof optimal_opts[0]),
    .min_pos = 1,
    .max_pos = 1,
    .pos_names = "scenario file or name",
    .usage = "SCENARIO -o FILE.json [--csv FILE.csv] [options]",
    .what = "The optimal landing from the scenario's power failure (least touchdown\n"
            "ellipse, Eqs. 19-21), by direct collocation and IPOPT, flown again open\n"
            "loop through an RK4 integration and the ODE world.\n"
            "SCENARIO is a file or a name (autorot scenarios lists them).\n"
            "example: autorot optimal default -o out/optimal.json --plot out/optimal.png",
    .summary = "the optimal landing from a scenario's failure, verified by re-flight",
    .complete = "@scenario",
};

int cmd_optimal(int argc, char **argv)
{
    cli c;
    int status;
    if (cli_start(&c, &cmd_optimal_cli, argc, argv, &status)) return status;
    optimal_args *a = calloc(1, sizeof *a);
    opt_run *runs = calloc(2, sizeof *runs);
    int rc = 1;
    if (!a || !runs) {
        fprintf(stderr, "autorot optimal: out of memory\n");
    } else if ((rc = optimal_read_args(&c, a)) == 0) {
        const int n_runs = optimal_solve_runs(a, runs);
        rc = n_runs < 0 ? 1 : optimal_write(&c, a, runs, n_runs);
    }
    if (runs)
        for (int i = 0; i < 2; i++) scenario_optimal_free(&runs[i].so);
    free(runs);
    if (a) free(a->sc);
    free(a);
    return rc;
}
