// compact_seeds.cpp: compact_seeds (compact_seeds.h).
#include "compact_seeds.h"

#include "compact_fuzz_input.h"
#include "compact_samples.h"
#include "io/seam_compact.h"

#include <cstring>

namespace seamless::fuzz {
namespace {

// The counts and streams of a compact file of `c` (its corners and flat mapping replaced by the fuzz
// target's fixed ones, so that the seed decodes to the same arrays there).
std::vector<uint8_t> seed_of(bake::SeamContents c, int bits) {
    const size_t n = c.corners.size() / 2;
    c.flat_map = bake::FlatMap{};
    std::memcpy(c.flat_map->data(), kFuzzFlatMap, sizeof kFuzzFlatMap);
    c.image_width = c.image_height = 64;
    for (size_t k = 0; k < n; ++k) c.corners[2 * k] = static_cast<float>(k % 64), c.corners[2 * k + 1] = static_cast<float>(k / 64 % 64);
    for (size_t i = 0; i < c.assignment.size(); ++i) {
        const uint32_t k = c.assignment[i];
        bake::derived_flat(*c.flat_map, c.corners[2 * k], c.corners[2 * k + 1], &c.flat[3 * i]);
        bake::derived_uv(c.corners[2 * k], c.corners[2 * k + 1], 64, 64, &c.uvs[2 * i]);
    }
    const bake::SeamCompact k = *bake::make_compact(c, bits).contents.compact;
    std::vector<uint8_t> cvtx(SEAM_CVTX_HEADER_SIZE);
    std::memcpy(cvtx.data(), k.origin.data(), 12);
    std::memcpy(cvtx.data() + 12, &k.step, 4);
    cvtx.insert(cvtx.end(), k.vertex_stream.begin(), k.vertex_stream.end());
    return pack_compact_input(static_cast<uint32_t>(c.assignment.size()), static_cast<uint32_t>(c.indices.size() / 3),
                              static_cast<uint32_t>(n), cvtx, k.index_stream);
}

}  // namespace

std::vector<std::pair<std::string, std::vector<uint8_t>>> compact_seeds() {
    std::vector<std::pair<std::string, std::vector<uint8_t>>> seeds;
    for (int n : {2, 3, 5, 8, 17, 24})
        seeds.push_back({"grid" + std::to_string(n) + ".bin", seed_of(testing::mappable_grid_contents(n, 0.5f, 64), 14)});
    seeds.push_back({"grid12_bits8.bin", seed_of(testing::mappable_grid_contents(12, 0.5f, 64), 8)});
    seeds.push_back({"grid12_bits16.bin", seed_of(testing::mappable_grid_contents(12, 2.0f, 64), 16)});
    bake::SeamContents half = testing::mappable_grid_contents(10, 0.5f, 64);
    half.indices.resize(half.indices.size() / 2);  // the lower half in no triangle
    seeds.push_back({"unused_vertices.bin", seed_of(half, 14)});
    half.indices.clear();
    seeds.push_back({"no_triangles.bin", seed_of(half, 14)});
    return seeds;
}

}  // namespace seamless::fuzz
