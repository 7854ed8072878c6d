// --view auto (docs/vap.md, "The view search"; offline_tool/src/vap/view_search.h) on meshes whose
// drawings the test makes itself: the silhouette's polygon, projected here and filled by an even-odd scan
// independent of the scorer's rasteriser.
#include "vap/thread_pool.h"
#include "vap/view_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace {

using namespace seamless::vap;

struct TestMesh {
    std::vector<double> positions;
    std::vector<uint32_t> triangles;
};

// A closed prism: the polygon (x, y), counter-clockwise, extruded over z in [-depth / 2, depth / 2]; the caps
// fanned from vertex 0 (the polygons here are star-shaped from it).
TestMesh prism(const std::vector<std::array<double, 2>>& polygon, double depth) {
    TestMesh mesh;
    const uint32_t n = static_cast<uint32_t>(polygon.size());
    for (double z : {-depth / 2, depth / 2})
        for (const auto& p : polygon) mesh.positions.insert(mesh.positions.end(), {p[0], p[1], z});
    for (uint32_t k = 0; k < n; ++k) {
        const uint32_t a = k, b = (k + 1) % n;
        mesh.triangles.insert(mesh.triangles.end(), {a, b, n + b, a, n + b, n + a});
    }
    for (uint32_t k = 1; k + 1 < n; ++k) {
        mesh.triangles.insert(mesh.triangles.end(), {0, k + 1, k});
        mesh.triangles.insert(mesh.triangles.end(), {n, n + k, n + k + 1});
    }
    return mesh;
}

TestMesh box(double sx, double sy, double sz) {
    return prism({{-sx / 2, -sy / 2}, {sx / 2, -sy / 2}, {sx / 2, sy / 2}, {-sx / 2, sy / 2}}, sz);
}

// An L: a tall bar with a foot to the right; asymmetric under every turn and mirror.
const std::vector<std::array<double, 2>> kL = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 4}, {0, 4}};

// The image of `outlines` (screen coordinates, y up), fitted together into a size x size image with a
// margin: 1 inside any of them.
CoverageTarget draw(const std::vector<std::vector<std::array<double, 2>>>& outlines, int size) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& outline : outlines)
        for (const auto& p : outline) x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
    const double scale = 0.8 * size / std::max(x1 - x0, y1 - y0);
    CoverageTarget t;
    t.width = t.height = size;
    t.foreground.assign(static_cast<size_t>(size) * size, 0);
    for (int row = 0; row < size; ++row)
        for (int col = 0; col < size; ++col) {
            const double x = (col + 0.5 - size / 2.0) / scale + (x0 + x1) / 2, y = (size / 2.0 - row - 0.5) / scale + (y0 + y1) / 2;
            bool inside_any = false;
            for (const auto& outline : outlines) {
                bool inside = false;
                for (size_t a = 0, b = outline.size() - 1; a < outline.size(); b = a++) {
                    const auto& p = outline[a];
                    const auto& q = outline[b];
                    if ((p[1] > y) != (q[1] > y) && x < (q[0] - p[0]) * (y - p[1]) / (q[1] - p[1]) + p[0]) inside = !inside;
                }
                inside_any = inside_any || inside;
            }
            t.foreground[static_cast<size_t>(row) * size + col] = inside_any;
        }
    return t;
}

CoverageTarget draw(const std::vector<std::array<double, 2>>& outline, int size) {
    return draw(std::vector<std::vector<std::array<double, 2>>>{outline}, size);
}

// The convex hull of the mesh's vertices seen along `view` (its silhouette when the mesh is convex).
std::vector<std::array<double, 2>> hull_seen(const TestMesh& mesh, const ViewRotation& view) {
    std::vector<std::array<double, 2>> p;
    for (size_t i = 0; i < mesh.positions.size(); i += 3) {
        const Vec3 v = view.to_view({mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]});
        p.push_back({v.x, v.y});
    }
    std::sort(p.begin(), p.end());
    std::vector<std::array<double, 2>> h(2 * p.size());
    size_t k = 0;
    const auto cross = [](const auto& o, const auto& a, const auto& b) { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); };
    for (size_t i = 0; i < p.size(); h[k++] = p[i++])
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    for (size_t i = p.size() - 1, t = k + 1; i > 0; h[k++] = p[--i])
        while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h.resize(k - 1);
    return h;
}

std::vector<std::array<double, 2>> turned(const std::vector<std::array<double, 2>>& outline, double degrees) {
    const double a = degrees * M_PI / 180;
    std::vector<std::array<double, 2>> out;
    for (const auto& p : outline) out.push_back({std::cos(a) * p[0] - std::sin(a) * p[1], std::sin(a) * p[0] + std::cos(a) * p[1]});
    return out;
}

// The angle of the rotation between two views, radians.
double angle_between(const ViewRotation& a, const ViewRotation& b) {
    double trace = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) trace += a.m[i][j] * b.m[i][j];
    return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0));
}

double best_axis_aligned(const SilhouetteScorer& scorer) {
    double best = 0;
    for (const ViewRotation& v : axis_aligned_views(MeshUp::Y)) best = std::max(best, scorer.score(v, kViewFinalSize));
    return best;
}

TEST(SilhouetteScorer, TheViewAMeshWasDrawnAlongScoresNearOne) {
    const TestMesh mesh = box(1, 2, 3);
    const ViewRotation truth = view_from_angles(MeshUp::Y, 40, 20, 35);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(hull_seen(mesh, truth), 300));
    EXPECT_GT(scorer.score(truth, kViewFinalSize), 0.97);
    // Position and size do not count: the same silhouette drawn smaller in a larger image scores the same.
    EXPECT_LT(scorer.score(*named_view(MeshUp::Y, "front"), kViewFinalSize), 0.85);
    EXPECT_LT(scorer.score(view_from_angles(MeshUp::Y, 40, 20, 80), kViewFinalSize), 0.85);  // orientation counts
    // An empty foreground scores 0 everywhere, as does a mesh without triangles.
    CoverageTarget empty;
    empty.width = empty.height = 10;
    empty.foreground.assign(100, 0);
    EXPECT_EQ(SilhouetteScorer(mesh.positions, mesh.triangles, empty).score(truth, kViewFinalSize), 0);
    EXPECT_EQ(SilhouetteScorer(mesh.positions, {}, draw(hull_seen(mesh, truth), 64)).score(truth, kViewFinalSize), 0);
}

TEST(SilhouetteScorer, RollsOfOneRasterisationEqualSeparateScores) {
    const TestMesh mesh = prism(kL, 0.5);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(turned(kL, 30), 200));
    const ViewRotation front = *named_view(MeshUp::Y, "front");
    const std::vector<double> rolls = scorer.score_rolls(front, kViewRefineSize, 0, 15, 24);
    ASSERT_EQ(rolls.size(), 24u);
    EXPECT_EQ(std::max_element(rolls.begin(), rolls.end()) - rolls.begin(), 2);  // 30 degrees
    EXPECT_GT(rolls[2], 0.93);  // the 80-cell grid blurs the thin bars' edges
    EXPECT_GT(scorer.score(view_from_angles(MeshUp::Y, 0, 0, 30), kViewFinalSize), 0.96);
    for (int k : {0, 5, 13})
        EXPECT_NEAR(rolls[k], scorer.score(view_from_angles(MeshUp::Y, 0, 0, 15 * k), kViewRefineSize), 0.03) << k;
}

// The first stages' score integrates each row of the silhouette across the foreground turned ahead of time:
// close to the exact score at every roll (closer on the finer grid), the best roll's score too.
TEST(SilhouetteScorer, TheFirstStagesScoreIsCloseToTheExactOne) {
    const TestMesh l = prism(kL, 0.5), brick = box(1, 2, 3);
    const struct {
        const TestMesh* mesh;
        CoverageTarget image;
    } cases[] = {{&l, draw(turned(kL, 30), 200)}, {&brick, draw(hull_seen(brick, view_from_angles(MeshUp::Y, 40, 20, 35)), 300)}};
    for (const auto& [size, most, mean] : {std::array<double, 3>{kViewRoughSize, 0.1, 0.015}, {kViewCoarseSize, 0.03, 0.005}}) {
        double largest = 0, sum = 0;
        int count = 0;
        for (const auto& c : cases) {
            const SilhouetteScorer scorer(c.mesh->positions, c.mesh->triangles, c.image);
            for (int k = 0; k < 12; ++k) {
                const ViewRotation view = view_from_angles(MeshUp::Y, -170 + 31.0 * k, -75 + 13.0 * k, 0);
                const std::vector<double> turns = scorer.score_turns(view, static_cast<int>(size), kViewRolls);
                const std::vector<double> exact = scorer.score_rolls(view, static_cast<int>(size), 0, 360.0 / kViewRolls, kViewRolls);
                ASSERT_EQ(turns.size(), exact.size());
                for (size_t r = 0; r < turns.size(); ++r) largest = std::max(largest, std::fabs(turns[r] - exact[r])), sum += std::fabs(turns[r] - exact[r]), ++count;
                EXPECT_NEAR(*std::max_element(turns.begin(), turns.end()), *std::max_element(exact.begin(), exact.end()), most) << size << " " << k;
            }
        }
        EXPECT_LT(largest, most) << size;
        EXPECT_LT(sum / count, mean) << size;
        EXPECT_GT(largest, 0) << size;  // an approximation, not the same sum
    }
}

// The view from the other side draws the mirror image of a view's silhouette: one rasterisation scores both.
TEST(SilhouetteScorer, BothSidesOfADirectionScoreAsEachAlone) {
    const TestMesh l = prism(kL, 0.5);
    const SilhouetteScorer scorer(l.positions, l.triangles, draw(turned(kL, 30), 200));
    for (int k = 0; k < 10; ++k) {
        const ViewRotation view = view_from_angles(MeshUp::Y, -150 + 33.0 * k, -60 + 12.0 * k, 0);
        const auto both = scorer.score_turns_both(view, kViewCoarseSize, kViewRolls, 3);
        ASSERT_EQ(both[0].size(), static_cast<size_t>(kViewRolls));
        ASSERT_EQ(both[1].size(), 3u);
        EXPECT_EQ(both[0], scorer.score_turns(view, kViewCoarseSize, kViewRolls));
        const std::vector<double> other = scorer.score_turns(other_side(view), kViewCoarseSize, 3);
        for (size_t r = 0; r < 3; ++r) EXPECT_NEAR(both[1][r], other[r], 1e-6) << k << " " << r;
    }
    // The L seen from the front at roll 30 and from behind (its mirror image) tell apart.
    const auto front = scorer.score_turns_both(*named_view(MeshUp::Y, "front"), kViewCoarseSize, 3, 3);
    EXPECT_GT(front[0][2], 0.85);
    EXPECT_LT(front[1][2], 0.7);
}

// A closed part is drawn by its triangles of one facing alone (view_search.cpp, closed_part_triangles): the
// same scores as drawing every triangle, which the scorer does for a part that is open.
TEST(SilhouetteScorer, AClosedPartScoresAsEveryTriangleDrawn) {
    const TestMesh closed = prism(kL, 0.7);
    // The same surface with one triangle on vertices of its own (copies): every edge of that triangle is then
    // unpaired, so the part counts as open and each of its triangles is drawn.
    TestMesh open = closed;
    for (int corner = 0; corner < 3; ++corner) {
        const uint32_t v = open.triangles[static_cast<size_t>(corner)];
        open.triangles[static_cast<size_t>(corner)] = static_cast<uint32_t>(open.positions.size() / 3);
        open.positions.insert(open.positions.end(), closed.positions.begin() + 3 * v, closed.positions.begin() + 3 * v + 3);
    }
    const CoverageTarget image = draw(turned(kL, 20), 120);
    const SilhouetteScorer a(closed.positions, closed.triangles, image), b(open.positions, open.triangles, image);
    for (int k = 0; k < 40; ++k) {
        const ViewRotation view = view_from_angles(MeshUp::Y, -180 + 37.3 * k, -80 + 4.1 * k, 11.0 * k);
        for (int size : {kViewRoughSize, kViewRefineSize, kViewFinalSize}) EXPECT_EQ(a.score(view, size), b.score(view, size)) << k;
    }
}

// An open part seen through its opening: its far side faces away, and is drawn all the same.
TEST(SilhouetteScorer, AnOpenPartIsSeenThroughItsOpening) {
    TestMesh cup = box(2, 2, 2);  // prism's order: 8 side triangles, then the caps at -z and +z by turns
    const size_t sides = 3 * 8;
    std::vector<uint32_t> kept(cup.triangles.begin(), cup.triangles.begin() + sides);
    for (size_t t = sides; t < cup.triangles.size(); t += 6) kept.insert(kept.end(), cup.triangles.begin() + t, cup.triangles.begin() + t + 3);
    cup.triangles = kept;  // the +z cap gone: open towards the front
    const ViewRotation front = *named_view(MeshUp::Y, "front");
    const SilhouetteScorer scorer(cup.positions, cup.triangles, draw(hull_seen(cup, front), 100));
    EXPECT_GT(scorer.score(front, kViewFinalSize), 0.97);
    EXPECT_GT(scorer.score(*named_view(MeshUp::Y, "back"), kViewFinalSize), 0.97);
}

// The final grid is as fine as the foreground's detail needs: an outline keeps kViewFinalSize, a drawing of
// dots a few pixels wide (a map's buildings) gets a finer one, never finer than the image.
TEST(SilhouetteScorer, TheFinalGridResolvesTheForegroundsDetail) {
    const TestMesh mesh = box(1, 2, 3);
    EXPECT_EQ(SilhouetteScorer(mesh.positions, mesh.triangles, draw(hull_seen(mesh, *named_view(MeshUp::Y, "front")), 480)).final_size(),
              kViewFinalSize);
    const auto dots = [](int size) {
        CoverageTarget t;
        t.width = t.height = size;
        t.foreground.assign(static_cast<size_t>(size) * size, 0);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) t.foreground[static_cast<size_t>(y) * size + x] = (x % 7 < 3) && (y % 7 < 3);
        return t;
    };
    const int fine = SilhouetteScorer(mesh.positions, mesh.triangles, dots(480)).final_size();
    EXPECT_GT(fine, kViewFinalSize);
    EXPECT_LE(fine, 480);
    EXPECT_EQ(SilhouetteScorer(mesh.positions, mesh.triangles, dots(120)).final_size(), kViewFinalSize);  // no finer than the image
}

TEST(SilhouetteScorer, ThinTrianglesAndWideOnesDrawTheSameSilhouette) {
    // The rasteriser fills a wide triangle's rows as spans and tests a narrow one's cells one by one: the same
    // L cut into wide triangles (the prism) and into slivers a fraction of a cell wide scores the same.
    const TestMesh wide = prism(kL, 0.5);
    TestMesh slivers;
    const auto add = [&](std::array<double, 2> a, std::array<double, 2> b, std::array<double, 2> c) {
        const uint32_t base = static_cast<uint32_t>(slivers.positions.size() / 3);
        for (const auto& p : {a, b, c}) slivers.positions.insert(slivers.positions.end(), {p[0], p[1], 0.0});
        slivers.triangles.insert(slivers.triangles.end(), {base, base + 1, base + 2});
    };
    // The L's two rectangles, [0, 3] x [0, 1] and [0, 1] x [1, 4], each cut into 200 vertical strips.
    for (const auto& [x0, x1, y0, y1] : {std::array<double, 4>{0, 3, 0, 1}, {0, 1, 1, 4}})
        for (int k = 0; k < 200; ++k) {
            const double a = x0 + (x1 - x0) * k / 200, b = x0 + (x1 - x0) * (k + 1) / 200;
            add({a, y0}, {b, y0}, {b, y1});
            add({a, y0}, {b, y1}, {a, y1});
        }
    const CoverageTarget image = draw(turned(kL, 20), 200);
    const SilhouetteScorer wide_scorer(wide.positions, wide.triangles, image), sliver_scorer(slivers.positions, slivers.triangles, image);
    for (const ViewRotation& view : {*named_view(MeshUp::Y, "front"), view_from_angles(MeshUp::Y, 0, 0, 20), view_from_angles(MeshUp::Y, 0, 0, -35)})
        for (int size : {kViewRoughSize, kViewCoarseSize, kViewFinalSize})
            EXPECT_NEAR(wide_scorer.score(view, size), sliver_scorer.score(view, size), 0.02) << size;
    EXPECT_GT(wide_scorer.score(view_from_angles(MeshUp::Y, 0, 0, 20), kViewFinalSize), 0.95);
}

TEST(ViewSearch, TheRoughPassKeepsTheDirectionsThatWin) {
    // Passing every direction of the rough pass on to the coarse stage chooses what the default's pruned
    // pass chooses, and scores more silhouettes doing so.
    const TestMesh mesh = box(1, 2, 3);
    const TestMesh l = prism(kL, 0.5);
    const struct {
        const TestMesh* mesh;
        CoverageTarget image;
    } cases[] = {{&mesh, draw(hull_seen(mesh, view_from_angles(MeshUp::Y, 40, 20, 35)), 300)},
                 {&mesh, draw(hull_seen(mesh, view_from_angles(MeshUp::Y, -60, 25, -8)), 300)},
                 {&l, draw(turned(kL, 35), 300)}};
    for (const auto& c : cases) {
        const SilhouetteScorer scorer(c.mesh->positions, c.mesh->triangles, c.image);
        const ViewSearchResult pruned = search_views(scorer, {});
        ViewSearchOptions all;
        all.kept_directions = all.kept_upright_directions = all.directions + 6;
        const ViewSearchResult whole = search_views(scorer, all);
        ASSERT_FALSE(pruned.preferred.empty());
        ASSERT_FALSE(whole.preferred.empty());
        EXPECT_GE(pruned.preferred.front().score, whole.preferred.front().score - 0.002);
        EXPECT_EQ(pruned.preferred.front().upright, whole.preferred.front().upright);
        EXPECT_LT(angle_between(pruned.preferred.front().view, whole.preferred.front().view), 3 * M_PI / 180);
        EXPECT_LT(pruned.views_scored, whole.views_scored);
    }
}

TEST(ViewSearch, TheRoughPassKeepsEveryDirectionNearTheBest) {
    // Asked to keep no direction by count, the rough pass still passes on the six axis directions and every
    // direction within kViewRoughMargin of its best: the oblique view is found, from fewer directions.
    const TestMesh mesh = box(1, 2, 3);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(hull_seen(mesh, view_from_angles(MeshUp::Y, 40, 20, 35)), 300));
    ViewSearchOptions none;
    none.kept_directions = none.kept_upright_directions = 0;
    const ViewSearchResult found = search_views(scorer, none);
    EXPECT_GT(found.kept_directions, 6);
    EXPECT_LT(found.kept_directions, none.directions / 2);
    ASSERT_FALSE(found.preferred.empty());
    EXPECT_GT(found.preferred.front().score, 0.96);
    EXPECT_FALSE(found.preferred.front().axis_aligned);
    // By default at least the counts are kept.
    const ViewSearchResult default_found = search_views(scorer, {});
    EXPECT_GE(default_found.kept_directions, ViewSearchOptions().kept_directions + 6);
}

TEST(ViewSearch, FindsAnObliqueView) {
    const TestMesh mesh = box(1, 2, 3);
    const ViewRotation truth = view_from_angles(MeshUp::Y, 40, 20, 35);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(hull_seen(mesh, truth), 300));
    const ViewSearchResult found = search_views(scorer, {});
    ASSERT_FALSE(found.preferred.empty());
    const ViewCandidate& chosen = found.preferred.front();
    EXPECT_GT(chosen.score, 0.96);
    EXPECT_FALSE(chosen.axis_aligned);
    EXPECT_GE(chosen.score, best_axis_aligned(scorer));
    EXPECT_GT(found.views_scored, 600 * 24);
    // Ranked best first, the 24 axis-aligned views among them.
    for (size_t k = 1; k < found.ranked.size(); ++k) EXPECT_GE(found.ranked[k - 1].score, found.ranked[k].score);
    EXPECT_GE(std::count_if(found.ranked.begin(), found.ranked.end(), [](const ViewCandidate& c) { return c.axis_aligned; }), 24);
}

TEST(ViewSearch, ASlightlyTurnedDrawingEndsUpright) {
    // The box drawn 10 degrees off upright: an upright view within kViewPreferMargin of it is preferred.
    const TestMesh mesh = box(1, 2, 3);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(hull_seen(mesh, view_from_angles(MeshUp::Y, 40, 20, 10)), 300));
    const ViewSearchResult found = search_views(scorer, {});
    ASSERT_FALSE(found.preferred.empty());
    EXPECT_TRUE(found.preferred.front().upright);
    EXPECT_GE(found.preferred.front().score, found.ranked.front().score - kViewPreferMargin);
    EXPECT_LT(found.preferred.front().score, found.ranked.front().score);  // the turned view itself scores higher
}

TEST(ViewSearch, FindsTheTurnOfADiagonalDrawing) {
    const TestMesh mesh = prism(kL, 0.5);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(turned(kL, 35), 300));
    const ViewSearchResult found = search_views(scorer, {});
    ASSERT_FALSE(found.preferred.empty());
    const ViewAngles a = view_angles(MeshUp::Y, found.preferred.front().view);
    EXPECT_GT(found.preferred.front().score, 0.95);
    EXPECT_NEAR(a.roll, 35, 3);
    EXPECT_NEAR(a.azimuth, 0, 8);
    EXPECT_NEAR(a.elevation, 0, 8);
}

TEST(ViewSearch, PrefersTheUprightFrontToViewsThatScoreALittleHigher) {
    // The L drawn exactly from the front: views a degree or two off it score within noise of it; the
    // front is chosen exactly.
    const TestMesh mesh = prism(kL, 0.5);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(kL, 300));
    const ViewSearchResult found = search_views(scorer, {});
    ASSERT_FALSE(found.preferred.empty());
    EXPECT_EQ(found.preferred.front().view, *named_view(MeshUp::Y, "front"));
    EXPECT_TRUE(found.preferred.front().upright && found.preferred.front().axis_aligned);
    // A bar standing upright, drawn upright: also the front (or back) and not the bar on its side.
    const TestMesh bar = box(1, 3, 1);
    const SilhouetteScorer bar_scorer(bar.positions, bar.triangles, draw(hull_seen(bar, ViewRotation()), 200));
    const ViewSearchResult bar_found = search_views(bar_scorer, {});
    ASSERT_FALSE(bar_found.preferred.empty());
    EXPECT_TRUE(bar_found.preferred.front().upright);
    EXPECT_TRUE(bar_found.preferred.front().axis_aligned);
}

TEST(ViewSearch, AZUpMeshIsUprightInItsOwnConvention) {
    // The same standing bar, but Z-up (its long side along z): with --mesh-up z its front is upright.
    const TestMesh bar = box(1, 1, 3);
    const ViewRotation front = *named_view(MeshUp::Z, "front");
    const SilhouetteScorer scorer(bar.positions, bar.triangles, draw(hull_seen(bar, front), 200));
    ViewSearchOptions options;
    options.mesh_up = MeshUp::Z;
    const ViewSearchResult found = search_views(scorer, options);
    ASSERT_FALSE(found.preferred.empty());
    EXPECT_TRUE(found.preferred.front().upright);
    EXPECT_TRUE(upright(MeshUp::Z, found.preferred.front().view));
    EXPECT_GT(found.preferred.front().score, 0.95);
}

// A lathe cup: a frustum, narrow foot, wide top, its axis y.
TestMesh lathe_cup() {
    TestMesh cup;
    const int around = 24;
    for (const auto& [y, r] : {std::array<double, 2>{0, 0.5}, {2, 1.2}})
        for (int k = 0; k < around; ++k)
            cup.positions.insert(cup.positions.end(), {r * std::cos(2 * M_PI * k / around), y, r * std::sin(2 * M_PI * k / around)});
    const uint32_t foot = static_cast<uint32_t>(cup.positions.size() / 3);
    cup.positions.insert(cup.positions.end(), {0, 0, 0, 0, 2, 0});
    for (uint32_t k = 0; k < around; ++k) {
        const uint32_t n = (k + 1) % around;
        cup.triangles.insert(cup.triangles.end(), {k, around + n, n, k, around + k, around + n, foot, k, n, foot + 1, around + n, around + k});
    }
    return cup;
}

// The two meshes as one.
TestMesh joined(const TestMesh& a, const TestMesh& b) {
    TestMesh both = a;
    const uint32_t first = static_cast<uint32_t>(a.positions.size() / 3);
    both.positions.insert(both.positions.end(), b.positions.begin(), b.positions.end());
    for (uint32_t v : b.triangles) both.triangles.push_back(first + v);
    return both;
}

// `mesh` moved by (dx, dy, dz).
TestMesh moved(TestMesh mesh, double dx, double dy, double dz) {
    for (size_t i = 0; i < mesh.positions.size(); i += 3) mesh.positions[i] += dx, mesh.positions[i + 1] += dy, mesh.positions[i + 2] += dz;
    return mesh;
}

// The lathe looks alike from below and from the other side above: the two silhouettes are mirror images,
// the same for a symmetric object. The view from above is taken, however the drawing was made.
TEST(ViewSearch, AMirrorSymmetricObjectIsSeenFromAbove) {
    const TestMesh cup = lathe_cup();
    for (const double elevation : {-30.0, 30.0}) {
        const ViewRotation drawn = view_from_angles(MeshUp::Y, 20, elevation, 0);
        const SilhouetteScorer scorer(cup.positions, cup.triangles, draw(hull_seen(cup, drawn), 200));
        const ViewSearchResult found = search_views(scorer, {});
        ASSERT_FALSE(found.preferred.empty());
        EXPECT_GT(view_angles(MeshUp::Y, found.preferred.front().view).elevation, kViewBelowElevation) << elevation;
        EXPECT_TRUE(found.preferred.front().upright) << elevation;
    }
}

// With a handle the cup is no longer mirror-symmetric: drawn from 30 degrees below, its view from the other
// side puts the handle on the wrong side and scores clearly lower. The view from 30 degrees above with the
// handle where it is drawn outlines the same (a lathe's rims project alike from above and below) and is
// taken instead.
TEST(ViewSearch, AnAsymmetricObjectIsSeenFromAboveOnItsDrawnSide) {
    const TestMesh body = lathe_cup(), handle = moved(box(1.2, 0.5, 0.3), 1.4, 1.1, 0);  // the handle out to +x
    const TestMesh cup = joined(body, handle);
    const ViewRotation drawn = view_from_angles(MeshUp::Y, 0, -30, 0);  // the handle to the right
    const SilhouetteScorer scorer(cup.positions, cup.triangles, draw({hull_seen(body, drawn), hull_seen(handle, drawn)}, 200));
    const double drawn_score = scorer.score(drawn, scorer.final_size());
    EXPECT_LT(scorer.score(other_side(drawn), scorer.final_size()), drawn_score - kViewAxisMargin);
    const ViewSearchResult found = search_views(scorer, {});
    ASSERT_FALSE(found.preferred.empty());
    for (const ViewCandidate& c : found.preferred) {
        EXPECT_GT(view_angles(MeshUp::Y, c.view).elevation, kViewBelowElevation);
        EXPECT_TRUE(c.upright);
        EXPECT_GT(c.view.m[0][0], 0.9);  // the screen's right along +x: the handle to the right
        EXPECT_GT(c.score, drawn_score - kViewAxisMargin);
    }
}

// An axis-aligned view is preferred to a better upright one only within kViewAxisMargin of it: a slab drawn
// turned 12 degrees about its up axis ends on the turned view, not on its front (about 0.03 lower).
TEST(ViewSearch, AnAxisAlignedViewYieldsToAnUprightOneThatScoresClearlyHigher) {
    const TestMesh mesh = box(1.5, 2, 0.5);
    const ViewRotation drawn = view_from_angles(MeshUp::Y, 12, 0, 0);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(hull_seen(mesh, drawn), 200));
    const ViewSearchResult found = search_views(scorer, {});
    ASSERT_FALSE(found.preferred.empty());
    const ViewCandidate& chosen = found.preferred.front();
    EXPECT_TRUE(chosen.upright);
    EXPECT_FALSE(chosen.axis_aligned);
    double best_axis_upright = 0;
    for (const ViewCandidate& c : found.ranked)
        if (c.axis_aligned && c.upright) best_axis_upright = std::max(best_axis_upright, c.score);
    EXPECT_GT(best_axis_upright, chosen.score - kViewPreferMargin);  // within the old margin: the front would have won
    EXPECT_LT(best_axis_upright, chosen.score - kViewAxisMargin);
}

TEST(ViewSearch, TheChosenUprightViewIsALocalBestOnTheFinalGrid) {
    // A drawing a few degrees off upright: the upright view preferred to it is polished where it is ranked,
    // so no quarter-degree step of its azimuth or elevation scores higher on the final grid, and the ranking
    // carries the polished view.
    const TestMesh mesh = box(1, 2, 3);
    for (const ViewRotation& truth : {view_from_angles(MeshUp::Y, 40, 20, 10), view_from_angles(MeshUp::Y, -60, 25, -8)}) {
        const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(hull_seen(mesh, truth), 300));
        const ViewSearchResult found = search_views(scorer, {});
        ASSERT_FALSE(found.preferred.empty());
        const ViewCandidate& chosen = found.preferred.front();
        ASSERT_TRUE(chosen.upright && !chosen.axis_aligned);
        EXPECT_DOUBLE_EQ(chosen.score, scorer.score(chosen.view, scorer.final_size()));
        EXPECT_TRUE(std::any_of(found.ranked.begin(), found.ranked.end(), [&](const ViewCandidate& c) { return c.view == chosen.view; }));
        const ViewAngles a = view_angles(MeshUp::Y, chosen.view);
        for (const auto& [da, de] : {std::array<double, 2>{0.25, 0}, {-0.25, 0}, {0, 0.25}, {0, -0.25}}) {
            const ViewRotation step = view_from_angles(MeshUp::Y, a.azimuth + da, a.elevation + de, 0);
            EXPECT_LE(scorer.score(step, scorer.final_size()), chosen.score + 1e-12) << da << " " << de;
        }
    }
}

// Every upright view polished on the final grid is a local best there, a pose the search reaches twice (a
// ranked view and a mirror image, apart by rounding) too, polished once: on the cup and the knobbed brick
// drawn from below and the mug drawn from the side, each of which reaches one (checked in a build that
// printed it), no quarter-degree step of a polished view scores higher, and its score is its exact one.
TEST(ViewSearch, EveryPolishedViewIsALocalBestOnTheFinalGrid) {
    const TestMesh cup = lathe_cup(), brick = box(1, 2, 3);
    const TestMesh mug = joined(cup, moved(box(1.2, 0.5, 0.3), 1.4, 1.1, 0));
    const TestMesh knobbed = joined(brick, moved(box(0.4, 0.6, 0.8), 0.6, 1.0, 1.0));
    const std::pair<const TestMesh*, ViewRotation> cases[] = {{&cup, view_from_angles(MeshUp::Y, -150, -20, 0)},
                                                              {&knobbed, view_from_angles(MeshUp::Y, -90, -20, 0)},
                                                              {&mug, view_from_angles(MeshUp::Y, 90, 10, 0)}};
    for (const auto& [mesh, drawn] : cases) {
        const SilhouetteScorer scorer(mesh->positions, mesh->triangles, draw(hull_seen(*mesh, drawn), 200));
        const ViewSearchResult found = search_views(scorer, {});
        int polished = 0;
        for (const ViewCandidate& c : found.preferred) {
            if (!c.upright || c.axis_aligned) continue;
            ++polished;
            EXPECT_DOUBLE_EQ(c.score, scorer.score(c.view, scorer.final_size()));
            const ViewAngles a = view_angles(MeshUp::Y, c.view);
            for (const auto& [da, de] : {std::array<double, 2>{0.25, 0}, {-0.25, 0}, {0, 0.25}, {0, -0.25}}) {
                const ViewRotation step = view_from_angles(MeshUp::Y, a.azimuth + da, a.elevation + de, 0);
                EXPECT_LE(scorer.score(step, scorer.final_size()), c.score + 1e-12) << a.azimuth << " " << a.elevation << " " << da << " " << de;
            }
        }
        EXPECT_GE(polished, 3);
    }
}

// Two seeds refined or polished to one pose, or a view from below whose mirror image from above is a refined
// view, reach a view twice: on 32 drawings of four meshes the ranking and the preferred views (the near
// ties the flat state decides between) hold each view once, and every preferred view is in the ranking as
// it is. (Views less than half a degree apart are one; exactly half a degree apart may both stay.)
TEST(ViewSearch, EachViewIsRankedOnce) {
    const TestMesh cup = lathe_cup(), l = prism(kL, 0.5), brick = box(1, 2, 3);
    const TestMesh mug = joined(cup, moved(box(1.2, 0.5, 0.3), 1.4, 1.1, 0));
    struct Case {
        const TestMesh* mesh;
        ViewRotation drawn;
    };
    std::vector<Case> cases;
    for (const TestMesh* mesh : {&cup, &mug, &brick, &l})
        for (int k = 0; k < 8; ++k) cases.push_back({mesh, view_from_angles(MeshUp::Y, -150 + 41 * k, -40 + 13 * k, k % 2 ? 0 : 10 * k - 30)});
    for (const auto& c : cases) {
        const SilhouetteScorer scorer(c.mesh->positions, c.mesh->triangles, draw(hull_seen(*c.mesh, c.drawn), 200));
        const ViewSearchResult found = search_views(scorer, {});
        ASSERT_FALSE(found.preferred.empty());
        for (const std::vector<ViewCandidate>* views : {&found.ranked, &found.preferred})
            for (size_t a = 0; a < views->size(); ++a)
                for (size_t b = a + 1; b < views->size(); ++b)
                    EXPECT_GT(angle_between((*views)[a].view, (*views)[b].view), 0.4 * M_PI / 180) << a << " " << b;
        for (const ViewCandidate& p : found.preferred)
            EXPECT_TRUE(std::any_of(found.ranked.begin(), found.ranked.end(), [&](const ViewCandidate& r) { return r.view == p.view; }));
    }
}

// One thread or two: the same views, scores and counts, on drawings that take each way the stages split
// their work: a view or a direction a thread, a mirror image's rolls shared (drawn from below, turned), a
// lone polished view's moves shared (the knobbed brick drawn upright), and three polished views, two a
// thread and the one left over shared (the knobbed brick drawn from below).
TEST(ViewSearch, TheResultDoesNotDependOnThreads) {
    const TestMesh brick = box(1, 2, 3), cup = lathe_cup(), l = prism(kL, 0.5);
    const TestMesh mug = joined(cup, moved(box(1.2, 0.5, 0.3), 1.4, 1.1, 0));
    const TestMesh knobbed = joined(brick, moved(box(0.4, 0.6, 0.8), 0.6, 1.0, 1.0));
    struct Case {
        const TestMesh* mesh;
        ViewRotation drawn;
    };
    const Case cases[] = {{&brick, view_from_angles(MeshUp::Y, -70, 35, -20)}, {&cup, view_from_angles(MeshUp::Y, 20, 30, 0)},
                          {&l, view_from_angles(MeshUp::Y, 40, -35, 25)},      {&mug, view_from_angles(MeshUp::Y, -20, -30, 0)},
                          {&knobbed, view_from_angles(MeshUp::Y, 30, 15, 0)},  {&knobbed, view_from_angles(MeshUp::Y, -90, -20, 0)}};
    ThreadPool pool(2);
    int lone_polished = 0, left_over = 0;
    for (const Case& c : cases) {
        const SilhouetteScorer scorer(c.mesh->positions, c.mesh->triangles, draw(hull_seen(*c.mesh, c.drawn), 200));
        ViewSearchOptions options;
        const ViewSearchResult alone = search_views(scorer, options);
        options.pool = &pool;
        const ViewSearchResult shared = search_views(scorer, options);
        for (const auto& [a, b] : {std::pair{&alone.ranked, &shared.ranked}, std::pair{&alone.preferred, &shared.preferred}}) {
            ASSERT_EQ(a->size(), b->size());
            for (size_t k = 0; k < a->size(); ++k) {
                EXPECT_EQ((*a)[k].view, (*b)[k].view) << k;
                EXPECT_EQ((*a)[k].score, (*b)[k].score) << k;
            }
        }
        EXPECT_EQ(alone.views_scored, shared.views_scored);
        const auto polished = std::count_if(alone.preferred.begin(), alone.preferred.end(),
                                            [](const ViewCandidate& v) { return v.upright && !v.axis_aligned; });
        lone_polished += polished == 1;
        left_over += polished >= 3 && polished % 2 == 1;
    }
    EXPECT_GT(lone_polished, 0);
    EXPECT_GT(left_over, 0);
}

TEST(ViewSearch, StoppedAtOnceStillRanksTheAxisAlignedViews) {
    const TestMesh mesh = box(1, 2, 3);
    const SilhouetteScorer scorer(mesh.positions, mesh.triangles, draw(hull_seen(mesh, ViewRotation()), 100));
    ViewSearchOptions options;
    options.stopped = [] { return true; };
    const ViewSearchResult found = search_views(scorer, options);
    EXPECT_GE(found.ranked.size(), 24u);
    ASSERT_FALSE(found.preferred.empty());
    EXPECT_GT(found.preferred.front().score, 0.95);
    EXPECT_LT(found.views_scored, 600 * 24);
}

}  // namespace
