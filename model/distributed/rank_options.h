#pragma once
// Where the ranks of a data-parallel run meet (docs/DISTRIBUTED.md); plain options,
// no LibTorch, so that the command line can fill them.
#include <string>

namespace modescope {

// Where a rank finds the others. A local run (`train --nproc N`) meets through a
// store file and connects over the loopback address; a run across machines meets
// at rank 0's TCP store (master) and connects from `bind`.
struct RankOptions {
  int world_size = 1;
  int rank = 0;
  std::string master;      // HOST:PORT of rank 0's store (runs across machines)
  std::string store_file;  // the store of a local run (set by the launcher)
  std::string bind;        // the address this rank's Gloo connections use (default: see ranks.cpp)
  int join_timeout_s = 300;       // for every rank to arrive
  int collective_timeout_s = 1800;  // for one collective: rank 0's validation runs while the others wait
  bool Distributed() const { return world_size > 1; }
  void Check() const;  // UserError naming the option at fault
};

}  // namespace modescope
