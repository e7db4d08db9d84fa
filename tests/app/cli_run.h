/* cli_run.h: runs the autorot executable for the command-line tests and captures its exit
 * status, stdout and stderr (through files in a temporary directory); cli_bad checks the
 * bad-input contract. Include after testkit.h. */
#ifndef AUTOROT_TEST_CLI_RUN_H
#define AUTOROT_TEST_CLI_RUN_H

#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <jansson.h>

typedef struct cli_result {
    int status; /* exit status, or -1 if it did not exit */
    char out[1 << 16];
    char err[1 << 13];
} cli_result;

static inline char *cli_slurp(const char *path, char *buf, size_t size)
{
    FILE *f = fopen(path, "rb");
    buf[0] = '\0';
    if (!f) return buf;
    const size_t n = fread(buf, 1, size - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

/* A whole file in a new NUL-terminated buffer (free it), its length in *len if not NULL; NULL
 * if it cannot be read. */
static inline char *cli_read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    const long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    if (b) b[n] = '\0';
    if (b && len) *len = (size_t)n;
    return b;
}

/* Runs "autorot ARGS" from the source directory (so scenario paths are the README's). */
static inline int cli_run(cli_result *r, const char *tmpdir, const char *args)
{
    const char *bin = getenv("AUTOROT_BIN");
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s >'%s/out' 2>'%s/err'", src ? src : ".",
             bin ? bin : "autorot", args, tmpdir, tmpdir);
    const int st = system(cmd);
    r->status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    char path[1024];
    snprintf(path, sizeof path, "%s/out", tmpdir);
    cli_slurp(path, r->out, sizeof r->out);
    snprintf(path, sizeof path, "%s/err", tmpdir);
    cli_slurp(path, r->err, sizeof r->err);
    return r->status;
}

/* Expects exit status 2, every needle in stderr and nothing on stdout (the bad-input contract:
 * a message naming the option or file and the allowed range, no half result). */
static inline void cli_bad(const char *tmpdir, const char *args, const char *needle1,
                           const char *needle2)
{
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmpdir, args);
    CHECK_MSG(r->status == 2, "autorot %s: exit %d, stderr: %s", args, r->status, r->err);
    CHECK_MSG(strstr(r->err, needle1) != NULL, "autorot %s: '%s' not in: %s", args, needle1,
              r->err);
    if (needle2)
        CHECK_MSG(strstr(r->err, needle2) != NULL, "autorot %s: '%s' not in: %s", args, needle2,
                  r->err);
    CHECK_MSG(r->out[0] == '\0', "autorot %s printed to stdout on bad input", args);
    free(r);
}

/* Runs "autorot ARGS", expects exit status, and parses its stdout as JSON (NULL after a failed
 * check; the caller frees it); its stderr into err_out if not NULL. */
static inline json_t *cli_run_json(const char *tmpdir, const char *args, int status, char *err_out,
                                   size_t err_size)
{
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmpdir, args);
    CHECK_MSG(r->status == status, "autorot %s: exit %d, stderr: %s", args, r->status, r->err);
    if (err_out) snprintf(err_out, err_size, "%s", r->err);
    json_error_t je;
    json_t *j = json_loads(r->out, 0, &je);
    CHECK_MSG(j != NULL, "autorot %s: stdout is not JSON (%s): %.200s", args, je.text, r->out);
    free(r);
    return j;
}

#endif
