/* logbook_writer.h: the logbook on a thread of its own, so that the window hands it flights and
 * never waits for the disk (a durable commit is an fsync: milliseconds, more with another
 * writer holding the file). The window's calls copy what they are given into a queue and return
 * at once; the thread writes each change in its own transaction, in order, trying a failed one
 * again a few times (another writer past the busy timeout), and keeps the errors for the window
 * to show (logbook_writer_take_error). A flight's lock (logbook_lock) goes with its end: the
 * thread releases it once the end is in the file, so that a flight whose end could not be
 * written comes back as interrupted at the next open, its recording kept.
 *
 * Ownership: the writer owns the logbook handle it is started with (closed at stop). All
 * functions are for one calling thread (the window's); the writer's own thread touches only the
 * logbook and the queue. Nothing prints.
 */
#ifndef AUTOROT_LOGBOOK_WRITER_H
#define AUTOROT_LOGBOOK_WRITER_H

#include <stdbool.h>

#include "logbook/logbook.h"

typedef struct logbook_writer logbook_writer;

/* Starts the thread with lb (taken, also on failure). Returns the writer, or NULL with err. */
logbook_writer *logbook_writer_start(logbook *lb, logbook_error *err);

/* Queues the flight's row "flying". Returns 0, or -1 (out of memory: nothing queued). */
int logbook_writer_begin(logbook_writer *w, const logbook_start *s);
/* Queues its end (s again, so that a row whose start failed is written whole) and the release
 * of its lock (taken: *lock is left with fd -1; may be NULL). Returns 0, or -1 (out of memory:
 * the lock is released at once, the streamed recording kept). */
int logbook_writer_finish(logbook_writer *w, const logbook_start *s, const logbook_end *e,
                          logbook_lock *lock);

/* Waits until every queued change is written (or failed). */
void logbook_writer_wait(logbook_writer *w);
/* The oldest error not yet taken into err. Returns true when there was one. */
bool logbook_writer_take_error(logbook_writer *w, logbook_error *err);
/* Changes written and failed so far. */
void logbook_writer_counts(logbook_writer *w, long *written, long *failed);

/* Writes what is queued, stops the thread and closes the logbook. Returns 0, or -1 with err
 * (the first error not taken) when a change failed. */
int logbook_writer_stop(logbook_writer *w, logbook_error *err);

#endif
