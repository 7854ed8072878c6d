// view.h: the view (docs/vap.md, "The view"): the rotation R from mesh coordinates to view coordinates
// (screen-right, screen-up, towards the viewer). The VAP is solved in view coordinates: the mesh seen
// along R is the thesis' mesh seen from +Z.
#pragma once

#include <optional>
#include <string>

namespace seamless::vap {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

// The three views of `--up` (the baker before views were rotations): the mesh axis that points at the
// viewer. (screen-right, screen-up, depth) = (x, y, z) for Z, (x, -z, y) for Y, (y, z, x) for X.
enum class UpAxis { Z, Y, X };
const char* up_axis_name(UpAxis up);  // "z", "y", "x"

// A rotation, rows m[0] (screen-right), m[1] (screen-up) and m[2] (towards the viewer), each a unit vector
// in mesh coordinates: view = R p.
struct ViewRotation {
    double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3 to_view(Vec3 p) const;  // R p
    Vec3 to_mesh(Vec3 v) const;  // R^T v
    bool operator==(const ViewRotation& other) const;
};

// The --up view as a rotation. to_view and to_mesh of these give exactly the old coordinates (each row
// has one nonzero entry, ±1, and only nonzero terms are summed).
ViewRotation legacy_view(UpAxis up);
// The UpAxis whose legacy_view is exactly `view`, if any.
std::optional<UpAxis> legacy_axis_of(const ViewRotation& view);
// A point (x, y, z) in view coordinates.
Vec3 view_coordinates(const ViewRotation& view, double x, double y, double z);
Vec3 view_coordinates(UpAxis up, double x, double y, double z);

// The mesh's own convention for naming views (--mesh-up): Y-up with +Z in front (glTF, and OBJ as
// Blender and most tools export it), or Z-up with -Y in front (CAD, some scans; Blender's own axes).
enum class MeshUp { Y, Z };
const char* mesh_up_name(MeshUp up);  // "y", "z"

// A view by angles in degrees, in the mesh's convention: the viewer at azimuth `azimuth` about the mesh's
// up axis (0 in front, 90 on the mesh's right, the side +X points to) and elevation `elevation` above its
// horizon (90: from the top), the picture then turned counter-clockwise by `roll`. Roll 0 is upright: the
// mesh's up axis points up the screen (for |elevation| < 90; from the top or bottom, its back is up).
ViewRotation view_from_angles(MeshUp up, double azimuth, double elevation, double roll);

// The angles of a view, as view_from_angles takes them (elevation in [-90, 90], azimuth and roll in
// (-180, 180]; at ±90 elevation the azimuth is 0 and the roll carries the turn).
struct ViewAngles {
    double azimuth = 0, elevation = 0, roll = 0;
};
ViewAngles view_angles(MeshUp up, const ViewRotation& view);

// The named views of --view for the mesh's convention: front back left right top bottom (roll 0).
// nullopt for another name.
std::optional<ViewRotation> named_view(MeshUp up, const std::string& name);
// The name of `view` if it is one of the named views, up to 1e-9 ("front", ...), or a named view turned by
// a multiple of 90 degrees of roll ("front, roll 90"); empty otherwise.
std::string view_name(MeshUp up, const ViewRotation& view);
// view_name, or "azimuth A, elevation E, roll R" (degrees, one decimal) for a view without a name.
std::string view_description(MeshUp up, const ViewRotation& view);
// Whether `view` looks along a mesh axis with a mesh axis up the screen (one of the 24, up to 1e-9).
bool axis_aligned(const ViewRotation& view);
// Whether the mesh's up axis points straight up the screen: roll 0 (up to 1e-7 degrees) at an elevation
// within ±kUprightElevation, where it points more up the screen than at the viewer.
constexpr double kUprightElevation = 45;
bool upright(MeshUp up, const ViewRotation& view);

// Parses --view's AZ,EL[,ROLL] (degrees, finite). False with a reason for anything else.
bool parse_view_angles(const std::string& text, ViewAngles* out, std::string* error);

}  // namespace seamless::vap
