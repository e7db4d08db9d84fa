/* cli_files.h: the files a command reads and writes, checked before any work.
 *
 * A command registers its inputs (the scenario, its helicopter file, --hv, a recording) and
 * its outputs (--telemetry, --record, -o, --csv, --plot, --debrief, the --frames directory and
 * what the replay writes into it) as soon as it knows them, and before it solves, flies or
 * draws anything. An output must be a file name (not empty, not a directory), in an existing
 * directory it may write, with an allowed extension (plots: .png or .svg); a frames directory
 * must be a directory or creatable as one. No two outputs, and no output and input, may be
 * the same file: paths are compared by their canonical form (realpath of the directory, so
 * "a/../b.csv" and "./b.csv" agree) and existing files also by device and inode (hard and
 * symbolic links). A failure fills c->err with "command line", the option, the value and
 * what is allowed, for cli_print_error (exit status 2). Plain data owned by the command; no
 * heap.
 */
#ifndef AUTOROT_CLI_FILES_H
#define AUTOROT_CLI_FILES_H

#include <stdbool.h>

#include "app/cli/cli.h"
#include "sim/files/scenario.h"

#define CLI_FILES_MAX      16
#define CLI_FILES_PATH_MAX 4096

typedef struct cli_file {
    char option[64];               /* "--telemetry", "the scenario file", ... */
    char path[CLI_FILES_PATH_MAX]; /* as given */
    char canon[CLI_FILES_PATH_MAX];
    bool exists;
    unsigned long long dev, ino;
    bool output;
    bool frames_dir; /* a directory the replay writes (see cli_files_frames_dir) */
} cli_file;

typedef struct cli_files {
    cli_file f[CLI_FILES_MAX];
    int n;
    char prefix[16], ext[8]; /* the frames directory's numbered files */
} cli_files;

/* Image extensions of the plots (render/plot/plot.h chooses the format by them). */
extern const char *const cli_image_exts[]; /* ".png", ".svg", NULL */

/* An input file (it need not exist yet: --hv may be written later; an empty name is refused).
 * Returns 0 or -1. */
int cli_files_input(cli *c, cli_files *fs, const char *option, const char *path);

/* The scenario file and its helicopter file, the inputs of every command that flies one. */
int cli_files_scenario(cli *c, cli_files *fs, const scenario *sc);

/* An output file; exts (NULL-terminated, compared without case) or NULL for any name. */
int cli_files_output(cli *c, cli_files *fs, const char *option, const char *path,
                     const char *const *exts);

/* An output directory (--frames DIR): an existing directory, or one whose nearest existing
 * ancestor is a directory it may write (mkdir -p). names (NULL-terminated) are the files the
 * command writes in it (registered as outputs: telemetry.csv, summary.json); prefix_ext ("frame_"
 * and ".png") is the pattern of its numbered files, which no other output may match. */
int cli_files_frames_dir(cli *c, cli_files *fs, const char *option, const char *dir,
                         const char *const *names, const char *prefix, const char *ext);

#endif
