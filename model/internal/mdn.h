#pragma once
// Internal to model/: the mixture density head's distribution (paper Eqs. 9-10):
// B bivariate Gaussians over the next offset, alpha = softmax, sigma = exp, rho = 0.
#include <torch/torch.h>

namespace modescope::internal {

struct Mixture {
  torch::Tensor log_alpha;  // [..., B]
  torch::Tensor mu;         // [..., B, 2]
  torch::Tensor log_sigma;  // [..., B, 2]
};

// Splits the head output [..., B*5] into a mixture; log sigma floored softly at log_sigma_min.
Mixture SplitMixture(const torch::Tensor& raw, int components, double log_sigma_min);

// -log sum_g alpha_g N(y | mu_g, sigma_g) for each leading index: y [..., 2] -> [...].
torch::Tensor MixtureNll(const Mixture& m, const torch::Tensor& y);

// One draw per row: a component by alpha, then an offset from it. [..., 2]
torch::Tensor SampleMixture(const Mixture& m, at::Generator& gen, double sigma_scale = 1.0);

// The mean of the most probable component. [..., 2]
torch::Tensor MostLikelyMean(const Mixture& m);

// sum_g alpha_g mu_g. [..., 2]
torch::Tensor MixtureMean(const Mixture& m);

}  // namespace modescope::internal
