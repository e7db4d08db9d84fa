/* cmd_curves.c: `autorot curves inflow|torque ...`, the model's characteristic curves as CSV:
 * the paper's Fig. 4 (induced-velocity ratio against descent ratio at a rotor angle of attack)
 * and Fig. 6 (torque coefficient at constant thrust in vertical descent). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/cli.h"
#include "app/cli/cli_files.h"
#include "app/cli/cli_find.h"
#include "app/commands.h"
#include "sim/files/atomic_file.h"
#include "sim/files/heli_file.h"
#include "sim/model/curves.h"
#include "sim/model/units.h"

static const cli_opt curves_opts[] = {
    {"rotor-aoa-deg", true, "inflow: rotor angle of attack, above 0 to 90 deg (90: vertical)"},
    {"thrust-coefficient", true, "torque: thrust coefficient C_T held, 0.001 to 0.02"},
    {"aero", true, "modified (default) or simple"},
    {"step", true, "descent-ratio step, 0.001 to 0.5 (default 0.01)"},
    {"helicopter", true,
     "torque: helicopter file or name (default: the built-in S-58 of docs/model.md)"},
    {"output", true, "write the CSV to FILE instead of stdout (also -o)"},
};

const cli_command cmd_curves_cli = {
    .name = "curves",
    .opts = curves_opts,
    .n_opts = (int)(sizeof curves_opts / sizeof curves_opts[0]),
    .min_pos = 1,
    .max_pos = 1,
    .pos_names = "curve: inflow or torque",
    .usage = "inflow --rotor-aoa-deg A | torque --thrust-coefficient CT [options]",
    .what = "The model's curves as CSV, descent ratio nu/vbar from 0 to 3:\n"
            "  inflow: descent_ratio,induced_ratio (v/vbar), the paper's Fig. 4\n"
            "  torque: descent_ratio,torque_coefficient in vertical descent at constant\n"
            "          C_T with the collective solved to hold it, the paper's Fig. 6\n"
            "example: autorot curves inflow --rotor-aoa-deg 90 --aero simple",
    .summary = "the model's inflow (Fig. 4) and torque (Fig. 6) curves as CSV",
    .complete = "inflow torque",
};

int cmd_curves(int argc, char **argv)
{
    cli c;
    int status;
    if (cli_start(&c, &cmd_curves_cli, argc, argv, &status)) return status;
    const int inflow = !strcmp(c.pos[0], "inflow"), torque = !strcmp(c.pos[0], "torque");
    if (!inflow && !torque) {
        file_error_set(&c.err, "command line", 0, "curve", c.pos[0], "inflow, torque",
                       "unknown curve '%s'", c.pos[0]);
        cli_print_error(&c);
        return 2;
    }
    int aero;
    double aoa_deg = 0, ct = 0, step;
    if (cli_choice(&c, "aero", model_aero_names(), 0, &aero) ||
        cli_number(&c, "step", 0.001, 0.5, "", 0.01, &step)) {
        cli_print_error(&c);
        return 2;
    }
    const char *need = inflow ? "rotor-aoa-deg" : "thrust-coefficient";
    if (!cli_has(&c, need)) {
        char field[48];
        snprintf(field, sizeof field, "--%s", need);
        file_error_set(&c.err, "command line", 0, field, NULL,
                       inflow ? "above 0 to 90 deg" : "0.001 to 0.02", "the %s curve needs %s",
                       c.pos[0], field);
        cli_print_error(&c);
        return 2;
    }
    if (inflow) {
        if (cli_number(&c, "rotor-aoa-deg", 0, 90, "deg", 90, &aoa_deg)) {
            cli_print_error(&c);
            return 2;
        }
        if (aoa_deg <= 0.0) {
            file_error_set(
                &c.err, "command line", 0, "--rotor-aoa-deg", cli_str(&c, "rotor-aoa-deg", ""),
                "above 0 to 90 deg",
                "at 0 deg the descent ratio is always 0: choose an angle above 0 to 90 deg");
            cli_print_error(&c);
            return 2;
        }
    } else if (cli_number(&c, "thrust-coefficient", 0.001, 0.02, "", 0, &ct)) {
        cli_print_error(&c);
        return 2;
    }
    const char *hgiven = cli_str(&c, "helicopter", NULL);
    const char *out = cli_str(&c, "output", NULL);
    char hfound[CLI_FIND_PATH_MAX];
    file_error ferr;
    if (hgiven && cli_find_file(CLI_FIND_HELICOPTER, hgiven, hfound, sizeof hfound, &ferr)) {
        cli_report("curves", &ferr);
        return 2;
    }
    const char *hpath = hgiven ? hfound : NULL;
    cli_files files = {0};
    const int frc = (hpath && cli_files_input(&c, &files, "--helicopter", hpath)) ||
                    (out && cli_files_output(&c, &files, "--output", out, NULL));
    if (frc) {
        cli_print_error(&c);
        return 2;
    }
    heli_params heli;
    heli_params_s58(&heli);
    if (hpath && heli_file_load(hpath, &heli, &ferr)) {
        cli_report("curves", &ferr);
        return 2;
    }
    model_opts mo = {.aero = (model_aero)aero};
    model m;
    model_init(&m, &heli, 1.225, &mo);

    atomic_file af;
    FILE *f = stdout;
    char msg[512];
    if (out) {
        if (atomic_file_open(&af, out)) {
            fprintf(stderr, "autorot curves: %s\n", atomic_file_message(&af, msg, sizeof msg));
            return 1;
        }
        f = af.fp;
    }
    fprintf(f, "%s\n", inflow ? "descent_ratio,induced_ratio" : "descent_ratio,torque_coefficient");
    const int n = (int)(3.0 / step + 1e-9);
    int rc = 0;
    for (int i = 0; i <= n && rc == 0; i++) {
        const double nu = i * step;
        if (inflow) {
            fprintf(f, "%.4f,%.8f\n", nu, curves_inflow_ratio(&m, nu, units_rad(aoa_deg)));
        } else {
            curves_torque_point pt;
            if (curves_torque(&m, ct, nu, &pt)) {
                fprintf(stderr, "autorot curves: no collective holds C_T = %g at nu/vbar = %.3f\n",
                        ct, nu);
                rc = 1;
                break;
            }
            fprintf(f, "%.4f,%.10g\n", nu, pt.c_q);
        }
    }
    if (out) {
        if (rc || atomic_file_commit(&af)) {
            if (!rc)
                fprintf(stderr, "autorot curves: %s\n", atomic_file_message(&af, msg, sizeof msg));
            atomic_file_abort(&af);
            return 1;
        }
    }
    return rc;
}
