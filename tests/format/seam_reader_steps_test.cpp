// The reader's validation steps (runtime/src/seam_reader_steps.h) one by one, each rule of docs/format.md
// "Validation" on its own: a header field changed without resealing the checksum, a section table built by
// hand, a value broken in an otherwise valid section.
#include "seam_reader_steps.h"
#include "seam_samples.h"
#include "io/seam_writer.h"
#include "seamless/seam_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace seam_runtime::reader;
using Bytes = std::vector<uint8_t>;

void put_u32(Bytes& b, size_t offset, uint32_t v) { std::memcpy(b.data() + offset, &v, 4); }
void put_f32(uint8_t* p, float v) { std::memcpy(p, &v, 4); }

Bytes quad_file(bool quantize = false) {
    seamless::bake::SeamContents c = seamless::testing::quad_contents();
    c.quantize = quantize;
    return seamless::bake::encode_seam(c);
}

// The expected result and a message that mentions `word`.
void expect(seam_result got, seam_result want, const seam_diagnostic& d, const char* word) {
    EXPECT_EQ(got, want) << d.message;
    if (want != SEAM_OK) {
        EXPECT_NE(std::string(d.message).find(word), std::string::npos) << d.message;
    }
}

TEST(ReaderSteps, HeaderRules) {
    const Bytes good = quad_file();
    Header h;
    seam_diagnostic d{};
    ASSERT_EQ(read_header(good.data(), good.size(), &h, &d), SEAM_OK) << d.message;
    EXPECT_EQ(h.vertex_count, 4u);
    EXPECT_EQ(h.triangle_count, 2u);
    EXPECT_EQ(h.corner_count, 3u);
    expect(read_header(good.data(), SEAM_HEADER_SIZE - 1, &h, &d), SEAM_ERROR_TRUNCATED, d, "header needs 40");
    struct Rule {
        size_t offset;
        uint32_t value;
        seam_result result;
        const char* word;
    };
    const Rule rules[] = {
        {SEAM_OFFSET_MAGIC, 0x4D414553u + 1, SEAM_ERROR_BAD_MAGIC, "magic"},
        {SEAM_OFFSET_VERSION_MAJOR, 2, SEAM_ERROR_UNSUPPORTED_VERSION, "version 2.0"},
        {SEAM_OFFSET_HEADER_SIZE, 36, SEAM_ERROR_MALFORMED, "header_size 36"},
        {SEAM_OFFSET_HEADER_SIZE, 42, SEAM_ERROR_MALFORMED, "header_size 42"},
        {SEAM_OFFSET_HEADER_SIZE, 1u << 20, SEAM_ERROR_MALFORMED, "header_size"},
        {SEAM_OFFSET_FILE_SIZE, static_cast<uint32_t>(good.size() + 4), SEAM_ERROR_TRUNCATED, "only"},
        {SEAM_OFFSET_FILE_SIZE, static_cast<uint32_t>(good.size() - 4), SEAM_ERROR_MALFORMED, "trailing bytes"},
        {SEAM_OFFSET_VERTEX_COUNT, 0, SEAM_ERROR_LIMIT, "vertex_count 0"},
        {SEAM_OFFSET_VERTEX_COUNT, SEAM_MAX_VERTICES + 1, SEAM_ERROR_LIMIT, "vertex_count"},
        {SEAM_OFFSET_TRIANGLE_COUNT, SEAM_MAX_TRIANGLES + 1, SEAM_ERROR_LIMIT, "triangle_count"},
        {SEAM_OFFSET_CORNER_COUNT, 0, SEAM_ERROR_LIMIT, "corner_count 0"},
        {SEAM_OFFSET_CORNER_COUNT, SEAM_MAX_CORNERS + 1, SEAM_ERROR_LIMIT, "corner_count"},
        {SEAM_OFFSET_SECTION_COUNT, SEAM_MAX_SECTIONS + 1, SEAM_ERROR_LIMIT, "section_count"},
        {SEAM_OFFSET_FLAGS, 1u << 7, SEAM_ERROR_MALFORMED, "unknown flag bits 0x80"},
    };
    for (const Rule& rule : rules) {
        Bytes b = good;
        if (rule.offset == SEAM_OFFSET_VERSION_MAJOR) {
            const uint16_t v = static_cast<uint16_t>(rule.value);
            std::memcpy(b.data() + rule.offset, &v, 2);
        } else {
            put_u32(b, rule.offset, rule.value);
        }
        d.message[0] = '\0';
        expect(read_header(b.data(), b.size(), &h, &d), rule.result, d, rule.word);
    }
}

TEST(ReaderSteps, ChecksumRule) {
    Bytes b = quad_file();
    seam_diagnostic d{};
    EXPECT_EQ(check_checksum(b.data(), b.size(), &d), SEAM_OK);
    b[b.size() - 1] ^= 1;
    expect(check_checksum(b.data(), b.size(), &d), SEAM_ERROR_CHECKSUM, d, "checksum");
    b[b.size() - 1] ^= 1;
    b[SEAM_OFFSET_CHECKSUM] ^= 1;  // the field itself is left out of the sum, but must match it
    expect(check_checksum(b.data(), b.size(), &d), SEAM_ERROR_CHECKSUM, d, "checksum");
}

// A section table by hand: a 40-byte header, then (tag, size, payload padded to 4) records.
struct Table {
    Bytes bytes = Bytes(SEAM_HEADER_SIZE, 0);
    uint32_t count = 0;
    void add(const char* tag, uint32_t size, uint32_t padded) {
        const size_t at = bytes.size();
        bytes.resize(at + 8 + padded, 0);
        std::memcpy(bytes.data() + at, tag, 4);
        put_u32(bytes, at + 4, size);
        ++count;
    }
    Header header() const {
        Header h{};
        h.header_size = SEAM_HEADER_SIZE;
        h.section_count = count;
        return h;
    }
};

TEST(ReaderSteps, SectionTableRules) {
    Sections s;
    seam_diagnostic d{};
    {
        Table t;
        t.add("META", 5, 8);
        t.add("ZZZZ", 3, 4);  // unknown: skipped
        t.add("UV00", 8, 8);
        ASSERT_EQ(find_sections(t.bytes.data(), t.bytes.size(), t.header(), &s, &d), SEAM_OK) << d.message;
        EXPECT_TRUE(s.at[kMeta].present);
        EXPECT_EQ(s.at[kMeta].size, 5u);
        EXPECT_EQ(s.at[kMeta].data, t.bytes.data() + SEAM_HEADER_SIZE + 8);
        EXPECT_TRUE(s.at[kUv].present);
        EXPECT_FALSE(s.at[kFlat].present);
    }
    {
        Table t;
        t.add("META", 4, 4);
        t.add("META", 4, 4);
        expect(find_sections(t.bytes.data(), t.bytes.size(), t.header(), &s, &d), SEAM_ERROR_MALFORMED, d, "appears twice");
    }
    {
        Table t;
        t.add("META", 4, 4);
        Header h = t.header();
        h.section_count = 2;  // a second section header would start at the end
        expect(find_sections(t.bytes.data(), t.bytes.size(), h, &s, &d), SEAM_ERROR_TRUNCATED, d, "section 1: header");
    }
    {
        Table t;
        t.add("TRIS", 100, 4);  // the payload runs past the end
        expect(find_sections(t.bytes.data(), t.bytes.size(), t.header(), &s, &d), SEAM_ERROR_TRUNCATED, d, "TRIS section");
    }
    {
        Table t;
        t.add("TRIS", 0xFFFFFFFFu, 4);  // padding the size must not wrap around
        expect(find_sections(t.bytes.data(), t.bytes.size(), t.header(), &s, &d), SEAM_ERROR_TRUNCATED, d, "run past the end");
    }
    {
        Table t;
        t.add("META", 4, 4);
        t.bytes.resize(t.bytes.size() + 8, 0);  // bytes after the last section
        expect(find_sections(t.bytes.data(), t.bytes.size(), t.header(), &s, &d), SEAM_ERROR_MALFORMED, d, "sections end");
    }
}

Sections present(std::initializer_list<SectionIndex> which) {
    Sections s;
    std::memset(&s, 0, sizeof s);
    for (SectionIndex k : which) s.at[k].present = true;
    return s;
}

TEST(ReaderSteps, SectionSetRules) {
    Header plain{}, quantised{}, imaged{};
    quantised.flags = SEAM_FLAG_QUANTIZED;
    imaged.flags = SEAM_FLAG_HAS_IMAGE;
    seam_diagnostic d{};
    const auto all = {kFlat, kTarget, kUv, kTriangles, kAssignment, kCorners, kMeta};
    EXPECT_EQ(check_section_set(plain, present(all), &d), SEAM_OK) << d.message;
    const std::pair<SectionIndex, const char*> required[] = {{kUv, "UV00"}, {kTriangles, "TRIS"}, {kAssignment, "ASGN"},
                                                             {kCorners, "CORN"}, {kMeta, "META"}, {kFlat, "FLAT"},
                                                             {kTarget, "TRGT"}};
    for (const auto& [index, name] : required) {
        Sections s = present(all);
        s.at[index].present = false;
        expect(check_section_set(plain, s, &d), SEAM_ERROR_MISSING_SECTION, d, name);
    }
    expect(check_section_set(quantised, present({kUv, kTriangles, kAssignment, kCorners, kMeta}), &d),
           SEAM_ERROR_MISSING_SECTION, d, "QPOS section: the quantised flag is set");
    expect(check_section_set(quantised, present({kQuantized, kFlat, kUv, kTriangles, kAssignment, kCorners, kMeta}), &d),
           SEAM_ERROR_MALFORMED, d, "present in a quantised file");
    expect(check_section_set(plain, present({kQuantized, kFlat, kTarget, kUv, kTriangles, kAssignment, kCorners, kMeta}), &d),
           SEAM_ERROR_MALFORMED, d, "quantised flag is not set");
    expect(check_section_set(imaged, present(all), &d), SEAM_ERROR_MALFORMED, d, "IMAG section: absent but the image flag is set");
    expect(check_section_set(plain, present({kImage, kFlat, kTarget, kUv, kTriangles, kAssignment, kCorners, kMeta}), &d),
           SEAM_ERROR_MALFORMED, d, "IMAG section: present but the image flag is clear");
}

TEST(ReaderSteps, SectionSizeRules) {
    Header h{};
    h.vertex_count = 4;
    h.triangle_count = 2;
    h.corner_count = 3;
    Sections s = present({kFlat, kTarget, kUv, kTriangles, kAssignment, kCorners, kMeta});
    const uint32_t sizes[kSectionKinds] = {48, 48, 0, 32, 24, 16, 24, SEAM_META_SIZE, 0, 16};
    for (int k = 0; k < kSectionKinds; ++k) s.at[k].size = sizes[k];
    seam_diagnostic d{};
    ASSERT_EQ(check_section_sizes(h, s, &d), SEAM_OK) << d.message;
    const std::pair<SectionIndex, const char*> sized[] = {{kFlat, "FLAT"}, {kTarget, "TRGT"}, {kUv, "UV00"},
                                                          {kTriangles, "TRIS"}, {kAssignment, "ASGN"}, {kCorners, "CORN"}};
    for (const auto& [index, name] : sized) {
        Sections wrong = s;
        wrong.at[index].size += 4;
        expect(check_section_sizes(h, wrong, &d), SEAM_ERROR_MALFORMED, d, name);
    }
    Sections stagger = s;
    stagger.at[kStagger].present = true;
    stagger.at[kStagger].size = 12;
    expect(check_section_sizes(h, stagger, &d), SEAM_ERROR_MALFORMED, d, "STAG section: 12 bytes, the counts demand 16");
    Sections meta = s;
    meta.at[kMeta].size = SEAM_META_SIZE - 4;
    expect(check_section_sizes(h, meta, &d), SEAM_ERROR_MALFORMED, d, "META section");
    meta.at[kMeta].size = SEAM_META_SIZE + 40;  // a later minor's longer META is fine
    EXPECT_EQ(check_section_sizes(h, meta, &d), SEAM_OK);
    Header q = h;
    q.flags = SEAM_FLAG_QUANTIZED;
    Sections qs = s;
    qs.at[kQuantized].present = true;
    qs.at[kQuantized].size = 24 + 4 * 12;
    EXPECT_EQ(check_section_sizes(q, qs, &d), SEAM_OK) << d.message;
    qs.at[kQuantized].size = 4 * 12;
    expect(check_section_sizes(q, qs, &d), SEAM_ERROR_MALFORMED, d, "QPOS");
    Header image = h;
    image.flags = SEAM_FLAG_HAS_IMAGE;
    expect(check_section_sizes(image, s, &d), SEAM_ERROR_MALFORMED, d, "IMAG section: empty");
    Sections view = s;
    view.at[kView].present = true;
    view.at[kView].size = SEAM_VIEW_SIZE - 8;
    expect(check_section_sizes(h, view, &d), SEAM_ERROR_MALFORMED, d, "VIEW section: 64 bytes, at least 72 needed");
    view.at[kView].size = SEAM_VIEW_SIZE + 8;  // a later minor's longer VIEW is fine
    EXPECT_EQ(check_section_sizes(h, view, &d), SEAM_OK) << d.message;
}

TEST(ReaderSteps, IndexRules) {
    Header h{};
    h.vertex_count = 3;
    h.triangle_count = 1;
    h.corner_count = 2;
    uint32_t tris[3] = {0, 1, 2}, asgn[3] = {0, 1, 1};
    Sections s = present({kTriangles, kAssignment});
    s.at[kTriangles].data = reinterpret_cast<const uint8_t*>(tris);
    s.at[kAssignment].data = reinterpret_cast<const uint8_t*>(asgn);
    seam_diagnostic d{};
    EXPECT_EQ(check_indices(h, s, &d), SEAM_OK);
    tris[2] = 3;
    expect(check_indices(h, s, &d), SEAM_ERROR_INDEX_OUT_OF_RANGE, d, "triangle 0 uses vertex 3, vertex_count is 3");
    tris[2] = 0xFFFFFFFFu;
    expect(check_indices(h, s, &d), SEAM_ERROR_INDEX_OUT_OF_RANGE, d, "uses vertex 4294967295");
    tris[2] = 2;
    asgn[1] = 2;
    expect(check_indices(h, s, &d), SEAM_ERROR_INDEX_OUT_OF_RANGE, d, "vertex 1 uses corner 2, corner_count is 2");
}

TEST(ReaderSteps, ValueRules) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    Header h{};
    h.vertex_count = 2;
    h.corner_count = 1;
    uint8_t flat[24] = {}, target[24] = {}, uv[16] = {}, corn[8] = {}, stag[8] = {};
    Sections s = present({kFlat, kTarget, kUv, kCorners});
    s.at[kFlat].data = flat;
    s.at[kTarget].data = target;
    s.at[kUv].data = uv;
    s.at[kCorners].data = corn;
    s.at[kStagger].data = stag;
    seam_diagnostic d{};
    ASSERT_EQ(check_values(h, s, &d), SEAM_OK) << d.message;
    struct Rule {
        uint8_t* where;
        float value;
        bool stagger;
        const char* word;
    };
    const Rule rules[] = {
        {flat + 20, nan, false, "FLAT section: coordinate 5 is not finite"},
        {target + 4, -inf, false, "TRGT section: coordinate 1 is not finite"},
        {uv + 12, 1.5f, false, "UV00 section: value 3 is not in [0, 1]"},
        {uv, -0.0001f, false, "UV00 section: value 0"},
        {corn + 4, inf, false, "CORN section: value 1 is not finite"},
        {stag + 4, 2.0f, true, "STAG section: key 1 is not in [0, 1]"},
    };
    for (const Rule& rule : rules) {
        float saved;
        std::memcpy(&saved, rule.where, 4);
        put_f32(rule.where, rule.value);
        Sections t = s;
        t.at[kStagger].present = rule.stagger;
        expect(check_values(h, t, &d), SEAM_ERROR_MALFORMED, d, rule.word);
        std::memcpy(rule.where, &saved, 4);
    }
    // The QPOS box: finite, max >= min on each axis.
    Header q = h;
    q.flags = SEAM_FLAG_QUANTIZED;
    uint8_t qpos[24 + 2 * 12] = {};
    const float box[6] = {0, 0, 0, 1, 1, 1};
    std::memcpy(qpos, box, sizeof box);
    Sections qs = present({kQuantized, kUv, kCorners});
    qs.at[kQuantized].data = qpos;
    qs.at[kUv].data = uv;
    qs.at[kCorners].data = corn;
    EXPECT_EQ(check_values(q, qs, &d), SEAM_OK) << d.message;
    put_f32(qpos + 16, -1.0f);  // max y below min y
    expect(check_values(q, qs, &d), SEAM_ERROR_MALFORMED, d, "box max < min on axis 1");
    put_f32(qpos + 16, nan);
    expect(check_values(q, qs, &d), SEAM_ERROR_MALFORMED, d, "box value 4 is not finite");
}

TEST(ReaderSteps, MetaRules) {
    const Bytes good = quad_file();
    Header h;
    Sections s;
    ASSERT_EQ(read_header(good.data(), good.size(), &h, nullptr), SEAM_OK);
    ASSERT_EQ(find_sections(good.data(), good.size(), h, &s, nullptr), SEAM_OK);
    seam_info info{};
    seam_diagnostic d{};
    ASSERT_EQ(read_meta(s.at[kMeta], &info, &d), SEAM_OK) << d.message;
    EXPECT_EQ(info.image_width, 64u);
    EXPECT_EQ(info.seed, 42u);
    EXPECT_STREQ(info.algorithm, "ls-best");
    EXPECT_DOUBLE_EQ(info.objective, 0.25);
    Bytes meta(s.at[kMeta].data, s.at[kMeta].data + SEAM_META_SIZE);
    put_u32(meta, 52, 0);  // image height 0
    const Section zero{meta.data(), SEAM_META_SIZE, true};
    expect(read_meta(zero, &info, &d), SEAM_ERROR_MALFORMED, d, "META section: image size 64x0");
    std::memcpy(meta.data() + 64, "bad\x01name", 8);  // control characters in a name are shown as '?'
    put_u32(meta, 52, 64);
    ASSERT_EQ(read_meta(zero, &info, &d), SEAM_OK);
    EXPECT_STREQ(info.algorithm, "bad?name");
}

TEST(ReaderSteps, ViewRules) {
    seam_info info{};
    seam_diagnostic d{};
    const Section absent{nullptr, 0, false};
    for (int axis = 0; axis < 3; ++axis) {
        info.up_axis = axis;
        ASSERT_EQ(read_view(absent, &info, &d), SEAM_OK);
        EXPECT_EQ(info.has_view, 0);
        EXPECT_EQ(std::memcmp(info.view, seam_legacy_views[axis], sizeof info.view), 0) << "axis " << axis;
    }
    const double c = std::cos(1.0), s = std::sin(1.0);
    double r[10] = {c, -s, 0, 0, 0, -1, s, c, 0, 99};  // R = [[c, -s, 0], [0, 0, -1], [s, c, 0]], det +1; a trailing f64
    const Section view{reinterpret_cast<const uint8_t*>(r), sizeof r, true};
    info.up_axis = 2;
    ASSERT_EQ(read_view(view, &info, &d), SEAM_OK) << d.message;
    EXPECT_EQ(info.has_view, 1);
    for (int k = 0; k < 9; ++k) EXPECT_EQ(info.view[k / 3][k % 3], r[k]);
    r[6] = -s, r[7] = -c;  // row 2 negated: det -1
    expect(read_view(view, &info, &d), SEAM_ERROR_MALFORMED, d, "VIEW section: determinant -1");
    r[6] = s, r[7] = 2 * c;
    expect(read_view(view, &info, &d), SEAM_ERROR_MALFORMED, d, "VIEW section: not a rotation, (R R^T - I)[0][2]");
    r[7] = std::numeric_limits<double>::quiet_NaN();
    expect(read_view(view, &info, &d), SEAM_ERROR_MALFORMED, d, "VIEW section: entry 7 is nan");
}

void* failing_alloc(void*, size_t) { return nullptr; }
void no_free(void*, void*) {}

TEST(ReaderSteps, QuantisedPositionsDecodeOrFail) {
    Header h{};
    h.vertex_count = 1;
    uint8_t qpos[24 + 12];
    const float box[6] = {-1, 0, 2, 1, 4, 2};
    std::memcpy(qpos, box, sizeof box);
    const uint16_t codes[6] = {0, 65535, 32768, 65535, 0, 7};
    std::memcpy(qpos + 24, codes, sizeof codes);
    const Section s{qpos, sizeof qpos, true};
    const seam_runtime::Allocator heap = seam_runtime::Allocator::from(nullptr);
    float* positions = nullptr;
    seam_diagnostic d{};
    ASSERT_EQ(decode_quantized(h, s, heap, &positions, &d), SEAM_OK) << d.message;
    EXPECT_EQ(positions[0], -1.0f);
    EXPECT_EQ(positions[1], 4.0f);
    EXPECT_EQ(positions[2], 2.0f);  // a zero-extent axis decodes to its minimum
    EXPECT_EQ(positions[3], 1.0f);
    float lo[3], hi[3];
    compute_bounds(positions, positions + 3, 1, lo, hi);
    EXPECT_EQ(lo[0], -1.0f);
    EXPECT_EQ(hi[0], 1.0f);
    EXPECT_EQ(lo[1], 0.0f);
    EXPECT_EQ(hi[1], 4.0f);
    heap.release(positions);
    // A finite box whose extent overflows float decodes to infinity: refused.
    const float huge[6] = {-3e38f, 0, 0, 3e38f, 1, 1};
    std::memcpy(qpos, huge, sizeof huge);
    positions = nullptr;
    expect(decode_quantized(h, s, heap, &positions, &d), SEAM_ERROR_MALFORMED, d, "decodes to a non-finite value");
    heap.release(positions);
    const seam_allocator none = {&failing_alloc, &no_free, nullptr};
    expect(decode_quantized(h, s, seam_runtime::Allocator::from(&none), &positions, &d), SEAM_ERROR_OUT_OF_MEMORY, d,
           "cannot allocate");
    EXPECT_EQ(positions, nullptr);
}

}  // namespace
