#include "model/internal/social_term.h"

#include <cmath>

#include "model/internal/coding_rate.h"
#include "model/internal/mode_choice.h"

namespace modescope::internal {

torch::Tensor MembershipImbalance(const torch::Tensor& pi, const std::vector<int64_t>& rows_per_step) {
  const int64_t steps = static_cast<int64_t>(rows_per_step.size()), g = pi.size(1);
  auto step_of_row = torch::empty({pi.size(0)}, torch::kLong);
  auto counts = torch::empty({steps}, pi.options());
  for (int64_t t = 0, from = 0; t < steps; from += rows_per_step[t], ++t) {
    step_of_row.narrow(0, from, rows_per_step[t]).fill_(t);
    counts[t] = static_cast<double>(rows_per_step[t]);
  }
  return ImbalanceOfMeans(torch::zeros({steps, g}, pi.options()).index_add(0, step_of_row, pi) / counts.unsqueeze(1));
}

torch::Tensor ImbalanceOfMeans(const torch::Tensor& mean) {
  // pbar log(G pbar) -> 0 as pbar -> 0; the clamp keeps an empty mode's log finite.
  return (mean * (mean.clamp_min(1e-12) * static_cast<double>(mean.size(1))).log()).sum(1);
}

torch::Tensor SocialTermOverSteps(const torch::Tensor& z, const torch::Tensor& pi,
                                  const std::vector<int64_t>& rows_per_step, const ModelOptions& o) {
  auto z_in = o.social_detach ? z.detach() : z;
  auto term = -o.lambda * RateReductionOfSlices(z_in, pi, rows_per_step, o.eps2);
  if (o.balance > 0) term = term + o.balance * MembershipImbalance(pi, rows_per_step);
  return term;
}

torch::Tensor SocialMemberships(const torch::Tensor& log_p, const torch::Tensor& chosen, const ModelOptions& o) {
  if (o.social_membership == SocialMembership::kSampled) return chosen;
  auto p = log_p.exp();
  if (o.social_membership == SocialMembership::kSoft) return p;
  // "hard": the argmax in value, p's gradient (straight-through).
  auto hard = OneHot(std::get<1>(p.detach().max(1)), p);
  return hard + (p - p.detach());
}

torch::Tensor NullPriorKl(const torch::Tensor& log_p, double null) {
  const int64_t g = log_p.size(1);
  auto log_prior = torch::full({g}, std::log((1 - null) / (g - 1)), log_p.options());
  log_prior[0] = std::log(null);
  return (log_p.exp() * (log_p - log_prior)).sum();
}

}  // namespace modescope::internal
