/* logbook.h: the window's logbook (the logbook room, logbook/logbook.h, on its writer thread):
 * every flight written when it starts and completed when it ends, without the window ever
 * waiting for the disk.
 *
 * The window's calls, in order:
 *   fly_logbook_open       before the window opens: the file (--logbook FILE, else
 *                          $XDG_DATA_HOME/autorot/logbook.sqlite) checked, migrated and
 *                          recovered, the trainee chosen (--trainee, else the last one, else the
 *                          login name), the writer thread started;
 *   fly_logbook_flight_start   a flight starts: its lock taken, the path its recording streams
 *                          to (recordings/flying-UID.csv) and its figures' paths
 *                          (figures/UID.png, UID-flare.png) in the entry, its row "flying"
 *                          queued;
 *   fly_logbook_flight_finish  it ended (the recording committed, or left partial): the
 *                          recording stored by its hash (recordings/HASH.csv), the summary's
 *                          "recording" key set to it, the row's completion queued with the
 *                          summary (its keys fill the columns; a "lesson" object its grades);
 *   fly_logbook_close      after the window: what is queued written, the thread stopped.
 * Messages come back in msg; nothing here prints.
 */
#ifndef AUTOROT_APP_LOGBOOK_H
#define AUTOROT_APP_LOGBOOK_H

#include <stdbool.h>
#include <stddef.h>

#include <jansson.h>

#include "logbook/logbook.h"
#include "sim/files/scenario.h"

typedef struct fly_logbook fly_logbook;

/* One flight's place in the logbook (the window's, between start and finish). */
typedef struct logbook_entry {
    char recording[LOGBOOK_PATH_MAX]; /* streamed here; the stored recording after finish */
    char debrief[LOGBOOK_PATH_MAX], debrief_flare[LOGBOOK_PATH_MAX]; /* the figures */
    char uid[LOGBOOK_UID_MAX];
    /* The start, kept for the finish. */
    char started_utc[32], lesson[LOGBOOK_TEXT_MAX], scenario[LOGBOOK_PATH_MAX],
        scenario_name[LOGBOOK_TEXT_MAX], scenario_hash[24], helicopter[LOGBOOK_PATH_MAX],
        helicopter_hash[24], input_device[LOGBOOK_TEXT_MAX], failure_mode[16];
    logbook_lock lock;
    bool started;
} logbook_entry;

/* Opens the logbook (path NULL: the default) for trainee (NULL: the last one, else the login
 * name). Returns it, or NULL with msg and *status 2 (refused: not a logbook, a newer schema, a
 * directory, a bad name) or 1 (cannot be written: a read-only place, a full disk). */
fly_logbook *fly_logbook_open(const char *path, const char *trainee, char *msg, size_t msg_size,
                              int *status);
const char *fly_logbook_path(const fly_logbook *lb);
const char *fly_logbook_trainee(const fly_logbook *lb);
/* Flights the open marked interrupted (of windows that died). */
int fly_logbook_recovered(const fly_logbook *lb);

/* A flight of sc starts (lesson NULL: a free flight). Returns 0, or -1 with msg (its lock or
 * folder cannot be written: the flight cannot be recorded). */
int fly_logbook_flight_start(fly_logbook *lb, const scenario *sc, const char *lesson,
                             const char *input_device, const char *failure_mode, logbook_entry *e,
                             char *msg, size_t msg_size);
/* The flight ended; summary is its JSON object (its "recording" key is set here). Returns 0,
 * or -1 with msg (the recording could not be stored by its hash: it stays where it streamed,
 * and the logbook says so). */
int fly_logbook_flight_finish(fly_logbook *lb, logbook_entry *e, json_t *summary, char *msg,
                              size_t msg_size);
/* The logbook's oldest error not yet shown (the writer's), into msg. Returns true if one. */
bool fly_logbook_take_error(fly_logbook *lb, char *msg, size_t msg_size);

/* Writes what is queued and closes. Returns 0, or -1 with msg (a change could not be written;
 * the flight's recording is kept and the next start marks it interrupted). */
int fly_logbook_close(fly_logbook *lb, char *msg, size_t msg_size);

/* Copies from into to, atomically (the --record copy of a flight). Returns 0, or -1 with msg. */
int logbook_copy(const char *from, const char *to, char *msg, size_t msg_size);

#endif
