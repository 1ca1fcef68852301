#include "analysis/neighborhood_compare.h"

#include <cstdio>
#include <sstream>

#include <algorithm>

#include "analysis/frame_modes.h"

namespace modescope {

std::vector<RuleSummary> CompareNeighborhoods(const std::vector<Scene>& scenes, const std::vector<Neighborhood>& rules,
                                              const Predictor* model) {
  std::vector<RuleSummary> out(rules.size());
  std::vector<long> inter(rules.size(), 0), uni(rules.size(), 0);
  long agent_frames = 0;
  for (size_t r = 0; r < rules.size(); ++r) {
    out[r].rule = rules[r].ToString();
    if (model) out[r].mode_counts.assign(model->Options().modes, 0);
  }
  for (const Scene& scene : scenes) {
    for (int step = 0; step < scene.num_steps; ++step) {
      const auto& here = scene.present[step];
      if (here.empty()) continue;
      agent_frames += static_cast<long>(here.size());
      std::vector<Eigen::Vector2d> pos;
      for (const Presence& p : here) pos.push_back(scene.tracks[p.track].pos_m[p.index]);
      std::vector<std::pair<int, int>> first;
      for (size_t r = 0; r < rules.size(); ++r) {
        auto pairs = NeighborPairs(rules[r], pos);
        std::sort(pairs.begin(), pairs.end());
        out[r].edges += static_cast<long>(pairs.size());
        if (r == 0) first = pairs;
        std::vector<std::pair<int, int>> common;
        std::set_intersection(pairs.begin(), pairs.end(), first.begin(), first.end(), std::back_inserter(common));
        inter[r] += static_cast<long>(common.size());
        uni[r] += static_cast<long>(pairs.size() + first.size() - common.size());
        if (model && !pairs.empty()) {
          const FrameModes fm = ModesAtStep(*model, scene, step, &rules[r]);
          for (const EdgeMode& e : fm.edges) ++out[r].mode_counts[e.mode];
        }
      }
    }
  }
  for (size_t r = 0; r < rules.size(); ++r) {
    out[r].neighbors_per_agent = agent_frames ? static_cast<double>(out[r].edges) / agent_frames : 0.0;
    out[r].jaccard_with_first = uni[r] ? static_cast<double>(inter[r]) / uni[r] : 1.0;
  }
  return out;
}

std::string NeighborhoodTableMarkdown(const std::vector<RuleSummary>& summary, const std::vector<RuleAccuracy>& accuracy) {
  if (summary.empty()) return "";
  const size_t modes = summary[0].mode_counts.size();
  const bool scored = !accuracy.empty() && accuracy.size() == summary.size();
  std::ostringstream md;
  md << "| rule | edges | neighbours per agent | Jaccard with " << summary[0].rule << " |";
  for (size_t m = 0; m < modes; ++m) md << " mode " << m + 1 << " |";
  if (scored) md << " ADE/FDE per ped. | ADE/FDE joint | ADE/FDE K=1 |";
  md << "\n|---|---|---|---|";
  for (size_t m = 0; m < modes; ++m) md << "---|";
  if (scored) md << "---|---|---|";
  md << "\n";
  char buf[128];
  for (size_t i = 0; i < summary.size(); ++i) {
    const RuleSummary& r = summary[i];
    std::snprintf(buf, sizeof buf, "| %s | %ld | %.2f | %.3f |", r.rule.c_str(), r.edges, r.neighbors_per_agent,
                  r.jaccard_with_first);
    md << buf;
    long total = 0;
    for (long c : r.mode_counts) total += c;
    for (long c : r.mode_counts) {
      std::snprintf(buf, sizeof buf, " %.1f%% |", total ? 100.0 * c / total : 0.0);
      md << buf;
    }
    if (scored) {
      const Metrics& m = accuracy[i].metrics;
      std::snprintf(buf, sizeof buf, " %.3f/%.3f | %.3f/%.3f | %.3f/%.3f |", m.ade_ped, m.fde_ped, m.ade_joint,
                    m.fde_joint, m.ade_k1, m.fde_k1);
      md << buf;
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace modescope
