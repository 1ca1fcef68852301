#include "analysis/frame_modes.h"

#include <algorithm>

namespace modescope {

int FrameModes::IndexOf(int ped_id) const {
  auto it = std::lower_bound(ped_ids.begin(), ped_ids.end(), ped_id);
  return it != ped_ids.end() && *it == ped_id ? static_cast<int>(it - ped_ids.begin()) : -1;
}

FrameModes PedestriansAtStep(const Scene& scene, int step) {
  FrameModes f;
  f.step = step;
  f.frame = scene.FrameOfStep(step);
  if (step < 0 || step >= scene.num_steps) return f;
  for (const Presence& p : scene.present[step]) {
    const Track& t = scene.tracks[p.track];
    f.ped_ids.push_back(t.ped_id);
    f.pos_m.push_back(t.pos_m[p.index]);
    f.offset_m.push_back(t.offset_m[p.index]);
  }
  return f;
}

FrameModes ModesAtStep(const Predictor& model, const Scene& scene, int step, const Neighborhood* rule) {
  FrameModes f = PedestriansAtStep(scene, step);
  if (step < 0 || step >= scene.num_steps) return f;
  if (!rule) {
    f.edges = model.EdgeModes(f.pos_m, f.offset_m);
  } else if (rule->IsModelRule()) {
    f.edges = model.EdgeModes(f.pos_m, f.offset_m, rule);
  } else {
    f.edges = model.EdgeModesOnPairs(f.pos_m, f.offset_m, NeighborPairs(*rule, f.pos_m));
  }
  return f;
}

}  // namespace modescope
