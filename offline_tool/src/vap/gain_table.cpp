// gain_table.cpp: D[i][s] = sum_{j != i} h(|cand_i[s] - c_{A_j}|^2 / Dc, b_ij), so that moving vertex i
// from p to q changes f1 by D[i][q] - D[i][p]. After vertex k moves from p to q every other row i gains
// h(a(c, q), b_ik) - h(a(c, p), b_ik) in column c. With the full neighbourhood the columns are all corners
// (cand_i[s] = s); with candidate lists they are vertex i's k candidates, and own_[i] = D[i][A_i] is kept
// beside them. Rows are independent, so they are split over the thread pool; each entry sees the same
// additions in the same order whatever the number of threads.
//
// With w3 > 0 each entry also holds what it knows of the change of f3's pixel counts its move would make:
// the exact change, or an upper bound on the foreground it would newly cover; each row holds a bound on the
// background any of its moves could uncover. A commit refreshes the entries and rows whose pixels it may
// have changed: the moved vertex's and its neighbours' rows, and the entries whose fan (old or new) reaches
// into the box of pixels the move touched. So the scan prices a row's moves from these bounds alone.
//
// The scan is lazy: a row keeps the lowest delta (or floor) it had when a scan last evaluated it, and a
// later scan bounds the row by it less what the moves since can have changed (row_bound), evaluating it
// only when that bound could win. The table itself is kept up to date at every move, so whatever a scan
// evaluates is what an eager scan computes, bit for bit.
#include "vap/gain_table.h"

#include "vap/pair_bins.h"
#include "vap/row_kernels.h"
#include "vap/thread_pool.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace seamless::vap {
namespace {

// Below this many table entries a pass runs on the calling thread: waking workers costs more.
constexpr size_t kParallelEntries = 16384;
// With f3 the scan's passes run on the calling thread below this many rows to evaluate (such a row costs
// far more than an entry of apply's pass: docs/BENCHMARKS.md, "Dense content"; without f3, about its k
// entries).
constexpr size_t kParallelFidelityRows = 64;
// The choice of those rows (a bound a row) runs on the calling thread below this many rows.
constexpr size_t kParallelSelectRows = 4096;
// No cache line is written by two threads: per-thread records are aligned to it and per-thread buffers
// reach this far beyond what they hold (two threads writing one line slow each other's passes).
constexpr size_t kCacheLine = 64;
template <typename T>
struct alignas(kCacheLine) OnItsOwnLine {
    T value;
};
// Sizes a thread's buffer for `count` doubles, and a cache line more.
void size_thread_buffer(std::vector<double>& buffer, int count) {
    buffer.resize(static_cast<size_t>(count) + kCacheLine / sizeof(double));
}
// The build asks whether to stop after about this many pair terms (some milliseconds).
constexpr size_t kBuildBlock = size_t(1) << 23;

class GainTableEvaluator final : public Evaluator {
public:
    GainTableEvaluator(const Instance& instance, Assignment start, ThreadPool* pool, const std::function<bool()>* stop)
        : Evaluator(instance, std::move(start), pool, false), pool_(pool), n_(instance.corner_count()), k_(instance.candidate_count()),
          full_(instance.full_neighbourhood()) {
        const int m = instance.vertex_count();
        table_.assign(static_cast<size_t>(m) * k_, 0.0);
        snap_.resize(static_cast<size_t>(m) * k_);
        for (int i = 0; i < m; ++i) {
            const int32_t* cand = instance.candidates(i);
            for (int s = 0; s < k_; ++s) snap_[static_cast<size_t>(i) * k_ + s] = instance.snap_distance(i, cand[s]);
        }
        if (!full_) {
            own_.assign(m, 0.0);
            own_slot_.resize(m);
            for (int i = 0; i < m; ++i) own_slot_[i] = slot_of(i, assignment_[i]);
        }
        inverse_radii_.resize(n_);
        for (int c = 0; c < n_; ++c) {
            const double r = instance.corner_radius(c);
            inverse_radii_[c] = r > 0 ? 1.0 / r : std::numeric_limits<double>::infinity();
        }
        row_low_.assign(m, -std::numeric_limits<double>::infinity());
        row_drift_.resize(m);
        row_seen_.resize(m);
        update_scratch_.resize(pool ? pool->size() : 1);
        for (std::vector<double>& buffer : update_scratch_) size_thread_buffer(buffer, k_);
        row_travel_.resize(m);
        row_snap_slope_.resize(m);
        // The build, O(m^2) pairs, in blocks of rows of about kBuildBlock terms, `stop` asked between blocks.
        const size_t row_terms = static_cast<size_t>(m) * (full_ ? n_ : k_ + 1);
        const int block = static_cast<int>(std::clamp<size_t>(kBuildBlock / std::max<size_t>(row_terms, 1), 1, m));
        for (int first = 0; first < m && !stopped_; first += block) {
            if (stop && (*stop)()) {
                stopped_ = true;
                break;
            }
            build_rows(first, std::min(m, first + block));
        }
        // Every pair is in two rows' own entries: f1 = (1/2) sum_i D[i][A_i].
        double own_sum = 0;
        for (int i = 0; i < m && !stopped_; ++i) own_sum += pair_value(i, assignment_[i]);
        f1_ = 0.5 * own_sum;
        if (fidelity_on()) {
            cache_.resize(static_cast<size_t>(m) * k_);
            cache_gain_.resize(static_cast<size_t>(m) * k_);
            cache_background_.resize(static_cast<size_t>(m) * k_);
            cache_state_.assign(static_cast<size_t>(m) * k_, kBoxBound);
            only_known_.assign(m, 0);
            only_empty_.assign(m, 0);
            row_uncover_most_.resize(m);
            fan_version_.resize(m);
            neighbour_box_.resize(m);
            reach_box_.resize(m);
            touch_box_.resize(m);
            for (int i = 0; i < m; ++i) {
                update_neighbour_box(i);
                bound_row(i);
            }
        }
    }

    bool stopped() const { return stopped_; }

    // D's rows [first, last) from the start assignment. A row's slots are its columns (full
    // neighbourhood: every corner) or, with candidate lists, its candidates and then A_i. Where it pays
    // (PairBins::pays) a row bins its pairs by the values a(slot, c) (pair_bins.h: one division a pair).
    // Otherwise, with candidate lists, each vertex j adds one contiguous run of a(slot, A_j), in the plain
    // loop's order, laid out for every corner up to kGainTableBuildRunsMax entries (gain_table.h), and read
    // pair by pair above it.
    void build_rows(int first, int last) {
        const int m = instance_.vertex_count();
        const int width = full_ ? n_ : k_ + 1;
        const bool by_corner = !full_ && static_cast<size_t>(n_ + 1) * width <= kGainTableBuildRunsMax;
        const bool binned = n_ <= Instance::kCornerTableMax && PairBins::pays(n_, width, m - 1);
        const int parts = pool_ ? pool_->size() : 1;
        build_scratch_.resize(parts);
        if (binned) prepare_binned_build(parts);
        const auto row_of = [&](int i, int part) {
            if (binned) return binned_row(i, part);
            double* row = &table_[static_cast<size_t>(i) * k_];
            const int32_t* cand = instance_.candidates(i);
            std::vector<double>& scratch = build_scratch_[part];
            if (full_) {
                for (int j = 0; j < m; ++j)
                    if (j != i) add_pair_terms(row, instance_.corner_pair_row(assignment_[j], scratch), instance_.vertex_pair(i, j), n_);
                return;
            }
            if (by_corner) {
                double* runs = lay_out_slot_values(i, scratch);
                double* sums = runs + static_cast<size_t>(n_) * width;  // D[i][cand[s]], then D[i][A_i]
                std::fill_n(sums, width, 0.0);
                for (int j = 0; j < m; ++j)
                    if (j != i) add_pair_terms(sums, runs + static_cast<size_t>(assignment_[j]) * width, instance_.vertex_pair(i, j), width);
                std::copy_n(sums, k_, row);
                own_[i] = sums[k_];
                return;
            }
            double own = 0;
            for (int j = 0; j < m; ++j) {
                if (j == i) continue;
                const double b = instance_.vertex_pair(i, j);
                const int aj = assignment_[j];
                for (int s = 0; s < k_; ++s) row[s] += pair_term(instance_.corner_pair(cand[s], aj), b);
                own += pair_term(instance_.corner_pair(assignment_[i], aj), b);
            }
            own_[i] = own;
        };
        const size_t work = static_cast<size_t>(last - first) * m * k_;
        if (!pool_ || work < kParallelEntries) {
            for (int i = first; i < last; ++i) row_of(i, 0);
            return;
        }
        pool_->parallel_for(static_cast<size_t>(last - first), [&](size_t begin, size_t end, int part) {
            for (size_t i = begin; i < end; ++i) row_of(first + static_cast<int>(i), part);
        });
    }

    // With candidate lists, row i's slot values for every corner c at runs[c * (k + 1) + s]: a(cand_i[s], c),
    // then a(A_i, c); (n + 1)(k + 1) doubles of `scratch`, the last k + 1 for the caller's sums.
    double* lay_out_slot_values(int i, std::vector<double>& scratch) const {
        const int width = k_ + 1;
        const int32_t* cand = instance_.candidates(i);
        scratch.resize(static_cast<size_t>(n_ + 1) * width);
        double* runs = scratch.data();
        for (int c = 0; c < n_; ++c) {
            double* run = runs + static_cast<size_t>(c) * width;
            for (int s = 0; s < k_; ++s) run[s] = instance_.corner_pair(cand[s], c);
            run[k_] = instance_.corner_pair(assignment_[i], c);
        }
        return runs;
    }

    // The binned build's per-thread state: its bins, the pairs' b and 1/b, the row's slots (its corners,
    // then A_i with candidate lists) and how many vertices use each corner at the start.
    struct BinnedBuild {
        PairBins bins;
        std::vector<double> b, inverse, sums;
        std::vector<int32_t> slots, group_size;
    };
    void prepare_binned_build(int parts) {
        if (static_cast<int>(binned_build_.size()) == parts) return;
        binned_build_.assign(parts, {});
        std::vector<double> pairs(static_cast<size_t>(n_) * n_);
        for (int l = 0; l < n_; ++l)
            for (int c = 0; c < n_; ++c) pairs[static_cast<size_t>(l) * n_ + c] = instance_.corner_pair(c, l);
        for (BinnedBuild& build : binned_build_) {
            build.bins.prepare(pairs.data(), n_, full_ ? n_ : k_ + 1);
            build.b.resize(kGainTableBinnedBlock);
            build.inverse.resize(kGainTableBinnedBlock);
            build.group_size.assign(corner_use().begin(), corner_use().end());  // the build is at the start
        }
    }
    void binned_row(int i, int part) {
        const int m = instance_.vertex_count();
        BinnedBuild& build = binned_build_[part];
        const int32_t* cand = instance_.candidates(i);
        build.slots.assign(cand, cand + k_);
        if (!full_) build.slots.push_back(assignment_[i]);
        build.bins.begin_row(build.slots.data(), static_cast<int>(build.slots.size()));
        for (int first = 0; first < m; first += kGainTableBinnedBlock) {
            const int count = std::min(kGainTableBinnedBlock, m - first);
            for (int t = 0; t < count; ++t) build.b[t] = instance_.vertex_pair(i, first + t);
            inverses(build.b.data(), build.inverse.data(), count);
            const int skip = i >= first && i < first + count ? i - first : -1;
            build.bins.add(build.b.data(), build.inverse.data(), assignment_.data() + first, count, skip);
        }
        build.sums.assign(build.slots.size(), 0.0);
        --build.group_size[assignment_[i]];  // the pairs are i's with the others
        build.bins.finish(build.group_size.data(), build.sums.data());
        ++build.group_size[assignment_[i]];
        std::copy_n(build.sums.data(), k_, &table_[static_cast<size_t>(i) * k_]);
        if (!full_) own_[i] = build.sums[k_];
    }

    double delta(int vertex, int corner) override {
        ++moves_evaluated_;
        const int p = assignment_[vertex];
        return instance_.pair_weight() * (pair_value(vertex, corner) - pair_value(vertex, p)) +
               snap_part_after(vertex, p, corner) - snap_part() + fidelity_delta(vertex, corner);
    }

    void apply(int vertex, int corner) override {
        const int p = assignment_[vertex];
        const double own_new = pair_value(vertex, corner);
        const double delta_f1 = own_new - pair_value(vertex, p);
        // a(c, q) = a(q, c) bit for bit, so rows `corner` and p of a give every column.
        const double* a_new = instance_.corner_pair_row(corner, scratch_new_);
        const double* a_old = instance_.corner_pair_row(p, scratch_old_);
        const double snap_before = snap_sum_;
        commit(vertex, corner, delta_f1);  // the rows below read only the other vertices' corners
        snap_travel_ += std::fabs(snap_sum_ - snap_before);
        ++moves_;
        forget_row(vertex);
        if (!full_) {
            own_[vertex] = own_new;
            own_slot_[vertex] = slot_of(vertex, corner);
        }
        const bool invalidate_rows = fidelity_on() && invalidate_moved(vertex);
        // Each row's moves' f1 parts change by its changes less its own corner's: row_drift_ adds the most
        // any of them fell, once a scan has run (before, every row is forgotten; searches that only
        // propose moves never pay for it). In the same pass, the row's f3 caches the move's pixel changes
        // may have made stale go (invalidate_row).
        for_rows([&](int i, int part) {
            if (invalidate_rows) invalidate_row(i);
            if (i == vertex) return;
            const double b = instance_.vertex_pair(i, vertex);
            double* row = &table_[static_cast<size_t>(i) * k_];
            double* change = scanned_ ? update_scratch_[part].data() : nullptr;
            const int ai = assignment_[i];
            double own_change, lowest_change;
            if (full_) {
                lowest_change = add_pair_changes(row, change, a_new, a_old, b, n_);
                if (!change) return;
                own_change = change[ai];
            } else {
                lowest_change = add_pair_changes_at(row, change, instance_.candidates(i), a_new, a_old, b, k_);
                // The kernel's change of the slot holding A_i is this expression's value, bit for bit.
                const int own_slot = own_slot_[i];
                own_change = change && own_slot >= 0 ? change[own_slot] : pair_term(a_new[ai], b) - pair_term(a_old[ai], b);
                own_[i] += own_change;
                if (!change) return;
            }
            row_drift_[i] += own_change - lowest_change;
        }, table_.size());
    }

    // One best-improvement scan, in phases (each below): the scan's state, its seed from the last scan's best
    // moves, the rows whose bound could beat the seed, pass 1 over them, with f3 pass 2 over the moves pass 1
    // could only bound, and the next scan's seeds.
    Move best_move(const std::function<bool()>*) override {  // O(m k): no need to stop mid-scan
        const ScanState scan = begin_scan();
        Runners seed_runners;  // the seeds again, as the next scan's seeds when nothing better is priced
        const Ranked seed = scan.fidelity ? seed_priced_exactly(scan, &seed_runners) : seed_from_likeliest_rows(scan);
        select_rows(scan, seed);
        Ranked best = scan_rows(scan, seed);
        moves_evaluated_ += static_cast<uint64_t>(instance_.vertex_count()) * (k_ - 1);
        if (scan.fidelity) best = price_bounded_moves(scan, best);
        keep_next_seeds(best, seed_runners);
        if (best.vertex < 0) return Move{};
        return {best.vertex, instance_.candidates(best.vertex)[best.slot], best.delta};
    }

    int64_t cache_mismatches() override {
        if (!fidelity_on()) return 0;
        int64_t wrong = 0;
        Coverage::Pricer pricer;
        const int m = instance_.vertex_count();
        for (int i = 0; i < m; ++i) {
            const CoverageChange alone = coverage_->only_covered_by(assignment_, i, pricer, fan_version_[i]);
            if (only_empty_[i] && (alone.intersection != 0 || alone.background != 0)) ++wrong;
            wrong += row_uncover_most_[i] != (only_known_[i] ? alone.background : uncover_box_bound(i));
            for (int s = 0; s < k_; ++s) {
                const size_t e = static_cast<size_t>(i) * k_ + s;
                const int q = instance_.candidates(i)[s];
                const Box fan = with_corner(neighbour_box_[i], q);
                wrong += cache_gain_[e] != static_cast<double>(cache_[e].intersection);
                const bool holds_background = cache_state_[e] == kGained || cache_state_[e] == kGainKnown;
                wrong += cache_background_[e] != (holds_background ? static_cast<double>(cache_[e].background) : 0.0);
                if (cache_state_[e] == kExact || cache_state_[e] == kGained) {
                    CoverageChange gained;
                    const CoverageChange fresh = coverage_->change(assignment_, i, q, pricer, fan_version_[i], &gained);
                    const CoverageChange& want = cache_state_[e] == kExact ? fresh : gained;
                    wrong += want.intersection != cache_[e].intersection || want.background != cache_[e].background;
                } else if (cache_state_[e] == kGainKnown) {  // a bound's part, exact, and a lower bound on the background
                    wrong += cache_[e].intersection != coverage_->newly_covered_foreground(assignment_, i, q, fan.x0, fan.x1, fan.y0,
                                                                                           fan.y1, std::numeric_limits<int>::max());
                    CoverageChange gained;
                    coverage_->change(assignment_, i, q, pricer, fan_version_[i], &gained);
                    wrong += cache_[e].background < 0 || cache_[e].background > gained.background;
                } else {
                    wrong += cache_[e].intersection != gain_box_bound(i, q);
                }
            }
        }
        return wrong;
    }

private:
    bool fidelity_on() const { return coverage_ && instance_.w3() > 0; }
    // What a move adds to its delta when f3 + kCoverGuardWeight f4 goes from `current` to `after`.
    double weighted_fidelity_change(double after, double current) const { return instance_.w3() * (after - current); }


    // The next scan evaluates row i afresh (its move, or a looser bound of its own, can lower its lowest
    // by more than row_bound allows). Tighter bounds and exact prices only raise a row's floors.
    void forget_row(int i) { row_low_[i] = -std::numeric_limits<double>::infinity(); }
    // values[s] = +infinity where row i's slot s is its own corner (no move).
    void exclude_own_corner(int i, double* values) const {
        const int p = assignment_[i];
        if (full_) {
            values[p] = std::numeric_limits<double>::infinity();
            return;
        }
        const int32_t* cand = instance_.candidates(i);
        for (int s = 0; s < k_; ++s)
            if (cand[s] == p) values[s] = std::numeric_limits<double>::infinity();
    }

    // The slot of corner c among vertex i's candidates, -1 when it is not one.
    int slot_of(int i, int c) const {
        const int32_t* cand = instance_.candidates(i);
        for (int s = 0; s < k_; ++s)
            if (cand[s] == c) return s;
        return -1;
    }

    // D[i][c] for vertex i's candidate c, or D[i][A_i]; computed in O(m) for a corner off the list.
    double pair_value(int i, int c) {
        const double* row = &table_[static_cast<size_t>(i) * k_];
        if (full_) return row[c];
        if (c == assignment_[i]) return own_[i];
        const int32_t* cand = instance_.candidates(i);
        for (int s = 0; s < k_; ++s)
            if (cand[s] == c) return row[s];
        double sum = 0;
        for (int j = 0; j < instance_.vertex_count(); ++j)
            if (j != i) sum += pair_term(instance_.corner_pair(c, assignment_[j]), instance_.vertex_pair(i, j));
        return sum;
    }

    // A move's delta (or a bound on it), ordered as the scan's ties go: lowest vertex, then slot.
    struct Ranked {
        double delta = std::numeric_limits<double>::infinity();
        int vertex = -1, slot = -1;
        double thesis = 0;  // the move's change of f, without f3's part
        bool before(const Ranked& o) const {
            if (delta != o.delta) return delta < o.delta;
            return vertex != o.vertex ? (o.vertex < 0 || (vertex >= 0 && vertex < o.vertex)) : slot < o.slot;
        }
    };

    // The kSeeds lowest of what is offered, in order (the next scan's seeds).
    static constexpr int kSeeds = 8;
    struct alignas(kCacheLine) Runners {
        Ranked best[kSeeds];
        int count = 0;
        double worst() const { return count < kSeeds ? std::numeric_limits<double>::infinity() : best[count - 1].delta; }
        void offer(const Ranked& r) {  // one per vertex, its lowest
            if (!(r.delta < worst())) return;
            int at = 0;
            while (at < count && best[at].vertex != r.vertex) ++at;
            if (at < count) {
                if (!r.before(best[at])) return;
            } else {
                at = count < kSeeds ? count++ : kSeeds - 1;
            }
            while (at > 0 && r.before(best[at - 1])) {
                best[at] = best[at - 1];
                --at;
            }
            best[at] = r;
        }
    };

    // A box of grid coordinates; empty (x0 > x1) until a point is added.
    struct Box {
        double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
        void add(double x, double y) { x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y); }
        Box with(double x, double y) const {
            Box b = *this;
            b.add(x, y);
            return b;
        }
    };
    // `box` with corner c's grid point in it.
    Box with_corner(const Box& box, int c) const {
        const CoverageModel& model = *instance_.coverage();
        return box.with(model.corner_gx(c), model.corner_gy(c));
    }
    int64_t empty_foreground_in(const Box& b) const { return coverage_->empty_foreground_in(b.x0, b.x1, b.y0, b.y1); }
    void update_neighbour_box(int i) {
        const CoverageModel& model = *instance_.coverage();
        Box b;
        for (const int32_t* j = model.neighbours_begin(i); j != model.neighbours_end(i); ++j) b = with_corner(b, assignment_[*j]);
        neighbour_box_[i] = b;
        for (const int32_t* c = instance_.candidates(i); c != instance_.candidates(i) + k_; ++c) b = with_corner(b, *c);
        reach_box_[i] = b;
        update_touch_box(i);
    }
    // touch_box_[i]: the grid cells of reach_box_[i] with vertex i's own corner, rounded out as meets()
    // rounds, so that a change outside it concerns none of row i's fans.
    void update_touch_box(int i) {
        const Box b = with_corner(reach_box_[i], assignment_[i]);
        touch_box_[i] = b.x0 > b.x1 ? Coverage::Box{} : Coverage::Box{static_cast<int>(std::floor(b.x0)), static_cast<int>(std::floor(b.y0)),
                                                                   static_cast<int>(std::ceil(b.x1)), static_cast<int>(std::ceil(b.y1))};
    }

    // The box of vertex i's fan as assigned: its neighbours' corners and its own. (A move's new fan lies in
    // the box of neighbour_box_[i] and the new corner.)
    Box old_fan_box(int i) const { return with_corner(neighbour_box_[i], assignment_[i]); }
    // Whether cache_[e] (of vertex i's row) is the move's exact pixel change.
    bool exact_known(int i, size_t e) const { return exact_given(cache_state_[e], only_empty_[i]); }
    static bool exact_given(uint8_t state, bool only_empty) { return state == kExact || (state == kGained && only_empty); }
    // What f3 + f4's part can be no lower than after move e: its `intersection` at most, and its
    // `background` less the most the row can uncover at least (exact where exact_known).
    double fidelity_bound(int i, size_t e) const {
        const CoverageChange& c = cache_[e];
        return exact_known(i, e) ? coverage_->fidelity_after(c)
                                 : coverage_->fidelity_after({c.intersection, c.background - row_uncover_most_[i]});
    }
    // The pixels vertex i's old fan covers alone, found by a pricer: exact until bound_uncover(i).
    void learn_only(int i, CoverageChange alone) {
        row_uncover_most_[i] = alone.background;
        only_known_[i] = 1;
        only_empty_[i] = alone.intersection == 0 && alone.background == 0;
    }
    bool has_fan(int i) const {
        const CoverageModel& model = *instance_.coverage();
        return model.incident_begin(i) != model.incident_end(i);
    }
    // The most foreground vertex i's move to `corner` can newly cover: the empty foreground in its new
    // fan's box. Valid until the neighbours move or a pixel of that box becomes covered or uncovered.
    int64_t gain_box_bound(int i, int corner) const {
        return has_fan(i) ? empty_foreground_in(with_corner(neighbour_box_[i], corner)) : 0;
    }
    // The most background a move of vertex i can uncover: the covered background in its old fan's box.
    // Valid until a count in that box changes (as is the exact count that replaces it once known).
    int64_t uncover_box_bound(int i) const {
        const Box old = old_fan_box(i);
        return has_fan(i) ? coverage_->covered_background_in(old.x0, old.x1, old.y0, old.y1) : 0;
    }
    void hold(size_t e, CoverageChange change, uint8_t state) {
        cache_[e] = change;
        cache_gain_[e] = static_cast<double>(change.intersection);
        // kGained: the gained background; kGainKnown: at most that; else 0 (a change >= -uncover).
        cache_background_[e] = state == kGained || state == kGainKnown ? static_cast<double>(change.background) : 0.0;
        cache_state_[e] = state;
    }
    void bound_entry(int i, int s) {
        hold(static_cast<size_t>(i) * k_ + s, {gain_box_bound(i, instance_.candidates(i)[s]), 0}, kBoxBound);
        forget_row(i);  // a box bound may be below what the row's floors had
    }
    void bound_uncover(int i) {  // also where vertex i's old fan or the counts that matter to it change
        forget_row(i);
        row_uncover_most_[i] = uncover_box_bound(i);
        only_known_[i] = only_empty_[i] = 0;
        ++fan_version_[i];
    }
    // Only foreground counts that matter to vertex i's old fan changed: the background only it covers
    // stays (row_uncover_most_), but not which foreground only it covers (only_empty_, the pricers). The
    // row's floors read neither, so its lowest still bounds its moves (its exact entries go, forgetting
    // it, in invalidate_row).
    void foreground_counts_changed(int i) {
        only_empty_[i] = 0;
        ++fan_version_[i];
    }
    void bound_row(int i) {
        for (int s = 0; s < k_; ++s) bound_entry(i, s);
        bound_uncover(i);
    }
    // Vertex i's neighbour `moved` moved: only i's triangles that use it changed. An entry known to cover
    // no empty foreground covers none with its other triangles still (where no foreground pixel became
    // empty: invalidate_row checks after), so it stays 0 when the box of the changed triangles
    // holds no empty foreground either; every other entry is bounded afresh.
    void neighbour_moved(int i, int moved) {
        const CoverageModel& model = *instance_.coverage();
        Box changed;
        for (const int32_t* t = model.incident_begin(i); t != model.incident_end(i); ++t) {
            const uint32_t* v = model.triangle(*t);
            if (static_cast<int>(v[0]) != moved && static_cast<int>(v[1]) != moved && static_cast<int>(v[2]) != moved) continue;
            for (int k = 0; k < 3; ++k)
                if (static_cast<int>(v[k]) != i) changed = with_corner(changed, assignment_[v[k]]);
        }
        const int32_t* cand = instance_.candidates(i);
        for (int s = 0; s < k_; ++s) {
            const size_t e = static_cast<size_t>(i) * k_ + s;
            if (!(cache_state_[e] == kGainKnown && cache_[e].intersection == 0 && cache_[e].background == 0 &&
                  empty_foreground_in(with_corner(changed, cand[s])) == 0))
                bound_entry(i, s);
        }
        bound_uncover(i);
    }
    // Row i's uncover bound made exact, the background only vertex i's fan covers (only_known_), if it is not:
    // pixel by pixel where that costs less than rasterising the old fan in full (about 16 pixels of its box
    // for one pixel, and at least kFewPixels), else through `pricer`. Only raises the row's floors.
    static constexpr int kFewPixels = 64;
    void learn_uncover(int i, Coverage::Pricer& pricer) {
        if (only_known_[i]) return;
        const Box old = old_fan_box(i);
        const double area = std::max(0.0, old.x1 - old.x0 + 1) * std::max(0.0, old.y1 - old.y0 + 1);
        const int limit = static_cast<int>(std::clamp(area / 16, double(kFewPixels), double(1 << 20)));
        const int64_t only = coverage_->only_covered_background(assignment_, i, old.x0, old.x1, old.y0, old.y1, limit);
        if (only >= 0) {
            row_uncover_most_[i] = only;
            only_known_[i] = 1;
        } else {
            learn_only(i, coverage_->only_covered_by(assignment_, i, pricer, fan_version_[i]));
        }
    }
    // Entry (i, s)'s bound made tighter from exact counts cheaper than its price: the background only
    // vertex i's fan covers (learn_uncover, kept until its old fan's counts change), and the empty
    // foreground the new fan covers (counted row by row over the rows of its box that hold any).
    double fidelity_tighter_bound(int i, int slot, Coverage::Pricer& pricer) {
        learn_uncover(i, pricer);
        const size_t e = static_cast<size_t>(i) * k_ + slot;
        if (cache_state_[e] == kBoxBound) {
            const int corner = instance_.candidates(i)[slot];
            const Box fan = with_corner(neighbour_box_[i], corner);
            int64_t background = 0;
            const int64_t gain = coverage_->newly_covered_foreground(assignment_, i, corner, fan.x0, fan.x1, fan.y0, fan.y1,
                                                                      std::numeric_limits<int>::max(), &background);
            if (gain >= 0) hold(e, {gain, background}, kGainKnown);  // valid as long as the box bound it replaces
        }
        return fidelity_bound(i, e);
    }

    // Entry (i, slot) priced exactly (its state kExact, or kGained where vertex i's old fan covers no pixel alone).
    void price_exactly(int i, int slot, Coverage::Pricer& pricer) {
        const size_t e = static_cast<size_t>(i) * k_ + slot;
        CoverageChange gained;
        const CoverageChange change = coverage_->change(assignment_, i, instance_.candidates(i)[slot], pricer, fan_version_[i], &gained);
        hold_price(i, e, change, gained, pricer);
    }
    // Entry e of row i holds its price, `change` (with `gained`, its part from empty pixels); the pricer
    // has vertex i's old fan prepared.
    void hold_price(int i, size_t e, CoverageChange change, CoverageChange gained, Coverage::Pricer& pricer) {
        learn_only(i, coverage_->only_covered_by(assignment_, i, pricer, fan_version_[i]));
        if (only_empty_[i])
            hold(e, gained, kGained);
        else
            hold(e, change, kExact);
    }

    // Entry (i, slot) priced as price_exactly prices it, where the move's delta, `thesis` plus its f3 part,
    // may be at most `best`; false, the entry a tighter bound (kGainKnown with the empty background its new
    // fan was found to cover), once the background its new fan newly covers shows it cannot. The entry's
    // bound (fidelity_bound) is at most `best` on entry.
    bool price_within(int i, int slot, Coverage::Pricer& pricer, double thesis, double best) {
        const size_t e = static_cast<size_t>(i) * k_ + slot;
        CoverageChange change, gained;
        if (!coverage_->change_within(assignment_, i, instance_.candidates(i)[slot], pricer, fan_version_[i],
                                      background_reach(i, e, thesis, best), &change, &gained)) {
            assert(cache_state_[e] == kGainKnown);
            hold(e, {cache_[e].intersection, gained.background}, kGainKnown);
            return false;
        }
        hold_price(i, e, change, gained, pricer);
        return true;
    }
    // The least newly covered background that puts entry e's bound, with `thesis`, above `best`
    // (fidelity_bound rises with it), found by doubling and halving from what the entry holds; the
    // largest int64_t where no count on the grid can.
    int64_t background_reach(int i, size_t e, double thesis, double best) const {
        const CoverageChange& c = cache_[e];
        const double current = coverage_->fidelity_after({});
        const auto beyond = [&](int64_t background) {
            const double after = coverage_->fidelity_after({c.intersection, background - row_uncover_most_[i]});
            return thesis + weighted_fidelity_change(after, current) > best;
        };
        const CoverageModel& model = *instance_.coverage();
        const int64_t most = static_cast<int64_t>(model.width()) * model.height();
        int64_t low = c.background, step = 1;  // beyond(low) is false
        for (;;) {
            if (low >= most) return std::numeric_limits<int64_t>::max();
            const int64_t high = std::min(low + step, most);
            if (beyond(high)) break;
            low = high;
            step *= 2;
        }
        int64_t high = std::min(low + step, most);  // beyond(high), not beyond(low)
        while (high - low > 1) {
            const int64_t middle = low + (high - low) / 2;
            (beyond(middle) ? high : low) = middle;
        }
        return high;
    }

    // What a move makes stale in the f3 caches. The moved vertex's old fan changed, and its neighbours'
    // fans change shape (neighbour_moved). Otherwise an exact entry (i, c) reads the counts in i's old fan
    // (which pixels only it covers: a count equal to its own, at most its fan's size) and which pixels are
    // empty in its new fan; a bound's entry only the latter, the row's uncover bound only the former's
    // background. So a row's exact entries and what it knows its fan covers alone go when its old fan's
    // box meets counts changed at or below its fan's size (its uncover bound only for background counts),
    // and any entry when its new fan's box meets the pixels that became covered or uncovered; what goes is
    // bounded afresh. First the moved vertex's and its neighbours' rows (invalidate_moved: true when the
    // move changed counts at all), then every row (invalidate_row, in apply's pass over the rows).
    bool invalidate_moved(int moved) {
        const CoverageModel& model = *instance_.coverage();
        // The moved vertex's new fans keep their shapes (its neighbours stayed): only its old fan changed.
        update_touch_box(moved);
        bound_uncover(moved);
        for (int s = 0; s < k_; ++s)
            if (cache_state_[static_cast<size_t>(moved) * k_ + s] == kExact) bound_entry(moved, s);
        for (const int32_t* j = model.neighbours_begin(moved); j != model.neighbours_end(moved); ++j) {
            update_neighbour_box(*j);  // they see the moved vertex's new corner
            neighbour_moved(*j, moved);
        }
        const Coverage::Box all = last_change_.up_to(~0u);
        return all.x0 <= all.x1;
    }
    void invalidate_row(int i) {  // touches row i's state only, so rows may go in parallel
        const Coverage::Box& touch = touch_box_[i], &all = last_change_.up_to_level[Coverage::kLevels - 1];
        if (touch.x0 > all.x1 || touch.x1 < all.x0 || touch.y0 > all.y1 || touch.y1 < all.y0) return;  // most rows
        const CoverageModel& model = *instance_.coverage();
        if (model.neighbours_begin(i) == model.neighbours_end(i)) return;  // no triangle: never changes
        const Coverage::Box& covered = last_change_.by_level[0];
        const auto meets = [](const Box& b, const Coverage::Box& box) {
            return box.x0 <= box.x1 && std::floor(b.x0) <= box.x1 && std::ceil(b.x1) >= box.x0 && std::floor(b.y0) <= box.y1 &&
                   std::ceil(b.y1) >= box.y0;
        };
        const Box& around = neighbour_box_[i];
        const uint32_t fan_size = static_cast<uint32_t>(model.incident_end(i) - model.incident_begin(i));
        const Box old_fan = with_corner(around, assignment_[i]);
        const bool counts_changed = meets(old_fan, last_change_.up_to(fan_size));
        if (counts_changed && meets(old_fan, last_change_.background_up_to(fan_size)))
            bound_uncover(i);
        else if (counts_changed)
            foreground_counts_changed(i);
        else if (!meets(reach_box_[i], covered))
            return;  // no new fan's box meets it either
        const int32_t* cand = instance_.candidates(i);
        const uint8_t* state = &cache_state_[static_cast<size_t>(i) * k_];
        for (int s = 0; s < k_; ++s) {
            if (counts_changed && state[s] == kExact) {
                bound_entry(i, s);
                continue;
            }
            const Box fan = with_corner(around, cand[s]);
            if (!meets(fan, covered)) continue;
            // A gain known to be 0 (and no background counted) stays 0 while no foreground pixel of its box
            // becomes empty.
            const CoverageChange& known = cache_[static_cast<size_t>(i) * k_ + s];
            const bool stays_zero = state[s] == kGainKnown && !meets(fan, last_change_.emptied_foreground) && known.intersection == 0 &&
                                    known.background == 0;
            if (!stays_zero) bound_entry(i, s);
        }
    }

    // fn(begin, end, part) over [0, count), split over the pool's threads from min_parallel_count on
    // (ThreadPool::parallel_for), or at once on the calling thread as part 0.
    template <typename PartFn>
    void for_parts(size_t count, const PartFn& fn, size_t min_parallel_count) {
        if (pool_ && pool_->size() > 1)
            pool_->parallel_for(count, fn, min_parallel_count);
        else
            fn(0, count, 0);
    }

    // fn(i, part) for every row i, split over the pool's threads (part: the thread's, < the pool's size).
    template <typename RowFn>
    void for_rows(RowFn&& fn, size_t work) {
        const int m = instance_.vertex_count();
        if (!pool_ || work < kParallelEntries) {
            for (int i = 0; i < m; ++i) fn(i, 0);
            return;
        }
        pool_->parallel_for(static_cast<size_t>(m), [&](size_t begin, size_t end, int part) {
            for (size_t i = begin; i < end; ++i) fn(static_cast<int>(i), part);
        });
    }

    ThreadPool* pool_;
    int n_, k_;
    bool full_;
    bool stopped_ = false;
    std::vector<double> table_;  // m x k
    std::vector<double> snap_;   // |v_i - g(cand_i[s])|^2, m x k: fixed for the instance
    std::vector<double> own_;    // D[i][A_i] with candidate lists
    std::vector<int32_t> own_slot_;  // with candidate lists: the slot of A_i among vertex i's candidates, or -1
    // 1 / corner_radius(c), +infinity for 0: remember_row's slopes without a division an entry. (A radius
    // is at least Dv / 4, the farthest vertex from any point being half the diameter away or more, so the
    // division does not overflow for any instance.)
    std::vector<double> inverse_radii_;
    std::vector<CoverageChange> cache_;  // m x k: f3's pixel changes of each move, when w3 > 0
    // m x k, for the vectorised floors: cache_'s `intersection`, and a background change no lower than
    // the move's plus the row's uncover (kGained: the gained background; else 0).
    std::vector<double> cache_gain_, cache_background_;
    // Per entry: what cache_ holds. kExact: the move's pixel change. kGained: the change from the pixels
    // under the new fan that are empty (Coverage::change's `gained`): the move's change while the old fan
    // covers no pixel alone (only_empty_), and it outlives changes of the counts over the old fan.
    // Otherwise, in `intersection`, a bound on the foreground the move would newly cover: kBoxBound the
    // empty foreground in its new fan's box, kGainKnown the exact count.
    enum : uint8_t { kBoxBound, kGainKnown, kGained, kExact };
    std::vector<uint8_t> cache_state_;
    std::vector<OnItsOwnLine<Ranked>> parts_;
    std::vector<uint8_t> gather_rows_;                   // per entry of rows_: gather_bounded_moves' flags
    std::vector<OnItsOwnLine<size_t>> gather_counts_;    // per part: its moves, then its first place
    std::vector<std::vector<double>> row_deltas_;  // per part: the row's move deltas (move_deltas)
    std::vector<std::vector<double>> row_floors_;  // per part: the row's floors (fidelity_floors)
    std::vector<double> row_lowest_;               // per vertex: its row's lowest floor in this scan (or a bound)
    // m x k: the deltas and floors pass 1 computed for the rows within reach, in the scan kept_scan_ names.
    std::vector<double> kept_deltas_, kept_floors_;
    std::vector<uint64_t> kept_scan_;
    uint64_t scans_ = 0;  // scans with f3 so far
    // The lazy scan (row_bound), per vertex: the lowest delta (with f3: floor) of its moves when a scan last
    // evaluated its row, and moves_, snap_travel_ and the most |1/r - 1/R| of its moves (snap_part_after) then.
    static constexpr double kStaleSlack = 1e-12;  // rounding: the deltas are sums of terms below 1
    std::vector<double> row_low_;  // -infinity: forgotten, to evaluate
    std::vector<double> row_seen_, row_travel_, row_snap_slope_;
    std::vector<double> row_drift_;  // per vertex: the sum over the moves since of the most its f1 parts fell (D units)
    std::vector<std::vector<double>> update_scratch_;  // per thread of apply: a row's changes
    uint64_t moves_ = 0;                           // accepted moves
    bool scanned_ = false;                         // best_move has run: apply keeps row_drift_
    double snap_travel_ = 0;                       // the sum of |change of snap_sum_| over them
    uint64_t seen_radius_state_ = ~uint64_t(0);    // radius_state() and f3's totals the bounds were kept under
    CoverageChange seen_totals_{-1, -1};
    // Per part of the scan: without f3 its rows with the lowest moves (row, slot 0), with f3 its best exact moves.
    std::vector<Runners> runners_;
    std::vector<int32_t> rows_;  // best_move: the rows it evaluates
    std::vector<OnItsOwnLine<std::vector<int32_t>>> selected_;  // per part: its share of rows_
    std::vector<double> scratch_new_, scratch_old_;
    std::vector<std::vector<double>> build_scratch_;  // per thread of the build: a's rows, or the by-corner runs
    std::vector<BinnedBuild> binned_build_;           // per thread of a binned build, prepared at its first row
    std::vector<Ranked> candidates_;            // best_move's pass-2 moves that could win, sorted by bound
    std::vector<std::pair<int, int>> seeds_;    // (vertex, slot): the last scan's likeliest moves (without f3: rows)
    std::vector<Ranked> offered_;               // best_move: what it offers as the next scan's seeds
    // Per vertex: at least what any of its moves can uncover: exactly the background only its fan covers
    // when only_known_, else the covered background in its old fan's box.
    std::vector<int64_t> row_uncover_most_;
    std::vector<uint8_t> only_known_;
    std::vector<uint8_t> only_empty_;           // per vertex: its fan is known to cover no pixel alone
    // Per vertex: names the state of its old fan and the counts that matter to it (Coverage::change's
    // fan_version), counted up whenever what it names changes, so pricers outlive the moves that leave it.
    std::vector<uint64_t> fan_version_;
    std::vector<Box> neighbour_box_;            // per vertex: its neighbours' corners, kept up to date
    std::vector<Box> reach_box_;                // per vertex: neighbour_box_ with all its candidates: every new fan's box
    std::vector<Coverage::Box> touch_box_;      // per vertex: update_touch_box
    // Per thread of the pricing: its best, and the last few vertices' old fans prepared for pricing (the
    // least recently used one is reused).
    struct alignas(kCacheLine) PricingPart {
        Ranked best;
        Runners runners;  // its best exact prices
        Coverage::Pricer pricers[kPricersPerThread];
        uint64_t used[kPricersPerThread] = {};
        uint64_t clock = 0;
        Coverage::Pricer& for_vertex(int vertex) {
            int pick = 0;
            for (int k = 0; k < kPricersPerThread; ++k) {
                if (pricers[k].vertex == vertex) {
                    pick = k;
                    break;
                }
                if (used[k] < used[pick]) pick = k;
            }
            used[pick] = ++clock;
            return pricers[pick];
        }
    };
    std::vector<PricingPart> pricing_;
    // Pricing batches grow from the first size to the last: the first holds the likely winners, and a
    // batch below kParallelPricing entries is not worth waking the threads for.
    static constexpr size_t kFirstPricingBatch = 8, kLastPricingBatch = 1024, kParallelPricing = 8;

    // best_move's phases.
    // What a scan's phases share: the state at its start.
    struct ScanState {
        double current_snap = 0, pair_weight = 0, snap_weight = 0;
        bool fidelity = false;
        // f3 + kCoverGuardWeight f4 now (Coverage::fidelity_after), and w3.
        double w3 = 0, current_fidelity = 0;
        int part_count = 1;
        // Rounding slack for the vectorised floors (fidelity_floors: a few ulps of terms below w3 (1 +
        // kCoverGuardWeight)): a floor less the slack bounds the move's delta below.
        double floor_slack = 0;
        double inverse_radius = 0;
        size_t parallel_rows = 0;  // a pass over rows_ runs on the calling thread below this many
    };

    // Row i's lowest when last evaluated, less what can have changed since: its moves' f1 parts fell by no
    // more than pair_weight row_drift_ (apply), and a move's f2 part changes by snap_weight (1/r - 1/R) per
    // unit of the f2 numerator (snap_part_after), at most the row's slope; with rounding slack for each
    // move's additions (terms below 1). -infinity for a forgotten row. (The arrays and scalars are held by
    // value, so that a loop over all m rows keeps them in registers instead of reloading them through
    // `this` after every push_back.)
    struct RowBound {
        const double *low, *drift, *slope, *travelled, *seen;
        double pair_weight, snap_weight, moves, travel;
        double operator()(size_t i) const {
            return low[i] - pair_weight * drift[i] - snap_weight * slope[i] * (travel - travelled[i]) -
                   kStaleSlack * (1 + 1e-3 * (moves - seen[i]));
        }
    };
    RowBound row_bound() const {
        return {row_low_.data(), row_drift_.data(), row_snap_slope_.data(), row_travel_.data(), row_seen_.data(),
                instance_.pair_weight(), instance_.snap_weight(), static_cast<double>(moves_), snap_travel_};
    }

    // The scan's state; the per-thread buffers sized; every row's lowest forgotten when R's corners or f3's
    // totals changed (the lazy scan's bounds hold only while they stay as they were).
    ScanState begin_scan() {
        const int m = instance_.vertex_count();
        ScanState scan;
        scan.current_snap = snap_part();
        scan.pair_weight = instance_.pair_weight(), scan.snap_weight = instance_.snap_weight();
        scan.fidelity = fidelity_on();
        scan.w3 = instance_.w3(), scan.current_fidelity = scan.fidelity ? coverage_->fidelity_after({}) : 0.0;
        scan.part_count = pool_ ? pool_->size() : 1;
        scan.floor_slack = 1e-12 * (1 + scan.w3 * (1 + kCoverGuardWeight));
        scan.parallel_rows = scan.fidelity ? kParallelFidelityRows : kParallelEntries / std::max(k_, 1);
        scanned_ = true;
        parts_.assign(scan.part_count, {});
        runners_.assign(scan.part_count, Runners{});  // a part may not run (parallel_for runs small counts inline)
        row_deltas_.resize(scan.part_count);
        row_floors_.resize(scan.part_count);
        pricing_.resize(scan.part_count);
        for (PricingPart& part : pricing_) part.runners.count = 0;
        selected_.resize(scan.part_count);
        if (scan.fidelity) {
            row_lowest_.resize(m);
            kept_deltas_.resize(static_cast<size_t>(m) * k_);
            kept_floors_.resize(static_cast<size_t>(m) * k_);
            kept_scan_.resize(m, 0);
            ++scans_;
        }
        const CoverageChange totals = coverage_ ? coverage_->totals() : CoverageChange{};
        if (radius_state() != seen_radius_state_ || totals.intersection != seen_totals_.intersection ||
            totals.background != seen_totals_.background) {
            std::fill(row_low_.begin(), row_low_.end(), -std::numeric_limits<double>::infinity());
            seen_radius_state_ = radius_state();
            seen_totals_ = totals;
        }
        const double radius_now = radius();
        scan.inverse_radius = radius_now > 0 ? 1.0 / radius_now : 0.0;
        return scan;
    }

    // A move's weighted f3 part: what it adds to the thesis' delta.
    double fidelity_change(const ScanState& scan, double fidelity_after) const {
        return weighted_fidelity_change(fidelity_after, scan.current_fidelity);
    }

    // Keeps row i's lowest (the move to its own corner already excluded) and what its bound needs.
    void remember_row(const ScanState& scan, size_t i, double low) {
        const int32_t* cand = instance_.candidates(static_cast<int>(i));
        const double left = radius_without(assignment_[i]);
        const double inverse_left = left > 0 ? 1.0 / left : std::numeric_limits<double>::infinity();
        double slope = 0;
        for (int s = 0; s < k_; ++s) {
            // 1 / max(left, r_c) as min(1 / left, 1 / r_c): the same value, division being monotonic.
            const double inverse = std::min(inverse_left, inverse_radii_[full_ ? s : cand[s]]);
            slope = std::max(slope, std::fabs((inverse < std::numeric_limits<double>::infinity() ? inverse : 0.0) - scan.inverse_radius));
        }
        row_low_[i] = low;
        row_drift_[i] = 0;
        row_seen_[i] = static_cast<double>(moves_);
        row_travel_[i] = snap_travel_;
        row_snap_slope_[i] = slope;
    }

    // Row i's f deltas, bit for bit the arithmetic of delta() (move_deltas), with what depends only on the
    // row hoisted out of the loop.
    void thesis_deltas(const ScanState& scan, size_t i, double* deltas) const {
        const int p = assignment_[i];
        const double* row = &table_[i * k_];
        const RowDeltas shared{row, &snap_[i * k_], full_ ? nullptr : instance_.candidates(static_cast<int>(i)),
                               instance_.corner_radii(), radius_without(p),
                               snap_sum_ - instance_.snap_distance(static_cast<int>(i), p), full_ ? row[p] : own_[i],
                               scan.pair_weight, scan.snap_weight, scan.current_snap};
        move_deltas(shared, deltas, k_);
    }

    // Row i's floors (fidelity_floors), +infinity where the move would not move.
    void row_floors(const ScanState& scan, size_t i, const double* deltas, double* floors) const {
        const Coverage::FidelityTerms terms = coverage_->fidelity_terms(row_uncover_most_[i]);
        const RowFloors row{scan.w3, scan.current_fidelity, terms.intersection, terms.union_left, terms.guard, terms.excess};
        fidelity_floors(deltas, &cache_gain_[i * k_], &cache_background_[i * k_], row, floors, k_);
        exclude_own_corner(static_cast<int>(i), floors);
    }

    // With f3, the scan starts from the best of the last scan's best moves but the one made (seeds_),
    // priced exactly: a real move's exact delta, so pruning by it keeps what a scan from nothing finds.
    Ranked seed_priced_exactly(const ScanState& scan, Runners* seed_runners) {
        Ranked seed;
        std::vector<double>& deltas = row_deltas_[0];
        size_thread_buffer(deltas, k_);
        for (const auto& [i, s] : seeds_) {
            const size_t e = static_cast<size_t>(i) * k_ + s;
            if (instance_.candidates(i)[s] == assignment_[i]) continue;
            if (!exact_known(i, e)) price_exactly(i, s, pricing_[0].for_vertex(i));
            thesis_deltas(scan, static_cast<size_t>(i), deltas.data());
            const double d = deltas[s];
            const Ranked exact{d + fidelity_change(scan, coverage_->fidelity_after(cache_[e])), i, s, d};
            if (exact.before(seed)) seed = exact;
            seed_runners->offer(exact);
        }
        return seed;
    }

    // Without f3, the scan starts from the best move of each of the last scan's likeliest rows (seeds_'
    // vertices).
    Ranked seed_from_likeliest_rows(const ScanState& scan) {
        Ranked seed;
        std::vector<double>& deltas = row_deltas_[0];
        size_thread_buffer(deltas, k_);
        for (const std::pair<int, int>& row : seeds_) {
            const int i = row.first;
            thesis_deltas(scan, static_cast<size_t>(i), deltas.data());
            exclude_own_corner(i, deltas.data());
            remember_row(scan, static_cast<size_t>(i), lowest(deltas.data(), k_));
            for (int s = 0; s < k_; ++s)
                if (Ranked exact{deltas[s], i, s, deltas[s]}; exact.before(seed)) seed = exact;
        }
        return seed;
    }

    // rows_: the rows whose bound could beat the seed, in order; the others cannot win.
    void select_rows(const ScanState& scan, const Ranked& seed) {
        const double reach = seed.delta + (scan.fidelity ? scan.floor_slack : 0.0);
        for (OnItsOwnLine<std::vector<int32_t>>& part : selected_) part.value.clear();
        const RowBound bound = row_bound();
        const auto select = [&](size_t first, size_t last, int part) {
            std::vector<int32_t>& chosen = selected_[part].value;
            for (size_t i = first; i < last; ++i)
                if (!(bound(i) > reach)) chosen.push_back(static_cast<int32_t>(i));
        };
        for_parts(static_cast<size_t>(instance_.vertex_count()), select, kParallelSelectRows);
        rows_.clear();
        for (const OnItsOwnLine<std::vector<int32_t>>& part : selected_) rows_.insert(rows_.end(), part.value.begin(), part.value.end());
    }

    // Pass 1 over rows_: the best move found from the seed. Without f3 every row within reach is evaluated
    // exactly. With f3 no move (i, s) changes F by less than floors[s] (its bounds on the foreground it
    // newly covers and the background it covers, cache_gain_ and cache_background_, with the most
    // background any move of vertex i uncovers, row_uncover_most_, uncovered); the moves whose exact change
    // is known and whose floor is within reach of the best are priced exactly, the rest wait for pass 2,
    // which needs only the row's lowest floor.
    Ranked scan_rows(const ScanState& scan, const Ranked& seed) {
        const RowBound bound = row_bound();
        const auto scan_part = [&](size_t first, size_t last, int part) {
            Ranked best = seed;
            std::vector<double>& deltas = row_deltas_[part];
            size_thread_buffer(deltas, k_);
            std::vector<double>& floors = row_floors_[part];
            size_thread_buffer(floors, k_);
            Runners& runners = runners_[part];
            for (size_t r = first; r < last; ++r) {
                const size_t i = rows_[r];
                const double stale = bound(i);
                if (!scan.fidelity) {  // ties go as Ranked::before orders them (a seed may come from a later row)
                    if (stale > best.delta) continue;
                    thesis_deltas(scan, i, deltas.data());
                    exclude_own_corner(static_cast<int>(i), deltas.data());
                    const double low = lowest(deltas.data(), k_);
                    remember_row(scan, i, low);
                    runners.offer({low, static_cast<int>(i), 0, low});
                    if (low > best.delta) continue;
                    for (int s = 0; s < k_; ++s)
                        if (const Ranked move{deltas[s], static_cast<int>(i), s, deltas[s]}; move.before(best)) best = move;
                    continue;
                }
                if (stale > best.delta + scan.floor_slack) {
                    row_lowest_[i] = stale;
                    continue;
                }
                thesis_deltas(scan, i, deltas.data());
                row_floors(scan, i, deltas.data(), floors.data());
                const double low = lowest(floors.data(), k_);
                row_lowest_[i] = low;
                remember_row(scan, i, low);
                if (low > best.delta + scan.floor_slack) continue;
                std::copy_n(deltas.data(), k_, &kept_deltas_[i * k_]);  // for pass 2, which may need the row
                std::copy_n(floors.data(), k_, &kept_floors_[i * k_]);
                kept_scan_[i] = scans_;
                for (int s = 0; s < k_; ++s) {
                    const size_t e = i * k_ + s;
                    if (floors[s] > best.delta + scan.floor_slack || !exact_known(static_cast<int>(i), e)) continue;
                    const double d = deltas[s];
                    const Ranked exact{d + fidelity_change(scan, coverage_->fidelity_after(cache_[e])), static_cast<int>(i), s, d};
                    if (exact.before(best)) best = exact;
                    runners.offer(exact);
                }
            }
            parts_[part].value = best;
        };
        for_parts(rows_.size(), scan_part, scan.parallel_rows);
        Ranked best;
        for (const OnItsOwnLine<Ranked>& part : parts_)
            if (part.value.before(best)) best = part.value;
        return best;
    }

    // Pass 2 (with f3), first half: candidates_, the moves of the rows whose lowest floor is within reach of
    // pass 1's best whose exact change is not known and whose floor is within reach, each with its floor
    // less the slack as its bound. In two passes over the rows (a part covers the same rows in both): the
    // first learns what rows need and counts each part's moves, the second writes them in place, so that
    // candidates_ holds them once (at most m k; docs/errors.md, "Memory").
    void gather_bounded_moves(const ScanState& scan, const Ranked& best) {
        constexpr uint8_t kGathered = 1, kExactGained = 2;  // gather_rows_: the row is gathered; exact_gained
        gather_rows_.assign(rows_.size(), 0);
        // Within reach: the floor no more than the best plus the slack, and the bound (the floor less the slack)
        // no more than the best, which rounding can tell apart.
        const auto within = [&](double floor) { return !(floor > best.delta + scan.floor_slack) && !(floor - scan.floor_slack > best.delta); };
        const auto count = [&](size_t first, size_t last, int part) {
            size_t moves = 0;
            for (size_t r = first; r < last; ++r) {
                const size_t i = rows_[r];
                if (row_lowest_[i] > best.delta + scan.floor_slack) continue;
                // Pass 1 kept the row's deltas and floors: every row within reach of the best here was
                // within reach of its part's best there.
                assert(kept_scan_[i] == scans_);
                double* row_deltas = &kept_deltas_[i * k_];
                double* row_floor = &kept_floors_[i * k_];
                // A row whose floors count on uncovering background it may share with other fans learns
                // what it alone covers first: once per row, where each of its entries would meet it.
                // Pass 1 priced the entries exact before it; one it makes exact (kGained, now that the
                // fan is known to cover no pixel alone) is gathered, its floor now its price.
                const bool exact_gained = only_empty_[i];  // exact_known as pass 1 saw it
                gather_rows_[r] = kGathered | (exact_gained ? kExactGained : 0);
                if (!only_known_[i] && row_uncover_most_[i] > 0) {
                    learn_uncover(static_cast<int>(i), pricing_[part].for_vertex(static_cast<int>(i)));
                    row_floors(scan, i, row_deltas, row_floor);
                }
                const uint8_t* state = &cache_state_[i * k_];
                for (int s = 0; s < k_; ++s) moves += within(row_floor[s]) && !exact_given(state[s], exact_gained);
            }
            gather_counts_[part].value = moves;
        };
        const auto write = [&](size_t first, size_t last, int part) {
            Ranked* entry = candidates_.data() + gather_counts_[part].value;  // the part's first place
            for (size_t r = first; r < last; ++r) {
                if (!(gather_rows_[r] & kGathered)) continue;
                const size_t i = rows_[r];
                const bool exact_gained = gather_rows_[r] & kExactGained;
                const double* row_deltas = &kept_deltas_[i * k_];
                const double* row_floor = &kept_floors_[i * k_];
                const uint8_t* state = &cache_state_[i * k_];
                for (int s = 0; s < k_; ++s) {
                    if (!within(row_floor[s]) || exact_given(state[s], exact_gained)) continue;
                    // Field by field into place: a Ranked built on the stack and copied stalls on its loads.
                    entry->delta = row_floor[s] - scan.floor_slack, entry->vertex = static_cast<int>(i), entry->slot = s,
                    entry->thesis = row_deltas[s];
                    ++entry;
                }
            }
        };
        gather_counts_.assign(scan.part_count, {});
        for_parts(rows_.size(), count, scan.parallel_rows);
        size_t total = 0;
        for (OnItsOwnLine<size_t>& part : gather_counts_) {  // each part's count becomes its first place
            const size_t moves = part.value;
            part.value = total;
            total += moves;
        }
        candidates_.resize(total);
        for_parts(rows_.size(), write, scan.parallel_rows);
    }

    // Pass 2, second half: the gathered moves whose bound could beat the best, lowest bound first, until the
    // next bound is above the best found (the best only falls): each is bounded again, tighter, and priced
    // exactly if that bound still could win (price_within: a price stops, its count kept as a bound, once
    // the empty background under the new fan shows it cannot). They go in batches, each batch split over
    // the threads by vertex (a vertex's bookkeeping stays with one thread); a thread prunes by the best at
    // the batch's start and its own best since, both no lower than the final best, so the batches find what
    // one pass in order finds. The best move of the scan.
    Ranked price_bounded_moves(const ScanState& scan, Ranked best) {
        gather_bounded_moves(scan, best);
        const int part_count = scan.part_count;
        // Sorted only as far as the batches reach (most scans stop within the first few): the lowest `end`
        // of them in order, the rest after them in any order.
        const auto before = [](const Ranked& a, const Ranked& b) { return a.before(b); };
        size_t sorted = 0;
        const auto sort_to = [&](size_t end) {
            if (end <= sorted) return;
            if (end < candidates_.size()) std::nth_element(candidates_.begin() + sorted, candidates_.begin() + end, candidates_.end(), before);
            std::sort(candidates_.begin() + sorted, candidates_.begin() + end, before);
            sorted = end;
        };
        size_t batch = kFirstPricingBatch;
        for (size_t next = 0;;) {
            size_t last = std::min(candidates_.size(), next + batch);
            sort_to(last);
            if (next == last || candidates_[next].delta > best.delta) break;
            while (last > next && candidates_[last - 1].delta > best.delta) --last;
            const auto price = [&, next, last](size_t, size_t, int part) {
                Ranked local = best;
                for (size_t c = next; c < last; ++c) {
                    const Ranked& bound = candidates_[c];
                    if (bound.vertex % part_count != part || bound.delta > local.delta) continue;
                    const int i = bound.vertex;
                    Coverage::Pricer& pricer = pricing_[part].for_vertex(i);
                    const size_t e = static_cast<size_t>(i) * k_ + bound.slot;
                    if (bound.thesis + fidelity_change(scan, fidelity_tighter_bound(i, bound.slot, pricer)) > local.delta) continue;
                    if (!exact_known(i, e) && !price_within(i, bound.slot, pricer, bound.thesis, local.delta)) continue;
                    const Ranked exact{bound.thesis + fidelity_change(scan, coverage_->fidelity_after(cache_[e])), i, bound.slot,
                                       bound.thesis};
                    if (exact.before(local)) local = exact;
                    pricing_[part].runners.offer(exact);
                }
                pricing_[part].best = local;
            };
            if (pool_ && part_count > 1 && last - next >= kParallelPricing)
                pool_->parallel_for(static_cast<size_t>(part_count), price);
            else
                for (int part = 0; part < part_count; ++part) price(0, 0, part);
            for (const PricingPart& part : pricing_)
                if (part.best.before(best)) best = part.best;
            next = last;
            batch = std::min(batch * 2, kLastPricingBatch);
        }
        return best;
    }

    // The next scan's seeds: the lowest of what this one offered (without f3 the rows with the lowest moves;
    // with f3 the best exact moves), one per vertex, but the winner's.
    void keep_next_seeds(const Ranked& best, const Runners& seed_runners) {
        offered_.clear();
        const auto offer_all = [&](const Runners& runners) { offered_.insert(offered_.end(), runners.best, runners.best + runners.count); };
        for (const Runners& part : runners_) offer_all(part);
        for (const PricingPart& part : pricing_) offer_all(part.runners);
        offer_all(seed_runners);
        std::sort(offered_.begin(), offered_.end(), [](const Ranked& a, const Ranked& b) { return a.before(b); });
        seeds_.clear();
        for (const Ranked& move : offered_) {
            const bool taken = std::any_of(seeds_.begin(), seeds_.end(), [&](const auto& seed) { return seed.first == move.vertex; });
            if (move.vertex != best.vertex && !taken && seeds_.size() < kSeeds) seeds_.emplace_back(move.vertex, move.slot);
        }
    }
};

}  // namespace

std::unique_ptr<Evaluator> make_gain_table_evaluator(const Instance& instance, Assignment start, ThreadPool* pool,
                                                     const std::function<bool()>* stop) {
    auto evaluator = std::make_unique<GainTableEvaluator>(instance, std::move(start), pool, stop);
    if (evaluator->stopped()) return nullptr;
    return evaluator;
}

}  // namespace seamless::vap
