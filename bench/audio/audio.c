/* bench/audio: what the sound costs. Renders 60 s of a scripted flight at 48 kHz in the live
 * shell's 512-sample blocks (cruise, the failure, the horn, a flare with slap, the touchdown,
 * the crash: every source sounding at some time; a new parameter block every 512 samples as
 * the SDL callback takes them) and prints its cost as a share of one core in real time
 * (budget, docs/performance.md: at most 2 %), with the thread's CPU time beside the wall time (the
 * CPU time is what the budget means and is less disturbed by other jobs). The floor, measured in
 * the same run over the same buffer: a bare sine oscillator (phase accumulation and sin() a
 * sample, as the cheapest useful synthesis), and the ratio to it. Best and median of 7 runs.
 *
 *   bench_audio [--seconds S]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "audio/synth.h"
#include "sim/model/units.h"

#define FS    48000
#define BLOCK 512
#define RUNS  7

typedef struct times {
    double wall, cpu;
} times;

static times now(void)
{
    struct timespec w, c;
    clock_gettime(CLOCK_MONOTONIC, &w);
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c);
    return (times){w.tv_sec + 1e-9 * w.tv_nsec, c.tv_sec + 1e-9 * c.tv_nsec};
}

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The flight's parameters at t seconds into a 60 s script (times scaled to the length). */
static void script(const heli_params *h, double t, double len, audio_params *p)
{
    const double x = t / len;
    audio_params_hover(p, h);
    p->airspeed_mps = 36.0 * (1.0 - 0.6 * x);
    p->advance_ratio = 0.17 * (1.0 - 0.6 * x);
    p->inflow_ratio = x < 0.2 ? 0.022 : -0.016 + 0.03 * (x > 0.8) * (x - 0.8) / 0.2;
    p->engine_failed = x >= 0.2;
    p->engine_torque_ratio = x < 0.2 ? 0.65 : 0.0;
    const double r = x < 0.2    ? 1.0
                     : x < 0.25 ? 1.0 - 2.0 * (x - 0.2)
                     : x < 0.8  ? 0.9 + 0.1 * (x - 0.25)
                                : 0.8;
    p->rotor_rad_s = r * h->rotor_speed_rad_s;
    p->thrust_ratio = x > 0.75 ? 1.3 : 1.0;
    p->descent_rate_mps = x < 0.2 ? 0.0 : 7.5;
    p->low_rotor = (x > 0.21 && x < 0.3) || x > 0.8;
    p->touchdown_count = x > 0.9;
    p->touchdown_sink_mps = 2.0;
    p->crash_count = x > 0.95;
}

int main(int argc, char **argv)
{
    double seconds = 60.0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
            seconds = atof(argv[++i]);
        } else {
            fprintf(stderr, "usage: bench_audio [--seconds S]\n");
            return 2;
        }
    }
    if (!(seconds >= 1.0 && seconds <= 3600.0)) {
        fprintf(stderr, "bench_audio: --seconds must be 1 to 3600\n");
        return 2;
    }
    heli_params h;
    heli_params_s58(&h);
    audio_synth_def d;
    audio_synth_def_default(&d, &h);
    const size_t n = (size_t)(seconds * FS);
    float *buf = malloc(n * sizeof *buf);
    if (!buf) return 1;
    double synth_cpu[RUNS], synth_wall[RUNS], floor_cpu[RUNS], floor_wall[RUNS];
    double sum = 0.0;
    for (int r = 0; r < RUNS; r++) {
        char err[256];
        audio_synth *s = audio_synth_create(&d, err, sizeof err);
        if (!s) {
            fprintf(stderr, "bench_audio: %s\n", err);
            return 1;
        }
        const times t0 = now();
        for (size_t pos = 0; pos < n; pos += BLOCK) {
            audio_params p;
            script(&h, (double)pos / FS, seconds, &p);
            audio_synth_set_params(s, &p);
            audio_synth_render(s, buf + pos, n - pos < BLOCK ? n - pos : BLOCK);
        }
        const times t1 = now();
        audio_synth_destroy(s);
        synth_wall[r] = t1.wall - t0.wall;
        synth_cpu[r] = t1.cpu - t0.cpu;
        for (size_t i = 0; i < n; i += 997) sum += buf[i];

        /* The floor: one sine, the rotor's blade passage, over the same buffer. */
        const times f0 = now();
        double ph = 0.0;
        const double inc = 15.93 / FS;
        for (size_t i = 0; i < n; i++) {
            ph += inc;
            if (ph >= 1.0) ph -= 1.0;
            buf[i] = (float)(0.25 * sin(2.0 * UNITS_PI * ph));
        }
        const times f1 = now();
        floor_wall[r] = f1.wall - f0.wall;
        floor_cpu[r] = f1.cpu - f0.cpu;
        for (size_t i = 0; i < n; i += 997) sum += buf[i];
    }
    double sc[RUNS], fc[RUNS];
    memcpy(sc, synth_cpu, sizeof sc);
    memcpy(fc, floor_cpu, sizeof fc);
    qsort(synth_cpu, RUNS, sizeof(double), cmp);
    qsort(synth_wall, RUNS, sizeof(double), cmp);
    qsort(floor_cpu, RUNS, sizeof(double), cmp);
    qsort(floor_wall, RUNS, sizeof(double), cmp);
    /* The ratio run by run (the same moment's load), then its median. */
    double ratio[RUNS];
    for (int r = 0; r < RUNS; r++) ratio[r] = sc[r] / fc[r];
    qsort(ratio, RUNS, sizeof(double), cmp);
    const double m = RUNS / 2;
    printf("audio: %.0f s of the S-58's scripted flight at %d Hz, blocks of %d samples, %d runs "
           "(checksum %.6f)\n",
           seconds, FS, BLOCK, RUNS, sum);
    printf("synth_cpu_ms_per_audio_s_best: %.3f\n", 1e3 * synth_cpu[0] / seconds);
    printf("synth_cpu_ms_per_audio_s_median: %.3f\n", 1e3 * synth_cpu[(int)m] / seconds);
    printf("synth_wall_ms_per_audio_s_median: %.3f\n", 1e3 * synth_wall[(int)m] / seconds);
    printf("synth_share_of_one_core_percent: %.3f (median CPU; budget 2)\n",
           100.0 * synth_cpu[(int)m] / seconds);
    printf("floor_cpu_ms_per_audio_s_median: %.3f (bare sine oscillator, same buffer)\n",
           1e3 * floor_cpu[(int)m] / seconds);
    printf("floor_wall_ms_per_audio_s_median: %.3f\n", 1e3 * floor_wall[(int)m] / seconds);
    printf("synth_over_floor_median: %.2f\n", ratio[(int)m]);
    printf("budget_share_of_one_core_percent: 2\n");
    free(buf);
    return 0;
}
