// seam_reader.cpp: loads and validates .seam files (docs/format.md), in the steps of seam_reader_steps.h.
// Safe for untrusted input: every length is compared by subtraction before it is used, every size is
// computed in 64 bits, every index is checked, every float is checked finite. No exceptions, no RTTI, no STL
// containers.
#include "seamless/seamless.h"
#include "seamless/seam_format.h"
#include "diagnostic.h"
#include "runtime_alloc.h"
#include "validate.h"
#include "seam_reader_steps.h"
#include "meshopt_codecs.h"

#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "seam_reader.cpp assumes a little-endian host (the format is little-endian)"
#endif

struct seam_asset {
    seam_runtime::Allocator allocator;
    seam_info info;
    void* owned_bytes;       // copy of the file, or NULL when borrowed
    float* owned_positions;  // dequantised flat + target (quantised files), or NULL
    void* owned_arrays;      // every decoded array of a compact file, or NULL
    const float* flat;
    const float* target;
    const float* uvs;
    const uint32_t* indices;
    const uint32_t* assignment;
    const float* corners;
    const float* stagger;
    const void* image;
    size_t image_size;
};

namespace {

using seam_runtime::fail;

uint16_t read_u16(const uint8_t* p) {
    uint16_t v;
    memcpy(&v, p, sizeof v);
    return v;
}
uint32_t read_u32(const uint8_t* p) {
    uint32_t v;
    memcpy(&v, p, sizeof v);
    return v;
}
uint64_t read_u64(const uint8_t* p) {
    uint64_t v;
    memcpy(&v, p, sizeof v);
    return v;
}
double read_f64(const uint8_t* p) {
    double v;
    memcpy(&v, p, sizeof v);
    return v;
}

void tag_name(uint32_t tag, char out[5]) {
    for (int i = 0; i < 4; ++i) {
        char c = static_cast<char>((tag >> (8 * i)) & 0xFF);
        out[i] = (c >= 32 && c < 127) ? c : '?';
    }
    out[4] = '\0';
}

using namespace seam_runtime::reader;

const uint32_t kKnownTags[kSectionKinds] = {SEAM_TAG_FLAT, SEAM_TAG_TRGT, SEAM_TAG_QPOS, SEAM_TAG_UV00,
                                            SEAM_TAG_TRIS, SEAM_TAG_ASGN, SEAM_TAG_CORN, SEAM_TAG_META,
                                            SEAM_TAG_IMAG, SEAM_TAG_STAG, SEAM_TAG_VIEW, SEAM_TAG_CVTX,
                                            SEAM_TAG_CIDX, SEAM_TAG_FMAP};

// Checks that a float array (read through memcpy, so any alignment) is finite and, when asked, in [lo, hi].
bool floats_ok(const uint8_t* p, uint64_t count, bool ranged, float lo, float hi, uint64_t* bad_index) {
    *bad_index = seam_runtime::first_bad_float(p, count, ranged ? seam_runtime::FloatCheck(lo, hi) : seam_runtime::FloatCheck());
    return *bad_index == count;
}

seam_result check_size(seam_diagnostic* d, const Section& s, uint64_t expected, const char* name) {
    if (s.size != expected)
        return fail(d, SEAM_ERROR_MALFORMED, "%s section: %u bytes, the counts demand %llu", name, s.size,
                    static_cast<unsigned long long>(expected));
    return SEAM_OK;
}

void copy_name(char out[17], const uint8_t* field) {
    memcpy(out, field, SEAM_NAME_FIELD_SIZE);
    out[16] = '\0';
    for (int i = 0; i < 16; ++i)
        if (out[i] != '\0' && (out[i] < 32 || out[i] > 126)) out[i] = '?';
}

bool quantized(const Header& h) { return (h.flags & SEAM_FLAG_QUANTIZED) != 0; }
bool has_image(const Header& h) { return (h.flags & SEAM_FLAG_HAS_IMAGE) != 0; }
bool compact(const Header& h) { return (h.flags & SEAM_FLAG_COMPACT) != 0; }

// The smallest vertex stream meshoptimizer's codec (version 0) makes for `m` vertices of
// SEAM_CVTX_VERTEX_SIZE bytes: a header byte; per block of 256 vertices and per byte of a vertex one
// 2-bit header for each group of 16 (rounded up to whole bytes); the 32-byte tail.
uint64_t smallest_vertex_stream(uint64_t m) {
    const uint64_t block = 256, full = m / block, rest = m % block;
    const uint64_t header_bytes = full * 4 + (rest ? ((rest + 15) / 16 + 3) / 4 : 0);
    return 1 + SEAM_CVTX_VERTEX_SIZE * header_bytes + 32;
}
// The smallest index stream the codec makes for t triangles: a header byte, a byte per triangle, the
// 16-byte table.
uint64_t smallest_index_stream(uint64_t t) { return 1 + t + 16; }

}  // namespace

namespace seam_runtime::reader {

seam_result read_header(const uint8_t* bytes, size_t size, Header* header, seam_diagnostic* d) {
    memset(header, 0, sizeof *header);
    if (size < SEAM_HEADER_SIZE)
        return fail(d, SEAM_ERROR_TRUNCATED, "header: %zu bytes, a .seam header needs %d", size, SEAM_HEADER_SIZE);
    return check_header(bytes, size, header, d);
}

seam_result check_header(const uint8_t* bytes, uint64_t size, Header* header, seam_diagnostic* d) {
    memset(header, 0, sizeof *header);
    if (memcmp(bytes, "SEAM", 4) != 0) return fail(d, SEAM_ERROR_BAD_MAGIC, "header: magic is not \"SEAM\"");
    Header& h = *header;
    h.version_major = read_u16(bytes + SEAM_OFFSET_VERSION_MAJOR);
    h.version_minor = read_u16(bytes + SEAM_OFFSET_VERSION_MINOR);
    if (h.version_major != SEAM_FORMAT_VERSION_MAJOR)
        return fail(d, SEAM_ERROR_UNSUPPORTED_VERSION, "header: format version %u.%u, this reader reads %d.x",
                    h.version_major, h.version_minor, SEAM_FORMAT_VERSION_MAJOR);
    h.header_size = read_u32(bytes + SEAM_OFFSET_HEADER_SIZE);
    const unsigned long long present = size;
    if (h.header_size < SEAM_HEADER_SIZE || h.header_size % 4 != 0 || h.header_size > size)
        return fail(d, SEAM_ERROR_MALFORMED, "header: header_size %u is not a multiple of 4 in [%d, %llu]",
                    h.header_size, SEAM_HEADER_SIZE, present);
    h.file_size = read_u32(bytes + SEAM_OFFSET_FILE_SIZE);
    if (h.file_size > size)
        return fail(d, SEAM_ERROR_TRUNCATED, "header: file_size is %u bytes but only %llu are present", h.file_size,
                    present);
    if (h.file_size < size)
        return fail(d, SEAM_ERROR_MALFORMED, "header: file_size is %u bytes but %llu are present (trailing bytes)",
                    h.file_size, present);
    h.vertex_count = read_u32(bytes + SEAM_OFFSET_VERTEX_COUNT);
    h.triangle_count = read_u32(bytes + SEAM_OFFSET_TRIANGLE_COUNT);
    h.corner_count = read_u32(bytes + SEAM_OFFSET_CORNER_COUNT);
    h.flags = read_u32(bytes + SEAM_OFFSET_FLAGS);
    h.section_count = read_u32(bytes + SEAM_OFFSET_SECTION_COUNT);
    if (h.vertex_count < 1 || h.vertex_count > SEAM_MAX_VERTICES)
        return fail(d, SEAM_ERROR_LIMIT, "header: vertex_count %u is outside [1, %u]", h.vertex_count, SEAM_MAX_VERTICES);
    if (h.triangle_count > SEAM_MAX_TRIANGLES)
        return fail(d, SEAM_ERROR_LIMIT, "header: triangle_count %u exceeds %u", h.triangle_count, SEAM_MAX_TRIANGLES);
    if (h.corner_count < 1 || h.corner_count > SEAM_MAX_CORNERS)
        return fail(d, SEAM_ERROR_LIMIT, "header: corner_count %u is outside [1, %u]", h.corner_count, SEAM_MAX_CORNERS);
    if (h.section_count > SEAM_MAX_SECTIONS)
        return fail(d, SEAM_ERROR_LIMIT, "header: section_count %u exceeds %u", h.section_count, SEAM_MAX_SECTIONS);
    if (h.flags & ~static_cast<uint32_t>(SEAM_KNOWN_FLAGS))
        return fail(d, SEAM_ERROR_MALFORMED, "header: unknown flag bits 0x%x", h.flags & ~static_cast<uint32_t>(SEAM_KNOWN_FLAGS));
    return SEAM_OK;
}

seam_result check_checksum(const uint8_t* bytes, size_t size, seam_diagnostic* d) {
    uint32_t crc = seam_crc32(0, bytes, SEAM_OFFSET_CHECKSUM);
    crc = seam_crc32(crc, bytes + SEAM_HEADER_SIZE, size - SEAM_HEADER_SIZE);
    const uint32_t stored_crc = read_u32(bytes + SEAM_OFFSET_CHECKSUM);
    if (crc != stored_crc)
        return fail(d, SEAM_ERROR_CHECKSUM, "header: checksum 0x%08x, the bytes give 0x%08x", stored_crc, crc);
    return SEAM_OK;
}

seam_result find_sections(const uint8_t* bytes, size_t size, const Header& header, Sections* sections, seam_diagnostic* d) {
    memset(sections, 0, sizeof *sections);
    size_t offset = header.header_size;
    for (uint32_t s = 0; s < header.section_count; ++s) {
        if (size - offset < SEAM_SECTION_HEADER_SIZE)
            return fail(d, SEAM_ERROR_TRUNCATED, "section %u: header at offset %zu runs past the end", s, offset);
        const uint32_t tag = read_u32(bytes + offset);
        const uint32_t payload = read_u32(bytes + offset + 4);
        char name[5];
        tag_name(tag, name);
        offset += SEAM_SECTION_HEADER_SIZE;
        const uint64_t padded = (static_cast<uint64_t>(payload) + 3u) & ~static_cast<uint64_t>(3u);
        if (padded > size - offset)
            return fail(d, SEAM_ERROR_TRUNCATED, "%s section: %u bytes at offset %zu run past the end", name, payload,
                        offset);
        for (int k = 0; k < kSectionKinds; ++k) {
            if (kKnownTags[k] != tag) continue;
            Section& known = sections->at[k];
            if (known.present) return fail(d, SEAM_ERROR_MALFORMED, "%s section: appears twice", name);
            known.present = true;
            known.data = bytes + offset;
            known.size = payload;
        }
        offset += static_cast<size_t>(padded);
    }
    if (offset != size)
        return fail(d, SEAM_ERROR_MALFORMED, "sections end at offset %zu but the file has %zu bytes", offset, size);
    return SEAM_OK;
}

seam_result check_section_set(const Header& header, const Sections& sections, seam_diagnostic* d) {
    const Section* s = sections.at;
    struct Required {
        int index;
        const char* name;
    };
    if (compact(header)) {
        if (quantized(header)) return fail(d, SEAM_ERROR_MALFORMED, "header: the quantised and compact flags are both set");
        const Required required[] = {{kCompactVertices, "CVTX"}, {kCompactIndices, "CIDX"}, {kFlatMap, "FMAP"}, {kCorners, "CORN"}, {kMeta, "META"}};
        for (const Required& r : required)
            if (!s[r.index].present) return fail(d, SEAM_ERROR_MISSING_SECTION, "%s section: required in a compact file but absent", r.name);
        const Required derived[] = {{kFlat, "FLAT"}, {kTarget, "TRGT"}, {kQuantized, "QPOS"}, {kUv, "UV00"}, {kTriangles, "TRIS"}, {kAssignment, "ASGN"}};
        for (const Required& r : derived)
            if (s[r.index].present) return fail(d, SEAM_ERROR_MALFORMED, "%s section: present in a compact file", r.name);
    } else {
        const Required required[] = {{kUv, "UV00"}, {kTriangles, "TRIS"}, {kAssignment, "ASGN"}, {kCorners, "CORN"}, {kMeta, "META"}};
        for (const Required& r : required)
            if (!s[r.index].present) return fail(d, SEAM_ERROR_MISSING_SECTION, "%s section: required but absent", r.name);
        const Required compact_only[] = {{kCompactVertices, "CVTX"}, {kCompactIndices, "CIDX"}, {kFlatMap, "FMAP"}};
        for (const Required& r : compact_only)
            if (s[r.index].present) return fail(d, SEAM_ERROR_MALFORMED, "%s section: present but the compact flag is not set", r.name);
        if (quantized(header)) {
            if (!s[kQuantized].present)
                return fail(d, SEAM_ERROR_MISSING_SECTION, "QPOS section: the quantised flag is set but it is absent");
            if (s[kFlat].present || s[kTarget].present)
                return fail(d, SEAM_ERROR_MALFORMED, "FLAT/TRGT sections: present in a quantised file");
        } else {
            if (!s[kFlat].present) return fail(d, SEAM_ERROR_MISSING_SECTION, "FLAT section: required but absent");
            if (!s[kTarget].present) return fail(d, SEAM_ERROR_MISSING_SECTION, "TRGT section: required but absent");
            if (s[kQuantized].present)
                return fail(d, SEAM_ERROR_MALFORMED, "QPOS section: present but the quantised flag is not set");
        }
    }
    if (has_image(header) != s[kImage].present)
        return fail(d, SEAM_ERROR_MALFORMED, "IMAG section: %s but the image flag is %s",
                    s[kImage].present ? "present" : "absent", has_image(header) ? "set" : "clear");
    return SEAM_OK;
}

seam_result check_section_sizes(const Header& header, const Sections& sections, seam_diagnostic* d) {
    const Section* s = sections.at;
    const uint64_t m = header.vertex_count, t = header.triangle_count, n = header.corner_count;
    seam_result r;
    if (compact(header)) {
        const uint64_t vertices = SEAM_CVTX_HEADER_SIZE + smallest_vertex_stream(m);
        if (s[kCompactVertices].size < vertices)
            return fail(d, SEAM_ERROR_MALFORMED, "CVTX section: %u bytes, %u vertices need at least %llu",
                        s[kCompactVertices].size, header.vertex_count, static_cast<unsigned long long>(vertices));
        if (s[kCompactIndices].size < smallest_index_stream(t))
            return fail(d, SEAM_ERROR_MALFORMED, "CIDX section: %u bytes, %u triangles need at least %llu",
                        s[kCompactIndices].size, header.triangle_count, static_cast<unsigned long long>(smallest_index_stream(t)));
        if (s[kFlatMap].size < SEAM_FMAP_SIZE)
            return fail(d, SEAM_ERROR_MALFORMED, "FMAP section: %u bytes, at least %d needed", s[kFlatMap].size, SEAM_FMAP_SIZE);
    } else {
        if (quantized(header)) {
            if ((r = check_size(d, s[kQuantized], 24 + m * 12, "QPOS")) != SEAM_OK) return r;
        } else {
            if ((r = check_size(d, s[kFlat], m * 12, "FLAT")) != SEAM_OK) return r;
            if ((r = check_size(d, s[kTarget], m * 12, "TRGT")) != SEAM_OK) return r;
        }
        if ((r = check_size(d, s[kUv], m * 8, "UV00")) != SEAM_OK) return r;
        if ((r = check_size(d, s[kTriangles], t * 12, "TRIS")) != SEAM_OK) return r;
        if ((r = check_size(d, s[kAssignment], m * 4, "ASGN")) != SEAM_OK) return r;
    }
    if ((r = check_size(d, s[kCorners], n * 8, "CORN")) != SEAM_OK) return r;
    if (s[kStagger].present && (r = check_size(d, s[kStagger], m * 4, "STAG")) != SEAM_OK) return r;
    if (s[kMeta].size < SEAM_META_SIZE)
        return fail(d, SEAM_ERROR_MALFORMED, "META section: %u bytes, at least %d needed", s[kMeta].size, SEAM_META_SIZE);
    if (s[kView].present && s[kView].size < SEAM_VIEW_SIZE)
        return fail(d, SEAM_ERROR_MALFORMED, "VIEW section: %u bytes, at least %d needed", s[kView].size, SEAM_VIEW_SIZE);
    if (has_image(header) && s[kImage].size == 0) return fail(d, SEAM_ERROR_MALFORMED, "IMAG section: empty");
    return SEAM_OK;
}

seam_result check_indices(const Header& header, const Sections& sections, seam_diagnostic* d) {
    if (compact(header)) return SEAM_OK;  // decode_compact checks them as it decodes them
    const uint64_t m = header.vertex_count, t = header.triangle_count;
    const uint8_t* tris = sections.at[kTriangles].data;
    if (const uint64_t i = seam_runtime::first_index_at_least(tris, t * 3, header.vertex_count); i < t * 3)
        return fail(d, SEAM_ERROR_INDEX_OUT_OF_RANGE, "TRIS section: triangle %llu uses vertex %u, vertex_count is %u",
                    static_cast<unsigned long long>(i / 3), read_u32(tris + i * 4), header.vertex_count);
    const uint8_t* asgn = sections.at[kAssignment].data;
    if (const uint64_t i = seam_runtime::first_index_at_least(asgn, m, header.corner_count); i < m)
        return fail(d, SEAM_ERROR_INDEX_OUT_OF_RANGE, "ASGN section: vertex %llu uses corner %u, corner_count is %u",
                    static_cast<unsigned long long>(i), read_u32(asgn + i * 4), header.corner_count);
    return SEAM_OK;
}

seam_result check_values(const Header& header, const Sections& sections, seam_diagnostic* d) {
    const Section* s = sections.at;
    const uint64_t m = header.vertex_count, n = header.corner_count;
    uint64_t bad = 0;
    if (compact(header)) {
        if (!floats_ok(s[kCompactVertices].data, 4, false, 0, 0, &bad))
            return fail(d, SEAM_ERROR_MALFORMED, "CVTX section: origin/step value %llu is not finite", static_cast<unsigned long long>(bad));
        float step;
        memcpy(&step, s[kCompactVertices].data + 12, sizeof step);
        if (!(step >= 0)) return fail(d, SEAM_ERROR_MALFORMED, "CVTX section: step %g is negative", static_cast<double>(step));
        double map[9];
        memcpy(map, s[kFlatMap].data, sizeof map);
        for (int i = 0; i < 9; ++i)
            if (!std::isfinite(map[i])) return fail(d, SEAM_ERROR_MALFORMED, "FMAP section: value %d is not finite", i);
    } else if (!quantized(header)) {
        if (!floats_ok(s[kFlat].data, m * 3, false, 0, 0, &bad))
            return fail(d, SEAM_ERROR_MALFORMED, "FLAT section: coordinate %llu is not finite", static_cast<unsigned long long>(bad));
        if (!floats_ok(s[kTarget].data, m * 3, false, 0, 0, &bad))
            return fail(d, SEAM_ERROR_MALFORMED, "TRGT section: coordinate %llu is not finite", static_cast<unsigned long long>(bad));
    } else {
        const uint8_t* q = s[kQuantized].data;
        if (!floats_ok(q, 6, false, 0, 0, &bad))
            return fail(d, SEAM_ERROR_MALFORMED, "QPOS section: box value %llu is not finite", static_cast<unsigned long long>(bad));
        float box[6];
        memcpy(box, q, sizeof box);
        for (int a = 0; a < 3; ++a)
            if (!(box[3 + a] >= box[a])) return fail(d, SEAM_ERROR_MALFORMED, "QPOS section: box max < min on axis %d", a);
    }
    if (!compact(header) && !floats_ok(s[kUv].data, m * 2, true, 0.0f, 1.0f, &bad))
        return fail(d, SEAM_ERROR_MALFORMED, "UV00 section: value %llu is not in [0, 1]", static_cast<unsigned long long>(bad));
    if (!floats_ok(s[kCorners].data, n * 2, false, 0, 0, &bad))
        return fail(d, SEAM_ERROR_MALFORMED, "CORN section: value %llu is not finite", static_cast<unsigned long long>(bad));
    if (s[kStagger].present && !floats_ok(s[kStagger].data, m, true, 0.0f, 1.0f, &bad))
        return fail(d, SEAM_ERROR_MALFORMED, "STAG section: key %llu is not in [0, 1]", static_cast<unsigned long long>(bad));
    return SEAM_OK;
}

seam_result read_meta(const Section& section, seam_info* info, seam_diagnostic* d) {
    const uint8_t* meta = section.data;
    info->objective = read_f64(meta + 0);
    info->f1 = read_f64(meta + 8);
    info->f2 = read_f64(meta + 16);
    info->w1 = read_f64(meta + 24);
    info->w2 = read_f64(meta + 32);
    info->seed = read_u64(meta + 40);
    info->image_width = read_u32(meta + 48);
    info->image_height = read_u32(meta + 52);
    const uint32_t options = read_u32(meta + 56);
    info->flip_y = (options & SEAM_META_FLIP_Y) != 0;
    info->up_y = (options & SEAM_META_UP_Y) != 0;
    if (info->up_y && (options & SEAM_META_UP_X))
        return fail(d, SEAM_ERROR_MALFORMED, "META section: both the X and the Y view flags are set");
    info->up_axis = (options & SEAM_META_UP_X) ? 0 : info->up_y ? 1 : 2;
    copy_name(info->algorithm, meta + 64);
    copy_name(info->tool_version, meta + 80);
    if (info->image_width < 1 || info->image_height < 1)
        return fail(d, SEAM_ERROR_MALFORMED, "META section: image size %ux%u", info->image_width, info->image_height);
    return SEAM_OK;
}

seam_result read_view(const Section& section, seam_info* info, seam_diagnostic* d) {
    info->has_view = section.present;
    if (!section.present) {
        memcpy(info->view, seam_legacy_views[info->up_axis], sizeof info->view);
        return SEAM_OK;
    }
    double r[3][3];
    memcpy(r, section.data, sizeof r);
    int at = 0;
    double value = 0;
    switch (seam_view_problem(r, &at, &value)) {
        case 0: break;
        case 1: return fail(d, SEAM_ERROR_MALFORMED, "VIEW section: entry %d is %g, not finite", at, value);
        case 2:
            return fail(d, SEAM_ERROR_MALFORMED, "VIEW section: not a rotation, (R R^T - I)[%d][%d] is %g (tolerance %g)",
                        at / 3, at % 3, value, SEAM_VIEW_TOLERANCE);
        default: return fail(d, SEAM_ERROR_MALFORMED, "VIEW section: determinant %g, not a rotation (a mirror)", value);
    }
    memcpy(info->view, r, sizeof info->view);
    return SEAM_OK;
}

seam_result decode_quantized(const Header& header, const Section& qpos, const Allocator& allocator, float** out,
                             seam_diagnostic* d) {
    const uint64_t m = header.vertex_count;
    // m <= 2^24, so 6 * m * sizeof(float) fits easily in size_t.
    float* positions = static_cast<float*>(allocator.allocate(static_cast<size_t>(m * 6 * sizeof(float))));
    *out = positions;
    if (!positions) return fail(d, SEAM_ERROR_OUT_OF_MEMORY, "QPOS section: cannot allocate %u positions", header.vertex_count);
    float box[6];
    memcpy(box, qpos.data, sizeof box);
    const uint8_t* codes = qpos.data + 24;
    for (uint64_t i = 0; i < m * 6; ++i) {
        const int axis = static_cast<int>(i % 3);
        const float scale = (box[3 + axis] - box[axis]) / 65535.0f;
        positions[i] = box[axis] + static_cast<float>(read_u16(codes + i * 2)) * scale;
        // A finite box can still decode to infinity (max - min, or min + q * scale, overflows).
        if (!std::isfinite(positions[i]))
            return fail(d, SEAM_ERROR_MALFORMED, "QPOS section: coordinate %llu decodes to a non-finite value (box too large)",
                        static_cast<unsigned long long>(i));
    }
    return SEAM_OK;
}

seam_result decode_compact(const Header& header, const Sections& sections, const seam_info& info, const Allocator& allocator,
                           CompactArrays* out, seam_diagnostic* d) {
    memset(out, 0, sizeof *out);
    const uint64_t m = header.vertex_count, t = header.triangle_count, n = header.corner_count;
    // The arrays, then a table of each corner's flat position and UV (5 floats) used while decoding.
    // m <= 2^24, t <= 2^25, n <= 2^16: 36 m + 12 t + 20 n bytes < 2^31, which fits a 32-bit size_t too.
    const uint64_t bytes = (m * 8 + m + t * 3 + n * 5) * 4;
    if (bytes > SIZE_MAX) return fail(d, SEAM_ERROR_LIMIT, "CVTX section: %llu decoded bytes exceed the address space", static_cast<unsigned long long>(bytes));
    out->block = allocator.allocate(static_cast<size_t>(bytes));
    if (!out->block) return fail(d, SEAM_ERROR_OUT_OF_MEMORY, "CVTX section: cannot allocate %llu bytes for %u vertices", static_cast<unsigned long long>(bytes), header.vertex_count);
    float* base = static_cast<float*>(out->block);
    out->flat = base;
    out->target = base + m * 3;
    out->uvs = base + m * 6;
    out->assignment = reinterpret_cast<uint32_t*>(base + m * 8);
    out->indices = out->assignment + m;
    float* table = reinterpret_cast<float*>(out->indices + t * 3);

    // Each corner's flat position (FMAP) and UV, computed once, in double as the baker does, rounded once.
    double map[9];
    memcpy(map, sections.at[kFlatMap].data, sizeof map);
    const float* corners = reinterpret_cast<const float*>(sections.at[kCorners].data);
    const double width = info.image_width, height = info.image_height;
    for (uint64_t c = 0; c < n; ++c) {
        const double x = corners[2 * c], y = corners[2 * c + 1];
        float* entry = table + c * 5;
        for (int a = 0; a < 3; ++a) entry[a] = static_cast<float>(map[a] + x * map[3 + a] + y * map[6 + a]);
        const float u = static_cast<float>((x + 0.5) / width), v = static_cast<float>((y + 0.5) / height);
        entry[3] = u < 0.0f ? 0.0f : u > 1.0f ? 1.0f : u;
        entry[4] = v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v;
    }
    uint64_t bad = 0;
    for (uint64_t c = 0; c < n; ++c)
        if (!floats_ok(reinterpret_cast<const uint8_t*>(table + c * 5), 3, false, 0, 0, &bad))
            return fail(d, SEAM_ERROR_MALFORMED, "FMAP section: flat coordinate %llu of corner %llu is not finite",
                        static_cast<unsigned long long>(bad), static_cast<unsigned long long>(c));

    // The vertex stream decodes into the UV array (8 bytes a vertex there too); each vertex's UV then
    // overwrites its own code only once the code is read.
    const Section& cvtx = sections.at[kCompactVertices];
    uint8_t* codes = reinterpret_cast<uint8_t*>(out->uvs);
    if (seam_meshopt_decodeVertexBuffer(codes, static_cast<size_t>(m), SEAM_CVTX_VERTEX_SIZE, cvtx.data + SEAM_CVTX_HEADER_SIZE,
                                        cvtx.size - SEAM_CVTX_HEADER_SIZE) != 0)
        return fail(d, SEAM_ERROR_MALFORMED, "CVTX section: the vertex stream does not decode (%u bytes for %u vertices)",
                    cvtx.size - SEAM_CVTX_HEADER_SIZE, header.vertex_count);
    const Section& cidx = sections.at[kCompactIndices];
    if (seam_meshopt_decodeIndexBuffer(out->indices, static_cast<size_t>(t * 3), 4, cidx.data, cidx.size) != 0)
        return fail(d, SEAM_ERROR_MALFORMED, "CIDX section: the index stream does not decode (%u bytes for %u triangles)",
                    cidx.size, header.triangle_count);
    if (const uint64_t i = seam_runtime::first_index_at_least(reinterpret_cast<const uint8_t*>(out->indices), t * 3, header.vertex_count); i < t * 3)
        return fail(d, SEAM_ERROR_INDEX_OUT_OF_RANGE, "CIDX section: triangle %llu uses vertex %u, vertex_count is %u",
                    static_cast<unsigned long long>(i / 3), out->indices[i], header.vertex_count);

    float origin[3], step;
    memcpy(origin, cvtx.data, sizeof origin);
    memcpy(&step, cvtx.data + 12, sizeof step);
    for (uint64_t i = 0; i < m; ++i) {
        uint16_t code[4];
        memcpy(code, codes + i * SEAM_CVTX_VERTEX_SIZE, sizeof code);
        if (code[3] >= n)
            return fail(d, SEAM_ERROR_INDEX_OUT_OF_RANGE, "CVTX section: vertex %llu uses corner %u, corner_count is %u",
                        static_cast<unsigned long long>(i), code[3], header.corner_count);
        out->assignment[i] = code[3];
        const float* entry = table + static_cast<size_t>(code[3]) * 5;
        float* flat = out->flat + i * 3;
        float* target = out->target + i * 3;
        for (int a = 0; a < 3; ++a) {
            target[a] = origin[a] + static_cast<float>(code[a]) * step;
            flat[a] = entry[a];
        }
        out->uvs[i * 2] = entry[3];
        out->uvs[i * 2 + 1] = entry[4];
    }
    // A finite origin and step can still overflow to infinity (checked once, over the array).
    if (!floats_ok(reinterpret_cast<const uint8_t*>(out->target), m * 3, false, 0, 0, &bad))
        return fail(d, SEAM_ERROR_MALFORMED, "CVTX section: coordinate %llu decodes to a non-finite value", static_cast<unsigned long long>(bad));
    return SEAM_OK;
}

void compute_bounds(const float* flat, const float* target, uint32_t vertex_count, float bounds_min[3], float bounds_max[3]) {
    seam_runtime::position_bounds(flat, target, vertex_count, bounds_min, bounds_max);
}

}  // namespace seam_runtime::reader

namespace {

// Validates the bytes, step by step (seam_reader_steps.h), and fills everything in `asset` that points into
// them. `bytes` is where the asset will read from (the caller's buffer or the asset's copy).
seam_result parse(const uint8_t* bytes, size_t size, seam_asset* asset, seam_diagnostic* d) {
    Header header;
    Sections sections;
    seam_result r;
    if ((r = read_header(bytes, size, &header, d)) != SEAM_OK) return r;
    if ((r = check_checksum(bytes, size, d)) != SEAM_OK) return r;
    if ((r = find_sections(bytes, size, header, &sections, d)) != SEAM_OK) return r;
    if ((r = check_section_set(header, sections, d)) != SEAM_OK) return r;
    if ((r = check_section_sizes(header, sections, d)) != SEAM_OK) return r;
    if ((r = check_indices(header, sections, d)) != SEAM_OK) return r;
    if ((r = check_values(header, sections, d)) != SEAM_OK) return r;
    seam_info& info = asset->info;
    if ((r = read_meta(sections.at[kMeta], &info, d)) != SEAM_OK) return r;
    if ((r = read_view(sections.at[kView], &info, d)) != SEAM_OK) return r;

    const Section* s = sections.at;
    info.version_major = header.version_major;
    info.version_minor = header.version_minor;
    info.vertex_count = header.vertex_count;
    info.triangle_count = header.triangle_count;
    info.corner_count = header.corner_count;
    info.quantized = quantized(header) || compact(header);
    info.has_image = has_image(header);
    info.has_stagger = s[kStagger].present;
    asset->corners = reinterpret_cast<const float*>(s[kCorners].data);
    asset->stagger = s[kStagger].present ? reinterpret_cast<const float*>(s[kStagger].data) : nullptr;
    asset->image = info.has_image ? s[kImage].data : nullptr;
    asset->image_size = info.has_image ? s[kImage].size : 0;
    if (compact(header)) {
        CompactArrays arrays;
        // The asset owns the block from here, so seam_asset_free releases it on failure too.
        r = decode_compact(header, sections, info, asset->allocator, &arrays, d);
        asset->owned_arrays = arrays.block;
        if (r != SEAM_OK) return r;
        asset->flat = arrays.flat;
        asset->target = arrays.target;
        asset->uvs = arrays.uvs;
        asset->assignment = arrays.assignment;
        asset->indices = arrays.indices;
        compute_bounds(asset->flat, asset->target, header.vertex_count, info.bounds_min, info.bounds_max);
        return SEAM_OK;
    }
    asset->uvs = reinterpret_cast<const float*>(s[kUv].data);
    asset->indices = reinterpret_cast<const uint32_t*>(s[kTriangles].data);
    asset->assignment = reinterpret_cast<const uint32_t*>(s[kAssignment].data);
    if (!info.quantized) {
        asset->flat = reinterpret_cast<const float*>(s[kFlat].data);
        asset->target = reinterpret_cast<const float*>(s[kTarget].data);
    } else {
        // The asset owns the buffer from here, so seam_asset_free releases it on failure too.
        if ((r = decode_quantized(header, s[kQuantized], asset->allocator, &asset->owned_positions, d)) != SEAM_OK) return r;
        asset->flat = asset->owned_positions;
        asset->target = asset->owned_positions + static_cast<size_t>(header.vertex_count) * 3;
    }
    compute_bounds(asset->flat, asset->target, header.vertex_count, info.bounds_min, info.bounds_max);
    return SEAM_OK;
}

// A file descriptor closed when it goes out of scope.
struct File {
    explicit File(int descriptor) : fd(descriptor) {}
    File(const File&) = delete;
    File& operator=(const File&) = delete;
    ~File() {
        if (fd >= 0) close(fd);
    }
    int fd;
};

// Reads `size` bytes at `offset` into `buffer` (*got: how many arrived). False on an error (errno set) or
// when the file ends first (errno 0).
bool read_at(int fd, void* buffer, size_t size, uint64_t offset, size_t* got) {
    *got = 0;
    while (*got < size) {
        const ssize_t n =
            pread(fd, static_cast<uint8_t*>(buffer) + *got, size - *got, static_cast<off_t>(offset + *got));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = 0;
            return false;
        }
        *got += static_cast<size_t>(n);
    }
    return true;
}

const char* kind_of_file(mode_t mode) {
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a plain file";
}

}  // namespace

extern "C" {

const char* seam_result_string(seam_result result) {
    switch (result) {
        case SEAM_OK: return "ok";
        case SEAM_ERROR_INVALID_ARGUMENT: return "invalid argument";
        case SEAM_ERROR_IO: return "i/o error";
        case SEAM_ERROR_OUT_OF_MEMORY: return "out of memory";
        case SEAM_ERROR_TRUNCATED: return "truncated";
        case SEAM_ERROR_BAD_MAGIC: return "not a .seam file";
        case SEAM_ERROR_UNSUPPORTED_VERSION: return "unsupported version";
        case SEAM_ERROR_MALFORMED: return "malformed";
        case SEAM_ERROR_CHECKSUM: return "checksum mismatch";
        case SEAM_ERROR_LIMIT: return "limit exceeded";
        case SEAM_ERROR_MISSING_SECTION: return "missing section";
        case SEAM_ERROR_INDEX_OUT_OF_RANGE: return "index out of range";
        case SEAM_ERROR_IMAGE: return "image decode failed";
        case SEAM_ERROR_GL: return "GL error";
    }
    return "unknown result";
}

seam_result seam_asset_load_memory(const void* data, size_t size, const seam_load_options* options, seam_asset** out,
                                   seam_diagnostic* diagnostic) {
    if (diagnostic) diagnostic->message[0] = '\0';
    if (!out) return seam_runtime::null_argument(diagnostic, "seam_asset_load_memory", "out");
    *out = nullptr;
    if (!data) return seam_runtime::null_argument(diagnostic, "seam_asset_load_memory", "data");
    const seam_load_options defaults = {nullptr, 0};
    if (!options) options = &defaults;
    const seam_runtime::Allocator allocator = seam_runtime::Allocator::from(options->allocator);

    seam_asset* asset = static_cast<seam_asset*>(allocator.allocate(sizeof(seam_asset)));
    if (!asset) return fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "cannot allocate the asset");
    memset(asset, 0, sizeof *asset);
    asset->allocator = allocator;

    const bool aligned = (reinterpret_cast<uintptr_t>(data) % 4) == 0;
    const uint8_t* bytes = static_cast<const uint8_t*>(data);
    bool borrow = (options->flags & SEAM_LOAD_BORROW) && aligned;
    if (borrow && size >= SEAM_HEADER_SIZE && (read_u32(bytes + SEAM_OFFSET_FLAGS) & (SEAM_FLAG_QUANTIZED | SEAM_FLAG_COMPACT)))
        borrow = false;  // quantised and compact positions are decoded anyway; the rest is then copied to stay aligned
    if (!borrow && size > 0) {
        void* copy = allocator.allocate(size);
        if (!copy) {
            allocator.release(asset);
            return fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "cannot allocate %zu bytes for the file", size);
        }
        memcpy(copy, data, size);
        asset->owned_bytes = copy;
        bytes = static_cast<const uint8_t*>(copy);
    }
    const seam_result result = parse(bytes, size, asset, diagnostic);
    if (result != SEAM_OK) {
        seam_asset_free(asset);
        return result;
    }
    asset->info.borrowed = borrow;
    *out = asset;
    return SEAM_OK;
}

seam_result seam_asset_load_file(const char* path, const seam_load_options* options, seam_asset** out,
                                 seam_diagnostic* diagnostic) {
    if (diagnostic) diagnostic->message[0] = '\0';
    if (!out) return seam_runtime::null_argument(diagnostic, "seam_asset_load_file", "out");
    *out = nullptr;
    if (!path) return seam_runtime::null_argument(diagnostic, "seam_asset_load_file", "path");
    // O_NONBLOCK: a FIFO without a writer opens at once (and is refused below) instead of blocking the caller.
    const File file(open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC));
    if (file.fd < 0) return fail(diagnostic, SEAM_ERROR_IO, "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    if (fstat(file.fd, &st) != 0) return fail(diagnostic, SEAM_ERROR_IO, "%s: cannot read: %s", path, strerror(errno));
    if (S_ISDIR(st.st_mode)) return fail(diagnostic, SEAM_ERROR_IO, "%s: cannot read: %s", path, strerror(EISDIR));
    if (!S_ISREG(st.st_mode))
        return fail(diagnostic, SEAM_ERROR_IO,
                    "%s: not a regular file (%s): seam_asset_load_file reads regular files only (read the bytes and "
                    "call seam_asset_load_memory)", path, kind_of_file(st.st_mode));
    const int status_flags = fcntl(file.fd, F_GETFL);
    if (status_flags != -1) fcntl(file.fd, F_SETFL, status_flags & ~O_NONBLOCK);
    if (st.st_size <= 0) return fail(diagnostic, SEAM_ERROR_TRUNCATED, "%s: the file is empty", path);
    const unsigned long long length = static_cast<unsigned long long>(st.st_size);
    if (length > SEAM_MAX_FILE_SIZE)
        return fail(diagnostic, SEAM_ERROR_LIMIT,
                    "%s: %llu bytes, more than the %u a .seam file can have (its file_size is 32 bits)", path, length,
                    SEAM_MAX_FILE_SIZE);
    // The header first: a file that is not a .seam, or whose header gives another size or counts above the
    // caps, is refused after 40 bytes rather than after reading all of it.
    if (length >= SEAM_HEADER_SIZE) {
        uint8_t header_bytes[SEAM_HEADER_SIZE];
        size_t got = 0;
        if (!read_at(file.fd, header_bytes, sizeof header_bytes, 0, &got))
            return fail(diagnostic, SEAM_ERROR_IO, "%s: cannot read: %s", path,
                        errno ? strerror(errno) : "the file ends early");
        Header header;
        seam_diagnostic inner;
        const seam_result result = check_header(header_bytes, length, &header, &inner);
        if (result != SEAM_OK) return fail(diagnostic, result, "%s: %s", path, inner.message);
    }
    const seam_load_options defaults = {nullptr, 0};
    const seam_runtime::Allocator allocator = seam_runtime::Allocator::from((options ? options : &defaults)->allocator);
    void* buffer = allocator.allocate(static_cast<size_t>(length));
    if (!buffer) return fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "%s: cannot allocate %llu bytes", path, length);
    size_t got = 0;
    if (!read_at(file.fd, buffer, static_cast<size_t>(length), 0, &got)) {
        const int error = errno;
        allocator.release(buffer);
        if (error) return fail(diagnostic, SEAM_ERROR_IO, "%s: cannot read: %s", path, strerror(error));
        return fail(diagnostic, SEAM_ERROR_IO, "%s: read %zu of %llu bytes", path, got, length);
    }
    seam_load_options borrowed = options ? *options : defaults;
    borrowed.flags |= SEAM_LOAD_BORROW;  // the buffer below is handed over to the asset, no second copy
    seam_diagnostic inner;
    const seam_result result = seam_asset_load_memory(buffer, got, &borrowed, out, &inner);
    if (result != SEAM_OK) {
        allocator.release(buffer);
        return fail(diagnostic, result, "%s: %s", path, inner.message);
    }
    if ((*out)->owned_bytes) {
        allocator.release(buffer);  // it was copied (quantised or compact file)
    } else {
        (*out)->owned_bytes = buffer;  // adopt the read buffer
        (*out)->info.borrowed = 0;
    }
    return SEAM_OK;
}

void seam_asset_free(seam_asset* asset) {
    if (!asset) return;
    const seam_runtime::Allocator allocator = asset->allocator;
    if (asset->owned_positions) allocator.release(asset->owned_positions);
    if (asset->owned_arrays) allocator.release(asset->owned_arrays);
    if (asset->owned_bytes) allocator.release(asset->owned_bytes);
    allocator.release(asset);
}

void seam_asset_get_info(const seam_asset* asset, seam_info* out) {
    if (!out) return;
    if (asset) *out = asset->info;
    else memset(out, 0, sizeof *out);  // a caller's bug: an all-zero info (vertex_count 0)
}

// A NULL asset (a caller's bug) has no arrays: NULL.
const float* seam_asset_flat_positions(const seam_asset* asset) { return asset ? asset->flat : nullptr; }
const float* seam_asset_target_positions(const seam_asset* asset) { return asset ? asset->target : nullptr; }
const float* seam_asset_uvs(const seam_asset* asset) { return asset ? asset->uvs : nullptr; }
const uint32_t* seam_asset_indices(const seam_asset* asset) { return asset ? asset->indices : nullptr; }
const uint32_t* seam_asset_assignment(const seam_asset* asset) { return asset ? asset->assignment : nullptr; }
const float* seam_asset_corners(const seam_asset* asset) { return asset ? asset->corners : nullptr; }
const float* seam_asset_stagger_keys(const seam_asset* asset) { return asset ? asset->stagger : nullptr; }

const void* seam_asset_image(const seam_asset* asset, size_t* size) {
    if (size) *size = asset ? asset->image_size : 0;
    return asset ? asset->image : nullptr;
}

}  // extern "C"
