// The goal function on tiny cases computed by hand from docs/vap.md eqs. 4.1-4.4 and 4.2.
#include "random_instance.h"
#include "vap/objective.h"
#include "vap/thread_pool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace seamless::vap;

namespace {

// Two corners 10 px apart, two vertices 1 unit apart: the corner box's y and the mesh box's y are both
// degenerate (docs/vap.md: mapped to the middle of the other box). Dc = 100, Dv = 1, g(c0) = v0, g(c1) = v1.
Instance two_by_two() { return Instance({0, 0, 10, 0}, {0, 0, 0, 1, 0, 0}, InstanceOptions{}); }

TEST(Objective, TwoVerticesPerfectMatchIsZero) {
    const ObjectiveValue v = evaluate(two_by_two(), {0, 1});
    EXPECT_DOUBLE_EQ(v.f1, 0.0);
    EXPECT_DOUBLE_EQ(v.f2, 0.0);
    EXPECT_DOUBLE_EQ(v.f, 0.0);
}

TEST(Objective, TwoVerticesOnOneCorner) {
    // a01 = 0, b01 = 1: h = 1. Snaps 0 + 1, R = 1 (only c0 used). f = 2*0.5/(2*1)*1 + 0.5/2*1.
    const ObjectiveValue v = evaluate(two_by_two(), {0, 0});
    EXPECT_DOUBLE_EQ(v.f1, 1.0);
    EXPECT_DOUBLE_EQ(v.f2, 1.0);
    EXPECT_DOUBLE_EQ(v.f, 0.75);
}

TEST(Objective, TwoVerticesSwapped) {
    // a01 = b01 = 1: f1 = 0. Snaps 1 + 1, R = 1: f2 = 2, f = 0.5 / 2 * 2.
    const ObjectiveValue v = evaluate(two_by_two(), {1, 0});
    EXPECT_DOUBLE_EQ(v.f1, 0.0);
    EXPECT_DOUBLE_EQ(v.f2, 2.0);
    EXPECT_DOUBLE_EQ(v.f, 0.5);
}

// Corners (0,0), (4,0), (0,3) px (y down); vertices (0,0,0), (4,0,0), (0,3,2). Dc = 25, Dv = 29.
// Corner box (0,0)-(4,3), mesh box (0,0)-(4,3), min z = 0: g(x, y) = (x, 3 - y, 0).
const std::vector<double> kTriangleCorners = {0, 0, 4, 0, 0, 3};
const std::vector<double> kTriangleMesh = {0, 0, 0, 4, 0, 0, 0, 3, 2};

TEST(Objective, ThreeVerticesByHand) {
    const Instance instance(kTriangleCorners, kTriangleMesh, InstanceOptions{});
    EXPECT_DOUBLE_EQ(instance.corner_diameter_sq(), 25.0);
    EXPECT_DOUBLE_EQ(instance.vertex_diameter_sq(), 29.0);
    const ObjectiveValue v = evaluate(instance, {0, 1, 2});
    // h01 = (16/25 - 16/29) / (16/25) = 4/29; h02 = (13/29 - 9/25) / (13/29) = 64/325; h12 = 0.
    EXPECT_NEAR(v.f1, 4.0 / 29 + 64.0 / 325, 1e-15);
    // Snaps: |(0,0,0)-(0,3,0)|^2 = 9, |(4,0,0)-(4,3,0)|^2 = 9, |(0,3,2)-(0,0,0)|^2 = 13; R = 25.
    EXPECT_NEAR(v.f2, 31.0 / 25, 1e-15);
    EXPECT_NEAR(v.f, (4.0 / 29 + 64.0 / 325) / 6 + 0.5 / 3 * 31.0 / 25, 1e-15);
}

TEST(Objective, ThreeVerticesOneCorner) {
    const Instance instance(kTriangleCorners, kTriangleMesh, InstanceOptions{});
    const ObjectiveValue v = evaluate(instance, {2, 2, 2});
    EXPECT_DOUBLE_EQ(v.f1, 3.0);                    // every a_ij = 0 < b_ij: h = 1
    EXPECT_NEAR(v.f2, (0.0 + 16 + 13) / 16, 1e-15);  // R over the used corner c2 = (0,0,0) only: 16
}

TEST(Objective, NoFlipYIsTheThesisLiteralForm) {
    InstanceOptions options;
    options.flip_y = false;  // g(x, y) = (x, y, 0)
    const Instance instance(kTriangleCorners, kTriangleMesh, options);
    const ObjectiveValue v = evaluate(instance, {0, 1, 2});
    EXPECT_NEAR(v.f1, 4.0 / 29 + 64.0 / 325, 1e-15);  // f1 does not depend on g
    EXPECT_NEAR(v.f2, 4.0 / 29, 1e-15);                // snaps 0, 0, 4; R = |g(c1) - v2|^2 = 29
}

TEST(Objective, WeightsAreW1AndOneMinusW1) {
    InstanceOptions options;
    options.w1 = 1.0;
    const Instance only_f1(kTriangleCorners, kTriangleMesh, options);
    EXPECT_NEAR(evaluate(only_f1, {0, 1, 2}).f, (4.0 / 29 + 64.0 / 325) / 3, 1e-15);
    options.w1 = 0.0;
    const Instance only_f2(kTriangleCorners, kTriangleMesh, options);
    EXPECT_NEAR(evaluate(only_f2, {0, 1, 2}).f, 31.0 / 25 / 3, 1e-15);
}

TEST(Objective, FourVerticesSquareIdentityIsZero) {
    // A square seen from +Z, corners in image coordinates (y down) so that g maps each onto its vertex.
    const Instance instance({0, 0, 8, 0, 8, 8, 0, 8}, {0, 1, 0, 1, 1, 0, 1, 0, 0, 0, 0, 0}, InstanceOptions{});
    const ObjectiveValue v = evaluate(instance, {0, 1, 2, 3});
    EXPECT_NEAR(v.f, 0.0, 1e-15);
    // Rotating the matching by one corner keeps all distances except the diagonals' roles: f1 = 0 still,
    // but every vertex travels one edge: f2 = 4 * 1 / R with R = 2 (the diagonal).
    const ObjectiveValue r = evaluate(instance, {1, 2, 3, 0});
    EXPECT_NEAR(r.f1, 0.0, 1e-15);
    EXPECT_NEAR(r.f2, 2.0, 1e-15);
}

TEST(Objective, UpYSeesTheMeshFromPlusY) {
    // The same mesh stored Y-up: (x, y, z)_file = (x, depth, -screen_up).
    std::vector<double> y_up;
    for (size_t i = 0; i < kTriangleMesh.size(); i += 3)
        y_up.insert(y_up.end(), {kTriangleMesh[i], kTriangleMesh[i + 2], -kTriangleMesh[i + 1]});
    InstanceOptions options;
    options.view = legacy_view(UpAxis::Y);
    const Instance rotated(kTriangleCorners, y_up, options);
    const Instance plain(kTriangleCorners, kTriangleMesh, InstanceOptions{});
    for (const Assignment& a : {Assignment{0, 1, 2}, Assignment{2, 0, 1}, Assignment{1, 1, 0}})
        EXPECT_NEAR(evaluate(rotated, a).f, evaluate(plain, a).f, 1e-15);
    // g is mapped back into the file's own coordinates.
    const Vec3 g = rotated.mapped_corner_mesh(0);  // view (0, 3, 0)
    EXPECT_DOUBLE_EQ(g.x, 0.0);
    EXPECT_DOUBLE_EQ(g.y, 0.0);
    EXPECT_DOUBLE_EQ(g.z, -3.0);
}

// vertices_in_image is g backwards: g maps each vertex's image point onto the vertex, with and without the
// y flip, and a degenerate mesh side lands in the middle of the corners' box.
TEST(Objective, VerticesInImageIsGBackwards) {
    const std::vector<double> corners = {10, 20, 110, 20, 60, 220, 30, 90};  // box x 10..110, y 20..220
    const std::vector<double> mesh = {-1, 0, 0, 3, 0, 0, 1, 4, 0.5, 0.5, 2, 1};
    for (const bool flip : {true, false}) {
        InstanceOptions options;
        options.flip_y = flip;
        const Instance instance(corners, mesh, options);
        const std::vector<double> xy = instance.vertices_in_image();
        ASSERT_EQ(xy.size(), 8u);
        // An instance whose corners are those image points: g maps each onto its own vertex.
        const Instance back(xy, mesh, options);
        for (int i = 0; i < 4; ++i) {
            EXPECT_NEAR(back.mapped_corner_view(i).x, mesh[3 * i], 1e-12) << i;
            EXPECT_NEAR(back.mapped_corner_view(i).y, mesh[3 * i + 1], 1e-12) << i;
        }
        EXPECT_DOUBLE_EQ(xy[0], 10.0);                 // the mesh's leftmost vertex: the box's left side
        EXPECT_DOUBLE_EQ(xy[5], flip ? 20.0 : 220.0);  // its topmost (y 4): the top row when y is flipped
    }
    // All vertices at y = 0: their image y is the middle of the corners' box.
    const Instance flat(corners, {0, 0, 0, 1, 0, 0, 2, 0, 1}, InstanceOptions{});
    const std::vector<double> xy = flat.vertices_in_image();
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(xy[2 * i + 1], 120.0);
}

TEST(Objective, DegenerateCornerBoxMapsToTheMiddle) {
    // Corners on a vertical line: x maps to the middle of the mesh's x range.
    const Instance instance({5, 0, 5, 10}, {0, 0, 0, 2, 1, 0}, InstanceOptions{});
    EXPECT_DOUBLE_EQ(instance.mapped_corner_view(0).x, 1.0);
    EXPECT_DOUBLE_EQ(instance.mapped_corner_view(0).y, 1.0);  // y = 0 px is the top: mesh y max
    EXPECT_DOUBLE_EQ(instance.mapped_corner_view(1).y, 0.0);
}

TEST(Objective, DegenerateProblemsAreRefused) {
    EXPECT_THROW(Instance({3, 3, 3, 3}, {0, 0, 0, 1, 0, 0}, InstanceOptions{}), DegenerateInstance);
    EXPECT_THROW(Instance({0, 0, 1, 1}, {1, 1, 1, 1, 1, 1}, InstanceOptions{}), DegenerateInstance);
    try {
        Instance({0, 0, 1, 1}, {1, 1, 1, 1, 1, 1}, InstanceOptions{});
    } catch (const DegenerateInstance& e) {
        EXPECT_EQ(e.part, DegenerateInstance::Part::Mesh);
    }
}

TEST(Objective, OneVertexHasNoPairs) {
    const Instance instance({0, 0, 10, 0}, {1, 2, 3}, InstanceOptions{});
    const ObjectiveValue v = evaluate(instance, {1});
    EXPECT_DOUBLE_EQ(v.f1, 0.0);
    EXPECT_DOUBLE_EQ(instance.pair_weight(), 0.0);
    // One vertex: g maps both corners to the middle of a point box, the vertex itself: f2 = 0 (R = 0).
    EXPECT_DOUBLE_EQ(v.f, 0.0);
}

}  // namespace

// The O(m^2) sum split over threads: bit for bit the single-threaded value, whatever the pool's size.
TEST(Objective, ThreadsGiveTheSameSumBitForBit) {
    const auto p = seamless::testing::random_problem(1500, 40, 12);
    const Instance instance(p.corners, p.positions, InstanceOptions{});
    const Assignment a = seamless::testing::random_assignment(1500, 40, 3);
    const ObjectiveValue alone = evaluate(instance, a);
    EXPECT_GT(alone.f1, 0.0);
    for (int threads : {2, 3, 8}) {
        ThreadPool pool(threads);
        const ObjectiveValue split = evaluate(instance, a, &pool);
        EXPECT_EQ(split.f1, alone.f1) << threads << " threads";
        EXPECT_EQ(split.f, alone.f) << threads << " threads";
        EXPECT_EQ(pair_sum(instance, a, &pool), alone.f1) << threads << " threads";
    }
}

namespace {

// Dv (eq. 4.3's normaliser) is the largest squared distance over every pair, bit for bit, whatever the
// cloud's shape: round ones (every vertex may end a diameter), long ones, flat ones, repeated points.
TEST(Objective, DvIsTheLargestPairwiseDistanceExactly) {
    std::mt19937 random(11);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (int shape = 0; shape < 5; ++shape) {
        std::vector<double> v;
        for (int i = 0; i < 700; ++i) {
            double p[3] = {uniform(random), uniform(random), uniform(random)};
            if (shape == 1) {  // a sphere's surface
                const double g[3] = {normal(random), normal(random), normal(random)};
                const double r = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
                for (int a = 0; a < 3; ++a) p[a] = g[a] / r;
            }
            if (shape == 2) p[0] *= 40;           // long
            if (shape == 3) p[2] = 0;             // flat
            if (shape == 4) p[0] = p[1] = p[2] = std::round(p[0] * 2);  // few points, many times over
            v.insert(v.end(), {p[0], p[1], p[2]});
        }
        double brute = 0;
        for (size_t i = 0; i < v.size() / 3; ++i)
            for (size_t j = i + 1; j < v.size() / 3; ++j) {
                const double dx = v[3 * i] - v[3 * j], dy = v[3 * i + 1] - v[3 * j + 1], dz = v[3 * i + 2] - v[3 * j + 2];
                brute = std::max(brute, dx * dx + dy * dy + dz * dz);
            }
        const Instance instance({0, 0, 1, 1}, v, InstanceOptions{});
        EXPECT_EQ(instance.vertex_diameter_sq(), brute) << "shape " << shape;
    }
}

}  // namespace
