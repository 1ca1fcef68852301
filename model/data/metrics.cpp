#include "model/data/metrics.h"

#include <algorithm>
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

}  // namespace modescope
