// Corner detection against drawings whose true vertices are known (tests/support/map_case.h): every
// vertex found within 0.5 px, nothing found where there is no vertex, with and without anti-aliasing,
// on polygons at many angles, stars, shapes with holes, rounded rectangles and maps of many footprints
// (issue 7, part 1). Images go through real PNG files and load_image, as the baker reads them.
#include "corners/contour_corners.h"
#include "corners/image_corners.h"
#include "io/input_error.h"
#include "map_case.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
namespace bake = seamless::bake;
namespace drawn = seamless::testing;
using drawn::Point2;

namespace {

class CornerTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        // The pid: other checkouts on the machine may run the same test at the same time.
        dir_ = fs::temp_directory_path() /
               (std::string("seamless_corners_") + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Writes the image as a PNG, loads it as the baker does and detects its corners.
    bake::CornerDetection detect(const cv::Mat& image, bake::CornerOptions options = {}) {
        const std::string file = (dir_ / ("image" + std::to_string(count_++) + ".png")).string();
        EXPECT_TRUE(cv::imwrite(file, image));
        return bake::detect_corners(bake::load_image(file), options);
    }
    bake::CornerDetection detect(const drawn::Drawing& drawing, bool antialias, bake::CornerOptions options = {}) {
        return detect(drawn::render_drawing(drawing, antialias), options);
    }

    fs::path dir_;
    int count_ = 0;
};

std::vector<Point2> points(const std::vector<double>& xy) {
    std::vector<Point2> out;
    for (size_t i = 0; i + 1 < xy.size(); i += 2) out.push_back({xy[i], xy[i + 1]});
    return out;
}

double nearest(const Point2& p, const std::vector<Point2>& set) {
    double best = INFINITY;
    for (const Point2& q : set) best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
    return best;
}

// How found corners compare with a drawing's true vertices. A true vertex counts as found when a corner
// lies within 0.5 px of it (`exact`), or, on a hard-edged drawing, when moving the vertex to its nearest
// corner changes at most kIndistinguishablePixels pixels of the drawing: without anti-aliasing an edge
// close to an axis or to a simple slope (45 degrees, ...) draws the same pixels over a range of positions
// up to a pixel wide, and no detector can tell its vertex closer than the image does (`indistinguishable`).
constexpr int kIndistinguishablePixels = 2;
// Hard-edged or not, every true vertex has a corner within this, and every corner is one's nearest.
constexpr double kNear = 1.5;

struct Match {
    int truths = 0, found = 0;
    int exact = 0;              // true vertices with a corner within 0.5 px
    int indistinguishable = 0;  // further, but drawn the same to within kIndistinguishablePixels pixels
    int near = 0;               // true vertices with a corner within kNear
    int spurious = 0;           // corners that are no true vertex's nearest within kNear
    double worst = 0;           // largest distance from a true vertex to its nearest corner
    int matched() const { return exact + indistinguishable; }
    std::string describe() const {
        return std::to_string(exact) + " of " + std::to_string(truths) + " true vertices within 0.5 px, " +
               std::to_string(indistinguishable) + " more drawn the same, " + std::to_string(near) + " within 1.5 px, " +
               std::to_string(found) + " corners, " +
               std::to_string(spurious) + " spurious, worst " + std::to_string(worst) + " px";
    }
};

// Pixels that change when vertex `index` of ring `ring` of shape `shape` moves to `to`, hard-edged.
int pixels_changed(const drawn::Drawing& drawing, size_t shape, size_t ring, size_t index, Point2 to) {
    drawn::Drawing alone = drawing;
    alone.shapes = {drawing.shapes[shape]};
    drawn::Drawing moved = alone;
    moved.shapes[0].rings[ring][index] = to;
    cv::Mat difference;
    cv::absdiff(drawn::render_drawing(alone, false), drawn::render_drawing(moved, false), difference);
    cv::cvtColor(difference, difference, cv::COLOR_BGR2GRAY);
    return cv::countNonZero(difference);
}

Match match(const drawn::Drawing& drawing, bool antialias, const std::vector<Point2>& found) {
    Match m;
    m.found = static_cast<int>(found.size());
    std::vector<bool> used(found.size(), false);
    for (size_t s = 0; s < drawing.shapes.size(); ++s)
        for (size_t r = 0; r < drawing.shapes[s].rings.size(); ++r)
            for (size_t i = 0; i < drawing.shapes[s].rings[r].size(); ++i) {
                const Point2 t = drawing.shapes[s].rings[r][i];
                ++m.truths;
                size_t best = found.size();
                double d = INFINITY;
                for (size_t f = 0; f < found.size(); ++f) {
                    const double e = std::hypot(found[f].x - t.x, found[f].y - t.y);
                    if (e < d) d = e, best = f;
                }
                m.worst = std::max(m.worst, d);
                if (d <= kNear) ++m.near, used[best] = true;
                if (d <= 0.5)
                    ++m.exact;
                else if (!antialias && d < 2 && pixels_changed(drawing, s, r, i, found[best]) <= kIndistinguishablePixels)
                    ++m.indistinguishable;
            }
    m.spurious = static_cast<int>(std::count(used.begin(), used.end(), false));
    return m;
}

// One corner within kNear of every true vertex, and no other corner. (How exactly: `exact`, checked apart.)
bool all_found_and_only_them(const Match& m) { return m.near == m.truths && m.found == m.truths && m.spurious == 0; }

void add(Match* total, const Match& m) {
    total->truths += m.truths, total->found += m.found, total->exact += m.exact;
    total->indistinguishable += m.indistinguishable, total->near += m.near, total->spurious += m.spurious;
    total->worst = std::max(total->worst, m.worst);
}

drawn::Drawing single(int size, std::vector<std::vector<Point2>> rings, drawn::Colour colour = {40, 90, 200}) {
    drawn::Drawing drawing;
    drawing.width = drawing.height = size;
    drawn::DrawnShape shape;
    shape.rings = std::move(rings);
    shape.colour = colour;
    drawing.shapes.push_back(shape);
    return drawing;
}

bake::CornerOptions contour() {
    bake::CornerOptions options;
    options.detector = bake::Detector::Contour;
    return options;
}

// --- Polygons -----------------------------------------------------------------------------------------

// A corners file's corners lie in the image's pixel frame: [-0.5, W - 0.5] x [-0.5, H - 0.5], pixel centres at
// integers; half a pixel beyond either edge is outside.
TEST_F(CornerTest, ACornersFileCoversExactlyTheImagesPixels) {
    const auto load = [&](const std::string& corners) {
        const std::string file = (dir_ / ("c" + std::to_string(count_++) + ".json")).string();
        std::ofstream(file) << "{\"corners\": [[3, 3], " << corners << "]}";
        return bake::load_corners_json(file, 256, 128);
    };
    EXPECT_EQ(load("[-0.5, -0.5]")[2], -0.5);
    EXPECT_EQ(load("[255.5, 127.5]")[2], 255.5);
    EXPECT_EQ(load("[-0.4, 0]")[2], -0.4);  // inside pixel 0
    for (const char* outside : {"[256, 4]", "[4, 128]", "[-0.51, 4]", "[4, -0.6]", "[255.51, 4]"})
        EXPECT_THROW(load(outside), bake::InputError) << outside;
}

TEST_F(CornerTest, PlainFivePointStarGivesExactlyItsTenCorners) {
    for (const bool aa : {false, true}) {
        const drawn::Drawing star = single(200, {drawn::star_ring({100, 100}, 80, 5, 0.45, 0.3)});
        const bake::CornerDetection d = detect(star, aa);  // the defaults: auto
        EXPECT_EQ(d.method, bake::Detector::Contour);
        const Match m = match(star, aa, points(d.corners));
        EXPECT_EQ(m.found, 10) << (aa ? "anti-aliased: " : "hard edges: ") << m.describe();
        EXPECT_EQ(m.exact, 10) << m.describe();
        EXPECT_EQ(m.spurious, 0) << m.describe();
    }
}

// Hard-edged drawings, over a whole family: every true vertex has a corner within kNear; at least
// kHardEdgeShare of them within 0.5 px or drawn the same; at most kHardEdgeSpurious extra corners per true
// vertex (a blunt staircase corner can come out as two). Anti-aliased ones are held to every vertex within
// 0.5 px and nothing else, case by case.
constexpr double kHardEdgeShare = 0.9;
constexpr double kHardEdgeSpurious = 0.05;

void expect_hard_edges(const Match& hard, const char* family) {
    std::printf("%s, hard edges: %s\n", family, hard.describe().c_str());
    EXPECT_EQ(hard.near, hard.truths) << family << ": " << hard.describe();
    EXPECT_GE(hard.matched(), kHardEdgeShare * hard.truths) << family << ": " << hard.describe();
    EXPECT_LE(hard.spurious, kHardEdgeSpurious * hard.truths) << family << ": " << hard.describe();
}

TEST_F(CornerTest, StarsAtManyPhasesAndPointCounts) {
    Match hard;
    for (const bool aa : {false, true})
        for (int tips = 3; tips <= 8; ++tips)
            for (double phase = 0; phase < 1.0; phase += 0.23) {
                const drawn::Drawing star = single(160, {drawn::star_ring({80.3, 79.6}, 66, tips, 0.38, phase)});
                const Match m = match(star, aa, points(detect(star, aa, contour()).corners));
                if (aa) {
                    EXPECT_TRUE(all_found_and_only_them(m)) << tips << " tips, phase " << phase << ": " << m.describe();
                    EXPECT_EQ(m.exact, m.truths) << tips << " tips, phase " << phase << ": " << m.describe();
                } else {
                    add(&hard, m);
                }
            }
    EXPECT_EQ(hard.truths, 5 * (6 + 8 + 10 + 12 + 14 + 16));
    expect_hard_edges(hard, "stars");
}

TEST_F(CornerTest, RectanglesAtEveryAngleHaveFourCornersAndNoneOnTheirEdges) {
    Match hard;
    for (const bool aa : {false, true})
        for (int degrees = 0; degrees < 90; degrees += 3) {
            const drawn::Drawing box = single(128, {drawn::rotated_rectangle({63.7, 64.2}, 70, 44, degrees * M_PI / 180)});
            const Match m = match(box, aa, points(detect(box, aa, contour()).corners));
            if (aa) {
                EXPECT_TRUE(all_found_and_only_them(m)) << degrees << " degrees: " << m.describe();
                EXPECT_EQ(m.exact, 4) << degrees << " degrees: " << m.describe();
            } else {
                add(&hard, m);
            }
        }
    expect_hard_edges(hard, "rectangles");
}

TEST_F(CornerTest, LongThinBarsAtEveryAngleGiveNoCornerAlongTheirEdges) {
    // 150 px edges: a staircase at any slope must not turn into extra vertices.
    Match hard;
    for (const bool aa : {false, true})
        for (int degrees = 1; degrees < 180; degrees += 7) {
            const drawn::Drawing bar = single(200, {drawn::rotated_rectangle({100.2, 99.9}, 150, 9, degrees * M_PI / 180)});
            const Match m = match(bar, aa, points(detect(bar, aa, contour()).corners));
            if (aa) {
                EXPECT_TRUE(all_found_and_only_them(m)) << degrees << " degrees: " << m.describe();
                EXPECT_EQ(m.exact, 4) << degrees << " degrees: " << m.describe();
            } else {
                add(&hard, m);
            }
        }
    expect_hard_edges(hard, "bars");
}

TEST_F(CornerTest, RegularPolygons) {
    Match hard;
    for (const bool aa : {false, true})
        for (int sides = 3; sides <= 10; ++sides) {
            const drawn::Drawing polygon = single(180, {drawn::star_ring({90, 90}, 75, sides, 1, 0.1 * sides)});
            const Match m = match(polygon, aa, points(detect(polygon, aa, contour()).corners));
            if (aa) {
                EXPECT_TRUE(all_found_and_only_them(m)) << sides << " sides: " << m.describe();
                EXPECT_EQ(m.exact, sides) << sides << " sides: " << m.describe();
            } else {
                add(&hard, m);
            }
        }
    expect_hard_edges(hard, "regular polygons");
}

// --- Holes, neighbours, transparency ----------------------------------------------------------------

TEST_F(CornerTest, ShapesWithHoles) {
    for (const bool aa : {false, true}) {
        // A square frame around a turned square hole, and a star with a pentagon hole.
        drawn::Drawing drawing = single(240, {drawn::rotated_rectangle({60, 60}, 90, 90, 0.1),
                                              drawn::rotated_rectangle({60, 60}, 40, 40, 0.6)});
        drawn::DrawnShape star;
        star.rings = {drawn::star_ring({170, 170}, 62, 5, 0.6, 0.2), drawn::star_ring({170, 170}, 20, 5, 1, 0.9)};
        star.colour = {200, 60, 30};
        drawing.shapes.push_back(star);
        const Match m = match(drawing, aa, points(detect(drawing, aa, contour()).corners));
        EXPECT_EQ(m.truths, 8 + 15);
        if (aa) {
            EXPECT_TRUE(all_found_and_only_them(m)) << m.describe();
            EXPECT_EQ(m.exact, m.truths) << m.describe();
        } else {
            expect_hard_edges(m, "shapes with holes");
        }
    }
}

TEST_F(CornerTest, TouchingRegionsOfDifferentColoursShareTheirCornersOnce) {
    // Two rectangles side by side, one below across both: T-junctions where three colours meet.
    for (const bool aa : {false, true}) {
        drawn::Drawing drawing;
        drawing.width = drawing.height = 160;
        auto rect = [](double x0, double y0, double x1, double y1) {
            return std::vector<Point2>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
        };
        drawing.shapes.push_back({{rect(20.5, 20.5, 80.5, 90.5)}, {30, 30, 200}});
        drawing.shapes.push_back({{rect(80.5, 20.5, 140.5, 90.5)}, {30, 160, 30}});
        drawing.shapes.push_back({{rect(40.5, 90.5, 120.5, 140.5)}, {160, 40, 40}});
        drawn::Drawing truth = drawing;  // the outline's ten vertices, once each
        truth.shapes = {{{{{20.5, 20.5}, {80.5, 20.5}, {140.5, 20.5}, {140.5, 90.5}, {120.5, 90.5}, {120.5, 140.5},
                           {40.5, 140.5}, {40.5, 90.5}, {20.5, 90.5}, {80.5, 90.5}}}}};
        const Match m = match(truth, aa, points(detect(drawing, aa, contour()).corners));
        EXPECT_TRUE(m.exact == 10 && m.found == 10) << (aa ? "anti-aliased: " : "hard edges: ") << m.describe();
    }
}

// A tightly cropped drawing: shapes the image's frame cuts have corners where their outlines meet the frame
// and at an image corner they cover (a flat state needs them to reach the image's edge); the background,
// which the frame also cuts, has none at the image's other corners. Corners lie within the pixel centres'
// box, so a point on the frame (x or y = -0.5 or W - 0.5) is expected half a pixel inside it.
TEST_F(CornerTest, ShapesTheFrameCutsHaveCornersWhereTheyMeetIt) {
    drawn::Drawing drawing;
    drawing.width = drawing.height = 120;
    drawn::DrawnShape through_top, over_corner;
    through_top.rings = {{{20, -30}, {70, -30}, {100, 80}, {30, 90}}};
    through_top.colour = {40, 90, 200};
    over_corner.rings = {{{140, 60}, {140, 140}, {60, 140}}};  // x + y = 200 within the image
    over_corner.colour = {200, 60, 40};
    drawing.shapes = {through_top, over_corner};
    const double top = -0.5, edge = 119.5;
    const auto on_top = [&](Point2 a, Point2 b) { return Point2{a.x + (b.x - a.x) * (top - a.y) / (b.y - a.y), top}; };
    std::vector<Point2> expected = {on_top({20, -30}, {30, 90}), on_top({70, -30}, {100, 80}), {100, 80}, {30, 90},
                                    {edge, 200 - edge}, {200 - edge, edge}, {edge, edge}};
    for (Point2& p : expected) p = {std::clamp(p.x, 0.0, 119.0), std::clamp(p.y, 0.0, 119.0)};
    for (const bool aa : {false, true}) {
        const bake::CornerDetection d = detect(drawing, aa, contour());
        const std::vector<Point2> found = points(d.corners);
        EXPECT_EQ(found.size(), expected.size()) << (aa ? "anti-aliased" : "hard edges");
        for (const Point2& p : expected)
            EXPECT_LE(nearest(p, found), aa ? 0.5 : kNear) << "(" << p.x << ", " << p.y << ")" << (aa ? " anti-aliased" : " hard edges");
        for (const Point2& image_corner : std::vector<Point2>{{0, 0}, {119, 0}, {0, 119}})
            EXPECT_GT(nearest(image_corner, found), 10) << "the background's frame (" << image_corner.x << ", " << image_corner.y << ")";
    }
}

// A band across the whole image parts the background in two: neither piece (both of the background's
// colour) has corners on the frame. The band's anti-aliased edges cover a fifth of their pixels, so its own
// pixels touch no flat pixel, only mixed ones: it is still no speck.
TEST_F(CornerTest, ABandAcrossTheImageHasCornersOnlyWhereItMeetsTheFrame) {
    const drawn::Drawing band = single(120, {{{-10, 50.3}, {130, 50.3}, {130, 61.7}, {-10, 61.7}}});
    const std::vector<Point2> band_corners = {{0, 50.3}, {119, 50.3}, {119, 61.7}, {0, 61.7}};
    for (const bool aa : {false, true}) {
        const std::vector<Point2> found = points(detect(band, aa, contour()).corners);
        EXPECT_EQ(found.size(), band_corners.size()) << (aa ? "anti-aliased band" : "hard-edged band");
        for (const Point2& p : band_corners) EXPECT_LE(nearest(p, found), aa ? 0.5 : kNear) << "band (" << p.x << ", " << p.y << ")";
    }
}

TEST_F(CornerTest, TransparentBackground) {
    const drawn::Drawing drawing = single(128, {drawn::star_ring({64, 64}, 50, 5, 0.5, 0.4)});
    const cv::Mat bgr = drawn::render_drawing(drawing, true);
    // The same star as alpha over a transparent background whose hidden colour is noise.
    cv::Mat rgba(bgr.size(), CV_8UC4);
    std::mt19937 random(3);
    for (int y = 0; y < bgr.rows; ++y)
        for (int x = 0; x < bgr.cols; ++x) {
            const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
            const double a = std::clamp((245.0 - c[1]) / (245.0 - 90.0), 0.0, 1.0);  // coverage, from green
            rgba.at<cv::Vec4b>(y, x) = a > 0 ? cv::Vec4b(40, 90, 200, cv::saturate_cast<uint8_t>(a * 255))
                                             : cv::Vec4b(random() % 256, random() % 256, random() % 256, 0);
        }
    const bake::CornerDetection d = detect(rgba);
    EXPECT_EQ(d.method, bake::Detector::Contour);
    const Match m = match(drawing, true, points(d.corners));
    EXPECT_TRUE(m.exact == 10 && m.found == 10) << m.describe();
}

TEST_F(CornerTest, AGradientFillIsOneRegion) {
    // A square whose fill runs from dark to light (1.4 levels per pixel) on a flat background: the flood
    // fill cuts it into bands, which make one region again; its four corners, no band outlines.
    cv::Mat image(160, 160, CV_8UC3, cv::Scalar(245, 245, 245));
    for (int y = 30; y < 130; ++y)
        for (int x = 30; x < 130; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(200, 60 + (x - 30) * 1.4, 40 + (y - 30) * 0.5);
    drawn::Drawing square = single(160, {{{29.5, 29.5}, {129.5, 29.5}, {129.5, 129.5}, {29.5, 129.5}}});
    const bake::CornerDetection d = detect(image);
    EXPECT_EQ(d.method, bake::Detector::Contour);
    const Match m = match(square, true, points(d.corners));
    EXPECT_TRUE(m.exact == 4 && m.found == 4) << m.describe();
}

// --- Curves -------------------------------------------------------------------------------------------

TEST_F(CornerTest, RoundedRectanglesGiveCornersOnTheirArcsOnly) {
    // What curves give (offline_tool/README.md, Corners): approxPolyDP's polygon of the outline within
    // kOutlineTolerance, its vertices where the lines fitted to its sides meet, so within about 1.5 times
    // that of the curve; none on the straight sides; each quarter arc at least one.
    for (const bool aa : {false, true})
        for (const double radius : {3.0, 8.0, 20.0}) {
            const double w = 150, h = 90, cx = 100.3, cy = 80.6;
            const drawn::Drawing drawing = single(200, {drawn::rounded_rectangle({cx, cy}, w, h, radius, 64)});
            const std::vector<Point2> found = points(detect(drawing, aa, contour()).corners);
            const std::vector<Point2>& outline = drawing.shapes[0].rings[0];
            int per_arc[4] = {0, 0, 0, 0};
            for (const Point2& p : found) {
                const double dx = p.x - cx, dy = p.y - cy;
                const bool on_arc = std::abs(dx) > w / 2 - radius - 0.5 && std::abs(dy) > h / 2 - radius - 0.5;
                EXPECT_TRUE(on_arc) << "radius " << radius << ": a corner at (" << p.x << ", " << p.y << ") on a straight side";
                if (on_arc) ++per_arc[(dx > 0 ? 1 : 0) + (dy > 0 ? 2 : 0)];
                // A radius of a few pixels is a corner: its sides' lines meet off the arc, at the sharp corner.
                if (radius >= 8) {
                    EXPECT_LE(nearest(p, outline), 1.5 * bake::kOutlineTolerance) << "radius " << radius;
                }
            }
            for (int q = 0; q < 4; ++q) EXPECT_GE(per_arc[q], 1) << "radius " << radius << ", arc " << q;
            if (radius == 3.0 && aa) {
                EXPECT_EQ(found.size(), 4u);
            }
        }
}

// --- Maps ---------------------------------------------------------------------------------------------

TEST_F(CornerTest, MapOfFootprintsFindsEveryCorner) {
    // Issue 7's target: >= 98 % of the corners of footprints >= 4 px apart, within 0.5 px.
    for (const bool aa : {false, true}) {
        drawn::MapOptions options;
        options.buildings = 216;
        options.size = 512;
        options.antialias = aa;
        const drawn::MapCase map = drawn::make_map_case(options);
        const bake::CornerDetection d = detect(map.drawing, aa);
        EXPECT_EQ(d.method, bake::Detector::Contour);
        const Match m = match(map.drawing, aa, points(d.corners));
        EXPECT_GE(m.near, m.truths) << (aa ? "anti-aliased: " : "hard edges: ") << m.describe();
        EXPECT_GE(aa ? m.exact : m.matched(), 0.98 * m.truths) << m.describe();
        EXPECT_EQ(m.spurious, 0) << m.describe();
        std::printf("map of 216, %s: %s\n", aa ? "anti-aliased" : "hard edges", m.describe().c_str());
    }
}

// --- Choosing a detector ------------------------------------------------------------------------------

TEST_F(CornerTest, AutoTakesShiTomasiForPhotographicImages) {
    // Smooth random texture: no two neighbours share a colour.
    cv::Mat noise(256, 256, CV_32FC3);
    cv::randu(noise, 0, 255);
    cv::Mat smooth;
    cv::GaussianBlur(noise, smooth, cv::Size(0, 0), 2.0);
    cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
    cv::Mat photo;
    smooth.convertTo(photo, CV_8UC3);
    const bake::CornerDetection d = detect(photo);
    EXPECT_EQ(d.method, bake::Detector::ShiTomasi);
    EXPECT_LT(d.flat_share, bake::kFlatShareForContour);
    EXPECT_GT(d.corners.size(), 2u * 10);
}

TEST_F(CornerTest, ShiTomasiSaysWhichLimitBoundIt) {
    const drawn::Drawing star = single(200, {drawn::star_ring({100, 100}, 80, 5, 0.45, 0.3)});
    bake::CornerOptions options;
    options.detector = bake::Detector::ShiTomasi;
    options.max_corners = 5;
    EXPECT_EQ(detect(star, false, options).bound_by, bake::DetectionLimit::MaxCorners);
    options.max_corners = 0;
    options.min_distance = 40;  // the tips' staircases give many candidates, 40 px apart leaves few
    bake::CornerDetection d = detect(star, false, options);
    EXPECT_EQ(d.bound_by, bake::DetectionLimit::MinDistance);
    EXPECT_GT(d.candidates * 2, static_cast<int>(d.corners.size()));
    options.min_distance = 0;
    options.quality = 0.5;
    d = detect(star, true, options);
    EXPECT_EQ(d.bound_by, bake::DetectionLimit::Quality);
    EXPECT_EQ(d.candidates * 2, static_cast<int>(d.corners.size()));
}

}  // namespace
