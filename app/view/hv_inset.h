/* hv_inset.h: the H-V unsafe region for the HUD inset (replay and fly), from `autorot hv`'s output.
 *
 * The file is JSON; only its "boundary" array is read (other keys, the solver's metadata, are
 * ignored): objects with "speed_kt" (0 to 300 kt), "height_ft" (0 to 10000 ft) and an
 * optional "branch" (a string or a number: which part of the curve, e.g. the lower and upper
 * branches meeting at the knee). The inset needs a closed polygon of the unsafe region, which
 * the points do not state in order across branches, so the points are ordered by their angle
 * about the middle of the hover axis (speed 0, halfway between the lowest and highest point):
 * from the low-hover end through the knee to the high-hover end, whatever the branches; the
 * polygon closes along the hover axis. That is exact for the usual low-speed region (it is
 * star-shaped from that point) and needs at least 3 points. Units: SI in the result.
 * Errors: file_error with the file, line, field, value and range (bad input, exit 2).
 */
#ifndef AUTOROT_APP_HV_INSET_H
#define AUTOROT_APP_HV_INSET_H

#include <stdbool.h>

#include "render/render.h"
#include "sim/files/file_error.h"

/* Loads path into a new polygon (*out, *count; the caller frees *out). Returns 0 or -1. */
int hv_inset_load(const char *path, render_hv_point **out, int *count, file_error *err);

/* Is (speed, height) inside the polygon (even-odd rule)? A hover (speed 0) between the hover
 * points is inside: the region's edge along the hover axis belongs to it. */
bool hv_inset_contains(const render_hv_point *poly, int n, double speed_mps, double height_m);

#endif
