// assignment.h: a solution of the VAP (docs/vap.md, "A solution"): A_i, the corner of vertex i, for every
// vertex, each in [0, n).
#pragma once

#include <cstdint>
#include <vector>

namespace seamless::vap {

using Assignment = std::vector<int32_t>;

}  // namespace seamless::vap
