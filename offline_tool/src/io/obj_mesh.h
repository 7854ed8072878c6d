// obj_mesh.h: Wavefront OBJ input through tinyobjloader.
#pragma once

#include "io/mesh.h"

#include <string>

namespace seamless::bake {

// Loads `path`. Throws InputError (naming the path) for a missing or unreadable file, a parse error, no
// vertices, a non-finite coordinate or one beyond kLargestCoordinate, a face index outside the vertex
// list, or more vertices than a .seam file holds.
Mesh load_obj_mesh(const std::string& path);

}  // namespace seamless::bake
