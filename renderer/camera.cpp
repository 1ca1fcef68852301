#include "renderer/camera.h"

#include <algorithm>

namespace modescope {

Camera Camera::Fit(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi, int width, int height, float margin_px) {
  Camera c;
  c.width = width;
  c.height = height;
  const Eigen::Vector2f span = (hi - lo).cwiseMax(Eigen::Vector2f(1e-3f, 1e-3f));
  const float usable_w = std::max(1.0f, width - 2 * margin_px), usable_h = std::max(1.0f, height - 2 * margin_px);
  c.px_per_m = std::min(usable_w / span.x(), usable_h / span.y());
  c.center_m = 0.5f * (lo + hi);
  return c;
}

Camera Camera::Follow(const Eigen::Vector2f& agent_m, float span_m, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  c.px_per_m = std::min(width, height) / std::max(span_m, 1e-3f);
  c.center_m = agent_m;
  return c;
}

}  // namespace modescope
