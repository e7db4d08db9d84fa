/* hud.c: the head-up display, drawn with cairo over the 3D frame.
 *
 * Laid out on a 1280 x 720 design grid scaled by min(width/1280, height/720); panels anchor to
 * the corners of the actual image, so other aspect ratios keep every element on screen. Top
 * left: rotor-speed dial (green/yellow/red arcs from render_def) and the flight data (airspeed,
 * height, rate of descent, pitch). Top centre: time since the failure, engine state, warnings.
 * Top right: collective and cyclic bars with the ghost's positions marked in cyan. Bottom
 * right: the H-V inset. Top centre, under the warnings: the touchdown verdict once known. Left,
 * under the flight data, when the frame asks for it: the survivability gauge (E* from here, its
 * bands and words). Bottom left: the window's notices. Font:
 * DejaVu Sans (Debian fonts-dejavu-core) through cairo's toy text API. Centre, under the
 * time and warnings (and under the verdict when there is one): a lesson's callouts.
 *
 * The scale stops at 0.6 (smaller text would not read), where the layout still fits 640 x 360;
 * below that the compact HUD takes over (its own 320 x 180 grid, a quarter of the frame at
 * most: see "The compact HUD"). Text that would overflow its panel (a long notice, reason or
 * note) is drawn smaller or over more lines, never outside it; render_hud_layout_of records
 * where every panel and text went, for the tests. */
#include "render/render_internal.h"
#include "sim/model/units.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define HUD_FONT "DejaVu Sans"

typedef struct hud_rgb {
    double r, g, b;
} hud_rgb;

static const hud_rgb c_white = {1.0, 1.0, 1.0};
static const hud_rgb c_grey = {0.75, 0.78, 0.80};
static const hud_rgb c_green = {0.20, 0.85, 0.30};
static const hud_rgb c_yellow = {1.00, 0.82, 0.10};
static const hud_rgb c_red = {0.95, 0.18, 0.15};
static const hud_rgb c_cyan = {0.20, 0.80, 1.00};
static const hud_rgb c_orange = {1.00, 0.50, 0.08};

void render_hud_format(const render_frame *f, render_hud_text *o)
{
    const render_hud *h = &f->hud;
    memset(o, 0, sizeof *o);
#define FMT(field, cond, ...)                                                                      \
    do {                                                                                           \
        if (cond)                                                                                  \
            snprintf(o->field, sizeof o->field, __VA_ARGS__);                                      \
        else                                                                                       \
            snprintf(o->field, sizeof o->field, "---");                                            \
    } while (0)
    FMT(rotor, isfinite(h->rotor_speed_ratio), "%.0f %%", 100.0 * h->rotor_speed_ratio);
    FMT(airspeed, isfinite(h->airspeed_mps), "%.0f kt", units_kt(h->airspeed_mps));
    FMT(height, isfinite(h->height_m), "%.0f ft", units_ft(h->height_m));
    /* Rate of descent to the nearest 10 ft/min, as a vertical speed indicator reads. */
    FMT(descent, isfinite(h->descent_rate_mps), "%.0f ft/min",
        10.0 * round(units_fpm(h->descent_rate_mps) / 10.0) + 0.0);
    FMT(pitch, isfinite(h->pitch_rad), "%+.1f\xc2\xb0", units_deg(h->pitch_rad));
    FMT(time, isfinite(f->time_since_failure_s), "T%+.1f s", f->time_since_failure_s);
    /* After a simulated failure the engine idles: the needles split until they join again. */
    const bool split =
        h->engine_speed_ratio > 0.0 && fabs(h->engine_speed_ratio - h->rotor_speed_ratio) > 0.01;
    snprintf(o->engine, sizeof o->engine, "%s",
             !f->engine_failed             ? "ENGINE ON"
             : h->engine_speed_ratio > 0.0 ? (split ? "ENGINE IDLE" : "ENGINE ON")
                                           : "ENGINE OUT");
    FMT(collective, isfinite(h->collective), "%.0f %%", 100.0 * h->collective);
    if (!isfinite(h->cyclic))
        snprintf(o->cyclic, sizeof o->cyclic, "---");
    else if (fabs(h->cyclic) < 0.005)
        snprintf(o->cyclic, sizeof o->cyclic, "0 %%");
    else
        snprintf(o->cyclic, sizeof o->cyclic, "%.0f %% %s", 100.0 * fabs(h->cyclic),
                 h->cyclic > 0.0 ? "AFT" : "FWD");
#undef FMT
    static const char *const verdicts[] = {"", "SAFE", "HARD", "CRASH"};
    int v = (int)h->verdict;
    snprintf(o->verdict, sizeof o->verdict, "%s", (v >= 0 && v <= 3) ? verdicts[v] : "");
    /* The gauge: a number only from a current plan (never a stale one). */
    const bool num = (h->gauge == RENDER_GAUGE_LIVE || h->gauge == RENDER_GAUGE_HELD) &&
                     isfinite(h->gauge_e_star);
    if (h->gauge == RENDER_GAUGE_OFF) return;
    if (num)
        snprintf(o->gauge, sizeof o->gauge, "E* %.2f", h->gauge_e_star);
    else
        snprintf(o->gauge, sizeof o->gauge, "E* ---");
    const char *words = "", *note = "";
    switch (h->gauge) {
    case RENDER_GAUGE_LIVE:
        if (!num) {
            words = "E* UNKNOWN", note = "no current plan";
        } else if (h->gauge_e_star > 1.0) {
            words = "NO SAFE LANDING LEFT", note = "ghost: the softest touchdown";
        } else if (h->gauge_e_star > RENDER_GAUGE_AMBER_FROM) {
            words = "SAFE LANDING: LITTLE MARGIN", note = "fly the ghost's controls";
        } else {
            words = "SAFE LANDING EXISTS", note = "the ghost flies it from here";
        }
        break;
    case RENDER_GAUGE_HELD:
        words = "LAST PLAN KEPT", note = "too low to re-plan: flare";
        break;
    case RENDER_GAUGE_UNKNOWN:
    default:
        words = "E* UNKNOWN", note = h->gauge_failed ? "the re-plan failed" : "no current plan";
        break;
    }
    snprintf(o->gauge_words, sizeof o->gauge_words, "%s", words);
    snprintf(o->gauge_note, sizeof o->gauge_note, "%s", note);
}

static void set_rgb(cairo_t *cr, hud_rgb c, double a)
{
    cairo_set_source_rgba(cr, c.r, c.g, c.b, a);
}

/* ---- The layout's record (render_hud_layout_of: what was drawn where, for the tests) -------- */

/* The record rides on the cairo context as its user data under this key (a constant: only its
 * address is used). */
static const cairo_user_data_key_t layout_key;

static render_hud_layout *layout_of(cairo_t *cr)
{
    return cairo_get_user_data(cr, &layout_key);
}

/* The box (user units) in device pixels. */
static render_hud_box device_box(cairo_t *cr, double x, double y, double w, double h)
{
    double x0 = x, y0 = y, x1 = x + w, y1 = y + h;
    cairo_user_to_device(cr, &x0, &y0);
    cairo_user_to_device(cr, &x1, &y1);
    return (render_hud_box){x0, y0, x1 - x0, y1 - y0};
}

static void record_panel(cairo_t *cr, double x, double y, double w, double h)
{
    render_hud_layout *l = layout_of(cr);
    if (l && l->n_panels < RENDER_HUD_LAYOUT_MAX)
        l->panels[l->n_panels++] = device_box(cr, x, y, w, h);
}

/* A translucent dark panel with rounded corners of radius r. */
static void panel_r(cairo_t *cr, double x, double y, double w, double h, double r)
{
    record_panel(cr, x, y, w, h);
    cairo_new_sub_path(cr);
    cairo_arc(cr, x + w - r, y + r, r, -0.5 * UNITS_PI, 0.0);
    cairo_arc(cr, x + w - r, y + h - r, r, 0.0, 0.5 * UNITS_PI);
    cairo_arc(cr, x + r, y + h - r, r, 0.5 * UNITS_PI, UNITS_PI);
    cairo_arc(cr, x + r, y + r, r, UNITS_PI, 1.5 * UNITS_PI);
    cairo_close_path(cr);
    cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.50);
    cairo_fill(cr);
}

static void panel(cairo_t *cr, double x, double y, double w, double h)
{
    panel_r(cr, x, y, w, h, 10.0);
}

enum { AL_LEFT, AL_CENTER, AL_RIGHT };

/* Text with its baseline at y, aligned at x; a thin dark outline keeps it legible on sky. */
static void text(cairo_t *cr, double x, double y, double size, bool bold, int align, hud_rgb c,
                 const char *s)
{
    cairo_select_font_face(cr, HUD_FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    double x0 = x;
    if (align == AL_CENTER) x0 = x - 0.5 * e.x_advance;
    if (align == AL_RIGHT) x0 = x - e.x_advance;
    set_rgb(cr, c, 1.0);
    cairo_move_to(cr, x0, y);
    cairo_show_text(cr, s);
    render_hud_layout *l = layout_of(cr);
    if (l && l->n_texts < RENDER_HUD_LAYOUT_MAX && s[0]) {
        l->texts[l->n_texts] = device_box(cr, x0 + e.x_bearing, y + e.y_bearing, e.width, e.height);
        snprintf(l->text[l->n_texts++], sizeof l->text[0], "%s", s);
    }
}

/* text() at size, or smaller so that it is at most max_w wide (a notice, a reason, a note). */
static void text_fit(cairo_t *cr, double x, double y, double size, bool bold, int align, hud_rgb c,
                     const char *s, double max_w)
{
    cairo_select_font_face(cr, HUD_FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    /* The width is nearly proportional to the size (hinting rounds it): measured again. */
    for (int i = 0; i < 4; i++) {
        cairo_set_font_size(cr, size);
        cairo_text_extents_t e;
        cairo_text_extents(cr, s, &e);
        const double w = fmax(e.x_advance, e.x_bearing + e.width);
        if (w <= max_w || w <= 0.0) break;
        size *= 0.99 * max_w / w;
    }
    text(cr, x, y, size, bold, align, c, s);
}

/* s over up to max_lines lines of at most max_w (whole words; the last line takes what is left,
 * drawn smaller when it must), the first baseline at y, line_h apart. */
static void text_wrap(cairo_t *cr, double x, double y, double size, bool bold, int align, hud_rgb c,
                      const char *s, double max_w, double line_h, int max_lines)
{
    cairo_select_font_face(cr, HUD_FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    char line[2 * RENDER_NOTICE_LEN];
    const char *p = s;
    for (int n = 0; *p && n < max_lines; n++) {
        /* The longest run of whole words that fits (at least one word). */
        size_t best = 0;
        for (size_t k = 1; p[k - 1]; k++) {
            if (p[k] != ' ' && p[k] != '\0') continue;
            snprintf(line, sizeof line, "%.*s", (int)k, p);
            cairo_text_extents_t e;
            cairo_text_extents(cr, line, &e);
            if (e.x_advance > max_w && best > 0) break;
            best = k;
            if (!p[k]) break;
        }
        if (n == max_lines - 1) best = strlen(p);
        snprintf(line, sizeof line, "%.*s", (int)best, p);
        text_fit(cr, x, y + line_h * n, size, bold, align, c, line, max_w);
        p += best;
        while (*p == ' ') p++;
    }
}

/* Rotor-speed dial: 50 % .. 130 % over 270 degrees, needle at pct. */
static double dial_angle(double pct)
{
    double p = fmin(fmax(pct, 50.0), 130.0);
    return units_rad(135.0 + (p - 50.0) / 80.0 * 270.0);
}

static hud_rgb rpm_color(const render_rpm_arcs *a, double pct)
{
    if (pct >= a->green_low_pct && pct <= a->green_high_pct) return c_green;
    if (pct >= a->yellow_low_pct && pct <= a->yellow_high_pct) return c_yellow;
    return c_red;
}

/* A dial's needle from its centre, length len, at pct. */
static void dial_needle(cairo_t *cr, double cx, double cy, double len, double pct, double width,
                        hud_rgb c)
{
    const double an = dial_angle(pct);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_width(cr, width);
    cairo_move_to(cr, cx, cy);
    cairo_line_to(cr, cx + len * cos(an), cy + len * sin(an));
    set_rgb(cr, c, 1.0);
    cairo_stroke(cr);
}

static void draw_rotor_dial(cairo_t *cr, const render_def *def, const render_frame *f,
                            const render_hud_text *t)
{
    const double cx = 120.0, cy = 122.0, r = 80.0;
    const render_rpm_arcs *a = &def->rpm_arcs;
    panel(cr, 20, 20, 200, 215);
    const struct {
        double lo, hi;
        hud_rgb c;
    } bands[] = {
        {50.0, a->yellow_low_pct, c_red},
        {a->yellow_low_pct, a->green_low_pct, c_yellow},
        {a->green_low_pct, a->green_high_pct, c_green},
        {a->green_high_pct, a->yellow_high_pct, c_yellow},
        {a->yellow_high_pct, 130.0, c_red},
    };
    cairo_set_line_width(cr, 12.0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    for (size_t i = 0; i < sizeof bands / sizeof bands[0]; i++) {
        if (bands[i].hi <= bands[i].lo) continue;
        cairo_new_path(cr);
        cairo_arc(cr, cx, cy, r, dial_angle(bands[i].lo), dial_angle(bands[i].hi));
        set_rgb(cr, bands[i].c, 0.95);
        cairo_stroke(cr);
    }
    /* Ticks every 10 %, numbers every 20 %. */
    cairo_set_line_width(cr, 2.0);
    for (int p = 50; p <= 130; p += 10) {
        double an = dial_angle(p), c = cos(an), s = sin(an);
        cairo_move_to(cr, cx + (r - 9) * c, cy + (r - 9) * s);
        cairo_line_to(cr, cx + (r + 7) * c, cy + (r + 7) * s);
        set_rgb(cr, c_white, 0.9);
        cairo_stroke(cr);
        if (p % 20 == 0) {
            char num[8];
            snprintf(num, sizeof num, "%d", p);
            text(cr, cx + (r - 26) * c, cy + (r - 26) * s + 5, 13, false, AL_CENTER, c_grey, num);
        }
    }
    /* The engine's needle (orange, thinner, shorter) under the rotor's, when it is shown. */
    const double ept = 100.0 * f->hud.engine_speed_ratio;
    if (isfinite(ept) && ept > 0.0) dial_needle(cr, cx, cy, r - 14, ept, 3.0, c_orange);
    /* The rotor's needle. */
    double pct = 100.0 * f->hud.rotor_speed_ratio;
    if (isfinite(pct)) {
        dial_needle(cr, cx, cy, r - 4, pct, 5.0, c_white);
        cairo_arc(cr, cx, cy, 7, 0, 2 * UNITS_PI);
        cairo_fill(cr);
    }
    text(cr, cx, cy + 50, 13, false, AL_CENTER, c_grey, "ROTOR");
    text(cr, cx, cy + 90, 30, true, AL_CENTER, isfinite(pct) ? rpm_color(a, pct) : c_red, t->rotor);
}

static void draw_flight_data(cairo_t *cr, const render_hud_text *t)
{
    panel(cr, 20, 245, 240, 180);
    const char *labels[] = {"IAS", "HGT", "ROD", "PITCH"};
    const char *values[] = {t->airspeed, t->height, t->descent, t->pitch};
    for (int i = 0; i < 4; i++) {
        double y = 285 + 40.0 * i;
        text(cr, 32, y, 14, false, AL_LEFT, c_grey, labels[i]);
        text(cr, 248, y, 24, true, AL_RIGHT, c_white, values[i]);
    }
}

static void draw_time_and_warnings(cairo_t *cr, double W, const render_frame *f,
                                   const render_hud_text *t)
{
    panel(cr, 0.5 * W - 130, 20, 260, 82);
    text(cr, 0.5 * W, 60, 30, true, AL_CENTER, c_white, t->time);
    text(cr, 0.5 * W, 90, 18, true, AL_CENTER, f->engine_failed ? c_orange : c_green, t->engine);
    double y = 114;
    const char *warn[2] = {f->hud.low_rotor_rpm ? "LOW ROTOR RPM" : NULL,
                           f->hud.vortex_ring ? "VORTEX RING STATE" : NULL};
    for (int i = 0; i < 2; i++) {
        if (!warn[i]) continue;
        record_panel(cr, 0.5 * W - 150, y, 300, 40);
        cairo_rectangle(cr, 0.5 * W - 150, y, 300, 40);
        cairo_set_source_rgba(cr, 0.75, 0.05, 0.05, 0.88);
        cairo_fill_preserve(cr);
        set_rgb(cr, c_white, 1.0);
        cairo_set_line_width(cr, 2.0);
        cairo_stroke(cr);
        text(cr, 0.5 * W, y + 28, 22, true, AL_CENTER, c_white, warn[i]);
        y += 48;
    }
}

/* A lever bar's sizes (pixels): the full HUD's and the compact one's. */
typedef struct bar_geom {
    double w, line;                          /* the bar's width and its outline's */
    double fill_inset;                       /* the fill's inset from each side */
    double mark_inset, mark_half;            /* the position marker's inset and half height */
    double ghost_gap, ghost_len, ghost_half; /* the ghost's triangle left of the bar */
} bar_geom;

static const bar_geom bar_full = {28.0, 1.5, 3.0, 2.0, 5.0, 3.0, 17.0, 9.0};
static const bar_geom bar_compact = {8.0, 0.75, 1.0, 1.0, 1.5, 1.0, 5.0, 3.0};

/* A vertical bar from y0 (top) to y1 (bottom) at x; fill from the bottom to frac (0..1) when
 * fill, else a marker at frac; ghost mark at gfrac when show_ghost. */
static void draw_bar(cairo_t *cr, const bar_geom *g, double x, double y0, double y1, double frac,
                     bool fill, bool show_ghost, double gfrac)
{
    const double w = g->w, h = y1 - y0;
    cairo_rectangle(cr, x - 0.5 * w, y0, w, h);
    cairo_set_source_rgba(cr, 0.15, 0.15, 0.15, 0.8);
    cairo_fill_preserve(cr);
    set_rgb(cr, c_grey, 1.0);
    cairo_set_line_width(cr, g->line);
    cairo_stroke(cr);
    if (isfinite(frac)) {
        const double fr = fmin(fmax(frac, 0.0), 1.0), yy = y1 - fr * h;
        if (fill)
            cairo_rectangle(cr, x - 0.5 * w + g->fill_inset, yy, w - 2.0 * g->fill_inset, y1 - yy);
        else
            cairo_rectangle(cr, x - 0.5 * w + g->mark_inset, yy - g->mark_half,
                            w - 2.0 * g->mark_inset, 2.0 * g->mark_half);
        set_rgb(cr, c_white, fill ? 0.85 : 0.95);
        cairo_fill(cr);
    }
    if (show_ghost && isfinite(gfrac)) {
        const double fr = fmin(fmax(gfrac, 0.0), 1.0), yy = y1 - fr * h;
        cairo_move_to(cr, x - 0.5 * w - g->ghost_gap, yy);
        cairo_line_to(cr, x - 0.5 * w - g->ghost_len, yy - g->ghost_half);
        cairo_line_to(cr, x - 0.5 * w - g->ghost_len, yy + g->ghost_half);
        cairo_close_path(cr);
        set_rgb(cr, c_cyan, 1.0);
        cairo_fill(cr);
    }
}

static void draw_controls(cairo_t *cr, double W, const render_frame *f, const render_hud_text *t)
{
    const render_hud *h = &f->hud;
    const double x0 = W - 230, top = 52, bottom = 262;
    panel(cr, x0, 20, 210, 300);
    text(cr, x0 + 65, 42, 13, false, AL_CENTER, c_grey, "COLL");
    text(cr, x0 + 160, 42, 13, false, AL_CENTER, c_grey, "CYC");
    draw_bar(cr, &bar_full, x0 + 65, top, bottom, h->collective, true, h->ghost_controls,
             h->ghost_collective);
    /* Cyclic: forward at the top, as the stick moves. */
    draw_bar(cr, &bar_full, x0 + 160, top, bottom, 0.5 * (1.0 - h->cyclic), false,
             h->ghost_controls, 0.5 * (1.0 - h->ghost_cyclic));
    cairo_move_to(cr, x0 + 160 - 18, 0.5 * (top + bottom));
    cairo_line_to(cr, x0 + 160 + 18, 0.5 * (top + bottom));
    set_rgb(cr, c_grey, 0.8);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    text(cr, x0 + 192, top + 10, 10, false, AL_CENTER, c_grey, "FWD");
    text(cr, x0 + 192, bottom, 10, false, AL_CENTER, c_grey, "AFT");
    text(cr, x0 + 65, 292, 20, true, AL_CENTER, c_white, t->collective);
    text(cr, x0 + 160, 292, 16, true, AL_CENTER, c_white, t->cyclic);
    if (h->ghost_controls)
        text(cr, x0 + 105, 312, 11, false, AL_CENTER, c_cyan, "\xe2\x96\xb6 optimal");
}

/* The H-V inset's plot: its area (design units) and axis ranges, kt across and ft up. */
typedef struct hv_plot {
    double ax, ay, aw, ah, vmax, hmax;
} hv_plot;

/* Axis ranges: at least 140 kt and 600 ft, more if the data need it. */
static hv_plot hv_plot_of(const render_hud *h, double ax, double ay, double aw, double ah)
{
    hv_plot p = {ax, ay, aw, ah, 140.0, 600.0};
    for (int i = 0; i < h->hv_boundary_count; i++) {
        p.vmax = fmax(p.vmax, units_kt(h->hv_boundary[i].speed_mps));
        p.hmax = fmax(p.hmax, units_ft(h->hv_boundary[i].height_m));
    }
    for (int i = 0; i < h->hv_track_count; i++) {
        p.vmax = fmax(p.vmax, units_kt(h->hv_track[i].speed_mps));
        p.hmax = fmax(p.hmax, units_ft(h->hv_track[i].height_m));
    }
    if (isfinite(h->airspeed_mps)) p.vmax = fmax(p.vmax, units_kt(h->airspeed_mps));
    if (isfinite(h->height_m)) p.hmax = fmax(p.hmax, units_ft(h->height_m));
    p.vmax = 20.0 * ceil(p.vmax / 20.0);
    p.hmax = 200.0 * ceil(p.hmax / 200.0);
    return p;
}

static double hv_x(const hv_plot *p, double kt)
{
    return p->ax + p->aw * kt / p->vmax;
}

static double hv_y(const hv_plot *p, double ft)
{
    return p->ay + p->ah - p->ah * ft / p->hmax;
}

/* The unsafe region, filled and outlined lw wide. Returns false when there is none. */
static bool hv_region(cairo_t *cr, const hv_plot *p, const render_hud *h, double lw)
{
    if (!h->hv_boundary || h->hv_boundary_count <= 2) return false;
    for (int i = 0; i < h->hv_boundary_count; i++) {
        const double x = hv_x(p, units_kt(h->hv_boundary[i].speed_mps)),
                     y = hv_y(p, units_ft(h->hv_boundary[i].height_m));
        if (i == 0)
            cairo_move_to(cr, x, y);
        else
            cairo_line_to(cr, x, y);
    }
    cairo_close_path(cr);
    set_rgb(cr, c_red, 0.35);
    cairo_fill_preserve(cr);
    set_rgb(cr, c_red, 0.9);
    cairo_set_line_width(cr, lw);
    cairo_stroke(cr);
    return true;
}

/* The flight's track, lw wide. A point per physics step would be thousands: those at least
 * sqrt(min_d2) apart are kept, and the last. */
static void hv_track(cairo_t *cr, const hv_plot *p, const render_hud *h, double min_d2, double lw)
{
    if (!h->hv_track || h->hv_track_count <= 1) return;
    double lx = 0, ly = 0;
    for (int i = 0; i < h->hv_track_count; i++) {
        const double x = hv_x(p, units_kt(h->hv_track[i].speed_mps)),
                     y = hv_y(p, units_ft(h->hv_track[i].height_m));
        if (!isfinite(x) || !isfinite(y)) continue;
        if (i == 0) {
            cairo_move_to(cr, x, y);
        } else if ((x - lx) * (x - lx) + (y - ly) * (y - ly) >= min_d2 ||
                   i == h->hv_track_count - 1) {
            cairo_line_to(cr, x, y);
        } else {
            continue;
        }
        lx = x, ly = y;
    }
    set_rgb(cr, c_white, 0.75);
    cairo_set_line_width(cr, lw);
    cairo_stroke(cr);
}

static void draw_hv_inset(cairo_t *cr, double W, double H, const render_hud *h)
{
    const double pw = 330, ph = 240, px = W - pw - 20, py = H - ph - 20;
    panel(cr, px, py, pw, ph);
    const hv_plot p = hv_plot_of(h, px + 52, py + 18, pw - 70, ph - 62);
    const double ax = p.ax, ay = p.ay, aw = p.aw, ah = p.ah;
    /* Grid and labels. */
    cairo_set_line_width(cr, 1.0);
    for (double v = 0; v <= p.vmax + 1e-9; v += 20.0) {
        cairo_move_to(cr, hv_x(&p, v), ay);
        cairo_line_to(cr, hv_x(&p, v), ay + ah);
        char s[16];
        snprintf(s, sizeof s, "%.0f", v);
        if ((int)v % 40 == 0) text(cr, hv_x(&p, v), ay + ah + 15, 11, false, AL_CENTER, c_grey, s);
    }
    for (double ft = 0; ft <= p.hmax + 1e-9; ft += 200.0) {
        cairo_move_to(cr, ax, hv_y(&p, ft));
        cairo_line_to(cr, ax + aw, hv_y(&p, ft));
        char s[16];
        snprintf(s, sizeof s, "%.0f", ft);
        text(cr, ax - 5, hv_y(&p, ft) + 4, 11, false, AL_RIGHT, c_grey, s);
    }
    cairo_set_source_rgba(cr, 1, 1, 1, 0.18);
    cairo_stroke(cr);
    text(cr, ax + aw, ay + ah + 32, 11, false, AL_RIGHT, c_grey, "airspeed kt");
    text(cr, px + 10, ay + ah + 32, 11, false, AL_LEFT, c_grey, "H-V  height ft");
    /* The unsafe region, or why there is none, rather than leave the pilot to read "safe" off
     * an empty plot. */
    if (!hv_region(cr, &p, h, 1.5))
        text_fit(cr, ax + aw / 2, ay + 16, 11, false, AL_CENTER, c_grey,
                 h->hv_note ? h->hv_note : "no H-V diagram (--hv FILE)", aw - 8);
    /* Track and the present point. */
    hv_track(cr, &p, h, 1.0, 1.5);
    if (isfinite(h->airspeed_mps) && isfinite(h->height_m)) {
        cairo_arc(cr, hv_x(&p, units_kt(h->airspeed_mps)), hv_y(&p, units_ft(h->height_m)), 5.5, 0,
                  2 * UNITS_PI);
        set_rgb(cr, c_orange, 1.0);
        cairo_fill_preserve(cr);
        set_rgb(cr, c_white, 1.0);
        cairo_set_line_width(cr, 1.5);
        cairo_stroke(cr);
    }
}

/* The survivability gauge: left, under the flight data (design units). A scale of E* from 0 to
 * GAUGE_E_MAX with its bands, a pointer at E* when there is a current number, and the words. */
#define GAUGE_X     20.0
#define GAUGE_Y     435.0
#define GAUGE_W     240.0
#define GAUGE_H     104.0
#define GAUGE_E_MAX 2.0

static hud_rgb gauge_color(double e)
{
    return e > 1.0 ? c_red : e > RENDER_GAUGE_AMBER_FROM ? c_yellow : c_green;
}

/* The gauge's scale, E* 0 to GAUGE_E_MAX across sw: green, amber, red, at alpha. */
static void gauge_bands(cairo_t *cr, double sx, double sy, double sw, double sh, double alpha)
{
    const struct {
        double lo, hi;
        hud_rgb c;
    } bands[] = {{0.0, RENDER_GAUGE_AMBER_FROM, c_green},
                 {RENDER_GAUGE_AMBER_FROM, 1.0, c_yellow},
                 {1.0, GAUGE_E_MAX, c_red}};
    for (size_t i = 0; i < sizeof bands / sizeof bands[0]; i++) {
        cairo_rectangle(cr, sx + sw * bands[i].lo / GAUGE_E_MAX, sy,
                        sw * (bands[i].hi - bands[i].lo) / GAUGE_E_MAX, sh);
        set_rgb(cr, bands[i].c, alpha);
        cairo_fill(cr);
    }
}

static void draw_gauge(cairo_t *cr, const render_hud *h, const render_hud_text *t)
{
    if (h->gauge == RENDER_GAUGE_OFF) return;
    panel(cr, GAUGE_X, GAUGE_Y, GAUGE_W, GAUGE_H);
    const bool num = t->gauge[3] != '-';
    const bool held = h->gauge == RENDER_GAUGE_HELD;
    const hud_rgb c = !num ? c_grey : held ? c_white : gauge_color(h->gauge_e_star);
    text(cr, GAUGE_X + 12, GAUGE_Y + 22, 13, false, AL_LEFT, c_grey, "LANDING");
    text(cr, GAUGE_X + GAUGE_W - 12, GAUGE_Y + 26, 22, true, AL_RIGHT, c, t->gauge);
    /* The scale: green, amber, red; dimmed when there is no current number. */
    const double sx = GAUGE_X + 12, sw = GAUGE_W - 24, sy = GAUGE_Y + 36, sh = 10;
    gauge_bands(cr, sx, sy, sw, sh, num && !held ? 0.9 : 0.3);
    /* The safe landing's edge, E* = 1. */
    cairo_move_to(cr, sx + sw / GAUGE_E_MAX, sy - 3);
    cairo_line_to(cr, sx + sw / GAUGE_E_MAX, sy + sh + 3);
    set_rgb(cr, c_white, 0.9);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    if (num) {
        const double e = fmin(fmax(h->gauge_e_star, 0.0), GAUGE_E_MAX);
        const double px = sx + sw * e / GAUGE_E_MAX;
        cairo_move_to(cr, px, sy + sh + 1);
        cairo_line_to(cr, px - 7, sy + sh + 12);
        cairo_line_to(cr, px + 7, sy + sh + 12);
        cairo_close_path(cr);
        set_rgb(cr, c_white, 1.0);
        cairo_fill(cr);
    }
    const hud_rgb wc = !num || held ? c_grey : gauge_color(h->gauge_e_star);
    text_fit(cr, GAUGE_X + 12, GAUGE_Y + 78, 15, true, AL_LEFT, wc, t->gauge_words, GAUGE_W - 24);
    text_fit(cr, GAUGE_X + 12, GAUGE_Y + 96, 12, false, AL_LEFT, c_grey, t->gauge_note,
             GAUGE_W - 24);
}

static void draw_verdict(cairo_t *cr, double W, double H, const render_hud *h,
                         const render_hud_text *t)
{
    if (h->verdict == RENDER_VERDICT_NONE || !t->verdict[0]) return;
    hud_rgb c = h->verdict == RENDER_VERDICT_SAFE   ? c_green
                : h->verdict == RENDER_VERDICT_HARD ? c_yellow
                                                    : c_red;
    /* Below the time and warnings, above the side camera's helicopter. */
    (void)H;
    panel(cr, 0.5 * W - 250, 212, 500, 104);
    text(cr, 0.5 * W, 272, 54, true, AL_CENTER, c, t->verdict);
    if (h->verdict_reason[0]) {
        char reason[RENDER_REASON_MAX];
        snprintf(reason, sizeof reason, "%s", h->verdict_reason);
        text_fit(cr, 0.5 * W, 302, 18, false, AL_CENTER, c_white, reason, 480);
    }
}

/* The callouts' box (design units): the centre column under the warnings, or under the
 * verdict once there is one. */
#define CALLOUT_W      500.0
#define CALLOUT_LINE_H 38.0
static void callout_box(double W, const render_hud *h, int n, double box[4])
{
    const int warnings = (h->low_rotor_rpm ? 1 : 0) + (h->vortex_ring ? 1 : 0);
    const double top = h->verdict != RENDER_VERDICT_NONE ? 324.0 : 114.0 + 48.0 * warnings;
    box[0] = 0.5 * W - 0.5 * CALLOUT_W, box[1] = top, box[2] = CALLOUT_W;
    box[3] = 10.0 + CALLOUT_LINE_H * n;
}

static void draw_callouts(cairo_t *cr, double W, const render_hud *h)
{
    const int n = h->callout_count < RENDER_CALLOUTS_MAX ? h->callout_count : RENDER_CALLOUTS_MAX;
    if (n <= 0) return;
    double b[4];
    callout_box(W, h, n, b);
    panel(cr, b[0], b[1], b[2], b[3]);
    for (int i = 0; i < n; i++) {
        const render_callout *k = &h->callouts[i];
        const hud_rgb c = k->level == RENDER_NOTICE_WARNING   ? c_red
                          : k->level == RENDER_NOTICE_CAUTION ? c_yellow
                                                              : c_white;
        text_fit(cr, 0.5 * W, b[1] + 5 + CALLOUT_LINE_H * (i + 0.72), i == 0 ? 24.0 : 19.0, true,
                 AL_CENTER, c, k->text, CALLOUT_W - 20);
    }
}

/* Not below 0.6: smaller text would not read; the layout still fits down to 640 x 360. */
static double hud_scale(int width, int height)
{
    return fmax(fmin(width / 1280.0, height / 720.0), 0.6);
}

/* ---- The compact HUD: frames smaller than 640 x 360 ------------------------------------------
 *
 * Below 640 x 360 the full layout, whose scale stops at 0.6 for its text to read, would cover
 * the scene. The compact one is laid out on a 320 x 180 design grid scaled by min(width/320,
 * height/180) (0.5 to 2), its panels a fifth of the frame or so: top left the rotor speed
 * (coloured as the dial's arcs) and the flight data, under them the gauge; top centre the time
 * and the engine, the warnings, the verdict and the callouts under them; top right the levers'
 * bars; bottom right the H-V inset; bottom left the notices. No dial: the number says it. Text
 * that would not fit its panel is drawn smaller (text_fit). */
#define C_M  3.0  /* the margin */
#define C_DW 68.0 /* the flight data panel (and the gauge's) */
#define C_DH 58.0
#define C_GH 28.0
#define C_TW 54.0 /* the time */
#define C_TH 23.0
#define C_WW 84.0 /* a warning's box */
#define C_WH 12.0
#define C_VW 130.0 /* the verdict */
#define C_VH 37.0
#define C_KW 150.0 /* the callouts */
#define C_KH 10.0
#define C_CW 44.0 /* the controls */
#define C_CH 62.0
#define C_IW 74.0 /* the H-V inset */
#define C_IH 48.0
#define C_NL 9.5 /* a notice's line */
#define C_R  4.0 /* the panels' corners */

static bool hud_compact(int width, int height)
{
    return width < 640 || height < 360;
}

static double compact_scale(int width, int height)
{
    return fmin(fmax(fmin(width / 320.0, height / 180.0), 0.5), 2.0);
}

static void compact_data(cairo_t *cr, const render_def *def, const render_frame *f,
                         const render_hud_text *t)
{
    panel_r(cr, C_M, C_M, C_DW, C_DH, C_R);
    const double pct = 100.0 * f->hud.rotor_speed_ratio;
    /* "ft/min" as a vertical speed indicator's "fpm": the column is narrow. */
    char rod[32];
    snprintf(rod, sizeof rod, "%s", t->descent);
    char *unit = strstr(rod, " ft/min");
    if (unit) snprintf(unit, sizeof rod - (size_t)(unit - rod), " fpm");
    const char *labels[] = {"ROTOR", "IAS", "HGT", "ROD", "PITCH"};
    const char *values[] = {t->rotor, t->airspeed, t->height, rod, t->pitch};
    for (int i = 0; i < 5; i++) {
        const double y = C_M + 11.5 + 10.5 * i;
        text(cr, C_M + 4, y, 6.0, false, AL_LEFT, c_grey, labels[i]);
        const hud_rgb c = i ? c_white : isfinite(pct) ? rpm_color(&def->rpm_arcs, pct) : c_red;
        text_fit(cr, C_M + C_DW - 4, y, i ? 8.5 : 10.0, true, AL_RIGHT, c, values[i], C_DW - 34);
    }
}

static void compact_gauge(cairo_t *cr, const render_hud *h, const render_hud_text *t)
{
    if (h->gauge == RENDER_GAUGE_OFF) return;
    const double x = C_M, y = C_M + C_DH + 3.0, w = C_DW;
    panel_r(cr, x, y, w, C_GH, C_R);
    const bool num = t->gauge[3] != '-';
    const bool held = h->gauge == RENDER_GAUGE_HELD;
    const hud_rgb c = !num ? c_grey : held ? c_white : gauge_color(h->gauge_e_star);
    text(cr, x + 4, y + 8.5, 5.5, false, AL_LEFT, c_grey, "LANDING");
    text_fit(cr, x + w - 4, y + 9.5, 8.5, true, AL_RIGHT, c, t->gauge, w - 36);
    const double sx = x + 4, sw = w - 8, sy = y + 11.5, sh = 3.0;
    gauge_bands(cr, sx, sy, sw, sh, num && !held ? 0.9 : 0.3);
    if (num) {
        const double e = fmin(fmax(h->gauge_e_star, 0.0), GAUGE_E_MAX);
        const double px = sx + sw * e / GAUGE_E_MAX;
        cairo_move_to(cr, px, sy + sh);
        cairo_line_to(cr, px - 2.5, sy + sh + 3.0);
        cairo_line_to(cr, px + 2.5, sy + sh + 3.0);
        cairo_close_path(cr);
        set_rgb(cr, c_white, 1.0);
        cairo_fill(cr);
    }
    const hud_rgb wc = !num || held ? c_grey : gauge_color(h->gauge_e_star);
    text_wrap(cr, x + 4, y + 20.5, 5.5, true, AL_LEFT, wc, t->gauge_words, w - 8, 6.0, 2);
}

/* The centre column's boxes: the time, the warnings, the verdict, the callouts (their tops). */
typedef struct compact_centre {
    int warnings;
    double verdict_y, callout_y, bottom;
} compact_centre;

static compact_centre compact_centre_of(const render_hud *h)
{
    compact_centre c = {0};
    c.warnings = (h->low_rotor_rpm ? 1 : 0) + (h->vortex_ring ? 1 : 0);
    double y = C_M + C_TH + 2.0 + (C_WH + 2.0) * c.warnings;
    c.verdict_y = y;
    if (h->verdict != RENDER_VERDICT_NONE) y += C_VH + 2.0;
    c.callout_y = y;
    const int n = h->callout_count < RENDER_CALLOUTS_MAX ? h->callout_count : RENDER_CALLOUTS_MAX;
    if (n > 0) y += 3.0 + C_KH * n;
    c.bottom = y;
    return c;
}

static void compact_centre_draw(cairo_t *cr, double W, const render_frame *f,
                                const render_hud_text *t)
{
    const render_hud *h = &f->hud;
    const compact_centre cc = compact_centre_of(h);
    panel_r(cr, 0.5 * W - 0.5 * C_TW, C_M, C_TW, C_TH, C_R);
    text_fit(cr, 0.5 * W, C_M + 11.5, 10.0, true, AL_CENTER, c_white, t->time, C_TW - 6);
    text_fit(cr, 0.5 * W, C_M + 20.0, 6.5, true, AL_CENTER, f->engine_failed ? c_orange : c_green,
             t->engine, C_TW - 6);
    const char *warn[2] = {h->low_rotor_rpm ? "LOW ROTOR RPM" : NULL,
                           h->vortex_ring ? "VORTEX RING STATE" : NULL};
    double y = C_M + C_TH + 2.0;
    for (int i = 0; i < 2; i++) {
        if (!warn[i]) continue;
        const double x = 0.5 * W - 0.5 * C_WW;
        record_panel(cr, x, y, C_WW, C_WH);
        cairo_rectangle(cr, x, y, C_WW, C_WH);
        cairo_set_source_rgba(cr, 0.75, 0.05, 0.05, 0.88);
        cairo_fill_preserve(cr);
        set_rgb(cr, c_white, 1.0);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
        text_fit(cr, 0.5 * W, y + 9.0, 7.0, true, AL_CENTER, c_white, warn[i], C_WW - 6);
        y += C_WH + 2.0;
    }
    if (h->verdict != RENDER_VERDICT_NONE && t->verdict[0]) {
        const hud_rgb c = h->verdict == RENDER_VERDICT_SAFE   ? c_green
                          : h->verdict == RENDER_VERDICT_HARD ? c_yellow
                                                              : c_red;
        panel_r(cr, 0.5 * W - 0.5 * C_VW, cc.verdict_y, C_VW, C_VH, C_R);
        text(cr, 0.5 * W, cc.verdict_y + 17.0, 16.0, true, AL_CENTER, c, t->verdict);
        if (h->verdict_reason[0])
            text_wrap(cr, 0.5 * W, cc.verdict_y + 26.0, 5.5, false, AL_CENTER, c_white,
                      h->verdict_reason, C_VW - 8, 6.5, 2);
    }
    const int n = h->callout_count < RENDER_CALLOUTS_MAX ? h->callout_count : RENDER_CALLOUTS_MAX;
    if (n > 0) {
        panel_r(cr, 0.5 * W - 0.5 * C_KW, cc.callout_y, C_KW, 3.0 + C_KH * n, C_R);
        for (int i = 0; i < n; i++) {
            const render_callout *k = &h->callouts[i];
            const hud_rgb c = k->level == RENDER_NOTICE_WARNING   ? c_red
                              : k->level == RENDER_NOTICE_CAUTION ? c_yellow
                                                                  : c_white;
            text_fit(cr, 0.5 * W, cc.callout_y + 1.5 + C_KH * (i + 0.78), i == 0 ? 7.5 : 6.5, true,
                     AL_CENTER, c, k->text, C_KW - 8);
        }
    }
}

static void compact_controls(cairo_t *cr, double W, const render_frame *f, const render_hud_text *t)
{
    const render_hud *h = &f->hud;
    const double x0 = W - C_M - C_CW, top = C_M + 11.0, bottom = C_M + 46.0;
    const double cx = x0 + 13.0, sx = x0 + 32.0;
    panel_r(cr, x0, C_M, C_CW, C_CH, C_R);
    text(cr, cx, C_M + 8.0, 5.5, false, AL_CENTER, c_grey, "COLL");
    text(cr, sx, C_M + 8.0, 5.5, false, AL_CENTER, c_grey, "CYC");
    draw_bar(cr, &bar_compact, cx, top, bottom, h->collective, true, h->ghost_controls,
             h->ghost_collective);
    draw_bar(cr, &bar_compact, sx, top, bottom, 0.5 * (1.0 - h->cyclic), false, h->ghost_controls,
             0.5 * (1.0 - h->ghost_cyclic));
    /* "42 %" as "42%", and the cyclic's "12 % AFT" as "12%" over "AFT": the columns are
     * narrow. */
    char v[2][24];
    const char *src[2] = {t->collective, t->cyclic};
    const char *dir = NULL;
    for (int k = 0; k < 2; k++) {
        snprintf(v[k], sizeof v[k], "%s", src[k]);
        char *pct = strstr(v[k], " %");
        if (pct) memmove(pct, pct + 1, strlen(pct));
        char *d = strrchr(v[k], ' ');
        if (k == 1 && d && (!strcmp(d, " AFT") || !strcmp(d, " FWD"))) {
            *d = '\0';
            dir = strrchr(t->cyclic, ' ') + 1;
        }
    }
    text_fit(cr, cx, C_M + 54.0, 6.5, true, AL_CENTER, c_white, v[0], 18.0);
    text_fit(cr, sx, C_M + 54.0, 6.5, true, AL_CENTER, c_white, v[1], 18.0);
    if (dir) text(cr, sx, C_M + 60.0, 5.0, false, AL_CENTER, c_grey, dir);
}

static void compact_hv_inset(cairo_t *cr, double W, double H, const render_hud *h)
{
    const double px = W - C_M - C_IW, py = H - C_M - C_IH;
    panel_r(cr, px, py, C_IW, C_IH, C_R);
    const hv_plot p = hv_plot_of(h, px + 18, py + 4, C_IW - 22, C_IH - 14);
    const double ax = p.ax, ay = p.ay, aw = p.aw, ah = p.ah;
    cairo_set_line_width(cr, 0.5);
    for (double v = 0; v <= p.vmax + 1e-9; v += 40.0) {
        cairo_move_to(cr, hv_x(&p, v), ay);
        cairo_line_to(cr, hv_x(&p, v), ay + ah);
    }
    for (double ft = 0; ft <= p.hmax + 1e-9; ft += 200.0) {
        cairo_move_to(cr, ax, hv_y(&p, ft));
        cairo_line_to(cr, ax + aw, hv_y(&p, ft));
    }
    cairo_set_source_rgba(cr, 1, 1, 1, 0.18);
    cairo_stroke(cr);
    char s[24];
    snprintf(s, sizeof s, "%.0f ft", p.hmax);
    text_fit(cr, ax - 1.5, ay + 4.0, 5.0, false, AL_RIGHT, c_grey, s, ax - px - 3.0);
    text(cr, ax - 1.5, ay + ah + 1.5, 5.0, false, AL_RIGHT, c_grey, "0");
    snprintf(s, sizeof s, "%.0f kt", p.vmax);
    text(cr, ax + aw, py + C_IH - 2.5, 5.0, false, AL_RIGHT, c_grey, s);
    text(cr, px + 4, py + C_IH - 2.5, 5.0, true, AL_LEFT, c_grey, "H-V");
    if (!hv_region(cr, &p, h, 0.75))
        text_wrap(cr, ax + 0.5 * aw, ay + 8.0, 5.5, false, AL_CENTER, c_grey,
                  h->hv_note ? h->hv_note : "no H-V diagram (--hv FILE)", aw - 2, 7.0, 3);
    hv_track(cr, &p, h, 0.25, 0.75);
    if (isfinite(h->airspeed_mps) && isfinite(h->height_m)) {
        cairo_arc(cr, hv_x(&p, units_kt(h->airspeed_mps)), hv_y(&p, units_ft(h->height_m)), 2.0, 0,
                  2 * UNITS_PI);
        set_rgb(cr, c_orange, 1.0);
        cairo_fill(cr);
    }
}

/* The notice panel's box (design units): bottom left, as wide as its longest line needs, up to
 * the room left of the H-V inset. */
static void compact_notice_box(cairo_t *cr, double W, double H, const render_hud *h, int n,
                               double box[4])
{
    const double room = W - 3.0 * C_M - C_IW;
    double need = 60.0;
    for (int i = 0; cr && i < n; i++) {
        cairo_select_font_face(cr, HUD_FONT, CAIRO_FONT_SLANT_NORMAL,
                               h->notices[i].level != RENDER_NOTICE_INFO
                                   ? CAIRO_FONT_WEIGHT_BOLD
                                   : CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, 6.5);
        cairo_text_extents_t e;
        cairo_text_extents(cr, h->notices[i].text, &e);
        need = fmax(need, e.x_advance + 8.0);
    }
    const double nh = 3.0 + C_NL * n;
    box[0] = C_M, box[1] = H - C_M - nh, box[2] = cr ? fmin(need, room) : room, box[3] = nh;
}

static void compact_notices(cairo_t *cr, double W, double H, const render_hud *h)
{
    const int n = h->notice_count < RENDER_NOTICES_MAX ? h->notice_count : RENDER_NOTICES_MAX;
    if (n <= 0) return;
    double b[4];
    compact_notice_box(cr, W, H, h, n, b);
    panel_r(cr, b[0], b[1], b[2], b[3], C_R);
    for (int i = 0; i < n; i++) {
        const render_notice *k = &h->notices[i];
        const hud_rgb c = k->level == RENDER_NOTICE_WARNING   ? c_red
                          : k->level == RENDER_NOTICE_CAUTION ? c_yellow
                                                              : c_white;
        text_fit(cr, b[0] + 4, b[1] + 1.5 + C_NL * (i + 0.75), 6.5, k->level != RENDER_NOTICE_INFO,
                 AL_LEFT, c, k->text, b[2] - 8);
    }
}

static void compact_draw(cairo_t *cr, int width, int height, const render_def *def,
                         const render_frame *f, const render_hud_text *t)
{
    const double s = compact_scale(width, height), W = width / s, H = height / s;
    cairo_save(cr);
    cairo_scale(cr, s, s);
    compact_data(cr, def, f, t);
    compact_gauge(cr, &f->hud, t);
    compact_centre_draw(cr, W, f, t);
    compact_controls(cr, W, f, t);
    if (def->hv_inset) compact_hv_inset(cr, W, H, &f->hud);
    compact_notices(cr, W, H, &f->hud);
    cairo_restore(cr);
}

/* The compact HUD's rectangles (design units, as render_hud_rects wants them). The notice
 * panel is given its widest: its width depends on its text, which only cairo measures. */
static int compact_rects(double W, double H, const render_frame *f, double r[][4])
{
    const render_hud *h = &f->hud;
    const compact_centre cc = compact_centre_of(h);
    int n = 0;
    const double data_h = C_DH + (h->gauge != RENDER_GAUGE_OFF ? 3.0 + C_GH : 0.0);
    const double cw = fmax(fmax(C_TW, C_WW), fmax(C_VW, C_KW));
    const double d[][4] = {
        {C_M, C_M, C_DW, data_h},                       /* flight data and gauge */
        {0.5 * W - 0.5 * cw, C_M, cw, cc.bottom - C_M}, /* time, warnings, verdict, callouts */
        {W - C_M - C_CW, C_M, C_CW, C_CH},              /* controls */
        {W - C_M - C_IW, H - C_M - C_IH, C_IW, C_IH},   /* H-V inset */
    };
    for (int i = 0; i < 4; i++) memcpy(r[n++], d[i], sizeof d[i]);
    const int nn = h->notice_count < RENDER_NOTICES_MAX ? h->notice_count : RENDER_NOTICES_MAX;
    if (nn > 0) compact_notice_box(NULL, W, H, h, nn, r[n++]);
    return n;
}

/* The notice panel: bottom left, a line each (design units). */
#define NOTICE_X      20.0
#define NOTICE_W      600.0
#define NOTICE_LINE_H 30.0

/* The notice panel's box (design units): bottom left; when the gauge is drawn and the notices
 * would reach up to it (a small window with several notices), beside the gauge instead, as
 * wide as the room left of the H-V inset allows (its text scaled down to fit). */
static void notice_box(double W, double H, const render_hud *h, int n, double box[4])
{
    const double nh = 12.0 + NOTICE_LINE_H * n;
    box[0] = NOTICE_X, box[1] = H - 20 - nh, box[2] = NOTICE_W, box[3] = nh;
    if (h->gauge != RENDER_GAUGE_OFF && box[1] < GAUGE_Y + GAUGE_H + 10.0) {
        box[0] = GAUGE_X + GAUGE_W + 10.0;
        box[2] = fmin(NOTICE_W, fmax(W - 350.0 - 10.0 - box[0], 200.0));
    }
}

/* Design-unit rectangles at scale s as pixels, 2 px wider each way (antialiased edges), within
 * the frame. */
static int hud_rects_to_pixels(double r[][4], int n, double s, int width, int height,
                               render_rect out[RENDER_HUD_RECTS])
{
    for (int i = 0; i < n; i++) {
        int x0 = (int)floor(r[i][0] * s) - 2, y0 = (int)floor(r[i][1] * s) - 2;
        int x1 = (int)ceil((r[i][0] + r[i][2]) * s) + 2,
            y1 = (int)ceil((r[i][1] + r[i][3]) * s) + 2;
        x0 = x0 < 0 ? 0 : x0, y0 = y0 < 0 ? 0 : y0;
        x1 = x1 > width ? width : x1, y1 = y1 > height ? height : y1;
        out[i] = (render_rect){x0, y0, x1 > x0 ? x1 - x0 : 0, y1 > y0 ? y1 - y0 : 0};
    }
    return n;
}

int render_hud_rects(int width, int height, const render_frame *f,
                     render_rect out[RENDER_HUD_RECTS])
{
    if (hud_compact(width, height)) {
        const double s = compact_scale(width, height);
        double r[RENDER_HUD_RECTS][4];
        const int n = compact_rects(width / s, height / s, f, r);
        return hud_rects_to_pixels(r, n, s, width, height, out);
    }
    const double s = hud_scale(width, height), W = width / s, H = height / s;
    const int nn =
        f->hud.notice_count < RENDER_NOTICES_MAX ? f->hud.notice_count : RENDER_NOTICES_MAX;
    double nb[4];
    notice_box(W, H, &f->hud, nn, nb);
    /* The panels of the draw_* functions (design units), the centre column as one. */
    double r[RENDER_HUD_RECTS][4] = {
        {20, 20, 200, 215},            /* rotor dial */
        {20, 245, 240, 180},           /* flight data */
        {0.5 * W - 252, 18, 504, 300}, /* time, warnings, verdict */
        {W - 230, 20, 210, 300},       /* controls */
        {W - 350, H - 260, 330, 240},  /* H-V inset */
    };
    int n = 5;
    if (f->hud.gauge != RENDER_GAUGE_OFF) {
        const double g[4] = {GAUGE_X, GAUGE_Y, GAUGE_W, GAUGE_H};
        memcpy(r[n++], g, sizeof g);
    }
    if (nn > 0) memcpy(r[n++], nb, sizeof nb);
    const int nc =
        f->hud.callout_count < RENDER_CALLOUTS_MAX ? f->hud.callout_count : RENDER_CALLOUTS_MAX;
    if (nc > 0) {
        /* Inside the centre column's rectangle (it is as wide): only what reaches below it
         * (overlapping rectangles would blend the overlay twice). */
        double cb[4];
        callout_box(W, &f->hud, nc, cb);
        const double below = r[2][1] + r[2][3], bottom = cb[1] + cb[3];
        if (bottom > below) {
            const double rb[4] = {r[2][0], below, r[2][2], bottom - below};
            memcpy(r[n++], rb, sizeof rb);
        }
    }
    return hud_rects_to_pixels(r, n, s, width, height, out);
}

static void draw_notices(cairo_t *cr, double W, double H, const render_hud *h)
{
    const int n = h->notice_count < RENDER_NOTICES_MAX ? h->notice_count : RENDER_NOTICES_MAX;
    if (n <= 0) return;
    double b[4];
    notice_box(W, H, h, n, b);
    panel(cr, b[0], b[1], b[2], b[3]);
    const double size = 18.0 * fmin(b[2] / NOTICE_W, 1.0);
    for (int i = 0; i < n; i++) {
        const render_notice *k = &h->notices[i];
        const hud_rgb c = k->level == RENDER_NOTICE_WARNING   ? c_red
                          : k->level == RENDER_NOTICE_CAUTION ? c_yellow
                                                              : c_white;
        text_fit(cr, b[0] + 14, b[1] + 6 + NOTICE_LINE_H * (i + 0.75), size,
                 k->level != RENDER_NOTICE_INFO, AL_LEFT, c, k->text, b[2] - 28);
    }
}

void render_hud_draw(cairo_t *cr, int width, int height, const render_def *def,
                     const render_frame *f)
{
    render_hud_text t;
    render_hud_format(f, &t);
    if (hud_compact(width, height)) {
        compact_draw(cr, width, height, def, f, &t);
        return;
    }
    const double s = hud_scale(width, height);
    const double W = width / s, H = height / s;
    cairo_save(cr);
    cairo_scale(cr, s, s);
    draw_rotor_dial(cr, def, f, &t);
    draw_flight_data(cr, &t);
    draw_time_and_warnings(cr, W, f, &t);
    draw_controls(cr, W, f, &t);
    if (def->hv_inset) draw_hv_inset(cr, W, H, &f->hud);
    draw_verdict(cr, W, H, &f->hud, &t);
    draw_gauge(cr, &f->hud, &t);
    draw_notices(cr, W, H, &f->hud);
    draw_callouts(cr, W, &f->hud);
    cairo_restore(cr);
}

int render_hud_layout_of(int width, int height, const render_def *def, const render_frame *f,
                         render_hud_layout *out)
{
    memset(out, 0, sizeof *out);
    out->compact = hud_compact(width, height);
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
    cairo_t *cr = cairo_create(sf);
    const bool ok = cairo_status(cr) == CAIRO_STATUS_SUCCESS &&
                    cairo_set_user_data(cr, &layout_key, out, NULL) == CAIRO_STATUS_SUCCESS;
    if (ok) render_hud_draw(cr, width, height, def, f);
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    return ok ? 0 : -1;
}
