// mesh_input.h: the one place that picks a mesh loader for a path.
#pragma once

#include "io/obj_mesh.h"

#include <string>

namespace seamless::bake {

// True for a path ending in .gltf or .glb (any letter case).
bool is_gltf_path(const std::string& path);

// glTF (gltf_mesh.h) for .gltf/.glb paths, Wavefront OBJ (obj_mesh.h) for every other path.
Mesh load_mesh(const std::string& path);

}  // namespace seamless::bake
