// gltf_mesh.h: glTF 2.0 input (.gltf with embedded, data-URI or external buffers, .glb) through tinygltf.
#pragma once

#include "io/mesh.h"
#include "io/tinygltf.h"

#include <string>

namespace seamless::bake {

// Loads the triangles of every mesh primitive placed by the default scene (the first scene when none is
// named default; every root node when the file has no scene), node transforms applied, in scene order:
// - TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN primitives, with or without indices of any index type;
//   POINTS and LINES primitives are skipped.
// - Within each placed primitive, vertices with equal positions are welded into the first of them
//   (glTF splits a vertex wherever its UV or normal changes); vertices no triangle uses are dropped, and
//   triangles that welding collapses are dropped. Mesh::welded_vertices and unused_vertices count them.
// - POSITION may be float or quantised (KHR_mesh_quantization); EXT_meshopt_compression views and
//   KHR_draco_mesh_compression primitives are decoded.
// - Buffer files are read only from inside the glTF's own folder (gltf_files.h); every limit of
//   gltf_limits.h is checked before what it protects is parsed, read or allocated.
// Throws InputError naming the path for an unreadable or malformed file, one beyond a limit, a buffer URI
// outside the folder, an unsupported required extension, no triangle primitive, a missing POSITION, an
// index outside its primitive's vertices, a non-finite position, or more vertices than a .seam file holds
// (docs/errors.md, rows G1 to G16); std::bad_alloc when the machine lacks the memory (exit code 5).
Mesh load_gltf_mesh(const std::string& path);

// The file as load_gltf_mesh parses it, before the scene is walked: every check and limit applied, the
// parts the loader does not read removed (materials, textures, images, animations, cameras, extras; see
// docs/gltf.md), buffers in place; read its accessors with AccessorReader (gltf_accessors.h). Throws as
// load_gltf_mesh does.
tinygltf::Model load_gltf_model(const std::string& path);

}  // namespace seamless::bake
