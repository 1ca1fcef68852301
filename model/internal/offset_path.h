#pragma once
// Internal to model/: the positions of a fed-back rollout from its offsets (docs/MODEL.md). With
// offset_base "cv" each step's mixture output is a deviation from the last observed offset, and
// the positions are constant velocity made as the cv baseline makes it (model/data/baselines.cpp, in
// double) plus the deviations so far, so that zero deviations give the baseline's positions
// exactly; else the outputs are the offsets and are summed. One rule for ModeNetworkImpl::Rollout
// and the effects' counterfactual rows (model/edge_effects.cpp).
#include <torch/torch.h>

namespace modescope::internal {

class OffsetPath {
 public:
  // From the last two observed positions [N, 2] and the last observed offset.
  OffsetPath(bool from_cv, const torch::Tensor& last_pos, const torch::Tensor& prev_pos,
             const torch::Tensor& last_offset)
      : pos_(last_pos) {
    if (!from_cv) return;
    base_ = last_offset;
    last_ = last_pos.to(torch::kDouble);
    velocity_ = last_ - prev_pos.to(torch::kDouble);
  }
  // One step: the mixture's output in, the offset fed back to the network out; pos() moves on.
  torch::Tensor Advance(const torch::Tensor& output) {
    ++steps_;
    if (!base_.defined()) {
      pos_ = pos_ + output;
      return output;
    }
    deviations_ = steps_ == 1 ? output : deviations_ + output;
    pos_ = (last_ + velocity_ * static_cast<double>(steps_)).to(torch::kFloat) + deviations_;
    return output + base_;
  }
  const torch::Tensor& pos() const { return pos_; }

 private:
  torch::Tensor pos_, base_, last_, velocity_, deviations_;
  int64_t steps_ = 0;
};

}  // namespace modescope::internal
