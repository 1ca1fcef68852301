#pragma once
// What `modescope stats` writes into its folder (docs/MODES.md): the mode statistics of a modes table or
// of a model (or several: their consensus) on data, with what follows each mode, what each mode does to
// the forecast and the labels by effect (one model), every table again on the edges that matter
// (matter/) and, with a consensus, on the agreed edges (agreed/).
#include <string>
#include <vector>

#include "analysis/mode_stats.h"
#include "analysis/mode_table.h"
#include "analysis/relation.h"
#include "model/data/scene.h"

namespace modescope {

struct StatsJob {
  std::string modes_csv;            // a modes table; or
  std::string data;                 // trajectories, with
  std::vector<std::string> models;  // one checkpoint, or several of one recipe (their consensus)
  ModeSource source;                // the neighbourhood rule, min_effect_m (the models come from `models`)
  SceneOptions scene;
  RelationOptions relation;
  StatsOptions stats;
  double min_agreement = 1;  // with a consensus: the share of runs that must agree for agreed/
  double min_effect_m = 0.05;  // matter/: the edges whose effect_m is at least this (0: none)
  std::string out, format = "png";
  void Check() const;  // UserError naming the option at fault
};

// Computes and writes the folder `job.out` (atomically: all of it or nothing).
void WriteStats(const StatsJob& job);

}  // namespace modescope
