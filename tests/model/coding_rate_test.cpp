#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

#include "model/internal/coding_rate.h"

using namespace modescope::internal;

namespace {

// Reference: the formulas of Eqs. (5)-(6) in Eigen, with Z as d x M (columns are features).
double EigenCodingRate(const Eigen::MatrixXd& z, double eps2) {
  const double d = z.rows(), m = z.cols();
  Eigen::MatrixXd g = Eigen::MatrixXd::Identity(z.rows(), z.rows()) + d / (m * eps2) * z * z.transpose();
  return 0.5 * std::log(g.determinant());
}

double EigenCodingRateOfModes(const Eigen::MatrixXd& z, const std::vector<int>& mode, int modes, double eps2) {
  const double d = z.rows(), m = z.cols();
  double total = 0;
  for (int g = 0; g < modes; ++g) {
    Eigen::MatrixXd pi = Eigen::MatrixXd::Zero(z.cols(), z.cols());
    for (int e = 0; e < z.cols(); ++e) pi(e, e) = mode[e] == g;
    const double tr = pi.trace();
    if (tr == 0) continue;
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(z.rows(), z.rows()) + d / (tr * eps2) * z * pi * z.transpose();
    total += tr / (2 * m) * std::log(a.determinant());
  }
  return total;
}

torch::Tensor ToTorch(const Eigen::MatrixXd& z_dm) {
  auto t = torch::empty({z_dm.cols(), z_dm.rows()}, torch::kDouble);
  for (int e = 0; e < z_dm.cols(); ++e)
    for (int k = 0; k < z_dm.rows(); ++k) t[e][k] = z_dm(k, e);
  return t;
}

torch::Tensor OneHot(const std::vector<int>& mode, int modes) {
  auto p = torch::zeros({static_cast<int64_t>(mode.size()), modes}, torch::kDouble);
  for (size_t e = 0; e < mode.size(); ++e) p[e][mode[e]] = 1.0;
  return p;
}

}  // namespace

TEST_CASE("CodingRate: d x d and M x M forms agree with an Eigen computation", "[model]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  // d < M, d > M and d == M, with an empty mode in some draws.
  for (auto [d, m] : {std::pair{3, 7}, std::pair{6, 4}, std::pair{5, 5}, std::pair{2, 9}}) {
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::MatrixXd z(d, m);
      for (int i = 0; i < d; ++i)
        for (int j = 0; j < m; ++j) z(i, j) = normal(rng);
      std::vector<int> mode(m);
      for (int e = 0; e < m; ++e) mode[e] = static_cast<int>(rng() % (trial == 0 ? 2 : 3));  // trial 0: mode 2 empty
      const double eps2 = 0.5;
      const auto zt = ToTorch(z);
      const auto pi = OneHot(mode, 3);
      const double r_ref = EigenCodingRate(z, eps2), rc_ref = EigenCodingRateOfModes(z, mode, 3, eps2);
      INFO("d=" << d << " M=" << m << " trial " << trial);
      for (LogDetForm form : {LogDetForm::kFeature, LogDetForm::kSample, LogDetForm::kAuto}) {
        CHECK(CodingRate(zt, eps2, form).item<double>() == Approx(r_ref).epsilon(1e-9));
        CHECK(CodingRateOfModes(zt, pi, eps2, form).item<double>() == Approx(rc_ref).epsilon(1e-9));
      }
      CHECK(RateReduction(zt, pi, eps2).item<double>() == Approx(r_ref - rc_ref).epsilon(1e-9).margin(1e-9));
    }
  }
}

TEST_CASE("CodingRate: gradient of L_social matches finite differences", "[model]") {
  torch::manual_seed(3);
  for (auto [m, d] : {std::pair{9, 4}, std::pair{3, 6}}) {  // d x d and M x M paths of RateReduction
    auto z = torch::randn({m, d}, torch::kDouble).requires_grad_(true);
    auto pi = torch::softmax(torch::randn({m, 3}, torch::kDouble), 1).requires_grad_(true);  // soft memberships
    auto loss = [&](const torch::Tensor& zz, const torch::Tensor& pp) {
      auto zn = zz * torch::rsqrt((zz * zz).sum(1, true));  // L2-normalised as in training
      return -RateReduction(zn, pp, 0.5);                   // lambda = 1
    };
    loss(z, pi).backward();
    const double h = 1e-6;
    for (auto* pair : {&z, &pi}) {
      torch::Tensor& x = *pair;
      auto grad = x.grad().clone();
      auto flat = x.detach().clone().view(-1);
      for (int64_t i = 0; i < flat.size(0); ++i) {
        auto plus = flat.clone(), minus = flat.clone();
        plus[i] += h;
        minus[i] -= h;
        auto fp = (pair == &z ? loss(plus.view(x.sizes()), pi.detach()) : loss(z.detach(), plus.view(x.sizes())));
        auto fm = (pair == &z ? loss(minus.view(x.sizes()), pi.detach()) : loss(z.detach(), minus.view(x.sizes())));
        const double numeric = (fp.item<double>() - fm.item<double>()) / (2 * h);
        INFO((pair == &z ? "z" : "pi") << "[" << i << "] M=" << m << " d=" << d);
        CHECK(grad.view(-1)[i].item<double>() == Approx(numeric).epsilon(1e-5).margin(1e-7));
      }
    }
  }
}

TEST_CASE("CodingRate: RateReduction's written-out backward equals autograd of the coding rates", "[model]") {
  torch::manual_seed(8);
  for (int trial = 0; trial < 3; ++trial) {  // trial 2: mode 2 empty
    INFO("trial " << trial);
    const int64_t m = 40, d = 6;
    auto z0 = torch::randn({m, d}, torch::kDouble);
    auto logits0 = torch::randn({m, 3}, torch::kDouble);
    if (trial == 2) logits0.select(1, 2).fill_(-1e3);
    auto gradients = [&](bool fused) {
      auto z = z0.clone().requires_grad_(true), logits = logits0.clone().requires_grad_(true);
      // Straight-through memberships, as in training: one-hot values, soft gradients.
      auto soft = torch::softmax(logits / 0.5, -1);
      auto pi = torch::one_hot(soft.argmax(-1), 3).to(torch::kDouble) - soft.detach() + soft;
      auto zn = z * torch::rsqrt((z * z).sum(1, true));
      auto value = fused ? RateReduction(zn, pi, 0.5)
                         : CodingRate(zn, 0.5, LogDetForm::kFeature) - CodingRateOfModes(zn, pi, 0.5, LogDetForm::kFeature);
      value.backward();
      return std::vector<torch::Tensor>{value.detach(), z.grad(), logits.grad()};
    };
    const auto fused = gradients(true), plain = gradients(false);
    for (size_t i = 0; i < fused.size(); ++i) {
      INFO("output " << i);
      CHECK(torch::allclose(fused[i], plain[i], 1e-9, 1e-12));
    }
    CHECK(plain[2].abs().sum().item<double>() > 0);
  }
}

TEST_CASE("CodingRate: RateReductionOverSteps equals the coding rates step by step, value and gradients", "[model]") {
  torch::manual_seed(11);
  // Steps 1 and 3 have fewer rows than d (the M x M form), steps 1 and 2 an empty mode, step 3 one row.
  const std::vector<int64_t> rows = {30, 4, 17, 1};
  const int64_t d = 6, total = 52;
  auto z0 = torch::randn({total, d}, torch::kDouble);
  auto logits0 = torch::randn({total, 3}, torch::kDouble);
  logits0.narrow(0, 34, 17).select(1, 1).fill_(-1e3);
  logits0.narrow(0, 30, 4).select(1, 2).fill_(-1e3);  // and one in the M x M form
  auto gradients = [&](bool batched) {
    auto z = z0.clone().requires_grad_(true), logits = logits0.clone().requires_grad_(true);
    auto soft = torch::softmax(logits / 0.5, -1);
    auto pi = torch::one_hot(soft.argmax(-1), 3).to(torch::kDouble) - soft.detach() + soft;
    auto zn = z * torch::rsqrt((z * z).sum(1, true));
    torch::Tensor values;
    if (batched) {
      values = RateReductionOverSteps(zn, pi, rows, 0.5);
    } else {
      std::vector<torch::Tensor> per_step;  // the plain formulas, by autograd
      for (int64_t t = 0, begin = 0; t < 4; begin += rows[t], ++t) {
        auto z_t = zn.narrow(0, begin, rows[t]), pi_t = pi.narrow(0, begin, rows[t]);
        per_step.push_back(CodingRate(z_t, 0.5) - CodingRateOfModes(z_t, pi_t, 0.5));
      }
      values = torch::stack(per_step);
    }
    // Unequal weights per step, so a gradient sent to the wrong step's rows shows.
    (values * torch::tensor({1.0, -2.0, 0.5, 3.0}, torch::kDouble)).sum().backward();
    return std::vector<torch::Tensor>{values.detach(), z.grad(), logits.grad()};
  };
  const auto batched = gradients(true), per_step = gradients(false);
  REQUIRE(batched[0].sizes() == torch::IntArrayRef({4}));
  for (size_t i = 0; i < batched.size(); ++i) {
    INFO("output " << i);
    CHECK(torch::allclose(batched[i], per_step[i], 1e-9, 1e-12));
  }
  CHECK(batched[0][3].item<double>() == Approx(0.0).margin(1e-12));  // one row: R = R_c
  CHECK(per_step[2].abs().sum().item<double>() > 0);
}

TEST_CASE("CodingRate: RateReductionOfSlices normalises the rows inside, value and gradients", "[model]") {
  torch::manual_seed(12);
  const std::vector<int64_t> rows = {20, 5};
  auto s0 = 3.0 * torch::randn({25, 6}, torch::kDouble);  // far from unit length
  auto pi = torch::softmax(torch::randn({25, 3}, torch::kDouble), 1);
  auto run = [&](bool inside) {
    auto s = s0.clone().requires_grad_(true);
    auto values = inside ? RateReductionOfSlices(s, pi, rows, 0.5)
                         : RateReductionOverSteps(s * torch::rsqrt((s * s).sum(1, true) + 1e-12), pi, rows, 0.5);
    (values * torch::tensor({1.0, -0.7}, torch::kDouble)).sum().backward();
    return std::vector<torch::Tensor>{values.detach(), s.grad()};
  };
  const auto inside = run(true), outside = run(false);
  for (size_t i = 0; i < inside.size(); ++i) {
    INFO("output " << i);
    CHECK(torch::allclose(inside[i], outside[i], 1e-10, 1e-12));
  }
  CHECK(inside[1].abs().sum().item<double>() > 0);
}

TEST_CASE("CodingRate: the float path (Eigen for AVX-512 where the CPU has it) agrees with double", "[model]") {
  torch::manual_seed(13);
  // d = 32: steps of 10, 50 and 1 rows take the M x M form, 70 the d x d form; an empty mode in the second.
  const std::vector<int64_t> rows = {10, 50, 70, 1};
  const int64_t d = 32, total = 131;
  auto z0 = torch::relu(torch::randn({total, d}, torch::kDouble)) + 0.01;
  auto logits0 = torch::randn({total, 3}, torch::kDouble);
  logits0.narrow(0, 10, 50).select(1, 2).fill_(-1e3);
  auto run = [&](torch::Dtype dtype) {
    auto z = z0.to(dtype).requires_grad_(true), logits = logits0.to(dtype).requires_grad_(true);
    auto soft = torch::softmax(logits / 0.5, -1);
    auto pi = torch::one_hot(soft.argmax(-1), 3).to(dtype) - soft.detach() + soft;
    auto values = RateReductionOfSlices(z, pi, rows, 0.5);
    (values * torch::tensor({1.0, -2.0, 0.5, 3.0}, dtype)).sum().backward();
    return std::vector<torch::Tensor>{values.detach().to(torch::kDouble), z.grad().to(torch::kDouble),
                                      logits.grad().to(torch::kDouble)};
  };
  const auto f = run(torch::kFloat), dbl = run(torch::kDouble);
  for (size_t i = 0; i < f.size(); ++i) {
    INFO("output " << i << " (values, d z, d logits)");
    const double scale = dbl[i].abs().max().item<double>();
    CHECK(scale > 0);
    CHECK((f[i] - dbl[i]).abs().max().item<double>() <= 1e-4 * scale);
  }
}
