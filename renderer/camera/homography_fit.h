#pragma once
// A camera's world-to-image homography from correspondences: world points
// (our metres) paired with pixels, fitted with OpenCV and judged by its residuals
// in pixels. The pairs come from a user's point list (here) or from a scene's
// tracks against a pixel annotation (viewer/scene_camera.h).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace modescope {

struct PointPair {
  Eigen::Vector2d world_m;  // our coordinates
  Eigen::Vector2d pixel;    // column, row; (0, 0) the top-left pixel's corner
};

// "world_x world_y column row" per line ('#' comments, blank lines); UserError names the line.
std::vector<PointPair> ReadPointPairs(const std::string& path);

struct HomographyFit {
  Eigen::Matrix3d world_to_image = Eigen::Matrix3d::Identity();
  std::string model;            // homography or affine
  long pairs = 0, inliers = 0;  // inliers of the RANSAC stage (5 px)
  // Reprojection error over all pairs, pixels.
  double median_px = 0, p95_px = 0, max_px = 0;
};

// `model`: homography (8 degrees of freedom, any camera) or affine (6, a camera
// looking straight down). RANSAC at 5 px, then least squares on the inliers.
// UserError for fewer than 4 (homography) or 3 (affine) pairs or a degenerate set.
HomographyFit FitWorldToImage(const std::vector<PointPair>& pairs, const std::string& model = "homography");

// Reprojection errors of `world_to_image` on the pairs, pixels.
std::vector<double> ResidualsPx(const Eigen::Matrix3d& world_to_image, const std::vector<PointPair>& pairs);

// OpenTraj's ETH/hotel H maps an image point written (row, column, 1) to world
// metres; ours maps world to (column, row). Inverts H and swaps the two rows.
Eigen::Matrix3d WorldToImageFromRowColumnH(const Eigen::Matrix3d& image_to_world_row_col);

}  // namespace modescope
