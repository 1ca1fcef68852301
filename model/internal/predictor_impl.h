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

}  // namespace modescope
