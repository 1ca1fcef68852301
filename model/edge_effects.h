#pragma once
// What one agent-neighbour edge does to the agent's forecast, the model's own answer
// (docs/MODEL.md, "What a mode does to the forecast"): the agent's single forecast with
// the edge held in each mode, with the neighbour left out, and as the model has it.
#include <vector>

#include "model/predictor.h"
#include "model/data/window.h"

namespace modescope {

struct EdgeEffect {
  int agent = 0, neighbor = 0;  // indices into the window's agents
  int mode = 0;                 // the model's own mode of the edge at the last observed step (reported, 0-based)
  // The agent's single forecast [step][xy] (metres, the default single forecast: the mixture's mean fed
  // back), one per counterfactual: [g] the edge in reported mode g at every step where the model's
  // rule has it, g = 0..G-1; [G] the neighbour left out of the agent's edges at every step; [G + 1]
  // every edge as the model has it (equal to Predictor::Sample's single forecast).
  std::vector<std::vector<float>> forecast_m;
};

// Every edge (agent, neighbour) the model's rule gives at each window's last observed step, in the
// rule's pair order (agent, then neighbour). Only the agent's forecast is re-run: the other agents
// keep the positions of the model's own joint single forecast, and the agent's other edges keep the
// model's modes (recomputed from its own new positions). Deterministic. A model without discrete
// modes (v4, v5, lstm) throws UserError.
std::vector<std::vector<EdgeEffect>> EdgeEffects(const Predictor& model, const std::vector<const Window*>& windows);

// The counterfactuals of EdgeEffect::forecast_m: G modes, then these two.
inline int LeftOutIndex(int modes) { return modes; }
inline int AsModelledIndex(int modes) { return modes + 1; }

}  // namespace modescope
