// gain_table.cpp: D[i][s] = sum_{j != i} h(|cand_i[s] - c_{A_j}|^2 / Dc, b_ij), so that moving vertex i
// from p to q changes f1 by D[i][q] - D[i][p]. After vertex k moves from p to q every other row i gains
// h(a(c, q), b_ik) - h(a(c, p), b_ik) in column c. With the full neighbourhood the columns are all corners
// (cand_i[s] = s); with candidate lists they are vertex i's k candidates, and own_[i] = D[i][A_i] is kept
// beside them. Rows are independent, so they are split over the thread pool; each entry sees the same
// additions in the same order whatever the number of threads.
//
// With w3 > 0 each entry also caches the change of f3's pixel counts its move would make; a commit
// invalidates the entries whose pixels it may have changed: the moved vertex's neighbours' rows, and the
// entries whose fan (old or new) reaches into the box of pixels the move touched.
#include "vap/gain_table.h"

#include "vap/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace seamless::vap {
namespace {

// Below this many table entries a pass runs on the calling thread: waking workers costs more.
constexpr size_t kParallelEntries = 16384;

class GainTableEvaluator final : public Evaluator {
public:
    GainTableEvaluator(const Instance& instance, Assignment start, ThreadPool* pool)
        : Evaluator(instance, std::move(start)), pool_(pool), n_(instance.corner_count()), k_(instance.candidate_count()),
          full_(instance.full_neighbourhood()) {
        const int m = instance.vertex_count();
        table_.assign(static_cast<size_t>(m) * k_, 0.0);
        snap_.resize(static_cast<size_t>(m) * k_);
        for (int i = 0; i < m; ++i) {
            const int32_t* cand = instance.candidates(i);
            for (int s = 0; s < k_; ++s) snap_[static_cast<size_t>(i) * k_ + s] = instance.snap_distance(i, cand[s]);
        }
        if (!full_) own_.assign(m, 0.0);
        for_rows([this, m](int i) {
            double* row = &table_[static_cast<size_t>(i) * k_];
            const int32_t* cand = instance_.candidates(i);
            double own = 0;
            std::vector<double> scratch;  // a's rows when the instance has no corner table
            for (int j = 0; j < m; ++j) {
                if (j == i) continue;
                const double b = instance_.vertex_pair(i, j);
                if (full_) {
                    const double* a = instance_.corner_pair_row(assignment_[j], scratch);
                    for (int c = 0; c < n_; ++c) row[c] += pair_term(a[c], b);
                } else {
                    const int aj = assignment_[j];
                    for (int s = 0; s < k_; ++s) row[s] += pair_term(instance_.corner_pair(cand[s], aj), b);
                    own += pair_term(instance_.corner_pair(assignment_[i], aj), b);
                }
            }
            if (!full_) own_[i] = own;
        }, static_cast<size_t>(m) * m * k_);
        if (fidelity_on()) {
            cache_.resize(static_cast<size_t>(m) * k_);
            cache_valid_.assign(static_cast<size_t>(m) * k_, 0);
        }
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
        const double* a_new = full_ ? instance_.corner_pair_row(corner, scratch_new_) : nullptr;
        const double* a_old = full_ ? instance_.corner_pair_row(p, scratch_old_) : nullptr;
        for_rows([&](int i) {
            if (i == vertex) return;
            const double b = instance_.vertex_pair(i, vertex);
            double* row = &table_[static_cast<size_t>(i) * k_];
            if (full_) {
                for (int c = 0; c < n_; ++c) row[c] += pair_term(a_new[c], b) - pair_term(a_old[c], b);
            } else {
                const int32_t* cand = instance_.candidates(i);
                for (int s = 0; s < k_; ++s)
                    row[s] += pair_term(instance_.corner_pair(cand[s], corner), b) - pair_term(instance_.corner_pair(cand[s], p), b);
                const int ai = assignment_[i];
                own_[i] += pair_term(instance_.corner_pair(ai, corner), b) - pair_term(instance_.corner_pair(ai, p), b);
            }
        }, table_.size());
        commit(vertex, corner, delta_f1);
        if (!full_) own_[vertex] = own_new;
        if (fidelity_on()) invalidate_after_move(vertex);
    }

    Move best_move(const std::function<bool()>* stop) override {
        const int m = instance_.vertex_count();
        const double current_snap = snap_part();
        const double pair_weight = instance_.pair_weight(), snap_weight = instance_.snap_weight();
        const double w3 = instance_.w3();
        if (fidelity_on() && !refresh_cache(stop)) return Move{};
        const double current_f3 = fidelity_on() ? coverage_->f3() : 0.0;
        const int part_count = pool_ ? pool_->size() : 1;
        parts_.assign(part_count, Move{});
        // Bit for bit the arithmetic of delta(), with what depends only on the row hoisted out of the loop.
        const auto scan = [&](size_t begin, size_t end, int part) {
            Move best;
            for (size_t i = begin; i < end; ++i) {
                const int p = assignment_[i];
                const double* row = &table_[i * k_];
                const double* snap = &snap_[i * k_];
                const int32_t* cand = instance_.candidates(static_cast<int>(i));
                const double radius_left = radius_without(p);
                const double snap_rest = snap_sum_ - instance_.snap_distance(static_cast<int>(i), p);
                const double pair_here = full_ ? row[p] : own_[i];
                for (int s = 0; s < k_; ++s) {
                    const int q = cand[s];
                    if (q == p) continue;
                    const double r = std::max(radius_left, instance_.corner_radius(q));
                    const double snap_part = r > 0 ? snap_weight * ((snap_rest + snap[s]) / r) : 0.0;
                    double d = pair_weight * (row[s] - pair_here) + snap_part - current_snap;
                    if (w3 > 0) d += w3 * (coverage_->f3_after(cache_[i * k_ + s]) - current_f3);
                    if (d < best.delta) best = {static_cast<int>(i), q, d};
                }
            }
            parts_[part] = best;
        };
        if (pool_ && part_count > 1)
            pool_->parallel_for(static_cast<size_t>(m), scan, kParallelEntries / std::max(k_, 1));
        else
            scan(0, static_cast<size_t>(m), 0);
        moves_evaluated_ += static_cast<uint64_t>(m) * (k_ - 1);
        // Parts cover increasing vertex ranges, so a strict < keeps the lowest index on ties.
        Move best;
        for (const Move& part : parts_)
            if (part.delta < best.delta) best = part;
        return best;
    }

private:
    bool fidelity_on() const { return coverage_ && instance_.w3() > 0; }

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

    // Recomputes the invalid cached pixel changes, vertices split over the threads. False when `stop`
    // said so (asked between vertices, on the calling thread's part).
    bool refresh_cache(const std::function<bool()>* stop) {
        const int m = instance_.vertex_count();
        const int parts = pool_ ? pool_->size() : 1;
        if (static_cast<int>(pricers_.size()) < parts) pricers_.resize(parts);
        std::atomic<bool> stopped{false};
        const auto refresh = [&](size_t begin, size_t end, int part) {
            Coverage::Pricer& pricer = pricers_[part];
            for (size_t i = begin; i < end && !stopped.load(std::memory_order_relaxed); ++i) {
                if (part == 0 && stop && (*stop)()) stopped = true;
                const int32_t* cand = instance_.candidates(static_cast<int>(i));
                for (int s = 0; s < k_; ++s) {
                    const size_t e = i * k_ + s;
                    if (cache_valid_[e]) continue;
                    cache_[e] = cand[s] == assignment_[i] ? CoverageChange{}
                                                          : coverage_->change(assignment_, static_cast<int>(i), cand[s], pricer);
                    cache_valid_[e] = 1;
                }
            }
        };
        if (pool_ && parts > 1)
            pool_->parallel_for(static_cast<size_t>(m), refresh, 64);
        else
            refresh(0, static_cast<size_t>(m), 0);
        return !stopped;
    }

    // After `moved` moved: its own and its neighbours' rows change shape. Otherwise an entry (i, c) reads
    // the counts in i's old fan (which pixels only it covers) and which pixels are empty in its new fan:
    // a row goes when its old fan's box meets the changed counts, an entry when its new fan's box meets
    // the pixels that became covered or uncovered.
    void invalidate_after_move(int moved) {
        const CoverageModel& model = *instance_.coverage();
        const auto drop_row = [&](int i) { std::fill_n(&cache_valid_[static_cast<size_t>(i) * k_], k_, 0); };
        drop_row(moved);
        for (const int32_t* j = model.neighbours_begin(moved); j != model.neighbours_end(moved); ++j) drop_row(*j);
        const Coverage::Box counts = last_change_.counts, covered = last_change_.covered;
        if (counts.x0 > counts.x1) return;
        const auto meets = [](double x0, double x1, double y0, double y1, const Coverage::Box& box) {
            return box.x0 <= box.x1 && std::floor(x0) <= box.x1 && std::ceil(x1) >= box.x0 && std::floor(y0) <= box.y1 &&
                   std::ceil(y1) >= box.y0;
        };
        const int m = instance_.vertex_count();
        for (int i = 0; i < m; ++i) {
            if (model.neighbours_begin(i) == model.neighbours_end(i)) continue;  // no triangle: never changes
            double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;  // the neighbours' box
            for (const int32_t* j = model.neighbours_begin(i); j != model.neighbours_end(i); ++j) {
                const int c = assignment_[*j];
                x0 = std::min(x0, model.corner_gx(c));
                x1 = std::max(x1, model.corner_gx(c));
                y0 = std::min(y0, model.corner_gy(c));
                y1 = std::max(y1, model.corner_gy(c));
            }
            const double px = model.corner_gx(assignment_[i]), py = model.corner_gy(assignment_[i]);
            if (meets(std::min(x0, px), std::max(x1, px), std::min(y0, py), std::max(y1, py), counts)) {
                drop_row(i);
                continue;
            }
            const int32_t* cand = instance_.candidates(i);
            uint8_t* valid = &cache_valid_[static_cast<size_t>(i) * k_];
            for (int s = 0; s < k_; ++s) {
                if (!valid[s]) continue;
                const double cx = model.corner_gx(cand[s]), cy = model.corner_gy(cand[s]);
                if (meets(std::min(x0, cx), std::max(x1, cx), std::min(y0, cy), std::max(y1, cy), covered)) valid[s] = 0;
            }
        }
    }

    template <typename RowFn>
    void for_rows(RowFn&& fn, size_t work) {
        const int m = instance_.vertex_count();
        if (!pool_ || work < kParallelEntries) {
            for (int i = 0; i < m; ++i) fn(i);
            return;
        }
        pool_->parallel_for(static_cast<size_t>(m), [&](size_t begin, size_t end, int) {
            for (size_t i = begin; i < end; ++i) fn(static_cast<int>(i));
        });
    }

    ThreadPool* pool_;
    int n_, k_;
    bool full_;
    std::vector<double> table_;  // m x k
    std::vector<double> snap_;   // |v_i - g(cand_i[s])|^2, m x k: fixed for the instance
    std::vector<double> own_;    // D[i][A_i] with candidate lists
    std::vector<CoverageChange> cache_;  // m x k: f3's pixel changes of each move, when w3 > 0
    std::vector<uint8_t> cache_valid_;
    std::vector<Move> parts_;
    std::vector<Coverage::Pricer> pricers_;  // one per thread for refresh_cache
    std::vector<double> scratch_new_, scratch_old_;
};

}  // namespace

std::unique_ptr<Evaluator> make_gain_table_evaluator(const Instance& instance, Assignment start, ThreadPool* pool) {
    return std::make_unique<GainTableEvaluator>(instance, std::move(start), pool);
}

}  // namespace seamless::vap
