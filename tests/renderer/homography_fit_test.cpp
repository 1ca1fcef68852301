// The camera calibration's fit (renderer/camera/homography_fit.h) against a known homography.
#include <catch2/catch.hpp>

#include "base/user_error.h"
#include "renderer/camera/homography_fit.h"

using namespace modescope;

TEST_CASE("Homography fit: a homography from exact pairs is recovered; too few or collinear pairs are refused", "[renderer]") {
  Eigen::Matrix3d truth;
  truth << 40, 5, 100, -3, -35, 500, 0.002, 0.01, 1;
  std::vector<PointPair> pairs;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 5; ++j) {
      const Eigen::Vector2d w(i * 2.0, j * 2.5);
      const Eigen::Vector3d q = truth * Eigen::Vector3d(w.x(), w.y(), 1);
      pairs.push_back({w, q.head<2>() / q.z()});
    }
  }
  const HomographyFit fit = FitWorldToImage(pairs);
  CHECK(fit.max_px < 1e-3);
  CHECK((fit.world_to_image - truth).norm() < 1e-4 * truth.norm());
  CHECK_THROWS_WITH(FitWorldToImage({pairs.begin(), pairs.begin() + 3}), Catch::Contains("at least 4 point pairs"));
  std::vector<PointPair> line;
  for (int i = 0; i < 10; ++i) line.push_back({{i * 1.0, 0.0}, {i * 10.0, 5.0}});
  CHECK_THROWS_AS(FitWorldToImage(line), UserError);
}
