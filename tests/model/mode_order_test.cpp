// The stored mode order is a pure relabelling: reported probabilities are the
// network's in the stored order, futures and the coding rate do not change.
#include <catch2/catch.hpp>

#include "base/user_error.h"
#include "model/internal/coding_rate.h"
#include "model/predictor.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

std::vector<Eigen::Vector2d> Positions() { return {{0, 0}, {1.5, 0.5}, {3, -1}, {0.5, 2}, {-1, -1.5}}; }
std::vector<Eigen::Vector2d> Offsets() { return {{0.4, 0}, {-0.3, 0.1}, {0.1, 0.35}, {0, -0.4}, {0.3, 0.3}}; }

}  // namespace

TEST_CASE("Mode order: reported modes follow the stored order, nothing else changes", "[model]") {
  test::TempDir dir;
  ModelOptions o;
  Predictor model(o, 7);
  const auto before = model.EdgeModes(Positions(), Offsets());
  const Window w = test::MakeWalkWindow({{0, 0}, {1.5f, 0.5f}, {3, -1}}, {{0.4f, 0}, {-0.3f, 0.1f}, {0.1f, 0.35f}});
  const Futures f_before = model.Sample({&w}, 5, 3)[0];

  const std::vector<int> order = {2, 0, 1};
  model.SetModeOrder(order);
  const auto after = model.EdgeModes(Positions(), Offsets());
  REQUIRE(after.size() == before.size());
  REQUIRE(!after.empty());
  for (size_t e = 0; e < after.size(); ++e) {
    CHECK(after[e].agent == before[e].agent);
    for (int k = 0; k < 3; ++k) CHECK(after[e].probs[k] == before[e].probs[order[k]]);
    CHECK(order[after[e].mode] == before[e].mode);
  }
  const Futures f_after = model.Sample({&w}, 5, 3)[0];
  CHECK(f_after.pos_m == f_before.pos_m);
  CHECK(f_after.most_likely_m == f_before.most_likely_m);

  // The order survives a save and a load.
  model.Save(dir.Path("m.pt"));
  const Predictor back = Predictor::Load(dir.Path("m.pt"));
  CHECK(back.Options().mode_order == order);
  const auto loaded = back.EdgeModes(Positions(), Offsets());
  for (size_t e = 0; e < loaded.size(); ++e) CHECK(loaded[e].probs == after[e].probs);
  CHECK(back.Sample({&w}, 5, 3)[0].pos_m == f_before.pos_m);

  // Not a permutation of the three modes: refused, the model unchanged.
  CHECK_THROWS_AS(model.SetModeOrder({0, 0, 1}), UserError);
  CHECK_THROWS_AS(model.SetModeOrder({0, 1}), UserError);
  CHECK_THROWS_AS(model.SetModeOrder({0, 1, 3}), UserError);
  CHECK(model.Options().mode_order == order);
  model.SetModeOrder({});  // back to the network's own order
  CHECK(model.EdgeModes(Positions(), Offsets())[0].probs == before[0].probs);
}

TEST_CASE("Mode order: the coding rate of the modes does not depend on their numbering", "[model]") {
  torch::manual_seed(3);
  const auto z = torch::nn::functional::normalize(torch::randn({40, 16}, torch::kDouble),
                                                  torch::nn::functional::NormalizeFuncOptions().dim(1));
  const auto modes = torch::randint(0, 3, {40}, torch::kLong);
  const auto pi = torch::one_hot(modes, 3).to(torch::kDouble);
  const auto permuted = pi.index_select(1, torch::tensor({2, 0, 1}, torch::kLong));
  const double rc = internal::CodingRateOfModes(z, pi, 0.5).item<double>();
  CHECK(internal::CodingRateOfModes(z, permuted, 0.5).item<double>() == Approx(rc).epsilon(1e-12));
  CHECK(internal::RateReduction(z, permuted, 0.5).item<double>() ==
        Approx(internal::RateReduction(z, pi, 0.5).item<double>()).epsilon(1e-12));
}
