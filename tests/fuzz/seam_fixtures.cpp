// seam_fixtures.cpp: builds the fuzz corpus and the bad-file fixtures (see seam_fixtures.h).
#include "seam_fixtures.h"
#include "seam_samples.h"

#include "io/seam_writer.h"
#include "seam_result_names.h"
#include "seamless/seam_format.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

namespace seamless::fuzz {
namespace {

using seamless::bake::encode_seam;
using seamless::bake::SeamContents;
using Bytes = std::vector<uint8_t>;

void put_u16(Bytes& b, size_t at, uint16_t v) { std::memcpy(b.data() + at, &v, 2); }
void put_u32(Bytes& b, size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); }
void put_f32(Bytes& b, size_t at, float v) { std::memcpy(b.data() + at, &v, 4); }
void put_f64(Bytes& b, size_t at, double v) { std::memcpy(b.data() + at, &v, 8); }
uint32_t get_u32(const Bytes& b, size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

// Recomputes the checksum, so that a tampered file reaches the check it is meant for.
void reseal(Bytes& b) {
    uint32_t crc = seam_crc32(0, b.data(), SEAM_OFFSET_CHECKSUM);
    crc = seam_crc32(crc, b.data() + SEAM_HEADER_SIZE, b.size() - SEAM_HEADER_SIZE);
    put_u32(b, SEAM_OFFSET_CHECKSUM, crc);
}

// A .seam file taken apart into its header and sections, to be edited and put back together.
struct Parts {
    Bytes header;
    std::vector<std::pair<uint32_t, Bytes>> sections;

    Bytes& payload(uint32_t tag) {
        for (auto& s : sections)
            if (s.first == tag) return s.second;
        throw std::logic_error("fixture: no such section");
    }
    void remove(uint32_t tag) {
        for (size_t i = 0; i < sections.size(); ++i)
            if (sections[i].first == tag) {
                sections.erase(sections.begin() + static_cast<long>(i));
                return;
            }
        throw std::logic_error("fixture: no such section");
    }
    void set_u32(size_t at, uint32_t v) { put_u32(header, at, v); }
};

Parts split(const Bytes& b) {
    Parts p;
    const uint32_t header_size = get_u32(b, SEAM_OFFSET_HEADER_SIZE);
    p.header.assign(b.begin(), b.begin() + header_size);
    size_t at = header_size;
    while (at < b.size()) {
        const uint32_t tag = get_u32(b, at), size = get_u32(b, at + 4);
        p.sections.emplace_back(tag, Bytes(b.begin() + static_cast<long>(at + 8), b.begin() + static_cast<long>(at + 8 + size)));
        at += 8 + ((size + 3u) & ~3u);
    }
    return p;
}

// Puts the parts together with file_size, section_count and checksum made right.
Bytes join(const Parts& p) {
    Bytes b = p.header;
    for (const auto& s : p.sections) {
        b.resize(b.size() + 8);
        put_u32(b, b.size() - 8, s.first);
        put_u32(b, b.size() - 4, static_cast<uint32_t>(s.second.size()));
        b.insert(b.end(), s.second.begin(), s.second.end());
        while (b.size() % 4) b.push_back(0);
    }
    put_u32(b, SEAM_OFFSET_FILE_SIZE, static_cast<uint32_t>(b.size()));
    put_u32(b, SEAM_OFFSET_SECTION_COUNT, static_cast<uint32_t>(p.sections.size()));
    reseal(b);
    return b;
}

// A 4x4 RGB PNG (a 2x2 checker of 2-pixel squares), made here so that it is byte-for-byte the same
// everywhere: zlib "stored" blocks, no compressor involved. PNG's CRC is the format's CRC-32.
Bytes tiny_png() {
    const uint32_t w = 4, h = 4;
    Bytes raw;  // filter byte 0 + RGB per row
    for (uint32_t y = 0; y < h; ++y) {
        raw.push_back(0);
        for (uint32_t x = 0; x < w; ++x) {
            const uint8_t v = ((x / 2 + y / 2) % 2) ? 0x20 : 0xE0;
            raw.insert(raw.end(), {v, v, v});
        }
    }
    Bytes z = {0x78, 0x01, 0x01};  // zlib header, one final stored block
    const uint16_t len = static_cast<uint16_t>(raw.size()), nlen = static_cast<uint16_t>(~len);
    z.insert(z.end(), {static_cast<uint8_t>(len), static_cast<uint8_t>(len >> 8), static_cast<uint8_t>(nlen),
                       static_cast<uint8_t>(nlen >> 8)});
    z.insert(z.end(), raw.begin(), raw.end());
    uint32_t a = 1, bsum = 0;
    for (uint8_t c : raw) {
        a = (a + c) % 65521;
        bsum = (bsum + a) % 65521;
    }
    const uint32_t adler = (bsum << 16) | a;
    z.insert(z.end(), {static_cast<uint8_t>(adler >> 24), static_cast<uint8_t>(adler >> 16),
                       static_cast<uint8_t>(adler >> 8), static_cast<uint8_t>(adler)});

    Bytes png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    const auto be32 = [&png](uint32_t v) {
        png.insert(png.end(), {static_cast<uint8_t>(v >> 24), static_cast<uint8_t>(v >> 16),
                               static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)});
    };
    const auto chunk = [&](const char* type, const Bytes& data) {
        be32(static_cast<uint32_t>(data.size()));
        const size_t start = png.size();
        png.insert(png.end(), type, type + 4);
        png.insert(png.end(), data.begin(), data.end());
        be32(seam_crc32(0, png.data() + start, png.size() - start));
    };
    chunk("IHDR", {0, 0, 0, static_cast<uint8_t>(w), 0, 0, 0, static_cast<uint8_t>(h), 8, 2, 0, 0, 0});
    chunk("IDAT", z);
    chunk("IEND", {});
    return png;
}

// The format tests' quad: 4 vertices, 2 triangles, 3 corners of a 64x64 image.
SeamContents quad() { return seamless::testing::quad_contents(); }

// A hexagonal prism (12 vertices, 20 triangles) over the 6 corners of a hexagon drawn in a 64x64 image:
// the top and bottom vertex of each side edge are assigned the same corner.
SeamContents prism() {
    SeamContents c;
    // cos and sin of i * 60 degrees, spelled out so that no libm's rounding enters the bytes.
    const float kCos[6] = {1, 0.5f, -0.5f, -1, -0.5f, 0.5f};
    const float kSin[6] = {0, 0.8660254f, 0.8660254f, 0, -0.8660254f, -0.8660254f};
    for (int level = 0; level < 2; ++level) {
        for (int i = 0; i < 6; ++i) {
            const float x = kCos[i], y = kSin[i];
            c.target.insert(c.target.end(), {x, y, level * 0.5f});
            c.flat.insert(c.flat.end(), {x, y, 0.0f});
            const float px = 32 + 28 * x, py = 32 - 28 * y;  // image: y down
            if (level == 0) c.corners.insert(c.corners.end(), {px, py});
            c.uvs.insert(c.uvs.end(), {px / 64, py / 64});
            c.assignment.push_back(static_cast<uint32_t>(i));
            c.stagger.push_back(level ? 1.0f : static_cast<float>(i) / 6);
        }
    }
    for (uint32_t i = 0; i < 6; ++i) {
        const uint32_t j = (i + 1) % 6;
        c.indices.insert(c.indices.end(), {i, j, j + 6, i, j + 6, i + 6});  // side quad
    }
    for (uint32_t k = 1; k + 1 < 6; ++k) {
        c.indices.insert(c.indices.end(), {0, k + 1, k});           // bottom cap, seen from below
        c.indices.insert(c.indices.end(), {6, 6 + k, 6 + k + 1});   // top cap
    }
    c.objective = 3.5;
    c.f1 = 6;
    c.f2 = 1;
    c.seed = 7;
    c.image_width = 64;
    c.image_height = 64;
    c.view = seamless::bake::legacy_view(1);
    c.algorithm = "ils";
    c.tool_version = "0.1.0";
    return c;
}

}  // namespace

std::vector<FoundFixture> found_by_fuzzing() {
    return {
        {"found_qpos_decodes_to_inf.seam", SEAM_ERROR_MALFORMED,
         "crash-16890be3 (resealed): QPOS box z in [-FLT_MAX, 0.5], code 65535 decoded to +inf"},
    };
}

std::vector<Fixture> make_seam_fixtures() {
    std::vector<Fixture> out;
    const auto good = [&out](const std::string& name, Bytes bytes, const std::string& why) {
        out.push_back({"corpus/" + name + ".seam", std::move(bytes), SEAM_OK, why});
    };
    const auto bad = [&out](const std::string& name, Bytes bytes, seam_result expected, const std::string& why) {
        out.push_back({"bad/" + name + ".seam", std::move(bytes), expected, why});
    };
    const float kNaN = std::numeric_limits<float>::quiet_NaN();
    const float kInf = std::numeric_limits<float>::infinity();

    // ---- the seed corpus: files that load
    const Bytes plain = encode_seam(quad());
    good("plain", plain, "the format tests' quad");
    SeamContents q = quad();
    q.quantize = true;
    const Bytes quantised = encode_seam(q);
    good("quantised", quantised, "the quad with QPOS");
    SeamContents img = quad();
    img.image = tiny_png();
    img.image_width = img.image_height = 4;
    img.corners = {0, 4, 4, 4, 4, 0};
    const Bytes with_image = encode_seam(img);
    good("image", with_image, "the quad with a 4x4 PNG in IMAG");
    SeamContents st = quad();
    st.stagger = {0, 0.5f, 1, 0.25f};
    const Bytes with_stagger = encode_seam(st);
    good("stagger", with_stagger, "the quad with STAG");
    SeamContents pr = prism();
    pr.stagger.clear();
    good("prism", encode_seam(pr), "a hexagonal prism, 12 vertices");
    SeamContents all = prism();
    all.quantize = true;
    all.image = tiny_png();
    good("prism_quantised_image_stagger", encode_seam(all), "the prism with QPOS, IMAG and STAG");
    SeamContents one;
    one.flat = {0, 0, 0};
    one.target = {0, 0, 1};
    one.uvs = {0.5f, 0.5f};
    one.assignment = {0};
    one.corners = {0.5f, 0.5f};
    one.algorithm = "greedy";
    one.tool_version = "0.1.0";
    good("one_vertex_no_triangles", encode_seam(one), "vertex_count 1, triangle_count 0 (empty TRIS)");
    {
        // What a later 1.x writer may make: minor 3, a longer header, a longer META, an unknown section.
        Parts p = split(plain);
        put_u16(p.header, SEAM_OFFSET_VERSION_MINOR, 3);
        p.header.resize(48, 0);
        p.set_u32(SEAM_OFFSET_HEADER_SIZE, 48);
        p.payload(SEAM_TAG_META).resize(SEAM_META_SIZE + 8, 0xAB);
        p.sections.insert(p.sections.begin() + 2, {SEAM_FOURCC('X', 'T', 'R', 'A'), Bytes{1, 2, 3, 4, 5}});
        good("future_minor", join(p), "version 1.3: header_size 48, META 104 bytes, an unknown XTRA section");
    }
    // Format 1.1: the prism with an oblique view, R = Rz(0.35) Ry(-0.5) Rx(0.9) (seam_samples.h's
    // rotation_view), spelled out to the bit so that no libm's rounding enters the bytes.
    SeamContents oblique = prism();
    oblique.stagger.clear();
    oblique.view = {0x1.a614c1be74029p-1, -0x1.21c136bcf8aaep-1, -0x1.73cf4732a2640p-7,
                    0x1.3424ab9ce853bp-2, 0x1.d212a36e47b56p-2,  -0x1.ad1197ea6c49fp-1,
                    0x1.eaee8744b05f0p-2, 0x1.5ff75a9ed4a5cp-1,  0x1.174d9eb703c5dp-1};
    const Bytes with_view = encode_seam(oblique);
    good("oblique_view", with_view, "format 1.1: the prism with an oblique VIEW");

    // ---- bad files, in the order of docs/format.md "Validation"
    bad("empty", {}, SEAM_ERROR_TRUNCATED, "0 bytes");
    bad("truncated_header", Bytes(plain.begin(), plain.begin() + 20), SEAM_ERROR_TRUNCATED, "20 of the 40 header bytes");
    {
        Bytes b = plain;
        b[0] = 'M';
        b[3] = 'S';
        bad("bad_magic", b, SEAM_ERROR_BAD_MAGIC, "magic \"MEAS\"");
    }
    {
        Bytes b = plain;
        put_u16(b, SEAM_OFFSET_VERSION_MAJOR, 2);
        reseal(b);
        bad("bad_version", b, SEAM_ERROR_UNSUPPORTED_VERSION, "format version 2.0");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_HEADER_SIZE, 42);
        reseal(b);
        bad("header_size_not_multiple_of_4", b, SEAM_ERROR_MALFORMED, "header_size 42");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_HEADER_SIZE, 36);
        reseal(b);
        bad("header_size_too_small", b, SEAM_ERROR_MALFORMED, "header_size 36");
    }
    bad("truncated", Bytes(plain.begin(), plain.begin() + static_cast<long>(plain.size() / 2)), SEAM_ERROR_TRUNCATED,
        "the first half of plain.seam: file_size > the bytes present");
    {
        Bytes b = plain;
        b.insert(b.end(), {0, 0, 0, 0});
        bad("trailing_bytes", b, SEAM_ERROR_MALFORMED, "4 bytes after file_size");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_VERTEX_COUNT, 0);
        reseal(b);
        bad("vertex_count_zero", b, SEAM_ERROR_LIMIT, "vertex_count 0");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_VERTEX_COUNT, SEAM_MAX_VERTICES + 1);
        reseal(b);
        bad("vertex_count_over_cap", b, SEAM_ERROR_LIMIT, "vertex_count 2^24 + 1");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_TRIANGLE_COUNT, 0xFFFFFFFFu);
        reseal(b);
        bad("triangle_count_over_cap", b, SEAM_ERROR_LIMIT, "triangle_count 2^32 - 1");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_CORNER_COUNT, 0);
        reseal(b);
        bad("corner_count_zero", b, SEAM_ERROR_LIMIT, "corner_count 0");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_SECTION_COUNT, SEAM_MAX_SECTIONS + 1);
        reseal(b);
        bad("section_count_over_cap", b, SEAM_ERROR_LIMIT, "section_count 1025");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_FLAGS, 1u << 5);
        reseal(b);
        bad("unknown_flag", b, SEAM_ERROR_MALFORMED, "flag bit 5");
    }
    {
        Bytes b = plain;
        b[b.size() - 1] ^= 0x01;
        bad("checksum_mismatch", b, SEAM_ERROR_CHECKSUM, "one bit of the last byte flipped");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_CHECKSUM, get_u32(b, SEAM_OFFSET_CHECKSUM) ^ 0x80000000u);
        bad("checksum_field_damaged", b, SEAM_ERROR_CHECKSUM, "the stored checksum itself damaged");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_SECTION_COUNT, get_u32(b, SEAM_OFFSET_SECTION_COUNT) + 1);
        reseal(b);
        bad("section_count_too_many", b, SEAM_ERROR_TRUNCATED, "one section more than the file holds");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_OFFSET_SECTION_COUNT, get_u32(b, SEAM_OFFSET_SECTION_COUNT) - 1);
        reseal(b);
        bad("section_count_too_few", b, SEAM_ERROR_MALFORMED, "sections end before file_size");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_HEADER_SIZE + 4, 0xFFFFFFF0u);  // FLAT's size
        reseal(b);
        bad("section_size_past_end", b, SEAM_ERROR_TRUNCATED, "FLAT claims 0xFFFFFFF0 bytes");
    }
    {
        Bytes b = plain;
        put_u32(b, SEAM_HEADER_SIZE + 4, 0xFFFFFFFFu);  // padded size overflows 32 bits
        reseal(b);
        bad("section_size_padding_overflow", b, SEAM_ERROR_TRUNCATED, "FLAT claims 0xFFFFFFFF bytes (padding wraps in 32 bits)");
    }
    {
        Parts p = split(plain);
        p.sections.push_back({SEAM_TAG_ASGN, p.payload(SEAM_TAG_ASGN)});
        bad("duplicate_section", join(p), SEAM_ERROR_MALFORMED, "ASGN twice");
    }
    {
        Parts p = split(plain);
        p.remove(SEAM_TAG_META);
        bad("missing_meta", join(p), SEAM_ERROR_MISSING_SECTION, "no META");
    }
    {
        Parts p = split(plain);
        p.remove(SEAM_TAG_TRIS);
        bad("missing_tris", join(p), SEAM_ERROR_MISSING_SECTION, "no TRIS");
    }
    {
        Parts p = split(plain);
        p.remove(SEAM_TAG_TRGT);
        bad("missing_trgt", join(p), SEAM_ERROR_MISSING_SECTION, "no TRGT in an unquantised file");
    }
    {
        Parts p = split(quantised);
        p.remove(SEAM_TAG_QPOS);
        bad("quantised_without_qpos", join(p), SEAM_ERROR_MISSING_SECTION, "quantised flag set, no QPOS");
    }
    {
        Parts p = split(plain);
        const Bytes qpos = split(quantised).payload(SEAM_TAG_QPOS);
        p.sections.push_back({SEAM_TAG_QPOS, qpos});
        bad("qpos_without_flag", join(p), SEAM_ERROR_MALFORMED, "QPOS in a file without the quantised flag");
    }
    {
        Parts p = split(quantised);
        const Bytes flat = split(plain).payload(SEAM_TAG_FLAT);
        p.sections.push_back({SEAM_TAG_FLAT, flat});
        bad("flat_in_quantised", join(p), SEAM_ERROR_MALFORMED, "FLAT in a quantised file");
    }
    {
        Parts p = split(plain);
        p.set_u32(SEAM_OFFSET_FLAGS, SEAM_FLAG_HAS_IMAGE);
        bad("image_flag_without_imag", join(p), SEAM_ERROR_MALFORMED, "image flag set, no IMAG");
    }
    {
        Parts p = split(with_image);
        p.set_u32(SEAM_OFFSET_FLAGS, 0);
        bad("imag_without_flag", join(p), SEAM_ERROR_MALFORMED, "IMAG present, image flag clear");
    }
    {
        Parts p = split(with_image);
        p.payload(SEAM_TAG_IMAG).clear();
        bad("imag_empty", join(p), SEAM_ERROR_MALFORMED, "IMAG of 0 bytes");
    }
    {
        Parts p = split(plain);
        p.set_u32(SEAM_OFFSET_VERTEX_COUNT, 5);
        bad("vertex_count_disagrees", join(p), SEAM_ERROR_MALFORMED, "vertex_count 5, the sections hold 4");
    }
    {
        Parts p = split(plain);
        p.payload(SEAM_TAG_TRIS).resize(16);
        bad("tris_size_not_multiple_of_12", join(p), SEAM_ERROR_MALFORMED, "TRIS of 16 bytes for 2 triangles");
    }
    {
        Parts p = split(with_stagger);
        p.payload(SEAM_TAG_STAG).resize(12);
        bad("stag_size_wrong", join(p), SEAM_ERROR_MALFORMED, "STAG of 3 keys for 4 vertices");
    }
    {
        Parts p = split(quantised);
        p.payload(SEAM_TAG_QPOS).resize(24 + 4 * 12 - 2);
        bad("qpos_size_wrong", join(p), SEAM_ERROR_MALFORMED, "QPOS 2 bytes short");
    }
    {
        Parts p = split(plain);
        p.payload(SEAM_TAG_META).resize(SEAM_META_SIZE - 4);
        bad("meta_short", join(p), SEAM_ERROR_MALFORMED, "META of 92 bytes");
    }
    {
        Parts p = split(plain);
        put_u32(p.payload(SEAM_TAG_TRIS), 4 * 4, 4);
        bad("triangle_index_out_of_range", join(p), SEAM_ERROR_INDEX_OUT_OF_RANGE, "triangle 1 uses vertex 4 of 4");
    }
    {
        Parts p = split(plain);
        put_u32(p.payload(SEAM_TAG_TRIS), 0, 0xFFFFFFFFu);
        bad("triangle_index_max", join(p), SEAM_ERROR_INDEX_OUT_OF_RANGE, "triangle 0 uses vertex 2^32 - 1");
    }
    {
        Parts p = split(plain);
        put_u32(p.payload(SEAM_TAG_ASGN), 3 * 4, 3);
        bad("assignment_index_out_of_range", join(p), SEAM_ERROR_INDEX_OUT_OF_RANGE, "vertex 3 uses corner 3 of 3");
    }
    {
        Parts p = split(plain);
        put_f32(p.payload(SEAM_TAG_FLAT), 2 * 4, kNaN);
        bad("nan_flat_position", join(p), SEAM_ERROR_MALFORMED, "a NaN in FLAT");
    }
    {
        Parts p = split(plain);
        put_f32(p.payload(SEAM_TAG_TRGT), 11 * 4, -kInf);
        bad("inf_target_position", join(p), SEAM_ERROR_MALFORMED, "-inf in TRGT");
    }
    {
        Parts p = split(plain);
        put_f32(p.payload(SEAM_TAG_UV00), 0, 1.5f);
        bad("uv_above_one", join(p), SEAM_ERROR_MALFORMED, "a UV of 1.5");
    }
    {
        Parts p = split(plain);
        put_f32(p.payload(SEAM_TAG_UV00), 4, kNaN);
        bad("nan_uv", join(p), SEAM_ERROR_MALFORMED, "a NaN UV");
    }
    {
        Parts p = split(plain);
        put_f32(p.payload(SEAM_TAG_CORN), 4, kInf);
        bad("inf_corner", join(p), SEAM_ERROR_MALFORMED, "an infinite corner");
    }
    {
        Parts p = split(with_stagger);
        put_f32(p.payload(SEAM_TAG_STAG), 4, -0.25f);
        bad("stagger_below_zero", join(p), SEAM_ERROR_MALFORMED, "a stagger key of -0.25");
    }
    {
        Parts p = split(quantised);
        put_f32(p.payload(SEAM_TAG_QPOS), 4, kNaN);
        bad("qpos_box_nan", join(p), SEAM_ERROR_MALFORMED, "a NaN in the QPOS box");
    }
    {
        Parts p = split(quantised);
        put_f32(p.payload(SEAM_TAG_QPOS), 0, 2.0f);  // min x above max x (1)
        bad("qpos_box_inverted", join(p), SEAM_ERROR_MALFORMED, "QPOS box min x 2 > max x 1");
    }
    {
        Parts p = split(quantised);
        put_f32(p.payload(SEAM_TAG_QPOS), 0, -std::numeric_limits<float>::max());
        put_f32(p.payload(SEAM_TAG_QPOS), 12, std::numeric_limits<float>::max());
        bad("qpos_box_extent_overflows", join(p), SEAM_ERROR_MALFORMED,
            "QPOS box x in [-FLT_MAX, FLT_MAX]: max - min is +inf, positions decode to NaN / inf");
    }
    {
        Parts p = split(plain);
        put_u32(p.payload(SEAM_TAG_META), 48, 0);
        bad("image_width_zero", join(p), SEAM_ERROR_MALFORMED, "META image width 0");
    }
    {
        Parts p = split(with_view);
        p.payload(SEAM_TAG_VIEW).resize(SEAM_VIEW_SIZE - 8);
        bad("view_short", join(p), SEAM_ERROR_MALFORMED, "VIEW of 64 bytes");
    }
    {
        Parts p = split(with_view);
        p.sections.push_back({SEAM_TAG_VIEW, p.payload(SEAM_TAG_VIEW)});
        bad("view_twice", join(p), SEAM_ERROR_MALFORMED, "VIEW twice");
    }
    {
        Parts p = split(with_view);
        put_f64(p.payload(SEAM_TAG_VIEW), 8 * 4, std::numeric_limits<double>::quiet_NaN());
        bad("view_nan", join(p), SEAM_ERROR_MALFORMED, "a NaN in VIEW");
    }
    {
        Parts p = split(with_view);
        put_f64(p.payload(SEAM_TAG_VIEW), 0, 1.0);
        bad("view_not_orthonormal", join(p), SEAM_ERROR_MALFORMED, "VIEW's R[0][0] set to 1: row 0 not a unit vector");
    }
    {
        Parts p = split(with_view);
        for (int k = 6; k < 9; ++k) put_f64(p.payload(SEAM_TAG_VIEW), 8 * static_cast<size_t>(k), -oblique.view[static_cast<size_t>(k)]);
        bad("view_mirrored", join(p), SEAM_ERROR_MALFORMED, "VIEW's row 2 negated: det -1, a mirror");
    }
    return out;
}

std::string manifest_text(const std::vector<Fixture>& fixtures) {
    std::string text =
        "# Bad .seam fixtures and the seam_result the reader must give each (docs/format.md, \"Validation\").\n"
        "# Format: file RESULT_NAME  # problem. Checked by seam_fuzz_replay_tests; written by\n"
        "# seam_fuzz_make_fixtures (see docs/fuzzing.md); do not edit by hand.\n";
    for (const Fixture& f : fixtures) {
        if (f.path.rfind("bad/", 0) != 0) continue;
        text += f.path.substr(4) + " " + result_name(f.expected) + "  # " + f.why + "\n";
    }
    for (const FoundFixture& f : found_by_fuzzing())
        text += std::string(f.file) + " " + result_name(f.expected) + "  # found by fuzzing: " + f.why + "\n";
    return text;
}

}  // namespace seamless::fuzz
