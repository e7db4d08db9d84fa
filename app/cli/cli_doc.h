/* cli_doc.h: the program's documentation from one text, in three forms.
 *
 * The subcommands' cli_command tables (their usage, paragraph and options: what `autorot CMD
 * --help` prints) and the program's own sections (what autorot is, its files, environment and
 * exit status) are the only text; from it come `autorot --help`, the manual page autorot.1
 * (`autorot --help-man`, roff, which the build renders and installs) and the bash completion
 * (`autorot --help-bash`), so that they never disagree. Writes to the stream given; nothing
 * else.
 */
#ifndef AUTOROT_CLI_DOC_H
#define AUTOROT_CLI_DOC_H

#include <stdio.h>

#include "app/cli/cli.h"

/* A section of the manual ("FILES") and of --help ("files"): paragraphs separated by blank
 * lines; a line that starts with two spaces is kept as written (an example, a path). */
typedef struct cli_doc_section {
    const char *title;
    const char *text;
} cli_doc_section;

typedef struct cli_doc {
    const char *name;        /* "autorot" */
    const char *summary;     /* the manual's NAME line */
    const char *description; /* the paragraph under the usage */
    const cli_command *const *commands;
    int n_commands;
    const cli_doc_section *sections;
    int n_sections;
    const char *version; /* autorot_version() */
} cli_doc;

/* `autorot --help`: the usage, the description, the commands and the sections. */
void cli_doc_help(FILE *f, const cli_doc *d);

/* The manual page, section 1, in roff (man(7)): NAME, SYNOPSIS, DESCRIPTION, COMMANDS (each
 * command's usage, paragraph and options), then the sections. */
void cli_doc_man(FILE *f, const cli_doc *d);

/* A bash completion script: the commands, each command's options, the choices of the options
 * that have fixed ones, and the positional argument as cli_command.complete says (the names
 * from `autorot scenarios --names` and its kin, and files). */
void cli_doc_bash(FILE *f, const cli_doc *d);

#endif
