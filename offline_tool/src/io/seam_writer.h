// seam_writer.h: encodes a baked transition as .seam bytes (docs/format.md: version 1.0, or 1.1 for a view
// that is not one of the three legacy ones).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

// A view R, mesh -> view coordinates (view = R p), row-major: rows screen-right, screen-up, towards the
// viewer, each a unit vector in mesh coordinates.
using SeamView = std::array<double, 9>;

// The legacy view along axis 0 x, 1 y or 2 z (META's view bits; seam_legacy_views of seam_format.h).
SeamView legacy_view(int axis);
// 0, 1 or 2 when `view` is exactly legacy_view of that axis, else -1.
int legacy_axis_of(const SeamView& view);

// Everything a .seam file stores. Sizes must agree: flat/target m*3, uvs m*2, assignment m, corners n*2,
// indices T*3, stagger empty or m. encode_seam asserts them (a caller bug, not bad input).
struct SeamContents {
    std::vector<float> flat;        // flat-state positions, mesh coordinates
    std::vector<float> target;      // target positions (the OBJ's v records)
    std::vector<float> uvs;         // assigned corner / image size, in [0, 1]
    std::vector<uint32_t> indices;  // triangles
    std::vector<uint32_t> assignment;
    std::vector<float> corners;     // pixels
    std::vector<float> stagger;     // optional per-vertex keys in [0, 1]
    std::vector<uint8_t> image;     // optional encoded image (PNG/JPEG bytes)
    double objective = 0, f1 = 0, f2 = 0, w1 = 0.5, w2 = 0.5;
    uint64_t seed = 0;
    uint32_t image_width = 1, image_height = 1;
    bool flip_y = true;
    SeamView view = legacy_view(2); // a legacy view: 1.0 bytes; any other rotation: 1.1 with VIEW
    std::string algorithm;     // at most 16 characters kept
    std::string tool_version;  // at most 16 characters kept
    bool quantize = false;     // QPOS instead of FLAT + TRGT
};

// Throws std::invalid_argument when contents.view is not a rotation (seam_view_problem), the reader's rule.
std::vector<uint8_t> encode_seam(const SeamContents& contents);

}  // namespace seamless::bake
