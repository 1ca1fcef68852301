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

}  // namespace modescope
