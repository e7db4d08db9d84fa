/* app_pilot.h: who flies a headless run (`--pilot` of sim and replay), and the optimal landing
 * that the optimal pilot tracks and the replay shows as the ghost.
 *
 * --pilot hold | schedule | flight-test | optimal | recorded:FILE.csv; without it, the
 * scenario's pilot. The optimal landing is solved through scenario_optimal_solve() only (the
 * optimizer is its owner's), once per run, and kept here; a failed solve is a status and a
 * message, never a crash: the replay then flies without a ghost, and the optimal pilot cannot
 * fly (exit 1). Units SI; the app owns these structs (plain data with heap members freed by
 * the *_free functions).
 */
#ifndef AUTOROT_APP_PILOT_H
#define AUTOROT_APP_PILOT_H

#include <stdbool.h>
#include <stddef.h>

#include <jansson.h>

#include "app/cli/cli.h"
#include "input/pilots.h"
#include "input/recording.h"
#include "sim/files/scenario.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/world/pilot.h"
#include "sim/world/session.h"

/* The optimal landing from the scenario's failure. */
typedef struct app_optimal {
    bool attempted;    /* a solve was made */
    bool usable;       /* it converged (success or acceptable): a ghost to show and track */
    ocp_status status; /* the solver's status */
    char message[256]; /* why it is not usable */
    double solve_s;    /* wall time of the solve */
    scenario_optimal so;
} app_optimal;

/* Solves, with the helicopter's control rate limits unless rate_limits is false (the
 * paper's problem). Never fails hard: look at usable and message. */
void app_optimal_solve(app_optimal *o, const scenario *sc, model_aero aero, bool rate_limits);
void app_optimal_free(app_optimal *o);
/* "success", "iteration_limit", ..., or "not solved". */
const char *app_optimal_status_name(const app_optimal *o);

typedef struct app_pilot {
    scenario_pilot_kind kind;
    const char *recording_path; /* recorded: the FILE of --pilot recorded:FILE (~/ and $HOME/
                                   expanded, as a shell does not after "recorded:") */
    char recording_expanded[4096];
    recording rec;
    bool have_rec;
    pilot pl;
    bool have_pl;
    pilot inner; /* app_pilot_wrap_recovery: the pilot the power recovery flies around */
    bool have_inner;
} app_pilot;

/* The --pilot option's help text (the allowed values). */
#define APP_PILOT_CHOICES "hold, schedule, flight-test, optimal, recorded:FILE.csv"

/* Every --pilot value in argv, in order, for a command that flies several (cli keeps the last
 * one only); opts are its options (to skip the values of the others). Returns the count, or -1
 * with c->err filled (more than max; what names them: "flights"). */
int app_pilot_collect(cli *c, const cli_opt *opts, int n_opts, int argc, char **argv,
                      const char **out, int max, const char *what);

/* Reads --pilot (or the scenario's pilot). Returns 0, or -1 with c->err (bad value). */
int app_pilot_choose(cli *c, const scenario *sc, app_pilot *ap);

/* Creates the pilot for the scenario: loads and checks the recording (recorded), or tracks
 * o's landing (optimal; o must be usable). m is the run's model (flight-test trims with it).
 * Returns 0; 2 with ferr filled (bad input: a bad recording, or a flight-test pilot with no
 * autorotation at its glide speed inside the rigging, named as the scenario's
 * flight_test.glide_speed_kt); 1 with msg (cannot fly). */
int app_pilot_create(app_pilot *ap, const scenario *sc, const model *m, const app_optimal *o,
                     file_error *ferr, char *msg, size_t msg_size);
void app_pilot_free(app_pilot *ap);

/* A lesson's power recovery around the created pilot (input/pilots.h pilot_recovery_create):
 * ap->pl becomes the recovery, flying the pilot it was. Not for a recording (which holds its own
 * throttle): returns 0 doing nothing then. Returns 0, or 1 with msg. */
int app_pilot_wrap_recovery(app_pilot *ap, const pilot_recovery_def *d, const model *m, char *msg,
                            size_t msg_size);

/* A manual failure (failure.manual) needs someone to trigger it: the trainee in `autorot fly`,
 * or, in a headless run, a recording that holds the step where it was triggered (the recorded
 * pilot's file supplies it). Refuses a manual-failure scenario for any other headless pilot, or
 * ap NULL (a command without a pilot: optimal), and a loaded complete recording without a
 * failure row (a partial one is flown to where it ends).
 * Returns 0, or -1 with ferr (bad input: exit status 2). Call it again once a recording is
 * loaded (app_pilot_create). */
int app_pilot_check_failure(const app_pilot *ap, const scenario *sc, file_error *ferr);

/* A recorded pilot's keys of a run's summary: "recording_partial" (true when the recording was
 * cut short and the run flew what it holds). Nothing for the other pilots. */
void app_pilot_summary_add(const app_pilot *ap, json_t *o);

/* What a recording decides of the session (recording_session_setup): its failure, and the
 * steps of a partial recording. Nothing for the other pilots. */
void app_pilot_session_setup(const app_pilot *ap, session_def *d);

#endif
