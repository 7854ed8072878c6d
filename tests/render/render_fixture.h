// render_fixture.h: one real Mesa EGL context per test suite. A render test that cannot get a context
// FAILS (it is never skipped): these tests exist to prove the GLES path on a real driver.
#pragma once

#include "seamless/seamless.h"
#include "seamless_platform/headless_gl.h"

#include <gtest/gtest.h>

#include <GLES3/gl3.h>

#include <memory>
#include <string>
#include <vector>

namespace seamless::render_testing {

class RenderTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        context_ = platform::HeadlessContext::create(&context_error_);
    }
    static void TearDownTestSuite() { context_.reset(); }
    void SetUp() override {
        ASSERT_TRUE(context_) << "no headless GLES context: " << context_error_;
        ASSERT_TRUE(context_->make_current());
    }

public:
    // Draws `frame` with `renderer` into a fresh width x height target cleared to `clear`, returns RGBA rows
    // top first.
    static std::vector<uint8_t> draw(seam_renderer* renderer, const seam_frame& frame, const seam_camera& camera,
                                     int width, int height, const float clear[4]) {
        std::string error;
        auto target = platform::OffscreenTarget::create(width, height, &error);
        EXPECT_TRUE(target) << error;
        if (!target) return {};
        target->clear(clear[0], clear[1], clear[2], clear[3]);
        EXPECT_EQ(seam_renderer_draw(renderer, &frame, &camera), SEAM_OK);
        std::vector<uint8_t> pixels;
        target->read_rgba(&pixels);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return pixels;
    }

protected:
    static std::unique_ptr<platform::HeadlessContext> context_;
    static std::string context_error_;
};

inline std::unique_ptr<platform::HeadlessContext> RenderTest::context_;
inline std::string RenderTest::context_error_;

}  // namespace seamless::render_testing
