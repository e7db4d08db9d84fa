/* flare_debrief_internal.h: the flare debrief's record (flare_debrief.h's opaque type), shared
 * by flare_debrief.c and flare_figure.c; private to app/debrief/ (and its white-box tests). */
#ifndef AUTOROT_APP_FLARE_DEBRIEF_INTERNAL_H
#define AUTOROT_APP_FLARE_DEBRIEF_INTERNAL_H

#include "app/debrief/flare.h"
#include "app/debrief/flare_debrief.h"

#define FLARE_WORDS_MAX 1400

typedef struct flare_flight {
    char label[FLARE_LABEL_MAX]; /* "flight-test pilot", "attempt 2" */
    flare_history history;
    flare_figures figures;
    char words[FLARE_WORDS_MAX]; /* against the optimum (or alone) */
} flare_flight;

struct flare_debrief {
    const scenario *sc;
    flare_rules rules;
    bool have_optimal;
    flare_history optimal_history;
    flare_figures optimal;
    int n_flights;
    flare_flight flights[FLARE_DEBRIEF_FLIGHTS_MAX];
};

/* A flight's figures as JSON in pilots' units (ft, kt, ft/s, deg, %, rpm, kJ; keys name their
 * units; a flare not found is "collective_flare": false and nulls). New reference. */
json_t *flare_figures_json(const flare_figures *f, const heli_params *p);

/* The words for pilot against optimal (NULL: the pilot alone) into buf. */
void flare_words(const flare_figures *pilot, const flare_figures *optimal, const heli_params *p,
                 char *buf, size_t size);

#endif
