/* hv_source.c: the H-V inset's source (see hv_source.h). */
#include "app/view/hv_source.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "app/cli/cli.h"
#include "app/cli/output.h"
#include "app/view/hv_inset.h"

const char *hv_source_name(hv_source_kind k)
{
    static const char *const names[] = {"none", "off", "file", "cache", "computed"};
    return k <= HV_SOURCE_COMPUTED ? names[k] : "?";
}

bool hv_source_may_compute(void)
{
    const char *v = getenv("AUTOROT_HV_COMPUTE");
    return !v || strcmp(v, "0") != 0;
}

void hv_source_free(hv_source *s)
{
    free(s->boundary);
    s->boundary = NULL;
    s->n = 0;
}

static void progress_line(void *ctx, const char *stage, int done, int total)
{
    fprintf(stderr, "autorot %s: the H-V diagram: %s %d/%d\n", (const char *)ctx, stage, done,
            total);
}

int hv_source_open(hv_source *s, const hv_source_def *d)
{
    memset(s, 0, sizeof *s);
    if (d->off) {
        s->kind = HV_SOURCE_OFF;
        return 0;
    }
    if (d->hv_path) {
        struct stat st;
        file_error ferr;
        snprintf(s->path, sizeof s->path, "%s", d->hv_path);
        if (stat(d->hv_path, &st) != 0 && errno == ENOENT) {
            fprintf(stderr,
                    "autorot %s: %s does not exist yet (autorot hv writes it); the H-V inset is "
                    "left out\n",
                    d->cmd, d->hv_path);
            s->kind = HV_SOURCE_OFF;
            return 0;
        }
        if (hv_inset_load(d->hv_path, &s->boundary, &s->n, &ferr)) {
            cli_report(d->cmd, &ferr);
            return 2;
        }
        s->kind = HV_SOURCE_FILE;
        return 0;
    }
    hv_cache_def cd;
    if (d->cache)
        cd = *d->cache;
    else
        hv_cache_def_default(&cd);
    cd.scenario_path = d->scenario_path;
    cd.aero = d->aero;
    hv_cache_entry e;
    char msg[1600];
    const bool compute = d->compute && hv_source_may_compute();
    hv_cache_status st = hv_cache_lookup(&cd, &e, msg, sizeof msg);
    if (st == HV_CACHE_MISS && msg[0]) fprintf(stderr, "autorot %s: %s\n", d->cmd, msg);
    if (st == HV_CACHE_MISS && compute) {
        char dir[HV_CACHE_PATH_MAX] = "";
        hv_cache_dir(&cd, dir, sizeof dir);
        fprintf(stderr,
                "autorot %s: computing the H-V diagram of the inset, once for this helicopter, "
                "weight and density altitude (kept in %s; --no-hv goes without)\n",
                d->cmd, dir);
        st = hv_cache_compute(&cd, progress_line, (void *)d->cmd, NULL, &e, msg, sizeof msg);
    }
    switch (st) {
    case HV_CACHE_HIT:
    case HV_CACHE_COMPUTED:
        s->kind = st == HV_CACHE_HIT ? HV_SOURCE_CACHE : HV_SOURCE_COMPUTED;
        s->boundary = e.boundary; /* ours now */
        s->n = e.n;
        s->compute_s = e.compute_s;
        snprintf(s->path, sizeof s->path, "%s", e.path);
        if (st == HV_CACHE_COMPUTED)
            fprintf(stderr, "autorot %s: the H-V diagram took %.1f s; kept as %s\n", d->cmd,
                    e.compute_s, e.path);
        return 0;
    case HV_CACHE_MISS:
        s->kind = HV_SOURCE_NONE;
        snprintf(s->note, sizeof s->note, "%s",
                 compute ? "no H-V diagram" : "H-V diagram not computed yet");
        return 0;
    default:
        s->kind = HV_SOURCE_NONE;
        fprintf(stderr, "autorot %s: no H-V diagram for the inset: %s\n", d->cmd, msg);
        snprintf(s->note, sizeof s->note, "no H-V diagram (it could not be computed)");
        return 0;
    }
}

void hv_source_summary_add(const hv_source *s, json_t *o)
{
    const bool have =
        s->kind == HV_SOURCE_FILE || s->kind == HV_SOURCE_CACHE || s->kind == HV_SOURCE_COMPUTED;
    json_object_set_new(o, "hv", have ? json_string(s->path) : json_null());
    json_object_set_new(o, "hv_source", json_string(hv_source_name(s->kind)));
    json_object_set_new(o, "hv_boundary_points", json_integer(s->n));
    if (s->kind == HV_SOURCE_COMPUTED)
        json_object_set_new(o, "hv_compute_s", output_real(s->compute_s));
}
