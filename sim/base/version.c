/* version.c: autorot's version (see version.h), from the header the build generates. */
#include "sim/base/version.h"

#include "autorot_version_gen.h"

const char *autorot_version(void)
{
    return AUTOROT_VERSION_FULL;
}

const char *autorot_version_project(void)
{
    return AUTOROT_VERSION_PROJECT;
}

const char *autorot_version_commit(void)
{
    return AUTOROT_VERSION_COMMIT;
}
