// mesh.h: the mesh every reader makes (obj_mesh.h, gltf_mesh.h) and the bake takes, whatever its file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

// The largest coordinate magnitude a mesh may have (OBJ and glTF alike): the renderer's float matrices
// scale by about 1 / the mesh's extent, which beyond this leaves the normal floats (a 1e38 cube drew
// nothing); below FLT_MAX, so a .seam file stores every accepted coordinate.
constexpr double kLargestCoordinate = 1e36;
// How an error message names that limit.
inline const char* kLargestCoordinateText = "beyond +-1e36, the largest coordinate the renderer can draw";

// What a glTF loader held while it read a file (gltf_mesh.cpp), for the bake's memory prediction
// (memory_budget.h, gltf_load_bytes): all zero for an OBJ.
struct MeshLoadSize {
    uint64_t file_bytes = 0;       // the .gltf or .glb, read whole
    uint64_t json_bytes = 0;       // its JSON text (the whole .gltf, a GLB's JSON chunk)
    uint64_t json_values = 0;      // counted by the flat scan (gltf_json_checks.h)
    uint64_t json_members = 0;     // object members, the same
    uint64_t objects = 0;          // scenes, nodes, meshes, primitives, accessors, buffer views and buffers
    uint64_t external_bytes = 0;   // the external buffer files read
    uint64_t decoded_bytes = 0;    // EXT_meshopt_compression views, as declared (checked before decoding)
    uint64_t positions_read = 0;   // the positions of every primitive read (accessors or Draco)
    uint64_t vertices = 0;         // the mesh's vertices once they were welded
    uint64_t indices_read = 0;     // their triangles' indices
};

struct Mesh {
    // x y z per vertex (what docs/vap.md calls V): an OBJ's `v` records in file order, a glTF's welded
    // vertices (gltf_mesh.h).
    std::vector<double> positions;
    std::vector<uint32_t> indices;  // faces triangulated, 3 per triangle, 0-based, each < vertex_count()
    size_t welded_vertices = 0;  // glTF: vertices merged into an equal position of the same primitive
    size_t unused_vertices = 0;  // glTF: vertices no triangle refers to (dropped)
    std::vector<std::string> side_files;  // glTF: the other files it was read from (external buffers)
    MeshLoadSize load_size;  // glTF: what loading it took
    size_t vertex_count() const { return positions.size() / 3; }
    size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace seamless::bake
