/* clock.h: the one wall clock of autorot, for timing and the window's real-time loop.
 *
 * Monotonic (CLOCK_MONOTONIC: never steps back when the system time is set), in seconds since
 * an arbitrary origin; only differences mean anything. The physics never reads it: flight time
 * is the fixed step times the steps taken. Thread-safe, no state.
 */
#ifndef AUTOROT_CLOCK_H
#define AUTOROT_CLOCK_H

double clock_monotonic_s(void);

#endif
