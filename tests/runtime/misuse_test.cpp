// A caller's bugs at the runtime's C boundary (seamless.h, "Contracts"): every GL-free function called for
// real with NULL for each required pointer returns SEAM_ERROR_INVALID_ARGUMENT or its documented safe value,
// in the build the tests run (Release: NDEBUG, where an assert was no protection); and easings filled by
// hand with any bits ease to a finite value in [-8, 8]. The renderer's half is tests/render/misuse_test.cpp.
#include "seam_samples.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

struct Asset {
    std::vector<uint8_t> bytes = seamless::bake::encode_seam(seamless::testing::quad_contents());
    seam_asset* asset = nullptr;
    Asset() { EXPECT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK); }
    ~Asset() { seam_asset_free(asset); }
};

TEST(Misuse, TheReaderRefusesNullArguments) {
    const Asset a;
    seam_asset* out = reinterpret_cast<seam_asset*>(1);
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_memory(nullptr, 10, nullptr, &out, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(out, nullptr);
    EXPECT_STREQ(d.message, "seam_asset_load_memory: data is NULL");
    EXPECT_EQ(seam_asset_load_memory(nullptr, 0, nullptr, &out, nullptr), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(seam_asset_load_memory(a.bytes.data(), a.bytes.size(), nullptr, nullptr, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_asset_load_memory: out is NULL");
    out = reinterpret_cast<seam_asset*>(1);
    EXPECT_EQ(seam_asset_load_file(nullptr, nullptr, &out, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(out, nullptr);
    EXPECT_STREQ(d.message, "seam_asset_load_file: path is NULL");
    EXPECT_EQ(seam_asset_load_file("/nonexistent.seam", nullptr, nullptr, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_asset_load_file: out is NULL");

    seam_info info;
    std::memset(&info, 0xAB, sizeof info);
    seam_asset_get_info(nullptr, &info);
    EXPECT_EQ(info.vertex_count, 0u);
    EXPECT_EQ(info.image_width, 0u);
    seam_asset_get_info(a.asset, nullptr);  // nothing to write
    EXPECT_EQ(seam_asset_flat_positions(nullptr), nullptr);
    EXPECT_EQ(seam_asset_target_positions(nullptr), nullptr);
    EXPECT_EQ(seam_asset_uvs(nullptr), nullptr);
    EXPECT_EQ(seam_asset_indices(nullptr), nullptr);
    EXPECT_EQ(seam_asset_assignment(nullptr), nullptr);
    EXPECT_EQ(seam_asset_corners(nullptr), nullptr);
    EXPECT_EQ(seam_asset_stagger_keys(nullptr), nullptr);
    size_t size = 99;
    EXPECT_EQ(seam_asset_image(nullptr, &size), nullptr);
    EXPECT_EQ(size, 0u);
    EXPECT_EQ(seam_asset_image(nullptr, nullptr), nullptr);
    seam_asset_free(nullptr);
    EXPECT_EQ(seam_crc32(0x1234u, nullptr, 100), 0x1234u);
}

TEST(Misuse, StaggerAndTheCpuPathRefuseNullArguments) {
    const Asset a;
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    std::vector<float> keys(4, -1.0f);
    seam_diagnostic d;
    EXPECT_EQ(seam_stagger_keys(nullptr, &desc, keys.data(), &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_stagger_keys: asset is NULL");
    EXPECT_EQ(seam_stagger_keys(a.asset, nullptr, keys.data(), &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_stagger_keys: desc is NULL");
    EXPECT_EQ(seam_stagger_keys(a.asset, &desc, nullptr, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_stagger_keys: out_keys is NULL");
    EXPECT_EQ(keys, std::vector<float>(4, -1.0f)) << "nothing written";

    const seam_frame frame = {0.5f, 0.0f, seam_easing_linear()};
    std::vector<float> xyz(12, -7.0f);
    seam_interpolate(nullptr, &frame, nullptr, xyz.data());
    seam_interpolate(a.asset, nullptr, nullptr, xyz.data());
    seam_interpolate(a.asset, &frame, nullptr, nullptr);
    EXPECT_EQ(xyz, std::vector<float>(12, -7.0f)) << "nothing written";
    seam_mix_positions(nullptr, xyz.data(), 12, 0.5f, xyz.data());
    seam_mix_positions(xyz.data(), nullptr, 12, 0.5f, xyz.data());
    const std::vector<float> flat(12, 1.0f);
    seam_mix_positions(flat.data(), flat.data(), 12, 0.5f, nullptr);
    EXPECT_EQ(xyz, std::vector<float>(12, -7.0f));
    seam_interpolate(a.asset, &frame, nullptr, xyz.data());  // and the real call still works
    EXPECT_NE(xyz, std::vector<float>(12, -7.0f));
}

TEST(Misuse, ThePlayerAndTheEasingTakeNull) {
    seam_player_init(nullptr, 1.0f, nullptr);
    seam_player_set_stagger(nullptr, 0.5f);
    seam_player_play(nullptr, SEAM_FORWARD);
    seam_player_seek(nullptr, 0.5f);
    EXPECT_EQ(seam_player_advance(nullptr, 0.1f), 0);
    EXPECT_EQ(seam_player_value(nullptr), 0.0f);
    const seam_frame zero = seam_player_frame(nullptr);
    EXPECT_EQ(zero.progress, 0.0f);
    EXPECT_EQ(zero.stagger, 0.0f);
    EXPECT_EQ(zero.easing.kind, SEAM_EASING_LINEAR);
    EXPECT_EQ(seam_ease(nullptr, 0.25f), 0.25f) << "NULL easing is linear";
    EXPECT_EQ(seam_ease(nullptr, kNaN), 0.0f);
    EXPECT_EQ(seam_frame_vertex_t(nullptr, 0.5f), 0.0f);
}

// A zero, negative or NaN duration takes no time (a division by it made progress NaN or infinite), and a
// direction other than the three is a pause.
TEST(Misuse, APlayerWithoutADurationArrivesAtOnce) {
    for (float duration : {0.0f, -1.0f, kNaN, -kInf}) {
        seam_player p;
        seam_player_init(&p, duration, nullptr);
        seam_player_play(&p, SEAM_FORWARD);
        EXPECT_EQ(seam_player_advance(&p, 0.0f), 0) << duration;
        EXPECT_EQ(p.progress, 1.0f) << duration;
        seam_player_play(&p, SEAM_REVERSE);
        EXPECT_EQ(seam_player_advance(&p, 0.016f), 0) << duration;
        EXPECT_EQ(p.progress, 0.0f) << duration;
    }
    seam_player p;
    seam_player_init(&p, kInf, nullptr);
    seam_player_play(&p, SEAM_FORWARD);
    EXPECT_EQ(seam_player_advance(&p, kInf), 1);  // inf / inf: no step
    EXPECT_EQ(p.progress, 0.0f);
    seam_player_play(&p, 7);
    EXPECT_EQ(p.direction, SEAM_PAUSED);
    p.direction = 7;  // by hand
    p.progress = kNaN;
    EXPECT_EQ(seam_player_advance(&p, 0.1f), 0);
    EXPECT_EQ(seam_player_value(&p), 0.0f);
}

TEST(Misuse, TheCameraTakesNull) {
    const Asset a;
    seam_image_fit fit;
    seam_diagnostic d;
    EXPECT_EQ(seam_image_fit_compute(nullptr, &fit, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_image_fit_compute: asset is NULL");
    EXPECT_EQ(seam_image_fit_compute(a.asset, nullptr, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_image_fit_compute: out is NULL");
    ASSERT_EQ(seam_image_fit_compute(a.asset, &fit, nullptr), SEAM_OK);

    seam_camera cam;
    std::memset(&cam, 0xAB, sizeof cam);
    seam_camera_make(nullptr, nullptr, &cam);
    for (int i = 0; i < 16; ++i) EXPECT_EQ(cam.view_projection[i], i % 5 == 0 ? 1.0f : 0.0f) << i;
    EXPECT_EQ(cam.eye_dir[2], 1.0f);
    EXPECT_EQ(cam.light_dir[2], 1.0f);
    seam_camera_make(&fit, nullptr, nullptr);
    const float lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    EXPECT_EQ(seam_camera_fit_zoom(nullptr, nullptr, nullptr, nullptr), 1.0f);
    EXPECT_EQ(seam_camera_fit_zoom(&fit, nullptr, lo, nullptr), 1.0f);
    EXPECT_EQ(seam_camera_fit_zoom(&fit, nullptr, nullptr, hi), 1.0f);
    float zoom = 5, pan[2] = {5, 5};
    seam_camera_fit_centred(nullptr, nullptr, nullptr, nullptr, &zoom, pan);
    EXPECT_EQ(zoom, 1.0f);
    EXPECT_EQ(pan[0], 0.0f);
    EXPECT_EQ(pan[1], 0.0f);
    zoom = 5;
    seam_camera_fit_centred(&fit, nullptr, lo, nullptr, &zoom, pan);
    EXPECT_EQ(zoom, 1.0f);
    seam_camera_fit_centred(&fit, nullptr, nullptr, nullptr, nullptr, pan);
    seam_camera_fit_centred(&fit, nullptr, nullptr, nullptr, &zoom, nullptr);
    seam_camera_pan(nullptr, 0.5f, 0.5f);
}

// ---- easings filled by hand ----

// Hostile float values: NaN (quiet, signalling, negative), infinities, the extremes of float, subnormals,
// zero of both signs, and ordinary values in and out of every range.
std::vector<float> hostile_floats() {
    std::vector<float> v = {kNaN, -kNaN, std::numeric_limits<float>::signaling_NaN(), kInf, -kInf,
                            std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::min(), std::numeric_limits<float>::denorm_min(),
                            -std::numeric_limits<float>::denorm_min(), 0.0f, -0.0f, 1e-30f, 1e30f, -1e30f};
    for (float x : {-1000.0f, -9.0f, -8.0f, -2.0f, -1.0f, -0.5f, 0.04f, 0.05f, 0.3f, 0.5f, 0.999f, 1.0f, 1.0001f,
                    1.5f, 2.0f, 8.0f, 9.0f, 999.0f, 1000.0f, 1001.0f, 1e6f})
        v.push_back(x);
    return v;
}

std::vector<float> progress_values() {
    std::vector<float> x = {kNaN, -kInf, kInf, -1.0f, 0.0f, 1e-7f, 1.0f, 2.0f};
    for (int i = 1; i < 64; ++i) x.push_back(static_cast<float>(i) / 64.0f);
    return x;
}

// Every kind (and unknown ones) with every pair of hostile values in the parameters it reads: seam_ease is
// finite and within [-8, 8], and exactly 0 and 1 at the ends. Before, a spring {0, 0} or a bezier with a NaN
// gave NaN.
TEST(HandFilledEasing, EveryBitPatternEasesToAFiniteValueInRange) {
    const std::vector<float> values = hostile_floats(), xs = progress_values();
    size_t evaluated = 0;
    for (int32_t kind : {0, 1, 2, 3, 4, -1, 1000, INT32_MIN, INT32_MAX}) {
        for (float a : values)
            for (float b : values) {
                // bezier: (x1, y1) = (a, b) and (x2, y2) = (b, a); spring: (zeta, omega) = (a, b).
                const seam_easing e = {kind, {a, b, b, a}};
                for (float x : xs) {
                    const float y = seam_ease(&e, x);
                    ASSERT_TRUE(std::isfinite(y) && y >= -8.0f && y <= 8.0f)
                        << "kind " << kind << " params " << a << ", " << b << " x " << x << ": " << y;
                    ++evaluated;
                }
                ASSERT_EQ(seam_ease(&e, 0.0f), 0.0f);
                ASSERT_EQ(seam_ease(&e, 1.0f), 1.0f);
            }
    }
    EXPECT_GT(evaluated, 500000u);
    // Raw bit patterns, too: every parameter's exponent and mantissa edges.
    uint32_t state = 12345;
    for (int i = 0; i < 200000; ++i) {
        seam_easing e;
        state = state * 1664525u + 1013904223u;
        e.kind = static_cast<int32_t>(state % 6);
        for (float& p : e.params) {
            state = state * 1664525u + 1013904223u;
            std::memcpy(&p, &state, sizeof p);
        }
        const float y = seam_ease(&e, static_cast<float>(i % 97) / 96.0f);
        ASSERT_TRUE(std::isfinite(y) && y >= -8.0f && y <= 8.0f) << i;
    }
}

// What a hand-filled easing counts as: the clamps seamless.h states, the same the constructors apply.
TEST(HandFilledEasing, ParametersCountAsTheirClamps) {
    const struct {
        seam_easing by_hand, counts_as;
    } cases[] = {
        {{SEAM_EASING_SPRING, {0, 0, 0, 0}}, {SEAM_EASING_SPRING, {0.05f, 1, 0, 0}}},
        {{SEAM_EASING_SPRING, {kNaN, kNaN, kNaN, kNaN}}, {SEAM_EASING_SPRING, {1, 1, 0, 0}}},
        {{SEAM_EASING_SPRING, {-kInf, kInf, 0, 0}}, {SEAM_EASING_SPRING, {0.05f, 1000, 0, 0}}},
        {{SEAM_EASING_CUBIC_BEZIER, {kNaN, 20, 2, -kInf}}, {SEAM_EASING_CUBIC_BEZIER, {0, 8, 1, -8}}},
        {{SEAM_EASING_CUBIC_BEZIER, {-1, kNaN, kInf, kNaN}}, {SEAM_EASING_CUBIC_BEZIER, {0, 0, 1, 0}}},
        {{99, {kNaN, kNaN, kNaN, kNaN}}, {SEAM_EASING_LINEAR, {0, 0, 0, 0}}},
        {{SEAM_EASING_SMOOTHSTEP, {kNaN, kInf, 1, 2}}, {SEAM_EASING_SMOOTHSTEP, {0, 0, 0, 0}}},
    };
    for (const auto& c : cases) {
        for (float x : progress_values()) {
            const float y = seam_ease(&c.by_hand, x);
            EXPECT_EQ(y, seam_ease(&c.counts_as, x)) << "kind " << c.by_hand.kind << " x " << x;
            EXPECT_TRUE(std::isfinite(y));
        }
    }
    // The constructors give the same numbers.
    const seam_easing spring = seam_easing_spring(0, 0), bezier = seam_easing_cubic_bezier(kNaN, 20, 2, -kInf);
    EXPECT_EQ(spring.params[0], 0.05f);
    EXPECT_EQ(spring.params[1], 1.0f);
    EXPECT_EQ(seam_easing_spring(kNaN, kInf).params[0], 1.0f);
    EXPECT_EQ(seam_easing_spring(kNaN, kInf).params[1], 1000.0f);
    const float expected_bezier[4] = {0, 8, 1, -8};
    for (int i = 0; i < 4; ++i) EXPECT_EQ(bezier.params[i], expected_bezier[i]) << i;
    // An unknown preset (legal in C, where the enum is an int: runtime.c99_header calls it) gives linear.
}

}  // namespace
