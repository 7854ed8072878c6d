// gltf_draco.h: the geometry of a KHR_draco_mesh_compression primitive, decoded through Draco. Part of the
// glTF loader (gltf_mesh.cpp); bad data throws InputError naming the file and the primitive.
#pragma once

#include "io/gltf_accessors.h"

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

struct PrimitiveGeometry {
    std::vector<double> positions;   // x y z per vertex, in the primitive's own coordinates
    std::vector<uint32_t> triangles; // 3 per triangle, each < positions.size() / 3
};

// Decodes the Draco stream that `extension` (the primitive's KHR_draco_mesh_compression object) names:
// its POSITION attribute and its triangles. `what` names the primitive in messages.
PrimitiveGeometry decode_draco_primitive(const tinygltf::Value& extension, AccessorReader& reader,
                                         const std::string& path, const std::string& what);

}  // namespace seamless::bake
