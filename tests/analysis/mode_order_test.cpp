// The stated mode order, on hand-made scenario tables.
#include <catch2/catch.hpp>

#include "analysis/mode_effects.h"
#include "analysis/mode_order.h"
#include "model/data/scene.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("mode order: last the mode most concentrated in A, then B, then by share", "[analysis]") {
  // Columns A, B, C, D, none. Mode 0 takes 60 % of A but 1/3 overall; mode 2 leans to B.
  const std::vector<std::array<long, 5>> t = {
      {60, 20, 30, 30, 200},
      {20, 20, 40, 40, 250},
      {20, 60, 30, 30, 150},
  };
  // new mode 0 (most even) = old 1, new 1 (B) = old 2, new 2 (A) = old 0.
  CHECK(CanonicalModeOrder(t) == std::vector<int>{1, 2, 0});
  // Applying the rule to the reordered table changes nothing.
  const std::vector<int> order = CanonicalModeOrder(t);
  std::vector<std::array<long, 5>> reordered;
  for (int k : order) reordered.push_back(t[k]);
  CHECK(CanonicalModeOrder(reordered) == std::vector<int>{0, 1, 2});
}

TEST_CASE("mode order: more modes keep the rest by their share of all edges", "[analysis]") {
  const std::vector<std::array<long, 5>> t = {
      {1, 1, 10, 10, 100},   // 122 edges
      {50, 1, 1, 1, 10},     // A
      {1, 1, 30, 30, 300},   // 362 edges, the largest share
      {1, 40, 1, 1, 10},     // B
  };
  CHECK(CanonicalModeOrder(t) == std::vector<int>{2, 0, 3, 1});
}

TEST_CASE("mode order: composing with a stored order", "[analysis]") {
  CHECK(ComposeModeOrder({}, {2, 0, 1}) == std::vector<int>{2, 0, 1});
  // Stored: reported k is network stored[k]; new k is reported new_to_old[k].
  CHECK(ComposeModeOrder({1, 2, 0}, {2, 0, 1}) == std::vector<int>{0, 1, 2});
}

TEST_CASE("mode order: a null mode first, the others by mean effect, smallest first", "[analysis]") {
  // Reported modes 0..3, the null one reported 2; mode 1 has no measured edge and comes right after it.
  CHECK(NullFirstModeOrder(2, {0.30, 0.0, 0.0, 0.10}, {5, 0, 7, 4}) == std::vector<int>{2, 1, 3, 0});
  CHECK(NullFirstModeOrder(0, {0.0, 0.2, 0.1}, {3, 2, 2}) == std::vector<int>{0, 2, 1});
  // On a model with a null mode: the sums are the own effects (the modes table's effect_m) of the edges of
  // every 10th window, per mode at the last observed step, as `effects` has them. (An edge in the null mode
  // there may be in another at other steps: its own effect need not be 0.)
  ModelOptions o;
  o.null_mode = true;
  o.mode_dim = o.embed = 8;
  o.hidden = 16;
  const Predictor model(o, 7);
  std::vector<double> sum(3, 0.0);
  std::vector<long> edges(3, 0);
  const Scene scene = LoadScene(test::ZaraTest());
  AddEffectsPerMode(model, scene, 10, sum, edges);
  std::vector<double> want_sum(3, 0.0);
  std::vector<long> want_edges(3, 0);
  ForEachEffectRowOfScene(model, scene, EffectsOptions{}, [&](const EffectRow& r) {
    if ((r.step - 7) % 10 != 0) return;  // windows start 7 steps before their last observed one
    want_sum[r.mode] += r.effect[3].final_m;
    ++want_edges[r.mode];
  });
  INFO("edges per mode " << edges[0] << " " << edges[1] << " " << edges[2]);
  CHECK(edges[1] + edges[2] > 0);
  CHECK(edges == want_edges);
  // Equal up to float rounding: the forecasts of a tenth of the windows are batched differently.
  for (int m = 0; m < 3; ++m) CHECK(sum[m] == Approx(want_sum[m]).epsilon(1e-5));
}
