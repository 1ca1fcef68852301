// The readers under fuzzing: thousands of seeded mutations of real files. Every
// parse ends with a result or one UserError line naming the file; no crash, no other
// exception. A hang is CTest's to catch (the entry's TIMEOUT, tests/CMakeLists.txt):
// the slowest parse is printed for docs/RELIABILITY.md, not asserted, since a time
// depends on the machine and its load (and on the sanitizers in CI).
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "base/user_error.h"
#include "model/data/formats/trajectory_file.h"
#include "model/data/baselines.h"
#include "model/data/formats/vsp_format.h"
#include "model/data/predictions/predictions.h"
#include "model/data/scene.h"
#include "renderer/camera/homography.h"
#include "renderer/image_sink.h"
#include "tests/fuzz/fuzz.h"
#include "tests/test_util.h"

using namespace modescope;
using test::Fuzz;
using test::Head;
using test::Tally;


TEST_CASE("Fuzz: the trajectory reader survives 3000 mutations of a real file", "[fuzz]") {
  const std::string text = Head(test::EthUcyDir() + "/zara1/test/crowds_zara01.txt", 300);
  REQUIRE(!text.empty());
  const Tally t = Fuzz(text, "crowds_zara01.txt", 3000, 1, [](const std::string& s) {
    const Scene scene = ParseScene(s, "crowds_zara01.txt");
    // What parses is usable: every presence points at a real track entry.
    for (const auto& step : scene.present)
      for (const Presence& p : step) REQUIRE(p.index < static_cast<int>(scene.tracks[p.track].steps.size()));
  });
  CHECK(t.ok > 0);
  CHECK(t.refused > 0);
}

TEST_CASE("Fuzz: the obsmat, CSV and ndjson readers survive 2000 mutations each of a real file", "[fuzz]") {
  const TrajectoryFile real =
      ReadTrajectory(Head(test::EthUcyDir() + "/zara1/test/crowds_zara01.txt", 200), "zara.txt", TrajectoryFormat::kText);
  uint64_t seed = 10;
  for (TrajectoryFormat f : {TrajectoryFormat::kObsmat, TrajectoryFormat::kCsv, TrajectoryFormat::kNdjson}) {
    const std::string name = std::string("zara.") + Name(f);
    INFO(name);
    const Tally t = Fuzz(WriteTrajectory(real, f), name, 2000, ++seed, [&](const std::string& s) {
      const TrajectoryFile back = ReadTrajectory(s, name, f);
      REQUIRE(!back.rows.empty());
    });
    CHECK(t.ok > 0);
    CHECK(t.refused > 0);
  }
}


TEST_CASE("Fuzz: the UCY .vsp annotation reader survives 2000 mutations of a real file", "[fuzz]") {
  const std::string text = Head(std::string(MODESCOPE_ASSETS_DIR) + "/scenes/zara01/source/annotation.vsp", 120);
  REQUIRE(text.size() > 1000);
  // The head of the file announces 148 splines; most mutations end before them.
  const std::string whole = "3 - the number of splines\n" + text.substr(text.find('\n') + 1);
  const Tally t = Fuzz(whole, "annotation.vsp", 2000, 21, [](const std::string& s) {
    for (const VspSpline& sp : ParseVsp(s, "annotation.vsp")) {
      REQUIRE(!sp.points.empty());
      for (size_t i = 1; i < sp.points.size(); ++i) REQUIRE(sp.points[i].frame > sp.points[i - 1].frame);
    }
  });
  CHECK(t.ok > 0);
  CHECK(t.refused > 0);
}

TEST_CASE("Fuzz: the homography reader survives 2000 mutations of a shipped file", "[fuzz]") {
  const std::string text = Head(std::string(MODESCOPE_ASSETS_DIR) + "/scenes/eth/world_to_image.txt", 20);
  REQUIRE(!text.empty());
  const Tally t = Fuzz(text, "H.txt", 2000, 22, [](const std::string& s) {
    // The renderer throws the one error type itself: anything else fails the case.
    const Homography h = ParseHomography(s, "H.txt");
    REQUIRE(h.m.allFinite());
  });
  CHECK(t.ok > 0);
  CHECK(t.refused > 0);
}

TEST_CASE("Fuzz: the image reader survives 300 mutations of a PNG", "[fuzz]") {
  test::TempDir dir;
  Image img(64, 48);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<std::uint8_t>(i * 7);
  WriteImage(dir.Path("a.png"), img);
  std::ifstream in(dir.Path("a.png"), std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string path = dir.Path("m.png");
  const Tally t = Fuzz(ss.str(), path, 300, 23, [&](const std::string& s) {
    std::ofstream(path, std::ios::binary) << s;
    const Image back = ReadImage(path);
    REQUIRE(back.width > 0);
    REQUIRE(back.rgba.size() == static_cast<size_t>(back.width) * back.height * 4);
  });
  CHECK(t.ok > 0);
  CHECK(t.refused > 0);
}

namespace {

// Sampled constant velocity's two futures of the first three zara1 test windows: the predictions the
// readers' fuzz cases write in each format.
struct FuzzPredictions {
  std::vector<Window> windows;
  std::vector<Futures> futures;
  std::vector<const Window*> ptrs;
  FuzzPredictions() : windows(BuildFolderWindows(test::EthUcyDir() + "/zara1/test/crowds_zara01.txt")) {
    windows.resize(3);
    const WindowOptions w;
    futures = PredictSampledConstantVelocity(windows, w.obs_steps, w.pred_steps, 2, 25, 1);
    for (const Window& win : windows) ptrs.push_back(&win);
  }
};

}  // namespace

TEST_CASE("Fuzz: the predictions reader and its matching survive 2000 mutations of a real file", "[fuzz]") {
  const FuzzPredictions fp;
  const std::vector<Window>& windows = fp.windows;
  const auto& futures = fp.futures;
  const auto& ptrs = fp.ptrs;
  const WindowOptions w;
  const std::string text = FormatPredictionsCsv(ptrs, futures, w.obs_steps);
  const MatchedPredictions clean = MatchPredictions(ParsePredictionsCsv(text, "pred.csv"), windows, w.obs_steps,
                                                    w.pred_steps, false);
  REQUIRE(clean.futures.size() == 3);
  CHECK(clean.futures[1].pos_m == futures[1].pos_m);  // the text keeps every float's bits
  const Tally t = Fuzz(text, "pred.csv", 2000, 7, [&](const std::string& s) {
    const MatchedPredictions m = MatchPredictions(ParsePredictionsCsv(s, "pred.csv"), windows, w.obs_steps,
                                                  w.pred_steps, true);
    for (const Futures& f : m.futures) REQUIRE(f.pos_m.size() == static_cast<size_t>(f.k) * f.agents * f.pred_steps * 2);
  });
  CHECK(t.ok > 0);
  CHECK(t.refused > 0);
}

TEST_CASE("Fuzz: the TrajNet++ predictions reader survives 2000 mutations of a real file", "[fuzz]") {
  // The same futures in TrajNet++'s ndjson, named after the data file as TrajNet++ names it.
  const FuzzPredictions fp;
  const std::vector<Window>& windows = fp.windows;
  const auto& futures = fp.futures;
  const auto& ptrs = fp.ptrs;
  const WindowOptions w;
  const std::string text = FormatPredictionsNdjson(ptrs, futures, w.obs_steps, 0.4);
  const MatchedPredictions clean = MatchPredictions(ParsePredictionsNdjson(text, "crowds_zara01.ndjson"), windows,
                                                    w.obs_steps, w.pred_steps, false);
  REQUIRE(clean.futures.size() == 3);
  CHECK(clean.futures[2].pos_m == futures[2].pos_m);  // JSON's shortest form keeps every float's bits
  const Tally t = Fuzz(text, "crowds_zara01.ndjson", 2000, 11, [&](const std::string& s) {
    const MatchedPredictions m = MatchPredictions(ParsePredictionsNdjson(s, "crowds_zara01.ndjson"), windows,
                                                  w.obs_steps, w.pred_steps, true);
    for (const Futures& f : m.futures) REQUIRE(f.pos_m.size() == static_cast<size_t>(f.k) * f.agents * f.pred_steps * 2);
  });
  CHECK(t.ok > 0);
  CHECK(t.refused > 0);
}
