/* touchdown.c: the verdict (see touchdown.h). */
#include "sim/world/touchdown.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/model/units.h"

const char *touchdown_verdict_name(touchdown_verdict v)
{
    switch (v) {
    case TOUCHDOWN_SAFE:
        return "safe";
    case TOUCHDOWN_HARD:
        return "hard";
    case TOUCHDOWN_CRASH:
        return "crash";
    case TOUCHDOWN_NONE:
        break;
    }
    return "none";
}

void touchdown_grade(const heli_params *p, double t_s, double u_mps, double w_mps, double pitch_rad,
                     double omega_rad_s, touchdown_result *out)
{
    memset(out, 0, sizeof *out);
    out->t_s = t_s;
    out->u_mps = u_mps;
    out->w_mps = w_mps;
    out->pitch_rad = pitch_rad;
    out->omega_rad_s = omega_rad_s;
    const double eu = u_mps / p->touchdown_u_max_mps, ew = w_mps / p->touchdown_w_max_mps;
    out->ellipse = eu * eu + ew * ew;
    const double om_ratio = omega_rad_s / p->rotor_speed_rad_s;
    const double u_mph = u_mps / UNITS_MPS_PER_MPH, w_fps = w_mps / UNITS_MPS_PER_FPS;
    const double lim_mph = p->touchdown_u_max_mps / UNITS_MPS_PER_MPH;
    const double lim_fps = p->touchdown_w_max_mps / UNITS_MPS_PER_FPS;

    const bool skids = p->gear_kind == HELI_GEAR_SKIDS;
    if (pitch_rad > p->touchdown_pitch_max_rad) {
        out->verdict = TOUCHDOWN_CRASH;
        snprintf(out->reason, sizeof out->reason,
                 skids ? "heels first at %.1f deg nose-up, beyond %.1f deg: the tail-rotor guard "
                         "strikes"
                       : "tail strike: pitch %.1f deg nose-up exceeds %.1f deg",
                 units_deg(pitch_rad), units_deg(p->touchdown_pitch_max_rad));
    } else if (pitch_rad < p->touchdown_pitch_min_rad) {
        out->verdict = TOUCHDOWN_CRASH;
        snprintf(out->reason, sizeof out->reason,
                 skids ? "toes first at %.1f deg nose-down, beyond %.1f deg: the skids dig in and "
                         "it noses over"
                       : "nose-over: pitch %.1f deg is below %.1f deg",
                 units_deg(pitch_rad), units_deg(p->touchdown_pitch_min_rad));
    } else if (om_ratio < p->touchdown_rotor_min_ratio) {
        out->verdict = TOUCHDOWN_CRASH;
        snprintf(out->reason, sizeof out->reason,
                 "rotor speed %.0f %% is below the %.0f %% needed to cushion the touchdown",
                 100.0 * om_ratio, 100.0 * p->touchdown_rotor_min_ratio);
    } else if (out->ellipse > p->touchdown_crash_factor) {
        out->verdict = TOUCHDOWN_CRASH;
        snprintf(out->reason, sizeof out->reason,
                 "%.1f ft/s down and %.0f mph: %.1f times the touchdown envelope "
                 "(limits %.0f ft/s, %.0f mph)",
                 w_fps, u_mph, sqrt(out->ellipse), lim_fps, lim_mph);
    } else if (out->ellipse > 1.0 || u_mps < -1.5) {
        out->verdict = TOUCHDOWN_HARD;
        if (u_mps < -1.5)
            snprintf(out->reason, sizeof out->reason,
                     skids ? "touched down sliding backwards at %.0f mph (the skids' heels dig in)"
                           : "touched down moving backwards at %.0f mph",
                     -u_mph);
        else
            snprintf(out->reason, sizeof out->reason,
                     "%.1f ft/s down and %.0f mph: outside the envelope of %.0f ft/s and %.0f mph",
                     w_fps, u_mph, lim_fps, lim_mph);
    } else {
        out->verdict = TOUCHDOWN_SAFE;
        snprintf(out->reason, sizeof out->reason,
                 "%.1f ft/s down and %.0f mph: within %.0f ft/s and %.0f mph", w_fps, u_mph,
                 lim_fps, lim_mph);
    }
}

/* ---- Skids: the tail-rotor guard and the ground run. ---- */

void touchdown_ground_crash(const heli_params *p, touchdown_ground_event ev, double after_s,
                            double pitch_rad, touchdown_result *out)
{
    out->verdict = TOUCHDOWN_CRASH;
    if (ev == TOUCHDOWN_GUARD_STRIKE && after_s <= 0.0)
        snprintf(out->reason, sizeof out->reason,
                 "tail-rotor guard strike: the guard touched the ground first, at %.1f deg "
                 "nose-up",
                 units_deg(pitch_rad));
    else if (ev == TOUCHDOWN_GUARD_STRIKE)
        snprintf(out->reason, sizeof out->reason,
                 "tail-rotor guard strike in the ground run, %.2f s after the touchdown, at %.1f "
                 "deg nose-up (never stop the ground run with aft cyclic)",
                 after_s, units_deg(pitch_rad));
    else
        snprintf(out->reason, sizeof out->reason,
                 "nose-over in the ground run, %.2f s after the touchdown: pitch %.1f deg is below "
                 "%.1f deg (the skids' toes dig in)",
                 after_s, units_deg(pitch_rad), units_deg(p->touchdown_pitch_min_rad));
}
