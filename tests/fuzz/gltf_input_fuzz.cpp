// gltf_input_fuzz.cpp: the fuzz target of the baker's glTF input (offline_tool/src/io/gltf_mesh.cpp with
// tinygltf, meshoptimizer and Draco behind it). The input is written to a scratch file in a private
// folder and loaded; a file starting with "glTF" is read as a .glb, any other as .gltf JSON. Bad input
// must end as an InputError; any other exception, a crash, a sanitizer report or a result that breaks
// the loader's contract (gltf_mesh.h) is a finding.
#include "io/gltf_mesh.h"
#include "io/input_error.h"
#include "seamless/seam_format.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

// One scratch folder per process, removed at exit.
const std::string& scratch_file() {
    static const std::string file = [] {
        static char dir[] = "/tmp/seamless_gltf_fuzz_XXXXXX";
        if (!mkdtemp(dir)) std::abort();
        std::atexit([] { std::filesystem::remove_all(dir); });
        return std::string(dir) + "/mesh.gltf";
    }();
    return file;
}

void check(bool ok) {
    if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& file = scratch_file();
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (!out) std::abort();
    if (size > 0) std::fwrite(data, 1, size, out);
    std::fclose(out);
    try {
        const seamless::bake::Mesh mesh = seamless::bake::load_gltf_mesh(file);
        check(mesh.vertex_count() >= 3 && mesh.vertex_count() <= SEAM_MAX_VERTICES);
        check(mesh.positions.size() % 3 == 0 && mesh.indices.size() % 3 == 0 && mesh.triangle_count() >= 1);
        for (double v : mesh.positions) check(std::isfinite(v));
        for (size_t t = 0; t < mesh.triangle_count(); ++t) {
            const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
            check(a < mesh.vertex_count() && b < mesh.vertex_count() && c < mesh.vertex_count());
            check(a != b && b != c && a != c);
        }
    } catch (const seamless::bake::InputError&) {
        // the documented outcome of bad input
    }
    return 0;
}
