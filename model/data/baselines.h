#pragma once
// Baselines through the same windows and metrics: constant velocity and a
// constant-velocity Kalman filter (Eigen), one future each (K = 1), and sampled
// constant velocity, K futures.
#include <cstdint>
#include <vector>

#include "model/data/futures.h"
#include "model/data/window.h"

namespace modescope {

struct KalmanOptions {
  double accel_noise = 0.5;   // process noise: white acceleration, m/s^2 per step (std)
  double meas_noise_m = 0.05; // measurement noise std, metres
};

// The last observed offset repeated for every future step.
Futures PredictConstantVelocity(const Window& w, int obs_steps, int pred_steps);

// Schöller et al. 2020 ("What the constant velocity model can teach us about pedestrian
// motion prediction"): K futures, each the last observed offset turned by its own angle
// drawn from N(0, sigma_deg^2) and repeated; the draws come from `seed`. The K = 1 future
// (most_likely_m) is constant velocity. sigma 0 gives K copies of constant velocity.
Futures PredictSampledConstantVelocity(const Window& w, int obs_steps, int pred_steps, int k, double sigma_deg,
                                       uint64_t seed);

// Their paper's heading spread, the default of `eval --baseline cv-sampled` and the report.
constexpr double kHeadingSigmaDeg = 25.0;

// The same for every window, window i drawing from seed + i: its draws do not depend on the others.
std::vector<Futures> PredictSampledConstantVelocity(const std::vector<Window>& windows, int obs_steps, int pred_steps,
                                                    int k, double sigma_deg, uint64_t seed);

// Filters the observed positions with a constant-velocity model, then predicts.
Futures PredictKalman(const Window& w, int obs_steps, int pred_steps, const KalmanOptions& o = {});

}  // namespace modescope
