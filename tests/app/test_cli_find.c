/* test_cli_find: names to paths (app/cli/cli_find.h) over data roots made in a temporary
 * directory: the search order (user, system, install, source), a user's file hiding a shipped
 * one, a path as given before any name, a relative path tried under the roots, the source tree
 * only for an executable inside its build tree, the kinds' directories, a name that matches
 * nothing listing those that do, and the lists with their titles and origins. */
#define _GNU_SOURCE
#include "testkit.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/cli/cli_find.h"

static char tmp[256];

static void put(const char *rel, const char *text)
{
    char path[1200], cmd[1400];
    snprintf(path, sizeof path, "%s/%s", tmp, rel);
    snprintf(cmd, sizeof cmd, "mkdir -p \"$(dirname '%s')\"", path);
    CHECK(system(cmd) == 0);
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f) return;
    fputs(text, f);
    fclose(f);
}

static char *at(char *buf, size_t size, const char *rel)
{
    snprintf(buf, size, "%s/%s", tmp, rel);
    return buf;
}

/* The roots of a machine: a user's, two system ones, an install beside its executable, and a
 * source tree whose build tree holds (or does not hold) the executable. */
typedef struct machine {
    char home[600], user[600], dirs[1300], exe[600], src[600], bin[600];
    cli_find_env env;
} machine;

static void machine_make(machine *m, bool exe_in_build)
{
    memset(m, 0, sizeof *m);
    at(m->user, sizeof m->user, "user");
    at(m->home, sizeof m->home, "home");
    snprintf(m->dirs, sizeof m->dirs, "%s/sys1:relative/ignored:%s/sys2", tmp, tmp);
    at(m->src, sizeof m->src, "src");
    at(m->bin, sizeof m->bin, "src/build");
    if (exe_in_build)
        at(m->exe, sizeof m->exe, "src/build/app/autorot");
    else
        at(m->exe, sizeof m->exe, "prefix/bin/autorot");
    m->env.xdg_data_home = m->user;
    m->env.xdg_data_dirs = m->dirs;
    m->env.home = m->home;
    m->env.exe = m->exe;
    m->env.bin_to_data = "../share/autorot";
    m->env.source_dir = m->src;
    m->env.binary_dir = m->bin;
}

static const char scen_a[] = "{\"name\": \"User's own\", \"description\": \"Mine.\"}\n";
static const char scen_b[] = "{\"name\": \"Shipped\", \"description\": \"The shipped one.\"}\n";

static void make_tree(void)
{
    put("user/autorot/scenarios/default.json", scen_a);
    put("user/autorot/scenarios/mine.json", scen_a);
    put("sys1/autorot/scenarios/helicopters/r22.json", "{\"name\": \"R22\"}\n");
    put("sys2/autorot/scenarios/default.json", scen_b);
    put("sys2/autorot/scenarios/broken.json", "{\"name\": ");
    put("prefix/share/autorot/scenarios/default.json", scen_b);
    put("prefix/share/autorot/scenarios/hover-600ft.json", scen_b);
    put("prefix/share/autorot/scenarios/helicopters/s58.json", "{\"name\": \"S-58\"}\n");
    put("prefix/share/autorot/scenarios/lessons/l01-straight-in.json",
        "{\"name\": \"Lesson 1\"}\n");
    put("prefix/share/autorot/assets/input/default.json", "{}\n");
    put("prefix/bin/autorot", "");
    put("src/scenarios/source-only.json", scen_b);
    put("src/build/app/autorot", "");
    /* A helicopter's own folder of scenarios (scenarios/r22/): names "r22/NAME". */
    put("prefix/share/autorot/scenarios/r22/default.json", scen_b);
    put("prefix/share/autorot/scenarios/r22/deeper/not-listed.json", scen_b);
}

TEST(the_roots_in_search_order)
{
    machine m;
    machine_make(&m, false);
    cli_find_roots r;
    cli_find_roots_from(&r, &m.env);
    /* user, sys1, sys2 (the relative entry of XDG_DATA_DIRS ignored), the install; no source
     * tree for an executable outside the build tree. */
    CHECK(r.n == 4);
    const cli_find_origin want[] = {CLI_FIND_USER, CLI_FIND_SYSTEM, CLI_FIND_SYSTEM,
                                    CLI_FIND_INSTALL};
    for (int i = 0; i < r.n && i < 4; i++) CHECK(r.root[i].origin == want[i]);
    CHECK(r.n == 4 && strstr(r.root[3].dir, "/prefix/share/autorot"));
    /* An executable in the build tree adds the source tree, last. */
    machine_make(&m, true);
    cli_find_roots_from(&r, &m.env);
    CHECK(r.n == 4 && r.root[r.n - 1].origin == CLI_FIND_SOURCE &&
          !strcmp(r.root[r.n - 1].dir, m.src));
    /* No XDG_DATA_HOME: ~/.local/share/autorot (here it does not exist: left out). */
    m.env.xdg_data_home = NULL;
    put("home/.local/share/autorot/scenarios/x.json", "{}");
    cli_find_roots_from(&r, &m.env);
    CHECK(r.n >= 1 && r.root[0].origin == CLI_FIND_USER && strstr(r.root[0].dir, "/home/.local"));
    /* The same directory twice (a system directory that is the install's) is searched once. */
    char dirs[1400];
    snprintf(dirs, sizeof dirs, "%s/prefix/share:%s/prefix/share/../share", tmp, tmp);
    machine_make(&m, false);
    m.env.xdg_data_dirs = dirs;
    cli_find_roots_from(&r, &m.env);
    CHECK(r.n == 2 && r.root[1].origin == CLI_FIND_SYSTEM);
}

TEST(names_and_paths)
{
    machine m;
    machine_make(&m, false); /* an installed executable: no source tree */
    cli_find_roots r;
    cli_find_roots_from(&r, &m.env);
    char out[CLI_FIND_PATH_MAX], want[1200];
    cli_find_origin o;
    file_error e;
    /* The user's default hides the system's and the install's. */
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "default", out, sizeof out, &o, &e) == 0);
    CHECK(o == CLI_FIND_USER &&
          !strcmp(out, at(want, sizeof want, "user/autorot/scenarios/default.json")));
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "default.json", out, sizeof out, &o, &e) == 0 &&
          o == CLI_FIND_USER);
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "hover-600ft", out, sizeof out, &o, &e) == 0 &&
          o == CLI_FIND_INSTALL);
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "source-only", out, sizeof out, &o, &e) == -1);
    /* A scenario of a helicopter's folder, by its name with the folder. */
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "r22/default", out, sizeof out, &o, &e) == 0 &&
          o == CLI_FIND_INSTALL && strstr(out, "/scenarios/r22/default.json"));
    /* Each kind in its directory. */
    CHECK(cli_find(&r, CLI_FIND_HELICOPTER, "r22", out, sizeof out, &o, &e) == 0 &&
          o == CLI_FIND_SYSTEM && strstr(out, "/scenarios/helicopters/r22.json"));
    CHECK(cli_find(&r, CLI_FIND_HELICOPTER, "default", out, sizeof out, &o, &e) == -1);
    CHECK(cli_find(&r, CLI_FIND_LESSON, "l01-straight-in", out, sizeof out, &o, &e) == 0 &&
          strstr(out, "/scenarios/lessons/"));
    CHECK(cli_find(&r, CLI_FIND_MAPPING, "default", out, sizeof out, &o, &e) == 0 &&
          strstr(out, "/assets/input/default.json"));
    /* A path as given, before any name: a file here named like a name, and one with a '/'. */
    char cwd[1024];
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    CHECK(chdir(tmp) == 0);
    put("default", "{}");
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "default", out, sizeof out, &o, &e) == 0 &&
          o == CLI_FIND_PATH && !strcmp(out, "default"));
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "sys2/autorot/scenarios/broken.json", out, sizeof out, &o,
                   &e) == 0 &&
          o == CLI_FIND_PATH && !strcmp(out, "sys2/autorot/scenarios/broken.json"));
    /* A relative path that does not exist here: tried under each root (the README's
     * "scenarios/hover-600ft.json" from any directory). */
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "scenarios/hover-600ft.json", out, sizeof out, &o, &e) ==
              0 &&
          o == CLI_FIND_INSTALL && out[0] == '/');
    /* ... and found nowhere: as given, for its loader's "cannot open". */
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "nowhere/x.json", out, sizeof out, &o, &e) == 0 &&
          o == CLI_FIND_PATH && !strcmp(out, "nowhere/x.json"));
    CHECK(chdir(cwd) == 0);
    /* A name that matches nothing: bad input listing the names that exist. */
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "defualt", out, sizeof out, &o, &e) == -1);
    CHECK(!strcmp(e.file, "command line") && !strcmp(e.value, "defualt"));
    CHECK_MSG(strstr(e.message, "broken, default, hover-600ft, mine, r22/default;") &&
                  strstr(e.allowed, "broken, default"),
              "%s / %s", e.message, e.allowed);
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "", out, sizeof out, &o, &e) == -1);
    /* The executable in its build tree: the source tree's files, and no install of course. */
    machine_make(&m, true);
    cli_find_roots_from(&r, &m.env);
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "source-only", out, sizeof out, &o, &e) == 0 &&
          o == CLI_FIND_SOURCE &&
          !strcmp(out, at(want, sizeof want, "src/scenarios/source-only.json")));
    CHECK(cli_find(&r, CLI_FIND_SCENARIO, "hover-600ft", out, sizeof out, &o, &e) == -1);
}

TEST(the_lists)
{
    machine m;
    machine_make(&m, false);
    cli_find_roots r;
    cli_find_roots_from(&r, &m.env);
    cli_find_entry *e;
    int n;
    CHECK(cli_find_list(&r, CLI_FIND_SCENARIO, true, &e, &n) == 0);
    /* broken, default (the user's), hover-600ft, mine, and r22/default from the trainer's
     * folder (one level down only; helicopters/ and lessons/ are other kinds): sorted, one
     * each. */
    CHECK_MSG(n == 5, "%d scenarios", n);
    static const char *const names[] = {"broken", "default", "hover-600ft", "mine", "r22/default"};
    for (int i = 0; i < n && i < 5; i++) CHECK(!strcmp(e[i].name, names[i]));
    if (n == 5) {
        CHECK(!e[0].readable && strstr(e[0].description, "not readable JSON"));
        CHECK(e[0].origin == CLI_FIND_SYSTEM);
        CHECK(e[1].origin == CLI_FIND_USER && !strcmp(e[1].title, "User's own") &&
              !strcmp(e[1].description, "Mine."));
        CHECK(e[2].origin == CLI_FIND_INSTALL && !strcmp(e[2].title, "Shipped"));
    }
    free(e);
    CHECK(cli_find_list(&r, CLI_FIND_SWEEP, false, &e, &n) == 0 && n == 0);
    free(e);
    char buf[64];
    CHECK(!strcmp(cli_find_names(&r, CLI_FIND_SWEEP, buf, sizeof buf), "none found"));
    /* A short buffer ends the list with "...". */
    cli_find_names(&r, CLI_FIND_SCENARIO, buf, 24);
    CHECK_MSG(strstr(buf, "...") && strlen(buf) < 24, "%s", buf);
    /* One directory's files (fly's next scenarios for a path), sorted. */
    char dir[600], **files;
    CHECK(cli_find_dir_files(at(dir, sizeof dir, "prefix/share/autorot/scenarios"), &files, &n) ==
          0);
    CHECK(n == 2 && strstr(files[0], "/default.json") && strstr(files[1], "/hover-600ft.json"));
    for (int i = 0; i < n; i++) free(files[i]);
    free(files);
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    snprintf(tmp, sizeof tmp, "/tmp/autorot-find-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    make_tree();
    RUN(the_roots_in_search_order);
    RUN(names_and_paths);
    RUN(the_lists);
    const int rc = TESTKIT_DONE();
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0) return 1;
    return rc;
}
