/* track.h: a flight's soundtrack rendered offline from its telemetry rows, sample-exact.
 *
 * Sample i of a track sounds the flight at world time start_s + i / sample_rate (the rows'
 * time_s), so a replay of N frames at fps frames per second gets exactly
 * audio_track_samples(N / fps, rate) samples: its length equals the frames' flight time to
 * one sample period. The parameter blocks come from the rows through audio_flight_update()
 * (flight.h; every row from the first, so that the warning's hysteresis and the touchdown are
 * known at any start), and every AUDIO_TRACK_CONTROL_SAMPLES samples (counted from sample 0)
 * the synthesis gets the block interpolated linearly at that sample's time between the rows
 * around it: continuous fields interpolated, the engine, warning and event fields of the
 * earlier row. Before the first row the first holds, after the last the last. An event thus
 * sounds within one control interval (0.67 ms at 48 kHz) after the first row that shows it.
 *
 * The track copies the rows' blocks (one audio_params per row) at create and owns its synth;
 * the rows, helicopter and touchdown record are not kept. Render in any block sizes: the
 * samples are the same. Nothing prints.
 */
#ifndef AUTOROT_AUDIO_TRACK_H
#define AUTOROT_AUDIO_TRACK_H

#include <stddef.h>
#include <stdint.h>

#include "audio/synth.h"
#include "sim/files/telemetry.h"
#include "sim/world/touchdown.h"

#define AUDIO_TRACK_CONTROL_SAMPLES 32

typedef struct audio_track_def {
    const telemetry_row *rows;         /* time_s strictly increasing */
    size_t row_count;                  /* at least 1 */
    const heli_params *heli;           /* the scenario's helicopter */
    const touchdown_result *touchdown; /* the flight's (session_summary.touchdown), or NULL */
    double start_s;                    /* world time of sample 0 */
    audio_synth_def synth;             /* audio_synth_def_default(&synth, heli) and the rate */
} audio_track_def;

/* The number of samples in duration_s at the rate: round(duration_s * rate). */
uint64_t audio_track_samples(double duration_s, int sample_rate_hz);

typedef struct audio_track audio_track;

/* Returns NULL with a message if a row is not in time order or not finite where the sound
 * needs it, the definition is bad, or memory runs out. */
audio_track *audio_track_create(const audio_track_def *d, char *err, size_t err_size);
void audio_track_destroy(audio_track *t);

/* Renders the next n mono samples. */
void audio_track_render(audio_track *t, float *out, size_t n);

/* Samples rendered so far (the index of the next). */
uint64_t audio_track_position(const audio_track *t);

#endif
