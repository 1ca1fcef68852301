// `modescope effects` end to end on the shipped zara1 model: the files, and the summary's means
// against the per-edge table recomputed here.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "renderer/image_sink.h"
#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("CLI: effects writes its tables and figures; the summary's means are the per-edge table's", "[modes]") {
  test::TempDir dir;
  const std::string out = dir.Path("effects"), model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt";
  Run r = Modescope("effects --model " + model + " --data " + test::ZaraTest() + " --resamples 50 --json --out " + out, dir);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* f : {"effects.md", "effects.json", "effects.csv", "effects.png", "effects.svg"})
    CHECK(std::filesystem::exists(out + "/" + f));
  const Image img = ReadImage(out + "/effects.png");
  CHECK(img.width == 960);
  CHECK(img.height == 600);
  // The per-edge table: one row per edge; mode g's columns start at 7 + 5 g (final, path, away, along, side).
  std::ifstream csv(out + "/effects.csv");
  std::string line;
  std::getline(csv, line);
  CHECK(line.rfind("scene,frame,agent,neighbor,mode,scenario,interaction,mode1_final_m,", 0) == 0);
  const int modes = j["modes"];
  std::vector<double> final_sum(modes, 0), away_sum(modes, 0), along_sum(modes, 0);
  std::vector<long> along_n(modes, 0), own(modes, 0), nothing(modes, 0);
  long rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (line.back() == ',') f.push_back("");
    REQUIRE(f.size() == static_cast<size_t>(7 + 5 * (modes + 1)));
    ++rows;
    ++own[std::stoi(f[4]) - 1];
    for (int g = 0; g < modes; ++g) {
      const double fin = std::stod(f[7 + 5 * g]);
      final_sum[g] += fin;
      nothing[g] += fin < 0.05;
      away_sum[g] += std::stod(f[7 + 5 * g + 2]);
      if (!f[7 + 5 * g + 3].empty()) {
        along_sum[g] += std::stod(f[7 + 5 * g + 3]);
        ++along_n[g];
      }
    }
  }
  REQUIRE(rows > 1000);
  CHECK(j["edges"] == rows);
  for (int g = 0; g < modes; ++g) {
    INFO("mode " << g + 1);
    const auto& m = j["by_mode"][g];
    CHECK(m["own_edges"] == own[g]);
    // The table prints five decimals: the means agree to that.
    CHECK(m["held"]["final_m"]["mean"].get<double>() == Approx(final_sum[g] / rows).margin(1e-5));
    CHECK(m["held"]["away_m"]["mean"].get<double>() == Approx(away_sum[g] / rows).margin(1e-5));
    CHECK(m["held"]["along_m"]["mean"].get<double>() == Approx(along_sum[g] / along_n[g]).margin(1e-5));
    CHECK(m["held"]["does_nothing_share"]["mean"].get<double>() == Approx(double(nothing[g]) / rows).margin(1e-3));
    const auto ci = m["held"]["final_m"]["ci95"];
    CHECK(ci[0].get<double>() <= m["held"]["final_m"]["mean"].get<double>());
    CHECK(ci[1].get<double>() >= m["held"]["final_m"]["mean"].get<double>());
  }
  // The same seed, the same intervals.
  CHECK(Modescope("effects --model " + model + " --data " + test::ZaraTest() + " --resamples 50 --json", dir).out == r.out);
  // Mistakes: one line, nothing written.
  r = Modescope("effects --data " + test::ZaraTest(), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--model") != std::string::npos);
  r = Modescope("effects --model " + model + " --data " + test::ZaraTest() + " --resamples 0 --out " + dir.Path("bad"), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--resamples") != std::string::npos);
  CHECK(!std::filesystem::exists(dir.Path("bad")));
}

TEST_CASE("CLI: --min-effect: stats and agree on the edges that matter, the gallery among them; 0 as before",
          "[modes]") {
  test::TempDir dir;
  // The first 3000 frames of zara1's test split: a third of its edges, to keep the suite short.
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt";
  const std::string data = test::ZaraTestSlice(dir.Path("slice"), 3000);
  // The edges that matter, counted here from the modes table's effect_m.
  REQUIRE(Modescope("modes --data " + data + " --model " + model + " --out " + dir.Path("m.csv"), dir).code == 0);
  std::ifstream csv(dir.Path("m.csv"));
  std::string line;
  std::getline(csv, line);
  REQUIRE(line.size() > 9);
  REQUIRE(line.substr(line.size() - 9) == ",effect_m");
  long rows = 0, matter = 0, unknown = 0;
  while (std::getline(csv, line)) {
    ++rows;
    const std::string last = line.substr(line.rfind(',') + 1);
    if (last.empty()) ++unknown;
    else if (std::stod(last) >= 0.05) ++matter;
  }
  REQUIRE(matter > 20);
  REQUIRE(unknown > 0);
  REQUIRE(matter + unknown < rows);

  const std::string flags = " --data " + data + " --model " + model + " --resamples 20 --permutations 0 --out ";
  Run r = Modescope("stats" + flags + dir.Path("s"), dir);
  REQUIRE(r.code == 0);
  CHECK(std::filesystem::exists(dir.Path("s/matter/stats.md")));
  CHECK(std::filesystem::exists(dir.Path("s/matter/effects.md")));
  const std::string md = test::Slurp(dir.Path("s/stats.md"));
  CHECK(md.find("## All edges and the edges that matter, side by side") != std::string::npos);
  CHECK(md.find("Of " + std::to_string(rows) + " edges, " + std::to_string(matter) + " matter") != std::string::npos);
  CHECK(md.find(std::to_string(unknown) + " have no window") != std::string::npos);
  CHECK(test::Slurp(dir.Path("s/matter/stats.md")).find(std::to_string(matter) + " edges in") != std::string::npos);
  // --min-effect 0: all edges only, the tables as before.
  REQUIRE(Modescope("stats --min-effect 0" + flags + dir.Path("s0"), dir).code == 0);
  CHECK(!std::filesystem::exists(dir.Path("s0/matter")));
  CHECK(test::Slurp(dir.Path("s0/stats.md")).find("edges that matter") == std::string::npos);
  CHECK(test::Slurp(dir.Path("s0/scenario_modes.csv")) == test::Slurp(dir.Path("s/scenario_modes.csv")));

  // The gallery's examples all matter.
  r = Modescope("gallery --model " + model + " --data " + data + " --per-mode 3 --size 120x80 --out " + dir.Path("g"), dir);
  REQUIRE(r.code == 0);
  // It names what it wrote where it is, not the staging folder it wrote it in.
  CHECK(r.err.find(".tmp-") == std::string::npos);
  CHECK(r.err.find("gallery: -> " + dir.Path("g")) != std::string::npos);
  const auto g = nlohmann::json::parse(test::Slurp(dir.Path("g/gallery.json")));
  REQUIRE(!g.empty());
  for (const auto& e : g) CHECK(e["effect_m"].get<double>() >= 0.05);
  // A threshold no edge reaches leaves no candidates: said so, and nothing written.
  r = Modescope("gallery --model " + model + " --data " + data + " --min-effect 100 --size 120x80 --out " + dir.Path("g100"),
                dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("gallery: no edge moves the forecast by --min-effect (lower it)") != std::string::npos);
  CHECK(!std::filesystem::exists(dir.Path("g100")));

  // agree: a model with itself agrees on every edge, and on the edges that matter, which are as many as counted.
  r = Modescope("agree --model " + model + " --model " + model + " --data " + data + " --json", dir);
  REQUIRE(r.code == 0);
  const auto a = nlohmann::json::parse(r.out);
  CHECK(a["pairs"][0]["edges_that_matter"]["edges"].get<long>() == matter);
  CHECK(a["pairs"][0]["edges_that_matter"]["ari"].get<double>() == Approx(1.0));

  // A consensus of the model with itself: its effect_m is the model's own table's, and every edge that
  // matters matters in both runs.
  r = Modescope("modes --data " + data + " --model " + model + " --model " + model + " --out " + dir.Path("c.csv"), dir);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("on the " + std::to_string(matter) + " edges that matter in every run: mean agreement 1.000") !=
        std::string::npos);
  {
    std::ifstream single(dir.Path("m.csv")), both(dir.Path("c.csv"));
    std::string one, two;
    std::getline(single, one);
    std::getline(both, two);
    long same = 0, rows_both = 0;
    while (std::getline(single, one) && std::getline(both, two)) {
      ++rows_both;
      // The single table's line is the consensus line without its last two columns.
      same += two.rfind(one + ",", 0) == 0;
    }
    CHECK(rows_both == rows);
    CHECK(same == rows);
  }

  // A bad threshold is one clear line.
  for (const std::string& cmd : {"stats --data " + data, "agree --model " + model + " --data " + data, "render --frame 800 --data " + data,
                                 "gallery --data " + data, "inspect --data " + data, std::string("report --set zara1")}) {
    r = Modescope(cmd + " --min-effect -1 --model " + model + " --out " + dir.Path("x"), dir);
    INFO(cmd << ": " << r.err);
    CHECK(r.code == 1);
    CHECK(r.err.find("--min-effect") != std::string::npos);
    CHECK(!std::filesystem::exists(dir.Path("x")));
  }
}
