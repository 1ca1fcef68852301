#pragma once
// One mode order for every model (docs/MODEL.md, "Mode order"): the paper's
// convention read off the scenario table of a split. The last mode is the one
// most concentrated in scenario A (close, head-on), the one before it, of the
// rest, the most concentrated in B (close, same direction); the others keep
// the order of their share of all edges, largest first. "Concentrated" is the
// lift P(mode | scenario) / P(mode). For G = 3 that is the paper's mode 3 = A,
// mode 2 = B, mode 1 = the most even.
#include <array>
#include <functional>
#include <string>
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

// What order-modes measures on a split, per reported mode: its edges per scenario (A, B, C, D, none) at
// every --stride-th step, and with a null mode the mean own effect of its edges at the last observed step
// of every stride-th window.
struct ModeOrderMeasures {
  std::vector<std::array<long, 5>> scenario;
  long edges = 0;
  bool by_effect = false;  // the model has a null mode: the order is read from the effects
  std::vector<double> mean_effect_m;
  std::vector<long> effect_edges;
  // new_to_old (CanonicalModeOrder's convention): by the scenarios, or the null mode first and the others
  // by mean effect (NullFirstModeOrder).
  std::vector<int> new_to_old;
};

// Measures `files` (on_file after each, with its index, name and edge count) and reads the order off.
ModeOrderMeasures MeasureModeOrder(const Predictor& model, const std::vector<std::string>& files, int stride,
                                   const std::function<void(size_t, const std::string&, long)>& on_file = {});

// Composes a checkpoint's stored order (network mode of each reported mode;
// empty: identity) with a reordering of its reported modes.
std::vector<int> ComposeModeOrder(const std::vector<int>& stored, const std::vector<int>& new_to_old);

}  // namespace modescope
