#pragma once
// The report: one self-contained HTML page (figures beside it) gathering the audit,
// accuracy with baselines, mode statistics and charts, the rate check, the mode
// gallery, views of high-interaction frames, the neighbourhood comparison, a video and
// an inspector page of the first scene.
#include <cstdint>
#include <string>
#include <vector>

namespace modescope {

struct ReportOptions {
  std::string model_path;
  std::string test_dir;    // the split reported on (a set's test folder)
  std::string set_name;    // shown in the title
  std::string out;         // the folder; written whole or not at all
  int k = 20;              // samples for ADE/FDE and fans
  int views = 4;           // high-interaction frames shown
  uint64_t seed = 1;
  std::string background;  // "scene": views, gallery and video on the set's shipped camera image
  float dim = 0.3f;
  std::string inspector_page_dir;  // the inspector page's sources (assets/inspector)
  // Runs of one recipe for the section "What the seeds agree on" (analysis/mode_consensus.h):
  // their consensus modes, statistics on the agreed edges and a view; empty: no such section.
  std::vector<std::string> consensus_models;
  // Other predictors' forecasts (predictions files, model/data/predictions/): a row each in the accuracy
  // table, scored on the same windows as the model.
  std::vector<std::string> predictions;
  // Edges whose own effect on the forecast (the modes table's effect_m) is under this many metres:
  // thin and grey in every view, left out of the gallery, and the statistics also on the edges that
  // matter beside all edges. 0: every edge alike.
  double min_effect_m = 0.05;
  void Check() const;      // throws UserError naming the option at fault
};

// Writes OUT/index.html and its figures, tables and video, with a progress line per section.
void WriteReport(const ReportOptions& options);

}  // namespace modescope
