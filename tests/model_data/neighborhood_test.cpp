// The one neighbourhood type: every rule's text reads back to itself; a model's own rule is radius or all.
#include "model/data/neighborhood.h"

#include <catch2/catch.hpp>

#include "base/user_error.h"

using namespace modescope;

TEST_CASE("Neighbourhood: each rule parses and prints back the same", "[data]") {
  for (const char* text : {"radius:4", "radius:0.5", "all", "voronoi", "voronoi+radius:3"})
    CHECK(Neighborhood::Parse(text).ToString() == text);
  CHECK(Neighborhood::Parse("radius").ToString() == "radius:4");  // the paper's 4 m
  CHECK(Neighborhood::Parse("radius:2.5").radius_m == 2.5);
  CHECK(Neighborhood::Parse("voronoi+radius:2").kind == NeighborhoodKind::kVoronoiRadius);
  CHECK(Neighborhood::Parse("radius:4") == Neighborhood{});
  CHECK(Neighborhood::Parse("radius:3") != Neighborhood{});
  CHECK(Neighborhood::Parse("all") == Neighborhood::Parse("all"));
  for (const char* bad : {"radius:0", "radius:-1", "radius:4m", "delaunay", "voronoi+all", ""})
    CHECK_THROWS_WITH(Neighborhood::Parse(bad, "--rules"), Catch::Contains("--rules"));
}

TEST_CASE("Neighbourhood: a model's own rule is one the network builds itself", "[data]") {
  CHECK(Neighborhood::ParseModelRule("radius:3").IsModelRule());
  CHECK(Neighborhood::ParseModelRule("all").IsModelRule());
  CHECK_THROWS_WITH(Neighborhood::ParseModelRule("voronoi"), Catch::Contains("radius:METRES or all"));
  CHECK_THROWS_AS(Neighborhood::ParseModelRule("voronoi+radius:4", "ckpt.pt"), UserError);
}
