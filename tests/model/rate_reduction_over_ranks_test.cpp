// L_social from the ranks' summed Grams (model/internal/rate_reduction_over_ranks.h): the
// ranks' values and gradients against one process holding every row, and against finite
// differences of the value as a function of one rank's rows.
#include <catch2/catch.hpp>

#include "model/internal/mode_choice.h"
#include "model/internal/rate_reduction_over_ranks.h"
#include "model/internal/social_term.h"

using namespace modescope;
using namespace modescope::internal;

namespace {

// One rank's rows: of each step, the rows [from, from + n) of the whole step.
struct Part {
  torch::Tensor z, pi;
  std::vector<int64_t> rows;
};

// The steps' rows (rows[t] each, one step after the other) dealt to ranks: cut[t][r] rows of step t to rank r.
std::vector<Part> Deal(const torch::Tensor& z, const torch::Tensor& pi, const std::vector<int64_t>& rows,
                       const std::vector<std::vector<int64_t>>& cut) {
  const size_t w = cut[0].size();
  std::vector<Part> parts(w);
  std::vector<std::vector<torch::Tensor>> zs(w), ps(w);
  int64_t at = 0;
  for (size_t t = 0; t < rows.size(); ++t) {
    int64_t used = 0;
    for (size_t r = 0; r < w; ++r) {
      zs[r].push_back(z.narrow(0, at + used, cut[t][r]));
      ps[r].push_back(pi.narrow(0, at + used, cut[t][r]));
      parts[r].rows.push_back(cut[t][r]);
      used += cut[t][r];
    }
    REQUIRE(used == rows[t]);
    at += rows[t];
  }
  for (size_t r = 0; r < w; ++r) {
    parts[r].z = torch::cat(zs[r], 0);
    parts[r].pi = torch::cat(ps[r], 0);
  }
  return parts;
}

torch::Tensor SummedSums(const std::vector<Part>& parts, const ModelOptions& o) {
  auto sum = RateSumsOfRows(parts[0].z, parts[0].pi, parts[0].rows, o);
  for (size_t r = 1; r < parts.size(); ++r) sum = sum + RateSumsOfRows(parts[r].z, parts[r].pi, parts[r].rows, o);
  return sum;
}

// Every part's share of the factorisations, as the ranks gather them.
std::vector<torch::Tensor> AllFactors(const torch::Tensor& sums, size_t steps, int parts, const ModelOptions& o) {
  std::vector<torch::Tensor> out;
  for (int q = 0; q < parts; ++q) out.push_back(FactorsOfSums(sums, static_cast<int64_t>(steps), o, q, parts));
  return out;
}

ModelOptions SmallOptions() {
  ModelOptions o;
  o.mode_dim = 6;  // d: steps of 5 and 9 rows take one process's M x M form, 30 rows its d x d form
  o.modes = 3;
  o.lambda = 1.3;
  o.eps2 = 0.5;
  return o;
}

// One process's L_social of the steps with two rows or more (as ForwardTeacher averages it).
torch::Tensor OneProcess(const torch::Tensor& z, const torch::Tensor& pi, const std::vector<int64_t>& rows,
                         const ModelOptions& o) {
  std::vector<torch::Tensor> zs, ps;
  std::vector<int64_t> kept;
  for (size_t t = 0, at = 0; t < rows.size(); at += rows[t], ++t) {
    if (rows[t] < 2) continue;
    zs.push_back(z.narrow(0, at, rows[t]));
    ps.push_back(pi.narrow(0, at, rows[t]));
    kept.push_back(rows[t]);
  }
  return SocialTermOverSteps(torch::cat(zs, 0), torch::cat(ps, 0), kept, o).mean();
}

}  // namespace

TEST_CASE("Social term over ranks: every rank's value and the ranks' gradients are one process's", "[model]") {
  torch::manual_seed(11);
  // Four steps: 5 rows, 1 row (left out of the mean), 30 rows, 9 rows; 45 in all.
  const std::vector<int64_t> rows{5, 1, 30, 9};
  auto z0 = torch::randn({45, 6}, torch::kDouble);
  auto logits0 = torch::randn({45, 3}, torch::kDouble);
  ModelOptions o = SmallOptions();
  // Two ranks with uneven shares, one of them empty at step 1, and three ranks, one empty at two steps.
  const std::vector<std::vector<std::vector<int64_t>>> cuts{
      {{2, 3}, {0, 1}, {17, 13}, {9, 0}},
      {{1, 2, 2}, {1, 0, 0}, {10, 10, 10}, {0, 4, 5}},
  };
  for (const SocialMembership membership : {SocialMembership::kSoft, SocialMembership::kSampled})
    for (double balance : {0.0, 0.7})
      for (const auto& cut : cuts) {
        o.social_membership = membership;
        o.balance = balance;
        INFO("memberships " << Name(membership) << ", balance " << balance << ", " << cut[0].size() << " ranks");
        auto z = z0.clone().requires_grad_(true), logits = logits0.clone().requires_grad_(true);
        // Sampled: one-hot rows with the straight-through gradient, as the edge head hands them over.
        auto p = torch::softmax(logits, 1);
        auto pi = membership == SocialMembership::kSoft ? p : OneHot(logits0.argmax(1), logits0) + (p - p.detach());
        auto whole = OneProcess(z, pi, rows, o);
        auto dz_whole = torch::autograd::grad({whole}, {z, logits}, {}, /*retain_graph=*/true);

        std::vector<Part> parts = Deal(z, pi, rows, cut);
        auto sums = SummedSums(parts, o);
        // Each rank factors a share of the steps (here 3 included steps over 2 or 3 ranks).
        const auto factors = AllFactors(sums, rows.size(), static_cast<int>(parts.size()), o);
        CHECK(factors[0].size(0) == (parts.size() == 2 ? 2 : 1));
        torch::Tensor total;
        int64_t included = 0;
        for (const Part& part : parts) {
          auto value = SocialTermFromSums(part.z, part.pi, part.rows, sums, factors, o, &included);
          CHECK(included == 3);
          CHECK(value.item<double>() == Approx(whole.item<double>()).epsilon(1e-10));
          total = total.defined() ? total + value : value;
        }
        // The ranks' gradients, each through its own rows, add up to one process's.
        auto dz_ranks = torch::autograd::grad({total}, {z, logits});
        CHECK(torch::allclose(dz_ranks[0], dz_whole[0], 1e-9, 1e-11));
        CHECK(torch::allclose(dz_ranks[1], dz_whole[1], 1e-9, 1e-11));
      }
}

TEST_CASE("Social term over ranks: the gradient for one rank's rows matches finite differences", "[model]") {
  torch::manual_seed(12);
  const std::vector<int64_t> rows{8, 20};
  auto z0 = torch::randn({28, 6}, torch::kDouble);
  auto pi0 = torch::softmax(torch::randn({28, 3}, torch::kDouble), 1);
  ModelOptions o = SmallOptions();
  o.balance = 0.4;
  const std::vector<std::vector<int64_t>> cut{{3, 5}, {12, 8}};
  const std::vector<Part> fixed = Deal(z0, pi0, rows, cut);
  // The loss as a function of rank 0's rows alone: its sums change with them, rank 1's stay.
  auto loss_of = [&](const torch::Tensor& z, const torch::Tensor& pi) {
    std::vector<Part> parts = fixed;
    parts[0].z = z;
    parts[0].pi = pi;
    auto sums = SummedSums(parts, o);
    return SocialTermFromSums(z, pi, parts[0].rows, sums, AllFactors(sums, rows.size(), 2, o), o);
  };
  auto z = fixed[0].z.clone().requires_grad_(true), pi = fixed[0].pi.clone().requires_grad_(true);
  auto grads = torch::autograd::grad({loss_of(z, pi)}, {z, pi});
  const double h = 1e-6;
  for (int which = 0; which < 2; ++which) {
    auto x0 = (which == 0 ? fixed[0].z : fixed[0].pi).clone().view(-1);
    for (int64_t i = 0; i < x0.size(0); ++i) {
      auto plus = x0.clone(), minus = x0.clone();
      plus[i] += h;
      minus[i] -= h;
      auto shape = fixed[0].z.sizes().vec();
      if (which == 1) shape = fixed[0].pi.sizes().vec();
      const double f_plus = which == 0 ? loss_of(plus.view(shape), fixed[0].pi).item<double>()
                                       : loss_of(fixed[0].z, plus.view(shape)).item<double>();
      const double f_minus = which == 0 ? loss_of(minus.view(shape), fixed[0].pi).item<double>()
                                        : loss_of(fixed[0].z, minus.view(shape)).item<double>();
      INFO((which == 0 ? "z" : "pi") << "[" << i << "]");
      CHECK(grads[which].view(-1)[i].item<double>() == Approx((f_plus - f_minus) / (2 * h)).epsilon(1e-5).margin(1e-7));
    }
  }
}

TEST_CASE("Social term over ranks: a batch with no step of two rows gives zero and no gradient", "[model]") {
  ModelOptions o = SmallOptions();
  auto z = torch::randn({2, 6}, torch::kDouble).requires_grad_(true);
  auto pi = torch::softmax(torch::randn({2, 3}, torch::kDouble), 1);
  const std::vector<int64_t> rows{1, 1};
  int64_t included = -1;
  auto sums = RateSumsOfRows(z, pi, rows, o);
  auto value = SocialTermFromSums(z, pi, rows, sums, AllFactors(sums, rows.size(), 2, o), o, &included);
  CHECK(included == 0);
  CHECK(value.item<double>() == 0.0);
  CHECK(!value.requires_grad());
}
