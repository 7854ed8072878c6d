// search.h: what every algorithm of docs/vap.md takes and returns: limits, stop reasons, results.
#pragma once

#include "vap/evaluator.h"
#include "vap/instance.h"
#include "vap/objective.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace seamless::vap {

class ThreadPool;

enum class StopReason { Constructed, LocalOptimum, ScheduleEnd, NoImprovement, IterationLimit, TimeLimit, Interrupted };
const char* stop_reason_name(StopReason reason);  // the report's "stop_reason" strings

struct SearchLimits {
    double time_limit_seconds = 0;              // 0: none; counted from the run's start
    // A hard end set by the caller (the bake's one time limit over all its phases); max(): none. A run
    // stops at the earlier of the two, also while it builds its tables.
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    uint64_t iteration_limit = 0;               // 0: none (iterations as each algorithm counts them)
    const std::atomic<bool>* interrupt = nullptr;  // set (e.g. by SIGINT) to stop with the best found
    // Called at most ten times a second with the seconds elapsed, the best searched objective F so far
    // and the IoU of the current flat state (1 without a coverage model).
    std::function<void(double, double, double)> progress;
};

struct SearchResult {
    std::string algorithm;
    Assignment assignment;
    ObjectiveValue value;  // by full re-evaluation of `assignment`
    uint64_t neighbourhood = 0;  // m (k - 1): the moves its local optimum is optimal over
    double seconds = 0;
    uint64_t iterations = 0;
    uint64_t moves_evaluated = 0;
    StopReason stop_reason = StopReason::Constructed;
};

// LS best improvement on an instance of at least this many vertices (and a coverage model, for the
// triangles) starts from the optimum of coarser levels (multilevel.h), not from its given start.
constexpr int kMultilevelMinVertices = 2000;

// Everything a run needs besides the instance and its start.
struct SearchContext {
    EvaluatorKind evaluator = EvaluatorKind::GainTable;  // Full for --eval full
    ThreadPool* pool = nullptr;
    SearchLimits limits;
    uint64_t seed = 1;
    int multilevel_min_vertices = kMultilevelMinVertices;  // ls-best's multilevel start from this many vertices
    // The searched F of the start the algorithm is given, when the caller has it (NaN: ls-best evaluates it
    // when it needs it, to compare with the multilevel start).
    double start_objective = std::numeric_limits<double>::quiet_NaN();
};

// Tracks time, iteration and interrupt limits for one run.
class SearchClock {
public:
    explicit SearchClock(const SearchLimits& limits);
    // The reason to stop now, or false. Reads the clock on every call: call it once per step.
    bool should_stop(uint64_t iterations, StopReason* reason);
    void report(double best_f, double iou);  // throttled progress
    double elapsed() const;

private:
    const SearchLimits& limits_;
    std::chrono::steady_clock::time_point start_, last_report_;
};

}  // namespace seamless::vap
