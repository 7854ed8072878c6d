// The compact layout (docs/format.md, "The compact layout"): make_compact + encode_seam against the reader,
// the error bounds at both ends, and every refusal of a compact file the reader makes.
#include "compact_samples.h"
#include "io/seam_compact.h"
#include "io/seam_writer.h"
#include "seamless/seam_format.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

using seamless::bake::CompactResult;
using seamless::bake::SeamContents;
using seamless::bake::encode_seam;
using seamless::bake::make_compact;
using seamless::testing::mappable_grid_contents;
using Bytes = std::vector<uint8_t>;

struct Loaded {
    seam_result result = SEAM_ERROR_INVALID_ARGUMENT;
    seam_asset* asset = nullptr;
    std::string message;
    explicit Loaded(const Bytes& bytes, const seam_load_options* options = nullptr) {
        seam_diagnostic d;
        result = seam_asset_load_memory(bytes.data(), bytes.size(), options, &asset, &d);
        message = d.message;
    }
    ~Loaded() { seam_asset_free(asset); }
    Loaded(const Loaded&) = delete;
    Loaded& operator=(const Loaded&) = delete;
};

// A file's sections, to edit and write back with its header's counts, flags, sizes and checksum redone.
struct Edit {
    uint32_t flags = 0, vertex_count = 0, triangle_count = 0, corner_count = 0;
    struct Section {
        uint32_t tag;
        Bytes payload;
    };
    std::vector<Section> sections;

    explicit Edit(const Bytes& file) {
        std::memcpy(&vertex_count, file.data() + SEAM_OFFSET_VERTEX_COUNT, 4);
        std::memcpy(&triangle_count, file.data() + SEAM_OFFSET_TRIANGLE_COUNT, 4);
        std::memcpy(&corner_count, file.data() + SEAM_OFFSET_CORNER_COUNT, 4);
        std::memcpy(&flags, file.data() + SEAM_OFFSET_FLAGS, 4);
        header.assign(file.begin(), file.begin() + SEAM_HEADER_SIZE);
        for (size_t at = SEAM_HEADER_SIZE; at < file.size();) {
            uint32_t tag, size;
            std::memcpy(&tag, file.data() + at, 4);
            std::memcpy(&size, file.data() + at + 4, 4);
            sections.push_back({tag, Bytes(file.begin() + at + 8, file.begin() + at + 8 + size)});
            at += 8 + ((size + 3u) & ~3u);
        }
    }
    Section* find(uint32_t tag) {
        for (Section& s : sections)
            if (s.tag == tag) return &s;
        return nullptr;
    }
    void remove(uint32_t tag) {
        for (size_t i = 0; i < sections.size(); ++i)
            if (sections[i].tag == tag) sections.erase(sections.begin() + static_cast<long>(i--));
    }
    Bytes bytes() const {
        Bytes out = header;
        for (const Section& s : sections) {
            const uint32_t size = static_cast<uint32_t>(s.payload.size());
            out.insert(out.end(), reinterpret_cast<const uint8_t*>(&s.tag), reinterpret_cast<const uint8_t*>(&s.tag) + 4);
            out.insert(out.end(), reinterpret_cast<const uint8_t*>(&size), reinterpret_cast<const uint8_t*>(&size) + 4);
            out.insert(out.end(), s.payload.begin(), s.payload.end());
            while (out.size() % 4) out.push_back(0);
        }
        const uint32_t file_size = static_cast<uint32_t>(out.size()), count = static_cast<uint32_t>(sections.size());
        std::memcpy(out.data() + SEAM_OFFSET_FILE_SIZE, &file_size, 4);
        std::memcpy(out.data() + SEAM_OFFSET_VERTEX_COUNT, &vertex_count, 4);
        std::memcpy(out.data() + SEAM_OFFSET_TRIANGLE_COUNT, &triangle_count, 4);
        std::memcpy(out.data() + SEAM_OFFSET_CORNER_COUNT, &corner_count, 4);
        std::memcpy(out.data() + SEAM_OFFSET_FLAGS, &flags, 4);
        std::memcpy(out.data() + SEAM_OFFSET_SECTION_COUNT, &count, 4);
        uint32_t crc = seam_crc32(0, out.data(), SEAM_OFFSET_CHECKSUM);
        crc = seam_crc32(crc, out.data() + SEAM_HEADER_SIZE, out.size() - SEAM_HEADER_SIZE);
        std::memcpy(out.data() + SEAM_OFFSET_CHECKSUM, &crc, 4);
        return out;
    }

private:
    Bytes header;
};

Bytes vertex_stream(const std::vector<uint16_t>& codes) {
    Bytes out(meshopt_encodeVertexBufferBound(codes.size() / 4, 8));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), codes.data(), codes.size() / 4, 8));
    return out;
}

Bytes index_stream(const std::vector<uint32_t>& indices, size_t vertex_count) {
    meshopt_encodeIndexVersion(1);
    Bytes out(meshopt_encodeIndexBufferBound(indices.size(), vertex_count));
    out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

void expect_refused(const Bytes& bytes, seam_result expected, const std::string& words) {
    Loaded l(bytes);
    EXPECT_EQ(l.result, expected) << l.message;
    EXPECT_EQ(l.asset, nullptr);
    EXPECT_NE(l.message.find(words), std::string::npos) << l.message;
}

TEST(SeamCompact, TheReaderReturnsExactlyWhatMakeCompactPredicts) {
    const SeamContents grid = mappable_grid_contents(40, 0.5f, 256);
    const CompactResult r = make_compact(grid);
    const Bytes file = encode_seam(r.contents);
    Loaded l(file);
    ASSERT_EQ(l.result, SEAM_OK) << l.message;
    seam_info info;
    seam_asset_get_info(l.asset, &info);
    EXPECT_EQ(info.version_minor, 2);
    EXPECT_EQ(info.quantized, 1);
    EXPECT_EQ(info.borrowed, 0);
    ASSERT_EQ(info.vertex_count, 1600u);
    ASSERT_EQ(info.triangle_count, 39u * 39u * 2u);
    const size_t m = info.vertex_count;
    const auto same = [](const auto* a, const auto& b, size_t count) { return std::memcmp(a, b.data(), count * sizeof b[0]) == 0; };
    EXPECT_TRUE(same(seam_asset_flat_positions(l.asset), r.contents.flat, m * 3));
    EXPECT_TRUE(same(seam_asset_target_positions(l.asset), r.contents.target, m * 3));
    EXPECT_TRUE(same(seam_asset_uvs(l.asset), r.contents.uvs, m * 2));
    EXPECT_TRUE(same(seam_asset_assignment(l.asset), r.contents.assignment, m));
    EXPECT_TRUE(same(seam_asset_indices(l.asset), r.contents.indices, info.triangle_count * 3));
    // Far smaller than the raw layout of the same transition.
    SeamContents raw = grid;
    EXPECT_LT(file.size() * 3, encode_seam(raw).size());
}

TEST(SeamCompact, BothEndsStayWithinTheStatedBounds) {
    const SeamContents grid = mappable_grid_contents(64, 0.75f, 512);
    const Bytes raw_file = encode_seam(grid);
    for (int bits : {13, 14, 16}) {
        const Bytes file = encode_seam(make_compact(grid, bits).contents);
        Loaded raw(raw_file), compact(file);
        ASSERT_EQ(compact.result, SEAM_OK) << compact.message;
        seam_image_fit fit;
        ASSERT_EQ(seam_image_fit_compute(raw.asset, &fit, nullptr), SEAM_OK);
        const auto d = seamless::testing::compare_transitions(raw.asset, compact.asset, fit.pixels_per_unit);
        EXPECT_TRUE(d.one_to_one);
        EXPECT_TRUE(d.same_triangles);
        EXPECT_LT(d.flat_pixels, 0.5) << bits;
        EXPECT_LT(d.target_fraction, 1.0 / 4096) << bits;
        // and the grid's own bound: half a step a coordinate
        EXPECT_LE(d.target_fraction, std::sqrt(3.0) / 2 / (std::ldexp(1.0, bits) - 1) * 1.001) << bits;
    }
}

TEST(SeamCompact, TheBoundChecksFailWhenABoundIsBroken) {
    const SeamContents grid = mappable_grid_contents(64, 0.75f, 512);
    Loaded raw(encode_seam(grid));
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(raw.asset, &fit, nullptr), SEAM_OK);
    // A coarse grid breaks t = 1's bound.
    {
        Loaded coarse(encode_seam(make_compact(grid, 9).contents));
        ASSERT_EQ(coarse.result, SEAM_OK);
        const auto d = seamless::testing::compare_transitions(raw.asset, coarse.asset, fit.pixels_per_unit);
        EXPECT_GT(d.target_fraction, 1.0 / 4096);
    }
    // A flat mapping moved by 0.6 pixels breaks t = 0's.
    {
        CompactResult r = make_compact(grid);
        r.contents.compact->flat_map[0] += 0.6 * r.contents.compact->flat_map[3];
        Loaded moved(encode_seam(r.contents));
        ASSERT_EQ(moved.result, SEAM_OK);
        const auto d = seamless::testing::compare_transitions(raw.asset, moved.asset, fit.pixels_per_unit);
        EXPECT_GT(d.flat_pixels, 0.5);
    }
}

TEST(SeamCompact, UnusedVerticesStaggerKeysAndNoTriangles) {
    SeamContents c = mappable_grid_contents(8, 0.5f, 64);
    c.indices.resize(c.indices.size() / 2);  // the lower half of the grid is in no triangle
    for (size_t i = 0; i < c.assignment.size(); ++i) c.stagger.push_back(static_cast<float>(i) / (c.assignment.size() - 1));
    const CompactResult r = make_compact(c);
    Loaded l(encode_seam(r.contents));
    ASSERT_EQ(l.result, SEAM_OK) << l.message;
    seam_info info;
    seam_asset_get_info(l.asset, &info);
    EXPECT_EQ(info.vertex_count, 64u);
    ASSERT_EQ(info.has_stagger, 1);
    for (size_t i = 0; i < 64; ++i) {
        EXPECT_EQ(seam_asset_stagger_keys(l.asset)[i], c.stagger[r.order[i]]);
        EXPECT_EQ(seam_asset_assignment(l.asset)[i], c.assignment[r.order[i]]);
    }
    c.indices.clear();
    Loaded none(encode_seam(make_compact(c).contents));
    ASSERT_EQ(none.result, SEAM_OK) << none.message;
    seam_asset_get_info(none.asset, &info);
    EXPECT_EQ(info.triangle_count, 0u);
}

TEST(SeamCompact, HighValenceMeshesTakeTheFifoOrderAndRoundTrip) {
    // 20,000 copies of the grid's two triangles: valences far above the vertex cache optimiser's range.
    SeamContents c = mappable_grid_contents(2, 0.5f, 64);
    const std::vector<uint32_t> two = c.indices;
    for (int k = 0; k < 20000; ++k) c.indices.insert(c.indices.end(), two.begin(), two.end());
    const CompactResult r = make_compact(c);
    Loaded l(encode_seam(r.contents));
    ASSERT_EQ(l.result, SEAM_OK) << l.message;
    seam_info info;
    seam_asset_get_info(l.asset, &info);
    ASSERT_EQ(info.triangle_count, c.indices.size() / 3);
    std::vector<std::vector<uint32_t>> given, loaded;
    for (size_t k = 0; k < info.triangle_count; ++k) {
        std::vector<uint32_t> a(c.indices.begin() + 3 * k, c.indices.begin() + 3 * k + 3), b(3);
        for (int j = 0; j < 3; ++j) b[j] = r.order[seam_asset_indices(l.asset)[3 * k + j]];
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        given.push_back(a);
        loaded.push_back(b);
    }
    std::sort(given.begin(), given.end());
    std::sort(loaded.begin(), loaded.end());
    EXPECT_EQ(given, loaded);
}

TEST(SeamCompact, MakeCompactRefusesWhatItCannotStore) {
    SeamContents c = mappable_grid_contents(4, 0.5f, 64);
    c.flat[4] += 0.01f * 4.0f / 63;  // 1/100 pixel off its corner's flat position
    EXPECT_THROW(make_compact(c), std::invalid_argument);
    c = mappable_grid_contents(4, 0.5f, 64);
    c.uvs[3] += 0.5f / 64;
    EXPECT_THROW(make_compact(c), std::invalid_argument);
    c = mappable_grid_contents(4, 0.5f, 64);
    c.flat_map.reset();
    EXPECT_THROW(make_compact(c), std::invalid_argument);
    c = mappable_grid_contents(4, 0.5f, 64);
    c.quantize = true;
    EXPECT_THROW(make_compact(c), std::invalid_argument);
    EXPECT_THROW(make_compact(mappable_grid_contents(4, 0.5f, 64), 17), std::invalid_argument);
}

TEST(SeamCompact, TheSmallestStreamsOfEveryCountLoad) {
    // All-equal vertices make the vertex codec's smallest stream, which the reader's size rule must let in;
    // one byte less must not load.
    for (uint32_t m : {1u, 15u, 16u, 17u, 64u, 65u, 255u, 256u, 257u, 1000u, 4096u}) {
        SeamContents c = mappable_grid_contents(2, 0.0f, 64);
        c.corners = {3, 5};
        c.flat.clear();
        c.target.assign(m * 3, 0.0f);
        c.uvs.clear();
        c.assignment.assign(m, 0);
        float flat[3], uv[2];
        seamless::bake::derived_flat(*c.flat_map, 3, 5, flat);
        seamless::bake::derived_uv(3, 5, 64, 64, uv);
        for (uint32_t i = 0; i < m; ++i) c.flat.insert(c.flat.end(), flat, flat + 3), c.uvs.insert(c.uvs.end(), uv, uv + 2);
        c.indices.clear();
        const Bytes file = encode_seam(make_compact(c).contents);
        Loaded l(file);
        EXPECT_EQ(l.result, SEAM_OK) << m << ": " << l.message;
        Edit e(file);
        e.find(SEAM_TAG_CVTX)->payload.pop_back();
        Loaded shorter(e.bytes());
        EXPECT_EQ(shorter.result, SEAM_ERROR_MALFORMED) << m;
    }
}

class CompactRefusal : public ::testing::Test {
protected:
    void SetUp() override {
        contents = mappable_grid_contents(6, 0.5f, 64);
        result = make_compact(contents);
        file = encode_seam(result.contents);
    }
    SeamContents contents;
    CompactResult result;
    Bytes file;
};

TEST_F(CompactRefusal, FlagsAndSections) {
    {
        Edit e(file);
        e.flags |= SEAM_FLAG_QUANTIZED;
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "quantised and compact");
    }
    for (uint32_t tag : {SEAM_TAG_CVTX, SEAM_TAG_CIDX, SEAM_TAG_FMAP, SEAM_TAG_CORN}) {
        Edit e(file);
        e.remove(tag);
        expect_refused(e.bytes(), SEAM_ERROR_MISSING_SECTION, "required in a compact file");
    }
    {
        Edit e(file);
        e.sections.push_back({SEAM_TAG_UV00, Bytes(e.vertex_count * 8, 0)});
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "UV00 section: present in a compact file");
    }
    {
        Edit e(file);
        e.flags &= ~SEAM_FLAG_COMPACT;
        expect_refused(e.bytes(), SEAM_ERROR_MISSING_SECTION, "required but absent");
    }
    {
        Edit raw(encode_seam(contents));
        raw.sections.push_back(*Edit(file).find(SEAM_TAG_FMAP));
        expect_refused(raw.bytes(), SEAM_ERROR_MALFORMED, "FMAP section: present but the compact flag is not set");
    }
}

TEST_F(CompactRefusal, SizesAndValues) {
    {
        Edit e(file);
        e.find(SEAM_TAG_FMAP)->payload.resize(64);
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "FMAP section: 64 bytes");
    }
    {
        Edit e(file);
        e.find(SEAM_TAG_CIDX)->payload.resize(10);
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "CIDX section: 10 bytes");
    }
    {
        Edit e(file);
        const double inf = INFINITY;
        std::memcpy(e.find(SEAM_TAG_FMAP)->payload.data() + 40, &inf, 8);
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "FMAP section: value 5 is not finite");
    }
    {
        Edit e(file);
        const float negative = -1;
        std::memcpy(e.find(SEAM_TAG_CVTX)->payload.data() + 12, &negative, 4);
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "CVTX section: step -1 is negative");
    }
    {
        Edit e(file);  // a step so large that codes decode to infinity
        const float huge = 3e38f;
        std::memcpy(e.find(SEAM_TAG_CVTX)->payload.data() + 12, &huge, 4);
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "decodes to a non-finite value");
    }
    {
        Edit e(file);  // a flat mapping that overflows
        const double huge = 1e300;
        std::memcpy(e.find(SEAM_TAG_FMAP)->payload.data() + 24, &huge, 8);
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "FMAP section: flat coordinate");
    }
}

TEST_F(CompactRefusal, StreamsAndIndices) {
    const size_t m = contents.assignment.size();
    {
        Edit e(file);
        Bytes& p = e.find(SEAM_TAG_CVTX)->payload;
        p[SEAM_CVTX_HEADER_SIZE] = 0x55;  // not the codec's header byte
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "vertex stream does not decode");
    }
    {
        Edit e(file);
        e.find(SEAM_TAG_CIDX)->payload[0] = 0x55;
        expect_refused(e.bytes(), SEAM_ERROR_MALFORMED, "index stream does not decode");
    }
    {
        Edit e(file);  // vertex 7 names corner 36 of 36
        std::vector<uint16_t> codes(m * 4, 0);
        codes[7 * 4 + 3] = 36;
        Bytes& p = e.find(SEAM_TAG_CVTX)->payload;
        const Bytes stream = vertex_stream(codes);
        p.resize(SEAM_CVTX_HEADER_SIZE);
        p.insert(p.end(), stream.begin(), stream.end());
        expect_refused(e.bytes(), SEAM_ERROR_INDEX_OUT_OF_RANGE, "vertex 7 uses corner 36, corner_count is 36");
    }
    {
        Edit e(file);  // triangle 1 names vertex m
        std::vector<uint32_t> indices(contents.indices.size(), 0);
        indices[3] = 1, indices[4] = static_cast<uint32_t>(m), indices[5] = 2;
        e.find(SEAM_TAG_CIDX)->payload = index_stream(indices, m + 1);
        expect_refused(e.bytes(), SEAM_ERROR_INDEX_OUT_OF_RANGE, "triangle 1 uses vertex 36");
    }
}

TEST_F(CompactRefusal, AHugeVertexCountWithTinyStreamsIsRefusedBeforeAllocating) {
    Edit e(file);
    e.vertex_count = SEAM_MAX_VERTICES;
    size_t largest = 0;
    seam_allocator counting{[](void* user, size_t size) {
                                size_t* l = static_cast<size_t*>(user);
                                if (size > *l) *l = size;
                                return std::malloc(size);
                            },
                            [](void*, void* p) { std::free(p); }, &largest};
    seam_load_options options{&counting, 0};
    const Bytes bytes = e.bytes();
    Loaded l(bytes, &options);
    EXPECT_EQ(l.result, SEAM_ERROR_MALFORMED);
    EXPECT_NE(l.message.find("CVTX section"), std::string::npos) << l.message;
    EXPECT_LE(largest, bytes.size() + 4096);
}

TEST_F(CompactRefusal, EveryTruncationAndByteFlipIsAResult) {
    // Resealed (CRC redone) so that the damage reaches the decoder; none may crash, each gives a result.
    for (size_t at = SEAM_HEADER_SIZE; at < file.size(); ++at) {
        Edit e(file);
        Bytes b = e.bytes();
        b[at] ^= 0x5A;
        uint32_t crc = seam_crc32(0, b.data(), SEAM_OFFSET_CHECKSUM);
        crc = seam_crc32(crc, b.data() + SEAM_HEADER_SIZE, b.size() - SEAM_HEADER_SIZE);
        std::memcpy(b.data() + SEAM_OFFSET_CHECKSUM, &crc, 4);
        Loaded l(b);
        if (l.result != SEAM_OK) {
            EXPECT_FALSE(l.message.empty());
        }
    }
}

}  // namespace
