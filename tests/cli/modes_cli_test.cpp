// End-to-end runs of agree, order-modes, stats (intervals, association) and gallery on the shipped zara1 model.
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "model/predictor.h"
#include "renderer/image_sink.h"
#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

std::string ZaraModel() { return std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt"; }
using test::ZaraTest;

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A relabelled copy of the shipped zara1 model in `dir`: the same network, its modes reported in
// another order (rotated by one).
std::string RelabelledCopy(const test::TempDir& dir) {
  const std::string path = dir.Path("relabelled.pt");
  Predictor p = Predictor::Load(ZaraModel());
  std::vector<int> order = p.Options().mode_order;
  if (order.empty()) order = {0, 1, 2};
  std::rotate(order.begin(), order.begin() + 1, order.end());
  p.SetModeOrder(order);
  p.Save(path);
  return path;
}

}  // namespace

TEST_CASE("CLI: order-modes relabels only, agree sees the relabelling", "[modes]") {
  test::TempDir dir;
  const std::string ordered = dir.Path("ordered.pt"), twice = dir.Path("twice.pt");
  Run r = Modescope("order-modes --model " + ZaraModel() + " --json --out " + ordered, dir);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const std::vector<int> order = j["stored_network_order"];
  REQUIRE(order.size() == 3);
  // The rule applied to its own output changes nothing.
  r = Modescope("order-modes --model " + ordered + " --json --out " + twice, dir);
  REQUIRE(r.code == 0);
  CHECK(nlohmann::json::parse(r.out)["new_mode_is_old_mode"] == nlohmann::json({1, 2, 3}));
  CHECK(nlohmann::json::parse(r.out)["stored_network_order"] == nlohmann::json(order));

  // Same futures, so the same ADE/FDE in every convention.
  const Run e1 = Modescope("eval --model " + ZaraModel() + " --set zara1 --k 3 --json", dir);
  const Run e2 = Modescope("eval --model " + ordered + " --set zara1 --k 3 --json", dir);
  REQUIRE(e1.code == 0);
  REQUIRE(e2.code == 0);
  auto a = nlohmann::json::parse(e1.out), b = nlohmann::json::parse(e2.out);
  for (auto* x : {&a, &b}) (*x).erase("model");
  CHECK(a == b);

  // agree: the reordered copy is the same partition; its modes map back through the order.
  r = Modescope("agree --model " + ZaraModel() + " --model " + ordered + " --data " + ZaraTest() + " --json", dir);
  REQUIRE(r.code == 0);
  const auto g = nlohmann::json::parse(r.out);
  REQUIRE(g["pairs"].size() == 1);
  CHECK(g["edges"] == 15300);
  CHECK(g["pairs"][0]["ari"].get<double>() == Approx(1.0));
  CHECK(g["pairs"][0]["agreement_after_relabelling"].get<double>() == Approx(1.0));
  // The copy's mode k is the original's reported mode new_mode_is_old_mode[k].
  for (int k = 0; k < 3; ++k) CHECK(g["pairs"][0]["b_mode_to_a_mode"][k] == j["new_mode_is_old_mode"][k]);

  // Bad input: one model, a missing data file.
  r = Modescope("agree --model " + ZaraModel() + " --data " + ZaraTest(), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("two or more --model") != std::string::npos);
  CHECK(Lines(r.err) == 1);
  r = Modescope("agree --model " + ZaraModel() + " --model " + ordered + " --data " + dir.Path("none.txt"), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("none.txt") != std::string::npos);
  r = Modescope("order-modes --model " + ZaraModel(), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--out") != std::string::npos);
}

TEST_CASE("CLI: stats gives intervals, the association and the TrajNet++ types", "[modes]") {
  test::TempDir dir;
  const std::string out = dir.Path("stats");
  Run r = Modescope("stats --data " + ZaraTest() + " --model " + ZaraModel() + " --resamples 200 --permutations 50 --out " + out, dir);
  REQUIRE(r.code == 0);
  const auto assoc = nlohmann::json::parse(Slurp(out + "/association.json"));
  CHECK(assoc["scenario"]["edges"] == 15300);
  CHECK(assoc["scenario"]["permutations"] == 50);
  CHECK(assoc["scenario"]["p_value"].get<double>() > 0);
  CHECK(assoc["bootstrap"]["resamples"] == 200);
  // Every share lies inside its interval.
  std::ifstream csv(out + "/scenario_modes.csv");
  std::string line;
  std::getline(csv, line);
  CHECK(line == "mode,label,scenario,count,percent_of_scenario,ci_low_percent,ci_high_percent");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    REQUIRE(f.size() == 7);
    CHECK(std::stod(f[5]) <= std::stod(f[4]) + 1e-9);
    CHECK(std::stod(f[4]) <= std::stod(f[6]) + 1e-9);
    ++rows;
  }
  CHECK(rows == 15);
  CHECK(std::filesystem::exists(out + "/interaction_modes.csv"));
  CHECK(std::filesystem::exists(out + "/interaction_modes.png"));
  CHECK(Slurp(out + "/stats.md").find("Labels: a mode is") != std::string::npos);
  // With the data: what follows each mode in it, and with one model what each mode does.
  const auto outcomes = nlohmann::json::parse(Slurp(out + "/outcomes.json"));
  CHECK(outcomes["edges"].get<long>() + outcomes["without_future"].get<long>() == 15300);
  CHECK(outcomes["by_mode"].size() == 3);
  CHECK(outcomes["by_mode"][0]["closest_m"]["mean"].get<double>() > 0);
  const auto effects = nlohmann::json::parse(Slurp(out + "/effects.json"));
  CHECK(effects["by_mode"].size() == 3);
  CHECK(Slurp(out + "/stats.md").find("| mode | by scenario | by effect |") != std::string::npos);
  CHECK(Slurp(out + "/stats.md").find("What follows each mode in the data") != std::string::npos);
  // The same seed gives the same tables.
  r = Modescope("stats --data " + ZaraTest() + " --model " + ZaraModel() + " --resamples 200 --permutations 50 --out " +
                    dir.Path("again"),
                dir);
  REQUIRE(r.code == 0);
  CHECK(Slurp(dir.Path("again/scenario_modes.csv")) == Slurp(out + "/scenario_modes.csv"));
  r = Modescope("stats --data " + ZaraTest() + " --model " + ZaraModel() + " --resamples 0 --out " + dir.Path("bad"), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--resamples") != std::string::npos);
}

TEST_CASE("CLI: gallery writes one sheet per mode of the most confident edges", "[modes]") {
  test::TempDir dir;
  const std::string out = dir.Path("gallery");
  Run r = Modescope("gallery --model " + ZaraModel() + " --data " + ZaraTest() + " --per-mode 3 --cols 3 --size 240x160 --out " + out, dir);
  REQUIRE(r.code == 0);
  const auto index = nlohmann::json::parse(Slurp(out + "/gallery.json"));
  REQUIRE(index.size() == 9);
  for (int m = 1; m <= 3; ++m) {
    const Image sheet = ReadImage(out + "/mode" + std::to_string(m) + ".png");
    CHECK(sheet.width == 3 * 240);
    CHECK(sheet.height == 160 + 24);  // one row of tiles and its caption strip
  }
  for (size_t i = 1; i < index.size(); ++i) {
    if (index[i]["mode"] == index[i - 1]["mode"]) CHECK(index[i]["probability"] <= index[i - 1]["probability"]);
  }
  r = Modescope("gallery --model " + ZaraModel() + " --data " + ZaraTest() + " --per-mode 0 --out " + out, dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--per-mode") != std::string::npos);

  // --effects: each sheet titled with its mode's label by effect, the same labels `effects` gives
  // (on the first 1500 frames, so that the edges' counterfactuals take a second).
  const std::string slice = test::ZaraTestSlice(dir.Path("slice")), plain_out = dir.Path("plain");
  const std::string titled = dir.Path("titled"), effects = dir.Path("effects");
  const std::string sheet_flags = " --per-mode 3 --cols 3 --size 240x160 --min-gap 5";
  REQUIRE(Modescope("gallery --model " + ZaraModel() + " --data " + slice + sheet_flags + " --out " + plain_out, dir).code == 0);
  r = Modescope("gallery --model " + ZaraModel() + " --data " + slice + sheet_flags + " --effects --out " + titled, dir);
  REQUIRE(r.code == 0);
  REQUIRE(Modescope("effects --model " + ZaraModel() + " --data " + slice + " --out " + effects, dir).code == 0);  // the gallery's bootstrap
  const auto by_mode = nlohmann::json::parse(Slurp(effects + "/effects.json"))["by_mode"];
  const auto titled_index = nlohmann::json::parse(Slurp(titled + "/gallery.json"));
  REQUIRE(titled_index.size() == 9);
  for (const auto& e : titled_index) CHECK(e["mode_by_effect"] == by_mode[e["mode"].get<int>() - 1]["label"]);
  for (int m = 1; m <= 3; ++m) {
    const Image plain = ReadImage(plain_out + "/mode" + std::to_string(m) + ".png");
    const Image sheet = ReadImage(titled + "/mode" + std::to_string(m) + ".png");
    CHECK(sheet.height == plain.height + 24);  // the title strip
    // Below the title, the same tiles and captions.
    CHECK(std::equal(plain.rgba.begin(), plain.rgba.end(), sheet.rgba.begin() + static_cast<long>(sheet.width) * 24 * 4));
    long ink = 0;  // the title's text
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < sheet.width; ++x) ink += sheet.Pixel(x, y)[0] < 128;
    CHECK(ink > 50);
  }
}

TEST_CASE("CLI: --fps is the data's steps per second: relative speeds and the audit's span follow it", "[modes]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt";
  // Sum of the rel_speed_mps column (11th) of a modes table.
  auto speed_sum = [](const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    double sum = 0;
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string field;
      for (int c = 0; c < 11; ++c) std::getline(ss, field, ',');
      sum += std::stod(field);
    }
    return sum;
  };
  REQUIRE(Modescope("modes --data " + ZaraTest() + " --model " + model + " --out " + dir.Path("a.csv"), dir).code == 0);
  REQUIRE(Modescope("modes --fps 5 --data " + ZaraTest() + " --model " + model + " --out " + dir.Path("b.csv"), dir).code == 0);
  const double slow = speed_sum(dir.Path("a.csv")), fast = speed_sum(dir.Path("b.csv"));
  REQUIRE(slow > 100);
  // The same offsets over half the time: twice the speed (to the table's 4 decimals).
  CHECK(fast / slow == Approx(2.0).epsilon(1e-4));
  // Frames 0 .. 9010 on a 10-frame grid: 901 steps of 0.2 s at 5 fps (360.4 s at 2.5).
  Run r = Modescope("audit --fps 5 --format json " + ZaraTest(), dir);
  REQUIRE(r.code == 0);
  CHECK(nlohmann::json::parse(r.out)["total"]["time_span_s"].get<double>() == Approx(180.2));
  r = Modescope("modes --fps 0 --data " + ZaraTest() + " --model " + model + " --out " + dir.Path("c.csv"), dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("--fps/--data-fps: expected the data's steps per second") != std::string::npos);
  CHECK(!std::filesystem::exists(dir.Path("c.csv")));
  r = Modescope("audit --fps 5 --step-s 0.4 " + ZaraTest(), dir);
  CHECK(r.err.find("--step-s and --fps: give one") != std::string::npos);
}

TEST_CASE("CLI: modes and stats of several runs: consensus, agreement and the agreed edges", "[modes]") {
  test::TempDir dir;
  const std::string relabelled = RelabelledCopy(dir);
  const std::string one = dir.Path("one.csv"), three = dir.Path("three.csv");
  REQUIRE(Modescope("modes --data " + ZaraTest() + " --model " + ZaraModel() + " --out " + one, dir).code == 0);
  const Run r = Modescope("modes --data " + ZaraTest() + " --model " + ZaraModel() + " --model " + relabelled +
                              " --model " + ZaraModel() + " --out " + three,
                          dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("mean agreement 1.000") != std::string::npos);
  // Every edge: the first run's row, its consensus mode equal to its own mode, agreement 1.
  std::stringstream a(Slurp(one)), b(Slurp(three));
  std::string la, lb;
  std::getline(a, la);
  std::getline(b, lb);
  CHECK(lb == la + ",consensus_mode,agreement");
  long rows = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    const size_t mode_col = 8;  // scene,step,frame,agent,neighbor,p1,p2,p3,mode
    std::vector<std::string> f;
    std::stringstream ss(la);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    REQUIRE(lb == la + "," + f[mode_col] + ",1.0000");
    ++rows;
  }
  CHECK(rows == 15300);
  CHECK(!std::getline(b, lb));

  // --min-agreement keeps the agreed edges only (here all); stats writes all edges and agreed/.
  const std::string stats = dir.Path("stats");
  const Run s = Modescope("stats --modes " + three + " --resamples 50 --permutations 0 --out " + stats, dir);
  REQUIRE(s.code == 0);
  CHECK(s.err.find("15300 of 15300 edges agreed by at least 100 % of the runs") != std::string::npos);
  CHECK(Slurp(stats + "/scenario_modes.csv") == Slurp(stats + "/agreed/scenario_modes.csv"));
  const Run single = Modescope("stats --modes " + one + " --resamples 50 --permutations 0 --out " + dir.Path("s1"), dir);
  REQUIRE(single.code == 0);
  CHECK(Slurp(stats + "/scenario_modes.csv") == Slurp(dir.Path("s1") + "/scenario_modes.csv"));
  CHECK(!std::filesystem::exists(dir.Path("s1") + "/agreed"));

  // Mistakes: --min-agreement with one model, out of range; models of another mode count.
  Run bad = Modescope("modes --data " + ZaraTest() + " --model " + ZaraModel() + " --min-agreement 0.5 --out " + dir.Path("x.csv"), dir);
  CHECK(bad.code == 1);
  CHECK(bad.err.find("--min-agreement: needs several --model runs") != std::string::npos);
  CHECK(!std::filesystem::exists(dir.Path("x.csv")));
}

TEST_CASE("CLI: a view of several runs draws their consensus; a relabelled copy changes nothing", "[modes]") {
  test::TempDir dir;
  const std::string relabelled = RelabelledCopy(dir), fresh = dir.Path("fresh.pt");
  {
    ModelOptions o = Predictor::Load(ZaraModel()).Options();
    o.mode_order.clear();
    Predictor(o, 99).Save(fresh);  // untrained: its modes have nothing to do with the trained run's
  }
  auto render = [&](const std::string& models, const std::string& name) {
    const std::string out = dir.Path(name);
    const Run r = Modescope("render --data " + ZaraTest() + models + " --frame 800 --view edges --size 640x360 --out " + out, dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    return ReadImage(out);
  };
  const std::string m = " --model " + ZaraModel();
  const Image same = render(m + m, "same.png");
  const Image back = render(m + " --model " + relabelled, "back.png");
  const Image other = render(m + " --model " + fresh, "other.png");
  CHECK(same.rgba == back.rgba);
  CHECK(same.rgba != other.rgba);
  const Run bad = Modescope("render --data " + ZaraTest() + m + " --min-agreement 0.5 --frame 800 --out " + dir.Path("x.png"), dir);
  CHECK(bad.code == 1);
  CHECK(bad.err.find("--min-agreement: needs several --model runs") != std::string::npos);
}

TEST_CASE("CLI: gallery of several runs keeps the agreed edges in their consensus mode", "[modes]") {
  test::TempDir dir;
  const std::string relabelled = RelabelledCopy(dir);
  const std::string flags = " --data " + ZaraTest() + " --per-mode 3 --size 240x160 --out ";
  REQUIRE(Modescope("gallery --model " + ZaraModel() + flags + dir.Path("one"), dir).code == 0);
  const Run r = Modescope("gallery --model " + ZaraModel() + " --model " + relabelled + flags + dir.Path("two"), dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  // A relabelled copy agrees on every edge: the same edges chosen, in the same modes.
  CHECK(Slurp(dir.Path("one") + "/gallery.json") == Slurp(dir.Path("two") + "/gallery.json"));
}
