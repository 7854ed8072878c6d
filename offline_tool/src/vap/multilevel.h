// multilevel.h: the coarse-to-fine start of LS best improvement (docs/vap.md, "The multilevel start").
// The mesh's vertices are split into clusters of equal counts by median cuts in view coordinates (so that
// each coarse vertex stands for as many fine ones, wherever the mesh is dense); the clusters' representatives and the
// triangles between distinct clusters make a coarser instance with the same corners, weights and image.
// Its local optimum, each fine vertex given its cluster's corner, starts the search one level finer.
#pragma once

#include "vap/instance.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace seamless::vap {

// Each coarser level has about 1 / kMultilevelRatio of the vertices of the one above.
constexpr int kMultilevelRatio = 4;

// Whether ls-best takes the multilevel start on a mesh of `vertices` vertices: from `min_vertices`, and where
// its first coarser level keeps at least as many vertices as the image has corners. With fewer than
// kMultilevelRatio vertices a corner (a map: about two), greedy gives most vertices a corner of their own
// and is near the optimum, while a cluster's vertices share one: the coarse start does not reach greedy's F
// there, and its levels would only cost time. Below that first level, levels are made as before, down to
// min_vertices, even with fewer vertices than corners.
inline bool takes_multilevel_start(int64_t vertices, int64_t corners, int64_t min_vertices) {
    return vertices >= min_vertices && vertices / kMultilevelRatio >= corners;
}

struct CoarseLevel {
    // The representatives (the member nearest its cluster's mean, ties to the lowest index) in view
    // coordinates under the identity view, the clusters' triangles and the fine instance's options.
    std::unique_ptr<Instance> instance;
    std::vector<int32_t> cluster;  // fine vertex -> its cluster, the coarse vertex
};

// `fine` clustered into `target_vertices` clusters of floor or ceil(m / target_vertices) vertices. Empty
// when `fine` has no coverage model (no triangles), when clustering leaves as many vertices, or when the
// coarse instance is degenerate.
std::optional<CoarseLevel> coarsen(const Instance& fine, int target_vertices);

// The fine assignment: each vertex takes its cluster's corner.
Assignment prolong(const CoarseLevel& level, const Assignment& coarse);

}  // namespace seamless::vap
