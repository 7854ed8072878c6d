// seam_writer.cpp: the .seam encoder; the layout is docs/format.md, the constants runtime's seam_format.h.
#include "io/seam_writer.h"

#include "seamless/seam_format.h"
#include "seamless/seamless.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace seamless::bake {
namespace {

class ByteWriter {
public:
    void u16(uint16_t v) { raw(&v, 2); }
    void u32(uint32_t v) { raw(&v, 4); }
    void u64(uint64_t v) { raw(&v, 8); }
    void f32(float v) { raw(&v, 4); }
    void f64(double v) { raw(&v, 8); }
    void raw(const void* p, size_t n) {
        const auto* b = static_cast<const uint8_t*>(p);
        bytes_.insert(bytes_.end(), b, b + n);
    }
    void name(const std::string& s) {
        char field[SEAM_NAME_FIELD_SIZE] = {};
        std::memcpy(field, s.data(), std::min(s.size(), sizeof field));
        raw(field, sizeof field);
    }
    void pad4() {
        while (bytes_.size() % 4) bytes_.push_back(0);
    }
    std::vector<uint8_t>& bytes() { return bytes_; }

private:
    std::vector<uint8_t> bytes_;
};

struct SectionWriter {
    ByteWriter& out;
    uint32_t count = 0;

    template <typename Fill>
    void section(uint32_t tag, Fill fill) {
        out.u32(tag);
        const size_t size_at = out.bytes().size();
        out.u32(0);
        const size_t start = out.bytes().size();
        fill(out);
        const size_t size = out.bytes().size() - start;
        if (size > UINT32_MAX) throw std::length_error("a .seam section exceeds 4 GiB");
        const uint32_t size32 = static_cast<uint32_t>(size);
        std::memcpy(out.bytes().data() + size_at, &size32, 4);
        out.pad4();
        ++count;
    }
};

uint16_t quantize(float v, float lo, float hi) {
    if (!(hi > lo)) return 0;
    const double q = std::round((static_cast<double>(v) - lo) / (static_cast<double>(hi) - lo) * 65535.0);
    return static_cast<uint16_t>(std::clamp(q, 0.0, 65535.0));
}

// A section writer of a float array's bytes.
auto floats_of(const std::vector<float>& v) {
    return [&v](ByteWriter& w) { w.raw(v.data(), v.size() * 4); };
}

// The sections of the positions, UVs, triangles and assignment in the layout `c` asks for.
void write_geometry_sections(SectionWriter& sections, const SeamContents& c) {
    const size_t m = c.assignment.size();
    if (c.compact) {
        const SeamCompact& k = *c.compact;
        sections.section(SEAM_TAG_CVTX, [&](ByteWriter& w) {
            for (float v : k.origin) w.f32(v);
            w.f32(k.step);
            w.raw(k.vertex_stream.data(), k.vertex_stream.size());
        });
        sections.section(SEAM_TAG_CIDX, [&](ByteWriter& w) { w.raw(k.index_stream.data(), k.index_stream.size()); });
        sections.section(SEAM_TAG_FMAP, [&](ByteWriter& w) {
            for (double v : k.flat_map) w.f64(v);
        });
        return;
    }
    if (c.quantize) {
        sections.section(SEAM_TAG_QPOS, [&](ByteWriter& w) {
            float lo[3], hi[3];
            for (int a = 0; a < 3; ++a) {
                lo[a] = hi[a] = c.flat[a];
                for (size_t i = 0; i < m; ++i) {
                    lo[a] = std::min({lo[a], c.flat[i * 3 + a], c.target[i * 3 + a]});
                    hi[a] = std::max({hi[a], c.flat[i * 3 + a], c.target[i * 3 + a]});
                }
            }
            for (float v : lo) w.f32(v);
            for (float v : hi) w.f32(v);
            for (const std::vector<float>* set : {&c.flat, &c.target})
                for (size_t i = 0; i < m * 3; ++i) w.u16(quantize((*set)[i], lo[i % 3], hi[i % 3]));
        });
    } else {
        sections.section(SEAM_TAG_FLAT, floats_of(c.flat));
        sections.section(SEAM_TAG_TRGT, floats_of(c.target));
    }
    sections.section(SEAM_TAG_UV00, floats_of(c.uvs));
    sections.section(SEAM_TAG_TRIS, [&](ByteWriter& w) { w.raw(c.indices.data(), c.indices.size() * 4); });
    sections.section(SEAM_TAG_ASGN, [&](ByteWriter& w) { w.raw(c.assignment.data(), c.assignment.size() * 4); });
}

// META: the objective, the weights, the seed, the image's size, the flags with the legacy axis nearest the
// view (for 1.0 readers), the algorithm and the tool.
void write_meta_section(SectionWriter& sections, const SeamContents& c, int view_axis) {
    sections.section(SEAM_TAG_META, [&](ByteWriter& w) {
        w.f64(c.objective);
        w.f64(c.f1);
        w.f64(c.f2);
        w.f64(c.w1);
        w.f64(c.w2);
        w.u64(c.seed);
        w.u32(c.image_width);
        w.u32(c.image_height);
        w.u32((c.flip_y ? SEAM_META_FLIP_Y : 0u) | (view_axis == 1 ? SEAM_META_UP_Y : 0u) | (view_axis == 0 ? SEAM_META_UP_X : 0u));
        w.u32(0);
        w.name(c.algorithm);
        w.name(c.tool_version);
    });
}

// The header's file size, section count and checksum filled in.
void seal(std::vector<uint8_t>& bytes, uint32_t section_count) {
    if (bytes.size() > UINT32_MAX) throw std::length_error("the .seam file would exceed 4 GiB");
    const uint32_t file_size = static_cast<uint32_t>(bytes.size());
    std::memcpy(bytes.data() + SEAM_OFFSET_FILE_SIZE, &file_size, 4);
    std::memcpy(bytes.data() + SEAM_OFFSET_SECTION_COUNT, &section_count, 4);
    uint32_t crc = seam_crc32(0, bytes.data(), SEAM_OFFSET_CHECKSUM);
    crc = seam_crc32(crc, bytes.data() + SEAM_HEADER_SIZE, bytes.size() - SEAM_HEADER_SIZE);
    std::memcpy(bytes.data() + SEAM_OFFSET_CHECKSUM, &crc, 4);
}

}  // namespace

SeamView legacy_view(int axis) {
    assert(axis >= 0 && axis < 3);
    SeamView view;
    std::memcpy(view.data(), seam_legacy_views[axis], sizeof(double) * 9);
    return view;
}

int legacy_axis_of(const SeamView& view) {
    for (int axis = 0; axis < 3; ++axis)
        if (view == legacy_view(axis)) return axis;
    return -1;
}

std::vector<uint8_t> encode_seam(const SeamContents& c) {
    const size_t m = c.assignment.size();
    const size_t n = c.corners.size() / 2;
    const size_t t = c.indices.size() / 3;
    assert(c.flat.size() == m * 3 && c.target.size() == m * 3 && c.uvs.size() == m * 2);
    assert(c.indices.size() == t * 3 && c.corners.size() == n * 2);
    assert(c.stagger.empty() || c.stagger.size() == m);
    if (m < 1 || m > SEAM_MAX_VERTICES || n < 1 || n > SEAM_MAX_CORNERS || t > SEAM_MAX_TRIANGLES)
        throw std::length_error("the transition exceeds the .seam format's caps (docs/format.md)");
    // A legacy view is META's bits alone, in 1.0 bytes; any other rotation adds VIEW (1.1) and names its
    // nearest legacy axis in the bits, for 1.0 readers.
    const int legacy = legacy_axis_of(c.view);
    double rows[3][3];
    std::memcpy(rows, c.view.data(), sizeof rows);
    if (legacy < 0 && seam_view_problem(rows, nullptr, nullptr) != 0)
        throw std::invalid_argument("the view is not a rotation (docs/format.md, VIEW)");
    const int view_axis = legacy >= 0 ? legacy : seam_nearest_axis(rows[2]);
    if (c.compact && c.quantize) throw std::invalid_argument("a .seam is either quantised or compact, not both");
    // The lowest minor whose sections the file uses: 2 for the compact layout, 1 for VIEW.
    const uint16_t version_minor = c.compact ? 2 : legacy >= 0 ? 0 : 1;

    ByteWriter out;
    out.raw("SEAM", 4);
    out.u16(SEAM_FORMAT_VERSION_MAJOR);
    out.u16(version_minor);
    out.u32(SEAM_HEADER_SIZE);
    out.u32(0);  // file_size, patched below
    out.u32(static_cast<uint32_t>(m));
    out.u32(static_cast<uint32_t>(t));
    out.u32(static_cast<uint32_t>(n));
    const uint32_t flags = (c.quantize ? SEAM_FLAG_QUANTIZED : 0u) | (c.image.empty() ? 0u : SEAM_FLAG_HAS_IMAGE) |
                           (c.compact ? SEAM_FLAG_COMPACT : 0u);
    out.u32(flags);
    out.u32(0);  // section_count, patched below
    out.u32(0);  // checksum, patched below

    SectionWriter sections{out};
    write_geometry_sections(sections, c);
    sections.section(SEAM_TAG_CORN, floats_of(c.corners));
    write_meta_section(sections, c, view_axis);
    if (legacy < 0)
        sections.section(SEAM_TAG_VIEW, [&](ByteWriter& w) {
            for (double v : c.view) w.f64(v);
        });
    if (!c.stagger.empty()) sections.section(SEAM_TAG_STAG, floats_of(c.stagger));
    if (!c.image.empty()) sections.section(SEAM_TAG_IMAG, [&](ByteWriter& w) { w.raw(c.image.data(), c.image.size()); });

    std::vector<uint8_t>& bytes = out.bytes();
    seal(bytes, sections.count);
    return std::move(bytes);
}

}  // namespace seamless::bake
