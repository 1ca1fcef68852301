#pragma once
// What one view of a frame shows, computed before anything is drawn: the pedestrians,
// their trails, every edge with its mode, and (for fans) the window ending its observation
// at the frame with its sampled futures. The renderer's views draw it; an inspector page
// writes it as data. Nothing here draws.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "analysis/frame_modes.h"
#include "model/predictor.h"
#include "model/data/scene.h"
#include "model/data/window.h"

namespace modescope {

struct SceneRuns;    // analysis/mode_consensus.h
struct Predictions;  // model/data/predictions/predictions.h

struct FrameRequest {
  int agent = -1;           // pedestrian id; -1: every agent
  int trail_steps = 8;      // past steps kept behind each pedestrian
  bool edges = true;        // the edges and their modes
  bool fan = false;         // the window and its K sampled futures
  int k = 20;
  uint64_t seed = 1;
  SingleForecast single = kDefaultSingleForecast;
  const Neighborhood* rule = nullptr;  // null: the model's own
  // Other runs of the model's recipe (analysis/mode_consensus.h): the edges take their consensus
  // mode and FrameContent::agreement its share. Null: the one model's modes.
  const SceneRuns* runs = nullptr;
  // Another predictor's forecasts (a predictions file): the fan's futures are the window's from them
  // instead of the model's samples (k and seed then unused; the bold line is sample 0, or with
  // single kSampleMean the samples' mean).
  const Predictions* predictions = nullptr;
  // Each edge's own effect (FrameContent::effect_m): the window of the model's length ending its
  // observation at the frame, every edge as modelled against its neighbour left out.
  bool effects = false;
  // strict: a frame off the grid or with nobody, an absent agent, or (for fans) no window
  // ending here is a UserError; otherwise those parts are left empty (videos run through them).
  bool strict = true;
};

struct FanContent {
  Window window;    // ends its observation at the frame
  Futures futures;  // futures.At(s, a, t, xy) for the window's agents a
};

struct FrameContent {
  int frame = 0, step = 0;
  FrameModes modes;                                  // positions, offsets, edges (indices into modes.ped_ids)
  int agent = -1;                                    // index of the requested agent in modes, -1: none or every agent
  std::vector<std::vector<Eigen::Vector2f>> trails;  // per pedestrian of `modes`, oldest first, ending at the frame
  std::optional<FanContent> fan;
  // With several runs: per edge of `modes`, the share of runs that give it its (consensus) mode;
  // empty with one model.
  std::vector<double> agreement;
  // With request.effects: per edge of `modes`, its own effect on the agent's final forecast position
  // in metres (analysis/mode_effects.h, the modes table's effect_m); NaN where the window has not
  // both agents, or none ends here. Empty without request.effects or discrete modes.
  std::vector<double> effect_m;
};

FrameContent ComputeFrame(const Scene& scene, const Predictor& model, int frame, const FrameRequest& request);
// The same with no model (null): no edges (their modes are a model's; asking is a UserError), the
// windows the data's default 8 + 12 steps, and the fan only from request.predictions.
FrameContent ComputeFrame(const Scene& scene, const Predictor* model, int frame, const FrameRequest& request);

}  // namespace modescope
