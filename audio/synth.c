/* synth.c: the sound of the helicopter, one sample at a time (synth.h, docs/audio.md). */
#include "audio/synth.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/model/units.h"

#define TWO_PI (2.0 * UNITS_PI)

/* Time constants of the smoothers (s); docs/audio.md says why. */
#define TAU_CONTROL_S      0.020 /* rotor speed, thrust, torque, levels */
#define TAU_WIND_S         0.060 /* airspeed: the wind's level and colour */
#define TAU_HORN_S         0.003 /* the horn's on/off ramps */
#define TAU_START_S        0.005 /* the fade-in at the first set_params */
#define TAU_VOLUME_S       0.020 /* volume and mute */
#define TAU_ENGINE_DIE_S   0.025 /* the engine's level after the failure: -60 dB in 0.17 s */
#define TAU_ENGINE_SPIN_S  0.080 /* the engine's speed after the failure */
#define TAU_ENGINE_START_S 0.050 /* the engine's level when it runs again (a new flight) */

/* Shapes (fractions of a period, or seconds). */
#define ROTOR_PULSE_HALF_WIDTH 0.15   /* loading pulse, half width over the blade period */
#define SLAP_HALF_WIDTH_S      0.0015 /* the slap's N-pulse, half width */
#define TAIL_PULSE_HALF_WIDTH  0.20   /* tail rotor pulse, half width over its blade period */
#define ENGINE_PULSE_WIDTH     0.40   /* exhaust pulse, width over the firing period */
#define WAKE_INFLOW_WIDTH      0.010  /* lambda at which the wake factor is 1/e */
#define WIND_REF_MPS           (100.0 * UNITS_MPS_PER_KT)
#define WIND_CORNER_HZ         150.0 /* the wind's low-pass corner at rest */
#define WIND_CORNER_HZ_PER_MPS 12.0  /* ... rising with the airspeed */
#define NOISE_BAND_HZ          700.0 /* the band of the blades' swish and the exhaust crackle */
#define NOISE_BAND_Q           1.2
#define CRASH_CORNER_HZ        2500.0
#define THUMP_HZ               42.0
#define THUMP_RISE_S           0.003
#define THUMP_DECAY_S          0.090
#define CRASH_RISE_S           0.002
#define CRASH_DECAY_S          0.700
#define CLANK_DECAY_S          0.250
#define CHIME_HZ_1             1568.0 /* G6: the callout chime's first note */
#define CHIME_HZ_2             2093.0 /* C7: its second */
#define CHIME_GAP_S            0.120  /* the second note after the first */
#define CHIME_RISE_S           0.003
#define CHIME_DECAY_S          0.150
#define CHIME_LEVEL_DBFS       -14.0 /* each note's peak: the engine's level, above the horn's */
#define LIMIT_KNEE             0.75  /* the limiter is the identity below this */
#define MAX_CYLINDERS          24

static const double clank_hz[4] = {173.0, 419.0, 811.0, 1290.0};
static const double clank_gain[4] = {0.40, 0.30, 0.20, 0.10};

/* One cylinder's exhaust pulse differs from the next (mixture, valve timing): a fixed pattern
 * of gains about 1, so that the radial has its uneven beat at the cycle's orders. */
static const double cylinder_gain[MAX_CYLINDERS] = {
    1.00, 0.88, 1.10, 0.94, 1.06, 0.90, 1.13, 0.97, 0.86, 1.04, 0.92, 1.08,
    0.95, 1.11, 0.89, 1.02, 0.93, 1.07, 0.87, 1.12, 0.98, 0.91, 1.05, 0.96,
};

typedef struct smooth {
    double x, target, a;
} smooth;

/* The 2-pole state-variable filter (Chamberlin): low and band outputs. */
typedef struct svf {
    double low, band;
} svf;

/* An envelope that rises from zero: the difference of two decays (a fast one subtracted). */
typedef struct envelope {
    double slow, fast, k_slow, k_fast, norm;
} envelope;

struct audio_synth {
    double fs;
    unsigned sources;
    double gain;
    /* the helicopter's sound, linear */
    double rotor_amp, slap_amp, tail_amp, engine_amp, wind_amp, horn_amp, thump_amp, crash_amp;
    double tail_ratio, tail_blades, engine_ratio, firings, w_ref, horn_hz;
    int cylinders;
    int horn_harmonics;
    double horn_norm;
    /* smoothing coefficients */
    double a_control, a_wind, a_horn, a_start;
    double a_engine_die, a_engine_spin, a_engine_start;
    /* smoothed quantities */
    smooth rotor_hz;   /* Omega / 2 pi */
    smooth blades;     /* b */
    smooth rotor_lvl;  /* (Omega/Omega_0)^2 (0.4 + 0.6 T/W) */
    smooth slap_lvl;   /* (T/W)^2 (Omega/Omega_0)^2 (0.15 + 0.85 wake) */
    smooth tail_lvl;   /* (Omega/Omega_0)^2 (0.5 + 0.5 q) */
    smooth engine_hz;  /* crankshaft revolutions per second */
    smooth engine_on;  /* 1 running, 0 dead */
    smooth engine_lvl; /* 0.45 + 0.55 q */
    smooth wind_speed; /* V, m/s */
    smooth horn_on;
    smooth start;
    smooth volume;
    /* phases in cycles, [0, 1) */
    double ph_blade, ph_tail, ph_fire, ph_horn, ph_thump;
    double ph_clank[4];
    int cylinder;
    /* noise and filters */
    uint64_t rng;
    svf band, wind, crash_lp;
    double band_norm, crash_norm;
    envelope thump, crash, clank;
    envelope chime[2];
    double ph_chime[2];
    double chime_amp;
    long chime_wait; /* samples until the second note (-1: none due) */
    /* events */
    bool started;
    uint32_t touchdown_count, crash_count, chime_count;
    uint64_t samples;
};

void audio_params_hover(audio_params *p, const heli_params *h)
{
    memset(p, 0, sizeof *p);
    p->rotor_rad_s = h->rotor_speed_rad_s;
    p->rotor_nominal_rad_s = h->rotor_speed_rad_s;
    p->blade_count = h->blade_count;
    p->thrust_ratio = 1.0;
    p->engine_torque_ratio = 0.8;
}

void audio_synth_def_default(audio_synth_def *d, const heli_params *h)
{
    memset(d, 0, sizeof *d);
    heli_params s58;
    if (!h) {
        heli_params_s58(&s58);
        h = &s58;
    }
    d->sample_rate_hz = AUDIO_SAMPLE_RATE_DEFAULT;
    d->sound = h->sound;
    d->touchdown_w_ref_mps = h->touchdown_w_max_mps;
    d->gain = 1.0;
    d->volume = 1.0;
    d->sources = AUDIO_SOURCE_ALL;
    d->seed = UINT64_C(0x9e3779b97f4a7c15);
}

static double db_amp(double dbfs)
{
    return pow(10.0, dbfs / 20.0);
}

static double coeff(double tau_s, double fs)
{
    return 1.0 - exp(-1.0 / (tau_s * fs));
}

static inline double smooth_next(smooth *s)
{
    const double d = s->target - s->x;
    s->x = fabs(d) < 1e-12 ? s->target : s->x + s->a * d; /* snap: no denormal tails */
    return s->x;
}

static void smooth_jump(smooth *s)
{
    s->x = s->target;
}

static inline double wrap(double ph)
{
    return ph >= 1.0 ? ph - 1.0 : ph;
}

/* xorshift64*: uniform in [-1, 1). */
static inline double noise(uint64_t *state)
{
    uint64_t x = *state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    *state = x;
    const uint64_t r = x * UINT64_C(2685821657736338717);
    return (double)(r >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* f = 2 sin(pi fc/fs) for fc <= fs/6 (series to x^5: error below 1e-5). */
static inline double svf_f(double fc, double fs)
{
    double x = UNITS_PI * fc / fs;
    if (x > UNITS_PI / 6.0) x = UNITS_PI / 6.0;
    const double x2 = x * x;
    return 2.0 * x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0));
}

static inline void svf_run(svf *v, double in, double f, double q)
{
    v->low += f * v->band;
    const double high = in - v->low - q * v->band;
    v->band += f * high;
}

static void envelope_init(envelope *e, double rise_s, double decay_s, double fs)
{
    memset(e, 0, sizeof *e);
    e->k_slow = exp(-1.0 / (decay_s * fs));
    e->k_fast = exp(-1.0 / (rise_s * fs));
    /* The peak of exp(-t/decay) - exp(-t/rise), so that a trigger of A peaks at A. */
    const double t = rise_s * decay_s / (decay_s - rise_s) * log(decay_s / rise_s);
    e->norm = 1.0 / (exp(-t / decay_s) - exp(-t / rise_s));
}

static void envelope_trigger(envelope *e, double amp)
{
    /* Both parts grow by the same amount: the envelope's value is continuous. */
    e->slow += amp * e->norm;
    e->fast += amp * e->norm;
}

static inline double envelope_next(envelope *e)
{
    e->slow *= e->k_slow;
    e->fast *= e->k_fast;
    if (e->slow < 1e-9) e->slow = e->fast = 0.0; /* silent: idle, no denormals */
    return e->slow - e->fast;
}

static inline bool envelope_idle(const envelope *e)
{
    return e->slow == 0.0;
}

/* The blades' loading pulse at phase u in [-0.5, 0.5) of a period, (1 - x^2)^3 over
 * |x| = |u|/w < 1. */
static inline double pulse(double u, double w)
{
    const double x = u / w;
    if (x >= 1.0 || x <= -1.0) return 0.0;
    const double y = 1.0 - x * x;
    return y * y * y;
}

/* Mean of pulse() over a period. */
static double pulse_mean(double w)
{
    return w * 32.0 / 35.0;
}

/* The slap's N-pulse: x (1 - x^2)^3, peak 1 at x = 1/sqrt(7). */
static inline double n_pulse(double u, double w)
{
    const double x = u / w;
    if (x >= 1.0 || x <= -1.0) return 0.0;
    const double y = 1.0 - x * x;
    return 4.2013 * x * y * y * y;
}

static inline double clamp_hz(double f, double fs)
{
    return f < 0.45 * fs ? f : 0.45 * fs;
}

/* The soft limiter: identity below the knee, then tanh up to 1; continuous with its slope. */
static inline double limit(double x)
{
    const double a = fabs(x);
    if (a <= LIMIT_KNEE) return x;
    const double r = 1.0 - LIMIT_KNEE;
    const double y = LIMIT_KNEE + r * tanh((a - LIMIT_KNEE) / r);
    return x < 0.0 ? -y : y;
}

static int check_def(const audio_synth_def *d, char *err, size_t n)
{
    if (d->sample_rate_hz < AUDIO_SAMPLE_RATE_MIN || d->sample_rate_hz > AUDIO_SAMPLE_RATE_MAX) {
        snprintf(err, n, "sample rate %d Hz: must be %d to %d Hz", d->sample_rate_hz,
                 AUDIO_SAMPLE_RATE_MIN, AUDIO_SAMPLE_RATE_MAX);
        return -1;
    }
    if (!(isfinite(d->gain) && d->gain >= 0.0 && d->gain <= 10.0)) {
        snprintf(err, n, "gain %g: must be 0 to 10", d->gain);
        return -1;
    }
    if (!(isfinite(d->volume) && d->volume >= 0.0 && d->volume <= 1.0)) {
        snprintf(err, n, "volume %g: must be 0 to 1", d->volume);
        return -1;
    }
    if (!(isfinite(d->touchdown_w_ref_mps) && d->touchdown_w_ref_mps > 0.0)) {
        snprintf(err, n, "touchdown reference sink rate %g m/s: must be positive",
                 d->touchdown_w_ref_mps);
        return -1;
    }
    heli_params h;
    heli_params_s58(&h);
    h.sound = d->sound;
    const char *bad = heli_params_check(&h);
    if (bad) {
        snprintf(err, n, "the helicopter's sound fails its check of %s", bad);
        return -1;
    }
    return 0;
}

audio_synth *audio_synth_create(const audio_synth_def *d, char *err, size_t err_size)
{
    if (check_def(d, err, err_size)) return NULL;
    audio_synth *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    const double fs = d->sample_rate_hz;
    const heli_sound *snd = &d->sound;
    s->fs = fs;
    s->sources = d->sources;
    s->gain = d->gain;
    s->rotor_amp = db_amp(snd->rotor_level_dbfs);
    s->slap_amp = db_amp(snd->blade_slap_level_dbfs);
    s->tail_amp = db_amp(snd->tail_rotor_level_dbfs);
    s->engine_amp = db_amp(snd->engine_level_dbfs);
    s->wind_amp = db_amp(snd->wind_level_dbfs);
    s->horn_amp = db_amp(snd->horn_level_dbfs);
    s->thump_amp = db_amp(snd->touchdown_level_dbfs);
    s->crash_amp = db_amp(snd->crash_level_dbfs);
    s->tail_ratio = snd->tail_rotor_gear_ratio;
    s->tail_blades = snd->tail_rotor_blade_count;
    s->engine_ratio = snd->engine_gear_ratio;
    s->firings = snd->engine_firings_per_rev;
    s->w_ref = d->touchdown_w_ref_mps;
    s->horn_hz = clamp_hz(snd->horn_hz, fs);
    s->cylinders = (int)lround(2.0 * snd->engine_firings_per_rev);
    if (s->cylinders < 1) s->cylinders = 1;
    if (s->cylinders > MAX_CYLINDERS) s->cylinders = MAX_CYLINDERS;

    /* The horn's odd harmonics up to the 7th that stay below 0.45 fs (no aliasing), and the
     * peak of their sum, so that its level is the peak. */
    s->horn_harmonics = 0;
    for (int k = 1; k <= 7 && k * snd->horn_hz < 0.45 * fs; k += 2) s->horn_harmonics = k;
    if (s->horn_harmonics == 0) s->horn_harmonics = 1;
    double peak = 0.0;
    for (int i = 0; i < 2000; i++) {
        const double x = TWO_PI * i / 2000.0;
        double v = 0.0;
        for (int k = 1; k <= s->horn_harmonics; k += 2) v += sin(k * x) / k;
        if (fabs(v) > peak) peak = fabs(v);
    }
    s->horn_norm = 1.0 / peak;

    s->a_control = coeff(TAU_CONTROL_S, fs);
    s->a_wind = coeff(TAU_WIND_S, fs);
    s->a_horn = coeff(TAU_HORN_S, fs);
    s->a_start = coeff(TAU_START_S, fs);
    s->a_engine_die = coeff(TAU_ENGINE_DIE_S, fs);
    s->a_engine_spin = coeff(TAU_ENGINE_SPIN_S, fs);
    s->a_engine_start = coeff(TAU_ENGINE_START_S, fs);
    smooth *ctl[] = {&s->rotor_hz, &s->blades,    &s->rotor_lvl, &s->slap_lvl,
                     &s->tail_lvl, &s->engine_hz, &s->engine_lvl};
    for (size_t i = 0; i < sizeof ctl / sizeof ctl[0]; i++) ctl[i]->a = s->a_control;
    s->engine_on.a = s->a_engine_start;
    s->wind_speed.a = s->a_wind;
    s->horn_on.a = s->a_horn;
    s->start.a = s->a_start;
    s->volume.a = coeff(TAU_VOLUME_S, fs);
    s->volume.x = s->volume.target = d->volume;

    s->rng = d->seed ? d->seed : UINT64_C(0x9e3779b97f4a7c15);
    /* White noise uniform in [-1, 1) has variance 1/3; the band-pass's output variance is
     * about (1/3) (2/fs) Q^2 (pi/2)(fc/Q) (peak gain Q, noise bandwidth pi/2 fc/Q), the
     * 2-pole low-pass's (1/3)(2/fs)(1.11 fc): the norms make each about unit RMS. */
    s->band_norm = 1.0 / sqrt(UNITS_PI * NOISE_BAND_Q * NOISE_BAND_HZ / (3.0 * fs));
    s->crash_norm = 1.0 / sqrt(0.74 * fmin(CRASH_CORNER_HZ, fs / 6.0) / fs);
    envelope_init(&s->thump, THUMP_RISE_S, THUMP_DECAY_S, fs);
    envelope_init(&s->crash, CRASH_RISE_S, CRASH_DECAY_S, fs);
    envelope_init(&s->clank, CRASH_RISE_S, CLANK_DECAY_S, fs);
    envelope_init(&s->chime[0], CHIME_RISE_S, CHIME_DECAY_S, fs);
    envelope_init(&s->chime[1], CHIME_RISE_S, CHIME_DECAY_S, fs);
    s->chime_amp = db_amp(CHIME_LEVEL_DBFS);
    s->chime_wait = -1;
    /* Phases start at 0: the pulses are centred at 0.5, so the sound starts between two. */
    return s;
}

void audio_synth_destroy(audio_synth *s)
{
    free(s);
}

static bool finite_all(const audio_params *p)
{
    return isfinite(p->rotor_rad_s) && isfinite(p->rotor_nominal_rad_s) &&
           isfinite(p->thrust_ratio) && isfinite(p->airspeed_mps) &&
           isfinite(p->descent_rate_mps) && isfinite(p->inflow_ratio) &&
           isfinite(p->advance_ratio) && isfinite(p->engine_torque_ratio) &&
           isfinite(p->touchdown_sink_mps);
}

static double clamp(double x, double lo, double hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

/* 0 below lo, 1 above hi, smooth between. */
static double smoothstep(double x, double lo, double hi)
{
    const double t = clamp((x - lo) / (hi - lo), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

const char *audio_params_check(const audio_params *p)
{
    if (!finite_all(p)) return "a value that is not finite";
    if (p->rotor_rad_s < 0.0) return "rotor_rad_s below 0";
    if (!(p->rotor_nominal_rad_s > 0.0)) return "rotor_nominal_rad_s not above 0";
    if (p->blade_count < 1 || p->blade_count > 16) return "blade_count outside 1 to 16";
    return NULL;
}

int audio_synth_set_params(audio_synth *s, const audio_params *p)
{
    if (audio_params_check(p)) return -1;
    const double r = p->rotor_rad_s / p->rotor_nominal_rad_s;
    const double r2 = r * r;
    const double tw = clamp(p->thrust_ratio, 0.0, 3.0);
    const double q = clamp(p->engine_torque_ratio, 0.0, 2.0);
    const double lam = p->inflow_ratio / WAKE_INFLOW_WIDTH;
    const double wake = exp(-lam * lam) * smoothstep(fabs(p->advance_ratio), 0.03, 0.10);

    s->rotor_hz.target = p->rotor_rad_s / TWO_PI;
    s->blades.target = p->blade_count;
    s->rotor_lvl.target = r2 * (0.4 + 0.6 * tw);
    s->slap_lvl.target = tw * tw * r2 * (0.15 + 0.85 * wake);
    s->tail_lvl.target = r2 * (0.5 + 0.5 * fmin(q, 1.0));
    if (p->engine_failed) {
        s->engine_hz.target = 0.0;
        s->engine_hz.a = s->a_engine_spin;
        s->engine_on.target = 0.0;
        s->engine_on.a = s->a_engine_die;
    } else {
        s->engine_hz.target = s->engine_ratio * p->rotor_rad_s / TWO_PI;
        s->engine_hz.a = s->a_control;
        s->engine_on.target = 1.0;
        s->engine_on.a = s->a_engine_start;
    }
    s->engine_lvl.target = 0.45 + 0.55 * fmin(q, 1.2);
    s->wind_speed.target = fmin(hypot(p->airspeed_mps, p->descent_rate_mps), 2.0 * WIND_REF_MPS);
    s->horn_on.target = p->low_rotor ? 1.0 : 0.0;

    if (!s->started) {
        /* A render that starts mid-flight starts at the flight's sound, faded in. */
        smooth *all[] = {&s->rotor_hz,  &s->blades,    &s->rotor_lvl,  &s->slap_lvl,   &s->tail_lvl,
                         &s->engine_hz, &s->engine_on, &s->engine_lvl, &s->wind_speed, &s->horn_on};
        for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) smooth_jump(all[i]);
        s->start.target = 1.0;
        s->started = true;
    } else {
        if (p->touchdown_count > s->touchdown_count) {
            const double k = clamp(fabs(p->touchdown_sink_mps) / s->w_ref, 0.0, 2.0);
            envelope_trigger(&s->thump, s->thump_amp * k);
        }
        if (p->crash_count > s->crash_count) {
            envelope_trigger(&s->crash, s->crash_amp);
            envelope_trigger(&s->clank, s->crash_amp);
            envelope_trigger(&s->thump, s->crash_amp * 0.7);
        }
        if (p->chime_count > s->chime_count) { /* chimes at once sound as one */
            envelope_trigger(&s->chime[0], s->chime_amp);
            s->chime_wait = lround(CHIME_GAP_S * s->fs);
        }
    }
    s->touchdown_count = p->touchdown_count;
    s->crash_count = p->crash_count;
    s->chime_count = p->chime_count;
    return 0;
}

void audio_synth_render(audio_synth *s, float *out, size_t n)
{
    const double fs = s->fs, dt = 1.0 / fs;
    const unsigned src = s->sources;
    const double f_band = svf_f(NOISE_BAND_HZ, fs), q_band = 1.0 / NOISE_BAND_Q;
    const double f_crash = svf_f(CRASH_CORNER_HZ, fs), q_lp = 1.4142135623730951;
    const double rotor_mean = pulse_mean(ROTOR_PULSE_HALF_WIDTH);
    const double tail_mean = pulse_mean(TAIL_PULSE_HALF_WIDTH);
    const double engine_mean = ENGINE_PULSE_WIDTH / 60.0;
    for (size_t i = 0; i < n; i++) {
        if (!s->started) {
            smooth_next(&s->volume);
            out[i] = 0.0f;
            s->samples++;
            continue;
        }
        const double rotor_hz = smooth_next(&s->rotor_hz);
        const double blades = smooth_next(&s->blades);
        const double rotor_lvl = smooth_next(&s->rotor_lvl);
        const double slap_lvl = smooth_next(&s->slap_lvl);
        const double tail_lvl = smooth_next(&s->tail_lvl);
        const double engine_hz = smooth_next(&s->engine_hz);
        const double engine_on = smooth_next(&s->engine_on);
        const double engine_lvl = smooth_next(&s->engine_lvl);
        const double wind_speed = smooth_next(&s->wind_speed);
        const double horn_on = smooth_next(&s->horn_on);
        const double start = smooth_next(&s->start);
        const double volume = smooth_next(&s->volume);

        /* The noise bands run always, so that a source that starts finds them settled. */
        const double n1 = noise(&s->rng), n2 = noise(&s->rng);
        const double wind_fc = WIND_CORNER_HZ + WIND_CORNER_HZ_PER_MPS * wind_speed;
        svf_run(&s->wind, n1, svf_f(wind_fc, fs), q_lp);
        svf_run(&s->band, n2, f_band, q_band);
        svf_run(&s->crash_lp, n2, f_crash, q_lp);
        const double band = s->band.band * s->band_norm;

        double y = 0.0;

        /* Main rotor: loading pulse and swish, and the slap, per blade passage. */
        const double f_blade = clamp_hz(blades * rotor_hz, fs);
        s->ph_blade = wrap(s->ph_blade + f_blade * dt);
        const double u = s->ph_blade - 0.5;
        if (src & AUDIO_SOURCE_ROTOR) {
            const double p = pulse(u, ROTOR_PULSE_HALF_WIDTH);
            y += s->rotor_amp * rotor_lvl * (0.8 * (p - rotor_mean) + 0.07 * band * p);
        }
        if ((src & AUDIO_SOURCE_SLAP) && slap_lvl > 0.0) {
            const double w = fmin(SLAP_HALF_WIDTH_S * f_blade, 0.45);
            y += s->slap_amp * slap_lvl * n_pulse(u, w);
        }

        /* Tail rotor. */
        const double f_tail = clamp_hz(s->tail_blades * s->tail_ratio * rotor_hz, fs);
        s->ph_tail = wrap(s->ph_tail + f_tail * dt);
        if (src & AUDIO_SOURCE_TAIL)
            y += s->tail_amp * tail_lvl *
                 (pulse(s->ph_tail - 0.5, TAIL_PULSE_HALF_WIDTH) - tail_mean);

        /* Engine: one exhaust pulse per firing, cylinder by cylinder, and its crackle. */
        const double f_fire = clamp_hz(s->firings * engine_hz, fs);
        s->ph_fire += f_fire * dt;
        if (s->ph_fire >= 1.0) {
            s->ph_fire -= 1.0;
            s->cylinder = s->cylinder + 1 < s->cylinders ? s->cylinder + 1 : 0;
        }
        if ((src & AUDIO_SOURCE_ENGINE) && engine_on > 0.0) {
            const double yy = s->ph_fire / ENGINE_PULSE_WIDTH;
            double p = 0.0;
            if (yy < 1.0) {
                const double v = 1.0 - yy;
                p = 28.935 * yy * yy * v * v * v; /* y^2 (1-y)^3, peak 1 at y = 0.4 */
            }
            const double g = cylinder_gain[s->cylinder];
            y += s->engine_amp * engine_on * engine_lvl * g *
                 (0.75 * (p - engine_mean) + 0.08 * band * p);
        }

        /* Low-rotor horn: odd harmonics through the Chebyshev recurrence of one sin/cos. */
        s->ph_horn = wrap(s->ph_horn + s->horn_hz * dt);
        if ((src & AUDIO_SOURCE_HORN) && horn_on > 0.0) {
            const double x = TWO_PI * s->ph_horn;
            const double s1 = sin(x), c2 = 2.0 * cos(x);
            double sk_1 = 0.0, sk = s1, v = s1;
            for (int k = 2; k <= s->horn_harmonics; k++) {
                const double next = c2 * sk - sk_1;
                sk_1 = sk;
                sk = next;
                if (k & 1) v += sk / k;
            }
            y += s->horn_amp * horn_on * s->horn_norm * v;
        }

        /* Wind. */
        if (src & AUDIO_SOURCE_WIND) {
            const double vr = wind_speed / WIND_REF_MPS;
            const double lp = s->wind.low / sqrt(0.74 * fmin(wind_fc, fs / 6.0) / fs);
            y += s->wind_amp * vr * vr * lp / 3.0;
        }

        /* Touchdown thump and crash. */
        s->ph_thump = wrap(s->ph_thump + THUMP_HZ * dt);
        if (!envelope_idle(&s->thump)) {
            const double e = envelope_next(&s->thump);
            if (src & AUDIO_SOURCE_TOUCHDOWN)
                y += e * (0.75 * sin(TWO_PI * s->ph_thump) +
                          0.25 / 3.0 * s->crash_lp.low * s->crash_norm);
        }
        for (int k = 0; k < 4; k++) s->ph_clank[k] = wrap(s->ph_clank[k] + clank_hz[k] * dt);
        if (!envelope_idle(&s->crash)) {
            const double e = envelope_next(&s->crash);
            const double ec = envelope_next(&s->clank);
            if (src & AUDIO_SOURCE_CRASH) {
                double clank = 0.0;
                for (int k = 0; k < 4; k++) clank += clank_gain[k] * sin(TWO_PI * s->ph_clank[k]);
                y += 0.6 / 3.0 * e * s->crash_lp.low * s->crash_norm + 0.4 * ec * clank;
            }
        }

        /* The callout chime: two notes, the second CHIME_GAP_S after the first. */
        if (s->chime_wait >= 0 && s->chime_wait-- == 0)
            envelope_trigger(&s->chime[1], s->chime_amp);
        for (int k = 0; k < 2; k++) {
            s->ph_chime[k] = wrap(s->ph_chime[k] + (k ? CHIME_HZ_2 : CHIME_HZ_1) * dt);
            if (envelope_idle(&s->chime[k])) continue;
            const double e = envelope_next(&s->chime[k]);
            if (src & AUDIO_SOURCE_CHIME) y += e * sin(TWO_PI * s->ph_chime[k]);
        }

        out[i] = (float)(volume * limit(s->gain * start * y));
        s->samples++;
    }
}

void audio_synth_set_volume(audio_synth *s, double volume)
{
    if (!isfinite(volume)) return;
    s->volume.target = clamp(volume, 0.0, 1.0);
}

uint64_t audio_synth_samples(const audio_synth *s)
{
    return s->samples;
}

int audio_synth_sample_rate(const audio_synth *s)
{
    return (int)s->fs;
}
