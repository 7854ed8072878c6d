// seam_writer.h: encodes a baked transition as .seam bytes (docs/format.md: version 1.0, or 1.1 for a view
// that is not one of the three legacy ones).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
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

// The flat mapping (FMAP, docs/format.md): the flat position of a corner at pixel (x, y) is
// origin + x * x_axis + y * y_axis, in mesh coordinates, row by row: origin[3], x_axis[3], y_axis[3].
using FlatMap = std::array<double, 9>;

// The compact layout's streams (docs/format.md, "The compact layout"), as make_compact (seam_compact.h)
// encodes them; encode_seam lays them out.
struct SeamCompact {
    std::array<float, 3> origin{};       // target = origin + q * step, per axis
    float step = 0;
    std::vector<uint8_t> vertex_stream;  // meshoptimizer vertex codec: u16 q[3], u16 corner a vertex
    std::vector<uint8_t> index_stream;   // meshoptimizer index codec (version 1), 32-bit indices
    FlatMap flat_map{};
};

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
    // How the flat positions and UVs follow from each vertex's corner (the baker sets it): what the compact
    // layout stores instead of them.
    std::optional<FlatMap> flat_map;
    // Set (by make_compact): the compact layout, format 1.2: CVTX + CIDX + FMAP instead of FLAT, TRGT,
    // QPOS, UV00, TRIS and ASGN; `quantize` must then be false.
    std::optional<SeamCompact> compact;
};

// Throws std::invalid_argument when contents.view is not a rotation (seam_view_problem), the reader's rule.
std::vector<uint8_t> encode_seam(const SeamContents& contents);

}  // namespace seamless::bake
