// iterated_local_search.cpp: ILS (docs/vap.md section 4.5): descend, then {perturb with 10 + m/100 random moves;
// descend; keep the result if it beats the best, else go back to the best} until `patience` rounds in a
// row bring no improvement.
#include "vap/algorithm_table.h"
#include "vap/local_search.h"
#include "vap/random.h"

namespace seamless::vap {

SearchResult iterated_local_search(const Instance& instance, const Assignment& start, const SearchContext& context,
                                   const IteratedLocalSearchOptions& options) {
    SearchClock clock(context.limits);
    StopReason reason;
    auto evaluator = start_evaluator(context.evaluator, instance, start, context.pool, clock, &reason);
    if (!evaluator) {
        SearchResult result;
        finish_result(instance, algorithm_name(AlgorithmId::Ils), start, clock, 0, 0, reason, &result, context.pool);
        return result;
    }
    Random random(context.seed);
    const int m = instance.vertex_count();
    const int kick = 10 + m / 100;

    uint64_t steps = 0, rounds = 0;
    reason = descend_best(*evaluator, clock, &steps, &rounds);
    Assignment best = evaluator->assignment();
    double best_f = evaluator->objective();
    int without_improvement = 0;
    while (reason == StopReason::LocalOptimum) {
        if (without_improvement >= options.patience) {
            reason = StopReason::NoImprovement;
            break;
        }
        if (clock.should_stop(rounds, &reason)) break;
        for (int k = 0; k < kick; ++k) {
            const Move move = random_neighbour(instance, evaluator->assignment(), random);
            evaluator->apply(move.vertex, move.corner);
        }
        reason = descend_best(*evaluator, clock, &steps, &rounds, &best_f);
        ++rounds;
        if (evaluator->objective() < best_f - kMinImprovement) {
            best = evaluator->assignment();
            best_f = evaluator->objective();
            without_improvement = 0;
        } else {
            ++without_improvement;
            for (int i = 0; i < m; ++i)
                if (evaluator->assignment()[i] != best[i]) evaluator->apply(i, best[i]);
        }
        clock.report(best_f, evaluator->iou());
    }
    SearchResult result;
    finish_result(instance, algorithm_name(AlgorithmId::Ils), best, clock, rounds, evaluator->moves_evaluated(), reason, &result, context.pool);
    return result;
}

}  // namespace seamless::vap
