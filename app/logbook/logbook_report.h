/* logbook_report.h: the instructor's page of a trainee's logbook: DIR/index.html, a static HTML
 * page that needs nothing else (no script, no network, no server): the lessons' table (attempts,
 * passed, standards met, best and last grade), the progress figure (DIR/progress.svg,
 * logbook_figure.h), every flight's row (class "flight"), and the newest flights' debriefs (the
 * standards met and missed, the words, the debrief figures copied into DIR/figures/). Every file
 * is written atomically; the page last. Nothing prints. */
#ifndef AUTOROT_APP_LOGBOOK_REPORT_H
#define AUTOROT_APP_LOGBOOK_REPORT_H

#include <stddef.h>

#include "logbook/logbook.h"

typedef struct logbook_report_def {
    const char *trainee;
    const char *dir; /* created */
    long debriefs;   /* the newest this many flights get a debrief section */
} logbook_report_def;

/* Writes the report. *flights (if not NULL) is the flights' count in it. Returns 0, or -1 with
 * msg and *status 2 (bad input: no such trainee) or 1. */
int logbook_report_write(logbook *lb, const logbook_report_def *d, long *flights, char *msg,
                         size_t msg_size, int *status);

#endif
