/* low_rotor.h: the one low-rotor-RPM warning of autorot, for the horn (audio/) and the HUD's
 * LOW ROTOR RPM, so that the two always agree when they are fed the same rotor speeds.
 *
 * The warning comes on when the rotor speed falls below low_rotor_warning_ratio of its nominal
 * speed Omega_0 and goes off again only when it has risen to low_rotor_warning_ratio +
 * low_rotor_hysteresis_ratio or more (both from the helicopter file, heli_params). The
 * hysteresis keeps a rotor that hovers at the threshold, as it does in a flare, from chattering
 * the horn on and off. It is silent on the ground (after the first gear contact), like the
 * weight-on-wheels inhibit of the MH-60K's, and when the rotor speed is not a
 * finite number.
 *
 * The state is one flag owned by the caller (one per flight: the replay's samples, the window's
 * flight view, audio_flight); update it once per evaluation, in time order. Transitions happen
 * at the evaluations, so a HUD that evaluates every frame and a horn fed every telemetry row
 * agree to within the coarser of the two periods; fed the same rows they agree exactly.
 * Header only (plain inline functions), so that render/ and audio/ can use it without linking
 * the model.
 */
#ifndef AUTOROT_LOW_ROTOR_H
#define AUTOROT_LOW_ROTOR_H

#include <math.h>
#include <stdbool.h>

#include "sim/model/heli.h"

typedef struct low_rotor_warning {
    bool on;
} low_rotor_warning;

/* Starts a flight with the warning off. */
static inline void low_rotor_warning_init(low_rotor_warning *w)
{
    w->on = false;
}

/* The rotor speeds, as ratios of Omega_0, at which the warning comes on (below on_ratio) and
 * goes off (at or above off_ratio). */
static inline double low_rotor_on_ratio(const heli_params *p)
{
    return p->low_rotor_warning_ratio;
}
static inline double low_rotor_off_ratio(const heli_params *p)
{
    return p->low_rotor_warning_ratio + p->low_rotor_hysteresis_ratio;
}

/* Updates the warning for the rotor speed rotor_rad_s (in_flight false: on the ground) and
 * returns whether it is on. */
static inline bool low_rotor_warning_update(low_rotor_warning *w, const heli_params *p,
                                            double rotor_rad_s, bool in_flight)
{
    const double r = rotor_rad_s / p->rotor_speed_rad_s;
    if (!in_flight || !isfinite(r))
        w->on = false;
    else if (w->on)
        w->on = r < low_rotor_off_ratio(p);
    else
        w->on = r < low_rotor_on_ratio(p);
    return w->on;
}

#endif
