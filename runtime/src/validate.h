// validate.h: the reader's whole-array checks, written so that the compiler vectorises them: each scans a
// fixed-size block without branches and only looks for the offending element in a block that has one.
// Arrays are read through memcpy, so any alignment is fine.
#ifndef SEAMLESS_VALIDATE_H
#define SEAMLESS_VALIDATE_H

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace seam_runtime {

constexpr uint64_t kValidateBlock = 64;  // elements per branch-free block

// Index of the first little-endian uint32 of p[0..count) that is >= limit, or count when there is none.
inline uint64_t first_index_at_least(const uint8_t* p, uint64_t count, uint32_t limit) {
    const auto at = [p](uint64_t i) {
        uint32_t v;
        memcpy(&v, p + i * 4, 4);
        return v;
    };
    uint64_t start = 0;
    for (; start + kValidateBlock <= count; start += kValidateBlock) {
        uint32_t largest = 0;
        for (uint64_t i = start; i < start + kValidateBlock; ++i) largest = at(i) > largest ? at(i) : largest;
        if (largest < limit) continue;
        for (uint64_t i = start;; ++i)
            if (at(i) >= limit) return i;
    }
    for (; start < count; ++start)
        if (at(start) >= limit) return start;
    return count;
}

// Whether v fails the check: not finite, or (Ranged) outside [lo, hi]. NaN fails both.
template <bool Ranged>
inline bool float_fails(float v, float lo, float hi) {
    return Ranged ? !((v >= lo) & (v <= hi)) : !(std::fabs(v) <= FLT_MAX);
}

// Index of the first float of p[0..count) that fails the check, or count when none does.
template <bool Ranged>
inline uint64_t first_bad_float(const uint8_t* p, uint64_t count, float lo = 0, float hi = 0) {
    const auto at = [p](uint64_t i) {
        float v;
        memcpy(&v, p + i * 4, 4);
        return v;
    };
    uint64_t start = 0;
    for (; start + kValidateBlock <= count; start += kValidateBlock) {
        int bad = 0;
        for (uint64_t i = start; i < start + kValidateBlock; ++i) bad |= float_fails<Ranged>(at(i), lo, hi);
        if (!bad) continue;
        for (uint64_t i = start;; ++i)
            if (float_fails<Ranged>(at(i), lo, hi)) return i;
    }
    for (; start < count; ++start)
        if (float_fails<Ranged>(at(start), lo, hi)) return start;
    return count;
}

// The box of two arrays of count finite xyz positions (count >= 1).
inline void position_bounds(const float* a, const float* b, uint64_t count, float lo[3], float hi[3]) {
    for (int axis = 0; axis < 3; ++axis) lo[axis] = hi[axis] = a[axis];
    const float* sets[2] = {a, b};
    for (const float* set : sets)
        for (uint64_t i = 0; i < count; ++i)
            for (int axis = 0; axis < 3; ++axis) {
                const float v = set[i * 3 + axis];  // finite: plain comparisons (no fminf), which vectorise
                lo[axis] = v < lo[axis] ? v : lo[axis];
                hi[axis] = v > hi[axis] ? v : hi[axis];
            }
}

}  // namespace seam_runtime

#endif
