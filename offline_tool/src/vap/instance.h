// instance.h: one Vertex Assignment Problem (shared/spec/vap.md, "Inputs" and eq. 4.2): the corners, the
// mesh vertices in view coordinates, the corner-to-mesh map g and the normalisers Dc, Dv and R's parts.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace seamless::vap {

using Assignment = std::vector<int32_t>;  // A_i: 0-based corner index of vertex i

enum class UpAxis { Z, Y };

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

struct InstanceOptions {
    double w1 = 0.5;      // w2 = 1 - w1
    bool flip_y = true;   // eq. 4.2 with (d.y - y); false: the thesis' literal (y - a.y)
    UpAxis up = UpAxis::Z;
};

// Thrown when vap.md calls the problem degenerate: Dc = 0 (fewer than two distinct corners) or Dv = 0.
class DegenerateInstance : public std::runtime_error {
public:
    enum class Part { Corners, Mesh };
    DegenerateInstance(Part part, const std::string& what) : std::runtime_error(what), part(part) {}
    Part part;
};

// The term of eq. 4.1: h(a, b) = |a - b| / max(a, b), h(0, 0) = 0.
inline double pair_term(double a, double b) {
    const double largest = a > b ? a : b;
    return largest > 0 ? std::fabs(a - b) / largest : 0.0;
}

class Instance {
public:
    // corners_xy: n (x, y) pixel pairs; mesh_positions: m (x, y, z) in the OBJ's own coordinates.
    // Throws DegenerateInstance, or std::invalid_argument for an empty input or w1 outside [0, 1].
    Instance(std::vector<double> corners_xy, const std::vector<double>& mesh_positions, const InstanceOptions& options);

    int vertex_count() const { return m_; }
    int corner_count() const { return n_; }
    const InstanceOptions& options() const { return options_; }
    double w1() const { return options_.w1; }
    double w2() const { return 1.0 - options_.w1; }

    // Weights of eq. 4.4: f = pair_weight * f1 + snap_weight * f2.
    double pair_weight() const { return pair_weight_; }
    double snap_weight() const { return snap_weight_; }

    // b_ij = |v_i - v_j|^2 / Dv
    double vertex_pair(int i, int j) const {
        const double dx = vx_[i] - vx_[j], dy = vy_[i] - vy_[j], dz = vz_[i] - vz_[j];
        return (dx * dx + dy * dy + dz * dz) * inv_dv_;
    }
    // |c_p - c_q|^2 / Dc; row p is contiguous over q (the table is symmetric).
    double corner_pair(int p, int q) const { return corner_pairs_[static_cast<size_t>(p) * n_ + q]; }
    const double* corner_pair_row(int p) const { return corner_pairs_.data() + static_cast<size_t>(p) * n_; }
    // |v_i - g(c)|^2
    double snap_distance(int i, int c) const {
        const double dx = vx_[i] - gx_[c], dy = vy_[i] - gy_[c], dz = vz_[i] - gz_[c];
        return dx * dx + dy * dy + dz * dz;
    }
    // max_l |g(c) - v_l|^2: R (eq. 4.3) is the largest of these over the used corners.
    double corner_radius(int c) const { return corner_radius_[c]; }

    Vec3 vertex_view(int i) const { return {vx_[i], vy_[i], vz_[i]}; }
    Vec3 mapped_corner_view(int c) const { return {gx_[c], gy_[c], gz_[c]}; }
    // g(c) in the mesh file's coordinates (the inverse of the --up view choice).
    Vec3 mapped_corner_mesh(int c) const;
    double corner_x(int c) const { return corners_[2 * static_cast<size_t>(c)]; }
    double corner_y(int c) const { return corners_[2 * static_cast<size_t>(c) + 1]; }
    const std::vector<double>& corners() const { return corners_; }
    double corner_diameter_sq() const { return dc_; }
    double vertex_diameter_sq() const { return dv_; }

private:
    InstanceOptions options_;
    int m_ = 0, n_ = 0;
    std::vector<double> corners_;
    std::vector<double> vx_, vy_, vz_;  // view coordinates: screen-right, screen-up, depth
    std::vector<double> gx_, gy_, gz_;  // g(c) in view coordinates
    std::vector<double> corner_pairs_;  // n x n, normalised by Dc
    std::vector<double> corner_radius_;
    double dc_ = 0, dv_ = 0, inv_dv_ = 0;
    double pair_weight_ = 0, snap_weight_ = 0;
};

}  // namespace seamless::vap
