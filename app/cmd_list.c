/* cmd_list.c: `autorot scenarios` and `autorot helicopters [--json] [--names]`: the files found
 * by name (app/cli/cli_find.h), each with its title and description and where it comes from.
 * The lessons' list is `autorot lessons`'s (the same resolver, kind CLI_FIND_LESSON). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/cli/cli.h"
#include "app/cli/cli_find.h"
#include "app/cli/output.h"
#include "app/commands.h"

static const cli_opt list_opts[] = {
    {"json", false, "print JSON: the data directories searched and every file found"},
    {"names", false, "print the names only, one a line (for scripts and completion)"},
};

/* Prints text wrapped at 78 columns, each line indented by indent spaces. */
static void print_wrapped(const char *text, int indent)
{
    const char *p = text;
    for (int n; (n = output_wrap(&p, 78 - indent)) > 0;) printf("%*s%.*s\n", indent, "", n, p - n);
}

static int list_kind(cli_find_kind k, const cli_command *cmd, int argc, char **argv)
{
    cli c;
    int status;
    if (cli_start(&c, cmd, argc, argv, &status)) return status;
    cli_find_roots *r = malloc(sizeof *r);
    if (!r) {
        fprintf(stderr, "autorot %s: out of memory\n", cmd->name);
        return 1;
    }
    cli_find_roots_process(r);
    cli_find_entry *e;
    int n;
    if (cli_find_list(r, k, !cli_has(&c, "names"), &e, &n)) {
        fprintf(stderr, "autorot %s: out of memory\n", cmd->name);
        free(r);
        return 1;
    }
    int rc = 0;
    if (cli_has(&c, "names")) {
        for (int i = 0; i < n; i++) printf("%s\n", e[i].name);
    } else if (cli_has(&c, "json")) {
        json_t *o = json_object(), *roots = json_array(), *items = json_array();
        for (int i = 0; i < r->n; i++) {
            json_t *d = json_object();
            json_object_set_new(d, "dir", json_string(r->root[i].dir));
            json_object_set_new(d, "origin", json_string(cli_find_origin_name(r->root[i].origin)));
            json_array_append_new(roots, d);
        }
        for (int i = 0; i < n; i++) {
            json_t *it = json_object();
            json_object_set_new(it, "name", json_string(e[i].name));
            json_object_set_new(it, "title", json_string(e[i].title));
            json_object_set_new(it, "description", json_string(e[i].description));
            json_object_set_new(it, "path", json_string(e[i].path));
            json_object_set_new(it, "origin", json_string(cli_find_origin_name(e[i].origin)));
            json_object_set_new(it, "readable", json_boolean(e[i].readable));
            json_array_append_new(items, it);
        }
        json_object_set_new(o, "kind", json_string(cli_find_kind_name(k)));
        json_object_set_new(o, "directory", json_string(cli_find_kind_dir(k)));
        json_object_set_new(o, "roots", roots);
        json_object_set_new(o, cli_find_kind_plural(k), items);
        rc = output_json_stdout(o) ? 1 : 0;
        json_decref(o);
    } else {
        printf("%d %s (a name below, or a file's path, wherever a command takes one):\n\n", n,
               cli_find_kind_plural(k));
        for (int i = 0; i < n; i++) {
            printf("%-18s %s\n", e[i].name, e[i].title[0] ? e[i].title : "(no name field)");
            if (e[i].description[0]) print_wrapped(e[i].description, 19);
            printf("%19s%s: %s\n\n", "", cli_find_origin_name(e[i].origin), e[i].path);
        }
        printf("searched, in order (the first of a name wins):\n");
        for (int i = 0; i < r->n; i++)
            printf("  %-8s %s/%s\n", cli_find_origin_name(r->root[i].origin), r->root[i].dir,
                   cli_find_kind_dir(k));
        if (r->n == 0) printf("  (no data directory exists)\n");
    }
    free(e);
    free(r);
    return rc;
}

const cli_command cmd_scenarios_cli = {
    .name = "scenarios",
    .opts = list_opts,
    .n_opts = (int)(sizeof list_opts / sizeof list_opts[0]),
    .min_pos = 0,
    .max_pos = 0,
    .pos_names = "nothing",
    .usage = "[--json | --names]",
    .what = "Lists the scenarios found by name (see FILES: the user's, the system's, the\n"
            "install's and, from a build tree, the source tree's), each with its title,\n"
            "description and the file it comes from. A name found twice is the first one's.\n"
            "example: autorot scenarios --names",
    .summary = "list the scenarios found by name, with descriptions and where each comes from",
};

const cli_command cmd_helicopters_cli = {
    .name = "helicopters",
    .opts = list_opts,
    .n_opts = (int)(sizeof list_opts / sizeof list_opts[0]),
    .min_pos = 0,
    .max_pos = 0,
    .pos_names = "nothing",
    .usage = "[--json | --names]",
    .what = "Lists the helicopters found by name, as autorot scenarios does the scenarios.\n"
            "example: autorot helicopters",
    .summary = "list the helicopters found by name, with descriptions and where each comes from",
};

int cmd_scenarios(int argc, char **argv)
{
    return list_kind(CLI_FIND_SCENARIO, &cmd_scenarios_cli, argc, argv);
}

int cmd_helicopters(int argc, char **argv)
{
    return list_kind(CLI_FIND_HELICOPTER, &cmd_helicopters_cli, argc, argv);
}
