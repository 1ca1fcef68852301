#include "model/internal/mdn.h"

#include <cmath>

namespace modescope::internal {

Mixture SplitMixture(const torch::Tensor& raw, int b, double log_sigma_min) {
  auto parts = raw.split_with_sizes({b, 2 * b, 2 * b}, -1);
  std::vector<int64_t> shape(raw.sizes().begin(), raw.sizes().end() - 1);
  shape.push_back(b);
  shape.push_back(2);
  Mixture m;
  m.log_alpha = torch::log_softmax(parts[0], -1);
  m.mu = parts[1].reshape(shape);
  // A soft floor keeps gradients alive while sigma cannot collapse (SPEC pitfall).
  m.log_sigma = log_sigma_min + torch::nn::functional::softplus(parts[2].reshape(shape) - log_sigma_min);
  return m;
}

torch::Tensor MixtureNll(const Mixture& m, const torch::Tensor& y) {
  auto z = (y.unsqueeze(-2) - m.mu) * torch::exp(-m.log_sigma);  // [..., B, 2]
  auto log_n = -std::log(2.0 * M_PI) - m.log_sigma.sum(-1) - 0.5 * (z * z).sum(-1);
  return -torch::logsumexp(m.log_alpha + log_n, -1);
}

torch::Tensor SampleMixture(const Mixture& m, at::Generator& gen, double sigma_scale) {
  const int64_t b = m.log_alpha.size(-1);
  auto probs = m.log_alpha.exp().reshape({-1, b});
  auto pick = torch::multinomial(probs, 1, /*replacement=*/true, gen);  // [R, 1]
  auto mu = m.mu.reshape({-1, b, 2});
  auto sigma = m.log_sigma.exp().reshape({-1, b, 2});
  auto idx = pick.unsqueeze(-1).expand({-1, 1, 2});
  auto mu_k = mu.gather(1, idx).squeeze(1);
  auto sigma_k = sigma.gather(1, idx).squeeze(1);
  auto noise = at::normal(0.0, 1.0, mu_k.sizes(), gen);
  std::vector<int64_t> shape(m.mu.sizes().begin(), m.mu.sizes().end() - 2);
  shape.push_back(2);
  return (mu_k + (sigma_scale * sigma_k) * noise).reshape(shape);
}

torch::Tensor MostLikelyMean(const Mixture& m) {
  auto best = m.log_alpha.argmax(-1, /*keepdim=*/true);  // [..., 1]
  std::vector<int64_t> expand(m.mu.sizes().begin(), m.mu.sizes().end());
  expand[expand.size() - 2] = 1;
  return m.mu.gather(-2, best.unsqueeze(-1).expand(expand)).squeeze(-2);
}

torch::Tensor MixtureMean(const Mixture& m) { return (m.log_alpha.exp().unsqueeze(-1) * m.mu).sum(-2); }

}  // namespace modescope::internal
