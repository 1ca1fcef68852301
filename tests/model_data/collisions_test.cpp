// Col-I and Col-II as the TrajNet++ evaluator counts them (model/data/collisions.h), on hand-made paths.
#include <catch2/catch.hpp>

#include "base/user_error.h"
#include "model/data/collisions.h"

using namespace modescope;

namespace {

// A straight path of `steps` points from (x0, y0) by (dx, dy) per step, [step][xy].
std::vector<float> Line(float x0, float y0, float dx, float dy, int steps = 12) {
  std::vector<float> p;
  for (int t = 0; t < steps; ++t) {
    p.push_back(x0 + dx * t);
    p.push_back(y0 + dy * t);
  }
  return p;
}

// A window of two agents whose 8 observed steps stand still at their future's first point and
// whose 12 true future steps are `truth[a]`.
Window TwoAgents(const std::vector<std::vector<float>>& truth) {
  Window w;
  w.num_steps = 20;
  for (size_t a = 0; a < truth.size(); ++a) {
    w.ped_ids.push_back(static_cast<int>(a));
    for (int t = 0; t < 20; ++t) {
      const int f = std::max(0, t - 8);
      w.pos_m.push_back(truth[a][2 * f]);
      w.pos_m.push_back(truth[a][2 * f + 1]);
      w.offset_m.push_back(0);
      w.offset_m.push_back(0);
    }
  }
  return w;
}

// Futures whose sample s of agent a is samples[s][a]; the single forecast is `single[a]`.
Futures Of(const std::vector<std::vector<std::vector<float>>>& samples, const std::vector<std::vector<float>>& single) {
  Futures f;
  f.k = static_cast<int>(samples.size());
  f.agents = static_cast<int>(single.size());
  f.pred_steps = 12;
  for (const auto& s : samples)
    for (const auto& a : s) f.pos_m.insert(f.pos_m.end(), a.begin(), a.end());
  for (const auto& a : single) f.most_likely_m.insert(f.most_likely_m.end(), a.begin(), a.end());
  return f;
}

}  // namespace

TEST_CASE("Collisions: two paths crossing between two steps collide only once the steps are interpolated", "[data]") {
  // At both steps 0.71 m apart; half-way both are at the origin.
  const std::vector<float> a = {-0.5f, 0, 0.5f, 0}, b = {0, -0.5f, 0, 0.5f};
  CHECK(PathsCollide(a.data(), b.data(), 2));
  CollisionOptions no_midpoints;
  no_midpoints.inter_parts = 1;
  CHECK_FALSE(PathsCollide(a.data(), b.data(), 2, no_midpoints));
}

TEST_CASE("Collisions: centres at most two radii (0.2 m) apart collide, 0.21 m apart do not", "[data]") {
  // Walking towards each other on parallel lines: closest at the middle of step 5 to 6.
  for (const auto& [gap, collide] : std::vector<std::pair<float, bool>>{{0.21f, false}, {0.19f, true}, {0.11f, true}}) {
    INFO("gap " << gap);
    const auto a = Line(-2.75f, 0, 0.5f, 0), b = Line(2.75f, gap, -0.5f, 0);
    CHECK(PathsCollide(a.data(), b.data(), 12) == collide);
  }
  // A smaller person: 0.11 m apart is clear with a radius of 0.05 m.
  CollisionOptions small;
  small.person_radius_m = 0.05;
  const auto a = Line(-2.75f, 0, 0.5f, 0), b = Line(2.75f, 0.11f, -0.5f, 0);
  CHECK_FALSE(PathsCollide(a.data(), b.data(), 12, small));
  small.person_radius_m = -1;
  CHECK_THROWS_WITH(small.Check(), Catch::Contains("--collision-radius"));
  CollisionOptions no_parts;
  no_parts.inter_parts = 0;
  CHECK_THROWS_WITH(no_parts.Check(), Catch::Contains("inter_parts"));
}

TEST_CASE("Collisions: a forecast that meets only the other's true path counts in Col-II, not Col-I", "[data]") {
  // Truth: agent 0 along y = 0, agent 1 along y = 2, apart. Forecast: agent 0 walks agent 1's true
  // path; agent 1's forecast is far off at y = 5.
  const auto t0 = Line(0, 0, 0.4f, 0), t1 = Line(0, 2, 0.4f, 0);
  const Window w = TwoAgents({t0, t1});
  const auto f0 = Line(0, 2, 0.4f, 0), f1 = Line(0, 5, 0.4f, 0);
  const Futures f = Of({{f0, f1}, {t0, t1}}, {f0, f1});  // sample 1: the truth itself
  const CollisionCounts c = CountCollisions(w, f, 8);
  CHECK(c.agents == 2);
  CHECK(c.col1 == 0);
  CHECK(c.col2 == 1);         // agent 0 only
  CHECK(c.col1_k == 0);
  CHECK(c.col2_k == Approx(0.5));  // agent 0 in sample 0 of 2
  CHECK(c.truth == 0);
  const CollisionRates r = ScoreCollisions({&w}, {f}, 8);
  CHECK(r.col2 == Approx(0.5));
  CHECK(r.col2_k == Approx(0.25));
}

TEST_CASE("Collisions: two forecasts on one spot collide in Col-I for both agents; truths that meet, the floor", "[data]") {
  const auto t0 = Line(0, 0, 0.4f, 0), t1 = Line(0, 0.1f, 0.4f, 0);  // the truths walk side by side, 0.1 m apart
  const Window w = TwoAgents({t0, t1});
  const auto f0 = Line(0, -3, 0.4f, 0), f1 = Line(0, -3.05f, 0.4f, 0);  // forecasts 5 cm apart, far from both truths
  const CollisionCounts c = CountCollisions(w, Of({{f0, f1}}, {f0, f1}), 8);
  CHECK(c.col1 == 2);
  CHECK(c.col2 == 0);
  CHECK(c.col1_k == 2);
  CHECK(c.truth == 2);
}
