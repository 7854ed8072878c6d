// obj_mesh.cpp: OBJ loading with tinyobjloader, then the checks vap.md needs (finite, indexed, non-empty).
#include "io/obj_mesh.h"

#include "io/input_error.h"
#include "seamless/seam_format.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace seamless::bake {

namespace {

// tinyobjloader reads "nan" and "inf" as numbers it then replaces, so a file with them would load as a
// silently different mesh. This pass over the raw `v` records refuses them, naming the line.
void check_vertex_records_finite(std::istream& in, const std::string& path) {
    std::string line;
    size_t line_number = 0, vertex = 0;
    while (std::getline(in, line)) {
        ++line_number;
        if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
        ++vertex;
        const char* p = line.c_str() + 2;
        for (int axis = 0; axis < 3; ++axis) {
            char* end = nullptr;
            const double value = std::strtod(p, &end);
            if (end == p) break;  // fewer than three numbers: tinyobjloader's concern
            if (!std::isfinite(value))
                throw InputError(path, "line " + std::to_string(line_number) + ": vertex " + std::to_string(vertex) +
                                           " has a non-finite coordinate");
            p = end;
        }
    }
}

}  // namespace

Mesh load_obj_mesh(const std::string& path) {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path, "cannot open the mesh file");
    check_vertex_records_finite(probe, path);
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
