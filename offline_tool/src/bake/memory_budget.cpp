// memory_budget.cpp: the prediction of memory_budget.h. The per-pixel, per-vertex and per-byte factors
// were measured (peak RSS of seamless-bake on cases where one part dominates; docs/errors.md, "Memory") and
// rounded up; the tables are exact.
#include "bake/memory_budget.h"

#include "io/input_error.h"
#include "vap/gain_table.h"
#include "vap/multilevel.h"
#include "vap/pair_bins.h"
#include "vap/search.h"
#include "vap/instance.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace seamless::bake {

namespace {

constexpr uint64_t kSaturated = std::numeric_limits<uint64_t>::max();

uint64_t mul(uint64_t a, uint64_t b) { return a != 0 && b > kSaturated / a ? kSaturated : a * b; }
uint64_t add(uint64_t a, uint64_t b) { return b > kSaturated - a ? kSaturated : a + b; }

constexpr uint64_t kProcessBytes = 72ull << 20;  // code, libraries, thread stacks
// Per gain-table entry with w3 > 0: its pixel change (2 x 8 B), state byte, the floors' two doubles, the
// delta and floor a scan's first pass keeps for its second, and at most one gathered move of its second
// (24 B: gather_bounded_moves).
constexpr uint64_t kCachedChangeBytes = 49 + 24;
// Per vertex with w3 > 0: its fan's box and the box of every new fan (32 B each), the grid cells they
// touch (16 B), uncover bound, fan version, flags, lowest floor and the scan its kept deltas are of
// (rounded up).
constexpr uint64_t kRowStateBytes = 120;
// Per vertex, the lazy scan's: its row's lowest then, the move count then, its drift since, the f2 parts'
// travel and slope (8 B each), and its place in the list of rows a scan evaluates (rounded up).
constexpr uint64_t kScanRowBytes = 48;
constexpr uint64_t kCoverageBytesPerPixel = 28;  // counts 4, three row prefix sums 12, three summed-area tables 12
// Each pricing thread's prepared fans: the pixels each covers alone as (row, col), up to the grid.
constexpr uint64_t kFanBuffersBytesPerPixel = vap::kPricersPerThread * 8;
constexpr uint64_t kGlContextBytes = 96ull << 20;  // the preview's headless EGL context (Mesa llvmpipe)
constexpr uint64_t kPreviewSheetCopies = 3;        // the sheet's pixels, the PNG encoder's filtered rows, the PNG
// The image (the factors measured on 8192² and 4096² images are in docs/errors.md, "Memory"):
// what every bake keeps of it a pixel, then what its phase takes beyond that, by detector.
// Kept: the 8-bit pixels (1, 3 or 4 B), the grey image (1 B; the pixels themselves when grey) and the colour
// one (3 B; the pixels themselves when RGB, composited when RGBA), the detector's background region (1 B).
uint64_t kept_image_bytes_per_pixel(uint64_t channels) { return channels == 1 ? 2 : channels == 3 ? 5 : 9; }
// Segmenting into colour regions (auto, contour), beyond the kept image: the labels (4 B) and the fill mask
// (1 B), the contour detector's coverage of a region over its box (float) and masks, a JPEG's mean-shift copy
// (3 B) and its pyramid; without the detector (--corners), the foreground mask (float) and its strips.
constexpr uint64_t kSegmentationBytesPerPixel = 16;
// Each colour region: its first colour (24 B), area (4 B), box (16 B) and flags, and the vectors' growth.
constexpr uint64_t kBytesPerColourRegion = 48;
// Shi-Tomasi and Harris (the regions freed before them), beyond the kept image: the padded grey image (1 B),
// cornerMinEigenVal's derivatives and covariance (float: 8 + 12 B), the eigenvalues and their dilation
// (float: 4 + 4 B).
constexpr uint64_t kFeatureBytesPerPixel = 28;
constexpr uint64_t kMeshTextCopies = 3;          // the OBJ text, tinyobjloader's stream copy, its line buffers
constexpr uint64_t kBytesPerVertex = 256;        // tinyobjloader, Mesh, the instance, results, .seam contents
// Per triangle: tinyobjloader's face records (36 B of indices, 9 B of counts and ids), the loader's
// resolved faces (20 B), the Mesh's indices (12 B), the distinct triangles the view search and the coverage
// model keep (24 B while they are sorted).
constexpr uint64_t kBytesPerTriangle = 64;
// The glTF loader (gltf_load_bytes), measured on files where each part dominates (docs/errors.md, "Memory")
// and rounded up.
constexpr uint64_t kGltfBytesPerJsonValue = 24;   // a parsed JSON value (16 B) and its array's growth
constexpr uint64_t kGltfBytesPerJsonMember = 128;  // an object member: its map node, its key, their slack
constexpr uint64_t kGltfBytesPerObject = 640;    // tinygltf's struct of a node (456 B), an accessor, ... and members
constexpr uint64_t kGltfBytesPerPosition = 48;   // doubles read 24, the primitive's, used and remap 5
constexpr uint64_t kGltfBytesPerVertex = 112;    // welding map 64, the mesh's position 24 and its growth
constexpr uint64_t kGltfBytesPerIndex = 24;      // read 4, the triangles 4, the mesh's 8, their growth

// A size as a person reads it: bytes below 1 KiB, else KiB or MiB to one decimal (rounded up, so that the
// parts never look smaller than they are).
std::string size_text(uint64_t bytes) {
    if (bytes < 1024) return std::to_string(bytes) + " B";
    const bool kib = bytes < (1ull << 20);
    const uint64_t unit = kib ? 1024 : 1ull << 20;
    const uint64_t tenths = (bytes * 10 + unit - 1) / unit;  // no overflow below 1.8e18 bytes
    return std::to_string(tenths / 10) + "." + std::to_string(tenths % 10) + (kib ? " KiB" : " MiB");
}

}  // namespace

uint64_t MemoryBudget::solver_tables() const {
    return add(mul(instances, add(corner_pairs, candidate_lists)), add(add(gain_table, multilevel), coverage));
}

uint64_t MemoryBudget::peak() const {
    return std::max(add(kProcessBytes, mesh_loading), add(resident, std::max({image_decode, solver_tables(), add(corner_pairs, preview)})));
}

uint64_t gltf_load_bytes(const MeshLoadSize& size) {
    const uint64_t objects = mul(size.objects, kGltfBytesPerObject);
    uint64_t parsing = add(mul(size.file_bytes, 2), size.json_bytes);
    parsing = add(parsing, add(mul(size.json_values, kGltfBytesPerJsonValue), mul(size.json_members, kGltfBytesPerJsonMember)));
    parsing = add(parsing, add(objects, size.external_bytes));
    uint64_t reading = add(add(size.file_bytes, objects), add(size.external_bytes, size.decoded_bytes));
    reading = add(reading, add(mul(size.positions_read, kGltfBytesPerPosition), mul(size.indices_read, kGltfBytesPerIndex)));
    reading = add(reading, mul(size.vertices, kGltfBytesPerVertex));
    return std::max(parsing, reading);
}

MemoryBudget predict_bake_memory(const BakeSize& size) {
    MemoryBudget budget;
    const uint64_t n = size.corners, m = size.vertices;
    const uint64_t k = size.candidates == 0 || size.candidates > n ? n : size.candidates;
    const uint64_t threads = std::max<uint64_t>(size.threads, 1);
    budget.instances = std::max<uint64_t>(size.instances, 1);
    budget.corner_pairs = n <= uint64_t(vap::Instance::kCornerTableMax) ? mul(mul(n, n), sizeof(double)) : 0;
    budget.candidate_lists = k < n ? mul(mul(m, k), sizeof(int32_t)) : 0;
    // The gain table of an instance of `vertices` vertices.
    const auto gain_table_bytes = [&](uint64_t vertices) {
        uint64_t bytes = add(mul(mul(vertices, k), 2 * sizeof(double)), mul(vertices, kScanRowBytes));
        if (size.fidelity) bytes = add(bytes, add(mul(mul(vertices, k), kCachedChangeBytes), mul(vertices, kRowStateBytes)));
        if (k < n) {  // each thread's by-corner runs of the build
            const uint64_t runs = std::min<uint64_t>(mul(n + 1, k + 1), vap::kGainTableBuildRunsMax);
            bytes = add(bytes, mul(threads, mul(runs, sizeof(double))));
        }
        const uint64_t width = k < n ? k + 1 : n;  // each thread's bins, where the build bins its pairs
        if (vertices > 1 && n <= uint64_t(vap::Instance::kCornerTableMax) && vertices <= uint64_t(INT32_MAX) &&
            vap::PairBins::pays(static_cast<int>(n), static_cast<int>(width), static_cast<int>(vertices - 1)))
            bytes = add(bytes, mul(threads, add(vap::PairBins::bytes(static_cast<int>(n), static_cast<int>(width)), vap::kGainTableBinnedBlock * 2 * sizeof(double) + (width + n) * 8)));
        return bytes;
    };
    if (size.gain_table) {
        budget.gain_table = gain_table_bytes(m);
        if (vap::takes_multilevel_start(static_cast<int64_t>(std::min<uint64_t>(m, INT64_MAX)), static_cast<int64_t>(std::min<uint64_t>(n, INT64_MAX)),
                                        vap::kMultilevelMinVertices)) {
            for (uint64_t level = m / vap::kMultilevelRatio;; level /= vap::kMultilevelRatio) {
                budget.multilevel = add(budget.multilevel, add(budget.corner_pairs, k < n ? mul(mul(level, k), sizeof(int32_t)) : 0));
                if (level < static_cast<uint64_t>(vap::kMultilevelMinVertices)) break;
            }
            budget.multilevel = add(budget.multilevel, gain_table_bytes(m / vap::kMultilevelRatio));
        }
    }
    budget.coverage = mul(size.grid_pixels, kCoverageBytesPerPixel);
    if (size.fidelity && size.gain_table)
        budget.coverage = add(budget.coverage, mul(threads, mul(size.grid_pixels, kFanBuffersBytesPerPixel)));
    budget.image_decode = add(mul(size.image_pixels, kSegmentationBytesPerPixel), mul(size.colour_regions, kBytesPerColourRegion));
    if (size.feature_detector) budget.image_decode = std::max(budget.image_decode, mul(size.image_pixels, kFeatureBytesPerPixel));
    if (size.preview_frames > 0) {
        const uint64_t frame = mul(mul(size.preview_size, size.preview_size), 4);
        budget.preview = add(kGlContextBytes, add(mul(mul(frame, size.preview_frames), kPreviewSheetCopies), mul(frame, 3)));
    }
    uint64_t resident = kProcessBytes;
    resident = add(resident, size.image_file_bytes);
    resident = add(resident, mul(size.image_pixels, kept_image_bytes_per_pixel(size.image_channels)));
    resident = add(resident, mul(size.mesh_file_bytes, kMeshTextCopies));
    resident = add(resident, mul(size.vertices, kBytesPerVertex));
    resident = add(resident, mul(size.triangles, kBytesPerTriangle));
    budget.resident = resident;
    budget.mesh_loading = size.mesh_loading;
    return budget;
}

void check_solver_tables(const MemoryBudget& budget, const BakeSize& size, const MemoryLimits& limits,
                         const std::string& corner_source) {
    if (budget.solver_tables() <= limits.max_table_bytes) return;
    // Every part of solver_tables(), so that they add up to the total; the advice names the largest's knob.
    struct Part {
        std::string what;
        uint64_t bytes;
        const char* knob;
    };
    const bool twice = budget.instances > 1;
    const std::string per_instance = twice ? " x2" : "";
    const Part parts[] = {
        {"the " + std::to_string(size.corners) + " x " + std::to_string(size.corners) + " corner-distance table" + per_instance,
         mul(budget.instances, budget.corner_pairs), "fewer corners (--max-corners)"},
        {"the candidate lists" + per_instance, mul(budget.instances, budget.candidate_lists), "fewer --candidates"},
        {"the gain tables", budget.gain_table, "fewer --candidates or corners"},
        {"the multilevel start's coarser levels", budget.multilevel, "fewer --candidates or corners"},
        {"the coverage grid", budget.coverage, "a smaller --coverage-size"},
    };
    std::string tables;
    const Part* largest = &parts[0];
    for (const Part& part : parts) {
        if (part.bytes == 0) continue;
        tables += (tables.empty() ? "" : ", ") + part.what + " (" + size_text(part.bytes) + ")";
        if (part.bytes > largest->bytes) largest = &part;
    }
    throw InputError(corner_source, std::to_string(size.corners) + " corners for " + std::to_string(size.vertices) +
                                        " vertices: " + tables + (twice ? " (x2: --up auto tries two view axes at a time)" : "") +
                                        " need " + size_text(budget.solver_tables()) +
                                        ", above the limit of " + size_text(limits.max_table_bytes) +
                                        " (--max-table-memory raises it; " + largest->knob + " lowers the largest part)");
}

}  // namespace seamless::bake
