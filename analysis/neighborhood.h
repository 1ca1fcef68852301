#pragma once
// The neighbour pairs of a rule (model/data/neighborhood.h) at one step, Voronoi rules included
// (CGAL, analysis/voronoi/): what analysis hands the network as explicit edges.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "model/data/neighborhood.h"

namespace modescope {

// The ordered pairs (i, j), i != j, that the rule makes neighbours.
std::vector<std::pair<int, int>> NeighborPairs(const Neighborhood& rule, const std::vector<Eigen::Vector2d>& pos_m);

}  // namespace modescope
