// The preview's camera (platform/preview.h, preview_camera) through real Mesa EGL: at t = 1 a mesh deep along
// the view axis fits inside the frame, centred (seam_camera_fit_centred), and t = 0 is still the image,
// straight on.
#include "prism_case.h"
#include "render_fixture.h"
#include "seam_test_assets.h"
#include "test_dir.h"
#include "seamless_platform/preview.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace seamless::render_testing;
using seamless::platform::PreviewOptions;
using seamless::platform::PreviewRenderer;

constexpr int kSize = 128;

// A square column, 40 px (0.625 units) wide in a 128-px image and 3 units tall: seen from its top and
// tilted by the preview's 0.6 rad, its top end swings far below the image's edge.
struct Column {
    seamless::testing::PrismCase prism;
    std::vector<uint8_t> bytes;
    seam_asset* asset = nullptr;
    Column() {
        const std::string dir = seamless::testing::fresh_test_dir("preview_fit", /*remove_at_exit=*/true).string();
        const std::vector<seamless::testing::Point2> square = {{44, 44}, {84, 44}, {84, 84}, {44, 84}};
        prism = seamless::testing::write_prism_case(square, kSize, 3.0, dir, "column");
        bytes = seamless::rt_testing::ideal_prism_seam(prism.image_path, prism.mesh, kSize, {});
        seam_diagnostic d;
        EXPECT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d), SEAM_OK) << d.message;
    }
    ~Column() { seam_asset_free(asset); }
};

// How many pixels of the frame's outermost rows and columns differ from `background`.
int border_pixels_unlike(const std::vector<uint8_t>& rgba, int w, int h, const uint8_t background[4]) {
    int count = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if ((y == 0 || y == h - 1 || x == 0 || x == w - 1) && memcmp(&rgba[(static_cast<size_t>(y) * w + x) * 4], background, 4) != 0)
                ++count;
    return count;
}

// The lowest row (0 = top) with a pixel unlike `background`, or -1.
int lowest_drawn_row(const std::vector<uint8_t>& rgba, int w, int h, const uint8_t background[4]) {
    for (int y = h - 1; y >= 0; --y)
        for (int x = 0; x < w; ++x)
            if (memcmp(&rgba[(static_cast<size_t>(y) * w + x) * 4], background, 4) != 0) return y;
    return -1;
}

// The highest row (0 = top) with a pixel unlike `background`, or h.
int highest_drawn_row(const std::vector<uint8_t>& rgba, int w, int h, const uint8_t background[4]) {
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (memcmp(&rgba[(static_cast<size_t>(y) * w + x) * 4], background, 4) != 0) return y;
    return h;
}

class PreviewFit : public RenderTest {};

TEST_F(PreviewFit, AColumnSeenFromItsTopStaysInsideTheFrameAtTheEnd) {
    Column column;
    ASSERT_TRUE(column.asset);
    PreviewOptions options;  // the defaults seamless-play and seamless-bake --preview use
    options.width = options.height = kSize;
    PreviewRenderer preview;
    std::string error;
    ASSERT_TRUE(preview.init(column.asset, options, &error)) << error;
    const uint8_t* background = preview.options().background;

    // The case is one the fixed widening cannot frame: tilted 0.6 rad at zoom 1 - zoom_out, the column
    // runs off the bottom.
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(column.asset, &fit, nullptr), SEAM_OK);
    {
        seam_renderer_options ro{};
        ro.flags = options.render_flags;
        seam_renderer* renderer = nullptr;
        ASSERT_EQ(seam_renderer_create(column.asset, &ro, &renderer, nullptr), SEAM_OK);
        seam_camera_desc fixed{};
        fixed.tilt = options.tilt;
        fixed.zoom = 1.0f - options.zoom_out;
        seam_camera camera;
        seam_camera_make(&fit, &fixed, &camera);
        const float clear[4] = {background[0] / 255.0f, background[1] / 255.0f, background[2] / 255.0f, background[3] / 255.0f};
        seam_frame end{};
        end.progress = 1;
        const std::vector<uint8_t> cut = draw(renderer, end, camera, kSize, kSize, clear);
        seam_renderer_destroy(renderer);
        EXPECT_GT(border_pixels_unlike(cut, kSize, kSize, background), 10) << "a fixed zoom of 0.8 cuts the column off";
    }

    std::vector<uint8_t> last;
    ASSERT_TRUE(preview.render(1.0f, &last, &error)) << error;
    EXPECT_EQ(border_pixels_unlike(last, kSize, kSize, background), 0) << "no mesh pixel on the frame's border at t = 1";
    const int lowest = lowest_drawn_row(last, kSize, kSize, background);
    EXPECT_GE(lowest, kSize * 9 / 10) << "fitted, not shrunk: the column's end is near the bottom edge";
    // Centred: tilted, the column moves down, and a fit about the image's centre left the top empty.
    EXPECT_LE(std::abs(highest_drawn_row(last, kSize, kSize, background) - (kSize - 1 - lowest)), 2) << "centred at t = 1";
    for (float t : {0.25f, 0.5f, 0.75f}) {
        std::vector<uint8_t> between;
        ASSERT_TRUE(preview.render(t, &between, &error)) << error;
        EXPECT_EQ(border_pixels_unlike(between, kSize, kSize, background), 0) << "t = " << t;
    }

    // t = 0 is the image, straight on: the camera is seam_camera_make's default for the frame's aspect, and
    // every pixel of the drawn square is the image's.
    seam_camera_desc straight{};
    straight.aspect = 1;
    seam_camera expected, first_camera = seamless::platform::preview_camera(fit, seamless::platform::target_box(column.asset), options, 0.0f);
    seam_camera_make(&fit, &straight, &expected);
    EXPECT_EQ(memcmp(expected.view_projection, first_camera.view_projection, sizeof expected.view_projection), 0);
    std::vector<uint8_t> first, image;
    ASSERT_TRUE(preview.render(0.0f, &first, &error)) << error;
    int w = 0, h = 0;
    ASSERT_TRUE(seamless::platform::read_image_rgba(column.prism.image_path, &w, &h, &image, &error)) << error;
    ASSERT_EQ(w, kSize);
    int compared = 0, worst = 0;
    for (int y = 45; y < 83; ++y)  // inside the square (44..84), away from its anti-aliased edge
        for (int x = 45; x < 83; ++x) {
            for (int c = 0; c < 4; ++c) {
                const size_t i = (static_cast<size_t>(y) * kSize + x) * 4 + c;
                worst = std::max(worst, std::abs(first[i] - image[i]));
            }
            ++compared;
        }
    EXPECT_EQ(compared, 38 * 38);
    EXPECT_LE(worst, 1) << "t = 0 shows the image's pixels";
    EXPECT_EQ(border_pixels_unlike(first, kSize, kSize, background), 0);
}

}  // namespace
