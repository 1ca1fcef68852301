// rate-check's measure (analysis/rate_reduction_check.h) on steps built so that the answer is known.
#include <catch2/catch.hpp>
#include <random>

#include "analysis/rate_reduction_check.h"

using namespace modescope;

namespace {

constexpr int kModes = 3, kDim = 6;

// Edge e belongs to group[e]; its G slices are built by `slice(group, mode)`, a unit direction
// plus a little noise. Subspace g of the feature space is coordinates 2g and 2g + 1.
Eigen::VectorXf InSubspace(int g, std::mt19937& rng) {
  std::normal_distribution<float> n;
  Eigen::VectorXf v = Eigen::VectorXf::Zero(kDim);
  v(2 * g) = n(rng);
  v(2 * g + 1) = n(rng);
  for (int c = 0; c < kDim; ++c) v(c) += 0.02f * n(rng);
  return v;
}

// Every slice of an edge lies in its group's subspace: the edges of a group are alike
// whatever the mode.
StepEdgeSlices GroupedStep(int edges, std::mt19937& rng) {
  StepEdgeSlices s;
  s.slices.resize(edges, kModes * kDim);
  for (int e = 0; e < edges; ++e) {
    const int group = e % kModes;
    s.mode.push_back(group);
    for (int g = 0; g < kModes; ++g) s.slices.block(e, g * kDim, 1, kDim) = InSubspace(group, rng).transpose();
  }
  return s;
}

std::vector<StepRateReduction> Measure(const std::vector<StepEdgeSlices>& steps, const RateCheckOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<StepRateReduction> out;
  for (const auto& s : steps) out.push_back(RateReductionAtStep(s, kModes, o, rng));
  return out;
}

}  // namespace

TEST_CASE("Rate check: a partition that follows the feature subspaces scores clearly above random", "[analysis]") {
  std::mt19937 rng(4);
  std::vector<StepEdgeSlices> steps;
  for (int t = 0; t < 12; ++t) steps.push_back(GroupedStep(24, rng));
  RateCheckOptions o;
  const RateCheck c = SummariseRateCheck(Measure(steps, o), 12 * 24, kModes, o);
  CHECK(c.steps == 12);
  // Three orthogonal planes: the grouped partition codes each in its plane, a shuffle mixes them.
  CHECK(c.shared.ratio > 2.0);
  CHECK(c.shared.lo > 1.5);
  CHECK(c.own.ratio > 2.0);
  CHECK(c.shared.lo <= c.shared.ratio);
  CHECK(c.shared.ratio <= c.shared.hi);

  SECTION("a relabelled copy scores the same") {
    const std::vector<int> perm{2, 0, 1};  // new label of old mode m
    std::vector<StepEdgeSlices> relabelled = steps;
    for (auto& s : relabelled) {
      for (int& m : s.mode) m = perm[m];
      Eigen::MatrixXf moved(s.slices.rows(), s.slices.cols());
      for (int m = 0; m < kModes; ++m) moved.middleCols(perm[m] * kDim, kDim) = s.slices.middleCols(m * kDim, kDim);
      s.slices = moved;
    }
    const RateCheck r = SummariseRateCheck(Measure(relabelled, o), 12 * 24, kModes, o);
    CHECK(r.own.model_mean == Approx(c.own.model_mean).epsilon(1e-6));
    CHECK(r.own.random_mean == Approx(c.own.random_mean).epsilon(1e-6));
    CHECK(r.shared.model_mean == Approx(c.shared.model_mean).epsilon(1e-6));
    CHECK(r.shared.ratio == Approx(c.shared.ratio).epsilon(1e-6));
  }
  SECTION("a random partition scores as random") {
    // More steps than above: the interval is over steps, and a random labelling's own
    // reduction varies from step to step as much as the baseline's.
    std::vector<StepEdgeSlices> shuffled;
    std::mt19937 deal(11);
    for (int t = 0; t < 60; ++t) {
      shuffled.push_back(GroupedStep(24, rng));
      std::shuffle(shuffled.back().mode.begin(), shuffled.back().mode.end(), deal);
    }
    const RateCheck r = SummariseRateCheck(Measure(shuffled, o), 60 * 24, kModes, o);
    CHECK(r.shared.ratio == Approx(1.0).margin(0.15));
    CHECK(r.shared.lo < 1.0);
    CHECK(r.shared.hi > 1.0);
  }
}

TEST_CASE("Rate check: mode-specific slices make any partition score alike in the chosen slice", "[analysis]") {
  // The paper's term as the issue measured it: slice g of every edge lies in subspace g, so
  // whatever the labelling, each mode's rows sit in that mode's own subspace.
  std::mt19937 rng(8);
  std::vector<StepEdgeSlices> steps;
  for (int t = 0; t < 12; ++t) {
    StepEdgeSlices s;
    s.slices.resize(24, kModes * kDim);
    for (int e = 0; e < 24; ++e) {
      s.mode.push_back(e % kModes);
      for (int g = 0; g < kModes; ++g) s.slices.block(e, g * kDim, 1, kDim) = InSubspace(g, rng).transpose();
    }
    steps.push_back(s);
  }
  RateCheckOptions o;
  const RateCheck c = SummariseRateCheck(Measure(steps, o), 12 * 24, kModes, o);
  CHECK(c.own.ratio == Approx(1.0).margin(0.05));
  CHECK(c.own.model_mean > 1.0);  // a large reduction, bought by the weights, not by the partition
  // The mean of the slices is the same for every edge: no partition stands out there either.
  CHECK(c.shared.ratio == Approx(1.0).margin(0.15));

  SECTION("the shared option scores the shared feature in both columns") {
    RateCheckOptions shared = o;
    shared.own_is_shared = true;
    const RateCheck s = SummariseRateCheck(Measure(steps, shared), 12 * 24, kModes, shared);
    CHECK(s.own.model_mean == Approx(s.shared.model_mean));
    CHECK(s.own_feature.find("shared") != std::string::npos);
  }
}

TEST_CASE("Rate check: bad options name the option", "[analysis]") {
  RateCheckOptions o;
  o.partitions = 0;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("--partitions"));
  o = RateCheckOptions();
  o.resamples = 0;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("--resamples"));
}
