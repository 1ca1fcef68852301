// Agreement of two labellings against hand-computed values.
#include <catch2/catch.hpp>
#include <random>

#include "analysis/mode_agreement.h"
#include "base/user_error.h"

using namespace modescope;

TEST_CASE("agreement: a relabelled copy agrees perfectly", "[analysis]") {
  std::mt19937 rng(3);
  std::vector<int> a(500), b(500);
  const int relabel[3] = {2, 0, 1};
  for (size_t i = 0; i < a.size(); ++i) {
    a[i] = static_cast<int>(rng() % 3);
    b[i] = relabel[a[i]];
  }
  const Contingency c = CrossTabulate(a, 3, b, 3);
  CHECK(AdjustedRandIndex(c) == Approx(1.0));
  CHECK(NormalizedMutualInformation(c) == Approx(1.0));
  const Relabelling r = BestRelabelling(c);
  CHECK(r.one_to_one);
  CHECK(r.agreement == Approx(1.0));
  // b's class relabel[m] maps back onto a's class m.
  for (int m = 0; m < 3; ++m) CHECK(r.second_to_first[relabel[m]] == m);
}

TEST_CASE("agreement: independent labels score about zero", "[analysis]") {
  std::mt19937 rng(7);
  std::vector<int> a(20000), b(20000);
  for (size_t i = 0; i < a.size(); ++i) {
    a[i] = static_cast<int>(rng() % 3);
    b[i] = static_cast<int>(rng() % 3);
  }
  const Contingency c = CrossTabulate(a, 3, b, 3);
  CHECK(std::abs(AdjustedRandIndex(c)) < 0.005);
  CHECK(NormalizedMutualInformation(c) < 0.005);
  // The best of 6 relabellings of chance agreement is a little above 1/3.
  CHECK(BestRelabelling(c).agreement == Approx(1.0 / 3).margin(0.02));
}

TEST_CASE("agreement: a small table computed by hand", "[analysis]") {
  // a = 0 0 0 1 1 1, b = 0 0 1 1 2 2: table [[2 1 0] [0 1 2]].
  const Contingency c = CrossTabulate({0, 0, 0, 1, 1, 1}, 2, {0, 0, 1, 1, 2, 2}, 3);
  REQUIRE(c == Contingency{{2, 1, 0}, {0, 1, 2}});
  // sum C(n_ij, 2) = 2, rows 2 C(3,2) = 6, columns 3 C(2,2) = 3, pairs C(6,2) = 15:
  // (2 - 6*3/15) / ((6 + 3)/2 - 6*3/15) = 0.8 / 3.3.
  CHECK(AdjustedRandIndex(c) == Approx(0.8 / 3.3));
  // MI = 2/3 bit (two cells of 1/3 with log2 2), H(a) = 1, H(b) = log2 3.
  CHECK(MutualInformationBits(c) == Approx(2.0 / 3));
  CHECK(NormalizedMutualInformation(c) == Approx((2.0 / 3) / ((1 + std::log2(3.0)) / 2)));
  // Different counts: many-to-one, each of b's classes onto its largest overlap.
  const Relabelling r = BestRelabelling(c);
  CHECK_FALSE(r.one_to_one);
  CHECK(r.second_to_first == std::vector<int>{0, 0, 1});  // b's class 1 ties 1:1 and goes to the first
  CHECK(r.agreement == Approx(5.0 / 6));
}

TEST_CASE("agreement: the best one-to-one map of a 3 x 3 table", "[analysis]") {
  // Rows: first labelling; the best map sends b0 -> a2, b1 -> a0, b2 -> a1 (40 + 30 + 20 of 120).
  const Contingency c = {{5, 30, 5}, {10, 5, 20}, {40, 0, 5}};
  const Relabelling r = BestRelabelling(c);
  CHECK(r.second_to_first == std::vector<int>{2, 0, 1});
  CHECK(r.agreement == Approx(90.0 / 120));
}

TEST_CASE("agreement: mismatched labellings are refused", "[analysis]") {
  CHECK_THROWS_AS(CrossTabulate({0, 1}, 2, {0}, 2), UserError);
  CHECK_THROWS_AS(CrossTabulate({0, 3}, 2, {0, 1}, 2), UserError);
}
