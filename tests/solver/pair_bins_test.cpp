// PairBins (pair_bins.h) against summing pair_term pair by pair, on values chosen to hit its edge cases:
// b = 0, a = 0, b equal to a slot's value, values that share a cell, values below its first octave and a
// b rounded above 1; and the binned gain-table build against full re-evaluation.
#include "random_instance.h"
#include "vap/evaluator.h"
#include "vap/instance.h"
#include "vap/pair_bins.h"
#include "vap/row_kernels.h"
#include "vap/thread_pool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace seamless::vap;
using seamless::testing::random_assignment;
using seamless::testing::random_problem;

namespace {

TEST(PairBins, EverySlotsSumIsThePairTermsSum) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int corners : {2, 5, 17, 40}) {
        // a(c, l): symmetric, 0 on the diagonal, some values repeated, some crowded into one cell.
        std::vector<double> a(static_cast<size_t>(corners) * corners, 0.0);
        for (int l = 0; l < corners; ++l)
            for (int c = l + 1; c < corners; ++c) {
                double value = unit(rng);
                if (c % 3 == 0) value = a[static_cast<size_t>(l) * corners + c - 1];  // a repeat
                if (c % 4 == 1) value = 0.25 * (1 + 1e-9 * c);                     // one cell, many values
                if (c % 5 == 2) value = 1e-9 * c;                                  // below the octaves
                a[static_cast<size_t>(l) * corners + c] = a[static_cast<size_t>(c) * corners + l] = value;
            }
        PairBins bins;
        bins.prepare(a.data(), corners, corners + 1);
        const int pairs = 3000;
        std::vector<double> b(pairs), inverse(pairs);
        std::vector<int32_t> group(pairs), group_size(corners, 0);
        const int skip = 17;
        for (int j = 0; j < pairs; ++j) {
            group[j] = static_cast<int32_t>(rng() % corners);
            const int kind = static_cast<int>(rng() % 6);
            if (kind == 0) {
                b[j] = 0;
            } else if (kind == 1) {  // exactly a slot's value
                b[j] = a[static_cast<size_t>(group[j]) * corners + rng() % corners];
            } else if (kind == 2) {
                b[j] = 1.0 + 1e-15;
            } else {
                b[j] = unit(rng) * unit(rng);
            }
            if (j != skip) ++group_size[group[j]];
        }
        inverses(b.data(), inverse.data(), pairs);
        std::vector<int32_t> slots;  // every corner, one twice, and the others again in a second row
        for (int c = corners; c-- > 0;) slots.push_back(c);
        slots.push_back(0);
        bins.begin_row(slots.data(), static_cast<int>(slots.size()));
        bins.add(b.data(), inverse.data(), group.data(), 1000, skip);  // in two calls, as the build's blocks
        bins.add(b.data() + 1000, inverse.data() + 1000, group.data() + 1000, pairs - 1000, -1);
        const auto expect_sums = [&](const std::vector<int32_t>& row_slots, const char* row) {
            std::vector<double> sums(row_slots.size(), 0.0);
            bins.finish(group_size.data(), sums.data());
            for (size_t s = 0; s < row_slots.size(); ++s) {
                double expected = 0;
                for (int j = 0; j < pairs; ++j)
                    if (j != skip) expected += pair_term(a[static_cast<size_t>(group[j]) * corners + row_slots[s]], b[j]);
                EXPECT_NEAR(sums[s], expected, 1e-9 * std::max(1.0, expected)) << corners << " corners, " << row << " row, slot " << s;
            }
        };
        expect_sums(slots, "first");
        // The next row: other slots (every third corner), the same pairs; finish() cleared the bins.
        std::vector<int32_t> fewer;
        for (int c = 1; c < corners; c += 3) fewer.push_back(c);
        bins.begin_row(fewer.data(), static_cast<int>(fewer.size()));
        bins.add(b.data(), inverse.data(), group.data(), pairs, skip);
        expect_sums(fewer, "second");
        // A row of no pairs sums to 0.
        std::vector<int32_t> none(corners, 0);
        std::vector<double> empty(fewer.size(), 0.0);
        bins.finish(none.data(), empty.data());
        for (double value : empty) EXPECT_EQ(value, 0.0);
    }
}

// Rows long enough for the binned build (PairBins::pays), with the full neighbourhood and with candidate
// lists, and vertices that share a position (b = 0): every move's delta against full re-evaluation, and the
// same bits with one, two and three threads.
TEST(PairBins, TheBinnedTableGivesEveryMovesDelta) {
    for (int candidates : {0, 4}) {
        auto problem = random_problem(900, 7, 31u + candidates);
        for (int i = 0; i < 40; ++i)  // vertex 2i + 1 where vertex 2i is
            for (int axis = 0; axis < 3; ++axis) problem.positions[3 * (2 * i + 1) + axis] = problem.positions[3 * (2 * i) + axis];
        InstanceOptions options;
        options.candidates = candidates;
        const Instance instance(problem.corners, problem.positions, options);
        ASSERT_TRUE(PairBins::pays(instance.corner_count(), candidates ? candidates + 1 : 7, 899));
        ThreadPool pool(2), one(1), three(3);
        Assignment current = random_assignment(900, 7, 5u + candidates);
        auto table = make_evaluator(EvaluatorKind::GainTable, instance, current, &pool);
        auto alone = make_evaluator(EvaluatorKind::GainTable, instance, current, &one);
        auto split = make_evaluator(EvaluatorKind::GainTable, instance, current, &three);
        EXPECT_EQ(table->objective(), alone->objective());  // bit for bit, whatever the thread count
        EXPECT_EQ(table->objective(), split->objective());
        const double f = evaluate(instance, current).f;
        EXPECT_NEAR(table->objective(), f, 1e-12 * f);
        std::mt19937 rng(3);
        for (int step = 0; step < 60; ++step) {
            const int i = step < 20 ? step : static_cast<int>(rng() % 900);  // the first rows hold the b = 0 pairs
            const int32_t* cand = instance.candidates(i);
            const int q = cand[rng() % instance.candidate_count()];
            if (q == current[i]) continue;
            Assignment proposed = current;
            proposed[i] = q;
            const double delta = table->delta(i, q);
            EXPECT_NEAR(delta, evaluate(instance, proposed).f - f, 1e-12) << "vertex " << i << ", corner " << q;
            EXPECT_EQ(delta, alone->delta(i, q));
            EXPECT_EQ(delta, split->delta(i, q));
        }
    }
}

}  // namespace
