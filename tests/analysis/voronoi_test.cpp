#include <catch2/catch.hpp>
#include <set>

#include "analysis/neighborhood.h"
#include "analysis/voronoi/voronoi.h"

using namespace modescope;

namespace {
using Pairs = std::vector<std::pair<int, int>>;
}

namespace {
double Area(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}
}  // namespace

TEST_CASE("Voronoi: cells of a known point set are exact and tile the box", "[analysis]") {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}};
  const auto cells = VoronoiCells(square, {-1, -1}, {2, 2});
  REQUIRE(cells.size() == 5);
  // The centre's cell is the diamond through the edge midpoints: area 0.5, counter-clockwise.
  CHECK(cells[4].size() == 4);
  CHECK(Area(cells[4]) == Approx(0.5));
  for (const auto& v : cells[4]) CHECK(std::abs(v.x() - 0.5) + std::abs(v.y() - 0.5) == Approx(0.5));
  // Each corner keeps its 3 x 3 quadrant of the box less half the diamond's share: (9 - 0.5) / 4.
  double total = 0;
  for (const auto& c : cells) total += Area(c);
  CHECK(total == Approx(9.0));
  for (int i = 0; i < 4; ++i) CHECK(Area(cells[i]) == Approx(8.5 / 4));
  // Every corner of a cell is no nearer to another point than to its own.
  for (size_t i = 0; i < cells.size(); ++i) {
    for (const auto& v : cells[i]) {
      for (const auto& p : square) CHECK((v - square[i]).norm() <= (v - p).norm() + 1e-9);
    }
  }
  // A point outside the box has no cell; one point alone owns the whole box.
  CHECK(VoronoiCells({{5, 5}, {0, 0}}, {-1, -1}, {2, 2})[0].empty());
  CHECK(Area(VoronoiCells({{0.3, 0.2}}, {-1, -1}, {2, 2})[0]) == Approx(9.0));
}

TEST_CASE("Voronoi: neighbours of small known point sets are exact", "[analysis]") {
  // A unit square with its centre: the centre touches every corner, corners touch
  // their two side neighbours, the diagonals are cut by the centre.
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}};
  Pairs expected;
  for (auto [a, b] : Pairs{{0, 1}, {0, 2}, {1, 3}, {2, 3}, {0, 4}, {1, 4}, {2, 4}, {3, 4}}) {
    expected.push_back({a, b});
    expected.push_back({b, a});
  }
  std::sort(expected.begin(), expected.end());
  CHECK(VoronoiNeighbors(square) == expected);
  // Cut at 0.8 m: only the spokes (0.707 m) remain.
  const Pairs spokes = VoronoiNeighbors(square, 0.8);
  CHECK(spokes.size() == 8);
  for (auto [a, b] : spokes) CHECK((a == 4 || b == 4));
  // Collinear points: each touches only the next one.
  CHECK(VoronoiNeighbors({{0, 0}, {2, 0}, {1, 0}}) == Pairs{{0, 2}, {1, 2}, {2, 0}, {2, 1}});
  // Coincident points are neighbours and share neighbours.
  const Pairs twin = VoronoiNeighbors({{0, 0}, {0, 0}, {3, 0}});
  CHECK(twin == Pairs{{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}});
  CHECK(VoronoiNeighbors({{1, 1}}).empty());
  CHECK(Neighborhood::Parse("voronoi+radius:3").ToString() == "voronoi+radius:3");
  CHECK_THROWS_WITH(Neighborhood::Parse("delaunay"), Catch::Contains("--neighborhood"));
}
