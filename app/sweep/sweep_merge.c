/* sweep_merge.c: the family and its figures from a sweep directory's files (see
 * sweep_merge.h). */
#define _POSIX_C_SOURCE 200809L
#include "app/sweep/sweep_merge.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/cli/output.h"
#include "app/sweep/sweep_manifest.h"
#include "render/plot/figures.h"

/* One condition's results as the figures need them. */
typedef struct fam_item {
    const sweep_condition *c;
    bool ok;
    double low_ft, high_ft, knee_kt, knee_ft;
    int n;
    double speed_kt[HV_MAX_POINTS], height_ft[HV_MAX_POINTS];
} fam_item;

static double num_or_nan(const json_t *o, const char *key)
{
    const json_t *v = json_object_get(o, key);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

/* A key point as autorot hv writes it, without the solve's time (the one thing in it that
 * differs between two runs of the same condition). */
static json_t *key_point(const json_t *p)
{
    json_t *o = json_object();
    json_t *v;
    static const char *const keys[] = {"height_ft", "speed_kt", NULL};
    for (int i = 0; keys[i]; i++)
        if ((v = json_object_get(p, keys[i]))) json_object_set(o, keys[i], v);
    const json_t *s = json_object_get(p, "solver");
    json_t *so = json_object();
    static const char *const skeys[] = {"status", "ellipse", "iterations", NULL};
    for (int i = 0; skeys[i]; i++)
        if ((v = json_object_get(s, skeys[i]))) json_object_set(so, skeys[i], v);
    json_object_set_new(o, "solver", so);
    return o;
}

static json_t *family_entry(const sweep_condition *c, const json_t *out, fam_item *it)
{
    json_t *e = json_object();
    json_object_set_new(e, "index", json_integer(c->index));
    json_t *v;
    sweep_condition_set(e, c);
    char rel[64];
    snprintf(rel, sizeof rel, "conditions/%s.json", c->hash);
    json_object_set_new(e, "file", json_string(rel));
    const bool ok = json_is_true(json_object_get(out, "ok"));
    json_object_set_new(e, "ok", json_boolean(ok));
    const json_t *msg = json_object_get(out, "message");
    json_object_set_new(e, "message",
                        json_string(json_is_string(msg) ? json_string_value(msg) : ""));
    static const char *const points[] = {"high_hover", "low_hover", "knee", NULL};
    for (int i = 0; points[i]; i++)
        json_object_set_new(e, points[i], key_point(json_object_get(out, points[i])));
    json_t *b = json_array();
    const json_t *ob = json_object_get(out, "boundary");
    it->c = c;
    it->ok = ok;
    it->n = 0;
    for (size_t i = 0; i < json_array_size(ob); i++) {
        const json_t *p = json_array_get(ob, i);
        json_t *q = json_object();
        static const char *const pk[] = {"speed_kt", "height_ft", "branch", "solves", NULL};
        for (int j = 0; pk[j]; j++)
            if ((v = json_object_get(p, pk[j]))) json_object_set(q, pk[j], v);
        json_array_append_new(b, q);
        const double s = num_or_nan(p, "speed_kt"), h = num_or_nan(p, "height_ft");
        if (it->n < HV_MAX_POINTS && isfinite(s) && isfinite(h)) {
            it->speed_kt[it->n] = s;
            it->height_ft[it->n++] = h;
        }
    }
    json_object_set_new(e, "boundary", b);
    static const char *const counts[] = {"heights_unsafe_to_speed_max", "failed_solves", NULL};
    for (int i = 0; counts[i]; i++)
        if ((v = json_object_get(out, counts[i]))) json_object_set(e, counts[i], v);
    json_object_set_new(e, "solves",
                        json_integer((json_int_t)json_array_size(json_object_get(out, "solves"))));
    it->high_ft = num_or_nan(json_object_get(out, "high_hover"), "height_ft");
    it->low_ft = num_or_nan(json_object_get(out, "low_hover"), "height_ft");
    it->knee_ft = num_or_nan(json_object_get(out, "knee"), "height_ft");
    it->knee_kt = num_or_nan(json_object_get(out, "knee"), "speed_kt");
    if (!(isfinite(it->high_ft) && isfinite(it->low_ft) && isfinite(it->knee_ft) &&
          isfinite(it->knee_kt) && it->n >= 2))
        it->ok = false;
    return e;
}

/* ---- figures ------------------------------------------------------------------------------ */

typedef struct fig_ctx {
    const char *dir;
    const sweep_manifest *m;
    const fam_item *items;
    json_t *list; /* the figures' names, for the family */
    char msg[512];
} fig_ctx;

static bool same_variant(const sweep_condition *a, const sweep_condition *b)
{
    return a->flight_path_deg == b->flight_path_deg && a->pilot_delay_s == b->pilot_delay_s &&
           a->aero == b->aero && a->dyn == b->dyn;
}

/* "-gamma+5-delay1-RB-SIM": the variant's values on the axes that have more than one. */
static void variant_suffix(const sweep_manifest *m, const sweep_condition *c, char *buf,
                           size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    if (m->flight_path_deg.n > 1)
        n += (size_t)snprintf(buf + n, size - n, "-gamma%+g", c->flight_path_deg);
    if (n < size && m->delay_s.n > 1)
        n += (size_t)snprintf(buf + n, size - n, "-delay%gs", c->pilot_delay_s);
    if (n < size && (m->n_aero > 1 || m->n_dyn > 1))
        snprintf(buf + n, size - n, "-%s-%s", c->dyn == MODEL_DYN_RIGID ? "RB" : "PM",
                 c->aero == MODEL_AERO_MODIFIED ? "MOD" : "SIM");
}

static void variant_title(const sweep_condition *c, char *buf, size_t size)
{
    snprintf(buf, size, "%s-%s, %+g deg, %g s delay", c->dyn == MODEL_DYN_RIGID ? "RB" : "PM",
             c->aero == MODEL_AERO_MODIFIED ? "MOD" : "SIM", c->flight_path_deg, c->pilot_delay_s);
}

/* One overlay of boundaries; each curve labelled by its altitude (by_altitude) or weight. */
static int write_hv(fig_ctx *f, const char *name, const char *title, const int *idx, int n,
                    bool by_altitude)
{
    /* At most 8 curves (figures_hv): evenly spaced over the group, its ends kept. */
    int pick[8], np = 0;
    if (n <= 8) {
        for (int i = 0; i < n; i++) pick[np++] = idx[i];
    } else {
        for (int i = 0; i < 8; i++) pick[np++] = idx[(int)lround(i * (n - 1) / 7.0)];
    }
    figures_hv_curve curves[8];
    char labels[8][48];
    for (int i = 0; i < np; i++) {
        const fam_item *it = &f->items[pick[i]];
        if (by_altitude)
            snprintf(labels[i], sizeof labels[i], "%.6g ft", it->c->density_altitude_ft);
        else
            snprintf(labels[i], sizeof labels[i], "%.6g kg", it->c->gross_weight_kg);
        curves[i] = (figures_hv_curve){.label = labels[i],
                                       .speed_kt = it->speed_kt,
                                       .height_ft = it->height_ft,
                                       .count = (size_t)it->n,
                                       .low_hover_ft = it->low_ft,
                                       .high_hover_ft = it->high_ft,
                                       .knee_speed_kt = it->knee_kt,
                                       .knee_height_ft = it->knee_ft};
    }
    char full[320];
    if (n > 8)
        snprintf(full, sizeof full, "%.250s (8 of %d)", title, n);
    else
        snprintf(full, sizeof full, "%.250s", title);
    figures_hv_def d = figures_hv_def_default();
    d.page.title = full;
    d.curves = curves;
    d.curve_count = (size_t)np;
    char rel[256], path[SWEEP_PATH_MAX];
    snprintf(rel, sizeof rel, "figures/%s", name);
    sweep_path(f->dir, rel, path, sizeof path);
    plot_error pe = {0};
    if (figures_hv_write(&d, path, &pe) != PLOT_OK) {
        snprintf(f->msg, sizeof f->msg, "%s", pe.message);
        return -1;
    }
    json_array_append_new(f->list, json_string(rel));
    return 0;
}

static int cmp_alt(const void *a, const void *b, const fam_item *items)
{
    const double x = items[*(const int *)a].c->density_altitude_ft,
                 y = items[*(const int *)b].c->density_altitude_ft;
    return x < y ? -1 : x > y ? 1 : 0;
}

/* Insertion sorts (small groups, stable, no global context for qsort). */
static void sort_by_altitude(int *idx, int n, const fam_item *items)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && cmp_alt(&idx[j - 1], &idx[j], items) > 0; j--) {
            const int t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
}

static void sort_by_weight_desc(int *idx, int n, const fam_item *items)
{
    for (int i = 1; i < n; i++)
        for (int j = i;
             j > 0 && items[idx[j - 1]].c->gross_weight_kg < items[idx[j]].c->gross_weight_kg;
             j--) {
            const int t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
}

/* The key points against density altitude, one series per weight (heaviest first). */
static int write_key_points(fig_ctx *f, const int *vidx, int nv, const char *suffix,
                            const char *vtitle)
{
    double weights[SWEEP_AXIS_MAX * 2];
    int nw = 0;
    for (int i = 0; i < nv; i++) {
        const double w = f->items[vidx[i]].c->gross_weight_kg;
        bool seen = false;
        for (int k = 0; k < nw; k++) seen |= weights[k] == w;
        if (!seen && nw < (int)(sizeof weights / sizeof weights[0])) weights[nw++] = w;
    }
    for (int i = 1; i < nw; i++)
        for (int j = i; j > 0 && weights[j - 1] < weights[j]; j--) {
            const double t = weights[j];
            weights[j] = weights[j - 1];
            weights[j - 1] = t;
        }
    char title[256];
    snprintf(title, sizeof title, "H-V key points against density altitude, by weight (%s)",
             vtitle);
    plot_figure_def fd = plot_figure_def_default();
    fd.rows = 2;
    fd.cols = 2;
    fd.title = title;
    plot_figure *fig = NULL;
    plot_error pe = {0};
    if (plot_figure_create(&fd, &fig, &pe) != PLOT_OK) {
        snprintf(f->msg, sizeof f->msg, "%s", pe.message);
        return -1;
    }
    static const char *const ylab[4] = {"Low-hover height (ft)", "High-hover height (ft)",
                                        "Knee speed (kt)", "Knee height (ft)"};
    for (int p = 0; p < 4; p++) {
        plot_panel_def pd = plot_panel_def_default();
        pd.x.label = "Density altitude (ft)";
        pd.y.label = ylab[p];
        pd.legend = p == 0 ? PLOT_LEGEND_FIGURE_TOP : PLOT_LEGEND_NONE;
        plot_panel_setup(fig, p, &pd);
    }
    int *idx = malloc((size_t)nv * sizeof *idx);
    double *x = malloc((size_t)nv * sizeof *x), *y = malloc((size_t)nv * sizeof *y);
    int series = 0;
    for (int k = 0; idx && x && y && k < nw; k++) {
        int n = 0;
        for (int i = 0; i < nv; i++)
            if (f->items[vidx[i]].c->gross_weight_kg == weights[k] && f->items[vidx[i]].ok)
                idx[n++] = vidx[i];
        if (n == 0) continue;
        sort_by_altitude(idx, n, f->items);
        char label[64];
        snprintf(label, sizeof label, "%.6g kg", weights[k]);
        for (int p = 0; p < 4; p++) {
            for (int i = 0; i < n; i++) {
                const fam_item *it = &f->items[idx[i]];
                x[i] = it->c->density_altitude_ft;
                y[i] = p == 0   ? it->low_ft
                       : p == 1 ? it->high_ft
                       : p == 2 ? it->knee_kt
                                : it->knee_ft;
            }
            plot_series_def s = plot_series_def_default();
            s.x = x;
            s.y = y;
            s.count = (size_t)n;
            s.label = p == 0 ? label : NULL;
            s.color = plot_palette(series);
            s.dash = plot_series_dash(series);
            s.marker = (plot_marker)(1 + series % (PLOT_MARKER_COUNT - 1));
            plot_add_series(fig, p, &s);
        }
        series++;
    }
    free(idx);
    free(x);
    free(y);
    char rel[256], path[SWEEP_PATH_MAX];
    snprintf(rel, sizeof rel, "figures/key-points%s.png", suffix);
    sweep_path(f->dir, rel, path, sizeof path);
    const plot_status st = series ? plot_figure_write(fig, path, &pe) : PLOT_OK;
    plot_figure_destroy(fig);
    if (st != PLOT_OK) {
        snprintf(f->msg, sizeof f->msg, "%s", pe.message);
        return -1;
    }
    if (series) json_array_append_new(f->list, json_string(rel));
    return 0;
}

/* Every figure of one variant (its ok conditions vidx[0..nv-1]). */
static int write_variant(fig_ctx *f, const int *vidx, int nv)
{
    const sweep_condition *c0 = f->items[vidx[0]].c;
    char suffix[96], vtitle[96];
    variant_suffix(f->m, c0, suffix, sizeof suffix);
    variant_title(c0, vtitle, sizeof vtitle);
    int *idx = malloc((size_t)nv * sizeof *idx);
    bool *done = calloc((size_t)nv, sizeof *done);
    int rc = idx && done ? 0 : -1;
    if (rc) snprintf(f->msg, sizeof f->msg, "out of memory");
    /* By altitude for each weight, then by weight for each altitude. */
    for (int pass = 0; pass < 2 && rc == 0; pass++) {
        memset(done, 0, (size_t)nv * sizeof *done);
        for (int i = 0; i < nv && rc == 0; i++) {
            if (done[i]) continue;
            const sweep_condition *a = f->items[vidx[i]].c;
            int n = 0;
            for (int j = i; j < nv; j++) {
                const sweep_condition *b = f->items[vidx[j]].c;
                if (pass == 0 ? b->gross_weight_kg == a->gross_weight_kg
                              : b->density_altitude_ft == a->density_altitude_ft) {
                    idx[n++] = vidx[j];
                    done[j] = true;
                }
            }
            char name[160], title[256];
            if (pass == 0) {
                sort_by_altitude(idx, n, f->items);
                snprintf(name, sizeof name, "boundaries-%.6gkg%s.png", a->gross_weight_kg, suffix);
                snprintf(title, sizeof title, "H-V boundaries at %.6g kg, by density altitude (%s)",
                         a->gross_weight_kg, vtitle);
            } else {
                sort_by_weight_desc(idx, n, f->items);
                snprintf(name, sizeof name, "boundaries-%.6gft%s.png", a->density_altitude_ft,
                         suffix);
                snprintf(title, sizeof title,
                         "H-V boundaries at %.6g ft density altitude, by "
                         "weight (%s)",
                         a->density_altitude_ft, vtitle);
            }
            rc = write_hv(f, name, title, idx, n, pass == 0) ? -1 : 0;
        }
    }
    if (rc == 0) rc = write_key_points(f, vidx, nv, suffix, vtitle);
    free(idx);
    free(done);
    return rc;
}

static int write_figures(fig_ctx *f, int n)
{
    int *vidx = malloc((size_t)n * sizeof *vidx);
    bool *done = calloc((size_t)n, sizeof *done);
    int rc = vidx && done ? 0 : -1;
    if (rc) snprintf(f->msg, sizeof f->msg, "out of memory");
    for (int i = 0; i < n && rc == 0; i++) {
        if (done[i] || !f->items[i].ok) continue;
        int nv = 0;
        for (int j = i; j < n; j++)
            if (!done[j] && f->items[j].ok && same_variant(f->items[i].c, f->items[j].c)) {
                vidx[nv++] = j;
                done[j] = true;
            }
        rc = write_variant(f, vidx, nv);
    }
    free(vidx);
    free(done);
    return rc;
}

/* ---- the merge ---------------------------------------------------------------------------- */

int sweep_merge(const char *dir, sweep_tally *tally, char *msg, size_t msg_size)
{
    memset(tally, 0, sizeof *tally);
    msg[0] = '\0';
    sweep_manifest m;
    if (sweep_manifest_load(dir, &m, NULL, msg, msg_size)) return -1;
    tally->conditions = m.n;
    fam_item *items = calloc((size_t)m.n, sizeof *items);
    json_t *conds = json_array();
    if (!items) {
        sweep_manifest_free(&m);
        json_decref(conds);
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    size_t used = 0;
    for (int i = 0; i < m.n; i++) {
        json_t *out = NULL;
        const sweep_out_state st = sweep_output_state(dir, &m.c[i], &out, NULL, 0);
        if (st == SWEEP_OUT_MISSING) {
            if (tally->missing++ < 8 && used < msg_size) {
                char text[128];
                sweep_condition_text(&m.c[i], text, sizeof text);
                used += (size_t)snprintf(msg + used, msg_size - used, "%s#%d (%s)",
                                         tally->missing > 1 ? ", " : "", i, text);
            }
            continue;
        }
        json_array_append_new(conds, family_entry(&m.c[i], out, &items[i]));
        json_decref(out);
        if (st == SWEEP_OUT_OK && items[i].ok)
            tally->ok++;
        else
            tally->failed++;
    }
    int rc = 0;
    if (tally->missing) {
        char head[160];
        snprintf(head, sizeof head, "%d of %d conditions have no output yet: ", tally->missing,
                 m.n);
        const size_t hl = strlen(head), ml = strlen(msg);
        if (hl + ml + 1 < msg_size) {
            memmove(msg + hl, msg, ml + 1);
            memcpy(msg, head, hl);
        }
        if (tally->missing > 8 && strlen(msg) + 8 < msg_size) strcat(msg, ", ...");
        rc = 1;
        goto out;
    }
    /* A family.json that no longer matches the outputs would mislead: it goes first. */
    char path[SWEEP_PATH_MAX];
    sweep_path(dir, "family.json", path, sizeof path);
    unlink(path);
    fig_ctx f = {.dir = dir, .m = &m, .items = items, .list = json_array()};
    if (write_figures(&f, m.n)) {
        snprintf(msg, msg_size, "%s", f.msg);
        json_decref(f.list);
        rc = -1;
        goto out;
    }
    tally->figures = (int)json_array_size(f.list);
    json_t *j = json_object();
    json_object_set_new(j, "format", json_string(SWEEP_FAMILY_FORMAT));
    json_object_set_new(j, "format_version", json_integer(SWEEP_FAMILY_VERSION));
    sweep_manifest_header_set(j, &m);
    json_t *sum = json_object();
    json_object_set_new(sum, "conditions", json_integer(m.n));
    json_object_set_new(sum, "ok", json_integer(tally->ok));
    json_object_set_new(sum, "failed", json_integer(tally->failed));
    json_object_set_new(j, "summary", sum);
    json_object_set_new(j, "figures", f.list);
    json_object_set(j, "conditions", conds);
    rc = output_json_file(j, path, msg, msg_size) ? -1 : tally->failed ? 1 : 0;
    json_decref(j);
    if (rc == 1)
        snprintf(msg, msg_size, "%d of %d conditions failed (\"ok\": false in %s)", tally->failed,
                 m.n, path);
out:
    json_decref(conds);
    free(items);
    sweep_manifest_free(&m);
    return rc;
}

/* ---- the status --------------------------------------------------------------------------- */

static void status_rounds(const char *dir, const sweep_manifest *m)
{
    for (int round = 1;; round++) {
        char rel[64], p[SWEEP_PATH_MAX];
        snprintf(rel, sizeof rel, "slurm/tasks-%d.txt", round);
        sweep_path(dir, rel, p, sizeof p);
        struct stat st;
        if (stat(p, &st)) break;
        snprintf(rel, sizeof rel, "slurm/round-%d.json", round);
        sweep_path(dir, rel, p, sizeof p);
        json_t *r = json_load_file(p, 0, NULL);
        const char *aj = json_string_value(json_object_get(r, "array_job"));
        const char *mj = json_string_value(json_object_get(r, "merge_job"));
        int tasks = (int)json_integer_value(json_object_get(r, "tasks"));
        if (!r) {
            /* Emitted, not submitted by autorot: count the task list's lines. */
            snprintf(rel, sizeof rel, "slurm/tasks-%d.txt", round);
            sweep_path(dir, rel, p, sizeof p);
            FILE *fl = fopen(p, "r");
            int c;
            tasks = 0;
            while (fl && (c = fgetc(fl)) != EOF) tasks += c == '\n';
            if (fl) fclose(fl);
        }
        int done = 0, failed = 0, running = 0, none = 0;
        for (int t = 0; t < tasks; t++) {
            snprintf(rel, sizeof rel, "slurm/task-%d-%d.json", round, t);
            sweep_path(dir, rel, p, sizeof p);
            json_t *tr = json_load_file(p, 0, NULL);
            const char *s = json_string_value(json_object_get(tr, "state"));
            if (!s) {
                none++;
            } else if (!strcmp(s, "done")) {
                done++;
            } else if (!strcmp(s, "running")) {
                running++;
            } else {
                failed++;
                const json_t *fl = json_object_get(tr, "failed");
                const char *log = json_string_value(json_object_get(tr, "log"));
                printf("  round %d, array task %d FAILED (log %s/%s):", round, t, dir,
                       log ? log : "logs/");
                for (size_t i = 0; i < json_array_size(fl); i++) {
                    const json_int_t k = json_integer_value(json_array_get(fl, i));
                    char text[128] = "?";
                    if (k >= 0 && k < m->n) sweep_condition_text(&m->c[k], text, sizeof text);
                    printf("%s condition #%lld (%s)", i ? "," : "", (long long)k, text);
                }
                printf("\n");
            }
            json_decref(tr);
        }
        if (aj)
            printf("  round %d: array job %s, merge job %s: %d tasks: %d done, %d failed, %d "
                   "running, %d not started (or died before a record)\n",
                   round, aj, mj ? mj : "-", tasks, done, failed, running, none);
        else
            printf("  round %d: %d tasks written, not submitted by autorot (slurm/submit-%d.sh): "
                   "%d done, %d failed, %d running\n",
                   round, tasks, round, done, failed, running);
        json_decref(r);
    }
}

int sweep_status(const char *dir, sweep_tally *tally, char *msg, size_t msg_size)
{
    memset(tally, 0, sizeof *tally);
    sweep_manifest m;
    if (sweep_manifest_load(dir, &m, NULL, msg, msg_size)) return -1;
    tally->conditions = m.n;
    printf("autorot sweep: %s: %s%s%d conditions of the %s\n", dir, m.name, m.name[0] ? ": " : "",
           m.n, m.helicopter);
    for (int i = 0; i < m.n; i++) {
        char cmsg[512];
        const sweep_out_state st = sweep_output_state(dir, &m.c[i], NULL, cmsg, sizeof cmsg);
        if (st == SWEEP_OUT_OK) {
            tally->ok++;
        } else if (st == SWEEP_OUT_FAILED) {
            tally->failed++;
            char text[128];
            sweep_condition_text(&m.c[i], text, sizeof text);
            printf("  condition #%d (%s) FAILED: %s\n", i, text, cmsg);
        } else {
            tally->missing++;
        }
    }
    printf("  done %d (%d ok, %d failed), missing %d\n", tally->ok + tally->failed, tally->ok,
           tally->failed, tally->missing);
    status_rounds(dir, &m);
    char p[SWEEP_PATH_MAX];
    sweep_path(dir, "family.json", p, sizeof p);
    struct stat st;
    if (stat(p, &st) == 0 && tally->missing == 0)
        printf("  family: %s\n", p);
    else if (stat(p, &st) == 0)
        printf("  family: %s is older than the outputs: %d conditions have none now\n", p,
               tally->missing);
    else if (tally->missing == 0)
        printf("  family: not merged yet: autorot sweep --merge %s\n", dir);
    else
        printf("  family: not yet (it is merged once every condition has its output)\n");
    sweep_manifest_free(&m);
    return tally->missing == 0 && tally->failed == 0 ? 0 : 1;
}
