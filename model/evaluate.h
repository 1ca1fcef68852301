#pragma once
// ADE / FDE of predicted futures against a window's ground truth, best-of-K
// in both conventions (docs/RESULTS.md, "Table 1": per pedestrian and joint per window).
#include <vector>

#include "model/collisions.h"
#include "model/predictor.h"
#include "model/window.h"

namespace modescope {

struct Metrics {
  int k = 0;
  long windows = 0, agents = 0;
  // Per pedestrian (Social-STGCNN): min over samples for each pedestrian, then the mean.
  double ade_ped = 0, fde_ped = 0;
  // Joint per window (Social GAN): the one sample with the smallest summed error per window.
  double ade_joint = 0, fde_joint = 0;
  // The single forecast (Futures::most_likely_m, made as Evaluate's `single` says).
  double ade_k1 = 0, fde_k1 = 0;
};

// Scores futures[w] against windows[w]'s steps obs_steps.. (metres).
Metrics ScoreFutures(const std::vector<const Window*>& windows, const std::vector<Futures>& futures, int obs_steps);
// The same before the means: the six errors summed over agents (per window for the joint ones);
// the sums of disjoint sets of windows add up to their union's. MeansOf divides by the agents.
Metrics SumsOfFutures(const std::vector<const Window*>& windows, const std::vector<Futures>& futures, int obs_steps);
Metrics MeansOf(Metrics sums);

// One agent's errors in one window: its best of the K samples (ADE and FDE each) and its single forecast's.
struct AgentErrors {
  double min_ade = 0, min_fde = 0, ade_k1 = 0, fde_k1 = 0;
};
// The errors of every agent of one window, in its agents' order (SumsOfFutures' terms).
std::vector<AgentErrors> AgentErrorsOf(const Window& w, const Futures& f, int obs_steps);

// ADE/FDE (per agent, averaged) of one forecast per agent, [agent][step][xy] per window.
struct PointMetrics {
  double ade = 0, fde = 0;
};
PointMetrics ScorePoint(const std::vector<const Window*>& windows, const std::vector<std::vector<float>>& forecasts,
                        int obs_steps, int pred_steps);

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
