// seam_compact_fuzz.cpp: the libFuzzer target of the compact layout's decoder (runtime/src/seam_reader.cpp,
// decode_compact; meshoptimizer's codecs, runtime/src/meshopt_codecs.cpp). The input is two streams and their counts
// (compact_fuzz_input.h); the target builds a valid compact file around them, so that every input reaches
// the decoder, and loads it from the very end of a heap block (ASan sees a read of one byte past it).
// On SEAM_OK every decoded array is read and checked against docs/format.md: indices < vertex_count,
// corners < corner_count, positions finite and inside the bounds, UVs in [0, 1] and equal to the UV rule
// of the vertex's corner, flat positions FMAP's of it; a second load gives the same bytes. On failure the
// asset is NULL and the message names CVTX or CIDX. A broken contract prints it and aborts.
#include "compact_fuzz_input.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

[[noreturn]] void decoder_bug(const char* what, unsigned long long at) {
    std::fprintf(stderr, "seam_compact_fuzz: decoder bug: %s (element %llu)\n", what, at);
    std::abort();
}

void expect(bool ok, const char* what, unsigned long long at = 0) {
    if (!ok) decoder_bug(what, at);
}

void check(const seam_asset* asset, const seamless::fuzz::CompactInput& in) {
    seam_info info;
    seam_asset_get_info(asset, &info);
    expect(info.vertex_count == in.vertex_count && info.triangle_count == in.triangle_count &&
               info.corner_count == in.corner_count, "counts differ from the header's");
    const uint64_t m = info.vertex_count, t = info.triangle_count, n = info.corner_count;
    const float* flat = seam_asset_flat_positions(asset);
    const float* target = seam_asset_target_positions(asset);
    const float* uvs = seam_asset_uvs(asset);
    const uint32_t* indices = seam_asset_indices(asset);
    const uint32_t* assignment = seam_asset_assignment(asset);
    const float* corners = seam_asset_corners(asset);
    expect(flat && target && uvs && assignment && corners && indices, "an array is NULL");
    for (uint64_t i = 0; i < t * 3; ++i) expect(indices[i] < m, "triangle index >= vertex_count", i);
    for (uint64_t i = 0; i < m; ++i) {
        const uint32_t c = assignment[i];
        expect(c < n, "corner >= corner_count", i);
        const double x = corners[2 * c], y = corners[2 * c + 1];
        for (int a = 0; a < 3; ++a) {
            expect(std::isfinite(target[3 * i + a]) && std::isfinite(flat[3 * i + a]), "position not finite", i);
            expect(target[3 * i + a] >= info.bounds_min[a] && target[3 * i + a] <= info.bounds_max[a], "target outside the bounds", i);
            const double* map = seamless::fuzz::kFuzzFlatMap;
            expect(flat[3 * i + a] == static_cast<float>(map[a] + x * map[3 + a] + y * map[6 + a]), "flat is not FMAP's", i);
        }
        expect(uvs[2 * i] == static_cast<float>((x + 0.5) / 64) && uvs[2 * i + 1] == static_cast<float>((y + 0.5) / 64),
               "uv is not the corner's", i);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    seamless::fuzz::CompactInput in;
    if (!seamless::fuzz::read_compact_input(data, size, &in)) return 0;
    const std::vector<uint8_t> file = seamless::fuzz::build_compact_file(in);
    // At the end of its own block, 4-aligned (the file's size is a multiple of 4).
    uint8_t* block = static_cast<uint8_t*>(std::malloc(file.size()));
    if (!block) std::abort();
    std::memcpy(block, file.data(), file.size());
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    const seam_result r = seam_asset_load_memory(block, file.size(), nullptr, &asset, &d);
    if (r == SEAM_OK) {
        check(asset, in);
        seam_asset* again = nullptr;
        expect(seam_asset_load_memory(block, file.size(), nullptr, &again, nullptr) == SEAM_OK, "a second load fails");
        const size_t floats = static_cast<size_t>(in.vertex_count) * 3;
        expect(std::memcmp(seam_asset_target_positions(asset), seam_asset_target_positions(again), floats * 4) == 0 &&
                   std::memcmp(seam_asset_indices(asset), seam_asset_indices(again), static_cast<size_t>(in.triangle_count) * 12) == 0,
               "a second load decodes other values");
        seam_asset_free(again);
        seam_asset_free(asset);
    } else {
        expect(asset == nullptr, "an asset on failure");
        expect(d.message[0] != '\0', "no message on failure");
        expect(std::strstr(d.message, "CVTX") || std::strstr(d.message, "CIDX"), "a failure outside the streams", static_cast<unsigned long long>(-r));
    }
    std::free(block);
    return 0;
}
