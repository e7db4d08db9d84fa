/* replay_frames.h: a flown replay drawn headless into DIR/frame_00000.png onwards.
 *
 * The frames are the flight's samples first .. first + count - 1 (replay_frame_range), drawn by
 * an OSMesa render context (render/render.h) and encoded on the frame writer's threads
 * (render/frame_writer.h); frames of an earlier, longer replay in DIR (frame_NNNNN.png beyond
 * the new last one) are removed afterwards (the replay clears DIR before it starts too:
 * replay_dir.h). Progress goes to
 * stderr, the one exception to "nothing prints" in app/'s rooms, since it is the command's
 * own: a bar when stderr is a terminal, else a line every 5 s. Errors: -1 with msg.
 */
#ifndef AUTOROT_APP_REPLAY_FRAMES_H
#define AUTOROT_APP_REPLAY_FRAMES_H

#include <stddef.h>

#include "app/replay/replay_flight.h"
#include "render/render.h"

typedef struct replay_frames_def {
    const replay_flight *flight;
    const heli_params *heli;      /* the scenario's */
    int first, count;             /* the samples to draw */
    const render_def *render;     /* size, camera, ghost, HUD (an OSMesa backend) */
    const flight_view_opts *view; /* ghost and H-V boundary */
    const char *dir;              /* existing directory */
    /* Optional: called on each frame before it is drawn (a lesson's callouts on the HUD). */
    void (*decorate)(void *ctx, render_frame *f);
    void *decorate_ctx;
} replay_frames_def;

typedef struct replay_frames_result {
    int drawn;       /* frames written */
    double render_s; /* wall time of drawing and encoding */
} replay_frames_result;

/* Draws and writes the frames. Returns 0, or -1 with msg (out is filled as far as it got). */
int replay_frames_write(const replay_frames_def *d, replay_frames_result *out, char *msg,
                        size_t msg_size);

#endif
