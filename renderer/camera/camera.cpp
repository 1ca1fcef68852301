#include "renderer/camera/camera.h"

#include <algorithm>

namespace modescope {

Camera Camera::TopView(float px_per_m, const Eigen::Vector2f& center_m, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  // x right as x, y up as rows down; the centre at the view's middle.
  c.world_to_px.m << px_per_m, 0, width * 0.5 - center_m.x() * px_per_m,  //
      0, -px_per_m, height * 0.5 + center_m.y() * px_per_m,               //
      0, 0, 1;
  return c;
}

Camera Camera::Fit(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi, int width, int height, float margin_px) {
  const Eigen::Vector2f span = (hi - lo).cwiseMax(Eigen::Vector2f(1e-3f, 1e-3f));
  const float usable_w = std::max(1.0f, width - 2 * margin_px), usable_h = std::max(1.0f, height - 2 * margin_px);
  return TopView(std::min(usable_w / span.x(), usable_h / span.y()), 0.5f * (lo + hi), width, height);
}

Camera Camera::OnImage(const Homography& world_to_image, int image_w, int image_h, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  const float s = std::min(static_cast<float>(width) / image_w, static_cast<float>(height) / image_h);
  c.image_size = {image_w * s, image_h * s};
  c.image_top_left = 0.5f * (Eigen::Vector2f(width, height) - c.image_size);
  Homography fit;
  fit.m << s, 0, c.image_top_left.x(), 0, s, c.image_top_left.y(), 0, 0, 1;
  c.world_to_px = world_to_image.Then(fit);
  return c;
}

Camera Camera::ZoomedOn(const Eigen::Vector2f& world_m, float span_m) const {
  const float z = std::min(width, height) / (std::max(span_m, 1e-3f) * std::max(PxPerM(world_m), 1e-6f));
  const Eigen::Vector2f p = ToPixel(world_m), shift = 0.5f * Eigen::Vector2f(width, height) - z * p;
  Homography zoom;
  zoom.m << z, 0, shift.x(), 0, z, shift.y(), 0, 0, 1;
  Camera c = *this;
  c.world_to_px = world_to_px.Then(zoom);
  c.image_top_left = z * image_top_left + shift;
  c.image_size = z * image_size;
  return c;
}

}  // namespace modescope
