/* sweep_merge.h: a sweep directory read back: the family (merge) and the state (status).
 *
 * Both read only the directory's files (manifest.json, conditions/HASH.json, the Slurm tasks'
 * records), never a scheduler, so a local sweep and a Slurm sweep merge the same way and --status
 * works without Slurm's accounting. family.json is a pure function of the manifest and the outputs'
 * results: no times, paths or executor in it, the conditions in the manifest's order, so it is
 * the same bytes whoever computed the conditions and in whatever order they finished. Its
 * figures (render/plot) go to DIR/figures: the boundaries by density altitude for each weight,
 * by weight for each density altitude, and the key points against density altitude.
 */
#ifndef AUTOROT_SWEEP_MERGE_H
#define AUTOROT_SWEEP_MERGE_H

#include <stddef.h>

#define SWEEP_FAMILY_FORMAT  "autorot-hv-family"
#define SWEEP_FAMILY_VERSION 1

typedef struct sweep_tally {
    int conditions, ok, failed, missing;
    int figures; /* written by the merge */
} sweep_tally;

/* Writes DIR/family.json and DIR/figures/ when every condition has its output. Returns 0 when
 * every condition is ok, 1 when some failed (the family is written, with "ok": false for them)
 * or some are missing (nothing written; msg names them), -1 when the directory cannot be read
 * or a file cannot be written (msg). */
int sweep_merge(const char *dir, sweep_tally *tally, char *msg, size_t msg_size);

/* Prints the state of DIR to stdout: how many conditions are done, ok, failed and missing,
 * each failed one with its message, the Slurm rounds with their tasks (running, done, failed
 * with their conditions and logs), and whether family.json is there. Returns 0 when every
 * condition is done and ok, 1 when not, -1 when DIR is not a sweep (msg). */
int sweep_status(const char *dir, sweep_tally *tally, char *msg, size_t msg_size);

#endif
