/* sweep_progress.h: a sweep's progress on stderr: a bar on a terminal (done, total, elapsed,
 * time left), plain lines otherwise (one a finished condition, with its key points), and each
 * failure with its message either way. Owned by the command; prints, never exits. */
#ifndef AUTOROT_SWEEP_PROGRESS_H
#define AUTOROT_SWEEP_PROGRESS_H

#include <stdbool.h>

#include "app/sweep/sweep_exec.h"

typedef struct sweep_progress {
    bool tty;
    const char *dir;
    const sweep_manifest *m;
    int total, todo, done, failed;
    double t0_s;
} sweep_progress;

/* tty: draw a bar (isatty(2) in the command). */
void sweep_progress_start(sweep_progress *p, bool tty, const char *dir, const sweep_manifest *m,
                          int todo);
void sweep_progress_finished(sweep_progress *p, const sweep_finished *f);
/* Ends the bar's line. */
void sweep_progress_end(sweep_progress *p);

/* "3:12", "1:02:05" */
void sweep_format_duration(double s, char *buf, size_t size);

#endif
