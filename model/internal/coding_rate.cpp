#include "model/internal/coding_rate.h"

#include <algorithm>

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

// One pass over y = [Z S_0 ... Z S_G] ([M, (G + 1) d]): the quadratic forms
// q_ik = z_i^T S_k z_i and the row gradients dz_i = sum_k coef_ik S_k z_i, without
// the [G + 1, M, d] temporaries that elementwise ATen operations would write.
template <typename T>
void FormsAndRowGradients(const torch::Tensor& y, const torch::Tensor& z, const torch::Tensor& coef, torch::Tensor& q,
                          torch::Tensor& dz) {
  const int64_t m = z.size(0), d = z.size(1), k1 = coef.size(1);
  const T *py = y.data_ptr<T>(), *pz = z.data_ptr<T>(), *pc = coef.data_ptr<T>();
  T *pq = q.data_ptr<T>(), *pd = dz.data_ptr<T>();
  for (int64_t i = 0; i < m; ++i) {
    const T* zi = pz + i * d;
    T* di = pd + i * d;
    std::fill(di, di + d, T(0));
    for (int64_t k = 0; k < k1; ++k) {
      const T* yk = py + (i * k1 + k) * d;
      T acc = 0;
#pragma omp simd reduction(+ : acc)
      for (int64_t r = 0; r < d; ++r) acc += yk[r] * zi[r];
      pq[i * k1 + k] = acc;
      const T c = pc[i * k1 + k];
      if (c == 0) continue;  // one-hot memberships: only the whole Gram's and the edge's own mode's terms
#pragma omp simd
      for (int64_t r = 0; r < d; ++r) di[r] += c * yk[r];
    }
  }
}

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
    // S is symmetric, so Z S_k for all k is one mm with [S_0 ... S_G] side by side.
    auto s = torch::cholesky_inverse(chol);                                    // [G + 1, d, d]
    auto y = torch::mm(z, s.permute({1, 0, 2}).reshape({d, (g + 1) * d}));      // [M, (G + 1) d]
    auto a0 = a[0], am = a.narrow(0, 1, g);
    auto w = counts * am / (2.0 * m);                                          // [G]
    auto q = torch::empty({m, g + 1}, z.options());
    auto d_z = torch::empty({m, d}, z.options());
    auto coef = torch::cat({a0 * pi.sum(1, /*keepdim=*/true), -2.0 * w * pi}, 1).contiguous();  // [M, G + 1]
    AT_DISPATCH_FLOATING_TYPES(z.scalar_type(), "RateReductionBackward",
                               [&] { FormsAndRowGradients<scalar_t>(y, z.contiguous(), coef, q, d_z); });
    auto trace_s = torch::diagonal(s, 0, -2, -1).sum(-1).narrow(0, 1, g);
    auto d_count = (logdets.narrow(0, 1, g) - (counts >= 1.0).to(z.dtype()) * (static_cast<double>(d) - trace_s)) /
                   (2.0 * m);
    auto grad = grads[0];
    auto d_pi = grad * (0.5 * a0 * q.narrow(1, 0, 1) - w * q.narrow(1, 1, g) - d_count);
    d_z.mul_(grad);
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
