// instance.cpp: precomputes everything of docs/vap.md that does not depend on the assignment.
#include "vap/instance.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace seamless::vap {
namespace {

// `value` at the same fraction of [to0, to1] as of [from0, from1] (counted from from1 when `reversed`), or
// the middle of [to0, to1] when either range is empty: g's rule (eq. 4.2), and with the ranges swapped its
// inverse.
double along(double value, double from0, double from1, double to0, double to1, bool reversed) {
    if (!(from1 > from0 && to1 > to0)) return 0.5 * (to0 + to1);
    return to0 + (reversed ? from1 - value : value - from0) / (from1 - from0) * (to1 - to0);
}

// max |v_i - v_j|^2 over every pair, exactly as the pairwise loop computes it. A pair reaches d0 (a pair's
// distance, found by two farthest-point sweeps) only if both its ends do: |v - c| + R >= sqrt(d0), c the
// box's middle and R the largest |v - c|. Only those ends are paired (all of them for a sphere, few for
// most meshes); the bound is loosened by 1e-9 against rounding.
double largest_squared_distance(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z) {
    const size_t m = x.size();
    const auto d2 = [&](size_t i, size_t j) {
        const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        return dx * dx + dy * dy + dz * dz;
    };
    if (m < 2) return 0;
    size_t far = 0;
    for (int sweep = 0; sweep < 2; ++sweep) {
        size_t next = far;
        for (size_t i = 0; i < m; ++i)
            if (d2(far, i) > d2(far, next)) next = i;
        far = next;
    }
    double lower = 0;
    for (size_t i = 0; i < m; ++i) lower = std::max(lower, d2(far, i));
    const auto [x0, x1] = std::minmax_element(x.begin(), x.end());
    const auto [y0, y1] = std::minmax_element(y.begin(), y.end());
    const auto [z0, z1] = std::minmax_element(z.begin(), z.end());
    const double cx = 0.5 * (*x0 + *x1), cy = 0.5 * (*y0 + *y1), cz = 0.5 * (*z0 + *z1);
    std::vector<double> from_centre(m);
    double radius = 0;
    for (size_t i = 0; i < m; ++i) {
        from_centre[i] = std::sqrt((x[i] - cx) * (x[i] - cx) + (y[i] - cy) * (y[i] - cy) + (z[i] - cz) * (z[i] - cz));
        radius = std::max(radius, from_centre[i]);
    }
    const double reach = std::sqrt(lower) * (1 - 1e-9);
    std::vector<size_t> ends;
    for (size_t i = 0; i < m; ++i)
        if (from_centre[i] + radius >= reach) ends.push_back(i);
    double largest = lower;
    for (size_t a = 0; a < ends.size(); ++a)
        for (size_t b = a + 1; b < ends.size(); ++b) largest = std::max(largest, d2(ends[a], ends[b]));
    return largest;
}

}  // namespace

int candidate_count_for(int n, int requested, bool fidelity_searched) {
    const int k = requested > 0          ? requested
                  : fidelity_searched    ? kFidelityCandidates
                  : n <= kFullNeighbourhoodCorners ? n
                                                   : kDefaultCandidates;
    return std::min(std::max(k, 2), n);
}

Instance::Instance(std::vector<double> corners_xy, const std::vector<double>& mesh_positions,
                   const InstanceOptions& options, std::shared_ptr<const CoverageModel> coverage)
    : options_(options), corners_(std::move(corners_xy)), coverage_(std::move(coverage)) {
    if (!(options.w1 >= 0.0 && options.w1 <= 1.0)) throw std::invalid_argument("w1 must lie in [0, 1]");
    if (!(options.w3 >= 0.0 && std::isfinite(options.w3))) throw std::invalid_argument("w3 must be >= 0");
    if (options.candidates < 0) throw std::invalid_argument("the candidate count must be >= 0");
    if (corners_.size() < 2 || corners_.size() % 2) throw std::invalid_argument("corners must be (x, y) pairs");
    if (mesh_positions.size() < 3 || mesh_positions.size() % 3) throw std::invalid_argument("vertices must be (x, y, z)");
    n_ = static_cast<int>(corners_.size() / 2);
    m_ = static_cast<int>(mesh_positions.size() / 3);

    // View coordinates (view.h).
    vx_.resize(m_);
    vy_.resize(m_);
    vz_.resize(m_);
    for (int i = 0; i < m_; ++i) {
        const Vec3 v = view_coordinates(options.view, mesh_positions[3 * i], mesh_positions[3 * i + 1], mesh_positions[3 * i + 2]);
        vx_[i] = v.x, vy_[i] = v.y, vz_[i] = v.z;
    }

    // Dc and Dv: the largest squared pairwise distances.
    for (int p = 0; p < n_; ++p)
        for (int q = p + 1; q < n_; ++q) {
            const double dx = corner_x(p) - corner_x(q), dy = corner_y(p) - corner_y(q);
            dc_ = std::max(dc_, dx * dx + dy * dy);
        }
    if (dc_ == 0.0)
        throw DegenerateInstance(DegenerateInstance::Part::Corners,
                                 "fewer than 2 distinct corners: the corner distances (Dc) are all 0");
    dv_ = largest_squared_distance(vx_, vy_, vz_);
    if (dv_ == 0.0 && m_ > 1)
        throw DegenerateInstance(DegenerateInstance::Part::Mesh, "all mesh vertices coincide: Dv is 0");
    inv_dv_ = dv_ > 0 ? 1.0 / dv_ : 0.0;

    if (n_ <= kCornerTableMax) {
        corner_pairs_.resize(static_cast<size_t>(n_) * n_);
        for (int p = 0; p < n_; ++p)
            for (int q = 0; q < n_; ++q) {
                const double dx = corner_x(p) - corner_x(q), dy = corner_y(p) - corner_y(q);
                corner_pairs_[static_cast<size_t>(p) * n_ + q] = (dx * dx + dy * dy) / dc_;
            }
    }

    // g (eq. 4.2): the corners' box onto the mesh's x-y box, at the mesh's lowest depth.
    double ax = corner_x(0), ay = corner_y(0), dx = ax, dy = ay;
    for (int c = 1; c < n_; ++c) {
        ax = std::min(ax, corner_x(c));
        dx = std::max(dx, corner_x(c));
        ay = std::min(ay, corner_y(c));
        dy = std::max(dy, corner_y(c));
    }
    const double mx0 = *std::min_element(vx_.begin(), vx_.end()), mx1 = *std::max_element(vx_.begin(), vx_.end());
    const double my0 = *std::min_element(vy_.begin(), vy_.end()), my1 = *std::max_element(vy_.begin(), vy_.end());
    const double min_depth = *std::min_element(vz_.begin(), vz_.end());
    corner_box_ = {ax, dx, ay, dy};
    mesh_box_ = {mx0, mx1, my0, my1};
    gx_.resize(n_);
    gy_.resize(n_);
    gz_.assign(n_, min_depth);
    for (int c = 0; c < n_; ++c) {
        // A degenerate box on either side maps that coordinate to the middle of the other box.
        gx_[c] = along(corner_x(c), ax, dx, mx0, mx1, false);
        gy_[c] = along(corner_y(c), ay, dy, my0, my1, options.flip_y);
    }

    // The written flat state: one scale for both axes, the geometric mean of g's two (so the layout has the
    // area of the mesh's box), or g's one scale where the other box side is degenerate, or the ratio of the
    // diameters where both are; the corners' box centred on the mesh's.
    const double sx = (dx > ax && mx1 > mx0) ? (mx1 - mx0) / (dx - ax) : 0.0;
    const double sy = (dy > ay && my1 > my0) ? (my1 - my0) / (dy - ay) : 0.0;
    layout_scale_ = sx > 0 && sy > 0 ? std::sqrt(sx * sy) : sx > 0 ? sx : sy > 0 ? sy : std::sqrt(dv_ / dc_);
    const double flip = options.flip_y ? -1.0 : 1.0;
    layout_x_ = 0.5 * (mx0 + mx1) - layout_scale_ * 0.5 * (ax + dx);
    layout_y_ = 0.5 * (my0 + my1) - flip * layout_scale_ * 0.5 * (ay + dy);

    corner_radius_.assign(n_, 0.0);
    for (int c = 0; c < n_; ++c)
        for (int l = 0; l < m_; ++l) corner_radius_[c] = std::max(corner_radius_[c], snap_distance(l, c));

    // The neighbourhood: every corner, or each vertex's k nearest by |v_i - g(c)| (the flat-plane
    // distance plus a constant depth), ties to the lowest index, so the greedy corner is always first.
    k_ = candidate_count_for(n_, options.candidates, coverage_ && options.w3 > 0);
    if (full_neighbourhood()) {
        all_corners_.resize(n_);
        for (int c = 0; c < n_; ++c) all_corners_[c] = c;
    } else {
        candidates_.resize(static_cast<size_t>(m_) * k_);
        std::vector<std::pair<double, int32_t>> order(n_);
        for (int i = 0; i < m_; ++i) {
            for (int c = 0; c < n_; ++c) order[c] = {snap_distance(i, c), c};
            std::partial_sort(order.begin(), order.begin() + k_, order.end());
            for (int s = 0; s < k_; ++s) candidates_[static_cast<size_t>(i) * k_ + s] = order[s].second;
        }
    }

    pair_weight_ = m_ > 1 ? 2.0 * options.w1 / (static_cast<double>(m_) * (m_ - 1)) : 0.0;
    snap_weight_ = (1.0 - options.w1) / m_;
    if (coverage_) uncovered_budget_ = Coverage(*coverage_, greedy_assignment(*this)).uncovered_after({});
}

std::vector<double> Instance::vertices_in_image() const {
    const Box2& c = corner_box_;
    const Box2& v = mesh_box_;
    std::vector<double> xy(2 * static_cast<size_t>(m_));
    for (int i = 0; i < m_; ++i) {  // g's rule backwards
        xy[2 * static_cast<size_t>(i)] = along(vx_[i], v.x0, v.x1, c.x0, c.x1, false);
        xy[2 * static_cast<size_t>(i) + 1] = along(vy_[i], v.y0, v.y1, c.y0, c.y1, options_.flip_y);
    }
    return xy;
}

const double* Instance::corner_pair_row(int p, std::vector<double>& scratch) const {
    if (!corner_pairs_.empty()) return corner_pairs_.data() + static_cast<size_t>(p) * n_;
    scratch.resize(n_);
    for (int q = 0; q < n_; ++q) scratch[q] = corner_pair(p, q);
    return scratch.data();
}

Vec3 Instance::flat_corner_view(int c) const {
    const double flip = options_.flip_y ? -1.0 : 1.0;
    return {layout_x_ + layout_scale_ * corner_x(c), layout_y_ + flip * layout_scale_ * corner_y(c), gz_[c]};
}

}  // namespace seamless::vap
