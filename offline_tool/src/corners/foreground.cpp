// foreground.cpp: the foreground mask and the colours on the working grid (OpenCV; foreground.h).
#include "corners/foreground.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace seamless::bake {

GridSize working_grid(int image_width, int image_height, int grid_size) {
    GridSize grid;
    const int longest = std::max(image_width, image_height);
    grid.scale = static_cast<double>(std::min(grid_size, longest)) / longest;
    grid.width = std::max(1, static_cast<int>(std::lround(image_width * grid.scale)));
    grid.height = std::max(1, static_cast<int>(std::lround(image_height * grid.scale)));
    return grid;
}

Foreground image_foreground(const LoadedImage& image, int grid_size, const cv::Mat& background_region) {
    const cv::Mat& pixels = image.pixels;
    assert(background_region.empty() || (background_region.size() == pixels.size() && background_region.type() == CV_8U));
    cv::Mat mask(pixels.rows, pixels.cols, CV_32F);  // 1.0 foreground, 0.0 background, full resolution
    Foreground result;
    // The mask is made strip by strip of rows, so that only it is full-sized; each pixel's value depends on
    // its own and (the colour rule) its 3 x 3 neighbourhood's, which a strip's extra row on either side holds.
    const int strip_rows = std::max(1, kImageStripPixels / pixels.cols);
    // The alpha channel says what the shape is when it varies: coverage is alpha from its least to its
    // largest value (a faint icon of alpha 20 on 10 has a shape too). One alpha for every pixel (an opaque
    // RGBA PNG, a common export) says nothing, and the colour rule below decides, as for RGB.
    double least_alpha = 0, largest_alpha = 0;
    cv::Mat alpha;
    if (pixels.channels() == 4) {
        cv::extractChannel(pixels, alpha, 3);
        cv::minMaxLoc(alpha, &least_alpha, &largest_alpha);
    }
    if (pixels.channels() == 4 && largest_alpha > least_alpha) {
        alpha.convertTo(mask, CV_32F, 1.0 / (largest_alpha - least_alpha), -least_alpha / (largest_alpha - least_alpha));
        result.background = {0, 0, 0};
    } else {
        alpha.release();
        const cv::Vec3b border = border_colour(pixels);
        result.background = {border[0], border[1], border[2]};
        const cv::Scalar background(border[0], border[1], border[2]);
        cv::Mat bgr, difference, largest, local, largest_f, local_f, strip_mask;
        std::vector<cv::Mat> planes;
        double largest_difference = 0;
        for (int top = 0; top < pixels.rows; top += strip_rows) {
            cv::absdiff(bgr_rows(pixels, top, std::min(pixels.rows, top + strip_rows), bgr), background, difference);
            double most = 0;
            cv::minMaxLoc(difference.reshape(1), nullptr, &most);
            largest_difference = std::max(largest_difference, most);
        }
        const int tolerance = background_tolerance(static_cast<int>(largest_difference));
        for (int top = 0; top < pixels.rows; top += strip_rows) {
            const int bottom = std::min(pixels.rows, top + strip_rows);
            const int first = std::max(0, top - 1), last = std::min(pixels.rows, bottom + 1);  // with the halo
            cv::absdiff(bgr_rows(pixels, first, last, bgr), background, difference);
            cv::split(difference, planes);
            largest = cv::max(cv::max(planes[0], planes[1]), planes[2]);
            // Coverage of a pixel unlike the background: its difference over the largest difference around it
            // (an anti-aliased edge pixel against the shape's own colour next to it), so that edges count by
            // how much of them the shape covers.
            cv::dilate(largest, local, cv::Mat::ones(3, 3, CV_8U));
            const cv::Range inner(top - first, bottom - first);
            largest.rowRange(inner).convertTo(largest_f, CV_32F);
            local.rowRange(inner).convertTo(local_f, CV_32F);
            strip_mask = largest_f / cv::max(local_f, 1.0f);
            strip_mask.setTo(0.0f, largest.rowRange(inner) <= tolerance);
            if (!background_region.empty()) strip_mask.setTo(0.0f, background_region.rowRange(top, bottom));
            strip_mask.copyTo(mask.rowRange(top, bottom));
        }
    }

    const GridSize grid = working_grid(image.width, image.height, grid_size);
    const double scale = grid.scale;
    const int width = grid.width, height = grid.height;
    const int interpolation = cv::INTER_AREA;
    cv::Mat grid_mask;
    cv::resize(mask, grid_mask, cv::Size(width, height), 0, 0, interpolation);
    result.colour.resize(static_cast<size_t>(width) * height * 3);
    cv::Mat colour(height, width, CV_8UC3, result.colour.data());  // written in place
    if (pixels.channels() == 3) {
        cv::resize(pixels, colour, cv::Size(width, height), 0, 0, interpolation);
    } else {  // each channel resized on its own: the same values as converting to BGR first
        cv::Mat resized;
        cv::resize(pixels, resized, cv::Size(width, height), 0, 0, interpolation);
        cv::cvtColor(resized, colour, pixels.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
    }
    assert(colour.data == result.colour.data());

    vap::CoverageTarget& target = result.target;
    target.width = width;
    target.height = height;
    target.scale = scale;
    target.foreground.resize(static_cast<size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            target.foreground[static_cast<size_t>(y) * width + x] = grid_mask.at<float>(y, x) >= 0.5f;
    return result;
}

vap::CoverageTarget silhouette_target(const vap::CoverageTarget& foreground, bool* line_art) {
    if (line_art) *line_art = false;
    const int w = foreground.width, h = foreground.height;
    if (w <= 0 || h <= 0 || foreground.foreground.size() != static_cast<size_t>(w) * h) return foreground;
    const cv::Mat drawn(h, w, CV_8U, const_cast<uint8_t*>(foreground.foreground.data()));  // 1 foreground, 0 not; read only
    // A border of background around the grid, so that the background touching the edge is one region.
    cv::Mat padded;
    cv::copyMakeBorder(drawn, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    constexpr uint8_t kOutside = 2;
    cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(kOutside), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
    const cv::Mat inside = padded(cv::Rect(1, 1, w, h)) != kOutside;  // 255 in the filled shape
    if (!(cv::countNonZero(drawn) < kLineArtShare * cv::countNonZero(inside))) return foreground;
    if (line_art) *line_art = true;
    vap::CoverageTarget filled = foreground;
    cv::Mat out(h, w, CV_8U, filled.foreground.data());
    cv::min(inside, 1, out);  // 255 -> 1, into filled's own pixels
    return filled;
}

}  // namespace seamless::bake
