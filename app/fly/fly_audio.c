/* fly_audio.c: the window's sound (fly_audio.h). */
#include "app/fly/fly_audio.h"

#include <SDL.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* Adds a device's figures to the run's. */
static void add_stats(fly_audio_stats *t, const audio_device_stats *st)
{
    t->callbacks += st->callbacks;
    t->underruns += st->underruns;
    t->frames += st->frames;
    if (st->callback_max_s > t->callback_max_s) t->callback_max_s = st->callback_max_s;
    t->sample_rate_hz = st->sample_rate_hz;
    t->buffer_frames = st->buffer_frames;
}

static void close_device(fly_audio *a)
{
    if (!a->dev) return;
    audio_device_stats st;
    audio_device_stats_get(a->dev, &st);
    audio_device_close(a->dev);
    a->dev = NULL;
    add_stats(&a->total, &st);
}

static void open_device(fly_audio *a, const heli_params *h)
{
    audio_device_def dd;
    audio_device_def_default(&dd);
    dd.volume = a->volume;
    dd.muted = a->muted || !a->active;
    audio_synth_def sd;
    audio_synth_def_default(&sd, h);
    char msg[256] = "";
    a->sound = h->sound;
    a->dev = audio_device_open(&dd, &sd, msg, sizeof msg);
    if (a->dev) {
        const char *drv = SDL_GetCurrentAudioDriver();
        snprintf(a->total.driver, sizeof a->total.driver, "%s", drv ? drv : "unknown");
        if (drv && !strcmp(drv, "dummy")) {
            /* SDL's dummy driver accepts the device and plays it to nothing. */
            close_device(a);
            snprintf(msg, sizeof msg, "SDL's audio driver is 'dummy', which plays to nothing");
        }
    }
    a->total.have_device = a->dev != NULL;
    if (a->dev) {
        a->total.no_device[0] = '\0';
        return;
    }
    a->total.driver[0] = '\0';
    snprintf(a->total.no_device, sizeof a->total.no_device, "%s", msg);
    if (!a->said_none) {
        a->said_none = true;
        fprintf(stderr, "autorot fly: no sound (%s): flying silently\n", msg);
    }
}

void fly_audio_init(fly_audio *a, bool muted, double volume, const heli_params *h)
{
    memset(a, 0, sizeof *a);
    a->muted = muted;
    a->volume = isfinite(volume) ? fmin(fmax(volume, 0.0), 1.0) : 1.0;
    a->key_s = -1.0;
    a->first_flight_s = -1.0;
    a->total.failure_frame = -1;
    a->total.first_chime_frame = -1;
    audio_flight_init(&a->af);
    open_device(a, h);
}

void fly_audio_flight_start(fly_audio *a, const heli_params *h, double now_s)
{
    /* Another helicopter's gearing, horn or levels: its own synthesis. The first time without
     * a device, there is nothing to reopen (and no second message). */
    if (a->dev && memcmp(&a->sound, &h->sound, sizeof a->sound) != 0) {
        close_device(a);
        open_device(a, h);
    }
    a->heli = h;
    audio_flight_init(&a->af);
    a->failed_seen = false;
    a->total.failure_frame = -1;
    if (a->first_flight_s < 0.0) a->first_flight_s = now_s;
}

void fly_audio_set_active(fly_audio *a, bool active)
{
    a->active = active;
    if (a->dev) audio_device_set_muted(a->dev, a->muted || !active);
}

void fly_audio_update(fly_audio *a, const session *s, bool active)
{
    const session_summary *sum = s ? session_get_summary(s) : NULL;
    if (sum && a->heli && sum->steps > 0) {
        audio_params p;
        audio_flight_update(&a->af, session_last_row(s), a->heli, &sum->touchdown, &p);
        p.chime_count = a->chimes;
        const bool chime = a->chimes > a->chimes_sent;
        if (a->dev && audio_device_publish(a->dev, &p) == 0) {
            audio_device_stats st;
            audio_device_stats_get(a->dev, &st);
            if (p.engine_failed && !a->failed_seen)
                a->total.failure_frame = (int64_t)(a->total.frames + st.frames);
            if (chime && a->total.first_chime_frame < 0)
                a->total.first_chime_frame = (int64_t)(a->total.frames + st.frames);
        }
        a->chimes_sent = a->chimes;
        if (p.engine_failed) a->failed_seen = true;
    }
    fly_audio_set_active(a, active);
}

void fly_audio_key(fly_audio *a, fly_audio_action action, double now_s)
{
    double v = a->volume;
    switch (action) {
    case FLY_AUDIO_MUTE:
        a->muted = !a->muted;
        break;
    case FLY_AUDIO_QUIETER:
        v -= FLY_AUDIO_VOLUME_STEP;
        break;
    case FLY_AUDIO_LOUDER:
        v += FLY_AUDIO_VOLUME_STEP;
        break;
    }
    /* Whole steps, so that ten presses reach 0 or 1 exactly whatever --volume started at. */
    a->volume = fmin(fmax(FLY_AUDIO_VOLUME_STEP * round(v / FLY_AUDIO_VOLUME_STEP), 0.0), 1.0);
    a->key_s = now_s;
    if (a->dev) audio_device_set_volume(a->dev, a->volume);
    fly_audio_set_active(a, a->active);
}

void fly_audio_chime(fly_audio *a)
{
    a->chimes++;
    a->total.chimes = a->chimes;
}

bool fly_audio_notice(const fly_audio *a, double now_s, char *text, size_t text_size)
{
    if (a->key_s >= 0.0 && now_s - a->key_s < FLY_AUDIO_NOTICE_S) {
        if (a->muted)
            snprintf(text, text_size, "SOUND OFF (M: on)%s", a->dev ? "" : ", no audio device");
        else
            snprintf(text, text_size, "VOLUME %.0f %%%s", 100.0 * a->volume,
                     a->dev ? "" : " (no audio device)");
        return true;
    }
    if (!a->dev && !a->muted && a->first_flight_s >= 0.0 &&
        now_s - a->first_flight_s < FLY_AUDIO_NOTICE_NONE_S) {
        snprintf(text, text_size, "NO SOUND: no audio device (stderr says why)");
        return true;
    }
    return false;
}

void fly_audio_stats_get(const fly_audio *a, fly_audio_stats *out)
{
    *out = a->total;
    if (a->dev) {
        audio_device_stats st;
        audio_device_stats_get(a->dev, &st);
        add_stats(out, &st);
    }
    out->muted = a->muted;
    out->volume = a->volume;
}

void fly_audio_close(fly_audio *a)
{
    close_device(a);
}
