// random_instance.h: random VAP instances for property tests (corners in a 200 x 150 image, vertices in
// a unit box), reproducible from a seed.
#pragma once

#include "vap/instance.h"

#include <random>
#include <vector>

namespace seamless::testing {

struct RandomProblem {
    std::vector<double> corners, positions;
};

inline RandomProblem random_problem(int m, int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> px(0, 200), py(0, 150), unit(-1, 1);
    RandomProblem p;
    for (int c = 0; c < n; ++c) p.corners.insert(p.corners.end(), {px(rng), py(rng)});
    for (int i = 0; i < m; ++i) p.positions.insert(p.positions.end(), {unit(rng), unit(rng), 0.5 * unit(rng)});
    return p;
}

inline vap::Assignment random_assignment(int m, int n, unsigned seed) {
    std::mt19937 rng(seed);
    vap::Assignment a(m);
    for (int& c : a) c = static_cast<int>(rng() % static_cast<unsigned>(n));
    return a;
}

}  // namespace seamless::testing
