#include "model/edge_descriptor.h"

#include <cmath>

namespace modescope {

namespace {

// The unsigned angle between two vectors, in [0, pi]; pi / 2 when either is (near) zero.
double AngleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double min_a, double min_b) {
  if (a.norm() < min_a || b.norm() < min_b) return M_PI / 2;
  return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
}

}  // namespace

EdgeDescriptor DescribeEdge(ReferenceFrame frame, const Eigen::Vector2d& pos_i, const Eigen::Vector2d& offset_i,
                            const Eigen::Vector2d& pos_j, const Eigen::Vector2d& offset_j) {
  if (frame == ReferenceFrame::kWorld) {
    const Eigen::Vector2d dp = pos_i - pos_j, dv = offset_i - offset_j;
    return {dp.x(), dp.y(), dv.x(), dv.y()};
  }
  const Eigen::Vector2d to_j = pos_j - pos_i;
  const double distance = to_j.norm();
  const double closing = distance > 0 ? -to_j.dot(offset_j - offset_i) / distance : 0.0;
  return {distance, AngleBetween(offset_i, to_j, kStandingStepM, 1e-9),
          AngleBetween(offset_i, offset_j, kStandingStepM, kStandingStepM), closing};
}

}  // namespace modescope
