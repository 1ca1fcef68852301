#pragma once
// Percentile intervals of means when rows come in dependent groups: the unit resampled is
// the whole group (an agent-neighbour track of one scene, as in track_bootstrap.h), so that
// the many windows of one pair count as what they are, one pair.
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "analysis/track_bootstrap.h"

namespace modescope {

// Sums of any number of statistics over the rows, kept per unit (a unit's rows added together).
class ClusterMeans {
 public:
  explicit ClusterMeans(int stats) : stats_(stats) {}
  int Stats() const { return stats_; }
  // Adds one row's value of statistic `stat` to `unit` (units numbered from 0, in any order). A NaN
  // value is no value: the row does not count for that statistic.
  void Add(int unit, int stat, double value);
  // The mean of each statistic over all rows (NaN where none), and its row count.
  std::vector<double> Means() const;
  std::vector<long> Counts() const;
  // Percentile intervals of each mean from `o.resamples` resamples of whole units (draws from o.seed).
  std::vector<Interval> Intervals(const BootstrapOptions& o) const;

 private:
  struct Entry {
    int stat;
    double sum;
    long n;
  };
  int stats_;
  std::vector<std::vector<Entry>> units_;  // per unit, its statistics with rows
};

// The bootstrap units of edge tables: one per agent-neighbour track of one scene, numbered in the
// order first seen.
class TrackUnits {
 public:
  int Of(const std::string& scene, int agent, int neighbor) {
    return unit_.emplace(std::make_tuple(scene, agent, neighbor), static_cast<int>(unit_.size())).first->second;
  }
  long Count() const { return static_cast<long>(unit_.size()); }

 private:
  std::map<std::tuple<std::string, int, int>, int> unit_;
};

}  // namespace modescope
