// mesh_input.cpp: the loader dispatch of mesh_input.h.
#include "io/mesh_input.h"

#include "io/input_error.h"

#include "io/gltf_mesh.h"
#include "io/image_header.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace seamless::bake {

Mesh load_mesh(const std::string& path) {
    refuse_directory(path, "a mesh file");
    // An image or a transition file where the mesh belongs (the arguments swapped, most likely) is named
    // for what it is; the OBJ reader would only say it has no vertices. Regular files only: a pipe's bytes
    // read here would be gone for the loader.
    std::error_code error;
    std::vector<uint8_t> start;
    if (std::filesystem::is_regular_file(path, error)) {
        start.resize(64 * 1024);
        std::ifstream file(path, std::ios::binary);
        file.read(reinterpret_cast<char*>(start.data()), static_cast<std::streamsize>(start.size()));
        start.resize(static_cast<size_t>(file.gcount()));
    }
    ImageHeader header;
    std::string problem;
    if (read_image_header(start.data(), start.size(), &header, &problem))
        throw InputError(path, std::string("this is a ") + image_format_name(header.format) +
                                   " image, not a mesh: the image comes first (seamless-bake IMAGE MESH -o OUT.seam)");
    if (start.size() >= 4 && std::memcmp(start.data(), "SEAM", 4) == 0)
        throw InputError(path, "this is a .seam transition file, not a mesh (seamless-bake IMAGE MESH -o OUT.seam)");
    return is_gltf_path(path) ? load_gltf_mesh(path) : load_obj_mesh(path);
}

}  // namespace seamless::bake
