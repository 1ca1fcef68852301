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
#include <unordered_map>

#include "analysis/cluster_bootstrap.h"
#include "analysis/frame_modes.h"
#include "analysis/relation.h"
#include "analysis/track_bootstrap.h"
#include "base/column_table.h"
#include "model/predictor.h"
#include "model/data/scene.h"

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

// EffectOf's final_m alone: |forecast - left_out| at the last step.
double FinalEffectOf(const std::vector<float>& forecast, const std::vector<float>& left_out);

// forecast and left_out [step][xy]; the agent's and the neighbour's positions and the agent's
// offset at the last observed step; a heading needs an offset of at least standing_step_m.
EffectParts EffectOf(const std::vector<float>& forecast, const std::vector<float>& left_out,
                     const Eigen::Vector2d& agent_pos, const Eigen::Vector2d& agent_offset,
                     const Eigen::Vector2d& neighbor_pos, double standing_step_m);

// One edge at one window's last observed step.
struct EffectRow {
  std::string scene;
  int step = 0;                // the last observed step of the scene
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
// The same over one scene; returns its edge count.
long ForEachEffectRowOfScene(const Predictor& model, const Scene& scene, const EffectsOptions& o,
                             const std::function<void(const EffectRow&)>& row);

// Each edge's own effect, the modes table's effect_m: the final effect of the edge as the model has
// it against the neighbour left out (EffectRow::effect[G].final_m), keyed by the window's last
// observed step, agent and neighbour.
class OwnEffects {
 public:
  void Add(int step, int agent, int neighbor, double final_m);
  void Add(const EffectRow& row);  // its last counterfactual's final effect: the edge as the model has it
  double At(int step, int agent, int neighbor) const;  // NaN: no window of the model's length there
  size_t Size() const { return effect_.size(); }

 private:
  static uint64_t Key(int step, int agent, int neighbor);
  std::unordered_map<uint64_t, double> effect_;
};
// Every edge's own effect in the scene's windows; empty for a model without discrete modes.
OwnEffects OwnEffectsOfScene(const Predictor& model, const Scene& scene);
// Whether a model has discrete modes that `effects` can hold (v1, v3).
bool HasEdgeEffects(const Predictor& model);
// Per edge of `modes` (a frame's, analysis/frame_modes.h), its own effect as in OwnEffects from the
// window ending its observation at `frame`; NaN where there is none or it lacks either agent.
std::vector<double> EdgeEffectsAtFrame(const Predictor& model, const Scene& scene, int frame, const FrameModes& modes);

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
  // Every edge as the model has it, whatever its mode (its own effect, the modes table's effect_m):
  // how many edges matter at all, over all edges, per scenario and per TrajNet++ type.
  EffectSummary own_all;
  std::vector<EffectSummary> own_by_scenario;     // [A, B, C, D, none]
  std::vector<EffectSummary> own_by_interaction;  // [InteractionType]
  // Per mode (kEffectLabelRule), read from `as_modelled`: the effects the data support.
  std::vector<std::string> labels;
  // The same rule read from `held`, a second view: an edge held in a mode the model would not give it
  // is outside the training's distribution (docs/MODES.md: held effects are 6-30 times the modelled).
  std::vector<std::string> held_labels;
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
// With `own`, also every edge's own effect, one OwnEffects per scene in order, from the same pass.
ModeEffects MeasureModeEffects(const Predictor& model, const std::vector<Scene>& scenes, const EffectsOptions& o,
                               const std::function<void(size_t, size_t, const std::string&, long)>& on_scene = {},
                               std::vector<OwnEffects>* own = nullptr);

// The rule of the labels, as printed with them.
extern const char* const kEffectLabelRule;

// One statistic as JSON ({"n", "mean", "ci95"}) and as a table cell ("mean [lo, hi]" times `scale`,
// each number in `format`; "–" without rows); shared with analysis/mode_outcomes.h.
nlohmann::json ToJsonValue(const EffectStat& s);
std::string FormatEffectStat(const EffectStat& s, double scale, const char* format);

// Names each mode from the intervals of its effects (kEffectLabelRule): those of the edges the
// model puts in it as it has them (ModeEffects::labels), or every edge held in it (held_labels).
std::vector<std::string> LabelModesByEffect(const std::vector<EffectSummary>& effects, double nothing_m);

// The per-edge table's columns (base/column_table.h; effects.csv and the Python module's
// effects): scene, frame, agent, neighbour, mode (1-based), scenario, interaction, then per
// counterfactual (mode1..modeG, then "own") its final, path, away, along and side effect in metres,
// blank where there is none (along and side of a standing agent).
ColumnTable<EffectRow> EffectTableColumns(int modes);
std::string ToJson(const ModeEffects& e);
std::string ToMarkdown(const ModeEffects& e);

}  // namespace modescope
