#pragma once
// What a mode does to the forecast (docs/MODES.md, "What a mode does"): the counterfactual
// forecasts of model/edge_effects.h turned into each edge's effect in the agent's own frame,
// and per mode their means with intervals from whole agent-neighbour tracks, per scenario and
// per TrajNet++ interaction type, and labels read off the intervals.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <map>
#include <tuple>

#include "analysis/cluster_bootstrap.h"
#include "analysis/relation.h"
#include "analysis/track_bootstrap.h"
#include "model/predictor.h"
#include "model/scene.h"

namespace modescope {

// The effect of a counterfactual: the agent's forecast under it minus its forecast with the
// neighbour left out, in the agent's frame at its last observed step.
struct EffectParts {
  double final_m = 0;  // |effect| at the last predicted step
  double path_m = 0;   // mean over the predicted steps of |effect|
  double away_m = 0;   // the final effect along the unit vector from the neighbour to the agent
  double along_m = 0;  // along the agent's heading (its last observed offset): + speeding up; NaN standing
  double side_m = 0;   // across the heading, + towards the side away from the neighbour; NaN standing
};

// forecast and left_out [step][xy]; the agent's and the neighbour's positions and the agent's
// offset at the last observed step; a heading needs an offset of at least standing_step_m.
EffectParts EffectOf(const std::vector<float>& forecast, const std::vector<float>& left_out,
                     const Eigen::Vector2d& agent_pos, const Eigen::Vector2d& agent_offset,
                     const Eigen::Vector2d& neighbor_pos, double standing_step_m);

// One edge at one window's last observed step.
struct EffectRow {
  std::string scene;
  int frame = 0;               // the last observed frame
  int agent = 0, neighbor = 0; // pedestrian ids
  int mode = 0;                // the model's own mode there (0-based)
  Relation rel;                // at that step
  int interaction = -1;        // the window's TrajNet++ type for this edge (-1: none)
  std::vector<EffectParts> effect;  // [g]: the edge held in mode g; [G]: as the model has it
};

struct EffectsOptions {
  RelationOptions relation;
  BootstrapOptions bootstrap;
  double nothing_m = 0.05;  // a final effect under this "does nothing"
  void Check() const;
};

// Every edge of every window (8 + 12 steps, the model's windows) of the scenes, scene by scene,
// windows in order; `on_scene` after each scene with its index, the count and its edge count.
void ForEachEffectRow(const Predictor& model, const std::vector<Scene>& scenes, const EffectsOptions& o,
                      const std::function<void(const EffectRow&)>& row,
                      const std::function<void(size_t, size_t, const std::string&, long)>& on_scene = {});

struct EffectStat {
  double mean = 0;
  Interval ci;
  long n = 0;  // rows with a value (along and side: moving agents only)
};

// One mode's effect over a set of edges; `nothing` is the share of edges whose final effect is under
// EffectsOptions::nothing_m.
struct EffectSummary {
  EffectStat final_m, path_m, away_m, along_m, side_m, nothing;
};

struct ModeEffects {
  int modes = 0;
  long edges = 0, tracks = 0;
  std::vector<long> own;                       // [g] edges the model puts in mode g
  std::vector<EffectSummary> held;             // [g] every edge held in mode g
  std::vector<EffectSummary> as_modelled;      // [g] the edges the model puts in mode g, as it has them
  std::vector<std::vector<EffectSummary>> held_by_scenario;     // [A, B, C, D, none][g]
  std::vector<std::vector<EffectSummary>> held_by_interaction;  // [InteractionType][g]
  std::vector<std::string> labels;             // per mode (kEffectLabelRule)
  EffectsOptions options;
};

class ModeEffectsBuilder {
 public:
  ModeEffectsBuilder(int modes, const EffectsOptions& o);
  void Add(const EffectRow& row);
  ModeEffects Finish() const;

 private:
  int modes_;
  EffectsOptions o_;
  long edges_ = 0;
  std::vector<long> own_;
  TrackUnits units_;
  ClusterMeans means_;
};

// Every edge's effects of the scenes (ForEachEffectRow) summarised per mode, with the labels.
ModeEffects MeasureModeEffects(const Predictor& model, const std::vector<Scene>& scenes, const EffectsOptions& o,
                               const std::function<void(size_t, size_t, const std::string&, long)>& on_scene = {});

// The rule of the labels, as printed with them.
extern const char* const kEffectLabelRule;

// One statistic as JSON ({"n", "mean", "ci95"}) and as a table cell ("mean [lo, hi]" times `scale`,
// each number in `format`; "–" without rows); shared with analysis/mode_outcomes.h.
nlohmann::json ToJsonValue(const EffectStat& s);
std::string FormatEffectStat(const EffectStat& s, double scale, const char* format);

// Names each mode from the intervals of its effects held on every edge (kEffectLabelRule).
std::vector<std::string> LabelModesByEffect(const std::vector<EffectSummary>& held, double nothing_m);

// The per-edge table: scene, frame, agent, neighbour, mode (1-based), scenario, interaction, then per
// counterfactual (mode 1..G, then "own") its final, path, away, along and side effect in metres.
std::string EffectCsvHeader(int modes);
std::string ToCsv(const EffectRow& r);
std::string ToJson(const ModeEffects& e);
std::string ToMarkdown(const ModeEffects& e);

}  // namespace modescope
