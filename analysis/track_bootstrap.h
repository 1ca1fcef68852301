#pragma once
// Uncertainty of mode statistics when edges are not independent: an edge's
// consecutive steps almost always keep their mode, so the unit resampled is the
// whole track of one agent-neighbour pair of one scene. Percentile bootstrap
// intervals of the shares P(mode | category) (paper Fig. 5) and of the mean
// change at each mode shift (Fig. 7), and the strength of the mode-category
// association with a permutation test that moves whole tracks.
#include <cstdint>
#include <vector>

namespace modescope {

struct EdgeTrack {
  std::vector<int> modes;       // the edge's mode at each step it exists, in step order
  std::vector<int> categories;  // the same steps' category (a scenario, an interaction type)
  struct Shift {
    int from = 0, to = 0;
    double d_distance_m = 0, d_rel_speed_mps = 0;
  };
  std::vector<Shift> shifts;    // mode changes between consecutive steps
};

struct Interval {
  double lo = 0, hi = 0;
  bool valid = false;  // false: no resample had data for it
};

// The percentile interval of `values` at `level` (linear between order statistics; sorts them);
// invalid when there are none.
Interval Percentiles(std::vector<double>& values, double level);

struct BootstrapOptions {
  int resamples = 1000;
  double level = 0.95;
  uint64_t seed = 1;
  void Check() const;  // throws UserError naming --resamples
};

struct TrackBootstrap {
  std::vector<std::vector<Interval>> share;        // [mode][category]: P(mode | category)
  std::vector<std::vector<Interval>> d_distance;   // [from][to]: mean change of distance at the shift
  std::vector<std::vector<Interval>> d_rel_speed;  // [from][to]
};

// Resamples the tracks with replacement `resamples` times (draws from `seed`).
TrackBootstrap BootstrapTracks(const std::vector<EdgeTrack>& tracks, int modes, int categories,
                               const BootstrapOptions& o);

struct Association {
  long n = 0;              // edge-steps counted
  double cramers_v = 0;    // sqrt(chi^2 / (n (min(rows, cols) - 1))) over the non-empty rows and columns
  double mi_bits = 0;      // mutual information of mode and category
  int permutations = 0;
  double p_value = 1;      // (1 + #{permuted V >= observed V}) / (1 + permutations)
};

// Under the null hypothesis a track's mode sequence is unrelated to its
// category sequence: each permutation hands every track the mode sequence of
// another (a random permutation of the tracks), repeated cyclically or cut to
// the receiving track's length, so each sequence keeps its runs.
Association TestAssociation(const std::vector<EdgeTrack>& tracks, int modes, int categories, int permutations,
                            uint64_t seed);

// P(mode | category) and the association from the tracks' counts, no resampling.
std::vector<std::vector<long>> CountModeCategory(const std::vector<EdgeTrack>& tracks, int modes, int categories);
double CramersV(const std::vector<std::vector<long>>& counts);

}  // namespace modescope
