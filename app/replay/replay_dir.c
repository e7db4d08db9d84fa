/* replay_dir.c: see replay_dir.h. */
#define _DEFAULT_SOURCE /* flock, d_type */
#include "app/replay/replay_dir.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/file.h>
#include <time.h>
#include <unistd.h>

#include "app/run/run_io.h"
#include "sim/files/atomic_file.h"
#include "sim/files/atomic_file.h"

void replay_dir_init(replay_dir *d)
{
    memset(d, 0, sizeof *d);
    d->fd = -1;
}

static void path_in(const replay_dir *d, const char *name, char *out, size_t size)
{
    const int n = snprintf(out, size, "%s/%s", d->dir, name);
    if (n < 0 || (size_t)n >= size) out[0] = '\0'; /* too long: names nothing */
}

/* Whether name is frame_NNNNN.png. */
static bool is_frame_file(const char *name)
{
    if (strncmp(name, "frame_", 6) != 0) return false;
    const char *p = name + 6;
    int digits = 0;
    while (*p >= '0' && *p <= '9') p++, digits++;
    return digits >= 5 && strcmp(p, ".png") == 0;
}

/* Removes what an earlier replay left: the summary first (it would describe frames that are
 * about to go), the telemetry, the frames, and the temporaries of its files (atomic_file's, of
 * processes that are gone). */
static int clear(replay_dir *d, char *msg, size_t msg_size)
{
    static const char *const files[] = {"summary.json", "telemetry.csv", NULL};
    char p[1200];
    for (int i = 0; files[i]; i++) {
        path_in(d, files[i], p, sizeof p);
        if (unlink(p) != 0 && errno != ENOENT) {
            snprintf(msg, msg_size, "cannot remove the earlier replay's '%s': %s", p,
                     strerror(errno));
            return -1;
        }
    }
    DIR *dp = opendir(d->dir);
    if (!dp) {
        snprintf(msg, msg_size, "cannot read the frames directory '%s': %s", d->dir,
                 strerror(errno));
        return -1;
    }
    struct dirent *e;
    int rc = 0;
    while ((e = readdir(dp)) != NULL) {
        if (!is_frame_file(e->d_name)) continue;
        path_in(d, e->d_name, p, sizeof p);
        if (unlink(p) != 0 && errno != ENOENT && rc == 0) {
            snprintf(msg, msg_size, "cannot remove the earlier replay's '%s': %s", p,
                     strerror(errno));
            rc = -1;
        }
    }
    closedir(dp);
    if (rc) return rc;
    atomic_file_remove_stale(d->dir, "frame_", true);
    atomic_file_remove_stale(d->dir, "summary.json", false);
    atomic_file_remove_stale(d->dir, "telemetry.csv", false);
    atomic_file_remove_stale(d->dir, REPLAY_DIR_MARKER, false);
    return 0;
}

/* The holder's marker, first line, for the message (empty if none). */
static void holder(const replay_dir *d, char *out, size_t size)
{
    char p[1200];
    path_in(d, REPLAY_DIR_MARKER, p, sizeof p);
    out[0] = '\0';
    FILE *f = fopen(p, "r");
    if (!f) return;
    if (fgets(out, (int)size, f)) out[strcspn(out, "\n")] = '\0';
    fclose(f);
}

int replay_dir_take(replay_dir *d, const char *dir, const char *what, char *msg, size_t msg_size)
{
    replay_dir_init(d);
    if (snprintf(d->dir, sizeof d->dir, "%s", dir) >= (int)sizeof d->dir) {
        snprintf(msg, msg_size, "the frames directory's name is too long");
        return -1;
    }
    if (app_mkdirs(dir)) {
        snprintf(msg, msg_size, "cannot create the frames directory '%s': %s", dir,
                 strerror(errno));
        return -1;
    }
    const int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        snprintf(msg, msg_size, "cannot open the frames directory '%s': %s", dir, strerror(errno));
        return -1;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int e = errno;
        close(fd);
        if (e != EWOULDBLOCK) {
            snprintf(msg, msg_size, "cannot lock the frames directory '%s': %s", dir, strerror(e));
            return -1;
        }
        char who[512];
        holder(d, who, sizeof who);
        snprintf(msg, msg_size,
                 "the frames directory '%s' is in use by another replay (%s): two replays into "
                 "one directory would mix their frames; wait for it or choose another --frames",
                 dir, who[0] ? who : "its marker is not written yet");
        return 1;
    }
    d->fd = fd;
    if (clear(d, msg, msg_size)) {
        replay_dir_release(d);
        return -1;
    }
    /* The marker: which run these frames belong to, until its summary is written. */
    char p[1200], text[1024];
    path_in(d, REPLAY_DIR_MARKER, p, sizeof p);
    const time_t now = time(NULL);
    struct tm tm;
    char when[32] = "?";
    if (gmtime_r(&now, &tm)) strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
    const int n = snprintf(text, sizeof text,
                           "autorot replay pid %ld, started %s: %s\n"
                           "This directory holds the frames of that replay, which has not "
                           "finished: it is running, or was killed or failed. summary.json is "
                           "written, and this file removed, only when it finishes; the next "
                           "replay into this directory clears its frames.\n",
                           (long)getpid(), when, what);
    atomic_file f;
    if (atomic_file_write_all(p, text, n > 0 ? (size_t)n : 0, &f)) {
        atomic_file_message(&f, msg, msg_size);
        replay_dir_release(d);
        return -1;
    }
    return 0;
}

int replay_dir_finish(replay_dir *d, char *msg, size_t msg_size)
{
    char p[1200];
    path_in(d, REPLAY_DIR_MARKER, p, sizeof p);
    if (unlink(p) != 0 && errno != ENOENT) {
        snprintf(msg, msg_size, "cannot remove '%s': %s", p, strerror(errno));
        return -1;
    }
    if (d->fd >= 0) (void)fsync(d->fd);
    return 0;
}

void replay_dir_release(replay_dir *d)
{
    if (d->fd >= 0) close(d->fd); /* closing releases the flock */
    d->fd = -1;
}
