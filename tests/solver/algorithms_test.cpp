// The greedy start and the meta-heuristics of docs/vap.md sections 4.4-4.5 and eqs. 4.6-4.7.
#include "random_instance.h"
#include "vap/algorithms.h"
#include "vap/thread_pool.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace seamless::vap;
using seamless::testing::random_assignment;
using seamless::testing::random_problem;

namespace {

struct Fixture {
    Instance instance;
    ThreadPool pool{2};
    SearchContext context;
    Fixture(int m, int n, unsigned seed)
        : instance([&] {
              auto p = random_problem(m, n, seed);
              return Instance(p.corners, p.positions, InstanceOptions{});
          }()) {
        context.pool = &pool;
        context.seed = seed;
    }
};

// Checks every neighbour of `a` by full re-evaluation.
bool is_local_optimum(const Instance& instance, const Assignment& a) {
    const double f = evaluate(instance, a).f;
    Assignment b = a;
    for (int i = 0; i < instance.vertex_count(); ++i) {
        for (int q = 0; q < instance.corner_count(); ++q) {
            if (q == a[i]) continue;
            b[i] = q;
            if (evaluate(instance, b).f < f - kMinImprovement) return false;
        }
        b[i] = a[i];
    }
    return true;
}

TEST(Greedy, EachVertexTakesTheNearestMappedCorner) {
    Fixture fx(30, 10, 3);
    const Assignment a = greedy_assignment(fx.instance);
    for (int i = 0; i < 30; ++i)
        for (int c = 0; c < 10; ++c) EXPECT_LE(fx.instance.snap_distance(i, a[i]), fx.instance.snap_distance(i, c));
    const SearchResult r = run_greedy(fx.instance);
    EXPECT_EQ(r.assignment, a);
    EXPECT_EQ(r.stop_reason, StopReason::Constructed);
}

TEST(Greedy, WithCandidateListsTakesTheSameCorners) {
    const auto p = random_problem(300, 200, 8);
    InstanceOptions lists;
    lists.candidates = 5;
    const Instance full(p.corners, p.positions, InstanceOptions{}), listed(p.corners, p.positions, lists);
    ASSERT_TRUE(full.full_neighbourhood());
    ASSERT_FALSE(listed.full_neighbourhood());
    EXPECT_EQ(greedy_assignment(listed), greedy_assignment(full));
}

TEST(LocalSearchBest, EndsAtATrueLocalOptimum) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
        Fixture fx(25, 7, seed);
        const Assignment start = random_assignment(25, 7, seed);
        const SearchResult r = local_search_best(fx.instance, start, fx.context);
        EXPECT_EQ(r.stop_reason, StopReason::LocalOptimum);
        EXPECT_TRUE(is_local_optimum(fx.instance, r.assignment));
        EXPECT_LT(r.value.f, evaluate(fx.instance, start).f);
        EXPECT_GT(r.iterations, 0u);
    }
}

TEST(LocalSearchFirst, EndsAtATrueLocalOptimum) {
    Fixture fx(25, 7, 11);
    const Assignment start = random_assignment(25, 7, 12);
    const SearchResult r = local_search_first(fx.instance, start, fx.context);
    EXPECT_EQ(r.stop_reason, StopReason::LocalOptimum);
    EXPECT_TRUE(is_local_optimum(fx.instance, r.assignment));
}

TEST(Algorithms, NoneReturnsWorseThanItsStart) {
    for (unsigned seed = 20; seed < 23; ++seed) {
        Fixture fx(30, 8, seed);
        for (const Assignment& start : {greedy_assignment(fx.instance), random_assignment(30, 8, seed)}) {
            const double f0 = evaluate(fx.instance, start).f;
            AnnealingOptions sa;
            sa.steps = 20000;
            IteratedLocalSearchOptions ils;
            ils.patience = 5;
            for (const SearchResult& r : {local_search_first(fx.instance, start, fx.context),
                                          local_search_best(fx.instance, start, fx.context),
                                          simulated_annealing(fx.instance, start, fx.context, sa),
                                          iterated_local_search(fx.instance, start, fx.context, ils)}) {
                EXPECT_LE(r.value.f, f0 + 1e-15) << r.algorithm;
                EXPECT_NEAR(r.value.f, evaluate(fx.instance, r.assignment).f, 1e-15) << r.algorithm;
            }
        }
    }
}

TEST(Algorithms, FullEvaluationFindsTheSameSolutions) {
    // --eval full is the oracle: the deterministic searches must take the very same path.
    Fixture fx(15, 6, 5);
    const Assignment start = random_assignment(15, 6, 6);
    SearchContext full = fx.context;
    full.evaluator = EvaluatorKind::Full;
    EXPECT_EQ(local_search_best(fx.instance, start, fx.context).assignment,
              local_search_best(fx.instance, start, full).assignment);
    EXPECT_EQ(local_search_first(fx.instance, start, fx.context).assignment,
              local_search_first(fx.instance, start, full).assignment);
    IteratedLocalSearchOptions ils;
    ils.patience = 3;
    EXPECT_EQ(iterated_local_search(fx.instance, start, fx.context, ils).assignment,
              iterated_local_search(fx.instance, start, full, ils).assignment);
    // SA switches from direct pricing to the gain table on the way (a cold schedule accepts little);
    // the walk must not change.
    AnnealingOptions sa;
    sa.steps = 30000;
    EXPECT_EQ(simulated_annealing(fx.instance, start, fx.context, sa).assignment,
              simulated_annealing(fx.instance, start, full, sa).assignment);
}

TEST(Algorithms, SameSeedSameResultWhateverTheThreads) {
    Fixture fx(260, 90, 8);  // large enough for the gain table to split work over threads
    const Assignment start = greedy_assignment(fx.instance);
    ThreadPool one(1);
    SearchContext single = fx.context;
    single.pool = &one;
    IteratedLocalSearchOptions ils;
    ils.patience = 3;
    const SearchResult a = iterated_local_search(fx.instance, start, fx.context, ils);
    const SearchResult b = iterated_local_search(fx.instance, start, single, ils);
    EXPECT_EQ(a.assignment, b.assignment);
    EXPECT_EQ(a.value.f, b.value.f);
}

TEST(SimulatedAnnealing, SameSeedSameResult) {
    Fixture fx(40, 10, 8);
    const Assignment start = random_assignment(40, 10, 9);
    AnnealingOptions sa;
    sa.steps = 30000;
    const SearchResult a = simulated_annealing(fx.instance, start, fx.context, sa);
    const SearchResult b = simulated_annealing(fx.instance, start, fx.context, sa);
    EXPECT_EQ(a.assignment, b.assignment);
    EXPECT_EQ(a.value.f, b.value.f);
    EXPECT_LT(a.value.f, evaluate(fx.instance, start).f);  // ~80 neighbourhoods of proposals: it must improve
}

TEST(SimulatedAnnealing, LundyMeesScheduleFollowsEq46And47) {
    const double t0 = 10, tf = 0.01;
    const uint64_t steps = 1000;
    LundyMeesSchedule schedule(t0, tf, steps);
    EXPECT_DOUBLE_EQ(schedule.beta(), (t0 - tf) / (steps * t0 * tf));
    double previous = schedule.temperature();
    EXPECT_EQ(previous, t0);
    for (uint64_t k = 0; k < steps; ++k) {
        schedule.advance();
        EXPECT_NEAR(schedule.temperature(), previous / (1 + schedule.beta() * previous), 1e-15 * previous);
        EXPECT_LT(schedule.temperature(), previous);
        previous = schedule.temperature();
    }
    EXPECT_NEAR(schedule.temperature(), tf, 1e-9 * tf);  // T_M = Tf
}

TEST(SimulatedAnnealing, DerivedParametersAreSensible) {
    Fixture fx(40, 10, 4);
    const AnnealingOptions o = derive_annealing_options(fx.instance, greedy_assignment(fx.instance), {}, 1);
    EXPECT_GT(o.t0, o.tf);
    EXPECT_GT(o.tf, 0.0);
    EXPECT_EQ(o.steps, 20000u);  // 10 * 40 * 9 = 3600, clamped up
    AnnealingOptions given;
    given.t0 = 2;
    given.tf = 1;
    given.steps = 5;
    const AnnealingOptions kept = derive_annealing_options(fx.instance, greedy_assignment(fx.instance), given, 1);
    EXPECT_EQ(kept.t0, 2);
    EXPECT_EQ(kept.tf, 1);
    EXPECT_EQ(kept.steps, 5u);
}

TEST(SimulatedAnnealing, StopsAtTheEndOfTheSchedule) {
    Fixture fx(20, 6, 2);
    AnnealingOptions sa;
    sa.steps = 5000;
    const SearchResult r = simulated_annealing(fx.instance, greedy_assignment(fx.instance), fx.context, sa);
    EXPECT_EQ(r.stop_reason, StopReason::ScheduleEnd);
    EXPECT_EQ(r.iterations, 5000u);
    EXPECT_EQ(r.moves_evaluated, 5000u);
}

TEST(Limits, IterationLimitAndInterruptStopTheSearch) {
    Fixture fx(60, 12, 3);
    const Assignment start = random_assignment(60, 12, 4);
    SearchContext limited = fx.context;
    limited.limits.iteration_limit = 3;
    const SearchResult r = local_search_best(fx.instance, start, limited);
    EXPECT_EQ(r.stop_reason, StopReason::IterationLimit);
    EXPECT_EQ(r.iterations, 3u);
    std::atomic<bool> stop{true};
    SearchContext interrupted = fx.context;
    interrupted.limits.interrupt = &stop;
    for (const SearchResult& s : {local_search_first(fx.instance, start, interrupted),
                                  simulated_annealing(fx.instance, start, interrupted, {}),
                                  iterated_local_search(fx.instance, start, interrupted, {})}) {
        EXPECT_EQ(s.stop_reason, StopReason::Interrupted) << s.algorithm;
        EXPECT_LE(s.value.f, evaluate(fx.instance, start).f);
    }
}

TEST(Limits, TimeLimitStopsAFullEvaluationScanMidway) {
    // One best-improvement scan of this instance by full re-evaluation costs about 7e9 pair terms.
    Fixture fx(800, 30, 13);
    SearchContext full = fx.context;
    full.evaluator = EvaluatorKind::Full;
    full.limits.time_limit_seconds = 0.05;
    const SearchResult r = local_search_best(fx.instance, greedy_assignment(fx.instance), full);
    EXPECT_EQ(r.stop_reason, StopReason::TimeLimit);
    EXPECT_EQ(r.iterations, 0u);
    EXPECT_GT(r.moves_evaluated, 0u);
    EXPECT_LT(r.moves_evaluated, 800u * 29u);  // stopped inside the first scan
}

// A deadline already past (the bake's time limit spent in set-up): every algorithm returns its start at
// once with time_limit, building no table.
TEST(Limits, ADeadlinePassedBeforeTheStartReturnsTheStart) {
    Fixture fx(60, 12, 5);
    const Assignment start = greedy_assignment(fx.instance);
    SearchContext late = fx.context;
    late.limits.deadline = std::chrono::steady_clock::now();
    for (const SearchResult& s : {local_search_best(fx.instance, start, late), local_search_first(fx.instance, start, late),
                                  simulated_annealing(fx.instance, start, late, {}),
                                  iterated_local_search(fx.instance, start, late, {})}) {
        EXPECT_EQ(s.stop_reason, StopReason::TimeLimit) << s.algorithm;
        EXPECT_EQ(s.assignment, start) << s.algorithm;
        EXPECT_EQ(s.iterations, 0u) << s.algorithm;
    }
}

// The gain table's build asks `stop` between blocks of rows and gives up (null) when told to.
TEST(Limits, AStopDuringTheTableBuildEndsIt) {
    const auto p = random_problem(3000, 40, 2);
    const Instance instance(p.corners, p.positions, InstanceOptions{});
    const Assignment start = greedy_assignment(instance);
    int asked = 0;
    const std::function<bool()> stop_at_third = [&] { return ++asked >= 3; };
    EXPECT_EQ(make_evaluator(EvaluatorKind::GainTable, instance, start, nullptr, &stop_at_third), nullptr);
    EXPECT_EQ(asked, 3);
    const std::function<bool()> never = [] { return false; };
    asked = 0;
    EXPECT_NE(make_evaluator(EvaluatorKind::GainTable, instance, start, nullptr, &never), nullptr);
}

TEST(IteratedLocalSearch, StopsAfterPatienceRoundsWithoutImprovement) {
    Fixture fx(30, 8, 6);
    IteratedLocalSearchOptions ils;
    ils.patience = 4;
    const SearchResult r = iterated_local_search(fx.instance, greedy_assignment(fx.instance), fx.context, ils);
    EXPECT_EQ(r.stop_reason, StopReason::NoImprovement);
    EXPECT_GE(r.iterations, 4u);
    EXPECT_TRUE(is_local_optimum(fx.instance, r.assignment));
}

}  // namespace
