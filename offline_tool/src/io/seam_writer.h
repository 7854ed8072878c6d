// seam_writer.h: encodes a baked transition as .seam bytes (docs/format.md, version 1.0).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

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
    int up_axis = 2;                // seen along 0 x, 1 y, 2 z (META's view flags)
    std::string algorithm;     // at most 16 characters kept
    std::string tool_version;  // at most 16 characters kept
    bool quantize = false;     // QPOS instead of FLAT + TRGT
};

std::vector<uint8_t> encode_seam(const SeamContents& contents);

}  // namespace seamless::bake
