// memory_budget.h: a bake's memory, predicted from its sizes before anything large is allocated, against
// the limits of io/input_limits.h. The one place that knows how much the solver's
// tables, the image and the mesh take; docs/errors.md ("Memory") states the same formula.
#pragma once

#include "io/input_limits.h"
#include "io/mesh.h"

#include <cstdint>
#include <string>

namespace seamless::bake {

// What the prediction is made from.
struct BakeSize {
    uint64_t vertices = 0;          // m
    uint64_t triangles = 0;         // t, as the mesh file gives them (copies included)
    uint64_t corners = 0;           // n
    uint64_t image_pixels = 0;      // width x height, from the image's header
    uint64_t image_file_bytes = 0;  // the image file, kept for --embed-image
    uint64_t image_channels = 4;    // of its 8-bit pixels: 1 grey, 3 colour, 4 with alpha (the most kept)
    uint64_t colour_regions = 0;    // the regions auto and contour cut it into (CornerDetection)
    bool feature_detector = false;  // Shi-Tomasi or Harris found the corners
    uint64_t mesh_file_bytes = 0;   // the OBJ text
    uint64_t candidates = 0;        // k, each vertex's candidate corners (n: the full neighbourhood; 0: n)
    uint64_t grid_pixels = 0;       // the fidelity term's working grid (0: none)
    bool fidelity = false;          // w3 > 0: the searches price coverage changes
    uint64_t instances = 1;         // instances alive at once: 2 while --up auto tries the axes
    bool gain_table = false;        // a search that keeps the gain table runs (ls-first, ls-best, ils, sa)
    uint64_t threads = 1;           // the solver's threads: each has its own build runs and prepared fans
    uint64_t preview_frames = 0;    // --preview: frames of preview_size^2 pixels (0: no preview)
    uint64_t preview_size = 0;
    uint64_t mesh_loading = 0;      // the glTF loader's peak beyond the process (gltf_load_bytes), freed before
                                    // the image is read
};

// Bytes, each part saturating at UINT64_MAX instead of wrapping.
struct MemoryBudget {
    uint64_t corner_pairs = 0;  // per instance: the n x n corner-distance table, 8 n^2 up to 2,048 corners, else 0
    uint64_t candidate_lists = 0;  // per instance: m x k corner indices, 4 m k (0 with the full neighbourhood)
    uint64_t gain_table = 0;    // D and the snap table, m x k doubles each, and with fidelity the cached pixel
                                // changes (17 B each) and per-vertex parts: 16 m k (+ 17 m k + 17 m); 0 without it
    uint64_t multilevel = 0;    // ls-best's multilevel start (vap/multilevel.h) from 2,000 vertices: every coarser
                                // level's corner pairs and candidate lists, and the largest one's gain table
                                // (freed before the full table's build, but the allocator may keep its pages)
    uint64_t coverage = 0;      // the flat state's pixel counts, prefix sums and summed-area tables (24 B a grid
                                // pixel), and with fidelity the best-move scan's fan buffers (8 of 12 B a pixel)
    uint64_t image_decode = 0;  // corner detection (the colour regions, or Shi-Tomasi's), the foreground mask, beyond
                                // the image kept (resident); freed before the searches
    uint64_t preview = 0;       // --preview after the searches: the GL context, the sheet and its PNG
    uint64_t resident = 0;      // what lives through the whole bake: the process, file bytes, the image (its pixels,
                                // grey and colour copies, background region), mesh
    uint64_t mesh_loading = 0;  // the glTF loader's, before everything else: the process and it
    uint64_t instances = 1;
    uint64_t solver_tables() const;  // instances x (corner_pairs + candidate_lists) + gain_table + multilevel + coverage
    // max(process + mesh_loading, resident + max(image_decode, solver_tables(), corner_pairs + preview))
    uint64_t peak() const;
};

// An upper bound of what the glTF loader holds at once beyond the process (gltf_mesh.cpp; its sizes were
// checked against gltf_limits.h before anything large was allocated), the larger of its two phases:
// - parsing: the file twice (its bytes, the copy adapted for tinygltf), the JSON's strings, 24 B a value
//   and 128 B an object member (a parsed document: ours, then tinygltf's, one at a time), 640 B an object
//   (tinygltf's structs), the external buffers;
// - reading: the file once more (tinygltf's buffers), the objects, the external buffers, the decoded
//   EXT_meshopt_compression views, 48 B a position read (the accessor's doubles, the primitive's copy,
//   its used flags and renumbering), 112 B a vertex once welded (the welding map's node, the mesh's
//   position and its growth) and 24 B an index (the accessor's, the triangles, the mesh's).
// 0 for an OBJ (all sizes 0).
uint64_t gltf_load_bytes(const MeshLoadSize& size);

MemoryBudget predict_bake_memory(const BakeSize& size);


// Throws InputError naming `corner_source`, the tables' sizes, the limit and --max-table-memory when the
// solver's tables would exceed limits.max_table_bytes.
void check_solver_tables(const MemoryBudget& budget, const BakeSize& size, const MemoryLimits& limits,
                         const std::string& corner_source);

}  // namespace seamless::bake
