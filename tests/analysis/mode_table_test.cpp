// The per-edge modes table: one row per edge of each neighbourhood rule.
#include <catch2/catch.hpp>
#include <set>

#include "analysis/mode_table.h"
#include "analysis/neighborhood.h"

using namespace modescope;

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
      const ModeRow back = ParseModeCsv(ToCsv(r).substr(0, ToCsv(r).size() - 1), 3, "x");
      CHECK(back.neighbor == r.neighbor);
      CHECK(back.step == r.step);
      CHECK(back.frame == r.frame);
      CHECK(back.rel.scenario == r.rel.scenario);
    });
    CHECK(rows == expected);
    CHECK(rows > 0);
  }
}
