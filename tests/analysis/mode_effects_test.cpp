// Effects in the agent's frame, their summary over whole tracks, and the labels read off them.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "analysis/cluster_bootstrap.h"
#include "analysis/mode_effects.h"
#include "analysis/mode_outcomes.h"

using namespace modescope;

TEST_CASE("Effects: the final effect split into away, along the heading and sideways, by hand", "[analysis]") {
  // The agent at the origin heading +x, the neighbour at (0, 2): on its left. Two steps; the
  // forecast ends 0.3 m ahead and 0.4 m to the right (-y) of the left-out one.
  const std::vector<float> left_out = {1, 0, 2, 0}, forecast = {1.1f, -0.2f, 2.3f, -0.4f};
  const EffectParts p = EffectOf(forecast, left_out, {0, 0}, {0.5, 0}, {0, 2}, 0.04);
  CHECK(p.final_m == Approx(0.5));
  CHECK(p.path_m == Approx((std::hypot(0.1, 0.2) + 0.5) / 2));
  CHECK(p.along_m == Approx(0.3));
  CHECK(p.side_m == Approx(0.4));   // right is away from a neighbour on the left
  CHECK(p.away_m == Approx(0.4));   // the unit vector from the neighbour to the agent is -y
  // Mirrored (neighbour on the right, effect to the left): the same numbers.
  const std::vector<float> mirrored = {1.1f, 0.2f, 2.3f, 0.4f};
  const EffectParts m = EffectOf(mirrored, left_out, {0, 0}, {0.5, 0}, {0, -2}, 0.04);
  CHECK(m.side_m == Approx(p.side_m));
  CHECK(m.away_m == Approx(p.away_m));
  // A standing agent has no heading.
  const EffectParts s = EffectOf(forecast, left_out, {0, 0}, {0.01, 0}, {0, 2}, 0.04);
  CHECK(std::isnan(s.along_m));
  CHECK(std::isnan(s.side_m));
  CHECK(s.away_m == Approx(0.4));
}

TEST_CASE("Effects: means over rows, intervals from whole units", "[analysis]") {
  ClusterMeans m(2);
  // Unit 0 has three rows of 1, unit 1 one row of 5: the mean counts rows (2), a resample counts units.
  for (int k = 0; k < 3; ++k) m.Add(0, 0, 1.0);
  m.Add(1, 0, 5.0);
  m.Add(1, 1, std::nan(""));  // no value
  CHECK(m.Means()[0] == Approx(2.0));
  CHECK(std::isnan(m.Means()[1]));
  CHECK(m.Counts() == std::vector<long>{4, 0});
  BootstrapOptions o;
  o.resamples = 400;
  const auto ci = m.Intervals(o);
  REQUIRE(ci[0].valid);
  CHECK(!ci[1].valid);
  // Resampled units: all of unit 0 (mean 1), all of unit 1 (mean 5), or a mix (2).
  CHECK(ci[0].lo == Approx(1.0));
  CHECK(ci[0].hi == Approx(5.0));
  CHECK(m.Intervals(o)[0].lo == ci[0].lo);  // the same seed, the same draws
}

TEST_CASE("Effects: labels from intervals apart", "[analysis]") {
  auto stat = [](double mean, double lo, double hi) {
    EffectStat s;
    s.mean = mean;
    s.ci = {lo, hi, true};
    s.n = 10;
    return s;
  };
  std::vector<EffectSummary> held(3);
  held[0].final_m = stat(0.02, 0.01, 0.03);  // under 5 cm: no interaction
  held[0].away_m = stat(0.0, -0.01, 0.01);
  held[0].along_m = stat(0.0, -0.01, 0.01);
  held[1].final_m = stat(0.3, 0.2, 0.4);
  held[1].away_m = stat(0.2, 0.15, 0.25);     // above the others, apart: avoiding
  held[1].along_m = stat(-0.2, -0.25, -0.15); // below the others, apart: slowing
  held[2].final_m = stat(0.3, 0.2, 0.4);
  held[2].away_m = stat(0.06, 0.0, 0.12);     // below mode 2's, apart
  held[2].along_m = stat(0.05, 0.0, 0.1);     // above the others? overlaps mode 1's (-0.01, 0.01)
  const auto labels = LabelModesByEffect(held, 0.05);
  CHECK(labels[0] == "no interaction");
  CHECK(labels[1] == "avoiding, slowing");
  CHECK(labels[2] == "unlabelled");
  held[2].along_m = stat(0.05, 0.02, 0.1);    // now apart from both: speeding
  CHECK(LabelModesByEffect(held, 0.05)[2] == "speeding");
}

TEST_CASE("Outcomes: the true future against constant velocity, by hand", "[analysis]") {
  // Pedestrian 1 walks +x at 0.4 m per step and from step 3 on drifts +0.1 m per step in y;
  // pedestrian 2 stands at (3, -2), on its right.
  std::string text;
  for (int t = 0; t <= 14; ++t) {
    char row[96];
    std::snprintf(row, sizeof row, "%d 1 %.2f %.2f\n%d 2 3.0 -2.0\n", 10 * t, 0.4 * t, t > 2 ? 0.1 * (t - 2) : 0.0,
                  10 * t);
    text += row;
  }
  const Scene scene = ParseScene(text, "walk.txt");
  OutcomeParts o;
  REQUIRE(OutcomeOf(scene, 2, 1, 2, 12, 0.04, &o));
  CHECK(o.deviation.final_m == Approx(1.2));
  CHECK(o.deviation.along_m == Approx(0.0).margin(1e-9));
  CHECK(o.deviation.side_m == Approx(1.2));  // to the left, away from a neighbour on the right
  CHECK(o.deviation.away_m == Approx(1.2 * 2 / std::hypot(2.2, 2.0)));
  CHECK(o.closest_m == Approx(std::sqrt(0.6 * 0.6 + 2.4 * 2.4)));  // four steps on
  // No velocity at step 0, no full future at step 3.
  CHECK(!OutcomeOf(scene, 0, 1, 2, 12, 0.04, &o));
  CHECK(!OutcomeOf(scene, 3, 1, 2, 12, 0.04, &o));
  // The builder: one edge in mode 2, one without a future.
  ModeOutcomesBuilder b(3, BootstrapOptions{}, 0.1);
  ModeRow r;
  r.scene = "walk.txt";
  r.step = 2;
  r.agent = 1;
  r.neighbor = 2;
  r.mode = 1;
  b.Add(scene, r);
  r.step = 5;
  b.Add(scene, r);
  const ModeOutcomes m = b.Finish();
  CHECK(m.edges == 1);
  CHECK(m.without_future == 1);
  CHECK(m.by_mode[1].deviation.final_m.mean == Approx(1.2));
  CHECK(m.by_mode[0].deviation.final_m.n == 0);
}
