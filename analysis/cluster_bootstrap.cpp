#include "analysis/cluster_bootstrap.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace modescope {

void ClusterMeans::Add(int unit, int stat, double value) {
  if (std::isnan(value)) return;
  if (unit >= static_cast<int>(units_.size())) units_.resize(unit + 1);
  for (Entry& e : units_[unit])
    if (e.stat == stat) {
      e.sum += value;
      ++e.n;
      return;
    }
  units_[unit].push_back({stat, value, 1});
}

std::vector<double> ClusterMeans::Means() const {
  std::vector<double> sum(stats_, 0.0);
  std::vector<long> n(stats_, 0);
  for (const auto& unit : units_)
    for (const Entry& e : unit) {
      sum[e.stat] += e.sum;
      n[e.stat] += e.n;
    }
  std::vector<double> mean(stats_, std::nan(""));
  for (int s = 0; s < stats_; ++s)
    if (n[s] > 0) mean[s] = sum[s] / n[s];
  return mean;
}

std::vector<long> ClusterMeans::Counts() const {
  std::vector<long> n(stats_, 0);
  for (const auto& unit : units_)
    for (const Entry& e : unit) n[e.stat] += e.n;
  return n;
}

std::vector<Interval> ClusterMeans::Intervals(const BootstrapOptions& o) const {
  o.Check();
  std::vector<Interval> out(stats_);
  const size_t units = units_.size();
  if (units == 0) return out;
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<size_t> pick(0, units - 1);
  std::vector<std::vector<double>> means(stats_);
  std::vector<double> sum(stats_);
  std::vector<long> n(stats_);
  for (int r = 0; r < o.resamples; ++r) {
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(n.begin(), n.end(), 0);
    for (size_t k = 0; k < units; ++k)
      for (const Entry& e : units_[pick(rng)]) {
        sum[e.stat] += e.sum;
        n[e.stat] += e.n;
      }
    for (int s = 0; s < stats_; ++s)
      if (n[s] > 0) means[s].push_back(sum[s] / n[s]);
  }
  for (int s = 0; s < stats_; ++s) out[s] = Percentiles(means[s], o.level);
  return out;
}

}  // namespace modescope
