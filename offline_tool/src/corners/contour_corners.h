// contour_corners.h: corners of flat-coloured images (UI art, icons, maps): the vertices of the outline
// polygons of the image's colour regions, holes included, refined to sub-pixel accuracy. Used by
// detect_corners (image_corners.h), which is the public entry point.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace seamless::bake {

// The image cut into colour regions: 4-connected pixels within kColourTolerance (per channel) of the
// region's first pixel in reading order (cv::floodFill, fixed range). A region is "flat" when it has
// at least kMinRegionArea pixels and one pixel whose 8 neighbours are all in it; the other regions are
// the mixed pixels of anti-aliased edges and noise, and belong to no outline. Flat regions whose touching
// pixels differ by at most kGradientStep per channel are then one (the bands of a gradient); the merged
// ones keep the first one's index (the others' areas become 0).
struct ColourRegions {
    cv::Mat labels;                         // CV_32S, region index per pixel
    std::vector<cv::Vec3d> colours;         // per region, its first pixel's (1-channel images use [0])
    std::vector<int> areas;                 // pixels per region
    std::vector<bool> flat;                 // per region
    std::vector<cv::Rect> boxes;            // per region, its pixels' bounding box
    double flat_share = 0;                  // share of the image's pixels in flat regions
};

constexpr int kColourTolerance = 3;
constexpr int kMinRegionArea = 4;
constexpr int kGradientStep = 6;

// `image` is 8-bit with 1 or 3 channels.
ColourRegions segment_colour_regions(const cv::Mat& image);

struct ContourCorner {
    double x = 0, y = 0;  // pixels (pixel (i, j) is centred on (i, j))
    double turn = 0;      // turning angle of the outline there, radians (0: straight, pi: a hairpin)
};

// The outline tolerance: approxPolyDP's epsilon in pixels. A curve becomes a polygon whose chords lie
// within it of the curve, so curves get vertices (on the outline) where they bend by more than this.
constexpr double kOutlineTolerance = 1.0;
// The same for an outline that is mostly hard edges (no anti-aliasing): its pixel staircase strays up to a
// pixel from the chords of a straight edge.
constexpr double kHardOutlineTolerance = 1.5;

// The vertices of every flat region's outline polygons (outer and hole rings), sub-pixel: where the
// two edges meeting at a vertex are straight, the vertex is the intersection of lines fitted to their
// edge points (the 0.5 level of the region's coverage, interpolated between pixel centres); elsewhere
// (curves) the outline point nearest the polygon vertex. A region cut by the image's frame is outlined
// along the frame too (the image's edge, half a pixel beyond the border pixels' centres), so that where its
// outline meets the frame, and an image corner it covers, are vertices: a tightly cropped icon's parts that
// reach the edge are corners of its shape. The background (`background`: its region's index, or -1; and
// the regions of its colour) is not: the frame is not its outline, and its vertices on the image's border
// rows and columns are left out. A vertex two regions share is reported once.
std::vector<ContourCorner> contour_corners(const cv::Mat& image, const ColourRegions& regions, int background);

}  // namespace seamless::bake
