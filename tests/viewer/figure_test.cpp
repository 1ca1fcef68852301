// One view, three backends (raster, SVG, PDF), on a blank grid or a camera image, at any scale.
#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "base/user_error.h"
#include "renderer/camera/homography.h"
#include "renderer/image_sink.h"
#include "tests/test_util.h"
#include "tests/viewer/synthetic_scene.h"
#include "viewer/progress.h"
#include "viewer/scene_view.h"

using namespace modescope;
using test::Near;

namespace {

const Color kAgentRed = Color::Rgb(220, 30, 30);

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Centroid of the agent-red pixels within `r` of `at`.
Eigen::Vector2f RedCentroid(const Image& img, const Eigen::Vector2f& at, int r) {
  Eigen::Vector2f sum(0, 0);
  int n = 0;
  for (int y = std::max(0, static_cast<int>(at.y()) - r); y <= std::min(img.height - 1, static_cast<int>(at.y()) + r); ++y) {
    for (int x = std::max(0, static_cast<int>(at.x()) - r); x <= std::min(img.width - 1, static_cast<int>(at.x()) + r); ++x) {
      if (Near(img.Pixel(x, y), kAgentRed, 25)) sum += Eigen::Vector2f(x + 0.5f, y + 0.5f), ++n;
    }
  }
  return n ? Eigen::Vector2f(sum / n) : Eigen::Vector2f(-1, -1);
}

ViewOptions AgentView() {
  ViewOptions o;
  o.view = View::kModes;
  o.agent = 1;
  o.width = 640;
  o.height = 480;
  return o;
}

}  // namespace

TEST_CASE("Figures: SVG and PDF hold the same view as the raster, the agent at the same place", "[viewer]") {
  test::TempDir dir;
  const Scene scene = test::SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  SceneViewer viewer(scene, model, AgentView());
  const int frame = 100;  // pedestrian 1 at (4, 5); all four present
  const Image raster = viewer.Render(frame);
  const Eigen::Vector2f agent_px = viewer.camera().ToPixel({4, 5});
  const Eigen::Vector2f raster_centroid = RedCentroid(raster, agent_px, 12);
  CHECK((raster_centroid - agent_px).norm() < 2.0f);

  // SVG: well-formed XML, one circle per pedestrian in the agents layer, the agent's centred on its pixel.
  viewer.Write(frame, dir.Path("v.svg"));
  CHECK(std::system(("xmllint --noout " + dir.Path("v.svg")).c_str()) == 0);
  const std::string svg = Slurp(dir.Path("v.svg"));
  const size_t layer = svg.find("<g class=\"agents\">");
  REQUIRE(layer != std::string::npos);
  const std::string agents = svg.substr(layer, svg.find("</g>", layer) - layer);
  const std::regex circle(R"re(<circle cx="([-0-9.]+)" cy="([-0-9.]+)" r="[-0-9.]+" fill="(#[0-9a-f]{6})")re");
  int circles = 0, red = 0;
  for (auto it = std::sregex_iterator(agents.begin(), agents.end(), circle); it != std::sregex_iterator(); ++it) {
    ++circles;
    if ((*it)[3] == "#dc1e1e") {
      ++red;
      CHECK(std::stof((*it)[1]) == Approx(agent_px.x()).margin(0.01));
      CHECK(std::stof((*it)[2]) == Approx(agent_px.y()).margin(0.01));
    }
  }
  CHECK(circles == 4);
  CHECK(red == 1);
  // Text is text: the title is a <text> element.
  CHECK(svg.find(">synthetic.txt   frame 100") != std::string::npos);

  // PDF: one page of the view's size in points; drawn at 72 dpi, the agent where the raster has it.
  viewer.Write(frame, dir.Path("v.pdf"));
  test::TempDir tmp;
  const std::string info = dir.Path("info.txt");
  REQUIRE(std::system(("pdfinfo " + dir.Path("v.pdf") + " > " + info).c_str()) == 0);
  const std::string pdfinfo = Slurp(info);
  CHECK(pdfinfo.find("Pages:           1\n") != std::string::npos);
  CHECK(pdfinfo.find("Page size:       640 x 480 pts") != std::string::npos);
  REQUIRE(std::system(("pdftoppm -png -r 72 -singlefile " + dir.Path("v.pdf") + " " + dir.Path("page")).c_str()) == 0);
  const Image page = ReadImage(dir.Path("page.png"));
  REQUIRE(page.width == 640);
  REQUIRE(page.height == 480);
  CHECK((RedCentroid(page, agent_px, 12) - raster_centroid).norm() < 1.0f);
  // pdftotext finds the title: text as text.
  REQUIRE(std::system(("pdftotext " + dir.Path("v.pdf") + " " + dir.Path("v.txt")).c_str()) == 0);
  CHECK(Slurp(dir.Path("v.txt")).find("synthetic.txt") != std::string::npos);
}

TEST_CASE("Figures: --scale renders the same view at twice the pixels", "[viewer]") {
  const Scene scene = test::SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  SceneViewer one(scene, model, AgentView());
  ViewOptions o = AgentView();
  o.scale = 2;
  SceneViewer two(scene, model, o);
  const Image a = one.Render(100), b = two.Render(100);
  CHECK(b.width == 1280);
  CHECK(b.height == 960);
  const Eigen::Vector2f at = one.camera().ToPixel({4, 5});
  CHECK((RedCentroid(b, 2 * at, 24) - 2 * RedCentroid(a, at, 12)).norm() < 1.5f);
  o.scale = 20;
  CHECK_THROWS_WITH(SceneViewer(scene, model, o), Catch::Contains("--scale"));
}

TEST_CASE("Figures: on a camera image the photo shows through, faded by --dim, and positions go through the mapping",
          "[viewer]") {
  test::TempDir dir;
  // A 320x160 photo, left half blue, right half green; 10 px per metre, world y up, origin at row 150.
  Image photo(320, 160);
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 320; ++x) {
      std::uint8_t* p = photo.Pixel(x, y);
      p[0] = 0, p[1] = x < 160 ? 0 : 200, p[2] = x < 160 ? 200 : 0, p[3] = 255;
    }
  }
  WriteImage(dir.Path("photo.png"), photo);
  test::WriteText(dir.Path("h.txt"), "10 0 5\n0 -10 150\n0 0 1\n");
  const Scene scene = test::SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  ViewOptions o = AgentView();
  o.width = 640;
  o.height = 320;  // the photo's aspect: scale 2, no border
  o.background = dir.Path("photo.png");
  o.homography = dir.Path("h.txt");
  o.dim = 0;
  SceneViewer viewer(scene, model, o);
  const Image img = viewer.Render(100);
  // Pedestrian 1 at (4, 5): image (45, 100), view (90, 200).
  const Eigen::Vector2f agent = viewer.camera().ToPixel({4, 5});
  CHECK(agent.x() == Approx(90).margin(1e-3));
  CHECK(agent.y() == Approx(200).margin(1e-3));
  CHECK(Near(img.Pixel(90, 200), kAgentRed));
  CHECK(viewer.camera().PxPerM({4, 5}) == Approx(20));
  // Far from every pedestrian and legend: the photo itself.
  CHECK(Near(img.Pixel(40, 300), Color::Rgb(0, 0, 200), 3));
  CHECK(Near(img.Pixel(400, 300), Color::Rgb(0, 200, 0), 3));
  o.dim = 0.5f;
  SceneViewer dimmed(scene, model, o);
  const Image faded = dimmed.Render(100);
  CHECK(Near(faded.Pixel(40, 300), Color::Rgb(128, 128, 228), 4));
  // The default size keeps the photo's aspect.
  o.width = 1280;
  o.height = 720;
  o.size_from_image = true;
  SceneViewer sized(scene, model, o);
  CHECK(sized.options().width == 1440);
  CHECK(sized.Render(100).width == 1440);
}

TEST_CASE("Progress on a log: every item of a short run, else evenly at the quarters", "[viewer]") {
  std::vector<int> lines;
  for (int d = 1; d <= 6; ++d)
    if (ShowsProgress(d, 6)) lines.push_back(d);
  CHECK(lines == std::vector<int>{1, 2, 3, 4, 5, 6});  // a contact sheet of six tiles: not 2, 3, 5, 6
  lines.clear();
  for (int d = 1; d <= 201; ++d)
    if (ShowsProgress(d, 201)) lines.push_back(d);
  CHECK(lines == std::vector<int>{51, 101, 151, 201});  // the main job's video
  lines.clear();
  for (int d = 1; d <= 13; ++d)
    if (ShowsProgress(d, 13)) lines.push_back(d);
  CHECK(lines == std::vector<int>{4, 7, 10, 13});
}
