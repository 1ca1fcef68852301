#pragma once
// ADE/FDE of a model whose rollouts take their edges from each neighbourhood
// rule in turn (issue 5): the model was trained with its own rule, so this
// asks how much its predictions depend on who counts as a neighbour.
#include <string>
#include <vector>

#include "analysis/neighborhood.h"
#include "model/evaluate.h"
#include "model/predictor.h"
#include "model/data/window.h"

namespace modescope {

struct RuleAccuracy {
  std::string rule;
  Metrics metrics;
};

// One entry per rule, every rule on the same windows, K and seed. The model's
// own rule runs natively; any other goes through Predictor's EdgeRule. A caller
// that already has Evaluate(model, windows, k, seed) passes it as `own_rule`, so
// the model's rule is not sampled twice.
std::vector<RuleAccuracy> AccuracyUnderRules(const Predictor& model, const std::vector<Window>& windows,
                                             const std::vector<Neighborhood>& rules, int k, uint64_t seed,
                                             const Metrics* own_rule = nullptr);

}  // namespace modescope
