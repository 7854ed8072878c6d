// image_corners.h: the input image (OpenCV) and its corners: Shi-Tomasi or Harris, refined to sub-pixel.
#pragma once

#include "bake/memory_budget.h"
#include "io/image_header.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

struct LoadedImage {
    std::string path;
    int width = 0, height = 0;
    ImageFormat format = ImageFormat::Png;  // from the header
    std::vector<uint8_t> file_bytes;  // the file as read, for --embed-image
    cv::Mat gray;                     // 8-bit luminance, a transparent background composited away
};

// Throws InputError for a missing file, one above max_image_file_bytes(limits), an unknown format or bad
// header (image_header.h), more pixels than limits.max_image_pixels (checked before decoding), or one
// OpenCV cannot decode.
LoadedImage load_image(const std::string& path, const MemoryLimits& limits = MemoryLimits{});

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
