#include "analysis/social_share.h"

#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "analysis/cluster_bootstrap.h"
#include "base/user_error.h"
#include "model/evaluate.h"

namespace modescope {

namespace {

// The statistics kept per block: each metric as modelled, alone, and their difference.
constexpr int kMetrics = 4, kKinds = 3;
int Stat(int metric, int kind) { return metric * kKinds + kind; }

}  // namespace

SocialShare MeasureSocialShare(const std::vector<const Window*>& windows, const std::vector<Futures>& modelled,
                               const std::vector<Futures>& alone, int obs_steps, const BootstrapOptions& o) {
  o.Check();
  CheckUser(windows.size() == modelled.size() && windows.size() == alone.size(),
            "social share: one set of futures per window, as modelled and alone, expected");
  ClusterMeans means(kMetrics * kKinds);
  std::map<std::pair<std::string, int>, int> block_of;
  SocialShare s;
  for (size_t i = 0; i < windows.size(); ++i) {
    const Window& w = *windows[i];
    const int length = std::max(1, w.num_steps);
    const int unit = block_of.emplace(std::make_pair(w.scene, w.start_step / length), static_cast<int>(block_of.size()))
                         .first->second;
    const auto with = AgentErrorsOf(w, modelled[i], obs_steps), without = AgentErrorsOf(w, alone[i], obs_steps);
    for (size_t a = 0; a < with.size(); ++a) {
      const double m[kMetrics] = {with[a].min_ade, with[a].min_fde, with[a].ade_k1, with[a].fde_k1};
      const double l[kMetrics] = {without[a].min_ade, without[a].min_fde, without[a].ade_k1, without[a].fde_k1};
      for (int k = 0; k < kMetrics; ++k) {
        means.Add(unit, Stat(k, 0), m[k]);
        means.Add(unit, Stat(k, 1), l[k]);
        means.Add(unit, Stat(k, 2), l[k] - m[k]);
      }
      ++s.agents;
    }
  }
  s.blocks = static_cast<long>(block_of.size());
  s.bootstrap = o;
  const auto mean = means.Means();
  const auto ci = means.Intervals(o);
  SocialShareStat* stats[kMetrics] = {&s.min_ade, &s.min_fde, &s.ade_k1, &s.fde_k1};
  for (int k = 0; k < kMetrics; ++k) {
    stats[k]->modelled = mean[Stat(k, 0)];
    stats[k]->alone = mean[Stat(k, 1)];
    stats[k]->diff = mean[Stat(k, 2)];
    stats[k]->ci = ci[Stat(k, 2)];
  }
  return s;
}

nlohmann::json ToJson(const SocialShare& s) {
  auto one = [](const SocialShareStat& st) {
    nlohmann::json j = {{"modelled", st.modelled}, {"alone", st.alone}, {"diff", st.diff}};
    j["ci95"] = st.ci.valid ? nlohmann::json::array({st.ci.lo, st.ci.hi}) : nlohmann::json();
    return j;
  };
  return {{"agents", s.agents},
          {"blocks", s.blocks},
          {"level", s.bootstrap.level},
          {"ade_per_pedestrian", one(s.min_ade)},
          {"fde_per_pedestrian", one(s.min_fde)},
          {"ade_k1", one(s.ade_k1)},
          {"fde_k1", one(s.fde_k1)}};
}

}  // namespace modescope
