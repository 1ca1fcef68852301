#pragma once
// The training log (train.log: "# " provenance lines, a header, one row per epoch) by column name: Train()
// writes its header from kTrainLogColumns, and every reader (bench, the scripts' scripts/train_log.py)
// finds a column by its name, not by its place. No LibTorch.
#include <string>
#include <vector>

namespace modescope {

inline constexpr const char* kTrainLogColumns[] = {"epoch",   "mdn",     "social",  "grad_norm",      "val_ade",
                                                   "val_fde", "seconds", "best",    "val_single_ade", "val_single_fde"};

// "epoch,mdn,...,val_single_fde\n".
std::string TrainLogHeader();

struct TrainLog {
  std::vector<std::string> columns;       // as the file's header names them (older logs: fewer)
  std::vector<std::vector<double>> rows;  // one per epoch, as many cells as columns
  // The column's index; UserError naming the log when it has none of that name.
  size_t Column(const std::string& name) const;
  std::string path;
};

// Reads a log; UserError naming the file for a missing file, header or number.
TrainLog ReadTrainLog(const std::string& path);

}  // namespace modescope
