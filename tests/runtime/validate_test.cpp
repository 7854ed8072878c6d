// The reader's whole-array checks (runtime/src/validate.h) work on float bits in integer arithmetic; here
// they are held to the float definitions they replace, on every class of value: signed zeros, denormals,
// the largest finite values, infinities and NaNs of either sign and any payload, in and out of [0, 1].
#include "validate.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace {

float from_bits(uint32_t bits) {
    float v;
    memcpy(&v, &bits, 4);
    return v;
}

uint32_t bits_of(float v) {
    uint32_t bits;
    memcpy(&bits, &v, 4);
    return bits;
}

// Every float the checks could meet at an edge, plus a sweep of bit patterns across the whole range.
std::vector<float> edge_values() {
    std::vector<float> values = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, FLT_MIN, -FLT_MIN, FLT_MAX, -FLT_MAX,
                                 std::nextafter(1.0f, 2.0f), std::nextafter(1.0f, 0.0f), std::nextafter(0.0f, 1.0f),
                                 std::nextafter(-0.0f, -1.0f), from_bits(0x00000001u), from_bits(0x807FFFFFu),
                                 std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                                 from_bits(0x7FC00000u), from_bits(0xFFC00000u), from_bits(0x7F800001u),
                                 from_bits(0xFF800001u), from_bits(0x7FFFFFFFu), from_bits(0xFFFFFFFFu)};
    for (uint64_t bits = 0; bits <= 0xFFFFFFFFull; bits += 0x00F0F0F1ull) values.push_back(from_bits(static_cast<uint32_t>(bits)));
    return values;
}

TEST(Validate, TheBitChecksAreTheFloatChecks) {
    const std::vector<float> values = edge_values();
    const float ranges[][2] = {{0.0f, 1.0f}, {-0.0f, 1.0f}, {-1.0f, 0.0f}, {0.25f, 0.5f}, {-FLT_MAX, FLT_MAX}, {1.0f, 1.0f}};
    for (float v : values) {
        const uint8_t* p = reinterpret_cast<const uint8_t*>(&v);
        const bool finite = std::fabs(v) <= FLT_MAX;
        EXPECT_EQ(seam_runtime::first_bad_float(p, 1, seam_runtime::FloatCheck()), finite ? 1u : 0u) << "bits " << std::hex << bits_of(v);
        for (const auto& range : ranges) {
            const bool inside = v >= range[0] && v <= range[1];  // false for NaN
            EXPECT_EQ(seam_runtime::first_bad_float(p, 1, seam_runtime::FloatCheck(range[0], range[1])), inside ? 1u : 0u)
                << "bits " << std::hex << bits_of(v) << " in [" << range[0] << ", " << range[1] << "]";
        }
    }
}

TEST(Validate, TheFirstBadFloatIsFoundInEveryBlockPosition) {
    // Blocks of 64 are scanned without branches: a bad value must be found at any index, first one first.
    for (size_t count : {1u, 63u, 64u, 65u, 200u}) {
        for (size_t bad = 0; bad < count; bad += 7) {
            std::vector<float> values(count, 0.5f);
            values[bad] = -0.25f;
            if (bad + 3 < count) values[bad + 3] = NAN;
            const uint8_t* p = reinterpret_cast<const uint8_t*>(values.data());
            EXPECT_EQ(seam_runtime::first_bad_float(p, count, seam_runtime::FloatCheck(0.0f, 1.0f)), bad);
            EXPECT_EQ(seam_runtime::first_bad_float(p, count, seam_runtime::FloatCheck()), bad + 3 < count ? bad + 3 : count);
        }
    }
}

TEST(Validate, PositionBoundsAreTheFloatMinimaAndMaxima) {
    // Finite values only (the reader checks them first), signed zeros among them.
    std::vector<float> finite;
    for (float v : edge_values())
        if (std::fabs(v) <= FLT_MAX) finite.push_back(v);
    const size_t count = finite.size() / 3;
    const float* a = finite.data();
    std::vector<float> b(finite.rbegin(), finite.rbegin() + static_cast<long>(count * 3));
    float lo[3], hi[3];
    seam_runtime::position_bounds(a, b.data(), count, lo, hi);
    for (int axis = 0; axis < 3; ++axis) {
        float want_lo = a[axis], want_hi = a[axis];
        for (const float* set : {a, static_cast<const float*>(b.data())})
            for (size_t i = 0; i < count; ++i) want_lo = std::fmin(want_lo, set[i * 3 + axis]), want_hi = std::fmax(want_hi, set[i * 3 + axis]);
        EXPECT_EQ(lo[axis], want_lo);
        EXPECT_EQ(hi[axis], want_hi);
    }
    // A zero bound is +0 whatever the zeros' signs.
    const float zeros[6] = {-0.0f, 0.0f, -0.0f, -0.0f, -0.0f, 0.0f};
    seam_runtime::position_bounds(zeros, zeros + 3, 1, lo, hi);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_FALSE(std::signbit(lo[axis]));
        EXPECT_FALSE(std::signbit(hi[axis]));
    }
}

}  // namespace
