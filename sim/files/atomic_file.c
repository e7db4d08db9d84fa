/* atomic_file.c: temporary file beside the target, fsync, rename (POSIX), through a stdio
 * stream of our own (glibc's fopencookie) so that the errno of a failed write is kept: stdio
 * only keeps a sticky error flag, and the errno of the write that failed inside fprintf is
 * overwritten long before the commit (it used to report every failure as EIO). */
#define _GNU_SOURCE /* fopencookie */

#include "sim/files/atomic_file.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

enum { CREATE_ATTEMPTS = 100 };

/* The stream's file descriptor and the first error of its writes and close. */
struct atomic_file_io {
    int fd;
    int write_errno; /* 0 until a write fails */
    int close_errno;
};

static ssize_t io_write(void *cookie, const char *buf, size_t n)
{
    struct atomic_file_io *io = cookie;
    size_t done = 0;
    while (done < n) {
        const ssize_t w = write(io->fd, buf + done, n - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            if (!io->write_errno) io->write_errno = w < 0 ? errno : EIO;
            return done ? (ssize_t)done : -1;
        }
        done += (size_t)w;
    }
    return (ssize_t)n;
}

/* Writers that patch a header after the data (the WAV writer's sizes) seek back. */
static int io_seek(void *cookie, off64_t *offset, int whence)
{
    struct atomic_file_io *io = cookie;
    const off_t at = lseek(io->fd, (off_t)*offset, whence);
    if (at < 0) return -1;
    *offset = (off64_t)at;
    return 0;
}

static int io_close(void *cookie)
{
    struct atomic_file_io *io = cookie;
    if (io->fd >= 0 && close(io->fd) != 0) io->close_errno = errno;
    io->fd = -1;
    return io->close_errno ? -1 : 0;
}

static int fail(atomic_file *f, const char *step, int errnum)
{
    if (!f->error) {
        f->error = errnum ? errnum : EIO;
        f->step = step;
    }
    return -1;
}

/* Closes and unlinks the temporary, keeping the first error. */
static void discard(atomic_file *f)
{
    if (f->fp) {
        fclose(f->fp);
        f->fp = NULL;
    }
    free(f->io);
    f->io = NULL;
    if (f->tmp_path[0]) {
        unlink(f->tmp_path);
        f->tmp_path[0] = '\0';
    }
}

/* Whether name is ".BASE.PID-XXXXXXXX.tmp" (a temporary for base); its pid if so. */
static bool temp_of(const char *name, const char *base, size_t base_len, bool prefix, long *pid)
{
    if (name[0] != '.' || strncmp(name + 1, base, base_len) != 0) return false;
    const char *p = name + 1 + base_len;
    if (prefix) { /* any target name starting with base: skip to the ".PID-" part */
        const char *tail = strrchr(p, '.'); /* ".tmp" */
        if (!tail || strcmp(tail, ".tmp") != 0) return false;
        const char *dot = tail;
        while (dot > p && dot[-1] != '.') dot--;
        if (dot == p) return false;
        p = dot - 1;
    }
    if (*p != '.') return false;
    p++;
    char *end;
    errno = 0;
    const long v = strtol(p, &end, 10);
    if (end == p || errno || v <= 0 || *end != '-') return false;
    p = end + 1;
    for (int i = 0; i < 8; i++, p++)
        if (!((*p >= '0' && *p <= '9') || (*p >= 'a' && *p <= 'f'))) return false;
    if (strcmp(p, ".tmp") != 0) return false;
    *pid = v;
    return true;
}

int atomic_file_remove_stale(const char *dir, const char *name, bool prefix)
{
    DIR *d = opendir(dir[0] ? dir : ".");
    if (!d) return 0;
    const size_t nl = strlen(name);
    const long self = (long)getpid();
    int removed = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        long pid;
        if (!temp_of(e->d_name, name, nl, prefix, &pid) || pid == self) continue;
        /* Only a process that is gone: a live one (or one we may not signal) keeps its file. */
        if (kill((pid_t)pid, 0) == 0 || errno != ESRCH) continue;
        char path[2 * ATOMIC_FILE_PATH_MAX];
        snprintf(path, sizeof path, "%s%s%s", dir, dir[0] ? "/" : "", e->d_name);
        if (unlink(path) == 0) removed++;
    }
    closedir(d);
    return removed;
}

int atomic_file_open(atomic_file *f, const char *path)
{
    memset(f, 0, sizeof *f);
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof f->path) return fail(f, "name", ENAMETOOLONG);
    memcpy(f->path, path, n + 1);
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path + 1) : 0;
    const char *base = path + dir_len;
    if (base[0] == '\0') return fail(f, "name", EISDIR);

    /* The temporaries a killed run left beside this target. */
    char dir[ATOMIC_FILE_PATH_MAX];
    snprintf(dir, sizeof dir, "%.*s", dir_len > 1 ? dir_len - 1 : dir_len, path);
    atomic_file_remove_stale(dir, base, false);

    f->io = malloc(sizeof *f->io);
    if (!f->io) return fail(f, "create", ENOMEM);
    /* A name unique to this process and attempt; O_EXCL settles any collision. */
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    uint64_t seed = (uint64_t)ts.tv_nsec ^ ((uint64_t)(uintptr_t)f << 16);
    for (int attempt = 0; attempt < CREATE_ATTEMPTS; attempt++) {
        uint64_t tag = (seed + (uint64_t)attempt * UINT64_C(0x9e3779b97f4a7c15)) & 0xffffffffu;
        int k = snprintf(f->tmp_path, sizeof f->tmp_path, "%.*s.%s.%ld-%08lx.tmp", dir_len, path,
                         base, (long)getpid(), (unsigned long)tag);
        if (k < 0 || (size_t)k >= sizeof f->tmp_path) {
            f->tmp_path[0] = '\0';
            discard(f);
            return fail(f, "name", ENAMETOOLONG);
        }
        int fd = open(f->tmp_path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0) {
            int e = errno;
            f->tmp_path[0] = '\0';
            if (e == EEXIST) continue;
            discard(f);
            return fail(f, "create", e);
        }
        *f->io = (struct atomic_file_io){.fd = fd};
        const cookie_io_functions_t fns = {.write = io_write, .seek = io_seek, .close = io_close};
        f->fp = fopencookie(f->io, "wb", fns);
        if (!f->fp) {
            int e = errno;
            close(fd);
            discard(f);
            return fail(f, "create", e);
        }
        return 0;
    }
    discard(f);
    return fail(f, "create", EEXIST);
}

int atomic_file_write(atomic_file *f, const void *data, size_t n)
{
    if (!f->fp) return fail(f, "write", EBADF);
    if (n && fwrite(data, 1, n, f->fp) != n)
        return fail(f, "write", f->io && f->io->write_errno ? f->io->write_errno : errno);
    return 0;
}

int atomic_file_commit(atomic_file *f)
{
    if (!f->fp) {
        discard(f);
        return fail(f, "commit", EBADF);
    }
    if (f->error) {
        discard(f);
        return -1;
    }
    /* The write that failed, whenever it did (through f->fp, fprintf, libpng): its errno. */
    const int had_error = ferror(f->fp);
    const int flushed = fflush(f->fp);
    const int flush_errno = errno;
    if (had_error || flushed != 0 || f->io->write_errno) {
        fail(f, "write", f->io->write_errno ? f->io->write_errno : flush_errno);
        discard(f);
        return -1;
    }
    if (fsync(f->io->fd) != 0) {
        fail(f, "fsync", errno);
        discard(f);
        return -1;
    }
    int rc = fclose(f->fp);
    f->fp = NULL;
    const int close_errno = f->io->close_errno ? f->io->close_errno : errno;
    if (rc != 0) {
        fail(f, "close", close_errno);
        discard(f);
        return -1;
    }
    free(f->io);
    f->io = NULL;
    if (rename(f->tmp_path, f->path) != 0) {
        fail(f, "rename", errno);
        discard(f);
        return -1;
    }
    f->tmp_path[0] = '\0';
    /* Make the rename itself durable. Some file systems refuse fsync on a directory; the data
     * is already safe, so that is not an error. */
    const char *slash = strrchr(f->path, '/');
    char dir[ATOMIC_FILE_PATH_MAX];
    if (slash)
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - f->path + 1), f->path);
    else
        snprintf(dir, sizeof dir, ".");
    int dfd = open(dir, O_RDONLY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)fsync(dfd);
        close(dfd);
    }
    return 0;
}

void atomic_file_abort(atomic_file *f)
{
    discard(f);
}

const char *atomic_file_message(const atomic_file *f, char *buf, size_t size)
{
    if (!buf || size == 0) return buf;
    char reason[128] = "";
    const char *r = f->error ? strerror_r(f->error, reason, sizeof reason) : NULL; /* GNU's */
    if (!r || !r[0]) {
        snprintf(reason, sizeof reason, "error %d", f->error);
        r = reason;
    }
    snprintf(buf, size, "cannot write '%s': %s (%s)", f->path, r, f->step ? f->step : "?");
    return buf;
}

int atomic_file_write_all(const char *path, const void *data, size_t n, atomic_file *f)
{
    if (atomic_file_open(f, path)) return -1;
    if (atomic_file_write(f, data, n)) {
        atomic_file_abort(f);
        return -1;
    }
    return atomic_file_commit(f);
}
