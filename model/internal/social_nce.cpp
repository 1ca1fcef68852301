#include "model/internal/social_nce.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace modescope::internal {

torch::Tensor NceZone(double radius) {
  const double d = std::sqrt(0.5);
  return radius * torch::tensor({1.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, -1.0, d, d, d, -d, -d, d, -d, -d, 0.0, 0.0},
                                torch::kDouble)
                      .view({9, 2});
}

torch::Tensor SocialNceLoss(const torch::Tensor& forecast, const torch::Tensor& truth, const torch::Tensor& pair_i,
                            const torch::Tensor& pair_j, double temperature, double radius, double noise,
                            const NceNoise& draws) {
  const int64_t n = forecast.size(0), h = forecast.size(1);
  // + 1e-12 keeps each distance's gradient finite where the forecast sits on a key.
  auto distance = [](const torch::Tensor& d) { return (d.pow(2).sum(-1) + 1e-12).sqrt(); };
  auto positive = truth;
  if (noise > 0 && draws.positive.defined()) positive = positive + noise * draws.positive;
  const auto d_pos = distance(forecast - positive);  // [N, H]
  if (pair_i.size(0) == 0) return (0 * d_pos).sum(1);  // nothing to contrast; still a function of the forecast
  auto negative = truth.index_select(0, pair_j).unsqueeze(2) + NceZone(radius).to(truth.scalar_type()).view({1, 1, 9, 2});
  if (noise > 0 && draws.negative.defined()) negative = negative + noise * draws.negative;
  const auto d_neg = distance(forecast.index_select(0, pair_i).unsqueeze(2) - negative);  // [P, H, 9]
  // a = logit(negative) - logit(positive); the loss is log(1 + sum over i's negatives of exp(a)), a
  // log-sum-exp over each agent's negatives laid out densely (its k-th pair in slot k, the rest -inf).
  const auto a = (d_pos.index_select(0, pair_i).unsqueeze(2) - d_neg) / temperature;
  auto slot = torch::empty_like(pair_i);
  std::vector<int64_t> count(n, 0);
  const int64_t* pi = pair_i.data_ptr<int64_t>();
  int64_t* ps = slot.data_ptr<int64_t>();
  for (int64_t p = 0; p < pair_i.size(0); ++p) ps[p] = count[pi[p]]++;
  const int64_t slots = *std::max_element(count.begin(), count.end());
  auto dense = torch::full({n, slots, h, 9}, -std::numeric_limits<double>::infinity(), a.options())
                   .index_put({pair_i, slot}, a);
  auto logits = torch::cat({torch::zeros({n, h, 1}, a.options()), dense.permute({0, 2, 1, 3}).reshape({n, h, slots * 9})}, 2);
  return torch::logsumexp(logits, 2).sum(1);
}

}  // namespace modescope::internal
