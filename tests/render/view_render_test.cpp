// The view R of a 1.1 file (docs/format.md, VIEW) through real Mesa EGL: at t = 1 a long thin box seen along
// an oblique R shows the silhouette R's projection gives (not its nearest axis'), and a Cross turned by R^T
// and seen along R draws the frame of the Z-up Cross. Also the renderer's GL-free steps for such a file: a
// degenerate triangle's normal faces the viewer (R's row 2), the cross-fade quad lies in R's image plane.
#include "render_fixture.h"
#include "render_geometry.h"
#include "seam_samples.h"
#include "seam_test_assets.h"
#include "io/seam_writer.h"
#include "seamless/seam_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using namespace seamless::render_testing;
using seamless::bake::SeamContents;
using seamless::bake::SeamView;
using seamless::testing::rotation_view;

const float kBlack[4] = {0, 0, 0, 1};
constexpr int kSide = 128;  // the image and the frame, square

struct Loaded {
    std::vector<uint8_t> bytes;
    seam_asset* asset = nullptr;
    seam_info info{};
    explicit Loaded(std::vector<uint8_t> b) : bytes(std::move(b)) {
        seam_diagnostic d;
        EXPECT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d), SEAM_OK) << d.message;
        if (asset) seam_asset_get_info(asset, &info);
    }
    ~Loaded() { seam_asset_free(asset); }
    Loaded(const Loaded&) = delete;
    Loaded& operator=(const Loaded&) = delete;
};

struct Point {
    double x, y;
};

// (R p).xy of a mesh point; R row-major.
Point seen(const SeamView& r, const double p[3]) {
    return {r[0] * p[0] + r[1] * p[1] + r[2] * p[2], r[3] * p[0] + r[4] * p[1] + r[5] * p[2]};
}

// A box of half extents (hx, hy, hz) about the origin, along the mesh axes, seen along `view`: the flat
// state is each corner projected onto the view plane through the nearest corner (R^T (x, y, min z)), its UV
// (0.5 + x / 2, 0.5 - y / 2), so that the straight-on camera puts view (x, y) at clip (x, y). One corner per
// vertex, no image.
SeamContents box_seen_along(const SeamView& view, double hx, double hy, double hz) {
    SeamContents c;
    double corners[8][3], z_min = 1e300;
    for (int k = 0; k < 8; ++k) {
        corners[k][0] = k & 1 ? hx : -hx;
        corners[k][1] = k & 2 ? hy : -hy;
        corners[k][2] = k & 4 ? hz : -hz;
        z_min = std::min(z_min, view[6] * corners[k][0] + view[7] * corners[k][1] + view[8] * corners[k][2]);
    }
    for (int k = 0; k < 8; ++k) {
        const double* p = corners[k];
        const Point v = seen(view, p);
        for (int j = 0; j < 3; ++j) {
            c.target.push_back(static_cast<float>(p[j]));
            c.flat.push_back(static_cast<float>(view[static_cast<size_t>(j)] * v.x + view[static_cast<size_t>(3 + j)] * v.y +
                                                view[static_cast<size_t>(6 + j)] * z_min));
        }
        const float u = static_cast<float>(0.5 + v.x / 2), w = static_cast<float>(0.5 - v.y / 2);
        c.uvs.insert(c.uvs.end(), {u, w});
        c.corners.insert(c.corners.end(), {u * kSide, w * kSide});
        c.assignment.push_back(static_cast<uint32_t>(k));
    }
    // Six faces, counter-clockwise seen from outside (corner k: bit 0 +x, bit 1 +y, bit 2 +z).
    const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) c.indices.insert(c.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    c.image_width = c.image_height = kSide;
    c.view = view;
    c.algorithm = "ideal";
    c.tool_version = "test";
    return c;
}

// The convex hull (counter-clockwise) of the box's 8 corners seen along `view`.
std::vector<Point> silhouette(const SeamView& view, double hx, double hy, double hz) {
    std::vector<Point> pts;
    for (int k = 0; k < 8; ++k) {
        const double p[3] = {k & 1 ? hx : -hx, k & 2 ? hy : -hy, k & 4 ? hz : -hz};
        pts.push_back(seen(view, p));
    }
    std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    const auto cross = [](const Point& o, const Point& a, const Point& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
    std::vector<Point> hull;
    for (int pass = 0; pass < 2; ++pass) {
        const size_t start = hull.size();
        for (const Point& p : pts) {
            while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
            hull.push_back(p);
        }
        hull.pop_back();
        std::reverse(pts.begin(), pts.end());
    }
    return hull;
}

// Signed distance of p from the convex polygon's boundary: > 0 inside.
double inside_by(const std::vector<Point>& hull, Point p) {
    double d = 1e300;
    for (size_t i = 0; i < hull.size(); ++i) {
        const Point a = hull[i], b = hull[(i + 1) % hull.size()];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        d = std::min(d, ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / len);
    }
    return d;
}

// Pixel (px, py) of a kSide frame (rows top first) at clip coordinates.
Point clip_of_pixel(int px, int py) { return {(px + 0.5) / (kSide / 2.0) - 1, 1 - (py + 0.5) / (kSide / 2.0)}; }

double iou(const std::vector<bool>& a, const std::vector<bool>& b) {
    size_t both = 0, either = 0;
    for (size_t i = 0; i < a.size(); ++i) both += a[i] && b[i], either += a[i] || b[i];
    return either ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
}

std::vector<bool> coverage_of(const std::vector<Point>& hull) {
    std::vector<bool> out(static_cast<size_t>(kSide) * kSide);
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) out[static_cast<size_t>(y) * kSide + x] = inside_by(hull, clip_of_pixel(x, y)) > 0;
    return out;
}

seam_camera straight_camera(const seam_asset* asset) {
    seam_image_fit fit;
    EXPECT_EQ(seam_image_fit_compute(asset, &fit, nullptr), SEAM_OK);
    seam_camera cam;
    seam_camera_make(&fit, nullptr, &cam);
    return cam;
}

seam_frame at(float progress) {
    seam_frame f{};
    f.progress = progress;
    f.easing = seam_easing_linear();
    return f;
}

class ObliqueViewFrame : public RenderTest {};

// A 2.4 x 0.3 x 0.3 box along mesh x, seen along R = Rz(0.8) Ry(-0.5) Rx(0.4): its long axis shows at about
// 46 degrees, foreshortened to 0.88 of its length. R's row 2 (0.479, 0.342, 0.808) is nearest to +Z, from
// which the box would show level: that silhouette differs from R's (IoU < 0.6), so the frame tells the two
// apart. At t = 1, straight on: every pixel more than 1 px inside R's silhouette is the mesh, every one more
// than 1 px outside is the background, on both GL paths and with smooth normals.
TEST_F(ObliqueViewFrame, ALongBoxShowsTheSilhouetteOfR) {
    const double hx = 1.2, hy = 0.15, hz = 0.15;
    const SeamView view = rotation_view(0.4, -0.5, 0.8);
    Loaded a(seamless::bake::encode_seam(box_seen_along(view, hx, hy, hz)));
    ASSERT_NE(a.asset, nullptr);
    ASSERT_EQ(a.info.has_view, 1);
    ASSERT_EQ(a.info.up_axis, 2);
    const std::vector<Point> hull = silhouette(view, hx, hy, hz);
    const std::vector<bool> expected = coverage_of(hull);
    const std::vector<bool> along_z = coverage_of(silhouette(seamless::bake::legacy_view(2), hx, hy, hz));
    ASSERT_LT(iou(expected, along_z), 0.6) << "the nearest axis' silhouette is another one";

    const seam_camera cam = straight_camera(a.asset);
    for (uint32_t flags : {0u, static_cast<uint32_t>(SEAM_RENDER_FORCE_GLES2), static_cast<uint32_t>(SEAM_RENDER_SMOOTH_NORMALS)}) {
        seam_renderer_options o{};
        o.flags = flags;
        seam_renderer* r = nullptr;
        seam_diagnostic d;
        ASSERT_EQ(seam_renderer_create(a.asset, &o, &r, &d), SEAM_OK) << d.message;
        const std::vector<uint8_t> frame = RenderTest::draw(r, at(1.0f), cam, kSide, kSide, kBlack);
        seam_renderer_destroy(r);
        ASSERT_EQ(frame.size(), static_cast<size_t>(kSide) * kSide * 4);
        std::vector<bool> drawn(expected.size());
        size_t wrong_inside = 0, wrong_outside = 0;
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) {
                const size_t i = static_cast<size_t>(y) * kSide + x;
                const uint8_t* p = &frame[i * 4];
                drawn[i] = std::max({p[0], p[1], p[2]}) > 12;  // the lit mesh is at least its ambient 0.25 x 0.8
                const double margin = inside_by(hull, clip_of_pixel(x, y)) * (kSide / 2.0);  // in pixels
                wrong_inside += margin > 1 && !drawn[i];
                wrong_outside += margin < -1 && drawn[i];
            }
        const double overlap = iou(drawn, expected);
        std::printf("flags %u: silhouette IoU against R's %.4f, against the nearest axis' %.4f\n", flags, overlap,
                    iou(drawn, along_z));
        EXPECT_EQ(wrong_inside, 0u) << "flags " << flags;
        EXPECT_EQ(wrong_outside, 0u) << "flags " << flags;
        EXPECT_GT(overlap, 0.97) << "flags " << flags;
    }
}

// The Cross turned by R^T and seen along R is the Z-up Cross, light and eye included (the camera's
// directions follow the view): its t = 1 and t = 0.5 frames, tilted, are the Z-up file's up to the
// rasterisation of positions that differ in float rounding.
TEST_F(ObliqueViewFrame, ATurnedCrossDrawsTheFrameOfTheZUpCross) {
    using namespace seamless::rt_testing;
    const std::vector<uint8_t> zup = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    Loaded plain(std::vector<uint8_t>(zup.begin(), zup.end()));
    Loaded turned(viewed_seam(zup, rotation_view(0.9, -0.5, 0.35)));
    ASSERT_NE(turned.asset, nullptr);
    ASSERT_EQ(turned.info.has_view, 1);
    for (float tilt : {0.0f, 0.6f}) {
        seam_camera cams[2];
        const seam_asset* assets[2] = {plain.asset, turned.asset};
        for (int k = 0; k < 2; ++k) {
            seam_image_fit fit;
            ASSERT_EQ(seam_image_fit_compute(assets[k], &fit, nullptr), SEAM_OK);
            seam_camera_desc desc{};
            desc.tilt = tilt;
            desc.zoom = 0.8f;
            seam_camera_make(&fit, &desc, &cams[k]);
        }
        for (float progress : {0.5f, 1.0f}) {
            std::vector<uint8_t> frames[2];
            for (int k = 0; k < 2; ++k) {
                seam_renderer* r = nullptr;
                seam_renderer_options o{};
                o.flags = SEAM_RENDER_NO_TEXTURE;
                ASSERT_EQ(seam_renderer_create(assets[k], &o, &r, nullptr), SEAM_OK);
                frames[k] = RenderTest::draw(r, at(progress), cams[k], 256, 256, kBlack);
                seam_renderer_destroy(r);
            }
            ASSERT_EQ(frames[0].size(), frames[1].size());
            size_t differing = 0, covered = 0;
            int worst = 0;
            for (size_t i = 0; i < frames[0].size(); i += 4) {
                int d = 0;
                for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(frames[0][i + c] - frames[1][i + c]));
                worst = std::max(worst, d);
                differing += d > 3;
                covered += frames[0][i] > 12;
            }
            std::printf("tilt %.1f progress %.1f: %zu of %zu covered pixels differ by more than 3 (largest %d)\n", tilt,
                        progress, differing, covered, worst);
            EXPECT_GT(covered, 5000u);
            EXPECT_LT(differing, covered / 200) << "tilt " << tilt << " progress " << progress;
        }
    }
}

// A zero-area target triangle has no normal: it faces the viewer, R's row 2 (before: the +Z, Y or X axis).
TEST(RenderSteps, ADegenerateTrianglesNormalIsTheViewDirection) {
    for (const SeamView& view : {rotation_view(0.4, -0.5, 0.8), seamless::bake::legacy_view(1), seamless::bake::legacy_view(0)}) {
        SeamContents c = seamless::testing::quad_contents();
        c.target = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};  // every triangle collapsed to a point
        c.view = view;
        Loaded a(seamless::bake::encode_seam(c));
        ASSERT_NE(a.asset, nullptr);
        const float expected[3] = {static_cast<float>(view[6]), static_cast<float>(view[7]), static_cast<float>(view[8])};
        for (bool smooth : {false, true}) {
            seam_runtime::RenderPlan plan;
            ASSERT_EQ(seam_runtime::plan_render_geometry(a.info, smooth, true, &plan, nullptr), SEAM_OK);
            std::vector<seam_runtime::RenderVertex> vertices(plan.render_vertices);
            std::vector<uint32_t> source(smooth ? 0 : plan.render_vertices);
            std::vector<float> scratch(smooth ? a.info.vertex_count * 3 : 0);
            seam_runtime::build_render_vertices(a.asset, nullptr, plan, vertices.data(), smooth ? nullptr : source.data(),
                                                smooth ? scratch.data() : nullptr);
            for (const seam_runtime::RenderVertex& v : vertices)
                for (int k = 0; k < 3; ++k) EXPECT_EQ(v.normal[k], expected[k]) << "smooth " << smooth << " entry " << k;
        }
    }
}

// SEAM_RENDER_CROSSFADE's quad for a file with VIEW lies on the flat state's plane facing the viewer: seen
// along R (R c) its corners are the Z-up file's.
TEST(RenderSteps, TheImageQuadOfAViewFileLiesInItsImagePlane) {
    using namespace seamless::rt_testing;
    const std::vector<uint8_t> zup = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    const SeamView view = rotation_view(0.9, -0.5, 0.35);
    Loaded plain(std::vector<uint8_t>(zup.begin(), zup.end()));
    Loaded turned(viewed_seam(zup, view));
    ASSERT_NE(turned.asset, nullptr);
    float expected[4][3], corners[4][3];
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(plain.asset, &fit, nullptr), SEAM_OK);
    seam_runtime::image_quad_corners(fit, expected);
    ASSERT_EQ(seam_image_fit_compute(turned.asset, &fit, nullptr), SEAM_OK);
    seam_runtime::image_quad_corners(fit, corners);
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 3; ++i) {
            const double v = view[static_cast<size_t>(3 * i)] * corners[k][0] + view[static_cast<size_t>(3 * i + 1)] * corners[k][1] +
                             view[static_cast<size_t>(3 * i + 2)] * corners[k][2];
            EXPECT_NEAR(v, expected[k][i], 1e-4) << "corner " << k << " view axis " << i;
        }
}

}  // namespace
