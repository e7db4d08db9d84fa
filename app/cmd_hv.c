/* cmd_hv.c: `autorot hv HELI -o FILE.json [--plot FILE]`: the height-velocity diagram from the
 * optimal landing (docs/model.md 15.4-15.6): the high- and low-hover points, the knee and the
 * low-speed boundary; on request the four model combinations of the paper's Fig. 7 or the
 * flight-path-angle family of its Fig. 8 on one plot. Progress on stderr. */
#define _POSIX_C_SOURCE 200809L /* dprintf */
#include <stdio.h>
#include <stdlib.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/cli/cli_find.h"
#include "app/commands.h"
#include "app/cli/output.h"
#include "app/run/run_io.h"
#include "app/sweep/hv_condition.h"
#include "render/plot/figures.h"
#include "sim/files/heli_file.h"
#include "sim/model/units.h"
#include "sim/optimal/hv.h"

static const cli_opt hv_opts[] = {
    {"output", true, "write the diagram JSON to FILE (also -o; required)"},
    {"plot", true, "draw the diagram to FILE.png or FILE.svg"},
    {"flight-path-deg", true,
     "flight-path angle at the failure, climb +, -10 to 10 deg (default 0)"},
    {"model", true, "dynamics: rigid (default) or point-mass"},
    {"aero", true, "modified (default) or simple"},
    {"gross-weight-kg", true, "gross weight (default: the helicopter file's)"},
    {"density-altitude-ft", true, "density altitude, -1000 to 10000 ft (default 0)"},
    {"pilot-delay-s", true, "controls held after the failure, 0 to 5 s (default 0.5)"},
    {"intervals", true, "collocation intervals per landing, 10 to 200 (default 30)"},
    {"method", true, "collocation: hermite-simpson (default) or trapezoidal"},
    {"points", true, "boundary heights between the hover points, 12 to 40 (default 12)"},
    {"processes", true, "worker processes, 1 or 2 (default 2)"},
    {"wheel-clearance", false, "keep every wheel off the ground until the touchdown"},
    {"rate-limits", false, "the helicopter's control rate limits (not in the paper)"},
    {"compare-models", false, "also the other three model combinations (Fig. 7)"},
    {"family", false, "also flight-path angles -5 and +5 deg (Fig. 8)"},
    {"scenario", true,
     "the helicopter, gross weight, density altitude and touchdown limits of a scenario (a "
     "file or a name) instead of HELI"},
    {"progress-fd", true,
     "also write progress as lines 'DONE TOTAL STAGE' to file descriptor N, 3 to 1023 (for "
     "programs that run autorot hv, as the H-V cache does)"},
};

typedef struct hv_case {
    char label[64];
    hv_condition_def cond; /* the options' condition with this curve's model and angle */
    hv_result *res;
    int rc;
} hv_case;

typedef struct hv_progress_ctx {
    const char *label;
    int verbose;
    int fd; /* --progress-fd, or -1 */
} hv_progress_ctx;

static void hv_progress_print(void *ctx, const char *stage, int done, int total)
{
    const hv_progress_ctx *p = ctx;
    if (p->verbose) fprintf(stderr, "autorot hv: %s: %s %d/%d\n", p->label, stage, done, total);
    if (p->fd >= 0 && dprintf(p->fd, "%d %d %s\n", done, total, stage) < 0) {
        /* The reader went away: the progress is only for it. */
    }
}

static int hv_plot(const char *path, const hv_case *cases, int n, const char *title, char *msg,
                   size_t msg_size)
{
    figures_hv_curve curves[8];
    double sp[8][HV_MAX_POINTS], ht[8][HV_MAX_POINTS];
    size_t nc = 0;
    for (int i = 0; i < n && nc < 8; i++) {
        const hv_result *r = cases[i].res;
        if (!r->ok || r->n_points < 2) continue;
        for (int k = 0; k < r->n_points; k++) {
            sp[nc][k] = units_kt(r->points[k].speed_mps);
            ht[nc][k] = units_ft(r->points[k].height_m);
        }
        curves[nc] = (figures_hv_curve){.label = cases[i].label,
                                        .speed_kt = sp[nc],
                                        .height_ft = ht[nc],
                                        .count = (size_t)r->n_points,
                                        .low_hover_ft = units_ft(r->low_hover_m),
                                        .high_hover_ft = units_ft(r->high_hover_m),
                                        .knee_speed_kt = units_kt(r->knee_speed_mps),
                                        .knee_height_ft = units_ft(r->knee_height_m)};
        nc++;
    }
    if (nc == 0) {
        snprintf(msg, msg_size, "no diagram to plot");
        return -1;
    }
    figures_hv_def d = figures_hv_def_default();
    d.page.title = title;
    d.curves = curves;
    d.curve_count = nc;
    plot_error pe = {0};
    if (figures_hv_write(&d, path, &pe) != PLOT_OK) {
        snprintf(msg, msg_size, "%s", pe.message);
        return -1;
    }
    return 0;
}

/* What the options ask for. */
typedef struct hv_args {
    char heli_path[CLI_FIND_PATH_MAX]; /* the helicopter file found, or --scenario's file */
    bool from_scenario;                /* --scenario: heli_path is the scenario */
    hv_condition_def cond; /* the helicopter at the gross weight, and every option's value */
    int progress_fd;
    const char *out, *plot;
    bool compare, family;
} hv_args;

/* The helicopter file and the options, every file checked before any solve. Returns 0, or 2
 * after printing why. */
static int hv_read_args(cli *c, hv_args *a)
{
    file_error ferr;
    const char *scen = cli_str(c, "scenario", NULL);
    if ((scen != NULL) == (c->n_pos == 1)) {
        file_error_set(&c->err, "command line", 0, scen ? "--scenario" : "argument",
                       scen ? scen : NULL, "HELI.json or --scenario SCENARIO, not both",
                       scen ? "a helicopter file and --scenario: choose one"
                            : "missing helicopter file (or --scenario)");
        goto bad;
    }
    if (scen && (cli_has(c, "gross-weight-kg") || cli_has(c, "density-altitude-ft"))) {
        file_error_set(&c->err, "command line", 0,
                       cli_has(c, "gross-weight-kg") ? "--gross-weight-kg"
                                                     : "--density-altitude-ft",
                       NULL, "no --gross-weight-kg or --density-altitude-ft with --scenario",
                       "the scenario sets the gross weight and the density altitude");
        goto bad;
    }
    heli_params heli;
    double scen_da_m = 0.0;
    if (scen) {
        scenario *sc;
        if (app_load_scenario("hv", scen, &sc)) return 2;
        snprintf(a->heli_path, sizeof a->heli_path, "%s", sc->path);
        a->from_scenario = true;
        heli = sc->heli; /* with its touchdown limits, mass_kg the gross weight */
        scen_da_m = sc->density_altitude_m;
        free(sc);
    } else if (cli_find_file(CLI_FIND_HELICOPTER, c->pos[0], a->heli_path, sizeof a->heli_path,
                             &ferr) ||
               heli_file_load(a->heli_path, &heli, &ferr)) {
        cli_report("hv", &ferr);
        return 2;
    }
    hv_condition_def *k = &a->cond;
    hv_condition_def_default(k, &heli);
    int method, aero, dyn;
    long long intervals, points, procs, pfd;
    double gamma_deg, weight_kg, altitude_ft;
    if (cli_choice(c, "aero", model_aero_names(), 0, &aero) ||
        cli_choice(c, "model", model_dyn_names(), 0, &dyn) ||
        cli_choice(c, "method", ocp_method_names(), OCP_HERMITE_SIMPSON, &method) ||
        cli_number(c, "flight-path-deg", -10, 10, "deg", 0, &gamma_deg) ||
        cli_number(c, "gross-weight-kg", 0.5 * heli.mass_kg, 1.3 * heli.mass_kg, "kg", heli.mass_kg,
                   &weight_kg) ||
        cli_number(c, "density-altitude-ft", -1000, 10000, "ft", 0, &altitude_ft) ||
        cli_number(c, "pilot-delay-s", 0, 5, "s", k->pilot_delay_s, &k->pilot_delay_s) ||
        cli_whole(c, "intervals", 10, 200, "intervals", 30, &intervals) ||
        cli_whole(c, "points", 12, 40, "heights", 12, &points) ||
        cli_whole(c, "processes", 1, 2, "processes", 2, &procs) ||
        cli_whole(c, "progress-fd", 3, 1023, "", -1, &pfd) ||
        !(a->out = cli_required(c, "output", "the diagram file is required (-o FILE.json)")))
        goto bad;
    k->aero = (model_aero)aero;
    k->dyn = (model_dyn)dyn;
    k->method = (ocp_method)method;
    k->flight_path_rad = units_rad(gamma_deg);
    k->heli.mass_kg = weight_kg;
    k->density_altitude_m = scen ? scen_da_m : altitude_ft * UNITS_M_PER_FT;
    k->intervals = (int)intervals, k->points = (int)points, k->processes = (int)procs;
    k->wheel_clearance = cli_has(c, "wheel-clearance");
    k->rate_limits = cli_has(c, "rate-limits");
    a->progress_fd = (int)pfd;
    a->plot = cli_str(c, "plot", NULL);
    a->compare = cli_has(c, "compare-models"), a->family = cli_has(c, "family");
    cli_files files = {0};
    if (cli_files_input(c, &files, scen ? "--scenario" : "the helicopter file", a->heli_path) ||
        cli_files_output(c, &files, "--output", a->out, NULL) ||
        (a->plot && cli_files_output(c, &files, "--plot", a->plot, cli_image_exts)))
        goto bad;
    if (a->compare && a->family) {
        file_error_set(&c->err, "command line", 0, "--family", NULL,
                       "one of --compare-models, --family",
                       "--compare-models and --family are separate figures: choose one");
        goto bad;
    }
    return 0;
bad:
    cli_print_error(c);
    return 2;
}

/* The diagrams asked for: the options' condition first, then the other three model
 * combinations (--compare-models, Fig. 7) or flight-path angles -5 and +5 deg (--family,
 * Fig. 8). */
static int hv_cases(const hv_args *a, hv_case cases[4])
{
    int n = 0;
    const hv_condition_def *k = &a->cond;
    cases[n++] = (hv_case){.cond = *k};
    if (a->compare)
        for (int dd = 0; dd < 2; dd++)
            for (int aa = 0; aa < 2; aa++)
                if (!(dd == (int)k->dyn && aa == (int)k->aero)) {
                    cases[n] = (hv_case){.cond = *k};
                    cases[n].cond.dyn = (model_dyn)dd;
                    cases[n++].cond.aero = (model_aero)aa;
                }
    if (a->family)
        for (int s = -1; s <= 1; s += 2) {
            cases[n] = (hv_case){.cond = *k};
            cases[n++].cond.flight_path_rad = units_rad(5.0 * s);
        }
    for (int i = 0; i < n; i++)
        hv_condition_label(&cases[i].cond, a->family || !a->compare, cases[i].label,
                           sizeof cases[i].label);
    return n;
}

/* One diagram, reported on stderr. Returns 0, or 1 when it could not be computed. */
static int hv_solve_case(const hv_args *a, hv_case *k)
{
    k->res = calloc(1, sizeof *k->res);
    if (!k->res) {
        fprintf(stderr, "autorot hv: out of memory\n");
        return k->rc = 1;
    }
    hv_progress_ctx pc = {.label = k->label, .verbose = 1, .fd = a->progress_fd};
    fprintf(stderr, "autorot hv: %s ...\n", k->label);
    k->rc = hv_condition_solve(&k->cond, k->res, hv_progress_print, &pc);
    const hv_result *r = k->res;
    if (r->ok)
        fprintf(stderr,
                "autorot hv: %s: low hover %.0f ft, high hover %.0f ft, knee %.1f kt at %.0f ft "
                "(%d solves, %.1f s)\n",
                k->label, units_ft(r->low_hover_m), units_ft(r->high_hover_m),
                units_kt(r->knee_speed_mps), units_ft(r->knee_height_m), r->n_solves,
                r->wall_time_s);
    else
        fprintf(stderr, "autorot hv: %s: %s\n", k->label, r->message);
    return k->rc ? 1 : 0;
}

/* The diagram file (the first case, the others under "curves") and the plot. Returns 0 or 1. */
static int hv_write(const hv_args *a, const hv_case *cases, int n)
{
    hv_condition_def conds[4];
    const char *labels[4];
    const hv_result *results[4];
    for (int i = 0; i < n; i++) {
        conds[i] = cases[i].cond;
        labels[i] = cases[i].label;
        results[i] = cases[i].res;
    }
    json_t *j = hv_condition_file_json(
        conds, labels, results, n, a->from_scenario ? "scenario" : "helicopter_file", a->heli_path);
    char msg[512];
    const int wrc = output_json_file(j, a->out, msg, sizeof msg);
    json_decref(j);
    if (wrc) {
        fprintf(stderr, "autorot hv: %s\n", msg);
        return 1;
    }
    if (!a->plot) return 0;
    char own[HELI_NAME_MAX + 64];
    snprintf(own, sizeof own, "Height-velocity diagram: %s, RB-MOD", a->cond.heli.name);
    const char *title = a->compare  ? "Effect of the dynamic and aerodynamic models (Fig. 7)"
                        : a->family ? "Effect of the flight-path angle at the failure (Fig. 8)"
                                    : own;
    if (hv_plot(a->plot, cases, n, title, msg, sizeof msg)) {
        fprintf(stderr, "autorot hv: %s\n", msg);
        return 1;
    }
    return 0;
}

const cli_command cmd_hv_cli = {
    .name = "hv",
    .opts = hv_opts,
    .n_opts = (int)(sizeof hv_opts / sizeof hv_opts[0]),
    .min_pos = 0,
    .max_pos = 1,
    .pos_names = "helicopter file or name",
    .usage = "HELI -o FILE.json [--plot FILE.png] [options]  |  --scenario SCENARIO -o FILE.json",
    .what = "The height-velocity diagram: the smallest safe hover height above the\n"
            "unsafe region (high hover), the largest below it (low hover), the knee and\n"
            "the boundary between, from the optimal landing (docs/model.md, section 15).\n"
            "HELI is a file or a name (autorot helicopters lists them); --scenario takes\n"
            "the helicopter, weight, density altitude and touchdown limits of a scenario\n"
            "(the HUD inset's diagram: fly, replay and debrief keep it in the H-V cache).\n"
            "example: autorot hv s58 -o out/hv.json --plot out/hv.png",
    .summary = "the height-velocity diagram from the optimal landing",
    .complete = "@helicopter",
};

int cmd_hv(int argc, char **argv)
{
    cli c;
    int status;
    if (cli_start(&c, &cmd_hv_cli, argc, argv, &status)) return status;
    hv_args *a = calloc(1, sizeof *a);
    hv_case *cases = malloc(4 * sizeof *cases);
    if (!a || !cases) {
        free(a);
        free(cases);
        fprintf(stderr, "autorot hv: out of memory\n");
        return 1;
    }
    int rc = hv_read_args(&c, a);
    const int n = rc ? 0 : hv_cases(a, cases);
    for (int i = 0; i < n && rc == 0; i++)
        if (hv_solve_case(a, &cases[i]) && (i == 0 || !cases[i].res)) rc = 1;
    if (rc == 0) rc = hv_write(a, cases, n);
    for (int i = 0; i < n; i++) free(cases[i].res);
    free(cases);
    free(a);
    return rc;
}
