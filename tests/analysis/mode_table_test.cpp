// The per-edge modes table: one row per edge of each neighbourhood rule.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "analysis/mode_effects.h"
#include "analysis/mode_table.h"
#include "analysis/neighborhood.h"
#include "tests/test_util.h"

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

TEST_CASE("Modes table: effect_m is the edge's own effect of `effects`, and by hand the neighbour moved out of the "
          "rule; blank where no window of the model's length ends", "[analysis]") {
  // Two walkers meeting head-on over 26 steps: windows (8 + 12 steps) end their observation at
  // steps 7 to 13.
  std::string text;
  for (int s = 0; s < 26; ++s) {
    const std::string f = std::to_string(s * 10) + " ";
    text += f + "1 " + std::to_string(0.4 * s) + " 0\n" + f + "2 " + std::to_string(9 - 0.4 * s) + " 0.4\n";
  }
  test::TempDir dir;
  const std::string data = dir.Path("walk.txt"), ckpt = dir.Path("m.pt");
  { std::ofstream(data) << text; }
  ModelOptions o;
  Predictor(o, 4).Save(ckpt);
  const Predictor model = Predictor::Load(ckpt);
  const Scene scene = LoadScene(data, SceneOptions{});
  ModeSource source;
  source.model_path = ckpt;
  std::vector<ModeRow> rows;
  StreamModeRows(data, source, RelationOptions{}, SceneOptions{}, [](int) {}, [&](const ModeRow& r) { rows.push_back(r); });
  std::map<std::tuple<int, int, int>, double> own;
  ForEachEffectRowOfScene(model, scene, EffectsOptions{},
                          [&](const EffectRow& r) { own[{r.step, r.agent, r.neighbor}] = r.effect[o.modes].final_m; });
  REQUIRE(!own.empty());
  long with_effect = 0;
  for (const ModeRow& r : rows) {
    INFO("step " << r.step << ", " << r.agent << " -> " << r.neighbor);
    const auto it = own.find({r.step, r.agent, r.neighbor});
    if (it == own.end()) {
      CHECK(std::isnan(r.effect_m));
      CHECK((r.step < o.window.obs_steps - 1 || r.step > 25 - o.window.pred_steps));
      continue;
    }
    ++with_effect;
    CHECK(r.effect_m == it->second);
    // By hand: the agent's single forecast with the neighbour, and with the neighbour 100 m away.
    const Window w = WindowEndingObservationAt(scene, r.frame, o.window);
    Window apart = w;
    const int n = w.ped_ids[0] == r.neighbor ? 0 : 1, a = 1 - n;
    for (int t = 0; t < w.num_steps; ++t) apart.pos_m[(n * w.num_steps + t) * 2] += 100;
    const Futures near = model.Sample({&w}, 1, 1)[0], far = model.Sample({&apart}, 1, 1)[0];
    const int last = o.window.pred_steps - 1;
    const double dx = near.MostLikely(a, last, 0) - far.MostLikely(a, last, 0);
    const double dy = near.MostLikely(a, last, 1) - far.MostLikely(a, last, 1);
    CHECK(r.effect_m == Approx(std::hypot(dx, dy)).margin(1e-5));
    // The CSV round trip keeps it to its five digits.
    const std::string line = ToCsv(r);
    CHECK(ParseModeCsv(line.substr(0, line.size() - 1), o.modes, "x").effect_m == Approx(r.effect_m).margin(5e-6));
  }
  CHECK(with_effect == static_cast<long>(own.size()));
  CHECK(with_effect >= 8);
  // A damaged effect_m is one clear line; a blank one is no effect.
  const ModeRow some = rows.front();
  std::string line = ToCsv(some);
  line.pop_back();
  const size_t interaction_end = line.rfind(',');
  CHECK_THROWS_WITH(ParseModeCsv(line.substr(0, interaction_end) + ",abc", o.modes, "m.csv:2"),
                    Catch::Contains("m.csv:2: expected a distance in metres or a blank in the effect_m column"));
  CHECK_THROWS_WITH(ParseModeCsv(line.substr(0, interaction_end) + ",-0.1", o.modes, "m.csv:2"),
                    Catch::Contains("effect_m"));
  CHECK(std::isnan(ParseModeCsv(line.substr(0, interaction_end) + ",", o.modes, "m.csv:2").effect_m));
  // Step and pedestrian ids beyond what the effect key holds are refused, not folded onto others.
  OwnEffects keys;
  CHECK_THROWS_WITH(keys.Add(1 << 21, 1, 2, 0.1), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(keys.Add(3, -1, 2, 0.1), Catch::Contains("out of range"));
  keys.Add((1 << 21) - 1, (1 << 21) - 1, 0, 0.25);
  CHECK(keys.At((1 << 21) - 1, (1 << 21) - 1, 0) == 0.25);
  CHECK(std::isnan(keys.At(0, 0, 0)));
  // Asked not to, the table leaves the column blank.
  source.effects = false;
  StreamModeRows(data, source, RelationOptions{}, SceneOptions{}, [](int) {}, [&](const ModeRow& r) {
    CHECK(std::isnan(r.effect_m));
  });
}
