// map_case.h: drawn test cases with known vertices. A Drawing is a set of flat-coloured polygons (each
// with optional holes) rasterised with one exact rule, so that the polygons' vertices are the true
// corners of the image; a map case is a drawing of building footprints plus the mesh of the footprints
// extruded to random heights. Used by the corner tests, the bake tests and `seamless-make-case`.
//
// Pixel convention (the baker's): pixel (i, j) is the unit square centred on (i, j), so the image spans
// [-0.5, w - 0.5] x [-0.5, h - 0.5] and a vertex at (x, y) is where the drawn outline turns.
#pragma once

#include "prism_case.h"  // Point2

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::testing {

struct Colour {
    uint8_t b, g, r;  // OpenCV's order
};

// One flat-coloured region: rings[0] is the outline, further rings are holes (even-odd rule: a pixel
// is inside when its sample lies inside an odd number of rings). Rings are simple polygons in pixels.
struct DrawnShape {
    std::vector<std::vector<Point2>> rings;
    Colour colour{40, 90, 200};
};

struct Drawing {
    int width = 0, height = 0;
    Colour background{245, 245, 245};
    std::vector<DrawnShape> shapes;  // painted in order
};

// Rasterises to an 8-bit BGR image. Without anti-aliasing a pixel takes a shape's colour when its centre
// lies inside the shape (the usual rasteriser rule, exact for vertices on half-integer coordinates);
// with it, the shape's colour is blended by the pixel's coverage, sampled on a 16 x 16 grid near edges.
cv::Mat render_drawing(const Drawing& drawing, bool antialias);

// Every ring vertex of every shape, in shape and ring order.
std::vector<Point2> drawing_vertices(const Drawing& drawing);

// --- Shapes (pixels, y down) -----------------------------------------------------------------------
// A regular polygon or star: `points` outer vertices on radius `radius` around (cx, cy), alternating
// with inner ones at radius * inner_ratio (inner_ratio 1 or 0: no inner vertices, a regular polygon).
std::vector<Point2> star_ring(Point2 centre, double radius, int points, double inner_ratio, double phase);
// A w x h rectangle centred on `centre`, turned by `angle` radians.
std::vector<Point2> rotated_rectangle(Point2 centre, double w, double h, double angle);
// A rectangle with circular corners of radius r, each quarter arc sampled with `arc_segments` segments
// (its arc vertices are not corners: only the outline's shape is meant).
std::vector<Point2> rounded_rectangle(Point2 centre, double w, double h, double r, int arc_segments);

// --- Maps of building footprints -------------------------------------------------------------------
struct MapOptions {
    int buildings = 216;
    int size = 512;                 // image is size x size pixels
    uint32_t seed = 1;
    bool antialias = false;
    double min_gap = 4;             // pixels between any two footprints (and the image border)
    double rotated_fraction = 0.3;  // footprints turned by a random angle
    double l_fraction = 0.2;        // L-shaped footprints (6 vertices) instead of rectangles
    double px_per_unit = 64;        // mesh units: x = (px - size/2) / px_per_unit, y = (size/2 - py) / ...
    double min_height = 0.15, max_height = 0.8;  // extrusion heights, mesh units
};

struct Footprint {
    std::vector<Point2> outline;  // pixels, as drawn
    double height = 0;            // mesh units
    double angle = 0;             // radians the footprint is turned by (0: axis-aligned)
    enum class Kind { Rectangle, Rotated, LShape } kind = Kind::Rectangle;
};

struct MapCase {
    MapOptions options;
    Drawing drawing;
    std::vector<Footprint> footprints;
};

// Places the footprints on a jittered grid (one per cell, cells chosen at random when there are more
// cells than buildings), at least options.min_gap apart. Axis-aligned edges lie on half-integer
// coordinates without anti-aliasing (so the drawing is exact); anything goes with it. Deterministic in
// the options. Throws std::invalid_argument when the buildings do not fit (cells under 8 px).
MapCase make_map_case(const MapOptions& options);

// The map's mesh as OBJ text: per footprint its outline at z = 0 and z = height (file order: footprint by
// footprint, bottom ring then top ring), side quads and both caps, outward-facing; seen from +Z it
// covers the drawn footprints (x right, y up, centred, options.px_per_unit pixels per unit).
std::string map_obj(const MapCase& map);

// Writes directory/map.png, directory/map.obj and directory/vertices.json: {"corners": [[x, y], ...]}
// (every footprint vertex, pixels: also usable as the baker's --corners file), plus "image",
// "width", "height", "convention", "options", and "footprints": [{"kind", "height", "vertices"}].
// Throws std::runtime_error naming the file when one cannot be written.
void write_map_case(const MapCase& map, const std::string& directory);

// Writes a drawing's image and {"corners": [...], ...} as directory/name.png and directory/name.json.
void write_drawing(const Drawing& drawing, bool antialias, const std::string& directory, const std::string& name);

}  // namespace seamless::testing
