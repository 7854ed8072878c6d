// objective.cpp: eqs. 4.1, 4.3, 4.4 and f3 of docs/vap.md, term by term.
#include "vap/objective.h"

#include "vap/row_kernels.h"
#include "vap/thread_pool.h"

#include <algorithm>
#include <cassert>
#include <vector>

namespace seamless::vap {

double used_corner_radius(const Instance& instance, const Assignment& assignment) {
    double radius = 0;
    for (int32_t c : assignment) radius = std::max(radius, instance.corner_radius(c));
    return radius;
}

double pair_sum(const Instance& instance, const Assignment& assignment, ThreadPool* pool) {
    const int m = instance.vertex_count();
    assert(static_cast<int>(assignment.size()) == m);
    // Row sums, added in row order: the same total whichever thread summed which row. A row's pairs go in
    // blocks (their b, then their terms: sum_pair_terms).
    std::vector<double> rows(m, 0.0);
    constexpr int kPairBlock = 1024;
    const int parts = pool ? pool->size() : 1;
    std::vector<std::vector<double>> corner_rows(parts), distances(parts, std::vector<double>(kPairBlock));
    const auto sum_rows = [&](size_t begin, size_t end, int part) {
        std::vector<double>& b = distances[part];
        for (size_t i = begin; i < end; ++i) {
            const double* a_row = instance.corner_pair_row(assignment[i], corner_rows[part]);
            double sum = 0;
            for (int first = static_cast<int>(i) + 1; first < m; first += kPairBlock) {
                const int count = std::min(kPairBlock, m - first);
                for (int t = 0; t < count; ++t) b[t] = instance.vertex_pair(static_cast<int>(i), first + t);
                sum += sum_pair_terms(a_row, assignment.data() + first, b.data(), count);
            }
            rows[i] = sum;
        }
    };
    // Rows shrink with i: blocks of rows are taken from both ends in turn (0, last, 1, last - 1, ...), so
    // that each thread's contiguous part holds long and short rows alike.
    constexpr size_t kBlock = 64;
    const size_t blocks = (static_cast<size_t>(m) + kBlock - 1) / kBlock;
    const auto by_blocks = [&](size_t begin, size_t end, int part) {
        for (size_t v = begin; v < end; ++v) {
            const size_t b = v % 2 == 0 ? v / 2 : blocks - 1 - v / 2;
            sum_rows(b * kBlock, std::min<size_t>(m, (b + 1) * kBlock), part);
        }
    };
    if (pool && static_cast<size_t>(m) * m > (size_t(1) << 20))
        pool->parallel_for(blocks, by_blocks);
    else
        by_blocks(0, blocks, 0);
    double total = 0;
    for (double r : rows) total += r;
    return total;
}

ObjectiveValue evaluate(const Instance& instance, const Assignment& assignment, ThreadPool* pool) {
    const int m = instance.vertex_count();
    ObjectiveValue value;
    value.f1 = pair_sum(instance, assignment, pool);
    const double radius = used_corner_radius(instance, assignment);
    if (radius > 0) {
        double snap = 0;
        for (int i = 0; i < m; ++i) snap += instance.snap_distance(i, assignment[i]);
        value.f2 = snap / radius;
    }
    value.f = instance.pair_weight() * value.f1 + instance.snap_weight() * value.f2;
    if (instance.coverage()) {
        const Coverage::Value fidelity = Coverage::evaluate(*instance.coverage(), assignment, instance.uncovered_budget());
        value.f3 = fidelity.f3, value.f4 = fidelity.f4;
    }
    value.searched = value.f + instance.w3() * (value.f3 + kCoverGuardWeight * value.f4);
    return value;
}

}  // namespace seamless::vap
