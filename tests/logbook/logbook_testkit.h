/* logbook_testkit.h: what the logbook's tests share: a shell command's output, and the sqlite3
 * tool's word on a file's integrity (another process looking at it, as a user's tool would).
 * Include after testkit.h. */
#ifndef AUTOROT_TEST_LOGBOOK_TESTKIT_H
#define AUTOROT_TEST_LOGBOOK_TESTKIT_H

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>

/* Runs a shell command; its stdout (trailing blanks trimmed) into out when out is not NULL.
 * Returns its exit status (-1: it did not exit). */
static int sh(char *out, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int sh(char *out, size_t size, const char *fmt, ...)
{
    char cmd[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    FILE *p = popen(cmd, "r");
    if (!p) return -1;
    char sink[4096];
    if (out) {
        size_t n = fread(out, 1, size - 1, p);
        out[n] = '\0';
        while (n && (out[n - 1] == '\n' || out[n - 1] == ' ')) out[--n] = '\0';
    }
    while (fread(sink, 1, sizeof sink, p) > 0) {
    }
    const int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* PRAGMA integrity_check through the sqlite3 tool says ok. */
static void check_integrity(const char *file)
{
    char out[256];
    sh(out, sizeof out, "sqlite3 '%s' 'PRAGMA integrity_check' 2>&1", file);
    CHECK_MSG(!strcmp(out, "ok"), "%s: integrity_check says %s", file, out);
}

#endif
