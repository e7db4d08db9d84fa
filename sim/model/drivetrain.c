/* drivetrain.c: governor, failure, freewheel and throttle (see drivetrain.h). */
#include "sim/model/drivetrain.h"

#include <math.h>
#include <string.h>

void drivetrain_init(drivetrain *d, double trim_torque_n_m)
{
    memset(d, 0, sizeof *d);
    d->trim_torque_n_m = trim_torque_n_m;
    d->torque_n_m = trim_torque_n_m;
    d->throttle = 1.0;
    d->power_fraction = 1.0;
    d->joined = true;
}

void drivetrain_fail(drivetrain *d, double t_s)
{
    if (d->failed) return;
    d->failed = true;
    d->failure_time_s = t_s;
    d->torque_at_failure_n_m = d->torque_n_m;
}

void drivetrain_cut(drivetrain *d)
{
    d->throttle_used = true;
    d->throttle = 0.0;
}

void drivetrain_set_throttle(drivetrain *d, double throttle)
{
    throttle = throttle < 0.0 ? 0.0 : (throttle > 1.0 ? 1.0 : throttle);
    if (!d->throttle_used && !(throttle < 1.0)) return; /* open, as it always was */
    d->throttle_used = true;
    d->throttle = throttle;
}

/* The throttled engine (drivetrain.h): the power capability's lag, the needles, and the
 * governor through the freewheel once they are joined. */
static double drivetrain_throttled(drivetrain *d, const heli_params *p, double omega_rad_s,
                                   double dt_s)
{
    const double target = d->throttle;
    const double tau = target > d->power_fraction ? p->engine_spoolup_s : p->engine_spooldown_s;
    if (tau > 0.0)
        d->power_fraction += (target - d->power_fraction) * -expm1(-dt_s / tau);
    else
        d->power_fraction = target;
    const double om0 = p->rotor_speed_rad_s, idle = p->engine_idle_ratio * om0;
    const double free =
        idle + (om0 - idle) * fmin(1.0, d->power_fraction / DRIVETRAIN_UNLOADED_POWER);
    if (d->joined)
        d->joined = free >= omega_rad_s - DRIVETRAIN_SPLIT_RATIO * om0;
    else
        d->joined = free >= omega_rad_s - DRIVETRAIN_JOIN_RATIO * om0;
    if (!d->joined) { /* the freewheel overruns: nothing reaches the rotor */
        d->engine_speed_rad_s = free;
        d->torque_n_m = 0.0;
        return 0.0;
    }
    d->engine_speed_rad_s = omega_rad_s;
    const double err = om0 - omega_rad_s;
    double q =
        d->trim_torque_n_m + p->governor_kp_n_m_s * err + p->governor_ki_n_m * d->integral_rad;
    const double q_max = d->power_fraction * p->engine_power_max_w / fmax(omega_rad_s, 1e-3 * om0);
    if (q > 0.0 && q < q_max) d->integral_rad += err * dt_s;
    if (q > q_max) q = q_max;
    if (q < 0.0) q = 0.0;
    d->torque_n_m = q;
    return q;
}

double drivetrain_torque(drivetrain *d, const heli_params *p, double t_s, double omega_rad_s,
                         double dt_s)
{
    if (d->throttle_used && !d->failed) return drivetrain_throttled(d, p, omega_rad_s, dt_s);
    const double err = p->rotor_speed_rad_s - omega_rad_s;
    double q =
        d->trim_torque_n_m + p->governor_kp_n_m_s * err + p->governor_ki_n_m * d->integral_rad;
    const double q_max = p->engine_power_max_w / fmax(omega_rad_s, 1e-3 * p->rotor_speed_rad_s);
    if (d->failed) {
        const double tau = p->engine_spooldown_s;
        const double decay = tau > 0.0 ? exp(-(t_s - d->failure_time_s) / tau) : 0.0;
        const double avail = d->torque_at_failure_n_m * decay;
        q = fmin(q, avail);
        d->engine_speed_rad_s = omega_rad_s * decay; /* the needle only: winding down */
    } else {
        /* Anti-windup: integrate only while the torque is not at a limit. */
        if (q > 0.0 && q < q_max) d->integral_rad += err * dt_s;
        d->engine_speed_rad_s = omega_rad_s;
    }
    if (q > q_max) q = q_max;
    if (q < 0.0) q = 0.0; /* freewheel */
    d->torque_n_m = q;
    return q;
}
