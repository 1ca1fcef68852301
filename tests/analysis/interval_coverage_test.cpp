// Coverage of every interval the project reports: over many repetitions on draws with a known
// answer, a 95 % interval must hold the true value about 95 % of the time, and a 90 % interval
// must not pass for a 95 % one. The seeds are fixed, so the counts are repeatable; the bounds are
// the binomial spread of the count around its level (1000 repetitions: a standard error of 0.7 %
// at 95 % and 0.9 % at 90 %) plus the percentile bootstrap's known shortfall for small samples
// (about one point at 50 units): 95 % intervals must cover 92.5-97.5 % of the time, 90 % ones
// 87-92.5 %, so that neither passes for the other.
#include <catch2/catch.hpp>
#include <random>

#include "analysis/cluster_bootstrap.h"
#include "analysis/track_bootstrap.h"

using namespace modescope;

namespace {

constexpr int kRepetitions = 1000;

// ClusterMeans (effects, outcomes, the social share): 50 units of 1 to 6 rows each, rows of a unit
// sharing its unit's draw (row = unit effect + noise), true mean `mean`. Returns the share of
// repetitions whose interval at `level` holds the true mean, and (through naive) the share of a
// row bootstrap's that would (each row its own unit), which ignores the dependence.
double ClusterCoverage(double level, double* naive = nullptr) {
  const double mean = 1.5;
  std::mt19937_64 rng(20261222);
  std::normal_distribution<double> unit_effect(0, 1), noise(0, 0.5);
  std::uniform_int_distribution<int> rows(1, 6);
  int covered = 0, naive_covered = 0;
  BootstrapOptions o;
  o.resamples = 400;
  o.level = level;
  for (int rep = 0; rep < kRepetitions; ++rep) {
    ClusterMeans clustered(1), per_row(1);
    int row_no = 0;
    for (int u = 0; u < 50; ++u) {
      const double effect = unit_effect(rng);
      for (int r = rows(rng); r > 0; --r) {
        const double v = mean + effect + noise(rng);
        clustered.Add(u, 0, v);
        per_row.Add(row_no++, 0, v);
      }
    }
    o.seed = rep + 1;
    const Interval c = clustered.Intervals(o)[0], n = per_row.Intervals(o)[0];
    covered += c.valid && c.lo <= mean && mean <= c.hi;
    naive_covered += n.valid && n.lo <= mean && mean <= n.hi;
  }
  if (naive) *naive = static_cast<double>(naive_covered) / kRepetitions;
  return static_cast<double>(covered) / kRepetitions;
}

// The share of kRepetitions track bootstraps at `level` whose interval holds `truth`: repetition r
// resamples (seed r + 1) the tracks `draw` makes and reads its interval with `pick`.
template <class Draw, class Pick>
double TrackCoverage(double level, double truth, Draw draw, Pick pick) {
  int covered = 0;
  BootstrapOptions o;
  o.resamples = 400;
  o.level = level;
  for (int rep = 0; rep < kRepetitions; ++rep) {
    const std::vector<EdgeTrack> tracks = draw();
    o.seed = rep + 1;
    const Interval iv = pick(BootstrapTracks(tracks, 2, 1, o));
    covered += iv.valid && iv.lo <= truth && truth <= iv.hi;
  }
  return static_cast<double>(covered) / kRepetitions;
}

// BootstrapTracks' share P(mode 1 | category 0) (`stats`, Fig. 5): 200 tracks of 10 steps, each
// in one mode, mode 1 with probability p: the true share is p (off the 1/200 grid of the estimates,
// where a discrete estimate would sit on the interval's ends and over-cover).
double ShareCoverage(double level) {
  const double p = 0.313;
  std::mt19937_64 rng(7);
  std::bernoulli_distribution coin(p);
  auto draw = [&] {
    std::vector<EdgeTrack> tracks(200);
    for (EdgeTrack& t : tracks) {
      t.modes.assign(10, coin(rng) ? 1 : 0);
      t.categories.assign(10, 0);
    }
    return tracks;
  };
  return TrackCoverage(level, p, draw, [](const TrackBootstrap& b) { return b.share[1][0]; });
}

// BootstrapTracks' mean change of distance at a shift 0 -> 1 (`stats`, Fig. 7): 80 tracks with one
// shift each, its change drawn from N(0.4, 0.3^2); the true mean is 0.4.
double ShiftCoverage(double level) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> change(0.4, 0.3);
  auto draw = [&] {
    std::vector<EdgeTrack> tracks(80);
    for (EdgeTrack& t : tracks) {
      t.modes = {0, 1};
      t.categories = {0, 0};
      t.shifts.push_back({0, 1, change(rng), 0});
    }
    return tracks;
  };
  return TrackCoverage(level, 0.4, draw, [](const TrackBootstrap& b) { return b.d_distance[0][1]; });
}

}  // namespace

TEST_CASE("Coverage: the cluster bootstrap's 95 % interval holds the true mean about 95 % of the time", "[analysis]") {
  double naive = 0;
  const double c95 = ClusterCoverage(0.95, &naive);
  INFO("95 %: " << c95 << ", the same rows resampled one by one: " << naive);
  CHECK(c95 >= 0.925);
  CHECK(c95 <= 0.975);
  // Resampling rows as if independent is too narrow for rows that share their unit's draw.
  CHECK(naive < 0.90);
  const double c90 = ClusterCoverage(0.90);
  INFO("90 %: " << c90);
  CHECK(c90 >= 0.87);
  CHECK(c90 < 0.925);  // a 90 % interval does not pass as a 95 % one
}

TEST_CASE("Coverage: the track bootstrap's shares and shift means hold the truth about 95 % of the time", "[analysis]") {
  const double s95 = ShareCoverage(0.95), s90 = ShareCoverage(0.90);
  INFO("share: 95 % " << s95 << ", 90 % " << s90);
  CHECK(s95 >= 0.925);
  CHECK(s95 <= 0.975);
  CHECK(s90 < 0.925);
  CHECK(s90 >= 0.87);
  const double d95 = ShiftCoverage(0.95), d90 = ShiftCoverage(0.90);
  INFO("shift: 95 % " << d95 << ", 90 % " << d90);
  CHECK(d95 >= 0.925);
  CHECK(d95 <= 0.975);
  CHECK(d90 < 0.925);
  CHECK(d90 >= 0.87);
}
