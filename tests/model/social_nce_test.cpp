// The contrastive social term after Social-NCE (model/internal/social_nce.h, docs/MODEL.md): its value
// in closed form, its gradient against central differences, its push away from a close neighbour only,
// and the training pass with and without it.
#include <catch2/catch.hpp>
#include <cmath>

#include "model/internal/batch.h"
#include "model/internal/mode_network.h"
#include "model/internal/predictor_impl.h"
#include "model/internal/social_nce.h"
#include "model/predictor.h"
#include "tests/model/model_test_util.h"
#include "tests/test_util.h"

using namespace modescope;
using namespace modescope::internal;

namespace {

torch::Tensor Points(std::vector<double> xy, int64_t n, int64_t h) {
  return torch::tensor(xy, torch::kDouble).view({n, h, 2});
}

// The ordered pairs of one window of n agents, as MakePairs lays them out.
std::pair<torch::Tensor, torch::Tensor> AllPairs(int64_t n) {
  std::vector<int64_t> i, j;
  for (int64_t a = 0; a < n; ++a)
    for (int64_t b = 0; b < n; ++b)
      if (a != b) i.push_back(a), j.push_back(b);
  return {torch::tensor(i, torch::kLong), torch::tensor(j, torch::kLong)};
}

}  // namespace

TEST_CASE("Social-NCE: the loss in closed form, and 0 for an agent alone", "[model]") {
  // Agent 0 forecast at (0, 0), its truth 0.3 m away; agent 1's truth 0.5 m away on the other side.
  // With radius 0 all nine negatives sit on agent 1: loss_0 = log(1 + 9 exp((0.3 - 0.5) / tau)).
  const auto forecast = Points({0, 0, 4, 4}, 2, 1), truth = Points({0, -0.3, 0.5, 0}, 2, 1);
  const auto [pi, pj] = AllPairs(2);
  const double tau = 0.1;
  const auto loss = SocialNceLoss(forecast, truth, pi, pj, tau, 0.0, 0.0, {});
  CHECK(loss[0].item<double>() == Approx(std::log(1 + 9 * std::exp((0.3 - 0.5) / tau))).epsilon(1e-9));
  // Agent 1: forecast (4, 4), its truth 5.0 m away... its negatives around agent 0's truth.
  const double d_pos = std::hypot(4 - 0.5, 4.0), d_neg = std::hypot(4.0, 4.3);
  CHECK(loss[1].item<double>() == Approx(std::log(1 + 9 * std::exp((d_pos - d_neg) / tau))).epsilon(1e-9));
  // With the radius, the eight compass points at 0.2 m and the centre.
  const auto zone = NceZone(0.2);
  double sum = 0;
  for (int k = 0; k < 9; ++k)
    sum += std::exp((0.3 - std::hypot(0.5 + zone[k][0].item<double>(), zone[k][1].item<double>())) / tau);
  CHECK(SocialNceLoss(forecast, truth, pi, pj, tau, 0.2, 0.0, {})[0].item<double>() ==
        Approx(std::log(1 + sum)).epsilon(1e-9));
  // Alone in its window (no pairs): nothing to contrast, loss 0.
  const torch::Tensor none = torch::empty({0}, torch::kLong);
  CHECK(SocialNceLoss(forecast, truth, none, none, tau, 0.2, 0.0, {}).abs().max().item<double>() == 0.0);
}

TEST_CASE("Social-NCE: its gradient matches central differences, with noise on the keys", "[model]") {
  torch::manual_seed(3);
  const int64_t n = 4, h = 3;
  const auto [pi, pj] = AllPairs(n);
  const auto truth = torch::randn({n, h, 2}, torch::kDouble);
  const NceNoise noise{torch::randn({n, h, 2}, torch::kDouble), torch::randn({pi.size(0), h, 9, 2}, torch::kDouble)};
  const auto forecast = truth + 0.3 * torch::randn({n, h, 2}, torch::kDouble);
  const auto grad = test::CheckGradient(
      [&](const torch::Tensor& f) { return SocialNceLoss(f, truth, pi, pj, 0.1, 0.2, 0.1, noise).sum(); }, forecast,
      "forecast", 1e-6, 1e-8);
  CHECK(grad.abs().max().item<double>() > 0.1);  // not a vanishing gradient checked against itself
}

TEST_CASE("Social-NCE: it pushes the forecast away from a close neighbour's future, not from a far one's", "[model]") {
  // Agent 0 forecast at the origin, its truth 0.3 m below; agent 1 will be 0.25 m to its right; agent 2 far.
  const double tau = 0.1;
  auto grad_with = [&](std::vector<double> others) {
    std::vector<double> f{0, 0}, t{0, -0.3};
    for (size_t k = 0; k < others.size(); k += 2) {
      f.insert(f.end(), {others[k], others[k + 1]});
      t.insert(t.end(), {others[k], others[k + 1]});
    }
    const int64_t n = static_cast<int64_t>(f.size() / 2);
    auto forecast = Points(f, n, 1).requires_grad_(true);
    const auto [pi, pj] = AllPairs(n);
    SocialNceLoss(forecast, Points(t, n, 1), pi, pj, tau, 0.2, 0.0, {})[0].backward();
    return forecast.grad()[0][0].clone();  // agent 0's, [2]
  };
  const auto alone = grad_with({}), near = grad_with({0.25, 0}), far = grad_with({6, 6}), both = grad_with({0.25, 0, 6, 6});
  // Gradient descent moves the forecast by -grad. Alone, the positive is the only key: no gradient. The near
  // neighbour adds a step away from it (-x) and, as the positive's share falls below 1, one towards the
  // truth (-y).
  CHECK(alone.abs().max().item<double>() == 0.0);
  const auto push = -(near - alone);
  INFO("push from the near neighbour " << push[0].item<double>() << ", " << push[1].item<double>());
  CHECK(push[0].item<double>() < -1.0);
  CHECK(push[1].item<double>() < -1.0);
  // The far one (8.5 m away) weighs exp(-85): nothing, alone or beside the near one.
  CHECK((far - alone).abs().max().item<double>() < 1e-12);
  CHECK((both - near).abs().max().item<double>() < 1e-12);
}

TEST_CASE("Social-NCE: the training pass gives the term only when it weighs, and leaves the others as they were",
          "[model]") {
  std::vector<Window> windows = BuildFolderWindows(test::EthUcyDir() + "/hotel/train", WindowOptions{});
  windows.resize(6);
  std::vector<const Window*> ptrs;
  for (const Window& w : windows) ptrs.push_back(&w);
  ModelOptions o;
  o.offset_base = OffsetBase::kCv;
  o.mode_dim = o.embed = 8;
  o.hidden = 16;
  auto pass = [&](double weight) {
    ModelOptions with = o;
    with.social_nce = weight;
    Predictor model(with, 4);
    ImplOf(model).net->train();
    Batch b = MakeBatch(ptrs);
    b.window_noise_seed = {1, 2, 3, 4, 5, 6};
    auto gen = MakeGenerator(0);
    return ImplOf(model).net->ForwardTeacher(b, gen, false, nullptr, true);
  };
  const TeacherOutput without = pass(0), with = pass(1);
  CHECK(!without.nce.defined());
  REQUIRE(with.nce.defined());
  CHECK(std::isfinite(with.nce.item<double>()));
  CHECK(with.nce.item<double>() > 0);
  // The keys' noise comes after every other draw of the pass: the other terms are bit for bit the same.
  CHECK(with.mdn.item<float>() == without.mdn.item<float>());
  CHECK(with.social.item<float>() == without.social.item<float>());
  CHECK(with.rollout.item<float>() == without.rollout.item<float>());
}
