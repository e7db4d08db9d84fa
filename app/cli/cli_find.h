/* cli_find.h: names to paths, the one place the command line turns "default" or "s58" into a
 * file, before any loader runs (the loaders in sim/files and input/ take paths only).
 *
 * A command's file argument is, in this order:
 * 1. a path as given, relative to the working directory, when that file exists;
 * 2. a name (no '/': "default", "hover-600ft", "s58", or "default.json"), looked up as
 *    KIND_DIR/NAME.json under each data root in turn; or a relative path that does not exist
 *    here ("scenarios/default.json", as the README writes it) tried under each data root.
 * The data roots, in search order (docs/install.md):
 *    $XDG_DATA_HOME/autorot (default ~/.local/share/autorot)            origin "user"
 *    DIR/autorot for each DIR of $XDG_DATA_DIRS (default /usr/local/share:/usr/share)
 *                                                                       origin "system"
 *    the install's share directory, found from the executable's own location
 *    (/proc/self/exe: PREFIX/bin/autorot -> PREFIX/share/autorot)       origin "install"
 *    the source tree, only when the executable sits in the build tree it was built in
 *                                                                       origin "source"
 * (a directory met twice, e.g. /usr/share/autorot as a system and the install directory, is
 * searched once). Every root has the source tree's layout, so that a scenario's helicopter,
 * named relative to the scenario file ("helicopters/s58.json"), is found beside it in every
 * root: scenarios/ (scenarios), scenarios/helicopters/, scenarios/lessons/, scenarios/sweeps/
 * (sweep plans) and assets/input/ (input mappings). A name found in an earlier root hides the
 * same name in later ones (a user's own default.json overrides the shipped one).
 *
 * A name that matches nothing is bad input: the error (file_error, "command line") names the
 * kind and lists the names that exist. Plain data, no heap but cli_find_list's; nothing prints.
 */
#ifndef AUTOROT_CLI_FIND_H
#define AUTOROT_CLI_FIND_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/files/file_error.h"

typedef enum cli_find_kind {
    CLI_FIND_SCENARIO = 0,
    CLI_FIND_HELICOPTER,
    CLI_FIND_LESSON,
    CLI_FIND_SWEEP,   /* sweep plans */
    CLI_FIND_MAPPING, /* input mappings (assets/input) */
    CLI_FIND_KINDS
} cli_find_kind;

typedef enum cli_find_origin {
    CLI_FIND_USER = 0, /* $XDG_DATA_HOME/autorot */
    CLI_FIND_SYSTEM,   /* $XDG_DATA_DIRS/.../autorot */
    CLI_FIND_INSTALL,  /* the executable's PREFIX/share/autorot */
    CLI_FIND_SOURCE,   /* the source tree of the build tree the executable sits in */
    CLI_FIND_PATH,     /* not a root: a path as given */
} cli_find_origin;

#define CLI_FIND_PATH_MAX  1024
#define CLI_FIND_ROOTS_MAX 16

typedef struct cli_find_root {
    char dir[CLI_FIND_PATH_MAX]; /* absolute, without a trailing '/' */
    cli_find_origin origin;
} cli_find_root;

typedef struct cli_find_roots {
    cli_find_root root[CLI_FIND_ROOTS_MAX];
    int n;
} cli_find_roots;

/* Where the roots come from. cli_find_env_process fills it from the process (its environment,
 * /proc/self/exe and the build's directories compiled in); tests fill it by hand. NULL or ""
 * for an unset variable. */
typedef struct cli_find_env {
    const char *xdg_data_home, *xdg_data_dirs, *home;
    const char *exe; /* the executable's path (resolved), or NULL */
    const char
        *bin_to_data; /* from the executable's directory to its share dir: "../share/autorot" */
    const char *source_dir, *binary_dir; /* the build's trees, or NULL */
    char exe_buf[CLI_FIND_PATH_MAX];
} cli_find_env;

void cli_find_env_process(cli_find_env *e);

/* The existing data roots of e, in search order (directories that do not exist are left out;
 * duplicates by real path too). */
void cli_find_roots_from(cli_find_roots *r, const cli_find_env *e);
/* The process's roots: cli_find_roots_from(cli_find_env_process). */
void cli_find_roots_process(cli_find_roots *r);

/* "scenario", "helicopter", "lesson", "sweep plan", "input mapping"; the plural for lists. */
const char *cli_find_kind_name(cli_find_kind k);
const char *cli_find_kind_plural(cli_find_kind k);
/* The kind's directory under a root: "scenarios", "scenarios/helicopters", ... */
const char *cli_find_kind_dir(cli_find_kind k);
/* "user", "system", "install", "source", "path". */
const char *cli_find_origin_name(cli_find_origin o);

/* The file for arg (a path or a name, as above) into out. Returns 0, or -1 with err filled
 * ("command line", field the kind, value arg, allowed the names that exist). origin (may be
 * NULL) says where it was found. */
int cli_find(const cli_find_roots *r, cli_find_kind k, const char *arg, char *out, size_t size,
             cli_find_origin *origin, file_error *err);
/* The same with the process's roots. */
int cli_find_file(cli_find_kind k, const char *arg, char *out, size_t size, file_error *err);

/* One file of a kind, as listed. */
typedef struct cli_find_entry {
    char name[128];               /* the file's name without ".json": "default" */
    char path[CLI_FIND_PATH_MAX]; /* ROOT/KIND_DIR/NAME.json */
    cli_find_origin origin;
    char root[CLI_FIND_PATH_MAX];
    char title[256];       /* the file's "name" field, or "" */
    char description[512]; /* its "description" field, or "" (or why it could not be read) */
    bool readable;         /* the file is JSON (not validated: its loader does that) */
} cli_find_entry;

/* Every KIND_DIR/ *.json of every root, a name hidden by an earlier root left out, sorted by
 * name, into a new array (*out, *n; free(*out)). with_text: also read each file's "name" and
 * "description" fields. Returns 0, or -1 out of memory. */
int cli_find_list(const cli_find_roots *r, cli_find_kind k, bool with_text, cli_find_entry **out,
                  int *n);

/* The names of a kind, ", "-separated, into buf (truncated with ", ..."). Returns buf. */
const char *cli_find_names(const cli_find_roots *r, cli_find_kind k, char *buf, size_t size);

/* The *.json files of one directory, sorted by name, into a new array of paths DIR/NAME.json
 * (*out, *n; free each and the array). Returns 0, or -1 out of memory (a directory that cannot
 * be read gives none). */
int cli_find_dir_files(const char *dir, char ***out, int *n);

#endif
