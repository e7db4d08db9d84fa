/* cli_files.c: see cli_files.h. */
#define _POSIX_C_SOURCE 200809L
#define _XOPEN_SOURCE   700 /* realpath */
#include "app/cli/cli_files.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

const char *const cli_image_exts[] = {".png", ".svg", NULL};

static bool ends_with_ci(const char *s, const char *suffix)
{
    const size_t n = strlen(s), k = strlen(suffix);
    return n >= k && strcasecmp(s + n - k, suffix) == 0;
}

/* The directory part of path ("." when none) and its last component. */
static void split(const char *path, char *dir, size_t size, const char **base)
{
    const char *slash = strrchr(path, '/');
    if (!slash) {
        snprintf(dir, size, ".");
        *base = path;
    } else if (slash == path) {
        snprintf(dir, size, "/");
        *base = slash + 1;
    } else {
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
        *base = slash + 1;
    }
}

static int fail(cli *c, const char *option, const char *path, const char *allowed, const char *why)
{
    return file_error_set(&c->err, "command line", 0, option, path, allowed, "%s", why);
}

/* Fills canon (realpath of the directory + "/" + the last component; or the realpath of the
 * whole path when it exists) and the identity of an existing file. Returns 0, or -1 with errno
 * (the directory does not exist). */
static int canonical(const char *path, cli_file *f)
{
    struct stat st;
    f->exists = stat(path, &st) == 0;
    if (f->exists) {
        f->dev = (unsigned long long)st.st_dev;
        f->ino = (unsigned long long)st.st_ino;
    }
    char dir[CLI_FILES_PATH_MAX], real[PATH_MAX];
    const char *base;
    split(path, dir, sizeof dir, &base);
    if (f->exists && realpath(path, real)) {
        snprintf(f->canon, sizeof f->canon, "%s", real);
        return 0;
    }
    if (!realpath(dir, real)) return -1;
    const int n =
        snprintf(f->canon, sizeof f->canon, "%s%s%s", real, strcmp(real, "/") ? "/" : "", base);
    if (n < 0 || (size_t)n >= sizeof f->canon) {
        errno = ENAMETOOLONG;
        return -1;
    }
    return 0;
}

static bool same_file(const cli_file *a, const cli_file *b)
{
    if (a->exists && b->exists && a->dev == b->dev && a->ino == b->ino) return true;
    return strcmp(a->canon, b->canon) == 0;
}

/* Whether output f is one of the numbered files (prefix NNNNN ext) in frames directory d. */
static bool numbered_in(const cli_file *d, const cli_file *f, const char *prefix, const char *ext)
{
    const size_t nd = strlen(d->canon), np = strlen(prefix);
    if (!f->output || f->frames_dir || strncmp(f->canon, d->canon, nd) != 0 || f->canon[nd] != '/')
        return false;
    const char *b = f->canon + nd + 1;
    return !strchr(b, '/') && strncmp(b, prefix, np) == 0 && ends_with_ci(b, ext);
}

/* Adds f after checking it against every output (and, for an output, every file). */
static int add(cli *c, cli_files *fs, const cli_file *f)
{
    for (int i = 0; i < fs->n; i++) {
        const cli_file *g = &fs->f[i];
        if (g->frames_dir) {
            if (!numbered_in(g, f, fs->prefix, fs->ext)) continue;
            char why[CLI_FILES_PATH_MAX + 128];
            snprintf(why, sizeof why, "is one of the frames that %s ('%s') writes", g->option,
                     g->path);
            return fail(c, f->option, f->path, "a file outside the frames' names", why);
        }
        if (!(f->output || g->output) || !same_file(f, g)) continue;
        char why[512];
        snprintf(why, sizeof why, "names the same file as %s ('%s'): %s", g->option, g->path,
                 f->output && g->output ? "two outputs cannot share a file"
                                        : "an output would overwrite an input");
        return fail(c, f->option, f->path, "a file that no other option names", why);
    }
    if (fs->n >= CLI_FILES_MAX) return fail(c, f->option, f->path, NULL, "too many files");
    fs->f[fs->n++] = *f;
    return 0;
}

/* Whether dir is a directory this process may create files in; else why, after lead. */
static bool writable_dir(const char *dir, const char *lead, char *why, size_t size)
{
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        snprintf(why, size, "%s'%s' is not a directory", lead, dir);
        return false;
    }
    if (access(dir, W_OK | X_OK) != 0) {
        snprintf(why, size, "%scannot write in '%s': %s", lead, dir, strerror(errno));
        return false;
    }
    return true;
}

/* A new entry's option and path. */
static cli_file entry(const char *option, const char *path, bool output)
{
    cli_file f = {.output = output};
    snprintf(f.option, sizeof f.option, "%s", option);
    snprintf(f.path, sizeof f.path, "%s", path);
    return f;
}

int cli_files_input(cli *c, cli_files *fs, const char *option, const char *path)
{
    if (!path[0]) return fail(c, option, path, "a file name", "is empty: it must name a file");
    cli_file f = entry(option, path, false);
    if (canonical(path, &f)) snprintf(f.canon, sizeof f.canon, "%s", path); /* reported later */
    return add(c, fs, &f);
}

int cli_files_output(cli *c, cli_files *fs, const char *option, const char *path,
                     const char *const *exts)
{
    char allowed[256] = "a file name in an existing directory";
    if (exts) {
        size_t n = (size_t)snprintf(allowed, sizeof allowed, "a file name ending in ");
        for (int i = 0; exts[i] && n < sizeof allowed; i++)
            n +=
                (size_t)snprintf(allowed + n, sizeof allowed - n, "%s%s", i ? " or " : "", exts[i]);
    }
    if (!path[0]) return fail(c, option, path, allowed, "is empty: it must name a file");
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    if (!base[0] || !strcmp(base, ".") || !strcmp(base, ".."))
        return fail(c, option, path, allowed, "names a directory, not a file");
    if (exts) {
        bool ok = false;
        for (int i = 0; exts[i]; i++) ok = ok || ends_with_ci(path, exts[i]);
        if (!ok) {
            char why[320];
            snprintf(why, sizeof why, "must be %s (the format is chosen by the extension)",
                     allowed);
            return fail(c, option, path, allowed, why);
        }
    }
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        return fail(c, option, path, allowed, "is a directory, not a file");
    cli_file f = entry(option, path, true);
    char dir[CLI_FILES_PATH_MAX], why[CLI_FILES_PATH_MAX + 128];
    const char *b;
    split(path, dir, sizeof dir, &b);
    if (canonical(path, &f)) {
        /* A frames directory the command will create is a directory too. */
        const int e = errno;
        cli_file d = entry(option, dir, true);
        const cli_file *frames = NULL;
        if (canonical(dir, &d) == 0)
            for (int i = 0; i < fs->n && !frames; i++)
                if (fs->f[i].frames_dir && !strcmp(fs->f[i].canon, d.canon)) frames = &fs->f[i];
        if (!frames) {
            snprintf(why, sizeof why, "its directory '%s' %s", dir,
                     e == ENOENT    ? "does not exist"
                     : e == ENOTDIR ? "is not a directory"
                                    : strerror(e));
            return fail(c, option, path, allowed, why);
        }
        const int n = snprintf(f.canon, sizeof f.canon, "%s/%s", frames->canon, b);
        if (n < 0 || (size_t)n >= sizeof f.canon)
            return fail(c, option, path, allowed, "is too long a path");
        return add(c, fs, &f);
    }
    if (!writable_dir(dir, "", why, sizeof why)) return fail(c, option, path, allowed, why);
    return add(c, fs, &f);
}

int cli_files_frames_dir(cli *c, cli_files *fs, const char *option, const char *dir,
                         const char *const *names, const char *prefix, const char *ext)
{
    const char *allowed = "a directory, existing or to be created";
    if (!dir[0]) return fail(c, option, dir, allowed, "is empty: it must name a directory");
    char why[CLI_FILES_PATH_MAX + 128];
    struct stat st;
    if (stat(dir, &st) == 0) {
        if (!S_ISDIR(st.st_mode))
            return fail(c, option, dir, allowed, "is a file, not a directory");
        if (access(dir, W_OK | X_OK) != 0) {
            snprintf(why, sizeof why, "cannot write in it: %s", strerror(errno));
            return fail(c, option, dir, allowed, why);
        }
    } else {
        /* The nearest existing ancestor must be a directory we may write (mkdir -p). */
        char p[CLI_FILES_PATH_MAX];
        snprintf(p, sizeof p, "%s", dir);
        for (;;) {
            char *slash = strrchr(p, '/');
            if (!slash) {
                snprintf(p, sizeof p, ".");
                break;
            }
            if (slash == p) {
                p[1] = '\0';
                break;
            }
            *slash = '\0';
            if (stat(p, &st) == 0) break;
        }
        if (!writable_dir(p, "cannot be created: ", why, sizeof why))
            return fail(c, option, dir, allowed, why);
    }
    /* Its canonical form, as far as it exists, for the names inside it. */
    cli_file d = entry(option, dir, true);
    d.frames_dir = true;
    char real[PATH_MAX];
    if (realpath(dir, real))
        snprintf(d.canon, sizeof d.canon, "%s", real);
    else if (canonical(dir, &d))
        snprintf(d.canon, sizeof d.canon, "%s", dir); /* deeper than one new level: as given */
    snprintf(fs->prefix, sizeof fs->prefix, "%s", prefix);
    snprintf(fs->ext, sizeof fs->ext, "%s", ext);
    /* Other outputs may not be among its numbered files. */
    for (int i = 0; i < fs->n; i++) {
        const cli_file *g = &fs->f[i];
        if (!numbered_in(&d, g, prefix, ext)) continue;
        snprintf(why, sizeof why, "holds %s's file '%s', which the frames would overwrite",
                 g->option, g->path);
        return fail(c, option, dir, allowed, why);
    }
    if (fs->n >= CLI_FILES_MAX) return fail(c, option, dir, NULL, "too many files");
    fs->f[fs->n++] = d;
    for (int i = 0; names && names[i]; i++) {
        char full[CLI_FILES_PATH_MAX + 64];
        snprintf(full, sizeof full, "%s/%s", dir, names[i]);
        cli_file f = entry(option, full, true);
        const int n = snprintf(f.canon, sizeof f.canon, "%s/%s", d.canon, names[i]);
        if (n < 0 || (size_t)n >= sizeof f.canon)
            return fail(c, option, dir, allowed, "is too long a path");
        struct stat fst;
        f.exists = stat(full, &fst) == 0;
        if (f.exists) {
            f.dev = (unsigned long long)fst.st_dev;
            f.ino = (unsigned long long)fst.st_ino;
        }
        if (add(c, fs, &f)) return -1;
    }
    return 0;
}

int cli_files_scenario(cli *c, cli_files *fs, const scenario *sc)
{
    if (cli_files_input(c, fs, "the scenario file", sc->path)) return -1;
    return cli_files_input(c, fs, "its helicopter file", sc->heli_path);
}
