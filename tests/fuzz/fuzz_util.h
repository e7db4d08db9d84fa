/* fuzz_util.h: what the fuzz targets share: a private temporary directory (made once, in the
 * target's LLVMFuzzerInitialize), the input written to a file in it for the parsers that read
 * paths, and the source tree's files (AUTOROT_SOURCE_DIR, defined by tests/fuzz/CMakeLists.txt).
 * A target aborts on a broken invariant, which libFuzzer reports as a finding like a crash.
 * State lives in the one fuzz_env a target keeps (libFuzzer calls the target from one thread). */
#ifndef AUTOROT_FUZZ_UTIL_H
#define AUTOROT_FUZZ_UTIL_H

#define _POSIX_C_SOURCE 200809L

#include <fcntl.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

typedef struct fuzz_env {
    char dir[256];   /* the private directory */
    char input[320]; /* dir/input.<ext>, rewritten for every input */
} fuzz_env;

/* Aborts with a message: the fuzzer keeps the input as a finding. */
#define FUZZ_ASSERT(cond, ...)                                                                     \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "fuzz invariant failed: %s: ", #cond);                                 \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
            abort();                                                                               \
        }                                                                                          \
    } while (0)

static inline void fuzz_die(const char *what, const char *path)
{
    fprintf(stderr, "fuzz setup: %s %s\n", what, path ? path : "");
    abort();
}

/* Makes the private directory (and dir/helicopters), names the input file, and points stdin at
 * /dev/null so that no path the fuzzer invents (/dev/stdin, /proc/self/fd/0) can wait on it. */
static inline void fuzz_env_init(fuzz_env *e, const char *ext)
{
    snprintf(e->dir, sizeof e->dir, "/tmp/autorot-fuzz-XXXXXX");
    if (!mkdtemp(e->dir)) fuzz_die("mkdtemp", e->dir);
    char sub[300];
    snprintf(sub, sizeof sub, "%s/helicopters", e->dir);
    if (mkdir(sub, 0777) != 0) fuzz_die("mkdir", sub);
    snprintf(e->input, sizeof e->input, "%s/input.%s", e->dir, ext);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) {
        dup2(null_fd, 0);
        close(null_fd);
    }
}

/* Writes n bytes to path (whole, or aborts). */
static inline void fuzz_write(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f) fuzz_die("cannot write", path);
    if (n && fwrite(data, 1, n, f) != n) fuzz_die("short write", path);
    if (fclose(f) != 0) fuzz_die("close", path);
}

/* Copies AUTOROT_SOURCE_DIR/rel to to. */
static inline void fuzz_copy_source(const char *rel, const char *to)
{
    char from[1024];
    snprintf(from, sizeof from, "%s/%s", AUTOROT_SOURCE_DIR, rel);
    FILE *f = fopen(from, "rb");
    if (!f) fuzz_die("cannot read", from);
    char *buf = malloc(1 << 20);
    if (!buf) fuzz_die("out of memory", NULL);
    const size_t n = fread(buf, 1, 1 << 20, f);
    fclose(f);
    fuzz_write(to, buf, n);
    free(buf);
}

/* data as a NUL-terminated string (the readers give their parsers one); free it. */
static inline char *fuzz_text(const uint8_t *data, size_t size)
{
    char *t = malloc(size + 1);
    if (!t) fuzz_die("out of memory", NULL);
    if (size) memcpy(t, data, size);
    t[size] = '\0';
    return t;
}

/* A refusal must name the file it refused (path) and say why. */
#define FUZZ_REFUSED(e, path)                                                                      \
    FUZZ_ASSERT(strcmp((e)->file, (path)) == 0 && (e)->message[0], "file '%s', message '%s'",      \
                (e)->file, (e)->message)

/* LLVMFuzzerInitialize for a target whose parser reads a path: the private directory, the
 * input named input.EXT in it, then setup() (NULL: nothing more). */
#define FUZZ_PATH_TARGET(env, ext, setup)                                                          \
    int LLVMFuzzerInitialize(int *argc, char ***argv)                                              \
    {                                                                                              \
        (void)argc;                                                                                \
        (void)argv;                                                                                \
        fuzz_env_init(&(env), (ext));                                                              \
        void (*setup_fn)(void) = (setup);                                                          \
        if (setup_fn) setup_fn();                                                                  \
        return 0;                                                                                  \
    }

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#endif
