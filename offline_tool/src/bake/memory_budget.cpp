// memory_budget.cpp: the prediction of memory_budget.h. The per-pixel, per-vertex and per-byte factors
// were measured (peak RSS of seamless-bake on cases where one part dominates; docs/errors.md, "Memory") and
// rounded up; the tables are exact.
#include "bake/memory_budget.h"

#include "io/input_error.h"

#include <algorithm>
#include <limits>

namespace seamless::bake {

namespace {

constexpr uint64_t kSaturated = std::numeric_limits<uint64_t>::max();

uint64_t mul(uint64_t a, uint64_t b) { return a != 0 && b > kSaturated / a ? kSaturated : a * b; }
uint64_t add(uint64_t a, uint64_t b) { return b > kSaturated - a ? kSaturated : a + b; }

constexpr uint64_t kProcessBytes = 72ull << 20;  // code, libraries, thread stacks
constexpr uint64_t kGlContextBytes = 96ull << 20;  // the preview's headless EGL context (Mesa llvmpipe)
constexpr uint64_t kPreviewSheetCopies = 3;        // the sheet's pixels, the PNG encoder's filtered rows, the PNG
constexpr uint64_t kDecodeBytesPerPixel = 40;    // decoded planes (<= 8 B), 8-bit copy, compositing, detection
constexpr uint64_t kGreyBytesPerPixel = 1;       // the 8-bit grey image kept for the whole bake
constexpr uint64_t kMeshTextCopies = 3;          // the OBJ text, tinyobjloader's stream copy, its line buffers
constexpr uint64_t kBytesPerVertex = 256;        // tinyobjloader, Mesh, the instance, results, .seam contents

std::string mib(uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB"; }

}  // namespace

uint64_t MemoryBudget::solver_tables() const { return add(corner_pairs, gain_table); }

uint64_t MemoryBudget::peak() const {
    return add(resident, std::max({image_decode, solver_tables(), add(corner_pairs, preview)}));
}

MemoryBudget predict_bake_memory(const BakeSize& size) {
    MemoryBudget budget;
    budget.corner_pairs = mul(mul(size.corners, size.corners), sizeof(double));
    budget.gain_table = size.gain_table ? mul(mul(size.vertices, size.corners), 2 * sizeof(double)) : 0;
    budget.image_decode = mul(size.image_pixels, kDecodeBytesPerPixel);
    if (size.preview_frames > 0) {
        const uint64_t frame = mul(mul(size.preview_size, size.preview_size), 4);
        budget.preview = add(kGlContextBytes, add(mul(mul(frame, size.preview_frames), kPreviewSheetCopies), mul(frame, 3)));
    }
    uint64_t resident = kProcessBytes;
    resident = add(resident, size.image_file_bytes);
    resident = add(resident, mul(size.image_pixels, kGreyBytesPerPixel));
    resident = add(resident, mul(size.mesh_file_bytes, kMeshTextCopies));
    resident = add(resident, mul(size.vertices, kBytesPerVertex));
    budget.resident = resident;
    return budget;
}

uint64_t max_image_file_bytes(const MemoryLimits& limits) { return add(mul(limits.max_image_pixels, 8), 16ull << 20); }

void check_solver_tables(const MemoryBudget& budget, const BakeSize& size, const MemoryLimits& limits,
                         const std::string& corner_source) {
    if (budget.solver_tables() <= limits.max_table_bytes) return;
    std::string tables = "the " + std::to_string(size.corners) + " x " + std::to_string(size.corners) +
                         " corner-distance table (" + mib(budget.corner_pairs) + ")";
    if (budget.gain_table > 0)
        tables += " and the " + std::to_string(size.vertices) + " x " + std::to_string(size.corners) +
                  " gain and snap tables (" + mib(budget.gain_table) + ")";
    throw InputError(corner_source, std::to_string(size.corners) + " corners for " + std::to_string(size.vertices) +
                                        " vertices: " + tables + " need " + mib(budget.solver_tables()) +
                                        ", above the limit of " + mib(limits.max_table_bytes) +
                                        " (--max-table-memory raises it; fewer corners, e.g. --max-corners, lower it)");
}

}  // namespace seamless::bake
