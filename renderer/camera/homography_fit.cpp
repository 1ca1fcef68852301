#include "renderer/camera/homography_fit.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "base/read_file.h"
#include "base/user_error.h"

namespace modescope {

std::vector<PointPair> ReadPointPairs(const std::string& path) {
  std::istringstream in(ReadTextFile(path, "the point list"));
  std::vector<PointPair> pairs;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    for (char& ch : line) {
      if (ch == ',' || ch == '\t' || ch == '\r') ch = ' ';
    }
    std::istringstream fields(line);
    std::vector<double> v;
    std::string f;
    while (fields >> f) {
      char* end = nullptr;
      const double x = std::strtod(f.c_str(), &end);
      CheckUser(end != f.c_str() && *end == '\0' && std::isfinite(x),
                path + ":" + std::to_string(n) + ": expected a number, got \"" +
                    (f.size() > 24 ? f.substr(0, 24) + "..." : f) + "\"");
      v.push_back(x);
    }
    if (v.empty()) continue;
    CheckUser(v.size() == 4, path + ":" + std::to_string(n) + ": expected `world_x world_y column row`, got " +
                                 std::to_string(v.size()) + " numbers");
    pairs.push_back({{v[0], v[1]}, {v[2], v[3]}});
  }
  return pairs;
}

std::vector<double> ResidualsPx(const Eigen::Matrix3d& h, const std::vector<PointPair>& pairs) {
  std::vector<double> r;
  r.reserve(pairs.size());
  for (const PointPair& p : pairs) {
    const Eigen::Vector3d q = h * Eigen::Vector3d(p.world_m.x(), p.world_m.y(), 1.0);
    r.push_back(q.z() > 0 ? (q.head<2>() / q.z() - p.pixel).norm() : INFINITY);
  }
  return r;
}

HomographyFit FitWorldToImage(const std::vector<PointPair>& pairs, const std::string& model) {
  CheckUser(model == "homography" || model == "affine", "--fit: expected homography or affine, got \"" + model + "\"");
  const size_t need = model == "homography" ? 4 : 3;
  CheckUser(pairs.size() >= need, "calibrate-scene: a " + model + " needs at least " + std::to_string(need) +
                                      " point pairs, got " + std::to_string(pairs.size()));
  std::vector<cv::Point2d> world, pixel;
  for (const PointPair& p : pairs) {
    world.emplace_back(p.world_m.x(), p.world_m.y());
    pixel.emplace_back(p.pixel.x(), p.pixel.y());
  }
  HomographyFit fit;
  fit.model = model;
  fit.pairs = static_cast<long>(pairs.size());
  std::vector<uchar> mask;
  cv::Mat h;
  if (model == "homography") {
    // RANSAC, then OpenCV refines on the inliers (Levenberg-Marquardt on the reprojection error).
    h = cv::findHomography(world, pixel, cv::RANSAC, 5.0, mask, 5000, 0.999);
  } else {
    cv::Mat a = cv::estimateAffine2D(world, pixel, mask, cv::RANSAC, 5.0, 5000, 0.999, 10);
    if (!a.empty()) {
      h = cv::Mat::eye(3, 3, CV_64F);
      a.copyTo(h.rowRange(0, 2));
    }
  }
  CheckUser(!h.empty(), "calibrate-scene: no " + model + " fits the point pairs (are they collinear or mismatched?)");
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) fit.world_to_image(r, c) = h.at<double>(r, c);
  }
  fit.world_to_image /= fit.world_to_image(2, 2);
  fit.inliers = std::count(mask.begin(), mask.end(), 1);
  std::vector<double> r = ResidualsPx(fit.world_to_image, pairs);
  std::sort(r.begin(), r.end());
  fit.median_px = r[r.size() / 2];
  fit.p95_px = r[std::min(r.size() - 1, r.size() * 95 / 100)];
  fit.max_px = r.back();
  CheckUser(std::isfinite(fit.median_px), "calibrate-scene: the fitted " + model + " puts most points behind the camera");
  return fit;
}

Eigen::Matrix3d WorldToImageFromRowColumnH(const Eigen::Matrix3d& h) {
  Eigen::Matrix3d swap;
  swap << 0, 1, 0, 1, 0, 0, 0, 0, 1;
  Eigen::Matrix3d g = swap * h.inverse();
  return g / g(2, 2);
}

}  // namespace modescope
