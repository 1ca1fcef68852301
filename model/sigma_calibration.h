#pragma once
// The sigma calibration: the spread of sampled futures, the sigma scale of each
// drawn offset (ModelOptions::sample_sigma_scale), chosen by best-of-K ADE on
// validation windows, never on test. (The camera calibration is renderer/camera/.)
#include <functional>
#include <vector>

#include "model/evaluate.h"
#include "model/predictor.h"
#include "model/data/window.h"

namespace modescope {

struct SpreadTrial {
  double sigma_scale = 1.0;
  Metrics metrics;
};

// Evaluates `model` on `windows` at each scale (same K and seed for all, so the
// trials differ only by the scale) and returns them in the order given.
// `model` keeps the scale of the last trial; the caller sets the one it keeps.
// `on_trial` sees each trial as it is done (progress).
std::vector<SpreadTrial> TrySigmaScales(Predictor& model, const std::vector<Window>& windows,
                                        const std::vector<double>& scales, int k, uint64_t seed,
                                        const std::function<void(const SpreadTrial&)>& on_trial = {});

// The trial with the smallest per-pedestrian ADE (the first on ties).
const SpreadTrial& BestTrial(const std::vector<SpreadTrial>& trials);

}  // namespace modescope
