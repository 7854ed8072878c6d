// The fidelity term f3 and the cover guard f4 (docs/vap.md, "The fidelity term"): incremental pixel counts
// against rasterising from scratch, and every evaluator's delta of F = f + w3 (f3 + 1000 f4) against full
// re-evaluation, after a thousand random moves, with the full neighbourhood and with candidate lists.
#include "random_instance.h"
#include "vap/algorithms.h"
#include "vap/coverage.h"
#include "vap/evaluator.h"
#include "vap/thread_pool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>

using namespace seamless::vap;
using seamless::testing::random_assignment;
using seamless::testing::random_problem;

namespace {

// A grid over the 200 x 150 image of random_problem, its foreground a disc plus a bar, and triangles
// joining random vertex triples (some repeated, some sharing vertices), like a real mesh's fans.
std::shared_ptr<const CoverageModel> random_model(const std::vector<double>& corners, int m, int triangles, double scale,
                                                  unsigned seed) {
    CoverageTarget target;
    target.scale = scale;
    target.width = static_cast<int>(200 * scale);
    target.height = static_cast<int>(150 * scale);
    target.foreground.resize(static_cast<size_t>(target.width) * target.height);
    for (int y = 0; y < target.height; ++y)
        for (int x = 0; x < target.width; ++x) {
            const double u = (x + 0.5) / scale, v = (y + 0.5) / scale;
            const bool disc = (u - 90) * (u - 90) + (v - 70) * (v - 70) < 55 * 55;
            const bool bar = u > 150 && u < 185 && v > 20 && v < 130;
            target.foreground[static_cast<size_t>(y) * target.width + x] = disc || bar;
        }
    std::mt19937 rng(seed);
    std::vector<uint32_t> indices;
    for (int t = 0; t < triangles; ++t) {
        const uint32_t a = rng() % m, b = (a + 1 + rng() % 3) % m, c = rng() % m;
        indices.insert(indices.end(), {a, b, c});
    }
    return std::make_shared<const CoverageModel>(corners, m, indices, target);
}

// The same foreground (or, `everywhere`, a foreground of every pixel, so that a move changes no
// background count) under a mesh shaped like a real one: the vertices in a side x side grid, two
// triangles a cell, so that each vertex's fan shares its edges with its neighbours' fans.
std::shared_ptr<const CoverageModel> grid_model(const std::vector<double>& corners, int side, bool everywhere = false) {
    const auto any = random_model(corners, side * side, 0, 1.0, 0);
    CoverageTarget target = any->target();
    if (everywhere) std::fill(target.foreground.begin(), target.foreground.end(), 1);
    std::vector<uint32_t> indices;
    for (int y = 0; y + 1 < side; ++y)
        for (int x = 0; x + 1 < side; ++x) {
            const uint32_t a = y * side + x, b = a + 1, c = a + side, d = c + 1;
            indices.insert(indices.end(), {a, b, d, a, d, c});
        }
    return std::make_shared<const CoverageModel>(corners, side * side, indices, std::move(target));
}

// The same triangles over a foreground that is exactly the coverage of `cover`: near that assignment
// only a few pixels are empty foreground or covered background, the case the pixel-by-pixel bounds
// of the best-move scan are for.
std::shared_ptr<const CoverageModel> model_covered_by(const CoverageModel& model, const std::vector<double>& corners, int m,
                                                      const Assignment& cover) {
    CoverageTarget target = model.target();
    const Coverage coverage(model, cover);
    for (size_t p = 0; p < target.foreground.size(); ++p) target.foreground[p] = coverage.counts()[p] > 0;
    std::vector<uint32_t> indices;
    for (int t = 0; t < model.triangle_count(); ++t) indices.insert(indices.end(), model.triangle(t), model.triangle(t) + 3);
    return std::make_shared<const CoverageModel>(corners, m, indices, target);
}

// The lowest ΔF over every candidate move of `current`, each re-evaluated in full: the oracle of best_move.
Move best_move_by_full_scan(const Instance& instance, const Assignment& current) {
    const double F = evaluate(instance, current).searched;
    Move best;
    for (int v = 0; v < instance.vertex_count(); ++v)
        for (int s = 0; s < instance.candidate_count(); ++s) {
            const int corner = instance.candidates(v)[s];
            if (corner == current[v]) continue;
            Assignment a = current;
            a[v] = corner;
            const double d = evaluate(instance, a).searched - F;
            if (d < best.delta - 1e-12) best = {v, corner, d};
        }
    return best;
}

// The pixels counted one by one against rasterising from scratch: what a move newly covers of the
// empty foreground (and of the empty background, with change_within's stop), and the covered background
// only a vertex's fan covers.
TEST(Coverage, PixelByPixelCountsMatchRasterising) {
    const int m = 30, n = 12;
    const auto problem = random_problem(m, n, 21);
    const auto base = random_model(problem.corners, m, 60, 1.0, 5);
    Assignment a = random_assignment(m, n, 6);
    const auto model = model_covered_by(*base, problem.corners, m, a);
    std::mt19937 rng(3);
    for (int k = 0; k < 4; ++k) a[rng() % m] = static_cast<int>(rng() % n);  // near the cover, not on it
    Coverage coverage(*model, a);
    const double W = model->width(), H = model->height();
    int counted_some = 0, saw_background = 0;
    for (int k = 0; k < 400; ++k) {
        const int i = static_cast<int>(rng() % m), q = static_cast<int>(rng() % n);
        Assignment moved = a;
        moved[i] = q;
        const Coverage after(*model, moved);
        // Without vertex i's triangles: what the rest covers.
        std::vector<uint32_t> others;
        for (int t = 0; t < model->triangle_count(); ++t) {
            const uint32_t* v = model->triangle(t);
            if (v[0] != uint32_t(i) && v[1] != uint32_t(i) && v[2] != uint32_t(i)) others.insert(others.end(), v, v + 3);
        }
        const CoverageModel rest_model(problem.corners, m, others, model->target());
        const Coverage rest(rest_model, a);
        int64_t newly = 0, newly_bg = 0, only = 0;
        for (size_t p = 0; p < coverage.counts().size(); ++p) {
            const bool fg = model->foreground(p);
            newly += fg && coverage.counts()[p] == 0 && after.counts()[p] > 0;
            newly_bg += !fg && coverage.counts()[p] == 0 && after.counts()[p] > 0;
            only += !fg && coverage.counts()[p] > 0 && rest.counts()[p] == 0;
        }
        // change_within: the whole change below its stop, and from the stop on a lower bound, never more.
        Coverage::Pricer pricer;
        CoverageChange within, gained;
        ASSERT_TRUE(coverage.change_within(a, i, q, pricer, 0, newly_bg + 1, &within, &gained)) << "move " << k;
        const CoverageChange whole = coverage.change(a, i, q);
        ASSERT_EQ(within.intersection, whole.intersection) << "move " << k;
        ASSERT_EQ(within.background, whole.background) << "move " << k;
        ASSERT_EQ(gained.intersection, newly) << "move " << k;
        ASSERT_EQ(gained.background, newly_bg) << "move " << k;
        if (newly_bg > 0) {
            const int64_t stop = 1 + static_cast<int64_t>(rng() % newly_bg);
            ASSERT_FALSE(coverage.change_within(a, i, q, pricer, 0, stop, &within, &gained)) << "move " << k;
            ASSERT_GE(gained.background, stop) << "move " << k;
            ASSERT_LE(gained.background, newly_bg) << "move " << k;
            ASSERT_LE(gained.intersection, newly) << "move " << k;
        }
        int64_t background_seen = -1;
        const int64_t got_newly = coverage.newly_covered_foreground(a, i, q, -1, W + 1, -1, H + 1, 1 << 20, &background_seen);
        ASSERT_GE(background_seen, 0) << "move " << k;  // a lower bound on the background it newly covers
        ASSERT_LE(background_seen, newly_bg) << "move " << k;
        saw_background += background_seen > 0;
        const int64_t got_only = coverage.only_covered_background(a, i, -1, W + 1, -1, H + 1, 1 << 20);
        ASSERT_EQ(got_newly, newly) << "move " << k;
        ASSERT_EQ(got_only, only) << "move " << k;
        counted_some += newly > 0 || only > 0;
        if (newly > 0) {  // over the limit
            EXPECT_EQ(coverage.newly_covered_foreground(a, i, q, -1, W + 1, -1, H + 1, 0), -1);
        }
        if (rng() % 4 == 0) {
            coverage.apply(a, i, q);
            a = moved;
        }
    }
    EXPECT_GT(counted_some, 20);  // the cases are not all empty
    EXPECT_GT(saw_background, 0);
}

TEST(Coverage, ChangeEqualsRasterisingFromScratch) {
    const auto problem = random_problem(30, 12, 11);
    const auto model = random_model(problem.corners, 30, 60, 1.5, 3);
    Assignment a = random_assignment(30, 12, 5);
    // A budget below the start's uncovered foreground, so that the cover guard f4 is often above 0.
    const int64_t budget = Coverage(*model, a).uncovered_after({}) - 20;
    Coverage coverage(*model, a, budget);
    std::mt19937 rng(9);
    int guarded = 0;
    for (int k = 0; k < 1500; ++k) {
        const int i = static_cast<int>(rng() % 30), q = static_cast<int>(rng() % 12);
        Assignment moved = a;
        moved[i] = q;
        const Coverage::Value expected = Coverage::evaluate(*model, moved, budget);
        const CoverageChange change = coverage.change(a, i, q);
        ASSERT_NEAR(coverage.f3_after(change), expected.f3, 1e-12) << "move " << k;
        ASSERT_NEAR(coverage.f4_after(change), expected.f4, 1e-12) << "move " << k;
        guarded += expected.f4 > 0;
        if (rng() % 3 == 0) {
            coverage.apply(a, i, q);
            a = moved;
            ASSERT_NEAR(coverage.f3(), expected.f3, 1e-12) << "after move " << k;
            ASSERT_NEAR(coverage.f4(), expected.f4, 1e-12) << "after move " << k;
        }
    }
    EXPECT_GT(guarded, 100);  // the guard was tested, not only its zero
}

TEST(Coverage, SimpleShapesGiveTheirIoU) {
    // Two corners' square: the foreground is the left half of a 10 x 10 grid; the flat state a square
    // over the whole grid covers it all (IoU 1/2), over the left half exactly (IoU 1).
    CoverageTarget target{10, 10, 1.0, std::vector<uint8_t>(100, 0)};
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 5; ++x) target.foreground[y * 10 + x] = 1;
    const std::vector<double> corners{-0.5, -0.5, 9.5, -0.5, 9.5, 9.5, -0.5, 9.5, 4.5, -0.5, 4.5, 9.5};
    const CoverageModel model(corners, 4, {0, 1, 2, 0, 2, 3}, target);
    EXPECT_NEAR(Coverage(model, {0, 1, 2, 3}).iou(), 0.5, 1e-12);
    EXPECT_NEAR(Coverage(model, {0, 4, 5, 3}).iou(), 1.0, 1e-12);
    EXPECT_NEAR(Coverage(model, {0, 0, 0, 0}).iou(), 0.0, 1e-12);  // collapsed: covers nothing
}

struct Case {
    int m, n, candidates, threads;
    EvaluatorKind kind;
};
// How ctest lists a case: its parameters, not its bytes.
void PrintTo(const Case& c, std::ostream* os) {
    *os << "m " << c.m << ", n " << c.n << ", " << c.candidates << " candidates, " << c.threads << " threads";
}

class FidelityMatchesFull : public ::testing::TestWithParam<Case> {};

TEST_P(FidelityMatchesFull, AfterThousandsOfRandomMoves) {
    const Case c = GetParam();
    const auto problem = random_problem(c.m, c.n, 400u + c.m + c.n);
    InstanceOptions options;
    options.w3 = 0.7;
    options.candidates = c.candidates;
    const Instance instance(problem.corners, problem.positions, options, random_model(problem.corners, c.m, 2 * c.m, 1.0, 7));
    ThreadPool pool(c.threads);
    Assignment current = greedy_assignment(instance);
    auto evaluator = make_evaluator(c.kind, instance, current, &pool);
    std::mt19937 rng(17u + c.m);
    const int k = instance.candidate_count();
    double F = evaluate(instance, current).searched;
    const int steps = c.kind == EvaluatorKind::Full ? 300 : 1000;
    for (int step = 0; step < steps; ++step) {
        const int i = static_cast<int>(rng() % c.m);
        const int q = instance.candidates(i)[rng() % k];
        if (q == current[i]) continue;
        Assignment proposed = current;
        proposed[i] = q;
        const double F_proposed = evaluate(instance, proposed).searched;
        ASSERT_NEAR(evaluator->delta(i, q), F_proposed - F, 1e-9) << "move " << step;
        if (rng() % 2) {
            evaluator->apply(i, q);
            current = proposed;
            F = F_proposed;
            ASSERT_NEAR(evaluator->objective(), F, 1e-9) << "after move " << step;
        }
        if (step % 250 == 0) {  // the best-move scan (with its cache) against a scan of delta()
            const Move best = evaluator->best_move();
            const Move expected = best_move_by_full_scan(instance, current);
            ASSERT_NEAR(best.delta, expected.delta, 1e-9) << "scan at move " << step;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Kinds, FidelityMatchesFull,
                         ::testing::Values(Case{30, 12, 0, 1, EvaluatorKind::Direct}, Case{30, 12, 0, 1, EvaluatorKind::GainTable},
                                           Case{30, 12, 5, 2, EvaluatorKind::GainTable},
                                           Case{60, 40, 8, 1, EvaluatorKind::Direct},
                                           Case{60, 40, 8, 2, EvaluatorKind::GainTable},
                                           Case{20, 9, 0, 1, EvaluatorKind::Full}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                             const Case& c = info.param;
                             const char* kind = c.kind == EvaluatorKind::Direct ? "Direct" : c.kind == EvaluatorKind::GainTable ? "GainTable" : "Full";
                             return std::string(kind) + "_m" + std::to_string(c.m) + "_n" + std::to_string(c.n) + "_" +
                                    (c.candidates ? std::to_string(c.candidates) + "candidates" : std::string("allCorners")) + "_" +
                                    std::to_string(c.threads) + "threads";
                         });

// Near a good cover the scan prices few entries and bounds the rest (the pixel-by-pixel counts, the
// cached parts of bounds): its best move must still be the best of a full scan, move after move, and the
// same move when two threads price the stale entries in batches.
TEST(Fidelity, BestMoveNearAGoodCoverIsTheFullScansBest) {
    const int m = 60, n = 12, kSteps = 30;
    const auto problem = random_problem(m, n, 33);
    for (const int candidates : {0, 6}) {
        InstanceOptions options;
        options.w3 = 0.7;
        options.candidates = candidates;
        const auto base = random_model(problem.corners, m, 2 * m, 0.5, 8);
        const Instance probe(problem.corners, problem.positions, options, base);
        Assignment current = greedy_assignment(probe);
        const Instance instance(problem.corners, problem.positions, options, model_covered_by(*base, problem.corners, m, current));
        std::mt19937 rng(5);
        for (int k = 0; k < 3; ++k) current[rng() % m] = static_cast<int>(rng() % n);
        auto evaluator = make_evaluator(EvaluatorKind::GainTable, instance, current, nullptr);
        ThreadPool two(2);
        auto split = make_evaluator(EvaluatorKind::GainTable, instance, current, &two);
        const int k = instance.candidate_count();
        for (int step = 0; step < kSteps; ++step) {
            const Move expected = best_move_by_full_scan(instance, current);
            const Move best = evaluator->best_move();
            ASSERT_NEAR(best.delta, expected.delta, 1e-9) << "candidates " << candidates << ", step " << step;
            const Move best_split = split->best_move();
            ASSERT_EQ(best_split.vertex, best.vertex) << "candidates " << candidates << ", step " << step;
            ASSERT_EQ(best_split.corner, best.corner);
            ASSERT_EQ(best_split.delta, best.delta);
            // Take the best move while it improves, then random ones, so the scan sees both kinds of state.
            int i = best.vertex, q = best.corner;
            if (best.delta >= 0 || step % 3 == 2) {
                i = static_cast<int>(rng() % m);
                q = instance.candidates(i)[rng() % k];
            }
            if (q == current[i]) continue;
            evaluator->apply(i, q);
            split->apply(i, q);
            current[i] = q;
        }
    }
}

// Walks `steps` moves from `start`, the gain table's best while it improves, else a random move, and
// checks the table's best against the Direct evaluator's scan (with f3 every third step: the oracle
// rasterises every move). Returns how many of the moves were best moves.
int walk_checking_best_moves(const Instance& instance, const Assignment& start, int steps, const std::string& label) {
    ThreadPool two(2);
    auto table = make_evaluator(EvaluatorKind::GainTable, instance, start, &two);
    auto direct = make_evaluator(EvaluatorKind::Direct, instance, start, nullptr);
    std::mt19937 rng(9);
    const int m = instance.vertex_count(), k = instance.candidate_count();
    int best_moves = 0;
    for (int step = 0; step < steps; ++step) {
        const Move best = table->best_move();
        if (instance.w3() == 0 || step % 3 == 0) {
            const Move expected = direct->best_move();
            EXPECT_NEAR(best.delta, expected.delta, 1e-9) << label << ", step " << step;
            if (std::fabs(best.delta - expected.delta) > 1e-9) return best_moves;
        }
        int i = best.vertex, q = best.corner;
        if (best.delta < 0) {
            ++best_moves;
        } else {  // a local optimum: a random move to walk on
            i = static_cast<int>(rng() % m);
            q = instance.candidates(i)[rng() % k];
            if (q == table->assignment()[i]) continue;
        }
        table->apply(i, q);
        direct->apply(i, q);
    }
    return best_moves;
}

// The lazy scan (gain_table.cpp) bounds a row by its lowest move when it was last evaluated, less what the
// moves since can have changed, and evaluates it only when that bound could win. Along a long walk of best
// moves (rows stay unevaluated for hundreds of moves), with and without f3, with the full neighbourhood
// and with candidate lists, and with more corners than fit so that R changes, its best move must be the
// best of a scan that prices every move afresh (the Direct evaluator's), at every step.
TEST(GainTable, LazyScanFindsTheBestMoveAlongALongWalk) {
    const int m = 50, kSteps = 300;
    for (const int n : {12, 60}) {
        const auto problem = random_problem(m, n, 41u + n);
        const auto model = random_model(problem.corners, m, 2 * m, 1.0, 13);
        for (const double w3 : {0.0, 0.7}) {
            for (const int candidates : {0, 6}) {
                InstanceOptions options;
                options.w3 = w3;
                options.candidates = candidates;
                const Instance instance(problem.corners, problem.positions, options, model);
                const std::string label = "n " + std::to_string(n) + ", w3 " + std::to_string(w3) + ", candidates " +
                                          std::to_string(candidates);
                EXPECT_GT(walk_checking_best_moves(instance, random_assignment(m, n, 3u + n), kSteps, label), kSteps / 2) << label;
            }
        }
    }
}

// The same on a mesh shaped like a real one (grid_model), where neighbouring fans share edges, so that a
// move changes the counts its neighbours' bounds and pricers rest on.
TEST(GainTable, LazyScanFindsTheBestMoveOnAGridMesh) {
    const int side = 7, m = side * side, n = 12, kSteps = 300;
    const auto problem = random_problem(m, n, 57);
    const auto model = grid_model(problem.corners, side);
    for (const int candidates : {0, 6}) {
        InstanceOptions options;
        options.w3 = 0.7;
        options.candidates = candidates;
        const Instance instance(problem.corners, problem.positions, options, model);
        const std::string label = "grid, candidates " + std::to_string(candidates);
        EXPECT_GT(walk_checking_best_moves(instance, greedy_assignment(instance), kSteps, label), kSteps / 3) << label;
    }
}

// The gain table's caches (exact pixel changes, the exact parts of bounds) against pricing afresh, after
// every move of a walk that mixes best moves (which fill the caches) with random ones (which change
// counts everywhere): any invalidation rule that keeps an entry its move changed shows here. On random
// triangles; on a grid mesh (grid_model), where most moves are known to cover no empty foreground and a
// neighbour's move is what can make one of them cover some; and on that mesh over a foreground of every
// pixel, where a move changes foreground counts only.
TEST(Fidelity, CachedPixelChangesStayExactAfterEveryMove) {
    const int m = 64, n = 12;
    const auto problem = random_problem(m, n, 71);
    const auto scattered = random_model(problem.corners, m, 3 * m, 1.0, 12);
    const auto grid = grid_model(problem.corners, 8), filled = grid_model(problem.corners, 8, true);
    for (const auto& [candidates, model] : {std::pair{0, scattered}, std::pair{6, scattered}, std::pair{0, grid}, std::pair{6, grid},
                                            std::pair{0, filled}, std::pair{6, filled}}) {
        InstanceOptions options;
        options.w3 = 0.7;
        options.candidates = candidates;
        const Instance instance(problem.corners, problem.positions, options, model);
        Assignment current = greedy_assignment(instance);
        auto evaluator = make_evaluator(EvaluatorKind::GainTable, instance, current, nullptr);
        std::mt19937 rng(23);
        const int k = instance.candidate_count();
        int64_t checked_moves = 0;
        for (int step = 0; step < 400; ++step) {
            const Move best = evaluator->best_move();
            int i = best.vertex, q = best.corner;
            if (best.delta >= 0 || step % 2) {
                i = static_cast<int>(rng() % m);
                q = instance.candidates(i)[rng() % k];
            }
            if (q == current[i]) continue;
            evaluator->apply(i, q);
            current[i] = q;
            ASSERT_EQ(evaluator->cache_mismatches(), 0) << "candidates " << candidates << ", after move " << step;
            ++checked_moves;
        }
        EXPECT_GT(checked_moves, 300);
    }
}

TEST(Fidelity, W3ZeroIsTheThesisObjective) {
    const auto problem = random_problem(25, 10, 3);
    InstanceOptions options;
    const Instance thesis(problem.corners, problem.positions, options);
    const Instance with_model(problem.corners, problem.positions, options, random_model(problem.corners, 25, 50, 1.0, 2));
    const Assignment a = random_assignment(25, 10, 4);
    const ObjectiveValue x = evaluate(thesis, a), y = evaluate(with_model, a);
    EXPECT_EQ(x.f, y.f);
    EXPECT_EQ(y.searched, y.f);  // w3 = 0: F is f, though f3 is measured
    EXPECT_GT(y.f3, 0.0);
    SearchContext context;
    EXPECT_EQ(local_search_best(thesis, greedy_assignment(thesis), context).assignment,
              local_search_best(with_model, greedy_assignment(with_model), context).assignment);
}

}  // namespace
