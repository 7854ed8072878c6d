// view_search.cpp: silhouettes seen along views, scored against the image's foreground, and the search
// over views (view_search.h; docs/vap.md, "The view search").
#include "vap/view_search.h"

#include "vap/thread_pool.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <numeric>
#include <optional>

namespace seamless::vap {

// The foreground averaged onto a coarser grid: each cell's foreground area in cells (0..1), with a
// border of empty cells so that a lookup near the edge needs no test.
struct SilhouetteScorer::Grid {
    int width = 0, height = 0;  // cells, without the border
    std::vector<float> value;   // (width + 2) x (height + 2), row-major
    double centre_x = 0, centre_y = 0, area = 0;  // in cells, x right, y down
    double unresolved_share = 0;  // of the foreground's pixels, those in cells it covers in part
    // The bilinear foreground area at (fx, fy), in cells with the border's shift (cell centres at integers,
    // the first inner cell's at 1); 0 outside.
    float at(float fx, float fy) const {
        if (!(fx >= 0 && fy >= 0 && fx < static_cast<float>(width + 1) && fy < static_cast<float>(height + 1))) return 0;
        const int ix = static_cast<int>(fx), iy = static_cast<int>(fy), stride = width + 2;
        const float tx = fx - static_cast<float>(ix), ty = fy - static_cast<float>(iy);
        const float* cell = &value[static_cast<size_t>(iy) * stride + ix];
        return (cell[0] + (cell[1] - cell[0]) * tx) * (1 - ty) + (cell[stride] + (cell[stride + 1] - cell[stride]) * tx) * ty;
    }
    // The sum of at() over points (x, y) turned and placed: (ox + c x - s y, oy - (s x + c y)), in order, as
    // float sums of 256 terms added up in double. Four points at a time, each as at() computes it.
    double sum_turned(const std::vector<float>& xs, const std::vector<float>& ys, float c, float s, float ox, float oy) const {
        typedef float F4 __attribute__((vector_size(16)));
        typedef int I4 __attribute__((vector_size(16)));
        const size_t count = xs.size();
        const int stride = width + 2;
        const F4 c4 = {c, c, c, c}, s4 = {s, s, s, s}, ox4 = {ox, ox, ox, ox}, oy4 = {oy, oy, oy, oy};
        const float wf = static_cast<float>(width + 1), hf = static_cast<float>(height + 1);
        const F4 w4 = {wf, wf, wf, wf}, h4 = {hf, hf, hf, hf}, zero = {0, 0, 0, 0}, one = {1, 1, 1, 1};
        const I4 stride4 = {stride, stride, stride, stride};
        double hits = 0;
        float row_hits = 0;
        size_t q = 0;
        for (; q + 4 <= count; q += 4) {
            F4 x, y;
            __builtin_memcpy(&x, &xs[q], sizeof x);
            __builtin_memcpy(&y, &ys[q], sizeof y);
            const F4 fx = ox4 + (c4 * x - s4 * y), fy = oy4 - (s4 * x + c4 * y);
            const I4 in = (fx >= zero) & (fy >= zero) & (fx < w4) & (fy < h4);
            const I4 ix = __builtin_convertvector(fx, I4) & in, iy = __builtin_convertvector(fy, I4) & in;
            const F4 tx = fx - __builtin_convertvector(ix, F4), ty = fy - __builtin_convertvector(iy, F4);
            const I4 index = iy * stride4 + ix;
            // A point's two cells of a row are adjacent: read as pairs, two points' to a vector, then split
            // into left and right corners (half the scalar reads of one cell at a time).
            const float* cell0 = &value[static_cast<size_t>(index[0])];
            const float* cell1 = &value[static_cast<size_t>(index[1])];
            const float* cell2 = &value[static_cast<size_t>(index[2])];
            const float* cell3 = &value[static_cast<size_t>(index[3])];
            const F4 upper_01 = {cell0[0], cell0[1], cell1[0], cell1[1]}, upper_23 = {cell2[0], cell2[1], cell3[0], cell3[1]};
            const F4 lower_01 = {cell0[stride], cell0[stride + 1], cell1[stride], cell1[stride + 1]};
            const F4 lower_23 = {cell2[stride], cell2[stride + 1], cell3[stride], cell3[stride + 1]};
            const F4 c00 = __builtin_shufflevector(upper_01, upper_23, 0, 2, 4, 6);
            const F4 c01 = __builtin_shufflevector(upper_01, upper_23, 1, 3, 5, 7);
            const F4 c10 = __builtin_shufflevector(lower_01, lower_23, 0, 2, 4, 6);
            const F4 c11 = __builtin_shufflevector(lower_01, lower_23, 1, 3, 5, 7);
            F4 v = (c00 + (c01 - c00) * tx) * (one - ty) + (c10 + (c11 - c10) * tx) * ty;
            v = reinterpret_cast<F4>(reinterpret_cast<I4>(v) & in);
            for (int l = 0; l < 4; ++l) row_hits += v[l];
            if (((q + 3) & 255) == 255) hits += row_hits, row_hits = 0;
        }
        for (; q < count; ++q) {
            const float x = xs[q], y = ys[q];
            row_hits += at(ox + (c * x - s * y), oy - (s * x + c * y));
            if ((q & 255) == 255) hits += row_hits, row_hits = 0;
        }
        return hits + row_hits;
    }
};

// A first stage's foreground turned to each of the kViewRolls rolls: sampled (bilinear) at whole cells
// around its centroid, u right and v up as a silhouette's cells, each row with its running integral (the
// samples joined by straight lines), so that a run of a silhouette's cells is summed in a few steps.
struct SilhouetteScorer::Turned {
    int radius = 0, side = 0;  // u and v from -radius to radius, sample index u + radius; beyond: 0
    std::vector<float> value, integral;  // per roll, side rows of side samples; integral: from the row's start
    // Where u falls along a row: before its first sample, between samples `index` and `index` + 1 (`t` of
    // the way), or past its last.
    struct End {
        enum Kind : char { Before, Between, Past } kind = Before;
        int index = 0;
        float t = 0;
    };
    // Where a run from (u0, v) to (u1, v) falls among the samples, the same at every roll: the row below v
    // (`row`, which may be -1) and the one above, weighted by v's place between them, and its two ends.
    struct Place {
        bool inside = false;  // v lies within the rows (else the run covers nothing)
        int row = 0;
        float t = 0;
        End from, to;
    };
    End end_at(float u) const {
        End e;
        const float p = u + static_cast<float>(radius);
        if (!(p > 0)) return e;
        if (p >= static_cast<float>(side - 1)) {
            e.kind = End::Past;
            return e;
        }
        e.kind = End::Between;
        e.index = static_cast<int>(p);
        e.t = p - static_cast<float>(e.index);
        return e;
    }
    Place place(float v, float u0, float u1) const {
        Place at;
        const float p = v + static_cast<float>(radius);
        if (!(p > -1 && p < static_cast<float>(side))) return at;
        at.inside = true;
        at.row = static_cast<int>(std::floor(p));
        at.t = p - static_cast<float>(at.row);
        at.from = end_at(u0), at.to = end_at(u1);
        return at;
    }
    // The integral along row `row` of roll `roll` from its start to `e`, the samples joined by straight lines.
    float row_integral(int roll, int row, const End& e) const {
        const size_t at = (static_cast<size_t>(roll) * side + row) * side;
        if (e.kind == End::Before) return 0;
        if (e.kind == End::Past) return integral[at + side - 1];
        const float a = value[at + e.index], b = value[at + e.index + 1];
        return integral[at + e.index] + e.t * (a + 0.5f * e.t * (b - a));
    }
    // The integral across roll `roll`'s samples over a run at `place`, linear between rows.
    double run_integral(int roll, const Place& place) const {
        if (!place.inside) return 0;
        double sum = 0;
        if (place.row >= 0) sum += (1 - place.t) * (row_integral(roll, place.row, place.to) - row_integral(roll, place.row, place.from));
        if (place.row + 1 < side)
            sum += place.t * (row_integral(roll, place.row + 1, place.to) - row_integral(roll, place.row + 1, place.from));
        return sum;
    }
};

namespace {

constexpr double kPi = 3.14159265358979323846;

// The silhouette of the mesh seen along a view on an N x N grid around its bounding circle (so that every
// roll of it fits), as the covered cells' centres relative to their centroid, screen y up, in cells; and the
// same cells as runs along the rows.
struct Silhouette {
    size_t cells = 0;
    std::vector<float> x, y;  // empty unless asked for
    struct Run {
        float y, first, last;  // the row and its first and last cell's centres, as x and y above
    };
    std::vector<Run> runs;
};

// Per triangle: 1 where its connected part (triangles sharing vertices) is closed and consistently wound,
// every directed edge once and its reverse once. Along any line such a part is crossed as often by
// triangles facing one way as the other, so its silhouette is the union of its triangles of one facing.
std::vector<uint8_t> closed_part_triangles(size_t vertex_count, const std::vector<uint32_t>& triangles) {
    const size_t count = triangles.size() / 3;
    std::vector<uint32_t> parent(vertex_count);
    std::iota(parent.begin(), parent.end(), 0u);
    const auto root = [&](uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (size_t t = 0; t < count; ++t)
        for (int e = 1; e < 3; ++e) parent[root(triangles[3 * t + e])] = root(triangles[3 * t]);
    std::vector<uint64_t> edges;
    edges.reserve(triangles.size());
    const auto edge = [](uint32_t a, uint32_t b) { return (static_cast<uint64_t>(a) << 32) | b; };
    for (size_t t = 0; t < count; ++t)
        for (int e = 0; e < 3; ++e) edges.push_back(edge(triangles[3 * t + e], triangles[3 * t + (e + 1) % 3]));
    std::sort(edges.begin(), edges.end());
    const auto occurrences = [&](uint64_t key) {
        const auto range = std::equal_range(edges.begin(), edges.end(), key);
        return range.second - range.first;
    };
    std::vector<uint8_t> open_part(vertex_count, 0);  // by root
    for (size_t t = 0; t < count; ++t)
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = triangles[3 * t + e], b = triangles[3 * t + (e + 1) % 3];
            if (occurrences(edge(a, b)) != 1 || occurrences(edge(b, a)) != 1) open_part[root(a)] = 1;
        }
    std::vector<uint8_t> closed(count);
    for (size_t t = 0; t < count; ++t) closed[t] = !open_part[root(triangles[3 * t])];
    return closed;
}

// The IoU of a silhouette scaled to the foreground's area with the foreground, from the area they share
// (clamped to that area: sampling can overshoot it).
double overlap_iou(double shared, double area) {
    const double intersection = std::min(shared, area);
    return intersection / (2 * area - intersection);
}

// floor and ceil of a grid coordinate (well inside int's range) as ints: without SSE4.1 std::floor and
// std::ceil are not one instruction, and the rasteriser takes six a triangle.
int floor_int(double x) {
    const int t = static_cast<int>(x);  // towards zero
    return t - (x < t);
}
int ceil_int(double x) {
    const int t = static_cast<int>(x);
    return t + (x > t);
}

// Triangles fewer cells wide than this have their cells tested one by one, wider ones are filled as spans:
// at the search's grids (20 to 160 cells) the tests cost less up to this width (measured on public meshes).
constexpr int kTestedWidth = 8;
// Beyond any grid coordinate: an edge function's bound where no edge bounds a row on that side.
constexpr double kFar = 1e300;

// `closed`: closed_part_triangles of `triangles`; of those parts only the triangles facing the viewer
// (positive area on the grid) are drawn. `with_cells`: the cells' list too, else the runs alone.
Silhouette rasterise(const std::vector<double>& positions, const std::vector<uint32_t>& triangles,
                     const std::vector<uint8_t>& closed, const ViewRotation& view, int n, bool with_cells) {
    Silhouette s;
    const size_t m = positions.size() / 3;
    if (m == 0 || triangles.empty()) return s;
    // Scratch kept per thread: the search draws thousands of silhouettes.
    thread_local std::vector<double> px, py;
    thread_local std::vector<uint8_t> mask;
    px.resize(m), py.resize(m);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (size_t i = 0; i < m; ++i) {
        const double* p = &positions[3 * i];
        px[i] = view.m[0][0] * p[0] + view.m[0][1] * p[1] + view.m[0][2] * p[2];
        py[i] = view.m[1][0] * p[0] + view.m[1][1] * p[1] + view.m[1][2] * p[2];
        x0 = std::min(x0, px[i]), x1 = std::max(x1, px[i]);
        y0 = std::min(y0, py[i]), y1 = std::max(y1, py[i]);
    }
    const double mx = 0.5 * (x0 + x1), my = 0.5 * (y0 + y1);
    double r2 = 0;
    for (size_t i = 0; i < m; ++i) r2 = std::max(r2, (px[i] - mx) * (px[i] - mx) + (py[i] - my) * (py[i] - my));
    const double r = std::sqrt(r2);
    if (!(r > 0) || !std::isfinite(r)) return s;
    // Grid coordinates with cell centres at integers.
    const double inv_cell = n / (2 * r);
    // Each vertex's nearest cell centres on either side, rounded once: a triangle's box of cell centres is
    // then their minima and maxima (the ceil of a minimum is the minimum of the ceils).
    struct CellBounds {
        int ceil_i, floor_i, ceil_j, floor_j;
    };
    thread_local std::vector<CellBounds> bounds;
    bounds.resize(m);
    for (size_t i = 0; i < m; ++i) {
        px[i] = (px[i] - (mx - r)) * inv_cell - 0.5;
        py[i] = (py[i] - (my - r)) * inv_cell - 0.5;
        bounds[i] = {ceil_int(px[i]), floor_int(px[i]), ceil_int(py[i]), floor_int(py[i])};
    }
    mask.assign(static_cast<size_t>(n) * n, 0);
    int covered_i0 = n, covered_i1 = -1, covered_j0 = n, covered_j1 = -1;  // the box of the cells drawn
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
        const CellBounds &ba = bounds[a], &bb = bounds[b], &bc = bounds[c];
        const int i0 = std::max({0, std::min({ba.ceil_i, bb.ceil_i, bc.ceil_i})});
        const int i1 = std::min({n - 1, std::max({ba.floor_i, bb.floor_i, bc.floor_i})});
        const int j0 = std::max({0, std::min({ba.ceil_j, bb.ceil_j, bc.ceil_j})});
        const int j1 = std::min({n - 1, std::max({ba.floor_j, bb.floor_j, bc.floor_j})});
        if (i0 > i1 || j0 > j1) continue;  // between cell centres
        const double ax = px[a], ay = py[a], bx = px[b], by = py[b], cx = px[c], cy = py[c];
        const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
        if (area == 0 || (area < 0 && closed[t / 3])) continue;
        covered_i0 = std::min(covered_i0, i0), covered_i1 = std::max(covered_i1, i1);
        covered_j0 = std::min(covered_j0, j0), covered_j1 = std::max(covered_j1, j1);
        // A cell centre is inside when its three edge functions, sign * (dx (j - y) - dy (i - x)) along each
        // edge from (x, y) (the sign: the triangle's facing), are >= 0. The sign is folded into dx and dy
        // (exactly: it is +-1), and a row's first terms are computed once.
        const double sign = area > 0 ? 1.0 : -1.0;
        struct Edge {
            double x, y, dx, dy;
        };
        const Edge edges[3] = {{ax, ay, sign * (bx - ax), sign * (by - ay)},
                               {bx, by, sign * (cx - bx), sign * (cy - by)},
                               {cx, cy, sign * (ax - cx), sign * (ay - cy)}};
        double row_terms[3];
        const auto start_row = [&](int j) {
            for (int e = 0; e < 3; ++e) row_terms[e] = edges[e].dx * (j - edges[e].y);
        };
        const auto inside = [&](int i) {
            return row_terms[0] - edges[0].dy * (i - edges[0].x) >= 0 && row_terms[1] - edges[1].dy * (i - edges[1].x) >= 0 &&
                   row_terms[2] - edges[2].dy * (i - edges[2].x) >= 0;
        };
        // A narrow triangle's cells are tested one by one: dx (j - y) - dy (i - x) >= 0 is dx (j - y) >= dy (i - x)
        // for finite values, so with each column's right sides computed once a cell costs three comparisons.
        if (i1 - i0 < kTestedWidth) {
            double column_terms[3][kTestedWidth];
            const int width = i1 - i0 + 1;
            for (int e = 0; e < 3; ++e)
                for (int q = 0; q < width; ++q) column_terms[e][q] = edges[e].dy * ((i0 + q) - edges[e].x);
            for (int j = j0; j <= j1; ++j) {
                start_row(j);
                uint8_t* row = &mask[static_cast<size_t>(j) * n + i0];
                for (int q = 0; q < width; ++q)
                    row[q] |= static_cast<uint8_t>((row_terms[0] >= column_terms[0][q]) & (row_terms[1] >= column_terms[1][q]) &
                                                   (row_terms[2] >= column_terms[2][q]));
            }
            continue;
        }
        // A wider one's inside cells in a row are one span (a triangle is convex): its ends solved from the
        // edges, and where an end lies within rounding of a cell centre, moved to where the test itself
        // changes, so that the span holds exactly the cells it accepts.
        double inverse_dy[3];
        for (int e = 0; e < 3; ++e) inverse_dy[e] = edges[e].dy != 0 ? 1 / edges[e].dy : 0;
        // Bounds this far from a cell centre decide it as the test does: their rounding is far smaller.
        constexpr double kClearOfCentre = 1e-7;
        const auto clear = [](double bound) {
            const double above = bound - floor_int(bound);
            return above > kClearOfCentre && above < 1 - kClearOfCentre;
        };
        for (int j = j0; j <= j1; ++j) {
            start_row(j);
            double lo = -kFar, hi = kFar;  // the edges' bounds on i, before the box's
            bool row_open = true;
            for (int e = 0; e < 3; ++e) {  // dx (j - y) >= dy (i - x): a bound on i, or on the row if the edge is horizontal
                if (edges[e].dy > 0) hi = std::min(hi, edges[e].x + row_terms[e] * inverse_dy[e]);
                else if (edges[e].dy < 0) lo = std::max(lo, edges[e].x + row_terms[e] * inverse_dy[e]);
                else row_open = row_open && row_terms[e] >= 0;
            }
            const double lo_in_box = std::max<double>(i0, lo), hi_in_box = std::min<double>(i1, hi);
            if (!row_open || !(lo_in_box <= hi_in_box + 1)) continue;
            int first, last;
            // A bound a cell or more beyond the box decides nothing; the box's own bounds are cell centres.
            if ((lo < i0 - 1 || clear(lo)) && (hi > i1 + 1 || clear(hi))) {
                first = std::max(i0, ceil_int(lo_in_box)), last = std::min(i1, floor_int(hi_in_box));
            } else {
                first = std::max(i0, ceil_int(lo_in_box) - 1), last = std::min(i1, floor_int(hi_in_box) + 1);
                while (first <= last && !inside(first)) ++first;
                while (last >= first && !inside(last)) --last;
            }
            if (first <= last) std::fill(mask.begin() + static_cast<size_t>(j) * n + first, mask.begin() + static_cast<size_t>(j) * n + last + 1, 1);
        }
    }
    double sx = 0, sy = 0;
    size_t count = 0;
    for (int j = covered_j0; j <= covered_j1; ++j) {  // the runs: memchr finds each run's first cell and the cell after it
        const uint8_t* row = &mask[static_cast<size_t>(j) * n];
        const uint8_t* const end = row + covered_i1 + 1;
        for (const uint8_t* at = row + covered_i0; at < end;) {
            const uint8_t* first = static_cast<const uint8_t*>(std::memchr(at, 1, static_cast<size_t>(end - at)));
            if (!first) break;
            const uint8_t* after = static_cast<const uint8_t*>(std::memchr(first, 0, static_cast<size_t>(end - first)));
            if (!after) after = end;
            const int i = static_cast<int>(first - row), last = static_cast<int>(after - row) - 1;
            s.runs.push_back({static_cast<float>(j), static_cast<float>(i), static_cast<float>(last)});
            const double cells = last - i + 1;
            count += static_cast<size_t>(last - i + 1);
            sx += 0.5 * (i + last) * cells, sy += j * cells;
            at = after;
        }
    }
    s.cells = count;
    if (count == 0) return s;
    const float cx = static_cast<float>(sx / count), cy = static_cast<float>(sy / count);
    if (with_cells) {
        s.x.resize(count), s.y.resize(count);
        size_t k = 0;
        for (const Silhouette::Run& run : s.runs) {
            const int first = static_cast<int>(run.first), cells = static_cast<int>(run.last) - first + 1;
            float* x = &s.x[k];
            float* y = &s.y[k];
            for (int c = 0; c < cells; ++c) x[c] = static_cast<float>(first + c) - cx, y[c] = run.y - cy;
            k += static_cast<size_t>(cells);
        }
    }
    for (Silhouette::Run& run : s.runs) run.y -= cy, run.first -= cx, run.last -= cx;
    return s;
}

// The rotation angle between two rotations, radians.
double angle_between(const ViewRotation& a, const ViewRotation& b) {
    double trace = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) trace += a.m[i][j] * b.m[i][j];
    return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0));
}

// Views closer than this are one view reached twice (two seeds refined to one pose, a mirror image that is
// a refined view): the search keeps one of them.
constexpr double kSameViewDegrees = 0.5;

bool same_view(const ViewRotation& a, const ViewRotation& b) { return angle_between(a, b) < kSameViewDegrees * kPi / 180; }

// A view by angles in the mesh's convention, and its score.
struct Pose {
    double azimuth = 0, elevation = 0, roll = 0;
    double score = -1;
    bool upright_only = false;  // refined with roll 0
};

ViewRotation pose_view(MeshUp up, const Pose& p) { return view_from_angles(up, p.azimuth, p.elevation, p.roll); }

// Points evenly spread over the upper half of the sphere, count / 2 of them (the upper half of a Fibonacci
// lattice of count points), as (azimuth, elevation) in degrees.
std::vector<std::pair<double, double>> upper_sphere_directions(int count) {
    std::vector<std::pair<double, double>> out;
    const double golden = kPi * (3 - std::sqrt(5.0));
    for (int k = 0; k < count / 2; ++k) {
        const double y = 1 - (k + 0.5) * 2.0 / count;
        const double azimuth = std::remainder(golden * k, 2 * kPi);
        out.push_back({azimuth * 180 / kPi, std::asin(y) * 180 / kPi});
    }
    return out;
}

// body(k) for every k < count, the threads taking the next k as each finishes one: the views' costs differ
// (a refinement's rounds, a silhouette's cells), so fixed halves would leave a thread idle.
void for_each_index(ThreadPool* pool, size_t count, const std::function<void(size_t)>& body) {
    if (!pool) {
        for (size_t k = 0; k < count; ++k) body(k);
        return;
    }
    std::atomic<size_t> next{0};
    pool->parallel_for(static_cast<size_t>(pool->size()), [&](size_t, size_t, int) {
        for (size_t k = next.fetch_add(1, std::memory_order_relaxed); k < count; k = next.fetch_add(1, std::memory_order_relaxed))
            body(k);
    });
}

// What one refinement has computed: the scores by pose, to a millionth of a degree, and the silhouettes by
// direction (of poses whose roll varies). A pattern search comes back to poses it has scored (the move
// back) and to directions it has drawn (the roll alone, the next step's rolls), and draws neither again.
struct RefineMemo {
    std::map<std::array<long long, 3>, double> scores;
    std::map<std::array<long long, 2>, std::shared_ptr<const SilhouetteScorer::Drawing>> drawings;
};

std::array<long long, 2> direction_key(double azimuth, double elevation) {
    return {std::llround(azimuth * 1e6), std::llround(elevation * 1e6)};
}

std::array<long long, 3> memo_key(double azimuth, double elevation, double roll) {
    const std::array<long long, 2> direction = direction_key(azimuth, elevation);
    return {direction[0], direction[1], std::llround(std::remainder(roll, 360.0) * 1e6)};
}

// The rolls of a pose's direction around its roll: (roll - step, roll, roll + step), the best kept; upright
// poses keep roll 0. Those not in the memo are scored from one drawing (any subset of three rolls a step
// apart is evenly spaced). In three steps, so that the moves of a round can be scored at once: look_up and
// settle read and write the memo (one thread), score_query draws and scores what look_up left (any thread).
struct RollQuery {
    Pose pose;
    std::array<double, 3> scores{};
    std::vector<int> missing;  // of the rolls, those the memo had not
    std::shared_ptr<const SilhouetteScorer::Drawing> drawing;  // the direction's, if the memo kept it
    int count() const { return pose.upright_only ? 1 : 3; }
    double first_roll(double step) const { return pose.upright_only ? 0.0 : pose.roll - step; }
};

void look_up(const RefineMemo& memo, double step, RollQuery* q) {
    for (int k = 0; k < q->count(); ++k) {
        const auto found = memo.scores.find(memo_key(q->pose.azimuth, q->pose.elevation, q->first_roll(step) + k * step));
        if (found != memo.scores.end()) q->scores[static_cast<size_t>(k)] = found->second;
        else q->missing.push_back(k);
    }
    if (q->missing.empty() || q->pose.upright_only) return;  // an upright pose's drawing is not kept: it has one roll
    const auto kept = memo.drawings.find(direction_key(q->pose.azimuth, q->pose.elevation));
    if (kept != memo.drawings.end()) q->drawing = kept->second;
}

void score_query(const SilhouetteScorer& scorer, MeshUp up, double step, int size, RollQuery* q) {
    if (q->missing.empty()) return;
    if (!q->drawing) q->drawing = scorer.draw(view_from_angles(up, q->pose.azimuth, q->pose.elevation, 0), size);
    const int gap = q->missing.size() > 1 ? q->missing[1] - q->missing[0] : 1;
    const std::vector<double> fresh = scorer.score_rolls(*q->drawing, q->first_roll(step) + q->missing[0] * step, gap * step,
                                                         static_cast<int>(q->missing.size()));
    for (size_t m = 0; m < q->missing.size(); ++m) q->scores[static_cast<size_t>(q->missing[m])] = fresh[m];
    if (q->pose.upright_only) q->drawing.reset();  // its one roll is scored: the memory serves the next drawing
}

// The query's new scores (and, unless upright, its drawing) into the memo; its pose turned to its best roll.
Pose settle(RollQuery* q, double step, RefineMemo* memo, int* scored) {
    for (int k : q->missing)
        memo->scores[memo_key(q->pose.azimuth, q->pose.elevation, q->first_roll(step) + k * step)] = q->scores[static_cast<size_t>(k)];
    *scored += static_cast<int>(q->missing.size());
    if (!q->missing.empty() && !q->pose.upright_only) memo->drawings[direction_key(q->pose.azimuth, q->pose.elevation)] = q->drawing;
    Pose pose = q->pose;
    if (pose.upright_only) {
        pose.score = q->scores[0];
        return pose;
    }
    int best = 1;
    for (int k : {0, 2})
        if (q->scores[static_cast<size_t>(k)] > q->scores[static_cast<size_t>(best)]) best = k;
    pose.roll = std::remainder(pose.roll + (best - 1) * step, 360.0);
    pose.score = q->scores[static_cast<size_t>(best)];
    return pose;
}

// Pattern search from `pose` at grid size `size`: the direction moves by `step` degrees in azimuth or
// elevation, the roll follows (or the roll alone moves by `step`); the step halves when no move helps,
// down to `last_step`. With a pool a round's moves are scored at once (the result does not depend on it).
Pose refine(const SilhouetteScorer& scorer, MeshUp up, Pose pose, int size, double step, double last_step,
            const std::function<bool()>& stopped, int* scored, ThreadPool* pool = nullptr) {
    RefineMemo memo;
    {
        RollQuery first;
        first.pose = pose;
        look_up(memo, step, &first);
        score_query(scorer, up, step, size, &first);
        pose = settle(&first, step, &memo, scored);
    }
    for (int round = 0; round < 48 && step >= last_step && !(stopped && stopped()); ++round) {
        std::vector<RollQuery> moved;
        const double moves[5][2] = {{step, 0}, {-step, 0}, {0, step}, {0, -step}, {0, 0}};  // the last: the roll alone
        for (const auto& move : moves) {
            if (pose.upright_only && move[0] == 0 && move[1] == 0) continue;  // its roll stays 0
            Pose next = pose;
            next.azimuth = std::remainder(pose.azimuth + move[0], 360.0);
            const double highest = pose.upright_only ? kUprightElevation : 90.0;
            next.elevation = std::clamp(pose.elevation + move[1], -highest, highest);
            if (next.elevation == pose.elevation && move[1] != 0) continue;
            moved.emplace_back();
            moved.back().pose = next;
            look_up(memo, step, &moved.back());  // the moves' directions differ: none finds another's rolls
        }
        const auto score_move = [&](size_t k) { score_query(scorer, up, step, size, &moved[k]); };
        if (pool) for_each_index(pool, moved.size(), score_move);
        else for (size_t k = 0; k < moved.size(); ++k) score_move(k);
        Pose best = pose;
        for (RollQuery& q : moved) {
            const Pose next = settle(&q, step, &memo, scored);
            if (next.score > best.score) best = next;
        }
        if (best.score > pose.score) pose = best;
        else step /= 2;
        // The next rounds draw the pose's direction again, not the others (memory fresh from the system costs
        // more than a drawing).
        const std::array<long long, 2> kept = direction_key(pose.azimuth, pose.elevation);
        for (auto d = memo.drawings.begin(); d != memo.drawings.end();) d = d->first == kept ? std::next(d) : memo.drawings.erase(d);
    }
    return pose;
}

}  // namespace

SilhouetteScorer::SilhouetteScorer(const std::vector<double>& positions, const std::vector<uint32_t>& triangles,
                                   const CoverageTarget& foreground, const std::vector<uint32_t>& coarse_triangles)
    : full_{positions, {}, {}}, foreground_(foreground) {
    // A triangle drawn twice, or with a repeated vertex, adds nothing to a silhouette: each kept once, in
    // its first winding (closed_part_triangles reads the windings).
    std::vector<std::pair<std::array<uint32_t, 3>, size_t>> distinct;  // sorted corners, first place
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        std::array<uint32_t, 3> k = {triangles[t], triangles[t + 1], triangles[t + 2]};
        std::sort(k.begin(), k.end());
        if (k[0] != k[1] && k[1] != k[2]) distinct.push_back({k, t});
    }
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
                   distinct.end());
    for (const auto& k : distinct) full_.triangles.insert(full_.triangles.end(), triangles.begin() + k.second, triangles.begin() + k.second + 3);
    std::vector<int64_t> renumbered(positions.size() / 3, -1);
    for (uint32_t v : coarse_triangles) {
        if (renumbered[v] < 0) {
            renumbered[v] = static_cast<int64_t>(coarse_.positions.size() / 3);
            coarse_.positions.insert(coarse_.positions.end(), positions.begin() + 3 * v, positions.begin() + 3 * v + 3);
        }
        coarse_.triangles.push_back(static_cast<uint32_t>(renumbered[v]));
    }
    for (Shape* shape : {&full_, &coarse_}) shape->closed = closed_part_triangles(shape->positions.size() / 3, shape->triangles);
    const int longest = std::max(foreground.width, foreground.height);
    std::shared_ptr<const Grid> final_grid = make_grid(final_size_);
    while (final_size_ < std::min(longest, kViewFinestSize) && final_grid->unresolved_share > kViewUnresolvedShare) {
        final_size_ = std::min({2 * final_size_, longest, kViewFinestSize});
        final_grid = make_grid(final_size_);
    }
    for (int size : {kViewRoughSize, kViewCoarseSize, kViewRefineSize}) grids_.push_back({size, make_grid(size)});
    grids_.push_back({final_size_, final_grid});
    turned_[0].size = kViewRoughSize, turned_[1].size = kViewCoarseSize;
}

const SilhouetteScorer::Turned& SilhouetteScorer::turned_at(int size) const {
    const auto slot = std::find_if(turned_.begin(), turned_.end(), [&](const TurnedSlot& t) { return t.size == size; });
    assert(slot != turned_.end());
    std::call_once(slot->made, [&] { slot->turned = make_turned(*stage_grid(size)); });
    return *slot->turned;
}

void SilhouetteScorer::prepare_turns(int size) const { turned_at(size); }

std::shared_ptr<const SilhouetteScorer::Turned> SilhouetteScorer::make_turned(const Grid& f) {
    auto t = std::make_shared<Turned>();
    const int stride = f.width + 2;
    const double ox = f.centre_x + 0.5, oy = f.centre_y + 0.5;  // the centroid in the border's coordinates
    double reach = 0;  // the farthest foreground cell's centre from the centroid
    for (int y = 1; y <= f.height; ++y)
        for (int x = 1; x <= f.width; ++x)
            if (f.value[static_cast<size_t>(y) * stride + x] > 0) reach = std::max(reach, std::hypot(x - ox, y - oy));
    t->radius = static_cast<int>(std::ceil(reach)) + 2;  // and the bilinear lookup's cell beyond it
    t->side = 2 * t->radius + 1;
    const size_t row = static_cast<size_t>(t->side), plane = row * row;
    t->value.assign(plane * kViewRolls, 0.0f);
    t->integral.assign(plane * kViewRolls, 0.0f);
    for (int r = 0; r < kViewRolls; ++r) {
        const double a = 2 * kPi * r / kViewRolls, c = std::cos(a), s = std::sin(a);
        for (int j = 0; j < t->side; ++j) {
            float* value = &t->value[r * plane + j * row];
            float* integral = &t->integral[r * plane + j * row];
            const double v = j - t->radius;
            for (int i = 0; i < t->side; ++i) {
                const double u = i - t->radius;  // turned as score_rolls turns a silhouette's cell
                value[i] = f.at(static_cast<float>(ox + (c * u - s * v)), static_cast<float>(oy - (s * u + c * v)));
                if (i > 0) integral[i] = integral[i - 1] + 0.5f * (value[i - 1] + value[i]);
            }
        }
    }
    return t;
}

const SilhouetteScorer::Shape& SilhouetteScorer::shape_at(int size) const {
    return size < kViewFinalSize && !coarse_.triangles.empty() ? coarse_ : full_;
}

const SilhouetteScorer::Grid* SilhouetteScorer::stage_grid(int size) const {
    for (const auto& [s, grid] : grids_)
        if (s == size) return grid.get();
    return nullptr;
}

std::shared_ptr<const SilhouetteScorer::Grid> SilhouetteScorer::make_grid(int size) const {
    auto grid = std::make_shared<Grid>();
    const int w = foreground_.width, h = foreground_.height;
    const double factor = std::max(1.0, static_cast<double>(std::max(w, h)) / size);  // working pixels a cell
    grid->width = std::max(1, static_cast<int>(std::ceil(w / factor)));
    grid->height = std::max(1, static_cast<int>(std::ceil(h / factor)));
    const int stride = grid->width + 2;
    grid->value.assign(static_cast<size_t>(stride) * (grid->height + 2), 0.0f);
    const double cell_share = 1.0 / (factor * factor);
    std::vector<uint32_t> pixels(static_cast<size_t>(grid->width) * grid->height, 0), inside(pixels.size(), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int cx = std::min(grid->width - 1, static_cast<int>(x / factor));
            const int cy = std::min(grid->height - 1, static_cast<int>(y / factor));
            const size_t cell = static_cast<size_t>(cy) * grid->width + cx;
            ++pixels[cell];
            if (foreground_.foreground[static_cast<size_t>(y) * w + x]) {
                ++inside[cell];
                grid->value[static_cast<size_t>(cy + 1) * stride + cx + 1] += static_cast<float>(cell_share);
            }
        }
    uint64_t part = 0, all = 0;
    for (size_t c = 0; c < pixels.size(); ++c) {
        all += inside[c];
        if (inside[c] > 0 && inside[c] < pixels[c]) part += inside[c];
    }
    grid->unresolved_share = all > 0 ? static_cast<double>(part) / static_cast<double>(all) : 0;
    double sx = 0, sy = 0, area = 0;
    for (int y = 0; y < grid->height; ++y)
        for (int x = 0; x < grid->width; ++x) {
            const double v = grid->value[static_cast<size_t>(y + 1) * stride + x + 1];
            area += v, sx += v * (x + 0.5), sy += v * (y + 0.5);
        }
    grid->area = area;
    if (area > 0) grid->centre_x = sx / area, grid->centre_y = sy / area;
    return grid;
}

struct SilhouetteScorer::Drawing {
    int size = 0;
    Silhouette silhouette;  // with its cells
};

std::shared_ptr<const SilhouetteScorer::Drawing> SilhouetteScorer::draw(const ViewRotation& view, int size) const {
    auto drawing = std::make_shared<Drawing>();
    drawing->size = size;
    const Shape& shape = shape_at(size);
    drawing->silhouette = rasterise(shape.positions, shape.triangles, shape.closed, view, size, true);
    return drawing;
}

std::vector<double> SilhouetteScorer::score_rolls(const ViewRotation& view, int size, double roll0, double step, int rolls) const {
    return score_rolls(*draw(view, size), roll0, step, rolls);
}

std::vector<double> SilhouetteScorer::score_rolls(const Drawing& drawing, double roll0, double step, int rolls) const {
    std::vector<double> scores(static_cast<size_t>(std::max(rolls, 0)), 0.0);
    std::shared_ptr<const Grid> made;  // a grid of another size, for this call
    const Grid* grid = stage_grid(drawing.size);
    if (!grid) made = make_grid(drawing.size), grid = made.get();
    const Grid& f = *grid;
    const Silhouette& s = drawing.silhouette;
    if (!(f.area > 0) || s.cells == 0) return scores;
    const double k = std::sqrt(f.area / static_cast<double>(s.cells));  // foreground cells per silhouette cell
    for (int r = 0; r < rolls; ++r) {
        const double a = (roll0 + r * step) * kPi / 180;
        const double c = std::cos(a) * k, sn = std::sin(a) * k;
        // Turned counter-clockwise on the screen (y up), then onto the foreground's grid (y down), in the
        // grid's border-shifted coordinates.
        const float cf = static_cast<float>(c), sf = static_cast<float>(sn);
        const float ox = static_cast<float>(f.centre_x + 0.5), oy = static_cast<float>(f.centre_y + 0.5);
        const double hits = f.sum_turned(s.x, s.y, cf, sf, ox, oy);
        scores[static_cast<size_t>(r)] = overlap_iou(hits * k * k, f.area);
    }
    return scores;
}

double SilhouetteScorer::score(const ViewRotation& view, int size) const { return score_rolls(view, size, 0, 0, 1)[0]; }

std::vector<double> SilhouetteScorer::score_turns(const ViewRotation& view, int size, int rolls) const {
    return score_turns_both(view, size, rolls, 0)[0];
}

std::array<std::vector<double>, 2> SilhouetteScorer::score_turns_both(const ViewRotation& view, int size, int rolls, int other_rolls) const {
    assert(rolls >= 0 && rolls <= kViewRolls && other_rolls >= 0 && other_rolls <= kViewRolls);
    std::array<std::vector<double>, 2> scores = {std::vector<double>(static_cast<size_t>(rolls), 0.0),
                                                 std::vector<double>(static_cast<size_t>(other_rolls), 0.0)};
    const Grid& f = *stage_grid(size);
    if (!(f.area > 0) || rolls + other_rolls == 0) return scores;
    const Turned& turned = turned_at(size);
    const Shape& shape = shape_at(size);
    const Silhouette s = rasterise(shape.positions, shape.triangles, shape.closed, view, size, false);
    if (s.cells == 0) return scores;
    const double k = std::sqrt(f.area / static_cast<double>(s.cells));  // foreground cells per silhouette cell
    const float kf = static_cast<float>(k), half = 0.5f * kf;
    std::vector<Turned::Place> places(s.runs.size());
    for (int side = 0; side < 2; ++side) {
        const int count = side == 0 ? rolls : other_rolls;
        if (count == 0) continue;
        // A run of cells x..x' on row y covers u from k (x - 1/2) to k (x' + 1/2) at v = k y; the other side's
        // picture is the mirror image, u reversed.
        for (size_t q = 0; q < s.runs.size(); ++q) {
            const Silhouette::Run& run = s.runs[q];
            places[q] = side == 0 ? turned.place(kf * run.y, kf * run.first - half, kf * run.last + half)
                                  : turned.place(kf * run.y, -kf * run.last - half, -kf * run.first + half);
        }
        for (int r = 0; r < count; ++r) {
            double integral = 0;
            for (const Turned::Place& place : places) integral += turned.run_integral(r, place);
            scores[static_cast<size_t>(side)][static_cast<size_t>(r)] = overlap_iou(integral * k, f.area);  // each row k cells high
        }
    }
    return scores;
}

namespace {

// The six axis directions (azimuth, elevation) of the named views, in their order.
std::vector<std::pair<double, double>> axis_directions(MeshUp up) {
    std::vector<std::pair<double, double>> directions;
    for (const char* name : {"front", "back", "left", "right", "top", "bottom"}) {
        const ViewAngles a = view_angles(up, *named_view(up, name));
        directions.push_back({a.azimuth, a.elevation});
    }
    return directions;
}

}  // namespace

ViewRotation other_side(const ViewRotation& view) {
    ViewRotation o = view;
    for (int j = 0; j < 3; ++j) o.m[0][j] = -view.m[0][j], o.m[2][j] = -view.m[2][j];
    return o;
}

std::vector<ViewRotation> axis_aligned_views(MeshUp up) {
    std::vector<ViewRotation> views;
    for (const auto& [azimuth, elevation] : axis_directions(up))
        for (double roll : {0.0, 90.0, 180.0, -90.0}) views.push_back(view_from_angles(up, azimuth, elevation, roll));
    return views;
}

namespace {

// The directions sampled: the six axis directions first, then count / 2 directions spread over the upper half
// of the sphere, then the opposite of each, in the same order: the view from the other side of a direction
// draws its silhouette's mirror image (other_side), so that one rasterisation serves both.
struct SampledDirections {
    std::vector<std::pair<double, double>> angles;  // (azimuth, elevation)
    size_t pairs = 0;
    // The opposite direction's index, or -1 for an axis direction (scored alone: a top or bottom view's roll
    // 0 is not its opposite's mirror image).
    long opposite(size_t k) const {
        if (k < 6) return -1;
        return static_cast<long>(k < 6 + pairs ? k + pairs : k - pairs);
    }
};

SampledDirections sampled_directions(MeshUp up, int count) {
    SampledDirections d;
    d.angles = axis_directions(up);
    const std::vector<std::pair<double, double>> upper = upper_sphere_directions(count);
    d.pairs = upper.size();
    for (const auto& a : upper) d.angles.push_back(a);
    for (const auto& [azimuth, elevation] : upper) d.angles.push_back({std::remainder(azimuth + 180, 360.0), -elevation});
    return d;
}

// Times the stages into ViewSearchResult::stage_seconds, one lap a stage.
class StageClock {
public:
    explicit StageClock(ViewSearchResult* result) : result_(result), last_(std::chrono::steady_clock::now()) {}
    void lap() {
        const auto now = std::chrono::steady_clock::now();
        if (stage_ < result_->stage_seconds.size()) result_->stage_seconds[stage_++] = std::chrono::duration<double>(now - last_).count();
        last_ = now;
    }

private:
    ViewSearchResult* result_;
    std::chrono::steady_clock::time_point last_;
    size_t stage_ = 0;
};

// Stage 1: every sampled direction at every roll on the rough grid; the directions kept (the six axis
// directions, the best by their best roll, the best upright by roll 0, each with those within
// kViewRoughMargin of its best) scored again on the coarse grid. The poses of that grid.
std::vector<Pose> coarse_poses(const SilhouetteScorer& scorer, const ViewSearchOptions& options, ViewSearchResult* result,
                               StageClock* clock) {
    const MeshUp up = options.mesh_up;
    const auto stopped = [&] { return options.stopped && options.stopped(); };
    const SampledDirections sampled = sampled_directions(up, options.directions);
    const std::vector<std::pair<double, double>>& directions = sampled.angles;
    const int rolls = kViewRolls;
    const double roll_step = 360.0 / rolls;
    const auto direction_view = [&](size_t k) { return view_from_angles(up, directions[k].first, directions[k].second, 0); };
    // Scores the first counts[k] rolls of direction k on grid `size` into out[k], for every k with a count,
    // an opposite pair with one rasterisation.
    // `alongside`, if given, runs as one more task (first taken) among the directions'.
    const auto score_directions = [&](int size, const std::vector<int>& counts, std::vector<std::vector<double>>* out,
                                      const std::function<void()>& alongside) {
        const size_t first = alongside ? 1 : 0;
        for_each_index(options.pool, first + 6 + sampled.pairs, [&](size_t task) {  // the axis directions and the upper half
            if (task < first) return alongside();
            const size_t k = task - first;
            if (k >= 6 && stopped()) return;  // the axis directions always
            const long opposite = sampled.opposite(k);
            const int opposite_count = opposite < 0 ? 0 : counts[static_cast<size_t>(opposite)];
            if (counts[k] == 0 && opposite_count == 0) return;
            auto both = scorer.score_turns_both(direction_view(k), size, counts[k], opposite_count);
            (*out)[k] = std::move(both[0]);
            if (opposite >= 0) (*out)[static_cast<size_t>(opposite)] = std::move(both[1]);
        });
    };
    std::vector<std::vector<double>> rough(directions.size());
    // The coarse grid's turned foreground is made by one thread while the others score the rough grid.
    score_directions(kViewRoughSize, std::vector<int>(directions.size(), rolls), &rough,
                     [&] { scorer.prepare_turns(kViewCoarseSize); });
    clock->lap();
    // Kept whole (every roll) or upright only (roll 0 alone: it was kept for its upright roll only).
    enum class Kept : char { No, Upright, Whole };
    std::vector<Kept> kept(directions.size(), Kept::No);
    std::vector<size_t> order;
    for (size_t k = 0; k < directions.size(); ++k) {
        if (rough[k].empty()) continue;
        result->views_scored += rolls;
        if (k < 6) kept[k] = Kept::Whole;
        else order.push_back(k);
    }
    const auto keep_best = [&](std::vector<size_t> among, const std::function<double(size_t)>& by, int most, Kept how) {
        std::stable_sort(among.begin(), among.end(), [&](size_t a, size_t b) { return by(a) > by(b); });
        for (size_t q = 0; q < among.size() && (q < static_cast<size_t>(std::max(most, 0)) || by(among[q]) >= by(among[0]) - kViewRoughMargin); ++q)
            if (kept[among[q]] == Kept::No || how == Kept::Whole) kept[among[q]] = how;
    };
    std::vector<size_t> upright_eligible;
    for (size_t k : order)
        if (std::fabs(directions[k].second) <= kUprightElevation) upright_eligible.push_back(k);
    keep_best(upright_eligible, [&](size_t k) { return rough[k][0]; }, options.kept_upright_directions, Kept::Upright);
    keep_best(order, [&](size_t k) { return *std::max_element(rough[k].begin(), rough[k].end()); }, options.kept_directions,
              Kept::Whole);

    std::vector<int> coarse_rolls(directions.size(), 0);
    for (size_t k = 0; k < directions.size(); ++k) coarse_rolls[k] = kept[k] == Kept::Whole ? rolls : kept[k] == Kept::Upright ? 1 : 0;
    std::vector<std::vector<double>> coarse(directions.size());
    score_directions(kViewCoarseSize, coarse_rolls, &coarse, {});
    result->kept_directions = static_cast<int>(std::count_if(kept.begin(), kept.end(), [](Kept k) { return k != Kept::No; }));
    clock->lap();
    std::vector<Pose> poses;
    for (size_t k = 0; k < directions.size(); ++k) {
        result->views_scored += static_cast<int>(coarse[k].size());
        for (size_t r = 0; r < coarse[k].size(); ++r)
            poses.push_back({directions[k].first, directions[k].second, std::remainder(r * roll_step, 360.0), coarse[k][r]});
    }
    return poses;
}

// Stage 2: the seeds, the best poses at least 15 degrees apart and the best upright ones (roll 0, refined
// with roll 0 kept), each refined on the refinement grid.
std::vector<Pose> refined_seeds(const SilhouetteScorer& scorer, const ViewSearchOptions& options,
                                const std::vector<Pose>& poses, ViewSearchResult* result) {
    const MeshUp up = options.mesh_up;
    std::vector<size_t> order(poses.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return poses[a].score > poses[b].score; });
    std::vector<Pose> seeds;
    const auto pick = [&](bool upright_only, size_t most) {
        std::vector<ViewRotation> taken;
        for (size_t k : order) {
            if (taken.size() >= most) break;
            Pose p = poses[k];
            if (upright_only && !(p.roll == 0 && std::fabs(p.elevation) <= kUprightElevation)) continue;
            const ViewRotation v = pose_view(up, p);
            if (std::any_of(taken.begin(), taken.end(), [&](const ViewRotation& t) { return angle_between(t, v) < 15 * kPi / 180; }))
                continue;
            taken.push_back(v);
            p.upright_only = upright_only;
            seeds.push_back(p);
        }
    };
    pick(false, 8);
    pick(true, 4);
    std::vector<int> refine_scored(seeds.size(), 0);
    for_each_index(options.pool, seeds.size(), [&](size_t k) {
        seeds[k] = refine(scorer, up, seeds[k], kViewRefineSize, 8, 0.5, options.stopped, &refine_scored[k]);
    });
    for (int s : refine_scored) result->views_scored += s;
    return seeds;
}

// Stage 3: the 24 axis-aligned views and the refined seeds (near duplicates dropped) scored on the final
// grid into result->ranked, best first.
void rank_finalists(const SilhouetteScorer& scorer, const ViewSearchOptions& options, const std::vector<Pose>& seeds,
                    ViewSearchResult* result) {
    const MeshUp up = options.mesh_up;
    std::vector<ViewRotation> finalists = axis_aligned_views(up);
    for (const Pose& p : seeds) {
        const ViewRotation v = pose_view(up, p);
        if (std::none_of(finalists.begin(), finalists.end(), [&](const ViewRotation& f) { return same_view(f, v); }))
            finalists.push_back(v);
    }
    result->ranked.resize(finalists.size());
    for_each_index(options.pool, finalists.size(), [&](size_t k) {
        ViewCandidate& c = result->ranked[k];
        c.view = finalists[k];
        c.score = scorer.score(c.view, scorer.final_size());
        c.axis_aligned = axis_aligned(c.view);
        c.upright = upright(up, c.view);
    });
    result->views_scored += static_cast<int>(finalists.size());
    std::stable_sort(result->ranked.begin(), result->ranked.end(),
                     [](const ViewCandidate& a, const ViewCandidate& b) { return a.score > b.score; });
}

// The lowest score a preferred view may have: within kViewPreferMargin of the best, and no lower than the
// best axis-aligned view.
double preference_floor(const ViewSearchResult& result) {
    double best_axis = 0;
    for (const ViewCandidate& c : result.ranked)
        if (c.axis_aligned) best_axis = std::max(best_axis, c.score);
    return std::max(result.ranked.front().score - kViewPreferMargin, best_axis);
}

// The views the preference keeps: those at or above the floor, upright ones only where any is, and of those
// axis-aligned ones only where their best is within kViewAxisMargin of the group's best.
struct PreferredClass {
    double floor = 0;
    bool upright_only = false, axis_only = false;
    bool contains(const ViewCandidate& c) const {
        return c.score >= floor && (c.upright || !upright_only) && (c.axis_aligned || !axis_only);
    }
};

// The preference's class and its near ties (within kViewTieMargin of its best) into result->preferred.
PreferredClass choose_preferred(ViewSearchResult* result) {
    PreferredClass chosen;
    chosen.floor = preference_floor(*result);
    const auto best_in = [&](const PreferredClass& in) {
        double top = -1;
        for (const ViewCandidate& c : result->ranked)
            if (in.contains(c)) top = std::max(top, c.score);
        return top;
    };
    for (const bool upright_only : {true, false}) {
        PreferredClass group = chosen;
        group.upright_only = upright_only;
        const double group_best = best_in(group);
        if (group_best < 0) continue;
        PreferredClass axis = group;
        axis.axis_only = true;
        chosen = best_in(axis) >= group_best - kViewAxisMargin ? axis : group;
        break;
    }
    const double class_best = best_in(chosen);
    for (const ViewCandidate& c : result->ranked)
        if (chosen.contains(c) && c.score >= class_best - kViewTieMargin) result->preferred.push_back(c);
    return chosen;
}

// A preferred view seen from below (more than kViewBelowElevation) yields to the view from the other side
// where that scores within kViewAxisMargin of it and no lower than the floor (turned to its best roll where
// the view is not upright): the mirror image of its silhouette, alike on a mirror-symmetric object. Failing
// that, it yields to the best ranked view of the preference's class seen from above within the same margin
// (a cup whose mirror image has its handle on the wrong side). Designers draw from the front or above (a
// cup's opening, not its foot), and the silhouette tells the two apart by little. The ranking shows the
// views taken.
void prefer_seen_from_above(const SilhouetteScorer& scorer, const ViewSearchOptions& options, const PreferredClass& in,
                            ViewSearchResult* result) {
    const MeshUp up = options.mesh_up;
    const auto from_below = [&](const ViewCandidate& c) { return view_angles(up, c.view).elevation < -kViewBelowElevation; };
    const size_t count = result->preferred.size();
    // The mirror image of a turned picture is turned the other way: its best roll, every 5 degrees. One such
    // view at a time, its rolls split among the threads (its drawing then freed: memory fresh from the
    // system costs more than a drawing).
    constexpr int kMirrorRolls = 72, kRollsATask = 12, kTasksAView = kMirrorRolls / kRollsATask;
    constexpr double kMirrorRollStep = 360.0 / kMirrorRolls;
    std::vector<std::vector<double>> mirror_rolls(count);
    for (size_t k = 0; k < count; ++k) {
        if (!from_below(result->preferred[k]) || result->preferred[k].upright) continue;
        const std::shared_ptr<const SilhouetteScorer::Drawing> mirrored = scorer.draw(other_side(result->preferred[k].view), scorer.final_size());
        mirror_rolls[k].resize(kMirrorRolls);
        for_each_index(options.pool, kTasksAView, [&](size_t task) {
            const int first = static_cast<int>(task) * kRollsATask;
            const std::vector<double> part = scorer.score_rolls(*mirrored, first * kMirrorRollStep, kMirrorRollStep, kRollsATask);
            std::copy(part.begin(), part.end(), mirror_rolls[k].begin() + first);
        });
    }
    std::vector<std::optional<ViewCandidate>> taken(count);
    std::vector<int> scored(count, 0);
    for_each_index(options.pool, count, [&](size_t k) {
        const ViewCandidate& c = result->preferred[k];
        if (!from_below(c)) return;
        const double lowest = std::max(c.score - kViewAxisMargin, in.floor);
        ViewCandidate o;
        o.view = other_side(c.view);
        if (!c.upright) {
            const std::vector<double>& rolls = mirror_rolls[k];
            const size_t r = static_cast<size_t>(std::max_element(rolls.begin(), rolls.end()) - rolls.begin());
            const ViewAngles a = view_angles(up, o.view);
            o.view = view_from_angles(up, a.azimuth, a.elevation, a.roll + kMirrorRollStep * static_cast<double>(r));
            scored[k] += kMirrorRolls;
        }
        o.score = scorer.score(o.view, scorer.final_size());
        ++scored[k];
        o.axis_aligned = axis_aligned(o.view);
        o.upright = upright(up, o.view);
        if (o.score >= lowest) {
            taken[k] = o;
            return;
        }
        for (const ViewCandidate& r : result->ranked)
            if (in.contains(r) && !from_below(r) && r.score >= lowest && (!taken[k] || r.score > taken[k]->score)) taken[k] = r;
    });
    for (int n : scored) result->views_scored += n;
    std::vector<ViewCandidate> preferred;
    for (size_t k = 0; k < taken.size(); ++k) {
        const ViewCandidate& c = taken[k] ? *taken[k] : result->preferred[k];
        if (std::any_of(preferred.begin(), preferred.end(), [&](const ViewCandidate& p) { return p.view == c.view; })) continue;
        preferred.push_back(c);
        if (std::none_of(result->ranked.begin(), result->ranked.end(), [&](const ViewCandidate& r) { return r.view == c.view; }))
            result->ranked.push_back(c);
    }
    result->preferred = preferred;
    const auto by_score = [](const ViewCandidate& a, const ViewCandidate& b) { return a.score > b.score; };
    std::stable_sort(result->preferred.begin(), result->preferred.end(), by_score);
    std::stable_sort(result->ranked.begin(), result->ranked.end(), by_score);
}

// Stage 4: the preferred upright views that are not axis-aligned polished on the final grid, kept upright
// (roll 0: one drawing a step), so that the one written is a local best where it was ranked, not where the
// refinement's coarser grid put it. A polished view only gains, so it stays preferred. Other views are the
// ranking's best within the margin already. A pose reached twice is polished once.
void polish_preferred(const SilhouetteScorer& scorer, const ViewSearchOptions& options, ViewSearchResult* result) {
    const MeshUp up = options.mesh_up;
    const std::vector<ViewCandidate> unpolished = result->preferred;
    // The views polished: their places in `preferred` and their angles there.
    struct Polished {
        size_t k;
        ViewAngles start;
    };
    std::vector<Polished> polished;
    // (k, j): view k is view j's pose reached twice (a ranked view and a mirror image, apart by rounding), polished
    // once. One pose as the refinement's memo has it: the same direction to a millionth of a degree, roll 0.
    std::vector<std::pair<size_t, size_t>> reached_twice;
    for (size_t k = 0; k < result->preferred.size(); ++k) {
        const ViewCandidate& c = result->preferred[k];
        if (c.axis_aligned || !c.upright) continue;
        const ViewAngles a = view_angles(up, c.view);
        const auto seen = std::find_if(polished.begin(), polished.end(), [&](const Polished& p) {
            return direction_key(p.start.azimuth, p.start.elevation) == direction_key(a.azimuth, a.elevation);
        });
        if (seen != polished.end()) reached_twice.push_back({k, seen->k});
        else polished.push_back({k, a});
    }
    std::vector<int> polish_scored(result->preferred.size(), 0);
    const auto polish = [&](size_t q, ThreadPool* moves_pool) {
        const auto& [k, a] = polished[q];
        ViewCandidate& c = result->preferred[k];
        Pose pose{a.azimuth, a.elevation, 0.0, c.score, true};
        pose = refine(scorer, up, pose, scorer.final_size(), 1, 0.25, options.stopped, &polish_scored[k], moves_pool);
        if (pose.score <= c.score) return;
        c.view = pose_view(up, pose);
        c.score = pose.score;
    };
    // The threads take a view each while every thread has one; the views left over (fewer than the threads)
    // share their moves between the threads, one view at a time.
    const size_t threads = options.pool ? static_cast<size_t>(options.pool->size()) : 1;
    const size_t each_alone = polished.size() - polished.size() % threads;
    for_each_index(options.pool, each_alone, [&](size_t q) { polish(q, nullptr); });
    for (size_t q = each_alone; q < polished.size(); ++q) polish(q, options.pool);
    for (const auto& [k, j] : reached_twice) result->preferred[k] = result->preferred[j];
    // The ranking shows the polished views too (after the threads: each may match any entry).
    for (size_t k = 0; k < unpolished.size(); ++k)
        for (ViewCandidate& r : result->ranked)
            if (r.view == unpolished[k].view) r = result->preferred[k];
    for (int s : polish_scored) result->views_scored += s;
    const auto by_score = [](const ViewCandidate& a, const ViewCandidate& b) { return a.score > b.score; };
    std::stable_sort(result->preferred.begin(), result->preferred.end(), by_score);
    std::stable_sort(result->ranked.begin(), result->ranked.end(), by_score);
}

// The views the later stages reach twice kept once: in `preferred` the first (the best), in `ranked` the
// one `preferred` holds, else the first. So the next candidates a report lists and the near ties the flat
// state decides between are distinct views.
void drop_repeated_views(ViewSearchResult* result) {
    std::vector<ViewCandidate> preferred;
    for (const ViewCandidate& c : result->preferred)
        if (std::none_of(preferred.begin(), preferred.end(), [&](const ViewCandidate& p) { return same_view(p.view, c.view); }))
            preferred.push_back(c);
    std::vector<ViewCandidate> ranked;
    for (const ViewCandidate& c : result->ranked) {
        const auto held = std::find_if(preferred.begin(), preferred.end(), [&](const ViewCandidate& p) { return same_view(p.view, c.view); });
        if (held != preferred.end() && !(held->view == c.view)) continue;  // the preferred one is kept
        if (std::none_of(ranked.begin(), ranked.end(), [&](const ViewCandidate& r) { return same_view(r.view, c.view); }))
            ranked.push_back(c);
    }
    result->preferred = std::move(preferred);
    result->ranked = std::move(ranked);
}

}  // namespace

ViewSearchResult search_views(const SilhouetteScorer& scorer, const ViewSearchOptions& options) {
    ViewSearchResult result;
    StageClock clock(&result);
    const std::vector<Pose> poses = coarse_poses(scorer, options, &result, &clock);
    const std::vector<Pose> seeds = refined_seeds(scorer, options, poses, &result);
    clock.lap();
    rank_finalists(scorer, options, seeds, &result);
    clock.lap();
    const PreferredClass preferred = choose_preferred(&result);
    prefer_seen_from_above(scorer, options, preferred, &result);
    clock.lap();
    polish_preferred(scorer, options, &result);
    drop_repeated_views(&result);
    clock.lap();
    return result;
}

}  // namespace seamless::vap
