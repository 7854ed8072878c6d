// image_corners.h: the input image (OpenCV) and its corners: the outline polygons of a flat-coloured
// image's regions (contour_corners.h), or Shi-Tomasi / Harris for photographic ones, all sub-pixel.
#pragma once

#include "io/image_header.h"
#include "io/input_limits.h"

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

// Pixels in a strip of rows of the passes over a whole image that need float temporaries (load_image's
// compositing, the foreground's mask): a few tens of bytes each, whatever the image's size.
constexpr int kImageStripPixels = 1 << 20;

// Rows [first, last) of an 8-bit image of 1, 3 or 4 channels as BGR (into `bgr`, or the rows themselves).
cv::Mat bgr_rows(const cv::Mat& pixels, int first, int last, cv::Mat& bgr);
// The most frequent colour along the border of an 8-bit image of 1, 3 or 4 channels, as BGR (ties: the
// smallest packed value).
cv::Vec3b border_colour(const cv::Mat& pixels);
// The background of `regions`, which cut `image` (its index, or -1: none): the flat region holding the most
// of the border's pixels of its dominant colour (border_colour), so that a gradient-filled shape that
// reaches most of the border does not count as the background.
struct ColourRegions;  // contour_corners.h
int background_label(const ColourRegions& regions, const cv::Mat& image);

struct LoadedImage {
    std::string path;
    int width = 0, height = 0;
    ImageFormat format = ImageFormat::Png;  // from the header
    std::vector<uint8_t> file_bytes;  // the file as read, for --embed-image
    cv::Mat gray;                     // 8-bit luminance, a transparent background composited away
    cv::Mat pixels;                   // the decoded image, 8-bit, 1, 3 (BGR) or 4 (BGRA) channels
    cv::Mat colour;                   // 8-bit BGR (1 channel for grey images), composited like gray
};

// Throws InputError for a missing file, one above max_image_file_bytes(limits), an unknown format or bad
// header (image_header.h), more pixels than limits.max_image_pixels (checked before decoding), or one
// OpenCV cannot decode.
LoadedImage load_image(const std::string& path, const MemoryLimits& limits = MemoryLimits{});

enum class Detector { Auto, Contour, ShiTomasi, Harris };

// The detectors' names (--detector, the report), in one place.
struct DetectorName {
    Detector detector;
    const char* name;
};
inline constexpr DetectorName kDetectorNames[] = {
    {Detector::Auto, "auto"}, {Detector::Contour, "contour"}, {Detector::ShiTomasi, "shi-tomasi"}, {Detector::Harris, "harris"}};
const char* detector_name(Detector detector);

// `auto` takes the contour detector when at least this share of the image's pixels lies in flat-colour
// regions (contour_corners.h: ColourRegions::flat_share), else Shi-Tomasi. Anti-aliased UI art scores
// about 0.8 to 1, photographs well under 0.5.
constexpr double kFlatShareForContour = 0.5;
// Auto takes Shi-Tomasi after all when the contour detector finds fewer outline vertices than a polygon has.
constexpr size_t kFewestContourCorners = 3;

struct CornerOptions {
    Detector detector = Detector::Auto;
    int max_corners = 0;        // 0: as many as the image has (the solver's SEAM_MAX_CORNERS still holds)
    double quality = 0.01;      // Shi-Tomasi/Harris: relative to the strongest corner's response
    double min_distance = 10;   // Shi-Tomasi/Harris: pixels between two corners
};

// What stopped detection short of finding more corners.
enum class DetectionLimit {
    Outlines,     // contour: every outline vertex was reported
    MaxCorners,   // the --max-corners cap
    Quality,      // Shi-Tomasi/Harris: no further candidate passed --quality
    MinDistance,  // Shi-Tomasi/Harris: candidates above --quality lay within --min-distance of stronger ones
};
const char* detection_limit_name(DetectionLimit limit);

struct CornerDetection {
    std::vector<double> corners;   // (x, y) pixel pairs
    Detector method = Detector::ShiTomasi;  // the detector used (never Auto)
    double flat_share = -1;        // measured for auto and contour, else -1
    DetectionLimit bound_by = DetectionLimit::Outlines;
    int candidates = 0;            // Shi-Tomasi/Harris: local maxima above --quality; contour: outline vertices
    int contour_vertices = -1;     // auto that fell back to Shi-Tomasi: what the contour detector found
    uint64_t colour_regions = 0;   // auto and contour: the regions the image was cut into (memory: about 44 B each)
    // With auto and contour: the flat colour region (gradient bands merged) that holds the most of the
    // border's pixels of its dominant colour (border_colour), 255 in it (8-bit, the image's size); empty otherwise or when no region is flat. The
    // foreground counts it as background (corners/foreground.h).
    cv::Mat background_region;
};

// Contour: outline vertices, sharpest first when capped, else ring by ring. Shi-Tomasi/Harris: strongest
// first, refined with cornerSubPix. Auto decides by flat_share (kFlatShareForContour).
CornerDetection detect_corners(const LoadedImage& image, const CornerOptions& options);

// Reads {"corners": [[x, y], ...]} (pixels, centres at integers). Throws InputError naming the file for bad
// JSON, a bad entry, or a corner outside the image: beyond [-0.5, width - 0.5] x [-0.5, height - 0.5].
std::vector<double> load_corners_json(const std::string& path, int image_width, int image_height);

}  // namespace seamless::bake
