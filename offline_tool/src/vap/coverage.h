// coverage.h: the fidelity term f3 of docs/vap.md: how much of the image's foreground the flat state
// covers. The flat state is the mesh's triangles with every vertex at its corner; its coverage C(A) is
// their union rasterised at pixel centres on a grid over the image, the foreground F a mask on the same
// grid, and f3(A) = 1 - |F ∩ C| / |F ∪ C| (0 when both are empty).
//
// CoverageModel holds what does not depend on the assignment (grid, mask, triangles, incidence);
// Coverage holds a per-pixel count of the flat triangles over each pixel for one assignment, so that a
// move re-rasterises only the moved vertex's triangles (old -1, new +1), never the whole mesh.
#pragma once

#include "vap/assignment.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace seamless::vap {

// The image's foreground on the working grid. Grid pixel (x, y) covers image coordinates
// [x / scale - 0.5, (x + 1) / scale - 0.5) (image pixel centres sit at integers), row-major.
struct CoverageTarget {
    int width = 0, height = 0;
    double scale = 1;                 // grid pixels per image pixel
    std::vector<uint8_t> foreground;  // width * height, 1 = foreground
};

class CoverageModel {
public:
    // corners_xy: the instance's (x, y) pixel pairs; triangles: 3 vertex indices each, < vertex_count.
    // Coverage is a union, so the model keeps each distinct triangle (its three vertices in any order) once
    // and drops those that repeat a vertex (no area in any state): 1,000,000 copies of one triangle made
    // every move of its vertices re-rasterise a million. triangle_count() and triangle(t) are the kept ones.
    CoverageModel(const std::vector<double>& corners_xy, int vertex_count, std::vector<uint32_t> triangles,
                  CoverageTarget target);

    int width() const { return target_.width; }
    int height() const { return target_.height; }
    bool foreground(size_t pixel) const { return target_.foreground[pixel] != 0; }
    int64_t foreground_count() const { return foreground_count_; }
    const CoverageTarget& target() const { return target_; }
    // Corner c in grid coordinates.
    double corner_gx(int c) const { return gx_[c]; }
    double corner_gy(int c) const { return gy_[c]; }
    int triangle_count() const { return static_cast<int>(triangles_.size() / 3); }
    const uint32_t* triangle(int t) const { return &triangles_[3 * static_cast<size_t>(t)]; }
    // The triangles that use vertex i (each once), and the other vertices of those triangles.
    const int32_t* incident_begin(int i) const { return &incident_[incident_start_[i]]; }
    const int32_t* incident_end(int i) const { return &incident_[incident_start_[i + 1]]; }
    const int32_t* neighbours_begin(int i) const { return &neighbours_[neighbour_start_[i]]; }
    const int32_t* neighbours_end(int i) const { return &neighbours_[neighbour_start_[i + 1]]; }

private:
    void keep_distinct_triangles(int vertex_count);  // of triangles_, the first of equals in their order
    CoverageTarget target_;
    int64_t foreground_count_ = 0;
    std::vector<double> gx_, gy_;
    std::vector<uint32_t> triangles_;
    std::vector<int32_t> incident_start_, incident_;
    std::vector<int32_t> neighbour_start_, neighbours_;
};

// The cover guard f4 (docs/vap.md, "The cover guard"): the foreground a flat state leaves uncovered beyond
// a budget (the greedy start's), over |F|; the searched objective weighs it kCoverGuardWeight times f3's
// weight, so that no search leaves more of the image uncovered than greedy does for anything f or f3 gains.
constexpr double kCoverGuardWeight = 1000;
constexpr int64_t kNoUncoveredBudget = std::numeric_limits<int64_t>::max();  // no guard: f4 is 0

// A change of the two pixel counts f3 depends on.
struct CoverageChange {
    int64_t intersection = 0;  // |F ∩ C|
    int64_t background = 0;    // |C \ F|
};

class Coverage {
public:
    // `uncovered_budget`: the uncovered foreground pixels f4 allows.
    Coverage(const CoverageModel& model, const Assignment& assignment, int64_t uncovered_budget = kNoUncoveredBudget);

    CoverageChange totals() const { return totals_; }  // |F ∩ C| and |C \ F| now
    double f3() const { return f3_after({}); }
    double iou() const { return 1.0 - f3(); }
    double f3_after(CoverageChange change) const;
    int64_t uncovered_after(CoverageChange change) const {  // |F \ C|
        return model_.foreground_count() - totals_.intersection - change.intersection;
    }
    double f4_after(CoverageChange change) const;
    double f4() const { return f4_after({}); }
    // What w3 weighs: f3 + kCoverGuardWeight f4. Both parts fall as `intersection` rises and neither rises
    // as `background` falls, so a change that overstates the one and understates the other bounds it below.
    double fidelity_after(CoverageChange change) const { return f3_after(change) + kCoverGuardWeight * f4_after(change); }
    // fidelity_after({gain, background - uncover}) for gain, background >= 0 is, up to rounding,
    // (union_left + background > 0 ? 1 - (intersection + gain) / (union_left + background) : 0)
    //     + guard * max(0, excess - gain).
    struct FidelityTerms {
        double intersection = 0, union_left = 0, guard = 0, excess = 0;
    };
    FidelityTerms fidelity_terms(int64_t uncover) const;
    // A grid box {x0, y0, x1, y1}, inclusive; x0 > x1 when empty.
    struct Box {
        int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    };
    // Scratch for change(): one per thread that prices moves at once.
    struct Pricer {
        int vertex = -1;
        uint64_t version = ~0ull;
        int64_t only_fg = 0, only_bg = 0;
        // The pixels only the vertex's old fan covers, foreground and background, as (row, col) in
        // row-major order: few, since a flat state's triangles overlap.
        std::vector<std::pair<int, int>> only_fg_pixels, only_bg_pixels;
        std::vector<std::pair<int, int>> ends;  // prepare_fan's scratch: the ends of one row's spans
    };
    // How the counts change if `vertex` moves to `corner` under `assignment` (the current one); the
    // counts are not touched, so threads may price at once, each with its own pricer. The pricer is
    // prepared for the vertex's old fan unless it already is under `fan_version`: the caller's name for
    // the state of that fan and of the counts over it (a caller that tracks which moves change them can
    // keep a pricer across moves). Without it, any apply() makes the pricer stale. `gained` (optional)
    // receives the part from pixels that were empty, what the move gives when the old fan covers no pixel
    // alone; it reads only which pixels under the new fan are empty.
    CoverageChange change(const Assignment& assignment, int vertex, int corner, Pricer& pricer, uint64_t fan_version,
                          CoverageChange* gained = nullptr) const;
    CoverageChange change(const Assignment& assignment, int vertex, int corner) {
        return change(assignment, vertex, corner, pricer_, version_);
    }
    // change() into *change, or false without it once the move is known to newly cover at least
    // `most_background` background pixels. *gained receives the empty pixels counted under the new fan:
    // all of them (change()'s `gained`) when true, else some, a lower bound of each. The pricer is
    // prepared only when true.
    bool change_within(const Assignment& assignment, int vertex, int corner, Pricer& pricer, uint64_t fan_version,
                       int64_t most_background, CoverageChange* change, CoverageChange* gained) const;
    // The pixels only `vertex`'s fan covers as assigned (foreground, background), what any move of it
    // may uncover at most; `pricer` is prepared as for change().
    CoverageChange only_covered_by(const Assignment& assignment, int vertex, Pricer& pricer, uint64_t fan_version) const {
        if (pricer.vertex != vertex || pricer.version != fan_version) prepare_fan(assignment, vertex, pricer, fan_version);
        return {pricer.only_fg, pricer.only_bg};
    }
    // Exact counts within the grid box [x0, x1] x [y0, y1], for bounding a move without a rasterisation;
    // -1 when the box holds more than `limit` candidates.
    // The empty foreground pixels the fan of `vertex` moved to `corner` would cover, row by row over the
    // box's rows that hold any (a row costs its triangles' spans, however many pixels it holds), and in
    // `background` (optional) the empty background under the new fan on those rows, a lower bound on the
    // background the move newly covers:
    int64_t newly_covered_foreground(const Assignment& assignment, int vertex, int corner, double x0, double x1,
                                     double y0, double y1, int limit, int64_t* background = nullptr) const;
    // The covered background pixels only the fan of `vertex` (as assigned) covers:
    int64_t only_covered_background(const Assignment& assignment, int vertex, double x0, double x1, double y0,
                                    double y1, int limit) const;
    // Where an accepted move changed the counts, by level: level 0 holds the pixels that became covered
    // or uncovered, level l > 0 those whose lower count (before or after) lies in [2^(l-1), 2^l)
    // (the last level: all above). A pixel whose counts stayed above c cannot change which pixels
    // a fan of at most c triangles covers alone.
    // `background_by_level` holds the background pixels of each level alone (what the background only
    // a fan covers depends on); `emptied_foreground`, within level 0, the foreground pixels that became
    // empty: the only change that can raise the empty foreground a fan could newly cover.
    static constexpr int kLevels = 8;
    // The level of a count: 0 for 0, else 1 + floor(log2 count), at most kLevels - 1.
    static int level_of(uint32_t count) {
        if (count == 0) return 0;
        const int level = 32 - __builtin_clz(count);
        return level < kLevels ? level : kLevels - 1;
    }
    struct Changed {
        Box by_level[kLevels];
        Box background_by_level[kLevels];
        Box emptied_foreground;
        // The union of the levels of counts up to `count`, of every pixel or of the background's (once
        // apply() has filled the unions by level).
        Box up_to(uint32_t count) const { return up_to_level[level_of(count)]; }
        Box background_up_to(uint32_t count) const { return background_up_to_level[level_of(count)]; }
        Box up_to_level[kLevels], background_up_to_level[kLevels];
    };
    // Moves `vertex` to `corner`; `assignment` is the state before the move.
    Changed apply(const Assignment& assignment, int vertex, int corner);
    const std::vector<uint32_t>& counts() const { return counts_; }
    // Pixels whose centres may lie in the box [x0, x1] x [y0, y1] (grid coordinates) that are empty and
    // foreground, or covered and background: summed-area tables, O(1).
    int64_t empty_foreground_in(double x0, double x1, double y0, double y1) const { return in_box(empty_fg_sat_, x0, x1, y0, y1); }
    int64_t covered_background_in(double x0, double x1, double y0, double y1) const {
        return in_box(covered_bg_sat_, x0, x1, y0, y1);
    }
    const CoverageModel& model() const { return model_; }

    // f3 and f4 of `assignment` rasterised from scratch: the oracle.
    struct Value {
        double f3 = 0, f4 = 0;
    };
    static Value evaluate(const CoverageModel& model, const Assignment& assignment, int64_t uncovered_budget = kNoUncoveredBudget);

private:
    // Adds `sign` (+1 or -1) to every pixel centre inside triangle t with vertex `moved` at `corner`
    // (moved = -1: as assigned), updating the pixel counts; `box` grows to the rows and spans touched.
    // `changed` (optional) grows by level (Changed) to the pixels whose count changed.
    void raster(const Assignment& assignment, int t, int moved, int corner, int sign, Box* box, Changed* changed);
    void raster_fan(const Assignment& assignment, int vertex, int corner, int sign, Box* box, Changed* changed);
    // The old fan of `vertex` (its triangles as assigned): which of its pixels only it covers.
    void prepare_fan(const Assignment& assignment, int vertex, Pricer& pricer, uint64_t fan_version) const;
    void update_empty_prefix(int row0, int row1);
    void update_tables(int row0);  // the summed-area tables from row0 down
    int64_t in_box(const std::vector<int32_t>& sat, double x0, double x1, double y0, double y1) const;
    int64_t in_cells(const std::vector<int32_t>& sat, int c0, int c1, int r0, int r1) const;  // inclusive, clipped
    int64_t empty_in_cells(int c0, int c1, int r0, int r1) const;  // empty pixels, foreground or not
    // The rows of grid box [x0, x1] x [y0, y1] that hold pixels counted by `count(c0, c1, r0, r1)` (cells,
    // inclusive) in the columns a shape may reach there, in order, to `fn(row, c0, c1)` with those columns
    // [c0, c1], until fn returns false; false, with no call, when the box holds more than `limit` of them.
    // `narrow(top, bottom, &c0, &c1)` narrows the box's columns to those the shape may reach on rows
    // [top, bottom] (false: none).
    template <typename Count, typename Narrow, typename Fn>
    bool for_each_counted_row(const Count& count, double x0, double x1, double y0, double y1, int64_t limit,
                              Narrow&& narrow, Fn&& fn) const;

    const CoverageModel& model_;
    int64_t uncovered_budget_;
    std::vector<uint32_t> counts_;
    CoverageChange totals_;

    // change() without touching the counts: per row, prefix counts of the uncovered pixels (foreground,
    // background), so that a span's gain is two subtractions, and summed-area tables to skip the rows
    // without any; the pricer holds, for the vertex being priced, the pixels only its fan covers (what a
    // move may uncover).
    std::vector<int32_t> empty_fg_, empty_bg_, covered_bg_;  // (width + 1) per row
    std::vector<int32_t> empty_fg_sat_, covered_bg_sat_;  // (width + 1) x (height + 1)
    std::vector<int32_t> background_sat_;                 // the same for the background: fixed
    uint64_t version_ = 0;                      // bumped by apply(): invalidates the pricers' fans
    Pricer pricer_;
};

}  // namespace seamless::vap
