/* sweep_manifest.c: a sweep's conditions, hashes and directory (see sweep_manifest.h). */
#define _POSIX_C_SOURCE 200809L /* mkdir */
#include "app/sweep/sweep_manifest.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "app/cli/output.h"
#include "sim/files/atomic_file.h"
#include "sim/files/hash.h"
#include "sim/files/heli_file.h"
#include "sim/files/json_doc.h"
#include "sim/model/atmos.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"

void sweep_manifest_free(sweep_manifest *m)
{
    free(m->oge);
    free(m->c);
    m->oge = NULL;
    m->c = NULL;
    m->n = m->n_oge = 0;
}

int sweep_path(const char *dir, const char *rel, char *buf, size_t size)
{
    const int n = snprintf(buf, size, "%s/%s", dir, rel);
    return n < 0 || (size_t)n >= size ? -1 : 0;
}

static void hash_hex(uint64_t h, char out[SWEEP_HASH_LEN + 1])
{
    snprintf(out, SWEEP_HASH_LEN + 1, "%016" PRIx64, h);
}

/* The input hash: the helicopter file's hash, the condition's values and the H-V settings,
 * as text with every double in full (%.17g), so that any change of any input changes it. */
static void condition_hash(const sweep_manifest *m, sweep_condition *c)
{
    char buf[768];
    const int n = snprintf(
        buf, sizeof buf,
        "autorot-sweep condition 1\nhelicopter_fnv1a %s\ngross_weight_kg %.17g\n"
        "density_altitude_ft %.17g\nflight_path_deg %.17g\npilot_delay_s %.17g\naero %s\n"
        "model %s\nintervals %d\nmethod %s\npoints %d\nwheel_clearance %d\nrate_limits %d\n",
        m->heli_hash, c->gross_weight_kg, c->density_altitude_ft, c->flight_path_deg,
        c->pilot_delay_s, model_aero_name(c->aero), model_dyn_name(c->dyn), m->hv.intervals,
        ocp_method_name(m->hv.method), m->hv.points, m->hv.wheel_clearance, m->hv.rate_limits);
    hash_hex(hash_fnv1a(HASH_FNV1A_INIT, buf, (size_t)n), c->hash);
}

/* Does heli hover (trim at 0 kt within the engine's power) at w_kg? */
static bool hovers(const heli_params *heli, double rho, const model_opts *mo, double w_kg)
{
    heli_params h = *heli;
    h.mass_kg = w_kg;
    model m;
    model_init(&m, &h, rho, mo);
    const trim_request rq = {.speed_mps = 0.0, .flight_path_rad = 0.0};
    trim_result tr;
    return trim_solve(&m, &rq, &tr, NULL, 0) == TRIM_OK;
}

int sweep_hover_oge_weight(const heli_params *heli, double density_altitude_ft, model_aero aero,
                           model_dyn dyn, double lo_kg, double hi_kg, double *w_kg, bool *at_hi,
                           char *msg, size_t msg_size)
{
    const double rho = atmos_density_kg_m3(density_altitude_ft * UNITS_M_PER_FT);
    const model_opts mo = {.dyn = dyn, .aero = aero};
    *at_hi = false;
    if (hovers(heli, rho, &mo, hi_kg)) {
        *w_kg = hi_kg;
        *at_hi = true;
        return 0;
    }
    if (!hovers(heli, rho, &mo, lo_kg)) {
        snprintf(msg, msg_size,
                 "at %.0f ft density altitude the helicopter does not hover out of ground effect "
                 "even at %.0f kg (the model's trim at 0 kt needs more than the engine's %.0f kW)",
                 density_altitude_ft, lo_kg, heli->engine_power_max_w / 1000.0);
        return -1;
    }
    /* Hover power grows monotonically with weight: bisection on whole kilograms, so that the
     * weight found hovers and one kilogram more does not. */
    double lo = ceil(lo_kg), hi = floor(hi_kg);
    if (!hovers(heli, rho, &mo, lo)) lo = lo_kg; /* lo_kg itself hovers (checked above) */
    if (hovers(heli, rho, &mo, hi)) {
        *w_kg = hi;
        return 0;
    }
    while (hi - lo > 1.0) {
        const double mid = floor(0.5 * (lo + hi));
        if (hovers(heli, rho, &mo, mid))
            lo = mid;
        else
            hi = mid;
    }
    *w_kg = lo;
    return 0;
}

static int cmp_desc(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? 1 : x > y ? -1 : 0;
}

/* The weights of the far-27.87 rule at one altitude and model (see the header). */
static int rule_weights(const sweep_plan *p, model_aero aero, model_dyn dyn, double alt_ft,
                        sweep_oge *oge, double *w, int *nw, file_error *err)
{
    double wmax = p->weight_kg.v[0];
    for (int i = 1; i < p->weight_kg.n; i++) wmax = fmax(wmax, p->weight_kg.v[i]);
    const double hi = fmin(p->weight_max_kg, nextafter(p->gear_weight_max_kg, 0.0));
    double oge_kg;
    bool at_hi;
    char msg[400];
    if (sweep_hover_oge_weight(&p->heli, alt_ft, aero, dyn, p->weight_min_kg, hi, &oge_kg, &at_hi,
                               msg, sizeof msg)) {
        char allowed[160];
        snprintf(allowed, sizeof allowed, "weights from %.6g kg that hover out of ground effect",
                 p->weight_min_kg);
        return file_error_set(err, p->file, 0, "rule", "far-27.87", allowed,
                              "the rule far-27.87 needs a hover weight at each altitude: %s", msg);
    }
    *oge = (sweep_oge){.aero = aero,
                       .dyn = dyn,
                       .density_altitude_ft = alt_ft,
                       .hover_oge_weight_kg = oge_kg,
                       .hovers_at_limit = at_hi,
                       .top_weight_kg = fmin(wmax, oge_kg)};
    const double top = oge->top_weight_kg;
    *nw = 0;
    bool have_top = false;
    for (int i = 0; i < p->weight_kg.n; i++) {
        const double x = p->weight_kg.v[i];
        if (fabs(x - top) < 0.5) {
            have_top = true;
            w[(*nw)++] = x;
        } else if (x < top) {
            w[(*nw)++] = x;
        }
    }
    if (!have_top) w[(*nw)++] = sweep_round12(top);
    qsort(w, (size_t)*nw, sizeof *w, cmp_desc);
    return 0;
}

int sweep_manifest_from_plan(const sweep_plan *p, sweep_manifest *m, file_error *err)
{
    memset(m, 0, sizeof *m);
    snprintf(m->name, sizeof m->name, "%s", p->name);
    snprintf(m->description, sizeof m->description, "%s", p->description);
    snprintf(m->helicopter, sizeof m->helicopter, "%s", p->heli.name);
    hash_hex(hash_fnv1a(HASH_FNV1A_INIT, p->heli_text, p->heli_len), m->heli_hash);
    m->rule = p->rule;
    m->hv = p->hv;
    m->weight_kg = p->weight_kg;
    m->altitude_ft = p->altitude_ft;
    m->flight_path_deg = p->flight_path_deg;
    m->delay_s = p->delay_s;
    m->n_aero = p->n_aero;
    m->n_dyn = p->n_dyn;
    memcpy(m->aero, p->aero, sizeof m->aero);
    memcpy(m->dyn, p->dyn, sizeof m->dyn);
    /* At most one extra weight (the top) per altitude and model. */
    const long cap = sweep_plan_product(p) + (long)p->altitude_ft.n * p->n_aero * p->n_dyn *
                                                 p->flight_path_deg.n * p->delay_s.n;
    m->c = calloc((size_t)cap, sizeof *m->c);
    if (p->rule == SWEEP_RULE_FAR_27_87)
        m->oge = calloc((size_t)(p->altitude_ft.n * p->n_aero * p->n_dyn), sizeof *m->oge);
    if (!m->c || (p->rule == SWEEP_RULE_FAR_27_87 && !m->oge)) {
        sweep_manifest_free(m);
        return file_error_set(err, p->file, 0, NULL, NULL, NULL, "out of memory");
    }
    double w[SWEEP_AXIS_MAX + 1];
    for (int ia = 0; ia < p->n_aero; ia++)
        for (int id = 0; id < p->n_dyn; id++)
            for (int ig = 0; ig < p->flight_path_deg.n; ig++)
                for (int il = 0; il < p->delay_s.n; il++)
                    for (int ih = 0; ih < p->altitude_ft.n; ih++) {
                        const double alt = p->altitude_ft.v[ih];
                        int nw = 0;
                        if (p->rule == SWEEP_RULE_FAR_27_87) {
                            /* One rule entry per altitude and model, shared by the angles and
                             * delays (hover is level, and the delay comes after the failure). */
                            sweep_oge *o = &m->oge[(ia * p->n_dyn + id) * p->altitude_ft.n + ih];
                            if (ig == 0 && il == 0) {
                                if (rule_weights(p, p->aero[ia], p->dyn[id], alt, o, w, &nw, err)) {
                                    sweep_manifest_free(m);
                                    return -1;
                                }
                                m->n_oge++;
                            } else {
                                sweep_oge tmp;
                                if (rule_weights(p, p->aero[ia], p->dyn[id], alt, &tmp, w, &nw,
                                                 err)) {
                                    sweep_manifest_free(m);
                                    return -1;
                                }
                            }
                        } else {
                            nw = p->weight_kg.n;
                            memcpy(w, p->weight_kg.v, (size_t)nw * sizeof *w);
                        }
                        for (int iw = 0; iw < nw; iw++) {
                            sweep_condition *c = &m->c[m->n];
                            *c = (sweep_condition){.index = m->n,
                                                   .gross_weight_kg = w[iw],
                                                   .density_altitude_ft = alt,
                                                   .flight_path_deg = p->flight_path_deg.v[ig],
                                                   .pilot_delay_s = p->delay_s.v[il],
                                                   .aero = p->aero[ia],
                                                   .dyn = p->dyn[id]};
                            condition_hash(m, c);
                            m->n++;
                        }
                    }
    return 0;
}

int sweep_dir_prepare(const char *dir, char *msg, size_t msg_size)
{
    char path[SWEEP_PATH_MAX];
    snprintf(path, sizeof path, "%s", dir);
    /* mkdir -p: each parent in turn. */
    for (char *s = path + 1; *s; s++) {
        if (*s != '/') continue;
        *s = '\0';
        if (mkdir(path, 0777) && errno != EEXIST) {
            snprintf(msg, msg_size, "cannot create directory '%s': %s", path, strerror(errno));
            return -1;
        }
        *s = '/';
    }
    static const char *const subs[] = {"", "conditions", "figures"};
    for (size_t i = 0; i < sizeof subs / sizeof subs[0]; i++) {
        if (sweep_path(dir, subs[i], path, sizeof path)) {
            snprintf(msg, msg_size, "the directory name '%s' is too long", dir);
            return -1;
        }
        if (mkdir(path, 0777) && errno != EEXIST) {
            snprintf(msg, msg_size, "cannot create directory '%s': %s", path, strerror(errno));
            return -1;
        }
        struct stat st;
        if (stat(path, &st) || !S_ISDIR(st.st_mode)) {
            snprintf(msg, msg_size, "'%s' is not a directory", path);
            return -1;
        }
    }
    return 0;
}

static json_t *axis_json(const sweep_axis *a)
{
    json_t *arr = json_array();
    for (int i = 0; i < a->n; i++) json_array_append_new(arr, output_real(a->v[i]));
    return arr;
}

json_t *sweep_condition_json(const sweep_condition *c)
{
    json_t *o = json_object();
    sweep_condition_set(o, c);
    return o;
}

void sweep_condition_set(json_t *o, const sweep_condition *c)
{
    json_object_set_new(o, "input_hash", json_string(c->hash));
    json_object_set_new(o, "gross_weight_kg", output_real(c->gross_weight_kg));
    json_object_set_new(o, "density_altitude_ft", output_real(c->density_altitude_ft));
    json_object_set_new(o, "flight_path_deg", output_real(c->flight_path_deg));
    json_object_set_new(o, "pilot_delay_s", output_real(c->pilot_delay_s));
    json_object_set_new(o, "aero", json_string(model_aero_name(c->aero)));
    json_object_set_new(o, "model", json_string(model_dyn_name(c->dyn)));
}

void sweep_condition_text(const sweep_condition *c, char *buf, size_t size)
{
    snprintf(buf, size, "%.6g kg, %.6g ft, %+.3g deg, %.3g s, %s-%s", c->gross_weight_kg,
             c->density_altitude_ft, c->flight_path_deg, c->pilot_delay_s,
             c->dyn == MODEL_DYN_RIGID ? "RB" : "PM",
             c->aero == MODEL_AERO_MODIFIED ? "MOD" : "SIM");
}

void sweep_manifest_header_set(json_t *o, const sweep_manifest *m)
{
    json_object_set_new(o, "name", json_string(m->name));
    json_object_set_new(o, "description", json_string(m->description));
    json_object_set_new(o, "helicopter", json_string(m->helicopter));
    json_object_set_new(o, "helicopter_fnv1a", json_string(m->heli_hash));
    json_object_set_new(o, "rule", json_string(sweep_rule_name(m->rule)));
    json_t *hv = json_object();
    json_object_set_new(hv, "intervals", json_integer(m->hv.intervals));
    json_object_set_new(hv, "points", json_integer(m->hv.points));
    json_object_set_new(hv, "method", json_string(ocp_method_name(m->hv.method)));
    json_object_set_new(hv, "wheel_clearance", json_boolean(m->hv.wheel_clearance));
    json_object_set_new(hv, "rate_limits", json_boolean(m->hv.rate_limits));
    json_object_set_new(o, "hv", hv);
    json_t *ax = json_object();
    json_object_set_new(ax, "gross_weight_kg", axis_json(&m->weight_kg));
    json_object_set_new(ax, "density_altitude_ft", axis_json(&m->altitude_ft));
    json_object_set_new(ax, "flight_path_deg", axis_json(&m->flight_path_deg));
    json_object_set_new(ax, "pilot_delay_s", axis_json(&m->delay_s));
    json_t *aa = json_array(), *dd = json_array();
    for (int i = 0; i < m->n_aero; i++)
        json_array_append_new(aa, json_string(model_aero_name(m->aero[i])));
    for (int i = 0; i < m->n_dyn; i++)
        json_array_append_new(dd, json_string(model_dyn_name(m->dyn[i])));
    json_object_set_new(ax, "aero", aa);
    json_object_set_new(ax, "model", dd);
    json_object_set_new(o, "axes", ax);
    json_t *og = json_array();
    for (int i = 0; i < m->n_oge; i++) {
        const sweep_oge *g = &m->oge[i];
        json_t *e = json_object();
        json_object_set_new(e, "aero", json_string(model_aero_name(g->aero)));
        json_object_set_new(e, "model", json_string(model_dyn_name(g->dyn)));
        json_object_set_new(e, "density_altitude_ft", output_real(g->density_altitude_ft));
        json_object_set_new(e, "hover_oge_weight_kg", output_real(g->hover_oge_weight_kg));
        json_object_set_new(e, "hovers_at_weight_limit", json_boolean(g->hovers_at_limit));
        json_object_set_new(e, "top_weight_kg", output_real(g->top_weight_kg));
        json_array_append_new(og, e);
    }
    json_object_set_new(o, "hover_oge", og);
}

int sweep_manifest_write(const sweep_manifest *m, const char *heli_text, size_t heli_len,
                         const char *dir, char *msg, size_t msg_size)
{
    char path[SWEEP_PATH_MAX];
    if (sweep_path(dir, "helicopter.json", path, sizeof path)) {
        snprintf(msg, msg_size, "the directory name '%s' is too long", dir);
        return -1;
    }
    atomic_file f;
    if (atomic_file_write_all(path, heli_text, heli_len, &f)) {
        atomic_file_message(&f, msg, msg_size);
        return -1;
    }
    json_t *j = json_object();
    json_object_set_new(j, "format", json_string(SWEEP_MANIFEST_FORMAT));
    json_object_set_new(j, "format_version", json_integer(SWEEP_MANIFEST_VERSION));
    sweep_manifest_header_set(j, m);
    json_object_set_new(j, "helicopter_file", json_string("helicopter.json"));
    json_t *cs = json_array();
    for (int i = 0; i < m->n; i++) json_array_append_new(cs, sweep_condition_json(&m->c[i]));
    json_object_set_new(j, "conditions", cs);
    sweep_path(dir, "manifest.json", path, sizeof path);
    const int rc = output_json_file(j, path, msg, msg_size);
    json_decref(j);
    return rc;
}

/* ---- reading back ----------------------------------------------------------------------- */

typedef struct mread {
    const char *file;
    char *msg;
    size_t size;
} mread;

static int bad(const mread *r, const char *what, const char *key)
{
    snprintf(r->msg, r->size, "'%s' is not a sweep manifest autorot wrote: %s '%s'", r->file, what,
             key);
    return -1;
}

static int read_num(const mread *r, const json_t *o, const char *key, double *out)
{
    const json_t *v = json_object_get(o, key);
    if (!json_is_number(v) || !isfinite(json_number_value(v))) return bad(r, "no number", key);
    *out = json_number_value(v);
    return 0;
}

static int read_int(const mread *r, const json_t *o, const char *key, int lo, int hi, int *out)
{
    const json_t *v = json_object_get(o, key);
    if (!json_is_integer(v) || json_integer_value(v) < lo || json_integer_value(v) > hi)
        return bad(r, "no whole number in range for", key);
    *out = (int)json_integer_value(v);
    return 0;
}

static int read_str(const mread *r, const json_t *o, const char *key, char *out, size_t size)
{
    const json_t *v = json_object_get(o, key);
    if (!json_is_string(v) || strlen(json_string_value(v)) >= size)
        return bad(r, "no string for", key);
    memcpy(out, json_string_value(v), strlen(json_string_value(v)) + 1);
    return 0;
}

static int read_bool(const mread *r, const json_t *o, const char *key, bool *out)
{
    const json_t *v = json_object_get(o, key);
    if (!json_is_boolean(v)) return bad(r, "no true or false for", key);
    *out = json_is_true(v);
    return 0;
}

static int read_choice(const mread *r, const json_t *o, const char *key, const char *const *names,
                       int *out)
{
    char s[32];
    if (read_str(r, o, key, s, sizeof s)) return -1;
    for (int i = 0; names[i]; i++)
        if (!strcmp(s, names[i])) {
            *out = i;
            return 0;
        }
    return bad(r, "an unknown name for", key);
}

static int read_axis(const mread *r, const json_t *axes, const char *key, sweep_axis *a)
{
    const json_t *v = json_object_get(axes, key);
    if (!json_is_array(v) || json_array_size(v) < 1 || json_array_size(v) > SWEEP_AXIS_MAX)
        return bad(r, "no axis", key);
    a->n = 0;
    for (size_t i = 0; i < json_array_size(v); i++) {
        const json_t *e = json_array_get(v, i);
        if (!json_is_number(e)) return bad(r, "a value that is not a number on", key);
        a->v[a->n++] = json_number_value(e);
    }
    return 0;
}

static int read_names(const mread *r, const json_t *axes, const char *key, const char *const *names,
                      int *n, int *out)
{
    const json_t *v = json_object_get(axes, key);
    if (!json_is_array(v) || json_array_size(v) < 1 || json_array_size(v) > 2)
        return bad(r, "no axis", key);
    *n = 0;
    for (size_t i = 0; i < json_array_size(v); i++) {
        const json_t *e = json_array_get(v, i);
        int k = -1;
        for (int j = 0; names[j] && json_is_string(e); j++)
            if (!strcmp(json_string_value(e), names[j])) k = j;
        if (k < 0) return bad(r, "an unknown name on", key);
        out[(*n)++] = k;
    }
    return 0;
}

static int read_condition(const mread *r, const json_t *o, int index, sweep_condition *c)
{
    int aero, dyn;
    if (!json_is_object(o) || read_num(r, o, "gross_weight_kg", &c->gross_weight_kg) ||
        read_num(r, o, "density_altitude_ft", &c->density_altitude_ft) ||
        read_num(r, o, "flight_path_deg", &c->flight_path_deg) ||
        read_num(r, o, "pilot_delay_s", &c->pilot_delay_s) ||
        read_choice(r, o, "aero", model_aero_names(), &aero) ||
        read_choice(r, o, "model", model_dyn_names(), &dyn) ||
        read_str(r, o, "input_hash", c->hash, sizeof c->hash))
        return json_is_object(o) ? -1
                                 : bad(r, "a condition that is not an object in", "conditions");
    c->index = index;
    c->aero = (model_aero)aero;
    c->dyn = (model_dyn)dyn;
    return 0;
}

int sweep_manifest_load(const char *dir, sweep_manifest *m, heli_params *heli, char *msg,
                        size_t msg_size)
{
    memset(m, 0, sizeof *m);
    char path[SWEEP_PATH_MAX];
    if (sweep_path(dir, "manifest.json", path, sizeof path)) {
        snprintf(msg, msg_size, "the directory name '%s' is too long", dir);
        return -1;
    }
    json_error_t je;
    json_t *j = json_load_file(path, JSON_REJECT_DUPLICATES, &je);
    if (!j) {
        struct stat st;
        if (stat(path, &st))
            snprintf(msg, msg_size, "'%s' is not a sweep directory: it has no manifest.json (%s)",
                     dir, strerror(errno));
        else
            snprintf(msg, msg_size, "'%s': line %d: %s", path, je.line, je.text);
        return -1;
    }
    const mread r = {path, msg, msg_size};
    int rc = -1, method, aero[2], dyn[2];
    char format[64], rule[32], heli_file[256];
    const json_t *hv = json_object_get(j, "hv"), *axes = json_object_get(j, "axes");
    const json_t *cs = json_object_get(j, "conditions"), *og = json_object_get(j, "hover_oge");
    if (read_str(&r, j, "format", format, sizeof format) || strcmp(format, SWEEP_MANIFEST_FORMAT) ||
        json_integer_value(json_object_get(j, "format_version")) != SWEEP_MANIFEST_VERSION) {
        bad(&r, "the format is not", SWEEP_MANIFEST_FORMAT " 1");
        goto out;
    }
    if (read_str(&r, j, "name", m->name, sizeof m->name) ||
        read_str(&r, j, "description", m->description, sizeof m->description) ||
        read_str(&r, j, "helicopter", m->helicopter, sizeof m->helicopter) ||
        read_str(&r, j, "helicopter_fnv1a", m->heli_hash, sizeof m->heli_hash) ||
        read_str(&r, j, "helicopter_file", heli_file, sizeof heli_file) ||
        read_str(&r, j, "rule", rule, sizeof rule))
        goto out;
    m->rule = !strcmp(rule, "far-27.87") ? SWEEP_RULE_FAR_27_87 : SWEEP_RULE_NONE;
    if (!json_is_object(hv) || !json_is_object(axes) || !json_is_array(cs) || !json_is_array(og)) {
        bad(&r, "a section is missing:", "hv, axes, conditions or hover_oge");
        goto out;
    }
    if (read_int(&r, hv, "intervals", 10, 200, &m->hv.intervals) ||
        read_int(&r, hv, "points", 12, 40, &m->hv.points) ||
        read_choice(&r, hv, "method", ocp_method_names(), &method) ||
        read_bool(&r, hv, "wheel_clearance", &m->hv.wheel_clearance) ||
        read_bool(&r, hv, "rate_limits", &m->hv.rate_limits) ||
        read_axis(&r, axes, "gross_weight_kg", &m->weight_kg) ||
        read_axis(&r, axes, "density_altitude_ft", &m->altitude_ft) ||
        read_axis(&r, axes, "flight_path_deg", &m->flight_path_deg) ||
        read_axis(&r, axes, "pilot_delay_s", &m->delay_s) ||
        read_names(&r, axes, "aero", model_aero_names(), &m->n_aero, aero) ||
        read_names(&r, axes, "model", model_dyn_names(), &m->n_dyn, dyn))
        goto out;
    m->hv.method = (ocp_method)method;
    for (int i = 0; i < m->n_aero; i++) m->aero[i] = (model_aero)aero[i];
    for (int i = 0; i < m->n_dyn; i++) m->dyn[i] = (model_dyn)dyn[i];
    const size_t n = json_array_size(cs), n_oge = json_array_size(og);
    if (n < 1 || n > 100000) {
        bad(&r, "no conditions in", "conditions");
        goto out;
    }
    m->c = calloc(n, sizeof *m->c);
    m->oge = calloc(n_oge ? n_oge : 1, sizeof *m->oge);
    if (!m->c || !m->oge) {
        snprintf(msg, msg_size, "out of memory");
        goto out;
    }
    for (size_t i = 0; i < n; i++, m->n++)
        if (read_condition(&r, json_array_get(cs, i), (int)i, &m->c[i])) goto out;
    for (size_t i = 0; i < n_oge; i++, m->n_oge++) {
        const json_t *e = json_array_get(og, i);
        sweep_oge *g = &m->oge[i];
        int a, d;
        if (!json_is_object(e) || read_choice(&r, e, "aero", model_aero_names(), &a) ||
            read_choice(&r, e, "model", model_dyn_names(), &d) ||
            read_num(&r, e, "density_altitude_ft", &g->density_altitude_ft) ||
            read_num(&r, e, "hover_oge_weight_kg", &g->hover_oge_weight_kg) ||
            read_bool(&r, e, "hovers_at_weight_limit", &g->hovers_at_limit) ||
            read_num(&r, e, "top_weight_kg", &g->top_weight_kg)) {
            if (!json_is_object(e)) bad(&r, "an entry that is not an object in", "hover_oge");
            goto out;
        }
        g->aero = (model_aero)a;
        g->dyn = (model_dyn)d;
    }
    if (heli) {
        /* The copy beside the manifest, and only if its bytes are the ones planned. */
        char hp[SWEEP_PATH_MAX], *text = NULL;
        size_t len = 0;
        file_error fe;
        if (strchr(heli_file, '/') || sweep_path(dir, heli_file, hp, sizeof hp)) {
            bad(&r, "a helicopter file outside the directory:", heli_file);
            goto out;
        }
        if (json_doc_read_file(hp, &text, &len, &fe)) {
            snprintf(msg, msg_size, "%s", fe.message);
            goto out;
        }
        char hh[SWEEP_HASH_LEN + 1];
        hash_hex(hash_fnv1a(HASH_FNV1A_INIT, text, len), hh);
        const int prc = strcmp(hh, m->heli_hash) ? 1 : heli_file_parse(text, len, hp, heli, &fe);
        free(text);
        if (prc > 0) {
            snprintf(msg, msg_size,
                     "'%s' has changed since the sweep was planned (its hash is %s, the "
                     "manifest's %s): plan the sweep again",
                     hp, hh, m->heli_hash);
            goto out;
        }
        if (prc < 0) {
            char buf[1600];
            snprintf(msg, msg_size, "%s", file_error_format(&fe, buf, sizeof buf));
            goto out;
        }
    }
    rc = 0;
out:
    json_decref(j);
    if (rc) sweep_manifest_free(m);
    return rc;
}

void sweep_condition_def(const sweep_manifest *m, const sweep_condition *c, const heli_params *heli,
                         hv_condition_def *out)
{
    hv_condition_def_default(out, heli);
    out->heli.mass_kg = c->gross_weight_kg;
    out->density_altitude_m = c->density_altitude_ft * UNITS_M_PER_FT;
    out->flight_path_rad = units_rad(c->flight_path_deg);
    out->pilot_delay_s = c->pilot_delay_s;
    out->aero = c->aero;
    out->dyn = c->dyn;
    out->method = m->hv.method;
    out->intervals = m->hv.intervals;
    out->points = m->hv.points;
    out->wheel_clearance = m->hv.wheel_clearance;
    out->rate_limits = m->hv.rate_limits;
    out->processes = 1;
    out->threads = 1;
}

static int output_path(const char *dir, const sweep_condition *c, char *buf, size_t size)
{
    char rel[64];
    snprintf(rel, sizeof rel, "conditions/%s.json", c->hash);
    return sweep_path(dir, rel, buf, size);
}

sweep_out_state sweep_output_state(const char *dir, const sweep_condition *c, json_t **out,
                                   char *msg, size_t msg_size)
{
    if (out) *out = NULL;
    if (msg && msg_size) msg[0] = '\0';
    char path[SWEEP_PATH_MAX];
    if (output_path(dir, c, path, sizeof path)) return SWEEP_OUT_MISSING;
    json_t *j = json_load_file(path, JSON_REJECT_DUPLICATES, NULL);
    if (!j) return SWEEP_OUT_MISSING;
    const json_t *h = json_object_get(j, "input_hash"), *ok = json_object_get(j, "ok");
    if (!json_is_string(h) || strcmp(json_string_value(h), c->hash) || !json_is_boolean(ok)) {
        json_decref(j);
        return SWEEP_OUT_MISSING;
    }
    const sweep_out_state st = json_is_true(ok) ? SWEEP_OUT_OK : SWEEP_OUT_FAILED;
    if (msg && msg_size) {
        const char *m = json_string_value(json_object_get(j, "message"));
        snprintf(msg, msg_size, "%s", m ? m : "");
    }
    if (out)
        *out = j;
    else
        json_decref(j);
    return st;
}

int sweep_run_condition(const char *dir, const sweep_manifest *m, const heli_params *heli,
                        const sweep_condition *c, double *wall_s, char *msg, size_t msg_size)
{
    hv_condition_def *d = malloc(sizeof *d);
    hv_result *r = calloc(1, sizeof *r);
    if (!d || !r) {
        free(d);
        free(r);
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    sweep_condition_def(m, c, heli, d);
    hv_condition_solve(d, r, NULL, NULL);
    *wall_s = r->wall_time_s;
    char label[64];
    hv_condition_label(d, true, label, sizeof label);
    const char *labels[1] = {label};
    const hv_result *results[1] = {r};
    char path[SWEEP_PATH_MAX];
    sweep_path(dir, "helicopter.json", path, sizeof path);
    json_t *j = hv_condition_file_json(d, labels, results, 1, "helicopter_file", path);
    json_object_set_new(j, "input_hash", json_string(c->hash));
    int rc = r->ok ? 0 : 1;
    snprintf(msg, msg_size, "%s", r->message);
    if (output_path(dir, c, path, sizeof path)) {
        snprintf(msg, msg_size, "the directory name '%s' is too long", dir);
        rc = -1;
    } else if (output_json_file(j, path, msg, msg_size)) {
        rc = -1;
    }
    json_decref(j);
    free(d);
    free(r);
    return rc;
}
