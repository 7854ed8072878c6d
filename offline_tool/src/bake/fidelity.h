// fidelity.h: what the user sees at t = 0, measured (docs/vap.md, "The fidelity term"). The image's
// foreground F on the working grid, and for a result: the IoU of the flat state's coverage with F, the
// PSNR of the textured flat state over F, flipped triangles and the largest corner load.
#pragma once

#include "io/image_corners.h"
#include "vap/instance.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace seamless::bake {

// The working grid's longest side, in grid pixels (--coverage-size); an image smaller than that is its
// own grid.
constexpr int kDefaultCoverageSize = 512;

// The foreground: a pixel's coverage is its alpha where the image has an alpha channel; otherwise 0 for
// a colour within background_tolerance() (every channel) of the border's dominant colour, else its
// largest channel difference from it over the largest such difference in its 3 x 3 neighbourhood (an
// anti-aliased edge pixel counts by how much of it the shape covers). Area-averaged onto a grid whose
// longest side is min(`grid_size`, the image's); a grid pixel is foreground when its coverage is >= 1/2.
constexpr int kBackgroundTolerance = 32;
// The tolerance for an image whose largest channel difference from the border's colour is
// `largest_difference`: kBackgroundTolerance, or half that difference when it is smaller (a faint drawing,
// light grey on white, still has a shape; JPEG noise on it stays background).
inline int background_tolerance(int largest_difference) { return std::min(kBackgroundTolerance, largest_difference / 2); }
struct GridSize {
    int width = 1, height = 1;
    double scale = 1;  // grid pixels per image pixel
};
GridSize working_grid(int image_width, int image_height, int grid_size);
struct Foreground {
    vap::CoverageTarget target;
    cv::Mat colour;            // the image on the same grid, 8-bit BGR, for the PSNR
    cv::Vec3b background{};    // what an uncovered pixel shows: the border's colour (black when transparent)
};
// `background_region` (CornerDetection's, when the detector cut the image into colour regions; 8-bit, 255
// in it) is background too, whatever its colours: a gradient behind the shape.
Foreground image_foreground(const LoadedImage& image, int grid_size, const cv::Mat& background_region = cv::Mat());

struct FidelityMetrics {
    double iou = 1;                // |F ∩ C| / |F ∪ C| on the working grid
    double psnr = 0;               // dB over F's pixels, the flat state textured, uncovered pixels the background
    int flipped_triangles = 0;     // flat triangles turned over against the mesh's projection
    int largest_corner_load = 0;   // the most vertices on one corner
};
// PSNR of identical images: reported as this cap rather than infinity.
constexpr double kPsnrCap = 100.0;

FidelityMetrics measure_fidelity(const vap::Instance& instance, const vap::CoverageModel& model, const Foreground& foreground,
                                 const std::vector<uint32_t>& triangles, const vap::Assignment& assignment);

}  // namespace seamless::bake
