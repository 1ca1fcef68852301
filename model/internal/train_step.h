#pragma once
// Internal to model/: one optimiser step on a batch of whole windows, in one
// process or split over the ranks of a data-parallel run (docs/DISTRIBUTED.md).
// Train() and `bench train` both step through here.
#include <torch/torch.h>

#include <vector>

#include "model/internal/mode_network.h"
#include "model/data/window.h"

namespace modescope {
class Ranks;
}

namespace modescope::internal {

// The batch's random draws, made by every rank alike before the batch is split.
struct BatchDraws {
  std::vector<double> radians;        // per window: the rotation (empty: none)
  std::vector<uint64_t> noise_seed;   // per window: its Gumbel noise stream
  bool free_run = false;
};

// The weights of L_all's terms in a step: L_mdn + beta L_social + anchor (anchor term) + rollout (rollout
// term) + nce (the contrastive social term, ModelOptions::social_nce).
struct LossWeights {
  double beta = 0, anchor = 0, rollout = 0, nce = 0;
};

struct StepResult {
  double mdn = 0, social = 0, grad_norm = 0;  // the whole batch's, on every rank
  double rollout = 0;                         // the rollout term's value (0 when it does not weigh)
  double nce = 0;                             // the contrastive term's value (0 when it does not weigh)
  bool stopped = false;                       // some rank asked to stop: no step was taken
};

// Steps 1-9 and an optimiser step. Without ranks (or with one) the whole batch runs
// here. With ranks, each rank takes consecutive windows with about a W-th of the
// work: its MDN term is its share of the batch's mean; each step's edge rows go to
// the one rank that takes that step's coding rates, laid out in one process's
// order, and the rates' gradients come back to the rows' ranks; the parameter
// gradients are summed. So W ranks take the step one process would, up to the
// order of float sums. `weights` weigh the terms (TeacherOutput).
StepResult TrainStep(ModeNetwork& net, torch::optim::Optimizer& optimizer, const std::vector<const Window*>& windows,
                     const BatchDraws& draws, const LossWeights& weights, double clip, Ranks* ranks,
                     bool stop_requested);

}  // namespace modescope::internal
