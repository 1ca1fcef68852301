#pragma once
// Which agents are an agent's neighbours at a step: the one neighbourhood type of modescope.
// The network builds its own edges for radius and all (model/internal/edges.cpp); the
// Voronoi rules need CGAL and are computed in analysis/neighborhood.h, then handed to
// the network as explicit pairs.
#include <string>

namespace modescope {

enum class NeighborhoodKind { kRadius, kAll, kVoronoi, kVoronoiRadius };

struct Neighborhood {
  NeighborhoodKind kind = NeighborhoodKind::kRadius;
  double radius_m = 4.0;  // radius and voronoi+radius; unused otherwise

  // "radius:4", "radius" (4 m), "all", "voronoi", "voronoi+radius:4"; throws UserError naming `option`.
  static Neighborhood Parse(const std::string& text, const std::string& option = "--neighborhood");
  // The same, limited to the rules the network computes itself (radius, all): a model's own rule.
  static Neighborhood ParseModelRule(const std::string& text, const std::string& option = "--neighborhood");
  // The text Parse reads back: "radius:4", "all", "voronoi", "voronoi+radius:4".
  std::string ToString() const;
  // radius or all: edges the network builds from positions alone.
  bool IsModelRule() const { return kind == NeighborhoodKind::kRadius || kind == NeighborhoodKind::kAll; }
  bool operator==(const Neighborhood& o) const {
    return kind == o.kind && (kind == NeighborhoodKind::kAll || kind == NeighborhoodKind::kVoronoi || radius_m == o.radius_m);
  }
  bool operator!=(const Neighborhood& o) const { return !(*this == o); }
};

}  // namespace modescope
