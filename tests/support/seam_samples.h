// seam_samples.h: small transitions for the tests, built as SeamContents for seamless::bake::encode_seam.
#pragma once

#include "io/seam_writer.h"

#include <cmath>
#include <cstdint>

namespace seamless::testing {

// A quad of 4 vertices and 2 triangles over 3 corners of a 64 x 64 image, every metadata field set.
inline bake::SeamContents quad_contents() {
    bake::SeamContents c;
    c.target = {0, 0, 0, 1, 0, 0, 1, 1, 0.5f, 0, 1, 0.25f};
    c.flat = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    c.uvs = {0, 1, 1, 1, 1, 0, 0, 0};
    c.indices = {0, 1, 2, 0, 2, 3};
    c.assignment = {0, 1, 2, 2};
    c.corners = {0, 64, 64, 64, 64, 0};
    c.objective = 0.25;
    c.f1 = 1.5;
    c.f2 = 0.75;
    c.seed = 42;
    c.image_width = 64;
    c.image_height = 64;
    c.algorithm = "ls-best";
    c.tool_version = "0.1.0";
    return c;
}

// An n x n grid over [-2, 2]^2: flat at z = 0, the target the height field
// amplitude * sin(u * frequency_u) * cos(v * frequency_v), UVs across an image_size^2 image, one corner.
inline bake::SeamContents grid_contents(int n, float amplitude, float frequency_u, float frequency_v, uint32_t image_size) {
    bake::SeamContents c;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float u = static_cast<float>(x) / (n - 1), v = static_cast<float>(y) / (n - 1);
            c.flat.insert(c.flat.end(), {u * 4 - 2, 2 - v * 4, 0});
            c.target.insert(c.target.end(), {u * 4 - 2, 2 - v * 4, amplitude * std::sin(u * frequency_u) * std::cos(v * frequency_v)});
            c.uvs.insert(c.uvs.end(), {u, v});
            c.assignment.push_back(0);
        }
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const uint32_t a = y * n + x, b = a + 1, d = a + n, e = d + 1;
            c.indices.insert(c.indices.end(), {a, d, b, b, d, e});
        }
    c.corners = {0, 0};
    c.image_width = c.image_height = image_size;
    return c;
}

}  // namespace seamless::testing
