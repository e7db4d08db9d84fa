/* plot_table.c: the table under a figure's panels (plot.h plot_figure_set_table): copies of the
 * cells, and its fit to the figure's width. plot_render.c draws it. */
#include "render/plot/plot_internal.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A cell's copy: a NULL cell is an empty string. */
static char *dup_or_empty(const char *s, bool *ok)
{
    return plot_dup_str(s ? s : "", ok);
}

static void free_strings(char **v, int n)
{
    if (!v) return;
    for (int i = 0; i < n; i++) free(v[i]);
    free(v);
}

void plot_table_free(plot_table *t)
{
    if (!t) return;
    free_strings(t->header, t->cols);
    free_strings(t->cells, t->rows * t->cols);
    free_strings(t->note_lines, t->note_count);
    free(t->swatch);
    free(t->note);
    free(t);
}

plot_status plot_figure_set_table(plot_figure *fig, const plot_table_def *def)
{
    assert(fig && def);
    if (fig->err.status != PLOT_OK) return fig->err.status;
    if (def->cols < 1 || def->cols > PLOT_TABLE_COLS_MAX || def->rows < 0 ||
        def->rows > PLOT_TABLE_ROWS_MAX || (def->rows > 0 && !def->cells))
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT,
                             "table: %d x %d cells is outside 1..%d columns and 0..%d rows (with "
                             "cells)",
                             def->rows, def->cols, PLOT_TABLE_COLS_MAX, PLOT_TABLE_ROWS_MAX);
    plot_table *t = calloc(1, sizeof *t);
    bool ok = t != NULL;
    if (ok) {
        t->cols = def->cols;
        t->rows = def->rows;
        if (def->header) {
            t->header = calloc((size_t)t->cols, sizeof *t->header);
            ok = t->header != NULL;
            for (int c = 0; ok && c < t->cols; c++)
                t->header[c] = dup_or_empty(def->header[c], &ok);
        }
        if (ok && t->rows > 0) {
            t->cells = calloc((size_t)(t->rows * t->cols), sizeof *t->cells);
            ok = t->cells != NULL;
            for (int i = 0; ok && i < t->rows * t->cols; i++)
                t->cells[i] = dup_or_empty(def->cells[i], &ok);
        }
        if (ok && def->swatch && t->rows > 0) {
            t->swatch = malloc((size_t)t->rows * sizeof *t->swatch);
            ok = t->swatch != NULL;
            if (ok) {
                memcpy(t->swatch, def->swatch, (size_t)t->rows * sizeof *t->swatch);
                for (int r = 0; r < t->rows; r++) {
                    t->swatch[r].x = t->swatch[r].y = NULL;
                    t->swatch[r].label = NULL;
                }
            }
        }
        if (ok && def->note) t->note = dup_or_empty(def->note, &ok);
    }
    if (!ok) {
        plot_table_free(t);
        return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory copying a table");
    }
    plot_table_free(fig->table);
    fig->table = t;
    fig->laid_out = false;
    return PLOT_OK;
}

/* The note's words wrapped greedily to width (split at spaces only, so markup stays whole). */
static bool wrap_note(plot_table *t, cairo_t *cr, double width)
{
    free_strings(t->note_lines, t->note_count);
    t->note_lines = NULL;
    t->note_count = 0;
    if (!t->note || !t->note[0]) return true;
    const size_t len = strlen(t->note);
    int cap = 4;
    t->note_lines = malloc((size_t)cap * sizeof *t->note_lines);
    char *line = malloc(len + 1);
    if (!t->note_lines || !line) {
        free(line);
        return false;
    }
    const char *p = t->note;
    while (*p) {
        while (*p == ' ') p++;
        if (!*p) break;
        /* Take words while the line fits (at least one word). */
        size_t n = 0;
        const char *q = p, *end = p;
        for (;;) {
            const char *w = q;
            while (*w == ' ') w++;
            const char *we = w;
            while (*we && *we != ' ') we++;
            if (we == w) break;
            size_t k = (size_t)(we - p);
            memcpy(line, p, k);
            line[k] = '\0';
            if (n > 0 && plot_text_width(cr, line, t->note_font) > width) break;
            n = k;
            end = we;
            q = we;
        }
        if (t->note_count == cap) {
            cap *= 2;
            char **nl = realloc(t->note_lines, (size_t)cap * sizeof *nl);
            if (!nl) {
                free(line);
                return false;
            }
            t->note_lines = nl;
        }
        char *s = malloc(n + 1);
        if (!s) {
            free(line);
            return false;
        }
        memcpy(s, p, n);
        s[n] = '\0';
        t->note_lines[t->note_count++] = s;
        p = end;
    }
    free(line);
    return true;
}

double plot_table_layout(plot_table *t, cairo_t *cr, const plot_metrics *m, double width)
{
    /* The largest font from the legend's size down to 60 % of it at which the columns fit. */
    double scale = 1.0;
    double total = 0.0;
    for (; scale >= 0.6 - 1e-9; scale -= 0.05) {
        t->font = (plot_font){m->legend.size * scale, false};
        t->head_font = (plot_font){m->legend.size * scale, true};
        t->swatch_line_w = t->swatch ? m->legend_swatch_w * scale : 0.0;
        t->swatch_w = t->swatch ? t->swatch_line_w + 0.6 * m->f * scale : 0.0;
        t->col_gap = 1.1 * m->f * scale;
        total = t->swatch_w;
        for (int c = 0; c < t->cols; c++) {
            double w = t->header ? plot_text_width(cr, t->header[c], t->head_font) : 0.0;
            for (int r = 0; r < t->rows; r++) {
                double cw = plot_text_width(cr, t->cells[r * t->cols + c], t->font);
                if (cw > w) w = cw;
            }
            t->col_w[c] = w;
            total += w + (c ? t->col_gap : 0.0);
        }
        if (total <= width) break;
    }
    double a, d;
    plot_text_vmetrics(cr, t->font, &a, &d);
    t->row_h = 1.45 * (a + d);
    t->note_font = (plot_font){0.85 * m->f, false};
    plot_text_vmetrics(cr, t->note_font, &a, &d);
    t->note_h = 1.3 * (a + d);
    if (!wrap_note(t, cr, width)) t->note_count = 0; /* out of memory: no note rather than none */
    const int lines = t->rows + (t->header ? 1 : 0);
    t->height = 0.6 * m->f + lines * t->row_h + (t->note_count ? 0.4 * m->f : 0.0) +
                t->note_count * t->note_h;
    return t->height;
}
