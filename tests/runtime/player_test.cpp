// The player (seamless.h, seam_player_*): duration, advance, reverse mid-way without a jump, seek.
#include "seamless/seamless.h"
#include "seamless/seamless.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Player, AdvanceReportsMotionUntilTheEnd) {
    seam_player p;
    seam_player_init(&p, 0.5f, nullptr);
    EXPECT_EQ(seam_player_advance(&p, 0.1f), 0) << "a new player is paused";
    EXPECT_EQ(p.progress, 0.0f);
    seam_player_play(&p, SEAM_FORWARD);
    int moving_steps = 0;
    while (seam_player_advance(&p, 0.1f)) ++moving_steps;
    EXPECT_EQ(moving_steps, 4) << "0.5 s at 0.1 s per step: 4 steps still moving, the 5th arrives";
    EXPECT_EQ(p.progress, 1.0f);
    EXPECT_EQ(p.direction, SEAM_PAUSED);
    EXPECT_EQ(seam_player_advance(&p, 0.1f), 0);
    EXPECT_EQ(seam_player_value(&p), 1.0f);
}

TEST(Player, ReverseMidwayContinuesWithoutAJump) {
    const seam_easing e = seam_easing_from_preset(SEAM_EASE_IN_OUT);
    seam_player p;
    seam_player_init(&p, 1.0f, &e);
    seam_player_play(&p, SEAM_FORWARD);
    const float dt = 1.0f / 60.0f;
    for (int i = 0; i < 20; ++i) seam_player_advance(&p, dt);
    const float before = seam_player_value(&p), progress = p.progress;
    seam_player_play(&p, SEAM_REVERSE);
    EXPECT_EQ(p.progress, progress) << "reversing does not move the player";
    EXPECT_EQ(seam_player_value(&p), before);
    // Every following frame moves by at most what one frame can move (the largest slope of ease-in-out is 1.5).
    float previous = before;
    int frames = 0;
    while (seam_player_advance(&p, dt)) {
        const float v = seam_player_value(&p);
        EXPECT_LE(std::fabs(v - previous), 1.6f * dt);
        EXPECT_LT(v, previous + 1e-7f) << "now moving back";
        previous = v;
        ++frames;
    }
    EXPECT_EQ(p.progress, 0.0f);
    EXPECT_NEAR(frames, 19, 1) << "it takes as long to go back as it took to get there";
}

TEST(Player, SeekKeepsDirectionAndClamps) {
    seam_player p;
    seam_player_init(&p, 2.0f, nullptr);
    seam_player_play(&p, SEAM_REVERSE);
    seam_player_seek(&p, 0.75f);
    EXPECT_EQ(p.progress, 0.75f);
    EXPECT_EQ(p.direction, SEAM_REVERSE);
    EXPECT_EQ(seam_player_advance(&p, 0.5f), 1);
    EXPECT_FLOAT_EQ(p.progress, 0.5f);
    seam_player_seek(&p, 3.0f);
    EXPECT_EQ(p.progress, 1.0f);
    seam_player_seek(&p, -1.0f);
    EXPECT_EQ(p.progress, 0.0f);
}

TEST(Player, BadTimeStepsDoNotMoveIt) {
    seam_player p;
    seam_player_init(&p, 1.0f, nullptr);
    seam_player_play(&p, SEAM_FORWARD);
    EXPECT_EQ(seam_player_advance(&p, -1.0f), 1);
    EXPECT_EQ(seam_player_advance(&p, NAN), 1);
    EXPECT_EQ(p.progress, 0.0f);
    EXPECT_EQ(seam_player_advance(&p, 100.0f), 0) << "a long frame lands on the end";
    EXPECT_EQ(p.progress, 1.0f);
}

TEST(Player, FrameCarriesEasingAndStagger) {
    const seam_easing e = seam_easing_smoothstep();
    seam_player p;
    seam_player_init(&p, 1.0f, &e);
    seam_player_set_stagger(&p, 2.0f);
    EXPECT_EQ(p.stagger, 0.95f) << "clamped";
    seam_player_seek(&p, 0.25f);
    const seam_frame f = seam_player_frame(&p);
    EXPECT_EQ(f.progress, 0.25f);
    EXPECT_EQ(f.stagger, 0.95f);
    EXPECT_EQ(f.easing.kind, SEAM_EASING_SMOOTHSTEP);
}

TEST(Player, CppWrapper) {
    seamless::Player p(1.0f, seam_easing_linear());
    p.play();
    EXPECT_TRUE(p.advance(0.25f));
    EXPECT_FLOAT_EQ(p.value(), 0.25f);
    p.reverse();
    EXPECT_FALSE(p.advance(0.5f));
    EXPECT_EQ(p.progress(), 0.0f);
}

}  // namespace

namespace {

TEST(Player, NanNeverReachesTheValue) {
    seam_player p;
    seam_player_init(&p, 1.0f, nullptr);
    seam_player_seek(&p, NAN);
    EXPECT_EQ(p.progress, 0.0f);
    seam_player_set_stagger(&p, NAN);
    EXPECT_EQ(p.stagger, 0.0f);
    const seam_easing e = seam_easing_from_preset(SEAM_EASE);
    EXPECT_EQ(seam_ease(&e, NAN), 0.0f);
    seam_frame f{};
    f.progress = 0.5f;
    f.stagger = 7.0f;  // filled by hand, out of range: clamped to 0.95 as the renderer does
    EXPECT_EQ(seam_frame_vertex_t(&f, 1.0f), 0.0f);
    f.progress = 1.0f;
    EXPECT_EQ(seam_frame_vertex_t(&f, 1.0f), 1.0f);
}

}  // namespace
