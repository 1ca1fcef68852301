// Mode statistics of hand-made rows: transitions and labels against the counts by hand.
#include <catch2/catch.hpp>

#include "analysis/mode_stats.h"

using namespace modescope;

TEST_CASE("Mode stats: forced modes give the expected transition matrix and labels", "[analysis]") {
  ModeStatsBuilder b(3);
  ModeRow r;
  r.scene = "s";
  r.agent = 1;
  r.neighbor = 2;
  // Edge 1->2 over 6 steps with modes 0,0,1,2,2,0; edge 2->1 at steps 0 and 2 only (not consecutive).
  const int modes[] = {0, 0, 1, 2, 2, 0};
  for (int step = 0; step < 6; ++step) {
    r.step = step;
    r.frame = step * 10;
    r.mode = modes[step];
    r.agent = 1;
    r.neighbor = 2;
    r.rel.distance_m = 3.0 - 0.5 * step;
    r.rel.scenario = modes[step] == 2 ? Scenario::kA : modes[step] == 1 ? Scenario::kB : Scenario::kD;
    b.Add(r);
    if (step == 0 || step == 2) {
      r.agent = 2;
      r.neighbor = 1;
      b.Add(r);
    }
  }
  const ModeStats s = b.Finish();
  CHECK(s.edges == 8);
  const std::vector<std::vector<long>> expected = {{1, 1, 0}, {0, 0, 1}, {1, 0, 1}};
  CHECK(s.transitions == expected);
  CHECK(s.shifts[0][1].n == 1);
  CHECK(s.shifts[0][1].d_distance_m == Approx(-0.5));
  // Mode 3 is all of A and mode 2 all of B in every resample: intervals apart; mode 1 stands out nowhere.
  CHECK(s.labels == std::vector<std::string>{"unlabelled", "mild", "aggressive"});
  CHECK(s.tracks == 2);
  CHECK(s.timeline.size() == 6);
  CHECK(s.timeline[0].second == std::vector<long>{2, 0, 0});
}
