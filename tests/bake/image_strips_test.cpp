// load_image's compositing and image_foreground's mask are made strip by strip of rows, so that a large
// image needs no full-sized float temporaries. These tests draw images of several strips, with shapes and
// anti-aliased edges across the strips' boundaries, and compare both against the same rules applied to the
// whole image at once (docs/vap.md, "The foreground F"; offline_tool/README.md, transparent images).
#include "corners/foreground.h"
#include "corners/image_corners.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace seamless;

// 1,500 x 1,400 pixels: a little over two strips of a million pixels, so that two boundaries fall inside.
constexpr int kWidth = 1500, kHeight = 1400;
static_assert(kWidth * kHeight > 2 * bake::kImageStripPixels, "the image must span more than two strips");

cv::Mat drawn(int type, const cv::Scalar& background, const cv::Scalar& ink) {
    cv::Mat image(kHeight, kWidth, type, background);
    std::mt19937 random(7);
    for (int k = 0; k < 40; ++k) {  // anti-aliased discs and slanted bars, many across rows 699-700 and 1398-1399
        const cv::Point centre(static_cast<int>(random() % kWidth), 600 + static_cast<int>(random() % 800));
        cv::circle(image, centre, 20 + static_cast<int>(random() % 90), ink, cv::FILLED, cv::LINE_AA);
        const cv::Point from(static_cast<int>(random() % kWidth), static_cast<int>(random() % kHeight));
        cv::line(image, from, from + cv::Point(300, 500), ink * 0.6, 9, cv::LINE_AA);
    }
    // A staircase of soft horizontal edges, one every third column, a row lower each time from row 550:
    // above each step a pixel of a third ink, below it full ink, around it background, so that whatever
    // rows a strip ends on (here), some pixel there has its 3 x 3 maximum in the next strip.
    const cv::Scalar third = background + (ink - background) / 3;
    for (int j = 0; 3 * j + 2 < kWidth; ++j) {
        const int x = 3 * j + 1, step = 550 + j;
        image(cv::Rect(x - 1, step - 1, 3, 4)).setTo(background);
        image(cv::Rect(x, step, 1, 1)).setTo(third);
        image(cv::Rect(x, step + 1, 1, 2)).setTo(ink);
    }
    return image;
}

std::string written(const cv::Mat& image, const std::string& name) {
    const fs::path path = fs::temp_directory_path() / ("seamless_strips_" + std::to_string(::getpid()) + "_" + name + ".png");
    EXPECT_TRUE(cv::imwrite(path.string(), image));
    return path.string();
}

// The colour rule on the whole image at once.
cv::Mat whole_image_mask(const cv::Mat& bgr, const cv::Vec3b& background) {
    cv::Mat difference, local, mask;
    cv::absdiff(bgr, cv::Scalar(background[0], background[1], background[2]), difference);
    std::vector<cv::Mat> planes;
    cv::split(difference, planes);
    cv::Mat largest = cv::max(cv::max(planes[0], planes[1]), planes[2]);
    cv::dilate(largest, local, cv::Mat::ones(3, 3, CV_8U));
    cv::Mat largest_f, local_f;
    largest.convertTo(largest_f, CV_32F);
    local.convertTo(local_f, CV_32F);
    mask = largest_f / cv::max(local_f, 1.0f);
    double most = 0;
    cv::minMaxLoc(largest, nullptr, &most);
    mask.setTo(0.0f, largest <= bake::background_tolerance(static_cast<int>(most)));
    return mask;
}

std::vector<uint8_t> on_the_grid(const cv::Mat& mask, int grid_size) {
    const bake::GridSize grid = bake::working_grid(mask.cols, mask.rows, grid_size);
    cv::Mat resized;
    cv::resize(mask, resized, cv::Size(grid.width, grid.height), 0, 0, cv::INTER_AREA);
    std::vector<uint8_t> foreground;
    for (int y = 0; y < resized.rows; ++y)
        for (int x = 0; x < resized.cols; ++x) foreground.push_back(resized.at<float>(y, x) >= 0.5f);
    return foreground;
}

TEST(ImageStrips, TheColourRuleGivesTheWholeImagesMask) {
    for (const int type : {CV_8UC3, CV_8UC1}) {
        const cv::Mat image = drawn(type, cv::Scalar::all(235), cv::Scalar(30, 90, 160));
        const std::string path = written(image, type == CV_8UC3 ? "rgb" : "grey");
        const bake::LoadedImage loaded = bake::load_image(path);
        for (const int grid_size : {512, 4096}) {  // a reduced grid, and the image's own size
            const bake::Foreground foreground = bake::image_foreground(loaded, grid_size);
            EXPECT_EQ(foreground.background, (std::array<uint8_t, 3>{235, 235, 235}));
            cv::Mat bgr;
            if (type == CV_8UC1) cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR); else bgr = image;
            const cv::Vec3b background(foreground.background[0], foreground.background[1], foreground.background[2]);
            const std::vector<uint8_t> want = on_the_grid(whole_image_mask(bgr, background), grid_size);
            ASSERT_EQ(foreground.target.foreground.size(), want.size());
            EXPECT_TRUE(foreground.target.foreground == want) << (type == CV_8UC3 ? "RGB" : "grey") << ", grid " << grid_size;
            EXPECT_GT(std::count(want.begin(), want.end(), 1), 1000) << "the drawing has a foreground";
            // The PSNR's colour: the image itself on the grid.
            const cv::Mat grid_colour(foreground.target.height, foreground.target.width, CV_8UC3,
                                      const_cast<uint8_t*>(foreground.colour.data()));
            cv::Mat colour;
            cv::resize(bgr, colour, grid_colour.size(), 0, 0, cv::INTER_AREA);
            EXPECT_EQ(cv::norm(colour, grid_colour, cv::NORM_INF), 0.0);
        }
        fs::remove(path);
    }
}

TEST(ImageStrips, TransparentImagesCompositeAsAWhole) {
    // Ink on transparent pixels whose colour is white: composited over black (the ink is light) or white.
    for (const cv::Scalar& ink : {cv::Scalar(40, 60, 90, 255), cv::Scalar(230, 210, 250, 255)}) {
        const cv::Mat image = drawn(CV_8UC4, cv::Scalar(255, 255, 255, 0), ink);
        const std::string path = written(image, "rgba");
        const bake::LoadedImage loaded = bake::load_image(path);
        std::vector<cv::Mat> planes;
        cv::split(image, planes);
        cv::Mat colour, luminance, alpha_f, luminance_f, colour_f, alpha3_f, grey, composited;
        cv::merge(std::vector<cv::Mat>{planes[0], planes[1], planes[2]}, colour);
        cv::cvtColor(colour, luminance, cv::COLOR_BGR2GRAY);
        const double background = cv::mean(luminance, planes[3])[0] > 127.5 ? 0.0 : 255.0;
        EXPECT_EQ(background, ink[0] > 127 ? 0.0 : 255.0);
        planes[3].convertTo(alpha_f, CV_32F, 1.0 / 255.0);
        luminance.convertTo(luminance_f, CV_32F);
        cv::Mat(luminance_f.mul(alpha_f) + (1.0 - alpha_f) * background).convertTo(grey, CV_8U);
        colour.convertTo(colour_f, CV_32FC3);
        cv::merge(std::vector<cv::Mat>{alpha_f, alpha_f, alpha_f}, alpha3_f);
        cv::Mat(colour_f.mul(alpha3_f) + (cv::Scalar::all(1.0) - alpha3_f) * background).convertTo(composited, CV_8UC3);
        EXPECT_EQ(cv::norm(grey, loaded.gray, cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(composited, loaded.colour, cv::NORM_INF), 0.0);
        // The foreground is the alpha, from its least to its largest value.
        const bake::Foreground foreground = bake::image_foreground(loaded, 512);
        cv::Mat mask;
        planes[3].convertTo(mask, CV_32F, 1.0 / 255.0);
        EXPECT_TRUE(foreground.target.foreground == on_the_grid(mask, 512));
        fs::remove(path);
    }
}

// A faint drawing (light grey on white: its largest difference from the border is below twice
// kBackgroundTolerance) still has a shape, and noise on its background stays background.
TEST(ImageForeground, AFaintDrawingHasAShape) {
    cv::Mat image(400, 400, CV_8UC3, cv::Scalar::all(255));
    cv::circle(image, {200, 200}, 120, cv::Scalar::all(225), cv::FILLED, cv::LINE_AA);
    cv::Mat noise(image.size(), CV_8UC3);
    cv::randu(noise, 0, 7);
    image -= noise;  // up to 6 darker: JPEG-like noise
    const std::string path = written(image, "faint");
    const bake::Foreground foreground = bake::image_foreground(bake::load_image(path), 400);
    const long inside = std::count(foreground.target.foreground.begin(), foreground.target.foreground.end(), 1);
    const double disc = 3.14159265 * 120 * 120;
    EXPECT_NEAR(inside, disc, 0.01 * disc) << "the disc is the foreground, the noise around it is not";
    fs::remove(path);
}

// A shape on a gradient: the gradient is the border's colour region (its bands merged), so it is background,
// though most of it is far from the border's one dominant colour. With the colour rule alone most of the
// gradient counted as foreground.
TEST(ImageForeground, AGradientBehindTheShapeIsBackground) {
    cv::Mat image(400, 400, CV_8UC3);
    for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.cols; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x / 2), uchar(y / 2), 128);
    cv::circle(image, {200, 200}, 120, cv::Scalar(0, 250, 250), cv::FILLED, cv::LINE_AA);
    const std::string path = written(image, "gradient");
    const bake::LoadedImage loaded = bake::load_image(path);
    const bake::CornerDetection detection = bake::detect_corners(loaded, bake::CornerOptions{});
    ASSERT_EQ(detection.method, bake::Detector::Contour);
    ASSERT_FALSE(detection.background_region.empty());
    const bake::Foreground foreground = bake::image_foreground(loaded, 400, detection.background_region);
    const long inside = std::count(foreground.target.foreground.begin(), foreground.target.foreground.end(), 1);
    const double disc = 3.14159265 * 120 * 120, ring = 2 * 3.14159265 * 120 * 3;
    // The disc, and at most a 3-pixel ring of its anti-aliased edge, which belongs to no flat region.
    EXPECT_GT(inside, 0.99 * disc);
    EXPECT_LT(inside, disc + ring) << "the gradient is background";
    const bake::Foreground colour_rule_only = bake::image_foreground(loaded, 400);
    EXPECT_GT(std::count(colour_rule_only.target.foreground.begin(), colour_rule_only.target.foreground.end(), 1), 2 * disc);
    fs::remove(path);
}

// A gradient-filled shape that reaches most of the border is not the background: the background's region is
// the one of the border's dominant colour (white here, on the left), not the one holding the most border pixels.
TEST(ImageForeground, AGradientShapeAtTheBorderIsNotTheBackground) {
    cv::Mat image(400, 400, CV_8UC3, cv::Scalar::all(255));
    const cv::Rect shape(40, 0, 360, 400);  // the top, right and bottom borders are the shape's
    for (int y = shape.y; y < shape.y + shape.height; ++y)
        for (int x = shape.x; x < shape.x + shape.width; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x / 2), uchar(y / 2), 128);
    const std::string path = written(image, "gradient_shape");
    const bake::LoadedImage loaded = bake::load_image(path);
    const bake::CornerDetection detection = bake::detect_corners(loaded, bake::CornerOptions{});
    ASSERT_FALSE(detection.background_region.empty());
    EXPECT_EQ(detection.background_region.at<uint8_t>(200, 10), 255) << "the white margin is the background";
    EXPECT_EQ(detection.background_region.at<uint8_t>(200, 200), 0);
    const bake::Foreground foreground = bake::image_foreground(loaded, 400, detection.background_region);
    const long inside = std::count(foreground.target.foreground.begin(), foreground.target.foreground.end(), 1);
    EXPECT_GT(inside, 0.98 * shape.area());
    EXPECT_LT(inside, 1.02 * shape.area());
    fs::remove(path);
}

}  // namespace
