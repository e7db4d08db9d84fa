/* cmd_trim.c: `autorot trim HELI --speed-kt V [--flight-path-deg G] [--autorotation] [--json]`
 * prints the steady flight of the helicopter: collective, cyclic, attitude, power (against the
 * power available) or, in autorotation, the rate of descent. */
#include <stdio.h>
#include <string.h>

#include "app/cli/cli.h"
#include "app/cli/cli_find.h"
#include "app/commands.h"
#include "app/cli/output.h"
#include "sim/files/heli_file.h"
#include "sim/model/atmos.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"

static const cli_opt trim_opts[] = {
    {"speed-kt", true, "horizontal speed, 0 to 150 kt (required)"},
    {"flight-path-deg", true, "flight-path angle, climb +, -30 to 30 deg (default 0)"},
    {"autorotation", false, "steady autorotation (engine torque 0) instead of powered flight"},
    {"aero", true, "induced flow and stall: modified (default) or simple"},
    {"model", true, "dynamics: rigid (default) or point-mass"},
    {"gross-weight-kg", true, "gross weight (default: the helicopter file's)"},
    {"density-altitude-ft", true, "density altitude, -1000 to 10000 ft (default 0)"},
    {"rotor-rpm", true, "rotor speed (default: the nominal)"},
    {"json", false, "print JSON instead of a table"},
};

const cli_command cmd_trim_cli = {
    .name = "trim",
    .opts = trim_opts,
    .n_opts = (int)(sizeof trim_opts / sizeof trim_opts[0]),
    .min_pos = 1,
    .max_pos = 1,
    .pos_names = "helicopter file or name",
    .usage = "HELI --speed-kt V [options]",
    .what = "Steady flight of the helicopter (docs/model.md, section 14): powered trim at a\n"
            "speed and flight-path angle (collective, cyclic, attitude, power required\n"
            "against power available), or steady autorotation (collective, rate of descent).\n"
            "HELI is a file or a name (autorot helicopters lists them).\n"
            "example: autorot trim s58 --speed-kt 60 --json",
    .summary = "steady flight: powered trim or steady autorotation",
    .complete = "@helicopter",
};

int cmd_trim(int argc, char **argv)
{
    cli c;
    int status;
    if (cli_start(&c, &cmd_trim_cli, argc, argv, &status)) return status;
    file_error ferr;
    heli_params heli;
    char hpath[CLI_FIND_PATH_MAX];
    if (cli_find_file(CLI_FIND_HELICOPTER, c.pos[0], hpath, sizeof hpath, &ferr) ||
        heli_file_load(hpath, &heli, &ferr)) {
        cli_report("trim", &ferr);
        return 2;
    }
    double kt, gamma_deg, gw, da_ft, rpm;
    int aero, dyn;
    if (!cli_has(&c, "speed-kt")) {
        file_error_set(&c.err, "command line", 0, "--speed-kt", NULL, "0 to 150 kt",
                       "the speed is required");
        cli_print_error(&c);
        return 2;
    }
    if (cli_number(&c, "speed-kt", 0, 150, "kt", 0, &kt) ||
        cli_number(&c, "flight-path-deg", -30, 30, "deg", 0, &gamma_deg) ||
        cli_number(&c, "gross-weight-kg", 0.5 * heli.mass_kg, 1.3 * heli.mass_kg, "kg",
                   heli.mass_kg, &gw) ||
        cli_number(&c, "density-altitude-ft", -1000, 10000, "ft", 0, &da_ft) ||
        cli_number(&c, "rotor-rpm", 0.8 * units_rpm(heli.rotor_speed_rad_s),
                   1.1 * units_rpm(heli.rotor_speed_rad_s), "rpm",
                   units_rpm(heli.rotor_speed_rad_s), &rpm) ||
        cli_choice(&c, "aero", model_aero_names(), 0, &aero) ||
        cli_choice(&c, "model", model_dyn_names(), 0, &dyn)) {
        cli_print_error(&c);
        return 2;
    }
    const int autorot = cli_has(&c, "autorotation");
    if (autorot && gamma_deg != 0.0) {
        file_error_set(&c.err, "command line", 0, "--flight-path-deg",
                       cli_str(&c, "flight-path-deg", ""), "0 with --autorotation",
                       "an autorotation sets its own flight path");
        cli_print_error(&c);
        return 2;
    }
    heli.mass_kg = gw;
    model_opts mo = {.aero = (model_aero)aero, .dyn = (model_dyn)dyn};
    model m;
    const double rho = atmos_density_kg_m3(da_ft * UNITS_M_PER_FT);
    model_init(&m, &heli, rho, &mo);
    trim_request rq = {.speed_mps = kt * UNITS_MPS_PER_KT,
                       .flight_path_rad = units_rad(gamma_deg),
                       .autorotation = autorot,
                       .omega_rad_s = rpm * UNITS_RADPS_PER_RPM};
    trim_result r;
    char msg[256];
    const trim_status st = trim_solve(&m, &rq, &r, msg, sizeof msg);
    static const char *const status_names[] = {
        "ok", "bad_request", "no_convergence", "power_exceeded", "control_limit", "model_error"};
    const bool converged = st == TRIM_OK || st == TRIM_POWER_EXCEEDED || st == TRIM_CONTROL_LIMIT;
    if (st != TRIM_OK) fprintf(stderr, "autorot trim: %s\n", msg);
    const model_eval *e = &r.eval;
    const double omr = r.x[MODEL_OMEGA] * heli.rotor_radius_m;
    if (cli_has(&c, "json")) {
        json_t *o = json_object();
        json_object_set_new(o, "status", json_string(status_names[st]));
        if (st != TRIM_OK) json_object_set_new(o, "message", json_string(msg));
        json_object_set_new(o, "helicopter", json_string(heli.name));
        json_object_set_new(o, "model", json_string(model_dyn_name(m.opts.dyn)));
        json_object_set_new(o, "aero", json_string(model_aero_name(m.opts.aero)));
        json_object_set_new(o, "speed_kt", json_real(kt));
        json_object_set_new(o, "flight_path_deg", json_real(gamma_deg));
        json_object_set_new(o, "autorotation", json_boolean(autorot));
        if (converged) {
            json_object_set_new(o, "collective_deg", output_real(units_deg(r.c[MODEL_COLLECTIVE])));
            json_object_set_new(o, dyn == MODEL_DYN_RIGID ? "cyclic_deg" : "tpp_attitude_deg",
                                output_real(units_deg(r.c[MODEL_CYCLIC])));
            json_object_set_new(o, "pitch_deg", output_real(units_deg(r.x[MODEL_PITCH])));
            json_object_set_new(o, "power_kw", output_real(r.power_w / 1e3));
            json_object_set_new(o, "power_available_kw", output_real(r.power_available_w / 1e3));
            json_object_set_new(o, "descent_rate_fpm", output_real(units_fpm(r.descent_rate_mps)));
            json_object_set_new(o, "rotor_rpm", output_real(units_rpm(r.x[MODEL_OMEGA])));
            json_object_set_new(o, "engine_torque_n_m", output_real(r.engine_torque_n_m));
            json_object_set_new(o, "flapping_deg", output_real(units_deg(e->beta_c)));
            json_object_set_new(o, "induced_velocity_mps", output_real(e->v * omr));
            json_object_set_new(o, "stall_edge_x_s", output_real(e->x_b));
            json_object_set_new(o, "blade_aoa_075r_deg", output_real(units_deg(e->alpha_e_rad)));
            json_object_set_new(o, "iterations", json_integer(r.iterations));
        }
        output_json_stdout(o);
        json_decref(o);
    } else if (converged) {
        /* A state the helicopter cannot hold (more power than the engine has, a control at its
         * stop) is still worth reading, marked as what it is. */
        if (st != TRIM_OK) printf("NOT TRIMMED (%s): %s\n", status_names[st], msg);
        printf("%s, %s aerodynamics, %s, %.0f kt, flight path %+.1f deg, %.0f kg, density "
               "altitude %.0f ft, rotor %.0f rpm, %s\n",
               heli.name, model_aero_name(m.opts.aero),
               dyn == MODEL_DYN_RIGID ? "rigid body" : "point mass", kt, gamma_deg, gw, da_ft, rpm,
               autorot ? "steady autorotation" : "powered");
        printf("  collective        %8.2f deg\n", units_deg(r.c[MODEL_COLLECTIVE]));
        printf("  %-17s %8.2f deg\n", dyn == MODEL_DYN_RIGID ? "cyclic" : "TPP attitude",
               units_deg(r.c[MODEL_CYCLIC]));
        printf("  pitch attitude    %8.2f deg\n", units_deg(r.x[MODEL_PITCH]));
        if (autorot)
            printf("  rate of descent   %8.0f ft/min (%.2f m/s)\n", units_fpm(r.descent_rate_mps),
                   r.descent_rate_mps);
        else
            printf("  power             %8.0f kW of %.0f kW available\n", r.power_w / 1e3,
                   r.power_available_w / 1e3);
        printf("  rotor speed       %8.1f rpm\n", units_rpm(r.x[MODEL_OMEGA]));
        printf("  induced velocity  %8.2f m/s, stall to x = %.3f\n", e->v * omr, e->x_b);
    }
    if (st == TRIM_OK) return 0;
    return st == TRIM_BAD_REQUEST ? 2 : 1;
}
