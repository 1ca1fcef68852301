// The stated mode order, on hand-made scenario tables.
#include <catch2/catch.hpp>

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
