/* ocp.h: the optimal landing after the power failure by direct collocation, solved by IPOPT.
 *
 * Phase B of docs/model.md 15.2: from a given state at the end of the pilot's delay (t_start since
 * the failure) to the touchdown at a free final time, engine torque 0, controls free within
 * their rigging, minimising the touchdown ellipse E = (u/u_s)^2 + (w/w_s)^2 (Eq. 19) subject to
 * z(t_f) = h0, Theta(t_f) = 0 (the point mass: phi(t_f) = -i_s), u(t_f) >= 0, z <= h0 on the
 * way (stay above the ground; with wheel_clearance, every wheel at its pitch attitude) and the path
 * constraints of Eq. 22: blade angle of attack at 0.75R, load factor, pitch attitude, rotor speed.
 * Phase A (the delay, controls frozen at trim) is not in the NLP: landing.c integrates it
 * beforehand, since its initial state is given. The height variable is z - h0, so that the
 * ground and the touchdown are bounds (no rows) whatever h0 the next solve has.
 *
 * Transcription: trapezoidal (the default) or Hermite-Simpson (separated form, midpoints as
 * variables), on `intervals` intervals of phase B graded toward both ends (mesh_grading).
 * Variables are scaled: states by (100 m, 20 m/s, 10 m/s, 0.3 rad, 0.3 rad/s, Omega_0),
 * controls by 0.2 rad, duration by 10 s. Exact sparse first derivatives from node.c; the
 * Hessian of the Lagrangian per node by central differences of those exact gradients, each
 * node's block made positive definite while the cold barrier is large (convexify_mu), or
 * IPOPT's limited-memory approximation. The kinks of the model are smoothed for the optimizer
 * (model_opts.smooth, docs/model.md 6.2 and 9).
 *
 * An ocp is created once for a problem (its bounds are fixed then, as IPOPT requires) and can
 * be solved many times: the initial state and the touchdown height enter through constraints,
 * so a re-plan from a nearby state, or the next point of an H-V sweep, reuses the problem and
 * warm-starts from the last primal and dual solution. One solve at a time per process (Debian's
 * IPOPT uses sequential MUMPS). The ocp owns its arrays and its IPOPT problem; it never prints
 * unless print_level > 0.
 */
#ifndef AUTOROT_OCP_H
#define AUTOROT_OCP_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/model/def_stamp.h"
#include "sim/model/model.h"
#include "sim/optimal/trajectory.h"

#define OCP_PRESCRIBED_MAX 512

typedef enum ocp_method {
    OCP_HERMITE_SIMPSON = 0,
    OCP_TRAPEZOIDAL,
} ocp_method;

typedef enum ocp_status {
    OCP_SUCCESS = 0,        /* IPOPT converged to the tolerance */
    OCP_ACCEPTABLE,         /* converged to the acceptable tolerance only */
    OCP_INFEASIBLE,         /* IPOPT found the constraints locally infeasible */
    OCP_MAX_ITERATIONS,     /* iteration or time limit */
    OCP_RESTORATION_FAILED, /* the restoration phase failed */
    OCP_SOLVER_ERROR,       /* any other IPOPT failure */
    OCP_MODEL_ERROR,        /* the model could not be evaluated at the start */
    OCP_BAD_DEFINITION,     /* a definition outside its range */
    OCP_INTERRUPTED,        /* the caller's interrupt (ocp_set_interrupt) stopped it */
} ocp_status;

/* [C] The limits an elastic problem (ocp_def.elastic) may exceed, each at a cost of its excess
 * in tolerances (ocp_limit_tolerance): the excess is the most the landing exceeds the limit by
 * anywhere (beyond what a start outside it is given, ocp_set_recovery). */
typedef enum ocp_limit {
    OCP_LIMIT_BLADE_AOA = 0,       /* alpha_e above blade_aoa_max (rad) */
    OCP_LIMIT_LOAD,                /* load factor above load_factor_max */
    OCP_LIMIT_ROTOR,               /* rotor speed below rotor_speed_min (rad/s) */
    OCP_LIMIT_PITCH_DOWN,          /* pitch attitude below pitch_min (rad) */
    OCP_LIMIT_PITCH_UP,            /* above pitch_max (rad) */
    OCP_LIMIT_WHEEL,               /* a wheel below the ground before the touchdown (m) */
    OCP_LIMIT_TOUCHDOWN_NOSE_DOWN, /* the touchdown's pitch below 0 (rad) */
    OCP_LIMIT_TOUCHDOWN_NOSE_UP,   /* above 0 (rad) */
    OCP_LIMITS
} ocp_limit;

/* Fill with ocp_def_default, then change fields (sim/model/def_stamp.h): a zero is not a
 * default here (method 0 is Hermite-Simpson, smoothing 0 none), and ocp_create refuses a
 * definition that ocp_def_default did not fill. */
typedef struct ocp_def {
    unsigned stamp;       /* set by ocp_def_default (DEF_STAMP); do not set */
    model model;          /* dynamics and aerodynamics; smoothing is switched on */
    ocp_method method;    /* default trapezoidal (see ocp_def_default for why) */
    int intervals;        /* mesh intervals of phase B, default 100 */
    double height_loss_m; /* h0: z(t_f), the height above the ground at the failure (the
                             first solve's; ocp_set_height_loss changes it) */
    double u_limit_mps;   /* u_s of the ellipse */
    double w_limit_mps;   /* w_s of the ellipse */
    double duration_min_s, duration_max_s; /* bounds on t_f - t_start */
    /* Fig. 11: a prescribed collective history (times since the failure); the cyclic stays
     * free. n_prescribed = 0: the collective is free. */
    int n_prescribed;
    double prescribed_t_s[OCP_PRESCRIBED_MAX];
    double prescribed_collective_rad[OCP_PRESCRIBED_MAX];
    /* Solver settings. */
    int max_iterations;          /* default 1000 */
    double tolerance;            /* IPOPT tol, default 1e-7 */
    double max_cpu_s;            /* default 60 */
    int print_level;             /* IPOPT's, default 0 (silent) */
    char output_file[512];       /* IPOPT's output file, empty: none */
    bool derivative_test;        /* run IPOPT's first-order derivative test before solving */
    bool exact_hessian;          /* default true; false: IPOPT's limited-memory approximation */
    bool fast_steps;             /* default false; true: IPOPT's fast_step_computation (no
                                    residual check of the search direction, so no iterative
                                    refinement): the landing's and the H-V's solves */
    bool wheel_clearance;        /* [C] no wheel touches the ground before the touchdown (the
                                    gear geometry at the pitch attitude); false: the paper's
                                    z <= h0 on the c.g. reference */
    double control_smoothing[2]; /* rho_k of sum_k rho_k * integral of the scaled control k's
                                    rate squared (collective, cyclic), added to E to keep the
                                    controls from chattering (default 1e-5 each, the paper's
                                    form; ocp_def_flyable's for a pilot; 0: none). The
                                    reported objective is E alone. */
    /* [C] The pilot's control rates (collective, cyclic; 0: unlimited, the paper's form). With
     * a rate, the control starts from its value at the end of the delay (ocp_set_start) and
     * moves no faster than this anywhere (Hermite-Simpson: the slope of each interval's control
     * quadratic at both its ends): the optimum then no longer flicks the cyclic
     * between its stops on the arcs where the pitch rides its limit (docs/model.md 11's optional
     * rate bound, applied to both controls). */
    double control_rate_max_rad_s[2];
    double mesh_grading; /* 0 uniform; a in [0, 1): the end intervals (1-a)/(1+a) of the
                            middle ones (default 0.75) */
    /* While IPOPT's barrier is above this, each node's block of the Lagrangian's Hessian, with
     * its coupling to the duration, is replaced by the nearest positive definite matrix
     * (psd.h); below it the exact Hessian. 0: exact throughout. Default 1e-4: the cold
     * barrier's first four values (0.1 to 1.8e-4) convexified, the warm starts' 1e-4 and
     * below exact. See ocp.c for why and what it measured. */
    double convexify_mu;
    /* [C] The elastic form (the survivability gauge's, replan_def_gauge): the path limits of
     * Eq. 22 (blade angle of attack, load factor, pitch attitude, rotor speed's floor), the
     * wheels' clearance and the touchdown's pitch may be exceeded, each at a cost y + y^2/4 of
     * its excess y in tolerances (ocp_limit), added to E: the problem then has a solution
     * from any state, and its E* = E + the costs. Where the limits can be kept, E* is the
     * strict problem's (an exact penalty: a limit is exceeded only where keeping it would
     * raise E by more than the cost); E* <= 1 only if a landing with E <= 1 exists whose
     * excesses are each under their tolerance; E* > 1 certifies that no landing within the
     * limits has E <= 1 (docs/model-notes.md, "The elastic landing problem"). Rigid dynamics
     * only (the point mass ignores it). Default false. */
    bool elastic;
    int threads; /* threads for the per-node derivatives and Hessian blocks, 1 to 8
                    (default 2, the budget's two cores; IPOPT itself and MUMPS stay
                    sequential); 1 where processes already share the cores */
} ocp_def;

/* Defaults: trapezoidal with 100 intervals, durations 0.5 to 120 s, the S-58's limits
 * left zero (the caller sets model, height loss and limits); stamps d (def_stamp.h). */
void ocp_def_default(ocp_def *d);

/* The helicopter's control rate limits (heli_params' collective and cyclic rates) into d, or
 * none (the paper's form) when p is NULL. */
void ocp_def_rate_limits(ocp_def *d, const heli_params *p);

/* The problem a pilot can fly (the ghost's, Fig. 11's non-optimal path, the live plans): the
 * rate limits above and the pilot's effort, control_smoothing 3e-4 on the collective and 1e-3
 * on the cyclic, which keeps the cyclic from weaving on the arcs where the pitch rides a limit
 * (E about 0.6 % higher; ocp.c has the figures); p NULL: the paper's form (no limits, 1e-5). */
void ocp_def_flyable(ocp_def *d, const heli_params *p);

typedef struct ocp ocp;

typedef struct ocp_result {
    ocp_status status;
    char message[256];
    int ipopt_status; /* IPOPT's ApplicationReturnStatus */
    int iterations;
    double solve_time_s;
    double objective;          /* E at the touchdown; elastic: E plus the limits' costs */
    double ellipse;            /* E at the touchdown alone */
    double excess[OCP_LIMITS]; /* elastic: each limit's excess (ocp_limit's units), else 0 */
    double touchdown_time_s;   /* since the failure */
    double touchdown_u_mps, touchdown_w_mps;
    double max_constraint_violation; /* scaled, at the returned point */
    bool bounded; /* stopped at a point within ocp_set_stop_below's bound, not the optimum */
    bool above;   /* stopped at a point ocp_set_stop_above found above its bound, not the
                     optimum: objective is that point's, gap its estimated excess over it */
    double gap;   /* above: the barrier's gap, barrier sides x the barrier (E's units) */
} ocp_result;

/* Returns NULL with a message if the definition is out of range, was not filled by
 * ocp_def_default, or memory runs out. */
ocp *ocp_create(const ocp_def *def, char *err, size_t err_size);
void ocp_destroy(ocp *o);

/* The state at the start of phase B: time since the failure, the state (the model's order,
 * node.h) and the controls then (collective, cyclic: where a rate-limited control starts; else
 * unused, may be NULL). Set before each solve; a re-plan just sets a new one. */
void ocp_set_start(ocp *o, double t_start_s, const double *x0, const double *u0);

/* The touchdown height loss h0 for the next solve. The stored solution keeps its z (the height
 * lost since the failure), so a warm start begins from it with the ground moved. */
void ocp_set_height_loss(ocp *o, double h0_m);

/* The cold-start guess: resampled from a trajectory that starts at t_start (its end is the
 * guessed touchdown). Also clears the warm-start multipliers. Returns 0 or -1. */
int ocp_set_guess(ocp *o, const trajectory *guess);

/* Moves the last solution's start to t_start_s (later than its own, seconds since the failure):
 * the remaining flight, every node's variables and every multiplier read at the same time since
 * the failure on the shorter horizon, so that a re-plan from where the helicopter is now starts
 * from the plan it was flying (then ocp_set_start the state now, and solve with OCP_REPLAN).
 * Heights stay heights above the ground. Returns 0, or -1 without a solution, for an earlier
 * start, or when less than duration_min_s would remain (nothing changes then). */
int ocp_shift(ocp *o, double t_start_s);

/* For a start outside the limits (a pilot's state past the pitch attitude, rotor speed, blade
 * angle of attack or load factor limit, or about to pass them): from the next solve on, each
 * limit the start exceeds is relaxed to the start's excess (an outward pitch rate counted as
 * arrested, the rotor's decay as going on for half a second, plus a small margin) for 0.5 s and
 * back to the limit linearly over recovery_s, so that the landing recovers to its limits
 * instead of being infeasible. 0 (the default): the limits hold everywhere. The problem's
 * bounds are remade for each solve that needs it (IPOPT copies them when its problem is made);
 * the solution and multipliers are kept. */
void ocp_set_recovery(ocp *o, double recovery_s);

/* From the next OCP_REPLAN solve on: the shifted plan's node 0 is made the start (its state and
 * controls), the difference fading over the first part of the plan (ocp.c says how), so that
 * a pilot who has flown otherwise than the plan (a dive against its recovery) does not leave the
 * re-plan's barrier with an infeasible start. Default off. */
void ocp_set_blend_start(ocp *o, bool on);

/* From the next OCP_REPLAN solve on: a solve that enters IPOPT's restoration phase (no step of
 * its barrier problem reduced the infeasibility enough: the shifted plan is far from any
 * feasible point, as when the pilot has flown away from it) stops there with
 * OCP_RESTORATION_FAILED, for a caller with a cold start to fall back on: the restoration's
 * iterations, 20 to 60 where the warm start then failed anyway, go to the cold solve. Default
 * off. */
void ocp_set_stop_at_restoration(ocp *o, bool on);

/* From the next solve on, until set again: a solve that has made at least min_iterations
 * iterations stops at the first iterate feasible within max_violation (the largest constraint
 * violation, in the problem's own units as IPOPT reports it) whose objective is at most e_max,
 * if the point it returns is so too (checked again from its constraints, E and the limits'
 * costs): a landing that reaches E at most e_max exists, though the best is not found, so the
 * optimum E* is at most it. The result is then OCP_ACCEPTABLE with `bounded` set and E of that
 * point as its objective. Why: the gauge's verdict (E* <= 1: a safe landing exists) needs a
 * witness, not the optimum, and its long re-plans (the dive's: 24 to 58 iterations) make it
 * unknown meanwhile. e_max <= 0: off (the default). */
void ocp_set_stop_below(ocp *o, double e_max, double max_violation, int min_iterations);

/* And from the next solve on, until set again: ocp_set_stop_below's stop also once the solve has
 * run this long on the wall clock, whatever its iterations (0: off, the default). Not
 * deterministic: for a solver racing the clock (the window's gauge). */
void ocp_set_stop_below_after(ocp *o, double seconds);

/* From the next solve on, until set again: a solve that lowers its barrier (IPOPT has solved
 * the subproblem of the barrier before, mu, to its own test) at an iterate feasible within
 * max_violation whose objective less the barrier's gap is above e_min stops there: E* is then
 * above e_min, estimated. The gap is sides x mu, sides the bounds and inequality sides that
 * carry a barrier term: on the central path of a convex problem the objective exceeds the
 * optimum by exactly that, and an interior point's iterates approach this problem's local
 * optimum along it (measured: the dive's cold solve at 3.5 s after the failure stopped at E
 * 12.46 with a gap of 4.64, where it converged 14 iterations later to 12.31). The point IPOPT
 * returns is checked again (feasible, objective less gap above e_min); the result is then
 * OCP_ACCEPTABLE with `above` set, the point's E as its objective and the gap in `gap`. Why:
 * the gauge's verdict "no safe landing" needs E* clearly above 1, not its value, and the cold
 * solve at the moment a landing is lost takes 60 to 230 iterations to the optimum. A re-plan's
 * barrier does not fall (OCP_REPLAN), so only cold and OCP_WARM solves can stop so. e_min <= 0:
 * off (the default). */
void ocp_set_stop_above(ocp *o, double e_min, double max_violation);

/* From the next solve on, until set again: the iteration limit (ocp_set_max_iterations) is
 * soft: past it a solve goes on while its iterate is closing in (the largest constraint
 * violation at most max_violation and IPOPT's dual infeasibility at most max_dual), to
 * max_iterations in all; one that is not stops as at its limit (OCP_MAX_ITERATIONS). Why: at
 * the moment a landing is lost the gauge's warm re-plan reached its 60-iteration limit 2 or 3
 * iterations short of converging (the R22's held flight: violation 3e-3, dual 0.1 at 60,
 * converged at 78), and the cold solve it then fell back on took 228 more. max_iterations at
 * most the limit: off (the default). */
void ocp_set_closing(ocp *o, int max_iterations, double max_violation, double max_dual);

/* From the next solve on, until set again: fn(ctx) is asked at each of IPOPT's iterations, and
 * a true answer stops the solve there (OCP_INTERRUPTED; the iterate is no solution). fn runs on
 * the solving thread, inside IPOPT. NULL: none (the default). Why: the planner's solver gives
 * up a long solve once a newer state is certified to have no safe landing (planner.c). */
void ocp_set_interrupt(ocp *o, bool (*fn)(void *ctx), void *ctx);

/* A copy of the point now (the last solution, or whatever the last solve left), its
 * multipliers and start, which ocp_restore puts back (-1: no copy): a re-plan whose warm and
 * cold solves both failed can start once more from the plan it had. */
void ocp_checkpoint(ocp *o);
int ocp_restore(ocp *o);

/* The next solves' iteration limit (0: the definition's). */
void ocp_set_max_iterations(ocp *o, int max_iterations);

/* For the next OCP_REPLAN solves: stop at IPOPT's acceptable point once iterations iterates in a
 * row have the scaled NLP error under tol and the constraints' violation under
 * constr_viol_tol (OCP_ACCEPTABLE). Some re-plans from a flat optimum creep along it with the
 * dual infeasibility a few times the tolerance until the iteration limit (docs/model-notes.md,
 * "The planner"). 0 iterations: off (IPOPT's 15 iterations at the ocp's 1e-5, which a solve
 * to 1e-4 never uses). Cold and OCP_WARM solves always have it off. */
void ocp_set_acceptable(ocp *o, int iterations, double tol, double constr_viol_tol);

/* Where a solve starts. Both warm starts take the last solution and all its multipliers (and
 * fall back to cold without one); they differ in the barrier they restart IPOPT with. */
typedef enum ocp_start {
    OCP_COLD = 0, /* from the guess (ocp_set_guess), barrier 0.1 */
    OCP_WARM,     /* continuation: the next point of a sweep, a step away; barrier 1e-4 */
    OCP_REPLAN,   /* a nearby state (a few knots or feet): the barrier where the last solve
                     ended (tolerance / 10), so a few Newton steps finish it */
} ocp_start;

/* Solves. Returns the status (also in res). */
ocp_status ocp_solve(ocp *o, ocp_start start, ocp_result *res);

/* The last solution as a trajectory of phase B (mesh and midpoints), allocated into out. */
int ocp_solution(const ocp *o, trajectory *out);

/* Whether the last solve converged, so that a warm start has something to start from. */
bool ocp_has_solution(const ocp *o);

const char *ocp_status_name(ocp_status s);

/* An elastic limit's tolerance for p (ocp_limit's units): an excess of y tolerances costs
 * y + y^2/4 in E*. The touchdown's pitch: the grading's nose-over and tail-strike limits; the
 * rotor speed: the margin between the optimizer's floor and the grading's crash floor; the
 * blade angle of attack 2 deg, the load factor 0.1, the pitch attitude 5 deg, a wheel
 * 0.25 m. */
double ocp_limit_tolerance(const heli_params *p, ocp_limit k);
/* "blade angle of attack", "rotor speed", ...: the words of a plan's message. */
const char *ocp_limit_name(ocp_limit k);
/* Process-wide, for main() only (a library must not change its host's allocator): MUMPS frees
 * its workspace and allocates it again at every factorisation, and glibc's malloc by default
 * gives the freed top of the heap back to the system, so that every factorisation faults its
 * pages in anew. This takes blocks up to 32 MB from the heap and keeps 64 MB of free heap. On
 * the default landing: 1212 page faults instead of 4493, a factorisation 1.3 ms instead of
 * 2.0-2.6 ms, the same peak memory. Returns 0, or -1 where the C library has no such setting
 * (nothing changes then). */
int ocp_tune_process_allocator(void);

/* "trapezoidal" or "hermite-simpson", the command line's and the JSON's names. */
const char *ocp_method_name(ocp_method m);
/* The same names indexed by ocp_method, NULL-terminated (the --method choices). */
const char *const *ocp_method_names(void);
const ocp_def *ocp_get_def(const ocp *o);

#endif
