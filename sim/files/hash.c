/* hash.c: FNV-1a 64 (Fowler, Noll, Vo). */
#include "sim/files/hash.h"

/* One byte: the definition. */
#define FNV1A_BYTE(h, b) ((h) = ((h) ^ (b)) * HASH_FNV1A_PRIME)

uint64_t hash_fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    size_t i = 0;
    /* Eight bytes a turn of the loop: the same bytes in the same order, with half the
     * instructions of one a turn (the telemetry hash runs every physics step); the chain of
     * multiplies, one a byte, is the same either way. */
    for (; i + 8 <= n; i += 8) {
        FNV1A_BYTE(h, p[i]);
        FNV1A_BYTE(h, p[i + 1]);
        FNV1A_BYTE(h, p[i + 2]);
        FNV1A_BYTE(h, p[i + 3]);
        FNV1A_BYTE(h, p[i + 4]);
        FNV1A_BYTE(h, p[i + 5]);
        FNV1A_BYTE(h, p[i + 6]);
        FNV1A_BYTE(h, p[i + 7]);
    }
    for (; i < n; i++) FNV1A_BYTE(h, p[i]);
    return h;
}
