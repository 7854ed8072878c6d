// local_search.cpp: LS first improvement and LS best improvement (docs/vap.md section 4.5).
#include "vap/local_search.h"

#include "vap/algorithm_table.h"
#include "vap/multilevel.h"

#include <cmath>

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

namespace {

// What a run's descents add up to over the levels.
struct Descents {
    uint64_t steps = 0, evaluated = 0;
    StopReason reason = StopReason::LocalOptimum;
    bool stopped = false;  // a limit ended a descent: the levels left are not searched
};

// The descent of `evaluator` (built on `instance`): its local optimum, or where a limit stopped it.
Assignment descend_with(Evaluator& evaluator, SearchClock& clock, Descents& descents) {
    descents.reason = descend_best(evaluator, clock, &descents.steps, &descents.steps);
    descents.evaluated += evaluator.moves_evaluated();
    descents.stopped = descents.reason != StopReason::LocalOptimum;
    return evaluator.assignment();
}

// The descent of `instance` from `start`: its local optimum, or where a limit stopped it.
Assignment descend_from(const Instance& instance, const Assignment& start, const SearchContext& context, SearchClock& clock,
                        Descents& descents) {
    auto evaluator = start_evaluator(context.evaluator, instance, start, context.pool, clock, &descents.reason);
    if (!evaluator) {
        descents.stopped = true;
        return start;
    }
    return descend_with(*evaluator, clock, descents);
}

// The full instance's descent from the multilevel start where its F is below the given start's, else from
// the given start: where no coarse level can hold the given start's quality (a map, whose corners are
// about half as many as its vertices, each cluster's vertices then sharing one corner), the coarse levels
// only cost their time. The given start's F is context.start_objective when known.
Assignment descend_from_better(const Instance& instance, const Assignment& given, const Assignment& multilevel,
                               const SearchContext& context, SearchClock& clock, Descents& descents) {
    if (multilevel == given) return descend_from(instance, given, context, clock, descents);
    auto evaluator = start_evaluator(context.evaluator, instance, multilevel, context.pool, clock, &descents.reason);
    if (!evaluator) {
        descents.stopped = true;
        return given;
    }
    const double given_f =
        std::isnan(context.start_objective) ? evaluate(instance, given, context.pool).searched : context.start_objective;
    if (evaluator->objective() < given_f) return descend_with(*evaluator, clock, descents);
    evaluator.reset();  // one gain table at a time, as the memory model counts
    return descend_from(instance, given, context, clock, descents);
}

// The start of the finest level: the coarsest level's greedy start descended, prolonged and descended
// again level by level up to the one below `instance`'s; `start` when it takes no multilevel start
// (takes_multilevel_start) or no coarser level can be made.
Assignment multilevel_start(const Instance& instance, const Assignment& start, const SearchContext& context, SearchClock& clock,
                            Descents& descents) {
    if (!takes_multilevel_start(instance.vertex_count(), instance.corner_count(), context.multilevel_min_vertices)) return start;
    std::vector<CoarseLevel> levels;
    const Instance* finest = &instance;
    while (finest->vertex_count() >= context.multilevel_min_vertices) {
        std::optional<CoarseLevel> level = coarsen(*finest, finest->vertex_count() / kMultilevelRatio);
        if (!level) break;
        levels.push_back(std::move(*level));
        finest = levels.back().instance.get();
    }
    if (levels.empty()) return start;
    Assignment assignment = greedy_assignment(*levels.back().instance);
    for (size_t l = levels.size(); l-- > 0;) {
        if (!descents.stopped) assignment = descend_from(*levels[l].instance, assignment, context, clock, descents);
        assignment = prolong(levels[l], assignment);
    }
    return assignment;
}

}  // namespace

SearchResult local_search_best(const Instance& instance, const Assignment& start, const SearchContext& context) {
    SearchClock clock(context.limits);
    SearchResult result;
    Descents descents;
    // A limit that stops a coarser level's descent leaves the given start.
    const Assignment first = multilevel_start(instance, start, context, clock, descents);
    const Assignment found = descents.stopped ? start : descend_from_better(instance, start, first, context, clock, descents);
    finish_result(instance, algorithm_name(AlgorithmId::LsBest), found, clock, descents.steps, descents.evaluated, descents.reason,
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
