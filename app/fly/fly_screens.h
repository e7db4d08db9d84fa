/* fly_screens.h: the window's whole-screen pictures, drawn with cairo into a B, G, R, A pixel
 * buffer the size of the window (then render_draw_picture shows it): a message (the briefing,
 * the ghost being solved, with its progress), the calibration steps with the joystick's axes,
 * and the debrief after a touchdown (the debrief figure, the verdict and touchdown figures, the
 * keys). No SDL: the cockpit model draws them, on its thread or its background job's (each
 * picture its own buffer). Sizes in pixels; text in
 * DejaVu Sans as the HUD's. Nothing here keeps state; errors come back as -1 with msg.
 */
#ifndef AUTOROT_APP_FLY_SCREENS_H
#define AUTOROT_APP_FLY_SCREENS_H

#include <stddef.h>
#include <stdint.h>

#include <stdbool.h>

typedef struct fly_picture {
    uint8_t *px;
    int width, height, stride;
} fly_picture;

#define FLY_SCREEN_LINE 200 /* a line of text on a picture, with its NUL */

/* Splits text at spaces into lines of at most width characters ('\n' breaks one too), up to max
 * lines. Returns how many. */
int fly_screen_wrap(const char *text, int width, char lines[][FLY_SCREEN_LINE], int max);

/* A title and up to 8 lines, centred on a dark background. */
void fly_screen_message(fly_picture *p, const char *title, const char *const *lines, int n);

/* The same with a progress bar under the lines (progress 0 to 1; below 0: no bar) and a line of
 * keys at the bottom (NULL: none): the solving screens. */
void fly_screen_progress(fly_picture *p, const char *title, const char *const *lines, int n,
                         double progress, const char *keys);

/* A page of text with a table: a title (coloured by title_mark: 1 green, 0 red, -1 white),
 * lines under it, the table (a heading row, then rows of up to FLY_PAGE_COLUMNS cells, each
 * column from col_x, a fraction of the width, and clipped at the next; a row's first cell
 * coloured by its mark as the title), notes under it and the keys at the bottom: a lesson's
 * briefing and its graded debrief. Everything shrinks to fit the picture's height. */
#define FLY_PAGE_COLUMNS 4
typedef struct fly_page_row {
    const char *cell[FLY_PAGE_COLUMNS]; /* NULL: empty */
    int mark;
} fly_page_row;
typedef struct fly_page {
    const char *title;
    int title_mark;
    const char *const *lines;
    int n_lines;
    const char *head[FLY_PAGE_COLUMNS];
    double col_x[FLY_PAGE_COLUMNS];
    const fly_page_row *rows;
    int n_rows;
    const char *const *notes;
    int n_notes;
    const char *keys; /* NULL: none */
} fly_page;
void fly_screen_page(fly_picture *p, const fly_page *v);

/* A calibration step: the instruction, the joystick's axes as bars (raw -32768..32767, with the
 * travel seen in this step from lo to hi), the axis it has picked marked. */
typedef struct fly_calibration_view {
    const char *device;
    const char *step;        /* "1 of 4: the collective" */
    const char *instruction; /* what to do */
    const char *status;      /* what it has found, or what is wrong */
    int axes;
    const int *raw, *lo, *hi; /* per axis */
    int picked;               /* -1: none */
} fly_calibration_view;
void fly_screen_calibration(fly_picture *p, const fly_calibration_view *v);

/* Draws a figure at width x height into B, G, R, A pixels (debrief_figure_draw and
 * flare_debrief_figure_draw have this shape, with their definition as ctx). */
typedef int (*fly_figure_draw)(const void *ctx, int width, int height, uint8_t *bgra, int stride,
                               char *msg, size_t msg_size);

/* A debrief page: the figure over most of the window and a band of text below it (up to 7
 * lines: the verdict, the touchdown, the flare, the keys). Returns 0, or -1 with msg (the
 * band is drawn anyway). */
int fly_screen_figure(fly_picture *p, fly_figure_draw draw, const void *ctx,
                      const char *const *lines, int n, char *msg, size_t msg_size);

#endif
