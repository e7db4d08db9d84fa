/* hv_cache.c: the H-V diagram's cache (see hv_cache.h). */
#define _GNU_SOURCE /* pipe2, O_CLOEXEC, F_DUPFD_CLOEXEC, close_range */
#include "app/view/hv_cache.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <jansson.h>

#include "app/run/run_io.h"
#include "app/view/hv_inset.h"
#include "sim/base/clock.h"
#include "sim/base/version.h"
#include "sim/files/atomic_file.h"
#include "sim/files/hash.h"
#include "sim/files/scenario.h"
#include "sim/model/units.h"

void hv_cache_def_default(hv_cache_def *d)
{
    memset(d, 0, sizeof *d);
    d->aero = MODEL_AERO_MODIFIED;
    d->intervals = 30;
    d->method = OCP_HERMITE_SIMPSON;
    d->points = 12;
    d->processes = 2;
}

void hv_cache_entry_free(hv_cache_entry *e)
{
    free(e->boundary);
    e->boundary = NULL;
    e->n = 0;
}

int hv_cache_dir(const hv_cache_def *d, char *out, size_t size)
{
    if (d->dir) return snprintf(out, size, "%s", d->dir) < (int)size ? 0 : -1;
    const char *xdg = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
    if (xdg && xdg[0] == '/') return snprintf(out, size, "%s/autorot", xdg) < (int)size ? 0 : -1;
    if (home && home[0]) return snprintf(out, size, "%s/.cache/autorot", home) < (int)size ? 0 : -1;
    return -1;
}

/* The whole file in a new buffer (free it), or NULL with errno. */
static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 65536, n = 0;
    char *b = malloc(cap);
    while (b) {
        n += fread(b + n, 1, cap - n, f);
        if (n < cap) break;
        char *g = realloc(b, cap *= 2);
        if (!g) free(b);
        b = g;
    }
    if (b && ferror(f)) {
        free(b);
        b = NULL;
        errno = EIO;
    }
    fclose(f);
    *len = n;
    return b;
}

/* What the diagram depends on, from the scenario and its helicopter file's bytes. */
static json_t *cache_inputs(const hv_cache_def *d, char *msg, size_t msg_size)
{
    scenario *sc = malloc(sizeof *sc);
    if (!sc) {
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    file_error ferr;
    if (scenario_load(d->scenario_path, sc, &ferr)) {
        char buf[1600];
        snprintf(msg, msg_size, "%s", file_error_format(&ferr, buf, sizeof buf));
        free(sc);
        return NULL;
    }
    size_t len = 0;
    char *bytes = read_all(sc->heli_path, &len);
    if (!bytes) {
        snprintf(msg, msg_size, "cannot read the helicopter file %s: %s", sc->heli_path,
                 strerror(errno));
        free(sc);
        return NULL;
    }
    char hex[17];
    snprintf(hex, sizeof hex, "%016" PRIx64, hash_fnv1a(HASH_FNV1A_INIT, bytes, len));
    free(bytes);
    const heli_params *h = &sc->heli;
    json_t *o = json_object();
    json_object_set_new(o, "helicopter_file_fnv1a", json_string(hex));
    json_object_set_new(o, "gross_weight_kg", json_real(sc->gross_weight_kg));
    json_object_set_new(o, "density_altitude_m", json_real(sc->density_altitude_m));
    json_object_set_new(o, "touchdown_u_max_mps", json_real(h->touchdown_u_max_mps));
    json_object_set_new(o, "touchdown_w_max_mps", json_real(h->touchdown_w_max_mps));
    json_object_set_new(o, "touchdown_pitch_min_rad", json_real(h->touchdown_pitch_min_rad));
    json_object_set_new(o, "touchdown_pitch_max_rad", json_real(h->touchdown_pitch_max_rad));
    json_object_set_new(o, "touchdown_rotor_min_ratio", json_real(h->touchdown_rotor_min_ratio));
    json_object_set_new(o, "aero", json_string(model_aero_name(d->aero)));
    json_object_set_new(o, "model", json_string(model_dyn_name(MODEL_DYN_RIGID)));
    json_object_set_new(o, "flight_path_deg", json_real(0.0));
    json_object_set_new(o, "intervals", json_integer(d->intervals));
    json_object_set_new(o, "method", json_string(ocp_method_name(d->method)));
    json_object_set_new(o, "points", json_integer(d->points));
    json_object_set_new(o, "wheel_clearance", json_false());
    json_object_set_new(o, "rate_limits", json_false());
    json_object_set_new(o, "autorot_version", json_string(autorot_version()));
    free(sc);
    return o;
}

/* FNV-1a of the object's canonical text (sorted keys, compact, reals to 17 digits: what jansson
 * reads back it writes the same). */
static uint64_t json_hash(const json_t *o)
{
    char *s = json_dumps(o, JSON_SORT_KEYS | JSON_COMPACT);
    const uint64_t h = s ? hash_fnv1a(HASH_FNV1A_INIT, s, strlen(s)) : 0;
    free(s);
    return h;
}

static int key_and_path(const json_t *inputs, const hv_cache_def *d, char key[17], char *path,
                        size_t path_size, char *msg, size_t msg_size)
{
    snprintf(key, 17, "%016" PRIx64, json_hash(inputs));
    char dir[HV_CACHE_PATH_MAX];
    if (hv_cache_dir(d, dir, sizeof dir)) {
        snprintf(msg, msg_size, "no cache directory: neither XDG_CACHE_HOME nor HOME is set");
        return -1;
    }
    if (snprintf(path, path_size, "%s/hv-%s.json", dir, key) >= (int)path_size) {
        snprintf(msg, msg_size, "the cache directory's name is too long");
        return -1;
    }
    return 0;
}

int hv_cache_key(const hv_cache_def *d, char key[17], char *path, size_t path_size, char *msg,
                 size_t msg_size)
{
    json_t *in = cache_inputs(d, msg, msg_size);
    if (!in) return -1;
    const int rc = key_and_path(in, d, key, path, path_size, msg, msg_size);
    json_decref(in);
    return rc;
}

static double num_at(const json_t *o, const char *obj, const char *key)
{
    const json_t *v = json_object_get(json_object_get(o, obj), key);
    return json_is_number(v) ? json_number_value(v) : -1.0;
}

/* Checks the entry at path against inputs and key, whole; fills out. Returns 0, or -1 with
 * msg saying why it is not used. */
static int entry_read(const char *path, const json_t *inputs, const char *key, hv_cache_entry *out,
                      char *msg, size_t msg_size)
{
    json_error_t je;
    json_t *j = json_load_file(path, JSON_REJECT_DUPLICATES, &je);
    if (!j || !json_is_object(j)) {
        snprintf(msg, msg_size, "the cached H-V diagram %s is not whole JSON (line %d: %s)", path,
                 je.line, j ? "not an object" : je.text);
        json_decref(j);
        return -1;
    }
    json_t *c = json_object_get(j, "cache");
    const char *fmt = json_string_value(json_object_get(c, "format"));
    const char *k = json_string_value(json_object_get(c, "key"));
    const char *h = json_string_value(json_object_get(c, "body_fnv1a"));
    const json_t *ver = json_object_get(c, "format_version");
    int bad = 0;
    const char *why = "";
    if (!fmt || strcmp(fmt, HV_CACHE_FORMAT) || !json_is_integer(ver) ||
        json_integer_value(ver) != HV_CACHE_VERSION)
        bad = 1, why = "it is not this version's cache entry";
    else if (!k || strcmp(k, key) || !json_equal(json_object_get(c, "inputs"), (json_t *)inputs))
        bad = 1, why = "it was made for other inputs (stale)";
    if (!bad) {
        json_incref(c);
        json_object_del(j, "cache");
        char hex[17];
        snprintf(hex, sizeof hex, "%016" PRIx64, json_hash(j));
        json_object_set_new(j, "cache", c);
        if (!h || strcmp(h, hex)) bad = 1, why = "its contents do not match their hash (corrupt)";
    }
    if (!bad && !json_is_true(json_object_get(j, "ok")))
        bad = 1, why = "it holds no complete diagram";
    if (bad) {
        snprintf(msg, msg_size, "the cached H-V diagram %s is not used: %s", path, why);
        json_decref(j);
        return -1;
    }
    memset(out, 0, sizeof *out);
    out->low_hover_m = num_at(j, "low_hover", "height_ft") * UNITS_M_PER_FT;
    out->high_hover_m = num_at(j, "high_hover", "height_ft") * UNITS_M_PER_FT;
    out->knee_height_m = num_at(j, "knee", "height_ft") * UNITS_M_PER_FT;
    out->knee_speed_mps = num_at(j, "knee", "speed_kt") * UNITS_MPS_PER_KT;
    json_decref(j);
    file_error ferr;
    if (hv_inset_load(path, &out->boundary, &out->n, &ferr)) {
        char buf[1600];
        snprintf(msg, msg_size, "the cached H-V diagram is not used: %s",
                 file_error_format(&ferr, buf, sizeof buf));
        return -1;
    }
    snprintf(out->path, sizeof out->path, "%s", path);
    snprintf(out->key, sizeof out->key, "%s", key);
    return 0;
}

hv_cache_status hv_cache_lookup(const hv_cache_def *d, hv_cache_entry *out, char *msg,
                                size_t msg_size)
{
    memset(out, 0, sizeof *out);
    msg[0] = '\0';
    json_t *in = cache_inputs(d, msg, msg_size);
    if (!in) return HV_CACHE_FAILED;
    char key[17], path[HV_CACHE_PATH_MAX];
    hv_cache_status st = HV_CACHE_FAILED;
    struct stat sb;
    if (key_and_path(in, d, key, path, sizeof path, msg, msg_size) == 0) {
        if (stat(path, &sb) != 0)
            st = HV_CACHE_MISS;
        else
            st = entry_read(path, in, key, out, msg, msg_size) ? HV_CACHE_MISS : HV_CACHE_HIT;
    }
    json_decref(in);
    return st;
}

/* ---- The child process ----------------------------------------------------------------------- */

/* A descriptor at 10 or above (so that the child's dup2 onto 0 to 3 never meets one), close on
 * exec. */
static int high_fd(int fd)
{
    if (fd < 0) return -1;
    const int h = fcntl(fd, F_DUPFD_CLOEXEC, 10);
    close(fd);
    return h;
}

typedef struct child_io {
    char line[256]; /* the progress line being read */
    size_t n;
    char err[1024]; /* the end of the child's stderr */
    size_t en;
} child_io;

static void on_progress(child_io *io, const char *buf, size_t n, hv_cache_progress_fn progress,
                        void *ctx)
{
    for (size_t i = 0; i < n; i++) {
        if (buf[i] != '\n') {
            if (io->n + 1 < sizeof io->line) io->line[io->n++] = buf[i];
            continue;
        }
        io->line[io->n] = '\0';
        io->n = 0;
        int done, total;
        char stage[200];
        if (progress && sscanf(io->line, "%d %d %199[^\n]", &done, &total, stage) == 3)
            progress(ctx, stage, done, total);
    }
}

static void on_stderr(child_io *io, const char *buf, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (io->en + 1 >= sizeof io->err) { /* keep the last half */
            memmove(io->err, io->err + sizeof io->err / 2, io->en - sizeof io->err / 2);
            io->en -= sizeof io->err / 2;
        }
        io->err[io->en++] = buf[i];
    }
    io->err[io->en] = '\0';
}

/* The child's last line of stderr that says something. */
static const char *last_words(child_io *io)
{
    while (io->en > 0 && (io->err[io->en - 1] == '\n' || io->err[io->en - 1] == ' '))
        io->err[--io->en] = '\0';
    const char *nl = strrchr(io->err, '\n');
    return nl ? nl + 1 : io->err;
}

/* Runs argv (exe first) with the progress pipe on descriptor 3, until it ends or *cancel.
 * Returns its exit status, -2 cancelled, -1 could not run (msg). */
static int run_child(char *const *argv, int nice_inc, hv_cache_progress_fn progress, void *ctx,
                     const atomic_int *cancel, child_io *io, char *msg, size_t msg_size)
{
    int pp[2], pe[2];
    if (pipe2(pp, O_CLOEXEC)) {
        snprintf(msg, msg_size, "cannot make a pipe: %s", strerror(errno));
        return -1;
    }
    if (pipe2(pe, O_CLOEXEC)) {
        snprintf(msg, msg_size, "cannot make a pipe: %s", strerror(errno));
        close(pp[0]);
        close(pp[1]);
        return -1;
    }
    for (int i = 0; i < 2; i++) pp[i] = high_fd(pp[i]), pe[i] = high_fd(pe[i]);
    const int devnull = high_fd(open("/dev/null", O_RDWR | O_CLOEXEC));
    const pid_t parent = getpid();
    sigset_t none;
    sigemptyset(&none);
    pid_t pid = (pp[0] < 0 || pp[1] < 0 || pe[0] < 0 || pe[1] < 0 || devnull < 0) ? -1 : fork();
    if (pid == 0) {
        /* The child: only async-signal-safe calls until exec (the parent may have threads). */
        setpgid(0, 0);
        prctl(PR_SET_PDEATHSIG, SIGTERM); /* the thread that started it gone: stop */
        if (getppid() != parent) _exit(126);
        if (dup2(devnull, 0) < 0 || dup2(devnull, 1) < 0 || dup2(pe[1], 2) < 0 ||
            dup2(pp[1], 3) < 0)
            _exit(126);
        /* Nothing else of the parent's (a window's X connection, other threads' pipes, which
         * the child would hold open), and signals as a fresh process has them, whatever the
         * forking thread blocked or ignored (the cancel is a SIGTERM). */
        if (close_range(4, ~0U, 0) != 0)
            for (int fd = 4; fd < 1024; fd++) close(fd);
        sigprocmask(SIG_SETMASK, &none, NULL);
        signal(SIGTERM, SIG_DFL);
        signal(SIGPIPE, SIG_DFL);
        if (nice_inc > 0) setpriority(PRIO_PROCESS, 0, nice_inc);
        execv(argv[0], argv);
        static const char no_exec[] = "autorot: cannot run the autorot executable\n";
        if (write(2, no_exec, sizeof no_exec - 1) < 0) _exit(127);
        _exit(127);
    }
    const int fork_errno = errno;
    if (pp[1] >= 0) close(pp[1]);
    if (pe[1] >= 0) close(pe[1]);
    if (devnull >= 0) close(devnull);
    if (pid < 0) {
        snprintf(msg, msg_size, "cannot start the computation: %s", strerror(fork_errno));
        if (pp[0] >= 0) close(pp[0]);
        if (pe[0] >= 0) close(pe[0]);
        return -1;
    }
    setpgid(pid, pid); /* also here, so that a cancel before the child's own call finds it */
    struct pollfd fds[2] = {{.fd = pp[0], .events = POLLIN}, {.fd = pe[0], .events = POLLIN}};
    int open_fds = 2;
    bool cancelled = false;
    while (open_fds > 0) {
        if (cancel && atomic_load(cancel)) {
            cancelled = true;
            kill(-pid, SIGTERM);
            break;
        }
        const int r = poll(fds, 2, 100);
        if (r < 0 && errno != EINTR) break;
        for (int i = 0; i < 2 && r > 0; i++) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            char buf[512];
            const ssize_t n = read(fds[i].fd, buf, sizeof buf);
            if (n > 0) {
                if (i == 0)
                    on_progress(io, buf, (size_t)n, progress, ctx);
                else
                    on_stderr(io, buf, (size_t)n);
            } else if (n == 0 || errno != EINTR) {
                close(fds[i].fd);
                fds[i].fd = -1;
                open_fds--;
            }
        }
    }
    for (int i = 0; i < 2; i++)
        if (fds[i].fd >= 0) close(fds[i].fd);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (cancelled) {
        kill(-pid, SIGTERM); /* the child's worker process, if it outlived it */
        return -2;
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    snprintf(msg, msg_size, "the computation was killed by signal %d",
             WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    return -1;
}

/* The child's output made an entry: the "cache" object added, written atomically. */
static int entry_write(const char *tmp, const char *path, const json_t *inputs, const char *key,
                       double wall_s, char *msg, size_t msg_size)
{
    json_error_t je;
    json_t *j = json_load_file(tmp, JSON_REJECT_DUPLICATES, &je);
    if (!j || !json_is_object(j) || !json_is_true(json_object_get(j, "ok"))) {
        snprintf(msg, msg_size, "the computation wrote no diagram (%s)",
                 j ? "it is not complete" : je.text);
        json_decref(j);
        return -1;
    }
    json_object_del(j, "cache");
    char hex[17];
    snprintf(hex, sizeof hex, "%016" PRIx64, json_hash(j));
    json_t *c = json_object();
    json_object_set_new(c, "format", json_string(HV_CACHE_FORMAT));
    json_object_set_new(c, "format_version", json_integer(HV_CACHE_VERSION));
    json_object_set_new(c, "key", json_string(key));
    json_object_set_new(c, "inputs", json_deep_copy(inputs));
    json_object_set_new(c, "body_fnv1a", json_string(hex));
    json_object_set_new(c, "compute_wall_s", json_real(wall_s));
    json_object_set_new(j, "cache", c);
    char *text = json_dumps(j, JSON_INDENT(1));
    json_decref(j);
    if (!text) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    atomic_file af;
    const int rc = atomic_file_write_all(path, text, strlen(text), &af);
    free(text);
    if (rc) atomic_file_message(&af, msg, msg_size);
    return rc ? -1 : 0;
}

/* The temporaries of computations whose process is gone (killed with the window, say):
 * .hv-KEY.PID.part files, and the atomic writers' own (sim/files/atomic_file.h). */
static void remove_stale(const char *dir)
{
    DIR *dd = opendir(dir);
    struct dirent *de;
    while (dd && (de = readdir(dd))) {
        long pid;
        char key[17];
        if (sscanf(de->d_name, ".hv-%16[0-9a-f].%ld.part", key, &pid) != 2 || pid <= 0 ||
            (kill((pid_t)pid, 0) == 0 || errno != ESRCH))
            continue;
        char path[HV_CACHE_PATH_MAX + 300];
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        unlink(path);
    }
    if (dd) closedir(dd);
    atomic_file_remove_stale(dir, "hv-", true);
    atomic_file_remove_stale(dir, ".hv-", true);
}

hv_cache_status hv_cache_compute(const hv_cache_def *d, hv_cache_progress_fn progress,
                                 void *progress_ctx, const atomic_int *cancel, hv_cache_entry *out,
                                 char *msg, size_t msg_size)
{
    memset(out, 0, sizeof *out);
    msg[0] = '\0';
    json_t *in = cache_inputs(d, msg, msg_size);
    if (!in) return HV_CACHE_FAILED;
    char key[17], path[HV_CACHE_PATH_MAX], dir[HV_CACHE_PATH_MAX], tmp[HV_CACHE_PATH_MAX + 64];
    hv_cache_status st = HV_CACHE_FAILED;
    child_io *io = calloc(1, sizeof *io);
    bool made_tmp = false;
    if (!io) {
        snprintf(msg, msg_size, "out of memory");
        goto done;
    }
    if (key_and_path(in, d, key, path, sizeof path, msg, msg_size) ||
        hv_cache_dir(d, dir, sizeof dir))
        goto done;
    if (app_mkdirs(dir)) {
        snprintf(msg, msg_size, "cannot make the cache directory %s: %s", dir, strerror(errno));
        goto done;
    }
    remove_stale(dir);
    /* This computation's own output, named by its process and made exclusively (a second
     * thread of this process computing the same entry at once fails here, and says so). */
    snprintf(tmp, sizeof tmp, "%s/.hv-%s.%ld.part", dir, key, (long)getpid());
    const int fd = open(tmp, O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666);
    if (fd < 0) {
        if (errno == EEXIST)
            snprintf(msg, msg_size, "this diagram is being computed already (%s)", tmp);
        else
            snprintf(msg, msg_size, "cannot write in the cache directory %s: %s", dir,
                     strerror(errno));
        goto done;
    }
    close(fd);
    made_tmp = true;
    char exe[HV_CACHE_PATH_MAX] = "";
    if (d->exe) {
        snprintf(exe, sizeof exe, "%s", d->exe);
    } else {
        const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
        exe[n > 0 ? n : 0] = '\0';
    }
    char intervals[16], points[16], procs[16];
    snprintf(intervals, sizeof intervals, "%d", d->intervals);
    snprintf(points, sizeof points, "%d", d->points);
    snprintf(procs, sizeof procs, "%d", d->processes);
    char *argv[] = {exe,
                    "hv",
                    "--scenario",
                    (char *)d->scenario_path,
                    "-o",
                    tmp,
                    "--aero",
                    (char *)model_aero_name(d->aero),
                    "--intervals",
                    intervals,
                    "--method",
                    (char *)ocp_method_name(d->method),
                    "--points",
                    points,
                    "--processes",
                    procs,
                    "--progress-fd",
                    "3",
                    NULL};
    const double t0 = clock_monotonic_s();
    const int rc = run_child(argv, d->nice, progress, progress_ctx, cancel, io, msg, msg_size);
    const double wall = clock_monotonic_s() - t0;
    if (rc == -2) {
        st = HV_CACHE_CANCELLED;
        snprintf(msg, msg_size, "the H-V diagram's computation was cancelled");
        goto done;
    }
    if (rc != 0) {
        if (rc > 0)
            snprintf(msg, msg_size, "the H-V diagram could not be computed (exit %d): %s", rc,
                     last_words(io));
        goto done;
    }
    /* The files it read must not have changed while it ran: the entry would be filed under the
     * wrong key. */
    char again[512];
    json_t *in2 = cache_inputs(d, again, sizeof again);
    const bool same = in2 && json_equal(in, in2);
    json_decref(in2);
    if (!same) {
        snprintf(msg, msg_size,
                 "the scenario or its helicopter file changed while the H-V diagram was "
                 "computed: it is not kept");
        goto done;
    }
    if (entry_write(tmp, path, in, key, wall, msg, msg_size)) goto done;
    /* Read back as any reader would: what is kept is what is used. */
    if (entry_read(path, in, key, out, msg, msg_size)) goto done;
    out->computed = true;
    out->compute_s = wall;
    st = HV_CACHE_COMPUTED;
done:
    if (made_tmp) unlink(tmp);
    free(io);
    json_decref(in);
    return st;
}

hv_cache_status hv_cache_get(const hv_cache_def *d, hv_cache_progress_fn progress,
                             void *progress_ctx, const atomic_int *cancel, hv_cache_entry *out,
                             char *msg, size_t msg_size)
{
    const hv_cache_status st = hv_cache_lookup(d, out, msg, msg_size);
    if (st != HV_CACHE_MISS) return st;
    char why[1024];
    snprintf(why, sizeof why, "%s", msg);
    const hv_cache_status c =
        hv_cache_compute(d, progress, progress_ctx, cancel, out, msg, msg_size);
    if (c == HV_CACHE_COMPUTED && why[0]) snprintf(msg, msg_size, "%s: computed again", why);
    return c;
}
