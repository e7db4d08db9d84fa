/* fuzz_heli_file.c: the helicopter file (sim/files/heli_file.h) from any bytes: it loads or
 * fails with a file_error that names the file, and what loads passes the model's check. */
#include "fuzz_util.h"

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
    } else {
        FUZZ_ASSERT(rc == -1 && strcmp(e.file, "fuzz.json") == 0 && e.message[0],
                    "rc %d, file '%s', message '%s'", rc, e.file, e.message);
        char buf[2048];
        file_error_format(&e, buf, sizeof buf);
    }
    free(text);
    return 0;
}
