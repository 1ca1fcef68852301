#pragma once
// What made a checkpoint or a training log: the binary (version, commit, compiler, flags),
// the libraries, the numerical path and CPU (model/numerics.h), the command line, and the
// SHA-256 of every data file read. Stored as one JSON object; old checkpoints have none.
#include <string>
#include <utility>
#include <vector>

#include "base/build_info.h"
#include "model/numerics.h"

namespace modescope {

struct Provenance {
  BuildInfo build;           // base/build_info.h
  std::string libtorch_version;
  NumericsReport numerics;   // model/numerics.h
  std::string command;
  // Where the data files' paths start: the data root as the user named it (empty: the paths are as
  // given, e.g. --train DIR's). The paths under it are relative, so a record names no machine's folders.
  std::string data_root;
  std::vector<std::pair<std::string, std::string>> data_files;  // (path, SHA-256 hex), in reading order
};

// This process's provenance for `command`, reading and hashing `files`. With a `root`, files under it are
// recorded relative to it and the record's data_root is `root_shown` (how the user named it).
Provenance CurrentProvenance(const std::string& command, const std::vector<std::string>& files,
                             const std::string& root = "", const std::string& root_shown = "");

// One line of JSON, and back (a field a record lacks reads "not recorded"); FromJson throws
// UserError naming `where` for anything else.
std::string ToJson(const Provenance& p);
Provenance ProvenanceFromJson(const std::string& json, const std::string& where);

// Human-readable lines ("  key: value\n"), as `info` and `--version` print them.
std::string DescribeProvenance(const Provenance& p, bool with_files);

// "1.13.0" and the like (the headers this binary was built against).
std::string LibTorchVersion();

}  // namespace modescope
