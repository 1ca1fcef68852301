#pragma once
// Several models' modes on the same edges: the first model's neighbourhood rule
// (or the one given) picks the edges at every step, and every model labels
// those same edges, so that their labellings can be compared edge by edge.
#include <functional>
#include <string>
#include <vector>

#include "analysis/neighborhood.h"
#include "model/model_options.h"
#include "model/predictor.h"
#include "model/data/scene.h"

namespace modescope {

struct SharedEdgeModes {
  long edges = 0;
  std::vector<std::vector<int>> modes;  // [model (then the reference)][edge], 0-based, in each model's reported order
  // With effects: [model][edge] the edge's own effect on the agent's forecast under that model (the
  // modes table's effect_m; NaN where it has none). Empty without.
  std::vector<std::vector<double>> effect_m;
};

// Throws UserError when a model has no modes (variants v4 and lstm). `rule`
// null: the first model's own rule. `on_scene` sees each scene's name and edge count (progress).
// Each reference partition's labels of the same edges follow the models' as one more labelling.
// `effects`: also each model's own effect of every shared edge (SharedEdgeModes::effect_m).
SharedEdgeModes ModesOnSharedEdges(const std::vector<const Predictor*>& models, const std::vector<std::string>& names,
                                   const std::vector<Scene>& scenes, const Neighborhood* rule,
                                   const std::function<void(const std::string&, long)>& on_scene = {},
                                   const std::vector<ReferencePartition>& references = {}, bool effects = false);

}  // namespace modescope
