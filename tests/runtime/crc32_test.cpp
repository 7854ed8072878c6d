// The format's CRC-32 (seam_crc32, runtime/src/crc32.h): every path the CPU takes gives zlib's value, at
// every length and alignment, and continues across split buffers.
#include "crc32.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

// The definition, one bit at a time: the reference for the table and instruction paths.
uint32_t crc32_bitwise(uint32_t crc, const uint8_t* p, size_t n) {
    crc = ~crc;
    for (size_t i = 0; i < n; ++i) {
        crc ^= p[i];
        for (int k = 0; k < 8; ++k) crc = (crc & 1) ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
    }
    return ~crc;
}

std::vector<uint8_t> pseudo_random_bytes(size_t n) {
    std::vector<uint8_t> bytes(n);
    uint32_t x = 2463534242u;
    for (uint8_t& b : bytes) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        b = static_cast<uint8_t>(x);
    }
    return bytes;
}

TEST(Crc32, KnownValues) {
    EXPECT_EQ(seam_crc32(0, "123456789", 9), 0xCBF43926u);  // the CRC-32 check value
    EXPECT_EQ(seam_crc32(0, "", 0), 0u);
    EXPECT_EQ(seam_runtime::crc32_slice8(0, reinterpret_cast<const uint8_t*>("123456789"), 9), 0xCBF43926u);
    printf("CRC-32 path on this CPU: %s\n", seam_runtime::crc32_method());
}

TEST(Crc32, EveryLengthAndAlignmentAgreesWithTheDefinition) {
    const std::vector<uint8_t> bytes = pseudo_random_bytes(1200);
    for (size_t offset = 0; offset < 16; ++offset)
        for (size_t n = 0; n + offset <= 600; ++n) {
            const uint8_t* p = bytes.data() + offset;
            const uint32_t expected = crc32_bitwise(0x9E3779B9u, p, n);
            ASSERT_EQ(seam_crc32(0x9E3779B9u, p, n), expected) << "offset " << offset << " length " << n;
            ASSERT_EQ(seam_runtime::crc32_slice8(0x9E3779B9u, p, n), expected) << "offset " << offset << " length " << n;
        }
}

TEST(Crc32, ALargeBufferInPiecesEqualsItWhole) {
    const std::vector<uint8_t> bytes = pseudo_random_bytes(1 << 20);
    const uint32_t whole = seam_crc32(0, bytes.data(), bytes.size());
    EXPECT_EQ(whole, crc32_bitwise(0, bytes.data(), bytes.size()));
    uint32_t pieces = 0;
    for (size_t at = 0, step = 1; at < bytes.size(); at += step, step = step * 3 + 1)
        pieces = seam_crc32(pieces, bytes.data() + at, std::min(step, bytes.size() - at));
    EXPECT_EQ(pieces, whole);
}

}  // namespace
