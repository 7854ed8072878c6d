// compact_fuzz_input.h: the input of seam_compact_fuzz (docs/fuzzing.md): a compact .seam's two encoded
// streams with the counts they decode to, so that every mutation reaches the decoder (the target builds a
// whole valid file around them, checksum included). Layout, little-endian:
//   u32 vertex_count (taken as 1 + v % 65536), u32 triangle_count (v % 131072), u32 corner_count (1 + v % 4096),
//   u32 L (taken as min(v, the bytes left)), L bytes: CVTX's payload (f32 origin[3], f32 step, the vertex
//   stream), then the rest: CIDX's payload (the index stream).
// The corners are fixed (corner k at pixel (k % 64, k / 64) of a 64 x 64 image), as is FMAP.
#pragma once

#include "seamless/seam_format.h"
#include "seamless/seamless.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace seamless::fuzz {

struct CompactInput {
    uint32_t vertex_count, triangle_count, corner_count;
    const uint8_t* vertices;
    size_t vertices_size;
    const uint8_t* indices;
    size_t indices_size;
};

// The fixed FMAP of the built files: the 64 x 64 image onto [-1, 1]^2, y up.
constexpr double kFuzzFlatMap[9] = {-1, 1, 0, 2.0 / 63, 0, 0, 0, -2.0 / 63, 0};

inline bool read_compact_input(const uint8_t* data, size_t size, CompactInput* in) {
    if (size < 16) return false;
    uint32_t v[4];
    std::memcpy(v, data, 16);
    in->vertex_count = 1 + v[0] % 65536;
    in->triangle_count = v[1] % 131072;
    in->corner_count = 1 + v[2] % 4096;
    in->vertices = data + 16;
    in->vertices_size = std::min<size_t>(v[3], size - 16);
    in->indices = in->vertices + in->vertices_size;
    in->indices_size = size - 16 - in->vertices_size;
    return true;
}

// The input of a compact file's counts and streams (the seed generator's side).
inline std::vector<uint8_t> pack_compact_input(uint32_t vertex_count, uint32_t triangle_count, uint32_t corner_count,
                                               const std::vector<uint8_t>& cvtx, const std::vector<uint8_t>& cidx) {
    const uint32_t head[4] = {vertex_count - 1, triangle_count, corner_count - 1, static_cast<uint32_t>(cvtx.size())};
    std::vector<uint8_t> out(16 + cvtx.size() + cidx.size());
    std::memcpy(out.data(), head, 16);
    if (!cvtx.empty()) std::memcpy(out.data() + 16, cvtx.data(), cvtx.size());
    if (!cidx.empty()) std::memcpy(out.data() + 16 + cvtx.size(), cidx.data(), cidx.size());
    return out;
}

// The whole compact .seam file around an input (1.2, no view, no image), checksum computed.
inline std::vector<uint8_t> build_compact_file(const CompactInput& in) {
    std::vector<uint8_t> out(SEAM_HEADER_SIZE, 0);
    uint32_t sections = 0;
    const auto section = [&](uint32_t tag, const void* payload, size_t size) {
        const uint32_t size32 = static_cast<uint32_t>(size);
        out.insert(out.end(), reinterpret_cast<const uint8_t*>(&tag), reinterpret_cast<const uint8_t*>(&tag) + 4);
        out.insert(out.end(), reinterpret_cast<const uint8_t*>(&size32), reinterpret_cast<const uint8_t*>(&size32) + 4);
        if (size) out.insert(out.end(), static_cast<const uint8_t*>(payload), static_cast<const uint8_t*>(payload) + size);
        while (out.size() % 4) out.push_back(0);
        ++sections;
    };
    section(SEAM_TAG_CVTX, in.vertices, in.vertices_size);
    section(SEAM_TAG_CIDX, in.indices, in.indices_size);
    section(SEAM_TAG_FMAP, kFuzzFlatMap, sizeof kFuzzFlatMap);
    std::vector<float> corners(2 * static_cast<size_t>(in.corner_count));
    for (uint32_t k = 0; k < in.corner_count; ++k) corners[2 * k] = static_cast<float>(k % 64), corners[2 * k + 1] = static_cast<float>(k / 64 % 64);
    section(SEAM_TAG_CORN, corners.data(), corners.size() * 4);
    uint8_t meta[SEAM_META_SIZE] = {};
    const uint32_t image[2] = {64, 64}, options = SEAM_META_FLIP_Y;
    std::memcpy(meta + 48, image, 8);
    std::memcpy(meta + 56, &options, 4);
    std::memcpy(meta + 64, "greedy", 6);
    section(SEAM_TAG_META, meta, sizeof meta);
    const uint16_t major = SEAM_FORMAT_VERSION_MAJOR, minor = 2;
    const uint32_t fields[] = {SEAM_HEADER_SIZE, static_cast<uint32_t>(out.size()), in.vertex_count, in.triangle_count,
                               in.corner_count, SEAM_FLAG_COMPACT, sections};
    std::memcpy(out.data(), "SEAM", 4);
    std::memcpy(out.data() + SEAM_OFFSET_VERSION_MAJOR, &major, 2);
    std::memcpy(out.data() + SEAM_OFFSET_VERSION_MINOR, &minor, 2);
    std::memcpy(out.data() + SEAM_OFFSET_HEADER_SIZE, fields, sizeof fields);
    uint32_t crc = seam_crc32(0, out.data(), SEAM_OFFSET_CHECKSUM);
    crc = seam_crc32(crc, out.data() + SEAM_HEADER_SIZE, out.size() - SEAM_HEADER_SIZE);
    std::memcpy(out.data() + SEAM_OFFSET_CHECKSUM, &crc, 4);
    return out;
}

}  // namespace seamless::fuzz
