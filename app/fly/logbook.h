/* logbook.h: where the window keeps every flight: DIR/YYYYMMDD-HHMMSS-NAME.csv (the recording,
 * streamed as it is flown), .json (its summary) and .png (its debrief figure), NAME the scenario
 * file's name without .json, with -2, -3, ... when two flights start in the same second. DIR is
 * --logbook, else $XDG_DATA_HOME/autorot/flights, else ~/.local/share/autorot/flights (the XDG
 * base directory specification's default), created on first use. Nothing prints.
 */
#ifndef AUTOROT_APP_LOGBOOK_H
#define AUTOROT_APP_LOGBOOK_H

#include <stddef.h>

#include "sim/files/scenario.h"

typedef struct logbook_entry {
    char recording[1100], summary[1100], debrief[1100];
} logbook_entry;

/* The logbook's directory (dir if given) into out, created. Returns 0, or -1 with msg. */
int logbook_dir(const char *dir, char *out, size_t size, char *msg, size_t msg_size);

/* Names a new flight of sc in the directory (which logbook_dir made): a recording path that does
 * not exist yet, and its summary's and debrief's. Returns 0, or -1 with msg. */
int logbook_new_entry(const char *dir, const scenario *sc, logbook_entry *e, char *msg,
                      size_t msg_size);

/* Copies from into to, atomically (the --record copy of a flight). Returns 0, or -1 with msg. */
int logbook_copy(const char *from, const char *to, char *msg, size_t msg_size);

#endif
