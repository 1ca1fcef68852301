#include "analysis/voronoi/voronoi.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <map>

namespace modescope {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
}  // namespace

std::vector<std::pair<int, int>> VoronoiNeighbors(const std::vector<Eigen::Vector2d>& pts, double max_distance_m) {
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(pts.size());
  if (n < 2) return pairs;
  Delaunay dt;
  std::vector<int> rep(n);  // the vertex (first point index) each point landed on
  for (int i = 0; i < n; ++i) {
    const size_t before = dt.number_of_vertices();
    auto v = dt.insert(Delaunay::Point(pts[i].x(), pts[i].y()));
    if (dt.number_of_vertices() > before) v->info() = i;  // a new vertex; a coincident point reuses the old one
    rep[i] = v->info();
  }
  std::vector<std::vector<int>> members(n);  // first index -> all coincident indices
  for (int i = 0; i < n; ++i) members[rep[i]].push_back(i);
  std::vector<std::pair<int, int>> base;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const int a = e->first->vertex(Delaunay::cw(e->second))->info();
    const int b = e->first->vertex(Delaunay::ccw(e->second))->info();
    base.push_back({a, b});
  }
  auto keep = [&](int i, int j) { return max_distance_m <= 0 || (pts[i] - pts[j]).norm() < max_distance_m; };
  for (const auto& [a, b] : base) {
    for (int i : members[a])
      for (int j : members[b])
        if (keep(i, j)) {
          pairs.push_back({i, j});
          pairs.push_back({j, i});
        }
  }
  for (int r = 0; r < n; ++r) {
    for (int i : members[r])
      for (int j : members[r])
        if (i != j && keep(i, j)) pairs.push_back({i, j});
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

namespace {

// Keeps the part of the convex polygon nearer to p than to q (Sutherland-Hodgman
// against the bisector). Written by hand: CGAL's polygon Boolean operations
// would need exact constructions for what is one half-plane cut.
std::vector<Eigen::Vector2d> CutByBisector(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p,
                                           const Eigen::Vector2d& q) {
  const Eigen::Vector2d n = q - p, mid = 0.5 * (p + q);
  auto side = [&](const Eigen::Vector2d& x) { return n.dot(x - mid); };  // <= 0: p's side
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double sa = side(a), sb = side(b);
    if (sa <= 0) out.push_back(a);
    if ((sa < 0 && sb > 0) || (sa > 0 && sb < 0)) out.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  return out;
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> VoronoiCells(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& lo,
                                                       const Eigen::Vector2d& hi) {
  const std::vector<Eigen::Vector2d> box = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  std::vector<std::vector<Eigen::Vector2d>> cells(pts.size(), box);
  // A cell is cut only by the bisectors of its Delaunay neighbours: the others cannot reach it.
  for (const auto& [i, j] : VoronoiNeighbors(pts)) {
    if ((pts[i] - pts[j]).squaredNorm() > 0) cells[i] = CutByBisector(cells[i], pts[i], pts[j]);
  }
  for (size_t i = 0; i < pts.size(); ++i) {
    const bool inside = (pts[i].array() >= lo.array()).all() && (pts[i].array() <= hi.array()).all();
    if (!inside || cells[i].size() < 3) cells[i].clear();
  }
  return cells;
}

}  // namespace modescope
