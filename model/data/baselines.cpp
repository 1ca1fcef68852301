#include "model/data/baselines.h"

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "base/user_error.h"

namespace modescope {
namespace {

Futures Empty(const Window& w, int pred_steps) {
  Futures f;
  f.k = 1;
  f.agents = w.NumAgents();
  f.pred_steps = pred_steps;
  f.pos_m.resize(static_cast<size_t>(f.agents) * pred_steps * 2);
  return f;
}

void SetBoth(Futures& f, int a, int t, const Eigen::Vector2d& p) {
  for (int xy = 0; xy < 2; ++xy) f.pos_m[(static_cast<size_t>(a) * f.pred_steps + t) * 2 + xy] = static_cast<float>(p[xy]);
}

}  // namespace

Futures PredictConstantVelocity(const Window& w, int obs_steps, int pred_steps) {
  Futures f = Empty(w, pred_steps);
  for (int a = 0; a < f.agents; ++a) {
    const Eigen::Vector2d last(w.Pos(a, obs_steps - 1, 0), w.Pos(a, obs_steps - 1, 1));
    const Eigen::Vector2d prev(w.Pos(a, obs_steps - 2, 0), w.Pos(a, obs_steps - 2, 1));
    for (int t = 0; t < pred_steps; ++t) SetBoth(f, a, t, last + (t + 1) * (last - prev));
  }
  f.most_likely_m = f.pos_m;
  return f;
}

Futures PredictSampledConstantVelocity(const Window& w, int obs_steps, int pred_steps, int k, double sigma_deg,
                                       uint64_t seed) {
  CheckUser(k >= 1, "--k: expected at least 1 sample, got " + std::to_string(k));
  CheckUser(sigma_deg >= 0, "--heading-sigma: expected a non-negative angle in degrees");
  const Futures cv = PredictConstantVelocity(w, obs_steps, pred_steps);
  Futures f;
  f.k = k;
  f.agents = w.NumAgents();
  f.pred_steps = pred_steps;
  f.most_likely_m = cv.pos_m;
  f.pos_m.resize(static_cast<size_t>(k) * f.agents * pred_steps * 2);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> angle_deg(0.0, 1.0);
  for (int s = 0; s < k; ++s) {
    for (int a = 0; a < f.agents; ++a) {
      const double theta = sigma_deg * angle_deg(rng) * M_PI / 180.0;
      const Eigen::Vector2d last(w.Pos(a, obs_steps - 1, 0), w.Pos(a, obs_steps - 1, 1));
      const Eigen::Vector2d prev(w.Pos(a, obs_steps - 2, 0), w.Pos(a, obs_steps - 2, 1));
      const Eigen::Vector2d v = Eigen::Rotation2Dd(theta) * (last - prev);
      for (int t = 0; t < pred_steps; ++t) {
        const Eigen::Vector2d p = last + (t + 1) * v;
        for (int xy = 0; xy < 2; ++xy)
          f.pos_m[((static_cast<size_t>(s) * f.agents + a) * pred_steps + t) * 2 + xy] = static_cast<float>(p[xy]);
      }
    }
  }
  return f;
}

std::vector<Futures> PredictSampledConstantVelocity(const std::vector<Window>& windows, int obs_steps, int pred_steps,
                                                    int k, double sigma_deg, uint64_t seed) {
  std::vector<Futures> out;
  for (size_t i = 0; i < windows.size(); ++i)
    out.push_back(PredictSampledConstantVelocity(windows[i], obs_steps, pred_steps, k, sigma_deg, seed + i));
  return out;
}

Futures PredictKalman(const Window& w, int obs_steps, int pred_steps, const KalmanOptions& o) {
  Futures f = Empty(w, pred_steps);
  // State [x, y, vx, vy] per step (velocity in metres per step).
  Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
  A(0, 2) = A(1, 3) = 1.0;
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  Eigen::Matrix<double, 4, 2> G;
  G << 0.5, 0, 0, 0.5, 1, 0, 0, 1;
  const Eigen::Matrix4d Q = G * G.transpose() * (o.accel_noise * o.accel_noise);
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * (o.meas_noise_m * o.meas_noise_m);
  for (int a = 0; a < f.agents; ++a) {
    auto obs = [&](int t) { return Eigen::Vector2d(w.Pos(a, t, 0), w.Pos(a, t, 1)); };
    // Initialised from the first two observations; an exact straight walk then has zero innovation.
    Eigen::Vector4d x;
    x << obs(1), obs(1) - obs(0);
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
    P.topLeftCorner<2, 2>() = R;
    P.bottomRightCorner<2, 2>() = 2 * R;
    for (int t = 2; t < obs_steps; ++t) {
      x = A * x;
      P = A * P * A.transpose() + Q;
      const Eigen::Matrix2d S = H * P * H.transpose() + R;
      const Eigen::Matrix<double, 4, 2> K = P * H.transpose() * S.inverse();
      x = x + K * (obs(t) - H * x);
      P = (Eigen::Matrix4d::Identity() - K * H) * P;
    }
    for (int t = 0; t < pred_steps; ++t) {
      x = A * x;
      SetBoth(f, a, t, x.head<2>());
    }
  }
  f.most_likely_m = f.pos_m;
  return f;
}

}  // namespace modescope
