/* plot_figure.c: making a figure and adding items (every array and string is copied). */
#include "render/plot/plot_internal.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

plot_figure_def plot_figure_def_default(void)
{
    return (plot_figure_def){
        .width_px = 1200,
        .height_px = 800,
        .rows = 1,
        .cols = 1,
        .share_x = false,
        .title = NULL,
        .font_size_px = 15.0,
        .background = {1.0, 1.0, 1.0, 1.0},
    };
}

static plot_axis_def axis_def_default(void)
{
    return (plot_axis_def){.pad = 0.04, .snap = true};
}

plot_panel_def plot_panel_def_default(void)
{
    return (plot_panel_def){
        .x = axis_def_default(),
        .y = axis_def_default(),
        .grid = true,
        .legend = PLOT_LEGEND_AUTO,
    };
}

plot_series_def plot_series_def_default(void)
{
    return (plot_series_def){
        .color = {0.0, 0.0, 0.0, 1.0},
        .line_width_px = 2.0,
        .dash = PLOT_DASH_SOLID,
        .marker = PLOT_MARKER_NONE,
        .marker_size_px = 8.0,
    };
}

plot_fill_def plot_fill_def_default(void)
{
    return (plot_fill_def){
        .color = {0.5, 0.5, 0.5, 0.3},
        .edge_color = {0.3, 0.3, 0.3, 1.0},
        .edge_width_px = 0.0,
        .edge_dash = PLOT_DASH_SOLID,
    };
}

plot_refline_def plot_refline_def_default(void)
{
    return (plot_refline_def){
        .orient = PLOT_HORIZONTAL,
        .color = {0.25, 0.25, 0.25, 1.0},
        .line_width_px = 1.5,
        .dash = PLOT_DASH_DASHED,
        .in_range = true,
    };
}

plot_text_def plot_text_def_default(void)
{
    return (plot_text_def){
        .anchor = PLOT_ANCHOR_AUTO,
        .offset_px = 6.0,
        .color = {0.0, 0.0, 0.0, 1.0},
        .size_scale = 0.9,
        .box = true,
    };
}

char *plot_dup_str(const char *s, bool *ok)
{
    if (!s) return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (!d) {
        *ok = false;
        return NULL;
    }
    memcpy(d, s, n);
    return d;
}

static double *dup_array(const double *a, size_t n, bool *ok)
{
    double *d = malloc(n * sizeof *d);
    if (!d) {
        *ok = false;
        return NULL;
    }
    memcpy(d, a, n * sizeof *d);
    return d;
}

static bool color_valid(plot_color c)
{
    return c.r >= 0 && c.r <= 1 && c.g >= 0 && c.g <= 1 && c.b >= 0 && c.b <= 1 && c.a >= 0 &&
           c.a <= 1;
}

static void panel_free(plot_panel *p)
{
    for (size_t i = 0; i < p->count; i++) {
        free(p->items[i].x);
        free(p->items[i].y);
        free(p->items[i].label);
    }
    free(p->items);
    free(p->title);
    free(p->xlabel);
    free(p->ylabel);
}

plot_status plot_figure_create(const plot_figure_def *def, plot_figure **out, plot_error *err)
{
    assert(def && out);
    *out = NULL;
    if (def->width_px < 64 || def->width_px > 16384 || def->height_px < 64 ||
        def->height_px > 16384)
        return plot_fail(err, PLOT_ERR_ARGUMENT, "figure size %d x %d px is outside 64..16384 px",
                         def->width_px, def->height_px);
    if (def->rows < 1 || def->rows > 16 || def->cols < 1 || def->cols > 16)
        return plot_fail(err, PLOT_ERR_ARGUMENT, "panel grid %d x %d is outside 1..16", def->rows,
                         def->cols);
    if (!(def->font_size_px >= 4.0 && def->font_size_px <= 200.0))
        return plot_fail(err, PLOT_ERR_ARGUMENT, "font size %g px is outside 4..200 px",
                         def->font_size_px);
    if (!color_valid(def->background))
        return plot_fail(err, PLOT_ERR_ARGUMENT, "background colour outside [0, 1]");

    plot_figure *fig = calloc(1, sizeof *fig);
    if (!fig) return plot_fail(err, PLOT_ERR_MEMORY, "out of memory creating a figure");
    fig->def = *def;
    fig->panel_count = def->rows * def->cols;
    fig->panels = calloc((size_t)fig->panel_count, sizeof *fig->panels);
    bool ok = fig->panels != NULL;
    fig->title = plot_dup_str(def->title, &ok);
    fig->def.title = fig->title;
    if (!ok) {
        plot_figure_destroy(fig);
        return plot_fail(err, PLOT_ERR_MEMORY, "out of memory creating a figure");
    }
    for (int i = 0; i < fig->panel_count; i++) fig->panels[i].def = plot_panel_def_default();
    *out = fig;
    return PLOT_OK;
}

void plot_figure_destroy(plot_figure *fig)
{
    if (!fig) return;
    if (fig->panels)
        for (int i = 0; i < fig->panel_count; i++) panel_free(&fig->panels[i]);
    free(fig->panels);
    plot_table_free(fig->table);
    free(fig->title);
    free(fig);
}

static plot_status check_axis(plot_figure *fig, plot_error *err, int panel, const char *name,
                              const plot_axis_def *a)
{
    if ((a->fix_min && !isfinite(a->min)) || (a->fix_max && !isfinite(a->max)))
        return plot_fig_fail(fig, err, PLOT_ERR_ARGUMENT,
                             "panel %d: fixed %s range end is not finite", panel, name);
    if (a->fix_min && a->fix_max &&
        !(a->max - a->min >= 1e-9 * fmax(fabs(a->min), fabs(a->max)) && a->min < a->max))
        return plot_fig_fail(fig, err, PLOT_ERR_ARGUMENT,
                             "panel %d: fixed %s range %g..%g is empty", panel, name, a->min,
                             a->max);
    if (!(a->pad >= 0.0 && a->pad <= 1.0))
        return plot_fig_fail(fig, err, PLOT_ERR_ARGUMENT, "panel %d: %s pad %g is outside 0..1",
                             panel, name, a->pad);
    if (a->tick_target < 0 || a->tick_target > PLOT_TICK_TARGET_MAX)
        return plot_fig_fail(fig, err, PLOT_ERR_ARGUMENT,
                             "panel %d: %s tick target %d is outside 0..%d", panel, name,
                             a->tick_target, PLOT_TICK_TARGET_MAX);
    return PLOT_OK;
}

plot_status plot_panel_setup(plot_figure *fig, int panel, const plot_panel_def *def)
{
    assert(fig && def && panel >= 0 && panel < fig->panel_count);
    if (fig->err.status != PLOT_OK) return fig->err.status;
    plot_status st = check_axis(fig, NULL, panel, "x", &def->x);
    if (st == PLOT_OK) st = check_axis(fig, NULL, panel, "y", &def->y);
    if (st != PLOT_OK) return st;
    plot_panel *p = &fig->panels[panel];
    bool ok = true;
    char *title = plot_dup_str(def->title, &ok);
    char *xl = plot_dup_str(def->x.label, &ok);
    char *yl = plot_dup_str(def->y.label, &ok);
    if (!ok) {
        free(title);
        free(xl);
        free(yl);
        return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory setting up panel %d",
                             panel);
    }
    free(p->title);
    free(p->xlabel);
    free(p->ylabel);
    p->title = title;
    p->xlabel = xl;
    p->ylabel = yl;
    p->def = *def;
    p->def.title = title;
    p->def.x.label = xl;
    p->def.y.label = yl;
    fig->laid_out = false;
    return PLOT_OK;
}

/* Appends a zeroed item; NULL when out of memory. */
static plot_item *push_item(plot_panel *p)
{
    if (p->count == p->cap) {
        size_t cap = p->cap ? 2 * p->cap : 8;
        plot_item *items = realloc(p->items, cap * sizeof *items);
        if (!items) return NULL;
        p->items = items;
        p->cap = cap;
    }
    plot_item *it = &p->items[p->count++];
    memset(it, 0, sizeof *it);
    return it;
}

static void pop_item(plot_panel *p)
{
    plot_item *it = &p->items[--p->count];
    free(it->x);
    free(it->y);
    free(it->label);
}

static plot_status check_series_style(plot_figure *fig, int panel, const plot_series_def *d)
{
    if (!color_valid(d->color))
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT, "panel %d: colour outside [0, 1]",
                             panel);
    if (!(d->line_width_px >= 0.0 && d->line_width_px <= 100.0) ||
        !(d->marker_size_px >= 0.0 && d->marker_size_px <= 200.0))
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT,
                             "panel %d: line width %g or marker size %g px out of range", panel,
                             d->line_width_px, d->marker_size_px);
    if ((unsigned)d->dash >= PLOT_DASH_COUNT || (unsigned)d->marker >= PLOT_MARKER_COUNT)
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT, "panel %d: unknown dash or marker",
                             panel);
    return PLOT_OK;
}

plot_status plot_add_series(plot_figure *fig, int panel, const plot_series_def *def)
{
    assert(fig && def && panel >= 0 && panel < fig->panel_count);
    if (fig->err.status != PLOT_OK) return fig->err.status;
    if (def->count < 1 || !def->x || !def->y)
        return plot_fig_fail(fig, NULL, PLOT_ERR_DATA, "panel %d: series '%s' has no points", panel,
                             def->label ? def->label : "");
    for (size_t i = 0; i < def->count; i++)
        if (isinf(def->x[i]) || isinf(def->y[i]))
            return plot_fig_fail(fig, NULL, PLOT_ERR_DATA,
                                 "panel %d: series '%s' point %zu is infinite", panel,
                                 def->label ? def->label : "", i);
    plot_status st = check_series_style(fig, panel, def);
    if (st != PLOT_OK) return st;
    plot_panel *p = &fig->panels[panel];
    plot_item *it = push_item(p);
    if (!it) return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding a series");
    bool ok = true;
    it->kind = PLOT_ITEM_SERIES;
    it->count = def->count;
    it->x = dup_array(def->x, def->count, &ok);
    it->y = dup_array(def->y, def->count, &ok);
    it->label = plot_dup_str(def->label, &ok);
    it->series = *def;
    it->series.x = it->series.y = NULL;
    it->series.label = NULL;
    if (!ok) {
        pop_item(p);
        return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding a series");
    }
    fig->laid_out = false;
    return PLOT_OK;
}

plot_status plot_add_fill(plot_figure *fig, int panel, const plot_fill_def *def)
{
    assert(fig && def && panel >= 0 && panel < fig->panel_count);
    if (fig->err.status != PLOT_OK) return fig->err.status;
    if (def->count < 3 || !def->x || !def->y)
        return plot_fig_fail(fig, NULL, PLOT_ERR_DATA,
                             "panel %d: fill '%s' needs at least 3 vertices", panel,
                             def->label ? def->label : "");
    for (size_t i = 0; i < def->count; i++)
        if (!isfinite(def->x[i]) || !isfinite(def->y[i]))
            return plot_fig_fail(fig, NULL, PLOT_ERR_DATA,
                                 "panel %d: fill '%s' vertex %zu is not finite", panel,
                                 def->label ? def->label : "", i);
    if (!color_valid(def->color) || !color_valid(def->edge_color) ||
        !(def->edge_width_px >= 0.0 && def->edge_width_px <= 100.0) ||
        (unsigned)def->edge_dash >= PLOT_DASH_COUNT)
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT, "panel %d: fill style out of range",
                             panel);
    plot_panel *p = &fig->panels[panel];
    plot_item *it = push_item(p);
    if (!it) return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding a fill");
    bool ok = true;
    it->kind = PLOT_ITEM_FILL;
    it->count = def->count;
    it->x = dup_array(def->x, def->count, &ok);
    it->y = dup_array(def->y, def->count, &ok);
    it->label = plot_dup_str(def->label, &ok);
    it->fill = *def;
    it->fill.x = it->fill.y = NULL;
    it->fill.label = NULL;
    if (!ok) {
        pop_item(p);
        return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding a fill");
    }
    fig->laid_out = false;
    return PLOT_OK;
}

plot_status plot_add_refline(plot_figure *fig, int panel, const plot_refline_def *def)
{
    assert(fig && def && panel >= 0 && panel < fig->panel_count);
    if (fig->err.status != PLOT_OK) return fig->err.status;
    if (!isfinite(def->value))
        return plot_fig_fail(fig, NULL, PLOT_ERR_DATA,
                             "panel %d: reference line '%s' value is not finite", panel,
                             def->label ? def->label : "");
    if (!color_valid(def->color) || !(def->line_width_px > 0.0 && def->line_width_px <= 100.0) ||
        (unsigned)def->dash >= PLOT_DASH_COUNT ||
        (def->orient != PLOT_HORIZONTAL && def->orient != PLOT_VERTICAL))
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT,
                             "panel %d: reference line style out of range", panel);
    plot_panel *p = &fig->panels[panel];
    plot_item *it = push_item(p);
    if (!it) return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding a line");
    bool ok = true;
    it->kind = PLOT_ITEM_REFLINE;
    it->label = plot_dup_str(def->label, &ok);
    it->ref = *def;
    it->ref.label = NULL;
    if (!ok) {
        pop_item(p);
        return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding a line");
    }
    fig->laid_out = false;
    return PLOT_OK;
}

plot_status plot_add_text(plot_figure *fig, int panel, const plot_text_def *def)
{
    assert(fig && def && panel >= 0 && panel < fig->panel_count);
    if (fig->err.status != PLOT_OK) return fig->err.status;
    if (!def->text)
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT, "panel %d: annotation without text",
                             panel);
    if (!isfinite(def->x) || !isfinite(def->y))
        return plot_fig_fail(fig, NULL, PLOT_ERR_DATA,
                             "panel %d: annotation '%s' point is not finite", panel, def->text);
    if (!color_valid(def->color) || !(def->size_scale > 0.1 && def->size_scale <= 10.0) ||
        !(def->offset_px >= 0.0 && def->offset_px <= 500.0) ||
        (unsigned)def->anchor > PLOT_ANCHOR_CENTER)
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT,
                             "panel %d: annotation '%s' style out of range", panel, def->text);
    plot_panel *p = &fig->panels[panel];
    plot_item *it = push_item(p);
    if (!it) return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding an annotation");
    bool ok = true;
    it->kind = PLOT_ITEM_TEXT;
    it->label = plot_dup_str(def->text, &ok);
    it->text = *def;
    it->text.text = NULL;
    if (!ok) {
        pop_item(p);
        return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding an annotation");
    }
    fig->laid_out = false;
    return PLOT_OK;
}

plot_status plot_add_legend_entry(plot_figure *fig, int panel, const char *label,
                                  const plot_series_def *line, const plot_fill_def *fill)
{
    assert(fig && panel >= 0 && panel < fig->panel_count);
    if (fig->err.status != PLOT_OK) return fig->err.status;
    if (!label || (!line && !fill))
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT,
                             "panel %d: a legend entry needs a label and a style", panel);
    if (line) {
        plot_status st = check_series_style(fig, panel, line);
        if (st != PLOT_OK) return st;
    } else if (!color_valid(fill->color) || !color_valid(fill->edge_color) ||
               !(fill->edge_width_px >= 0.0 && fill->edge_width_px <= 100.0) ||
               (unsigned)fill->edge_dash >= PLOT_DASH_COUNT) {
        return plot_fig_fail(fig, NULL, PLOT_ERR_ARGUMENT,
                             "panel %d: legend entry '%s' fill style out of range", panel, label);
    }
    plot_panel *p = &fig->panels[panel];
    plot_item *it = push_item(p);
    if (!it)
        return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding a legend entry");
    bool ok = true;
    it->kind = PLOT_ITEM_LEGEND;
    it->label = plot_dup_str(label, &ok);
    if (fill) {
        it->legend_fill = true;
        it->fill = *fill;
        it->fill.x = it->fill.y = NULL;
        it->fill.label = NULL;
    } else {
        it->series = *line;
        it->series.x = it->series.y = NULL;
        it->series.label = NULL;
    }
    if (!ok) {
        pop_item(p);
        return plot_fig_fail(fig, NULL, PLOT_ERR_MEMORY, "out of memory adding a legend entry");
    }
    fig->laid_out = false; /* a figure legend row may grow */
    return PLOT_OK;
}

bool plot_item_in_legend(const plot_item *it)
{
    return it->label && (it->kind == PLOT_ITEM_SERIES || it->kind == PLOT_ITEM_FILL ||
                         it->kind == PLOT_ITEM_LEGEND);
}
