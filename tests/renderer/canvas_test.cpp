#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/videoio.hpp>

#include "renderer/camera/camera.h"
#include "renderer/raster_canvas.h"
#include "renderer/image_sink.h"
#include "renderer/video_sink.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

std::array<int, 4> At(const Image& img, int x, int y) {
  const auto* p = img.Pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

const Color kWhite{1, 1, 1, 1};
const Color kRed{1, 0, 0, 1};

}  // namespace

TEST_CASE("Canvas: a disc lands where drawn, background elsewhere, MSAA edge is intermediate", "[renderer]") {
  RasterCanvas canvas(200, 100);
  canvas.Clear(kWhite);
  canvas.FillDisc({50.0f, 40.0f}, 10.0f, kRed);
  canvas.FillRect({120.0f, 60.0f}, {180.0f, 90.0f}, Color{0, 0, 1, 1});
  const Image img = canvas.Finish();
  REQUIRE(img.width == 200);
  REQUIRE(img.height == 100);
  CHECK(At(img, 50, 40) == std::array<int, 4>{255, 0, 0, 255});
  CHECK(At(img, 5, 5) == std::array<int, 4>{255, 255, 255, 255});
  CHECK(At(img, 150, 75) == std::array<int, 4>{0, 0, 255, 255});  // row 75 from the top: rows are not flipped
  CHECK(At(img, 150, 25) == std::array<int, 4>{255, 255, 255, 255});
  // Somewhere on the disc's rim a pixel is partly covered: green strictly between 0 and 255.
  bool intermediate = false;
  for (int x = 38; x <= 62; ++x) {
    for (int y = 28; y <= 52; ++y) {
      const int g = At(img, x, y)[1];
      intermediate |= g > 20 && g < 235;
    }
  }
  CHECK(intermediate);
}

TEST_CASE("Canvas: translucent fill blends; polylines and dashes cover their path", "[renderer]") {
  RasterCanvas canvas(100, 100);
  canvas.Clear(kWhite);
  canvas.FillRect({0.0f, 0.0f}, {50.0f, 50.0f}, Color{0, 0, 0, 0.5f});
  canvas.DrawPolyline({{10.0f, 80.0f}, {90.0f, 80.0f}}, 6.0f, kRed);
  canvas.DrawDashedPolyline({{10.0f, 95.0f}, {90.0f, 95.0f}}, 3.0f, 10.0f, 10.0f, kRed);
  const Image img = canvas.Finish();
  CHECK(std::abs(At(img, 25, 25)[0] - 128) <= 2);
  CHECK(At(img, 50, 80) == std::array<int, 4>{255, 0, 0, 255});
  CHECK(At(img, 50, 70)[1] == 255);
  CHECK(At(img, 15, 95)[1] < 30);   // inside the first dash (10..20)
  CHECK(At(img, 25, 95)[1] > 225);  // inside the first gap (20..30)
}

TEST_CASE("Canvas: dashes whose float ends round onto a dash's end still end (no endless loop)", "[renderer]") {
  // 3.15 + 2.25: at 8.55 px the float remainder is just short of the dash's end and, in float, the
  // step to it added nothing; the loop never ended and took all memory (a 640x360 view's legend).
  RasterCanvas canvas(100, 20);
  canvas.Clear(kWhite);
  const float unit = 360 / 40.0f;
  canvas.DrawDashedPolyline({{2.0f, 10.5f}, {98.0f, 10.5f}}, 1.0f, unit * 0.35f, unit * 0.25f, kRed);
  const Image img = canvas.Finish();
  CHECK(At(img, 3, 10)[1] < 160);   // the first dash (2 .. 5.15), a pixel wide
  CHECK(At(img, 6, 10)[1] > 200);   // the first gap (5.15 .. 7.4)
  CHECK(At(img, 9, 10)[1] < 160);   // the second dash (7.4 .. 10.55), over the old loop's stall at 8.55 + 2
  CHECK(At(img, 96, 10)[1] < 160);  // dashes all the way
}

TEST_CASE("Canvas: text puts dark pixels inside its box and none outside", "[renderer]") {
  RasterCanvas canvas(300, 80);
  canvas.Clear(kWhite);
  const float w = canvas.TextWidth("Mode 1", 24);
  CHECK(w > 40);
  CHECK(w < 120);
  canvas.DrawText("Mode 1", {20.0f, 50.0f}, 24, Color{0, 0, 0, 1});
  const Image img = canvas.Finish();
  int inside = 0, outside = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const bool dark = At(img, x, y)[0] < 128;
      const bool in_box = x >= 18 && x <= 22 + w && y >= 50 - 24 && y <= 50 + 8;
      (in_box ? inside : outside) += dark;
    }
  }
  CHECK(inside > 50);
  CHECK(outside == 0);
}

TEST_CASE("Canvas: bad sizes give a clear error", "[renderer]") {
  CHECK_THROWS_WITH(RasterCanvas(0, 100), Catch::Contains("--size: 0x100"));
  CHECK_THROWS_WITH(RasterCanvas(5000, 100), Catch::Contains("outside 1x1 .. 3840x2160"));
}

TEST_CASE("Camera: fit keeps the box inside the margins with equal scale", "[renderer]") {
  const Camera c = Camera::Fit({0, 0}, {16, 9}, 1280, 720, 40);
  const Eigen::Vector2f lo = c.ToPixel({0, 0}), hi = c.ToPixel({16, 9});
  CHECK(lo.x() >= 39.9f);
  CHECK(hi.x() <= 1240.1f);
  CHECK(lo.y() <= 680.1f);  // world y up is image y down
  CHECK(hi.y() >= 39.9f);
  CHECK((c.ToWorld(c.ToPixel({3, 4})) - Eigen::Vector2f(3, 4)).norm() < 1e-4f);
}

TEST_CASE("Sinks: PNG, MP4 and AVI read back with the right size and frame count", "[renderer]") {
  test::TempDir dir;
  RasterCanvas canvas(160, 96);
  canvas.Clear(kWhite);
  canvas.FillDisc({80.0f, 48.0f}, 20.0f, kRed);
  const Image img = canvas.Finish();
  WriteImage(dir.Path("a.png"), img);
  const Image back = ReadImage(dir.Path("a.png"));
  CHECK(back.width == 160);
  CHECK(back.rgba == img.rgba);
  CHECK_THROWS(WriteImage(dir.Path("no/such/a.png"), img));
  CHECK(!std::filesystem::exists(dir.Path("no/such/a.png")));
  for (const char* name : {"v.mp4", "v.avi"}) {
    {
      VideoSink sink(dir.Path(name), 10, 160, 96);
      for (int i = 0; i < 7; ++i) sink.Write(img);
      sink.Close();
    }
    cv::VideoCapture cap(dir.Path(name));
    REQUIRE(cap.isOpened());
    CHECK(cap.get(cv::CAP_PROP_FRAME_WIDTH) == 160);
    CHECK(cap.get(cv::CAP_PROP_FRAME_HEIGHT) == 96);
    int frames = 0;
    cv::Mat f;
    while (cap.read(f)) ++frames;
    CHECK(frames == 7);
  }
  CHECK_THROWS_WITH(VideoSink(dir.Path("v.gif"), 10, 160, 96), Catch::Contains("expected a .mp4 or .avi"));
  // Without Close() nothing is left behind.
  { VideoSink sink(dir.Path("abandoned.mp4"), 10, 160, 96); sink.Write(img); }
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.Path())) files += e.path().filename().string().find("abandoned") != std::string::npos;
  CHECK(files == 0);
}

#include "renderer/chart.h"

TEST_CASE("Charts: grouped and stacked bars have their colour and height where the layout says", "[renderer]") {
  RasterCanvas canvas(800, 480);
  BarChart ch;
  ch.title = "Mode share per scenario";
  ch.y_label = "%";
  ch.groups = {"A", "B"};
  ch.series = {"mode 1", "mode 2"};
  ch.values = {{60, 40}, {20, 80}};
  ch.colors = {Color{0, 0.6f, 0, 1}, Color{0.8f, 0, 0.8f, 1}};
  for (bool stacked : {false, true}) {
    ch.stacked = stacked;
    canvas.Clear(kWhite);
    const BarChartLayout L = DrawBarChart(canvas, ch);
    const Image img = canvas.Finish();
    CHECK(L.y_max == Approx(stacked ? 100 : 80));
    for (size_t g = 0; g < 2; ++g) {
      double base = 0;
      for (size_t s = 0; s < 2; ++s) {
        const double v = ch.values[g][s];
        const int x = static_cast<int>(L.bar_center_x[g][s]);
        const int inside = static_cast<int>(L.YOf((stacked ? base : 0) + v * 0.5));
        const int above = static_cast<int>(L.YOf((stacked ? base : 0) + v) - 4);
        INFO("stacked " << stacked << " group " << g << " series " << s);
        CHECK(std::abs(At(img, x, inside)[0] - ch.colors[s].r * 255) < 3);
        CHECK(std::abs(At(img, x, inside)[1] - ch.colors[s].g * 255) < 3);
        if (!stacked || s == 1) CHECK(At(img, x, above)[0] > 200);  // background or grid above the bar
        base += v;
      }
    }
  }
}

TEST_CASE("Charts: an interval is a dark whisker from its low to its high value over the bar", "[renderer]") {
  RasterCanvas canvas(800, 480);
  BarChart ch;
  ch.groups = {"A", "B"};
  ch.series = {"mode 1", "mode 2"};
  ch.values = {{60, 40}, {20, 50}};
  ch.colors = {Color{0, 0.6f, 0, 1}, Color{0.8f, 0, 0.8f, 1}};
  ch.intervals = {{{50, 70}, {35, 45}}, {{10, 30}, {40, 90}}};
  canvas.Clear(kWhite);
  const BarChartLayout L = DrawBarChart(canvas, ch);
  const Image img = canvas.Finish();
  CHECK(L.y_max >= 90);  // the highest whisker fits
  // Group B, mode 2: above the bar's top (50) and below the whisker's end (90) the whisker is dark;
  // beyond 90 it is background again. Beside the whisker inside that range is background.
  const int x = static_cast<int>(L.bar_center_x[1][1] - 0.04f * (L.bar_center_x[1][1] - L.bar_center_x[1][0]));
  CHECK(At(img, x, static_cast<int>(L.YOf(70)))[0] < 80);
  CHECK(At(img, x, static_cast<int>(L.YOf(95)))[0] > 200);
  CHECK(At(img, x + 12, static_cast<int>(L.YOf(70)))[0] > 200);
  // Inside the bar below its low end (40) the bar's colour shows, not the whisker.
  CHECK(std::abs(At(img, x + 6, static_cast<int>(L.YOf(20)))[0] - 0.8f * 255) < 3);
}
