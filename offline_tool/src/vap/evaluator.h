// evaluator.h: how a search prices its moves. A move sets one vertex's corner to one of its candidates
// (the neighbourhood of docs/vap.md: the thesis' N(A), eq. 4.5, or candidate lists of k corners). Moves are
// priced in the searched objective F = f + w3 (f3 + kCoverGuardWeight f4) (objective.h). Three evaluators
// give the same numbers at different costs:
//   Full       every proposal by full re-evaluation, O(m^2) plus a full rasterisation: the oracle and the
//              --eval full baseline;
//   Direct     a proposal's delta in O(m), an accepted move in O(m);
//   GainTable  D[i][s] = sum_{j != i} h(a(cand_i[s], A_j), b_ij) kept up to date: a proposal in O(1), a
//              best-improvement scan in O(m) plus O(k) for each row that could win (gain_table.cpp), an
//              accepted move in O(m k), building it O(m^2) pair terms of one division each (pair_bins.h;
//              O(m^2 k) divisions where binning does not pay).
// The fidelity part of a move (f3, f4) re-rasterises the moved vertex's triangles (coverage.h); the gain table also caches
// it per candidate until a move changes pixels near it. f2's normaliser R (eq. 4.3) depends on which
// corners are used; the base class keeps it in O(n) per move.
#pragma once

#include "vap/instance.h"
#include "vap/objective.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>

namespace seamless::vap {

class ThreadPool;

enum class EvaluatorKind { Full, Direct, GainTable };

struct Move {
    int vertex = -1;
    int corner = -1;
    double delta = std::numeric_limits<double>::infinity();
};

// A move must lower f by more than this to count as an improvement (guards against float noise).
constexpr double kMinImprovement = 1e-12;

class Evaluator {
public:
    virtual ~Evaluator();
    // F(A') - F(A) where A' moves `vertex` to `corner`; `corner` must differ from the vertex's current one.
    virtual double delta(int vertex, int corner) = 0;
    virtual void apply(int vertex, int corner) = 0;
    // The best move of the whole neighbourhood (ties: lowest vertex, then the candidate nearest first).
    // When `stop` is given, the scan asks it between proposals (the Full evaluator's scan can take hours)
    // and returns a Move with vertex -1 once it says true.
    virtual Move best_move(const std::function<bool()>* stop = nullptr);
    // A self-check for tests: how many cached pixel changes (or parts of bounds) differ from pricing the
    // move afresh; 0 for evaluators without a cache. Costs a pricing per cached entry.
    virtual int64_t cache_mismatches() { return 0; }

    double objective() const;  // F of the current assignment
    double iou() const;        // 1 - f3 of the current assignment (1 without a coverage model)
    const Assignment& assignment() const { return assignment_; }
    const Instance& instance() const { return instance_; }
    uint64_t moves_evaluated() const { return moves_evaluated_; }

protected:
    // pool: for f1's sum. An evaluator that knows f1 otherwise (the gain table: half the sum of its rows'
    // own entries) passes sum_pairs false and sets f1_ itself.
    Evaluator(const Instance& instance, Assignment start, ThreadPool* pool = nullptr, bool sum_pairs = true);
    // w3 times the change of f3 + kCoverGuardWeight f4 when `vertex` moves to `corner` (0 when w3 is 0 or
    // there is no model).
    double fidelity_delta(int vertex, int corner);
    double fidelity_part() const;  // w3 (f3 + kCoverGuardWeight f4) of the current assignment
    // The f2 part of f after moving vertex i from corner p to q (p may equal q: no move).
    double snap_part_after(int i, int p, int q) const;
    double snap_part() const;
    // Bookkeeping shared by every evaluator once a move is accepted; delta_f1 is the change of eq. 4.1.
    void commit(int vertex, int corner, double delta_f1);

    double radius() const;
    double radius_without(int p) const;  // R if the vertex leaving corner p were the last to use it
    // Names what radius() and radius_without() depend on (the largest and second largest used corners,
    // and whether the largest has one vertex): while it stays the same, so do they, for every corner.
    uint64_t radius_state() const;
    // How many vertices use each corner now (R's bookkeeping).
    const std::vector<int>& corner_use() const { return use_count_; }

    const Instance& instance_;
    Assignment assignment_;
    double f1_ = 0;          // eq. 4.1 sum of the current assignment
    double snap_sum_ = 0;    // sum_i |v_i - g(c_{A_i})|^2
    uint64_t moves_evaluated_ = 0;
    std::unique_ptr<Coverage> coverage_;       // the flat state's pixel counts, when the instance has a model
    Coverage::Changed last_change_;            // the pixels the last commit changed

private:
    // R's bookkeeping: corners sorted by radius, largest first, and how many vertices use each.
    std::vector<int> by_radius_;
    std::vector<int> use_count_;
    int largest_used_ = -1, second_used_ = -1;  // positions in by_radius_
    void find_largest_used();
};

// The evaluator of `kind` at `start`. `stop` (optional, called from this thread between parts of the
// gain table's O(m^2) build) ends the build early: then the result is null.
std::unique_ptr<Evaluator> make_evaluator(EvaluatorKind kind, const Instance& instance, Assignment start,
                                          ThreadPool* pool, const std::function<bool()>* stop = nullptr);

}  // namespace seamless::vap
