/* cmd_hv.c: `autorot hv HELI -o FILE.json [--plot FILE]`: the height-velocity diagram from the
 * optimal landing (MODEL.md 15.4-15.6): the high- and low-hover points, the knee and the
 * low-speed boundary; on request the four model combinations of the paper's Fig. 7 or the
 * flight-path-angle family of its Fig. 8 on one plot. Progress on stderr. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/commands.h"
#include "app/cli/output.h"
#include "render/plot/figures.h"
#include "sim/files/heli_file.h"
#include "sim/model/atmos.h"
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
    {"intervals", true, "collocation intervals per landing, 10 to 200 (default 30)"},
    {"method", true, "collocation: hermite-simpson (default) or trapezoidal"},
    {"points", true, "boundary heights between the hover points, 12 to 40 (default 12)"},
    {"processes", true, "worker processes, 1 or 2 (default 2)"},
    {"wheel-clearance", false, "keep every wheel off the ground until the touchdown"},
    {"rate-limits", false, "the helicopter's control rate limits (not in the paper)"},
    {"compare-models", false, "also the other three model combinations (Fig. 7)"},
    {"family", false, "also flight-path angles -5 and +5 deg (Fig. 8)"},
};

typedef struct hv_case {
    char label[64];
    model_dyn dyn;
    model_aero aero;
    double gamma_rad;
    hv_result *res;
    int rc;
} hv_case;

typedef struct hv_progress_ctx {
    const char *label;
    int verbose;
} hv_progress_ctx;

static void hv_progress_print(void *ctx, const char *stage, int done, int total)
{
    const hv_progress_ctx *p = ctx;
    if (p->verbose) fprintf(stderr, "autorot hv: %s: %s %d/%d\n", p->label, stage, done, total);
}

static json_t *hv_solves_json(const hv_result *r)
{
    json_t *a = json_array();
    for (int i = 0; i < r->n_solves; i++) {
        const hv_solve *s = &r->solves[i];
        json_t *o = json_object();
        json_object_set_new(o, "height_ft", output_real(units_ft(s->height_m)));
        json_object_set_new(o, "speed_kt", output_real(units_kt(s->speed_mps)));
        json_object_set_new(o, "ellipse", output_real(s->ellipse));
        json_object_set_new(o, "status", json_string(ocp_status_name(s->status)));
        json_object_set_new(o, "iterations", json_integer(s->iterations));
        json_object_set_new(o, "solve_time_s", output_real(s->solve_time_s));
        json_object_set_new(o, "warm", json_boolean(s->warm));
        json_array_append_new(a, o);
    }
    return a;
}

/* The solves spent closest to a point (its record). */
static json_t *hv_point_record(const hv_result *r, double h, double u)
{
    int best = -1;
    double bd = 1e30;
    for (int i = 0; i < r->n_solves; i++) {
        const double d = fabs(r->solves[i].height_m - h) / fmax(h, 1.0) +
                         fabs(r->solves[i].speed_mps - u) / 10.0;
        if (d < bd) {
            bd = d;
            best = i;
        }
    }
    json_t *o = json_object();
    if (best >= 0) {
        const hv_solve *s = &r->solves[best];
        json_object_set_new(o, "status", json_string(ocp_status_name(s->status)));
        json_object_set_new(o, "ellipse", output_real(s->ellipse));
        json_object_set_new(o, "iterations", json_integer(s->iterations));
        json_object_set_new(o, "solve_time_s", output_real(s->solve_time_s));
    }
    return o;
}

static json_t *hv_case_json(const hv_case *k)
{
    const hv_result *r = k->res;
    json_t *o = json_object();
    json_object_set_new(o, "label", json_string(k->label));
    json_object_set_new(o, "model", json_string(model_dyn_name(k->dyn)));
    json_object_set_new(o, "aero", json_string(model_aero_name(k->aero)));
    json_object_set_new(o, "flight_path_deg", output_real(units_deg(k->gamma_rad)));
    json_object_set_new(o, "ok", json_boolean(r->ok));
    json_object_set_new(o, "message", json_string(r->message));
    json_t *hh = json_object();
    json_object_set_new(hh, "height_ft",
                        r->ok ? output_real(units_ft(r->high_hover_m)) : json_null());
    json_object_set_new(hh, "solver", hv_point_record(r, r->high_hover_m, 0.0));
    json_object_set_new(o, "high_hover", hh);
    json_t *lh = json_object();
    json_object_set_new(lh, "height_ft",
                        r->ok ? output_real(units_ft(r->low_hover_m)) : json_null());
    json_object_set_new(lh, "solver", hv_point_record(r, r->low_hover_m, 0.0));
    json_object_set_new(o, "low_hover", lh);
    json_t *kn = json_object();
    json_object_set_new(kn, "height_ft",
                        r->ok ? output_real(units_ft(r->knee_height_m)) : json_null());
    json_object_set_new(kn, "speed_kt",
                        r->ok ? output_real(units_kt(r->knee_speed_mps)) : json_null());
    json_object_set_new(kn, "solver", hv_point_record(r, r->knee_height_m, r->knee_speed_mps));
    json_object_set_new(o, "knee", kn);
    json_t *b = json_array();
    for (int i = 0; i < r->n_points; i++) {
        const hv_point *p = &r->points[i];
        json_t *pt = json_object();
        json_object_set_new(pt, "speed_kt", output_real(units_kt(p->speed_mps)));
        json_object_set_new(pt, "height_ft", output_real(units_ft(p->height_m)));
        json_object_set_new(pt, "branch", json_string(hv_branch_name(p->branch)));
        json_object_set_new(pt, "solves", json_integer(p->solves));
        json_object_set_new(pt, "solver", hv_point_record(r, p->height_m, p->speed_mps));
        json_array_append_new(b, pt);
    }
    json_object_set_new(o, "boundary", b);
    json_object_set_new(o, "heights_unsafe_to_speed_max", json_integer(r->unsafe_to_speed_max));
    json_object_set_new(o, "solves", hv_solves_json(r));
    json_object_set_new(o, "failed_solves", json_integer(r->failed_solves));
    json_object_set_new(o, "wall_time_s", output_real(r->wall_time_s));
    return o;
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

int cmd_hv(int argc, char **argv)
{
    cli c;
    if (cli_parse(&c, "hv", hv_opts, (int)(sizeof hv_opts / sizeof hv_opts[0]), argc, argv, 1, 1,
                  "helicopter file")) {
        cli_print_error(&c);
        return 2;
    }
    if (c.help) {
        cli_print_help(
            &c, "HELI.json -o FILE.json [--plot FILE.png] [options]",
            "The height-velocity diagram: the smallest safe hover height above the\n"
            "unsafe region (high hover), the largest below it (low hover), the knee and\n"
            "the boundary between, from the optimal landing (MODEL.md 15).\n"
            "example: autorot hv scenarios/helicopters/s58.json -o out/hv.json "
            "--plot out/hv.png");
        return 0;
    }
    heli_params heli;
    file_error ferr;
    if (heli_file_load(c.pos[0], &heli, &ferr)) {
        cli_report("hv", &ferr);
        return 2;
    }
    static const char *const methods[] = {"hermite-simpson", "trapezoidal", NULL}; /* ocp_method */
    int aero, dyn, method;
    double gamma_deg, gw, da_ft, intervals, points, procs;
    if (cli_choice(&c, "aero", model_aero_names(), 0, &aero) ||
        cli_choice(&c, "model", model_dyn_names(), 0, &dyn) ||
        cli_choice(&c, "method", methods, OCP_HERMITE_SIMPSON, &method) ||
        cli_number(&c, "flight-path-deg", -10, 10, "deg", 0, &gamma_deg) ||
        cli_number(&c, "gross-weight-kg", 0.5 * heli.mass_kg, 1.3 * heli.mass_kg, "kg",
                   heli.mass_kg, &gw) ||
        cli_number(&c, "density-altitude-ft", -1000, 10000, "ft", 0, &da_ft) ||
        cli_number(&c, "intervals", 10, 200, "intervals", 30, &intervals) ||
        cli_number(&c, "points", 12, 40, "heights", 12, &points) ||
        cli_number(&c, "processes", 1, 2, "processes", 2, &procs)) {
        cli_print_error(&c);
        return 2;
    }
    const ocp_method colloc = (ocp_method)method;
    const char *out = cli_str(&c, "output", NULL);
    if (!out) {
        file_error_set(&c.err, "command line", 0, "--output", NULL, "a file name",
                       "the diagram file is required (-o FILE.json)");
        cli_print_error(&c);
        return 2;
    }
    const char *plot = cli_str(&c, "plot", NULL);
    cli_files files = {0};
    const int frc = cli_files_input(&c, &files, "the helicopter file", c.pos[0]) ||
                    cli_files_output(&c, &files, "--output", out, NULL) ||
                    (plot && cli_files_output(&c, &files, "--plot", plot, cli_image_exts));
    if (frc) {
        cli_print_error(&c);
        return 2;
    }
    const bool compare = cli_has(&c, "compare-models"), family = cli_has(&c, "family");
    if (compare && family) {
        file_error_set(&c.err, "command line", 0, "--family", NULL,
                       "one of --compare-models, --family",
                       "--compare-models and --family are separate figures: choose one");
        cli_print_error(&c);
        return 2;
    }
    heli.mass_kg = gw;
    const double rho = atmos_density_kg_m3(da_ft * UNITS_M_PER_FT);

    hv_case cases[4];
    int n = 0;
    const double g0 = units_rad(gamma_deg);
    cases[n++] = (hv_case){.dyn = (model_dyn)dyn, .aero = (model_aero)aero, .gamma_rad = g0};
    if (compare)
        for (int dd = 0; dd < 2; dd++)
            for (int aa = 0; aa < 2; aa++)
                if (!(dd == dyn && aa == aero))
                    cases[n++] =
                        (hv_case){.dyn = (model_dyn)dd, .aero = (model_aero)aa, .gamma_rad = g0};
    if (family) {
        cases[n++] =
            (hv_case){.dyn = (model_dyn)dyn, .aero = (model_aero)aero, .gamma_rad = units_rad(-5)};
        cases[n++] =
            (hv_case){.dyn = (model_dyn)dyn, .aero = (model_aero)aero, .gamma_rad = units_rad(5)};
    }
    int rc = 0;
    const int verbose = 1;
    for (int i = 0; i < n; i++) {
        hv_case *k = &cases[i];
        if (family || !compare)
            snprintf(k->label, sizeof k->label, "%s%s, gamma = %+.0f deg",
                     k->dyn == MODEL_DYN_RIGID ? "RB-" : "PM-",
                     k->aero == MODEL_AERO_MODIFIED ? "MOD" : "SIM", units_deg(k->gamma_rad));
        else
            snprintf(k->label, sizeof k->label, "%s%s", k->dyn == MODEL_DYN_RIGID ? "RB-" : "PM-",
                     k->aero == MODEL_AERO_MODIFIED ? "MOD" : "SIM");
        k->res = calloc(1, sizeof *k->res);
        if (!k->res) {
            fprintf(stderr, "autorot hv: out of memory\n");
            rc = 1;
            break;
        }
        hv_def *d = calloc(1, sizeof *d);
        if (!d) {
            rc = 1;
            break;
        }
        hv_def_default(d);
        model_opts mo = {.dyn = k->dyn, .aero = k->aero};
        model_init(&d->landing.ocp.model, &heli, rho, &mo);
        d->landing.ocp.u_limit_mps = heli.touchdown_u_max_mps;
        d->landing.ocp.w_limit_mps = heli.touchdown_w_max_mps;
        d->landing.ocp.intervals = (int)intervals;
        d->landing.ocp.method = colloc;
        d->landing.ocp.wheel_clearance = cli_has(&c, "wheel-clearance");
        ocp_def_rate_limits(&d->landing.ocp, cli_has(&c, "rate-limits") ? &heli : NULL);
        d->landing.flight_path_rad = k->gamma_rad;
        d->boundary_points = (int)points;
        d->processes = (int)procs;
        hv_progress_ctx pc = {.label = k->label, .verbose = verbose};
        d->progress = hv_progress_print;
        d->progress_ctx = &pc;
        fprintf(stderr, "autorot hv: %s ...\n", k->label);
        k->rc = hv_compute(d, k->res);
        free(d);
        const hv_result *r = k->res;
        if (r->ok)
            fprintf(
                stderr,
                "autorot hv: %s: low hover %.0f ft, high hover %.0f ft, knee %.1f kt at %.0f ft "
                "(%d solves, %.1f s)\n",
                k->label, units_ft(r->low_hover_m), units_ft(r->high_hover_m),
                units_kt(r->knee_speed_mps), units_ft(r->knee_height_m), r->n_solves,
                r->wall_time_s);
        else
            fprintf(stderr, "autorot hv: %s: %s\n", k->label, r->message);
        if (i == 0 && k->rc) rc = 1;
    }
    if (rc == 0) {
        const hv_case *k0 = &cases[0];
        json_t *j = hv_case_json(k0);
        json_object_set_new(j, "helicopter", json_string(heli.name));
        json_object_set_new(j, "gross_weight_kg", output_real(gw));
        json_object_set_new(j, "density_altitude_ft", output_real(da_ft));
        json_object_set_new(j, "intervals", json_integer((int)intervals));
        json_object_set_new(j, "method", json_string(ocp_method_name(colloc)));
        json_object_set_new(j, "wheel_clearance", json_boolean(cli_has(&c, "wheel-clearance")));
        json_object_set_new(j, "rate_limits", json_boolean(cli_has(&c, "rate-limits")));
        if (n > 1) {
            json_t *a = json_array();
            for (int i = 1; i < n; i++) json_array_append_new(a, hv_case_json(&cases[i]));
            json_object_set_new(j, "curves", a);
        }
        double wall = 0.0;
        for (int i = 0; i < n; i++) wall += cases[i].res->wall_time_s;
        json_object_set_new(j, "total_wall_time_s", output_real(wall));
        char msg[512];
        if (output_json_file(j, out, msg, sizeof msg)) {
            fprintf(stderr, "autorot hv: %s\n", msg);
            rc = 1;
        }
        json_decref(j);
        if (rc == 0 && plot) {
            const char *title = compare  ? "Effect of the dynamic and aerodynamic models (Fig. 7)"
                                : family ? "Effect of the flight-path angle at the failure (Fig. 8)"
                                         : "Height-velocity diagram of the S-58 (RB-MOD)";
            if (hv_plot(plot, cases, n, title, msg, sizeof msg)) {
                fprintf(stderr, "autorot hv: %s\n", msg);
                rc = 1;
            }
        }
    }
    for (int i = 0; i < n; i++) free(cases[i].res);
    return rc;
}
