#pragma once
// The per-edge modes of one step of a scene: every present pedestrian, and
// every edge of the model's neighbourhood rule with its mode distribution.
#include <vector>

#include "model/predictor.h"
#include "analysis/neighborhood.h"
#include "model/data/scene.h"

namespace modescope {

struct FrameModes {
  int step = 0;
  int frame = 0;
  std::vector<int> ped_ids;               // present at the step, ascending
  std::vector<Eigen::Vector2d> pos_m;     // per present pedestrian
  std::vector<Eigen::Vector2d> offset_m;  // displacement since the previous step
  std::vector<EdgeMode> edges;            // agent / neighbor index into ped_ids

  // Index of a pedestrian id in ped_ids, or -1.
  int IndexOf(int ped_id) const;
};

// The pedestrians present at a step, without edges.
FrameModes PedestriansAtStep(const Scene& scene, int step);

// `rule` overrides the model's neighbourhood rule when given.
FrameModes ModesAtStep(const Predictor& model, const Scene& scene, int step, const Neighborhood* rule = nullptr);

}  // namespace modescope
