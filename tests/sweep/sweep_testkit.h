/* sweep_testkit.h: what the sweep's tests share: temporary directories, files written and
 * read whole, counting a directory's files. Include after testkit.h and app/cli_run.h. */
#ifndef AUTOROT_TEST_SWEEP_TESTKIT_H
#define AUTOROT_TEST_SWEEP_TESTKIT_H

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* A fresh directory under $TMPDIR (or /tmp) into out. */
static inline void sw_tmpdir(char *out, size_t size, const char *tag)
{
    const char *t = getenv("TMPDIR");
    snprintf(out, size, "%s/autorot-%s-XXXXXX", t && t[0] ? t : "/tmp", tag);
    if (!mkdtemp(out)) {
        fprintf(stderr, "mkdtemp %s failed\n", out);
        exit(1);
    }
}

static inline void sw_write(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(1);
    }
    fputs(text, f);
    fclose(f);
}

/* Files in dir whose names end with suffix (and, with contains, hold it). */
static inline int sw_count(const char *dir, const char *suffix, const char *contains)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d))) {
        const size_t l = strlen(e->d_name), s = strlen(suffix);
        if (l >= s && !strcmp(e->d_name + l - s, suffix) &&
            (!contains || strstr(e->d_name, contains)))
            n++;
    }
    if (d) closedir(d);
    return n;
}

static inline int sw_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static inline void sw_rm_rf(const char *dir)
{
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd)) fprintf(stderr, "could not remove %s\n", dir);
}

/* Two files with the same bytes? */
static inline int sw_same_bytes(const char *a, const char *b)
{
    size_t na, nb;
    char *x = cli_read_file(a, &na), *y = cli_read_file(b, &nb);
    const int same = x && y && na == nb && memcmp(x, y, na) == 0;
    free(x);
    free(y);
    return same;
}

#endif
