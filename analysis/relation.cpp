#include "analysis/relation.h"

#include <algorithm>
#include <cmath>

#include "base/user_error.h"

namespace modescope {

void RelationOptions::Check() const {
  CheckUser(close_m > 0, "--close-m: expected a positive distance");
  CheckUser(same_deg > 0 && same_deg < opposite_deg && opposite_deg < 180,
            "--same-deg/--opposite-deg: expected 0 < same < opposite < 180");
  CheckUser(standing_mps >= 0, "--standing-mps: expected a non-negative speed");
}

Relation Relate(const Eigen::Vector2d& pi, const Eigen::Vector2d& vi, const Eigen::Vector2d& pj,
                const Eigen::Vector2d& vj, double step_s, const RelationOptions& o) {
  Relation r;
  const Eigen::Vector2d d = pj - pi;
  r.distance_m = d.norm();
  r.rel_speed_mps = (vi - vj).norm() / step_s;
  const double si = vi.norm() / step_s, sj = vj.norm() / step_s;
  const double rad = M_PI / 180.0;
  if (si < o.standing_mps || sj < o.standing_mps) {
    r.direction = Direction::kStanding;
  } else {
    const double angle = std::acos(std::clamp(vi.dot(vj) / (vi.norm() * vj.norm()), -1.0, 1.0));
    r.direction = angle < o.same_deg * rad ? Direction::kSame : angle > o.opposite_deg * rad ? Direction::kOpposite
                                                                                            : Direction::kCrossing;
  }
  if (si >= o.standing_mps && r.distance_m > 0) {
    const double bearing = std::acos(std::clamp(vi.dot(d) / (vi.norm() * r.distance_m), -1.0, 1.0));
    r.position = bearing < o.same_deg * rad ? Position::kFront : bearing > o.opposite_deg * rad ? Position::kBack
                                                                                               : Position::kSide;
  }
  // d|p_j - p_i|/dt = d . (v_j - v_i) / |d|.
  r.approaching = r.distance_m > 0 && d.dot(vj - vi) < 0;
  const bool close = r.distance_m < o.close_m;
  if (r.direction == Direction::kOpposite && r.approaching) r.scenario = close ? Scenario::kA : Scenario::kC;
  else if (r.direction == Direction::kSame && close) r.scenario = Scenario::kB;
  else if (r.direction == Direction::kOpposite && !r.approaching && !close) r.scenario = Scenario::kD;
  return r;
}

}  // namespace modescope
