#pragma once
// The per-edge modes table: one row per (step, agent, neighbour) of a scene,
// with the mode distribution and the relation indicators.
#include <functional>
#include <string>
#include <vector>

#include "analysis/frame_modes.h"
#include "analysis/neighborhood.h"
#include "analysis/relation.h"
#include "model/predictor.h"
#include "model/scene.h"

namespace modescope {

struct ModeRow {
  std::string scene;
  int frame = 0;
  int step = 0;
  int agent = 0;     // pedestrian ids
  int neighbor = 0;
  std::vector<float> probs;
  int mode = 0;      // 0-based; written 1-based
  Relation rel;
  int interaction = -1;  // InteractionType of the edge's TrajNet++ window; -1: no full window at this step
};

// Calls `row` for every edge of every step of `scene`, steps in order.
void ForEachModeRow(const Predictor& model, const Scene& scene, const Neighborhood* rule,
                    const RelationOptions& relation, const std::function<void(const ModeRow&)>& row);

// The same with the modes of each step from `modes_at` (a model's, or the reference partition's).
void ForEachModeRow(const Scene& scene, const std::function<FrameModes(int step)>& modes_at,
                    const RelationOptions& relation, const std::function<void(const ModeRow&)>& row);

std::string ModeCsvHeader(int modes);  // the last column, interaction, is absent in tables before it existed
std::string ToCsv(const ModeRow& r);
std::string ToJsonLine(const ModeRow& r);

// Parses a line of our own CSV (after the header); throws UserError naming file and line.
ModeRow ParseModeCsv(const std::string& line, int modes, const std::string& where);

}  // namespace modescope
