#include "analysis/mode_order.h"

#include <algorithm>
#include <numeric>

#include "analysis/frame_modes.h"
#include "analysis/mode_effects.h"
#include "analysis/relation.h"
#include "model/edge_effects.h"

namespace modescope {

std::vector<int> CanonicalModeOrder(const std::vector<std::array<long, 5>>& scenario) {
  const int g = static_cast<int>(scenario.size());
  std::vector<double> per_mode(g, 0);
  std::array<double, 5> per_scenario{};
  double total = 0;
  for (int m = 0; m < g; ++m) {
    for (int s = 0; s < 5; ++s) {
      per_mode[m] += scenario[m][s];
      per_scenario[s] += scenario[m][s];
      total += scenario[m][s];
    }
  }
  auto lift = [&](int m, int s) {
    if (per_scenario[s] == 0 || per_mode[m] == 0) return 0.0;
    return (scenario[m][s] / per_scenario[s]) / (per_mode[m] / total);
  };
  std::vector<int> rest(g);
  std::iota(rest.begin(), rest.end(), 0);
  // Takes the mode of `rest` with the largest lift in scenario s (the lowest number on ties).
  auto take_most_concentrated = [&](int s) {
    auto best = rest.begin();
    for (auto it = rest.begin(); it != rest.end(); ++it) {
      if (lift(*it, s) > lift(*best, s)) best = it;
    }
    const int m = *best;
    rest.erase(best);
    return m;
  };
  std::vector<int> tail;  // filled from the last mode backwards
  if (g >= 1) tail.push_back(take_most_concentrated(0));
  if (g >= 2) tail.push_back(take_most_concentrated(1));
  std::stable_sort(rest.begin(), rest.end(), [&](int a, int b) { return per_mode[a] > per_mode[b]; });
  std::vector<int> order = rest;
  order.insert(order.end(), tail.rbegin(), tail.rend());
  return order;
}

std::vector<int> NullFirstModeOrder(int null_mode, const std::vector<double>& mean_effect_m,
                                    const std::vector<long>& edges) {
  const int g = static_cast<int>(mean_effect_m.size());
  std::vector<int> rest;
  for (int m = 0; m < g; ++m)
    if (m != null_mode) rest.push_back(m);
  std::stable_sort(rest.begin(), rest.end(), [&](int a, int b) {
    if ((edges[a] > 0) != (edges[b] > 0)) return edges[a] == 0;
    return edges[a] > 0 && mean_effect_m[a] < mean_effect_m[b];
  });
  std::vector<int> order{null_mode};
  order.insert(order.end(), rest.begin(), rest.end());
  return order;
}

void AddEffectsPerMode(const Predictor& model, const Scene& scene, int stride, std::vector<double>& sum_m,
                       std::vector<long>& edges) {
  const ModelOptions& mo = model.Options();
  const std::vector<Window> windows = BuildWindows(scene, mo.window);
  std::vector<const Window*> ptrs;
  for (const Window& w : windows)
    if (w.start_step % stride == 0) ptrs.push_back(&w);
  for (const auto& window_effects : EdgeEffects(model, ptrs)) {
    for (const EdgeEffect& e : window_effects) {
      sum_m[e.mode] += FinalEffectOf(e.forecast_m[AsModelledIndex(mo.modes)], e.forecast_m[LeftOutIndex(mo.modes)]);
      ++edges[e.mode];
    }
  }
}

ModeOrderMeasures MeasureModeOrder(const Predictor& model, const std::vector<std::string>& files, int stride,
                                   const std::function<void(size_t, const std::string&, long)>& on_file) {
  const ModelOptions& mo = model.Options();
  const int g = mo.modes;
  ModeOrderMeasures m;
  m.scenario.assign(g, std::array<long, 5>{});
  m.by_effect = mo.null_mode;
  std::vector<double> effect_sum(g, 0.0);
  m.effect_edges.assign(g, 0);
  for (size_t i = 0; i < files.size(); ++i) {
    const Scene scene = LoadScene(files[i]);
    long here = 0;
    for (int step = 0; step < scene.num_steps; step += stride) {
      if (scene.present[step].size() < 2) continue;
      const FrameModes fm = ModesAtStep(model, scene, step);
      for (const EdgeMode& e : fm.edges) {
        const Relation r = Relate(fm.pos_m[e.agent], fm.offset_m[e.agent], fm.pos_m[e.neighbor], fm.offset_m[e.neighbor],
                                  scene.options.step_s);
        ++m.scenario[e.mode][static_cast<int>(r.scenario)];
        ++here;
      }
    }
    if (m.by_effect) AddEffectsPerMode(model, scene, stride, effect_sum, m.effect_edges);
    m.edges += here;
    if (on_file) on_file(i, scene.name, here);
  }
  m.mean_effect_m.assign(g, 0.0);
  for (int k = 0; k < g; ++k) m.mean_effect_m[k] = m.effect_edges[k] > 0 ? effect_sum[k] / m.effect_edges[k] : 0.0;
  int null_reported = -1;
  for (int k = 0; m.by_effect && k < g; ++k)
    if (mo.NetworkMode(k) == mo.NullNetworkMode()) null_reported = k;
  m.new_to_old = m.by_effect ? NullFirstModeOrder(null_reported, m.mean_effect_m, m.effect_edges)
                             : CanonicalModeOrder(m.scenario);
  return m;
}

std::vector<int> ComposeModeOrder(const std::vector<int>& stored, const std::vector<int>& new_to_old) {
  std::vector<int> order(new_to_old.size());
  for (size_t k = 0; k < new_to_old.size(); ++k) order[k] = stored.empty() ? new_to_old[k] : stored[new_to_old[k]];
  return order;
}

}  // namespace modescope
