/* lesson_callouts.h: a lesson's live callouts on the HUD (render/render.h's callout element),
 * shared by the replay (`autorot replay --lesson`) and the window.
 *
 * The list keeps the monitor's events (lesson_grade.h, lesson_monitor_row) as they come, and
 * for any time gives the HUD the ones still shown: each for LESSON_CALLOUT_HOLD_S after its
 * time, the newest first, at most RENDER_CALLOUTS_MAX. Which events want a sound cue (the
 * window's): lesson_callouts_new_warning. Plain data owned by the caller; nothing prints.
 */
#ifndef AUTOROT_APP_LESSON_CALLOUTS_H
#define AUTOROT_APP_LESSON_CALLOUTS_H

#include <stdbool.h>

#include "app/lesson/lesson_grade.h"
#include "render/render.h"

#define LESSON_CALLOUT_HOLD_S 3.0
#define LESSON_CALLOUTS_KEPT  64 /* the newest; older ones have long stopped showing */

typedef struct lesson_callouts {
    lesson_event ev[LESSON_CALLOUTS_KEPT];
    int n;        /* kept, oldest first */
    long total;   /* events ever added */
    long sounded; /* warnings handed to lesson_callouts_new_warning */
} lesson_callouts;

void lesson_callouts_init(lesson_callouts *c);
/* Adds events (from lesson_monitor_row). */
void lesson_callouts_add(lesson_callouts *c, const lesson_event *ev, int n);
/* Fills hud->callouts with the events shown at t_s (time since the failure). */
void lesson_callouts_fill(const lesson_callouts *c, double t_s, render_hud *hud);
/* True once for each warning added since the last call: the window plays its cue then. */
bool lesson_callouts_new_warning(lesson_callouts *c);

#endif
