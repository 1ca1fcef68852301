#pragma once
// Internal to model/: the LSTM of docs/MODEL.md step 7 over a whole teacher-forced
// sequence as one autograd function. Under teacher forcing every input step is
// known before the recurrence starts, so the input projection of all steps is one
// product, the backward one pass back through time, and the weight gradients
// three products over all steps; torch::nn::LSTMCell step by step built about a
// dozen autograd nodes per step (docs/BENCHMARKS.md).
#include <torch/torch.h>

namespace modescope::internal {

// A torch::nn::LSTMCell's parameters: w_ih [4H, I], w_hh [4H, H], b_ih and b_hh
// [4H], gates in the order i, f, g, o.
struct LstmWeights {
  torch::Tensor w_ih, w_hh, b_ih, b_hh;
};

// h_t of (h_t, c_t) = LSTMCell(x_t, (h_t-1, c_t-1)) for t = 0 .. T-1, from zero
// state; x [N, T, I] -> [T, N, H] (time-major). Differentiable in x and the weights.
torch::Tensor LstmSequence(const torch::Tensor& x, const LstmWeights& w);

}  // namespace modescope::internal
