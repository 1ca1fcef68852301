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
