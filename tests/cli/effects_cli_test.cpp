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
