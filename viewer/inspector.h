#pragma once
// The inspector (`inspect`): a page that opens from disk in any current browser, with no
// network and no server, to scrub through a scene, click a pedestrian and read every
// edge's mode. The numbers are the tool's own, computed here once and written as data
// (data.js beside index.html); the page (assets/inspector/) only draws them.
#include <cstdint>
#include <string>
#include <vector>

#include "model/predictor.h"

namespace modescope {

struct InspectorOptions {
  std::string data;                    // one trajectory file: the scene
  std::string model_path;
  // Other runs of the model's recipe: each edge in its consensus mode with the share of runs that
  // agree (analysis/mode_consensus.h); edges below min_agreement are drawn thin and grey.
  std::vector<std::string> other_models;
  double min_agreement = 1;
  std::string background, homography;  // as the views: "scene", or an IMAGE with its homography
  float dim = 0.3f;
  int width = 1280, height = 720;      // the view; with a background its width follows the photo
  int k = 20;                          // sampled futures of each window
  uint64_t seed = 1;
  SingleForecast single = kDefaultSingleForecast;
  // What each edge does to its agent's forecast (analysis/mode_effects.h), at every window's last
  // observed step: a line of the edge's tooltip, and each mode's label by effect in the legend.
  bool effects = false;
  // Each edge's own effect (the modes table's effect_m) is always written for a model with discrete
  // modes; the page draws the edges under this many metres thin and grey ("does nothing") until the
  // reader moves its slider or shows every edge. 0: every edge as its mode.
  double min_effect_m = 0.05;
  // Other predictors' forecasts (predictions files, model/data/predictions/): a fan each beside the
  // model's, toggled by name on the page.
  std::vector<std::string> predictions;
  std::string out;                     // the folder, written whole
  std::string page_dir;                // the page's sources (assets/inspector)
};

struct InspectorSummary {
  long frames = 0, edges = 0, windows = 0;
  long bytes = 0;  // the folder's size
};

// Writes OUT/index.html, inspect.js, inspect.css, data.js and, with a background, its image.
// `progress` sees (done, total) steps.
InspectorSummary WriteInspector(const InspectorOptions& options, const std::function<void(int, int)>& progress = {});

}  // namespace modescope
