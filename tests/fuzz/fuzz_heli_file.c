/* fuzz_heli_file.c: the helicopter file (sim/files/heli_file.h) from any bytes: it loads or
 * fails with a file_error that names the file, and what loads passes the model's check, and its
 * gear gives the contacts its kind promises (two for wheels, three for skids: toes ahead of the
 * c.g., heels behind, the tail-rotor guard behind them and above their bottoms), finite, with
 * positive radii and springs, and a look of a known style. */
#include "fuzz_util.h"

#include <math.h>

#include "sim/files/heli_file.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    heli_params p;
    file_error e;
    file_error_clear(&e);
    const int rc = heli_file_parse(text, size, "fuzz.json", &p, &e);
    if (rc == 0) {
        FUZZ_ASSERT(heli_params_check(&p) == NULL, "accepted %s", heli_params_check(&p));
        heli_contact c[HELI_CONTACTS_MAX];
        const int n = heli_gear_contacts(&p, c);
        FUZZ_ASSERT(n == (p.gear_kind == HELI_GEAR_SKIDS ? 3 : 2), "%d contacts", n);
        for (int i = 0; i < n; i++)
            FUZZ_ASSERT(isfinite(c[i].x_m) && isfinite(c[i].z_m) && c[i].radius_m > 0.0 &&
                            c[i].stiffness_n_per_m > 0.0 && c[i].damping_n_s_per_m >= 0.0,
                        "contact %d", i);
        FUZZ_ASSERT(c[HELI_CONTACT_MAIN].x_m > 0.0 && c[HELI_CONTACT_TAIL].x_m < 0.0,
                    "the c.g. outside the gear");
        if (n == 3)
            FUZZ_ASSERT(c[HELI_CONTACT_GUARD].x_m < c[HELI_CONTACT_TAIL].x_m &&
                            c[HELI_CONTACT_GUARD].z_m + c[HELI_CONTACT_GUARD].radius_m <
                                c[HELI_CONTACT_TAIL].z_m + c[HELI_CONTACT_TAIL].radius_m,
                        "the guard on the ground at rest");
        FUZZ_ASSERT(p.look.style == HELI_LOOK_S58 || p.look.style == HELI_LOOK_BUBBLE, "look %d",
                    (int)p.look.style);
    } else {
        FUZZ_ASSERT(rc == -1 && strcmp(e.file, "fuzz.json") == 0 && e.message[0],
                    "rc %d, file '%s', message '%s'", rc, e.file, e.message);
        char buf[2048];
        file_error_format(&e, buf, sizeof buf);
    }
    free(text);
    return 0;
}
