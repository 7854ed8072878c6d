// Stagger keys and the CPU path (seamless.h: seam_stagger_keys, seam_frame_vertex_t, seam_interpolate),
// and the camera's t = 0 contract (seam_camera_make), on real .seam files of the Cross.
#include "seam_test_assets.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using seamless::rt_testing::cross_mesh;
using seamless::rt_testing::cross_png;
using seamless::rt_testing::ideal_prism_seam;
using seamless::rt_testing::IdealSeamOptions;

struct Loaded {
    std::vector<uint8_t> bytes;
    seam_asset* asset = nullptr;
    seam_info info{};
    explicit Loaded(const IdealSeamOptions& o = IdealSeamOptions()) {
        bytes = ideal_prism_seam(cross_png(), cross_mesh(), 256, o);
        seam_diagnostic d;
        EXPECT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d), SEAM_OK) << d.message;
        seam_asset_get_info(asset, &info);
    }
    ~Loaded() { seam_asset_free(asset); }
};

TEST(Stagger, HeightKeysAreNormalisedTargetHeights) {
    Loaded a;
    std::vector<float> keys(a.info.vertex_count);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
    const float* target = seam_asset_target_positions(a.asset);
    for (uint32_t i = 0; i < a.info.vertex_count; ++i) EXPECT_EQ(keys[i], target[i * 3 + 2] / 0.5f) << i;  // z in {0, 0.5}
    desc.invert = 1;
    ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
    for (uint32_t i = 0; i < a.info.vertex_count; ++i) EXPECT_EQ(keys[i], 1.0f - target[i * 3 + 2] / 0.5f);
}

TEST(Stagger, DistanceKeysGrowWithDistance) {
    Loaded a;
    std::vector<float> keys(a.info.vertex_count);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_DISTANCE;
    desc.point[0] = -1.5f, desc.point[1] = 0.5f, desc.point[2] = 0.0f;  // vertex 1 of the Cross
    ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
    EXPECT_EQ(keys[1], 0.0f);
    const float* p = seam_asset_target_positions(a.asset);
    float far = 0;
    for (uint32_t i = 0; i < a.info.vertex_count; ++i) far = std::fmax(far, std::hypot(p[i * 3] + 1.5f, p[i * 3 + 1] - 0.5f, p[i * 3 + 2]));
    for (uint32_t i = 0; i < a.info.vertex_count; ++i)
        EXPECT_NEAR(keys[i], std::hypot(p[i * 3] + 1.5f, p[i * 3 + 1] - 0.5f, p[i * 3 + 2]) / far, 1e-6) << i;
}

TEST(Stagger, FileKeysNeedTheSection) {
    Loaded without;
    std::vector<float> keys(without.info.vertex_count, -1.0f);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_FILE;
    seam_diagnostic d;
    EXPECT_EQ(seam_stagger_keys(without.asset, &desc, keys.data(), &d), SEAM_ERROR_MISSING_SECTION);
    EXPECT_NE(std::string(d.message).find("STAG"), std::string::npos);
    IdealSeamOptions o;
    o.stagger_section = true;
    Loaded with(o);
    ASSERT_EQ(seam_stagger_keys(with.asset, &desc, keys.data(), nullptr), SEAM_OK);
    const float* stored = seam_asset_stagger_keys(with.asset);
    for (uint32_t i = 0; i < with.info.vertex_count; ++i) EXPECT_EQ(keys[i], stored[i]);
    desc.source = 99;
    EXPECT_EQ(seam_stagger_keys(with.asset, &desc, keys.data(), nullptr), SEAM_ERROR_INVALID_ARGUMENT);
}

TEST(Stagger, VertexTimesSpreadOverTheDuration) {
    seam_frame f{};
    f.stagger = 0.5f;
    f.easing = seam_easing_linear();
    for (float key : {0.0f, 0.3f, 1.0f}) {
        f.progress = 0.0f;
        EXPECT_EQ(seam_frame_vertex_t(&f, key), 0.0f);
        f.progress = 1.0f;
        EXPECT_EQ(seam_frame_vertex_t(&f, key), 1.0f) << "everyone arrives at the end";
    }
    f.progress = 0.25f;
    EXPECT_FLOAT_EQ(seam_frame_vertex_t(&f, 0.0f), 0.5f) << "key 0 starts at once and runs for 1 - stagger";
    EXPECT_EQ(seam_frame_vertex_t(&f, 1.0f), 0.0f) << "key 1 waits until progress = stagger";
    f.progress = 0.75f;
    EXPECT_FLOAT_EQ(seam_frame_vertex_t(&f, 1.0f), 0.5f);
    EXPECT_EQ(seam_frame_vertex_t(&f, 0.0f), 1.0f);
}

TEST(Interpolate, EndsAreExactAndMiddleIsTheMix) {
    for (bool quantize : {false, true}) {
        IdealSeamOptions o;
        o.quantize = quantize;
        Loaded a(o);
        const uint32_t m = a.info.vertex_count;
        const float* flat = seam_asset_flat_positions(a.asset);
        const float* target = seam_asset_target_positions(a.asset);
        std::vector<float> out(m * 3 + 1, 12345.0f);  // one guard float after the end
        seam_frame f{};
        f.easing = seam_easing_from_preset(SEAM_EASE);
        f.progress = 0.0f;
        seam_interpolate(a.asset, &f, nullptr, out.data());
        for (uint32_t i = 0; i < m * 3; ++i) ASSERT_EQ(out[i], flat[i]);
        f.progress = 1.0f;
        seam_interpolate(a.asset, &f, nullptr, out.data());
        for (uint32_t i = 0; i < m * 3; ++i) ASSERT_EQ(out[i], target[i]);
        f.progress = 0.5f;
        const float t = seam_ease(&f.easing, 0.5f);
        seam_interpolate(a.asset, &f, nullptr, out.data());
        for (uint32_t i = 0; i < m * 3; ++i) ASSERT_NEAR(out[i], flat[i] + t * (target[i] - flat[i]), 1e-6);
        EXPECT_EQ(out[m * 3], 12345.0f) << "writes exactly vertex_count * 3 floats";
    }
}

TEST(Interpolate, StaggeredMatchesThePerVertexFormula) {
    Loaded a;
    const uint32_t m = a.info.vertex_count;
    std::vector<float> keys(m), out(m * 3);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
    seam_frame f{};
    f.stagger = 0.6f;
    f.easing = seam_easing_spring(0.5f, 15.0f);
    const float* flat = seam_asset_flat_positions(a.asset);
    const float* target = seam_asset_target_positions(a.asset);
    for (float progress : {0.1f, 0.4f, 0.7f}) {
        f.progress = progress;
        seam_interpolate(a.asset, &f, keys.data(), out.data());
        int moved_low = 0, moved_high = 0;
        for (uint32_t i = 0; i < m; ++i) {
            const float local = std::fmin(std::fmax((progress - 0.6f * keys[i]) / 0.4f, 0.0f), 1.0f);
            const float t = seam_ease(&f.easing, local);
            for (int a3 = 0; a3 < 3; ++a3)
                ASSERT_NEAR(out[i * 3 + a3], flat[i * 3 + a3] * (1 - t) + target[i * 3 + a3] * t, 1e-6);
            if (t > 0) (keys[i] == 0 ? moved_low : moved_high)++;
        }
        if (progress < 0.6f) {
            EXPECT_EQ(moved_high, 0) << "the top vertices wait for the stagger";
        }
        EXPECT_GT(moved_low, 0);
    }
}

TEST(Interpolate, MixPositionsRawLoop) {
    const float a[5] = {0, 1, 2, 3, 4}, b[5] = {10, 11, 12, 13, 14};
    float out[5];
    seam_mix_positions(a, b, 5, 0.25f, out);
    for (int i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(out[i], a[i] + 2.5f);
}

TEST(Camera, StraightOnCameraPutsTheImageOnTheViewport) {
    Loaded a;
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(a.asset, &fit, nullptr), SEAM_OK);
    EXPECT_EQ(fit.axis_h, 2);
    EXPECT_NEAR(fit.pixels_per_unit, 64.0, 1e-6);
    seam_camera cam;
    seam_camera_make(&fit, nullptr, &cam);
    const float* flat = seam_asset_flat_positions(a.asset);
    const float* uv = seam_asset_uvs(a.asset);
    const float* target = seam_asset_target_positions(a.asset);
    const float* m = cam.view_projection;
    for (uint32_t i = 0; i < a.info.vertex_count; ++i) {
        const float* p = flat + i * 3;
        const float x = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
        const float y = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
        const float w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
        // UV00 is a texture coordinate (docs/format.md): UV [0, 1] spans the viewport exactly
        EXPECT_NEAR(x / w, 2 * uv[i * 2] - 1, 1e-6);
        EXPECT_NEAR(y / w, 1 - 2 * uv[i * 2 + 1], 1e-6);
        // depth: the raised target is nearer (smaller NDC z) than the flat state, and inside the clip range
        const float* q = target + i * 3;
        const float zf = m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14];
        const float zt = m[2] * q[0] + m[6] * q[1] + m[10] * q[2] + m[14];
        EXPECT_LE(zt, zf);
        EXPECT_GT(zt, -1.0f);
        EXPECT_LT(zf, 1.0f);
    }
    EXPECT_NEAR(cam.eye_dir[2], 1.0f, 1e-6) << "looking down -z at a z-up mesh";
    // Perspective equals orthographic in the image plane: the flat state lands on the same pixels.
    seam_camera_desc pd{};
    pd.perspective = 1;
    seam_camera persp;
    seam_camera_make(&fit, &pd, &persp);
    const float* q = persp.view_projection;
    for (uint32_t i = 0; i < a.info.vertex_count; ++i) {
        const float* p = flat + i * 3;
        const float w = q[3] * p[0] + q[7] * p[1] + q[11] * p[2] + q[15];
        EXPECT_NEAR((q[0] * p[0] + q[4] * p[1] + q[8] * p[2] + q[12]) / w, 2 * uv[i * 2] - 1, 1e-5);
        EXPECT_NEAR((q[1] * p[0] + q[5] * p[1] + q[9] * p[2] + q[13]) / w, 1 - 2 * uv[i * 2 + 1], 1e-5);
        const float* t = target + i * 3;
        const float wt = q[3] * t[0] + q[7] * t[1] + q[11] * t[2] + q[15];
        if (t[2] > 0) {
            EXPECT_LT(wt, w) << "raised vertices are nearer the eye (larger on screen)";
        }
    }
}

}  // namespace

namespace {

// Clip position of mesh point p under a column-major matrix.
void project(const float* m, const float* p, float out[3]) {
    const float w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
    for (int r = 0; r < 3; ++r) out[r] = (m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]) / w;
}

TEST(Camera, AspectLetterboxesZoomWidensTiltShowsTheSides) {
    Loaded a;
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(a.asset, &fit, nullptr), SEAM_OK);
    seam_camera base, wide, tall, zoomed, tilted;
    seam_camera_desc d{};
    seam_camera_make(&fit, &d, &base);
    d.aspect = 2.0f;  // viewport twice as wide as the (square) image: x shrinks by half
    seam_camera_make(&fit, &d, &wide);
    d.aspect = 0.5f;  // twice as tall: y shrinks by half
    seam_camera_make(&fit, &d, &tall);
    d.aspect = 0;
    d.zoom = 0.5f;
    seam_camera_make(&fit, &d, &zoomed);
    d.zoom = 1;
    d.tilt = 0.7f;
    seam_camera_make(&fit, &d, &tilted);
    const float* flat = seam_asset_flat_positions(a.asset);
    const float* target = seam_asset_target_positions(a.asset);
    for (uint32_t i = 0; i < a.info.vertex_count; ++i) {
        float b[3], w[3], t[3], z[3];
        project(base.view_projection, flat + i * 3, b);
        project(wide.view_projection, flat + i * 3, w);
        project(tall.view_projection, flat + i * 3, t);
        project(zoomed.view_projection, flat + i * 3, z);
        EXPECT_NEAR(w[0], b[0] * 0.5f, 1e-6);
        EXPECT_NEAR(w[1], b[1], 1e-6);
        EXPECT_NEAR(t[0], b[0], 1e-6);
        EXPECT_NEAR(t[1], b[1] * 0.5f, 1e-6);
        EXPECT_NEAR(z[0], b[0] * 0.5f, 1e-6);
    }
    // Tilted: a raised vertex (z = 0.5) and the one below it (z = 0) separate vertically on screen, and the
    // raised one moves down (towards -y in clip space): the eye moved towards the image's top edge, and the
    // faces that face up in the image become visible.
    float top[3], bottom[3];
    project(tilted.view_projection, target + 12 * 3, top);  // vertex 13 of cross.obj: (-0.5, 0.5, 0.5)
    project(tilted.view_projection, target + 0 * 3, bottom);  // vertex 1: (-0.5, 0.5, 0)
    EXPECT_NEAR(top[0], bottom[0], 1e-6);
    EXPECT_LT(top[1], bottom[1] - 0.1f);
    EXPECT_LT(top[2], bottom[2]) << "the raised vertex is nearer";
    EXPECT_GT(tilted.eye_dir[2], 0.7f);
    EXPECT_NEAR(tilted.eye_dir[1], std::sin(0.7f), 1e-5) << "the eye moved towards +y (the image's top)";
    EXPECT_NEAR(tilted.eye_dir[2], std::cos(0.7f), 1e-5);
}

}  // namespace

#include <thread>

namespace {

TEST(Threads, OneAssetManyPlayersOnManyThreads) {
    Loaded a;
    const uint32_t m = a.info.vertex_count;
    std::vector<float> keys(m);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
    // Each thread plays its own player over the shared, immutable asset; the results must equal a
    // single-threaded replay of the same player.
    auto play = [&](int seed, std::vector<float>* trace) {
        const seam_easing e = seam_easing_spring(0.3f + 0.1f * (seed % 5), 12.0f + seed);
        seam_player p;
        seam_player_init(&p, 0.2f + 0.05f * seed, &e);
        seam_player_set_stagger(&p, (seed % 2) * 0.5f);
        std::vector<float> xyz(m * 3);
        for (int frame = 0; frame < 2000; ++frame) {
            if (frame % 37 == 0) seam_player_play(&p, (frame / 37) % 2 ? SEAM_REVERSE : SEAM_FORWARD);
            seam_player_advance(&p, 1.0f / 120);
            const seam_frame f = seam_player_frame(&p);
            seam_interpolate(a.asset, &f, keys.data(), xyz.data());
            trace->push_back(xyz[(frame * 7) % (m * 3)]);
        }
    };
    std::vector<std::vector<float>> threaded(4), serial(4);
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k) threads.emplace_back(play, k, &threaded[k]);
    for (std::thread& t : threads) t.join();
    for (int k = 0; k < 4; ++k) play(k, &serial[k]);
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(threaded[k] == serial[k]) << k;
}

}  // namespace

#include "io/seam_writer.h"

namespace {

TEST(Camera, AYUpMeshIsFramedAlongY) {
    // The Cross turned Y-up (Blender's OBJ export): (x, y, z) -> (x, z, -y). The flat state lies in the
    // plane y = 0 and the prism rises along +y; the fit must find that and frame it like the Z-up one.
    const std::vector<uint8_t> zup = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    seam_asset* src = nullptr;
    ASSERT_EQ(seam_asset_load_memory(zup.data(), zup.size(), nullptr, &src, nullptr), SEAM_OK);
    seam_info info;
    seam_asset_get_info(src, &info);
    const uint32_t m = info.vertex_count;
    seamless::bake::SeamContents c;
    for (uint32_t i = 0; i < m; ++i) {
        const float* f = seam_asset_flat_positions(src) + i * 3;
        const float* t = seam_asset_target_positions(src) + i * 3;
        c.flat.insert(c.flat.end(), {f[0], f[2], -f[1]});
        c.target.insert(c.target.end(), {t[0], t[2], -t[1]});
    }
    c.uvs.assign(seam_asset_uvs(src), seam_asset_uvs(src) + m * 2);
    c.indices.assign(seam_asset_indices(src), seam_asset_indices(src) + info.triangle_count * 3);
    c.assignment.assign(seam_asset_assignment(src), seam_asset_assignment(src) + m);
    c.corners.assign(seam_asset_corners(src), seam_asset_corners(src) + info.corner_count * 2);
    c.image_width = c.image_height = 256;
    c.view = seamless::bake::legacy_view(1);
    seam_asset_free(src);
    const std::vector<uint8_t> yup = seamless::bake::encode_seam(c);
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(yup.data(), yup.size(), nullptr, &asset, nullptr), SEAM_OK);
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(asset, &fit, nullptr), SEAM_OK);
    EXPECT_EQ(fit.axis_h, 1);
    EXPECT_NEAR(fit.pixels_per_unit, 64.0, 1e-6);
    seam_camera cam;
    seam_camera_make(&fit, nullptr, &cam);
    const float* flat = seam_asset_flat_positions(asset);
    const float* target = seam_asset_target_positions(asset);
    const float* uv = seam_asset_uvs(asset);
    for (uint32_t i = 0; i < m; ++i) {
        float p[3], q[3];
        project(cam.view_projection, flat + i * 3, p);
        project(cam.view_projection, target + i * 3, q);
        EXPECT_NEAR(p[0], 2 * uv[i * 2] - 1, 1e-5);
        EXPECT_NEAR(p[1], 1 - 2 * uv[i * 2 + 1], 1e-5);
        if (target[i * 3 + 1] > 0) {
            EXPECT_LT(q[2], p[2]) << "raised (+y) vertices are nearer";
        }
    }
    EXPECT_NEAR(cam.eye_dir[1], 1.0f, 1e-6) << "looking down -y";
    std::vector<float> keys(m);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(asset, &desc, keys.data(), nullptr), SEAM_OK);
    for (uint32_t i = 0; i < m; ++i) EXPECT_EQ(keys[i], target[i * 3 + 1] / 0.5f) << "height is y for --up y";
    seam_asset_free(asset);
}

}  // namespace

namespace {

// META's view flags: a mesh seen from +X (--up x) staggers by its x, and says so in up_axis; a file with
// both the X and the Y flag is refused.
TEST(ViewAxis, AnXViewFileStaggersAlongX) {
    seamless::bake::SeamContents c;
    c.flat = {0, 0, 0, 0, 1, 0, 0, 0, 1};
    c.target = {3, 0, 0, 1, 1, 0, 2, 0, 1};  // heights along x: 3, 1, 2
    c.uvs = {0, 0, 1, 0, 0, 1};
    c.indices = {0, 1, 2};
    c.assignment = {0, 1, 2};
    c.corners = {0, 0, 255, 0, 0, 255};
    c.image_width = c.image_height = 256;
    for (int axis : {0, 1, 2}) {
        c.view = seamless::bake::legacy_view(axis);
        const std::vector<uint8_t> bytes = seamless::bake::encode_seam(c);
        seam_asset* asset = nullptr;
        ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
        seam_info info;
        seam_asset_get_info(asset, &info);
        EXPECT_EQ(info.up_axis, axis);
        EXPECT_EQ(info.up_y, axis == 1);
        seam_stagger_desc desc{};
        desc.source = SEAM_STAGGER_HEIGHT;
        float keys[3];
        ASSERT_EQ(seam_stagger_keys(asset, &desc, keys, nullptr), SEAM_OK);
        if (axis == 0) {
            EXPECT_FLOAT_EQ(keys[0], 1.0f);
            EXPECT_FLOAT_EQ(keys[1], 0.0f);
            EXPECT_FLOAT_EQ(keys[2], 0.5f);
        } else if (axis == 2) {
            EXPECT_FLOAT_EQ(keys[2], 1.0f);
        }
        seam_asset_free(asset);
    }
    // Both flags: patch META's options word (offset 56 of its payload) and fix the checksum.
    c.view = seamless::bake::legacy_view(1);
    std::vector<uint8_t> bytes = seamless::bake::encode_seam(c);
    const uint8_t tag[4] = {'M', 'E', 'T', 'A'};
    size_t at = 0;
    for (size_t k = 0; k + 4 <= bytes.size(); ++k)
        if (std::equal(tag, tag + 4, bytes.begin() + static_cast<long>(k))) at = k;
    ASSERT_GT(at, 0u);
    bytes[at + 8 + 56] |= 4;  // section header: tag, size; then the payload
    uint32_t crc = seam_crc32(0, bytes.data(), 36);
    crc = seam_crc32(crc, bytes.data() + 40, bytes.size() - 40);
    for (int k = 0; k < 4; ++k) bytes[36 + k] = static_cast<uint8_t>(crc >> (8 * k));
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d), SEAM_ERROR_MALFORMED);
    EXPECT_NE(std::string(d.message).find("both the X and the Y view flags"), std::string::npos) << d.message;
}

}  // namespace
