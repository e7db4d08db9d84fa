/* main.c: the autorot executable, one program with subcommands. Its --help, its manual page
 * (--help-man) and its bash completion (--help-bash) come from the commands' own tables and
 * the sections below (app/cli/cli_doc.h); the build renders the last two and installs them. */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "app/cli/cli_doc.h"
#include "app/commands.h"
#include "sim/base/version.h"
#include "sim/optimal/ocp.h"

typedef struct command {
    int (*run)(int argc, char **argv);
    const cli_command *cli;
} command;

static const command commands[] = {
    {cmd_fly, &cmd_fly_cli},
    {cmd_logbook, &cmd_logbook_cli},
    {cmd_sim, &cmd_sim_cli},
    {cmd_replay, &cmd_replay_cli},
    {cmd_lessons, &cmd_lessons_cli},
    {cmd_grade, &cmd_grade_cli},
    {cmd_debrief, &cmd_debrief_cli},
    {cmd_optimal, &cmd_optimal_cli},
    {cmd_hv, &cmd_hv_cli},
    {cmd_sweep, &cmd_sweep_cli},
    {cmd_trim, &cmd_trim_cli},
    {cmd_curves, &cmd_curves_cli},
    {cmd_scenarios, &cmd_scenarios_cli},
    {cmd_helicopters, &cmd_helicopters_cli},
};
#define N_COMMANDS ((int)(sizeof commands / sizeof commands[0]))

static const cli_doc_section sections[] = {
    {"FILES",
     "Scenarios, helicopters, lessons, sweep plans and input mappings are JSON files, given\n"
     "as a path or by name (default, hover-600ft, s58). A path is taken as given when the\n"
     "file exists; otherwise a name is looked up as KIND/NAME.json under each data\n"
     "directory in turn, the first match winning (a relative path that does not exist here\n"
     "is tried under each too):\n"
     "  $XDG_DATA_HOME/autorot (default ~/.local/share/autorot)\n"
     "  DIR/autorot for each DIR of $XDG_DATA_DIRS (default /usr/local/share:/usr/share)\n"
     "  PREFIX/share/autorot, beside the executable's PREFIX/bin\n"
     "  the source tree, when the executable runs from its build tree\n"
     "Each has the same layout: scenarios/ (scenarios), scenarios/helicopters/,\n"
     "scenarios/lessons/, scenarios/sweeps/ and assets/input/ (input mappings). A\n"
     "scenario names its helicopter relative to itself (helicopters/s58.json). A name that\n"
     "matches nothing lists the names that exist; autorot scenarios and autorot\n"
     "helicopters list them with their descriptions and where each comes from.\n"
     "\n"
     "Outputs go where the options say (relative to the working directory), never into\n"
     "the data directories unless asked. The logbook is\n"
     "$XDG_DATA_HOME/autorot/logbook.sqlite (default ~/.local/share/autorot), its\n"
     "recordings and figures beside it; the\n"
     "trainee's input mapping $XDG_CONFIG_HOME/autorot/input.json (default\n"
     "~/.config/autorot/input.json), else the shipped assets/input/default.json; the H-V\n"
     "diagrams of the HUD inset are kept in $XDG_CACHE_HOME/autorot (default\n"
     "~/.cache/autorot) as hv-KEY.json, KEY the hash of everything a diagram depends on\n"
     "(the helicopter file, the weight, the density altitude, the touchdown limits, the\n"
     "settings and autorot's version): delete them at will, they are computed again."},
    {"ENVIRONMENT",
     "XDG_DATA_HOME, XDG_DATA_DIRS, XDG_CONFIG_HOME, XDG_CACHE_HOME, HOME: as above.\n"
     "\n"
     "AUTOROT_HV_COMPUTE=0: fly, replay and debrief use an H-V diagram the cache holds\n"
     "but never compute one (test suites, scripts in a hurry); without one the inset\n"
     "says so.\n"
     "\n"
     "SDL_VIDEODRIVER, SDL_AUDIODRIVER, SDL_GAMECONTROLLERCONFIG: SDL's own (autorot fly)."},
    {"EXIT STATUS",
     "0 success; 1 a run that failed (a solver, a non-finite state, a file that could not\n"
     "be written, no display); 2 bad input (a file, a field, an option value), with a\n"
     "message naming the file, line, field, value and the allowed range. Files are written\n"
     "whole or not at all."},
    {"SEE ALSO",
     "The README and docs/ (installed in /usr/share/doc/autorot or PREFIX/share/doc/autorot):\n"
     "every command (commands.md), the cockpit (fly.md), every summary key with its unit and\n"
     "E, E* and the verdicts (glossary.md), the file formats with every field's unit and range\n"
     "(formats.md), the model (model.md), the debrief's figures (debrief.md), the lessons and\n"
     "their grade (lessons.md), installing (install.md)."},
};

static const char description[] =
    "autorot simulates helicopter power failure and the optimal autorotative landing\n"
    "(Okuno, Kawachi, Azuma and Saito, 1991): a trainee flies power failures in a window\n"
    "beside a ghost helicopter that flies the optimal landing; an instructor replays a\n"
    "flight headless and compares the pilot's flare with the optimal one; an analyst\n"
    "computes optimal landings, trim, the model's curves and the height-velocity diagram.";

static cli_doc program_doc(void)
{
    static const cli_command *clis[N_COMMANDS];
    for (int i = 0; i < N_COMMANDS; i++) clis[i] = commands[i].cli;
    return (cli_doc){.name = "autorot",
                     .summary = "simulator of helicopter power failure and the optimal "
                                "autorotative landing",
                     .description = description,
                     .commands = clis,
                     .n_commands = N_COMMANDS,
                     .sections = sections,
                     .n_sections = (int)(sizeof sections / sizeof sections[0]),
                     .version = autorot_version()};
}

int main(int argc, char **argv)
{
    ocp_tune_process_allocator(); /* the solver's speed only; without it everything still works */
    /* A write beyond the file-size limit (ulimit -f) fails with EFBIG and is reported as any
     * write error (sim/files/atomic_file.h), instead of SIGXFSZ killing the process with no
     * word and its temporaries left behind. */
    signal(SIGXFSZ, SIG_IGN);
    const cli_doc doc = program_doc();
    if (argc < 2) {
        cli_doc_help(stderr, &doc);
        return 2;
    }
    const char *a = argv[1];
    if (!strcmp(a, "--help") || !strcmp(a, "-h") || !strcmp(a, "help")) {
        cli_doc_help(stdout, &doc);
        return 0;
    }
    if (!strcmp(a, "--version")) {
        printf("autorot %s\n", autorot_version());
        return 0;
    }
    if (!strcmp(a, "--help-man")) {
        cli_doc_man(stdout, &doc);
        return fflush(stdout) ? 1 : 0;
    }
    if (!strcmp(a, "--help-bash")) {
        cli_doc_bash(stdout, &doc);
        return fflush(stdout) ? 1 : 0;
    }
    for (int i = 0; i < N_COMMANDS; i++)
        if (!strcmp(a, commands[i].cli->name)) return commands[i].run(argc - 2, argv + 2);
    fprintf(stderr, "autorot: unknown command '%s'\n\n", a);
    cli_doc_help(stderr, &doc);
    return 2;
}
