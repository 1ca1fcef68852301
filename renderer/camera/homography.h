#pragma once
// A plane-to-plane projective map, 3x3 up to scale: here from the ground plane
// (world metres) to an image (pixels, column right, row down). A camera's
// calibration is one; the plain top view is one too (scale and flip).
#include <Eigen/Core>
#include <string>

namespace modescope {

struct Homography {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();

  // The homogeneous image of p; its third entry is <= 0 for points on or past the horizon.
  Eigen::Vector3d Project(const Eigen::Vector2d& p) const { return m * Eigen::Vector3d(p.x(), p.y(), 1.0); }
  bool InFront(const Eigen::Vector2d& p) const { return Project(p).z() > 1e-12; }
  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const {
    const Eigen::Vector3d q = Project(p);
    return q.head<2>() / q.z();
  }
  // d(Apply)/dp at p: how a short step at p looks in the image.
  Eigen::Matrix2d Jacobian(const Eigen::Vector2d& p) const;
  // Image length per unit length at p: the square root of the Jacobian's determinant, so
  // a small disc of radius r keeps its area when drawn as a circle of radius r * LocalScale.
  double LocalScale(const Eigen::Vector2d& p) const;
  Homography Inverse() const;
  Homography Then(const Homography& after) const { return {after.m * m}; }  // first this, then `after`
  // Scaled so m(2,2) = 1 where possible (what is written to files).
  Homography Normalized() const;
};

// Throws UserError (naming `what`) unless m is finite and well conditioned.
void CheckHomography(const Homography& h, const std::string& what);

// A homography file: three lines of three numbers (whitespace or commas), '#' comments.
// Throws UserError naming the file and line for a missing file, a wrong count,
// a non-number, or a singular matrix.
Homography ReadHomographyFile(const std::string& path);
Homography ParseHomography(const std::string& text, const std::string& path);
// Writes atomically (temporary name, then rename), `comment` as '#' lines first.
void WriteHomographyFile(const std::string& path, const Homography& h, const std::string& comment);

}  // namespace modescope
