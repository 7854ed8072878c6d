// coverage.cpp: f3's pixel counts (coverage.h), rasterised span by span.
#include "vap/coverage.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace seamless::vap {

CoverageModel::CoverageModel(const std::vector<double>& corners_xy, int vertex_count, std::vector<uint32_t> triangles,
                             CoverageTarget target)
    : target_(std::move(target)), triangles_(std::move(triangles)) {
    if (target_.width < 1 || target_.height < 1 ||
        target_.foreground.size() != static_cast<size_t>(target_.width) * target_.height || !(target_.scale > 0))
        throw std::invalid_argument("coverage target: the mask does not match its grid");
    if (triangles_.size() % 3) throw std::invalid_argument("coverage: triangles must be index triples");
    for (uint32_t v : triangles_)
        if (v >= static_cast<uint32_t>(vertex_count)) throw std::invalid_argument("coverage: index out of range");
    keep_distinct_triangles(vertex_count);
    for (uint8_t f : target_.foreground) foreground_count_ += f != 0;
    const size_t n = corners_xy.size() / 2;
    gx_.resize(n);
    gy_.resize(n);
    for (size_t c = 0; c < n; ++c) {
        gx_[c] = (corners_xy[2 * c] + 0.5) * target_.scale;
        gy_[c] = (corners_xy[2 * c + 1] + 0.5) * target_.scale;
    }
    // Incidence (each triangle once per vertex) and neighbours (each once), as compressed rows.
    std::vector<std::vector<int32_t>> incident(vertex_count), neighbours(vertex_count);
    for (int t = 0; t < triangle_count(); ++t) {
        const uint32_t* v = triangle(t);
        for (int k = 0; k < 3; ++k) {
            auto& list = incident[v[k]];
            if (list.empty() || list.back() != t) list.push_back(t);
            for (int l = 0; l < 3; ++l)
                if (v[l] != v[k]) neighbours[v[k]].push_back(static_cast<int32_t>(v[l]));
        }
    }
    incident_start_.push_back(0);
    neighbour_start_.push_back(0);
    for (int i = 0; i < vertex_count; ++i) {
        incident_.insert(incident_.end(), incident[i].begin(), incident[i].end());
        incident_start_.push_back(static_cast<int32_t>(incident_.size()));
        auto& list = neighbours[i];
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        neighbours_.insert(neighbours_.end(), list.begin(), list.end());
        neighbour_start_.push_back(static_cast<int32_t>(neighbours_.size()));
    }
}

void CoverageModel::keep_distinct_triangles(int vertex_count) {
    const size_t count = triangles_.size() / 3;
    const auto sorted = [&](size_t t) {
        std::array<uint32_t, 3> v = {triangles_[3 * t], triangles_[3 * t + 1], triangles_[3 * t + 2]};
        std::sort(v.begin(), v.end());
        return v;
    };
    // By smallest vertex (a counting sort), then by the other two within each group: equal triangles meet.
    std::vector<uint32_t> group(static_cast<size_t>(vertex_count) + 1, 0);
    std::vector<char> keep(count, 0);
    for (size_t t = 0; t < count; ++t) {
        const auto v = sorted(t);
        if (v[0] != v[1] && v[1] != v[2]) keep[t] = 1, ++group[v[0] + 1];
    }
    for (size_t i = 1; i < group.size(); ++i) group[i] += group[i - 1];
    std::vector<uint32_t> order(group.back());
    {
        std::vector<uint32_t> fill(group.begin(), group.end() - 1);
        for (size_t t = 0; t < count; ++t)
            if (keep[t]) order[fill[sorted(t)[0]]++] = static_cast<uint32_t>(t);
    }
    for (size_t i = 0; i + 1 < group.size(); ++i) {
        const auto begin = order.begin() + group[i], end = order.begin() + group[i + 1];
        if (end - begin < 2) continue;
        std::sort(begin, end, [&](uint32_t a, uint32_t b) {
            const auto x = sorted(a), y = sorted(b);
            return x != y ? x < y : a < b;
        });
        for (auto t = begin + 1; t != end; ++t)
            if (sorted(*t) == sorted(*(t - 1))) keep[*t] = 0;  // the first in the file stays
    }
    size_t kept = 0;
    for (size_t t = 0; t < count; ++t)
        if (keep[t]) std::copy_n(&triangles_[3 * t], 3, &triangles_[3 * kept++]);
    triangles_.resize(3 * kept);
}

Coverage::Coverage(const CoverageModel& model, const Assignment& assignment, int64_t uncovered_budget)
    : model_(model), uncovered_budget_(uncovered_budget), counts_(static_cast<size_t>(model.width()) * model.height(), 0) {
    Box box{0, 0, -1, -1};
    for (int t = 0; t < model.triangle_count(); ++t) raster(assignment, t, -1, -1, +1, &box, nullptr);
    empty_fg_.resize(static_cast<size_t>(model.width() + 1) * model.height());
    empty_bg_.resize(empty_fg_.size());
    covered_bg_.resize(empty_fg_.size());
    update_empty_prefix(0, model.height() - 1);
    empty_fg_sat_.assign(static_cast<size_t>(model.width() + 1) * (model.height() + 1), 0);
    covered_bg_sat_.assign(empty_fg_sat_.size(), 0);
    update_tables(0);
    background_sat_.assign(empty_fg_sat_.size(), 0);
    const size_t w = static_cast<size_t>(model.width()) + 1;
    for (int row = 0; row < model.height(); ++row) {
        int32_t in_row = 0;
        for (int col = 0; col < model.width(); ++col) {
            in_row += !model.foreground(static_cast<size_t>(row) * model.width() + col);
            background_sat_[(row + 1) * w + col + 1] = background_sat_[row * w + col + 1] + in_row;
        }
    }
}

void Coverage::update_tables(int row0) {
    const int width = model_.width();
    for (int row = row0; row < model_.height(); ++row) {
        const size_t base = static_cast<size_t>(row) * width;
        const int32_t* fg_above = &empty_fg_sat_[static_cast<size_t>(row) * (width + 1)];
        const int32_t* bg_above = &covered_bg_sat_[static_cast<size_t>(row) * (width + 1)];
        int32_t* fg = &empty_fg_sat_[static_cast<size_t>(row + 1) * (width + 1)];
        int32_t* bg = &covered_bg_sat_[static_cast<size_t>(row + 1) * (width + 1)];
        int32_t fg_row = 0, bg_row = 0;
        for (int col = 0; col < width; ++col) {
            const bool covered = counts_[base + col] > 0, f = model_.foreground(base + col);
            fg_row += !covered && f;
            bg_row += covered && !f;
            fg[col + 1] = fg_above[col + 1] + fg_row;
            bg[col + 1] = bg_above[col + 1] + bg_row;
        }
    }
}

int64_t Coverage::in_box(const std::vector<int32_t>& sat, double x0, double x1, double y0, double y1) const {
    // The pixels whose centres (c + 0.5) may lie in [x0, x1]: as row_span rounds.
    const int c0 = std::max(0, static_cast<int>(std::ceil(x0 - 0.5)));
    const int c1 = std::min(model_.width() - 1, static_cast<int>(std::floor(x1 - 0.5)));
    const int r0 = std::max(0, static_cast<int>(std::ceil(y0 - 0.5)));
    const int r1 = std::min(model_.height() - 1, static_cast<int>(std::floor(y1 - 0.5)));
    return c0 > c1 || r0 > r1 ? 0 : in_cells(sat, c0, c1, r0, r1);
}

double Coverage::f3_after(CoverageChange change) const {
    const int64_t intersection = totals_.intersection + change.intersection;
    const int64_t union_size = model_.foreground_count() + totals_.background + change.background;
    return union_size > 0 ? 1.0 - static_cast<double>(intersection) / static_cast<double>(union_size) : 0.0;
}

double Coverage::f4_after(CoverageChange change) const {
    const int64_t excess = uncovered_after(change) - uncovered_budget_;  // no budget: never above 0
    return excess > 0 && model_.foreground_count() > 0
               ? static_cast<double>(excess) / static_cast<double>(model_.foreground_count())
               : 0.0;
}

Coverage::FidelityTerms Coverage::fidelity_terms(int64_t uncover) const {
    FidelityTerms terms;  // as f3_after and f4_after
    terms.intersection = static_cast<double>(totals_.intersection);
    terms.union_left = static_cast<double>(model_.foreground_count() + totals_.background - uncover);
    if (model_.foreground_count() > 0) {
        terms.guard = kCoverGuardWeight / static_cast<double>(model_.foreground_count());
        terms.excess = static_cast<double>(model_.foreground_count() - totals_.intersection) - static_cast<double>(uncovered_budget_);
    }
    return terms;
}

namespace {

// One triangle on the grid, its edges as x = x0 + (y - y0) * slope, and the rows whose pixel centres it
// may hold.
struct GridTriangle {
    double x[3], y[3], slope[3];
    int row0, row1;  // row0 > row1: covers nothing (collapsed, or between pixel centres)
};

GridTriangle grid_triangle(const CoverageModel& model, const Assignment& assignment, int t, int moved, int corner) {
    GridTriangle g;
    const uint32_t* v = model.triangle(t);
    for (int k = 0; k < 3; ++k) {
        const int c = static_cast<int>(v[k]) == moved ? corner : assignment[v[k]];
        g.x[k] = model.corner_gx(c);
        g.y[k] = model.corner_gy(c);
    }
    const double area2 = (g.x[1] - g.x[0]) * (g.y[2] - g.y[0]) - (g.x[2] - g.x[0]) * (g.y[1] - g.y[0]);
    if (!(std::fabs(area2) > 1e-12)) {  // a collapsed triangle covers nothing
        g.row0 = 0, g.row1 = -1;
        return g;
    }
    for (int k = 0; k < 3; ++k) {
        const int l = k == 2 ? 0 : k + 1;
        g.slope[k] = g.y[l] != g.y[k] ? (g.x[l] - g.x[k]) / (g.y[l] - g.y[k]) : 0.0;
    }
    const double ymin = std::min({g.y[0], g.y[1], g.y[2]}), ymax = std::max({g.y[0], g.y[1], g.y[2]});
    g.row0 = std::max(0, static_cast<int>(std::ceil(ymin - 0.5)));
    g.row1 = std::min(model.height() - 1, static_cast<int>(std::floor(ymax - 0.5)));
    return g;
}

// The columns [*col0, *col1] of `row` whose pixel centres lie in the triangle (edges included); false
// when there are none. The one rule every count and every change of f3 uses.
inline bool row_span(const GridTriangle& g, int row, int width, int* col0, int* col1) {
    const double yc = row + 0.5;
    double left = HUGE_VAL, right = -HUGE_VAL;
    for (int k = 0; k < 3; ++k) {
        const int l = k == 2 ? 0 : k + 1;
        const double ya = g.y[k], yb = g.y[l];
        if (ya == yb || yc < std::min(ya, yb) || yc > std::max(ya, yb)) continue;
        const double xc = g.x[k] + (yc - ya) * g.slope[k];
        left = std::min(left, xc);
        right = std::max(right, xc);
    }
    if (!(left <= right)) return false;
    *col0 = std::max(0, static_cast<int>(std::ceil(left - 0.5)));
    *col1 = std::min(width - 1, static_cast<int>(std::floor(right - 0.5)));
    return *col0 <= *col1;
}

// The triangles of `vertex`'s fan on the grid, the vertex at `corner` (or as assigned when moved is -1),
// and the rows and grid box they may reach.
class GridFan {
public:
    GridFan(const CoverageModel& model, const Assignment& assignment, int vertex, int moved, int corner)
        : count_(static_cast<int>(model.incident_end(vertex) - model.incident_begin(vertex))) {
        if (count_ > kOnStack) heap_.resize(count_);
        tris_ = count_ > kOnStack ? heap_.data() : local_;
        for (int k = 0; k < count_; ++k) {
            GridTriangle& g = tris_[k];
            g = grid_triangle(model, assignment, model.incident_begin(vertex)[k], moved, corner);
            if (g.row0 > g.row1) continue;
            row0 = std::min(row0, g.row0), row1 = std::max(row1, g.row1);
            x0 = std::min({x0, g.x[0], g.x[1], g.x[2]}), x1 = std::max({x1, g.x[0], g.x[1], g.x[2]});
            y0 = std::min({y0, g.y[0], g.y[1], g.y[2]}), y1 = std::max({y1, g.y[0], g.y[1], g.y[2]});
        }
    }
    GridFan(const GridFan&) = delete;
    GridFan& operator=(const GridFan&) = delete;
    int size() const { return count_; }
    const GridTriangle& operator[](int k) const { return tris_[k]; }
    bool reaches(int row, int k) const { return row >= tris_[k].row0 && row <= tris_[k].row1; }

    int row0 = std::numeric_limits<int>::max(), row1 = -1;  // row0 > row1: covers nothing
    double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;

private:
    static constexpr int kOnStack = 64;
    int count_;
    GridTriangle local_[kOnStack];
    std::vector<GridTriangle> heap_;
    GridTriangle* tris_;
};

// The edges of a fan's triangles, to narrow a box's columns to those the fan may reach on some rows:
// every span row_span gives there lies within (along an edge, row_span's x is monotonic in the row, so its
// extremes over the rows are at the rows' ends or the edge's).
class FanEdges {
public:
    explicit FanEdges(const GridFan& fan) {
        if (3 * fan.size() > kOnStack) heap_.resize(3 * static_cast<size_t>(fan.size()));
        edges_ = 3 * fan.size() > kOnStack ? heap_.data() : local_;
        for (int k = 0; k < fan.size(); ++k) {
            const GridTriangle& g = fan[k];
            if (g.row0 > g.row1) continue;
            for (int e = 0; e < 3; ++e) {
                const int l = e == 2 ? 0 : e + 1;
                if (g.y[e] == g.y[l]) continue;  // row_span skips it too
                edges_[count_++] = {std::min(g.y[e], g.y[l]), std::max(g.y[e], g.y[l]), g.x[e], g.y[e], g.slope[e]};
            }
        }
    }
    FanEdges(const FanEdges&) = delete;
    FanEdges& operator=(const FanEdges&) = delete;
    // Narrows [*c0, *c1] to the columns the fan may reach on rows [top, bottom]; false when none.
    bool columns(int top, int bottom, int* c0, int* c1) const {
        const double first = top + 0.5, last = bottom + 0.5;
        double left = HUGE_VAL, right = -HUGE_VAL;
        for (const Edge* edge_at = edges_; edge_at != edges_ + count_; ++edge_at) {
            const Edge& edge = *edge_at;
            const double from = std::max(edge.y_low, first), to = std::min(edge.y_high, last);
            if (from > to) continue;
            const double x_from = edge.x + (from - edge.y) * edge.slope, x_to = edge.x + (to - edge.y) * edge.slope;
            left = std::min(left, std::min(x_from, x_to));
            right = std::max(right, std::max(x_from, x_to));
        }
        if (!(left <= right)) return false;
        constexpr double kSlack = 1e-6;  // of a pixel: a margin on what the monotonicity already gives
        *c0 = std::max(*c0, static_cast<int>(std::ceil(left - 0.5 - kSlack)));
        *c1 = std::min(*c1, static_cast<int>(std::floor(right - 0.5 + kSlack)));
        return *c0 <= *c1;
    }

private:
    struct Edge {
        double y_low, y_high, x, y, slope;  // x at y as row_span computes it: x + (y' - y) slope
    };
    static constexpr int kOnStack = 48;
    Edge local_[kOnStack];
    std::vector<Edge> heap_;
    Edge* edges_;
    int count_ = 0;
};

void grow(Coverage::Box* box, int col0, int col1, int row) {
    if (box->x0 > box->x1) {
        *box = {col0, row, col1, row};
        return;
    }
    box->x0 = std::min(box->x0, col0);
    box->x1 = std::max(box->x1, col1);
    box->y0 = std::min(box->y0, row);
    box->y1 = std::max(box->y1, row);
}

// Room for a fan's spans on one row, one a triangle: on the stack for most fans.
class RowSpans {
public:
    explicit RowSpans(int triangles) {
        if (triangles > kOnStack) heap_.resize(triangles);
        spans_ = triangles > kOnStack ? heap_.data() : local_;
    }
    RowSpans(const RowSpans&) = delete;
    RowSpans& operator=(const RowSpans&) = delete;
    // The spans of `fan`'s triangles on `row` that meet columns [c0, c1], clipped to them; their count.
    int collect(const GridFan& fan, int row, int width, int c0, int c1) {
        count_ = 0;
        for (int k = 0; k < fan.size(); ++k) {
            int col0, col1;
            if (fan.reaches(row, k) && row_span(fan[k], row, width, &col0, &col1) && col0 <= c1 && col1 >= c0)
                spans_[count_++] = {std::max(col0, c0), std::min(col1, c1)};
        }
        return count_;
    }
    std::pair<int, int>* begin() { return spans_; }
    std::pair<int, int>* end() { return spans_ + count_; }
    // fn(left, right) for each run of columns the collected spans cover, overlapping or touching spans
    // merged, so that each column is counted once (sorts the spans).
    template <typename Fn>
    void for_each_run(Fn&& fn) {
        std::sort(begin(), end());
        for (const std::pair<int, int>* span = begin(); span != end();) {
            const int left = span->first;
            int right = span->second;
            for (++span; span != end() && span->first <= right + 1; ++span) right = std::max(right, span->second);
            fn(left, right);
        }
    }

private:
    static constexpr int kOnStack = 32;
    std::pair<int, int> local_[kOnStack];
    std::vector<std::pair<int, int>> heap_;
    std::pair<int, int>* spans_;
    int count_ = 0;
};

}  // namespace

void Coverage::raster(const Assignment& assignment, int t, int moved, int corner, int sign, Box* box, Changed* changed) {
    const GridTriangle g = grid_triangle(model_, assignment, t, moved, corner);
    const int width = model_.width();
    for (int row = g.row0; row <= g.row1; ++row) {
        int col0, col1;
        if (!row_span(g, row, width, &col0, &col1)) continue;
        grow(box, col0, col1, row);
        const size_t base = static_cast<size_t>(row) * width;
        uint32_t* count = &counts_[base];
        int first[kLevels], last[kLevels];  // per level, the span of this row's changes
        for (int l = 0; l < kLevels; ++l) first[l] = width, last[l] = -1;
        int first_background[kLevels], last_background[kLevels];  // the same for the background alone
        for (int l = 0; l < kLevels; ++l) first_background[l] = width, last_background[l] = -1;
        int first_emptied = width, last_emptied = -1;  // of foreground pixels that became empty
        for (int col = col0; col <= col1; ++col) {
            uint32_t lower;
            if (sign > 0) {
                lower = count[col]++;
            } else {
                assert(count[col] > 0);
                lower = --count[col];
            }
            if (lower == 0) {
                const int64_t step = sign > 0 ? 1 : -1;
                if (model_.foreground(base + col)) {
                    totals_.intersection += step;
                    if (sign < 0) first_emptied = std::min(first_emptied, col), last_emptied = col;
                } else {
                    totals_.background += step;
                }
            }
            if (changed) {
                const int l = level_of(lower);
                first[l] = std::min(first[l], col);
                last[l] = col;
                if (!model_.foreground(base + col)) first_background[l] = std::min(first_background[l], col), last_background[l] = col;
            }
        }
        if (changed) {
            for (int l = 0; l < kLevels; ++l) {
                if (first[l] <= last[l]) grow(&changed->by_level[l], first[l], last[l], row);
                if (first_background[l] <= last_background[l])
                    grow(&changed->background_by_level[l], first_background[l], last_background[l], row);
            }
            if (first_emptied <= last_emptied) grow(&changed->emptied_foreground, first_emptied, last_emptied, row);
        }
    }
}

void Coverage::raster_fan(const Assignment& assignment, int vertex, int corner, int sign, Box* box, Changed* changed) {
    for (const int32_t* t = model_.incident_begin(vertex); t != model_.incident_end(vertex); ++t)
        raster(assignment, *t, vertex, corner, sign, box, changed);
}

namespace {

// cumulative[l] = the union of levels[0 .. l].
void unions_by_level(const Coverage::Box* levels, Coverage::Box* cumulative) {
    Coverage::Box box;
    for (int l = 0; l < Coverage::kLevels; ++l) {
        const Coverage::Box& b = levels[l];
        if (b.x0 <= b.x1) {
            if (box.x0 > box.x1) {
                box = b;
            } else {
                box.x0 = std::min(box.x0, b.x0), box.x1 = std::max(box.x1, b.x1);
                box.y0 = std::min(box.y0, b.y0), box.y1 = std::max(box.y1, b.y1);
            }
        }
        cumulative[l] = box;
    }
}

}  // namespace

void Coverage::update_empty_prefix(int row0, int row1) {
    const int width = model_.width();
    for (int row = row0; row <= row1; ++row) {
        const size_t base = static_cast<size_t>(row) * width;
        int32_t* fg = &empty_fg_[static_cast<size_t>(row) * (width + 1)];
        int32_t* bg = &empty_bg_[static_cast<size_t>(row) * (width + 1)];
        int32_t* covered_bg = &covered_bg_[static_cast<size_t>(row) * (width + 1)];
        fg[0] = bg[0] = covered_bg[0] = 0;
        for (int col = 0; col < width; ++col) {
            const bool empty = counts_[base + col] == 0, f = model_.foreground(base + col);
            fg[col + 1] = fg[col] + (empty && f);
            bg[col + 1] = bg[col] + (empty && !f);
            covered_bg[col + 1] = covered_bg[col] + (!empty && !f);
        }
    }
}

void Coverage::prepare_fan(const Assignment& assignment, int vertex, Pricer& pricer, uint64_t fan_version) const {
    pricer.vertex = vertex;
    pricer.version = fan_version;
    pricer.only_fg_pixels.clear();
    pricer.only_bg_pixels.clear();
    const GridFan fan(model_, assignment, vertex, -1, -1);
    const int width = model_.width();
    std::vector<std::pair<int, int>>& ends = pricer.ends;
    for (int row = fan.row0; row <= fan.row1; ++row) {
        // The row's runs of one multiplicity (how many of the fan's triangles hold the pixel), from the
        // spans' ends: +1 at a span's first column, -1 past its last. A pixel only the fan covers is one
        // whose count equals its multiplicity.
        ends.clear();
        for (int k = 0; k < fan.size(); ++k) {
            int col0, col1;
            if (fan.reaches(row, k) && row_span(fan[k], row, width, &col0, &col1)) ends.emplace_back(col0, 1), ends.emplace_back(col1 + 1, -1);
        }
        std::sort(ends.begin(), ends.end());
        const size_t base = static_cast<size_t>(row) * width;
        const uint32_t* count = &counts_[base];
        int multiplicity = 0;
        for (size_t e = 0; e + 1 < ends.size(); ++e) {
            multiplicity += ends[e].second;
            const int a = ends[e].first, b = ends[e + 1].first;  // the run [a, b)
            if (multiplicity <= 0 || a >= b) continue;
            const uint32_t own = static_cast<uint32_t>(multiplicity);
            bool any = false;
            for (int x = a; x < b; ++x) any |= count[x] == own;
            if (!any) continue;
            for (int x = a; x < b; ++x)
                if (count[x] == own) (model_.foreground(base + x) ? pricer.only_fg_pixels : pricer.only_bg_pixels).emplace_back(row, x);
        }
    }
    pricer.only_fg = static_cast<int64_t>(pricer.only_fg_pixels.size());
    pricer.only_bg = static_cast<int64_t>(pricer.only_bg_pixels.size());
}

CoverageChange Coverage::change(const Assignment& assignment, int vertex, int corner, Pricer& pricer,
                                uint64_t fan_version, CoverageChange* gained) const {
    CoverageChange result, empty_part;
    const bool priced = change_within(assignment, vertex, corner, pricer, fan_version, std::numeric_limits<int64_t>::max(), &result, &empty_part);
    assert(priced);
    (void)priced;
    if (gained) *gained = empty_part;
    return result;
}

bool Coverage::change_within(const Assignment& assignment, int vertex, int corner, Pricer& pricer, uint64_t fan_version,
                             int64_t most_background, CoverageChange* change, CoverageChange* gained) const {
    // After the move a pixel outside the old fan is newly covered when it was empty and the new fan
    // holds it; a pixel only the old fan covered is lost unless the new fan holds it. First the empty
    // pixels under the new fan, row by row over the rows that hold any where its edges reach.
    const GridFan fan(model_, assignment, vertex, vertex, corner);
    const int width = model_.width();
    int64_t gained_fg = 0, gained_bg = 0;
    bool within = true;
    RowSpans spans(fan.size());
    if (fan.row0 <= fan.row1) {
        const FanEdges edges(fan);
        const auto narrow = [&](int top, int bottom, int* c0, int* c1) { return edges.columns(top, bottom, c0, c1); };
        const auto empty = [&](int c0, int c1, int r0, int r1) { return empty_in_cells(c0, c1, r0, r1); };
        for_each_counted_row(empty, fan.x0, fan.x1, fan.y0, fan.y1, std::numeric_limits<int64_t>::max(), narrow, [&](int row, int c0, int c1) {
            if (spans.collect(fan, row, width, c0, c1) == 0) return true;
            const int32_t* empty_fg = &empty_fg_[static_cast<size_t>(row) * (width + 1)];
            const int32_t* empty_bg = &empty_bg_[static_cast<size_t>(row) * (width + 1)];
            spans.for_each_run([&](int left, int right) {
                gained_fg += empty_fg[right + 1] - empty_fg[left];
                gained_bg += empty_bg[right + 1] - empty_bg[left];
            });
            within = gained_bg < most_background;
            return within;
        });
    }
    *gained = {gained_fg, gained_bg};
    if (!within) return false;
    // Then which of the pixels only the old fan covers the new fan still holds (few, on few rows).
    only_covered_by(assignment, vertex, pricer, fan_version);
    const auto kept = [&](const std::vector<std::pair<int, int>>& pixels) {
        int64_t held = 0;
        for (size_t p = 0; p < pixels.size();) {
            const int row = pixels[p].first;
            const int count = row >= fan.row0 && row <= fan.row1 ? spans.collect(fan, row, width, 0, width - 1) : 0;
            for (; p < pixels.size() && pixels[p].first == row; ++p) {
                const int col = pixels[p].second;
                held += std::any_of(spans.begin(), spans.begin() + count, [&](const auto& span) { return span.first <= col && col <= span.second; });
            }
        }
        return held;
    };
    *change = {gained_fg - (pricer.only_fg - kept(pricer.only_fg_pixels)), gained_bg - (pricer.only_bg - kept(pricer.only_bg_pixels))};
    return true;
}

int64_t Coverage::in_cells(const std::vector<int32_t>& sat, int c0, int c1, int r0, int r1) const {
    const size_t w = static_cast<size_t>(model_.width()) + 1;
    return int64_t(sat[(r1 + 1) * w + c1 + 1]) - sat[r0 * w + c1 + 1] - sat[(r1 + 1) * w + c0] + sat[r0 * w + c0];
}

int64_t Coverage::empty_in_cells(int c0, int c1, int r0, int r1) const {
    return in_cells(empty_fg_sat_, c0, c1, r0, r1) + in_cells(background_sat_, c0, c1, r0, r1) -
           in_cells(covered_bg_sat_, c0, c1, r0, r1);
}

template <typename Count, typename Narrow, typename Fn>
bool Coverage::for_each_counted_row(const Count& count, double x0, double x1, double y0, double y1, int64_t limit,
                                    Narrow&& narrow, Fn&& fn) const {
    const int width = model_.width();
    const int c0 = std::max(0, static_cast<int>(std::ceil(x0 - 0.5)));
    const int c1 = std::min(width - 1, static_cast<int>(std::floor(x1 - 0.5)));
    const int r0 = std::max(0, static_cast<int>(std::ceil(y0 - 0.5)));
    const int r1 = std::min(model_.height() - 1, static_cast<int>(std::floor(y1 - 0.5)));
    if (c0 > c1 || r0 > r1) return true;
    if (count(c0, c1, r0, r1) > limit) return false;
    // Halve the rows, skipping halves the table says hold nothing where the shape may reach, down to
    // single rows. (A thin sliver across the box reaches few of its columns in any few rows.)
    // `rows` returns false once fn has asked to stop.
    const auto rows = [&](const auto& self, int top, int bottom, int left, int right) -> bool {
        if (!narrow(top, bottom, &left, &right) || count(left, right, top, bottom) == 0) return true;
        if (top < bottom) {
            const int middle = top + (bottom - top) / 2;
            // A part of the rows reaches no further than all of them.
            return self(self, top, middle, left, right) && self(self, middle + 1, bottom, left, right);
        }
        return fn(top, left, right);
    };
    rows(rows, r0, r1, c0, c1);
    return true;
}

int64_t Coverage::newly_covered_foreground(const Assignment& assignment, int vertex, int corner, double x0, double x1,
                                           double y0, double y1, int limit, int64_t* background) const {
    if (background) *background = 0;
    const GridFan fan(model_, assignment, vertex, vertex, corner);
    if (fan.row0 > fan.row1) return 0;
    // Pixels outside the triangles' own box are in none of them.
    x0 = std::max(x0, fan.x0), x1 = std::min(x1, fan.x1), y0 = std::max(y0, fan.y0), y1 = std::min(y1, fan.y1);
    const int width = model_.width();
    // Per row, the fan's spans within the box, merged, counted by the row's empty-foreground prefix: the
    // cost of a row is its triangles', whatever the number of empty pixels in it.
    RowSpans spans(fan.size());
    int64_t covered = 0, covered_bg = 0;
    const FanEdges edges(fan);
    const auto narrow = [&](int top, int bottom, int* c0, int* c1) { return edges.columns(top, bottom, c0, c1); };
    const auto empty_fg = [&](int c0, int c1, int r0, int r1) { return in_cells(empty_fg_sat_, c0, c1, r0, r1); };
    const bool few = for_each_counted_row(empty_fg, x0, x1, y0, y1, limit, narrow, [&](int row, int c0, int c1) {
        const int32_t* p = &empty_fg_[static_cast<size_t>(row) * (width + 1)];
        const int32_t* p_bg = &empty_bg_[static_cast<size_t>(row) * (width + 1)];
        spans.collect(fan, row, width, c0, c1);
        int64_t upper = 0;  // the spans' counts with their overlaps counted twice: 0 for most rows
        for (const auto& [left, right] : spans) upper += p[right + 1] - p[left];
        if (upper == 0) return true;
        spans.for_each_run([&](int left, int right) {
            covered += p[right + 1] - p[left];
            covered_bg += p_bg[right + 1] - p_bg[left];
        });
        return true;
    });
    if (background && few) *background = covered_bg;
    return few ? covered : -1;
}

int64_t Coverage::only_covered_background(const Assignment& assignment, int vertex, double x0, double x1, double y0,
                                          double y1, int limit) const {
    const GridFan fan(model_, assignment, vertex, -1, -1);
    int64_t only = 0;
    const int width = model_.width();
    // Per row, the fan's spans once, then each covered background pixel's multiplicity from them.
    RowSpans spans(fan.size());
    const FanEdges edges(fan);
    const auto narrow = [&](int top, int bottom, int* c0, int* c1) { return edges.columns(top, bottom, c0, c1); };
    const auto covered_bg = [&](int c0, int c1, int r0, int r1) { return in_cells(covered_bg_sat_, c0, c1, r0, r1); };
    const bool few = for_each_counted_row(covered_bg, x0, x1, y0, y1, limit, narrow, [&](int row, int c0, int c1) {
        if (spans.collect(fan, row, width, c0, c1) == 0) return true;
        const int32_t* p = &covered_bg_[static_cast<size_t>(row) * (width + 1)];
        for (int32_t have = p[c0]; have < p[c1 + 1]; ++have) {  // the counted pixels: where the prefix steps up
            const int col = static_cast<int>(std::upper_bound(p + c0, p + c1 + 2, have) - p) - 1;
            uint32_t multiplicity = 0;
            for (const auto& [left, right] : spans) multiplicity += left <= col && col <= right;
            only += multiplicity > 0 && counts_[static_cast<size_t>(row) * width + col] == multiplicity;
        }
        return true;
    });
    return few ? only : -1;
}

Coverage::Changed Coverage::apply(const Assignment& assignment, int vertex, int corner) {
    Changed changed;
    Box box;
    raster_fan(assignment, vertex, assignment[vertex], -1, &box, &changed);
    raster_fan(assignment, vertex, corner, +1, &box, &changed);
    unions_by_level(changed.by_level, changed.up_to_level);
    unions_by_level(changed.background_by_level, changed.background_up_to_level);
    const Box& covered = changed.by_level[0];
    if (covered.x0 <= covered.x1) {
        update_empty_prefix(covered.y0, covered.y1);
        update_tables(covered.y0);
    }
    ++version_;
    return changed;
}

Coverage::Value Coverage::evaluate(const CoverageModel& model, const Assignment& assignment, int64_t uncovered_budget) {
    const Coverage coverage(model, assignment, uncovered_budget);
    return {coverage.f3(), coverage.f4()};
}

}  // namespace seamless::vap
