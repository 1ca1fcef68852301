#pragma once
// World (metres, y up) to image (pixels, y down) mapping with equal scale on both axes.
#include <Eigen/Core>

namespace modescope {

struct Camera {
  float px_per_m = 50;
  Eigen::Vector2f center_m{0, 0};  // world point at the image centre
  int width = 1280, height = 720;

  Eigen::Vector2f ToPixel(const Eigen::Vector2f& world_m) const {
    return {width * 0.5f + (world_m.x() - center_m.x()) * px_per_m,
            height * 0.5f - (world_m.y() - center_m.y()) * px_per_m};
  }
  Eigen::Vector2f ToWorld(const Eigen::Vector2f& px) const {
    return {center_m.x() + (px.x() - width * 0.5f) / px_per_m, center_m.y() - (px.y() - height * 0.5f) / px_per_m};
  }

  // Fits the box [lo, hi] (metres) with `margin_px` on every side.
  static Camera Fit(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi, int width, int height, float margin_px = 40);
  // Centres on an agent, showing `span_m` metres across the smaller image side.
  static Camera Follow(const Eigen::Vector2f& agent_m, float span_m, int width, int height);
};

}  // namespace modescope
