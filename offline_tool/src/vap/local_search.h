// local_search.h: the descent loops shared by the local searches and ILS, on an existing evaluator.
#pragma once

#include "vap/search.h"

namespace seamless::vap {

// How many proposals pass between two clock reads: every one when each costs O(m^2).
inline uint64_t clock_interval(EvaluatorKind kind) { return kind == EvaluatorKind::Full ? 1 : 256; }

// The neighbourhood's size: m (k - 1) moves, k the candidate count (n with the thesis' N(A)).
inline uint64_t neighbourhood_size(const Instance& instance) {
    return static_cast<uint64_t>(instance.vertex_count()) * (instance.candidate_count() - 1);
}

// A uniformly random neighbour of `assignment`: a vertex, and one of its candidates other than its corner.
// (A current corner off the candidate list: one of the first k - 1 candidates.)
template <typename Random>
Move random_neighbour(const Instance& instance, const Assignment& assignment, Random& random) {
    const int m = instance.vertex_count(), k = instance.candidate_count();
    const int i = static_cast<int>(random.below(static_cast<uint32_t>(m)));
    const int32_t* cand = instance.candidates(i);
    int s = static_cast<int>(random.below(static_cast<uint32_t>(k - 1)));
    // Skip the current corner's slot: the draw over k - 1 slots then stays uniform.
    for (int t = 0; t <= s && t < k; ++t)
        if (cand[t] == assignment[i]) {
            ++s;
            break;
        }
    return {i, cand[std::min(s, k - 1)], 0.0};
}

// Takes best-improvement moves until none improves (LocalOptimum) or a limit stops it. `steps` counts
// the moves taken, across calls; the iteration limit is checked against *iterations (ILS counts rounds).
// The progress line shows the current F, or `best_so_far` when that is lower (ILS: the best of the rounds).
StopReason descend_best(Evaluator& evaluator, SearchClock& clock, uint64_t* steps, const uint64_t* iterations,
                        const double* best_so_far = nullptr);

// The run's evaluator, built under the run's limits (make_evaluator's `stop`): null, with *reason set,
// when a limit has passed already or stops the build.
std::unique_ptr<Evaluator> start_evaluator(EvaluatorKind kind, const Instance& instance, const Assignment& start,
                                           ThreadPool* pool, SearchClock& clock, StopReason* reason);

// Fills the parts of `result` every algorithm shares, re-evaluating `assignment` in full.
void finish_result(const Instance& instance, const char* algorithm, const Assignment& assignment,
                   const SearchClock& clock, uint64_t iterations, uint64_t moves_evaluated, StopReason reason,
                   SearchResult* result, ThreadPool* pool);

}  // namespace seamless::vap
