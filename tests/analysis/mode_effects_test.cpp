// Effects in the agent's frame, their summary over whole tracks, and the labels read off them.
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/cluster_bootstrap.h"
#include "analysis/mode_effects.h"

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
