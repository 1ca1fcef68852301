#include "analysis/neighborhood.h"

#include <cstdio>

#include "analysis/voronoi/voronoi.h"
#include "model/model_options.h"
#include "model/user_error.h"

namespace modescope {

Neighborhood Neighborhood::Parse(const std::string& text) {
  Neighborhood n;
  if (text == "voronoi") {
    n.kind = "voronoi";
    n.radius_m = 0;
    return n;
  }
  if (text.rfind("voronoi+", 0) == 0) {
    const NeighborhoodRule r = NeighborhoodRule::Parse(text.substr(8));
    CheckUser(r.kind == "radius", "--neighborhood: expected voronoi+radius:METRES, got \"" + text + "\"");
    n.kind = "voronoi+radius";
    n.radius_m = r.radius_m;
    return n;
  }
  try {
    const NeighborhoodRule r = NeighborhoodRule::Parse(text);
    n.kind = r.kind;
    n.radius_m = r.radius_m;
  } catch (const UserError&) {
    throw UserError("--neighborhood: expected radius:METRES, all, voronoi or voronoi+radius:METRES, got \"" + text + "\"");
  }
  return n;
}

std::string Neighborhood::ToString() const {
  char buf[48];
  if (kind == "all" || kind == "voronoi") return kind;
  std::snprintf(buf, sizeof buf, "%s:%g", kind.c_str(), radius_m);
  return buf;
}

std::vector<std::pair<int, int>> NeighborPairs(const Neighborhood& rule, const std::vector<Eigen::Vector2d>& pos) {
  if (rule.kind == "voronoi") return VoronoiNeighbors(pos);
  if (rule.kind == "voronoi+radius") return VoronoiNeighbors(pos, rule.radius_m);
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(pos.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && (rule.kind == "all" || (pos[i] - pos[j]).norm() < rule.radius_m)) pairs.push_back({i, j});
  return pairs;
}

}  // namespace modescope
