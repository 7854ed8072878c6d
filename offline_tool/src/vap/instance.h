// instance.h: one Vertex Assignment Problem (docs/vap.md, "Inputs" and eq. 4.2): the corners, the
// mesh vertices in view coordinates, the corner-to-mesh map g and the normalisers Dc, Dv and R's parts.
#pragma once

#include "vap/coverage.h"
#include "vap/view.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace seamless::vap {

// Assignment (coverage.h): A_i, the 0-based corner index of vertex i.

// The default neighbourhood (docs/vap.md, "Candidate lists"): when f3 is searched (w3 > 0 with a coverage
// model), each vertex's kFidelityCandidates nearest corners; otherwise every corner (the thesis' N(A),
// eq. 4.5) up to kFullNeighbourhoodCorners corners, and the kDefaultCandidates nearest above.
constexpr int kFullNeighbourhoodCorners = 256;
constexpr int kDefaultCandidates = 32;
constexpr int kFidelityCandidates = 16;
// k for n corners: `requested` when > 0, else the default above; always in [2, n].
int candidate_count_for(int n, int requested, bool fidelity_searched);

struct InstanceOptions {
    double w1 = 0.5;      // w2 = 1 - w1
    bool flip_y = true;   // eq. 4.2 with (d.y - y); false: the thesis' literal (y - a.y)
    ViewRotation view;    // mesh -> view coordinates (view.h); the identity: the mesh seen from +Z
    double w3 = 0;        // weight of the fidelity term f3 (docs/vap.md); needs a coverage model
    int candidates = 0;   // k, corners each vertex may move to; 0: the default (above); >= n: all
};

// Thrown when docs/vap.md calls the problem degenerate: Dc = 0 (fewer than two distinct corners) or Dv = 0.
class DegenerateInstance : public std::runtime_error {
public:
    enum class Part { Corners, Mesh };
    DegenerateInstance(Part part, const std::string& what) : std::runtime_error(what), part(part) {}
    Part part;
};

// The term of eq. 4.1 for a, b >= 0: h(a, b) = |a - b| / max(a, b), h(0, 0) = 0. Written without a branch
// (0 / 1 when both are 0) so that loops over it vectorise.
inline double pair_term(double a, double b) {
    const double largest = a > b ? a : b;
    return std::fabs(a - b) / (largest > 0 ? largest : 1.0);
}

class Instance {
public:
    // corners_xy: n (x, y) pixel pairs; mesh_positions: m (x, y, z) in the OBJ's own coordinates.
    // Throws DegenerateInstance, or std::invalid_argument for an empty input or w1 outside [0, 1].
    // `coverage` (optional) gives f3; without it f3 is 0 whatever w3.
    Instance(std::vector<double> corners_xy, const std::vector<double>& mesh_positions, const InstanceOptions& options,
             std::shared_ptr<const CoverageModel> coverage = nullptr);

    int vertex_count() const { return m_; }
    int corner_count() const { return n_; }
    const InstanceOptions& options() const { return options_; }
    double w1() const { return options_.w1; }
    double w2() const { return 1.0 - options_.w1; }
    double w3() const { return coverage_ ? options_.w3 : 0.0; }
    const CoverageModel* coverage() const { return coverage_.get(); }
    // The cover guard's budget (coverage.h, f4): the foreground the greedy assignment leaves uncovered, with
    // a coverage model; else kNoUncoveredBudget.
    int64_t uncovered_budget() const { return uncovered_budget_; }

    // Weights of eq. 4.4: f = pair_weight * f1 + snap_weight * f2.
    double pair_weight() const { return pair_weight_; }
    double snap_weight() const { return snap_weight_; }

    // b_ij = |v_i - v_j|^2 / Dv
    double vertex_pair(int i, int j) const {
        const double dx = vx_[i] - vx_[j], dy = vy_[i] - vy_[j], dz = vz_[i] - vz_[j];
        return (dx * dx + dy * dy + dz * dz) * inv_dv_;
    }
    // a = |c_p - c_q|^2 / Dc, from a table up to kCornerTableMax corners, else computed.
    double corner_pair(int p, int q) const {
        if (!corner_pairs_.empty()) return corner_pairs_[static_cast<size_t>(p) * n_ + q];
        const double dx = corner_x(p) - corner_x(q), dy = corner_y(p) - corner_y(q);
        return (dx * dx + dy * dy) / dc_;
    }
    // Row p of a over every q: the table's row, or `scratch` filled with it.
    const double* corner_pair_row(int p, std::vector<double>& scratch) const;
    static constexpr int kCornerTableMax = 2048;  // above it the n x n table is not kept

    // The neighbourhood: the corners vertex i may move to, nearest to its own position in the flat
    // plane first (ties: lowest index). candidate_count() == corner_count() is the thesis' N(A).
    int candidate_count() const { return k_; }
    bool full_neighbourhood() const { return k_ == n_; }
    const int32_t* candidates(int i) const {
        return full_neighbourhood() ? all_corners_.data() : &candidates_[static_cast<size_t>(i) * k_];
    }
    // |v_i - g(c)|^2
    double snap_distance(int i, int c) const {
        const double dx = vx_[i] - gx_[c], dy = vy_[i] - gy_[c], dz = vz_[i] - gz_[c];
        return dx * dx + dy * dy + dz * dz;
    }
    // max_l |g(c) - v_l|^2: R (eq. 4.3) is the largest of these over the used corners.
    double corner_radius(int c) const { return corner_radius_[c]; }
    const double* corner_radii() const { return corner_radius_.data(); }  // n of them

    Vec3 vertex_view(int i) const { return {vx_[i], vy_[i], vz_[i]}; }
    Vec3 mapped_corner_view(int c) const { return {gx_[c], gy_[c], gz_[c]}; }
    // Where corner c sits in the written flat state (docs/vap.md, "The flat state"): the corners laid out
    // as in the image, by one scale on both axes, centred on the mesh's box; g itself is that only when the
    // corners' box and the mesh's have one aspect. View and mesh coordinates.
    Vec3 flat_corner_view(int c) const;
    Vec3 flat_corner_mesh(int c) const { return view_to_mesh(flat_corner_view(c)); }
    // flat_corner_view's layout: view = (layout_x + layout_scale * x, layout_y + flip * layout_scale * y,
    // flat_depth) for a corner at pixel (x, y), flip -1 when y is flipped, else 1.
    double layout_scale() const { return layout_scale_; }
    double layout_x() const { return layout_x_; }
    double layout_y() const { return layout_y_; }
    double flat_depth() const { return gz_.empty() ? 0.0 : gz_[0]; }
    // g(c) in the mesh file's coordinates.
    Vec3 mapped_corner_mesh(int c) const { return view_to_mesh(mapped_corner_view(c)); }
    Vec3 view_to_mesh(Vec3 view) const { return options_.view.to_mesh(view); }
    // The mesh as seen along the view axis, laid on the image by g's rule backwards: vertex i at the point
    // of the corners' box that g maps onto its (x, y) (2m pixel coordinates, (x, y) pairs). Triangles drawn
    // there show how well this view's silhouette matches the image, whatever the assignment.
    std::vector<double> vertices_in_image() const;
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
    struct Box2 {
        double x0, x1, y0, y1;
    };
    Box2 corner_box_{}, mesh_box_{};  // g maps the corners' box (pixels) onto the mesh's x-y box (view)
    double layout_scale_ = 0, layout_x_ = 0, layout_y_ = 0;  // flat_corner_view: scale, then the offsets
    std::vector<double> corner_pairs_;  // n x n, normalised by Dc; empty above kCornerTableMax
    std::shared_ptr<const CoverageModel> coverage_;
    int k_ = 0;
    std::vector<int32_t> all_corners_;  // 0 .. n-1 (full neighbourhood)
    std::vector<int32_t> candidates_;   // m x k (restricted neighbourhood)
    std::vector<double> corner_radius_;
    double dc_ = 0, dv_ = 0, inv_dv_ = 0;
    double pair_weight_ = 0, snap_weight_ = 0;
    int64_t uncovered_budget_ = kNoUncoveredBudget;
};

// Section 4.4's start: each vertex takes the corner c minimising |v_i - g(c)| (ties: lowest index);
// greedy.cpp.
Assignment greedy_assignment(const Instance& instance);

}  // namespace seamless::vap
