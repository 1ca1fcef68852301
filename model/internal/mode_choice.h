#pragma once
// Internal to model/: step 4 of the social layer, the choice of each edge's mode
// from its scores (paper Sec. III.C): the straight-through Gumbel-softmax draw of
// training and the one-hot rows it and inference build.
#include <torch/torch.h>

namespace modescope::internal {

// Gumbel(0, 1) draws of like's shape and dtype from gen.
torch::Tensor GumbelNoise(const torch::Tensor& like, at::Generator& gen);

// One-hot rows [E, G] of mode indices idx [E], with like's dtype and shape.
torch::Tensor OneHot(const torch::Tensor& idx, const torch::Tensor& like);

// Straight-through Gumbel-softmax: one-hot forward, softmax((log p + g) / tau) gradient.
torch::Tensor GumbelStraightThrough(const torch::Tensor& log_p, double tau, at::Generator& gen);

// Training's steps 3-4 in one autograd node: log p = log_softmax(scores) and
// GumbelStraightThrough(log p), with the same draws from gen. Equal in value and
// gradient to the two calls. Its forward and backward are plain loops over the
// edges: ATen's softmax kernels over a last dimension of G = 3 took about 4 % of
// a training step (docs/BENCHMARKS.md).
std::pair<torch::Tensor, torch::Tensor> LogSoftmaxAndGumbelStraightThrough(const torch::Tensor& scores, double tau,
                                                                          at::Generator& gen);

}  // namespace modescope::internal
