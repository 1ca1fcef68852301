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

}  // namespace modescope
