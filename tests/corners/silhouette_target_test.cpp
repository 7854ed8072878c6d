// The view search's target for line art (foreground.h, silhouette_target; docs/vap.md, "The view search"):
// an outline drawing is compared as the shape it outlines, a filled drawing as itself.
#include "corners/foreground.h"
#include "vap/view.h"
#include "vap/view_search.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace bake = seamless::bake;
namespace vap = seamless::vap;

namespace {

// A size x size target drawn by `paint` on an 8-bit image (255: foreground).
template <typename Paint>
vap::CoverageTarget drawn(int size, Paint paint) {
    cv::Mat image = cv::Mat::zeros(size, size, CV_8U);
    paint(image);
    vap::CoverageTarget t;
    t.width = t.height = size;
    t.foreground.resize(static_cast<size_t>(size) * size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) t.foreground[static_cast<size_t>(y) * size + x] = image.at<uint8_t>(y, x) > 127;
    return t;
}

size_t area(const vap::CoverageTarget& t) { return static_cast<size_t>(std::accumulate(t.foreground.begin(), t.foreground.end(), 0)); }

// A box of sx x sy x sz around the origin, outward-wound.
void box(double sx, double sy, double sz, std::vector<double>* positions, std::vector<uint32_t>* triangles) {
    for (int k = 0; k < 8; ++k)
        positions->insert(positions->end(), {(k & 1 ? 0.5 : -0.5) * sx, (k & 2 ? 0.5 : -0.5) * sy, (k & 4 ? 0.5 : -0.5) * sz});
    *triangles = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
}

}  // namespace

// The outline of a w x h rectangle at (x, y), `stroke` pixels wide, inside it.
void outlined(cv::Mat& m, int x, int y, int w, int h, int stroke) {
    cv::rectangle(m, cv::Rect(x, y, w, h), 255, cv::FILLED);
    cv::rectangle(m, cv::Rect(x + stroke, y + stroke, w - 2 * stroke, h - 2 * stroke), 0, cv::FILLED);
}

TEST(SilhouetteTarget, LineArtIsTheShapeItOutlines) {
    // An 80-pixel square's outline, 3 pixels wide: about a seventh of the square it encloses.
    const vap::CoverageTarget outline = drawn(120, [](cv::Mat& m) { outlined(m, 20, 20, 80, 80, 3); });
    bool line_art = false;
    const vap::CoverageTarget target = bake::silhouette_target(outline, &line_art);
    EXPECT_TRUE(line_art);
    const vap::CoverageTarget square = drawn(120, [](cv::Mat& m) { cv::rectangle(m, cv::Rect(20, 20, 80, 80), 255, cv::FILLED); });
    EXPECT_EQ(target.foreground, square.foreground);
    EXPECT_LT(static_cast<double>(area(outline)), bake::kLineArtShare * static_cast<double>(area(square)));
}

TEST(SilhouetteTarget, AFilledDrawingIsItself) {
    bool line_art = true;
    // A ring whose hole is half its radius (a quarter of the disc) covers three quarters of its filled shape.
    const vap::CoverageTarget ring = drawn(120, [](cv::Mat& m) {
        cv::circle(m, {60, 60}, 50, 255, cv::FILLED);
        cv::circle(m, {60, 60}, 25, 0, cv::FILLED);
    });
    EXPECT_EQ(bake::silhouette_target(ring, &line_art).foreground, ring.foreground);
    EXPECT_FALSE(line_art);
    // An open stroke encloses nothing.
    const vap::CoverageTarget arc = drawn(120, [](cv::Mat& m) { cv::ellipse(m, {60, 60}, {40, 40}, 0, 30, 330, 255, 3); });
    line_art = true;
    EXPECT_EQ(bake::silhouette_target(arc, &line_art).foreground, arc.foreground);
    EXPECT_FALSE(line_art);
}

// A slab drawn from the front as an outline ends on its front, as drawn filled: the strokes alone score
// under a third with every view, and a thin side view overlaps them about as well as the front does.
TEST(SilhouetteTarget, AnOutlinedDrawingEndsWhereItsFilledOneDoes) {
    std::vector<double> positions;
    std::vector<uint32_t> triangles;
    box(1, 3, 0.4, &positions, &triangles);
    const vap::CoverageTarget outline = drawn(160, [](cv::Mat& m) { outlined(m, 55, 5, 50, 150, 3); });
    const vap::SilhouetteScorer strokes(positions, triangles, outline);
    EXPECT_LT(strokes.score(*vap::named_view(vap::MeshUp::Y, "front"), strokes.final_size()), 0.33);
    const vap::SilhouetteScorer scorer(positions, triangles, bake::silhouette_target(outline));
    const vap::ViewSearchResult found = vap::search_views(scorer, {});
    ASSERT_FALSE(found.preferred.empty());
    const vap::ViewCandidate& chosen = found.preferred.front();
    EXPECT_GT(std::fabs(chosen.view.m[2][2]), 0.99);  // towards the viewer along z: the front or the back
    EXPECT_TRUE(chosen.upright);
    EXPECT_GT(chosen.score, 0.9);
}
