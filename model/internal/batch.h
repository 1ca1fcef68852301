#pragma once
// Internal to model/: a batch of windows as dense tensors. Windows are stacked
// along the agent axis; first_agent keeps edges inside their window.
#include <torch/torch.h>

#include <functional>
#include <vector>

#include "model/internal/edges.h"
#include "model/data/window.h"

namespace modescope::internal {

struct Batch {
  torch::Tensor pos;        // [N, T, 2] metres
  torch::Tensor offset;     // [N, T, 2] metres per step
  int num_windows = 0;
  std::vector<int> first_agent;  // per window, index of its first agent; plus N at the end
  // Every ordered pair (i, j), i != j, of agents in the same window: the
  // candidates of the neighbourhood rule, so edges never cost N x N.
  torch::Tensor pair_i, pair_j;  // [P] int64
  // When set, replaces the model's rule at each inference step: positions [N, 2]
  // and the window layout give the edges (e.g. Voronoi neighbours from analysis/).
  std::function<Edges(const torch::Tensor& pos, const std::vector<int>& first_agent)> edges_at;
  // Training: when set (one per window), each window's Gumbel noise comes from its own
  // stream, so a window draws the same noise in any batch and on any rank.
  std::vector<uint64_t> window_noise_seed;
  int64_t NumAgents() const { return pos.size(0); }
};

Batch MakeBatch(const std::vector<const Window*>& windows);

// Turns window w of b (positions and offsets) by radians[w] about the origin.
void RotateWindows(Batch& b, const std::vector<double>& radians);

// The ordered intra-window pairs of windows laid out by first_agent.
void MakePairs(Batch& b);

// The same batch repeated k times along the agent axis, each copy its own
// window (k independent joint rollouts): copy c of window w is window c*W + w.
Batch Repeat(const Batch& b, int k);

}  // namespace modescope::internal
