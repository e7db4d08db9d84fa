/* ocp_internal.h: the collocation NLP's layout, shared by ocp.c (the problem, IPOPT's callbacks,
 * the solve) and ocp_rows.c (the constraint rows). Private to sim/optimal.
 *
 * Variables: the duration T (scaled by OCP_SCALE_T) first, then per node (mesh points, and
 * Hermite-Simpson's midpoints) nb variables: the nx states, the two controls and, for the
 * modified aerodynamics, the induced velocity; last, in the elastic form, one variable per
 * limit (ocp_limit): its excess over its tolerance. Constraint rows come in blocks (ocp_block), one
 * per kind of constraint, in a table built once by ocp_rows_build; every callback walks that
 * table, so adding a kind of constraint touches ocp_rows.c alone (its functions and one line
 * of its table).
 */
#ifndef AUTOROT_OCP_INTERNAL_H
#define AUTOROT_OCP_INTERNAL_H

#include <IpStdCInterface.h>
#include <stdbool.h>

#include "sim/optimal/collocation.h"
#include "sim/optimal/node.h"
#include "sim/optimal/ocp.h"

#define OCP_INF         1e19
#define OCP_SCALE_T     10.0
#define OCP_SCALE_U     0.2
#define OCP_SCALE_ALPHA 0.2
#define OCP_SCALE_Z     100.0 /* fixed, so that one problem serves every height */
#define OCP_SCALE_V     0.05  /* induced velocity over Omega R: about the hover value */
#define OCP_V_MIN       1e-4  /* v >= 0 keeps C1 = 1/2's sqrt(v vbar) real; its slope needs v > 0 */
#define OCP_BLK         (NODE_NIN + 1) /* a node's variables and the duration */
/* The elastic form's hard bounds on the states whose limits are its rows: the simulation's own
 * envelope (sim/world: 25 % rotor speed, 75 deg of pitch) with a margin. */
#define OCP_ELASTIC_ROTOR_FLOOR 0.3
/* The elastic form's cost of an excess y (in tolerances) is y + q y^2: linear at 0 (an exact
 * penalty: where the limits can be kept, the strict problem's optimum), and with curvature of
 * its own, which the excess variables (linear in every row) otherwise lack. Over the shipped
 * scenarios' hard flights (the lever held, a late flare, a dive) q = 0.25 took fewer iterations
 * than 0 (the flight-test pilot's 4.9 a plan against 5.2, p99 33 against 56) and the hopeless
 * states' re-plans kept to the model's sane regimes (with q = 0 a low hover's plan let the rotor
 * down to 41 %). */
#define OCP_ELASTIC_QUAD      0.25
#define OCP_ELASTIC_PITCH_RAD 1.22 /* 70 deg */
#define OCP_MAX_BLOCKS        12

/* The Jacobian's triplets as a block emits them: structure (rows, cols) and/or values, or
 * neither (counting); e counts the entries. */
typedef struct ocp_jac {
    int *rows, *cols;
    double *vals;
    int e;
} ocp_jac;

/* Where the constraints' curvature goes in the Lagrangian's Hessian, in scaled variables. */
typedef struct ocp_hess_weights {
    double *w;      /* M x NODE_NOUT: the weight of each node output (its second derivatives
                       come from node_hessian) */
    double *tw;     /* M x NODE_NOUT: the weight of each output's coupling with the duration */
    double *rate_t; /* (u_k, T) per node and control, then (T, T) per node (M NODE_NU, then M),
                       added to the node's block; NULL when no block has such terms */
} ocp_hess_weights;

typedef struct ocp_block ocp_block;

/* A start outside its limits (ocp_set_recovery): how far each row limit is relaxed at node j,
 * weight[j] (1 at the start, back to 0 over the recovery) times the start's excess. */
typedef struct ocp_recovery {
    const double *weight;    /* per node */
    double alpha_excess_rad; /* blade angle of attack beyond its limit, margin included */
    double load_excess;      /* load factor beyond its limit, margin included */
    /* The elastic form's rows of the state limits (else the variables' bounds carry them). */
    double pitch_down_excess_rad, pitch_up_excess_rad, rotor_excess_rad_s;
} ocp_recovery;

/* How a block's rows are laid out in time, for moving its multipliers with a shifted solution
 * (ocp_shift): `fixed` leading rows tied to no time (copied), then `positions` x `lanes` rows,
 * position-major; the positions are the nodes 0.. (at_nodes) or the mesh intervals 0.. . */
typedef struct ocp_row_layout {
    int fixed;
    int positions;
    int lanes;
    bool at_nodes;
} ocp_row_layout;

/* One kind of constraint row. Every function but count may be NULL where it has nothing to do
 * (weights, node_curvature, duration_curvature: rows linear in those variables). */
typedef struct ocp_block_ops {
    const char *name;
    /* Its rows in this problem (k: the control, for per-control kinds); 0: absent. */
    int (*count)(const ocp *o, int k);
    void (*bounds)(const ocp *o, const ocp_block *b, double *gl, double *gu);
    /* Values at y; the node caches (o->nodes) hold y's evaluation. */
    void (*values)(const ocp *o, const ocp_block *b, const double *y, double *g);
    /* Jacobian entries, in a fixed order; y and the caches only when J->vals. */
    void (*jacobian)(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J);
    /* Curvature through the node outputs' weights (w, tw) or the controls' coupling with the
     * duration (rate_t, for a kind with control_duration set). */
    void (*weights)(const ocp *o, const ocp_block *b, const double *y, const double *lambda,
                    ocp_hess_weights *hw);
    /* Curvature in node j's own inputs, unscaled (added to node_hessian's block). */
    void (*node_curvature)(const ocp *o, const ocp_block *b, const double *y, const double *lambda,
                           int j, double hn[NODE_NIN][NODE_NIN]);
    /* Curvature in the duration alone, accumulated into *tt (scaled). */
    void (*duration_curvature)(const ocp *o, const ocp_block *b, const double *y,
                               const double *lambda, double *tt);
    bool control_duration; /* writes hw->rate_t */
    void (*layout)(const ocp *o, const ocp_block *b, ocp_row_layout *l);
    /* The elastic form: the excess of each limit (ocp_limit's units) its rows need at values g
     * computed with every excess 0, into need[] (the largest of need and its own); NULL: no
     * elastic limit. */
    void (*excess)(const ocp *o, const ocp_block *b, const double *g, const double *gl,
                   const double *gu, double need[OCP_LIMITS]);
    /* Relaxes the rows' limits (gl, gu hold the unrelaxed ones) for a start outside them; NULL:
     * the block's limits never bind at the start. */
    void (*recover)(const ocp *o, const ocp_block *b, const ocp_recovery *rc, double *gl,
                    double *gu);
} ocp_block_ops;

struct ocp_block {
    const ocp_block_ops *ops;
    int k;   /* the control, for per-control kinds */
    int row; /* first row */
    int n;   /* rows */
};

struct ocp {
    ocp_def def;
    int nx;                 /* states per node */
    int nb;                 /* variables per node: nx + 2, and v for the modified model */
    bool v_var;             /* the induced velocity is an NLP variable (modified aerodynamics) */
    int N;                  /* intervals */
    int M;                  /* nodes: N + 1, or 2N + 1 with midpoints */
    int n, m;               /* NLP variables and constraints */
    int nnz;                /* Jacobian nonzeros */
    int n_elastic;          /* the elastic form: OCP_LIMITS variables after the nodes' (var_e),
                               each a limit's excess over its tolerance; else 0 */
    double tol[OCP_LIMITS]; /* their tolerances (ocp_limit_tolerance) */
    ocp_block blocks[OCP_MAX_BLOCKS]; /* the constraint rows, in row order (ocp_rows_build) */
    int n_blocks;
    double u_start[NODE_NU];
    double h0; /* touchdown height loss. The height variable is z - h0 (scaled), so that the
                  ground (z <= h0) and the touchdown (z(t_f) = h0) are bounds fixed at creation
                  while h0 changes; h0 enters through the start constraint instead. */
    /* Wheel geometry for the clearance rows: bottom of wheel k below the c.g. at pitch Theta is
     * -gx[k] sin Theta + gz[k] cos Theta + gr[k]; gh is the gear height at zero pitch. ng
     * contacts (heli_gear_contacts): 2 for wheels, 3 for skids (toes, heels, tail-rotor guard). */
    double gx[HELI_CONTACTS_MAX], gz[HELI_CONTACTS_MAX], gr[HELI_CONTACTS_MAX], gh;
    int ng;
    double sx[NODE_NX_MAX];
    double t_start;
    double x_start[NODE_NX_MAX];
    double *y, *mult_g, *mult_l, *mult_u, *g;
    double *yl, *yu, *gl, *gu;     /* the bounds IPOPT's problem was made with */
    double *yl0, *yu0, *gl0, *gu0; /* the limits (ocp_bounds), before any recovery */
    int max_iterations;            /* the next solve's (ocp_set_max_iterations) */
    int acceptable_iterations;     /* OCP_REPLAN solves' acceptable stop (ocp_set_acceptable; 0:
                                      IPOPT's 15 and the ocp's 1e-5, as for every other solve) */
    double acceptable_tol, acceptable_constr_viol_tol;
    double recovery_s; /* ocp_set_recovery's; 0: none */
    bool relaxed;      /* IPOPT's problem has relaxed bounds now */
    int *jrow, *jcol;
    int nnz_h;
    int *hrow, *hcol;
    int *hdiag, *htcol; /* Hessian entry of (v, v) and of (v, T) for each variable v */
    double presc_slope[OCP_PRESCRIBED_MAX]; /* the prescribed curve's slopes at its samples */
    bool have_solution;
    /* ocp_checkpoint's copy of the point, its multipliers and start (y, then the multipliers
     * of the rows and of both bounds), and whether it holds one. */
    double *ck;
    double ck_t_start;
    bool ck_have, ck_solution;
    /* Node caches for the current point. */
    node_eval *nodes;
    model_guess *guess;
    double (*hess)[NODE_NIN][NODE_NIN]; /* each node's Hessian block, unscaled inputs */
    double (*blk)[OCP_BLK][OCP_BLK];    /* the same in scaled variables, with the duration's
                                           coupling in column nb; convexified when asked */
    bool have_vals, have_jac;
    int iterations;
    double mu; /* IPOPT's barrier at the last iteration reported (the solve's start: mu_init) */
    IpoptProblem prob;
    bool blend_start;                     /* ocp_set_blend_start */
    bool stop_at_restoration;             /* ocp_set_stop_at_restoration */
    double stop_below_e, stop_below_viol; /* ocp_set_stop_below (e <= 0: off) */
    int stop_below_min_iterations;
    double stop_below_after_s; /* ocp_set_stop_below_after (0: off) */
    double solve_t0;           /* this solve's start (clock_monotonic_s) */
    bool stopped_below;        /* this solve's */
    int closing_iterations;    /* ocp_set_closing (0: off) */
    double closing_viol, closing_dual;
    int soft_limit;    /* this solve's: max_iterations, when closing extends it */
    bool stopped_soft; /* this solve's: at soft_limit, not closing in */
    double stop_above_e, stop_above_viol; /* ocp_set_stop_above (e <= 0: off) */
    int barrier_sides;  /* the bounds with a barrier term (IPOPT's complementarities; 0: not yet
                           counted) */
    double gap_mu;      /* this solve's: the barrier of the subproblem it stopped after */
    bool stopped_above; /* this solve's */
    bool (*interrupt)(void *ctx); /* ocp_set_interrupt */
    void *interrupt_ctx;
    bool interrupted;                                  /* this solve's */
    bool stop_restoration_now, stopped_at_restoration; /* this solve's */
};

/* ---- indices and scaling ---- */

static inline int var_t(void)
{
    return 0;
}
static inline int var_x(const ocp *o, int j, int c)
{
    return 1 + j * o->nb + c;
}
static inline int var_u(const ocp *o, int j, int k)
{
    return 1 + j * o->nb + o->nx + k;
}
static inline int var_v(const ocp *o, int j)
{
    return 1 + j * o->nb + o->nx + NODE_NU;
}

/* The elastic form's excess of limit k over its tolerance (ocp_def.elastic). */
static inline int var_e(const ocp *o, int k)
{
    return 1 + o->M * o->nb + k;
}

/* The elastic form's excess of limit k at y, in its units (0 without the elastic form). */
static inline double ocp_excess(const ocp *o, const double *y, int k)
{
    return o->n_elastic ? o->tol[k] * y[var_e(o, k)] : 0.0;
}

/* A node variable's column in node_eval.jac and its scale. */
static inline int ocp_hcol(const ocp *o, int b)
{
    if (b < o->nx) return b;
    if (b < o->nx + NODE_NU) return NODE_NX_MAX + (b - o->nx);
    return NODE_COL_V;
}

static inline double ocp_vscale(const ocp *o, int b)
{
    if (b < o->nx) return o->sx[b];
    return b < o->nx + NODE_NU ? OCP_SCALE_U : OCP_SCALE_V;
}

static inline colloc_method ocp_method_of(const ocp *o)
{
    return o->def.method == OCP_HERMITE_SIMPSON ? COLLOC_HERMITE_SIMPSON : COLLOC_TRAPEZOIDAL;
}

static inline double node_tau(const ocp *o, int j)
{
    return colloc_node_tau(ocp_method_of(o), o->def.mesh_grading, o->N, j);
}

static inline double interval_frac(const ocp *o, int i)
{
    return colloc_interval(o->def.mesh_grading, o->N, i);
}

/* Time between node j and j + 1 as a fraction of the duration. */
static inline double node_dtau(const ocp *o, int j)
{
    return node_tau(o, j + 1) - node_tau(o, j);
}

/* The physical state's offset from the scaled variable's: z is stored from the touchdown. */
static inline double ocp_xoff(const ocp *o, int c)
{
    return c == NODE_Z ? o->h0 : 0.0;
}

static inline void ocp_unscale(const ocp *o, const double *y, int j, double *x, double *u)
{
    for (int c = 0; c < o->nx; c++) x[c] = o->sx[c] * y[var_x(o, j, c)] + ocp_xoff(o, c);
    for (int k = 0; k < NODE_NU; k++) u[k] = OCP_SCALE_U * y[var_u(o, j, k)];
}

static inline double ocp_v(const ocp *o, const double *y, int j)
{
    return o->v_var ? OCP_SCALE_V * y[var_v(o, j)] : 0.0;
}

/* ---- the row blocks (ocp_rows.c) ---- */

/* Builds o->blocks from the definition (o->nx, nb, M, N, v_var set); returns the row count. */
int ocp_rows_build(ocp *o);
/* The prescribed collective's slopes (o->presc_slope), once at creation. */
void ocp_rows_prescribed_slopes(ocp *o);
void ocp_rows_bounds(ocp *o);
void ocp_rows_values(const ocp *o, const double *y, double *g);
void ocp_rows_jacobian(const ocp *o, const double *y, ocp_jac *J);
/* Whether some block writes rate_t, and whether some has curvature in the duration alone
 * (either needs the Hessian's (T, T) entry). */
bool ocp_rows_control_duration(const ocp *o);
bool ocp_rows_duration_curved(const ocp *o);
void ocp_rows_weights(const ocp *o, const double *y, const double *lambda, ocp_hess_weights *hw);
void ocp_rows_node_curvature(const ocp *o, const double *y, const double *lambda, int j,
                             double hn[NODE_NIN][NODE_NIN]);
void ocp_rows_duration_curvature(const ocp *o, const double *y, const double *lambda, double *tt);

/* Values laid out on `positions` times taus[0..positions-1] (increasing), `lanes` values each
 * (position-major, `stride` apart), read at the times map(tau) of the same positions: linear
 * between the bracketing positions, the end values beyond them. */
typedef double (*ocp_tau_map)(void *ctx, double tau);
void ocp_resample(const double *taus, int positions, int lanes, int stride, const double *old,
                  double *out, ocp_tau_map map, void *ctx);
/* The constraint multipliers old moved in time into out (every block's layout). */
void ocp_rows_resample(const ocp *o, const double *old, double *out, ocp_tau_map map, void *ctx);
void ocp_rows_recover(const ocp *o, const ocp_recovery *rc, double *gl, double *gu);
/* The elastic form: each limit's excess that the point y (its excesses ignored) needs, into
 * need[] (ocp_limit's units). Evaluates the nodes at y (values only). Returns 0, or -1 when the
 * model cannot be evaluated there. */
int ocp_rows_excess_needed(ocp *o, const double *y, double need[OCP_LIMITS]);
/* Mesh interval i's midpoint, as a fraction of the duration. */
double ocp_interval_mid_tau(const ocp *o, int i);

#endif
