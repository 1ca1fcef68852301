#pragma once
// Internal to model/: the neighbourhood rule as an edge list. Edges (i -> j)
// join two agents of the same window present at the step, i != j, within the rule.
#include <torch/torch.h>

#include "model/model_options.h"

namespace modescope::internal {

struct Edges {
  torch::Tensor agent;     // [E] int64, i
  torch::Tensor neighbor;  // [E] int64, j
  torch::Tensor step;      // [E] int64, the step index (0 when built for one step)
};

// Edges at every step among the candidate pairs (pair_i, pair_j): pos [N, T, 2]
// or [N, 2]; present [N, T] (or [N]) bool, or undefined when all are present.
// Edges come sorted by step, then by position in the pair list.
Edges EdgesOverSteps(const torch::Tensor& pos, const torch::Tensor& pair_i, const torch::Tensor& pair_j,
                     const torch::Tensor& present, const Neighborhood& rule);

// E_ij = [p_i - p_j, v_i - v_j] for each edge: [E, 4]; pos and offset [N, T, 2] (or [N, 2] with step ignored).
// In the agent frame both vectors are written in agent i's frame: x along its offset v_i, y to its
// left; an agent slower than kStandingStepM per step has no heading, and its x points at j instead.
// Either way the features are differentiable in pos and offset.
torch::Tensor EdgeFeatures(const Edges& e, const torch::Tensor& pos, const torch::Tensor& offset, ReferenceFrame frame);

}  // namespace modescope::internal
