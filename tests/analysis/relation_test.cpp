#include <catch2/catch.hpp>

#include "analysis/relation.h"

using namespace modescope;

namespace {

// Edge from i at the origin to j, both with offsets in metres per 0.4 s step.
Relation R(Eigen::Vector2d pj, Eigen::Vector2d vi, Eigen::Vector2d vj) {
  return Relate({0, 0}, vi, pj, vj, 0.4);
}

}  // namespace

TEST_CASE("Relations: hand-built edges land in the right scenario and classes", "[analysis]") {
  // Head-on, close: i walks +x, j 1.5 m ahead walks -x.
  Relation a = R({1.5, 0}, {0.5, 0}, {-0.5, 0});
  CHECK(a.scenario == Scenario::kA);
  CHECK(a.direction == Direction::kOpposite);
  CHECK(a.position == Position::kFront);
  CHECK(a.approaching);
  CHECK(a.distance_m == Approx(1.5));
  CHECK(a.rel_speed_mps == Approx(2.5));  // |0.5 - (-0.5)| m per 0.4 s
  // Side by side, same direction, 0.8 m apart.
  Relation b = R({0, 0.8}, {0.5, 0}, {0.5, 0});
  CHECK(b.scenario == Scenario::kB);
  CHECK(b.direction == Direction::kSame);
  CHECK(b.position == Position::kSide);
  CHECK(b.rel_speed_mps == Approx(0.0));
  // Far head-on.
  Relation c = R({8, 0.5}, {0.5, 0}, {-0.5, 0});
  CHECK(c.scenario == Scenario::kC);
  // Back to back, far: j 6 m behind walking away.
  Relation d = R({-6, 0}, {0.5, 0}, {-0.5, 0});
  CHECK(d.scenario == Scenario::kD);
  CHECK(d.position == Position::kBack);
  CHECK(!d.approaching);
  // Crossing at right angles; a standing neighbour.
  CHECK(R({2, 2}, {0.5, 0}, {0, -0.5}).direction == Direction::kCrossing);
  Relation s = R({1, 0}, {0.5, 0}, {0.01, 0});
  CHECK(s.direction == Direction::kStanding);
  CHECK(s.scenario == Scenario::kNone);
  // A standing agent has no heading: position unknown.
  CHECK(R({1, 0}, {0, 0}, {0.5, 0}).position == Position::kUnknown);
}
