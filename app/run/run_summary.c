/* run_summary.c: the run keys (see run_summary.h). */
#include "app/run/run_summary.h"

#include <stdio.h>

#include "app/cli/output.h"
#include "sim/model/units.h"

void run_summary_add(json_t *o, const session_summary *sum, session_status st)
{
    const touchdown_result *td = &sum->touchdown;
    /* A run that failed (the physics, the pilot, a touchdown before the failure) has no
     * verdict, even when a touchdown was graded before it failed: what it says is suspect. */
    const bool error = st == SESSION_ERROR;
    const touchdown_verdict verdict = error ? TOUCHDOWN_NONE : td->verdict;
    json_object_set_new(o, "status", json_string(error ? "error" : "done"));
    json_object_set_new(o, "verdict", json_string(touchdown_verdict_name(verdict)));
    json_object_set_new(o, "reason",
                        json_string(verdict != TOUCHDOWN_NONE ? td->reason : sum->message));
    const bool touched = verdict != TOUCHDOWN_NONE && !sum->out_of_envelope;
    json_object_set_new(o, "touchdown_u_mps", touched ? output_real(td->u_mps) : json_null());
    json_object_set_new(o, "touchdown_w_mps", touched ? output_real(td->w_mps) : json_null());
    json_object_set_new(o, "touchdown_pitch_deg",
                        touched ? output_real(units_deg(td->pitch_rad)) : json_null());
    json_object_set_new(o, "touchdown_rotor_rpm",
                        touched ? output_real(units_rpm(td->omega_rad_s)) : json_null());
    json_object_set_new(o, "time_s",
                        (touched && sum->failure_time_s >= 0)
                            ? output_real(td->t_s - sum->failure_time_s)
                            : json_null());
    json_object_set_new(o, "touchdown_ellipse", touched ? output_real(td->ellipse) : json_null());
    json_object_set_new(o, "touchdown_u_kt",
                        touched ? output_real(units_kt(td->u_mps)) : json_null());
    json_object_set_new(o, "touchdown_w_fps",
                        touched ? output_real(td->w_mps / UNITS_MPS_PER_FPS) : json_null());
    /* From the first contact to the end of the run: a skid's slide, a wheel's roll-out. */
    json_object_set_new(o, "ground_run_m", touched ? output_real(sum->ground_run_m) : json_null());
    json_object_set_new(o, "failure_time_s", output_real(sum->failure_time_s));
    json_object_set_new(o, "end_time_s", output_real(sum->end_time_s));
    json_object_set_new(o, "rotor_min_percent", output_real(100.0 * sum->rotor_min_ratio));
    json_object_set_new(o, "rotor_max_percent", output_real(100.0 * sum->rotor_max_ratio));
    json_object_set_new(o, "rotor_below_limit_s", output_real(sum->rotor_low_s));
    json_object_set_new(o, "rotor_above_limit_s", output_real(sum->rotor_high_s));
    json_object_set_new(o, "max_load_factor", output_real(sum->max_load_factor));
    json_object_set_new(o, "max_descent_rate_fpm",
                        output_real(units_fpm(sum->max_descent_rate_mps)));
    json_object_set_new(o, "trim_power_kw", output_real(sum->trim.power_w / 1e3));
    /* A simulated failure's power recovery: the steady hover or climb that ended the run. */
    if (sum->power_recovered) {
        json_t *pr = json_object();
        json_object_set_new(pr, "kind", json_string(sum->recovery_hover ? "hover" : "climb"));
        json_object_set_new(pr, "time_s", output_real(sum->recovery_start_s - sum->failure_time_s));
        json_object_set_new(pr, "height_ft", output_real(units_ft(sum->recovery_height_m)));
        json_object_set_new(pr, "engine_rejoined_s",
                            output_real(sum->engine_rejoined_time_s - sum->failure_time_s));
        json_object_set_new(o, "power_recovery", pr);
    } else {
        json_object_set_new(o, "power_recovery", json_null());
    }
    char hash[32];
    snprintf(hash, sizeof hash, "%016llx", (unsigned long long)sum->telemetry_hash);
    json_object_set_new(o, "telemetry_hash", json_string(hash));
    json_object_set_new(o, "steps", json_integer(sum->steps));
}
