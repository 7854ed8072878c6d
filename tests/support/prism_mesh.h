// prism_mesh.h: the meshes of the test cases of the thesis' Cross kind, in memory and with the standard
// library only (so that the runtime's tests need no OBJ loader): an outline polygon at two heights, capped.
// prism_case.h writes the same mesh as OBJ next to its image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace seamless::testing {

struct Point2 {
    double x, y;
};

// Positions and triangles, the layout of the baker's OBJ meshes (x y z per vertex; 3 indices per triangle).
struct PrismMesh {
    std::vector<double> positions;
    std::vector<uint32_t> indices;
    size_t vertex_count() const { return positions.size() / 3; }
    size_t triangle_count() const { return indices.size() / 3; }
};

// `outline` (pixels of a size x size image, a simple polygon, either orientation) mapped to mesh units
// (x right, y up, centred, 64 px per unit) at z = 0 (vertices 0..k-1) and z = height (k..2k-1),
// counter-clockwise in that frame; `cap` receives the cap triangulation (ear clipping) over 0..k-1 and
// `outline_units` the oriented outline. Side faces are quads (i, i+1, i+1+k, i+k).
struct PrismFaces {
    std::vector<Point2> outline_units;
    std::vector<int> cap;
};
PrismFaces prism_faces(const std::vector<Point2>& outline, int size);

// The prism as triangles: top cap, bottom cap reversed, each side quad (a, b, c, d) split as (a, b, d),
// (b, c, d): the OBJ of prism_case.h as the baker loads (and triangulates) it.
PrismMesh prism_mesh(const std::vector<Point2>& outline, int size, double height);

// The thesis' Cross: a plus sign with 12 outline corners in a size x size image.
std::vector<Point2> cross_outline(int size);

// examples/cross/cross.obj: the prism of cross_outline(256), height 0.5.
PrismMesh cross_prism_mesh();

// A star-shaped polygon with `points` outer corners and as many inner ones, rotated by `phase` radians.
std::vector<Point2> star_outline(int size, int points, double inner_ratio, double phase);

}  // namespace seamless::testing
