/* cli_find.c: names to paths (see cli_find.h). */
#define _DEFAULT_SOURCE /* realpath, strdup, d_type */
#include "app/cli/cli_find.h"

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <jansson.h>

static const char *const kind_names[CLI_FIND_KINDS] = {"scenario", "helicopter", "lesson",
                                                       "sweep plan", "input mapping"};
static const char *const kind_plurals[CLI_FIND_KINDS] = {"scenarios", "helicopters", "lessons",
                                                         "sweep plans", "input mappings"};
static const char *const kind_dirs[CLI_FIND_KINDS] = {
    "scenarios", "scenarios/helicopters", "scenarios/lessons", "scenarios/sweeps", "assets/input"};
static const char *const origin_names[] = {"user", "system", "install", "source", "path"};

const char *cli_find_kind_name(cli_find_kind k)
{
    return k < CLI_FIND_KINDS ? kind_names[k] : "file";
}

const char *cli_find_kind_plural(cli_find_kind k)
{
    return k < CLI_FIND_KINDS ? kind_plurals[k] : "files";
}

const char *cli_find_kind_dir(cli_find_kind k)
{
    return k < CLI_FIND_KINDS ? kind_dirs[k] : ".";
}

const char *cli_find_origin_name(cli_find_origin o)
{
    return o <= CLI_FIND_PATH ? origin_names[o] : "?";
}

void cli_find_env_process(cli_find_env *e)
{
    memset(e, 0, sizeof *e);
    e->xdg_data_home = getenv("XDG_DATA_HOME");
    e->xdg_data_dirs = getenv("XDG_DATA_DIRS");
    e->home = getenv("HOME");
    const ssize_t n = readlink("/proc/self/exe", e->exe_buf, sizeof e->exe_buf - 1);
    if (n > 0) {
        e->exe_buf[n] = '\0';
        e->exe = e->exe_buf;
    }
#ifdef AUTOROT_BIN_TO_DATA
    e->bin_to_data = AUTOROT_BIN_TO_DATA;
#endif
#if defined(AUTOROT_BUILD_SOURCE_DIR) && defined(AUTOROT_BUILD_BINARY_DIR)
    e->source_dir = AUTOROT_BUILD_SOURCE_DIR;
    e->binary_dir = AUTOROT_BUILD_BINARY_DIR;
#endif
}

static bool is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

static bool is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && !S_ISDIR(st.st_mode);
}

/* Adds dir (made absolute through realpath) unless it does not exist or is there already. */
static void add_root(cli_find_roots *r, const char *dir, cli_find_origin origin)
{
    char real[PATH_MAX];
    if (r->n >= CLI_FIND_ROOTS_MAX || !dir || dir[0] != '/' || !realpath(dir, real) ||
        !is_dir(real) || strlen(real) >= CLI_FIND_PATH_MAX)
        return;
    for (int i = 0; i < r->n; i++)
        if (!strcmp(r->root[i].dir, real)) return;
    snprintf(r->root[r->n].dir, CLI_FIND_PATH_MAX, "%s", real);
    r->root[r->n].origin = origin;
    r->n++;
}

/* Is path inside dir (both resolved)? */
static bool inside(const char *path, const char *dir)
{
    char rp[PATH_MAX], rd[PATH_MAX];
    if (!path || !dir || !realpath(path, rp) || !realpath(dir, rd)) return false;
    const size_t n = strlen(rd);
    return strncmp(rp, rd, n) == 0 && (rp[n] == '/' || rp[n] == '\0');
}

void cli_find_roots_from(cli_find_roots *r, const cli_find_env *e)
{
    memset(r, 0, sizeof *r);
    char buf[CLI_FIND_PATH_MAX + 64];
    /* The XDG base directories: a relative value is invalid and ignored (the specification). */
    if (e->xdg_data_home && e->xdg_data_home[0] == '/') {
        snprintf(buf, sizeof buf, "%s/autorot", e->xdg_data_home);
        add_root(r, buf, CLI_FIND_USER);
    } else if (e->home && e->home[0] == '/') {
        snprintf(buf, sizeof buf, "%s/.local/share/autorot", e->home);
        add_root(r, buf, CLI_FIND_USER);
    }
    const char *dirs =
        e->xdg_data_dirs && e->xdg_data_dirs[0] ? e->xdg_data_dirs : "/usr/local/share:/usr/share";
    for (const char *p = dirs; *p;) {
        const char *colon = strchr(p, ':');
        const size_t len = colon ? (size_t)(colon - p) : strlen(p);
        if (len > 0 && len < CLI_FIND_PATH_MAX && p[0] == '/') {
            snprintf(buf, sizeof buf, "%.*s/autorot", (int)len, p);
            add_root(r, buf, CLI_FIND_SYSTEM);
        }
        p += len + (colon ? 1 : 0);
    }
    if (e->exe && e->bin_to_data) {
        char dir[CLI_FIND_PATH_MAX];
        snprintf(dir, sizeof dir, "%s", e->exe);
        char *slash = strrchr(dir, '/');
        if (slash) {
            *slash = '\0';
            snprintf(buf, sizeof buf, "%s/%s", dir, e->bin_to_data);
            add_root(r, buf, CLI_FIND_INSTALL);
        }
    }
    /* The source tree, for an executable run where it was built (and only then: an installed
     * copy must find its own files, or none). */
    if (e->exe && e->source_dir && e->binary_dir && inside(e->exe, e->binary_dir))
        add_root(r, e->source_dir, CLI_FIND_SOURCE);
}

void cli_find_roots_process(cli_find_roots *r)
{
    cli_find_env *e = malloc(sizeof *e);
    if (!e) {
        memset(r, 0, sizeof *r);
        return;
    }
    cli_find_env_process(e);
    cli_find_roots_from(r, e);
    free(e);
}

/* "name.json" -> "name"; a name is not empty and has no '/' but, as "r22/default" for a
 * scenario of a subdirectory (one level, see cli_find_list), at most one inside, with no "."
 * or ".." part. */
static bool name_of(const char *arg, char *name, size_t size)
{
    const char *slash = strchr(arg, '/');
    if (!arg[0] || (slash && (slash == arg || !slash[1] || strchr(slash + 1, '/'))) ||
        arg[0] == '.' || (slash && slash[1] == '.'))
        return false;
    size_t n = strlen(arg);
    if (n > 5 && !strcmp(arg + n - 5, ".json")) n -= 5;
    if (n == 0 || n >= size) return false;
    memcpy(name, arg, n);
    name[n] = '\0';
    return true;
}

static int cmp_entry(const void *a, const void *b)
{
    const cli_find_entry *x = a, *y = b;
    return strcmp(x->name, y->name);
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The "name" and "description" fields of a JSON file, if it has them. */
static void read_text(cli_find_entry *e)
{
    json_error_t je;
    json_t *j = json_load_file(e->path, 0, &je);
    e->readable = j != NULL && json_is_object(j);
    if (!e->readable) {
        snprintf(e->description, sizeof e->description, "(not readable JSON: line %d: %s)", je.line,
                 je.text);
        json_decref(j);
        return;
    }
    const char *t = json_string_value(json_object_get(j, "name"));
    const char *d = json_string_value(json_object_get(j, "description"));
    snprintf(e->title, sizeof e->title, "%s", t ? t : "");
    snprintf(e->description, sizeof e->description, "%s", d ? d : "");
    json_decref(j);
}

/* Whether KIND_DIR/sub is another kind's directory (scenarios/helicopters is not a folder of
 * scenarios). */
static bool other_kind_dir(cli_find_kind k, const char *sub)
{
    const char *kd = cli_find_kind_dir(k);
    const size_t n = strlen(kd);
    for (int j = 0; j < CLI_FIND_KINDS; j++)
        if (j != (int)k && !strncmp(kind_dirs[j], kd, n) && kind_dirs[j][n] == '/' &&
            !strcmp(kind_dirs[j] + n + 1, sub))
            return true;
    return false;
}

/* Adds the .json files of dir (named prefix/NAME, or NAME for an empty prefix) to the list
 * unless an earlier root had the name; one level of subdirectories below the kind's own
 * directory too (scenarios/r22/default.json is "r22/default"). Returns 0 or -1 (memory). */
static int list_dir(const cli_find_root *root, cli_find_kind k, const char *dir, const char *prefix,
                    bool with_text, cli_find_entry **out, int *n, int *cap)
{
    DIR *dd = opendir(dir);
    if (!dd) return 0;
    struct dirent *de;
    int rc = 0;
    while (rc == 0 && (de = readdir(dd))) {
        char path[CLI_FIND_PATH_MAX + 200];
        if (de->d_name[0] == '.' ||
            snprintf(path, sizeof path, "%s/%s", dir, de->d_name) >= CLI_FIND_PATH_MAX)
            continue;
        if (!prefix[0] && is_dir(path)) {
            if (!other_kind_dir(k, de->d_name) && strlen(de->d_name) < 60)
                rc = list_dir(root, k, path, de->d_name, with_text, out, n, cap);
            continue;
        }
        char name[128], full[200];
        const size_t len = strlen(de->d_name);
        if (len < 6 || strcmp(de->d_name + len - 5, ".json") != 0 ||
            !name_of(de->d_name, name, sizeof name) || !is_file(path))
            continue;
        if (prefix[0]) {
            snprintf(full, sizeof full, "%s/%s", prefix, name);
            if (strlen(full) >= sizeof name) continue;
            memcpy(name, full, strlen(full) + 1);
        }
        {
            bool hidden = false;
            for (int m = 0; m < *n && !hidden; m++) hidden = !strcmp((*out)[m].name, name);
            if (hidden) continue;
            if (*n == *cap) {
                const int c2 = *cap ? 2 * *cap : 32;
                cli_find_entry *g = realloc(*out, (size_t)c2 * sizeof *g);
                if (!g) {
                    rc = -1;
                    break;
                }
                *out = g;
                *cap = c2;
            }
            cli_find_entry *e = &(*out)[(*n)++];
            memset(e, 0, sizeof *e);
            snprintf(e->name, sizeof e->name, "%s", name);
            memcpy(e->path, path, strlen(path) + 1); /* shorter than CLI_FIND_PATH_MAX */
            snprintf(e->root, sizeof e->root, "%s", root->dir);
            e->origin = root->origin;
            e->readable = true;
            if (with_text) read_text(e);
        }
    }
    closedir(dd);
    return rc;
}

int cli_find_list(const cli_find_roots *r, cli_find_kind k, bool with_text, cli_find_entry **out,
                  int *n)
{
    *out = NULL;
    *n = 0;
    int cap = 0;
    for (int i = 0; i < r->n; i++) {
        char dir[CLI_FIND_PATH_MAX + 64];
        snprintf(dir, sizeof dir, "%s/%s", r->root[i].dir, cli_find_kind_dir(k));
        if (list_dir(&r->root[i], k, dir, "", with_text, out, n, &cap)) {
            free(*out);
            *out = NULL;
            *n = 0;
            return -1;
        }
    }
    if (*n > 1) qsort(*out, (size_t)*n, sizeof **out, cmp_entry);
    return 0;
}

const char *cli_find_names(const cli_find_roots *r, cli_find_kind k, char *buf, size_t size)
{
    cli_find_entry *e;
    int n;
    buf[0] = '\0';
    if (cli_find_list(r, k, false, &e, &n)) return buf;
    size_t used = 0;
    for (int i = 0; i < n; i++) {
        const char *sep = i ? ", " : "";
        const size_t need = strlen(sep) + strlen(e[i].name);
        if (used + need + 6 >= size) { /* room for ", ..." */
            snprintf(buf + used, size - used, "%s...", i ? ", " : "");
            break;
        }
        used += (size_t)snprintf(buf + used, size - used, "%s%s", sep, e[i].name);
    }
    if (n == 0) snprintf(buf, size, "none found");
    free(e);
    return buf;
}

int cli_find(const cli_find_roots *r, cli_find_kind k, const char *arg, char *out, size_t size,
             cli_find_origin *origin, file_error *err)
{
    const char *kind = cli_find_kind_name(k);
    if (origin) *origin = CLI_FIND_PATH;
    if (!arg || !arg[0])
        return file_error_set(err, "command line", 0, kind, "", "a file or a name",
                              "the %s is empty", kind);
    /* 1. A path as given: anything there (a directory too: its loader says what is wrong). */
    struct stat st;
    if (stat(arg, &st) == 0 || arg[0] == '/') {
        if (snprintf(out, size, "%s", arg) >= (int)size)
            return file_error_set(err, "command line", 0, kind, arg, NULL, "the path is too long");
        return 0; /* an absolute path that does not exist: its loader says so, naming it */
    }
    /* 2. A name, or a relative path under each root. */
    char name[128];
    const bool is_name = name_of(arg, name, sizeof name);
    const bool has_dir = strchr(arg, '/') != NULL; /* "r22/default", or "scenarios/x.json" */
    for (int i = 0; i < r->n; i++)
        for (int attempt = 0; attempt < 2; attempt++) {
            char path[CLI_FIND_PATH_MAX + 300];
            if (attempt == 0 && is_name)
                snprintf(path, sizeof path, "%s/%s/%s.json", r->root[i].dir, cli_find_kind_dir(k),
                         name);
            else if (attempt == 1 && (!is_name || has_dir))
                snprintf(path, sizeof path, "%s/%s", r->root[i].dir, arg);
            else
                continue;
            if (strlen(path) < size && is_file(path)) {
                snprintf(out, size, "%s", path);
                if (origin) *origin = r->root[i].origin;
                return 0;
            }
        }
    char names[256];
    cli_find_names(r, k, names, sizeof names);
    if (!is_name || has_dir) {
        /* A relative path found nowhere: the loader's "cannot open" names it as given. */
        if (snprintf(out, size, "%s", arg) >= (int)size)
            return file_error_set(err, "command line", 0, kind, arg, NULL, "the path is too long");
        return 0;
    }
    file_error_set(err, "command line", 0, kind, arg, names,
                   "no %s file or name '%s' (the %s found: %s; `autorot %s` lists them with "
                   "where each comes from)",
                   kind, arg, cli_find_kind_plural(k), names,
                   k == CLI_FIND_HELICOPTER ? "helicopters"
                   : k == CLI_FIND_LESSON   ? "lessons"
                                            : "scenarios");
    return -1;
}

int cli_find_file(cli_find_kind k, const char *arg, char *out, size_t size, file_error *err)
{
    cli_find_roots *r = malloc(sizeof *r);
    if (!r) return file_error_set(err, "command line", 0, NULL, NULL, NULL, "out of memory");
    cli_find_roots_process(r);
    const int rc = cli_find(r, k, arg, out, size, NULL, err);
    free(r);
    return rc;
}

int cli_find_dir_files(const char *dir, char ***out, int *n)
{
    *out = NULL;
    *n = 0;
    DIR *dd = opendir(dir[0] ? dir : ".");
    if (!dd) return 0;
    int cap = 0;
    bool oom = false;
    struct dirent *de;
    while (!oom && (de = readdir(dd))) {
        const size_t len = strlen(de->d_name);
        if (de->d_name[0] == '.' || len < 6 || strcmp(de->d_name + len - 5, ".json") != 0) continue;
        char path[CLI_FIND_PATH_MAX + 300];
        snprintf(path, sizeof path, "%s/%s", dir[0] ? dir : ".", de->d_name);
        if (!is_file(path)) continue;
        if (*n == cap) {
            cap = cap ? 2 * cap : 32;
            char **g = realloc(*out, (size_t)cap * sizeof *g);
            if (!(oom = !g)) *out = g;
        }
        if (!oom && !(oom = !((*out)[*n] = strdup(path)))) (*n)++;
    }
    closedir(dd);
    if (oom) {
        for (int i = 0; i < *n; i++) free((*out)[i]);
        free(*out);
        *out = NULL;
        *n = 0;
        return -1;
    }
    if (*n > 1) qsort(*out, (size_t)*n, sizeof **out, cmp_str);
    return 0;
}
