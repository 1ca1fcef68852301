#pragma once
// Internal to model/: the edge head of the social layer (docs/MODEL.md steps 2-3 and
// step 6's chosen slice and eta) as two fused autograd functions.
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

// The weights of step 6's pattern gate FC(G -> R): weight [R, G], bias [R].
struct PatternGateWeights {
  torch::Tensor weight;
  torch::Tensor bias;
};

struct ChosenSliceAndEta {
  torch::Tensor slice;  // [E, R] sum_g chosen_e,g E_hat_e,g, the chosen mode's slice (step 5's rows)
  torch::Tensor eta;    // [rows, R] eta_i = sum over i's edges e of G_hat_e * slice_e, G_hat_e = FC(G -> R)(chosen_e)
};

// Step 6: each edge's chosen slice (chosen [E, G] one-hot, straight-through or soft)
// and eta, the sum of the gated slices over the edges of each output row
// (row_of_edge [E] in [0, rows)). Differentiable in all weights and in chosen
// (d chosen_e,g = d slice'_e . E_hat_e,g + d G_hat_e . W_g, slice' the slice's total gradient).
ChosenSliceAndEta ChosenSliceAndPatternEta(const torch::Tensor& features, const EdgeEmbedWeights& embed,
                                           const torch::Tensor& chosen, const PatternGateWeights& pattern,
                                           const torch::Tensor& row_of_edge, int64_t rows);

struct EdgeHeadOutput {
  torch::Tensor log_p, chosen, slice, eta;  // [E, G], [E, G], [E, R], [rows, R]
};

// Training's steps 2-6 (v1 and v3) in one autograd node: the scores (score_weight [R],
// score_bias [1]), log p and the straight-through Gumbel draw with the given noise [E, G]
// (mode_choice.h), the chosen slice and eta. Equal in value and gradient to ModeScores,
// LogSoftmaxAndGumbelStraightThrough and ChosenSliceAndPatternEta in a row, but each
// edge's G*R pre-activations are computed once per pass instead of once per node, and
// one weight-gradient accumulation serves the scores and the slice.
EdgeHeadOutput EdgeHeadForTraining(const torch::Tensor& features, const EdgeEmbedWeights& embed,
                                   const torch::Tensor& score_weight, const torch::Tensor& score_bias,
                                   const PatternGateWeights& pattern, const torch::Tensor& noise, double tau,
                                   const torch::Tensor& row_of_edge, int64_t rows);

}  // namespace modescope::internal
