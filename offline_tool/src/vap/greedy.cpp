// greedy.cpp: the initial solution of docs/vap.md section 4.4.
#include "vap/algorithm_table.h"

#include <chrono>

namespace seamless::vap {

Assignment greedy_assignment(const Instance& instance) {
    Assignment assignment(instance.vertex_count());
    if (!instance.full_neighbourhood()) {  // candidate lists: each one's nearest corner comes first
        for (int i = 0; i < instance.vertex_count(); ++i) assignment[i] = instance.candidates(i)[0];
        return assignment;
    }
    for (int i = 0; i < instance.vertex_count(); ++i) {
        int best = 0;
        for (int c = 1; c < instance.corner_count(); ++c)
            if (instance.snap_distance(i, c) < instance.snap_distance(i, best)) best = c;
        assignment[i] = best;
    }
    return assignment;
}

SearchResult run_greedy(const Instance& instance, ThreadPool* pool) {
    const auto start = std::chrono::steady_clock::now();
    SearchResult result;
    result.algorithm = algorithm_name(AlgorithmId::Greedy);
    result.assignment = greedy_assignment(instance);
    result.value = evaluate(instance, result.assignment, pool);
    result.stop_reason = StopReason::Constructed;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace seamless::vap
