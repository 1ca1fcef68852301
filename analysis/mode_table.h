#pragma once
// The per-edge modes table: one row per (step, agent, neighbour) of a scene,
// with the mode distribution and the relation indicators.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "analysis/frame_modes.h"
#include "analysis/neighborhood.h"
#include "analysis/relation.h"
#include "base/column_table.h"
#include "model/predictor.h"
#include "model/data/scene.h"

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
  // The edge's own effect on the agent's final forecast position, metres: the window of the model's
  // length whose observation ends at this step, the edge as the model has it against the neighbour
  // left out (analysis/mode_effects.h, OwnEffects; docs/MODES.md, "Does the edge matter?").
  // NaN (written blank): no such window with both agents, no edge of the model's rule, or no
  // discrete modes (a reference partition, v4, lstm).
  double effect_m = std::numeric_limits<double>::quiet_NaN();
  // With several runs (StreamConsensusModeRows): the consensus mode (0-based, the first run's
  // numbering; written 1-based) and the share of runs that give it; -1: one run only.
  int consensus = -1;
  double agreement = -1;
};

// Calls `row` for every edge of every step of `scene`, steps in order.
void ForEachModeRow(const Predictor& model, const Scene& scene, const Neighborhood* rule,
                    const RelationOptions& relation, const std::function<void(const ModeRow&)>& row);

// The same with the modes of each step from `modes_at` (a model's, or the reference partition's).
void ForEachModeRow(const Scene& scene, const std::function<FrameModes(int step)>& modes_at,
                    const RelationOptions& relation, const std::function<void(const ModeRow&)>& row);

// Where a table's modes come from: a model's checkpoint, or the reference partition
// (k-means on the edge descriptors, analysis/reference_partition.h) fitted on a training split.
struct ModeSource {
  std::string model_path;
  std::string reference_fit;  // instead of model_path
  uint64_t reference_seed = 1;
  int reference_modes = 3;
  ReferenceFrame reference_frame = ReferenceFrame::kWorld;  // the descriptors' frame (model/edge_descriptor.h)
  std::string neighborhood;   // a rule's text; empty: the model's own (radius:4 for the reference)
  bool effects = true;        // fill ModeRow::effect_m (a model's; about the cost of `effects` on the data)
  // With several runs and effects: an edge matters in a run when its effect_m there is at least this;
  // the consensus also gives the agreement over the edges that matter in every run.
  double min_effect_m = 0.05;
};

// Every edge of every scene under `data` (a file or folder), scene by scene in order:
// `on_modes` once with the mode count before any row, `row` per edge, `on_scene` after each
// scene with its index, the scene count, its name and its edge count (progress).
void StreamModeRows(const std::string& data, const ModeSource& source, const RelationOptions& relation,
                    const SceneOptions& scene_options, const std::function<void(int modes)>& on_modes,
                    const std::function<void(const ModeRow&)>& row,
                    const std::function<void(size_t, size_t, const std::string&, long)>& on_scene = {});
// The same over scenes already read (stats --data keeps them for what follows each mode);
// scene_options is only for a reference partition's fit.
void StreamModeRows(const std::vector<Scene>& scenes, const ModeSource& source, const RelationOptions& relation,
                    const SceneOptions& scene_options, const std::function<void(int modes)>& on_modes,
                    const std::function<void(const ModeRow&)>& row,
                    const std::function<void(size_t, size_t, const std::string&, long)>& on_scene = {});

// Several runs of one recipe on the same edges (analysis/mode_consensus.h): the rows of the first
// source, each with its consensus mode and agreement. Every source must give the same edges (the
// same neighbourhood rule); `on_runs` sees the relabellings and the mean agreement before any row.
struct ModeConsensus;
void StreamConsensusModeRows(const std::string& data, const std::vector<ModeSource>& sources,
                             const RelationOptions& relation, const SceneOptions& scene_options,
                             const std::function<void(int modes)>& on_modes,
                             const std::function<void(const ModeConsensus&)>& on_runs,
                             const std::function<void(const ModeRow&)>& row,
                             const std::function<void(size_t, size_t, const std::string&, long)>& on_scene = {});
void StreamConsensusModeRows(const std::vector<Scene>& scenes, const std::vector<ModeSource>& sources,
                             const RelationOptions& relation, const SceneOptions& scene_options,
                             const std::function<void(int modes)>& on_modes,
                             const std::function<void(const ModeConsensus&)>& on_runs,
                             const std::function<void(const ModeRow&)>& row,
                             const std::function<void(size_t, size_t, const std::string&, long)>& on_scene = {});

// The modes table's columns (base/column_table.h), from which `modes` writes its CSV header, rows
// and JSON lines, ReadModeCsv parses and the Python module makes its columns: the probabilities
// p1..pG (one JSON array, "probs"), mode and the consensus mode 1-based, effect_m blank (JSON null)
// where there is none. interaction and effect_m are absent in tables before they existed;
// consensus_mode and agreement follow them in tables of several runs.
ColumnTable<ModeRow> ModeTableColumns(int modes, bool consensus = false);

// Parses a line (no newline) under the whole current header; throws UserError naming `where`
// ("FILE:LINE") and the column at fault.
ModeRow ParseModeCsv(const std::string& line, int modes, const std::string& where, bool consensus = false);

// Reads a table `modes` wrote as CSV, by its header's column names (older tables and the consensus
// columns included): `on_modes` once with the mode count its header names, then `row` per row in
// file order. Throws UserError naming the file and line at fault.
void ReadModeCsv(const std::string& path, const std::function<void(int modes)>& on_modes,
                 const std::function<void(const ModeRow&)>& row);

}  // namespace modescope
