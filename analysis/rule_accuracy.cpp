#include "analysis/rule_accuracy.h"

namespace modescope {

std::vector<RuleAccuracy> AccuracyUnderRules(const Predictor& model, const std::vector<Window>& windows,
                                             const std::vector<Neighborhood>& rules, int k, uint64_t seed,
                                             const Metrics* own_rule) {
  const Neighborhood& own = model.Options().neighborhood;
  std::vector<RuleAccuracy> out;
  for (const Neighborhood& rule : rules) {
    const bool native = rule == own;
    if (native && own_rule) {
      out.push_back({rule.ToString(), *own_rule});
      continue;
    }
    EdgeRule edges;
    if (!native) edges = [&rule](const std::vector<Eigen::Vector2d>& pos) { return NeighborPairs(rule, pos); };
    out.push_back({rule.ToString(), Evaluate(model, windows, k, seed, 64, edges)});
  }
  return out;
}

}  // namespace modescope
