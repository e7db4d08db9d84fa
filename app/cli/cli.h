/* cli.h: command-line options for the autorot subcommands.
 *
 * Options are `--name value`, `--name=value` or flags; everything else is positional. Bad
 * input (an unknown option, a missing value, a number out of range, a choice not in its set)
 * fills the cli's file_error with "command line", the option, the value and the allowed range;
 * the subcommand prints it and exits with status 2. Values are checked at the edge and
 * converted to SI here, nowhere else.
 */
#ifndef AUTOROT_CLI_H
#define AUTOROT_CLI_H

#include <stdbool.h>

#include "sim/files/file_error.h"

#define CLI_MAX_OPTS 32
#define CLI_MAX_POS  4

typedef struct cli_opt {
    const char *name; /* without the leading "--" */
    bool takes_value;
    const char *help; /* one line, with the unit and the default */
} cli_opt;

typedef struct cli {
    const char *command;
    const cli_opt *opts;
    int n_opts;
    const char *value[CLI_MAX_OPTS];
    bool present[CLI_MAX_OPTS];
    const char *pos[CLI_MAX_POS];
    int n_pos;
    bool help;
    file_error err;
} cli;

/* Parses argv (after the subcommand). Returns 0, or -1 with c->err filled. */
int cli_parse(cli *c, const char *command, const cli_opt *opts, int n_opts, int argc, char **argv,
              int min_pos, int max_pos, const char *pos_names);

bool cli_has(const cli *c, const char *name);
const char *cli_str(const cli *c, const char *name, const char *def);

/* A plain decimal number (digits, an optional point and exponent: no hexadecimal, inf or nan)
 * in [lo, hi] (unit names the allowed range in messages); def when absent. */
int cli_number(cli *c, const char *name, double lo, double hi, const char *unit, double def,
               double *out);

/* A whole number (a plain decimal without a fraction: "30", "3e1", not "30.5") in [lo, hi];
 * def when absent. */
int cli_whole(cli *c, const char *name, long long lo, long long hi, const char *unit, long long def,
              long long *out);
/* The value of an option the command cannot go without; NULL with c->err saying why (what:
 * "the diagram file is required (-o FILE.json)"). */
const char *cli_required(cli *c, const char *name, const char *what);
/* One of choices (NULL-terminated); the index, def when absent. */
int cli_choice(cli *c, const char *name, const char *const *choices, int def, int *out);

/* "WxH" with both sides in [lo, hi] pixels; def_w x def_h when absent. */
int cli_size(cli *c, const char *name, int lo, int hi, int def_w, int def_h, int *w, int *h);

/* A subcommand's fixed description: its options, positional arguments and --help text. The
 * same text makes `autorot --help`, the manual page and the bash completion (cli_doc.h). */
typedef struct cli_command {
    const char *name; /* "hv" */
    const cli_opt *opts;
    int n_opts;
    int min_pos, max_pos;
    const char *pos_names; /* "scenario file" */
    const char *usage;     /* after "autorot NAME " */
    const char *what;      /* --help's paragraph */
    const char *summary;   /* one line: `autorot --help`'s list of commands */
    /* What the positional argument completes to: "@scenario", "@helicopter", "@lesson" (the
     * names found, app/cli/cli_find.h, and files), words ("inflow torque"), or NULL: files. */
    const char *complete;
    /* Flags (takes_value false) that may carry a value, NULL-terminated (NULL: none): `grade
     * --logbook [FILE]`. The value is --NAME=VALUE, or the next argument when it does not start
     * with '-' and every positional argument came before it; cli_str gives it. */
    const char *const *optional_values;
} cli_command;

/* Every subcommand's start: parses argv against cmd and answers --help. Returns 0 to go on,
 * or -1 when the command is done, with *status its exit status (2 after printing a bad
 * option, 0 after printing the help). */
int cli_start(cli *c, const cli_command *cmd, int argc, char **argv, int *status);
/* Prints "autorot CMD: usage ..." and the options to stdout. */
void cli_print_help(const cli *c, const char *usage, const char *what);

/* Prints the error to stderr as "autorot CMD: <file_error>". */
void cli_print_error(const cli *c);
/* The same for any bad-input record (a file's, a recording's). */
void cli_report(const char *command, const file_error *e);

#endif
