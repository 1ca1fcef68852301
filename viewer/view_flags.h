#pragma once
// What `render`, `video` and `sheet` share: their flags, and the scene, models, runs and
// predictions a view draws from, checked and loaded once.
#include <cxxopts.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/mode_consensus.h"
#include "model/data/predictions/predictions.h"
#include "model/predictor.h"
#include "viewer/scene_flags.h"
#include "viewer/scene_view.h"

namespace modescope {

struct ViewArgs {
  std::string data, out, agent = "all", size = "1280x720", predictions, view_name;
  std::vector<std::string> models;
  double min_agreement = 1;
  float dpi = 0;
  SceneFlags scene;
  ViewOptions view;
};

// The flags of a view command, --view defaulting to `default_view`.
void AddViewFlags(cxxopts::Options& opts, ViewArgs& a, const char* default_view);

// What a view draws from: the scene, the model, and the other runs of its recipe with how their
// modes map to the model's (empty with one --model).
struct PreparedView {
  Scene scene;
  std::optional<Predictor> model;  // none: a fan of --predictions alone
  std::vector<Predictor> others;
  std::unique_ptr<SceneRuns> runs;
  std::unique_ptr<Predictions> predictions;  // --predictions: the fan's futures
};

// Checks and completes the view arguments; loads the scene and the models, and matches the runs.
PreparedView PrepareView(ViewArgs& a, const cxxopts::ParseResult& args);

// The model of a prepared view (null: a fan of predictions alone).
inline const Predictor* ModelOf(const PreparedView& p) { return p.model ? &*p.model : nullptr; }
// Hands a viewer of `p` its runs and predictions.
void AttachView(SceneViewer& viewer, const PreparedView& p);

}  // namespace modescope
