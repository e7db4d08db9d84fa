/* hv_source.h: where a command's H-V inset comes from: --hv FILE, --no-hv, or the H-V cache
 * (app/view/hv_cache.h) for the scenario flown, the default.
 *
 * replay and debrief compute a missing diagram there and then (synchronous, its progress on
 * stderr as "autorot CMD: the H-V diagram: STAGE DONE/TOTAL"); the window, which must never
 * wait, looks it up here (compute false: app/fly/fly.h's hv_lookup) and computes a missing one
 * in the background (app/view/hv_background.h, polled by fly.h's hv_poll). AUTOROT_HV_COMPUTE=0 in the
 * environment makes every command look up only (test suites, scripts in a hurry). Messages go to
 * stderr as "autorot CMD: ..."; the source owns its polygon (hv_source_free).
 */
#ifndef AUTOROT_APP_HV_SOURCE_H
#define AUTOROT_APP_HV_SOURCE_H

#include <stdbool.h>

#include <jansson.h>

#include "app/view/hv_cache.h"

typedef enum hv_source_kind {
    HV_SOURCE_NONE = 0, /* no diagram known: the inset says why (note) */
    HV_SOURCE_OFF,      /* --no-hv: no inset */
    HV_SOURCE_FILE,     /* --hv FILE */
    HV_SOURCE_CACHE,    /* the cache's entry, read */
    HV_SOURCE_COMPUTED, /* the cache's entry, computed now */
} hv_source_kind;

typedef struct hv_source {
    hv_source_kind kind;
    render_hv_point *boundary; /* owned; NULL for NONE and OFF */
    int n;
    char path[HV_CACHE_PATH_MAX]; /* the file read (--hv's or the cache entry's), or "" */
    char note[160];               /* the inset's words for NONE */
    double compute_s;             /* COMPUTED: the wall time */
} hv_source;

/* What the command asks for. */
typedef struct hv_source_def {
    const char *cmd;           /* "replay": messages */
    const char *hv_path;       /* --hv, or NULL */
    bool off;                  /* --no-hv */
    const char *scenario_path; /* the scenario flown (a path), for the cache */
    model_aero aero;
    bool compute; /* compute on a miss (replay, debrief), else look up only (fly) */
    /* The cache's definition (its scenario_path and aero are the ones above), or NULL for
     * hv_cache_def_default's settings (the window's test hook sets a coarse one). */
    const hv_cache_def *cache;
} hv_source_def;

/* Fills s. Returns 0, or 2 for a bad --hv file (printed: file, line, field, value, range); a
 * --hv file that does not exist yet, a cache that fails or a diagram that cannot be computed
 * is not bad input: NONE, with the note and a line on stderr. */
int hv_source_open(hv_source *s, const hv_source_def *d);
void hv_source_free(hv_source *s);

/* "none", "off", "file", "cache", "computed". */
const char *hv_source_name(hv_source_kind k);

/* The summary's keys: "hv" (the file, or null), "hv_source", "hv_boundary_points" and, when it
 * was computed, "hv_compute_s". */
void hv_source_summary_add(const hv_source *s, json_t *o);

/* Whether AUTOROT_HV_COMPUTE allows computing (unset, or anything but "0"). */
bool hv_source_may_compute(void);

#endif
