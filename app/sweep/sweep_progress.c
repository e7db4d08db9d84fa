/* sweep_progress.c: the sweep's progress on stderr (see sweep_progress.h). */
#include "app/sweep/sweep_progress.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/base/clock.h"

#define BAR_WIDTH 30

void sweep_format_duration(double s, char *buf, size_t size)
{
    const long t = (long)llround(fmax(s, 0.0));
    if (t >= 3600)
        snprintf(buf, size, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else
        snprintf(buf, size, "%ld:%02ld", t / 60, t % 60);
}

/* "12/24 done (1 failed), 3:12 elapsed, about 2:40 left" */
static void counts(const sweep_progress *p, char *buf, size_t size)
{
    const double el = clock_monotonic_s() - p->t0_s;
    char e[32], l[48] = "";
    sweep_format_duration(el, e, sizeof e);
    if (p->done > 0 && p->done < p->todo) {
        char t[32];
        sweep_format_duration(el * (p->todo - p->done) / p->done, t, sizeof t);
        snprintf(l, sizeof l, ", about %s left", t);
    }
    const int already = p->total - p->todo;
    char f[32] = "";
    if (p->failed) snprintf(f, sizeof f, " (%d failed)", p->failed);
    snprintf(buf, size, "%d/%d done%s, %s elapsed%s", already + p->done, p->total, f, e, l);
}

static void draw_bar(const sweep_progress *p)
{
    const int already = p->total - p->todo;
    const int filled = p->total ? (BAR_WIDTH * (already + p->done)) / p->total : BAR_WIDTH;
    char bar[BAR_WIDTH + 1], c[160];
    for (int i = 0; i < BAR_WIDTH; i++) bar[i] = i < filled ? '#' : '.';
    bar[BAR_WIDTH] = '\0';
    counts(p, c, sizeof c);
    fprintf(stderr, "\r\033[K[%s] %s", bar, c);
    fflush(stderr);
}

void sweep_progress_start(sweep_progress *p, bool tty, const char *dir, const sweep_manifest *m,
                          int todo)
{
    *p = (sweep_progress){
        .tty = tty, .dir = dir, .m = m, .total = m->n, .todo = todo, .t0_s = clock_monotonic_s()};
    if (p->tty && todo > 0) draw_bar(p);
}

void sweep_progress_finished(sweep_progress *p, const sweep_finished *f)
{
    p->done++;
    const sweep_condition *c = &p->m->c[f->index];
    char text[128], cnt[160], what[640];
    sweep_condition_text(c, text, sizeof text);
    if (f->state == SWEEP_OUT_OK) {
        json_t *j = NULL;
        sweep_output_state(p->dir, c, &j, NULL, 0);
        const json_t *lh = json_object_get(json_object_get(j, "low_hover"), "height_ft");
        const json_t *hh = json_object_get(json_object_get(j, "high_hover"), "height_ft");
        const json_t *kn = json_object_get(j, "knee");
        snprintf(what, sizeof what,
                 "low hover %.0f ft, high hover %.0f ft, knee %.1f kt at %.0f ft (%.1f s)",
                 json_number_value(lh), json_number_value(hh),
                 json_number_value(json_object_get(kn, "speed_kt")),
                 json_number_value(json_object_get(kn, "height_ft")), f->wall_s);
        json_decref(j);
    } else {
        p->failed++;
        snprintf(what, sizeof what, "FAILED: %s", f->message);
    }
    counts(p, cnt, sizeof cnt);
    if (p->tty) {
        if (f->state != SWEEP_OUT_OK)
            fprintf(stderr, "\r\033[Kautorot sweep: #%d %s: %s\n", c->index, text, what);
        draw_bar(p);
    } else {
        fprintf(stderr, "autorot sweep: %s: #%d %s: %s\n", cnt, c->index, text, what);
    }
}

void sweep_progress_end(sweep_progress *p)
{
    if (p->tty && p->todo > 0) {
        draw_bar(p);
        fputc('\n', stderr);
    }
}
