/* test_atomic_file.c: temporary beside the target, commit renames, abort removes, errors are
 * returned with the step and the path, and nothing is left behind. */
#include "files_testkit.h"
#include "testkit.h"

#include <errno.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/files/atomic_file.h"

typedef struct fixture {
    char *dir;
} fixture;

static int file_equals(const char *path, const char *text)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return 0;
    fclose(fp);
    size_t n;
    char *got = tk_read(path, &n);
    int same = n == strlen(text) && memcmp(got, text, n) == 0;
    free(got);
    return same;
}

FX_TEST(commit_writes_and_replaces)
{
    char *path = tk_path(fx->dir, "out.csv");
    atomic_file f;
    CHECK(atomic_file_open(&f, path) == 0);
    CHECK(f.fp != NULL && f.error == 0);
    /* The temporary is beside the target and hidden; the target does not exist yet. */
    CHECK(strncmp(f.tmp_path, fx->dir, strlen(fx->dir)) == 0);
    CHECK(strstr(f.tmp_path, "/.out.csv.") != NULL);
    CHECK(tk_count_entries(fx->dir) == 1);
    CHECK(!file_equals(path, ""));
    CHECK(atomic_file_write(&f, "t_s,h_m\n", 8) == 0);
    CHECK(fprintf(f.fp, "%d,%d\n", 0, 100) > 0);
    CHECK(atomic_file_commit(&f) == 0);
    CHECK(file_equals(path, "t_s,h_m\n0,100\n"));
    CHECK(tk_count_entries(fx->dir) == 1);
    CHECK(f.fp == NULL && f.tmp_path[0] == '\0');
    atomic_file_abort(&f); /* harmless after a commit */
    CHECK(file_equals(path, "t_s,h_m\n0,100\n"));

    /* Replacing: readers see the old contents until the commit. */
    CHECK(atomic_file_open(&f, path) == 0);
    CHECK(atomic_file_write(&f, "new\n", 4) == 0);
    CHECK(file_equals(path, "t_s,h_m\n0,100\n"));
    CHECK(atomic_file_commit(&f) == 0);
    CHECK(file_equals(path, "new\n"));

    /* Mode: 0666 less the umask, as fopen would give. */
    mode_t mask = umask(022);
    umask(mask);
    struct stat st;
    CHECK(stat(path, &st) == 0);
    CHECK((st.st_mode & 0777) == (0666 & ~mask));
    unlink(path);
    free(path);
}

FX_TEST(abort_leaves_target_alone)
{
    char *path = tk_path(fx->dir, "keep.json");
    tk_write(path, "old");
    atomic_file f;
    CHECK(atomic_file_open(&f, path) == 0);
    CHECK(atomic_file_write(&f, "partial", 7) == 0);
    CHECK(tk_count_entries(fx->dir) == 2);
    atomic_file_abort(&f);
    CHECK(file_equals(path, "old"));
    CHECK(tk_count_entries(fx->dir) == 1);
    atomic_file_abort(&f); /* twice is fine */
    unlink(path);
    free(path);
}

FX_TEST(two_at_once_get_distinct_temporaries)
{
    char *path = tk_path(fx->dir, "same.txt");
    atomic_file a, b;
    CHECK(atomic_file_open(&a, path) == 0);
    CHECK(atomic_file_open(&b, path) == 0);
    CHECK(strcmp(a.tmp_path, b.tmp_path) != 0);
    CHECK(atomic_file_write(&a, "a", 1) == 0 && atomic_file_write(&b, "b", 1) == 0);
    CHECK(atomic_file_commit(&a) == 0);
    CHECK(atomic_file_commit(&b) == 0);
    CHECK(file_equals(path, "b")); /* the last commit wins, whole */
    CHECK(tk_count_entries(fx->dir) == 1);
    unlink(path);
    free(path);
}

FX_TEST(errors_are_returned)
{
    atomic_file f;
    char msg[2048];
    /* No such directory: nothing created, the message names the path and the step. */
    char *path = tk_path(fx->dir, "no-dir/out.csv");
    CHECK(atomic_file_open(&f, path) == -1);
    CHECK(f.error == ENOENT && f.fp == NULL && f.tmp_path[0] == '\0');
    atomic_file_message(&f, msg, sizeof msg);
    CHECK(strstr(msg, path) != NULL && strstr(msg, "(create)") != NULL);
    atomic_file_abort(&f);
    CHECK(atomic_file_commit(&f) == -1);
    free(path);

    /* The target is a directory: the rename fails, the temporary is removed. */
    char *sub = tk_path(fx->dir, "subdir");
    CHECK(mkdir(sub, 0777) == 0);
    CHECK(atomic_file_open(&f, sub) == 0);
    CHECK(atomic_file_write(&f, "x", 1) == 0);
    CHECK(atomic_file_commit(&f) == -1);
    CHECK(f.error == EISDIR && strcmp(f.step, "rename") == 0);
    CHECK(tk_count_entries(fx->dir) == 1);
    rmdir(sub);
    free(sub);

    /* Names: empty, a trailing slash, too long. */
    CHECK(atomic_file_open(&f, "") == -1);
    char *slash = tk_path(fx->dir, "");
    CHECK(atomic_file_open(&f, slash) == -1 && f.error == EISDIR);
    free(slash);
    char longname[ATOMIC_FILE_PATH_MAX + 8];
    memset(longname, 'n', sizeof longname - 1);
    longname[sizeof longname - 1] = '\0';
    CHECK(atomic_file_open(&f, longname) == -1 && f.error == ENAMETOOLONG);

    /* A write after the file was closed fails and says so. */
    path = tk_path(fx->dir, "closed.txt");
    CHECK(atomic_file_open(&f, path) == 0);
    atomic_file_abort(&f);
    CHECK(atomic_file_write(&f, "x", 1) == -1 && f.error == EBADF);
    CHECK(tk_count_entries(fx->dir) == 0);
    free(path);
}

FX_TEST(the_failed_write_s_own_errno)
{
    /* A file-size limit in a child (SIGXFSZ ignored, as app/main.c does): the write beyond it
     * fails with EFBIG inside an fprintf, long before the commit, which used to report EIO
     * ("Input/output error") for every failure. */
    char *path = tk_path(fx->dir, "big.csv");
    fflush(NULL);
    const pid_t pid = fork();
    if (pid == 0) {
        signal(SIGXFSZ, SIG_IGN);
        const struct rlimit lim = {64 * 1024, 64 * 1024};
        if (setrlimit(RLIMIT_FSIZE, &lim) != 0) _exit(10);
        atomic_file f;
        if (atomic_file_open(&f, path) != 0) _exit(11);
        for (int i = 0; i < 20000; i++) fprintf(f.fp, "%d,0.123456789,0.987654321\n", i);
        if (atomic_file_commit(&f) != -1) _exit(12);
        if (f.error != EFBIG) _exit(13);
        if (strcmp(f.step, "write") != 0) _exit(14);
        char msg[2048];
        if (!strstr(atomic_file_message(&f, msg, sizeof msg), "File too large")) _exit(15);
        _exit(0);
    }
    int st = 0;
    CHECK(pid > 0 && waitpid(pid, &st, 0) == pid);
    CHECK_MSG(WIFEXITED(st) && WEXITSTATUS(st) == 0, "child: %s %d",
              WIFEXITED(st) ? "exit" : "signal", WIFEXITED(st) ? WEXITSTATUS(st) : WTERMSIG(st));
    /* Nothing left: neither the target nor the temporary. */
    CHECK(tk_count_entries(fx->dir) == 0);
    free(path);
}

/* Creates an empty file dir/name. */
static void touch(const char *dir, const char *name)
{
    char *p = tk_path(dir, name);
    tk_write(p, "");
    free(p);
}

FX_TEST(stale_temporaries_of_dead_processes)
{
    /* A killed run leaves .NAME.PID-XXXXXXXX.tmp behind; the next open of NAME removes those of
     * processes that are gone, never a live one's (here the test's parent, and pid 1). */
    fflush(NULL);
    const pid_t child = fork();
    if (child == 0) _exit(0);
    CHECK(child > 0 && waitpid(child, NULL, 0) == child);
    char name[160];
    snprintf(name, sizeof name, ".out.csv.%ld-0000beef.tmp", (long)child);
    touch(fx->dir, name);
    snprintf(name, sizeof name, ".out.csv.%ld-0000beef.tmp", (long)getppid());
    touch(fx->dir, name);
    touch(fx->dir, ".out.csv.1-0000beef.tmp");
    snprintf(name, sizeof name, ".other.csv.%ld-0000beef.tmp", (long)child);
    touch(fx->dir, name);
    touch(fx->dir, ".out.csv.notapid-0000beef.tmp");
    CHECK(tk_count_entries(fx->dir) == 5);
    char *path = tk_path(fx->dir, "out.csv");
    atomic_file f;
    CHECK(atomic_file_open(&f, path) == 0);
    /* The dead one went, the live ones, another target's and a stranger stay; and ours. */
    CHECK(tk_count_entries(fx->dir) == 5);
    snprintf(name, sizeof name, "%s/.out.csv.%ld-0000beef.tmp", fx->dir, (long)child);
    struct stat sb;
    CHECK(stat(name, &sb) != 0);
    CHECK(atomic_file_commit(&f) == 0);
    /* By prefix: every frame's temporaries of a dead process. */
    snprintf(name, sizeof name, ".frame_00001.png.%ld-00000001.tmp", (long)child);
    touch(fx->dir, name);
    snprintf(name, sizeof name, ".frame_00002.png.%ld-00000002.tmp", (long)child);
    touch(fx->dir, name);
    CHECK(atomic_file_remove_stale(fx->dir, "frame_", true) == 2);
    CHECK(atomic_file_remove_stale(fx->dir, "other.csv", false) == 1);
    CHECK(atomic_file_remove_stale(fx->dir, "out.csv", false) == 0);
    unlink(path);
    free(path);
    snprintf(name, sizeof name, "%s/.out.csv.%ld-0000beef.tmp", fx->dir, (long)getppid());
    unlink(name);
    snprintf(name, sizeof name, "%s/.out.csv.1-0000beef.tmp", fx->dir);
    unlink(name);
    snprintf(name, sizeof name, "%s/.out.csv.notapid-0000beef.tmp", fx->dir);
    unlink(name);
    CHECK(tk_count_entries(fx->dir) == 0);
}

FX_TEST(write_all)
{
    char *path = tk_path(fx->dir, "all.json");
    atomic_file f;
    CHECK(atomic_file_write_all(path, "{}\n", 3, &f) == 0);
    CHECK(file_equals(path, "{}\n"));
    unlink(path);
    free(path);
    char *bad = tk_path(fx->dir, "missing/all.json");
    CHECK(atomic_file_write_all(bad, "{}", 2, &f) == -1 && f.error == ENOENT);
    free(bad);
}

int main(void)
{
    fixture fx = {tk_tmpdir()};
    FX_RUN(commit_writes_and_replaces, &fx);
    FX_RUN(abort_leaves_target_alone, &fx);
    FX_RUN(two_at_once_get_distinct_temporaries, &fx);
    FX_RUN(errors_are_returned, &fx);
    FX_RUN(the_failed_write_s_own_errno, &fx);
    FX_RUN(stale_temporaries_of_dead_processes, &fx);
    FX_RUN(write_all, &fx);
    tk_rmtree(fx.dir);
    free(fx.dir);
    return TESTKIT_DONE();
}
