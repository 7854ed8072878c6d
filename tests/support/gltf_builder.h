// gltf_builder.h: writes glTF 2.0 test files of any shape, good or bad: the test fills the JSON document
// (meshes, nodes, scenes, extensions) and adds binary data through the helpers, then writes the file as
// .glb, as .gltf with a data-URI buffer, or as .gltf with an external .bin. Nothing is validated here, so
// tests can make files that break any rule.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace seamless::testing {

enum class GltfStorage { Glb, DataUri, ExternalBin };

// glTF component type codes.
constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;

class GltfBuilder {
public:
    GltfBuilder();

    nlohmann::json doc;           // starts as {"asset": {"version": "2.0"}}
    std::vector<uint8_t> bin;     // buffer 0's bytes

    // Appends `bytes` to buffer 0 (4-byte aligned) as a new buffer view; returns its index.
    int view(const void* bytes, size_t size, int byte_stride = 0);
    // A buffer view of `values` and an accessor of `type` ("SCALAR", "VEC3", ...) over it.
    template <typename T>
    int accessor(const std::vector<T>& values, int component_type, const std::string& type, bool normalized = false) {
        const int components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
        const int v = view(values.data(), values.size() * sizeof(T));
        return add_accessor(v, component_type, values.size() / static_cast<size_t>(components), type, normalized);
    }
    int add_accessor(int view, int component_type, size_t count, const std::string& type, bool normalized = false);
    // Float positions (min/max written, as the spec asks), 3 per vertex.
    int positions(const std::vector<float>& xyz);
    // Indices converted to `component_type` (kUnsignedByte, kUnsignedShort or kUnsignedInt).
    int indices(const std::vector<uint32_t>& values, int component_type);
    // A mesh of one primitive; returns the mesh index. mode -1: no "mode" (TRIANGLES), indices -1: none.
    int mesh(int position_accessor, int index_accessor, int mode = -1);
    // A node placing `mesh` (-1: none), added to the node list; returns its index.
    int node(int mesh, const nlohmann::json& extra = nlohmann::json::object());
    // One scene of `nodes`, made the default.
    void scene(const std::vector<int>& nodes);

    // Writes the file with `bin` as buffer 0 (other entries of doc["buffers"] are kept); for ExternalBin
    // also `path` with .bin instead of its extension.
    void write(const std::string& path, GltfStorage storage) const;
    // The .glb bytes.
    std::vector<uint8_t> glb() const;
    // The .gltf text with buffer 0 as a data URI.
    std::string gltf_json() const;
};

}  // namespace seamless::testing
