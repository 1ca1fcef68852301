// The camera-image views and vector outputs end to end: render, video, stats and calibrate-scene.
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/videoio.hpp>

#include "renderer/camera/homography.h"
#include "renderer/image_sink.h"
#include "tests/cli/run_modescope.h"

using namespace modescope;

namespace {
const std::string kAssets = MODESCOPE_ASSETS_DIR;
const std::string kEth = kAssets + "/data/eth_ucy/eth/test/biwi_eth.txt";
const std::string kZara = kAssets + "/data/eth_ucy/zara1/test/crowds_zara01.txt";
}  // namespace

TEST_CASE("CLI: render on the shipped camera as PNG and PDF, in the photo's aspect", "[cli]") {
  test::TempDir dir;
  const std::string base = "render --data " + kEth + " --model " + kAssets + "/models/eth-v1.pt --frame 4330 --view edges "
                           "--background scene ";
  Run r = Modescope(base + "--out " + dir.Path("v.png"), dir);
  REQUIRE(r.code == 0);
  const Image img = ReadImage(dir.Path("v.png"));
  CHECK(img.width == 960);  // eth's 640x480 photo at the default height 720
  CHECK(img.height == 720);
  r = Modescope(base + "--dpi 144 --out " + dir.Path("v2.png"), dir);
  REQUIRE(r.code == 0);
  CHECK(ReadImage(dir.Path("v2.png")).width == 1920);
  r = Modescope(base + "--out " + dir.Path("v.pdf"), dir);
  REQUIRE(r.code == 0);
  r = Shell("pdfinfo " + dir.Path("v.pdf"), dir);
  CHECK(r.out.find("Page size:       960 x 720 pts") != std::string::npos);
}

TEST_CASE("CLI: the fan's legend names the single forecast it draws (--single)", "[cli]") {
  test::TempDir dir;
  const std::string base = "render --data " + kZara + " --model " + kAssets + "/models/zara1-v1.pt --frame 80 --agent 5 "
                           "--view fan ";
  auto legend = [&](const std::string& extra) {
    Run r = Modescope(base + extra + "--out " + dir.Path("fan.svg"), dir);
    REQUIRE(r.code == 0);
    std::ifstream in(dir.Path("fan.svg"));
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string by_default = legend("");
  CHECK(by_default.find(">single forecast, mixture-mean (K = 1)<") != std::string::npos);
  CHECK(by_default.find("most likely") == std::string::npos);
  CHECK(legend("--single mode ").find(">single forecast, mode (K = 1)<") != std::string::npos);
}

TEST_CASE("CLI: bad backgrounds fail in one line and write nothing", "[cli]") {
  test::TempDir dir;
  const std::string mine = test::WriteText(dir.Path("mine.txt"), "0 1 1 1\n10 1 2 2\n20 1 3 3\n");
  const std::string base = "render --model " + kAssets + "/models/zara1-v1.pt --frame 0 --out " + dir.Path("v.png") + " ";
  Run r = Modescope(base + "--data " + mine + " --background scene", dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("no shipped camera for " + mine) != std::string::npos);
  CHECK(Lines(r.err) == 1);
  const std::string h = test::WriteText(dir.Path("h.txt"), "1 0 0\n0 1 0\n");
  r = Modescope(base + "--data " + kZara + " --background " + kAssets + "/scenes/zara01/reference.png --homography " + h, dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("h.txt: expected 3 rows of 3 numbers") != std::string::npos);
  r = Modescope(base + "--data " + kZara + " --background " + dir.Path("none.png") + " --homography " + h, dir);
  CHECK(r.err.find("none.png: no such image") != std::string::npos);
  r = Modescope(base + "--data " + kZara + " --dim 2", dir);
  CHECK(r.err.find("--dim") != std::string::npos);
  CHECK(!std::filesystem::exists(dir.Path("v.png")));
}

TEST_CASE("CLI: a video on the camera image has the photo's frame size", "[cli]") {
  test::TempDir dir;
  Run r = Modescope("video --data " + kZara + " --model " + kAssets + "/models/zara1-v1.pt --from 0 --to 200 "
                    "--background scene --size 450x360 --out " + dir.Path("v.mp4"), dir);
  REQUIRE(r.code == 0);
  cv::VideoCapture cap(dir.Path("v.mp4"));
  REQUIRE(cap.isOpened());
  CHECK(cap.get(cv::CAP_PROP_FRAME_WIDTH) == 450);
  CHECK(cap.get(cv::CAP_PROP_FRAME_HEIGHT) == 360);
}

TEST_CASE("CLI: stats charts as SVG; calibrate-scene from point pairs recovers the mapping", "[cli]") {
  test::TempDir dir;
  Run r = Modescope("stats --data " + kZara + " --model " + kAssets + "/models/zara1-v1.pt --resamples 20 "
                    "--permutations 0 --format svg --out " + dir.Path("stats"), dir);
  REQUIRE(r.code == 0);
  for (const char* chart : {"scenario_modes.svg", "interaction_modes.svg", "timeline.svg"}) {
    CHECK(Shell("xmllint --noout " + dir.Path("stats/") + chart, dir).code == 0);
  }
  // Pairs made with a known homography; the command must give it back.
  Homography truth;
  truth.m << 30, 4, 50, -2, -28, 500, 0.001, 0.004, 1;
  std::string pairs = "# world_x world_y column row\n";
  for (double x = 0; x <= 15; x += 3) {
    for (double y = 0; y <= 12; y += 4) {
      const Eigen::Vector2d p = truth.Apply({x, y});
      pairs += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(p.x()) + " " + std::to_string(p.y()) + "\n";
    }
  }
  test::WriteText(dir.Path("pairs.txt"), pairs);
  r = Modescope("calibrate-scene --image " + kAssets + "/scenes/zara01/reference.png --points " + dir.Path("pairs.txt") +
                " --out " + dir.Path("cam") + " --json", dir);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("\"median_px\"") != std::string::npos);
  const Homography got = ReadHomographyFile(dir.Path("cam/world_to_image.txt"));
  CHECK((got.Apply({7, 5}) - truth.Apply({7, 5})).norm() < 0.01);
  CHECK(std::filesystem::exists(dir.Path("cam/reference.png")));
  r = Modescope("calibrate-scene --image " + kAssets + "/scenes/zara01/reference.png --out " + dir.Path("cam2"), dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("give exactly one of --points") != std::string::npos);
}

TEST_CASE("CLI: inspect writes its page and data whole; bad input is one line and writes nothing", "[cli]") {
  test::TempDir dir;
  const std::string model = kAssets + "/models/zara1-v1.pt";
  // A short scene: the first 600 rows of zara1's test file.
  std::ifstream in(kZara);
  std::string text, line;
  for (int i = 0; i < 600 && std::getline(in, line); ++i) text += line + "\n";
  const std::string scene = test::WriteText(dir.Path("short.txt"), text);
  Run r = Modescope("inspect --data " + scene + " --model " + model + " --k 3 --out " + dir.Path("page"), dir);
  REQUIRE(r.code == 0);
  for (const char* f : {"index.html", "inspect.js", "inspect.css", "data.js"})
    CHECK(std::filesystem::is_regular_file(dir.Path("page/") + f));
  std::ifstream data(dir.Path("page/data.js"));
  std::string js((std::istreambuf_iterator<char>(data)), std::istreambuf_iterator<char>());
  REQUIRE(js.rfind("window.MODESCOPE_INSPECT = {", 0) == 0);
  CHECK(js.find("\"scene\":\"short.txt\"") != std::string::npos);
  CHECK(js.find("\"k\":3") != std::string::npos);
  struct Bad {
    std::string args, names;
  };
  for (const Bad& b : std::vector<Bad>{{"--model " + model + " --out " + dir.Path("x"), "--data"},
                                       {"--data " + kAssets + "/data/eth_ucy/zara1/test --model " + model + " --out " +
                                            dir.Path("x"),
                                        "--data"},
                                       {"--data " + scene + " --model " + model + " --k 0 --out " + dir.Path("x"), "--k"},
                                       {"--data " + scene + " --model " + dir.Path("none.pt") + " --out " + dir.Path("x"),
                                        "none.pt"},
                                       {"--data " + scene + " --model " + model + " --background nowhere.png --out " +
                                            dir.Path("x"),
                                        "--homography"}}) {
    INFO(b.args);
    r = Modescope("inspect " + b.args, dir);
    CHECK(r.code != 0);
    CHECK(r.err.find(b.names) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(dir.Path("x")));
  }
}
