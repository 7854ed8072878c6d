// objective.h: the goal function of shared/spec/vap.md (eqs. 4.1, 4.3, 4.4), evaluated from scratch. This
// O(m^2) evaluation is the oracle every incremental evaluator is tested against.
#pragma once

#include "vap/instance.h"

namespace seamless::vap {

struct ObjectiveValue {
    double f1 = 0;  // eq. 4.1, the raw sum over i < j, in [0, m(m-1)/2]
    double f2 = 0;  // eq. 4.3, the raw sum, in [0, m]
    double f = 0;   // eq. 4.4, in [0, 1]
};

// `assignment` must hold vertex_count() entries in [0, corner_count()).
ObjectiveValue evaluate(const Instance& instance, const Assignment& assignment);

// R of eq. 4.3: the largest |g(c_{A_k}) - v_l|^2 over the used corners.
double used_corner_radius(const Instance& instance, const Assignment& assignment);

}  // namespace seamless::vap
