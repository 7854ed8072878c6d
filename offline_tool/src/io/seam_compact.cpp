// seam_compact.cpp: make_compact (seam_compact.h), on Debian's meshoptimizer (0.18).
#include "io/seam_compact.h"

#include "seamless/seam_format.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seamless::bake {

void derived_flat(const FlatMap& map, float x, float y, float out[3]) {
    const double dx = x, dy = y;
    for (int a = 0; a < 3; ++a) out[a] = static_cast<float>(map[a] + dx * map[3 + a] + dy * map[6 + a]);
}

void derived_uv(float x, float y, uint32_t width, uint32_t height, float out[2]) {
    out[0] = std::clamp(static_cast<float>((static_cast<double>(x) + 0.5) / width), 0.0f, 1.0f);
    out[1] = std::clamp(static_cast<float>((static_cast<double>(y) + 0.5) / height), 0.0f, 1.0f);
}

namespace {

// Refuses contents whose flat state or UVs are not what the reader derives from each vertex's corner.
void check_flat_is_derived(const SeamContents& c, const FlatMap& map) {
    const size_t m = c.assignment.size(), n = c.corners.size() / 2;
    const double pixel = std::max(std::hypot(map[3], map[4], map[5]), std::hypot(map[6], map[7], map[8]));
    for (size_t i = 0; i < m; ++i) {
        const uint32_t corner = c.assignment[i];
        if (corner >= n) throw std::invalid_argument("vertex " + std::to_string(i) + " uses a corner out of range");
        const float x = c.corners[2 * corner], y = c.corners[2 * corner + 1];
        float flat[3], uv[2];
        derived_flat(map, x, y, flat);
        derived_uv(x, y, c.image_width, c.image_height, uv);
        const double d = std::hypot(flat[0] - c.flat[3 * i], flat[1] - c.flat[3 * i + 1], flat[2] - c.flat[3 * i + 2]);
        const double du = std::fabs(uv[0] - c.uvs[2 * i]) * c.image_width, dv = std::fabs(uv[1] - c.uvs[2 * i + 1]) * c.image_height;
        if (!(d <= kFlatTolerancePixels * pixel) || !(du <= kFlatTolerancePixels) || !(dv <= kFlatTolerancePixels))
            throw std::invalid_argument("vertex " + std::to_string(i) +
                                        ": its flat position or UV is not the flat mapping of its corner (use the raw layout)");
    }
}

// The triangles ordered for the vertex cache, then renumbered in the order they first use the vertices;
// vertices no triangle uses keep their relative order after those. *order: new index -> old.
// meshopt_optimizeVertexCache rescores the triangles of every vertex in its cache at each step, so its time
// grows with the square of a vertex's valence (a million copies of one triangle took minutes); where the
// valences' squares exceed 256 a triangle on average, the FIFO optimiser (Tipsify, linear time, slightly
// larger streams) orders them instead. Ordinary meshes sum to about 20 a triangle.
std::vector<uint32_t> cache_ordered_triangles(const std::vector<uint32_t>& given, size_t m, std::vector<uint32_t>* order) {
    const size_t t = given.size() / 3;
    std::vector<uint32_t> indices(given.size());
    std::vector<uint64_t> valence(m, 0);
    for (uint32_t index : given) ++valence[index];
    double squares = 0;
    for (uint64_t v : valence) squares += static_cast<double>(v) * static_cast<double>(v);
    if (t && squares <= 256.0 * static_cast<double>(t))
        meshopt_optimizeVertexCache(indices.data(), given.data(), indices.size(), m);
    else if (t)
        meshopt_optimizeVertexCacheFifo(indices.data(), given.data(), indices.size(), m, 16);
    std::vector<uint32_t> remap(m);
    size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), indices.data(), indices.size(), m);
    for (size_t i = 0; i < m; ++i)
        if (remap[i] == ~0u) remap[i] = static_cast<uint32_t>(used++);
    for (uint32_t& index : indices) index = remap[index];
    order->resize(m);
    for (size_t i = 0; i < m; ++i) (*order)[remap[i]] = static_cast<uint32_t>(i);
    return indices;
}

// CVTX's vertices (docs/format.md): the target on one grid step over its box's largest side, and the
// corner; `out`'s target, flat state and UVs set to what the reader decodes from them.
std::vector<uint16_t> grid_vertices(const SeamContents& c, const FlatMap& map, int position_bits, SeamContents& out) {
    const size_t m = out.assignment.size();
    SeamCompact& k = *out.compact;
    float lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
        lo[a] = hi[a] = out.target[a];
        for (size_t i = 0; i < m; ++i) {
            lo[a] = std::min(lo[a], out.target[3 * i + a]);
            hi[a] = std::max(hi[a], out.target[3 * i + a]);
        }
    }
    const double side = std::max({static_cast<double>(hi[0]) - lo[0], static_cast<double>(hi[1]) - lo[1], static_cast<double>(hi[2]) - lo[2]});
    const double levels = std::ldexp(1.0, position_bits) - 1;
    k.step = static_cast<float>(side / levels);
    std::copy_n(lo, 3, k.origin.begin());
    std::vector<uint16_t> vertices(m * 4);
    for (size_t i = 0; i < m; ++i) {
        for (int a = 0; a < 3; ++a) {
            const double q = k.step > 0 ? std::round((static_cast<double>(out.target[3 * i + a]) - lo[a]) / k.step) : 0.0;
            vertices[4 * i + a] = static_cast<uint16_t>(std::clamp(q, 0.0, levels));
            // What the reader decodes (docs/format.md, CVTX), in float as it computes it.
            const float scaled = static_cast<float>(vertices[4 * i + a]) * k.step;
            out.target[3 * i + a] = k.origin[a] + scaled;
        }
        const uint32_t corner = out.assignment[i];
        vertices[4 * i + 3] = static_cast<uint16_t>(corner);
        derived_flat(map, c.corners[2 * corner], c.corners[2 * corner + 1], &out.flat[3 * i]);
        derived_uv(c.corners[2 * corner], c.corners[2 * corner + 1], c.image_width, c.image_height, &out.uvs[2 * i]);
    }
    return vertices;
}

}  // namespace

CompactResult make_compact(const SeamContents& c, int position_bits) {
    const size_t m = c.assignment.size(), n = c.corners.size() / 2, t = c.indices.size() / 3;
    if (!c.flat_map) throw std::invalid_argument("the compact layout needs the flat mapping (SeamContents::flat_map)");
    if (c.quantize) throw std::invalid_argument("a .seam is either quantised or compact, not both");
    if (n > 65536) throw std::invalid_argument("the compact layout stores corners as 16-bit indices: at most 65,536");
    if (position_bits < 8 || position_bits > 16) throw std::invalid_argument("position bits must be in [8, 16]");
    if (m < 1 || c.flat.size() != m * 3 || c.target.size() != m * 3 || c.uvs.size() != m * 2 || c.indices.size() != t * 3)
        throw std::invalid_argument("inconsistent transition sizes");
    const FlatMap& map = *c.flat_map;
    check_flat_is_derived(c, map);

    CompactResult result;
    const std::vector<uint32_t> indices = cache_ordered_triangles(c.indices, m, &result.order);
    SeamContents& out = result.contents;
    out = c;
    out.compact.emplace();
    SeamCompact& k = *out.compact;
    for (size_t i = 0; i < m; ++i) {
        const size_t from = result.order[i];
        std::copy_n(&c.target[3 * from], 3, &out.target[3 * i]);
        out.assignment[i] = c.assignment[from];
        if (!c.stagger.empty()) out.stagger[i] = c.stagger[from];
    }
    const std::vector<uint16_t> vertices = grid_vertices(c, map, position_bits, out);
    k.vertex_stream.resize(meshopt_encodeVertexBufferBound(m, SEAM_CVTX_VERTEX_SIZE));
    k.vertex_stream.resize(meshopt_encodeVertexBuffer(k.vertex_stream.data(), k.vertex_stream.size(), vertices.data(), m,
                                                      SEAM_CVTX_VERTEX_SIZE));
    meshopt_encodeIndexVersion(1);
    k.index_stream.resize(meshopt_encodeIndexBufferBound(indices.size(), m));
    k.index_stream.resize(meshopt_encodeIndexBuffer(k.index_stream.data(), k.index_stream.size(), indices.data(), indices.size()));
    if (k.vertex_stream.empty() || k.index_stream.empty()) throw std::logic_error("meshoptimizer could not encode the transition");
    // The triangles as the reader will see them.
    out.indices.resize(indices.size());
    if (meshopt_decodeIndexBuffer(out.indices.data(), indices.size(), 4, k.index_stream.data(), k.index_stream.size()) != 0)
        throw std::logic_error("meshoptimizer's index stream does not decode");
    k.flat_map = map;
    return result;
}

}  // namespace seamless::bake
