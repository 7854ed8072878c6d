// gltf_quantized.h: the geometry of a compressed glTF export (--gltf-compress meshopt, docs/gltf.md):
// KHR_mesh_quantization attributes, every vertex stream and the triangles encoded with
// EXT_meshopt_compression. The vertices stay in the .seam's order, one glTF vertex per .seam vertex (none
// merged: the flat state's coincident vertices differ in their morph target).
#pragma once

#include "io/gltf_buffer.h"
#include "io/gltf_writer.h"

#include <cstdint>
#include <vector>

namespace seamless::bake {

// Mantissa bits of the morph target's normal deltas (meshoptimizer's exponential filter).
constexpr int kGltfNormalDeltaBits = 8;

// One grid for both states: a coordinate is origin + step * q, q an integer in [0, 2^bits - 1], step the
// largest side L of the box that holds the flat and the target positions over 2^bits - 1 (1 when L is 0).
// Rounding to it moves a coordinate by at most step / 2 = L / (2 (2^bits - 1)), in either state.
struct GltfPositionGrid {
    double origin[3] = {0, 0, 0};
    double step = 1;
};
GltfPositionGrid gltf_position_grid(const SeamContents& s, int bits);

// The flat state's normal (unit) and the target state's per-vertex normals, 3 floats a vertex.
struct GltfNormals {
    float flat[3] = {0, 0, 1};
    std::vector<float> target;
};

// Adds to `primitive` POSITION (UNSIGNED_SHORT grid coordinates of the flat state), NORMAL (SHORT
// normalised), TEXCOORD_0 (UNSIGNED_SHORT normalised), the morph target's POSITION (SHORT grid deltas,
// target - flat) and NORMAL (FLOAT deltas through the exponential filter, from the NORMAL as stored), and
// the triangles; sets `node`'s translation and uniform scale to the grid's origin and step.
void add_quantized_geometry(const SeamContents& s, const GltfNormals& normals, int bits, BufferBuilder* buffer,
                            tinygltf::Primitive* primitive, tinygltf::Node* node);

}  // namespace seamless::bake
