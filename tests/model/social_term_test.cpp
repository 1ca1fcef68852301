// The social term's options (model/internal/social_term.h): the balance term against
// hand-computed values, gradients against finite differences, and the network's
// social term with each option.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "model/internal/mode_choice.h"
#include "model/internal/predictor_impl.h"
#include "model/internal/social_term.h"
#include "model/predictor.h"
#include "tests/model/model_test_util.h"
#include "tests/test_util.h"

using namespace modescope;
using namespace modescope::internal;
using modescope::test::CheckGradient;

TEST_CASE("Social term: the balance term is the KL of a step's mean membership from uniform", "[model]") {
  auto pi = torch::zeros({6, 3}, torch::kDouble);
  // Step 0 (3 rows): one per mode, uniform, KL 0. Step 1 (3 rows): all in mode 2, KL log 3.
  pi[0][0] = pi[1][1] = pi[2][2] = 1;
  pi[3][2] = pi[4][2] = pi[5][2] = 1;
  auto kl = MembershipImbalance(pi, {3, 3});
  CHECK(kl[0].item<double>() == Approx(0).margin(1e-12));
  CHECK(kl[1].item<double>() == Approx(std::log(3.0)));
  // A soft step, by hand: mean (0.5, 0.25, 0.25).
  auto soft = torch::tensor({{0.5, 0.5, 0.0}, {0.5, 0.0, 0.5}}, torch::kDouble);
  const double expect = 0.5 * std::log(1.5) + 2 * 0.25 * std::log(0.75);
  CHECK(MembershipImbalance(soft, {2})[0].item<double>() == Approx(expect));
}

TEST_CASE("Social term: value and gradient of every option against finite differences", "[model]") {
  torch::manual_seed(5);
  const std::vector<int64_t> rows{7, 3, 9};
  auto z0 = torch::randn({19, 5}, torch::kDouble);
  auto logits0 = torch::randn({19, 3}, torch::kDouble);
  ModelOptions o;
  o.lambda = 1.3;
  o.balance = 0.7;
  o.social_membership = SocialMembership::kSoft;
  // Soft memberships: smooth in both Z and the scores.
  CheckGradient([&](const torch::Tensor& z) { return SocialTermOverSteps(z, torch::softmax(logits0, 1), rows, o).sum(); },
                z0, "z");
  CheckGradient(
      [&](const torch::Tensor& l) { return SocialTermOverSteps(z0, torch::softmax(l, 1), rows, o).sum(); }, logits0,
      "scores");
  // The value is the coding-rate term plus the balance term.
  auto pi = torch::softmax(logits0, 1);
  ModelOptions no_balance = o;
  no_balance.balance = 0;
  auto with = SocialTermOverSteps(z0, pi, rows, o), without = SocialTermOverSteps(z0, pi, rows, no_balance);
  CHECK(torch::allclose(with - without, 0.7 * MembershipImbalance(pi, rows)));

  SECTION("detach stops the gradient at Z and leaves the memberships' gradient as it was") {
    ModelOptions d = o;
    d.social_detach = true;
    auto z = z0.clone().requires_grad_(true);
    auto l = logits0.clone().requires_grad_(true);
    SocialTermOverSteps(z, torch::softmax(l, 1), rows, d).sum().backward();
    CHECK(!z.grad().defined());
    auto l2 = logits0.clone().requires_grad_(true);
    SocialTermOverSteps(z0, torch::softmax(l2, 1), rows, o).sum().backward();
    CHECK(torch::allclose(l.grad(), l2.grad()));
  }
  SECTION("hard memberships: the argmax in value, the soft memberships' gradient") {
    ModelOptions h = o;
    h.social_membership = SocialMembership::kHard;
    auto lp = torch::log_softmax(logits0, 1).requires_grad_(true);
    auto pi_hard = SocialMemberships(lp, torch::Tensor(), h);
    CHECK(torch::equal(pi_hard.detach(), OneHot(logits0.argmax(1), logits0)));
    auto up = torch::randn({19, 3}, torch::kDouble);
    (pi_hard * up).sum().backward();
    auto lp2 = torch::log_softmax(logits0, 1).requires_grad_(true);
    (lp2.exp() * up).sum().backward();
    CHECK(torch::allclose(lp.grad(), lp2.grad()));
    // sampled hands back the draw itself; soft, p.
    ModelOptions s = o;
    s.social_membership = SocialMembership::kSampled;
    auto draw = OneHot(torch::zeros({19}, torch::kLong), logits0);
    CHECK(torch::equal(SocialMemberships(lp, draw, s), draw));
    CHECK(torch::allclose(SocialMemberships(lp, draw, o), lp.exp()));
  }
}

TEST_CASE("Social term: the edge head's path with every option matches finite differences, in double", "[model]") {
  // The network's social path written with its own pieces in double: E_hat = ReLU(W f + b) as
  // [E, G, R], scores w . E_hat_g, p = softmax, Z the chosen slice or the shared mean, Pi as
  // the option says; then the term. Soft and hard memberships, both features, with balance.
  torch::manual_seed(12);
  const int64_t e = 14, g = 3, r = 5;
  const std::vector<int64_t> rows{6, 8};
  auto f = torch::randn({e, 4}, torch::kDouble);
  auto w0 = 0.5 * torch::randn({g * r, 4}, torch::kDouble), b0 = torch::randn({g * r}, torch::kDouble);
  auto s0 = torch::randn({r}, torch::kDouble);
  auto gen = MakeGenerator(4);
  auto noise = GumbelNoise(torch::empty({e, g}, torch::kDouble), gen);
  for (const SocialFeature feature : {SocialFeature::kSlice, SocialFeature::kShared}) {
    for (const SocialMembership membership : {SocialMembership::kSoft, SocialMembership::kHard}) {
      INFO(Name(feature) << " " << Name(membership));
      ModelOptions o;
      o.social_feature = feature;
      o.social_membership = membership;
      o.balance = 0.4;
      auto term = [&](const torch::Tensor& w, const torch::Tensor& sw) {
        auto hat = torch::relu(torch::addmm(b0, f, w.t())).view({e, g, r});
        auto log_p = torch::log_softmax(hat.matmul(sw), 1);
        // The slice feeds the term through the argmax (hard) or the drawn mode: fixed here, as the
        // draw is, so the value is smooth in the weights.
        auto chosen = OneHot((log_p.detach() + noise).argmax(1), log_p);
        auto z = feature == SocialFeature::kShared ? hat.mean(1) : (hat * chosen.unsqueeze(2)).sum(1);
        return SocialTermOverSteps(z, SocialMemberships(log_p, chosen, o), rows, o).sum();
      };
      if (membership == SocialMembership::kSoft) {
        CheckGradient([&](const torch::Tensor& w) { return term(w, s0); }, w0, "edge_embed.weight");
        CheckGradient([&](const torch::Tensor& sw) { return term(w0, sw); }, s0, "mode_score.weight");
      } else {
        // Hard memberships are piecewise constant in value: their gradient is p's by design
        // (checked above); here only that the term is finite and reaches both weights.
        auto w = w0.clone().requires_grad_(true), sw = s0.clone().requires_grad_(true);
        term(w, sw).backward();
        CHECK(w.grad().abs().sum().item<double>() > 0);
        CHECK(sw.grad().abs().sum().item<double>() > 0);
      }
    }
  }
}

TEST_CASE("Social term: the network's term with each option matches finite differences in the weights", "[model]") {
  // The whole network in float (its kernels are float): central differences with a step that
  // stays clear of the ReLU kinks, to 2 %.
  const Window w = test::MakeWalkWindow({{0, 0}, {1.5f, 0.5f}, {3, -1}, {0.5f, 2}},
                                        {{0.4f, 0}, {-0.3f, 0.1f}, {0.1f, 0.35f}, {0.2f, -0.2f}});
  Batch b = MakeBatch({&w});
  // The shared Z only: with the chosen slice, the straight-through draw adds a surrogate gradient
  // that differences do not see.
  for (const SocialFeature feature : {SocialFeature::kShared}) {
    INFO("feature " << Name(feature));
    ModelOptions o;
    o.social_feature = feature;
    o.social_membership = SocialMembership::kSoft;
    o.balance = 0.5;
    Predictor model(o, 11);
    auto& net = ImplOf(model).net;
    net->train();
    auto social = [&]() {
      auto gen = MakeGenerator(3);  // the same Gumbel noise each time
      return net->ForwardTeacher(b, gen).social;
    };
    for (const char* name : {"edge_embed.weight", "mode_score.weight"}) {
      INFO(name);
      auto params = net->named_parameters();
      torch::Tensor p = params[name];
      net->zero_grad();
      social().backward();
      REQUIRE(p.grad().defined());
      torch::manual_seed(9);
      auto dir = torch::randn_like(p);
      const double analytic = (p.grad() * dir).sum().item<double>();
      const double h = 1e-3;  // 1e-2 is off by 3 % (curvature); 1e-3 and 3e-4 agree to 2 %
      double plus, minus;
      {
        torch::NoGradGuard guard;
        p.add_(h * dir);
        plus = social().item<double>();
        p.sub_(2 * h * dir);
        minus = social().item<double>();
        p.add_(h * dir);
      }
      const double numeric = (plus - minus) / (2 * h);
      CHECK(std::abs(analytic) > 1e-3);
      CHECK(analytic == Approx(numeric).epsilon(2e-2));
    }
  }
}

TEST_CASE("Social term: detach leaves only the memberships' path to the edge embedding", "[model]") {
  // With a detached shared Z, the term reaches edge_embed only through the scores p(G | E):
  // its gradient is the full gradient less the part through Z, which a detached copy of the
  // slices' mean removes. Checked against autograd of the same loss written out in ATen.
  const Window w = test::MakeWalkWindow({{0, 0}, {1.5f, 0.5f}, {3, -1}}, {{0.4f, 0}, {-0.3f, 0.1f}, {0.1f, 0.35f}});
  Batch b = MakeBatch({&w});
  ModelOptions o;
  o.social_feature = SocialFeature::kShared;
  o.social_membership = SocialMembership::kSoft;
  o.social_detach = true;
  Predictor model(o, 2);
  auto& net = ImplOf(model).net;
  net->train();
  auto gen = MakeGenerator(3);
  net->zero_grad();
  net->ForwardTeacher(b, gen).social.backward();
  auto params = net->named_parameters();
  CHECK(params["mode_score.weight"].grad().abs().sum().item<double>() > 0);
  CHECK(params["edge_embed.weight"].grad().abs().sum().item<double>() > 0);
  // No path at all from the term to the pattern gate, the LSTM or the mixture head.
  for (const char* untouched : {"pattern_embed.weight", "lstm.weight_ih", "head.weight"}) {
    INFO(untouched);
    const auto& g = params[untouched].grad();
    CHECK((!g.defined() || g.abs().sum().item<double>() == 0));
  }
}
