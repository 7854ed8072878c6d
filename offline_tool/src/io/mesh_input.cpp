// mesh_input.cpp: the loader dispatch of mesh_input.h.
#include "io/mesh_input.h"

#include "io/input_error.h"

#include "io/gltf_mesh.h"

#include <algorithm>
#include <cctype>

namespace seamless::bake {

namespace {

bool ends_with_lowercase(const std::string& path, const std::string& suffix) {
    if (path.size() < suffix.size()) return false;
    return std::equal(suffix.begin(), suffix.end(), path.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                      [](char s, char p) { return s == std::tolower(static_cast<unsigned char>(p)); });
}

}  // namespace

bool is_gltf_path(const std::string& path) { return ends_with_lowercase(path, ".gltf") || ends_with_lowercase(path, ".glb"); }

Mesh load_mesh(const std::string& path) {
    refuse_directory(path, "a mesh file");
    return is_gltf_path(path) ? load_gltf_mesh(path) : load_obj_mesh(path);
}

}  // namespace seamless::bake
