// The camera's framing (seamless.h): at seam_camera_fit_zoom's zoom every corner of the box projects inside
// clip [-1, 1]^2 through seam_camera_make and one reaches the edge, for boxes of several shapes, tilts,
// aspects and both projections, and degenerate boxes give a finite positive zoom; seam_camera_fit_centred's
// zoom and pan centre the box and span one axis; seam_camera_pan shifts every point by its offset.
#include "seam_test_assets.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

using seamless::rt_testing::cross_mesh;
using seamless::rt_testing::cross_png;
using seamless::rt_testing::ideal_prism_seam;
using seamless::rt_testing::IdealSeamOptions;

// The Cross's image fit (a 256 x 256 image, 64 px per unit, centred, flat at z = 0), made by
// seam_image_fit_compute from a real .seam; the tests then give it boxes of their own.
seam_image_fit cross_fit() {
    const std::vector<uint8_t> bytes = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d), SEAM_OK) << d.message;
    seam_image_fit fit{};
    EXPECT_EQ(seam_image_fit_compute(asset, &fit, nullptr), SEAM_OK);
    seam_asset_free(asset);
    return fit;
}

struct Box {
    const char* name;
    float min[3], max[3];
};

// p through camera's view_projection (column-major): clip coordinates q.
void project(const seam_camera& camera, const double p[3], double q[4]) {
    const float* m = camera.view_projection;
    for (int r = 0; r < 4; ++r) q[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
}

// The normalised device x, y range of the 8 corners of fit's bounds under `camera`.
void clip_range(const seam_image_fit& fit, const seam_camera& camera, double lo[2], double hi[2]) {
    for (int k = 0; k < 8; ++k) {
        double p[3], q[4];
        for (int a = 0; a < 3; ++a) p[a] = (k >> a) & 1 ? fit.bounds_max[a] : fit.bounds_min[a];
        project(camera, p, q);
        EXPECT_GT(q[3], 0) << "every corner is in front of the eye";
        for (int a = 0; a < 2; ++a) {
            lo[a] = k == 0 ? q[a] / q[3] : std::fmin(lo[a], q[a] / q[3]);
            hi[a] = k == 0 ? q[a] / q[3] : std::fmax(hi[a], q[a] / q[3]);
        }
    }
}

// The largest |x / w| and |y / w| of the 8 corners of fit's bounds under the camera of `desc`.
double largest_clip_coordinate(const seam_image_fit& fit, const seam_camera_desc& desc) {
    seam_camera camera;
    seam_camera_make(&fit, &desc, &camera);
    double lo[2], hi[2];
    clip_range(fit, camera, lo, hi);
    return std::fmax(std::fmax(std::fabs(lo[0]), std::fabs(hi[0])), std::fmax(std::fabs(lo[1]), std::fabs(hi[1])));
}

TEST(CameraFitZoom, EveryCornerInsideAndOneOnTheEdge) {
    const seam_image_fit cross = cross_fit();
    ASSERT_EQ(cross.axis_h, 2);
    const Box boxes[] = {
        {"the Cross's own bounds", {cross.bounds_min[0], cross.bounds_min[1], cross.bounds_min[2]},
         {cross.bounds_max[0], cross.bounds_max[1], cross.bounds_max[2]}},
        {"a column taller than wide", {-0.25f, -0.25f, 0}, {0.25f, 0.25f, 4}},
        {"wider than the image, thin", {-3, -0.5f, 0}, {3, 0.5f, 0.1f}},
        {"off the image's centre", {1, 1, 0}, {2, 1.5f, 1}},
        {"below the image plane", {-1, -1, -2}, {1, 1, 0}},
        {"much larger than the image", {-40, -30, -5}, {40, 30, 60}},
    };
    int cases = 0;
    for (const Box& box : boxes) {
        seam_image_fit fit = cross;
        for (int a = 0; a < 3; ++a) fit.bounds_min[a] = box.min[a], fit.bounds_max[a] = box.max[a];
        for (float tilt : {0.0f, 0.3f, 0.6f, -0.9f, 1.4f})
            for (float aspect : {0.0f, 2.0f, 0.5f})
                for (int perspective : {0, 1})
                    for (float fov : {0.0f, 1.2f}) {
                        if (!perspective && fov != 0) continue;
                        seam_camera_desc desc{};
                        desc.tilt = tilt;
                        desc.aspect = aspect;
                        desc.perspective = perspective;
                        desc.fov_y = fov;
                        desc.zoom = 0.3f;  // ignored by the fit
                        const float zoom = seam_camera_fit_zoom(&fit, &desc, nullptr, nullptr);
                        desc.zoom = 0;
                        EXPECT_EQ(seam_camera_fit_zoom(&fit, &desc, nullptr, nullptr), zoom) << "desc.zoom plays no part";
                        ASSERT_TRUE(std::isfinite(zoom) && zoom > 0) << box.name;
                        desc.zoom = zoom;
                        const double reach = largest_clip_coordinate(fit, desc);
                        const std::string where = std::string(box.name) + ", tilt " + std::to_string(tilt) + ", aspect " +
                                                  std::to_string(aspect) + ", perspective " + std::to_string(perspective) +
                                                  ", fov " + std::to_string(fov) + ", zoom " + std::to_string(zoom);
                        EXPECT_LE(reach, 1.0 + 1e-5) << where;
                        EXPECT_GE(reach, 1.0 - 1e-5) << where << ": a corner reaches the edge";
                        ++cases;
                    }
    }
    EXPECT_EQ(cases, 6 * 5 * 3 * 3);
}

// An independent value: a column of half-width r and height h standing on the mesh origin, orthographic,
// square viewport. In the image's pixels (Y down, 64 px per unit) its axis is at (ox, oy) from the image's
// centre (half a pixel off: UV00's texel convention), so its corners lie at X = ox +- 64 r and, tilted,
// Y = (oy +- 64 r) cos(tilt) + 64 z sin(tilt) for z in {0, h}; the fit zoom is 128 / max(|X|, |Y|).
TEST(CameraFitZoom, AColumnSeenFromItsTopMatchesTheFormula) {
    seam_image_fit fit = cross_fit();
    ASSERT_NEAR(fit.pixels_per_unit, 64.0, 1e-9);
    const double r = 0.25, h = 4;
    for (int a = 0; a < 2; ++a) fit.bounds_min[a] = static_cast<float>(-r), fit.bounds_max[a] = static_cast<float>(r);
    fit.bounds_min[2] = 0, fit.bounds_max[2] = static_cast<float>(h);
    const double ox = fit.to_pixels[0][2] - 128, oy = fit.to_pixels[1][2] - 128;
    for (float tilt : {0.0f, 0.2f, 0.6f, 1.0f}) {
        double reach = 0;
        for (double sx : {-1.0, 1.0})
            for (double sy : {-1.0, 1.0})
                for (double z : {0.0, h}) {
                    const double X = ox + sx * 64 * r, Y = (oy + sy * 64 * r) * std::cos(tilt) + 64 * z * std::sin(tilt);
                    reach = std::fmax(reach, std::fmax(std::fabs(X), std::fabs(Y)));
                }
        const double expected = 128.0 / reach;
        seam_camera_desc desc{};
        desc.tilt = tilt;
        EXPECT_NEAR(seam_camera_fit_zoom(&fit, &desc, nullptr, nullptr), expected, 1e-5 * expected) << "tilt " << tilt;
        if (tilt == 0) {
            EXPECT_EQ(seam_camera_fit_zoom(&fit, nullptr, nullptr, nullptr), seam_camera_fit_zoom(&fit, &desc, nullptr, nullptr)) << "NULL desc = defaults";
        }
    }
}

TEST(CameraFitZoom, DegenerateBoundsGiveAFinitePositiveZoom) {
    const seam_image_fit cross = cross_fit();
    const Box boxes[] = {
        {"flat (no height)", {-1, -1, 0}, {1.5f, 1, 0}},
        {"a point at the image's centre", {0, 0, 0}, {0, 0, 0}},
        {"a point off the centre", {0.5f, -1, 0.25f}, {0.5f, -1, 0.25f}},
        {"a segment along the view axis", {0, 0, -3}, {0, 0, 3}},
    };
    for (const Box& box : boxes) {
        seam_image_fit fit = cross;
        for (int a = 0; a < 3; ++a) fit.bounds_min[a] = box.min[a], fit.bounds_max[a] = box.max[a];
        for (float tilt : {0.0f, 0.6f})
            for (int perspective : {0, 1}) {
                seam_camera_desc desc{};
                desc.tilt = tilt;
                desc.perspective = perspective;
                const float zoom = seam_camera_fit_zoom(&fit, &desc, nullptr, nullptr);
                EXPECT_TRUE(std::isfinite(zoom) && zoom > 0 && zoom <= 65536) << box.name << " tilt " << tilt;
                desc.zoom = zoom;
                EXPECT_LE(largest_clip_coordinate(fit, desc), 1.0 + 1e-5) << box.name << " tilt " << tilt;
            }
    }
    // Non-finite bounds (a fit the caller made): 1, the image's own zoom.
    seam_image_fit bad = cross;
    bad.bounds_max[2] = INFINITY;
    EXPECT_EQ(seam_camera_fit_zoom(&bad, nullptr, nullptr, nullptr), 1.0f);
    bad.bounds_max[2] = NAN;
    EXPECT_EQ(seam_camera_fit_zoom(&bad, nullptr, nullptr, nullptr), 1.0f);
}

// A box given explicitly (the target's, say) is fitted instead of fit->bounds, while the camera still comes
// from fit: the box fit->bounds itself gives NULL's zoom, a box inside the bounds fits at a zoom no
// smaller, and at its zoom that box's corners reach the edge.
TEST(CameraFitZoom, AGivenBoxIsFittedInsteadOfTheBounds) {
    seam_image_fit fit = cross_fit();
    const float wide_min[3] = {-2, -2, -1}, wide_max[3] = {2, 2, 3};
    for (int a = 0; a < 3; ++a) fit.bounds_min[a] = wide_min[a], fit.bounds_max[a] = wide_max[a];
    const float column_min[3] = {-0.25f, -0.25f, 0}, column_max[3] = {0.25f, 0.25f, 2.5f};
    for (float tilt : {0.0f, 0.6f}) {
        seam_camera_desc desc{};
        desc.tilt = tilt;
        const float bounds = seam_camera_fit_zoom(&fit, &desc, nullptr, nullptr);
        EXPECT_EQ(seam_camera_fit_zoom(&fit, &desc, fit.bounds_min, fit.bounds_max), bounds);
        const float column = seam_camera_fit_zoom(&fit, &desc, column_min, column_max);
        EXPECT_GT(column, bounds) << "tilt " << tilt;
        seam_image_fit column_fit = fit;
        for (int a = 0; a < 3; ++a) column_fit.bounds_min[a] = column_min[a], column_fit.bounds_max[a] = column_max[a];
        desc.zoom = column;
        const double reach = largest_clip_coordinate(column_fit, desc);
        EXPECT_LE(reach, 1.0) << "tilt " << tilt;
        EXPECT_GT(reach, 1.0 - 1e-5) << "tilt " << tilt;
    }
}

// seam_camera_fit_centred: with its zoom and pan every corner is inside the clip square, the box is
// centred on both axes and spans the whole of one; its zoom is never below seam_camera_fit_zoom's.
TEST(CameraFitCentred, TheBoxIsCentredAndSpansOneAxis) {
    const seam_image_fit cross = cross_fit();
    const Box boxes[] = {
        {"a column taller than wide", {-0.25f, -0.25f, 0}, {0.25f, 0.25f, 4}},
        {"off the image's centre", {1, 1, 0}, {2, 1.5f, 1}},
        {"below the image plane", {-1, -1, -2}, {1, 1, 0}},
        {"wider than the image, thin", {-3, -0.5f, 0}, {3, 0.5f, 0.1f}},
    };
    int cases = 0;
    for (const Box& box : boxes) {
        seam_image_fit fit = cross;
        for (int a = 0; a < 3; ++a) fit.bounds_min[a] = box.min[a], fit.bounds_max[a] = box.max[a];
        for (float tilt : {0.0f, 0.6f, -0.9f})
            for (float aspect : {0.0f, 2.0f, 0.5f})
                for (int perspective : {0, 1}) {
                    seam_camera_desc desc{};
                    desc.tilt = tilt, desc.aspect = aspect, desc.perspective = perspective;
                    float zoom = 0, pan[2] = {0, 0};
                    seam_camera_fit_centred(&fit, &desc, nullptr, nullptr, &zoom, pan);
                    const std::string where = std::string(box.name) + ", tilt " + std::to_string(tilt) + ", aspect " +
                                              std::to_string(aspect) + ", perspective " + std::to_string(perspective);
                    ASSERT_TRUE(std::isfinite(zoom) && zoom > 0) << where;
                    EXPECT_GE(zoom, seam_camera_fit_zoom(&fit, &desc, nullptr, nullptr)) << where;
                    desc.zoom = zoom;
                    seam_camera camera;
                    seam_camera_make(&fit, &desc, &camera);
                    seam_camera_pan(&camera, pan[0], pan[1]);
                    double lo[2], hi[2];
                    clip_range(fit, camera, lo, hi);
                    double span = 0;
                    for (int a = 0; a < 2; ++a) {
                        EXPECT_GE(lo[a], -1 - 1e-5) << where;
                        EXPECT_LE(hi[a], 1 + 1e-5) << where;
                        EXPECT_NEAR(lo[a] + hi[a], 0.0, 1e-4) << where << ": centred along " << a;
                        span = std::fmax(span, hi[a] - lo[a]);
                    }
                    EXPECT_NEAR(span, 2.0, 1e-4) << where << ": spans one axis";
                    ++cases;
                }
    }
    EXPECT_EQ(cases, 4 * 3 * 3 * 2);
}

// seam_camera_pan moves every point's normalised x and y by the shift and keeps its depth, orthographic and
// perspective.
TEST(CameraPan, MovesEveryPointByTheShift) {
    const seam_image_fit fit = cross_fit();
    for (int perspective : {0, 1}) {
        seam_camera_desc desc{};
        desc.tilt = 0.4f, desc.perspective = perspective;
        seam_camera before, after;
        seam_camera_make(&fit, &desc, &before);
        after = before;
        seam_camera_pan(&after, 0.3f, -0.25f);
        for (const std::array<double, 3>& p : {std::array<double, 3>{0, 0, 0}, {1, -1, 0.5}, {-1.5, 0.5, 1}}) {
            double q[2][4];
            for (int c = 0; c < 2; ++c) project(c ? after : before, p.data(), q[c]);
            EXPECT_NEAR(q[1][0] / q[1][3], q[0][0] / q[0][3] + 0.3, 1e-5) << perspective;
            EXPECT_NEAR(q[1][1] / q[1][3], q[0][1] / q[0][3] - 0.25, 1e-5) << perspective;
            EXPECT_NEAR(q[1][2] / q[1][3], q[0][2] / q[0][3], 1e-6) << perspective << ": depth kept";
        }
    }
}

}  // namespace
