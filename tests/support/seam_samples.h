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

// The rotation Rz(c) Ry(b) Rx(a) (radians about the mesh's x, then y, then z axis) as a .seam view R,
// row-major: for angles that are not multiples of 90 degrees an oblique view (a 1.1 file with VIEW).
inline bake::SeamView rotation_view(double a, double b, double c) {
    const double x[3][3] = {{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}};
    const double y[3][3] = {{std::cos(b), 0, std::sin(b)}, {0, 1, 0}, {-std::sin(b), 0, std::cos(b)}};
    const double z[3][3] = {{std::cos(c), -std::sin(c), 0}, {std::sin(c), std::cos(c), 0}, {0, 0, 1}};
    double yx[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) yx[i][j] = y[i][0] * x[0][j] + y[i][1] * x[1][j] + y[i][2] * x[2][j];
    bake::SeamView r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[static_cast<size_t>(i * 3 + j)] = z[i][0] * yx[0][j] + z[i][1] * yx[1][j] + z[i][2] * yx[2][j];
    return r;
}

}  // namespace seamless::testing
