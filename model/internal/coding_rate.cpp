#include "model/internal/coding_rate.h"

namespace modescope::internal {

torch::Tensor LogDetGram(const torch::Tensor& z, const torch::Tensor& w, const torch::Tensor& a, LogDetForm form) {
  const int64_t m = z.size(0), d = z.size(1);
  if (form == LogDetForm::kAuto) form = d <= m ? LogDetForm::kFeature : LogDetForm::kSample;
  if (form == LogDetForm::kFeature) {
    // Symmetric positive definite: Cholesky gives the log det stably.
    auto wz = w.defined() ? z * w.unsqueeze(1) : z;
    auto g = torch::eye(d, z.options()) + a * torch::mm(z.t(), wz);
    auto l = torch::linalg::cholesky(g);
    return 2.0 * torch::log(torch::diagonal(l)).sum();
  }
  // I_M + a diag(w) Z Z^T is not symmetric for general w, but its eigenvalues are
  // those of I + a W^1/2 Z Z^T W^1/2 (all >= 1): an LU log det is safe.
  auto zz = torch::mm(z, z.t());
  auto g = torch::eye(m, z.options()) + a * (w.defined() ? w.unsqueeze(1) * zz : zz);
  return torch::logdet(g);
}

torch::Tensor CodingRate(const torch::Tensor& z, double eps2, LogDetForm form) {
  const double m = static_cast<double>(z.size(0)), d = static_cast<double>(z.size(1));
  return 0.5 * LogDetGram(z, torch::Tensor(), torch::scalar_tensor(d / (m * eps2), z.options()), form);
}

torch::Tensor CodingRateOfModes(const torch::Tensor& z, const torch::Tensor& pi, double eps2, LogDetForm form) {
  const double m = static_cast<double>(z.size(0)), d = static_cast<double>(z.size(1));
  auto total = torch::zeros({}, z.options());
  auto counts = pi.sum(0);  // tr(Pi^m), differentiable through straight-through memberships
  for (int64_t g = 0; g < pi.size(1); ++g) {
    if (counts[g].item<double>() < 0.5) continue;  // no edge in this mode
    auto w = pi.select(1, g);
    total = total + counts[g] / (2.0 * m) * LogDetGram(z, w, d / (counts[g] * eps2), form);
  }
  return total;
}

}  // namespace modescope::internal

namespace modescope::internal {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

// R - R_c for d <= M with a hand-written backward. Forward: each mode's Gram
// Z^T Pi^m Z from the rows in that mode only (one-hot memberships make that a
// third of the dense product), the whole Gram as their sum, one batched Cholesky.
// Backward, with S_k = (I + a_k Gram_k)^-1 (k = 0 the whole, k = m the modes) and
// w_m = tr(Pi^m) a_m / (2M) = d / (2M eps^2) for a non-empty mode:
//   dL/dz_i     = a_0 (sum_m pi_im) S_0 z_i - 2 sum_m w_m pi_im S_m z_i
//   dL/dpi_im   = a_0/2 z_i^T S_0 z_i - w_m z_i^T S_m z_i - dT_m/dtr(Pi^m)
//   dT_m/dtr(Pi^m) = (log det_m - [tr(Pi^m) >= 1] (d - tr S_m)) / (2M)
// all from one product Z [S_0 ... S_G]. Autograd of the same forward took about
// twice the flops and most of L_social's time (docs/BENCHMARKS.md).
struct RateReductionFn : torch::autograd::Function<RateReductionFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& z, const torch::Tensor& pi, double eps2) {
    const int64_t m = z.size(0), d = z.size(1), g = pi.size(1);
    auto counts = pi.sum(0);  // tr(Pi^m) [G]
    auto grams = torch::zeros({g + 1, d, d}, z.options());
    for (int64_t k = 0; k < g; ++k) {
      auto w = pi.select(1, k);
      auto rows = torch::nonzero(w).squeeze(1);
      if (rows.size(0) == 0) continue;
      auto zk = z.index_select(0, rows);
      grams[k + 1].copy_(torch::mm((zk * w.index_select(0, rows).unsqueeze(1)).t(), zk));
    }
    grams[0].copy_(grams.narrow(0, 1, g).sum(0));  // memberships sum to one per edge
    auto a = static_cast<double>(d) /
             (torch::cat({torch::full({1}, static_cast<double>(m), z.options()), counts.clamp_min(1.0)}) * eps2);
    auto mats = torch::eye(d, z.options()).unsqueeze(0) + a.view({-1, 1, 1}) * grams;
    auto chol = torch::linalg::cholesky(mats);
    auto logdets = 2.0 * torch::log(torch::diagonal(chol, 0, -2, -1)).sum(-1);  // [G + 1]
    // An empty mode has weight tr(Pi^m) = 0 and log det(I) = 0: it drops out, as SPEC.md asks.
    auto value = 0.5 * logdets[0] - (counts / (2.0 * m) * logdets.narrow(0, 1, g)).sum();
    ctx->save_for_backward({z, pi, chol, logdets, counts, a});
    return value;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const auto &z = saved[0], &pi = saved[1], &chol = saved[2], &logdets = saved[3], &counts = saved[4], &a = saved[5];
    const int64_t m = z.size(0), d = z.size(1), g = pi.size(1);
    // cholesky_inverse returns column-major matrices; S is symmetric, so the transpose is the
    // same matrix laid out row-major. Everything below stays in the [.., d, M] layout of
    // S_k Z^T, one mm over all k: strided operands made this backward several times slower.
    auto s = torch::cholesky_inverse(chol).transpose(1, 2);                   // [G + 1, d, d], contiguous
    auto zt = z.t().contiguous();                                              // [d, M]
    auto y = torch::mm(s.reshape({(g + 1) * d, d}), zt).view({g + 1, d, m});   // S_k Z^T
    auto q = (y * zt.unsqueeze(0)).sum(1).t();                                 // z_i^T S_k z_i [M, G + 1]
    auto a0 = a[0], am = a.narrow(0, 1, g);
    auto w = counts * am / (2.0 * m);                                          // [G]
    auto trace_s = torch::diagonal(s, 0, -2, -1).sum(-1).narrow(0, 1, g);
    auto d_count = (logdets.narrow(0, 1, g) - (counts >= 1.0).to(z.dtype()) * (static_cast<double>(d) - trace_s)) /
                   (2.0 * m);
    auto grad = grads[0];
    auto d_pi = grad * (0.5 * a0 * q.narrow(1, 0, 1) - w * q.narrow(1, 1, g) - d_count);
    auto d_zt = a0 * pi.sum(1).unsqueeze(0) * y[0] - 2.0 * ((w * pi).t().unsqueeze(1) * y.narrow(0, 1, g)).sum(0);
    auto d_z = (grad * d_zt).t().contiguous();
    return {d_z, d_pi, torch::Tensor()};
  }
};

}  // namespace

torch::Tensor RateReduction(const torch::Tensor& z, const torch::Tensor& pi, double eps2) {
  const int64_t m = z.size(0), d = z.size(1);
  if (d > m) return CodingRate(z, eps2, LogDetForm::kSample) - CodingRateOfModes(z, pi, eps2, LogDetForm::kSample);
  return RateReductionFn::apply(z, pi, eps2);
}

}  // namespace modescope::internal
