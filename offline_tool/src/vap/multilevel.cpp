// multilevel.cpp: see multilevel.h.
#include "vap/multilevel.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace seamless::vap {
namespace {

// The finest grid searched has this many cells along the longest side of the vertices' box.
constexpr int kMostCellsPerSide = 1 << 16;

struct Grid {
    double x0, y0, z0, cell;  // the box's low corner, the cubic cell's side
    int cells;                // along each side
};

// Vertex i's cell as one key (cells < 2^16 along each axis: 48 bits).
uint64_t cell_key(const Instance& instance, const Grid& grid, int i) {
    const Vec3 v = instance.vertex_view(i);
    const auto axis = [&](double value, double low) {
        const double at = std::floor((value - low) / grid.cell);
        return static_cast<uint64_t>(std::clamp(at, 0.0, static_cast<double>(grid.cells - 1)));
    };
    return (axis(v.x, grid.x0) << 32) | (axis(v.y, grid.y0) << 16) | axis(v.z, grid.z0);
}

// Every vertex's cell key, and how many cells hold a vertex.
size_t occupied_cells(const Instance& instance, const Grid& grid, std::vector<uint64_t>& keys) {
    const int m = instance.vertex_count();
    keys.resize(m);
    for (int i = 0; i < m; ++i) keys[i] = cell_key(instance, grid, i);
    std::vector<uint64_t> sorted = keys;
    std::sort(sorted.begin(), sorted.end());
    return static_cast<size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
}

}  // namespace

std::optional<CoarseLevel> coarsen(const Instance& fine, int target_vertices) {
    const CoverageModel* model = fine.coverage();
    const int m = fine.vertex_count();
    if (!model || target_vertices < 2 || target_vertices >= m) return std::nullopt;

    Vec3 low = fine.vertex_view(0), high = low;
    for (int i = 1; i < m; ++i) {
        const Vec3 v = fine.vertex_view(i);
        low = {std::min(low.x, v.x), std::min(low.y, v.y), std::min(low.z, v.z)};
        high = {std::max(high.x, v.x), std::max(high.y, v.y), std::max(high.z, v.z)};
    }
    const double side = std::max({high.x - low.x, high.y - low.y, high.z - low.z});
    if (!(side > 0)) return std::nullopt;
    // The most cells per side whose occupied cells stay within the target, by bisection (the count grows
    // with the cells, nearly monotonically; the result always meets the target).
    std::vector<uint64_t> keys;
    const auto grid_of = [&](int cells) { return Grid{low.x, low.y, low.z, side / cells, cells}; };
    int fits = 1, too_many = kMostCellsPerSide + 1;
    while (too_many - fits > 1) {
        const int cells = fits + (too_many - fits) / 2;
        if (occupied_cells(fine, grid_of(cells), keys) <= static_cast<size_t>(target_vertices))
            fits = cells;
        else
            too_many = cells;
    }
    const size_t clusters = occupied_cells(fine, grid_of(fits), keys);
    if (clusters < 2 || clusters >= static_cast<size_t>(m)) return std::nullopt;

    // Clusters numbered in the order of their lowest vertex, so the coarse vertices keep the fine order.
    std::vector<int> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
    CoarseLevel level;
    level.cluster.assign(m, -1);
    std::vector<int> first_of_run;  // per run of equal keys in `order`: its start
    for (int r = 0; r < m; ++r)
        if (r == 0 || keys[order[r]] != keys[order[r - 1]]) first_of_run.push_back(r);
    first_of_run.push_back(m);
    std::vector<std::pair<int, int>> by_lowest;  // (lowest vertex, run)
    for (size_t run = 0; run + 1 < first_of_run.size(); ++run) by_lowest.push_back({order[first_of_run[run]], static_cast<int>(run)});
    std::sort(by_lowest.begin(), by_lowest.end());
    std::vector<double> positions;
    positions.reserve(3 * by_lowest.size());
    for (size_t c = 0; c < by_lowest.size(); ++c) {
        const int begin = first_of_run[by_lowest[c].second], end = first_of_run[by_lowest[c].second + 1];
        Vec3 mean{0, 0, 0};
        for (int r = begin; r < end; ++r) {
            const Vec3 v = fine.vertex_view(order[r]);
            mean = {mean.x + v.x, mean.y + v.y, mean.z + v.z};
            level.cluster[order[r]] = static_cast<int32_t>(c);
        }
        const double count = end - begin;
        mean = {mean.x / count, mean.y / count, mean.z / count};
        int representative = -1;
        double nearest = 0;
        for (int r = begin; r < end; ++r) {  // members in increasing index within a run (stable sort)
            const Vec3 v = fine.vertex_view(order[r]);
            const double d = (v.x - mean.x) * (v.x - mean.x) + (v.y - mean.y) * (v.y - mean.y) + (v.z - mean.z) * (v.z - mean.z);
            if (representative < 0 || d < nearest) representative = order[r], nearest = d;
        }
        const Vec3 v = fine.vertex_view(representative);
        positions.insert(positions.end(), {v.x, v.y, v.z});
    }

    std::vector<uint32_t> triangles;
    for (int t = 0; t < model->triangle_count(); ++t) {
        const uint32_t* tri = model->triangle(t);
        const uint32_t a = level.cluster[tri[0]], b = level.cluster[tri[1]], c = level.cluster[tri[2]];
        if (a != b && b != c && a != c) triangles.insert(triangles.end(), {a, b, c});
    }
    const int coarse_m = static_cast<int>(by_lowest.size());
    auto coverage = std::make_shared<const CoverageModel>(fine.corners(), coarse_m, std::move(triangles), model->target());
    InstanceOptions options = fine.options();
    options.view = ViewRotation{};  // the positions are view coordinates already
    try {
        level.instance = std::make_unique<Instance>(fine.corners(), positions, options, std::move(coverage));
    } catch (const DegenerateInstance&) {
        return std::nullopt;
    }
    return level;
}

Assignment prolong(const CoarseLevel& level, const Assignment& coarse) {
    Assignment fine(level.cluster.size());
    for (size_t i = 0; i < fine.size(); ++i) fine[i] = coarse[level.cluster[i]];
    return fine;
}

}  // namespace seamless::vap
