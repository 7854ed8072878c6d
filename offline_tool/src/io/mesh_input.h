// mesh_input.h: the one place that picks a mesh loader for a path.
#pragma once

#include "io/obj_mesh.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace seamless::bake {

// Whether `path` ends in `suffix` (lower case) in any letter case.
inline bool ends_with_lowercase(const std::string& path, const std::string& suffix) {
    if (path.size() < suffix.size()) return false;
    return std::equal(suffix.begin(), suffix.end(), path.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                      [](char s, char p) { return s == std::tolower(static_cast<unsigned char>(p)); });
}
// True for a path ending in .gltf or .glb (any letter case); is_mesh_path adds .obj. Inline, so that the
// image reader can name a swapped argument without linking the mesh loaders.
inline bool is_gltf_path(const std::string& path) { return ends_with_lowercase(path, ".gltf") || ends_with_lowercase(path, ".glb"); }
inline bool is_mesh_path(const std::string& path) { return is_gltf_path(path) || ends_with_lowercase(path, ".obj"); }

// glTF (gltf_mesh.h) for .gltf/.glb paths, Wavefront OBJ (obj_mesh.h) for every other path but one whose
// bytes or name show another format (refused with its name, docs/errors.md 2b).
Mesh load_mesh(const std::string& path);

}  // namespace seamless::bake
