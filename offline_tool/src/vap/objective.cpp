// objective.cpp: eqs. 4.1, 4.3, 4.4 of vap.md and f3 of docs/vap.md, term by term.
#include "vap/objective.h"

#include <algorithm>
#include <cassert>

namespace seamless::vap {

double used_corner_radius(const Instance& instance, const Assignment& assignment) {
    double radius = 0;
    for (int32_t c : assignment) radius = std::max(radius, instance.corner_radius(c));
    return radius;
}

ObjectiveValue evaluate(const Instance& instance, const Assignment& assignment) {
    const int m = instance.vertex_count();
    assert(static_cast<int>(assignment.size()) == m);
    ObjectiveValue value;
    std::vector<double> scratch;
    for (int i = 0; i < m; ++i) {
        const double* row = instance.corner_pair_row(assignment[i], scratch);
        double sum = 0;
        for (int j = i + 1; j < m; ++j) sum += pair_term(row[assignment[j]], instance.vertex_pair(i, j));
        value.f1 += sum;
    }
    const double radius = used_corner_radius(instance, assignment);
    if (radius > 0) {
        double snap = 0;
        for (int i = 0; i < m; ++i) snap += instance.snap_distance(i, assignment[i]);
        value.f2 = snap / radius;
    }
    value.f = instance.pair_weight() * value.f1 + instance.snap_weight() * value.f2;
    if (instance.coverage()) value.f3 = Coverage::evaluate(*instance.coverage(), assignment);
    value.searched = value.f + instance.w3() * value.f3;
    return value;
}

}  // namespace seamless::vap
