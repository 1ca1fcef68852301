#pragma once
// What follows a mode in the data (docs/MODES.md, "What follows a mode"), no model needed to
// read it: for an edge at step t, the agent's true next steps against constant velocity from
// t, in the agent's frame (as analysis/mode_effects.h reads a forecast), and how close the
// neighbour comes. Says whether a mode flags edges after which people actually give way.
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "analysis/cluster_bootstrap.h"
#include "analysis/mode_effects.h"
#include "analysis/mode_table.h"
#include "model/data/scene.h"

namespace modescope {

struct OutcomeParts {
  EffectParts deviation;  // the true future minus constant velocity: final, path, away, along, side
  double closest_m = 0;   // the least distance to the neighbour over the steps both are present (NaN: never)
};

// The outcome of the edge agent -> neighbour (pedestrian ids) at `step` over the next `steps` steps;
// false when the agent lacks the step before (no velocity) or any of the next `steps`.
bool OutcomeOf(const Scene& scene, int step, int agent, int neighbor, int steps, double standing_step_m,
               OutcomeParts* out);

struct OutcomeSummary {
  EffectSummary deviation;
  EffectStat closest_m;
};

struct ModeOutcomes {
  int modes = 0, steps = 12;
  long edges = 0;           // rows with a full future
  long without_future = 0;  // rows left out: the agent's future (or past step) is not in the data
  long tracks = 0;
  std::vector<OutcomeSummary> by_mode;  // [mode], the rows' mode (a consensus mode when the rows have one)
  BootstrapOptions bootstrap;
};

class ModeOutcomesBuilder {
 public:
  ModeOutcomesBuilder(int modes, const BootstrapOptions& bootstrap, double standing_mps, int steps = 12);
  // The row's scene must be the one given.
  void Add(const Scene& scene, const ModeRow& row);
  ModeOutcomes Finish() const;

 private:
  int modes_, steps_;
  BootstrapOptions bootstrap_;
  double standing_mps_;
  long edges_ = 0, without_ = 0;
  TrackUnits units_;
  ClusterMeans means_;
};

std::string ToJson(const ModeOutcomes& o);
std::string ToMarkdown(const ModeOutcomes& o);

}  // namespace modescope
