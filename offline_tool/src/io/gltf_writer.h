// gltf_writer.h: a baked transition as glTF 2.0 (offline_tool/README.md, "Outputs"; docs/gltf.md), for
// engines that play glTF morph targets (three.js, Filament, Godot, Babylon, Unity through glTFast).
#pragma once

#include "io/seam_writer.h"
#include "seamless/seamless.h"

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

// How the geometry is stored: float attributes, or (Meshopt) KHR_mesh_quantization attributes whose buffer
// views are EXT_meshopt_compression streams (gltf_quantized.h, docs/gltf.md).
enum class GltfCompression { None, Meshopt };

// Bits of a Meshopt export's position grid (gltf_quantized.h): 15 at most, so that a morph delta (a
// difference of two grid coordinates) fits a SHORT.
constexpr int kGltfMinPositionBits = 8, kGltfMaxPositionBits = 15, kGltfDefaultPositionBits = 14;

struct GltfTransition {
    const SeamContents* seam = nullptr;  // flat, target, uvs, indices and metadata, as the .seam stores them
    // A camera node looking along the seam's view (its R), so that an engine opens on the end view; off for
    // --up bakes, whose glTF is as before views were rotations.
    bool view_camera = false;
    double w3 = 0, f3 = 0, searched = 0;  // the fidelity term's weight and value, the searched F (docs/vap.md)
    std::vector<uint8_t> image;          // the image as glTF takes it, PNG or JPEG (corners/image_tools.h)
    std::string image_mime = "image/png";  // "image/png" or "image/jpeg"
    seam_easing easing = seam_easing_linear();  // sampled into the morph weight animation
    std::string easing_name = "linear";         // recorded in extras
    double duration_seconds = 1.0;              // > 0
    GltfCompression compression = GltfCompression::None;
    int position_bits = kGltfDefaultPositionBits;  // Meshopt: bits of the position grid
};

struct GltfFiles {
    std::vector<uint8_t> main;  // the .glb, or the .gltf JSON text
    std::vector<uint8_t> bin;   // a .gltf's buffer, for bin_path; empty for a .glb
    std::string bin_path;       // `path` with its extension replaced by .bin (a .gltf only)
};

// True when `path` names a .gltf (JSON + .bin) rather than a .glb output (letter case ignored).
bool is_gltf_json_path(const std::string& path);

// One mesh, one primitive (POINTS when the transition has no triangles): POSITION = the flat state, one morph target = target - flat (POSITION and
// NORMAL), NORMAL = the flat state's normal (the view's row 2, towards the viewer), TEXCOORD_0 = the .seam's UVs, the
// image as an unlit (KHR_materials_unlit), double-sided baseColorTexture, so weight 0 shows the image;
// an animation of the morph weight from 0 to 1 over `duration_seconds` (the easing sampled as linear
// keys); the objective (f, F and their terms), the algorithm and the weights in the mesh's
// extras.seamless (the view as "up" for a legacy view, else as "view", R row-major); with view_camera, an
// orthographic camera node framing the target along the view. `path` decides the
// container (is_gltf_json_path) and the .bin name. With GltfCompression::Meshopt the attributes are
// quantised (the node's translation and scale dequantise the positions) and every vertex stream and the
// triangles are meshoptimizer streams; both extensions are required (no fallback data).
GltfFiles encode_gltf(const GltfTransition& transition, const std::string& path);

}  // namespace seamless::bake
