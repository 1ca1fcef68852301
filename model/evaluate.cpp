#include "model/evaluate.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>

#include "base/user_error.h"

namespace modescope {

Metrics SumsOfFutures(const std::vector<const Window*>& windows, const std::vector<Futures>& futures, int obs_steps) {
  CheckUser(windows.size() == futures.size(), "ScoreFutures: one set of futures per window expected");
  Metrics m;
  m.k = futures.empty() ? 0 : futures[0].k;
  for (size_t wi = 0; wi < windows.size(); ++wi) {
    const Window& w = *windows[wi];
    const Futures& f = futures[wi];
    CheckUser(f.agents == w.NumAgents() && obs_steps + f.pred_steps <= w.num_steps,
              "ScoreFutures: futures do not match window " + std::to_string(wi));
    auto err = [&](auto&& pos_at, int a, int t) {
      const double dx = pos_at(a, t, 0) - w.Pos(a, obs_steps + t, 0);
      const double dy = pos_at(a, t, 1) - w.Pos(a, obs_steps + t, 1);
      return std::sqrt(dx * dx + dy * dy);
    };
    std::vector<double> ade(static_cast<size_t>(f.k) * f.agents), fde(ade.size());
    for (int s = 0; s < f.k; ++s) {
      auto at = [&](int a, int t, int xy) { return f.At(s, a, t, xy); };
      for (int a = 0; a < f.agents; ++a) {
        double sum = 0;
        for (int t = 0; t < f.pred_steps; ++t) sum += err(at, a, t);
        ade[s * f.agents + a] = sum / f.pred_steps;
        fde[s * f.agents + a] = err(at, a, f.pred_steps - 1);
      }
    }
    std::vector<double> win_ade(f.k, 0.0), win_fde(f.k, 0.0);
    for (int a = 0; a < f.agents; ++a) {
      double best_ade = std::numeric_limits<double>::infinity(), best_fde = best_ade;
      for (int s = 0; s < f.k; ++s) {
        best_ade = std::min(best_ade, ade[s * f.agents + a]);
        best_fde = std::min(best_fde, fde[s * f.agents + a]);
        win_ade[s] += ade[s * f.agents + a];
        win_fde[s] += fde[s * f.agents + a];
      }
      m.ade_ped += best_ade;
      m.fde_ped += best_fde;
      auto ml = [&](int ag, int t, int xy) { return f.MostLikely(ag, t, xy); };
      double sum = 0;
      for (int t = 0; t < f.pred_steps; ++t) sum += err(ml, a, t);
      m.ade_k1 += sum / f.pred_steps;
      m.fde_k1 += err(ml, a, f.pred_steps - 1);
    }
    m.ade_joint += *std::min_element(win_ade.begin(), win_ade.end());
    m.fde_joint += *std::min_element(win_fde.begin(), win_fde.end());
    m.agents += f.agents;
    ++m.windows;
  }
  return m;
}

std::vector<AgentErrors> AgentErrorsOf(const Window& w, const Futures& f, int obs_steps) {
  CheckUser(f.agents == w.NumAgents() && obs_steps + f.pred_steps <= w.num_steps,
            "AgentErrorsOf: futures do not match the window");
  auto dist = [&](float x, float y, int a, int t) {
    const double dx = x - w.Pos(a, obs_steps + t, 0), dy = y - w.Pos(a, obs_steps + t, 1);
    return std::sqrt(dx * dx + dy * dy);
  };
  std::vector<AgentErrors> out(f.agents);
  for (int a = 0; a < f.agents; ++a) {
    AgentErrors& e = out[a];
    e.min_ade = e.min_fde = std::numeric_limits<double>::infinity();
    for (int s = 0; s < f.k; ++s) {
      double sum = 0;
      for (int t = 0; t < f.pred_steps; ++t) sum += dist(f.At(s, a, t, 0), f.At(s, a, t, 1), a, t);
      e.min_ade = std::min(e.min_ade, sum / f.pred_steps);
      e.min_fde = std::min(e.min_fde, dist(f.At(s, a, f.pred_steps - 1, 0), f.At(s, a, f.pred_steps - 1, 1), a,
                                           f.pred_steps - 1));
    }
    double sum = 0;
    for (int t = 0; t < f.pred_steps; ++t) sum += dist(f.MostLikely(a, t, 0), f.MostLikely(a, t, 1), a, t);
    e.ade_k1 = sum / f.pred_steps;
    e.fde_k1 = dist(f.MostLikely(a, f.pred_steps - 1, 0), f.MostLikely(a, f.pred_steps - 1, 1), a, f.pred_steps - 1);
  }
  return out;
}

Metrics ScoreFutures(const std::vector<const Window*>& windows, const std::vector<Futures>& futures, int obs_steps) {
  return MeansOf(SumsOfFutures(windows, futures, obs_steps));
}

Metrics MeansOf(Metrics sums) {
  if (sums.agents > 0) {
    for (double* v : {&sums.ade_ped, &sums.fde_ped, &sums.ade_joint, &sums.fde_joint, &sums.ade_k1, &sums.fde_k1})
      *v /= sums.agents;
  }
  return sums;
}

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

PointMetrics ScorePoint(const std::vector<const Window*>& windows, const std::vector<std::vector<float>>& forecasts,
                        int obs_steps, int pred_steps) {
  CheckUser(windows.size() == forecasts.size(), "ScorePoint: one forecast per window expected");
  PointMetrics m;
  long agents = 0;
  for (size_t wi = 0; wi < windows.size(); ++wi) {
    const Window& w = *windows[wi];
    const std::vector<float>& f = forecasts[wi];
    CheckUser(f.size() == static_cast<size_t>(w.NumAgents()) * pred_steps * 2, "ScorePoint: forecast size mismatch");
    for (int a = 0; a < w.NumAgents(); ++a) {
      double sum = 0, last = 0;
      for (int t = 0; t < pred_steps; ++t) {
        const size_t at = (static_cast<size_t>(a) * pred_steps + t) * 2;
        last = std::hypot(f[at] - w.Pos(a, obs_steps + t, 0), f[at + 1] - w.Pos(a, obs_steps + t, 1));
        sum += last;
      }
      m.ade += sum / pred_steps;
      m.fde += last;
      ++agents;
    }
  }
  if (agents > 0) {
    m.ade /= agents;
    m.fde /= agents;
  }
  return m;
}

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
