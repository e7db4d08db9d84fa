/* clock.h: the clocks of autorot, for timing and the window's real-time loop.
 *
 * Monotonic (CLOCK_MONOTONIC: never steps back when the system time is set), in seconds since
 * an arbitrary origin; only differences mean anything. The physics never reads it: flight time
 * is the fixed step times the steps taken. The processor-time clocks are for the benches: on a
 * shared machine a program's processor time is steadier than its wall time. Thread-safe, no
 * state.
 */
#ifndef AUTOROT_CLOCK_H
#define AUTOROT_CLOCK_H

double clock_monotonic_s(void);

/* Processor time (user + system) used so far by the whole process (all its threads), and by the
 * calling thread alone, s. */
double clock_process_cpu_s(void);
double clock_thread_cpu_s(void);

#endif
