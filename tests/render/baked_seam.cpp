// baked_seam.cpp: see baked_seam.h.
#include "baked_seam.h"

#include "bake/bake.h"
#include "seam_test_assets.h"

namespace seamless::render_testing {

std::vector<uint8_t> baked_seam(const std::string& image_path, const std::string& obj_path, const std::string& output_path,
                                bool embed_image) {
    bake::BakeOptions o;
    o.image_path = image_path;
    o.mesh_path = obj_path;
    o.output_path = output_path;
    o.embed_image = embed_image;
    o.threads = 1;
    bake::bake(o);
    return rt_testing::read_file(output_path);
}

}  // namespace seamless::render_testing
