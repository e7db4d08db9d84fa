/* commands.h: the autorot subcommands. Each returns the process exit status: 0 success, 1 a
 * run that failed (solver, non-finite state, I/O), 2 bad input. Each has its cli_command (its
 * usage, --help text and options), from which main.c makes `autorot --help`, the manual page
 * and the bash completion (app/cli/cli_doc.h). */
#ifndef AUTOROT_COMMANDS_H
#define AUTOROT_COMMANDS_H

#include "app/cli/cli.h"

int cmd_sim(int argc, char **argv);
int cmd_trim(int argc, char **argv);
int cmd_curves(int argc, char **argv);
int cmd_replay(int argc, char **argv);
int cmd_optimal(int argc, char **argv);
int cmd_hv(int argc, char **argv);
int cmd_debrief(int argc, char **argv);
int cmd_fly(int argc, char **argv);
int cmd_lessons(int argc, char **argv);
int cmd_grade(int argc, char **argv);
int cmd_logbook(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
/* `autorot scenarios` and `autorot helicopters` (cmd_list.c). */
int cmd_scenarios(int argc, char **argv);
int cmd_helicopters(int argc, char **argv);

extern const cli_command cmd_sim_cli, cmd_trim_cli, cmd_curves_cli, cmd_replay_cli, cmd_optimal_cli,
    cmd_hv_cli, cmd_debrief_cli, cmd_fly_cli, cmd_scenarios_cli, cmd_helicopters_cli,
    cmd_logbook_cli, cmd_lessons_cli, cmd_grade_cli, cmd_sweep_cli;

#endif
