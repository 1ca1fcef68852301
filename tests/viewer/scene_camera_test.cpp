// The shipped cameras (assets/scenes/): their pixels, fits and extents, and loading a backdrop.
#include <catch2/catch.hpp>
#include <filesystem>

#include "base/user_error.h"
#include "renderer/camera/homography.h"
#include "renderer/camera/homography_fit.h"
#include "renderer/image_sink.h"
#include "tests/test_util.h"
#include "viewer/scene_camera.h"

using namespace modescope;

namespace {

const std::string kScenes = std::string(MODESCOPE_ASSETS_DIR) + "/scenes";
const std::string kData = std::string(MODESCOPE_ASSETS_DIR) + "/data/eth_ucy";

Eigen::Vector2d Pixel(const std::string& camera, const Eigen::Vector2d& world) {
  return ReadHomographyFile(kScenes + "/" + camera + "/world_to_image.txt").Apply(world);
}

}  // namespace

TEST_CASE("Shipped cameras: known points land on their pixels", "[viewer]") {
  // zara01: pedestrian 1 at frame 0 is at (13.4487205051, 3.93788669527) in our file (its first row),
  // and its UCY spline's first control point is x 279, y -123 at frame 0 (source/annotation.vsp, line 3):
  // from the centre of the 720x576 image with y up, column 360 + 279 = 639, row 288 + 123 = 411.
  const Eigen::Vector2d z = Pixel("zara01", {13.4487205051, 3.93788669527});
  CHECK(z.x() == Approx(639).margin(0.05));
  CHECK(z.y() == Approx(411).margin(0.05));
  // eth: OpenTraj's H (source/H.txt) sends image point (row 240, column 320) to world metres; ours must send
  // that world point back to column 320, row 240. H is written out here as the file has it.
  Eigen::Matrix3d h;
  h << 2.8128700e-02, 2.0091900e-03, -4.6693600e+00, 8.0625700e-04, 2.5195500e-02, -5.0608800e+00, 3.4555400e-04,
      9.2512200e-05, 4.6255300e-01;
  const Eigen::Vector3d w = h * Eigen::Vector3d(240, 320, 1);
  const Eigen::Vector2d e = Pixel("eth", w.head<2>() / w.z());
  CHECK(e.x() == Approx(320).margin(1e-6));
  CHECK(e.y() == Approx(240).margin(1e-6));
}

TEST_CASE("Shipped cameras: the UCY fits' residuals are a few pixels at most, and univ's two files share one camera",
          "[viewer]") {
  const std::pair<const char*, const char*> ucy[] = {{"zara01", "zara1/test/crowds_zara01.txt"},
                                                     {"zara02", "zara2/test/crowds_zara02.txt"},
                                                     {"students03", "univ/test/students003.txt"}};
  for (const auto& [camera, file] : ucy) {
    INFO(camera);
    const Image img = ReadImage(kScenes + "/" + camera + "/reference.png");
    const auto pairs = PairsFromAnnotation(LoadScene(kData + "/" + file),
                                           ReadVspFile(kScenes + "/" + camera + "/source/annotation.vsp"), img.width, img.height);
    REQUIRE(pairs.size() > 4000);
    // The shipped mapping, judged on every pair (not refitted): median well under a pixel.
    std::vector<double> r = ResidualsPx(ReadHomographyFile(kScenes + "/" + camera + "/world_to_image.txt").m, pairs);
    std::sort(r.begin(), r.end());
    CHECK(r[r.size() / 2] < 0.5);
    CHECK(r[r.size() * 95 / 100] < 2.0);
  }
  // students001 fitted alone against its own annotation gives students03's mapping over the whole image.
  const auto pairs = PairsFromAnnotation(LoadScene(kData + "/univ/test/students001.txt"),
                                         ReadVspFile(kScenes + "/students03/source/students01_annotation.vsp"), 720, 576);
  const HomographyFit fit = FitWorldToImage(pairs, "affine");
  CHECK(fit.median_px < 0.5);
  const Homography shipped = ReadHomographyFile(kScenes + "/students03/world_to_image.txt");
  const Homography own{fit.world_to_image};
  double worst = 0;
  for (double col = 0; col <= 720; col += 90) {
    for (double row = 0; row <= 576; row += 72) {
      const Eigen::Vector2d world = shipped.Inverse().Apply({col, row});
      worst = std::max(worst, (own.Apply(world) - Eigen::Vector2d(col, row)).norm());
    }
  }
  CHECK(worst < 0.05);
  CHECK(ShippedCameraOf("students001.txt") == "students03");
  CHECK(ShippedCameraOf("students003.txt") == "students03");
}

TEST_CASE("Shipped cameras: the longest track of every test file stays inside its image", "[viewer]") {
  for (const char* file : {"eth/test/biwi_eth.txt", "hotel/test/biwi_hotel.txt", "zara1/test/crowds_zara01.txt",
                           "zara2/test/crowds_zara02.txt", "univ/test/students001.txt", "univ/test/students003.txt"}) {
    INFO(file);
    const Scene scene = LoadScene(kData + "/" + file);
    const Backdrop b = LoadBackdrop("scene", "", scene, kScenes);
    const Track* longest = &scene.tracks.front();
    for (const Track& t : scene.tracks) {
      if (t.pos_m.size() > longest->pos_m.size()) longest = &t;
    }
    REQUIRE(longest->pos_m.size() >= 20);
    // UCY's annotators clicked up to a few pixels past the border where people enter (zara02 and students003
    // reach column 722 of 720): a 5 px margin, far below a wrong mapping's error (tens of pixels or more).
    const double margin = 5;
    for (const auto& p : longest->pos_m) {
      const Eigen::Vector2d q = b.world_to_image.Apply(p);
      CHECK(q.x() >= -margin);
      CHECK(q.y() >= -margin);
      CHECK(q.x() < b.image.width + margin);
      CHECK(q.y() < b.image.height + margin);
    }
  }
}

TEST_CASE("Backdrop: bad homographies, images and scenes are named in one line", "[viewer]") {
  test::TempDir dir;
  const Scene zara = LoadScene(kData + "/zara1/test/crowds_zara01.txt");
  const std::string image = kScenes + "/zara01/reference.png";
  auto fails = [&](const std::string& h_text, const std::string& expected) {
    const std::string h = test::WriteText(dir.Path("h.txt"), h_text);
    CHECK_THROWS_WITH(LoadBackdrop(image, h, zara, kScenes), Catch::Contains(expected));
  };
  fails("1 0 0\n0 1 0\n", "expected 3 rows of 3 numbers");
  fails("1 0 0\n0 1 0\n0 0 1 5\n", "h.txt:3: expected 3 rows of 3 numbers");
  fails("1 0 0\n0 x 0\n0 0 1\n", "h.txt:2: expected a number, got \"x\"");
  fails("1 2 3\n2 4 6\n0 0 1\n", "singular");
  // A horizon through the scene: x > 5 m lies behind this camera.
  fails("1 0 0\n0 1 0\n-0.2 0 1\n", "behind the camera");
  CHECK_THROWS_WITH(LoadBackdrop(dir.Path("none.png"), dir.Path("h.txt"), zara, kScenes), Catch::Contains("none.png: no such image"));
  test::WriteText(dir.Path("bad.png"), "not a png");
  test::WriteText(dir.Path("ok.txt"), "1 0 0\n0 1 0\n0 0 1\n");
  CHECK_THROWS_WITH(LoadBackdrop(dir.Path("bad.png"), dir.Path("ok.txt"), zara, kScenes), Catch::Contains("bad.png: cannot read image"));
  CHECK_THROWS_WITH(LoadBackdrop(image, "", zara, kScenes), Catch::Contains("needs --homography"));
  const Scene other = ParseScene("0 1 1 1\n10 1 2 2\n", "mine.txt");
  CHECK_THROWS_WITH(LoadBackdrop("scene", "", other, kScenes), Catch::Contains("no shipped camera for mine.txt"));
}
