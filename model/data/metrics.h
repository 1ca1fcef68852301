#pragma once
// ADE / FDE of predicted futures against a window's ground truth, best-of-K in both conventions
// (docs/RESULTS.md, "Table 1": per pedestrian and joint per window), and of one forecast per agent.
// No LibTorch: any predictor's futures (model/data/futures.h) are scored here.
#include <vector>

#include "model/data/futures.h"
#include "model/data/window.h"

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

}  // namespace modescope
