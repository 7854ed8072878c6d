// view_search.h: --view auto (docs/vap.md, "The view search"): the rotation along which the mesh's
// silhouette looks most like the image's foreground, so that the transition ends (t = 1) on the side of
// the object its image shows.
#pragma once

#include "vap/coverage.h"
#include "vap/view.h"

#include <array>
#include <cstdint>
#include <functional>
#include <iterator>
#include <memory>
#include <mutex>
#include <vector>

namespace seamless::vap {

class ThreadPool;

// A view whose score is within kViewPreferMargin of the best is preferred to it when it is upright, and an
// axis-aligned one within kViewAxisMargin of the best of those (docs/vap.md gives the reasons); within
// kViewTieMargin of its class's best, views are near ties that the flat state's coverage decides between.
constexpr double kViewPreferMargin = 0.05;
constexpr double kViewAxisMargin = 0.02;
// A preferred view seen from more than this many degrees below yields to its mirror image seen from above,
// or else to the best ranked view seen from above, when that scores within kViewAxisMargin of it
// (docs/vap.md).
constexpr double kViewBelowElevation = 10;
constexpr double kViewTieMargin = 0.005;
// The silhouettes' resolutions: the longest side of the foreground's grid in the four stages (every
// sampled view, rough; the directions kept from it; the local refinement; the final ranking).
constexpr int kViewRoughSize = 20;
// The first stages score every direction at this many rolls, 360 / kViewRolls degrees apart from roll 0.
constexpr int kViewRolls = 24;
// The rough pass keeps, besides its best directions by count, every direction whose score there is within
// this of the best: the rough grid's score strays from the coarse grid's by a few hundredths (more on
// silhouettes a few cells wide), and a ring of directions that score alike (an object turned about its
// axis of symmetry) is kept whole, so that the seeds are chosen among all of them.
constexpr double kViewRoughMargin = 0.06;
constexpr int kViewCoarseSize = 40;
constexpr int kViewRefineSize = 80;
constexpr int kViewFinalSize = 160;
// The final ranking's and the polish's grid doubles, up to the foreground's own grid and kViewFinestSize,
// while more than kViewUnresolvedShare of the foreground's pixels lie in cells it covers in part: detail a
// few pixels wide (a map's buildings) is then resolved where the image has it. An outline leaves a thin
// rim of such cells and keeps kViewFinalSize.
constexpr int kViewFinestSize = 512;
constexpr double kViewUnresolvedShare = 0.25;

// The silhouette seen along views and how much it looks like the image's foreground.
class SilhouetteScorer {
public:
    // positions: m (x, y, z) in mesh coordinates; triangles: 3 indices each, < m. `foreground` is the
    // image's on the working grid (the bake gives line art's filled shape: its silhouette_target).
    // `coarse_triangles` (optional, indices < m): a simplified mesh over the same positions, drawn instead
    // of the mesh at sizes below kViewFinalSize.
    SilhouetteScorer(const std::vector<double>& positions, const std::vector<uint32_t>& triangles,
                     const CoverageTarget& foreground, const std::vector<uint32_t>& coarse_triangles = {});

    // The end-frame score of `view` at grid size `size` (longest side): the mesh seen along it
    // (orthographic, every triangle), its centroid moved onto the foreground's and scaled about it to the
    // foreground's area, then IoU with the foreground. 0 for an empty silhouette or foreground.
    double score(const ViewRotation& view, int size) const;
    // The same for `rolls` rolls of one direction: roll k turns `view`'s picture by roll0 + k * step
    // degrees, counter-clockwise. One rasterisation for all of them.
    std::vector<double> score_rolls(const ViewRotation& view, int size, double roll0, double step, int rolls) const;
    // A view's silhouette drawn on the grid of `size`, kept to score more rolls of it without drawing it
    // again: score_rolls(draw(view, size), ...) is score_rolls(view, size, ...).
    struct Drawing;
    std::shared_ptr<const Drawing> draw(const ViewRotation& view, int size) const;
    std::vector<double> score_rolls(const Drawing& drawing, double roll0, double step, int rolls) const;
    // The first stages' score (size kViewRoughSize or kViewCoarseSize) of the first `rolls` (0 to
    // kViewRolls) of the kViewRolls rolls of `view`: score_rolls', with each row of the silhouette's cells
    // summed as an integral across the foreground turned to that roll ahead of time: close to score_rolls
    // (docs/vap.md says how close), at the cost of a row where that pays a cell.
    std::vector<double> score_turns(const ViewRotation& view, int size, int rolls) const;
    // score_turns of `view` (its first `rolls` rolls) and of other_side(view) (its first `other_rolls`), from
    // one rasterisation: the other side's picture is the mirror image. Either count may be 0.
    std::array<std::vector<double>, 2> score_turns_both(const ViewRotation& view, int size, int rolls, int other_rolls) const;
    // Makes the foreground turned ahead for score_turns at `size` (kViewRoughSize or kViewCoarseSize) now,
    // if no call has yet: it is made once, by whichever call needs it first, so that one thread can make
    // the next stage's while others score. Its memory, fresh from the system, costs more than its samples.
    void prepare_turns(int size) const;
    // The final ranking's grid size (kViewFinalSize, or finer where the foreground's detail needs it).
    int final_size() const { return final_size_; }

private:
    struct Grid;
    // The foreground at one of the four stages' sizes, made at construction (so that threads may score at
    // once, sharing no counts); nullptr for any other size, which a caller makes itself (make_grid).
    const Grid* stage_grid(int size) const;
    std::shared_ptr<const Grid> make_grid(int size) const;
    struct Turned;
    static std::shared_ptr<const Turned> make_turned(const Grid& grid);
    struct Shape {
        std::vector<double> positions;
        std::vector<uint32_t> triangles;
        std::vector<uint8_t> closed;  // per triangle: its part is closed (only the facing half is drawn)
    };
    Shape full_, coarse_;  // coarse_: the vertices coarse_triangles use, renumbered; empty: none given
    const Shape& shape_at(int size) const;  // what a grid of `size` draws: coarse_ below kViewFinalSize, if given
    CoverageTarget foreground_;
    int final_size_ = kViewFinalSize;
    std::vector<std::pair<int, std::shared_ptr<const Grid>>> grids_;
    // The first stages' turned foregrounds (kViewRoughSize, kViewCoarseSize), each made once, on first use.
    struct TurnedSlot {
        int size = 0;
        std::once_flag made;
        std::shared_ptr<const Turned> turned;
    };
    mutable std::array<TurnedSlot, 2> turned_;
    const Turned& turned_at(int size) const;
};

struct ViewCandidate {
    ViewRotation view;
    double score = 0;  // SilhouetteScorer::score at its final_size()
    bool axis_aligned = false, upright = false;
};

struct ViewSearchOptions {
    MeshUp mesh_up = MeshUp::Y;      // what "upright" means
    int directions = 600;            // sampled directions of the first stage (opposite pairs), each at kViewRolls rolls
    // The directions the rough stage passes on to the coarse one: those whose best roll scores highest, and
    // those whose upright roll (roll 0) does, among the directions that have one; and, of each, those
    // within kViewRoughMargin of the best.
    int kept_directions = 128;
    int kept_upright_directions = 96;
    std::function<bool()> stopped;   // the bake's time limit or Ctrl-C: the stages left are cut short
    ThreadPool* pool = nullptr;      // optional; the result does not depend on it
};

struct ViewSearchResult {
    // Every finalist (refined views and the 24 axis-aligned ones), best score first (ties: the order
    // found, the 24 first). Here and in `preferred` each view once: views less than half a degree apart
    // are one (the one `preferred` holds, else the better).
    std::vector<ViewCandidate> ranked;
    // The preferred views, best first: near ties within the preferred class among those within
    // kViewPreferMargin of the best and no worse than the best axis-aligned view (the upright ones if any;
    // of those, the axis-aligned ones within kViewAxisMargin of their best), a view seen from below replaced
    // by its mirror image from above, or else by the class's best view from above, where that scores alike.
    // The caller takes the first, or breaks the tie by coverage.
    std::vector<ViewCandidate> preferred;
    int views_scored = 0;  // silhouettes scored, every roll counted
    int kept_directions = 0;  // directions the rough pass passed on to the coarse grid, the six axis ones included
    // Wall-clock seconds of the stages (docs/vap.md, "The view search": 1. in two, 2., 3., 4. with 5., 6.).
    static constexpr const char* kStageNames[] = {"rough", "coarse", "refined", "ranked", "preferred", "polished"};
    std::array<double, std::size(kStageNames)> stage_seconds{};
};

ViewSearchResult search_views(const SilhouetteScorer& scorer, const ViewSearchOptions& options);

// The 24 axis-aligned views: each mesh axis towards the viewer (named views first, in view.h's order), each
// of its 4 rolls.
std::vector<ViewRotation> axis_aligned_views(MeshUp up);

// The view from the other side: the direction reversed, the screen's up kept (a half turn about it), so
// the picture is the mirror image of `view`'s.
ViewRotation other_side(const ViewRotation& view);

}  // namespace seamless::vap
