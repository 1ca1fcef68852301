#pragma once
// Neighbourhood rules for per-frame modes: the model's own (radius, all) and
// the Voronoi rules that need CGAL (voronoi, voronoi+radius:R).
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace modescope {

struct Neighborhood {
  std::string kind = "radius";  // radius | all | voronoi | voronoi+radius
  double radius_m = 4.0;
  // "radius:4", "all", "voronoi", "voronoi+radius:4"; throws UserError naming --neighborhood.
  static Neighborhood Parse(const std::string& text);
  std::string ToString() const;
};

// The ordered pairs (i, j), i != j, that the rule makes neighbours.
std::vector<std::pair<int, int>> NeighborPairs(const Neighborhood& rule, const std::vector<Eigen::Vector2d>& pos_m);

}  // namespace modescope
