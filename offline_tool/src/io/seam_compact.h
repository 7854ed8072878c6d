// seam_compact.h: the compact layout of .seam (docs/format.md, "The compact layout"): vertices and triangles
// reordered for compression (meshoptimizer), target positions quantised on one grid, and the streams
// encoded with meshoptimizer's vertex and index codecs. encode_seam then writes the result.
#pragma once

#include "io/seam_writer.h"

#include <cstdint>
#include <vector>

namespace seamless::bake {

// The grid step is the target box's largest side L / (2^position_bits - 1); a coordinate's error is at most
// half a step, a position's at most sqrt(3) / 2 steps: below L / 4096 for position_bits >= 13.
constexpr int kDefaultPositionBits = 14;

// How far the derived flat positions and UVs may be from the given ones, in pixels of the image
// (docs/format.md): the float rounding of CORN's corners, far below half a pixel.
constexpr double kFlatTolerancePixels = 1e-3;

struct CompactResult {
    // The transition exactly as the reader returns it (docs/format.md): in the compact file's vertex order
    // (every per-vertex array permuted), the triangles remapped as the index codec decodes them (it may
    // rotate a triangle's corners, keeping its winding), the targets quantised, the flat positions and UVs
    // derived from the corners; `compact` is set.
    SeamContents contents;
    std::vector<uint32_t> order;  // order[i]: the input index of vertex i
};

// Throws std::invalid_argument when `c` cannot be stored compactly: no flat_map, quantize set, more than
// 65,536 corners, position_bits outside [8, 16], or a flat position or UV that is not, within
// kFlatTolerancePixels, what FMAP and the UV rule give for the vertex's corner.
CompactResult make_compact(const SeamContents& c, int position_bits = kDefaultPositionBits);

// The flat position and UV the reader derives for a corner at pixel (x, y) (docs/format.md): the one
// definition the encoder's check and the tests use.
void derived_flat(const FlatMap& map, float x, float y, float out[3]);
void derived_uv(float x, float y, uint32_t width, uint32_t height, float out[2]);

}  // namespace seamless::bake
