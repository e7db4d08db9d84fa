/* flight.c: telemetry row -> audio_params (flight.h). */
#include "audio/flight.h"

#include <math.h>
#include <string.h>

void audio_flight_init(audio_flight *f)
{
    memset(f, 0, sizeof *f);
    low_rotor_warning_init(&f->warning);
}

void audio_params_from_row(const telemetry_row *r, const heli_params *h, audio_params *out)
{
    memset(out, 0, sizeof *out);
    out->rotor_rad_s = r->rotor_rad_s;
    out->rotor_nominal_rad_s = h->rotor_speed_rad_s;
    out->blade_count = h->blade_count;
    out->thrust_ratio = r->thrust_n / (h->mass_kg * HELI_G_MPS2);
    out->airspeed_mps = r->u_mps;
    out->descent_rate_mps = r->w_mps;
    out->inflow_ratio = r->lambda;
    out->advance_ratio = r->mu;
    out->engine_failed = r->engine_failed != 0.0;
    out->engine_torque_ratio = r->engine_torque_n_m * h->rotor_speed_rad_s / h->engine_power_max_w;
}

void audio_flight_update(audio_flight *f, const telemetry_row *r, const heli_params *h,
                         const touchdown_result *td, audio_params *out)
{
    audio_params_from_row(r, h, out);
    if (!f->landed) {
        if (td) {
            if (td->verdict != TOUCHDOWN_NONE && r->time_s >= td->t_s) {
                f->landed = true;
                f->touchdowns = 1;
                f->crashes = td->verdict == TOUCHDOWN_CRASH;
                f->sink_mps = fabs(td->w_mps);
            }
        } else if (r->gear_force_n > 0.0) {
            f->landed = true;
            f->touchdowns = 1;
            f->sink_mps = fmax(fmax(r->w_mps, f->prev_w_mps), 0.0);
        }
    }
    f->prev_w_mps = r->w_mps;
    out->low_rotor = low_rotor_warning_update(&f->warning, h, r->rotor_rad_s, !f->landed);
    out->touchdown_count = f->touchdowns;
    out->touchdown_sink_mps = f->sink_mps;
    out->crash_count = f->crashes;
}
