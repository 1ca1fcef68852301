// The null mode (docs/MODEL.md, "The null mode"): network mode 0 adds exactly nothing to eta, stays so
// through training, is stored in the checkpoint and is put first by order-modes.
#include <catch2/catch.hpp>

#include "base/user_error.h"
#include "model/edge_effects.h"
#include "model/internal/batch.h"
#include "model/internal/predictor_impl.h"
#include "model/internal/social_term.h"
#include "model/internal/train_step.h"
#include "model/predictor.h"
#include "model/data/scene.h"
#include "tests/model/model_test_util.h"
#include "tests/test_util.h"

using namespace modescope;
using namespace modescope::internal;
using modescope::test::Parameter;

namespace {

ModelOptions SmallNullModel() {
  ModelOptions o = test::SmallCvModel();
  o.null_mode = true;
  return o;
}

}  // namespace

TEST_CASE("Null mode: an edge held in it changes no forecast, on every edge of zara1's test split", "[model]") {
  const Predictor model(SmallNullModel(), 5);  // untrained: the null mode is so by construction
  const std::vector<Scene> scenes = LoadScenes(test::EthUcyDir() + "/zara1/test");
  long edges = 0, moved_by_others = 0;
  double null_moved = 0;
  for (const Scene& scene : scenes) {
    const std::vector<Window> windows = BuildWindows(scene, model.Options().window);
    std::vector<const Window*> ptrs;
    for (const Window& w : windows) ptrs.push_back(&w);
    for (const auto& window_effects : EdgeEffects(model, ptrs))
      for (const EdgeEffect& e : window_effects) {
        ++edges;
        const std::vector<float>& left_out = e.forecast_m[LeftOutIndex(3)];
        double moved = 0;
        for (size_t k = 0; k < left_out.size(); ++k) {
          null_moved = std::max(null_moved, std::abs(double(e.forecast_m[0][k]) - left_out[k]));
          moved = std::max({moved, std::abs(double(e.forecast_m[1][k]) - left_out[k]),
                            std::abs(double(e.forecast_m[2][k]) - left_out[k])});
        }
        if (moved > 1e-4) ++moved_by_others;
      }
  }
  INFO(edges << " edges; " << moved_by_others << " moved by mode 2 or 3; the null mode moves one by " << null_moved);
  REQUIRE(edges > 1000);
  // The null edge adds + 0 to eta; what differs is the float rounding of the other edges' products, whose
  // matrix is one row longer (a different blocking): float precision on positions of tens of metres.
  CHECK(null_moved < 1e-5);
  CHECK(moved_by_others > edges / 2);  // the other modes do move forecasts: the check above can fail
}

TEST_CASE("Null mode: training never moves its slice's weights, and moves the others'", "[model]") {
  Predictor model(SmallNullModel(), 2);
  auto& net = ImplOf(model).net;
  net->train();
  const int64_t r = 8;
  const torch::Tensor w = Parameter(net, "edge_embed.weight"), bias = Parameter(net, "edge_embed.bias");
  const torch::Tensor before = w.clone();
  std::vector<Window> windows = BuildFolderWindows(test::EthUcyDir() + "/hotel/train", WindowOptions{});
  windows.resize(16);
  std::vector<const Window*> ptrs;
  for (const Window& win : windows) ptrs.push_back(&win);
  torch::optim::RMSprop opt(net->parameters(), torch::optim::RMSpropOptions(1e-2));
  for (int it = 0; it < 4; ++it) {
    BatchDraws draws;
    for (size_t i = 0; i < ptrs.size(); ++i) draws.noise_seed.push_back(100 * it + i);
    TrainStep(net, opt, ptrs, draws, LossWeights{0.1, 0, 1, 1}, 10.0, nullptr, false);
  }
  CHECK(w.narrow(0, 0, r).abs().max().item<float>() == 0.f);
  CHECK(bias.narrow(0, 0, r).abs().max().item<float>() == 0.f);
  CHECK((w.narrow(0, r, 2 * r) - before.narrow(0, r, 2 * r)).abs().max().item<float>() > 1e-4f);
}

TEST_CASE("Null mode and the contrastive term: options round-trip, old checkpoints read as without", "[model]") {
  ModelOptions o = SmallNullModel();
  o.social_nce = 0.5;
  o.nce_temperature = 0.2;
  o.nce_horizon = 6;
  o.nce_radius = 0.3;
  o.nce_noise = 0.05;
  const ModelOptions back = ModelOptions::FromJson(o.ToJson(), "test");
  CHECK(back.null_mode);
  CHECK(back.NullNetworkMode() == 0);
  CHECK(back.social_nce == 0.5);
  CHECK(back.nce_temperature == 0.2);
  CHECK(back.nce_horizon == 6);
  CHECK(back.nce_radius == 0.3);
  CHECK(back.nce_noise == 0.05);
  CHECK(back.ToJson() == o.ToJson());
  // Without either, the JSON is as before both existed (older checkpoints' digests stay).
  const ModelOptions plain;
  CHECK(plain.ToJson().find("null_mode") == std::string::npos);
  CHECK(plain.ToJson().find("social_nce") == std::string::npos);
  CHECK(!ModelOptions::FromJson(plain.ToJson(), "test").null_mode);
  CHECK(ModelOptions::FromJson(plain.ToJson(), "test").social_nce == 0);
  // Through a checkpoint file.
  test::TempDir dir;
  Predictor(o, 3).Save(dir.Path("m.pt"));
  const Predictor loaded = Predictor::Load(dir.Path("m.pt"));
  CHECK(loaded.Options().ToJson() == o.ToJson());
  // Bad values: one line naming the option.
  ModelOptions bad = o;
  bad.variant = Variant::kV4;
  CHECK_THROWS_WITH(bad.Check(), Catch::Contains("--null-mode"));
  bad = o;
  bad.modes = 1;
  CHECK_THROWS_WITH(bad.Check(), Catch::Contains("--null-mode"));
  bad = o;
  bad.nce_horizon = 13;
  CHECK_THROWS_WITH(bad.Check(), Catch::Contains("--nce-horizon: expected 1 to 12"));
  bad = o;
  bad.nce_temperature = 0;
  CHECK_THROWS_WITH(bad.Check(), Catch::Contains("--nce-temperature"));
  bad = o;
  bad.social_nce = -1;
  CHECK_THROWS_WITH(bad.Check(), Catch::Contains("--social-nce"));
}

TEST_CASE("Null prior: the KL in closed form; training with it moves edges into the null mode", "[model]") {
  const auto log_p = torch::log(torch::tensor({0.5, 0.25, 0.25, 0.2, 0.4, 0.4}, torch::kDouble).view({2, 3}));
  const double want = 0.5 * std::log(0.5 / 0.9) + 2 * 0.25 * std::log(0.25 / 0.05) + 0.2 * std::log(0.2 / 0.9) +
                      2 * 0.4 * std::log(0.4 / 0.05);
  CHECK(NullPriorKl(log_p, 0.9).item<double>() == Approx(want).epsilon(1e-12));
  CHECK(NullPriorKl(torch::log(torch::tensor({0.9, 0.05, 0.05}, torch::kDouble).view({1, 3})), 0.9).item<double>() ==
        Approx(0).margin(1e-15));  // at the prior itself: 0

  // The same training with and without the prior: the mean probability of the null mode on the edges of
  // real windows rises with it.
  std::vector<Window> windows = BuildFolderWindows(test::EthUcyDir() + "/hotel/train", WindowOptions{});
  windows.resize(16);
  std::vector<const Window*> ptrs;
  for (const Window& win : windows) ptrs.push_back(&win);
  auto null_share_after = [&](double prior) {
    ModelOptions o = SmallNullModel();
    o.null_prior = prior;
    Predictor model(o, 2);
    auto& net = ImplOf(model).net;
    net->train();
    torch::optim::RMSprop opt(net->parameters(), torch::optim::RMSpropOptions(1e-2));
    for (int it = 0; it < 20; ++it) {
      BatchDraws draws;
      for (size_t i = 0; i < ptrs.size(); ++i) draws.noise_seed.push_back(100 * it + i);
      TrainStep(net, opt, ptrs, draws, LossWeights{0.1, 0, 1, 0}, 10.0, nullptr, false);
    }
    double sum = 0;
    long edges = 0;
    for (const Window& w : windows) {
      std::vector<Eigen::Vector2d> pos, offset;
      for (int a = 0; a < w.NumAgents(); ++a) {
        pos.emplace_back(w.Pos(a, 7, 0), w.Pos(a, 7, 1));
        offset.emplace_back(w.Offset(a, 7, 0), w.Offset(a, 7, 1));
      }
      for (const EdgeMode& e : model.EdgeModes(pos, offset)) sum += e.probs[0], ++edges;
    }
    REQUIRE(edges > 10);
    return sum / edges;
  };
  const double without = null_share_after(0), with = null_share_after(0.9);
  INFO("mean p(null) without the prior " << without << ", with it " << with);
  CHECK(with > without + 0.2);
  CHECK(with > 0.5);
}

TEST_CASE("Null prior: its weight scales the term, and round-trips", "[model]") {
  std::vector<Window> windows = BuildFolderWindows(test::EthUcyDir() + "/hotel/train", WindowOptions{});
  windows.resize(4);
  std::vector<const Window*> ptrs;
  for (const Window& win : windows) ptrs.push_back(&win);
  auto term = [&](double weight) {
    ModelOptions o = SmallNullModel();
    o.null_prior = 0.9;
    o.null_prior_weight = weight;
    Predictor model(o, 3);
    ImplOf(model).net->train();
    Batch b = MakeBatch(ptrs);
    b.window_noise_seed = {1, 2, 3, 4};
    auto gen = MakeGenerator(0);
    return ImplOf(model).net->ForwardTeacher(b, gen).null_prior.item<double>();
  };
  const double one = term(1), twentieth = term(0.05);
  CHECK(one > 0);
  CHECK(twentieth == Approx(0.05 * one).epsilon(1e-6));
  ModelOptions o = SmallNullModel();
  o.null_prior = 0.9;
  CHECK(o.ToJson().find("null_prior_weight") == std::string::npos);  // 1: absent
  o.null_prior_weight = 0.05;
  CHECK(ModelOptions::FromJson(o.ToJson(), "test").null_prior_weight == 0.05);
  o.null_prior_weight = 0;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("--null-prior-weight"));
}
