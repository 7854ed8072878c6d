// The case generator itself (tests/support/map_case.h): the drawing is what its polygons say (coverage
// sums to their areas, hard edges on half-integers exact), footprints keep their distance, the OBJ seen
// from +Z lies on the drawn footprints, and the same options give the same case.
#include "io/obj_mesh.h"
#include "map_case.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;
namespace drawn = seamless::testing;
using drawn::Point2;

namespace {

double polygon_area(const std::vector<Point2>& ring) {
    double a = 0;
    for (size_t i = 0; i < ring.size(); ++i) {
        const Point2 &p = ring[i], &q = ring[(i + 1) % ring.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return std::abs(a) / 2;
}

double segment_distance(const Point2& p, const Point2& a, const Point2& b) {
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

// Distance between two disjoint polygons' outlines (vertex to edge, both ways).
double outline_distance(const std::vector<Point2>& a, const std::vector<Point2>& b) {
    double best = INFINITY;
    for (int pass = 0; pass < 2; ++pass) {
        const auto& p = pass ? b : a;
        const auto& q = pass ? a : b;
        for (const Point2& v : p)
            for (size_t i = 0; i < q.size(); ++i) best = std::min(best, segment_distance(v, q[i], q[(i + 1) % q.size()]));
    }
    return best;
}

// Coverage of the shape's colour against the background, per pixel, summed.
double drawn_area(const cv::Mat& image, const drawn::Drawing& drawing, size_t shape) {
    const drawn::Colour c = drawing.shapes[shape].colour, bg = drawing.background;
    const int channel = std::abs(c.b - bg.b) >= std::abs(c.g - bg.g) ? (std::abs(c.b - bg.b) >= std::abs(c.r - bg.r) ? 0 : 2)
                                                                     : (std::abs(c.g - bg.g) >= std::abs(c.r - bg.r) ? 1 : 2);
    const double from = channel == 0 ? bg.b : channel == 1 ? bg.g : bg.r, to = channel == 0 ? c.b : channel == 1 ? c.g : c.r;
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const Point2& p : drawing.shapes[shape].rings[0])
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    double sum = 0;
    for (int y = std::max(0, int(y0) - 1); y <= std::min(image.rows - 1, int(y1) + 1); ++y)
        for (int x = std::max(0, int(x0) - 1); x <= std::min(image.cols - 1, int(x1) + 1); ++x)
            sum += (image.at<cv::Vec3b>(y, x)[channel] - from) / (to - from);
    return sum;
}

TEST(MapCase, FootprintsKeepTheirDistanceAndDrawTheirArea) {
    for (const bool aa : {false, true}) {
        drawn::MapOptions options;
        options.buildings = 100;
        options.size = 320;
        options.antialias = aa;
        const drawn::MapCase map = drawn::make_map_case(options);
        ASSERT_EQ(map.footprints.size(), 100u);
        int kinds[3] = {0, 0, 0};
        for (size_t i = 0; i < map.footprints.size(); ++i) {
            ++kinds[int(map.footprints[i].kind)];
            for (const Point2& p : map.footprints[i].outline) {
                EXPECT_GE(p.x, -0.5 + options.min_gap);
                EXPECT_LE(p.x, options.size - 0.5 - options.min_gap);
            }
            for (size_t j = i + 1; j < map.footprints.size(); ++j)
                EXPECT_GE(outline_distance(map.footprints[i].outline, map.footprints[j].outline), options.min_gap - 1e-9);
        }
        EXPECT_GT(kinds[0], 20);
        EXPECT_GT(kinds[1], 10);
        EXPECT_GT(kinds[2], 5);
        const cv::Mat image = drawn::render_drawing(map.drawing, aa);
        for (size_t i = 0; i < map.footprints.size(); ++i) {
            const double area = polygon_area(map.footprints[i].outline), drawn_pixels = drawn_area(image, map.drawing, i);
            if (aa) {
                EXPECT_NEAR(drawn_pixels, area, 0.01 * area + 1.0) << "footprint " << i;  // 8-bit rounding
            } else if (map.footprints[i].angle == 0) {
                EXPECT_NEAR(drawn_pixels, area, 1e-9) << "footprint " << i;  // half-integer edges: exact
            }
        }
    }
}

TEST(MapCase, ObjSeenFromZLiesOnTheFootprints) {
    const fs::path dir = fs::temp_directory_path() / ("seamless_map_case_obj_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    drawn::MapOptions options;
    options.buildings = 25;
    options.size = 200;
    const drawn::MapCase map = drawn::make_map_case(options);
    drawn::write_map_case(map, dir.string());
    const seamless::bake::Mesh mesh = seamless::bake::load_obj_mesh((dir / "map.obj").string());
    size_t corners = 0, base = 0;
    for (const drawn::Footprint& fp : map.footprints) corners += fp.outline.size();
    ASSERT_EQ(mesh.vertex_count(), 2 * corners);
    for (const drawn::Footprint& fp : map.footprints) {
        const size_t n = fp.outline.size();
        for (size_t i = 0; i < 2 * n; ++i) {
            const double px = mesh.positions[3 * (base + i)] * options.px_per_unit + options.size / 2.0;
            const double py = options.size / 2.0 - mesh.positions[3 * (base + i) + 1] * options.px_per_unit;
            double best = INFINITY;
            for (const Point2& p : fp.outline) best = std::min(best, std::hypot(p.x - px, p.y - py));
            EXPECT_LT(best, 1e-4);  // the OBJ loader reads single precision
            EXPECT_NEAR(mesh.positions[3 * (base + i) + 2], i < n ? 0.0 : fp.height, 1e-6);
        }
        base += 2 * n;
    }
    // Caps and sides: (n - 2) triangles per cap, 2 per side quad.
    size_t triangles = 0;
    for (const drawn::Footprint& fp : map.footprints) triangles += 2 * (fp.outline.size() - 2) + 2 * fp.outline.size();
    EXPECT_EQ(mesh.triangle_count(), triangles);
    fs::remove_all(dir);
}

TEST(MapCase, SameOptionsSameCase) {
    drawn::MapOptions options;
    options.buildings = 40;
    options.size = 200;
    options.antialias = true;
    const cv::Mat a = drawn::render_drawing(drawn::make_map_case(options).drawing, true);
    const cv::Mat b = drawn::render_drawing(drawn::make_map_case(options).drawing, true);
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
    options.seed = 2;
    const cv::Mat c = drawn::render_drawing(drawn::make_map_case(options).drawing, true);
    EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0);
    EXPECT_EQ(drawn::map_obj(drawn::make_map_case(options)), drawn::map_obj(drawn::make_map_case(options)));
}

TEST(MapCase, TooManyBuildingsIsRefused) {
    drawn::MapOptions options;
    options.buildings = 10000;
    options.size = 256;
    EXPECT_THROW(drawn::make_map_case(options), std::invalid_argument);
}

}  // namespace
