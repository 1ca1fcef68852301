// Consensus of several runs' modes (analysis/mode_consensus.h): copies agree everywhere, a
// relabelled copy is matched back, independent random labels agree only by chance.
#include <catch2/catch.hpp>

#include <random>

#include "analysis/mode_consensus.h"
#include "base/user_error.h"

using namespace modescope;

namespace {

std::vector<int> RandomLabels(size_t n, int modes, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, modes - 1);
  std::vector<int> v(n);
  for (int& x : v) x = pick(rng);
  return v;
}

}  // namespace

TEST_CASE("Consensus: three copies of one run agree on every edge", "[analysis]") {
  const auto a = RandomLabels(500, 3, 1);
  const ModeConsensus c = ConsensusOf({a, a, a}, 3);
  CHECK(c.mode == a);
  CHECK(c.mean_agreement == 1.0);
  for (double s : c.agreement) CHECK(s == 1.0);
  for (const Relabelling& r : c.relabel) CHECK(r.second_to_first == std::vector<int>{0, 1, 2});
}

TEST_CASE("Consensus: a relabelled copy is matched back", "[analysis]") {
  const auto a = RandomLabels(500, 3, 2);
  std::vector<int> b(a.size());
  const int perm[3] = {2, 0, 1};  // b's mode perm[g] is a's mode g
  for (size_t e = 0; e < a.size(); ++e) b[e] = perm[a[e]];
  const ModeConsensus c = ConsensusOf({a, b}, 3);
  CHECK(c.relabel[1].second_to_first == std::vector<int>{1, 2, 0});
  CHECK(c.mode == a);
  CHECK(c.mean_agreement == 1.0);
}

TEST_CASE("Consensus: independent random modes agree by chance only; ties go to the first run", "[analysis]") {
  const size_t n = 30000;
  const auto a = RandomLabels(n, 3, 3), r = RandomLabels(n, 3, 4);
  const ModeConsensus c = ConsensusOf({a, r}, 3);
  // Uniform independent labels: any relabelling agrees on about a third of the edges.
  CHECK(c.relabel[1].agreement == Approx(1.0 / 3).margin(0.02));
  // Two runs: each edge has agreement 1 (same mode) or 1/2 (a tie, decided by the first run).
  CHECK(c.mode == a);
  CHECK(c.mean_agreement == Approx(0.5 + 0.5 / 3).margin(0.02));
  // Three runs, two copies and a random one: the copies outvote it.
  const ModeConsensus three = ConsensusOf({r, a, a}, 3);
  long copies_win = 0;
  for (size_t e = 0; e < n; ++e) copies_win += three.mode[e] == three.relabel[1].second_to_first[a[e]];
  CHECK(copies_win == static_cast<long>(n));
}

TEST_CASE("Consensus: runs of different lengths are refused", "[analysis]") {
  CHECK_THROWS_AS(ConsensusOf({{0, 1, 2}, {0, 1}}, 3), UserError);
}
