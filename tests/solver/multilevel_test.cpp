// The multilevel start of LS best improvement (multilevel.h, docs/vap.md "The multilevel start"): the
// clustering, and that the search still ends at a true local optimum of the full instance, checked by
// full re-evaluation, takes the oracle's path and gives the same result whatever the threads.
#include "random_instance.h"
#include "vap/algorithms.h"
#include "vap/multilevel.h"
#include "vap/thread_pool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <set>

using namespace seamless::vap;

namespace {

// A height field of side x side vertices over [0, 1]^2, two triangles a cell, under `n` random corners
// of a 200 x 150 image whose foreground is a disc, on a working grid of `scale` pixels per image pixel.
struct Surface {
    std::vector<double> corners, positions;
    std::shared_ptr<const CoverageModel> model;
};

Surface surface(int side, int n, unsigned seed, double scale = 1.0) {
    Surface s;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int c = 0; c < n; ++c) s.corners.insert(s.corners.end(), {200 * unit(rng), 150 * unit(rng)});
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const double u = x / (side - 1.0), v = y / (side - 1.0);
            s.positions.insert(s.positions.end(), {u, v, 0.2 * std::sin(6 * u) * std::cos(5 * v)});
        }
    CoverageTarget target;
    target.scale = scale;
    target.width = static_cast<int>(200 * scale);
    target.height = static_cast<int>(150 * scale);
    target.foreground.resize(static_cast<size_t>(target.width) * target.height);
    for (int y = 0; y < target.height; ++y)
        for (int x = 0; x < target.width; ++x) {
            const double u = (x + 0.5) / scale - 100, v = (y + 0.5) / scale - 75;
            target.foreground[static_cast<size_t>(y) * target.width + x] = u * u + v * v < 60 * 60;
        }
    std::vector<uint32_t> indices;
    for (int y = 0; y + 1 < side; ++y)
        for (int x = 0; x + 1 < side; ++x) {
            const uint32_t a = y * side + x, b = a + 1, c = a + side, d = c + 1;
            indices.insert(indices.end(), {a, b, d, a, d, c});
        }
    s.model = std::make_shared<const CoverageModel>(s.corners, side * side, indices, target);
    return s;
}

Instance instance_of(const Surface& s, double w3, int candidates = 0) {
    InstanceOptions options;
    options.w3 = w3;
    options.candidates = candidates;
    return Instance(s.corners, s.positions, options, s.model);
}

// No move of a vertex to one of its candidates lowers F by more than kMinImprovement, by full
// re-evaluation (coverage rasterised from scratch).
bool is_local_optimum_of_f(const Instance& instance, const Assignment& a) {
    const double f = evaluate(instance, a).searched;
    Assignment b = a;
    for (int i = 0; i < instance.vertex_count(); ++i) {
        for (int s = 0; s < instance.candidate_count(); ++s) {
            const int q = instance.candidates(i)[s];
            if (q == a[i]) continue;
            b[i] = q;
            if (evaluate(instance, b).searched < f - kMinImprovement) return false;
        }
        b[i] = a[i];
    }
    return true;
}

TEST(Multilevel, ClustersEveryVertexWithinTheTarget) {
    const Surface s = surface(30, 20, 1);
    const Instance fine = instance_of(s, 0.5);
    const auto level = coarsen(fine, fine.vertex_count() / kMultilevelRatio);
    ASSERT_TRUE(level);
    const int coarse_m = level->instance->vertex_count();
    EXPECT_LE(coarse_m, fine.vertex_count() / kMultilevelRatio);
    EXPECT_GT(coarse_m, fine.vertex_count() / (4 * kMultilevelRatio));  // not far coarser than asked
    ASSERT_EQ(level->cluster.size(), static_cast<size_t>(fine.vertex_count()));
    std::set<int> used;
    for (const int32_t c : level->cluster) {
        ASSERT_GE(c, 0);
        ASSERT_LT(c, coarse_m);
        used.insert(c);
    }
    EXPECT_EQ(used.size(), static_cast<size_t>(coarse_m));  // no empty cluster
    EXPECT_GT(level->instance->coverage()->triangle_count(), 0);
    // Prolonging gives each vertex its cluster's corner.
    const Assignment coarse = greedy_assignment(*level->instance);
    const Assignment prolonged = prolong(*level, coarse);
    for (int i = 0; i < fine.vertex_count(); ++i) EXPECT_EQ(prolonged[i], coarse[level->cluster[i]]);
    // Without triangles there is nothing to coarsen.
    const Instance bare(s.corners, s.positions, InstanceOptions{});
    EXPECT_FALSE(coarsen(bare, bare.vertex_count() / kMultilevelRatio));
}

// Each coarse vertex stands for as many fine ones wherever the mesh is dense (f1 counts pairs of vertices,
// so a coarse level weighs the mesh's parts as the fine one does): on a surface whose columns crowd
// towards one side (x = u^3: from nearly 0 to 3 rows' spacing apart), every cluster holds floor or
// ceil(m / target) vertices, and its members are near each other (a box of at most 6 rows' spacing).
TEST(Multilevel, ClustersHoldEqualCountsWhereverTheMeshIsDense) {
    const int side = 40;
    Surface s = surface(side, 20, 2);
    for (size_t i = 0; i < s.positions.size(); i += 3) s.positions[i] = std::pow(s.positions[i], 3);
    const Instance fine = instance_of(s, 0.5);
    const int m = fine.vertex_count(), target = m / kMultilevelRatio + 3;  // not a divisor of m
    const auto level = coarsen(fine, target);
    ASSERT_TRUE(level);
    ASSERT_EQ(level->instance->vertex_count(), target);
    std::vector<int> members(target, 0);
    std::vector<Vec3> low(target, Vec3{1e9, 1e9, 1e9}), high(target, Vec3{-1e9, -1e9, -1e9});
    for (int i = 0; i < m; ++i) {
        const int c = level->cluster[i];
        const Vec3 v = fine.vertex_view(i);
        ++members[c];
        low[c] = {std::min(low[c].x, v.x), std::min(low[c].y, v.y), std::min(low[c].z, v.z)};
        high[c] = {std::max(high[c].x, v.x), std::max(high[c].y, v.y), std::max(high[c].z, v.z)};
    }
    const double row_spacing = 1.0 / (side - 1);
    for (int c = 0; c < target; ++c) {
        EXPECT_GE(members[c], m / target) << "cluster " << c;
        EXPECT_LE(members[c], (m + target - 1) / target) << "cluster " << c;
        EXPECT_LE(std::max(high[c].x - low[c].x, high[c].y - low[c].y), 6 * row_spacing) << "cluster " << c;
    }
}

TEST(Multilevel, LsBestEndsAtATrueLocalOptimumOfTheFullInstance) {
    const Surface s = surface(12, 10, 2);
    for (const auto& [w3, candidates] : {std::pair{0.7, 0}, std::pair{0.7, 5}, std::pair{0.0, 0}}) {
        const Instance instance = instance_of(s, w3, candidates);
        ASSERT_TRUE(coarsen(instance, instance.vertex_count() / kMultilevelRatio));
        ThreadPool pool(2);
        SearchContext context;
        context.pool = &pool;
        context.multilevel_min_vertices = 40;  // 144 -> 36 vertices
        const Assignment start = greedy_assignment(instance);
        const SearchResult r = local_search_best(instance, start, context);
        EXPECT_EQ(r.stop_reason, StopReason::LocalOptimum);
        EXPECT_GT(r.iterations, 0u);
        EXPECT_TRUE(is_local_optimum_of_f(instance, r.assignment)) << "w3 " << w3 << ", candidates " << candidates;
        EXPECT_LE(r.value.searched, evaluate(instance, start).searched);
        EXPECT_EQ(r.value.searched, evaluate(instance, r.assignment).searched);
    }
}

TEST(Multilevel, FullEvaluationTakesTheSamePath) {
    const Surface s = surface(6, 8, 3, 0.25);  // the oracle rasterises every proposal: a small grid
    for (const double w3 : {0.0, 0.7}) {
        const Instance instance = instance_of(s, w3, 4);
        ASSERT_TRUE(coarsen(instance, instance.vertex_count() / kMultilevelRatio));
        SearchContext table, full;
        table.multilevel_min_vertices = full.multilevel_min_vertices = 20;  // 36 -> 9 vertices
        full.evaluator = EvaluatorKind::Full;
        const Assignment start = greedy_assignment(instance);
        const SearchResult a = local_search_best(instance, start, table), b = local_search_best(instance, start, full);
        EXPECT_EQ(a.assignment, b.assignment) << "w3 " << w3;
        EXPECT_EQ(a.iterations, b.iterations);
    }
}

TEST(Multilevel, SameResultWhateverTheThreads) {
    const Surface s = surface(40, 30, 4);  // 1,600 vertices: the gain table splits its passes over threads
    const Instance instance = instance_of(s, 0.5);
    ThreadPool one(1), two(2);
    SearchContext single, split;
    single.pool = &one;
    split.pool = &two;
    single.multilevel_min_vertices = split.multilevel_min_vertices = 400;  // 1,600 -> 400 -> 100
    const Assignment start = greedy_assignment(instance);
    const SearchResult a = local_search_best(instance, start, single), b = local_search_best(instance, start, split);
    EXPECT_EQ(a.assignment, b.assignment);
    EXPECT_EQ(a.value.searched, b.value.searched);
    EXPECT_EQ(a.iterations, b.iterations);
}

// The multilevel start is taken only where the first coarser level keeps at least as many vertices as the
// image has corners: with 40 corners, 144 vertices make no level of 36, and ls-best is the single-level
// descent, move for move; with 30 corners they do.
TEST(Multilevel, NoStartWhereTheFirstLevelHasFewerVerticesThanCorners) {
    EXPECT_FALSE(takes_multilevel_start(144, 40, 40));
    EXPECT_TRUE(takes_multilevel_start(144, 36, 40));
    EXPECT_FALSE(takes_multilevel_start(36, 8, 40));  // below the minimum
    for (const int corners : {40, 30}) {
        const Surface s = surface(12, corners, 2);
        const Instance instance = instance_of(s, 0.7);
        SearchContext multilevel, single;
        multilevel.multilevel_min_vertices = 40;
        single.multilevel_min_vertices = std::numeric_limits<int>::max();
        const Assignment start = greedy_assignment(instance);
        const SearchResult a = local_search_best(instance, start, multilevel), b = local_search_best(instance, start, single);
        if (corners == 40) {
            EXPECT_EQ(a.assignment, b.assignment);
            EXPECT_EQ(a.iterations, b.iterations);
        } else {
            EXPECT_NE(a.iterations, b.iterations);  // the coarse level's moves counted too
        }
    }
}

TEST(Multilevel, ALimitThatStopsACoarserLevelReturnsTheStart) {
    const Surface s = surface(12, 10, 5);
    const Instance instance = instance_of(s, 0.7);
    SearchContext context;
    context.multilevel_min_vertices = 40;
    context.limits.iteration_limit = 1;
    const Assignment start = greedy_assignment(instance);
    const SearchResult r = local_search_best(instance, start, context);
    EXPECT_EQ(r.stop_reason, StopReason::IterationLimit);
    EXPECT_EQ(r.assignment, start);
}

}  // namespace
