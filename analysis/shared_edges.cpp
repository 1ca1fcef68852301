#include "analysis/shared_edges.h"

#include "analysis/mode_effects.h"

#include "analysis/frame_modes.h"
#include "analysis/reference_partition.h"
#include "base/user_error.h"

namespace modescope {

SharedEdgeModes ModesOnSharedEdges(const std::vector<const Predictor*>& models, const std::vector<std::string>& names,
                                   const std::vector<Scene>& scenes, const Neighborhood* rule,
                                   const std::function<void(const std::string&, long)>& on_scene,
                                   const std::vector<ReferencePartition>& references, bool effects) {
  for (size_t i = 0; i < models.size(); ++i) {
    CheckUser(models[i]->Options().UsesModes(),
              names[i] + ": variant " + Name(models[i]->Options().variant) + " has no interaction modes");
  }
  SharedEdgeModes out;
  out.modes.resize(models.size() + references.size());
  if (effects) out.effect_m.resize(models.size());
  for (const Scene& scene : scenes) {
    long here = 0;
    std::vector<OwnEffects> own;
    if (effects)
      for (const Predictor* m : models) own.push_back(OwnEffectsOfScene(*m, scene));
    for (int step = 0; step < scene.num_steps; ++step) {
      if (scene.present[step].size() < 2) continue;
      const FrameModes fm = ModesAtStep(*models[0], scene, step, rule);
      if (fm.edges.empty()) continue;
      std::vector<std::pair<int, int>> pairs;
      for (const EdgeMode& e : fm.edges) {
        pairs.push_back({e.agent, e.neighbor});
        out.modes[0].push_back(e.mode);
      }
      for (size_t i = 1; i < models.size(); ++i) {
        const auto other = models[i]->EdgeModesOnPairs(fm.pos_m, fm.offset_m, pairs);
        for (const EdgeMode& e : other) out.modes[i].push_back(e.mode);
      }
      for (size_t i = 0; i < own.size(); ++i)
        for (const auto& [a, n] : pairs) out.effect_m[i].push_back(own[i].At(step, fm.ped_ids[a], fm.ped_ids[n]));
      for (size_t r = 0; r < references.size(); ++r)
        for (const auto& [a, n] : pairs) out.modes[models.size() + r].push_back(ReferenceLabel(references[r], fm, a, n));
      here += static_cast<long>(pairs.size());
    }
    out.edges += here;
    if (on_scene) on_scene(scene.name, here);
  }
  return out;
}

}  // namespace modescope
