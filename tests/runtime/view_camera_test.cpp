// The view R of a 1.1 file (docs/format.md, VIEW) in the runtime: the image fit's axes are R's rows, the
// straight-on camera shows the mesh seen along R, upright as R says, and the t = 0 frame is still the
// image; stagger by height follows R's row 2. A file without VIEW keeps unit mesh axes.
#include "seam_samples.h"
#include "seam_test_assets.h"
#include "seamless/seam_format.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using seamless::bake::SeamView;
using seamless::rt_testing::cross_mesh;
using seamless::rt_testing::cross_png;
using seamless::rt_testing::ideal_prism_seam;
using seamless::rt_testing::IdealSeamOptions;
using seamless::rt_testing::viewed_seam;
using seamless::testing::rotation_view;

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

// Clip coordinates (x / w, y / w, z / w) of mesh point p under a column-major matrix.
void project(const float* m, const float* p, double out[3]) {
    double q[4];
    for (int r = 0; r < 4; ++r) q[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    for (int k = 0; k < 3; ++k) out[k] = q[k] / q[3];
}

// (R p) for a mesh point, in double.
void view_of(const double r[3][3], const float* p, double v[3]) {
    for (int i = 0; i < 3; ++i) v[i] = r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2];
}

struct NamedView {
    const char* name;
    SeamView view;
};

// Oblique views; each turns the Cross (Z-up, 64 px per unit, a 256 x 256 image) so that it is seen as
// drawn only along R.
const NamedView kViews[] = {
    {"oblique, nearest +Y", rotation_view(0.9, -0.5, 0.35)},
    {"oblique, nearest -X", rotation_view(0.3, 1.2, 0.1)},
    {"rolled a quarter turn", rotation_view(0, 0, 1.5707963267948966)},
    {"from below, turned", rotation_view(3.0, 0.2, -0.7)},
};

// At tilt 0 (orthographic, zoom 1, the image's aspect) a target vertex lands where the Cross's own file puts
// it, computed from R alone: with (x, y) = (R p).xy, its UVs' rule u = (64 x + 127.5) / 256,
// v = (127.5 - 64 y) / 256 gives clip (2u - 1, 1 - 2v) = (x / 2 - 1/256, y / 2 + 1/256): one scale on both
// axes, upright as R's row 1 says. A flat vertex lands on clip (2u - 1, 1 - 2v) of its own UV, and a vertex
// higher along R's row 2 is nearer.
TEST(ObliqueView, TheStraightCameraShowsTheMeshSeenAlongR) {
    const std::vector<uint8_t> zup = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    for (const NamedView& nv : kViews) {
        SCOPED_TRACE(nv.name);
        Loaded a(viewed_seam(zup, nv.view));
        ASSERT_NE(a.asset, nullptr);
        ASSERT_EQ(a.info.has_view, 1);
        seam_image_fit fit;
        ASSERT_EQ(seam_image_fit_compute(a.asset, &fit, nullptr), SEAM_OK);
        for (int k = 0; k < 9; ++k) EXPECT_EQ(fit.axes[k / 3][k % 3], nv.view[static_cast<size_t>(k)]) << "axes are R's rows";
        EXPECT_EQ(fit.axis_h, a.info.up_axis);
        EXPECT_NE(fit.axis_u, fit.axis_h);
        EXPECT_EQ(fit.axis_u + fit.axis_v + fit.axis_h, 3) << "a permutation of 0, 1, 2";
        EXPECT_NEAR(fit.pixels_per_unit, 64.0, 1e-3);

        seam_camera cam;
        seam_camera_make(&fit, nullptr, &cam);
        const float* flat = seam_asset_flat_positions(a.asset);
        const float* target = seam_asset_target_positions(a.asset);
        const float* uv = seam_asset_uvs(a.asset);
        double worst_target = 0, worst_flat = 0;
        for (uint32_t i = 0; i < a.info.vertex_count; ++i) {
            double v[3], c[3], f[3], fv[3];
            view_of(a.info.view, target + i * 3, v);
            project(cam.view_projection, target + i * 3, c);
            worst_target = std::max({worst_target, std::fabs(c[0] - (v[0] / 2 - 1.0 / 256)), std::fabs(c[1] - (v[1] / 2 + 1.0 / 256))});
            project(cam.view_projection, flat + i * 3, f);
            worst_flat = std::max({worst_flat, std::fabs(f[0] - (2 * uv[i * 2] - 1)), std::fabs(f[1] - (1 - 2 * uv[i * 2 + 1]))});
            view_of(a.info.view, flat + i * 3, fv);
            if (v[2] > fv[2] + 0.25) {
                EXPECT_LT(c[2], f[2]) << "vertex " << i << ", raised towards the viewer, is nearer";
            }
        }
        EXPECT_LT(worst_target, 1e-5);
        EXPECT_LT(worst_flat, 1e-5);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(cam.eye_dir[k], nv.view[static_cast<size_t>(6 + k)], 1e-6) << "the eye is R's row 2";

        // Tilted, the eye moves towards the image's top edge: screen-up, R's row 1.
        seam_camera_desc desc{};
        desc.tilt = 0.5f;
        seam_camera_make(&fit, &desc, &cam);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(cam.eye_dir[k], std::cos(0.5) * nv.view[static_cast<size_t>(6 + k)] + std::sin(0.5) * nv.view[static_cast<size_t>(3 + k)],
                        1e-6);
    }
}

// SEAM_STAGGER_HEIGHT keys are the height along R's row 2: the Cross's z in {0, 0.5}, normalised; the
// height along the nearest mesh axis would not be.
TEST(ObliqueView, StaggerByHeightIsAlongTheViewDirection) {
    const std::vector<uint8_t> zup = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    Loaded original{std::vector<uint8_t>(zup)};
    for (const NamedView& nv : kViews) {
        SCOPED_TRACE(nv.name);
        Loaded a(viewed_seam(zup, nv.view));
        ASSERT_NE(a.asset, nullptr);
        const uint32_t m = a.info.vertex_count;
        std::vector<float> keys(m);
        seam_stagger_desc desc{};
        desc.source = SEAM_STAGGER_HEIGHT;
        ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
        const float* z_up = seam_asset_target_positions(original.asset);
        const float* target = seam_asset_target_positions(a.asset);
        float lo = target[a.info.up_axis], hi = lo;
        for (uint32_t i = 0; i < m; ++i) {
            lo = std::min(lo, target[i * 3 + a.info.up_axis]);
            hi = std::max(hi, target[i * 3 + a.info.up_axis]);
        }
        double off_by_axis = 0;
        for (uint32_t i = 0; i < m; ++i) {
            EXPECT_NEAR(keys[i], z_up[i * 3 + 2] / 0.5f, 1e-5) << "vertex " << i;
            off_by_axis = std::max(off_by_axis, static_cast<double>(std::fabs((target[i * 3 + a.info.up_axis] - lo) / (hi - lo) - keys[i])));
        }
        if (std::fabs(a.info.view[2][a.info.up_axis]) < 0.99) {
            EXPECT_GT(off_by_axis, 0.1) << "the nearest axis' height orders the vertices otherwise";
        }
    }
}

// A file without VIEW fits along unit mesh axes (the thinnest flat axis as the height), so its numbers are
// those of the axis indices; its seam_info.view is the legacy rotation of its axis.
TEST(ObliqueView, AFileWithoutViewFitsAlongUnitMeshAxes) {
    const std::vector<uint8_t> zup = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    for (int axis = 0; axis < 3; ++axis) {
        Loaded a(viewed_seam(zup, seamless::bake::legacy_view(axis)));
        ASSERT_NE(a.asset, nullptr);
        EXPECT_EQ(a.info.version_minor, 0);
        EXPECT_EQ(a.info.has_view, 0);
        EXPECT_EQ(a.info.up_axis, axis);
        seam_image_fit fit;
        ASSERT_EQ(seam_image_fit_compute(a.asset, &fit, nullptr), SEAM_OK);
        EXPECT_EQ(fit.axis_h, axis) << "the flat state is thinnest along the view axis";
        const int index[3] = {fit.axis_u, fit.axis_v, fit.axis_h};
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) EXPECT_EQ(fit.axes[k][j], j == index[k] ? 1.0 : 0.0) << "axis " << axis << " row " << k;
        // The camera shows it as the Z-up file shows the Cross.
        seam_camera cam;
        seam_camera_make(&fit, nullptr, &cam);
        const float* target = seam_asset_target_positions(a.asset);
        for (uint32_t i = 0; i < a.info.vertex_count; ++i) {
            double v[3], c[3];
            view_of(seam_legacy_views[axis], target + i * 3, v);
            project(cam.view_projection, target + i * 3, c);
            EXPECT_NEAR(c[0], v[0] / 2 - 1.0 / 256, 1e-5);
            EXPECT_NEAR(c[1], v[1] / 2 + 1.0 / 256, 1e-5);
        }
    }
}

}  // namespace
