#pragma once
// Seeded mutations of a real input through one reader (tests/fuzz/mutate.h): what every fuzz test
// asserts of a refusal, and the counts docs/RELIABILITY.md quotes.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "base/user_error.h"
#include "tests/fuzz/mutate.h"

namespace modescope::test {

struct Tally {
  int ok = 0, refused = 0;
  double slowest_s = 0;
};

// Runs `parse` on `mutations` mutated copies of `text`; a refusal must be one line starting with `name`.
template <typename Parse>
Tally Fuzz(const std::string& text, const std::string& name, int mutations, uint64_t seed, Parse parse) {
  Mutator m(seed);
  Tally t;
  for (int i = 0; i < mutations; ++i) {
    std::string kind;
    const std::string input = m.Mutate(text, &kind);
    const auto start = std::chrono::steady_clock::now();
    try {
      parse(input);
      ++t.ok;
    } catch (const UserError& e) {
      const std::string msg = e.what();
      INFO("mutation " << i << " (" << kind << "): " << msg.substr(0, 200));
      CHECK(msg.rfind(name, 0) == 0);
      CHECK(msg.find('\n') == std::string::npos);
      CHECK(msg.size() < 400);
      ++t.refused;
    }
    t.slowest_s = std::max(t.slowest_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  // The counts docs/RELIABILITY.md quotes.
  std::printf("fuzz %s: %d mutations, %d parsed, %d refused, slowest %.1f ms\n", name.c_str(), mutations, t.ok, t.refused,
              1000 * t.slowest_s);
  return t;
}


}  // namespace modescope::test
