/* hv_condition.c: one H-V condition as `autorot hv` computes and writes it (see
 * hv_condition.h). */
#include "app/sweep/hv_condition.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/output.h"
#include "sim/model/atmos.h"
#include "sim/model/units.h"

void hv_condition_def_default(hv_condition_def *c, const heli_params *heli)
{
    memset(c, 0, sizeof *c);
    c->heli = *heli;
    landing_def ld;
    landing_def_default(&ld);
    c->density_altitude_m = 0.0;
    c->flight_path_rad = 0.0;
    c->pilot_delay_s = ld.pilot_delay_s;
    c->dyn = MODEL_DYN_RIGID;
    c->aero = MODEL_AERO_MODIFIED;
    c->method = OCP_HERMITE_SIMPSON;
    c->intervals = 30;
    c->points = 12;
    c->processes = 2;
    c->threads = ld.ocp.threads;
    c->wheel_clearance = false;
    c->rate_limits = false;
}

void hv_condition_label(const hv_condition_def *c, bool with_gamma, char *buf, size_t size)
{
    const char *dn = c->dyn == MODEL_DYN_RIGID ? "RB-" : "PM-";
    const char *an = c->aero == MODEL_AERO_MODIFIED ? "MOD" : "SIM";
    if (with_gamma)
        snprintf(buf, size, "%s%s, gamma = %+.0f deg", dn, an, units_deg(c->flight_path_rad));
    else
        snprintf(buf, size, "%s%s", dn, an);
}

int hv_condition_solve(const hv_condition_def *c, hv_result *res,
                       void (*progress)(void *ctx, const char *stage, int done, int total),
                       void *progress_ctx)
{
    hv_def *d = calloc(1, sizeof *d);
    if (!d) {
        memset(res, 0, sizeof *res);
        snprintf(res->message, sizeof res->message, "out of memory");
        return -1;
    }
    hv_def_default(d);
    const double rho = atmos_density_kg_m3(c->density_altitude_m);
    const model_opts mo = {.dyn = c->dyn, .aero = c->aero};
    model_init(&d->landing.ocp.model, &c->heli, rho, &mo);
    d->landing.ocp.u_limit_mps = c->heli.touchdown_u_max_mps;
    d->landing.ocp.w_limit_mps = c->heli.touchdown_w_max_mps;
    d->landing.ocp.intervals = c->intervals;
    d->landing.ocp.method = c->method;
    d->landing.ocp.wheel_clearance = c->wheel_clearance;
    d->landing.ocp.threads = c->threads;
    ocp_def_rate_limits(&d->landing.ocp, c->rate_limits ? &c->heli : NULL);
    d->landing.flight_path_rad = c->flight_path_rad;
    d->landing.pilot_delay_s = c->pilot_delay_s;
    d->boundary_points = c->points;
    d->processes = c->processes;
    d->progress = progress;
    d->progress_ctx = progress_ctx;
    const int rc = hv_compute(d, res);
    free(d);
    return rc;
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

/* The solve spent closest to a point (its record). */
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

json_t *hv_condition_curve_json(const hv_condition_def *c, const char *label, const hv_result *r)
{
    json_t *o = json_object();
    json_object_set_new(o, "label", json_string(label));
    json_object_set_new(o, "model", json_string(model_dyn_name(c->dyn)));
    json_object_set_new(o, "aero", json_string(model_aero_name(c->aero)));
    json_object_set_new(o, "flight_path_deg", output_real(units_deg(c->flight_path_rad)));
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

json_t *hv_condition_file_json(const hv_condition_def *conditions, const char *const *labels,
                               const hv_result *const *results, int n, const char *source_key,
                               const char *source_path)
{
    const hv_condition_def *c = &conditions[0];
    json_t *j = hv_condition_curve_json(c, labels[0], results[0]);
    json_object_set_new(j, "helicopter", json_string(c->heli.name));
    if (source_key) json_object_set_new(j, source_key, json_string(source_path));
    json_object_set_new(j, "gross_weight_kg", output_real(c->heli.mass_kg));
    json_object_set_new(j, "density_altitude_ft", output_real(units_ft(c->density_altitude_m)));
    json_object_set_new(j, "pilot_delay_s", output_real(c->pilot_delay_s));
    json_object_set_new(j, "intervals", json_integer(c->intervals));
    json_object_set_new(j, "method", json_string(ocp_method_name(c->method)));
    json_object_set_new(j, "wheel_clearance", json_boolean(c->wheel_clearance));
    json_object_set_new(j, "rate_limits", json_boolean(c->rate_limits));
    if (n > 1) {
        json_t *arr = json_array();
        for (int i = 1; i < n; i++)
            json_array_append_new(arr,
                                  hv_condition_curve_json(&conditions[i], labels[i], results[i]));
        json_object_set_new(j, "curves", arr);
    }
    double wall = 0.0;
    for (int i = 0; i < n; i++) wall += results[i]->wall_time_s;
    json_object_set_new(j, "total_wall_time_s", output_real(wall));
    return j;
}
