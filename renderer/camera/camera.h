#pragma once
// World (metres, y up) to view (pixels, y down). A top view (equal scale on both
// axes) or a camera image: either way one homography, so every layer is drawn
// through the same mapping and a view on the photo differs only in the mapping.
#include <Eigen/Core>

#include "renderer/camera/homography.h"

namespace modescope {

struct Camera {
  Homography world_to_px;
  int width = 1280, height = 720;
  // Where a background image sits in the view (OnImage); zero size: none.
  Eigen::Vector2f image_top_left{0, 0}, image_size{0, 0};

  Eigen::Vector2f ToPixel(const Eigen::Vector2f& world_m) const {
    return world_to_px.Apply(world_m.cast<double>()).cast<float>();
  }
  Eigen::Vector2f ToWorld(const Eigen::Vector2f& px) const {
    return world_to_px.Inverse().Apply(px.cast<double>()).cast<float>();
  }
  // False for a world point on or past the camera's horizon (it has no pixel).
  bool InFront(const Eigen::Vector2f& world_m) const { return world_to_px.InFront(world_m.cast<double>()); }
  // Pixels per metre at a world point (the same everywhere in a top view).
  float PxPerM(const Eigen::Vector2f& world_m) const {
    return static_cast<float>(world_to_px.LocalScale(world_m.cast<double>()));
  }
  bool IsTopView() const { return world_to_px.m(2, 0) == 0 && world_to_px.m(2, 1) == 0 && image_size.x() == 0; }

  // A top view with `px_per_m` and `center_m` at the view's centre.
  static Camera TopView(float px_per_m, const Eigen::Vector2f& center_m, int width, int height);
  // Fits the box [lo, hi] (metres) with `margin_px` on every side.
  static Camera Fit(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi, int width, int height, float margin_px = 40);
  // A camera image of image_w x image_h pixels, fitted (aspect kept, centred) into the view;
  // world_to_image maps metres to that image's pixels.
  // This camera magnified about a world point, put at the view's centre, so that
  // `span_m` metres there cover the view's smaller side (a photo is magnified with it):
  // what `--follow` shows, on the top view and on a camera image alike.
  Camera ZoomedOn(const Eigen::Vector2f& world_m, float span_m) const;
  static Camera OnImage(const Homography& world_to_image, int image_w, int image_h, int width, int height);
};

}  // namespace modescope
