/* plot_internal.h: the figure's private representation, shared by the plot_*.c files only.
 *
 * A figure owns its panels; a panel owns its items (copies of the caller's arrays and
 * strings). Layout fills the computed fields of each panel (ranges, ticks, rectangles in
 * pixels); rendering reads them. Nothing here is part of the public API.
 */
#ifndef AUTOROT_PLOT_INTERNAL_H
#define AUTOROT_PLOT_INTERNAL_H

#include "render/plot/plot.h"

#include <cairo.h>
#include <stdarg.h>

#define PLOT_FONT_FAMILY "DejaVu Sans"

typedef enum plot_item_kind {
    PLOT_ITEM_SERIES,
    PLOT_ITEM_FILL,
    PLOT_ITEM_REFLINE,
    PLOT_ITEM_TEXT,
    PLOT_ITEM_LEGEND /* legend-only entry */
} plot_item_kind;

typedef struct plot_item {
    plot_item_kind kind;
    double *x, *y; /* owned; series and fill */
    size_t count;
    char *label;            /* owned; legend label, refline label or annotation text */
    bool legend_fill;       /* PLOT_ITEM_LEGEND: fill swatch rather than line */
    plot_series_def series; /* style; pointers cleared */
    plot_fill_def fill;
    plot_refline_def ref;
    plot_text_def text;
} plot_item;

typedef struct plot_rect {
    double x, y, w, h; /* pixels, y down */
} plot_rect;

typedef struct plot_axis_state {
    double lo, hi;
    plot_ticks ticks;
} plot_axis_state;

typedef struct plot_panel {
    plot_panel_def def; /* strings point into the owned copies below */
    char *title, *xlabel, *ylabel;
    plot_item *items;
    size_t count, cap;
    /* Layout results. */
    plot_axis_state x, y;
    plot_rect area;
    bool show_x_ticks; /* false for inner panels of a shared column */
    double ylabel_x;   /* baseline of the rotated y label, aligned down a column */
} plot_panel;

/* Text with markup (plot_text.c). Sizes in pixels; y is the baseline. */
typedef struct plot_font {
    double size;
    bool bold;
} plot_font;

/* The table under the panels (plot_table.c); the layout fills the fields after the copies. */
typedef struct plot_table {
    int cols, rows;
    char **header;           /* cols strings or NULL */
    char **cells;            /* rows x cols, each owned (an empty string for a NULL cell) */
    plot_series_def *swatch; /* rows or NULL */
    char *note;
    /* Layout. */
    double top, height; /* pixels */
    plot_font font, head_font, note_font;
    double row_h, note_h, col_gap;
    double swatch_w, swatch_line_w; /* the swatch column and its line */
    double col_w[PLOT_TABLE_COLS_MAX];
    char **note_lines; /* wrapped, owned */
    int note_count;
} plot_table;

struct plot_figure {
    plot_figure_def def;
    plot_table *table; /* or NULL */
    char *title;
    plot_panel *panels;
    int panel_count;
    plot_error err; /* sticky first error */
    bool laid_out;
    double legend_row_top; /* figure legend: top y and height, 0 if none */
    double legend_row_h;
};

/* A copy of s (strdup is not C17; plot_figure.c). NULL stays NULL; *ok turns false when out of
 * memory. */
char *plot_dup_str(const char *s, bool *ok);

/* Errors (plot_error.c). Sets *err (if any) and returns status. */
plot_status plot_fail(plot_error *err, plot_status status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Records the first error in the figure and copies it to err. */
plot_status plot_fig_fail(plot_figure *fig, plot_error *err, plot_status status, const char *fmt,
                          ...) __attribute__((format(printf, 4, 5)));
void plot_copy_error(plot_error *dst, const plot_error *src);

/* A tick label as drawn: plot_format_tick with a typographic minus (plot_render.c). */
const char *plot_tick_label(double v, int decimals, char *buf, size_t size);

/* Ticks with a given step inside [lo, hi] (plot_ticks.c). */
void plot_ticks_with_step(double lo, double hi, double step, plot_ticks *out);

void plot_text_setup(cairo_t *cr);
double plot_text_width(cairo_t *cr, const char *markup, plot_font font);
void plot_text_vmetrics(cairo_t *cr, plot_font font, double *ascent, double *descent);
void plot_text_draw(cairo_t *cr, const char *markup, double x, double y, plot_font font);
/* The text without markup (sub/superscripts inline), into buf. */
void plot_text_plain(const char *markup, char *buf, size_t size);

/* A text drawn, remembered for the SVG text layer (plot_render.c fills, plot_output.c writes). */
typedef struct plot_text_record {
    double x, y;       /* baseline start, pixels */
    double size;       /* pixels */
    double rotate_deg; /* 0 or -90 */
    bool bold;
    char *plain; /* owned */
} plot_text_record;

typedef struct plot_text_layer {
    plot_text_record *items;
    size_t count, cap;
    bool failed; /* out of memory while recording */
} plot_text_layer;

void plot_text_layer_free(plot_text_layer *tl);

/* Rendering (plot_render.c): draws the laid-out figure on cr; records text into tl if given. */
plot_status plot_render(plot_figure *fig, cairo_t *cr, plot_text_layer *tl, plot_error *err);

/* Shared sizes (plot_layout.c), all derived from the figure's font size. */
typedef struct plot_metrics {
    double f; /* base font size */
    plot_font tick, label, title, fig_title, legend;
    double tick_len, gap, pad;
    double line_h; /* ascent + descent of the tick font */
    double legend_line_h, legend_swatch_w;
} plot_metrics;

void plot_metrics_get(const plot_figure *fig, cairo_t *cr, plot_metrics *m);

/* The figure-level legend (panels with PLOT_LEGEND_FIGURE_TOP), labels deduplicated. */
#define PLOT_FIGURE_LEGEND_MAX 64
size_t plot_figure_legend_items(const plot_figure *fig, const plot_item **out, size_t max);
double plot_figure_legend_entry_w(cairo_t *cr, const plot_metrics *m, const plot_item *it);

/* The table (plot_table.c): frees it; fits it to width (fonts, column widths, the wrapped note)
 * and returns its height in pixels. */
void plot_table_free(plot_table *t);
double plot_table_layout(plot_table *t, cairo_t *cr, const plot_metrics *m, double width);

/* Legend entries of a panel in add order (items with a label, not refline or text). */
bool plot_item_in_legend(const plot_item *it);

#endif
