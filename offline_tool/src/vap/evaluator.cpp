// evaluator.cpp: the shared bookkeeping of every evaluator (assignment, f1, the f2 numerator and R), and
// the Full and Direct evaluators. The gain table lives in gain_table.cpp.
#include "vap/evaluator.h"

#include "vap/gain_table.h"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace seamless::vap {

Evaluator::Evaluator(const Instance& instance, Assignment start, ThreadPool* pool, bool sum_pairs)
    : instance_(instance), assignment_(std::move(start)) {
    const int n = instance.corner_count();
    assert(static_cast<int>(assignment_.size()) == instance.vertex_count());
    by_radius_.resize(n);
    std::iota(by_radius_.begin(), by_radius_.end(), 0);
    std::stable_sort(by_radius_.begin(), by_radius_.end(),
                     [&](int a, int b) { return instance.corner_radius(a) > instance.corner_radius(b); });
    use_count_.assign(n, 0);
    for (int i = 0; i < instance.vertex_count(); ++i) {
        assert(assignment_[i] >= 0 && assignment_[i] < n);
        ++use_count_[assignment_[i]];
        snap_sum_ += instance.snap_distance(i, assignment_[i]);
    }
    find_largest_used();
    if (sum_pairs) f1_ = pair_sum(instance, assignment_, pool);
    if (instance.coverage())
        coverage_ = std::make_unique<Coverage>(*instance.coverage(), assignment_, instance.uncovered_budget());
}

Evaluator::~Evaluator() = default;

double Evaluator::fidelity_delta(int vertex, int corner) {
    if (!coverage_ || instance_.w3() == 0) return 0.0;
    const CoverageChange change = coverage_->change(assignment_, vertex, corner);
    return instance_.w3() * (coverage_->fidelity_after(change) - coverage_->fidelity_after({}));
}

double Evaluator::fidelity_part() const { return coverage_ ? instance_.w3() * coverage_->fidelity_after({}) : 0.0; }

double Evaluator::iou() const { return coverage_ ? coverage_->iou() : 1.0; }

void Evaluator::find_largest_used() {
    largest_used_ = second_used_ = -1;
    for (int k = 0; k < static_cast<int>(by_radius_.size()); ++k) {
        if (use_count_[by_radius_[k]] == 0) continue;
        if (largest_used_ < 0) {
            largest_used_ = k;
        } else {
            second_used_ = k;
            break;
        }
    }
}

double Evaluator::radius() const { return instance_.corner_radius(by_radius_[largest_used_]); }

double Evaluator::radius_without(int p) const {
    if (use_count_[p] == 1 && by_radius_[largest_used_] == p)
        return second_used_ >= 0 ? instance_.corner_radius(by_radius_[second_used_]) : 0.0;
    return radius();
}

uint64_t Evaluator::radius_state() const {
    const bool alone = use_count_[by_radius_[largest_used_]] == 1;
    return (static_cast<uint64_t>(largest_used_ + 1) << 33) | (static_cast<uint64_t>(second_used_ + 1) << 1) | alone;
}

double Evaluator::snap_part() const {
    const double r = radius();
    return r > 0 ? instance_.snap_weight() * (snap_sum_ / r) : 0.0;
}

double Evaluator::snap_part_after(int i, int p, int q) const {
    if (p == q) return snap_part();
    const double r = std::max(radius_without(p), instance_.corner_radius(q));
    const double sum = snap_sum_ - instance_.snap_distance(i, p) + instance_.snap_distance(i, q);
    return r > 0 ? instance_.snap_weight() * (sum / r) : 0.0;
}

double Evaluator::objective() const { return instance_.pair_weight() * f1_ + snap_part() + fidelity_part(); }

void Evaluator::commit(int vertex, int corner, double delta_f1) {
    const int p = assignment_[vertex];
    if (coverage_) last_change_ = coverage_->apply(assignment_, vertex, corner);
    snap_sum_ += instance_.snap_distance(vertex, corner) - instance_.snap_distance(vertex, p);
    --use_count_[p];
    ++use_count_[corner];
    assignment_[vertex] = corner;
    f1_ += delta_f1;
    find_largest_used();
}

Move Evaluator::best_move(const std::function<bool()>* stop) {
    Move best;
    const int k = instance_.candidate_count();
    for (int i = 0; i < instance_.vertex_count(); ++i)
        for (const int32_t* c = instance_.candidates(i); c != instance_.candidates(i) + k; ++c) {
            const int q = *c;
            if (q == assignment_[i]) continue;
            if (stop && (*stop)()) return Move{};
            const double d = delta(i, q);
            if (d < best.delta) best = {i, q, d};
        }
    return best;
}

namespace {

// Every proposal by full re-evaluation: O(m^2). The oracle, and the --eval full baseline.
class FullEvaluator final : public Evaluator {
public:
    FullEvaluator(const Instance& instance, Assignment start)
        : Evaluator(instance, std::move(start)), current_(objective()) {}
    double delta(int vertex, int corner) override {
        ++moves_evaluated_;
        const int p = assignment_[vertex];
        assignment_[vertex] = corner;
        const double proposed = evaluate(instance_, assignment_).searched;
        assignment_[vertex] = p;
        return proposed - current_;
    }
    void apply(int vertex, int corner) override {
        const int p = assignment_[vertex];
        assignment_[vertex] = corner;
        const ObjectiveValue value = evaluate(instance_, assignment_);
        assignment_[vertex] = p;
        commit(vertex, corner, value.f1 - f1_);
        f1_ = value.f1;
        current_ = value.searched;
    }

private:
    double current_ = 0;
};

// A proposal's delta in O(m): only the pairs (vertex, j) change in eq. 4.1.
class DirectEvaluator final : public Evaluator {
public:
    DirectEvaluator(const Instance& instance, Assignment start, ThreadPool* pool) : Evaluator(instance, std::move(start), pool) {}
    double delta(int vertex, int corner) override {
        ++moves_evaluated_;
        const int p = assignment_[vertex];
        return instance_.pair_weight() * pair_delta(vertex, p, corner) + snap_part_after(vertex, p, corner) - snap_part() +
               fidelity_delta(vertex, corner);
    }
    void apply(int vertex, int corner) override {
        commit(vertex, corner, pair_delta(vertex, assignment_[vertex], corner));
    }

private:
    double pair_delta(int i, int p, int q) {
        const double* row_p = instance_.corner_pair_row(p, scratch_p_);
        const double* row_q = instance_.corner_pair_row(q, scratch_q_);
        const int32_t* a = assignment_.data();
        double sum = 0;
        const int m = instance_.vertex_count();
        for (int j = 0; j < i; ++j) {
            const double b = instance_.vertex_pair(i, j);
            sum += pair_term(row_q[a[j]], b) - pair_term(row_p[a[j]], b);
        }
        for (int j = i + 1; j < m; ++j) {
            const double b = instance_.vertex_pair(i, j);
            sum += pair_term(row_q[a[j]], b) - pair_term(row_p[a[j]], b);
        }
        return sum;
    }
    std::vector<double> scratch_p_, scratch_q_;  // rows of a when the instance has no corner table
};

}  // namespace

std::unique_ptr<Evaluator> make_evaluator(EvaluatorKind kind, const Instance& instance, Assignment start,
                                          ThreadPool* pool, const std::function<bool()>* stop) {
    switch (kind) {
        case EvaluatorKind::Full: return std::make_unique<FullEvaluator>(instance, std::move(start));
        case EvaluatorKind::Direct: return std::make_unique<DirectEvaluator>(instance, std::move(start), pool);
        case EvaluatorKind::GainTable: return make_gain_table_evaluator(instance, std::move(start), pool, stop);
    }
    return nullptr;
}

}  // namespace seamless::vap
