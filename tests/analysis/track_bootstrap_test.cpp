// Track bootstrap intervals and the association test on generated tracks with known answers.
#include <catch2/catch.hpp>
#include <random>

#include "analysis/mode_stats.h"
#include "analysis/track_bootstrap.h"

using namespace modescope;

namespace {

// `n` tracks of `length` steps, all in category 0, each track in one mode drawn with P(mode 1) = p.
std::vector<EdgeTrack> ConstantTracks(int n, int length, double p, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution coin(p);
  std::vector<EdgeTrack> tracks(n);
  for (EdgeTrack& t : tracks) {
    const int mode = coin(rng) ? 1 : 0;
    t.modes.assign(length, mode);
    t.categories.assign(length, 0);
  }
  return tracks;
}

}  // namespace

TEST_CASE("bootstrap: whole tracks give the width of the track count, not the step count", "[analysis]") {
  // 400 tracks of 20 steps, each in one mode with p = 0.5: the share's standard error is
  // sqrt(0.25 / 400) = 0.025 (tracks are the independent units), so a 95 % interval is about
  // 2 * 1.96 * 0.025 = 0.098 wide; treating the 8000 steps as independent would give 0.022.
  const auto tracks = ConstantTracks(400, 20, 0.5, 11);
  BootstrapOptions o;
  o.resamples = 2000;
  const TrackBootstrap b = BootstrapTracks(tracks, 2, 1, o);
  const Interval& iv = b.share[1][0];
  REQUIRE(iv.valid);
  CHECK(iv.hi - iv.lo == Approx(0.098).margin(0.02));
  const auto counts = CountModeCategory(tracks, 2, 1);
  const double share = static_cast<double>(counts[1][0]) / (counts[0][0] + counts[1][0]);
  CHECK(iv.lo < share);
  CHECK(share < iv.hi);
  // The same seed gives the same interval.
  const TrackBootstrap again = BootstrapTracks(tracks, 2, 1, o);
  CHECK(again.share[1][0].lo == iv.lo);
  CHECK(again.share[1][0].hi == iv.hi);
}

TEST_CASE("bootstrap: identical tracks give a point interval; a category with no edges none", "[analysis]") {
  EdgeTrack t;
  t.modes = {0, 0, 1, 1};
  t.categories = {0, 0, 0, 0};
  t.shifts = {{0, 1, 0.5, -0.2}};
  const std::vector<EdgeTrack> tracks(10, t);
  const TrackBootstrap b = BootstrapTracks(tracks, 2, 2, BootstrapOptions{});
  CHECK(b.share[1][0].lo == Approx(0.5));
  CHECK(b.share[1][0].hi == Approx(0.5));
  CHECK_FALSE(b.share[0][1].valid);
  CHECK(b.d_distance[0][1].lo == Approx(0.5));
  CHECK(b.d_rel_speed[0][1].hi == Approx(-0.2));
  CHECK_FALSE(b.d_distance[1][0].valid);
}

TEST_CASE("association: Cramér's V of hand-computed 2 x 2 tables", "[analysis]") {
  CHECK(CramersV({{10, 0}, {0, 10}}) == Approx(1.0));
  CHECK(CramersV({{5, 5}, {5, 5}}) == Approx(0.0).margin(1e-12));
  // chi^2 = n (ad - bc)^2 / ((a+b)(c+d)(a+c)(b+d)) = 80 * 800^2 / 40^4 = 20; V = sqrt(20 / 80).
  CHECK(CramersV({{30, 10}, {10, 30}}) == Approx(0.5));
  // An empty row takes no part.
  CHECK(CramersV({{30, 10}, {0, 0}, {10, 30}}) == Approx(0.5));
}

TEST_CASE("association: the permutation test tells dependence from independence", "[analysis]") {
  std::mt19937_64 rng(5);
  std::vector<EdgeTrack> dependent(200), independent(200);
  for (size_t i = 0; i < dependent.size(); ++i) {
    const int category = static_cast<int>(rng() % 2), other = static_cast<int>(rng() % 2);
    const int length = 5 + static_cast<int>(rng() % 10);
    dependent[i].modes.assign(length, category);  // the mode is the category
    dependent[i].categories.assign(length, category);
    independent[i].modes.assign(length, other);
    independent[i].categories.assign(length, category);
  }
  const Association d = TestAssociation(dependent, 2, 2, 200, 1);
  CHECK(d.cramers_v == Approx(1.0));
  CHECK(d.p_value == Approx(1.0 / 201));
  CHECK(d.n > 0);
  const Association n = TestAssociation(independent, 2, 2, 200, 1);
  CHECK(n.cramers_v < 0.15);
  CHECK(n.p_value > 0.01);
}

TEST_CASE("labels: only a mode whose interval stands apart gets a label", "[analysis]") {
  auto iv = [](double lo, double hi) { return Interval{lo, hi, true}; };
  // Mode 0 clearly concentrated in A, mode 1 in B; mode 2 overlaps everywhere.
  const std::vector<std::vector<Interval>> share = {
      {iv(0.50, 0.60), iv(0.20, 0.30), iv(0.20, 0.30), iv(0.20, 0.30), iv(0.20, 0.30)},
      {iv(0.10, 0.20), iv(0.40, 0.50), iv(0.30, 0.39), iv(0.30, 0.35), iv(0.30, 0.38)},
      {iv(0.25, 0.35), iv(0.25, 0.35), iv(0.30, 0.40), iv(0.30, 0.40), iv(0.30, 0.40)},
  };
  CHECK(LabelModes(share) == std::vector<std::string>{"aggressive", "mild", "unlabelled"});
  // Touching intervals are not apart.
  auto touching = share;
  touching[0][1] = iv(0.20, 0.50);
  CHECK(LabelModes(touching)[0] == "unlabelled");
}
