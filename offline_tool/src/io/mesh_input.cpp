// mesh_input.cpp: the loader dispatch of mesh_input.h.
#include "io/mesh_input.h"

#include "io/input_error.h"

#include "io/gltf_mesh.h"
#include "io/image_header.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace seamless::bake {
namespace {

bool starts_with(const std::vector<uint8_t>& bytes, const char* prefix) {
    const size_t n = std::strlen(prefix);
    return bytes.size() >= n && std::memcmp(bytes.data(), prefix, n) == 0;
}
bool contains(const std::vector<uint8_t>& bytes, const char* text) {
    const size_t n = std::strlen(text);
    return std::search(bytes.begin(), bytes.end(), text, text + n) != bytes.end();
}

// The name of a mesh format the baker does not read, from the file's first bytes (`start`) or, for formats
// without a signature (binary STL, 3DS), its extension; NULL otherwise. The OBJ reader would take such a
// file for an OBJ with no vertices.
const char* foreign_mesh_format(const std::string& path, const std::vector<uint8_t>& start) {
    if (starts_with(start, "ply\n") || starts_with(start, "ply\r\n")) return "PLY";
    if (starts_with(start, "Kaydara FBX Binary") || starts_with(start, "; FBX")) return "FBX";
    if (starts_with(start, "BLENDER")) return "Blender (.blend)";
    if (starts_with(start, "PXR-USDC") || (starts_with(start, "#usda"))) return "USD";
    if (starts_with(start, "<?xml") && contains(start, "<COLLADA")) return "COLLADA (.dae)";
    if (starts_with(start, "solid") && contains(start, "facet")) return "STL";  // ASCII STL; binary STL has no signature
    // By the name only when the bytes hold no OBJ vertex record: an OBJ under another name is read.
    if (starts_with(start, "v ") || contains(start, "\nv ")) return nullptr;
    for (const char* extension : {".stl", ".ply", ".fbx", ".dae", ".3ds", ".blend", ".usd", ".usda", ".usdc", ".usdz", ".abc", ".x3d", ".wrl"})
        if (ends_with_lowercase(path, extension)) return extension;
    return nullptr;
}

}  // namespace

Mesh load_mesh(const std::string& path) {
    refuse_directory(path, "a mesh file");
    // An image or a transition file where the mesh belongs (the arguments swapped, most likely), or a mesh
    // in a format the baker does not read, is named for what it is; the OBJ reader would only say it has
    // no vertices. Regular files only: a pipe's bytes read here would be gone for the loader.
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
    if (starts_with(start, "SEAM"))
        throw InputError(path, "this is a .seam transition file, not a mesh (seamless-bake IMAGE MESH -o OUT.seam)");
    if (is_gltf_path(path)) return load_gltf_mesh(path);
    if (starts_with(start, "glTF"))
        throw InputError(path, "this is a binary glTF file; name it .glb (seamless-bake reads glTF by its extension)");
    if (const char* format = foreign_mesh_format(path, start))
        throw InputError(path, std::string(format) + " meshes are not read: seamless-bake reads Wavefront OBJ (.obj) and glTF 2.0 "
                               "(.gltf, .glb); export or convert the mesh to one of those (Blender: File > Export)");
    return load_obj_mesh(path);
}

}  // namespace seamless::bake
