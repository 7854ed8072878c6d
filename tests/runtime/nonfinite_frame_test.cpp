// NaN and infinite progress and stagger through every CPU path of seamless.h (seam_ease, seam_frame_vertex_t,
// the player, seam_interpolate's unstaggered loop, its vectorised linear/smoothstep fast path and its
// generic path), against the promise of seam_frame: progress NaN and -inf count as 0, +inf as 1; stagger
// NaN and -inf as 0, +inf as 0.95. The GPU half is tests/render/exact_frames_test.cpp.
#include "seam_test_assets.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using seamless::rt_testing::cross_png;

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// The promised clamps, written out here independently of the runtime.
float promised_progress(float p) { return std::isnan(p) || p < 0 ? 0.0f : (p > 1 ? 1.0f : p); }
float promised_stagger(float s) { return std::isnan(s) || s < 0 ? 0.0f : (s > 0.95f ? 0.95f : s); }

std::vector<seam_easing> every_easing() {
    return {seam_easing_linear(), seam_easing_smoothstep(), seam_easing_from_preset(SEAM_EASE),
            seam_easing_cubic_bezier(0.3f, -0.4f, 0.7f, 1.5f), seam_easing_spring(0.4f, 16.0f), seam_easing_spring(1.0f, 9.0f)};
}

std::string describe(float progress, float stagger, const seam_easing& e) {
    return "progress " + std::to_string(progress) + " stagger " + std::to_string(stagger) + " easing " + std::to_string(e.kind);
}

TEST(NonFiniteFrames, EaseMapsNaNAndInfinitiesToTheEnds) {
    for (const seam_easing& e : every_easing()) {
        EXPECT_EQ(seam_ease(&e, kNaN), 0.0f) << e.kind;
        EXPECT_EQ(seam_ease(&e, -kInf), 0.0f) << e.kind;
        EXPECT_EQ(seam_ease(&e, kInf), 1.0f) << e.kind;
    }
}

TEST(NonFiniteFrames, TheCpuPathsGiveThePromisedPositions) {
    const std::vector<uint8_t> bytes =
        seamless::rt_testing::ideal_prism_seam(cross_png(), seamless::rt_testing::cross_mesh(), 256, seamless::rt_testing::IdealSeamOptions());
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
    seam_info info;
    seam_asset_get_info(asset, &info);
    const uint32_t m = info.vertex_count;
    const float* flat = seam_asset_flat_positions(asset);
    const float* target = seam_asset_target_positions(asset);
    std::vector<float> keys(m);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(asset, &desc, keys.data(), nullptr), SEAM_OK);
    for (const seam_easing& e : every_easing()) {
        for (float progress : {kNaN, kInf, -kInf, 0.4f}) {
            for (float stagger : {kNaN, kInf, -kInf, 0.0f, 0.5f}) {
                const std::string what = describe(progress, stagger, e);
                seam_frame frame{progress, stagger, e};
                const float p = promised_progress(progress), s = promised_stagger(stagger);
                for (const float* k : {static_cast<const float*>(nullptr), static_cast<const float*>(keys.data())}) {
                    std::vector<float> out(m * 3, kNaN);
                    seam_interpolate(asset, &frame, k, out.data());
                    for (uint32_t i = 0; i < m; ++i) {
                        const float key = k ? k[i] : 0.0f;
                        // seam_frame's formula on the promised (finite) values.
                        const float local = s > 0 ? std::fmin(std::fmax((p - s * key) / (1 - s), 0.0f), 1.0f) : p;
                        const float t = seam_ease(&e, local);
                        EXPECT_FLOAT_EQ(seam_frame_vertex_t(&frame, key), t) << what << " vertex " << i;
                        for (int a = 0; a < 3; ++a) {
                            const float v = out[i * 3 + a];
                            ASSERT_TRUE(std::isfinite(v)) << what << " vertex " << i;
                            EXPECT_NEAR(v, flat[i * 3 + a] * (1 - t) + target[i * 3 + a] * t, 1e-5f) << what << " vertex " << i;
                            if (p == 0.0f) {
                                EXPECT_EQ(v, flat[i * 3 + a]) << what << ": progress 0 is the flat state exactly";
                            }
                            if (p == 1.0f) {
                                EXPECT_EQ(v, target[i * 3 + a]) << what << ": progress 1 is the mesh exactly";
                            }
                        }
                    }
                }
            }
        }
    }
    seam_asset_free(asset);
}

TEST(NonFiniteFrames, AKeyThatIsNaNCountsAsStartingAtOnce) {
    for (const seam_easing& e : every_easing()) {
        seam_frame frame{0.5f, 0.5f, e};
        const float t = seam_frame_vertex_t(&frame, kNaN);
        EXPECT_TRUE(std::isfinite(t)) << e.kind;
        EXPECT_EQ(t, seam_ease(&e, 0.0f)) << e.kind;
    }
}

TEST(NonFiniteFrames, ThePlayerClampsWhatItIsGiven) {
    seam_player player;
    seam_player_init(&player, 1.0f, nullptr);
    seam_player_seek(&player, kNaN);
    EXPECT_EQ(player.progress, 0.0f);
    seam_player_seek(&player, kInf);
    EXPECT_EQ(player.progress, 1.0f);
    seam_player_seek(&player, -kInf);
    EXPECT_EQ(player.progress, 0.0f);
    seam_player_set_stagger(&player, kNaN);
    EXPECT_EQ(player.stagger, 0.0f);
    seam_player_set_stagger(&player, kInf);
    EXPECT_EQ(player.stagger, 0.95f);
    seam_player_set_stagger(&player, -kInf);
    EXPECT_EQ(player.stagger, 0.0f);
    seam_player_play(&player, SEAM_FORWARD);
    EXPECT_EQ(seam_player_advance(&player, kNaN), 1);  // no step, still on its way
    EXPECT_EQ(player.progress, 0.0f);
    EXPECT_EQ(seam_player_advance(&player, -kInf), 1);
    EXPECT_EQ(player.progress, 0.0f);
    EXPECT_EQ(seam_player_advance(&player, kInf), 0);  // arrives at once
    EXPECT_EQ(player.progress, 1.0f);
    EXPECT_EQ(seam_player_value(&player), 1.0f);
}

}  // namespace
