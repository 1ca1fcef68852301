// The gallery's choice of edges: most confident first, spread in time within a scene.
#include <catch2/catch.hpp>

#include "analysis/mode_gallery.h"

using namespace modescope;

TEST_CASE("gallery: most confident first, one scene's picks spread in time", "[analysis]") {
  std::vector<GalleryEdge> c;
  auto add = [&](const char* scene, int step, int mode, double p) {
    GalleryEdge e;
    e.row.scene = scene;
    e.row.step = step;
    e.row.mode = mode;
    e.confidence = p;
    c.push_back(e);
  };
  add("a", 100, 0, 0.99);
  add("a", 110, 0, 0.98);  // too close to step 100 in the same scene
  add("b", 110, 0, 0.97);  // another scene: fine
  add("a", 130, 0, 0.90);
  add("a", 50, 1, 0.60);
  GalleryOptions o;
  o.per_mode = 3;
  o.min_gap_steps = 25;
  const auto kept = SelectGallery(c, 2, o);
  REQUIRE(kept[0].size() == 3);
  CHECK(kept[0][0].row.step == 100);
  CHECK(kept[0][1].row.scene == "b");
  CHECK(kept[0][2].row.step == 130);
  REQUIRE(kept[1].size() == 1);
  CHECK(kept[1][0].confidence == 0.60);
}
