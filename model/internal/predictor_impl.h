#pragma once
// Internal to model/: what a Predictor holds.
#include "model/internal/mode_network.h"
#include "model/predictor.h"

namespace modescope {

struct Predictor::Impl {
  ModelOptions options;
  CheckpointInfo info;
  internal::ModeNetwork net{nullptr};
};

// The network behind a Predictor. Non-const from a const Predictor: inference changes no weight, but
// LibTorch's modules have no const methods.
inline Predictor::Impl& ImplOf(const Predictor& p) { return *p.impl_; }

}  // namespace modescope
