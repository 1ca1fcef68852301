// The stated mode order, on hand-made scenario tables, and the gallery's choice of edges.
#include <catch2/catch.hpp>

#include "analysis/mode_gallery.h"
#include "analysis/mode_order.h"

using namespace modescope;

TEST_CASE("mode order: last the mode most concentrated in A, then B, then by share", "[analysis]") {
  // Columns A, B, C, D, none. Mode 0 takes 60 % of A but 1/3 overall; mode 2 leans to B.
  const std::vector<std::array<long, 5>> t = {
      {60, 20, 30, 30, 200},
      {20, 20, 40, 40, 250},
      {20, 60, 30, 30, 150},
  };
  // new mode 0 (most even) = old 1, new 1 (B) = old 2, new 2 (A) = old 0.
  CHECK(CanonicalModeOrder(t) == std::vector<int>{1, 2, 0});
  // Applying the rule to the reordered table changes nothing.
  const std::vector<int> order = CanonicalModeOrder(t);
  std::vector<std::array<long, 5>> reordered;
  for (int k : order) reordered.push_back(t[k]);
  CHECK(CanonicalModeOrder(reordered) == std::vector<int>{0, 1, 2});
}

TEST_CASE("mode order: more modes keep the rest by their share of all edges", "[analysis]") {
  const std::vector<std::array<long, 5>> t = {
      {1, 1, 10, 10, 100},   // 122 edges
      {50, 1, 1, 1, 10},     // A
      {1, 1, 30, 30, 300},   // 362 edges, the largest share
      {1, 40, 1, 1, 10},     // B
  };
  CHECK(CanonicalModeOrder(t) == std::vector<int>{2, 0, 3, 1});
}

TEST_CASE("mode order: composing with a stored order", "[analysis]") {
  CHECK(ComposeModeOrder({}, {2, 0, 1}) == std::vector<int>{2, 0, 1});
  // Stored: reported k is network stored[k]; new k is reported new_to_old[k].
  CHECK(ComposeModeOrder({1, 2, 0}, {2, 0, 1}) == std::vector<int>{0, 1, 2});
}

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
