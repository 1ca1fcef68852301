#pragma once
// The statistics of a modes table on all edges beside those on the edges that matter: edges whose
// own effect on the agent's forecast (ModeRow::effect_m) is at least a threshold (docs/MODES.md,
// "Does the edge matter?"). Edges without an effect (no full window) are counted apart and are in
// neither "matter" nor "does nothing".
#include <string>

#include "analysis/mode_stats.h"

namespace modescope {

// Refuses a threshold that is not a distance (negative, NaN, infinite), naming --min-effect: the
// one check of every command that takes it.
void CheckMinEffect(double min_effect_m);

struct EdgeEffectCounts {
  double min_effect_m = 0.05;
  long matter = 0, nothing = 0, unknown = 0;
  void Add(double effect_m);  // NaN: unknown
  bool Matters(double effect_m) const { return effect_m >= min_effect_m; }  // false for NaN
};

// Markdown: the counts, then per mode its edges and label, its share of each scenario and each
// TrajNet++ type, the share of its steps that keep the mode, and the mean change of distance at
// each shift, every cell "all edges / edges that matter".
std::string SideBySideMarkdown(const ModeStats& all, const ModeStats& matter, const EdgeEffectCounts& counts);

}  // namespace modescope
