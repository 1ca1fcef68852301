#include "analysis/mode_agreement.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "base/user_error.h"

namespace modescope {
namespace {

double Choose2(double n) { return n * (n - 1) / 2; }

struct Margins {
  std::vector<double> rows, cols;
  double n = 0;
};

Margins MarginsOf(const Contingency& c) {
  Margins m;
  m.rows.assign(c.size(), 0);
  m.cols.assign(c.empty() ? 0 : c[0].size(), 0);
  for (size_t a = 0; a < c.size(); ++a) {
    for (size_t b = 0; b < c[a].size(); ++b) {
      m.rows[a] += c[a][b];
      m.cols[b] += c[a][b];
      m.n += c[a][b];
    }
  }
  return m;
}

double EntropyBits(const std::vector<double>& counts, double n) {
  double h = 0;
  for (double k : counts) {
    if (k > 0) h -= k / n * std::log2(k / n);
  }
  return h;
}

}  // namespace

Contingency CrossTabulate(const std::vector<int>& first, int first_count, const std::vector<int>& second, int second_count) {
  CheckUser(first.size() == second.size(), "agreement: the two labellings cover " + std::to_string(first.size()) + " and " +
                                               std::to_string(second.size()) + " edges");
  Contingency c(first_count, std::vector<long>(second_count, 0));
  for (size_t i = 0; i < first.size(); ++i) {
    CheckUser(first[i] >= 0 && first[i] < first_count && second[i] >= 0 && second[i] < second_count,
              "agreement: label out of range at edge " + std::to_string(i));
    ++c[first[i]][second[i]];
  }
  return c;
}

double AdjustedRandIndex(const Contingency& c) {
  const Margins m = MarginsOf(c);
  double index = 0, rows = 0, cols = 0;
  for (const auto& row : c)
    for (long k : row) index += Choose2(k);
  for (double k : m.rows) rows += Choose2(k);
  for (double k : m.cols) cols += Choose2(k);
  const double pairs = Choose2(m.n);
  if (pairs <= 0) return 1.0;
  const double expected = rows * cols / pairs, max_index = (rows + cols) / 2;
  if (max_index == expected) return 1.0;  // both labellings trivial (one class each)
  return (index - expected) / (max_index - expected);
}

double MutualInformationBits(const Contingency& c) {
  const Margins m = MarginsOf(c);
  double mi = 0;
  for (size_t a = 0; a < c.size(); ++a) {
    for (size_t b = 0; b < c[a].size(); ++b) {
      if (c[a][b] == 0) continue;
      const double p = c[a][b] / m.n;
      mi += p * std::log2(p / (m.rows[a] / m.n * m.cols[b] / m.n));
    }
  }
  return std::max(0.0, mi);
}

double NormalizedMutualInformation(const Contingency& c) {
  const Margins m = MarginsOf(c);
  if (m.n == 0) return 1.0;
  const double mean_h = (EntropyBits(m.rows, m.n) + EntropyBits(m.cols, m.n)) / 2;
  if (mean_h == 0) return 1.0;
  return std::min(1.0, MutualInformationBits(c) / mean_h);
}

Relabelling BestRelabelling(const Contingency& c) {
  Relabelling r;
  const int ga = static_cast<int>(c.size()), gb = ga ? static_cast<int>(c[0].size()) : 0;
  const double n = MarginsOf(c).n;
  long agree = 0;
  if (ga == gb) {
    std::vector<int> perm(gb);
    std::iota(perm.begin(), perm.end(), 0);
    long best = -1;
    do {
      long sum = 0;
      for (int b = 0; b < gb; ++b) sum += c[perm[b]][b];
      if (sum > best) {
        best = sum;
        r.second_to_first = perm;
      }
    } while (std::next_permutation(perm.begin(), perm.end()));
    agree = std::max(0L, best);
  } else {
    r.one_to_one = false;
    r.second_to_first.assign(gb, 0);
    for (int b = 0; b < gb; ++b) {
      for (int a = 1; a < ga; ++a) {
        if (c[a][b] > c[r.second_to_first[b]][b]) r.second_to_first[b] = a;
      }
      agree += ga ? c[r.second_to_first[b]][b] : 0;
    }
  }
  r.agreement = n > 0 ? agree / n : 1.0;
  return r;
}

}  // namespace modescope
