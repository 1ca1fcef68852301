#pragma once
// The model's futures sampled and scored (model/data/metrics.h) the way `eval` does: its chunks, its
// seeds, every single forecast from one draw, a part of the pass for the ranks of a training.
#include <vector>

#include "model/data/collisions.h"
#include "model/data/metrics.h"
#include "model/data/window.h"
#include "model/predictor.h"

namespace modescope {

// Every single-forecast option's ADE/FDE, in kSingleForecasts' order, from one draw of K samples per
// window (the draws Evaluate makes with the same k and seed) and the two fed-back rollouts; with
// the best-of-K metrics of the same draws (Evaluate's, its K = 1 column the default single forecast's).
struct SingleForecastMetrics {
  Metrics best_of_k;
  CollisionRates collisions;  // of the same draws, K = 1 the default single forecast
  std::vector<PointMetrics> single;
};
SingleForecastMetrics EvaluateSingleForecasts(const Predictor& model, const std::vector<Window>& windows, int k,
                                              uint64_t seed, int batch = 64, const CollisionOptions& collisions = {});

// Samples K futures of every window (in batches) and scores them.
// With `edge_rule`, the rollouts take their edges from it instead of the model's rule.
// `single` makes the K = 1 column (Predictor::Sample).
Metrics Evaluate(const Predictor& model, const std::vector<Window>& windows, int k, uint64_t seed, int batch = 64,
                 const EdgeRule& edge_rule = {}, SingleForecast single = kDefaultSingleForecast);

// Evaluate's draws of every window, in order: the futures it scores with the same k and seed.
std::vector<Futures> SampleWindows(const Predictor& model, const std::vector<Window>& windows, int k, uint64_t seed,
                                   int batch = 64, SingleForecast single = kDefaultSingleForecast,
                                   const EdgeRule& edge_rule = {});

// The edge rule of no edges: every agent forecast with every neighbour left out (eval --alone).
EdgeRule NoEdges();

// Evaluate's pass shared by `parts` processes (the ranks of a training's validation): this one
// samples every parts-th of Evaluate's chunks from `part` on, with the same seeds, and returns
// their sums (SumsOfFutures). The parts' sums add up to the whole pass's; MeansOf gives Evaluate's
// metrics, up to the order of the sums.
Metrics EvaluatePart(const Predictor& model, const std::vector<Window>& windows, int k, uint64_t seed, int part,
                     int parts, int batch = 64, const EdgeRule& edge_rule = {},
                     SingleForecast single = kDefaultSingleForecast);

}  // namespace modescope
