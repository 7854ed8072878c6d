// input_limits.h: the limits input-sized allocations are checked against (--max-image-pixels,
// --max-table-memory), and the largest image file the reader takes under them. The bake's memory model
// (bake/memory_budget.h) predicts the rest from the same limits.
#pragma once

#include <cstdint>

namespace seamless::bake {

struct MemoryLimits {
    uint64_t max_image_pixels = 64ull << 20;  // --max-image-pixels: 64 Mi pixels (8192 x 8192)
    uint64_t max_table_bytes = 4ull << 30;    // --max-table-memory (MiB): the solver's tables together
};

// The largest image file load_image reads: 8 bytes for every pixel --max-image-pixels allows (an
// uncompressed 16-bit RGBA file) plus 16 MiB of metadata; saturating at UINT64_MAX.
inline uint64_t max_image_file_bytes(const MemoryLimits& limits) {
    const uint64_t metadata = 16ull << 20;
    const uint64_t pixels = limits.max_image_pixels > (UINT64_MAX - metadata) / 8 ? (UINT64_MAX - metadata) / 8 : limits.max_image_pixels;
    return pixels * 8 + metadata;
}

}  // namespace seamless::bake
