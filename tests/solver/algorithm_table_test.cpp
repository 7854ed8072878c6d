// The algorithm table (vap/algorithm_table.h): one entry per algorithm, each named once, each entry point
// running the algorithm it names and reporting that name, which is what --algo, the report and the .seam
// META store.
#include "random_instance.h"
#include "vap/algorithm_table.h"
#include "vap/thread_pool.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

using namespace seamless::vap;

TEST(AlgorithmTable, NamesAreUniqueAndFindable) {
    std::set<std::string> names;
    for (const AlgorithmEntry& entry : algorithm_table()) {
        EXPECT_TRUE(names.insert(entry.name).second) << entry.name << " appears twice";
        EXPECT_EQ(find_algorithm(entry.name), &entry);
        EXPECT_STREQ(algorithm_name(entry.id), entry.name);
        EXPECT_LE(std::string(entry.name).size(), 16u) << "the .seam META keeps 16 characters";
    }
    EXPECT_EQ(names.size(), 5u);
    EXPECT_EQ(find_algorithm("all"), nullptr);
    EXPECT_EQ(find_algorithm("LS-BEST"), nullptr);
    for (const std::string& name : default_algorithm_names()) EXPECT_NE(find_algorithm(name), nullptr) << name;
}

TEST(AlgorithmTable, EachEntryRunsTheAlgorithmItNames) {
    const auto problem = seamless::testing::random_problem(30, 8, 5);
    const Instance instance(problem.corners, problem.positions, InstanceOptions{});
    const Assignment start = greedy_assignment(instance);
    const double start_f = evaluate(instance, start).f;
    ThreadPool pool(1);
    SearchContext context;
    context.pool = &pool;
    context.seed = 3;
    for (const AlgorithmEntry& entry : algorithm_table()) {
        const SearchResult result = entry.run(instance, start, context, AlgorithmOptions{});
        EXPECT_EQ(result.algorithm, entry.name);
        EXPECT_LE(result.value.f, start_f + 1e-12) << entry.name << " is worse than its start";
        EXPECT_EQ(result.assignment.size(), start.size());
        if (!entry.searches) {
            EXPECT_EQ(result.assignment, start) << entry.name << " is the greedy construction";
        }
    }
}

}  // namespace
