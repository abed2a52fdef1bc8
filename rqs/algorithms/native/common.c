/* The band test on one row of nodes, specialised per dtype so the compiler
 * vectorises it, and the growable buffer. */
#include <stdlib.h>

#include "kernels.h"

/* Locals and restrict: the byte stores may otherwise alias v and stop vectorisation. */
#define CLASSIFY(T)                                                       \
    {                                                                     \
        const T *restrict row = (const T *)v->data + start;               \
        uint8_t *restrict o = out;                                        \
        const T lo = (T)v->lo, hi = (T)v->hi;                             \
        const ptrdiff_t n = v->nx;                                        \
        uint8_t any = 0, all = 1;                                         \
        for (ptrdiff_t x = 0; x < n; x++) {                               \
            uint8_t b = (uint8_t)((row[x] >= lo) & (row[x] <= hi));       \
            o[x] = b;                                                     \
            any |= b;                                                     \
            all &= b;                                                     \
        }                                                                 \
        return all ? 1 : any ? 2 : 0;                                     \
    }

/* The band test is most of march's work on a large volume: where the compiler can,
 * it also builds an AVX2 copy, chosen at load time on processors that have it
 * (comparisons only, so the result is the same). */
#if defined(__GNUC__) && defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones)
__attribute__((target_clones("avx2", "default")))
#endif
#endif
int classify_row(const Volume *v, ptrdiff_t start, uint8_t *out)
{
    switch (v->dtype) {
    case T_U1: CLASSIFY(uint8_t)
    case T_I1: CLASSIFY(int8_t)
    case T_U2: CLASSIFY(uint16_t)
    case T_I2: CLASSIFY(int16_t)
    case T_U4: CLASSIFY(uint32_t)
    case T_I4: CLASSIFY(int32_t)
    case T_F4: CLASSIFY(float)
    default:   CLASSIFY(double)
    }
}

int buf_reserve(Buf *b, size_t extra)
{
    size_t cap = b->cap ? b->cap : 1 << 12;
    while (cap < b->n + extra)
        cap *= 2;
    if (cap == b->cap)
        return 0;
    char *p = realloc(b->p, cap);
    if (!p)
        return -1;
    b->p = p;
    b->cap = cap;
    return 0;
}
