/* hv_cache_seed: puts a diagram into the H-V cache the way the cache computes one, through a
 * stand-in child (tests/app/fake_hv.sh, copying DIAGRAM) instead of `autorot hv`, so that the
 * install test sees the installed autorot read the cache without a 10-30 s computation:
 *
 *   hv_cache_seed SCENARIO.json CACHE_DIR FAKE_HV DIAGRAM.json
 *
 * The key covers the scenario's helicopter file's bytes and autorot's version, so an installed
 * autorot finds the entry only if it reads the same files and is the same build. Prints the
 * entry's path; exit 1 with the reason on failure. */
#define _POSIX_C_SOURCE 200809L /* setenv */
#include <stdio.h>
#include <stdlib.h>

#include "app/view/hv_cache.h"

int main(int argc, char **argv)
{
    if (argc != 5) {
        fprintf(stderr, "usage: hv_cache_seed SCENARIO.json CACHE_DIR FAKE_HV DIAGRAM.json\n");
        return 2;
    }
    setenv("FAKE_HV_DIAGRAM", argv[4], 1);
    setenv("FAKE_HV_MODE", "ok", 1);
    hv_cache_def d;
    hv_cache_def_default(&d);
    d.scenario_path = argv[1];
    d.dir = argv[2];
    d.exe = argv[3];
    hv_cache_entry e;
    char msg[1024];
    if (hv_cache_compute(&d, NULL, NULL, NULL, &e, msg, sizeof msg) != HV_CACHE_COMPUTED) {
        fprintf(stderr, "hv_cache_seed: %s\n", msg);
        return 1;
    }
    printf("%s\n", e.path);
    hv_cache_entry_free(&e);
    return 0;
}
