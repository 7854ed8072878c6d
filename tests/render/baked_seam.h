// baked_seam.h: .seam files made by the real pipeline (seamless::bake::bake) for the render tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::render_testing {

// seamless::bake::bake (corner detection, greedy + ls-best, --embed-image unless `embed_image` is false,
// one thread) writes `output_path`; returns its bytes.
std::vector<uint8_t> baked_seam(const std::string& image_path, const std::string& obj_path, const std::string& output_path,
                                bool embed_image = true);

}  // namespace seamless::render_testing
