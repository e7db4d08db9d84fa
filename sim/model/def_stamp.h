/* def_stamp.h: the project's one convention for definition structs (`*_def`), and its check.
 *
 * The convention (docs/conventions.md, "Definitions"): a `*_def` is filled by its
 * `*_def_default()` (or returned by value from it) and then changed field by field. Nothing may
 * rely on a zeroed definition: a zero is not a default. (Zero-is-default was the other choice, as
 * model_opts has it; it was not taken because many fields' zero already means something else:
 * ocp_def's control_smoothing 0 is "no smoothing" against its default 1e-5, mesh_grading 0 a
 * uniform mesh against 0.75, convexify_mu 0 an exact Hessian against 1e-4, and enums such as
 * ocp_method whose zero is not the default choice.)
 *
 * model_opts is not a definition but a set of departures from the normative model, each false
 * by default; its zero is the normative model by design. A `*_def` without a default function
 * (app/replay_debrief.h's) has no defaults: every field is required or NULL for absent. A part
 * filled by its parent's default (plot_axis_def inside plot_panel_def) follows its parent.
 *
 * The check: a default function stores DEF_STAMP in the definition's `stamp` field and the
 * create (or solve) function refuses a definition without it, with a message naming the default
 * function, so that a zeroed or hand-initialised definition is an error rather than a different
 * problem (a zeroed ocp_def used to select Hermite-Simpson while the default is trapezoidal).
 * Copies of a filled definition keep the stamp. sim/optimal's definitions carry it (ocp_def,
 * landing_def, hv_def, scenario_optimal_def); the other rooms' follow the convention without
 * the check so far.
 */
#ifndef AUTOROT_DEF_STAMP_H
#define AUTOROT_DEF_STAMP_H

/* "adef": what a *_def_default() stores in its definition's `stamp` (never set it otherwise). */
#define DEF_STAMP 0x61646566u

#endif
