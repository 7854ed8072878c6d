// image_corners.h: the input image (OpenCV) and its corners: Shi-Tomasi or Harris, refined to sub-pixel.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

struct LoadedImage {
    std::string path;
    int width = 0, height = 0;
    std::vector<uint8_t> file_bytes;  // the file as read, for --embed-image
    cv::Mat gray;                     // 8-bit luminance, a transparent background composited away
    cv::Mat pixels;                   // the decoded image, 8-bit, 1, 3 (BGR) or 4 (BGRA) channels
};

// Throws InputError for a missing file or one OpenCV cannot decode.
LoadedImage load_image(const std::string& path);

struct CornerOptions {
    bool harris = false;        // Harris response instead of Shi-Tomasi's minimum eigenvalue
    int max_corners = 100;
    double quality = 0.01;      // relative to the strongest corner's response
    double min_distance = 10;   // pixels between two corners
};

// Corners as (x, y) pixel pairs, strongest first, refined with cornerSubPix.
std::vector<double> detect_corners(const LoadedImage& image, const CornerOptions& options);

// Reads {"corners": [[x, y], ...]} (pixels). Throws InputError naming the file for bad JSON, a bad entry,
// or a corner outside the image.
std::vector<double> load_corners_json(const std::string& path, int image_width, int image_height);

}  // namespace seamless::bake
