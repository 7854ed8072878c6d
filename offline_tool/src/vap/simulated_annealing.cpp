// simulated_annealing.cpp: SA with the Lundy-Mees schedule (docs/vap.md section 4.5, eqs. 4.6-4.7).
//
// Defaults derived from the instance when not given (documented in offline_tool/README.md):
//   sample 1,000 random neighbours of the start (or all, when fewer) and take the 10th percentile p10 of
//   the uphill deltas (the small uphill moves, which decide whether a search can leave a basin);
//   T0 accepts p10 with probability 0.1:  T0 = -p10 / ln 0.1;   Tf = T0 / 100;
//   M = 10 m (k - 1) proposals (ten neighbourhoods, k candidates a vertex), clamped to [20,000, 5,000,000].
// The search starts from the greedy solution, which is already good: the classic hot start (accepting
// the mean uphill move with probability 0.8) only undoes it (docs/BENCHMARKS.md, "SA start temperature").
#include "vap/algorithm_table.h"
#include "vap/local_search.h"
#include "vap/random.h"

#include <algorithm>
#include <cmath>

namespace seamless::vap {

LundyMeesSchedule::LundyMeesSchedule(double t0, double tf, uint64_t steps)
    : temperature_(t0), beta_((t0 - tf) / (static_cast<double>(steps) * t0 * tf)) {}

AnnealingOptions derive_annealing_options(const Instance& instance, const Assignment& start,
                                          const AnnealingOptions& given, uint64_t seed) {
    AnnealingOptions options = given;
    const uint64_t neighbourhood = neighbourhood_size(instance);
    if (options.steps == 0) options.steps = std::clamp<uint64_t>(10 * neighbourhood, 20000, 5000000);
    if (options.t0 > 0 && options.tf > 0) return options;

    auto evaluator = make_evaluator(EvaluatorKind::Direct, instance, start, nullptr);
    Random random(seed ^ 0xA5A5A5A5DEADBEEFull);
    const uint64_t samples = std::min<uint64_t>(1000, neighbourhood);
    std::vector<double> uphill;
    for (uint64_t s = 0; s < samples; ++s) {
        const Move move = random_neighbour(instance, start, random);
        const double d = evaluator->delta(move.vertex, move.corner);
        if (d > 0) uphill.push_back(d);
    }
    double low = 1e-9;  // no uphill neighbour sampled: a cold schedule
    if (!uphill.empty()) {
        std::sort(uphill.begin(), uphill.end());
        low = uphill[uphill.size() / 10];
    }
    if (options.t0 <= 0) options.t0 = -low / std::log(0.1);
    if (options.tf <= 0 || options.tf >= options.t0) options.tf = options.t0 / 100;
    return options;
}

SearchResult simulated_annealing(const Instance& instance, const Assignment& start, const SearchContext& context,
                                 const AnnealingOptions& given) {
    SearchClock clock(context.limits);
    const AnnealingOptions options = derive_annealing_options(instance, start, given, context.seed);
    // Pricing: a proposal costs O(m) directly, or O(1) with the gain table, whose accepted moves cost
    // O(m n) instead of O(m). The table wins once fewer than about one proposal in n is accepted, which
    // a cold schedule reaches soon: start direct, and switch (once) when a window's acceptance rate
    // falls below 1 / k (k candidates a vertex). The switch depends only on the accept/reject sequence: still deterministic.
    EvaluatorKind kind = context.evaluator == EvaluatorKind::Full ? EvaluatorKind::Full : EvaluatorKind::Direct;
    auto evaluator = make_evaluator(kind, instance, start, context.pool);
    LundyMeesSchedule schedule(options.t0, options.tf, options.steps);
    Random random(context.seed);
    const int k = instance.candidate_count();
    const uint64_t interval = clock_interval(kind);
    constexpr uint64_t kWindow = 4096;
    const bool may_switch = context.evaluator == EvaluatorKind::GainTable;
    uint64_t window_accepted = 0, moves_before_switch = 0;

    Assignment best = start;
    double best_f = evaluator->objective();
    StopReason reason = StopReason::ScheduleEnd;
    uint64_t step = 0;
    for (; step < options.steps; ++step) {
        if (step % interval == 0 && clock.should_stop(step, &reason)) break;
        const Move move = random_neighbour(instance, evaluator->assignment(), random);
        const int i = move.vertex, q = move.corner;
        const double d = evaluator->delta(i, q);
        const double u = random.uniform();  // drawn every step, so the stream does not depend on d
        if (d <= 0 || u < std::exp(-d / schedule.temperature())) {
            evaluator->apply(i, q);
            ++window_accepted;
            if (evaluator->objective() < best_f - kMinImprovement) {
                best_f = evaluator->objective();
                best = evaluator->assignment();
            }
        }
        schedule.advance();
        if (step % interval == 0) clock.report(best_f, evaluator->iou());
        if (may_switch && kind == EvaluatorKind::Direct && (step + 1) % kWindow == 0) {
            if (window_accepted * static_cast<uint64_t>(k) < kWindow) {
                auto table = start_evaluator(EvaluatorKind::GainTable, instance, evaluator->assignment(), context.pool, clock, &reason);
                if (!table) break;  // a limit came during the build: stop with the best so far
                moves_before_switch = evaluator->moves_evaluated();
                kind = EvaluatorKind::GainTable;
                evaluator = std::move(table);
            }
            window_accepted = 0;
        }
    }
    SearchResult result;
    finish_result(instance, algorithm_name(AlgorithmId::Sa), best, clock, step, moves_before_switch + evaluator->moves_evaluated(), reason, &result, context.pool);
    return result;
}

}  // namespace seamless::vap
