// local_search.cpp: LS first improvement and LS best improvement (vap.md section 4.5).
#include "vap/local_search.h"

#include "vap/algorithm_table.h"

namespace seamless::vap {

void finish_result(const Instance& instance, const char* algorithm, const Assignment& assignment,
                   const SearchClock& clock, uint64_t iterations, uint64_t moves_evaluated, StopReason reason,
                   SearchResult* result, ThreadPool* pool) {
    result->algorithm = algorithm;
    result->assignment = assignment;
    result->value = evaluate(instance, assignment, pool);
    result->seconds = clock.elapsed();
    result->iterations = iterations;
    result->moves_evaluated = moves_evaluated;
    result->stop_reason = reason;
    result->neighbourhood = neighbourhood_size(instance);
}

std::unique_ptr<Evaluator> start_evaluator(EvaluatorKind kind, const Instance& instance, const Assignment& start,
                                           ThreadPool* pool, SearchClock& clock, StopReason* reason) {
    if (clock.should_stop(0, reason)) return nullptr;
    const std::function<bool()> stop = [&] { return clock.should_stop(0, reason); };
    return make_evaluator(kind, instance, start, pool, &stop);
}

StopReason descend_best(Evaluator& evaluator, SearchClock& clock, uint64_t* steps, const uint64_t* iterations,
                        const double* best_so_far) {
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
        const double now = evaluator.objective();
        clock.report(best_so_far && *best_so_far < now ? *best_so_far : now, evaluator.iou());
    }
}

SearchResult local_search_best(const Instance& instance, const Assignment& start, const SearchContext& context) {
    SearchClock clock(context.limits);
    SearchResult result;
    StopReason reason;
    auto evaluator = start_evaluator(context.evaluator, instance, start, context.pool, clock, &reason);
    if (!evaluator) {
        finish_result(instance, algorithm_name(AlgorithmId::LsBest), start, clock, 0, 0, reason, &result, context.pool);
        return result;
    }
    uint64_t steps = 0;
    reason = descend_best(*evaluator, clock, &steps, &steps);
    finish_result(instance, algorithm_name(AlgorithmId::LsBest), evaluator->assignment(), clock, steps, evaluator->moves_evaluated(), reason,
                  &result, context.pool);
    return result;
}

SearchResult local_search_first(const Instance& instance, const Assignment& start, const SearchContext& context) {
    SearchClock clock(context.limits);
    SearchResult result;
    StopReason reason = StopReason::LocalOptimum;
    auto evaluator = start_evaluator(context.evaluator, instance, start, context.pool, clock, &reason);
    if (!evaluator) {
        finish_result(instance, algorithm_name(AlgorithmId::LsFirst), start, clock, 0, 0, reason, &result, context.pool);
        return result;
    }
    const int m = instance.vertex_count(), k = instance.candidate_count();
    const uint64_t neighbourhood = neighbourhood_size(instance);
    const uint64_t interval = clock_interval(context.evaluator);
    uint64_t steps = 0, since_improvement = 0, proposals = 0;
    int vertex = 0, slot = 0;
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
    finish_result(instance, algorithm_name(AlgorithmId::LsFirst), evaluator->assignment(), clock, steps, evaluator->moves_evaluated(), reason,
                  &result, context.pool);
    return result;
}

}  // namespace seamless::vap
