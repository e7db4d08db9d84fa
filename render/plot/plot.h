/* plot.h: a small chart layer for report-quality figures, drawn with cairo to PNG or SVG.
 *
 * A plot_figure holds one or more panels in a grid (rows x cols); with share_x the panels of a
 * column share one x range and only the bottom one shows x tick labels and the x label (stacked
 * time histories). Each panel has two axes with "nice" 1-2-5 ticks, an optional grid, a title
 * and a legend, and holds items drawn in this order: fills (translucent polygons), reference
 * lines, series (lines and markers), text annotations. Ranges are automatic (the data, padded
 * without crossing zero, snapped outward to a tick) unless fixed per end.
 *
 * Units: data are in whatever unit the axis label says (the caller converts with
 * sim/model/units.h). Sizes, widths and offsets are in pixels of the PNG; an SVG uses the same
 * numbers as points. Colours are sRGB components in [0, 1] with alpha.
 *
 * Text accepts a small markup: "_{..}" subscript, "^{..}" superscript, "\bar{..}" overbar,
 * and "\\", "\_", "\^", "\{", "\}" for the literal characters. A "_" or "^" not followed by
 * "{" is literal. Text is UTF-8 (Greek letters are in the default DejaVu Sans font).
 *
 * Ownership: a figure copies every array and string it is given; the caller's memory need not
 * outlive the call. plot_figure_destroy frees everything. A figure is not thread-safe; distinct
 * figures may be used from distinct threads. cairo keeps its font caches for the life of the
 * process; under a leak checker call cairo_debug_reset_static_data() before exit.
 *
 * Errors: every function that can fail at run time returns a plot_status; create, layout and
 * write also fill an optional plot_error. A failure while building (a bad definition, bad
 * data, no memory) is kept in the figure (sticky, as cairo does): later calls return it,
 * plot_figure_status gives its message and plot_figure_write reports it, so a caller may build
 * a figure and check only the final write. Write errors (a file, cairo) are not sticky: the
 * same figure may be written again elsewhere. Misuse (NULL figure, bad panel index) asserts.
 * Nothing here prints or exits.
 *
 * Output: plot_figure_write chooses the format by the extension (".png" or ".svg", any case;
 * anything else is PLOT_ERR_FORMAT), writes a temporary file beside the target and renames it
 * into place; on error the temporary file is removed and the target is untouched. The same
 * figure gives the same bytes every time (no timestamps; fonts from the same installation).
 * The SVG draws text as glyph outlines (exact look everywhere) and adds an invisible text layer
 * (<text> elements with fill-opacity 0) so that the words can be searched and selected.
 */
#ifndef AUTOROT_PLOT_H
#define AUTOROT_PLOT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Status codes, from one table: X(name, description). */
#define PLOT_STATUS_TABLE(X)                                                                       \
    X(PLOT_OK, "ok")                                                                               \
    X(PLOT_ERR_ARGUMENT, "invalid argument")                                                       \
    X(PLOT_ERR_DATA, "invalid data")                                                               \
    X(PLOT_ERR_MEMORY, "out of memory")                                                            \
    X(PLOT_ERR_FORMAT, "unsupported output format")                                                \
    X(PLOT_ERR_IO, "file error")                                                                   \
    X(PLOT_ERR_CAIRO, "cairo error")

typedef enum plot_status {
#define PLOT_STATUS_ENUM_(name, text) name,
    PLOT_STATUS_TABLE(PLOT_STATUS_ENUM_)
#undef PLOT_STATUS_ENUM_
} plot_status;

#define PLOT_ERROR_MESSAGE_MAX 512

typedef struct plot_error {
    plot_status status;
    char message[PLOT_ERROR_MESSAGE_MAX]; /* one sentence, names the file or field */
} plot_error;

/* "PLOT_ERR_IO" and so on; never NULL. */
const char *plot_status_name(plot_status status);

/* ---- Colours, dashes, markers -------------------------------------------------------------- */

typedef struct plot_color {
    double r, g, b, a; /* sRGB in [0, 1]; a = 1 opaque */
} plot_color;

plot_color plot_rgb(double r, double g, double b);
plot_color plot_rgba(double r, double g, double b, double a);
plot_color plot_with_alpha(plot_color c, double a);

/* The series palette: Okabe & Ito's eight colours for colour-blind readers, ordered so that
 * neighbours differ in grey level too (black, blue, orange, bluish green, vermillion, sky blue,
 * reddish purple, yellow). Index wraps. Pair with plot_series_dash() for greyscale print. */
#define PLOT_PALETTE_SIZE 8
plot_color plot_palette(int index);

typedef enum plot_dash {
    PLOT_DASH_SOLID = 0,
    PLOT_DASH_DASHED,
    PLOT_DASH_DOTTED,
    PLOT_DASH_DASHDOT,
    PLOT_DASH_LONGDASH,
    PLOT_DASH_COUNT
} plot_dash;

/* The dash that goes with palette entry index (solid, dashed, dash-dot, dotted, long dash...). */
plot_dash plot_series_dash(int index);

typedef enum plot_marker {
    PLOT_MARKER_NONE = 0,
    PLOT_MARKER_CIRCLE,
    PLOT_MARKER_SQUARE,
    PLOT_MARKER_TRIANGLE,
    PLOT_MARKER_DIAMOND,
    PLOT_MARKER_CROSS, /* x */
    PLOT_MARKER_PLUS,  /* + */
    PLOT_MARKER_COUNT
} plot_marker;

/* ---- Ticks --------------------------------------------------------------------------------- */

#define PLOT_TICKS_MAX       64
#define PLOT_TICK_TARGET_MAX 40 /* at most 40 * sqrt(2) + 1 ticks: they always fit */

typedef struct plot_ticks {
    double step; /* 1, 2 or 5 times a power of ten */
    int count;   /* ticks in [lo, hi] */
    double value[PLOT_TICKS_MAX];
    int decimals; /* digits after the point that label every tick exactly */
} plot_ticks;

/* Nice ticks for [lo, hi] (lo < hi, both finite) with about `target` intervals (1..40): the
 * step is the 1-2-5 multiple of a power of ten closest to (hi - lo) / target in ratio, and the
 * ticks are the multiples of the step within [lo, hi] (with a tolerance of 1e-9 step). Values
 * are computed as integer multiples of the step, so 0.1 * 3 prints as 0.3. Returns
 * PLOT_ERR_ARGUMENT for a bad range or target, or a range narrower than 1e-10 of its
 * magnitude. */
plot_status plot_nice_ticks(double lo, double hi, int target, plot_ticks *out);

/* Formats value with `decimals` digits, never "-0". Returns buf. */
const char *plot_format_tick(double value, int decimals, char *buf, size_t size);

/* ---- Figure -------------------------------------------------------------------------------- */

typedef struct plot_figure plot_figure;

typedef enum plot_legend_pos {
    PLOT_LEGEND_AUTO = 0, /* the inside corner that covers the fewest data */
    PLOT_LEGEND_NONE,
    PLOT_LEGEND_UPPER_RIGHT,
    PLOT_LEGEND_UPPER_LEFT,
    PLOT_LEGEND_LOWER_RIGHT,
    PLOT_LEGEND_LOWER_LEFT,
    PLOT_LEGEND_FIGURE_TOP /* a row under the figure title, shared by all panels */
} plot_legend_pos;

typedef struct plot_figure_def {
    int width_px, height_px; /* 64..16384; default 1200 x 800 */
    int rows, cols;          /* panel grid, 1..16 each; default 1 x 1 */
    bool share_x;            /* panels of a column share the x range and the bottom x labels */
    const char *title;       /* figure title or NULL */
    double font_size_px;     /* base size of tick and axis labels; default 15 */
    plot_color background;   /* default white */
} plot_figure_def;

plot_figure_def plot_figure_def_default(void);

/* Makes a figure with rows*cols empty panels (index = row * cols + col). */
plot_status plot_figure_create(const plot_figure_def *def, plot_figure **out, plot_error *err);
void plot_figure_destroy(plot_figure *fig);

/* The figure's first error (PLOT_OK if none), copied into err if given. */
plot_status plot_figure_status(const plot_figure *fig, plot_error *err);

typedef struct plot_axis_def {
    const char *label; /* with its unit, e.g. "Height (ft)"; NULL for none */
    double min, max;   /* used where fix_min / fix_max */
    bool fix_min, fix_max;
    double pad;      /* automatic ends: fraction of the data span added; default 0.04 */
    bool snap;       /* automatic ends snap outward to a tick; default true */
    int tick_target; /* about this many intervals; 0 = from the panel size */
    bool hide_tick_labels;
} plot_axis_def;

typedef struct plot_panel_def {
    const char *title; /* panel title or NULL */
    plot_axis_def x, y;
    bool grid; /* light grid lines at the ticks; default true */
    plot_legend_pos legend;
    bool hidden; /* an empty cell of the grid: not drawn, its items ignored */
} plot_panel_def;

plot_panel_def plot_panel_def_default(void);

/* Sets the axes, title, grid and legend of a panel (a panel without it has defaults). With
 * share_x, the x axis of the top panel of each column governs the column. */
plot_status plot_panel_setup(plot_figure *fig, int panel, const plot_panel_def *def);

/* ---- Items --------------------------------------------------------------------------------- */

typedef struct plot_series_def {
    const double *x, *y;  /* count points; a NaN in x or y breaks the line (a gap) */
    size_t count;         /* >= 1 */
    const char *label;    /* legend entry or NULL */
    plot_color color;     /* default black */
    double line_width_px; /* 0 = markers only; default 2 */
    plot_dash dash;
    plot_marker marker;    /* default none */
    double marker_size_px; /* default 8 */
    bool marker_open;      /* outline only, with a white centre */
    size_t marker_every;   /* a marker at every n-th point; 0 or 1 = all */
} plot_series_def;

plot_series_def plot_series_def_default(void);

/* Adds a line and/or markers. Infinite values are PLOT_ERR_DATA. */
plot_status plot_add_series(plot_figure *fig, int panel, const plot_series_def *def);

typedef struct plot_fill_def {
    const double *x, *y; /* polygon vertices, closed automatically; finite; count >= 3 */
    size_t count;
    const char *label; /* legend entry or NULL */
    plot_color color;  /* fill, usually translucent; default grey at alpha 0.3 */
    plot_color edge_color;
    double edge_width_px; /* 0 = no edge; default 0 */
    plot_dash edge_dash;
    bool hatch; /* diagonal hatching in edge_color over the fill (for greyscale) */
} plot_fill_def;

plot_fill_def plot_fill_def_default(void);

plot_status plot_add_fill(plot_figure *fig, int panel, const plot_fill_def *def);

typedef enum plot_orient { PLOT_HORIZONTAL = 0, PLOT_VERTICAL } plot_orient;

typedef struct plot_refline_def {
    plot_orient orient;   /* horizontal: y = value; vertical: x = value */
    double value;         /* finite */
    const char *label;    /* drawn beside the line (right end / top) or NULL */
    plot_color color;     /* default dark grey */
    double line_width_px; /* default 1.5 */
    plot_dash dash;       /* default dashed */
    bool in_range;        /* the automatic range includes the value; default true */
} plot_refline_def;

plot_refline_def plot_refline_def_default(void);

plot_status plot_add_refline(plot_figure *fig, int panel, const plot_refline_def *def);

typedef enum plot_anchor {
    PLOT_ANCHOR_AUTO = 0, /* the side of the point where the text hits the fewest lines */
    PLOT_ANCHOR_NE,       /* text above right of the point */
    PLOT_ANCHOR_NW,
    PLOT_ANCHOR_SE,
    PLOT_ANCHOR_SW,
    PLOT_ANCHOR_E,
    PLOT_ANCHOR_W,
    PLOT_ANCHOR_N,
    PLOT_ANCHOR_S,
    PLOT_ANCHOR_CENTER
} plot_anchor;

typedef struct plot_text_def {
    double x, y;      /* data coordinates of the point; finite */
    const char *text; /* markup as above; not NULL */
    plot_anchor anchor;
    double offset_px;  /* gap between the point and the text; default 6 */
    bool dot;          /* draw a small dot at the point */
    plot_color color;  /* default black */
    double size_scale; /* relative to the figure font size; default 0.9 */
    bool box;          /* a white, translucent box behind the text; default true */
} plot_text_def;

plot_text_def plot_text_def_default(void);

plot_status plot_add_text(plot_figure *fig, int panel, const plot_text_def *def);

/* A legend entry with no data: a line/marker swatch (style from a series def) or, with
 * fill != NULL, a fill swatch. */
plot_status plot_add_legend_entry(plot_figure *fig, int panel, const char *label,
                                  const plot_series_def *line, const plot_fill_def *fill);

/* ---- Table ---------------------------------------------------------------------------------- */

/* A table under the panels, across the figure: an optional header row (bold) and body rows of
 * text cells (markup as above), the first column left-aligned, the others right-aligned; each
 * body row may begin with a line swatch (the style of the series the row describes), and a note
 * (wrapped to the figure's width) may follow in smaller text. The layout takes the table's
 * height from the bottom of the figure before it sizes the panels; a table too wide for the
 * figure is set in a smaller font (down to 60 %), then clipped. Setting a table again replaces
 * it. */
#define PLOT_TABLE_COLS_MAX 16
#define PLOT_TABLE_ROWS_MAX 16

typedef struct plot_table_def {
    int cols, rows;                /* 1..16 each (body rows) */
    const char *const *header;     /* cols strings, or NULL: no header row */
    const char *const *cells;      /* rows x cols strings, row-major; a NULL cell is empty */
    const plot_series_def *swatch; /* rows styles, or NULL: no swatches */
    const char *note;              /* text under the table, or NULL */
} plot_table_def;

plot_status plot_figure_set_table(plot_figure *fig, const plot_table_def *def);

/* ---- Layout and output ----------------------------------------------------------------------- */

/* Computes ranges, ticks and the panel rectangles (done by plot_figure_write too). */
plot_status plot_figure_layout(plot_figure *fig, plot_error *err);

/* The data-to-pixel transform of a laid-out panel: pixel (0, 0) is the top left corner of the
 * image, y grows downward. Returns false if the figure is not laid out. */
bool plot_panel_to_px(const plot_figure *fig, int panel, double x, double y, double *px,
                      double *py);

/* The panel's final axis ranges (after layout). Returns false if not laid out. */
bool plot_panel_range(const plot_figure *fig, int panel, double *xmin, double *xmax, double *ymin,
                      double *ymax);

/* Writes the figure to path (".png" or ".svg"), atomically. */
plot_status plot_figure_write(plot_figure *fig, const char *path, plot_error *err);

/* Draws the figure into a caller's pixels (B, G, R, A bytes in memory, top row first,
 * premultiplied, as cairo's ARGB32), whose size must be the figure's: for a window that shows
 * the figure. */
plot_status plot_figure_draw_pixels(plot_figure *fig, uint8_t *bgra, int width, int height,
                                    int stride_bytes, plot_error *err);

#endif
