#pragma once
// `modes`'s output as one job: the per-edge modes table of some data from one model, several runs
// of one recipe (with the consensus columns) or the reference partition, streamed to a CSV or
// JSON-lines file that lands whole or not at all.
#include <string>
#include <vector>

#include "analysis/mode_table.h"
#include "analysis/relation.h"
#include "model/data/scene.h"

namespace modescope {

struct ModeTableJob {
  std::string data, out, format = "csv";  // format: csv or jsonl
  std::vector<std::string> models;        // several: the consensus of the runs
  ModeSource source;                      // the reference partition, the neighbourhood, effects
  RelationOptions relation;
  SceneOptions scene;
  double min_agreement = 0;               // several models: rows agreed by fewer runs are left out
  // Throws UserError naming the option at fault (the CLI's names).
  void Check() const;
};

// Writes the table; progress and the consensus summary go to stderr.
void WriteModeTable(ModeTableJob job);

}  // namespace modescope
