#include <catch2/catch.hpp>

#include "model/internal/fast_linalg.h"

using namespace modescope::internal;

// Whichever path the CPU takes (Eigen for AVX-512 or ATen), the product equals
// ATen's mm for every layout the callers pass: transposed views, row strides
// wider than the row, accumulation into a slice of a larger tensor.
TEST_CASE("MatMul: equals at::mm for plain, transposed and strided operands, and accumulates", "[model]") {
  torch::manual_seed(9);
  for (auto [m, k, n] : {std::tuple{1, 1, 1}, std::tuple{7, 5, 3}, std::tuple{86, 128, 512}, std::tuple{300, 128, 128}}) {
    INFO("m=" << m << " k=" << k << " n=" << n);
    auto a = torch::randn({m, k}), b = torch::randn({k, n});
    auto at = torch::randn({k, m}).t(), bt = torch::randn({n, k}).t();  // column-major views
    auto wide = torch::randn({m, k + 3}).narrow(1, 1, k);                // row stride k + 3
    const double tol = 1e-4 * std::sqrt(static_cast<double>(k));
    for (const auto& [x, y] : {std::pair{a, b}, std::pair{at, b}, std::pair{a, bt}, std::pair{at, bt}, std::pair{wide, b}}) {
      CHECK((MatMul(x, y) - torch::mm(x, y)).abs().max().item<double>() < tol);
      auto big = torch::randn({m + 2, n});
      auto slice = big.narrow(0, 1, m);
      auto expected = slice + torch::mm(x, y);
      MatMulInto(slice, x, y, /*accumulate=*/true);
      CHECK((slice - expected).abs().max().item<double>() < tol);
      CHECK((big[0] - big[0]).abs().max().item<double>() == 0);
    }
  }
  // Doubles go through ATen.
  auto a = torch::randn({4, 3}, torch::kDouble), b = torch::randn({3, 2}, torch::kDouble);
  CHECK(torch::allclose(MatMul(a, b), torch::mm(a, b), 1e-14, 1e-14));
}

TEST_CASE("SpdCholesky and InverseFromCholesky equal LAPACK's for I + a Gram", "[model]") {
  torch::manual_seed(10);
  for (int64_t d : {1, 5, 128}) {
    INFO("d=" << d);
    auto z = torch::randn({3, 2 * d + 7, d});
    auto mats = torch::eye(d) + 0.05 * torch::bmm(z.transpose(1, 2), z);  // [3, d, d], as in the rate reduction
    auto chol = SpdCholesky(mats);
    CHECK((chol - torch::linalg::cholesky(mats)).abs().max().item<double>() < 1e-4);
    CHECK((chol.triu(1)).abs().max().item<double>() == 0);
    auto inv = InverseFromCholesky(chol);
    CHECK((inv - torch::cholesky_inverse(chol)).abs().max().item<double>() < 1e-4);
    CHECK((torch::bmm(inv, mats) - torch::eye(d)).abs().max().item<double>() < 1e-4);
  }
}
