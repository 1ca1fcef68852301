#include <catch2/catch.hpp>
#include <map>

#include "model/data/window.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("Windows: counts A, B and windows of every split match the data README", "[data]") {
  // The README's table (computed there by an independent script).
  const std::map<std::string, std::array<long, 3>> expected = {
      {"eth/train", {30307, 29809, 2785}},   {"eth/val", {5422, 5349, 660}},     {"eth/test", {364, 181, 70}},
      {"hotel/train", {29676, 29152, 2594}}, {"hotel/val", {5203, 5136, 621}},   {"hotel/test", {1197, 1053, 301}},
      {"univ/train", {9874, 9231, 2076}},    {"univ/val", {2800, 2708, 530}},    {"univ/test", {24334, 24334, 947}},
      {"zara1/train", {28577, 28010, 2322}}, {"zara1/val", {5184, 5118, 605}},   {"zara1/test", {2356, 2253, 602}},
      {"zara2/train", {26076, 25507, 2112}}, {"zara2/val", {4262, 4173, 501}},   {"zara2/test", {5910, 5833, 921}},
  };
  for (const auto& [split, abw] : expected) {
    WindowCounts c;
    long built = 0, built_agents = 0;
    for (const Scene& s : LoadScenes(test::EthUcyDir() + "/" + split)) {
      c += CountWindows(s);
      for (const Window& w : BuildWindows(s)) {
        ++built;
        built_agents += w.NumAgents();
      }
    }
    INFO(split);
    CHECK(c.full == abw[0]);
    CHECK(c.min2 == abw[1]);
    CHECK(c.count == abw[2]);
    CHECK(built == abw[2]);
    CHECK(built_agents == abw[1]);
  }
}

TEST_CASE("Windows: a synthetic scene gives the hand-counted windows and layout", "[data]") {
  // Ped 1 walks x = step for 22 steps; ped 2 is present steps 1..20; ped 3 only 5 steps.
  std::string text;
  for (int s = 0; s < 22; ++s) text += std::to_string(s * 10) + " 1 " + std::to_string(s) + " 0\n";
  for (int s = 1; s <= 20; ++s) text += std::to_string(s * 10) + " 2 0 " + std::to_string(2 * s) + "\n";
  for (int s = 0; s < 5; ++s) text += std::to_string(s * 10) + " 3 5 5\n";
  const Scene scene = ParseScene(text, "synthetic.txt");
  const WindowCounts c = CountWindows(scene);
  CHECK(c.full == 3 + 1);  // ped 1: starts 0,1,2; ped 2: start 1
  CHECK(c.min2 == 2);      // only start 1 has two agents
  CHECK(c.count == 1);
  const auto windows = BuildWindows(scene);
  REQUIRE(windows.size() == 1);
  const Window& w = windows[0];
  CHECK(w.start_step == 1);
  CHECK(w.start_frame == 10);
  CHECK(w.ped_ids == std::vector<int>{1, 2});
  CHECK(w.Pos(0, 0, 0) == 1.0f);
  CHECK(w.Pos(0, 19, 0) == 20.0f);
  CHECK(w.Pos(1, 3, 1) == 8.0f);
  CHECK(w.Offset(0, 0, 0) == 1.0f);  // ped 1 existed at step 0: a real displacement
  CHECK(w.Offset(1, 0, 1) == 0.0f);  // ped 2's first row
  CHECK(w.Offset(1, 1, 1) == 2.0f);

  WindowOptions any;
  any.min_agents = 1;
  CHECK(BuildWindows(scene, any).size() == 3);
  const Window e = WindowEndingObservationAt(scene, /*frame=*/80, any);
  CHECK(e.start_step == 1);
  CHECK(e.NumAgents() == 2);
  CHECK_THROWS_WITH(WindowEndingObservationAt(scene, 85, any),
                    "--frame: 85 is off the 10-frame grid of synthetic.txt");
  CHECK_THROWS_WITH(WindowEndingObservationAt(scene, 200, any),
                    "--frame: no pedestrian of synthetic.txt is present in all 20 steps of the window whose "
                    "observation ends at frame 200");
}
