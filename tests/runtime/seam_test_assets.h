// seam_test_assets.h: real .seam files for the runtime and render tests, made with the .seam writer
// (encode_seam; standard library only) from prism meshes (tests/support/prism_mesh.h) and their images.
#pragma once

#include "io/seam_writer.h"
#include "prism_mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::rt_testing {

// The bundled Cross (examples/cross): its image, its OBJ, and that OBJ's mesh made in memory.
std::string cross_png();
std::string cross_obj();
inline testing::PrismMesh cross_mesh() { return testing::cross_prism_mesh(); }

struct IdealSeamOptions {
    bool embed_image = true;
    bool stagger_section = false;  // a STAG section: key = the target x, normalised to [0, 1]
    bool quantize = false;
};

// The transition a perfect matching gives for a prism case (64 px per unit, centred): the flat position of
// each vertex is its target projected onto z = min z, its UV the matching image position (pixel-centre
// coordinates, the baker's convention) / image size, and the corners the distinct outline points.
// `image_path` is read only when the image is embedded.
std::vector<uint8_t> ideal_prism_seam(const std::string& image_path, const testing::PrismMesh& mesh, int image_size,
                                      const IdealSeamOptions& options);

// The transition of the .seam file `bytes` with its mesh turned by R^T and seen along `view` R (a 1.1 file
// unless R is a legacy view): R times each new position is the old one, so the mesh seen along R is the
// old file's mesh seen along its own legacy axis (for a Z-up file, from +Z), and the UVs are unchanged.
// Empty when `bytes` does not load.
std::vector<uint8_t> viewed_seam(const std::vector<uint8_t>& bytes, const bake::SeamView& view);

std::vector<uint8_t> read_file(const std::string& path);

}  // namespace seamless::rt_testing
