// gain_table.cpp: D[i][c] = sum_{j != i} h(|c - c_{A_j}|^2 / Dc, b_ij), so that moving vertex i from p to q
// changes f1 by D[i][q] - D[i][p]. After vertex k moves from p to q every other row i gains
// h(a(c, q), b_ik) - h(a(c, p), b_ik) in column c. Rows are independent, so they are split over the
// thread pool; each entry sees the same additions in the same order whatever the number of threads.
#include "vap/gain_table.h"

#include "vap/thread_pool.h"

#include <algorithm>

namespace seamless::vap {
namespace {

// Below this many table entries a pass runs on the calling thread: waking workers costs more.
constexpr size_t kParallelEntries = 16384;

class GainTableEvaluator final : public Evaluator {
public:
    GainTableEvaluator(const Instance& instance, Assignment start, ThreadPool* pool)
        : Evaluator(instance, std::move(start)), pool_(pool), n_(instance.corner_count()) {
        const int m = instance.vertex_count();
        table_.assign(static_cast<size_t>(m) * n_, 0.0);
        snap_.resize(static_cast<size_t>(m) * n_);
        for (int i = 0; i < m; ++i)
            for (int c = 0; c < n_; ++c) snap_[static_cast<size_t>(i) * n_ + c] = instance.snap_distance(i, c);
        for_rows([this, m](int i) {
            double* row = &table_[static_cast<size_t>(i) * n_];
            for (int j = 0; j < m; ++j) {
                if (j == i) continue;
                const double b = instance_.vertex_pair(i, j);
                const double* a = instance_.corner_pair_row(assignment_[j]);
                for (int c = 0; c < n_; ++c) row[c] += pair_term(a[c], b);
            }
        }, static_cast<size_t>(m) * m * n_);
    }

    double delta(int vertex, int corner) override {
        ++moves_evaluated_;
        const int p = assignment_[vertex];
        const double* row = &table_[static_cast<size_t>(vertex) * n_];
        return instance_.pair_weight() * (row[corner] - row[p]) + snap_part_after(vertex, p, corner) - snap_part();
    }

    void apply(int vertex, int corner) override {
        const int p = assignment_[vertex];
        const double* own = &table_[static_cast<size_t>(vertex) * n_];
        const double delta_f1 = own[corner] - own[p];
        const double* a_new = instance_.corner_pair_row(corner);
        const double* a_old = instance_.corner_pair_row(p);
        for_rows([&](int i) {
            if (i == vertex) return;
            const double b = instance_.vertex_pair(i, vertex);
            double* row = &table_[static_cast<size_t>(i) * n_];
            for (int c = 0; c < n_; ++c) row[c] += pair_term(a_new[c], b) - pair_term(a_old[c], b);
        }, table_.size());
        commit(vertex, corner, delta_f1);
    }

    Move best_move(const std::function<bool()>*) override {  // O(m n): no need to stop mid-scan
        const int m = instance_.vertex_count();
        const double current_snap = snap_part();
        const double pair_weight = instance_.pair_weight(), snap_weight = instance_.snap_weight();
        Move parts[64];
        const int part_count = pool_ ? std::min(pool_->size(), 64) : 1;
        // Bit for bit the arithmetic of delta(), with what depends only on the row hoisted out of the loop.
        const auto scan = [&](size_t begin, size_t end, int part) {
            Move best;
            for (size_t i = begin; i < end; ++i) {
                const int p = assignment_[i];
                const double* row = &table_[i * n_];
                const double* snap = &snap_[i * n_];
                const double radius_left = radius_without(p);
                const double snap_rest = snap_sum_ - snap[p];
                const double pair_here = row[p];
                for (int q = 0; q < n_; ++q) {
                    if (q == p) continue;
                    const double r = std::max(radius_left, instance_.corner_radius(q));
                    const double snap_part = r > 0 ? snap_weight * ((snap_rest + snap[q]) / r) : 0.0;
                    const double d = pair_weight * (row[q] - pair_here) + snap_part - current_snap;
                    if (d < best.delta) best = {static_cast<int>(i), q, d};
                }
            }
            parts[part] = best;
        };
        for (int k = 0; k < part_count; ++k) parts[k] = Move{};
        if (pool_ && part_count == pool_->size())
            pool_->parallel_for(static_cast<size_t>(m), scan, kParallelEntries / std::max(n_, 1));
        else
            scan(0, static_cast<size_t>(m), 0);
        moves_evaluated_ += static_cast<uint64_t>(m) * (n_ - 1);
        // Parts cover increasing vertex ranges, so a strict < keeps the lowest index on ties.
        Move best;
        for (int k = 0; k < part_count; ++k)
            if (parts[k].delta < best.delta) best = parts[k];
        return best;
    }

private:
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
    int n_;
    std::vector<double> table_;
    std::vector<double> snap_;  // |v_i - g(c)|^2, m x n: fixed for the instance
};

}  // namespace

std::unique_ptr<Evaluator> make_gain_table_evaluator(const Instance& instance, Assignment start, ThreadPool* pool) {
    return std::make_unique<GainTableEvaluator>(instance, std::move(start), pool);
}

}  // namespace seamless::vap
