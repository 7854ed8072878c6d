// seam_test_assets.h: real .seam files for the runtime and render tests, made with the offline tool's
// writer (encode_seam) from the image + prism cases of examples/cross and tests/support/prism_case.h.
#pragma once

#include "io/obj_mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::rt_testing {

// The bundled Cross (examples/cross).
std::string cross_png();
std::string cross_obj();

struct IdealSeamOptions {
    bool embed_image = true;
    bool stagger_section = false;  // a STAG section: key = the target x, normalised to [0, 1]
    bool quantize = false;
};

// The transition a perfect matching gives for a prism case (64 px per unit, centred): the flat position of
// each vertex is its target projected onto z = min z, its UV the matching image position (pixel-centre
// coordinates, the baker's convention) / image size, and the
// corners the distinct outline points. `mesh` receives the OBJ as loaded.
std::vector<uint8_t> ideal_prism_seam(const std::string& image_path, const std::string& obj_path, int image_size,
                                      const IdealSeamOptions& options, bake::Mesh* mesh = nullptr);

// The real pipeline: seamless::bake::bake (corner detection, greedy + ls-best, --embed-image) writes
// `output_path`; returns its bytes.
std::vector<uint8_t> baked_seam(const std::string& image_path, const std::string& obj_path, const std::string& output_path);

std::vector<uint8_t> read_file(const std::string& path);

}  // namespace seamless::rt_testing
