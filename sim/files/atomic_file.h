/* atomic_file.h: write a file so that readers see the old contents or the new, never a part.
 *
 * Every writer in autorot (telemetry, recordings, JSON results, PNG frames) goes through this:
 * atomic_file_open creates a unique temporary file beside the target (same directory, so the
 * rename stays on one file system), the caller writes through f->fp (fwrite, fprintf, libpng's
 * png_init_io) or atomic_file_write, and atomic_file_commit flushes, fsyncs and renames it into
 * place; atomic_file_abort removes it instead. The atomic_file is owned by the caller, one per
 * file being written; between open and commit/abort it holds the stream's small state on the
 * heap (commit and abort free it). Errors are returned (-1) with the errno of the step that
 * failed (the write's own: ENOSPC, EFBIG, ..., even when it failed inside an earlier fprintf)
 * and the step kept in the struct for atomic_file_message; nothing prints.
 *
 * Temporaries a killed run left behind (.NAME.PID-XXXXXXXX.tmp of a process that no longer
 * exists) are removed when NAME is next opened; those of live processes are never touched.
 * The program should ignore SIGXFSZ (app/main.c does), so that a write beyond the file-size
 * limit fails with EFBIG and is reported instead of killing the process.
 */
#ifndef AUTOROT_ATOMIC_FILE_H
#define AUTOROT_ATOMIC_FILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#define ATOMIC_FILE_PATH_MAX 1024

typedef struct atomic_file {
    FILE *fp;                            /* open for writing between open and commit/abort */
    char path[ATOMIC_FILE_PATH_MAX];     /* the target */
    char tmp_path[ATOMIC_FILE_PATH_MAX]; /* the temporary beside it: DIR/.NAME.PID-N.tmp */
    int error;                           /* errno of the first failure, 0 if none */
    const char *step;                    /* what failed: "create", "write", "fsync", ... */
    struct atomic_file_io *io;           /* the stream's descriptor and write errors */
} atomic_file;

/* Creates the temporary file for path (mode 0666 less the umask, like fopen). f is overwritten,
 * so it must not hold an open file. Returns 0, or -1 with f->error set and nothing on disk. */
int atomic_file_open(atomic_file *f, const char *path);

/* Writes n bytes. Returns 0 or -1 (the error is kept; commit will fail too). */
int atomic_file_write(atomic_file *f, const void *data, size_t n);

/* Flushes, fsyncs, closes and renames the temporary onto the target, then fsyncs the directory.
 * Returns 0, or -1 with the temporary removed and the target untouched. Any earlier write error
 * (also through f->fp) makes it fail. */
int atomic_file_commit(atomic_file *f);

/* Closes and removes the temporary; the target is untouched. Safe after a failed open or a
 * commit (then it does nothing). */
void atomic_file_abort(atomic_file *f);

/* Writes "cannot write 'PATH': REASON (STEP)" into buf. Returns buf. */
const char *atomic_file_message(const atomic_file *f, char *buf, size_t size);

/* Removes DIR/.NAME.PID-XXXXXXXX.tmp (with prefix: the temporaries of every target whose name
 * starts with name) of processes that no longer exist. dir "" is the working directory.
 * Returns how many it removed. atomic_file_open does it for its target. */
int atomic_file_remove_stale(const char *dir, const char *name, bool prefix);

/* The whole job for data already in memory: open, write, commit. */
int atomic_file_write_all(const char *path, const void *data, size_t n, atomic_file *f);

#endif
