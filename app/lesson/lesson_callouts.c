/* lesson_callouts.c: the callouts on the HUD (see lesson_callouts.h). */
#include "app/lesson/lesson_callouts.h"

#include <stdio.h>
#include <string.h>

void lesson_callouts_init(lesson_callouts *c)
{
    memset(c, 0, sizeof *c);
}

void lesson_callouts_add(lesson_callouts *c, const lesson_event *ev, int n)
{
    for (int i = 0; i < n; i++) {
        if (c->n == LESSON_CALLOUTS_KEPT) {
            memmove(c->ev, c->ev + 1, (LESSON_CALLOUTS_KEPT - 1) * sizeof c->ev[0]);
            c->n--;
        }
        c->ev[c->n++] = ev[i];
        c->total++;
    }
}

static render_notice_level level_of(lesson_event_level l)
{
    return l == LESSON_LEVEL_WARNING   ? RENDER_NOTICE_WARNING
           : l == LESSON_LEVEL_CAUTION ? RENDER_NOTICE_CAUTION
                                       : RENDER_NOTICE_INFO;
}

void lesson_callouts_fill(const lesson_callouts *c, double t_s, render_hud *hud)
{
    hud->callout_count = 0;
    for (int i = c->n - 1; i >= 0 && hud->callout_count < RENDER_CALLOUTS_MAX; i--) {
        const lesson_event *e = &c->ev[i];
        if (e->t_s > t_s + 1e-9 || t_s >= e->t_s + LESSON_CALLOUT_HOLD_S) continue;
        render_callout *k = &hud->callouts[hud->callout_count++];
        snprintf(k->text, sizeof k->text, "%s", e->text);
        k->level = level_of(e->level);
    }
}

bool lesson_callouts_new_warning(lesson_callouts *c)
{
    /* The events not yet looked at are the last total - sounded (those still kept). */
    while (c->sounded < c->total) {
        const long back = c->total - c->sounded;
        c->sounded++;
        if (back <= c->n && c->ev[c->n - back].level == LESSON_LEVEL_WARNING) return true;
    }
    return false;
}
