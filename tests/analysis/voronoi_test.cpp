#include <catch2/catch.hpp>
#include <set>

#include "analysis/mode_table.h"
#include "analysis/neighborhood.h"
#include "analysis/voronoi/voronoi.h"

using namespace modescope;

namespace {
using Pairs = std::vector<std::pair<int, int>>;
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

TEST_CASE("Modes table: one row per edge of the rule, probabilities sum to 1", "[analysis]") {
  std::string text;
  for (int s = 0; s < 6; ++s) {
    const std::string f = std::to_string(s * 10) + " ";
    text += f + "1 " + std::to_string(0.4 * s) + " 0\n" + f + "2 " + std::to_string(6 - 0.4 * s) + " 0.5\n";
    text += f + "3 0 " + std::to_string(2 + 0.1 * s) + "\n";
    if (s >= 2) text += f + "4 20 20\n";
  }
  const Scene scene = ParseScene(text, "t.txt");
  const Predictor model(ModelOptions{}, 1);
  for (const char* rule_text : {"radius:4", "voronoi", "all"}) {
    INFO(rule_text);
    const Neighborhood rule = Neighborhood::Parse(rule_text);
    long expected = 0;
    for (int step = 0; step < scene.num_steps; ++step) {
      std::vector<Eigen::Vector2d> pos;
      for (const Presence& p : scene.present[step]) pos.push_back(scene.tracks[p.track].pos_m[p.index]);
      expected += static_cast<long>(NeighborPairs(rule, pos).size());
    }
    long rows = 0;
    std::set<std::tuple<int, int, int>> seen;
    ForEachModeRow(model, scene, &rule, RelationOptions{}, [&](const ModeRow& r) {
      ++rows;
      double sum = 0;
      for (float p : r.probs) sum += p;
      CHECK(sum == Approx(1.0).epsilon(1e-5));
      CHECK(seen.insert({r.frame, r.agent, r.neighbor}).second);
      CHECK(ParseModeCsv(ToCsv(r).substr(0, ToCsv(r).size() - 1), 3, "x").neighbor == r.neighbor);
    });
    CHECK(rows == expected);
    CHECK(rows > 0);
  }
}
