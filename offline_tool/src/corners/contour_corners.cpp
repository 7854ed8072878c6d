// contour_corners.cpp: see contour_corners.h. Regions come from cv::floodFill, outlines from
// cv::findContours and polygons from cv::approxPolyDP. Written here, because OpenCV has no such thing: the
// coverage of a region at anti-aliased pixels, the sub-pixel edge points, line fits that know how a pixel
// edge point is uncertain (cv::fitLine takes no weights and knows no staircase), and the merging of the
// vertices that approxPolyDP leaves on a staircase.
#include "corners/contour_corners.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <unordered_map>

namespace seamless::bake {
namespace {

// An edge counts as straight when every one of its edge points lies within this of its fitted line: a
// hard-edged (staircase) line's crossing points lie within 0.5 px of it, an anti-aliased one's closer.
constexpr double kStraightResidual = 0.8;
// Two sides also fit one line (Ring::merge_staircase_vertices) when every point lies within this of it
// along the pixel axis it was found on: half a pixel on a staircase, plus the fit's error.
constexpr double kStraightAxisResidual = 0.65;
// Edge points this close to a polygon vertex (its pixel centre) belong to the corner, not to an edge.
constexpr double kCornerTrim = 1.5;
// Within kCornerZone of a vertex, edge points further than kCornerOutlier from the edge's line are the
// corner's, not the edge's.
constexpr double kCornerZone = 5.0;
constexpr double kCornerOutlier = 0.55;
// Outline rings enclosing less than this (px^2, the polygon of their pixel centres: a ring around a 2 x 2
// pixel hole encloses 9) are specks.
constexpr double kMinRingArea = 8.0;
// A ring enclosing at least this (px^2, as kMinRingArea) is no speck even where it borders only mixed
// pixels: a band whose edges run along the pixel grid, anti-aliased on both sides, touches no flat pixel
// of its neighbours.
constexpr double kSpeckArea = 32.0;
// A polygon vertex this far from the chord of its neighbours is never merged away as staircase wobble
// (which approxPolyDP keeps at just over kOutlineTolerance).
constexpr double kStaircaseWobble = 2.0;
// Polygon sides shorter than this are a blunt corner's two vertices (Ring::collapse_chamfers).
constexpr double kChamfer = 2.5;
// Two reported vertices closer than this are one (the same vertex seen from the regions on both sides).
constexpr double kMergeDistance = 2.0;
// A line intersection further than this from the vertex's pixel is not trusted (nearly parallel lines).
constexpr double kMaxRefineShift = 4.0;

struct EdgePoint {
    cv::Point2d p;
    int chain = 0;             // index of the outline pixel it came from
    bool along_x = false;      // found between horizontal neighbours (else vertical ones)
    double end_distance = 0;   // while fitting an edge: distance to the nearer of its two vertices
    cv::Point inside, outside; // the two pixels it lies between
    bool hard = false;         // their coverages are exactly 1 and 0 (a hard edge: the point is a midpoint)
};

struct Line {
    bool valid = false;
    cv::Point2d point, direction;  // direction has unit length
    double max_residual = INFINITY;       // largest distance of a point from the line
    double max_axis_residual = INFINITY;  // the same along each point's pixel axis (what a staircase bounds)
};

// A point's position is uncertain along the pixel axis it was found on (by up to half a pixel on a hard
// edge), so its distance from the line counts divided by |axis . normal|: on a nearly horizontal edge the
// points found between horizontal neighbours, where the staircase steps, pin the line. Weighted total
// least squares, reweighted from the unweighted fit. (cv::fitLine takes no weights.)
Line fit_line_once(const std::vector<EdgePoint>& points) {
    Line line;
    if (points.size() < 2) return line;
    cv::Point2d normal(0, 0);
    for (int pass = 0; pass < 4; ++pass) {
        double sw = 0, mx = 0, my = 0;
        std::vector<double> weights(points.size(), 1.0);
        for (size_t i = 0; i < points.size(); ++i) {
            if (pass > 0) {
                const double cosine = std::max(0.15, std::abs(points[i].along_x ? normal.x : normal.y));
                weights[i] = 1 / (cosine * cosine);
            }
            sw += weights[i], mx += weights[i] * points[i].p.x, my += weights[i] * points[i].p.y;
        }
        mx /= sw, my /= sw;
        double sxx = 0, sxy = 0, syy = 0;
        for (size_t i = 0; i < points.size(); ++i) {
            const double dx = points[i].p.x - mx, dy = points[i].p.y - my;
            sxx += weights[i] * dx * dx, sxy += weights[i] * dx * dy, syy += weights[i] * dy * dy;
        }
        const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);  // the principal axis
        line.point = {mx, my};
        line.direction = {std::cos(angle), std::sin(angle)};
        normal = {-line.direction.y, line.direction.x};
    }
    line.max_residual = line.max_axis_residual = 0;
    for (const EdgePoint& e : points) {
        const cv::Point2d d = e.p - line.point;
        const double residual = std::abs(d.x * normal.x + d.y * normal.y);
        line.max_residual = std::max(line.max_residual, residual);
        line.max_axis_residual =
            std::max(line.max_axis_residual, residual / std::max(0.3, std::abs(e.along_x ? normal.x : normal.y)));
    }
    // Two points always fit; ask for a third before calling an edge straight.
    line.valid = true;
    if (points.size() < 3) {
        line.max_residual = std::max(line.max_residual, kStraightResidual * 0.99);
        line.max_axis_residual = std::max(line.max_axis_residual, kStraightAxisResidual * 0.99);
    }
    return line;
}

// On a hard edge a midpoint only says that the edge passes between two pixel centres, and a line fitted
// to midpoints follows the staircase (over a single step it tilts by the whole step). The exact answer is
// the set of lines that put every inside centre on one side and every outside centre on the other (the
// digital segment's preimage, a convex polygon in slope-intercept space); its centroid is the estimate.
// The slope is taken against the axis the least-squares line runs along. Invalid when no line separates.
Line preimage_line(const std::vector<EdgePoint>& points, const Line& guide) {
    Line line;
    const bool along_x = std::abs(guide.direction.x) >= std::abs(guide.direction.y);
    // Coordinates (u along, v across), centred on the guide's point: v = m u + c.
    auto uv = [&](const cv::Point& p) {
        const cv::Point2d d = cv::Point2d(p) - guide.point;
        return along_x ? cv::Point2d(d.x, d.y) : cv::Point2d(d.y, d.x);
    };
    // Which side is inside: the side the inside centres lie on, by the guide.
    double side = 0;
    for (const EdgePoint& e : points) {
        const cv::Point2d a = uv(e.inside), b = uv(e.outside);
        side += (a.y - b.y);
    }
    if (side == 0) return line;
    const double s = side > 0 ? 1 : -1;
    const double m0 = along_x ? guide.direction.y / guide.direction.x : guide.direction.x / guide.direction.y;
    // The feasible polygon in (m, c), clipped from a box around the guide by s (v - m u - c) >= 0 for inside
    // centres and <= 0 for outside ones.
    std::vector<cv::Point2d> polygon = {{m0 - 1, -3}, {m0 + 1, -3}, {m0 + 1, 3}, {m0 - 1, 3}};
    auto clip = [&](double a, double b, double d) {  // keep a m + b c <= d
        std::vector<cv::Point2d> out;
        for (size_t i = 0; i < polygon.size(); ++i) {
            const cv::Point2d& p = polygon[i];
            const cv::Point2d& q = polygon[(i + 1) % polygon.size()];
            const double fp = a * p.x + b * p.y - d, fq = a * q.x + b * q.y - d;
            if (fp <= 0) out.push_back(p);
            if ((fp < 0) != (fq < 0) && fp != fq) out.push_back(p + (q - p) * (fp / (fp - fq)));
        }
        polygon.swap(out);
    };
    for (const EdgePoint& e : points) {
        const cv::Point2d a = uv(e.inside), b = uv(e.outside);
        clip(s * a.x, s, s * a.y);       // s (a.v - m a.u - c) >= 0
        clip(-s * b.x, -s, -s * b.y);    // s (b.v - m b.u - c) <= 0
        if (polygon.size() < 3) return line;
    }
    double area = 0, cm = 0, cc = 0;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const cv::Point2d& p = polygon[i];
        const cv::Point2d& q = polygon[(i + 1) % polygon.size()];
        const double w = p.x * q.y - q.x * p.y;
        area += w, cm += (p.x + q.x) * w, cc += (p.y + q.y) * w;
    }
    if (std::abs(area) < 1e-12) return line;
    const double m = cm / (3 * area), c = cc / (3 * area);
    const cv::Point2d direction = along_x ? cv::Point2d(1, m) : cv::Point2d(m, 1);
    line.valid = true;
    line.point = guide.point + (along_x ? cv::Point2d(0, c) : cv::Point2d(c, 0));
    line.direction = direction / std::hypot(direction.x, direction.y);
    return line;
}

// Near a vertex an edge's points can belong to the other edge (an acute tip, a reflex corner): points
// there that miss the fitted line by more than a staircase does are dropped and the line refitted.
Line fit_line(std::vector<EdgePoint> points) {
    Line line = fit_line_once(points);
    for (int pass = 0; pass < 2 && line.valid && line.max_residual > kCornerOutlier; ++pass) {
        const cv::Point2d normal(-line.direction.y, line.direction.x);
        std::vector<EdgePoint> kept;
        for (const EdgePoint& e : points) {
            const cv::Point2d d = e.p - line.point;
            if (e.end_distance > kCornerZone || std::abs(d.x * normal.x + d.y * normal.y) <= kCornerOutlier) kept.push_back(e);
        }
        if (kept.size() == points.size() || kept.size() < 3) break;
        points.swap(kept);
        line = fit_line_once(points);
    }
    if (line.valid && points.size() >= 3 &&
        std::all_of(points.begin(), points.end(), [](const EdgePoint& e) { return e.hard; })) {
        const Line exact = preimage_line(points, line);
        if (exact.valid) line.point = exact.point, line.direction = exact.direction;
    }
    return line;
}

bool intersect(const Line& a, const Line& b, cv::Point2d* out) {
    const double det = a.direction.x * b.direction.y - a.direction.y * b.direction.x;
    if (std::abs(det) < std::sin(3.0 * CV_PI / 180)) return false;  // under 3 degrees: parallel
    const cv::Point2d d = b.point - a.point;
    const double t = (d.x * b.direction.y - d.y * b.direction.x) / det;
    *out = a.point + t * a.direction;
    return true;
}

double distance(const cv::Point2d& a, const cv::Point2d& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// One outline ring of one region: its pixel chain, the outline itself as sub-pixel edge points in chain
// order, and the polygon (indices into those points of its vertices).
class Ring {
public:
    // `frame_outlines`: beyond the image's frame counts as outside the region (contour_corners).
    Ring(const std::vector<cv::Point>& chain, const cv::Mat& alpha, cv::Point origin, cv::Size image, bool frame_outlines)
        : chain_(chain), frame_outlines_(frame_outlines) {
        collect_edge_points(alpha, origin, image);
    }

    // The polygon of the edge points by approxPolyDP, staircase vertices merged away.
    void fit_polygon() {
        vertices_.clear();
        if (points_.size() < 4) return;
        std::vector<cv::Point2f> outline, approx;
        for (const EdgePoint& e : points_) outline.emplace_back(static_cast<float>(e.p.x), static_cast<float>(e.p.y));
        // A hard edge's midpoints lie up to half a pixel off its line, so a chord between two of them up to a
        // pixel off: a hard-edged ring gets kHardOutlineTolerance, else approxPolyDP would split its edges.
        const size_t hard = static_cast<size_t>(std::count_if(points_.begin(), points_.end(), [](const EdgePoint& e) { return e.hard; }));
        cv::approxPolyDP(outline, approx, 2 * hard >= points_.size() ? kHardOutlineTolerance : kOutlineTolerance, true);
        const int n = static_cast<int>(outline.size());
        if (approx.size() < 3) return;
        int pos = 0;
        while (pos < n && outline[pos] != approx[0]) ++pos;
        if (pos == n) return;
        for (const cv::Point2f& v : approx) {
            int steps = 0;
            while (outline[pos] != v && steps < n) pos = (pos + 1) % n, ++steps;
            if (steps == n) return vertices_.clear();
            vertices_.push_back(pos);
        }
        if (vertices_.size() < 3) return vertices_.clear();
        merge_staircase_vertices();
        collapse_chamfers();
    }

    // Appends the ring's corners (those on the image's border rows and columns left out, unless the frame
    // outlines the ring).
    void corners(cv::Size image, std::vector<ContourCorner>* out) const {
        const size_t k = vertices_.size();
        if (k < 3) return;
        std::vector<Line> lines(k);
        for (size_t e = 0; e < k; ++e) lines[e] = fit_line(edge_points(vertices_[e], vertices_[(e + 1) % k]));
        std::vector<cv::Point2d> refined(k);
        for (size_t v = 0; v < k; ++v) {
            const Line& before = lines[(v + k - 1) % k];
            const Line& after = lines[v];
            const cv::Point2d on_outline = points_[vertices_[v]].p;
            cv::Point2d p;
            const bool straight = before.valid && after.valid && before.max_residual <= kStraightResidual &&
                                  after.max_residual <= kStraightResidual;
            refined[v] = straight && intersect(before, after, &p) && distance(p, on_outline) <= kMaxRefineShift ? p : on_outline;
        }
        for (size_t v = 0; v < k; ++v) {
            const cv::Point& pixel = chain_[points_[vertices_[v]].chain];
            if (!frame_outlines_ && (pixel.x <= 0 || pixel.y <= 0 || pixel.x >= image.width - 1 || pixel.y >= image.height - 1))
                continue;
            const cv::Point2d a = refined[v] - refined[(v + k - 1) % k], b = refined[(v + 1) % k] - refined[v];
            const double turn = std::abs(std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y));
            out->push_back({refined[v].x, refined[v].y, turn});
        }
    }

private:
    // For each chain pixel (inside, alpha >= 0.5), where the coverage crosses 0.5 towards each 4-neighbour
    // outside the region on the ring's outer side (a pixel of a 1-px neck also borders the far side); a
    // pixel's points in the chain's direction.
    void collect_edge_points(const cv::Mat& alpha, cv::Point origin, cv::Size image) {
        const int n = static_cast<int>(chain_.size());
        auto at = [&](cv::Point q) -> float {
            const cv::Point local = q - origin;
            if (local.x < 0 || local.y < 0 || local.x >= alpha.cols || local.y >= alpha.rows) return 0.0f;
            return alpha.at<float>(local);
        };
        static const cv::Point steps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        struct Candidate {
            EdgePoint point;
            double side;   // > 0: towards the normal (rotated tangent), < 0: away from it
            double along;  // position along the tangent
        };
        std::vector<Candidate> candidates;
        double votes = 0;
        for (int i = 0; i < n; ++i) {
            const cv::Point p = chain_[i];
            const cv::Point tangent = chain_[(i + 2) % n] - chain_[(i + n - 2) % n];
            const float ap = at(p);
            for (const cv::Point& s : steps) {
                const cv::Point q = p + s;
                const bool beyond = q.x < 0 || q.y < 0 || q.x >= image.width || q.y >= image.height;
                if (beyond && !frame_outlines_) continue;  // the border is no outline
                const float aq = beyond ? 0.0f : at(q);  // beyond the frame: outside, the edge on the frame
                if (aq >= 0.5f) continue;
                const double side = double(s.x) * tangent.y - double(s.y) * tangent.x;
                const double t = (ap - 0.5) / std::max(1e-6, double(ap - aq));
                EdgePoint point;
                point.p = cv::Point2d(p.x + t * s.x, p.y + t * s.y);
                point.chain = i;
                point.along_x = s.x != 0;
                point.inside = p, point.outside = q, point.hard = ap == 1.0f && aq == 0.0f;
                candidates.push_back({point,
                                      side,
                                      double(s.x) * tangent.x + double(s.y) * tangent.y});
                votes += side > 0 ? 1 : side < 0 ? -1 : 0;
            }
        }
        const double outward = votes >= 0 ? 1 : -1;
        std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
            return a.point.chain != b.point.chain ? a.point.chain < b.point.chain : a.along < b.along;
        });
        for (const Candidate& c : candidates)
            if (c.side * outward > 0) points_.push_back(c.point);
    }

    // Edge points strictly between outline points a and b (cyclic), less those near either end.
    std::vector<EdgePoint> edge_points(int a, int b, double trim_a = kCornerTrim, double trim_b = kCornerTrim) const {
        const int n = static_cast<int>(points_.size());
        const cv::Point2d pa = points_[a].p, pb = points_[b].p;
        std::vector<EdgePoint> out;
        for (int i = (a + 1) % n; i != b; i = (i + 1) % n) {
            const double da = distance(points_[i].p, pa), db = distance(points_[i].p, pb);
            if (da >= trim_a && db >= trim_b) {
                out.push_back(points_[i]);
                out.back().end_distance = std::min(da, db);
            }
        }
        if (out.size() < 3 && std::max(trim_a, trim_b) > 0.6) {  // a short edge: trim less
            const double shorter = std::max(0.6, std::min(trim_a, trim_b) / 2);
            return edge_points(a, b, std::min(trim_a, shorter), std::min(trim_b, shorter));
        }
        return out;
    }

    // approxPolyDP keeps a vertex wherever a staircase strays over its tolerance; a vertex whose two edges
    // fit one straight line is not a corner. Removes such vertices, the straightest first.
    void merge_staircase_vertices() {
        while (vertices_.size() > 3) {
            const size_t k = vertices_.size();
            size_t best = k;
            double best_residual = kStraightResidual;
            for (size_t v = 0; v < k; ++v) {
                const int before = vertices_[(v + k - 1) % k], after = vertices_[(v + 1) % k];
                const cv::Point2d chord = points_[after].p - points_[before].p, off = points_[vertices_[v]].p - points_[before].p;
                const double length = std::hypot(chord.x, chord.y);
                if (length > 0 && std::abs(chord.x * off.y - chord.y * off.x) / length >= kStaircaseWobble)
                    continue;  // strays too far from its neighbours' chord to be a staircase's wobble (a small notch, say)
                const Line joint = fit_line_once(edge_points(before, after));
                if (!joint.valid) continue;
                // Straight: within kStraightResidual of the line, or on a staircase within half a pixel (plus
                // the fit's error) of it along each point's pixel axis.
                const double residual = std::min(joint.max_residual, joint.max_axis_residual * (kStraightResidual / kStraightAxisResidual));
                if (residual <= best_residual) best_residual = residual, best = v;
            }
            if (best == k) return;
            vertices_.erase(vertices_.begin() + static_cast<long>(best));
        }
    }

    // A blunt staircase corner can come out as two vertices a pixel or two apart; sides shorter than
    // kChamfer are below what the pixels resolve, so one vertex goes and the other becomes the meeting
    // point of the longer sides around them.
    void collapse_chamfers() {
        for (size_t v = 0; vertices_.size() > 3 && v < vertices_.size();) {
            const size_t next = (v + 1) % vertices_.size();
            if (distance(points_[vertices_[v]].p, points_[vertices_[next]].p) < kChamfer) {
                vertices_.erase(vertices_.begin() + static_cast<long>(next));
                if (next < v) --v;
            } else {
                ++v;
            }
        }
    }

    std::vector<cv::Point> chain_;
    bool frame_outlines_ = false;
    std::vector<EdgePoint> points_;  // the outline, in chain order
    std::vector<int> vertices_;      // indices into points_
};

// The coverage of region `r` over `box`: 1 on its pixels, 0 on other flat regions' pixels, and on mixed
// pixels within 2 px of it the position of the pixel's colour between the colour of a flat neighbour
// (the one that explains it best) and the region's colour there; 1 when no other flat region is near.
cv::Mat region_coverage(const cv::Mat& image, const ColourRegions& regions, int r, const cv::Rect& box) {
    const int channels = image.channels();
    cv::Mat own = regions.labels(box) == r;
    cv::Mat near;
    cv::dilate(own, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    cv::Mat alpha(box.size(), CV_32F, cv::Scalar(0));
    auto colour_at = [&](int x, int y) {
        cv::Vec3d c(0, 0, 0);
        for (int k = 0; k < channels; ++k) c[k] = image.ptr<uint8_t>(y)[x * channels + k];
        return c;
    };
    for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x) {
            const int gx = box.x + x, gy = box.y + y;
            const int label = regions.labels.at<int>(gy, gx);
            if (label == r) {
                alpha.at<float>(y, x) = 1;
                continue;
            }
            if (regions.flat[label] || !near.at<uint8_t>(y, x)) continue;
            const cv::Vec3d c = colour_at(gx, gy);
            // The region's colour here (a region can be a gradient): its nearest pixel's in the window.
            cv::Vec3d cr(0, 0, 0);
            int nearest = INT_MAX;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int nx = gx + dx, ny = gy + dy;
                    if (nx < 0 || ny < 0 || nx >= image.cols || ny >= image.rows || dx * dx + dy * dy >= nearest) continue;
                    if (regions.labels.at<int>(ny, nx) == r) nearest = dx * dx + dy * dy, cr = colour_at(nx, ny);
                }
            // With no other flat region nearby it is noise (or a band of a gradient too thin to be flat) in r.
            double best_error = INFINITY, best_alpha = 1;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int nx = gx + dx, ny = gy + dy;
                    if (nx < 0 || ny < 0 || nx >= image.cols || ny >= image.rows) continue;
                    const int other = regions.labels.at<int>(ny, nx);
                    if (other == r || !regions.flat[other]) continue;
                    const cv::Vec3d cb = colour_at(nx, ny);
                    const cv::Vec3d span = cr - cb;
                    const double length2 = span.dot(span);
                    if (length2 <= 0) continue;
                    const double t = std::clamp((c - cb).dot(span) / length2, 0.0, 1.0);
                    const cv::Vec3d miss = c - (cb + t * span);
                    const double error = miss.dot(miss);
                    if (error < best_error) best_error = error, best_alpha = t;
                }
            alpha.at<float>(y, x) = static_cast<float>(best_alpha);
        }
    return alpha;
}

// A gradient comes out of the flood fill as bands kColourTolerance apart, each flat; bands whose touching
// pixels differ by at most kGradientStep per channel are one region (an edge worth an outline steps by
// more), and so are two across a band too thin to be flat (2 kGradientStep). Flat regions only: the 1-px
// strips along an anti-aliased edge, which can ramp smoothly from one side's colour to the other's, are not.
void merge_gradient_steps(const cv::Mat& image, ColourRegions* regions) {
    const int w = image.cols, h = image.rows, channels = image.channels();
    std::vector<int> parent(regions->areas.size());
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
    auto find = [&](int a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    bool merged = false;
    auto consider = [&](int x0, int y0, int x1, int y1, int step) {
        const int a = regions->labels.at<int>(y0, x0), b = regions->labels.at<int>(y1, x1);
        if (a == b || !regions->flat[a] || !regions->flat[b]) return;
        const uint8_t *p = image.ptr<uint8_t>(y0) + x0 * channels, *q = image.ptr<uint8_t>(y1) + x1 * channels;
        for (int k = 0; k < channels; ++k)
            if (std::abs(int(p[k]) - int(q[k])) > step) return;
        const int ra = find(a), rb = find(b);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb), merged = true;
    };
    // Neighbours, and pixels two apart across a pixel of no flat region (a band too thin to be flat).
    auto thin = [&](int x, int y) { return !regions->flat[regions->labels.at<int>(y, x)]; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (x + 1 < w) consider(x, y, x + 1, y, kGradientStep);
            if (y + 1 < h) consider(x, y, x, y + 1, kGradientStep);
            if (x + 2 < w && thin(x + 1, y)) consider(x, y, x + 2, y, 2 * kGradientStep);
            if (y + 2 < h && thin(x, y + 1)) consider(x, y, x, y + 2, 2 * kGradientStep);
        }
    if (!merged) return;
    for (int y = 0; y < h; ++y) {
        int* label = regions->labels.ptr<int>(y);
        for (int x = 0; x < w; ++x) label[x] = find(label[x]);
    }
    for (size_t i = 0; i < parent.size(); ++i) {
        const int root = find(static_cast<int>(i));
        if (root == static_cast<int>(i)) continue;
        regions->areas[root] += regions->areas[i];
        regions->boxes[root] |= regions->boxes[i];
        regions->areas[i] = 0;
        regions->flat[i] = false;
    }
}

}  // namespace

ColourRegions segment_colour_regions(const cv::Mat& image) {
    CV_Assert(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3));
    const int w = image.cols, h = image.rows, channels = image.channels();
    ColourRegions regions;
    regions.labels = cv::Mat(h, w, CV_32S, cv::Scalar(-1));
    cv::Mat mask = cv::Mat::zeros(h + 2, w + 2, CV_8U);
    const cv::Scalar tolerance = cv::Scalar::all(kColourTolerance);
    const int flags = 4 | cv::FLOODFILL_FIXED_RANGE | cv::FLOODFILL_MASK_ONLY | (255 << 8);
    auto alike_neighbour = [&](int x, int y) {
        const uint8_t* p = image.ptr<uint8_t>(y) + x * channels;
        auto alike = [&](int nx, int ny) {
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) return false;
            const uint8_t* q = image.ptr<uint8_t>(ny) + nx * channels;
            for (int k = 0; k < channels; ++k)
                if (std::abs(int(p[k]) - int(q[k])) > kColourTolerance) return false;
            return true;
        };
        return alike(x + 1, y) || alike(x - 1, y) || alike(x, y + 1) || alike(x, y - 1);
    };
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (regions.labels.at<int>(y, x) >= 0) continue;
            const int id = static_cast<int>(regions.areas.size());
            cv::Rect box(x, y, 1, 1);
            int area = 1;
            if (alike_neighbour(x, y)) {
                area = cv::floodFill(image, mask, cv::Point(x, y), cv::Scalar(), &box, tolerance, tolerance, flags);
                for (int yy = box.y; yy < box.y + box.height; ++yy) {
                    uint8_t* m = mask.ptr<uint8_t>(yy + 1) + 1;
                    int* label = regions.labels.ptr<int>(yy);
                    for (int xx = box.x; xx < box.x + box.width; ++xx)
                        if (m[xx] == 255) m[xx] = 1, label[xx] = id;
                }
            } else {  // a pixel unlike its four neighbours (most anti-aliased edge pixels): a region of its own
                mask.at<uint8_t>(y + 1, x + 1) = 1;
                regions.labels.at<int>(y, x) = id;
            }
            cv::Vec3d colour(0, 0, 0);
            for (int k = 0; k < channels; ++k) colour[k] = image.ptr<uint8_t>(y)[x * channels + k];
            regions.colours.push_back(colour);
            regions.areas.push_back(area);
            regions.boxes.push_back(box);
        }
    }
    // Flat: big enough and with a pixel whose 8 neighbours all share its region.
    std::vector<bool> has_core(regions.areas.size(), false);
    for (int y = 1; y + 1 < h; ++y) {
        const int *up = regions.labels.ptr<int>(y - 1), *row = regions.labels.ptr<int>(y),
                  *down = regions.labels.ptr<int>(y + 1);
        for (int x = 1; x + 1 < w; ++x) {
            const int l = row[x];
            if (has_core[l]) continue;
            if (up[x - 1] == l && up[x] == l && up[x + 1] == l && row[x - 1] == l && row[x + 1] == l && down[x - 1] == l &&
                down[x] == l && down[x + 1] == l)
                has_core[l] = true;
        }
    }
    double flat_pixels = 0;
    regions.flat.resize(regions.areas.size());
    for (size_t r = 0; r < regions.areas.size(); ++r) {
        regions.flat[r] = has_core[r] && regions.areas[r] >= kMinRegionArea;
        if (regions.flat[r]) flat_pixels += regions.areas[r];
    }
    regions.flat_share = flat_pixels / (double(w) * h);
    merge_gradient_steps(image, &regions);
    return regions;
}

std::vector<ContourCorner> contour_corners(const cv::Mat& image, const ColourRegions& regions, int background) {
    const cv::Size size = image.size();
    const cv::Rect whole(0, 0, size.width, size.height);
    std::vector<ContourCorner> found;
    // The background, and the pieces of it that a shape across the whole image parts from it, are not
    // outlined along the frame: regions of its colour.
    const auto of_background = [&](size_t r) {
        if (background < 0) return false;
        return cv::norm(regions.colours[r] - regions.colours[static_cast<size_t>(background)], cv::NORM_INF) <= kColourTolerance;
    };
    for (size_t r = 0; r < regions.areas.size(); ++r) {
        if (!regions.flat[r]) continue;
        const cv::Rect& b = regions.boxes[r];
        const cv::Rect box = cv::Rect(b.x - 3, b.y - 3, b.width + 6, b.height + 6) & whole;
        const cv::Mat alpha = region_coverage(image, regions, static_cast<int>(r), box);
        const cv::Mat inside = alpha >= 0.5f;
        std::vector<std::vector<cv::Point>> chains;
        std::vector<cv::Vec4i> hierarchy;
        cv::findContours(inside.clone(), chains, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE, box.tl());
        // A small ring is an outline where it borders another flat region; one that borders only mixed pixels
        // is a speck (a sharp anti-aliased tip's last pixels can part from it) and has no corners of its own.
        auto borders_another_region = [&](const std::vector<cv::Point>& chain) {
            static const cv::Point steps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
            for (const cv::Point& p : chain)
                for (const cv::Point& s : steps) {
                    const cv::Point q = p + s;
                    if (!whole.contains(q)) continue;
                    const int label = regions.labels.at<int>(q);
                    if (label != static_cast<int>(r) && regions.flat[label] && box.contains(q) &&
                        !inside.at<uint8_t>(q - box.tl()))
                        return true;
                }
            return false;
        };
        for (const std::vector<cv::Point>& chain : chains) {
            const double area = std::abs(cv::contourArea(chain));
            if (chain.size() < 4 || area < kMinRingArea || (area < kSpeckArea && !borders_another_region(chain))) continue;
            Ring ring(chain, alpha, box.tl(), size, !of_background(r));
            ring.fit_polygon();
            ring.corners(size, &found);
        }
    }
    // One corner per place: the two regions along an edge both report its vertices.
    std::vector<ContourCorner> merged;
    std::vector<int> weight;
    std::unordered_map<long long, std::vector<int>> grid;
    auto key = [](long long gx, long long gy) { return gx * 1000003LL + gy; };
    for (const ContourCorner& c : found) {
        const long long gx = static_cast<long long>(std::floor(c.x / kMergeDistance)),
                        gy = static_cast<long long>(std::floor(c.y / kMergeDistance));
        int hit = -1;
        for (long long dy = -1; dy <= 1 && hit < 0; ++dy)
            for (long long dx = -1; dx <= 1 && hit < 0; ++dx) {
                const auto cell = grid.find(key(gx + dx, gy + dy));
                if (cell == grid.end()) continue;
                for (int m : cell->second)
                    if (std::hypot(merged[m].x - c.x, merged[m].y - c.y) < kMergeDistance) {
                        hit = m;
                        break;
                    }
            }
        if (hit < 0) {
            grid[key(gx, gy)].push_back(static_cast<int>(merged.size()));
            merged.push_back(c);
            weight.push_back(1);
        } else {
            ContourCorner& m = merged[hit];
            const double w = weight[hit]++;
            m.x = (m.x * w + c.x) / (w + 1);
            m.y = (m.y * w + c.y) / (w + 1);
            m.turn = std::max(m.turn, c.turn);
        }
    }
    return merged;
}

}  // namespace seamless::bake
