/* drivetrain.h: engine torque at the main rotor, with governor, failure, freewheel and throttle.
 *
 * Before the failure a PI governor on the rotor speed error adds to the trim torque, limited to
 * the power available (Q <= P_max/Omega). At the failure the torque the engine can deliver
 * decays with the spool-down time constant (0: at once, the paper's piston engine). The
 * freewheel means the engine never absorbs torque: Q_e >= 0 always, so the rotor can overspeed.
 *
 * The throttle (the power recovery of practice autorotations; docs/lessons.md, "The power
 * recovery"). A simulated failure (drivetrain_cut) closes the throttle:
 * the engine keeps running, at idle. From then on, or once the throttle is first set below open,
 * the engine has a power capability f, 0 at idle to 1 at full, that follows the throttle
 * position (0 closed .. 1 open) with a first-order lag: engine_spoolup_s while it rises,
 * engine_spooldown_s while it falls. The engine's own speed (the engine needle, at the rotor)
 * is Omega_idle + (Omega_0 - Omega_idle) min(1, f / DRIVETRAIN_UNLOADED_POWER): unloaded, a
 * little power takes it to its governed speed. The needles join (the freewheel engages) when
 * the engine's speed comes within DRIVETRAIN_JOIN_RATIO of the rotor's and split again when
 * it falls DRIVETRAIN_SPLIT_RATIO behind; split, the engine gives the rotor nothing and the
 * governor's integral holds. Joined, the governor drives the rotor again, its torque limited
 * to f P_max / Omega. Until the throttle is used the drivetrain is the governed engine above,
 * operation for operation (a flight without the throttle keeps its telemetry bit for bit).
 *
 * A real failure (drivetrain_fail) after a cut leaves the engine gone as before. Plain data
 * owned by the world; SI units.
 */
#ifndef AUTOROT_DRIVETRAIN_H
#define AUTOROT_DRIVETRAIN_H

#include <stdbool.h>

#include "sim/model/heli.h"

/* Unloaded, the engine reaches its governed speed at this fraction of its power (autorot's
 * choice: an engine turning without its rotor needs only its friction and accessories). */
#define DRIVETRAIN_UNLOADED_POWER 0.25
/* The needles join within 1 % of the rotor's nominal speed (about a needle's width on a dial
 * of 0-120 %) and split again 2 % apart (the hysteresis keeps a governed hover joined). */
#define DRIVETRAIN_JOIN_RATIO  0.01
#define DRIVETRAIN_SPLIT_RATIO 0.02

typedef struct drivetrain {
    double trim_torque_n_m; /* feed-forward: the trim's engine torque */
    double integral_rad;    /* integral of (Omega_0 - Omega) */
    bool failed;
    double failure_time_s; /* when it failed (world time) */
    double torque_at_failure_n_m;
    double torque_n_m; /* the last torque delivered */
    /* The throttle (see above). */
    bool throttle_used;        /* a cut or a throttle below open was seen */
    double throttle;           /* the position: 0 closed (idle) .. 1 open */
    double power_fraction;     /* f: what the engine can deliver now, of engine_power_max_w */
    bool joined;               /* the needles are joined: the engine drives the rotor */
    double engine_speed_rad_s; /* the engine's speed at the rotor (the engine needle) */
} drivetrain;

void drivetrain_init(drivetrain *d, double trim_torque_n_m);

/* Marks the engine failed at time t_s (idempotent). */
void drivetrain_fail(drivetrain *d, double t_s);

/* The simulated failure: the throttle closed to idle now; the engine runs on. */
void drivetrain_cut(drivetrain *d);

/* The throttle's position for the next step, 0 (closed) .. 1 (open); clamped. Open before any
 * cut changes nothing. */
void drivetrain_set_throttle(drivetrain *d, double throttle);

/* Torque to apply over the next step of dt at time t_s and rotor speed omega. */
double drivetrain_torque(drivetrain *d, const heli_params *p, double t_s, double omega_rad_s,
                         double dt_s);

#endif
