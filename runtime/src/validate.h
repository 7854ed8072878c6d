// validate.h: the reader's whole-array checks, written so that the compiler vectorises them: each scans a
// fixed-size block without branches and only looks for the offending element in a block that has one.
// Arrays are read through memcpy, so any alignment is fine.
#ifndef SEAMLESS_VALIDATE_H
#define SEAMLESS_VALIDATE_H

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

// Floats are checked and compared through their bits, in integer arithmetic only: exact, as fast as float
// compares on a device, and far faster where float compares are emulated (qemu runs each as a call).
// order_key maps a float's bits to an int32 whose order is the floats' (-0 just below +0; NaNs beyond the
// infinities, on their sign's side).
inline int32_t order_key(uint32_t bits) { return static_cast<int32_t>(bits ^ (static_cast<uint32_t>(static_cast<int32_t>(bits) >> 31) >> 1)); }
inline float from_order_key(int32_t key) {
    const uint32_t bits = static_cast<uint32_t>(key) ^ (static_cast<uint32_t>(key >> 31) >> 1);
    float v;
    memcpy(&v, &bits, 4);
    return v;
}
inline bool bits_not_finite(uint32_t bits) { return (bits & 0x7F800000u) == 0x7F800000u; }

// The check of first_bad_float: not finite or, when ranged, outside [lo, hi] (lo <= hi, both finite).
struct FloatCheck {
    bool ranged = false;
    int32_t lo_key = 0, hi_key = 0;  // keys of lo and hi, with -0 and +0 both in range when a bound is 0
    FloatCheck() = default;
    FloatCheck(float lo, float hi) : ranged(true) {
        uint32_t lo_bits, hi_bits;
        memcpy(&lo_bits, &lo, 4);
        memcpy(&hi_bits, &hi, 4);
        lo_key = lo == 0 ? order_key(0x80000000u) : order_key(lo_bits);
        hi_key = hi == 0 ? order_key(0u) : order_key(hi_bits);
    }
    // NaN fails both: its key lies beyond the infinities'.
    bool fails(uint32_t bits) const {
        if (!ranged) return bits_not_finite(bits);
        const int32_t key = order_key(bits);
        return (key < lo_key) | (key > hi_key);
    }
};

// Index of the first float of p[0..count) that fails `check`, or count when none does.
inline uint64_t first_bad_float(const uint8_t* p, uint64_t count, const FloatCheck& check) {
    const auto at = [p](uint64_t i) {
        uint32_t v;
        memcpy(&v, p + i * 4, 4);
        return v;
    };
    uint64_t start = 0;
    for (; start + kValidateBlock <= count; start += kValidateBlock) {
        int bad = 0;
        for (uint64_t i = start; i < start + kValidateBlock; ++i) bad |= check.fails(at(i));
        if (!bad) continue;
        for (uint64_t i = start;; ++i)
            if (check.fails(at(i))) return i;
    }
    for (; start < count; ++start)
        if (check.fails(at(start))) return start;
    return count;
}

// The box of two arrays of count finite xyz positions (count >= 1), a zero bound as +0.
inline void position_bounds(const float* a, const float* b, uint64_t count, float lo[3], float hi[3]) {
    int32_t lo_key[3], hi_key[3];
    for (int axis = 0; axis < 3; ++axis) {
        uint32_t bits;
        memcpy(&bits, &a[axis], 4);
        lo_key[axis] = hi_key[axis] = order_key(bits);
    }
    const float* sets[2] = {a, b};
    for (const float* set : sets)
        for (uint64_t i = 0; i < count; ++i)
            for (int axis = 0; axis < 3; ++axis) {
                uint32_t bits;
                memcpy(&bits, &set[i * 3 + axis], 4);
                const int32_t key = order_key(bits);
                lo_key[axis] = key < lo_key[axis] ? key : lo_key[axis];
                hi_key[axis] = key > hi_key[axis] ? key : hi_key[axis];
            }
    for (int axis = 0; axis < 3; ++axis) {
        lo[axis] = from_order_key(lo_key[axis]) + 0.0f;  // + 0: -0 becomes +0
        hi[axis] = from_order_key(hi_key[axis]) + 0.0f;
    }
}

}  // namespace seam_runtime

#endif
