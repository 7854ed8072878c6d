// Incremental evaluation (Direct, GainTable) against full re-evaluation (docs/vap.md eqs. 4.1-4.4), after
// thousands of random moves on random instances of several sizes, single- and multi-threaded.
#include "random_instance.h"
#include "vap/evaluator.h"
#include "vap/thread_pool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace seamless::vap;
using seamless::testing::random_assignment;
using seamless::testing::random_problem;

namespace {

struct Case {
    int m, n, threads;
    EvaluatorKind kind;
};
// How ctest lists a case: its parameters, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << "m " << c.m << ", n " << c.n << ", " << c.threads << " threads"; }

class IncrementalMatchesFull : public ::testing::TestWithParam<Case> {};

TEST_P(IncrementalMatchesFull, AfterThousandsOfRandomMoves) {
    const Case c = GetParam();
    const auto problem = random_problem(c.m, c.n, 1000u + c.m * 7u + c.n);
    const Instance instance(problem.corners, problem.positions, InstanceOptions{});
    ThreadPool pool(c.threads);
    Assignment current = random_assignment(c.m, c.n, 77u + c.m);
    auto evaluator = make_evaluator(c.kind, instance, current, &pool);
    std::mt19937 rng(5u + c.m);
    const int moves = c.m >= 150 ? 1500 : 4000;
    double f = evaluate(instance, current).f;
    for (int k = 0; k < moves; ++k) {
        const int i = static_cast<int>(rng() % c.m);
        int q = static_cast<int>(rng() % (c.n - 1));
        if (q >= current[i]) ++q;
        Assignment proposed = current;
        proposed[i] = q;
        const double f_proposed = evaluate(instance, proposed).f;
        const double expected = f_proposed - f;
        const double got = evaluator->delta(i, q);
        ASSERT_NEAR(got, expected, 1e-9 * std::max(f, f_proposed)) << "move " << k;
        if (rng() % 2) {
            evaluator->apply(i, q);
            current = proposed;
            f = f_proposed;
            ASSERT_NEAR(evaluator->objective(), f, 1e-9 * f) << "after move " << k;
            ASSERT_EQ(evaluator->assignment(), current);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Sizes, IncrementalMatchesFull,
                         ::testing::Values(Case{4, 3, 1, EvaluatorKind::Direct}, Case{4, 3, 1, EvaluatorKind::GainTable},
                                           Case{6, 14, 1, EvaluatorKind::GainTable},  // more corners than vertices: R moves a lot
                                           Case{40, 9, 1, EvaluatorKind::Direct}, Case{40, 9, 2, EvaluatorKind::GainTable},
                                           Case{200, 100, 2, EvaluatorKind::GainTable},  // past the parallel threshold
                                           Case{200, 100, 1, EvaluatorKind::Direct}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                             const Case& c = info.param;
                             const char* kind = c.kind == EvaluatorKind::Direct ? "Direct" : c.kind == EvaluatorKind::GainTable ? "GainTable" : "Full";
                             return std::string(kind) + "_m" + std::to_string(c.m) + "_n" + std::to_string(c.n) + "_" +
                                    std::to_string(c.threads) + "threads";
                         });

TEST(GainTable, BestMoveEqualsTheFullScan) {
    for (unsigned seed = 0; seed < 5; ++seed) {
        const auto problem = random_problem(12, 6, seed);
        const Instance instance(problem.corners, problem.positions, InstanceOptions{});
        const Assignment start = random_assignment(12, 6, seed + 100);
        ThreadPool pool(2);
        auto table = make_evaluator(EvaluatorKind::GainTable, instance, start, &pool);
        auto full = make_evaluator(EvaluatorKind::Full, instance, start, nullptr);
        const Move a = table->best_move(), b = full->best_move();
        EXPECT_EQ(a.vertex, b.vertex);
        EXPECT_EQ(a.corner, b.corner);
        EXPECT_NEAR(a.delta, b.delta, 1e-12);
    }
}

TEST(GainTable, ResultsDoNotDependOnTheThreadCount) {
    const auto problem = random_problem(300, 80, 9);
    const Instance instance(problem.corners, problem.positions, InstanceOptions{});
    const Assignment start = random_assignment(300, 80, 10);
    ThreadPool one(1), two(2), three(3);
    auto a = make_evaluator(EvaluatorKind::GainTable, instance, start, &one);
    auto b = make_evaluator(EvaluatorKind::GainTable, instance, start, &two);
    auto c = make_evaluator(EvaluatorKind::GainTable, instance, start, &three);
    for (int step = 0; step < 20; ++step) {
        const Move ma = a->best_move(), mb = b->best_move(), mc = c->best_move();
        ASSERT_EQ(ma.vertex, mb.vertex);
        ASSERT_EQ(ma.corner, mb.corner);
        ASSERT_EQ(ma.delta, mb.delta);  // bit-identical, not merely close
        ASSERT_EQ(ma.delta, mc.delta);
        a->apply(ma.vertex, ma.corner);
        b->apply(mb.vertex, mb.corner);
        c->apply(mc.vertex, mc.corner);
        ASSERT_EQ(a->objective(), b->objective());
    }
}

}  // namespace
