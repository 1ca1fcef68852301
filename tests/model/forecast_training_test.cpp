// Training options for the single forecast (docs/MODEL.md): offsets as corrections of constant
// velocity, the rollout term and the epoch chosen by what is reported.
#include <catch2/catch.hpp>
#include <cmath>

#include "base/user_error.h"
#include "model/data/baselines.h"
#include "model/evaluate.h"
#include "model/internal/mdn.h"
#include "model/internal/predictor_impl.h"
#include "model/predictor.h"
#include "model/data/scene.h"
#include "model/trainer.h"
#include "tests/model/model_test_util.h"
#include "tests/test_util.h"

using namespace modescope;
using namespace modescope::internal;
using modescope::test::Parameter;
using modescope::test::SmallCvModel;
using modescope::test::MakeWalkWindow;

namespace {

// The first hotel training windows: real walks, some with neighbours inside the radius.
std::vector<Window> HotelWindows(size_t n) {
  std::vector<Window> w = BuildFolderWindows(test::EthUcyDir() + "/hotel/train", WindowOptions{});
  REQUIRE(w.size() >= n);
  w.resize(n);
  return w;
}


}  // namespace

TEST_CASE("Offsets from CV: with the mixture's means at zero the single forecast is the cv baseline's, exactly",
          "[model]") {
  const std::vector<Window> windows = HotelWindows(6);
  Predictor model(SmallCvModel(), 3);
  {
    // The head's output all zero: every component's mean (and log sigma) is 0.
    torch::NoGradGuard no_grad;
    Parameter(ImplOf(model).net, "head.weight").zero_();
    Parameter(ImplOf(model).net, "head.bias").zero_();
  }
  std::vector<const Window*> ptrs;
  for (const Window& w : windows) ptrs.push_back(&w);
  const WindowOptions wo;
  for (SingleForecast single : {SingleForecast::kMixtureMean, SingleForecast::kMode}) {
    const std::vector<Futures> f = model.Sample(ptrs, 4, 7, {}, single);
    for (size_t i = 0; i < windows.size(); ++i) {
      const Futures cv = PredictConstantVelocity(windows[i], wo.obs_steps, wo.pred_steps);
      INFO("window " << i << ", single " << Name(single));
      CHECK(f[i].most_likely_m == cv.pos_m);  // bit for bit
    }
  }
  // A paper-based model (offsets from zero) with the same zero head stands still instead.
  ModelOptions paper = SmallCvModel();
  paper.offset_base = OffsetBase::kZero;
  Predictor still(paper, 3);
  {
    torch::NoGradGuard no_grad;
    Parameter(ImplOf(still).net, "head.weight").zero_();
    Parameter(ImplOf(still).net, "head.bias").zero_();
  }
  const Futures s = still.Sample({ptrs[0]}, 1, 7)[0];
  const int obs = wo.obs_steps;
  CHECK(s.MostLikely(0, wo.pred_steps - 1, 0) == windows[0].Pos(0, obs - 1, 0));
}

TEST_CASE("Offsets from CV: the training target is the offset's deviation, and the option round-trips", "[model]") {
  // Two walkers at exactly constant velocity and a head whose output is zero (the same mixture, means
  // zero, at every step): "cv" scores a zero deviation at every predicted step, "zero" the offset itself.
  Window w = MakeWalkWindow({{0, 0}, {6, 6}}, {{0.5f, 0.25f}, {-0.25f, 0.5f}});
  const float vel[2][2] = {{0.5f, 0.25f}, {-0.25f, 0.5f}};
  for (int a = 0; a < 2; ++a)
    for (int t = 0; t < w.num_steps; ++t)
      for (int xy = 0; xy < 2; ++xy) {
        const size_t i = (static_cast<size_t>(a) * w.num_steps + t) * 2 + xy;
        w.pos_m[i] = (a == 0 ? 0.0f : 6.0f) + vel[a][xy] * t;  // exact in float: quarters
        w.offset_m[i] = t == 0 ? 0.0f : vel[a][xy];
      }
  auto mdn_of = [&](OffsetBase base) {
    ModelOptions o = SmallCvModel(Variant::kLstm);
    o.offset_base = base;
    Predictor model(o, 1);
    {
      torch::NoGradGuard no_grad;
      Parameter(ImplOf(model).net, "head.weight").zero_();
      Parameter(ImplOf(model).net, "head.bias").zero_();
    }
    Batch b = MakeBatch({&w});
    auto gen = MakeGenerator(0);
    return ImplOf(model).net->ForwardTeacher(b, gen).mdn.item<double>();
  };
  const Mixture m = SplitMixture(torch::zeros({2, 25}), 5, ModelOptions{}.log_sigma_min);
  const double at_zero = MixtureNll(m, torch::zeros({2, 2})).mean().item<double>();
  const double at_offset = MixtureNll(m, torch::tensor({{0.5f, 0.25f}, {-0.25f, 0.5f}})).mean().item<double>();
  CHECK(mdn_of(OffsetBase::kCv) == Approx(at_zero).epsilon(1e-6));
  CHECK(mdn_of(OffsetBase::kZero) == Approx(at_offset).epsilon(1e-6));
  CHECK(at_offset > at_zero + 0.1);
  ModelOptions o = SmallCvModel();
  CHECK(ModelOptions::FromJson(o.ToJson(), "test").offset_base == OffsetBase::kCv);
  o.offset_base = OffsetBase::kZero;
  CHECK(o.ToJson().find("offset_base") == std::string::npos);  // older checkpoints' options as they were
  CHECK(ModelOptions::FromJson(o.ToJson(), "test").offset_base == OffsetBase::kZero);
  // A name not in the table is one line naming the option, from the command line or a checkpoint.
  CHECK_THROWS_WITH(ParseName<OffsetBase>(kOffsetBaseNames, "half", "--offset-base"),
                    "--offset-base: expected zero or cv, got \"half\"");
  std::string damaged = o.ToJson();
  damaged.insert(1, "\"offset_base\":\"half\",");
  CHECK_THROWS_WITH(ModelOptions::FromJson(damaged, "m.pt"), "m.pt: offset base: expected zero or cv, got \"half\"");
}

TEST_CASE("Rollout term: the mean distance of the fed-back single forecast, equal to its ADE in eval", "[model]") {
  // Without edges (lstm) the training pass's rollout is the very single forecast Sample makes.
  const std::vector<Window> windows = HotelWindows(5);
  std::vector<const Window*> ptrs;
  for (const Window& w : windows) ptrs.push_back(&w);
  for (const OffsetBase base : {OffsetBase::kZero, OffsetBase::kCv}) {
    ModelOptions o = SmallCvModel(Variant::kLstm);
    o.offset_base = base;
    Predictor model(o, 2);
    Batch b = MakeBatch(ptrs);
    auto gen = MakeGenerator(0);
    const double rollout = ImplOf(model).net->ForwardTeacher(b, gen, false, nullptr, true).rollout.item<double>();
    const std::vector<Futures> f = model.Sample(ptrs, 1, 1);
    double sum = 0;
    long agent_steps = 0;
    for (size_t i = 0; i < windows.size(); ++i)
      for (int a = 0; a < f[i].agents; ++a)
        for (int t = 0; t < f[i].pred_steps; ++t, ++agent_steps)
          sum += std::hypot(f[i].MostLikely(a, t, 0) - windows[i].Pos(a, 8 + t, 0),
                            f[i].MostLikely(a, t, 1) - windows[i].Pos(a, 8 + t, 1));
    INFO("offset base " << Name(base));
    CHECK(rollout == Approx(sum / agent_steps).epsilon(1e-5));
  }
}

TEST_CASE("Rollout term: its gradient through the fed-back rollout matches finite differences", "[model]") {
  // Each predicted step's edges come from the fed-back positions; the Gumbel draws come from the windows'
  // own streams, the same in every pass. v1's mode choice is straight-through (its gradient is p's, not
  // the one-hot's), so the mode scores' parameters are checked with v5's soft modes, where it is exact.
  const std::vector<Window> windows = HotelWindows(3);
  std::vector<const Window*> ptrs;
  for (const Window& w : windows) ptrs.push_back(&w);
  const std::pair<Variant, std::vector<const char*>> cases[] = {
      {Variant::kV1, {"head.bias", "lstm.weight_hh", "offset_embed.weight", "pattern_embed.weight"}},
      {Variant::kV5, {"edge_embed.weight", "mode_score.weight"}}};
  for (const auto& [variant, names] : cases) {
    Predictor model(SmallCvModel(variant), 4);
    auto& net = ImplOf(model).net;
    net->train();
    Batch b = MakeBatch(ptrs);
    b.window_noise_seed = {11, 12, 13};
    auto loss = [&] {
      auto gen = MakeGenerator(0);
      return net->ForwardTeacher(b, gen, false, nullptr, true).rollout;
    };
    net->zero_grad();
    loss().backward();
    for (const char* name : names) {
      torch::Tensor p = Parameter(net, name);
      REQUIRE(p.grad().defined());
      const torch::Tensor grad = p.grad().clone().reshape(-1);
      // The entries with the largest gradients: their finite differences stand well above float noise.
      const torch::Tensor top = std::get<1>(grad.abs().topk(3));
      for (int64_t r = 0; r < 3; ++r) {
        const int64_t at = top[r].item<int64_t>();
        const double h = 5e-3;  // float: a smaller step drowns in the loss's rounding
        double plus = 0, minus = 0;
        {
          torch::NoGradGuard no_grad;
          float* x = p.data_ptr<float>() + at;
          const float keep = *x;
          *x = static_cast<float>(keep + h);
          plus = loss().item<double>();
          *x = static_cast<float>(keep - h);
          minus = loss().item<double>();
          *x = keep;
        }
        const double numeric = (plus - minus) / (2 * h), analytic = grad[at].item<double>();
        INFO(Name(variant) << " " << name << "[" << at << "]: analytic " << analytic << ", finite differences " << numeric);
        CHECK(analytic == Approx(numeric).epsilon(0.02).margin(2e-4));
      }
    }
  }
}

TEST_CASE("Epoch selection: --select-by names and the score each compares", "[model]") {
  CHECK(ParseSelectBy("best-of-k") == TrainOptions::SelectBy::kBestOfK);
  CHECK(ParseSelectBy("single") == TrainOptions::SelectBy::kSingle);
  CHECK(ParseSelectBy("mix") == TrainOptions::SelectBy::kMix);
  CHECK_THROWS_WITH(ParseSelectBy("fde"), Catch::Contains("--select-by"));
  for (auto s : {TrainOptions::SelectBy::kBestOfK, TrainOptions::SelectBy::kSingle, TrainOptions::SelectBy::kMix})
    CHECK(ParseSelectBy(Name(s)) == s);
  CHECK(SelectionScore(TrainOptions::SelectBy::kBestOfK, 0.3, 0.5) == 0.3);
  CHECK(SelectionScore(TrainOptions::SelectBy::kSingle, 0.3, 0.5) == 0.5);
  CHECK(SelectionScore(TrainOptions::SelectBy::kMix, 0.3, 0.5) == Approx(0.4));
}
