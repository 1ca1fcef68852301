#pragma once
// Internal to model/: the contrastive social term after Social-NCE (Liu, Yan and Alahi, ICCV 2021;
// docs/MODEL.md, "A contrastive social term"), with the forecast itself as the query: for each agent i
// and each of the first H predicted steps, the softmax over "keys" of the similarity -|y_hat - key| / tau,
// whose positive key is i's true position and whose negatives are points around every other agent's
// true position of the same window at that step. Its loss -log p(positive) pulls the forecast to the
// truth and pushes it out of the zones the other agents will be in, in proportion to how close it is
// to them: a far agent's keys weigh exp(-distance / tau), next to nothing.
#include <torch/torch.h>

namespace modescope::internal {

// The negatives' places about a neighbour's position, as Social-NCE's: its eight compass points at
// `radius` and the position itself [9, 2].
torch::Tensor NceZone(double radius);

struct NceNoise {
  torch::Tensor positive;  // [N, H, 2] standard normal, or undefined: none
  torch::Tensor negative;  // [P, H, 9, 2] standard normal, or undefined: none
};

// forecast [N, H, 2] (with its gradient) and truth [N, H, 2]; pair_i, pair_j [P] the ordered pairs of
// agents of the same window (batch.h). Each key is moved by `noise` (m) times its entry of `draws`.
// Returns each agent's loss summed over the H steps [N] (0 for an agent alone in its window).
torch::Tensor SocialNceLoss(const torch::Tensor& forecast, const torch::Tensor& truth, const torch::Tensor& pair_i,
                            const torch::Tensor& pair_j, double temperature, double radius, double noise,
                            const NceNoise& draws);

}  // namespace modescope::internal
