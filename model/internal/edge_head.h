#pragma once
// Internal to model/: the edge head of the social layer (SPEC.md steps 2-3 and
// the chosen slice of step 6) as two fused autograd functions.
//
// E_hat_ij = ReLU(FC(4 -> G*R)(E_ij)) is never stored: each function recomputes
// an edge's G*R values from its 4 features, in cache, in its forward and its
// backward. As ATen operations the [E, G, R] tensor was written and read about
// a dozen times per training step (measured gain in docs/BENCHMARKS.md).
#include <torch/torch.h>

namespace modescope::internal {

// The weights of FC(4 -> G*R): weight [G*R, 4], bias [G*R] (a torch::nn::Linear's).
struct EdgeEmbedWeights {
  torch::Tensor weight;
  torch::Tensor bias;
};

// Score of each mode's R-slice without the score's bias: [E, G], entry (e, g) =
// score_weight . E_hat_e,g; features [E, 4], score_weight [R]. Differentiable in
// the weights (features carry no gradient).
torch::Tensor ModeScores(const torch::Tensor& features, const EdgeEmbedWeights& embed,
                         const torch::Tensor& score_weight, int64_t modes);

// sum_g chosen_e,g E_hat_e,g: [E, R]; chosen [E, G] (one-hot, straight-through or
// soft). Differentiable in the weights and in chosen (d chosen_e,g = d slice . E_hat_e,g).
torch::Tensor ChosenSlice(const torch::Tensor& features, const EdgeEmbedWeights& embed, const torch::Tensor& chosen);

}  // namespace modescope::internal
