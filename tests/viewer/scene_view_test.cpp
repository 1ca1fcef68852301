#include <catch2/catch.hpp>

#include "analysis/frame_modes.h"
#include "base/user_error.h"
#include "tests/viewer/synthetic_scene.h"
#include "viewer/scene_view.h"

using namespace modescope;

using test::Near;
using test::SyntheticScene;

TEST_CASE("Mode overlay: agent red, neighbours in their edge's mode colour, others grey, background elsewhere", "[viewer]") {
  const Scene scene = SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  ViewOptions o;
  o.view = View::kModes;
  o.agent = 1;
  o.width = 640;
  o.height = 480;
  SceneViewer viewer(scene, model, o);
  const int frame = 100;  // step 10: 1 at (4, 5), 2 at (10, 5.5): 6 m apart; 3 at (4, 6.2)
  const Image img = viewer.Render(frame);
  const FrameModes fm = ModesAtStep(model, scene, 10);
  auto pixel = [&](int ped) {
    const Eigen::Vector2f p = viewer.camera().ToPixel(fm.pos_m[fm.IndexOf(ped)].cast<float>());
    return img.Pixel(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  };
  CHECK(Near(pixel(1), Color::Rgb(220, 30, 30)));
  int neighbours = 0;
  for (const EdgeMode& e : fm.edges) {
    if (fm.ped_ids[e.agent] != 1) continue;
    ++neighbours;
    INFO("neighbour " << fm.ped_ids[e.neighbor] << " mode " << e.mode);
    CHECK(Near(pixel(fm.ped_ids[e.neighbor]), ModeColor(e.mode)));
  }
  CHECK(neighbours == 1);  // only pedestrian 3 is within 4 m of 1
  CHECK(Near(pixel(2), Color::Rgb(150, 150, 150)));
  CHECK(Near(pixel(4), Color::Rgb(150, 150, 150)));
  // An empty spot between grid lines shows the background.
  const Eigen::Vector2f empty = viewer.camera().ToPixel({7.5f, 10.5f});
  CHECK(Near(img.Pixel(static_cast<int>(empty.x()), static_cast<int>(empty.y())), Color::Rgb(250, 250, 248), 3));
  // Title text: dark pixels inside the title bar.
  int dark = 0;
  for (int y = 0; y < 480 / 20; ++y)
    for (int x = 0; x < 320; ++x) dark += img.Pixel(x, y)[0] < 100;
  CHECK(dark > 30);
}

TEST_CASE("Voronoi cells: boundaries drawn on the bisectors under the overlay, only when asked", "[viewer]") {
  const Scene scene = SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  ViewOptions o;
  o.view = View::kModes;
  o.width = 640;
  o.height = 480;
  o.neighborhood = "voronoi";
  SceneViewer plain(scene, model, o);
  o.cells = true;
  SceneViewer cells(scene, model, o);
  const Image a = plain.Render(100), b = cells.Render(100);
  // Step 10: 3 at (4, 6.2), 4 at (4, 14). (4.5, 10.1) is on their bisector and nearer to
  // them than to 1 (4, 5) or 2 (10, 5.5): a cell boundary, off the grid lines and edges.
  const Eigen::Vector2f on = cells.camera().ToPixel({4.5f, 10.1f});
  auto darkest = [&](const Image& img, Eigen::Vector2f p) {
    int v = 255;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) v = std::min<int>(v, img.Pixel(int(p.x()) + dx, int(p.y()) + dy)[1]);
    return v;
  };
  CHECK(darkest(a, on) >= 245);
  CHECK(darkest(b, on) < darkest(a, on) - 20);
  // Inside 2's cell, away from boundaries, edges and trails: only the faint fill.
  const Eigen::Vector2f inside = cells.camera().ToPixel({12.5f, 7.5f});
  const int ga = a.Pixel(int(inside.x()), int(inside.y()))[1], gb = b.Pixel(int(inside.x()), int(inside.y()))[1];
  CHECK(ga - gb >= 3);
  CHECK(ga - gb <= 20);
  // The voronoi rule joins 1 and 2 (Delaunay neighbours 6 m apart) in the drawn edges.
  const Neighborhood voronoi = Neighborhood::Parse("voronoi");
  const FrameModes fm = ModesAtStep(model, scene, 10, &voronoi);
  bool joined = false;
  for (const EdgeMode& e : fm.edges) joined |= fm.ped_ids[e.agent] == 1 && fm.ped_ids[e.neighbor] == 2;
  CHECK(joined);
}

TEST_CASE("Follow: the camera keeps the agent at the image centre, frame after frame", "[viewer]") {
  const Scene scene = SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  ViewOptions o;
  o.view = View::kModes;
  o.agent = 2;
  o.width = 320;
  o.height = 240;
  o.follow_m = 6;
  SceneViewer viewer(scene, model, o);
  for (int frame : {50, 150}) {
    const Image img = viewer.Render(frame);
    CHECK(Near(img.Pixel(160, 120), Color::Rgb(220, 30, 30)));
    // 6 m across 240 px: 40 px per metre.
    const Eigen::Vector2f agent_m(14 - 0.4f * frame / 10, 0);
    CHECK(viewer.camera().PxPerM(agent_m) == Approx(40.0f));
    CHECK(viewer.camera().ToWorld({160, 120}).x() == Approx(agent_m.x()));
  }
  o.agent = -1;
  CHECK_THROWS_WITH(SceneViewer(scene, model, o), Catch::Contains("--follow: needs --agent"));
}

TEST_CASE("Fan: the same seed renders the same image, another seed another", "[viewer]") {
  const Scene scene = SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  ViewOptions o;
  o.view = View::kFan;
  o.width = 320;
  o.height = 240;
  o.k = 5;
  SceneViewer a(scene, model, o);
  const Image first = a.Render(70);
  CHECK(a.Render(70).rgba == first.rgba);
  o.seed = 2;
  SceneViewer b(scene, model, o);
  CHECK(b.Render(70).rgba != first.rgba);
}

TEST_CASE("Views: no window, unknown agent, bad size and bad view give clear errors", "[viewer]") {
  const Scene scene = SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  ViewOptions o;
  o.view = View::kFan;
  SceneViewer v(scene, model, o);
  CHECK_THROWS_AS(v.Render(250), UserError);  // step 25: fewer than 12 future steps left
  o.view = View::kModes;
  o.agent = 99;
  SceneViewer w(scene, model, o);
  CHECK_THROWS_WITH(w.Render(100), Catch::Contains("--agent: pedestrian 99 is not present"));
  ViewOptions bad;
  CHECK_THROWS_WITH(bad.ParseSize("12x"), "--size: expected WIDTHxHEIGHT, got \"12x\"");
  CHECK_THROWS_WITH(ParseName<View>(kViewNames, "pie", "--view"), "--view: expected modes, edges, fan or both, got \"pie\"");
}
