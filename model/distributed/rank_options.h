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
  // `bench train --nproc`: a barrier before each collective, so that the time a rank waits for
  // the others is told apart from the time the collective itself takes.
  bool timed = false;
  bool Distributed() const { return world_size > 1; }
  void Check() const;  // UserError naming the option at fault
};

// Where one rank's time went (bench): seconds of the timed passes, of waiting at the barrier
// before each collective for the slowest rank, and of the collectives themselves; their count
// and the bytes this rank sent. Compute is what is left: pass_s - wait_s - comm_s.
struct RankTiming {
  double pass_s = 0, wait_s = 0, comm_s = 0, bytes = 0;
  long collectives = 0, steps = 0;
};

}  // namespace modescope
