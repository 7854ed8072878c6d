// seam_reader_fuzz.cpp: the libFuzzer target of the .seam reader (runtime/src/seam_reader.cpp, docs/format.md).
//
// Every input is loaded several ways, each copy placed at the very END of its own heap allocation so that
// AddressSanitizer reports a read of even one byte past the input (meshoptimizer's habit):
//   1. as given, at an odd address:      default options, then SEAM_LOAD_BORROW (falls back to a copy);
//   2. as given, at a 4-aligned address: SEAM_LOAD_BORROW (really borrows for unquantised files);
//   3. "resealed": file_size set to the input size and the CRC-32 recomputed, so that mutations get past
//      the header and checksum checks into the section parser; loaded as in 1 and 2.
// Every load of the same bytes must give the same result. On SEAM_OK every element the API exposes is
// read within the counts of seam_info and checked against the contracts of docs/format.md ("Validation",
// step 7): indices < counts, positions / corners finite, UVs and stagger keys in [0, 1], the bounds box
// holding every position, the view a rotation (a file's own VIEW, or its axis' legacy one). A broken
// contract is a reader bug: the target prints it and aborts.
// On failure the asset must be NULL and the message non-empty.
//
// Only seamless.h is used: nothing of the player or renderer.
#include "seamless/seam_format.h"
#include "seamless/seamless.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

[[noreturn]] void reader_bug(const char* what, unsigned long long at) {
    std::fprintf(stderr, "seam_reader_fuzz: reader bug: %s (element %llu)\n", what, at);
    std::abort();
}

void expect(bool ok, const char* what, unsigned long long at = 0) {
    if (!ok) reader_bug(what, at);
}

// Keeps the reads below from being optimised away.
volatile uint32_t g_sink;

uint32_t bits(float v) {
    uint32_t u;
    std::memcpy(&u, &v, 4);
    return u;
}

// A heap buffer whose last `size` bytes are the input; `misalign` bytes lie before it, so data() is
// 4-aligned when misalign is 0 (the allocation is) and odd when it is 1.
struct TailCopy {
    uint8_t* block = nullptr;
    const uint8_t* data = nullptr;
    TailCopy(const uint8_t* input, size_t size, size_t misalign) {
        block = static_cast<uint8_t*>(std::malloc(size + misalign + (size + misalign == 0 ? 1 : 0)));
        if (!block) std::abort();
        // For an empty input point one past a 1-byte block: never dereferenced.
        uint8_t* at = block + misalign + (size + misalign == 0 ? 1 : 0);
        if (size) std::memcpy(at, input, size);
        data = at;
    }
    ~TailCopy() { std::free(block); }
    TailCopy(const TailCopy&) = delete;
    TailCopy& operator=(const TailCopy&) = delete;
};

// Reads every element of a loaded asset and checks the reader's contracts. `buffer`/`size` is what was
// loaded (for the borrowed case).
void touch(const seam_asset* asset, const uint8_t* buffer, size_t size) {
    seam_info info;
    seam_asset_get_info(asset, &info);
    const uint64_t m = info.vertex_count, t = info.triangle_count, n = info.corner_count;
    expect(info.version_major == SEAM_FORMAT_VERSION_MAJOR, "version_major of a loaded asset");
    expect(m >= 1 && m <= SEAM_MAX_VERTICES, "vertex_count outside the caps", m);
    expect(t <= SEAM_MAX_TRIANGLES, "triangle_count outside the caps", t);
    expect(n >= 1 && n <= SEAM_MAX_CORNERS, "corner_count outside the caps", n);
    expect(info.image_width >= 1 && info.image_height >= 1, "image size below 1");
    expect(std::memchr(info.algorithm, 0, sizeof info.algorithm) != nullptr, "algorithm not NUL-terminated");
    expect(std::memchr(info.tool_version, 0, sizeof info.tool_version) != nullptr, "tool_version not NUL-terminated");
    expect(info.up_axis >= 0 && info.up_axis <= 2, "up_axis outside 0..2");
    expect(info.has_view == 0 || info.has_view == 1, "has_view neither 0 nor 1");
    expect(seam_view_problem(info.view, nullptr, nullptr) == 0, "seam_info.view is not a rotation");
    expect(info.has_view || std::memcmp(info.view, seam_legacy_views[info.up_axis], sizeof info.view) == 0,
           "a file without VIEW has a view other than its axis' legacy rotation");

    const float* flat = seam_asset_flat_positions(asset);
    const float* target = seam_asset_target_positions(asset);
    const float* uvs = seam_asset_uvs(asset);
    const uint32_t* indices = seam_asset_indices(asset);
    const uint32_t* assignment = seam_asset_assignment(asset);
    const float* corners = seam_asset_corners(asset);
    const float* stagger = seam_asset_stagger_keys(asset);
    size_t image_size = 0;
    const void* image = seam_asset_image(asset, &image_size);
    expect(flat && target && uvs && assignment && corners, "a required array is NULL");
    expect(t == 0 || indices, "indices NULL with triangles");
    expect((stagger != nullptr) == (info.has_stagger != 0), "stagger pointer disagrees with has_stagger");
    expect((image != nullptr) == (info.has_image != 0), "image pointer disagrees with has_image");
    expect(image ? image_size > 0 : image_size == 0, "image size disagrees with the image pointer");

    uint32_t sink = 0;
    for (uint64_t i = 0; i < m * 3; ++i) {
        const float f = flat[i], g = target[i];
        expect(std::isfinite(f), "flat position not finite", i);
        expect(std::isfinite(g), "target position not finite", i);
        const int a = static_cast<int>(i % 3);
        expect(f >= info.bounds_min[a] && f <= info.bounds_max[a], "flat position outside the bounds", i);
        expect(g >= info.bounds_min[a] && g <= info.bounds_max[a], "target position outside the bounds", i);
        sink ^= bits(f) ^ bits(g);
    }
    for (uint64_t i = 0; i < m * 2; ++i) {
        expect(uvs[i] >= 0.0f && uvs[i] <= 1.0f, "uv outside [0, 1]", i);
        sink ^= bits(uvs[i]);
    }
    for (uint64_t i = 0; i < t * 3; ++i) {
        expect(indices[i] < m, "triangle index >= vertex_count", i);
        sink ^= indices[i];
    }
    for (uint64_t i = 0; i < m; ++i) {
        expect(assignment[i] < n, "assignment entry >= corner_count", i);
        sink ^= assignment[i];
    }
    for (uint64_t i = 0; i < n * 2; ++i) {
        expect(std::isfinite(corners[i]), "corner not finite", i);
        sink ^= bits(corners[i]);
    }
    if (stagger) {
        for (uint64_t i = 0; i < m; ++i) {
            expect(stagger[i] >= 0.0f && stagger[i] <= 1.0f, "stagger key outside [0, 1]", i);
            sink ^= bits(stagger[i]);
        }
    }
    if (image) {
        const uint8_t* p = static_cast<const uint8_t*>(image);
        for (size_t i = 0; i < image_size; ++i) sink += p[i];
    }
    if (info.borrowed) {
        // Borrowed views must lie inside the caller's buffer.
        const uint8_t* lo = buffer;
        const uint8_t* hi = buffer + size;
        const uint8_t* f = reinterpret_cast<const uint8_t*>(flat);
        const uint8_t* u = reinterpret_cast<const uint8_t*>(uvs);
        expect(f >= lo && f + m * 12 <= hi, "borrowed flat positions outside the buffer");
        expect(u >= lo && u + m * 8 <= hi, "borrowed uvs outside the buffer");
    }
    g_sink = sink;
}

// Loads `data` with `flags`; returns the result, checks the failure contract, touches a loaded asset and
// stores its info (zeroed on failure) for comparison between loads.
seam_result load_and_touch(const uint8_t* data, size_t size, uint32_t flags, seam_info* info_out) {
    seam_load_options options = {};
    options.flags = flags;
    static char sentinel;
    seam_asset* asset = reinterpret_cast<seam_asset*>(&sentinel);  // the reader must overwrite it
    seam_diagnostic diagnostic;
    std::memset(&diagnostic, 0x55, sizeof diagnostic);
    const seam_result r = seam_asset_load_memory(data, size, &options, &asset, &diagnostic);
    expect(std::memchr(diagnostic.message, 0, sizeof diagnostic.message) != nullptr, "message not NUL-terminated");
    std::memset(info_out, 0, sizeof *info_out);
    if (r != SEAM_OK) {
        expect(asset == nullptr, "a failed load left *out non-NULL");
        expect(diagnostic.message[0] != '\0', "a failed load gave an empty message");
        return r;
    }
    expect(asset != nullptr, "SEAM_OK without an asset");
    touch(asset, data, size);
    seam_asset_get_info(asset, info_out);
    info_out->borrowed = 0;  // differs by design between loads
    seam_asset_free(asset);
    return r;
}

void load_every_way(const uint8_t* data, size_t size) {
    seam_info a, b, c;
    TailCopy odd(data, size, 1);
    const seam_result r0 = load_and_touch(odd.data, size, 0, &a);
    const seam_result r1 = load_and_touch(odd.data, size, SEAM_LOAD_BORROW, &b);
    TailCopy aligned(data, size, 0);
    const seam_result r2 = load_and_touch(aligned.data, size, SEAM_LOAD_BORROW, &c);
    expect(r0 == r1 && r1 == r2, "the result depends on alignment or SEAM_LOAD_BORROW");
    if (r0 == SEAM_OK) {
        expect(a.vertex_count == b.vertex_count && a.vertex_count == c.vertex_count &&
                   a.triangle_count == c.triangle_count && a.corner_count == c.corner_count &&
                   std::memcmp(a.bounds_min, c.bounds_min, sizeof a.bounds_min) == 0 &&
                   std::memcmp(a.bounds_max, c.bounds_max, sizeof a.bounds_max) == 0 &&
                   std::memcmp(a.view, c.view, sizeof a.view) == 0 && a.has_view == c.has_view,
               "the loaded asset depends on alignment or SEAM_LOAD_BORROW");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    load_every_way(data, size);
    if (size >= SEAM_HEADER_SIZE && size <= UINT32_MAX) {
        // Resealed: the header's file_size and checksum made right for these bytes.
        uint8_t* sealed = static_cast<uint8_t*>(std::malloc(size));
        if (!sealed) std::abort();
        std::memcpy(sealed, data, size);
        const uint32_t file_size = static_cast<uint32_t>(size);
        std::memcpy(sealed + SEAM_OFFSET_FILE_SIZE, &file_size, 4);
        uint32_t crc = seam_crc32(0, sealed, SEAM_OFFSET_CHECKSUM);
        crc = seam_crc32(crc, sealed + SEAM_HEADER_SIZE, size - SEAM_HEADER_SIZE);
        std::memcpy(sealed + SEAM_OFFSET_CHECKSUM, &crc, 4);
        load_every_way(sealed, size);
        std::free(sealed);
    }
    return 0;
}
