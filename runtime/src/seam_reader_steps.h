// seam_reader_steps.h: the .seam reader's validation (docs/format.md, "Validation") as named steps, run in
// this order by seam_asset_load_memory (seam_reader.cpp) and testable one by one. Each step returns SEAM_OK
// or the result the format names, with a one-line message; none reads outside [bytes, bytes + size).
#ifndef SEAMLESS_SEAM_READER_STEPS_H
#define SEAMLESS_SEAM_READER_STEPS_H

#include "seamless/seamless.h"
#include "runtime_alloc.h"

#include <cstddef>
#include <cstdint>

namespace seam_runtime::reader {

// The header's fields (docs/format.md, "Header").
struct Header {
    uint16_t version_major, version_minor;
    uint32_t header_size, file_size;
    uint32_t vertex_count, triangle_count, corner_count;
    uint32_t flags, section_count;
};

// A known section found in the file: its payload (without padding), or present == false.
struct Section {
    const uint8_t* data;
    uint32_t size;
    bool present;
};

enum SectionIndex {
    kFlat, kTarget, kQuantized, kUv, kTriangles, kAssignment, kCorners, kMeta, kImage, kStagger, kView,
    kCompactVertices, kCompactIndices, kFlatMap, kSectionKinds
};

struct Sections {
    Section at[kSectionKinds];
};

// Steps 1-3: the header's size, magic, major version and header_size; file_size against `size`; the counts
// against the caps; no unknown flag bits.
seam_result read_header(const uint8_t* bytes, size_t size, Header* header, seam_diagnostic* d);

// Steps 1-3 after the header's size: the same rules on the SEAM_HEADER_SIZE bytes at `header_bytes`, the
// first of a file of `size` bytes (read_header calls it; seam_asset_load_file checks a file's header with it
// before it reads the rest). Reads only those 40 bytes.
seam_result check_header(const uint8_t* header_bytes, uint64_t size, Header* header, seam_diagnostic* d);

// Step 4: the CRC-32 of the file without its checksum field equals the stored one.
seam_result check_checksum(const uint8_t* bytes, size_t size, seam_diagnostic* d);

// Step 5: section_count section headers and payloads inside the file, exactly filling it; known tags at most
// once (unknown ones skipped).
seam_result find_sections(const uint8_t* bytes, size_t size, const Header& header, Sections* sections, seam_diagnostic* d);

// Step 6, presence: the required sections are there, and the quantised, compact and image flags agree with
// the sections present (a compact file has CVTX, CIDX and FMAP and none of FLAT, TRGT, QPOS, UV00, TRIS,
// ASGN; the quantised and compact flags never together).
seam_result check_section_set(const Header& header, const Sections& sections, seam_diagnostic* d);

// Step 6, sizes: every known section's size is what the counts demand (META, VIEW and FMAP at least their
// size; IMAG not empty; CVTX and CIDX at least the smallest streams the codecs make for the counts, so that
// decoding allocates at most a bounded multiple of the file's size).
seam_result check_section_sizes(const Header& header, const Sections& sections, seam_diagnostic* d);

// Step 7, indices: every triangle index < vertex_count, every assignment < corner_count (a compact file's
// are checked as decode_compact decodes them).
seam_result check_indices(const Header& header, const Sections& sections, seam_diagnostic* d);

// Step 7, values: positions, corners and the QPOS box finite (the box's max >= min), UVs and stagger keys
// in [0, 1]; a compact file's CVTX origin and step finite (step >= 0) and FMAP finite.
seam_result check_values(const Header& header, const Sections& sections, seam_diagnostic* d);

// Step 7, META: fills the metadata fields of *info (objective, weights, seed, image size, options, names);
// the image size must be at least 1 x 1.
seam_result read_meta(const Section& meta, seam_info* info, seam_diagnostic* d);

// Step 7, VIEW (after read_meta): a present VIEW must be a rotation (seam_view_problem, seam_format.h);
// fills info->view with its R and sets has_view, or without VIEW fills the legacy rotation of
// info->up_axis.
seam_result read_view(const Section& view, seam_info* info, seam_diagnostic* d);

// QPOS: decodes the 2 * vertex_count quantised positions (flat, then target) into a new buffer from
// `allocator` (*positions; the caller frees it, also on failure); a position that decodes to a non-finite
// value (a box too large for float) is SEAM_ERROR_MALFORMED.
seam_result decode_quantized(const Header& header, const Section& qpos, const Allocator& allocator, float** positions,
                             seam_diagnostic* d);

// The decoded arrays of a compact file, in one allocation (the caller frees `block`, also on failure); the
// block also holds, after them, a table of each corner's flat position and UV (20 bytes a corner).
struct CompactArrays {
    void* block;
    float* flat;        // vertex_count * 3
    float* target;      // vertex_count * 3
    float* uvs;         // vertex_count * 2
    uint32_t* assignment;  // vertex_count
    uint32_t* indices;  // triangle_count * 3
};

// Compact (after check_values and read_meta, whose image size the UVs use): decodes CVTX's vertex stream
// and CIDX's index stream (meshoptimizer's codecs) into a new block from `allocator` and derives the flat
// positions (FMAP of each vertex's corner) and UVs (docs/format.md, "The compact layout"). A stream the
// codec refuses, or a position or flat coordinate that decodes to a non-finite value, is
// SEAM_ERROR_MALFORMED; a corner >= corner_count or a triangle index >= vertex_count is
// SEAM_ERROR_INDEX_OUT_OF_RANGE.
seam_result decode_compact(const Header& header, const Sections& sections, const seam_info& info, const Allocator& allocator,
                           CompactArrays* out, seam_diagnostic* d);

// The box of the flat and target positions together.
void compute_bounds(const float* flat, const float* target, uint32_t vertex_count, float bounds_min[3], float bounds_max[3]);

}  // namespace seam_runtime::reader

#endif
