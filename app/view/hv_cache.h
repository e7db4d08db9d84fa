/* hv_cache.h: the H-V diagram of a scenario's helicopter, computed once and kept, for the HUD
 * inset of fly, replay and debrief.
 *
 * An entry is the diagram for everything it depends on, and is filed under the hash of it all
 * (the key): the helicopter file's bytes, the scenario's gross weight, density altitude and
 * touchdown limits, the aerodynamics, the diagram's settings (collocation intervals, method,
 * boundary points; level flight, the paper's problem without rate limits) and autorot's
 * version with its commit (docs/install.md: a build from a modified tree shares its commit's
 * entries). Entries live in DIR/hv-KEY.json, DIR being $XDG_CACHE_HOME/autorot, else
 * ~/.cache/autorot. An entry is `autorot hv`'s own output (so `--hv DIR/hv-KEY.json` reads it)
 * with a "cache" object beside: the format, the key, the inputs in words and numbers, and the
 * FNV-1a hash of the rest of the file. It is written atomically (sim/files/atomic_file.h), and
 * checked whole on every read: an entry that is not JSON (truncated, corrupt), whose key,
 * inputs or hash disagree (stale, edited), or whose boundary does not load (hv_inset.h) is a
 * miss, said so in the message, and computed again, never used.
 *
 * hv_cache_compute runs the diagram in a child process (the autorot executable's `hv
 * --scenario FILE --progress-fd 3`, its own process group), never in this one: Debian's IPOPT
 * solves one problem at a time per process, and the window's live ghost has it. So it is safe
 * to call from any thread (it touches nothing but its arguments and its files), it reports the
 * child's progress through a callback on the calling thread, and it stops (SIGTERM to the
 * child's group, its temporary removed) when *cancel becomes nonzero, polled every 0.1 s. A
 * diagram that fails is not kept. Nothing prints; messages come back in msg.
 */
#ifndef AUTOROT_APP_HV_CACHE_H
#define AUTOROT_APP_HV_CACHE_H

#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>

#include "render/render.h"
#include "sim/model/model.h"
#include "sim/optimal/ocp.h"

#define HV_CACHE_PATH_MAX 1024
#define HV_CACHE_FORMAT   "autorot-hv-cache"
#define HV_CACHE_VERSION  1

/* Fill with hv_cache_def_default, then set scenario_path. */
typedef struct hv_cache_def {
    const char *scenario_path; /* whose helicopter, weight, density altitude and limits (a path) */
    model_aero aero;           /* modified */
    int intervals;             /* 30, as `autorot hv` */
    ocp_method method;         /* Hermite-Simpson, as `autorot hv` */
    int points;                /* 12 boundary heights */
    const char *dir;           /* NULL: $XDG_CACHE_HOME/autorot, else ~/.cache/autorot */
    const char *exe;           /* the autorot executable that computes (NULL: /proc/self/exe) */
    int processes;             /* 2: the child's worker processes (`autorot hv --processes`) */
    int nice;                  /* 0; a background job in the window: 10 */
} hv_cache_def;

void hv_cache_def_default(hv_cache_def *d);

/* An entry read or computed: the inset's polygon (hv_inset.h) and the key points. */
typedef struct hv_cache_entry {
    render_hv_point *boundary; /* owned; hv_cache_entry_free */
    int n;
    double low_hover_m, high_hover_m, knee_speed_mps, knee_height_m;
    char path[HV_CACHE_PATH_MAX]; /* the entry's file */
    char key[17];                 /* 16 hexadecimal digits */
    bool computed;                /* this call computed it */
    double compute_s;             /* the computation's wall time (0 when read) */
} hv_cache_entry;

typedef enum hv_cache_status {
    HV_CACHE_HIT = 0,   /* read from the cache */
    HV_CACHE_COMPUTED,  /* computed now, and kept */
    HV_CACHE_MISS,      /* not in the cache (or a bad entry: msg says which) */
    HV_CACHE_CANCELLED, /* *cancel stopped the computation */
    HV_CACHE_FAILED,    /* the scenario, the cache directory or the computation failed (msg) */
} hv_cache_status;

/* A stage of the computation ("hover points", "boundary", "knee") and its count. */
typedef void (*hv_cache_progress_fn)(void *ctx, const char *stage, int done, int total);

/* The entry's key and file for d (reads the scenario and its helicopter file). Returns 0, or
 * -1 with msg. */
int hv_cache_key(const hv_cache_def *d, char key[17], char *path, size_t path_size, char *msg,
                 size_t msg_size);

/* The entry for d, if the cache holds a good one: HIT, MISS (msg empty when there was none,
 * else why the entry there is not used) or FAILED. */
hv_cache_status hv_cache_lookup(const hv_cache_def *d, hv_cache_entry *out, char *msg,
                                size_t msg_size);

/* Computes the diagram in a child process and keeps it: COMPUTED, CANCELLED or FAILED.
 * progress (may be NULL) is called on this thread; cancel may be NULL. */
hv_cache_status hv_cache_compute(const hv_cache_def *d, hv_cache_progress_fn progress,
                                 void *progress_ctx, const atomic_int *cancel, hv_cache_entry *out,
                                 char *msg, size_t msg_size);

/* hv_cache_lookup, then hv_cache_compute on a miss. */
hv_cache_status hv_cache_get(const hv_cache_def *d, hv_cache_progress_fn progress,
                             void *progress_ctx, const atomic_int *cancel, hv_cache_entry *out,
                             char *msg, size_t msg_size);

void hv_cache_entry_free(hv_cache_entry *e);

/* The cache directory of d into out. Returns 0, or -1 (no XDG_CACHE_HOME nor HOME). */
int hv_cache_dir(const hv_cache_def *d, char *out, size_t size);

#endif
