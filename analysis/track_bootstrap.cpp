#include "analysis/track_bootstrap.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "analysis/mode_agreement.h"
#include "base/user_error.h"

namespace modescope {

Interval Percentiles(std::vector<double>& values, double level) {
  Interval r;
  if (values.empty()) return r;
  std::sort(values.begin(), values.end());
  const double tail = (1 - level) / 2;
  const auto at = [&](double q) {
    const double pos = q * (values.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(pos));
    const double f = pos - i;
    return i + 1 < values.size() ? values[i] * (1 - f) + values[i + 1] * f : values[i];
  };
  r.lo = at(tail);
  r.hi = at(1 - tail);
  r.valid = true;
  return r;
}

namespace {

// One track's counts, flattened: [mode * categories + category], then per shift
// cell (from * modes + to): n, sum of d_distance, sum of d_rel_speed.
struct TrackSums {
  std::vector<long> cell;
  std::vector<double> shift;  // [3 * (from * modes + to) + {0: n, 1: distance, 2: speed}]
};

}  // namespace

void BootstrapOptions::Check() const {
  CheckUser(resamples >= 1, "--resamples: expected at least 1");
  CheckUser(level > 0 && level < 1, "--level: expected a confidence level between 0 and 1");
}

std::vector<std::vector<long>> CountModeCategory(const std::vector<EdgeTrack>& tracks, int modes, int categories) {
  std::vector<std::vector<long>> c(modes, std::vector<long>(categories, 0));
  for (const EdgeTrack& t : tracks) {
    for (size_t i = 0; i < t.modes.size(); ++i) ++c[t.modes[i]][t.categories[i]];
  }
  return c;
}

double CramersV(const std::vector<std::vector<long>>& counts) {
  // Only rows and columns with edges take part (an empty one has no expected count).
  std::vector<double> rows, cols;
  std::vector<size_t> ri, ci;
  const size_t nc = counts.empty() ? 0 : counts[0].size();
  double n = 0;
  for (size_t a = 0; a < counts.size(); ++a) {
    const double s = std::accumulate(counts[a].begin(), counts[a].end(), 0.0);
    if (s > 0) rows.push_back(s), ri.push_back(a);
    n += s;
  }
  for (size_t b = 0; b < nc; ++b) {
    double s = 0;
    for (const auto& row : counts) s += row[b];
    if (s > 0) cols.push_back(s), ci.push_back(b);
  }
  const size_t k = std::min(rows.size(), cols.size());
  if (k < 2 || n == 0) return 0;
  double chi2 = 0;
  for (size_t a = 0; a < ri.size(); ++a) {
    for (size_t b = 0; b < ci.size(); ++b) {
      const double e = rows[a] * cols[b] / n, d = counts[ri[a]][ci[b]] - e;
      chi2 += d * d / e;
    }
  }
  return std::sqrt(chi2 / (n * (k - 1)));
}

TrackBootstrap BootstrapTracks(const std::vector<EdgeTrack>& tracks, int modes, int categories,
                               const BootstrapOptions& o) {
  o.Check();
  const int cells = modes * categories, shift_cells = modes * modes;
  std::vector<TrackSums> sums(tracks.size());
  for (size_t t = 0; t < tracks.size(); ++t) {
    sums[t].cell.assign(cells, 0);
    sums[t].shift.assign(3 * shift_cells, 0);
    for (size_t i = 0; i < tracks[t].modes.size(); ++i) ++sums[t].cell[tracks[t].modes[i] * categories + tracks[t].categories[i]];
    for (const EdgeTrack::Shift& s : tracks[t].shifts) {
      double* v = &sums[t].shift[3 * (s.from * modes + s.to)];
      v[0] += 1;
      v[1] += s.d_distance_m;
      v[2] += s.d_rel_speed_mps;
    }
  }
  std::vector<std::vector<double>> share_draws(cells), distance_draws(shift_cells), speed_draws(shift_cells);
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<size_t> pick(0, tracks.empty() ? 0 : tracks.size() - 1);
  std::vector<double> cell(cells), shift(3 * shift_cells);
  for (int r = 0; r < o.resamples && !tracks.empty(); ++r) {
    std::fill(cell.begin(), cell.end(), 0.0);
    std::fill(shift.begin(), shift.end(), 0.0);
    for (size_t i = 0; i < tracks.size(); ++i) {
      const TrackSums& s = sums[pick(rng)];
      for (int c = 0; c < cells; ++c) cell[c] += s.cell[c];
      for (int c = 0; c < 3 * shift_cells; ++c) shift[c] += s.shift[c];
    }
    for (int c = 0; c < categories; ++c) {
      double total = 0;
      for (int m = 0; m < modes; ++m) total += cell[m * categories + c];
      if (total == 0) continue;
      for (int m = 0; m < modes; ++m) share_draws[m * categories + c].push_back(cell[m * categories + c] / total);
    }
    for (int c = 0; c < shift_cells; ++c) {
      if (shift[3 * c] == 0) continue;
      distance_draws[c].push_back(shift[3 * c + 1] / shift[3 * c]);
      speed_draws[c].push_back(shift[3 * c + 2] / shift[3 * c]);
    }
  }
  TrackBootstrap b;
  b.share.assign(modes, std::vector<Interval>(categories));
  b.d_distance.assign(modes, std::vector<Interval>(modes));
  b.d_rel_speed.assign(modes, std::vector<Interval>(modes));
  for (int m = 0; m < modes; ++m) {
    for (int c = 0; c < categories; ++c) b.share[m][c] = Percentiles(share_draws[m * categories + c], o.level);
    for (int to = 0; to < modes; ++to) {
      b.d_distance[m][to] = Percentiles(distance_draws[m * modes + to], o.level);
      b.d_rel_speed[m][to] = Percentiles(speed_draws[m * modes + to], o.level);
    }
  }
  return b;
}

Association TestAssociation(const std::vector<EdgeTrack>& tracks, int modes, int categories, int permutations,
                            uint64_t seed) {
  CheckUser(permutations >= 0, "--permutations: expected 0 or more");
  Association a;
  const auto counts = CountModeCategory(tracks, modes, categories);
  for (const auto& row : counts) a.n += std::accumulate(row.begin(), row.end(), 0L);
  a.cramers_v = CramersV(counts);
  a.mi_bits = MutualInformationBits(counts);
  a.permutations = permutations;
  std::mt19937_64 rng(seed);
  std::vector<size_t> perm(tracks.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<std::vector<long>> c(modes, std::vector<long>(categories));
  long at_least = 0;
  for (int p = 0; p < permutations; ++p) {
    std::shuffle(perm.begin(), perm.end(), rng);
    for (auto& row : c) std::fill(row.begin(), row.end(), 0);
    for (size_t t = 0; t < tracks.size(); ++t) {
      const std::vector<int>& source = tracks[perm[t]].modes;
      const std::vector<int>& cats = tracks[t].categories;
      if (source.empty()) continue;
      for (size_t i = 0; i < cats.size(); ++i) ++c[source[i % source.size()]][cats[i]];
    }
    // A relative tolerance: permutations that reproduce the observed table count as "at least".
    if (CramersV(c) >= a.cramers_v * (1 - 1e-12)) ++at_least;
  }
  a.p_value = (1.0 + at_least) / (1.0 + permutations);
  return a;
}

}  // namespace modescope
