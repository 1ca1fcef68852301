// The single forecast's options (Predictor::Sample's `single`, docs/MODEL.md "A single forecast").
#include <catch2/catch.hpp>
#include <cmath>

#include "base/user_error.h"
#include "model/predictor.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

const SingleForecast kAll[] = {SingleForecast::kMode, SingleForecast::kMixtureMean, SingleForecast::kSampleMean,
                               SingleForecast::kLikelySample, SingleForecast::kMedoid};

double PathDistance(const Futures& f, int s, int q, int a) {
  double sum = 0;
  for (int t = 0; t < f.pred_steps; ++t)
    sum += std::hypot(f.At(s, a, t, 0) - f.At(q, a, t, 0), f.At(s, a, t, 1) - f.At(q, a, t, 1));
  return sum;
}

}  // namespace

TEST_CASE("Single forecast: each option from the same draws, each as defined", "[model]") {
  const Window w = test::MakeWalkWindow({{0, 0}, {1.5f, 0.5f}, {3, -1}}, {{0.4f, 0}, {-0.3f, 0.1f}, {0.1f, 0.35f}});
  ModelOptions o;
  Predictor model(o, 5);
  const int k = 9;
  std::vector<Futures> by;
  for (SingleForecast s : kAll) by.push_back(model.Sample({&w}, k, 3, {}, s)[0]);
  // The samples and their densities do not depend on the option.
  for (const Futures& f : by) {
    CHECK(f.pos_m == by[0].pos_m);
    CHECK(f.log_density == by[0].log_density);
    REQUIRE(f.log_density.size() == static_cast<size_t>(k * f.agents));
    for (float l : f.log_density) CHECK(std::isfinite(l));
  }
  const Futures& mean = by[2];
  const Futures& likely = by[3];
  const Futures& medoid = by[4];
  for (int a = 0; a < mean.agents; ++a) {
    INFO("agent " << a);
    // mean: the average of the samples.
    for (int t = 0; t < mean.pred_steps; ++t)
      for (int xy = 0; xy < 2; ++xy) {
        double sum = 0;
        for (int s = 0; s < k; ++s) sum += mean.At(s, a, t, xy);
        CHECK(mean.MostLikely(a, t, xy) == Approx(sum / k).margin(1e-6));
      }
    // likely: the sample with the largest density.
    int best = 0;
    for (int s = 1; s < k; ++s)
      if (likely.log_density[s * likely.agents + a] > likely.log_density[best * likely.agents + a]) best = s;
    for (int t = 0; t < likely.pred_steps; ++t) CHECK(likely.MostLikely(a, t, 0) == likely.At(best, a, t, 0));
    // medoid: a sample whose summed distance to the others is the least.
    int chosen = -1;
    for (int s = 0; s < k && chosen < 0; ++s) {
      bool same = true;
      for (int t = 0; t < medoid.pred_steps && same; ++t)
        same = medoid.MostLikely(a, t, 0) == medoid.At(s, a, t, 0) && medoid.MostLikely(a, t, 1) == medoid.At(s, a, t, 1);
      if (same) chosen = s;
    }
    REQUIRE(chosen >= 0);
    double mine = 0;
    for (int q = 0; q < k; ++q) mine += PathDistance(medoid, chosen, q, a);
    for (int s = 0; s < k; ++s) {
      double other = 0;
      for (int q = 0; q < k; ++q) other += PathDistance(medoid, s, q, a);
      CHECK(mine <= other + 1e-6);
    }
  }
  // The two fed-back rollouts differ where the mixture has several components.
  CHECK(by[0].most_likely_m != by[1].most_likely_m);
}

TEST_CASE("Single forecast: with one component the mixture's mean is its mode", "[model]") {
  const Window w = test::MakeWalkWindow({{0, 0}, {1.5f, 0.5f}}, {{0.4f, 0}, {-0.3f, 0.1f}});
  ModelOptions o;
  o.components = 1;
  Predictor model(o, 2);
  const Futures mode = model.Sample({&w}, 3, 1, {}, SingleForecast::kMode)[0];
  const Futures mean = model.Sample({&w}, 3, 1, {}, SingleForecast::kMixtureMean)[0];
  CHECK(mode.most_likely_m == mean.most_likely_m);
}

TEST_CASE("Single forecast: names parse both ways, a bad name names the option", "[model]") {
  for (SingleForecast s : kAll) CHECK(ParseSingleForecast(Name(s)) == s);
  CHECK_THROWS_WITH(ParseSingleForecast("median"), Catch::Contains("--single"));
}
