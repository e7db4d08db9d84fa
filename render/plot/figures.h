/* figures.h: the paper's figures (Okuno et al. 1991) from plain arrays, on the plot.h layer.
 *
 * Each figure has a definition struct filled by its *_def_default() function, a *_build()
 * that returns the plot_figure (for tests, or to add items before writing; the caller destroys
 * it) and a *_write() that builds, writes (".png" or ".svg", atomically) and destroys.
 *
 * Units: the inputs are SI with angles in radians unless a field's name says otherwise (the
 * H-V boundary is in kt and ft, as an H-V result is quoted). The axes show the units engineers
 * read: ft, kt, ft/s, deg, % of the nominal rotor speed. Conversions use sim/model/units.h.
 *
 * Ownership: nothing is kept; the arrays are read during the call (the figure copies them).
 * Optional arrays are NULL when absent; optional numbers are NaN when absent. Errors are
 * returned as in plot.h; a definition with a missing required array is PLOT_ERR_ARGUMENT.
 */
#ifndef AUTOROT_FIGURES_H
#define AUTOROT_FIGURES_H

#include "render/plot/plot.h"

/* Common output options of every figure (0 = the figure's default). */
typedef struct figures_page {
    const char *title; /* figure title or NULL */
    int width_px, height_px;
    double font_size_px;
} figures_page;

/* ---- H-V diagram (the paper's Figs. 2, 7, 8) ------------------------------------------------ */

typedef struct figures_hv_curve {
    const char *label;       /* "RB-MOD", "gamma = +5 deg" */
    const double *speed_kt;  /* the low-speed unsafe boundary, from the low-hover point */
    const double *height_ft; /*   through the knee to the high-hover point */
    size_t count;            /* >= 2 */
    double low_hover_ft;     /* key points, NaN when not known */
    double high_hover_ft;
    double knee_speed_kt, knee_height_ft;
} figures_hv_curve;

typedef struct figures_hv_def {
    figures_page page;
    const figures_hv_curve *curves; /* curves[0] is the primary: shaded, key points labelled */
    size_t curve_count;             /* 1..8 */
    const double *test_speed_kt;    /* flight-test points, or NULL */
    const double *test_height_ft;
    size_t test_count;
    const char *test_label;             /* default "Flight test" */
    const char *unsafe_label;           /* default "Unsafe region" */
    double max_speed_kt, max_height_ft; /* NaN = automatic */
} figures_hv_def;

figures_hv_def figures_hv_def_default(void);
/* The fill of the primary unsafe region (translucent vermillion). */
plot_color figures_unsafe_color(void);
plot_status figures_hv_build(const figures_hv_def *def, plot_figure **out, plot_error *err);
plot_status figures_hv_write(const figures_hv_def *def, const char *path, plot_error *err);

/* ---- Time histories of a landing (Figs. 10, 12) --------------------------------------------- */

typedef enum figures_panel {
    FIGURES_PANEL_HEIGHT = 1u << 0,     /* height above ground, ft */
    FIGURES_PANEL_U = 1u << 1,          /* horizontal speed, kt */
    FIGURES_PANEL_W = 1u << 2,          /* rate of descent, ft/s (down +) */
    FIGURES_PANEL_PITCH = 1u << 3,      /* pitch attitude, deg */
    FIGURES_PANEL_ROTOR = 1u << 4,      /* rotor speed, % of nominal */
    FIGURES_PANEL_COLLECTIVE = 1u << 5, /* theta_0 at 0.75R, deg */
    FIGURES_PANEL_CYCLIC = 1u << 6,     /* theta_s, deg (nose up +) */
    FIGURES_PANEL_LOAD = 1u << 7,       /* vertical load factor n */
    FIGURES_PANEL_AOA = 1u << 8,        /* blade angle of attack alpha_e at 0.75R, deg */
    FIGURES_PANEL_E_STAR = 1u << 9,     /* the live ghost's E* (issue 12), E* = 1 marked */
    FIGURES_PANEL_ALL = (1u << 10) - 1u
} figures_panel;

typedef struct figures_run {
    const char *label;      /* "optimal", "flight-test pilot" */
    size_t count;           /* samples; >= 2 */
    const double *time_s;   /* since the power failure, increasing */
    const double *height_m; /* each array may be NULL: that run is not drawn there */
    const double *u_mps;
    const double *w_mps; /* rate of descent, down + */
    const double *pitch_rad;
    const double *rotor_speed_rad_s;
    const double *collective_rad;
    const double *cyclic_rad;
    const double *load_factor;   /* n = 1 - (dw/dt)/g */
    const double *blade_aoa_rad; /* alpha_e at 0.75R */
    double touchdown_s;          /* NaN: the last sample */
    /* E*(t): the live ghost's re-plans, on their own times (since the failure), or NULL. */
    const double *e_star_time_s, *e_star;
    size_t e_star_count; /* >= 2 to be drawn */
} figures_run;

typedef struct figures_time_def {
    figures_page page;
    const figures_run *runs; /* runs[0] solid black, then the palette with dashes */
    size_t run_count;        /* 1..8 */
    unsigned panels;         /* FIGURES_PANEL_* bits; 0 = every panel some run has data for */
    int columns;             /* 1 or 2 (panels fill the columns top to bottom); default 2 */
    double nominal_rotor_speed_rad_s;              /* Omega_0: required with rotor speed data */
    double pilot_delay_s;                          /* vertical marker; default 0.5 s; NaN none */
    double touchdown_u_limit_mps;                  /* on the u panel; default 30 mph; NaN none */
    double touchdown_w_limit_mps;                  /* on the w panel; default 8 ft/s; NaN none */
    double load_factor_max;                        /* on the load panel; NaN none (default) */
    double blade_aoa_max_rad;                      /* on the alpha panel; NaN none (default) */
    double collective_min_rad, collective_max_rad; /* on the collective panel; NaN none */
    double safe_landing_lost_s;          /* a vertical line on every panel; NaN none (default) */
    const char *safe_landing_lost_label; /* on the top panels' line; NULL "safe landing lost" */
    /* Spans where the live ghost's gauge was unknown (a failed re-plan, none), seconds since the
     * failure: shaded on the E* panel, and the last one's start a line on every panel; NULL
     * none (default). */
    const double *unknown_from_s, *unknown_to_s;
    size_t unknown_count;
} figures_time_def;

figures_time_def figures_time_def_default(void);
plot_status figures_time_build(const figures_time_def *def, plot_figure **out, plot_error *err);
plot_status figures_time_write(const figures_time_def *def, const char *path, plot_error *err);

/* ---- The flare against height (the debrief) ------------------------------------------------ */

/* Collective, pitch attitude, rotor speed and sink rate against height over the last part of
 * the descent, height up the side as a pilot thinks of the flare, one line per run (the first,
 * the optimum, solid black); each run's collective flare start is a filled circle and its
 * cyclic flare start an open triangle on every panel. A table of the runs' flare figures (one
 * row per run, its line as the swatch) and a note may follow under the panels. */
typedef struct figures_flare_run {
    const char *label;
    size_t count;           /* >= 2 samples, from the failure to the touchdown */
    const double *height_m; /* required */
    const double *collective_rad, *pitch_rad, *rotor_speed_rad_s, *w_mps; /* each may be NULL */
    long collective_start; /* sample index of the collective flare's start, -1 none */
    long cyclic_start;     /* of the cyclic flare's start, -1 none */
} figures_flare_run;

typedef struct figures_flare_def {
    figures_page page;
    const figures_flare_run *runs;
    size_t run_count;                 /* 1..8 */
    double height_max_m;              /* top of the height axis; NaN: automatic (below) */
    double nominal_rotor_speed_rad_s; /* Omega_0, required */
    double collective_min_rad, collective_max_rad; /* reference lines; NaN none (default) */
    double rotor_min_ratio;          /* the touchdown's rotor minimum, a line; NaN none (default) */
    double touchdown_w_limit_mps;    /* a line on the sink-rate panel; default 8 ft/s; NaN none */
    int table_cols;                  /* 0: no table */
    const char *const *table_header; /* table_cols strings or NULL */
    const char *const *table_cells;  /* run_count x table_cols, row-major */
    const char *note;                /* under the table, or NULL */
} figures_flare_def;

figures_flare_def figures_flare_def_default(void);
/* The automatic top of the height axis: 1.3 times the highest flare start of any run, at least
 * 60 ft, rounded up to 10 ft (below 100 ft), 20 ft (below 300 ft) or 50 ft, and at most the
 * highest height of any run. */
double figures_flare_auto_height_m(const figures_flare_def *def);
plot_status figures_flare_build(const figures_flare_def *def, plot_figure **out, plot_error *err);
plot_status figures_flare_write(const figures_flare_def *def, const char *path, plot_error *err);

/* ---- Rotor angle of attack against descent ratio (Fig. 13) ---------------------------------- */

typedef struct figures_vrs_locus {
    const char *label;
    size_t count;                /* >= 2 */
    const double *time_s;        /* for the time labels; may be NULL */
    const double *descent_ratio; /* rate of descent normal to the disk over v_h (x) */
    const double *alpha_rad;     /* rotor angle of attack alpha_R, + with the air from below (y) */
} figures_vrs_locus;

typedef struct figures_vrs_def {
    figures_page page;
    const figures_vrs_locus *loci;
    size_t locus_count;                 /* 1..8 */
    double label_every_s;               /* "1 s", "2 s" ... on the first locus; default 1; 0 none */
    const double *region_descent_ratio; /* vortex-ring region polygon; NULL = the default */
    const double *region_alpha_rad;
    size_t region_count;
} figures_vrs_def;

figures_vrs_def figures_vrs_def_default(void);

/* The documented default vortex-ring region (see figures_vrs.c for its sources and its
 * limits) as a polygon in (descent ratio, alpha_R): fills up to max vertices (at least 3) and
 * returns how many it filled, 0 if max < 3. */
#define FIGURES_VRS_REGION_POINTS 40
size_t figures_vrs_default_region(double *descent_ratio, double *alpha_rad, size_t max);

plot_status figures_vrs_build(const figures_vrs_def *def, plot_figure **out, plot_error *err);
plot_status figures_vrs_write(const figures_vrs_def *def, const char *path, plot_error *err);

/* ---- The path in (h, u, w) (Fig. 9): three projections -------------------------------------- */

typedef struct figures_path {
    const char *label; /* "from high hover" */
    size_t count;      /* >= 2 */
    const double *height_m, *u_mps, *w_mps;
} figures_path;

typedef struct figures_path_def {
    figures_page page;
    const figures_path *paths;
    size_t path_count;            /* 1..8 */
    double touchdown_u_limit_mps; /* the touchdown ellipse on the u-w panel; defaults as above */
    double touchdown_w_limit_mps;
} figures_path_def;

figures_path_def figures_path_def_default(void);
plot_status figures_path_build(const figures_path_def *def, plot_figure **out, plot_error *err);
plot_status figures_path_write(const figures_path_def *def, const char *path, plot_error *err);

/* ---- Model curves (Figs. 4 and 6) ----------------------------------------------------------- */

typedef struct figures_inflow_curve {
    double alpha_rad;            /* rotor angle of attack of this curve */
    bool simple;                 /* simple momentum model (dashed), else modified (solid) */
    const double *descent_ratio; /* nu / v-bar (x) */
    const double *induced_ratio; /* v / v-bar (y) */
    size_t count;                /* >= 2 */
} figures_inflow_curve;

typedef struct figures_inflow_def {
    figures_page page;
    const figures_inflow_curve *curves; /* one colour per distinct alpha, in order */
    size_t curve_count;                 /* 1..32, at most 8 distinct alphas */
    const double *test_descent_ratio;   /* measured points, or NULL */
    const double *test_induced_ratio;
    size_t test_count;
    const char *test_label; /* default "Test data" */
} figures_inflow_def;

figures_inflow_def figures_inflow_def_default(void);
plot_status figures_inflow_build(const figures_inflow_def *def, plot_figure **out, plot_error *err);
plot_status figures_inflow_write(const figures_inflow_def *def, const char *path, plot_error *err);

typedef struct figures_torque_curve {
    const char *label;           /* "modified", "simple" */
    const double *descent_ratio; /* nu / v-bar (x) */
    const double *torque_ratio;  /* C_Q / sigma (y) */
    size_t count;                /* >= 2 */
} figures_torque_curve;

typedef struct figures_torque_def {
    figures_page page;
    const figures_torque_curve *curves;
    size_t curve_count;               /* 1..8 */
    const double *test_descent_ratio; /* measured points, or NULL */
    const double *test_torque_ratio;
    size_t test_count;
    const char *test_label; /* default "Test data" */
    double thrust_ratio;    /* C_T / sigma held, for the panel title; NaN none */
} figures_torque_def;

figures_torque_def figures_torque_def_default(void);
plot_status figures_torque_build(const figures_torque_def *def, plot_figure **out, plot_error *err);
plot_status figures_torque_write(const figures_torque_def *def, const char *path, plot_error *err);

#endif
