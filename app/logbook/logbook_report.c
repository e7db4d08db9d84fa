/* logbook_report.c: see logbook_report.h. */
#define _POSIX_C_SOURCE 200809L
#include "app/logbook/logbook_report.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <jansson.h>

#include "app/logbook/logbook_figure.h"
#include "sim/files/atomic_file.h"

/* Text with &, <, >, " escaped. */
static void put_text(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&':
            fputs("&amp;", f);
            break;
        case '<':
            fputs("&lt;", f);
            break;
        case '>':
            fputs("&gt;", f);
            break;
        case '"':
            fputs("&quot;", f);
            break;
        default:
            fputc(*s, f);
        }
    }
}

static void put_num(FILE *f, double v, int decimals)
{
    if (isfinite(v))
        fprintf(f, "%.*f", decimals, v);
    else
        fputs("&ndash;", f);
}

static const char style[] =
    "body{font-family:'DejaVu Sans',sans-serif;margin:24px;color:#111;background:#fff}"
    "h1{font-size:22px}h2{font-size:18px;margin-top:28px}h3{font-size:15px}"
    "table{border-collapse:collapse;font-size:13px;margin:8px 0}"
    "th,td{border:1px solid #bbb;padding:3px 7px;text-align:right}"
    "th{background:#e8eef4}td.l,th.l{text-align:left}"
    "tr.missed td{background:#fde8e4}tr.met td{background:#e7f5ec}"
    ".verdict-crash{color:#b00;font-weight:bold}.verdict-hard{color:#a60}"
    ".verdict-safe{color:#070}img.figure{max-width:100%;border:1px solid #ccc;margin:4px 0}"
    "p.words{max-width:60em}section.debrief{border-top:1px solid #ccc;margin-top:18px}";

/* Copies a figure into DIR/figures/NAME when it exists; the page's relative path out. */
static bool copy_figure(const char *from, const char *dir, const char *name, char *rel,
                        size_t rel_size)
{
    struct stat st;
    if (!from[0] || stat(from, &st) != 0) return false;
    char to[2400];
    snprintf(to, sizeof to, "%s/figures/%s", dir, name);
    logbook_error err;
    if (logbook_copy_file(from, to, &err)) return false;
    snprintf(rel, rel_size, "figures/%s", name);
    return true;
}

static void lessons_table(FILE *f, const logbook_progress *p)
{
    fputs("<h2>Lessons</h2>\n<table id=\"lessons\"><tr><th class=\"l\">Lesson</th><th>Attempts"
          "</th><th>Passed</th><th>Standards met (last)</th><th>Best grade</th><th>Last grade"
          "</th><th class=\"l\">Last flown (UTC)</th></tr>\n",
          f);
    for (int i = 0; i < p->n_lessons; i++) {
        const logbook_lesson_progress *l = &p->lessons[i];
        fputs("<tr class=\"lesson\"><td class=\"l\">", f);
        put_text(f, l->lesson[0] ? l->lesson : "free flights");
        fprintf(f, "</td><td>%d</td><td>%d</td><td>", l->attempts, l->passed);
        if (l->last_standards)
            fprintf(f, "%d of %d", l->last_met, l->last_standards);
        else
            fputs("&ndash;", f);
        fputs("</td><td>", f);
        put_text(f, l->best_grade[0] ? l->best_grade : "–");
        fputs("</td><td>", f);
        put_text(f, l->last_grade[0] ? l->last_grade : "–");
        fputs("</td><td class=\"l\">", f);
        put_text(f, l->last_utc);
        fputs("</td></tr>\n", f);
    }
    fputs("</table>\n", f);
}

static void flights_table(FILE *f, const logbook_flight *v, long n)
{
    fprintf(f,
            "<h2>Flights (%ld)</h2>\n<table id=\"flights\"><tr><th>Flight</th><th class=\"l\">"
            "Started (UTC)</th><th class=\"l\">State</th><th class=\"l\">Lesson</th><th "
            "class=\"l\">Scenario</th><th class=\"l\">Verdict</th><th>Grade</th><th>E</th>"
            "<th>E* first</th><th>Touchdown (ft/s)</th><th>Flare start &minus; optimum's "
            "(ft)</th><th>Rotor min (%%)</th><th>Entry delay (s)</th><th class=\"l\">"
            "Recording</th></tr>\n",
            n);
    for (long i = 0; i < n; i++) {
        const logbook_flight *x = &v[i];
        fprintf(f, "<tr class=\"flight\" id=\"flight-%lld\"><td>%lld</td><td class=\"l\">", x->id,
                x->id);
        put_text(f, x->started_utc);
        fputs("</td><td class=\"l\">", f);
        put_text(f, x->state);
        fputs("</td><td class=\"l\">", f);
        put_text(f, x->lesson[0] ? x->lesson : "–");
        fputs("</td><td class=\"l\">", f);
        put_text(f, x->scenario_name[0] ? x->scenario_name : x->scenario);
        fprintf(f, "</td><td class=\"l verdict-%s\">", x->verdict[0] ? x->verdict : "none");
        put_text(f, x->verdict[0] ? x->verdict : "–");
        fputs("</td><td>", f);
        put_text(f, x->grade[0] ? x->grade : "–");
        fputs("</td><td>", f);
        put_num(f, x->touchdown_ellipse, 2);
        fputs("</td><td>", f);
        put_num(f, x->e_star_first, 2);
        fputs("</td><td>", f);
        put_num(f, x->touchdown_w_fps, 1);
        fputs("</td><td>", f);
        put_num(f, x->flare_start_difference_ft, 0);
        fputs("</td><td>", f);
        put_num(f, x->rotor_min_percent, 1);
        fputs("</td><td>", f);
        put_num(f, x->entry_delay_s, 2);
        fputs("</td><td class=\"l\"><code>", f);
        put_text(f, x->recording_hash[0] ? x->recording_hash : "–");
        fputs(x->recording_partial == 1 ? "</code> (partial)" : "</code>", f);
        fputs("</td></tr>\n", f);
    }
    fputs("</table>\n", f);
}

static void debrief_section(FILE *f, logbook *lb, const logbook_flight *x, const char *dir)
{
    fprintf(f, "<section class=\"debrief\" id=\"debrief-%lld\"><h3>Flight %lld, ", x->id, x->id);
    put_text(f, x->started_utc);
    fputs(": ", f);
    put_text(f, x->lesson[0] ? x->lesson : (x->scenario_name[0] ? x->scenario_name : "free"));
    fputs(" &mdash; ", f);
    put_text(f, x->verdict[0] ? x->verdict : x->state);
    fputs("</h3>\n", f);
    logbook_error err;
    char *summary = NULL;
    logbook_flight tmp;
    if (logbook_get(lb, x->id, &tmp, &summary, &err) == 0 && summary) {
        json_error_t je;
        json_t *s = json_loads(summary, 0, &je);
        const char *words[3] = {
            json_string_value(json_object_get(s, "reason")),
            json_string_value(json_object_get(s, "safe_landing_words")),
            json_string_value(json_object_get(json_object_get(s, "flare"), "words"))};
        for (int i = 0; i < 3; i++)
            if (words[i] && words[i][0]) {
                fputs("<p class=\"words\">", f);
                put_text(f, words[i]);
                fputs("</p>\n", f);
            }
        json_decref(s);
    }
    free(summary);
    logbook_grade *g = NULL;
    int ng = 0;
    if (logbook_grades(lb, x->id, &g, &ng, &err) == 0 && ng > 0) {
        fputs("<table class=\"grades\"><tr><th class=\"l\">Standard</th><th>Measured</th><th "
              "class=\"l\">Tolerance</th><th class=\"l\">Met</th></tr>\n",
              f);
        for (int i = 0; i < ng; i++) {
            fprintf(f, "<tr class=\"%s\"><td class=\"l\">", g[i].met ? "met" : "missed");
            put_text(f, g[i].standard);
            fputs("</td><td>", f);
            put_num(f, g[i].measured, 2);
            if (g[i].unit[0]) {
                fputs(" ", f);
                put_text(f, g[i].unit);
            }
            fputs("</td><td class=\"l\"><code>", f);
            put_text(f, g[i].tolerance);
            fprintf(f, "</code></td><td class=\"l\">%s</td></tr>\n", g[i].met ? "met" : "missed");
        }
        fputs("</table>\n", f);
    }
    free(g);
    char name[96], rel[128];
    snprintf(name, sizeof name, "%lld.png", x->id);
    if (copy_figure(x->debrief, dir, name, rel, sizeof rel))
        fprintf(f, "<img class=\"figure\" src=\"%s\" alt=\"flight %lld: time histories\">\n", rel,
                x->id);
    snprintf(name, sizeof name, "%lld-flare.png", x->id);
    if (copy_figure(x->debrief_flare, dir, name, rel, sizeof rel))
        fprintf(f, "<img class=\"figure\" src=\"%s\" alt=\"flight %lld: the flare\">\n", rel,
                x->id);
    if (!x->debrief[0] && !x->debrief_flare[0])
        fprintf(f,
                "<p>No debrief figures (<code>autorot logbook show %lld</code> makes them from "
                "the recording).</p>\n",
                x->id);
    fputs("</section>\n", f);
}

int logbook_report_write(logbook *lb, const logbook_report_def *d, long *flights, char *msg,
                         size_t msg_size, int *status)
{
    *status = 1;
    if (flights) *flights = 0;
    logbook_error err;
    logbook_progress p;
    if (logbook_progress_get(lb, d->trainee, &p, &err)) {
        snprintf(msg, msg_size, "%s", err.message);
        if (err.status == LOGBOOK_NOT_FOUND) *status = 2;
        return -1;
    }
    char path[2200];
    snprintf(path, sizeof path, "%s/figures", d->dir);
    struct stat st;
    if (stat(path, &st) != 0 && mkdir(d->dir, 0777) && errno != EEXIST) {
        snprintf(msg, msg_size, "cannot create '%s': %s", d->dir, strerror(errno));
        logbook_progress_free(&p);
        return -1;
    }
    if (stat(path, &st) != 0 && mkdir(path, 0777) && errno != EEXIST) {
        snprintf(msg, msg_size, "cannot create '%s': %s", path, strerror(errno));
        logbook_progress_free(&p);
        return -1;
    }
    snprintf(path, sizeof path, "%s/progress.svg", d->dir);
    if (logbook_figure_progress_write(&p, path, 1200, 800, msg, msg_size)) {
        logbook_progress_free(&p);
        return -1;
    }
    const logbook_filter lf = {.trainee = d->trainee};
    logbook_flight *v = NULL;
    long n = 0;
    if (logbook_list(lb, &lf, &v, &n, &err)) {
        snprintf(msg, msg_size, "%s", err.message);
        logbook_progress_free(&p);
        return -1;
    }
    snprintf(path, sizeof path, "%s/index.html", d->dir);
    atomic_file out;
    if (atomic_file_open(&out, path)) {
        atomic_file_message(&out, msg, msg_size);
        free(v);
        logbook_progress_free(&p);
        return -1;
    }
    FILE *f = out.fp;
    fputs("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>autorot "
          "logbook: ",
          f);
    put_text(f, d->trainee);
    fprintf(f, "</title>\n<style>%s</style></head>\n<body>\n<h1>autorot logbook: ", style);
    put_text(f, d->trainee);
    fprintf(f, "</h1>\n<p>%ld flights in <code>", n);
    put_text(f, logbook_path(lb));
    fputs("</code>.</p>\n", f);
    lessons_table(f, &p);
    fputs("<h2>Progress</h2>\n<p>Each key measure over the attempts; the shaded band is what the "
          "newest standard of its kind allows.</p>\n<img id=\"progress\" class=\"figure\" "
          "src=\"progress.svg\" width=\"1200\" height=\"800\" alt=\"progress over the "
          "attempts\">\n",
          f);
    flights_table(f, v, n);
    const long first = d->debriefs > 0 && n > d->debriefs ? n - d->debriefs : 0;
    fprintf(f, "<h2>Debriefs%s</h2>\n", first ? " (the newest flights)" : "");
    for (long i = n - 1; i >= first; i--) debrief_section(f, lb, &v[i], d->dir);
    fputs("</body></html>\n", f);
    free(v);
    logbook_progress_free(&p);
    if (atomic_file_commit(&out)) {
        atomic_file_message(&out, msg, msg_size);
        return -1;
    }
    if (flights) *flights = n;
    return 0;
}
