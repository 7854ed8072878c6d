// gltf_hostile.h: hostile glTF files, made by the tests rather than committed (docs/errors.md, "glTF
// input"): JSON nested deeper than any parser's stack, EXT_meshopt_compression views that declare more than
// their streams or the loader's limits hold, and edits of a GLB's JSON for any other case.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace seamless::testing {

// A .gltf of one triangle (in a data URI) whose node's extras are the JSON text `extras`, as it is (no
// JSON library could write 20,000 levels: its writer recurses once per level).
std::string triangle_gltf_with_extras(const std::string& extras);
// The same triangle and extras as a .glb.
std::vector<uint8_t> triangle_glb_with_extras(const std::string& extras);
// `levels` nested arrays, [[[...]]]: 20,000 levels in a triangle's extras make a 41 KB .gltf, which
// overflowed the stack of the JSON parser before it was refused.
std::string nested_arrays(size_t levels);

// One EXT_meshopt_compression view (mode ATTRIBUTES, no filter): `count` elements of `stride` bytes
// decoded from `stream`.
struct MeshoptView {
    size_t count, stride;
    std::vector<uint8_t> stream;
};
// A GLB with one mesh whose primitive k takes as POSITION 3 float VEC3 elements of view k (views[k]:
// its compressed bytes in the BIN chunk, its own fallback buffer holding nothing, as gltfpack writes
// them).
std::vector<uint8_t> meshopt_views_glb(const std::vector<MeshoptView>& views);
// The stream meshoptimizer's vertex codec (version 0) decodes to `count` elements of `stride` zero bytes,
// and the shortest one it decodes to them: a header byte, a 2-bit group header of 0 (all deltas zero)
// for every 16 vertices of a block for every byte of the stride, a tail of zeros. About count * stride / 64
// bytes.
std::vector<uint8_t> meshopt_zero_stream(size_t count, size_t stride);

// The GLB `glb` with its JSON chunk passed through `edit` (its BIN chunk kept).
std::vector<uint8_t> edit_glb_json(const std::vector<uint8_t>& glb, const std::function<void(nlohmann::json&)>& edit);

}  // namespace seamless::testing
