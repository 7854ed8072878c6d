// objective.h: the goal function of docs/vap.md (the thesis' eqs. 4.1, 4.3, 4.4 and the fidelity term f3),
// evaluated from scratch. This O(m^2) evaluation is the oracle every incremental evaluator is tested against.
#pragma once

#include "vap/instance.h"

namespace seamless::vap {

struct ObjectiveValue {
    double f1 = 0;  // eq. 4.1, the raw sum over i < j, in [0, m(m-1)/2]
    double f2 = 0;  // eq. 4.3, the raw sum, in [0, m]
    double f = 0;   // eq. 4.4, in [0, 1]: the thesis' objective
    double f3 = 0;  // docs/vap.md: 1 - IoU of the flat state's coverage and the foreground; 0 without a model
    double f4 = 0;  // docs/vap.md: the foreground uncovered beyond the greedy start's, over |F| (coverage.h)
    double searched = 0;  // F = f + w3 (f3 + kCoverGuardWeight f4), what the searches minimise (= f when w3 = 0)
};

class ThreadPool;

// `assignment` must hold vertex_count() entries in [0, corner_count()). `pool` (optional) splits the
// O(m^2) sum of eq. 4.1; the result is the same bit for bit whatever the number of threads.
ObjectiveValue evaluate(const Instance& instance, const Assignment& assignment, ThreadPool* pool = nullptr);
// The raw sum of eq. 4.1 alone (ObjectiveValue::f1).
double pair_sum(const Instance& instance, const Assignment& assignment, ThreadPool* pool = nullptr);

// R of eq. 4.3: the largest |g(c_{A_k}) - v_l|^2 over the used corners.
double used_corner_radius(const Instance& instance, const Assignment& assignment);

}  // namespace seamless::vap
