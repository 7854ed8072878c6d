// bake_inputs_fuzz.cpp: the fuzz target of the baker's own handling of untrusted input files: the OBJ
// checks around tinyobjloader (offline_tool/src/io/obj_mesh.cpp) and the corners JSON
// (offline_tool/src/corners/image_corners.cpp). The first byte picks the parser (odd: OBJ, even: JSON); the rest
// is written to a file, since both loaders take paths. Bad input must end as an InputError; any other
// exception, a crash or a broken contract of the result is a finding.
#include "fuzz_scratch.h"
#include "corners/image_corners.h"
#include "io/input_error.h"
#include "io/obj_mesh.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

void check(bool ok) {
    if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1) return 0;
    const std::string path = fuzz_scratch_path();
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) std::abort();
    if (size > 1) std::fwrite(data + 1, 1, size - 1, file);
    std::fclose(file);
    try {
        if (data[0] & 1) {
            const seamless::bake::Mesh mesh = seamless::bake::load_obj_mesh(path);
            check(mesh.vertex_count() >= 1 && mesh.positions.size() % 3 == 0 && mesh.indices.size() % 3 == 0);
            for (double v : mesh.positions) check(std::isfinite(v));
            for (uint32_t i : mesh.indices) check(i < mesh.vertex_count());
        } else {
            const std::vector<double> corners = seamless::bake::load_corners_json(path, 64, 48);
            check(corners.size() % 2 == 0);
            // Inside the 64 x 48 image: [-0.5, 63.5] x [-0.5, 47.5], pixel centres at integers (image_corners.h).
            for (size_t k = 0; k < corners.size(); k += 2)
                check(corners[k] >= -0.5 && corners[k] <= 63.5 && corners[k + 1] >= -0.5 && corners[k + 1] <= 47.5);
        }
    } catch (const seamless::bake::InputError&) {
        // the documented outcome of bad input
    }
    return 0;
}
