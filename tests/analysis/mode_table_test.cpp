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

namespace {

// A row as `modes` writes it in CSV, without its newline (the parser takes lines without one).
std::string Line(const ModeRow& r, int modes) {
  std::string line = CsvLine(ModeTableColumns(modes), r);
  line.pop_back();
  return line;
}

ModeRow SomeRow() {
  ModeRow r;
  r.scene = "crowds_zara01";
  r.step = 80;
  r.frame = 800;
  r.agent = 17;
  r.neighbor = 18;
  r.probs = {0.1f, 0.2f, 0.7f};
  r.mode = 2;
  r.rel.distance_m = 1.25;
  r.rel.rel_speed_mps = 0.4;
  r.rel.direction = Direction::kCrossing;
  r.rel.position = Position::kFront;
  r.rel.approaching = true;
  r.rel.scenario = Scenario::kB;
  r.interaction = -1;
  return r;
}

}  // namespace

TEST_CASE("Modes table: the one list of columns gives the header, CSV, JSON lines and the reader, written out by "
          "hand here", "[analysis]") {
  const ColumnTable<ModeRow> columns = ModeTableColumns(3);
  CHECK(CsvHeader(columns) ==
        "scene,step,frame,agent,neighbor,p1,p2,p3,mode,distance_m,rel_speed_mps,direction,position,approach,scenario,"
        "interaction,effect_m\n");
  CHECK(CsvHeader(ModeTableColumns(2, true)) ==
        "scene,step,frame,agent,neighbor,p1,p2,mode,distance_m,rel_speed_mps,direction,position,approach,scenario,"
        "interaction,effect_m,consensus_mode,agreement\n");
  ModeRow r = SomeRow();
  // No effect: a blank CSV cell and a JSON null; modes 1-based.
  CHECK(CsvLine(columns, r) == "crowds_zara01,80,800,17,18,0.10000,0.20000,0.70000,3,1.2500,0.4000,crossing,front,"
                               "approaching,B,-,\n");
  CHECK(JsonLine(columns, r) ==
        "{\"scene\":\"crowds_zara01\",\"step\":80,\"frame\":800,\"agent\":17,\"neighbor\":18,\"probs\":[0.1,0.2,0.7],"
        "\"mode\":3,\"distance_m\":1.25,\"rel_speed_mps\":0.4,\"direction\":\"crossing\",\"position\":\"front\","
        "\"approach\":\"approaching\",\"scenario\":\"B\",\"interaction\":\"-\",\"effect_m\":null}\n");
  r.effect_m = 0.0625;
  r.consensus = 0;
  r.agreement = 2.0 / 3;
  CHECK(JsonLine(ModeTableColumns(3, true), r).find("\"effect_m\":0.0625,\"consensus_mode\":1,\"agreement\":0.666667}") !=
        std::string::npos);
  CHECK(CsvLine(ModeTableColumns(3, true), r).find(",B,-,0.06250,1,0.6667\n") != std::string::npos);

  // The reader goes by the header's names: a table written before interaction and effect_m
  // existed reads with those fields at their defaults, and a consensus table with them.
  const test::TempDir dir;
  const std::string old_path = dir.Path("old.csv");
  std::ofstream(old_path) << "scene,step,frame,agent,neighbor,p1,p2,p3,mode,distance_m,rel_speed_mps,direction,position,"
                             "approach,scenario\ncrowds_zara01,80,800,17,18,0.1,0.2,0.7,3,1.25,0.4,crossing,front,approaching,B\n";
  std::vector<ModeRow> read;
  int modes = 0;
  ReadModeCsv(old_path, [&](int g) { modes = g; }, [&](const ModeRow& row) { read.push_back(row); });
  REQUIRE(read.size() == 1);
  CHECK(modes == 3);
  CHECK(read[0].mode == 2);
  CHECK(read[0].probs[2] == 0.7f);
  CHECK(read[0].rel.direction == Direction::kCrossing);
  CHECK(read[0].rel.approaching);
  CHECK(read[0].interaction == -1);
  CHECK(std::isnan(read[0].effect_m));
  CHECK(read[0].consensus == -1);
  const std::string consensus_path = dir.Path("consensus.csv");
  std::ofstream(consensus_path) << CsvHeader(ModeTableColumns(3, true)) << CsvLine(ModeTableColumns(3, true), r);
  read.clear();
  ReadModeCsv(consensus_path, [](int) {}, [&](const ModeRow& row) { read.push_back(row); });
  REQUIRE(read.size() == 1);
  CHECK(read[0].effect_m == Approx(0.0625));
  CHECK(read[0].consensus == 0);
  CHECK(read[0].agreement == Approx(0.6667));
  // Each fault is one line naming the file, the line and the column.
  const std::string bad = dir.Path("bad.csv");
  std::ofstream(bad) << CsvHeader(columns) << "crowds_zara01,80,800,17,18,0.1,0.2,0.7,4,1.25,0.4,crossing,front,approaching,B,-,\n";
  CHECK_THROWS_WITH(ReadModeCsv(bad, [](int) {}, [](const ModeRow&) {}), bad + ":2: mode out of range");
  std::ofstream(bad) << CsvHeader(columns) << "crowds_zara01,80,8x0,17,18,0.1,0.2,0.7,3,1.25,0.4,crossing,front,approaching,B,-,\n";
  CHECK_THROWS_WITH(ReadModeCsv(bad, [](int) {}, [](const ModeRow&) {}),
                    bad + ":2: expected an integer in the frame column, found \"8x0\"");
  std::ofstream(bad) << CsvHeader(columns) << "crowds_zara01,80,800,17,18,0.1,0.2,0.7,3,1.25,0.4,sideways,front,approaching,B,-,\n";
  CHECK_THROWS_WITH(ReadModeCsv(bad, [](int) {}, [](const ModeRow&) {}), bad + ":2: unknown direction \"sideways\"");
  std::ofstream(bad) << CsvHeader(columns) << "crowds_zara01,80,800\n";
  CHECK_THROWS_WITH(ReadModeCsv(bad, [](int) {}, [](const ModeRow&) {}), bad + ":2: expected 17 columns, found 3");
  std::ofstream(bad) << "scene,step,frame,agent,neighbor,p1,colour\n";
  CHECK_THROWS_WITH(ReadModeCsv(bad, [](int) {}, [](const ModeRow&) {}), bad + ":1: unknown column \"colour\"");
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
      const ModeRow back = ParseModeCsv(Line(r, 3), 3, "x");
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
    CHECK(ParseModeCsv(Line(r, o.modes), o.modes, "x").effect_m == Approx(r.effect_m).margin(5e-6));
  }
  CHECK(with_effect == static_cast<long>(own.size()));
  CHECK(with_effect >= 8);
  // A damaged effect_m is one clear line; a blank one is no effect.
  const ModeRow some = rows.front();
  const std::string line = Line(some, o.modes);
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
