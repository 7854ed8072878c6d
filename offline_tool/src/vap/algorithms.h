// algorithms.h: the greedy start and the four meta-heuristics of docs/vap.md (sections 4.4, 4.5).
// Each returns a local optimum or better of what it searched from, re-evaluated in full (ls-best from
// 2,000 vertices descends from the multilevel start, not greedy: docs/vap.md).
#pragma once

#include "vap/search.h"

namespace seamless::vap {

// greedy_assignment (instance.h): section 4.4's start.
SearchResult run_greedy(const Instance& instance, ThreadPool* pool = nullptr);  // pool: for the objective's sum

// LS first improvement: scans (vertex, corner) cyclically in order from where the last move was taken;
// stops after a full cycle of m (n - 1) neighbours without an improving one (local_optimum).
SearchResult local_search_first(const Instance& instance, const Assignment& start, const SearchContext& context);

// LS best improvement: takes the best neighbour of the whole neighbourhood while it improves. From
// context.multilevel_min_vertices vertices (with a coverage model) it starts not from `start` but from
// the coarser levels' optimum (multilevel.h); either way it ends at a local optimum of `instance` itself.
// `iterations` counts the moves of every level; a limit that stops a coarser level returns `start`.
SearchResult local_search_best(const Instance& instance, const Assignment& start, const SearchContext& context);

// The Lundy-Mees schedule of eqs. 4.6-4.7: T_{k+1} = T_k / (1 + beta T_k), beta = (T0 - Tf) / (M T0 Tf),
// so that T_M = Tf exactly.
class LundyMeesSchedule {
public:
    LundyMeesSchedule(double t0, double tf, uint64_t steps);
    double temperature() const { return temperature_; }
    void advance() { temperature_ = temperature_ / (1.0 + beta_ * temperature_); }
    double beta() const { return beta_; }

private:
    double temperature_, beta_;
};

struct AnnealingOptions {
    double t0 = 0;       // 0: derived (see simulated_annealing.cpp)
    double tf = 0;       // 0: derived
    uint64_t steps = 0;  // M, one proposal per temperature step; 0: derived
};

// The parameters a run would use for `start` when options leave them 0.
AnnealingOptions derive_annealing_options(const Instance& instance, const Assignment& start,
                                          const AnnealingOptions& given, uint64_t seed);

// Simulated annealing: random neighbour, accepted if delta <= 0 or with probability exp(-delta / T);
// keeps the best seen; stops at the end of the schedule (schedule_end).
SearchResult simulated_annealing(const Instance& instance, const Assignment& start, const SearchContext& context,
                                 const AnnealingOptions& options);

struct IteratedLocalSearchOptions {
    int patience = 20;  // K: rounds without improvement before stopping (no_improvement)
};

// ILS: best-improvement descent, then rounds of {perturb with 10 + m/100 random moves; descend; keep if
// better than the best, else return to the best}.
SearchResult iterated_local_search(const Instance& instance, const Assignment& start, const SearchContext& context,
                                   const IteratedLocalSearchOptions& options);

}  // namespace seamless::vap
