#pragma once
// Voronoi neighbours of a point set: the pairs joined by an edge of the
// Delaunay triangulation (CGAL). Kept in its own target because CGAL adds
// -frounding-math to whatever links it.
#include <Eigen/Core>
#include <utility>
#include <vector>

namespace modescope {

// Ordered pairs (i, j) and (j, i) of Delaunay-adjacent points; with
// max_distance_m > 0 only pairs closer than that. Coincident points are
// neighbours of each other and share the neighbours of the first of them.
std::vector<std::pair<int, int>> VoronoiNeighbors(const std::vector<Eigen::Vector2d>& pts, double max_distance_m = 0);

// The Voronoi cell of each point inside the box [lo, hi], as a convex polygon
// (counter-clockwise corners; empty for a point outside the box). Coincident
// points share one cell.
std::vector<std::vector<Eigen::Vector2d>> VoronoiCells(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& lo,
                                                       const Eigen::Vector2d& hi);

}  // namespace modescope
