#pragma once
// ADE / FDE of predicted futures against a window's ground truth, best-of-K
// in both conventions (SPEC.md, "Evaluation").
#include <vector>

#include "model/predictor.h"
#include "model/window.h"

namespace modescope {

struct Metrics {
  int k = 0;
  long windows = 0, agents = 0;
  // Per pedestrian (Social-STGCNN): min over samples for each pedestrian, then the mean.
  double ade_ped = 0, fde_ped = 0;
  // Joint per window (Social GAN): the one sample with the smallest summed error per window.
  double ade_joint = 0, fde_joint = 0;
  // The K = 1 rollout (most likely component's mean, fed back).
  double ade_k1 = 0, fde_k1 = 0;
};

// Scores futures[w] against windows[w]'s steps obs_steps.. (metres).
Metrics ScoreFutures(const std::vector<const Window*>& windows, const std::vector<Futures>& futures, int obs_steps);

// Samples K futures of every window (in batches) and scores them.
// With `edge_rule`, the rollouts take their edges from it instead of the model's rule.
Metrics Evaluate(const Predictor& model, const std::vector<Window>& windows, int k, uint64_t seed, int batch = 64,
                 const EdgeRule& edge_rule = {});

}  // namespace modescope
