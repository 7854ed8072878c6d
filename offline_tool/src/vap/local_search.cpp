// local_search.cpp: LS first improvement and LS best improvement (vap.md section 4.5).
#include "vap/local_search.h"

#include "vap/algorithm_table.h"

namespace seamless::vap {

void finish_result(const Instance& instance, const char* algorithm, const Assignment& assignment,
                   const SearchClock& clock, uint64_t iterations, uint64_t moves_evaluated, StopReason reason,
                   SearchResult* result) {
    result->algorithm = algorithm;
    result->assignment = assignment;
    result->value = evaluate(instance, assignment);
    result->seconds = clock.elapsed();
    result->iterations = iterations;
    result->moves_evaluated = moves_evaluated;
    result->stop_reason = reason;
    result->neighbourhood = neighbourhood_size(instance);
}

StopReason descend_best(Evaluator& evaluator, SearchClock& clock, uint64_t* steps, const uint64_t* iterations) {
    StopReason reason;
    bool stopped = false;
    const std::function<bool()> stop = [&] { return stopped = clock.should_stop(*iterations, &reason); };
    for (;;) {
        if (stop()) return reason;
        const Move move = evaluator.best_move(&stop);
        if (stopped) return reason;
        if (!(move.delta < -kMinImprovement)) return StopReason::LocalOptimum;
        evaluator.apply(move.vertex, move.corner);
        ++*steps;
        clock.report(evaluator.objective(), evaluator.iou());
    }
}

SearchResult local_search_best(const Instance& instance, const Assignment& start, const SearchContext& context) {
    SearchClock clock(context.limits);
    auto evaluator = make_evaluator(context.evaluator, instance, start, context.pool);
    uint64_t steps = 0;
    const StopReason reason = descend_best(*evaluator, clock, &steps, &steps);
    SearchResult result;
    finish_result(instance, algorithm_name(AlgorithmId::LsBest), evaluator->assignment(), clock, steps, evaluator->moves_evaluated(), reason,
                  &result);
    return result;
}

SearchResult local_search_first(const Instance& instance, const Assignment& start, const SearchContext& context) {
    SearchClock clock(context.limits);
    auto evaluator = make_evaluator(context.evaluator, instance, start, context.pool);
    const int m = instance.vertex_count(), k = instance.candidate_count();
    const uint64_t neighbourhood = neighbourhood_size(instance);
    const uint64_t interval = clock_interval(context.evaluator);
    uint64_t steps = 0, since_improvement = 0, proposals = 0;
    int vertex = 0, slot = 0;
    StopReason reason = StopReason::LocalOptimum;
    while (since_improvement < neighbourhood) {
        if (proposals++ % interval == 0 && clock.should_stop(steps, &reason)) break;
        const int corner = instance.candidates(vertex)[slot];
        if (corner != evaluator->assignment()[vertex]) {
            ++since_improvement;
            if (evaluator->delta(vertex, corner) < -kMinImprovement) {
                evaluator->apply(vertex, corner);
                ++steps;
                since_improvement = 0;
                clock.report(evaluator->objective(), evaluator->iou());
            }
        }
        if (++slot == k) {
            slot = 0;
            if (++vertex == m) vertex = 0;
        }
    }
    SearchResult result;
    finish_result(instance, algorithm_name(AlgorithmId::LsFirst), evaluator->assignment(), clock, steps, evaluator->moves_evaluated(), reason,
                  &result);
    return result;
}

}  // namespace seamless::vap
