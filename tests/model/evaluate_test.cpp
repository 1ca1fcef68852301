#include <catch2/catch.hpp>
#include <cmath>

#include "model/data/baselines.h"
#include "model/evaluate.h"

using namespace modescope;

namespace {

// Agents walking straight at constant speed: a = (x0, y0, vx, vy) in metres and metres per step.
Window StraightWalk(const std::vector<std::array<float, 4>>& agents) {
  Window w;
  w.num_steps = 20;
  for (size_t a = 0; a < agents.size(); ++a) {
    w.ped_ids.push_back(static_cast<int>(a));
    for (int t = 0; t < 20; ++t) {
      w.pos_m.push_back(agents[a][0] + agents[a][2] * t);
      w.pos_m.push_back(agents[a][1] + agents[a][3] * t);
      w.offset_m.push_back(t ? agents[a][2] : 0);
      w.offset_m.push_back(t ? agents[a][3] : 0);
    }
  }
  return w;
}

// Futures of k samples where sample s of agent a is the truth shifted by shift[s][a] metres in x.
Futures Shifted(const Window& w, const std::vector<std::vector<float>>& shift) {
  Futures f;
  f.k = static_cast<int>(shift.size());
  f.agents = w.NumAgents();
  f.pred_steps = 12;
  for (int s = 0; s < f.k; ++s)
    for (int a = 0; a < f.agents; ++a)
      for (int t = 0; t < 12; ++t) {
        f.pos_m.push_back(w.Pos(a, 8 + t, 0) + shift[s][a]);
        f.pos_m.push_back(w.Pos(a, 8 + t, 1));
      }
  f.most_likely_m.assign(f.pos_m.begin(), f.pos_m.begin() + f.agents * 24);
  return f;
}

}  // namespace

TEST_CASE("Baselines: CV and Kalman on a straight constant-speed walk have zero error", "[model]") {
  const Window w = StraightWalk({{0, 0, 0.4f, 0.1f}, {5, 2, -0.3f, 0.25f}});
  for (const Futures& f : {PredictConstantVelocity(w, 8, 12), PredictKalman(w, 8, 12)}) {
    const Metrics m = ScoreFutures({&w}, {f}, 8);
    CHECK(m.ade_ped == Approx(0).margin(1e-5));
    CHECK(m.fde_ped == Approx(0).margin(1e-5));
    CHECK(m.ade_joint == Approx(0).margin(1e-5));
  }
  // A turn after the observation: CV misses by the hand-computed amount.
  Window turn = w;
  for (int t = 8; t < 20; ++t) turn.pos_m[(0 * 20 + t) * 2 + 1] += 0.1f * (t - 7);  // agent 0 drifts +0.1 m/step in y
  const Metrics m = ScoreFutures({&turn}, {PredictConstantVelocity(turn, 8, 12)}, 8);
  CHECK(m.fde_ped == Approx((1.2 + 0.0) / 2).epsilon(1e-5));       // agent 0 off by 1.2 m at the end, agent 1 exact
  CHECK(m.ade_ped == Approx((0.65 + 0.0) / 2).epsilon(1e-5));      // mean of 0.1..1.2 is 0.65
  // CV's single forecast is the same line: its K = 1 errors too, the FDE at the last step (1.2 m, not 1.1).
  CHECK(m.fde_k1 == Approx((1.2 + 0.0) / 2).epsilon(1e-5));
  CHECK(m.ade_k1 == Approx((0.65 + 0.0) / 2).epsilon(1e-5));
  // The same line scored as a point forecast (every --single option's path): FDE at the last step.
  const PointMetrics p = ScorePoint({&turn}, {PredictConstantVelocity(turn, 8, 12).most_likely_m}, 8, 12);
  CHECK(p.fde == Approx((1.2 + 0.0) / 2).epsilon(1e-5));
  CHECK(p.ade == Approx((0.65 + 0.0) / 2).epsilon(1e-5));
}

TEST_CASE("ADE/FDE: both best-of-K conventions on hand-made predictions", "[model]") {
  const Window w = StraightWalk({{0, 0, 0.4f, 0}, {0, 3, 0.4f, 0}});
  // Sample 0: agent 0 exact, agent 1 off by 2 m. Sample 1: agent 0 off by 1 m, agent 1 off by 0.5 m.
  const Futures f = Shifted(w, {{0.0f, 2.0f}, {1.0f, 0.5f}});
  const Metrics m = ScoreFutures({&w}, {f}, 8);
  // Per pedestrian: min over samples each: 0 and 0.5 -> mean 0.25.
  CHECK(m.ade_ped == Approx(0.25));
  CHECK(m.fde_ped == Approx(0.25));
  // Joint: sample sums 2.0 and 1.5 -> sample 1 -> (1.0 + 0.5) / 2.
  CHECK(m.ade_joint == Approx(0.75));
  CHECK(m.fde_joint == Approx(0.75));
  // K = 1: sample 0 as the most likely -> (0 + 2) / 2.
  CHECK(m.ade_k1 == Approx(1.0));
  CHECK(m.agents == 2);
  CHECK(m.windows == 1);
}

TEST_CASE("Baselines: sampled constant velocity (Schöller et al. 2020)", "[model]") {
  const Window w = StraightWalk({{0, 0, 0.4f, 0.1f}, {5, 2, -0.3f, 0.25f}});
  const Futures cv = PredictConstantVelocity(w, 8, 12);
  SECTION("sigma 0 gives constant velocity exactly, in every sample") {
    const Futures f = PredictSampledConstantVelocity(w, 8, 12, 7, 0.0, 3);
    REQUIRE(f.k == 7);
    for (int s = 0; s < f.k; ++s)
      for (int a = 0; a < f.agents; ++a)
        for (int t = 0; t < 12; ++t)
          for (int xy = 0; xy < 2; ++xy) CHECK(f.At(s, a, t, xy) == cv.pos_m[(a * 12 + t) * 2 + xy]);
    CHECK(f.most_likely_m == cv.pos_m);
  }
  SECTION("K samples of a straight walker hold a future close to the truth, closer with more samples") {
    // The best of K headings misses by about |v| * 12 * min_s |theta_s| at the end.
    const Metrics m1 = ScoreFutures({&w}, {PredictSampledConstantVelocity(w, 8, 12, 1, 25.0, 5)}, 8);
    const Metrics m20 = ScoreFutures({&w}, {PredictSampledConstantVelocity(w, 8, 12, 20, 25.0, 5)}, 8);
    const Metrics m200 = ScoreFutures({&w}, {PredictSampledConstantVelocity(w, 8, 12, 200, 25.0, 5)}, 8);
    CHECK(m20.fde_ped < m1.fde_ped);
    CHECK(m200.fde_ped <= m20.fde_ped);
    // 200 draws of N(0, 25 deg): the smallest |theta| is about 0.2 deg; 5 m of walk -> under 0.1 m.
    CHECK(m200.fde_ped < 0.1);
    CHECK(m20.ade_k1 == Approx(0).margin(1e-5));  // the single forecast is constant velocity itself
  }
  SECTION("the spread grows with sigma, and the same seed gives the same draws") {
    auto spread = [&](double sigma) {
      const Futures f = PredictSampledConstantVelocity(w, 8, 12, 50, sigma, 9);
      double sum = 0;
      for (int s = 0; s < f.k; ++s)
        sum += std::hypot(f.At(s, 0, 11, 0) - cv.pos_m[22], f.At(s, 0, 11, 1) - cv.pos_m[23]);
      return sum / f.k;
    };
    CHECK(spread(5) < spread(25));
    CHECK(spread(25) < spread(60));
    // Mean |end - cv end| = 2 |v| 12 E|sin(theta / 2)|, about |v| 12 E|theta| = |v| 12 sigma sqrt(2 / pi).
    const double speed = std::hypot(0.4, 0.1), sigma = 5 * M_PI / 180;
    CHECK(spread(5) == Approx(speed * 12 * sigma * std::sqrt(2 / M_PI)).epsilon(0.15));
    const Futures a = PredictSampledConstantVelocity(w, 8, 12, 5, 25, 2), b = PredictSampledConstantVelocity(w, 8, 12, 5, 25, 2);
    CHECK(a.pos_m == b.pos_m);
  }
}
