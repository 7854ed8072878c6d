// view.cpp: view rotations, their angles and names (view.h).
#include "vap/view.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace seamless::vap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSameTolerance = 1e-9;  // entries of two rotations that name one view

double radians(double degrees) { return degrees * kPi / 180.0; }
double degrees(double radians) { return radians * 180.0 / kPi; }

// a[0] x + a[1] y + a[2] z, summing only the nonzero terms from the first of them, so that a row with one
// entry ±1 gives exactly ±x (-0.0 included), as the legacy views' coordinates were written.
double row_dot(const double a[3], const double p[3]) {
    double sum = 0;
    bool started = false;
    for (int k = 0; k < 3; ++k) {
        if (a[k] == 0) continue;
        const double term = a[k] == 1 ? p[k] : a[k] == -1 ? -p[k] : a[k] * p[k];
        sum = started ? sum + term : term;
        started = true;
    }
    return sum;
}

struct Mat3 {
    double m[3][3];
};

Mat3 mul(const Mat3& a, const Mat3& b) {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    return r;
}

Mat3 transpose(const Mat3& a) {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
    return r;
}

// Rotations of the view by `angle` radians: about screen-right (x), the mesh's up in the Y-up frame (y),
// the line of sight (z).
Mat3 rot_x(double a) { return {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}}; }
Mat3 rot_y(double a) { return {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}}; }
Mat3 rot_z(double a) { return {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}}; }

// Mesh coordinates of the convention -> the Y-up frame the angles are defined in: Z-up (x, y, z) is Y-up
// (x, z, -y), so that Z-up's front (-Y towards the viewer, +Z up) is the Y-up front.
Mat3 to_y_up(MeshUp up) {
    if (up == MeshUp::Y) return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    return {{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}};
}

Mat3 as_mat(const ViewRotation& v) {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = v.m[i][j];
    return r;
}

ViewRotation as_view(const Mat3& a) {
    ViewRotation r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] == 0 ? 0.0 : a.m[i][j];  // no -0.0 entries
    return r;
}

// Snaps entries within kSameTolerance of 0 or ±1 to them, so that the named views are exact.
ViewRotation snapped(ViewRotation v) {
    for (auto& row : v.m)
        for (double& e : row) {
            if (std::fabs(e) < kSameTolerance) e = 0;
            else if (std::fabs(e - 1) < kSameTolerance) e = 1;
            else if (std::fabs(e + 1) < kSameTolerance) e = -1;
        }
    return v;
}

bool near(const ViewRotation& a, const ViewRotation& b) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (!(std::fabs(a.m[i][j] - b.m[i][j]) <= kSameTolerance)) return false;
    return true;
}

struct NamedAngles {
    const char* name;
    double azimuth, elevation;
};
constexpr NamedAngles kNamedViews[] = {{"front", 0, 0}, {"back", 180, 0}, {"left", -90, 0},
                                       {"right", 90, 0}, {"top", 0, 90},  {"bottom", 0, -90}};

}  // namespace

Vec3 ViewRotation::to_view(Vec3 p) const {
    const double q[3] = {p.x, p.y, p.z};
    return {row_dot(m[0], q), row_dot(m[1], q), row_dot(m[2], q)};
}

Vec3 ViewRotation::to_mesh(Vec3 v) const {
    const double q[3] = {v.x, v.y, v.z};
    const double c0[3] = {m[0][0], m[1][0], m[2][0]}, c1[3] = {m[0][1], m[1][1], m[2][1]}, c2[3] = {m[0][2], m[1][2], m[2][2]};
    return {row_dot(c0, q), row_dot(c1, q), row_dot(c2, q)};
}

bool ViewRotation::operator==(const ViewRotation& other) const {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (m[i][j] != other.m[i][j]) return false;
    return true;
}

const char* up_axis_name(UpAxis up) {
    switch (up) {
        case UpAxis::Z: return "z";
        case UpAxis::Y: return "y";
        case UpAxis::X: return "x";
    }
    return "?";
}

ViewRotation legacy_view(UpAxis up) {
    ViewRotation r;
    switch (up) {
        case UpAxis::Z: break;
        case UpAxis::Y: r = as_view({{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}}); break;
        case UpAxis::X: r = as_view({{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}}); break;
    }
    return r;
}

std::optional<UpAxis> legacy_axis_of(const ViewRotation& view) {
    for (UpAxis up : {UpAxis::Z, UpAxis::Y, UpAxis::X})
        if (legacy_view(up) == view) return up;
    return std::nullopt;
}

Vec3 view_coordinates(const ViewRotation& view, double x, double y, double z) { return view.to_view({x, y, z}); }
Vec3 view_coordinates(UpAxis up, double x, double y, double z) { return legacy_view(up).to_view({x, y, z}); }

const char* mesh_up_name(MeshUp up) { return up == MeshUp::Y ? "y" : "z"; }

ViewRotation view_from_angles(MeshUp up, double azimuth, double elevation, double roll) {
    const Mat3 y_up = mul(rot_z(radians(roll)), mul(rot_x(radians(elevation)), rot_y(-radians(azimuth))));
    return snapped(as_view(mul(y_up, to_y_up(up))));
}

ViewAngles view_angles(MeshUp up, const ViewRotation& view) {
    const Mat3 y_up = mul(as_mat(view), transpose(to_y_up(up)));  // view = y_up (to_y_up p)
    const double* d = y_up.m[2];                       // towards the viewer, Y-up frame
    ViewAngles a;
    if (std::fabs(d[1]) >= 1 - 1e-12) {
        a.elevation = d[1] > 0 ? 90 : -90;
        a.azimuth = 0;
    } else {
        a.elevation = degrees(std::asin(d[1]));
        a.azimuth = degrees(std::atan2(d[0], d[2]));
    }
    const Mat3 base = mul(rot_x(radians(a.elevation)), rot_y(-radians(a.azimuth)));
    const Mat3 turn = mul(y_up, transpose(base));  // rot_z(roll)
    a.roll = degrees(std::atan2(turn.m[1][0], turn.m[0][0]));
    if (a.azimuth <= -180) a.azimuth += 360;
    if (a.roll <= -180) a.roll += 360;
    a.azimuth += 0.0, a.elevation += 0.0, a.roll += 0.0;  // no -0.0 in reports
    return a;
}

std::optional<ViewRotation> named_view(MeshUp up, const std::string& name) {
    for (const NamedAngles& n : kNamedViews)
        if (name == n.name) return view_from_angles(up, n.azimuth, n.elevation, 0);
    return std::nullopt;
}

std::string view_name(MeshUp up, const ViewRotation& view) {
    for (const NamedAngles& n : kNamedViews)
        for (int turn : {0, 90, 180, -90})
            if (near(view, view_from_angles(up, n.azimuth, n.elevation, turn)))
                return turn == 0 ? std::string(n.name) : std::string(n.name) + ", roll " + std::to_string(turn);
    return {};
}

std::string view_description(MeshUp up, const ViewRotation& view) {
    const std::string name = view_name(up, view);
    if (!name.empty()) return name;
    const ViewAngles a = view_angles(up, view);
    const auto tidy = [](double degrees) { return std::fabs(degrees) < 0.05 ? 0.0 : degrees; };  // no "-0.0"
    char text[96];
    std::snprintf(text, sizeof text, "azimuth %.1f, elevation %.1f, roll %.1f", tidy(a.azimuth), tidy(a.elevation), tidy(a.roll));
    return text;
}

bool axis_aligned(const ViewRotation& view) {
    const ViewRotation s = snapped(view);
    if (!near(view, s)) return false;
    for (const auto& row : s.m)
        if ((row[0] != 0) + (row[1] != 0) + (row[2] != 0) != 1) return false;
    return true;
}

bool upright(MeshUp up, const ViewRotation& view) {
    const ViewAngles a = view_angles(up, view);
    return std::fabs(a.roll) < 1e-7 && std::fabs(a.elevation) <= kUprightElevation + 1e-7;
}

bool parse_view_angles(const std::string& text, ViewAngles* out, std::string* error) {
    double values[3] = {0, 0, 0};
    int count = 0;
    const char* p = text.c_str();
    while (true) {
        char* end = nullptr;
        const double v = std::strtod(p, &end);
        if (end == p || !std::isfinite(v) || count == 3) {
            *error = "--view takes front, back, left, right, top, bottom, auto, or AZ,EL[,ROLL] in degrees; got '" + text + "'";
            return false;
        }
        values[count++] = v;
        if (*end == '\0') break;
        if (*end != ',') {
            *error = "--view takes AZ,EL[,ROLL] in degrees separated by commas; got '" + text + "'";
            return false;
        }
        p = end + 1;
    }
    if (count < 2) {
        *error = "--view takes AZ,EL[,ROLL]: at least an azimuth and an elevation; got '" + text + "'";
        return false;
    }
    if (values[1] < -90 || values[1] > 90) {
        *error = "--view's elevation must lie in [-90, 90] degrees; got '" + text + "'";
        return false;
    }
    out->azimuth = values[0];
    out->elevation = values[1];
    out->roll = values[2];
    return true;
}

}  // namespace seamless::vap
