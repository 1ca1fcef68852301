#include <catch2/catch.hpp>

#include "analysis/rule_accuracy.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("Rule accuracy: each neighbourhood rule drives the rollouts it scores", "[analysis]") {
  Predictor model(ModelOptions{}, 21);
  // Two or three agents never collinear: their Voronoi cells all touch, so voronoi is
  // "all". The third window's second walker is 30 m away: outside radius:4, a Voronoi neighbour.
  std::vector<Window> windows = {
      test::MakeWalkWindow({{0, 0}, {1.5f, 0.5f}, {3, -1}}, {{0.4f, 0}, {-0.3f, 0.1f}, {0.1f, 0.35f}}),
      test::MakeWalkWindow({{0, 0}, {2, 1}, {1, 3}}, {{0.3f, 0.1f}, {-0.2f, 0}, {0, -0.3f}}),
      test::MakeWalkWindow({{0, 0}, {0, 30}}, {{0.3f, 0}, {0.3f, 0}}),
  };
  const auto rules = std::vector<Neighborhood>{Neighborhood::Parse("radius:4"), Neighborhood::Parse("voronoi"),
                                               Neighborhood::Parse("all"), Neighborhood::Parse("radius:0.01")};
  const auto acc = AccuracyUnderRules(model, windows, rules, 4, 7);
  REQUIRE(acc.size() == 4);
  CHECK(acc[0].rule == "radius:4");
  CHECK(acc[1].rule == "voronoi");
  // The model's own rule runs natively and gives exactly what Evaluate gives.
  const Metrics own = Evaluate(model, windows, 4, 7);
  CHECK(acc[0].metrics.ade_ped == own.ade_ped);
  CHECK(acc[0].metrics.fde_joint == own.fde_joint);
  CHECK(acc[0].metrics.agents == 8);
  // Given the caller's own-rule metrics, it reuses them for the model's rule only.
  Metrics marked = own;
  marked.ade_ped = -1;
  const auto reused = AccuracyUnderRules(model, windows, {rules[0], rules[1]}, 4, 7, &marked);
  CHECK(reused[0].metrics.ade_ped == -1);
  CHECK(reused[1].metrics.ade_ped == acc[1].metrics.ade_ped);
  // Two or three non-collinear agents: Voronoi neighbours are everyone.
  CHECK(acc[1].metrics.ade_ped == Approx(acc[2].metrics.ade_ped).epsilon(1e-6));
  CHECK(acc[1].metrics.fde_k1 == Approx(acc[2].metrics.fde_k1).epsilon(1e-6));
  // The far walker joins under "all", not under radius:4; a tiny radius removes every edge.
  CHECK(std::abs(acc[2].metrics.ade_k1 - acc[0].metrics.ade_k1) > 1e-6);
  CHECK(std::abs(acc[3].metrics.ade_k1 - acc[0].metrics.ade_k1) > 1e-6);
}

TEST_CASE("Rule accuracy: analysis's radius rule through the edge rule equals the model's own", "[analysis]") {
  // Same seed, same shapes: the same weights; only the model's own radius differs.
  ModelOptions own4, own3;
  own3.neighborhood = Neighborhood::Parse("radius:3");
  Predictor a(own4, 33), b(own3, 33);
  std::vector<Window> windows = {
      test::MakeWalkWindow({{0, 0}, {3.5f, 0.5f}, {1, 2.5f}, {6, 6}}, {{0.4f, 0}, {-0.3f, 0.1f}, {0.1f, -0.3f}, {-0.3f, -0.3f}})};
  const Metrics native = Evaluate(a, windows, 3, 2);
  const auto through_rule = AccuracyUnderRules(b, windows, {Neighborhood::Parse("radius:4")}, 3, 2);
  CHECK(through_rule[0].metrics.ade_ped == Approx(native.ade_ped).epsilon(1e-6));
  CHECK(through_rule[0].metrics.fde_joint == Approx(native.fde_joint).epsilon(1e-6));
  CHECK(through_rule[0].metrics.ade_k1 == Approx(native.ade_k1).epsilon(1e-6));
  // And the model's own 3 m rule gives something else on this window (3.5 m and 2.7 m pairs).
  CHECK(std::abs(Evaluate(b, windows, 3, 2).ade_k1 - native.ade_k1) > 1e-6);
}
