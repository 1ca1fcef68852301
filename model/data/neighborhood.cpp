#include "model/data/neighborhood.h"

#include <cstdio>

#include "base/user_error.h"

namespace modescope {

namespace {

// "radius:METRES" -> METRES > 0, or nothing.
bool ParseRadius(const std::string& text, double* radius_m) {
  if (text == "radius") return true;  // the default 4 m
  if (text.rfind("radius:", 0) != 0) return false;
  try {
    size_t used = 0;
    const double r = std::stod(text.substr(7), &used);
    if (used != text.size() - 7 || !(r > 0)) return false;
    *radius_m = r;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

Neighborhood Neighborhood::Parse(const std::string& text, const std::string& option) {
  Neighborhood n;
  if (text == "all") {
    n.kind = NeighborhoodKind::kAll;
    return n;
  }
  if (text == "voronoi") {
    n.kind = NeighborhoodKind::kVoronoi;
    return n;
  }
  if (text.rfind("voronoi+", 0) == 0) {
    n.kind = NeighborhoodKind::kVoronoiRadius;
    if (ParseRadius(text.substr(8), &n.radius_m)) return n;
    throw UserError(option + ": expected voronoi+radius:METRES, got \"" + text + "\"");
  }
  if (ParseRadius(text, &n.radius_m)) return n;
  throw UserError(option + ": expected radius:METRES, all, voronoi or voronoi+radius:METRES, got \"" + text + "\"");
}

Neighborhood Neighborhood::ParseModelRule(const std::string& text, const std::string& option) {
  const Neighborhood n = Parse(text, option);
  CheckUser(n.IsModelRule(), option + ": a model's own rule is radius:METRES or all, got \"" + text +
                                 "\" (the Voronoi rules are for modes, stats and agree --neighborhood)");
  return n;
}

std::string Neighborhood::ToString() const {
  char buf[48];
  switch (kind) {
    case NeighborhoodKind::kAll: return "all";
    case NeighborhoodKind::kVoronoi: return "voronoi";
    case NeighborhoodKind::kRadius: std::snprintf(buf, sizeof buf, "radius:%g", radius_m); break;
    case NeighborhoodKind::kVoronoiRadius: std::snprintf(buf, sizeof buf, "voronoi+radius:%g", radius_m); break;
  }
  return buf;
}

}  // namespace modescope
