#include "analysis/neighborhood.h"

#include "analysis/voronoi/voronoi.h"

namespace modescope {

std::vector<std::pair<int, int>> NeighborPairs(const Neighborhood& rule, const std::vector<Eigen::Vector2d>& pos) {
  if (rule.kind == NeighborhoodKind::kVoronoi) return VoronoiNeighbors(pos);
  if (rule.kind == NeighborhoodKind::kVoronoiRadius) return VoronoiNeighbors(pos, rule.radius_m);
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(pos.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && (rule.kind == NeighborhoodKind::kAll || (pos[i] - pos[j]).norm() < rule.radius_m)) pairs.push_back({i, j});
  return pairs;
}

}  // namespace modescope
