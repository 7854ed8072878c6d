// obj_mesh.cpp: OBJ loading with tinyobjloader, then the checks vap.md needs (finite, indexed, non-empty).
#include "io/obj_mesh.h"

#include "io/input_error.h"
#include "seamless/seam_format.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace seamless::bake {

Mesh load_obj_mesh(const std::string& path) {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path, "cannot open the mesh file");
    probe.close();

    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = "";  // materials are not used; do not read .mtl files
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config)) {
        std::string error = reader.Error();
        while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) error.pop_back();
        throw InputError(path, "not a readable OBJ file: " + (error.empty() ? std::string("parse error") : error));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    Mesh mesh;
    const size_t count = attrib.vertices.size() / 3;
    if (count == 0) throw InputError(path, "the mesh has no vertices ('v' records)");
    if (count > SEAM_MAX_VERTICES)
        throw InputError(path, "the mesh has " + std::to_string(count) + " vertices, at most " +
                                   std::to_string(SEAM_MAX_VERTICES) + " are supported");
    mesh.positions.assign(attrib.vertices.begin(), attrib.vertices.end());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!std::isfinite(mesh.positions[i])) {
            std::ostringstream what;
            what << "vertex " << (i / 3 + 1) << " has a non-finite coordinate (" << mesh.positions[i] << ")";
            throw InputError(path, what.str());
        }
    }
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
        size_t at = 0;
        for (size_t face = 0; face < shape.mesh.num_face_vertices.size(); ++face) {
            const unsigned corners = shape.mesh.num_face_vertices[face];
            if (corners != 3) {
                at += corners;
                continue;  // a degenerate polygon tinyobjloader could not triangulate: skipped
            }
            for (unsigned k = 0; k < 3; ++k) {
                const int index = indices[at + k].vertex_index;
                if (index < 0 || static_cast<size_t>(index) >= count) {
                    throw InputError(path, "face " + std::to_string(face + 1) + " of '" + shape.name +
                                               "' refers to vertex " + std::to_string(index + 1) + ", the file has " +
                                               std::to_string(count));
                }
                mesh.indices.push_back(static_cast<uint32_t>(index));
            }
            at += 3;
        }
    }
    return mesh;
}

}  // namespace seamless::bake
