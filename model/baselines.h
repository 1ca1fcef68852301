#pragma once
// Baselines through the same windows and metrics: constant velocity and a
// constant-velocity Kalman filter (Eigen). Both give one future (K = 1).
#include "model/predictor.h"
#include "model/window.h"

namespace modescope {

struct KalmanOptions {
  double accel_noise = 0.5;   // process noise: white acceleration, m/s^2 per step (std)
  double meas_noise_m = 0.05; // measurement noise std, metres
};

// The last observed offset repeated for every future step.
Futures PredictConstantVelocity(const Window& w, int obs_steps, int pred_steps);

// Filters the observed positions with a constant-velocity model, then predicts.
Futures PredictKalman(const Window& w, int obs_steps, int pred_steps, const KalmanOptions& o = {});

}  // namespace modescope
