// multilevel.cpp: see multilevel.h.
#include "vap/multilevel.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace seamless::vap {
namespace {

// Vertices order[begin, end) split into `leaves` clusters of equal counts (within one): cut where the
// longest side of their box puts each part's share of the leaves (ties by index), recursively. Each
// cluster is numbered in turn from *next into cluster[].
void split_clusters(const Instance& fine, std::vector<int>& order, int begin, int end, int leaves, std::vector<int32_t>& cluster,
                    int32_t* next) {
    if (leaves <= 1 || end - begin <= 1) {
        for (int r = begin; r < end; ++r) cluster[order[r]] = *next;
        ++*next;
        return;
    }
    Vec3 low = fine.vertex_view(order[begin]), high = low;
    for (int r = begin + 1; r < end; ++r) {
        const Vec3 v = fine.vertex_view(order[r]);
        low = {std::min(low.x, v.x), std::min(low.y, v.y), std::min(low.z, v.z)};
        high = {std::max(high.x, v.x), std::max(high.y, v.y), std::max(high.z, v.z)};
    }
    const double dx = high.x - low.x, dy = high.y - low.y, dz = high.z - low.z;
    const int axis = dx >= dy && dx >= dz ? 0 : (dy >= dz ? 1 : 2);
    const auto along = [&](int i) {
        const Vec3 v = fine.vertex_view(i);
        return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
    };
    const int left_leaves = leaves / 2;
    const int middle = begin + static_cast<int>(static_cast<int64_t>(end - begin) * left_leaves / leaves);
    std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end, [&](int a, int b) {
        const double pa = along(a), pb = along(b);
        return pa < pb || (pa == pb && a < b);
    });
    split_clusters(fine, order, begin, middle, left_leaves, cluster, next);
    split_clusters(fine, order, middle, end, leaves - left_leaves, cluster, next);
}

}  // namespace

std::optional<CoarseLevel> coarsen(const Instance& fine, int target_vertices) {
    const CoverageModel* model = fine.coverage();
    const int m = fine.vertex_count();
    if (!model || target_vertices < 2 || target_vertices >= m) return std::nullopt;

    std::vector<int> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::vector<int32_t> keys(m, -1);  // vertex -> its cluster in the order the split made them
    int32_t clusters = 0;
    split_clusters(fine, order, 0, m, target_vertices, keys, &clusters);
    if (clusters < 2 || clusters >= m) return std::nullopt;

    // Clusters numbered in the order of their lowest vertex, so the coarse vertices keep the fine order.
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
