#include "model/evaluate.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>

#include "base/user_error.h"

namespace modescope {

namespace {

// Evaluate's chunks: at most `batch` windows and about kPairBudget candidate edges over the K
// copies (crowded windows, univ: up to 75 agents, would otherwise need gigabytes per step).
// Calls chunk(windows, first index) for each.
void ForEachChunk(const std::vector<Window>& windows, int k, int batch,
                  const std::function<void(const std::vector<const Window*>&, size_t)>& chunk) {
  constexpr long kPairBudget = 400000;
  for (size_t i = 0; i < windows.size();) {
    std::vector<const Window*> part;
    long pairs = 0;
    size_t j = i;
    for (; j < windows.size() && static_cast<int>(part.size()) < batch; ++j) {
      const long a = windows[j].NumAgents();
      if (!part.empty() && pairs + a * (a - 1) * k > kPairBudget) break;
      pairs += a * (a - 1) * k;
      part.push_back(&windows[j]);
    }
    chunk(part, i);
    i = j;
  }
}

}  // namespace

SingleForecastMetrics EvaluateSingleForecasts(const Predictor& model, const std::vector<Window>& windows, int k,
                                              uint64_t seed, int batch, const CollisionOptions& collisions) {
  const int obs = model.Options().window.obs_steps, pred = model.Options().window.pred_steps;
  constexpr size_t n = sizeof(kSingleForecasts) / sizeof(kSingleForecasts[0]);
  std::vector<const Window*> all;
  std::vector<Futures> futures;
  std::vector<std::vector<std::vector<float>>> forecasts(n);
  ForEachChunk(windows, k, batch, [&](const std::vector<const Window*>& chunk, size_t i) {
    // The same draws as Evaluate's (seed + i), with the default's point rollout; the other fed-back
    // rollout (mode or mixture-mean) draws nothing, so one K = 1 call gives it.
    const auto sampled = model.Sample(chunk, k, seed + i, {}, kDefaultSingleForecast);
    const SingleForecast other_fed = kDefaultSingleForecast == SingleForecast::kMode ? SingleForecast::kMixtureMean
                                                                                      : SingleForecast::kMode;
    const auto fed_other = model.Sample(chunk, 1, seed + i, {}, other_fed);
    for (size_t c = 0; c < chunk.size(); ++c) {
      all.push_back(chunk[c]);
      futures.push_back(sampled[c]);
      for (size_t s = 0; s < n; ++s) {
        const SingleForecast single = kSingleForecasts[s];
        forecasts[s].push_back(single == kDefaultSingleForecast ? sampled[c].most_likely_m
                               : single == other_fed            ? fed_other[c].most_likely_m
                                                                : SingleForecastFromSamples(sampled[c], single));
      }
    }
  });
  SingleForecastMetrics out;
  out.best_of_k = ScoreFutures(all, futures, obs);
  out.collisions = ScoreCollisions(all, futures, obs, collisions);
  for (size_t s = 0; s < n; ++s) out.single.push_back(ScorePoint(all, forecasts[s], obs, pred));
  return out;
}

std::vector<Futures> SampleWindows(const Predictor& model, const std::vector<Window>& windows, int k, uint64_t seed,
                                   int batch, SingleForecast single, const EdgeRule& edge_rule) {
  std::vector<Futures> futures;
  ForEachChunk(windows, k, batch, [&](const std::vector<const Window*>& chunk, size_t i) {
    auto f = model.Sample(chunk, k, seed + i, edge_rule, single);  // Evaluate's seed of the chunk
    futures.insert(futures.end(), std::make_move_iterator(f.begin()), std::make_move_iterator(f.end()));
  });
  return futures;
}

EdgeRule NoEdges() {
  return [](const std::vector<Eigen::Vector2d>&) { return std::vector<std::pair<int, int>>{}; };
}

Metrics Evaluate(const Predictor& model, const std::vector<Window>& windows, int k, uint64_t seed, int batch,
                 const EdgeRule& edge_rule, SingleForecast single) {
  return MeansOf(EvaluatePart(model, windows, k, seed, 0, 1, batch, edge_rule, single));
}

Metrics EvaluatePart(const Predictor& model, const std::vector<Window>& windows, int k, uint64_t seed, int part,
                     int parts, int batch, const EdgeRule& edge_rule, SingleForecast single) {
  CheckUser(parts >= 1 && part >= 0 && part < parts, "EvaluatePart: part " + std::to_string(part) + " of " +
                                                          std::to_string(parts) + " does not exist");
  std::vector<const Window*> all;
  std::vector<Futures> futures;
  int chunk_no = 0;
  ForEachChunk(windows, k, batch, [&](const std::vector<const Window*>& chunk, size_t i) {
    if (chunk_no++ % parts != part) return;
    // Each chunk its own seed stream, so results do not depend on what ran before (or elsewhere).
    auto f = model.Sample(chunk, k, seed + i, edge_rule, single);
    all.insert(all.end(), chunk.begin(), chunk.end());
    futures.insert(futures.end(), std::make_move_iterator(f.begin()), std::make_move_iterator(f.end()));
  });
  return SumsOfFutures(all, futures, model.Options().window.obs_steps);
}

}  // namespace modescope
