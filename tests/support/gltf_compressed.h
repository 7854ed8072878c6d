// gltf_compressed.h: .glb test files whose geometry is compressed, encoded here with the libraries the
// baker decodes with: EXT_meshopt_compression (meshoptimizer's encoders, with the fallback buffer that
// holds no data) and KHR_draco_mesh_compression (Draco's encoder).
#pragma once

#include <cstdint>
#include <vector>

namespace seamless::testing {

enum class Damage { None, TruncatedStream };

// xyz: 3 floats per vertex; triangles: 3 indices each.
std::vector<uint8_t> meshopt_glb(const std::vector<float>& xyz, const std::vector<uint32_t>& triangles,
                                 Damage damage = Damage::None);
// Positions quantised to `position_bits` (0: stored losslessly).
std::vector<uint8_t> draco_glb(const std::vector<float>& xyz, const std::vector<uint32_t>& triangles, int position_bits,
                               Damage damage = Damage::None);

}  // namespace seamless::testing
