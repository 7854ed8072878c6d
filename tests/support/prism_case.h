// prism_case.h: makes test cases of the thesis' Cross kind: a polygon drawn into a PNG, and the prism
// mesh (the outline at two heights, capped) that the image should turn into. Used by the tests for
// cases the project has never seen, and to make examples/cross.
#pragma once

#include "prism_mesh.h"

#include <string>
#include <vector>

namespace seamless::testing {

struct PrismCase {
    std::string image_path, mesh_path;
    int vertex_count = 0;
    PrismMesh mesh;  // the mesh of the OBJ, at full precision (the OBJ has 6 significant digits)
};

// Draws `outline` (pixels, a simple polygon, counter-clockwise on screen or not) filled dark on a light
// background into `directory/name.png` (size x size pixels, or with a transparent background when
// `transparent`), and writes `directory/name.obj`: the outline mapped to mesh units (x right, y up,
// centred, 64 px per unit) at z = 0 and z = height, with side quads and caps triangulated by ear clipping.
PrismCase write_prism_case(const std::vector<Point2>& outline, int size, double height, const std::string& directory,
                           const std::string& name, bool transparent = false);

}  // namespace seamless::testing
