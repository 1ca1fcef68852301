#pragma once
// Seeded mutations of real input files for the readers' fuzz tests: bit flips,
// truncations, line swaps, duplicated and deleted lines, random bytes, very long
// lines and NUL bytes. The same seed gives the same mutations.
#include <random>
#include <string>
#include <vector>

namespace modescope::test {

class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

  // One mutated copy of `text` (one to three mutations of the kinds above); `kind` names the first.
  std::string Mutate(const std::string& text, std::string* kind = nullptr) {
    std::string s = text;
    const int n = 1 + static_cast<int>(rng_() % 3);
    for (int i = 0; i < n; ++i) {
      const std::string k = Once(s);
      if (i == 0 && kind) *kind = k;
    }
    return s;
  }

 private:
  size_t Pick(size_t n) { return n ? rng_() % n : 0; }

  std::vector<std::string> Lines(const std::string& s) {
    std::vector<std::string> lines;
    size_t start = 0;
    for (size_t i = 0; i <= s.size(); ++i) {
      if (i == s.size() || s[i] == '\n') {
        lines.push_back(s.substr(start, i - start));
        start = i + 1;
      }
    }
    return lines;
  }
  static std::string Join(const std::vector<std::string>& lines) {
    std::string s;
    for (size_t i = 0; i < lines.size(); ++i) s += lines[i] + (i + 1 < lines.size() ? "\n" : "");
    return s;
  }

  std::string Once(std::string& s) {
    switch (rng_() % 8) {
      case 0:
        if (!s.empty()) s[Pick(s.size())] ^= static_cast<char>(1 << (rng_() % 8));
        return "bit flip";
      case 1:
        s.resize(Pick(s.size() + 1));
        return "truncation";
      case 2: {
        auto l = Lines(s);
        if (l.size() > 1) std::swap(l[Pick(l.size())], l[Pick(l.size())]);
        s = Join(l);
        return "line swap";
      }
      case 3: {
        auto l = Lines(s);
        if (!l.empty()) {
          const size_t i = Pick(l.size());
          l.insert(l.begin() + i, l[i]);
        }
        s = Join(l);
        return "duplicated line";
      }
      case 4: {
        auto l = Lines(s);
        if (!l.empty()) l.erase(l.begin() + Pick(l.size()));
        s = Join(l);
        return "deleted line";
      }
      case 5: {
        const size_t at = Pick(s.size() + 1), n = 1 + Pick(16);
        std::string junk;
        for (size_t i = 0; i < n; ++i) junk += static_cast<char>(rng_() % 256);
        s.insert(at, junk);
        return "random bytes";
      }
      case 6: {
        const size_t at = Pick(s.size() + 1);
        s.insert(at, std::string(100000 + Pick(100000), rng_() % 2 ? '7' : ' '));
        return "very long line";
      }
      default:
        if (!s.empty()) s[Pick(s.size())] = '\0';
        return "NUL byte";
    }
  }

  std::mt19937_64 rng_;
};

}  // namespace modescope::test
