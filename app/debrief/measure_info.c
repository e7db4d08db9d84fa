/* measure_info.c: the measures' table, names and phases (see measures.h): plain data, apart
 * from the measurement itself (measures.c), so that the lesson file's parser needs nothing
 * else. */
#include "app/debrief/measures.h"

#include <stdio.h>
#include <string.h>

#include "sim/model/units.h"

#define P(ph) (1u << (ph))
#define TIME_PHASES                                                                                \
    (P(MEASURE_PHASE_ENTRY) | P(MEASURE_PHASE_GLIDE) | P(MEASURE_PHASE_FLARE) |                    \
     P(MEASURE_PHASE_AUTOROTATION) | P(MEASURE_PHASE_RECOVERY) | P(MEASURE_PHASE_FLIGHT))
#define FT_PER_M    (1.0 / UNITS_M_PER_FT)
#define KT_PER_MPS  (1.0 / UNITS_MPS_PER_KT)
#define FPM_PER_MPS (60.0 / UNITS_M_PER_FT)
#define FPS_PER_MPS (1.0 / UNITS_M_PER_FT)
#define DEG_PER_RAD (180.0 / UNITS_PI)

// clang-format off
static const measure_info infos[MEASURE_COUNT] = {
    [MEASURE_ROTOR] = {"rotor_percent", "%", 100.0, 0, 200, TIME_PHASES | P(MEASURE_PHASE_GATE), true, false, false,
        "rotor speed, of Omega_0"},
    [MEASURE_AIRSPEED] = {"airspeed_kt", "kt", KT_PER_MPS, 0, 200, TIME_PHASES | P(MEASURE_PHASE_GATE), true, false, false,
        "airspeed (the horizontal speed in still air)"},
    [MEASURE_DESCENT_RATE] = {"descent_rate_fpm", "ft/min", FPM_PER_MPS, -5000, 10000, TIME_PHASES | P(MEASURE_PHASE_GATE), true, false, false,
        "rate of descent (climb negative)"},
    [MEASURE_ROTOR_MIN] = {"rotor_min_percent", "%", 100.0, 0, 200, TIME_PHASES, false, false, false,
        "the lowest rotor speed in the phase"},
    [MEASURE_ROTOR_MAX] = {"rotor_max_percent", "%", 100.0, 0, 200, TIME_PHASES, false, false, false,
        "the highest rotor speed in the phase"},
    [MEASURE_AIRSPEED_MEAN] = {"airspeed_mean_kt", "kt", KT_PER_MPS, 0, 200, TIME_PHASES, false, false, false,
        "the mean airspeed over the phase"},
    [MEASURE_ROTOR_RECOVERY] = {"rotor_recovery_s", "s", 1.0, 0, 60, TIME_PHASES, false, false, false,
        "from the low-rotor warning coming on to it going off again (0: it never came on)"},
    [MEASURE_ENTRY_DELAY] = {"entry_delay_s", "s", 1.0, 0, 10, P(MEASURE_PHASE_ENTRY), false, false, false,
        "from the power failure to the collective moving down (0.5 deg below its value there)"},
    [MEASURE_CYCLIC_FLARE_HEIGHT] = {"cyclic_flare_height_ft", "ft", FT_PER_M, 0, 2000, P(MEASURE_PHASE_FLARE), false, false, false,
        "the wheel height where the cyclic flare (the last sustained nose-up rotation) starts"},
    [MEASURE_COLLECTIVE_PULL_HEIGHT] = {"collective_pull_height_ft", "ft", FT_PER_M, 0, 2000, P(MEASURE_PHASE_FLARE), false, false, false,
        "the wheel height where the collective flare (its last sustained rise) starts"},
    [MEASURE_LEVEL_HEIGHT] = {"level_height_ft", "ft", FT_PER_M, 0, 500, P(MEASURE_PHASE_FLARE), false, false, false,
        "the wheel height where the nose has come half-way down from the flare's peak attitude"},
    [MEASURE_CYCLIC_FLARE_VS_OPTIMAL] = {"cyclic_flare_vs_optimal_ft", "ft", FT_PER_M, -2000, 2000, P(MEASURE_PHASE_FLARE), false, true, false,
        "the cyclic flare's start height less the optimal landing's"},
    [MEASURE_COLLECTIVE_PULL_VS_OPTIMAL] = {"collective_pull_vs_optimal_ft", "ft", FT_PER_M, -2000, 2000, P(MEASURE_PHASE_FLARE), false, true, false,
        "the collective flare's start height less the optimal landing's"},
    [MEASURE_TOUCHDOWN_SINK] = {"touchdown_sink_fps", "ft/s", FPS_PER_MPS, 0, 100, P(MEASURE_PHASE_TOUCHDOWN), false, false, false,
        "the rate of descent at the touchdown"},
    [MEASURE_TOUCHDOWN_SPEED] = {"touchdown_speed_kt", "kt", KT_PER_MPS, -50, 200, P(MEASURE_PHASE_TOUCHDOWN), false, false, false,
        "the ground speed at the touchdown (backwards negative)"},
    [MEASURE_TOUCHDOWN_PITCH] = {"touchdown_pitch_deg", "deg", DEG_PER_RAD, -45, 45, P(MEASURE_PHASE_TOUCHDOWN), false, false, false,
        "the pitch attitude at the touchdown, nose up positive"},
    [MEASURE_TOUCHDOWN_ROTOR] = {"touchdown_rotor_percent", "%", 100.0, 0, 200, P(MEASURE_PHASE_TOUCHDOWN), false, false, false,
        "the rotor speed at the touchdown"},
    [MEASURE_TOUCHDOWN_ELLIPSE] = {"touchdown_ellipse", "", 1.0, 0, 100, P(MEASURE_PHASE_TOUCHDOWN), false, false, false,
        "E = (u/u_s)^2 + (w/w_s)^2 at the touchdown (the paper's Eq. 18)"},
    [MEASURE_TOUCHDOWN_ELLIPSE_VS_OPTIMAL] = {"touchdown_ellipse_vs_optimal", "", 1.0, -100, 100, P(MEASURE_PHASE_TOUCHDOWN), false, true, false,
        "the touchdown's E less the optimal landing's (what was still possible)"},
    [MEASURE_TOUCHDOWN_DISTANCE] = {"touchdown_distance_ft", "ft", FT_PER_M, 0, 100000, P(MEASURE_PHASE_TOUCHDOWN), false, false, true,
        "the distance from the touchdown to the designated point"},
    [MEASURE_RECOVERY_MIN_HEIGHT] = {"recovery_min_height_ft", "ft", FT_PER_M, 0, 20000, P(MEASURE_PHASE_RECOVERY), false, false, false,
        "the lowest wheel height from the throttle's opening to the end"},
    [MEASURE_HOVER_HEIGHT] = {"hover_height_ft", "ft", FT_PER_M, 0, 1000, P(MEASURE_PHASE_RECOVERY), false, false, false,
        "the mean wheel height over the steady hover that ended the flight"},
    [MEASURE_HOVER_DRIFT] = {"hover_drift_ft", "ft", FT_PER_M, 0, 10000, P(MEASURE_PHASE_RECOVERY), false, false, false,
        "how far the helicopter moved over that steady hover"},
    [MEASURE_HOVER_DISTANCE] = {"hover_distance_ft", "ft", FT_PER_M, 0, 100000, P(MEASURE_PHASE_RECOVERY), false, false, true,
        "the distance from the steady hover's start to the designated point"},
};
// clang-format on

static const char *const phase_names[MEASURE_PHASES] = {
    "entry", "glide", "flare", "autorotation", "recovery", "flight", "gate", "touchdown"};

const measure_info *measure_info_of(measure_id m)
{
    return (unsigned)m < MEASURE_COUNT ? &infos[m] : NULL;
}

int measure_from_name(const char *name)
{
    for (int i = 0; name && i < MEASURE_COUNT; i++)
        if (!strcmp(name, infos[i].name)) return i;
    return -1;
}

const char *measure_phase_name(measure_phase p)
{
    return (unsigned)p < MEASURE_PHASES ? phase_names[p] : NULL;
}

int measure_phase_from_name(const char *name)
{
    for (int i = 0; name && i < MEASURE_PHASES; i++)
        if (!strcmp(name, phase_names[i])) return i;
    return -1;
}

const char *measure_phases_text(unsigned phases, char *buf, size_t size)
{
    size_t len = 0;
    if (size) buf[0] = '\0';
    for (int i = 0; i < MEASURE_PHASES; i++) {
        if (!(phases & P(i))) continue;
        const int n = snprintf(buf + len, size > len ? size - len : 0, "%s%s", len ? ", " : "",
                               phase_names[i]);
        if (n > 0) len += (size_t)n;
    }
    return buf;
}

static const char *const ending_names[] = {"none", "touchdown", "hover", "climb"};

const char *measure_ending_name(measure_ending e)
{
    return (unsigned)e <= MEASURE_END_CLIMB ? ending_names[e] : "none";
}
