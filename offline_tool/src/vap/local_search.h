// local_search.h: the descent loops shared by the local searches and ILS, on an existing evaluator.
#pragma once

#include "vap/search.h"

namespace seamless::vap {

// How many proposals pass between two clock reads: every one when each costs O(m^2).
inline uint64_t clock_interval(EvaluatorKind kind) { return kind == EvaluatorKind::Full ? 1 : 256; }

// Takes best-improvement moves until none improves (LocalOptimum) or a limit stops it. `steps` counts
// the moves taken, across calls; the iteration limit is checked against *iterations (ILS counts rounds).
StopReason descend_best(Evaluator& evaluator, SearchClock& clock, uint64_t* steps, const uint64_t* iterations);

// Fills the parts of `result` every algorithm shares, re-evaluating `assignment` in full.
void finish_result(const Instance& instance, const char* algorithm, const Assignment& assignment,
                   const SearchClock& clock, uint64_t iterations, uint64_t moves_evaluated, StopReason reason,
                   SearchResult* result);

}  // namespace seamless::vap
