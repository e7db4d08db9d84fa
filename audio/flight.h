/* flight.h: the sound's parameter block (synth.h's audio_params) from the flight, one telemetry
 * row at a time, so that the window, the replay's soundtrack and the tests derive it the same
 * way.
 *
 * audio_params_from_row() is pure: the continuous fields of one row (sim/files/telemetry.h)
 * and the helicopter (the scenario's, whose mass_kg is the gross weight):
 *   rotor_rad_s = row rotor speed, rotor_nominal_rad_s = Omega_0, blade_count = b,
 *   thrust_ratio = thrust_n / (mass_kg g), airspeed_mps = u_mps (the model has no wind, so the
 *   horizontal speed is the airspeed), descent_rate_mps = w_mps, inflow_ratio = lambda,
 *   advance_ratio = mu, engine_failed = row engine_failed != 0, engine_torque_ratio =
 *   engine_torque_n_m Omega_0 / engine_power_max_w (the engine's torque over its torque at full
 *   power and the nominal rotor speed). The warning and the events are left clear.
 *
 * audio_flight_update() adds what needs the flight so far, held in an audio_flight (one per
 * flight, rows fed in time order, owned by the caller, no heap):
 *   - the touchdown: with the flight's touchdown record (session_summary.touchdown; in the
 *     window the live summary, in a replay the final one), at the first row whose time_s is at
 *     or after its t_s, with its sink rate w_mps; a crash with it when its verdict is
 *     TOUCHDOWN_CRASH. Without one (NULL), at the first row with a gear force, with the larger
 *     rate of descent of that row and the one before (no crash: no verdict). One touchdown per
 *     flight, as the session grades one.
 *   - the low-rotor warning: sim/model/low_rotor.h's, in flight until that touchdown. A HUD
 *     that shows audio_params.low_rotor, or calls low_rotor_warning_update with the same rows,
 *     agrees with the horn.
 * Nothing allocates or prints; the functions are thread-safe on distinct audio_flights.
 */
#ifndef AUTOROT_AUDIO_FLIGHT_H
#define AUTOROT_AUDIO_FLIGHT_H

#include <stdbool.h>
#include <stdint.h>

#include "audio/synth.h"
#include "sim/files/telemetry.h"
#include "sim/model/heli.h"
#include "sim/model/low_rotor.h"
#include "sim/world/touchdown.h" /* the type only: audio links no ODE */

typedef struct audio_flight {
    low_rotor_warning warning;
    bool landed;         /* the touchdown has happened */
    uint32_t touchdowns; /* 0 or 1 */
    uint32_t crashes;    /* 0 or 1 */
    double sink_mps;     /* at the touchdown */
    double prev_w_mps;   /* the previous row's rate of descent (touchdown without a record) */
} audio_flight;

void audio_flight_init(audio_flight *f);

void audio_params_from_row(const telemetry_row *r, const heli_params *h, audio_params *out);

void audio_flight_update(audio_flight *f, const telemetry_row *r, const heli_params *h,
                         const touchdown_result *td, audio_params *out);

#endif
