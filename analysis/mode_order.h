#pragma once
// One mode order for every model (docs/MODEL.md, "Mode order"): the paper's
// convention read off the scenario table of a split. The last mode is the one
// most concentrated in scenario A (close, head-on), the one before it, of the
// rest, the most concentrated in B (close, same direction); the others keep
// the order of their share of all edges, largest first. "Concentrated" is the
// lift P(mode | scenario) / P(mode). For G = 3 that is the paper's mode 3 = A,
// mode 2 = B, mode 1 = the most even.
#include <array>
#include <vector>

#include "model/predictor.h"
#include "model/data/scene.h"

namespace modescope {

// scenario[m][s]: edges of reported mode m in scenario s (A, B, C, D, none).
// Returns new_to_old: the new mode k is the reported mode new_to_old[k].
std::vector<int> CanonicalModeOrder(const std::vector<std::array<long, 5>>& scenario);

// With a null mode (ModelOptions::null_mode; docs/MODEL.md, "The null mode"): the null mode (reported
// mode `null_mode`) first, the others by their edges' mean effect as modelled, smallest first, so that
// the last mode moves the forecast most (modes without a measured edge right after the null mode).
std::vector<int> NullFirstModeOrder(int null_mode, const std::vector<double>& mean_effect_m,
                                    const std::vector<long>& edges);

// Sums, per reported mode, of the own effect (the modes table's effect_m) of every edge at the last
// observed step of the scene's windows that start at a multiple of `stride`; and their counts.
void AddEffectsPerMode(const Predictor& model, const Scene& scene, int stride, std::vector<double>& sum_m,
                       std::vector<long>& edges);

// Composes a checkpoint's stored order (network mode of each reported mode;
// empty: identity) with a reordering of its reported modes.
std::vector<int> ComposeModeOrder(const std::vector<int>& stored, const std::vector<int>& new_to_old);

}  // namespace modescope
