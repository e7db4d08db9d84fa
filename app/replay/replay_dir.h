/* replay_dir.h: a replay's frames directory holds one replay, or says that it is incomplete.
 *
 * Before any work the replay takes the directory: an exclusive flock on the directory itself
 * (released by the kernel however the process ends, so a kill -9 leaves no stale lock), then
 * it removes what an earlier replay left (summary.json first, then telemetry.csv, every
 * frame_NNNNN.png and the temporaries of unfinished files of dead processes), and writes
 * DIR/INCOMPLETE naming this run (pid, start time, command). It removes INCOMPLETE only after
 * summary.json is in place, so a directory with summary.json and no INCOMPLETE holds exactly
 * one finished replay; one with INCOMPLETE holds the frames of a replay that was killed or
 * failed (the marker names it), and the next replay clears them. A second replay into a
 * directory that is taken is refused before any work, naming the holder from its INCOMPLETE.
 * The replay_dir is plain data owned by the command; nothing here prints.
 */
#ifndef AUTOROT_APP_REPLAY_DIR_H
#define AUTOROT_APP_REPLAY_DIR_H

#include <stdbool.h>
#include <stddef.h>

#define REPLAY_DIR_MARKER "INCOMPLETE"

typedef struct replay_dir {
    int fd; /* the directory, flocked; -1 when not held */
    char dir[1024];
} replay_dir;

/* Creates dir (mkdir -p) and takes it as above; what (one line) says which run this is, for
 * the marker. Returns 0; 1 when another replay holds it (msg names it: bad input, exit 2); -1
 * with msg on a system error (exit 1). */
int replay_dir_take(replay_dir *d, const char *dir, const char *what, char *msg, size_t msg_size);

/* After summary.json is in place: removes the marker. Returns 0 or -1 with msg. */
int replay_dir_finish(replay_dir *d, char *msg, size_t msg_size);

/* Releases the lock (the marker stays unless finished). Safe on a replay_dir never taken when
 * it was zeroed with fd -1 (replay_dir_init). */
void replay_dir_release(replay_dir *d);
void replay_dir_init(replay_dir *d);

#endif
