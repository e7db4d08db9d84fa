/* version.h: autorot's version, as `autorot --version`, every summary (`autorot_version`) and
 * the headers of the recording and telemetry files state it.
 *
 * The project version (CMakeLists.txt) and, for a build from a git work tree, the commit it was
 * built from, "+g" and 12 hexadecimal digits: "0.1.0+g621f1da06a2b" (cmake/version.cmake writes
 * it at every build). Constant strings: no state, thread-safe.
 */
#ifndef AUTOROT_VERSION_H
#define AUTOROT_VERSION_H

/* "0.1.0+g621f1da06a2b", or "0.1.0" built outside git. */
const char *autorot_version(void);
/* "0.1.0". */
const char *autorot_version_project(void);
/* "621f1da06a2b", or "" built outside git. */
const char *autorot_version_commit(void);

#endif
