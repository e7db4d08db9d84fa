/* logbook_figure.h: the trainee's progress as a figure (render/plot): one panel per key measure
 * (entry delay, rotor minimum, flare start against the optimum's, touchdown rate of descent)
 * over the attempts, each lesson its colour and marker, the band its newest standard allows
 * shaded (an open end runs to the panel's edge), written as PNG or SVG by the path's
 * extension, atomically. Units as the measures' labels say. Nothing prints. */
#ifndef AUTOROT_APP_LOGBOOK_FIGURE_H
#define AUTOROT_APP_LOGBOOK_FIGURE_H

#include <stddef.h>

#include "logbook/logbook.h"

/* Writes the figure, width x height pixels (points in SVG). Returns 0, or -1 with msg. */
int logbook_figure_progress_write(const logbook_progress *p, const char *path, int width,
                                  int height, char *msg, size_t msg_size);

#endif
