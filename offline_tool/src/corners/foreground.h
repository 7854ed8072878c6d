// foreground.h: the image's foreground F on the working grid (docs/vap.md, "The fidelity term"), what the
// fidelity term and the view search compare the mesh with, and the image's colours on the same grid.
#pragma once

#include "corners/image_corners.h"
#include "vap/coverage.h"

#include <algorithm>
#include <array>
#include <cstdint>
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
    std::vector<uint8_t> colour;            // the image on the same grid, 8-bit BGR, row-major, for the PSNR
    std::array<uint8_t, 3> background{};    // what an uncovered pixel shows: the border's colour (black when transparent)
};
// `background_region` (CornerDetection's, when the detector cut the image into colour regions; 8-bit, 255
// in it) is background too, whatever its colours: a gradient behind the shape.
Foreground image_foreground(const LoadedImage& image, int grid_size, const cv::Mat& background_region = cv::Mat());

// A foreground that covers less than this share of its filled shape (itself and the background it encloses,
// which no path of background pixels, side by side, joins to the grid's edge: a stroke whose pixels touch
// at their corners closes it) is line art: strokes along a shape's edges,
// as outlined icon sets draw. A filled drawing with holes (a ring, a frame) covers more.
constexpr double kLineArtShare = 0.5;
// What the view search compares the mesh's silhouette with (docs/vap.md, "Line art"): the
// foreground, or for line art its filled shape, the outline the strokes draw. *line_art (optional) says which.
vap::CoverageTarget silhouette_target(const vap::CoverageTarget& foreground, bool* line_art = nullptr);

}  // namespace seamless::bake
