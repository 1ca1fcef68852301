// The TrajNet++ interaction types on a scene built so that each edge has one known type.
#include <catch2/catch.hpp>
#include <cstdio>
#include <functional>
#include <string>

#include "analysis/interaction_types.h"

using namespace modescope;

namespace {

// 20 steps (frames 0, 10, ..., 190) of pedestrians whose position at step t is given.
Scene MakeScene(const std::vector<std::function<Eigen::Vector2d(int)>>& peds, int steps = 20) {
  std::string text;
  char buf[96];
  for (int t = 0; t < steps; ++t) {
    for (size_t p = 0; p < peds.size(); ++p) {
      const Eigen::Vector2d q = peds[p](t);
      std::snprintf(buf, sizeof buf, "%d\t%zu\t%.6f\t%.6f\n", t * 10, p + 1, q.x(), q.y());
      text += buf;
    }
  }
  return ParseScene(text, "synthetic.txt");
}

int TypeOf(InteractionType t) { return static_cast<int>(t); }

}  // namespace

TEST_CASE("interaction types: one edge of each TrajNet++ type", "[analysis]") {
  // Pedestrian 1 speeds up along +x (x = 0.2 t + 0.01 t^2): its heading is exactly +x, and
  // a Kalman filter fed the first 8 steps misses its end by about 1.5 m, so it is neither
  // static nor linear and its edges take the neighbour's type.
  auto primary = [](int t) { return Eigen::Vector2d(0.2 * t + 0.01 * t * t, 0); };
  const Scene scene = MakeScene({
      primary,
      [&](int t) -> Eigen::Vector2d { return primary(t) + Eigen::Vector2d(2, 0); },      // 2: 2 m ahead, same course: leader
      [](int t) { return Eigen::Vector2d(12 - 0.3 * t, 0); },          // 3: head-on, within 5 m from step 12
      [&](int t) -> Eigen::Vector2d { return primary(t) + Eigen::Vector2d(0, 0.6); },    // 4: beside at a steady 0.6 m: group
      [&](int t) -> Eigen::Vector2d { return primary(t) + Eigen::Vector2d(0, 4.0); },    // 5: beside but 4 m away: other
      [](int) { return Eigen::Vector2d(20, 20); },                     // 6: stands
      [](int t) { return Eigen::Vector2d(0.5 * t, 30); },              // 7: walks straight
  });
  InteractionClassifier c(scene);
  CHECK(c.TypeAt(7, 1, 2) == TypeOf(InteractionType::kLeaderFollower));
  CHECK(c.TypeAt(7, 1, 3) == TypeOf(InteractionType::kCollisionAvoidance));
  CHECK(c.TypeAt(7, 1, 4) == TypeOf(InteractionType::kGroup));
  CHECK(c.TypeAt(7, 1, 5) == TypeOf(InteractionType::kOther));
  // The leader's follower is behind it: no interaction of the three kinds.
  CHECK(c.TypeAt(7, 2, 1) == TypeOf(InteractionType::kOther));
  // Primaries that stand or walk straight are typed by themselves, whoever the neighbour.
  CHECK(c.TypeAt(7, 6, 1) == TypeOf(InteractionType::kStatic));
  CHECK(c.TypeAt(7, 7, 1) == TypeOf(InteractionType::kLinear));
  // No full 8 + 12 window before step 7 or after it in a 20-step scene.
  CHECK(c.TypeAt(6, 1, 2) == -1);
  CHECK(c.TypeAt(8, 1, 2) == -1);
  CHECK(c.TypeAt(7, 99, 1) == -1);  // nobody of that id
  CHECK(std::string(Name(InteractionType::kCollisionAvoidance)) == "collision-avoidance");
}

TEST_CASE("interaction types: the thresholds decide", "[analysis]") {
  auto primary = [](int t) { return Eigen::Vector2d(0.2 * t + 0.01 * t * t, 0); };
  const Scene scene = MakeScene({primary, [&](int t) -> Eigen::Vector2d { return primary(t) + Eigen::Vector2d(6, 0); },
                                 [&](int t) -> Eigen::Vector2d { return primary(t) + Eigen::Vector2d(0, 0.6 + 0.05 * (t % 2 ? 5 : -5)); }});
  InteractionClassifier c(scene);
  // A leader 6 m ahead is beyond the 5 m of an interaction.
  CHECK(c.TypeAt(7, 1, 2) == TypeOf(InteractionType::kOther));
  // A neighbour beside whose distance swings by +-0.25 m (std 0.25 > 0.2) is no group.
  CHECK(c.TypeAt(7, 1, 3) == TypeOf(InteractionType::kOther));
  InteractionOptions wide;
  wide.near_m = 7;
  wide.group_std_m = 0.3;
  wide.group_mean_m = 1.0;
  InteractionClassifier w(scene, wide);
  CHECK(w.TypeAt(7, 1, 2) == TypeOf(InteractionType::kLeaderFollower));
  CHECK(w.TypeAt(7, 1, 3) == TypeOf(InteractionType::kGroup));
}
