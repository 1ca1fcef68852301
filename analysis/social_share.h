#pragma once
// How much the neighbours matter at all (docs/RESULTS.md, "The social share"): a model's
// forecasts as modelled against its forecasts with every neighbour left out of every agent's
// edges (its own counterfactual, as `effects` makes it, on the same draws), per agent-window,
// with the mean difference's interval. Windows advance by one step and share most of their
// steps, so the unit resampled is a block of windows: those of one scene whose start steps fall
// in the same stretch of a window's length (20 steps), the block bootstrap of a series.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/track_bootstrap.h"
#include "model/predictor.h"
#include "model/data/window.h"

namespace modescope {

struct SocialShareStat {
  double modelled = 0, alone = 0;  // means over agent-windows, metres
  double diff = 0;                 // alone - modelled
  Interval ci;                     // of diff
};

struct SocialShare {
  long agents = 0, blocks = 0;
  SocialShareStat min_ade, min_fde, ade_k1, fde_k1;  // best-of-K per pedestrian; the single forecast
  BootstrapOptions bootstrap;
};

// The futures of each window as modelled and alone (the same k and seed), scored on its truth.
SocialShare MeasureSocialShare(const std::vector<const Window*>& windows, const std::vector<Futures>& modelled,
                               const std::vector<Futures>& alone, int obs_steps, const BootstrapOptions& o = {});

// {"ade_per_pedestrian": {"modelled", "alone", "diff", "ci95"}, ...} and "blocks".
nlohmann::json ToJson(const SocialShare& s);

}  // namespace modescope
